//! Seeded (pose, camera) shooting situations: a random posture and a rough
//! camera around the actor, as a user would place it. The exact-adjustment
//! benchmark and the ψ dataset draw from the same distribution.

use glam::Vec3;

use crate::composition::{self, CompositionParams};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::poses::{PoseKind, PoseParams, build_pose};
use crate::rng::Rng;
use crate::skeleton::Joint;

/// Focal lengths a user is likely to pick (mm).
pub const FOCAL_LENGTHS_MM: [f32; 4] = [24.0, 35.0, 50.0, 85.0];

#[derive(Clone, Copy, Debug)]
pub struct Situation {
    pub pose: Pose,
    pub kind: PoseKind,
    pub camera: Placement,
    pub intrinsics: Intrinsics,
}

fn random_kind(rng: &mut Rng) -> PoseKind {
    match rng.unit() {
        u if u < 0.45 => PoseKind::Standing,
        u if u < 0.70 => PoseKind::Sitting,
        u if u < 0.78 => PoseKind::Kneeling,
        u if u < 0.85 => PoseKind::Crouching,
        u if u < 0.93 => PoseKind::LyingBack,
        _ => PoseKind::LyingSide,
    }
}

/// A rough camera: 1.2–9 m away (log-uniform), any azimuth, −10° to 40°
/// elevation, aimed near the body with an error proportional to the field of
/// view (σ = 12 % of it, so a long lens is not pointed as carelessly as a wide
/// one would allow) and a little roll.
pub fn random_camera(pose: &Pose, intrinsics: &Intrinsics, rng: &mut Rng) -> Placement {
    let hips = pose.position(Joint::Hips);
    let head = pose.position(Joint::Head);
    let target = hips.lerp(head, rng.unit()) + Vec3::new(rng.normal(), rng.normal(), rng.normal()) * 0.08;
    let distance = (1.2f32.ln() + rng.unit() * (9.0f32.ln() - 1.2f32.ln())).exp();
    let azimuth = rng.range(0.0, 360.0).to_radians();
    let elevation = rng.range(-10.0, 40.0).to_radians();
    let dir = Vec3::new(azimuth.sin() * elevation.cos(), elevation.sin(), azimuth.cos() * elevation.cos());
    let mut position = target + dir * distance;
    position.y = position.y.max(0.2);
    let aim = Placement::looking_at(position, target);
    Placement::new(
        position,
        aim.yaw + rng.normal() * 0.12 * intrinsics.horizontal_fov_deg(),
        aim.pitch + rng.normal() * 0.12 * intrinsics.vertical_fov_deg(),
        rng.normal() * 2.0,
    )
}

/// A full-shot camera for a pose: `azimuth_deg` around the actor from its facing
/// (0 = front, 90 = its right), at a distance where the body fills about
/// 60 % of the frame height, at eye level, looking at the body. What
/// `cinecam import` and `cinecam motion` put in a scene as the rough C0.
pub fn full_shot_camera(pose: &Pose, intrinsics: &Intrinsics, azimuth_deg: f32) -> Placement {
    let ys = pose.positions().map(|p| p.y);
    let (lo, hi) = ys.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), y| (a.min(*y), b.max(*y)));
    let height = (hi - lo + 0.2).max(0.8);
    let half_fov = (intrinsics.vertical_fov_deg() * 0.5).to_radians();
    let distance = (height / 0.6) * 0.5 / half_fov.tan();
    let centre = pose.position(Joint::Spine);
    let facing = pose.facing();
    let heading = facing.x.atan2(facing.z) + azimuth_deg.to_radians();
    let position = Vec3::new(centre.x + heading.sin() * distance, (lo + 1.5).max(1.0), centre.z + heading.cos() * distance);
    Placement::looking_at(position, centre)
}

/// Draws situations until one has its body centre on frame and the camera at
/// least 0.25 m from every joint (the paper's "invalid shots filtered out"; the
/// adjuster refuses a camera inside the actor).
pub fn random_situation(rng: &mut Rng) -> Situation {
    loop {
        let kind = random_kind(rng);
        let pose = build_pose(&PoseParams::random(kind, rng));
        let intrinsics = Intrinsics { focal_length_mm: FOCAL_LENGTHS_MM[rng.below(4)], ..Intrinsics::default() };
        let camera = random_camera(&pose, &intrinsics, rng);
        let c = composition::evaluate(&pose, &camera, &intrinsics, &CompositionParams::default());
        let on_frame = c.body_centre.is_some_and(|b| {
            b.x >= 0.0 && b.y >= 0.0 && b.x <= intrinsics.width_px as f32 && b.y <= intrinsics.height_px as f32
        });
        let clear = pose.joints.iter().all(|j| (j.position - camera.position).length() >= 0.25);
        if on_frame && clear {
            return Situation { pose, kind, camera, intrinsics };
        }
    }
}

pub fn situations(count: usize, seed: u64) -> Vec<Situation> {
    let mut rng = Rng::new(seed);
    (0..count).map(|_| random_situation(&mut rng)).collect()
}
