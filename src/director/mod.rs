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
pub mod style;

use glam::Vec3;

use crate::composition::{self, CompositionParams};
use crate::error::{Error, Result};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::rng::Rng;
use framing::{LineTracker, aim};
use shake::{BandNoise, Shake};
use spring::{Spring3, omega_for_damping};
pub use style::{EMOTION_MAX, EmotionResponse, Style, StyleKind, check_emotion};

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
    /// The camera never comes closer than this to any joint.
    pub min_distance_m: f32,
    /// ... nor lower than this above the ground (y = 0).
    pub min_height_m: f32,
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

/// The world-space body centre of the joints in `mask`, weighted as the screen-space
/// centre weights them. Aiming at it (smoothed) rather than correcting on the exact
/// projected centre every frame is what keeps a walk's bob out of the tilt.
fn world_centre(pose: &Pose, sigma: f32, mask: &[bool; crate::skeleton::JOINT_COUNT]) -> Vec3 {
    let w = composition::body_weights(pose, sigma);
    let (mut sum, mut total) = (Vec3::ZERO, 0.0);
    for (j, (joint, w)) in pose.joints.iter().zip(w).enumerate() {
        if mask[j] {
            sum += joint.position * w;
            total += w;
        }
    }
    sum / total
}

/// Nearest value to `prev` of `angle + k·360°`, so angles stay continuous.
fn unwrap_near(angle: f32, prev: f32) -> f32 {
    angle + 360.0 * ((prev - angle) / 360.0).round()
}

