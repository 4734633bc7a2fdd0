//! The reference director: a deterministic, rule-based camera operator built
//! on the paper's three shooting techniques (Supplementary "Cinematographic
//! knowledge"): spatial tracking (springs that follow the body centre with a
//! lookahead; pan/tilt that hold it on a thirds line; a tilt that answers a
//! rise or fall of the upper body), emotional styling (drift and handheld
//! shake whose amplitude follows E) and aesthetic framing (Algorithm 1's
//! line, re-chosen smoothly when the shot side or stance changes).
//!
//! It is the teacher the generator G imitates, a product mode of its own, and
//! one of the systems G is measured against.

pub mod framing;
pub mod shake;
pub mod spring;
pub mod stream;
pub mod style;

use glam::Vec3;

use crate::composition::CompositionParams;
use crate::error::{Error, Result};
use crate::intrinsics::Intrinsics;
use crate::limits::{check_emotion, check_fps};
use crate::placement::Placement;
use crate::pose::Pose;
use crate::rng::Rng;
use shake::{BandNoise, Shake};
pub use stream::{DEFAULT_RAMP_S, DirectedFrame, DirectorStream};
pub use style::{EmotionResponse, Style, StyleKind};

/// E as one value for the whole shot or one value per frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Emotion {
    Constant(f32),
    PerFrame(Vec<f32>),
}

impl Emotion {
    pub fn at(&self, frame: usize) -> f32 {
        match self {
            Emotion::Constant(e) => *e,
            Emotion::PerFrame(v) => v[frame.min(v.len() - 1)],
        }
    }

    pub fn validate(&self, frames: usize) -> Result<()> {
        match self {
            Emotion::Constant(e) => check_emotion(*e, "emotion").map(|_| ()),
            Emotion::PerFrame(v) => {
                if v.len() != frames {
                    return Err(Error::length(format!("emotion curve: expected one value per frame ({frames}), got {}", v.len())));
                }
                v.iter().enumerate().try_for_each(|(t, e)| check_emotion(*e, &format!("emotion[{t}]")).map(|_| ()))
            }
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectorSettings {
    pub style: Style,
    pub seed: u64,
    pub fps: f32,
    pub composition: CompositionParams,
    /// The camera never comes closer than this to any joint, nor than 80 % of how close the
    /// start camera is (a close-up starts nearer than this).
    pub min_distance_m: f32,
    /// ... nor lower than this above the ground (y = 0).
    pub min_height_m: f32,
}

impl DirectorSettings {
    pub fn validate(&self) -> Result<()> {
        check_fps(self.fps, "fps").map(|_| ())
    }
}

impl Default for DirectorSettings {
    fn default() -> Self {
        DirectorSettings {
            style: Style::new(StyleKind::SteadyFollow),
            seed: 0,
            fps: 30.0,
            composition: CompositionParams::default(),
            min_distance_m: 0.6,
            min_height_m: 0.25,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct DirectedShot {
    /// One camera per frame, angles unwrapped (continuous across ±180°).
    pub cameras: Vec<Placement>,
    /// Frames during which the framing moves from one thirds line to another.
    pub in_transition: Vec<bool>,
}

/// Nearest value to `prev` of `angle + k·360°`, so angles stay continuous.
fn unwrap_near(angle: f32, prev: f32) -> f32 {
    angle + 360.0 * ((prev - angle) / 360.0).round()
}

/// Keeps the camera at least `min_distance` from every joint and above the ground.
fn clear(mut p: Vec3, pose: &Pose, min_distance: f32, settings: &DirectorSettings) -> Vec3 {
    for j in &pose.joints {
        let d = p - j.position;
        let len = d.length();
        if len < min_distance {
            let dir = if len > 1e-6 { d / len } else { Vec3::Z };
            p = j.position + dir * min_distance;
        }
    }
    p.y = p.y.max(settings.min_height_m);
    p
}

/// The slow trend the movement gain scales around (1 s to 1 % residual).
const TREND_OMEGA: f32 = 6.638;

/// Smoothing of the actor's velocity before it is used for lead (a walk's bob would jitter it).
const VELOCITY_OMEGA: f32 = 10.0;

/// Per-axis noise generators, drawn once per shot from the seed.
struct Noises {
    drift: [BandNoise; 3],
    drift_yaw: BandNoise,
    rotation: [Shake; 3],
    position: [Shake; 3],
}

impl Noises {
    fn new(seed: u64) -> Self {
        let mut rng = Rng::new(seed ^ 0x5eed_d1ec);
        Noises {
            drift: std::array::from_fn(|_| BandNoise::new(&mut rng, 0.05, 0.2)),
            drift_yaw: BandNoise::new(&mut rng, 0.05, 0.2),
            rotation: std::array::from_fn(|_| Shake::new(&mut rng)),
            position: std::array::from_fn(|_| Shake::new(&mut rng)),
        }
    }
}

/// Camera trajectory for `motion`, starting from the (adjusted) placement `start`:
/// [`DirectorStream`] stepped over the clip, easing the styled moves over its length.
pub fn direct(motion: &[Pose], emotion: &Emotion, start: &Placement, intrinsics: &Intrinsics, settings: &DirectorSettings) -> Result<DirectedShot> {
    if motion.is_empty() {
        return Err(Error::length("motion: expected at least one frame, got 0"));
    }
    if motion.len() > crate::limits::MAX_FRAMES {
        return Err(Error::length(format!("motion: {} frames is more than the maximum of {}", motion.len(), crate::limits::MAX_FRAMES)));
    }
    emotion.validate(motion.len())?;
    let mut stream = DirectorStream::new(start, intrinsics, settings, Some(motion.len()))?;
    let mut cameras = Vec::with_capacity(motion.len());
    let mut in_transition = Vec::with_capacity(motion.len());
    for (t, pose) in motion.iter().enumerate() {
        let frame = stream.step(pose, emotion.at(t))?;
        cameras.push(frame.camera);
        in_transition.push(frame.in_transition);
    }
    Ok(DirectedShot { cameras, in_transition })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn example(json: &str) -> Scene {
        Scene::from_json(json).unwrap()
    }

    #[test]
    fn deterministic_for_a_seed_and_different_across_seeds() {
        let scene = example(include_str!("../../examples/walking_past.json"));
        let run = |seed| {
            let settings = DirectorSettings { seed, style: Style::new(StyleKind::Handheld), ..Default::default() };
            direct(&scene.frames, &Emotion::Constant(1.5), &scene.camera, &scene.intrinsics, &settings).unwrap().cameras
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }

    #[test]
    fn bad_emotion_is_refused() {
        let scene = example(include_str!("../../examples/sitting.json"));
        let s = DirectorSettings::default();
        let e = direct(&scene.frames, &Emotion::Constant(0.0), &scene.camera, &scene.intrinsics, &s).unwrap_err();
        assert!(e.message.contains("emotion"));
        let e = direct(&scene.frames, &Emotion::PerFrame(vec![1.0; 3]), &scene.camera, &scene.intrinsics, &s).unwrap_err();
        assert!(e.message.contains("one value per frame"));
    }

    #[test]
    fn angles_are_unwrapped() {
        assert_eq!(unwrap_near(-179.0, 179.0), 181.0);
        assert_eq!(unwrap_near(10.0, 730.0), 730.0);
    }
}
