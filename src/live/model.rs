//! The seam between the live loop and whatever moves the camera: a model that
//! steps at a fixed rate, one actor pose in, one camera out. The reference
//! director implements it now; the generator G implements it with its
//! streaming API.

use crate::director::{DirectorSettings, DirectorStream, check_emotion};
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
