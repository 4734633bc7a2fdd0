//! The seam between the live loop and whatever moves the camera: a model that
//! steps at a fixed rate, one actor pose in, one camera out. The reference
//! director implements it now; the generator G implements it with its
//! streaming API.

use crate::director::{DirectorSettings, DirectorStream};
use crate::limits::check_emotion;
use crate::error::{Error, Result};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;

/// A causal camera model at a fixed frame rate.
pub trait CameraModel {
    /// The rate `step` runs at, frames per second.
    fn fps(&self) -> f32;
    /// Begins a shot with the camera at `camera`, forgetting all state; the next `step` is
    /// the shot's first frame. A [`super::LiveStream`] calls it before its first step and
    /// again whenever it restarts.
    fn start(&mut self, camera: &Placement) -> Result<()>;
    /// The camera for the next frame, given the actor's pose at that frame.
    fn step(&mut self, pose: &Pose) -> Result<Placement>;
}

/// The reference director as a [`CameraModel`], at a constant emotion.
pub struct DirectorModel {
    intrinsics: Intrinsics,
    settings: DirectorSettings,
    emotion: f32,
    shot_frames: Option<usize>,
    stream: Option<DirectorStream>,
}

impl DirectorModel {
    /// `shot_frames` as for [`DirectorStream::new`] (`None`: the styled moves ease over 5 s).
    pub fn new(intrinsics: &Intrinsics, settings: &DirectorSettings, emotion: f32, shot_frames: Option<usize>) -> Result<Self> {
        check_emotion(emotion, "emotion")?;
        intrinsics.validate()?;
        settings.validate()?;
        Ok(DirectorModel { intrinsics: *intrinsics, settings: *settings, emotion, shot_frames, stream: None })
    }
}

impl CameraModel for DirectorModel {
    fn fps(&self) -> f32 {
        self.settings.fps
    }

    fn start(&mut self, camera: &Placement) -> Result<()> {
        self.stream = Some(DirectorStream::new(camera, &self.intrinsics, &self.settings, self.shot_frames)?);
        Ok(())
    }

    fn step(&mut self, pose: &Pose) -> Result<Placement> {
        let stream = self.stream.as_mut().ok_or_else(|| Error::invalid("the director was stepped before start"))?;
        Ok(stream.step(pose, self.emotion)?.camera)
    }
}

/// The generator G as a [`CameraModel`], at a constant emotion: each shot is a fresh
/// [`GeneratorStream`] from the start camera with the same seed, so a shot replayed from the
/// same camera gives the same cameras.
pub struct GeneratorModel {
    generator: std::sync::Arc<crate::nn::Generator>,
    isa: crate::kernels::Isa,
    emotion: f32,
    seed: u64,
    stream: Option<crate::nn::GeneratorStream>,
}

impl GeneratorModel {
    /// G at `emotion` (checked against G's range now) with noise drawn from `seed`.
    pub fn new(generator: std::sync::Arc<crate::nn::Generator>, isa: crate::kernels::Isa, emotion: f32, seed: u64) -> Result<Self> {
        // Checks the emotion against G's range (a stream is cheap to make and drop).
        crate::nn::GeneratorStream::new(generator.clone(), isa, Placement::new(glam::Vec3::ZERO, 0.0, 0.0, 0.0), emotion, seed)?;
        Ok(GeneratorModel { generator, isa, emotion, seed, stream: None })
    }
}

impl CameraModel for GeneratorModel {
    fn fps(&self) -> f32 {
        super::MODEL_FPS
    }

    fn start(&mut self, camera: &Placement) -> Result<()> {
        match &mut self.stream {
            Some(stream) => stream.restart(*camera),
            None => self.stream = Some(crate::nn::GeneratorStream::new(self.generator.clone(), self.isa, *camera, self.emotion, self.seed)?),
        }
        Ok(())
    }

    fn step(&mut self, pose: &Pose) -> Result<Placement> {
        let stream = self.stream.as_mut().ok_or_else(|| Error::invalid("G was stepped before start"))?;
        stream.push(pose)
    }
}