/// Keeps the camera out of the actor and above the ground.
fn clear(mut p: Vec3, pose: &Pose, settings: &DirectorSettings) -> Vec3 {
    for j in &pose.joints {
        let d = p - j.position;
        let len = d.length();
        if len < settings.min_distance_m {
            let dir = if len > 1e-6 { d / len } else { Vec3::Z };
            p = j.position + dir * settings.min_distance_m;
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

/// Camera trajectory for `motion`, starting from the (adjusted) placement `start`.
pub fn direct(motion: &[Pose], emotion: &Emotion, start: &Placement, intrinsics: &Intrinsics, settings: &DirectorSettings) -> Result<DirectedShot> {
    if motion.is_empty() {
        return Err(Error::length("motion: expected at least one frame, got 0"));
    }
    if motion.len() > crate::scene::MAX_FRAMES {
        return Err(Error::length(format!("motion: {} frames is more than the maximum of {}", motion.len(), crate::scene::MAX_FRAMES)));
    }
    emotion.validate(motion.len())?;
    intrinsics.validate()?;
    if !(settings.fps.is_finite() && settings.fps > 0.0) {
        return Err(Error::invalid(format!("fps is {}; expected > 0", settings.fps)));
    }
    let first = composition::evaluate(&motion[0], start, intrinsics, &settings.composition);
    if first.body_centre.is_none() {
        return Err(Error::new(crate::ErrorKind::NoJointOnFrame, "no joint of the actor is on frame from the start camera"));
    }

    let style = &settings.style;
    let dt = 1.0 / settings.fps;
    let sigma = settings.composition.body_sigma_m;
    let frames = motion.len();
    let noises = Noises::new(settings.seed);
    // Screen-space shake is the same for every lens: scale degrees by the field of view.
    let lens_scale = intrinsics.horizontal_fov_deg() / 54.43;

    let centres: Vec<Vec3> = motion.iter().map(|p| world_centre(p, sigma, &first.visible)).collect();
    let b0 = centres[0];
    let offset0 = start.position - b0;
    let distance0 = offset0.length();
    let right0 = {
        let r = start.rotation() * Vec3::X;
        Vec3::new(r.x, 0.0, r.z).normalize_or_zero()
    };

    let mut tracker = LineTracker::new(&first, intrinsics, settings.fps);
    let mut aim_spring = Spring3::at(b0);
    let mut velocity_spring = Spring3::at(Vec3::ZERO);
    let mut trend_spring = Spring3::at(b0);
    let mut follow_spring = Spring3::at(b0);
    let mut position_spring = Spring3::at(start.position);
    let (mut yaw, mut pitch, roll0) = (start.yaw, start.pitch, start.roll);
    let mut cameras = Vec::with_capacity(frames);
    let mut in_transition = Vec::with_capacity(frames);

    for t in 0..frames {
        let time = t as f32 * dt;
        let progress = if frames > 1 { t as f32 / (frames - 1) as f32 } else { 0.0 };
        let ease = progress * progress * (3.0 - 2.0 * progress);
        let response = EmotionResponse::new(emotion.at(t), style);
        let velocity = if frames > 1 {
            let (a, b) = if t == 0 { (0, 1) } else { (t - 1, t) };
            (centres[b] - centres[a]) / dt
        } else {
            Vec3::ZERO
        };
        // Emotion changes how snappily the camera body moves; the aim's smoothing stays put
        // so the tracked tilt/pan is the same shape at every E and the styling layers alone
        // decide how the amplitude grows.
        let aim_omega = omega_for_damping(style.aim_damping_s);
        let position_omega = omega_for_damping(style.position_damping_s * response.damping_scale);
        // A critically damped spring trails a target moving at v by 2v/ω: lead the aim by
        // exactly that, so smoothing costs no framing. (The style's anticipation moves the
        // camera body, not the aim, which must keep the centre on its line.)
        let velocity = if t == 0 { velocity } else { velocity_spring.update(velocity, VELOCITY_OMEGA, dt) };
        let tracked = if t == 0 { b0 } else { aim_spring.update(centres[t] + velocity * (2.0 / aim_omega), aim_omega, dt) };
        // The movement gain g(E): how much of the actor's small motion (a walk's bob, a
        // gesture's sway) the aim follows, around a slower, equally lag-free trend.
        let trend = if t == 0 { b0 } else { trend_spring.update(centres[t] + velocity * (2.0 / TREND_OMEGA), TREND_OMEGA, dt) };
        let aim_point = trend + (tracked - trend) * response.movement_gain;
        let lead = centres[t] + velocity * style.lookahead_s;
        let follow = if t == 0 { b0 } else { follow_spring.update(lead, position_omega, dt) };

        // Where the operator wants to stand: the start offset carried along with the actor.
        let travel = follow - b0;
        let mut desired = match style.kind {
            StyleKind::LateralTrack => b0 + right0 * travel.dot(right0) + offset0,
            _ => b0 + Vec3::new(travel.x, travel.y * style.crane_follow, travel.z) + offset0,
        };
        match style.kind {
            StyleKind::PushIn => desired = follow + (desired - follow) * (1.0 - style.push_in * ease),
            StyleKind::OrbitDrift => {
                let turned = glam::Quat::from_rotation_y((style.orbit_deg * ease).to_radians()) * (desired - follow);
                desired = follow + turned;
            }
            StyleKind::Crane => desired.y += style.crane_m * ease,
            StyleKind::LateralTrack => {
                // Dolly to keep the shot size while trucking.
                let d = desired - follow;
                desired = follow + d.normalize_or_zero() * distance0;
            }
            StyleKind::SteadyFollow | StyleKind::Handheld => {}
        }
        let drift = Vec3::new(noises.drift[0].at(time), 0.5 * noises.drift[1].at(time), noises.drift[2].at(time));
        desired += drift * (0.04 * response.drift_deg);
        let mut position = if t == 0 { start.position } else { position_spring.update(desired, position_omega, dt) };
        let shake_m = 0.004 * lens_scale;
        position += Vec3::new(
            noises.position[0].at(time, response.sway_deg, response.bob_deg, response.tremble_deg),
            noises.position[1].at(time, response.sway_deg, response.bob_deg, response.tremble_deg),
            noises.position[2].at(time, response.sway_deg, response.bob_deg, response.tremble_deg),
        ) * shake_m;
        let position = clear(position, &motion[t], settings);

        // Pan/tilt so the (smoothed) body centre sits on the target pixel.
        let (target, transition) = tracker.update(&motion[t], position, &settings.composition);

        if let Some((y, p)) = aim(aim_point - position, target, roll0, intrinsics, pitch) {
            yaw = unwrap_near(y, yaw);
            pitch = p;
        }
        let shake = |axis: usize| noises.rotation[axis].at(time, response.sway_deg, response.bob_deg, response.tremble_deg) * lens_scale;
        let drift_yaw = noises.drift_yaw.at(time) * response.drift_deg * 0.3 * lens_scale;
        let camera = Placement::new(position, yaw + shake(0) + drift_yaw, (pitch + 0.8 * shake(1)).clamp(-89.0, 89.0), roll0 + 0.5 * shake(2));
        cameras.push(camera);
        in_transition.push(transition);
    }
    Ok(DirectedShot { cameras, in_transition })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demo::demo_scene;

    #[test]
    fn deterministic_for_a_seed_and_different_across_seeds() {
        let scene = demo_scene("walking_past").unwrap();
        let run = |seed| {
            let settings = DirectorSettings { seed, style: Style::new(StyleKind::Handheld), ..Default::default() };
            direct(&scene.frames, &Emotion::Constant(1.5), &scene.camera, &scene.intrinsics, &settings).unwrap().cameras
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }

    #[test]
    fn bad_emotion_is_refused() {
        let scene = demo_scene("sitting").unwrap();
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
