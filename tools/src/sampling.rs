//! Seeded (pose, camera) shooting situations: a random posture and a rough
//! camera around the actor, as a user would place it. The exact-adjustment
//! benchmark and the ψ dataset draw from the same distribution.

use glam::Vec3;

use cinecam::composition::{self, CompositionParams};
use cinecam::intrinsics::Intrinsics;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam::poses::{PoseKind, PoseParams, build_pose};
use cinecam::rng::Rng;
use cinecam::skeleton::Joint;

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

/// The hand-placed editor camera distribution (issue 13): what a user dragging
/// a camera into a scene gives, before any adjustment. Each draw:
/// - aim point: the 3-D body centre, the joints' mean with the composition's
///   body weights (normal falloff, σ 0.35 m, around the Spine), whose
///   projection is the on-frame body centre when every joint is visible;
/// - azimuth: uniform over 360° around the aim point (any side of the actor);
/// - distance from the aim point: log-uniform in [`EDITOR_DISTANCE_M`] (1.5–8 m);
/// - camera height: uniform in [`EDITOR_HEIGHT_M`] (0.3–2.5 m above the floor),
///   moved to within ±0.8 × distance of the aim point's height (never overhead);
/// - lens: focal length uniform in [`EDITOR_FOCAL_MM`] (24–85 mm), the rest of
///   `Intrinsics::default()` (36 × 24 mm sensor, 1920 × 1080);
/// - orientation: looking at the aim point, then off by a uniform yaw error in
///   ±[`EDITOR_YAW_ERROR_DEG`] (15°) and a uniform pitch error in
///   ±[`EDITOR_PITCH_ERROR_DEG`] (10°); no roll.
///
/// A draw is kept only when the body centre projects inside the frame and the
/// camera is at least [`CLEARANCE_M`] from every joint (as the other samplers);
/// [`editor_camera`] redraws until one is.
pub const EDITOR_DISTANCE_M: [f32; 2] = [1.5, 8.0];
pub const EDITOR_HEIGHT_M: [f32; 2] = [0.3, 2.5];
pub const EDITOR_FOCAL_MM: [f32; 2] = [24.0, 85.0];
pub const EDITOR_YAW_ERROR_DEG: f32 = 15.0;
pub const EDITOR_PITCH_ERROR_DEG: f32 = 10.0;
/// Cameras closer than this to a joint are inside the actor (the adjuster refuses them).
pub const CLEARANCE_M: f32 = 0.25;
/// Draws per call of [`editor_camera`] before it gives up.
pub const EDITOR_TRIES: usize = 200;

/// The 3-D body centre the samplers aim at ([`composition::body_centre_3d`], default σ).
pub fn body_centre_3d(pose: &Pose) -> Vec3 {
    composition::body_centre_3d(pose, CompositionParams::default().body_sigma_m)
}

/// Where an editor (or operator) stands to film `target`: any azimuth, a log-uniform distance
/// in [`EDITOR_DISTANCE_M`], a height in [`EDITOR_HEIGHT_M`] kept within ±0.8 × the distance of
/// the target's height.
fn editor_position(target: Vec3, rng: &mut Rng) -> Vec3 {
    let azimuth = rng.range(0.0, 360.0).to_radians();
    let [d0, d1] = EDITOR_DISTANCE_M;
    let distance = (d0.ln() + rng.unit() * (d1.ln() - d0.ln())).exp();
    let height = rng.range(EDITOR_HEIGHT_M[0], EDITOR_HEIGHT_M[1]);
    let rise = (height - target.y).clamp(-0.8 * distance, 0.8 * distance);
    let across = (distance * distance - rise * rise).sqrt();
    target + Vec3::new(azimuth.sin() * across, rise, azimuth.cos() * across)
}

/// One draw of the editor distribution, valid or not (see [`EDITOR_DISTANCE_M`]).
pub fn editor_camera_draw(pose: &Pose, rng: &mut Rng) -> (Placement, Intrinsics) {
    let target = body_centre_3d(pose);
    let position = editor_position(target, rng);
    let intrinsics = Intrinsics { focal_length_mm: rng.range(EDITOR_FOCAL_MM[0], EDITOR_FOCAL_MM[1]), ..Intrinsics::default() };
    let aim = Placement::looking_at(position, target);
    let yaw = aim.yaw + rng.range(-EDITOR_YAW_ERROR_DEG, EDITOR_YAW_ERROR_DEG);
    let pitch = aim.pitch + rng.range(-EDITOR_PITCH_ERROR_DEG, EDITOR_PITCH_ERROR_DEG);
    (Placement::new(position, yaw, pitch, 0.0), intrinsics)
}

/// The camera-operator distribution (issue 15): the editor distribution widened to what a
/// camera operator frames, close-ups cut by the frame included. Each draw:
/// - aim point: the 3-D body centre ([`body_centre_3d`]) with probability
///   1 − [`OPERATOR_CLOSE_UP_SHARE`]; otherwise a close-up's aim, a point uniform on the
///   segment Chest → Head;
/// - azimuth, distance (log-uniform 1.5–8 m) and height: as [`editor_camera_draw`];
/// - lens: focal length log-uniform in [`OPERATOR_FOCAL_MM`] (14–200 mm), the rest of
///   `Intrinsics::default()`;
/// - orientation: looking at the aim point, then off by a uniform yaw error in ±15° and a
///   uniform pitch error in ±10° (as the editor's); with probability [`OPERATOR_ROLL_SHARE`]
///   rolled by a uniform ±[`OPERATOR_ROLL_DEG`] (10°), otherwise level.
///
/// Draws are kept as the editor's are ([`valid_shot`]); [`operator_camera`] redraws until one is.
pub const OPERATOR_FOCAL_MM: [f32; 2] = [14.0, 200.0];
pub const OPERATOR_CLOSE_UP_SHARE: f32 = 0.35;
pub const OPERATOR_ROLL_SHARE: f32 = 0.3;
pub const OPERATOR_ROLL_DEG: f32 = 10.0;

/// One draw of the camera-operator distribution, valid or not (see [`OPERATOR_FOCAL_MM`]).
pub fn operator_camera_draw(pose: &Pose, rng: &mut Rng) -> (Placement, Intrinsics) {
    let target = if rng.unit() < OPERATOR_CLOSE_UP_SHARE {
        pose.position(Joint::Chest).lerp(pose.position(Joint::Head), rng.unit())
    } else {
        body_centre_3d(pose)
    };
    let position = editor_position(target, rng);
    let [f0, f1] = OPERATOR_FOCAL_MM;
    let focal = (f0.ln() + rng.unit() * (f1.ln() - f0.ln())).exp();
    let intrinsics = Intrinsics { focal_length_mm: focal, ..Intrinsics::default() };
    let aim = Placement::looking_at(position, target);
    let yaw = aim.yaw + rng.range(-EDITOR_YAW_ERROR_DEG, EDITOR_YAW_ERROR_DEG);
    let pitch = aim.pitch + rng.range(-EDITOR_PITCH_ERROR_DEG, EDITOR_PITCH_ERROR_DEG);
    let roll = if rng.unit() < OPERATOR_ROLL_SHARE { rng.range(-OPERATOR_ROLL_DEG, OPERATOR_ROLL_DEG) } else { 0.0 };
    (Placement::new(position, yaw, pitch, roll), intrinsics)
}

/// A valid camera-operator camera for `pose` (redrawn up to [`EDITOR_TRIES`] times; `None` if none was valid).
pub fn operator_camera(pose: &Pose, rng: &mut Rng) -> Option<(Placement, Intrinsics)> {
    (0..EDITOR_TRIES).map(|_| operator_camera_draw(pose, rng)).find(|(c, i)| valid_shot(pose, c, i))
}

/// The validity filter every sampler applies: body centre inside the frame, camera clear of the actor.
pub fn valid_shot(pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> bool {
    let c = composition::evaluate(pose, camera, intrinsics, &CompositionParams::default());
    let on_frame = c
        .body_centre
        .is_some_and(|b| b.x >= 0.0 && b.y >= 0.0 && b.x <= intrinsics.width_px as f32 && b.y <= intrinsics.height_px as f32);
    on_frame && pose.joints.iter().all(|j| (j.position - camera.position).length() >= CLEARANCE_M)
}

/// A valid hand-placed editor camera for `pose` (redrawn up to [`EDITOR_TRIES`] times; `None` if none was valid).
pub fn editor_camera(pose: &Pose, rng: &mut Rng) -> Option<(Placement, Intrinsics)> {
    (0..EDITOR_TRIES).map(|_| editor_camera_draw(pose, rng)).find(|(c, i)| valid_shot(pose, c, i))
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

#[cfg(test)]
mod tests {
    use super::*;
    use cinecam::adjust::ExactAdjuster;
    use crate::motion::pose_bank;

    /// Every bank pose, a few editor cameras each.
    fn editor_set() -> Vec<(Pose, Placement, Intrinsics)> {
        let mut rng = Rng::new(13);
        let mut out = Vec::new();
        for (_, pose) in pose_bank() {
            for _ in 0..8 {
                let (camera, intrinsics) = editor_camera(&pose, &mut rng).expect("a valid editor camera");
                out.push((pose, camera, intrinsics));
            }
        }
        out
    }

    #[test]
    fn editor_cameras_obey_their_documented_ranges() {
        let set = editor_set();
        let (mut lo_az, mut hi_az) = (f32::INFINITY, f32::NEG_INFINITY);
        for (pose, camera, intrinsics) in &set {
            let target = body_centre_3d(pose);
            let d = camera.position.distance(target);
            assert!((EDITOR_DISTANCE_M[0] - 1e-3..=EDITOR_DISTANCE_M[1] + 1e-3).contains(&d), "distance {d}");
            let f = intrinsics.focal_length_mm;
            assert!((EDITOR_FOCAL_MM[0]..=EDITOR_FOCAL_MM[1]).contains(&f), "focal {f}");
            // Height: in the range, unless moved to within ±0.8 d of the aim point's height.
            let y = camera.position.y;
            let clamped = (y - target.y).abs() >= 0.8 * d - 1e-3;
            assert!(clamped || (EDITOR_HEIGHT_M[0] - 1e-3..=EDITOR_HEIGHT_M[1] + 1e-3).contains(&y), "height {y}");
            assert!((y - target.y).abs() <= 0.8 * d + 1e-3);
            let aim = Placement::looking_at(camera.position, target);
            let dyaw = cinecam::placement::wrap_degrees(camera.yaw - aim.yaw);
            assert!(dyaw.abs() <= EDITOR_YAW_ERROR_DEG + 1e-3, "yaw error {dyaw}");
            assert!((camera.pitch - aim.pitch).abs() <= EDITOR_PITCH_ERROR_DEG + 1e-3, "pitch error {}", camera.pitch - aim.pitch);
            assert_eq!(camera.roll, 0.0);
            assert!(valid_shot(pose, camera, intrinsics), "invalid camera kept");
            assert!(pose.joints.iter().all(|j| j.position.distance(camera.position) >= CLEARANCE_M));
            let az = (camera.position.x - target.x).atan2(camera.position.z - target.z).to_degrees();
            lo_az = lo_az.min(az);
            hi_az = hi_az.max(az);
        }
        // Any azimuth, the whole lens range and the whole error range are reached.
        assert!(lo_az < -170.0 && hi_az > 170.0, "azimuths {lo_az}..{hi_az}");
        let focal: Vec<f32> = set.iter().map(|s| s.2.focal_length_mm).collect();
        assert!(focal.iter().any(|f| *f < 30.0) && focal.iter().any(|f| *f > 78.0));
        let yaw_err: Vec<f32> = set.iter().map(|(p, c, _)| cinecam::placement::wrap_degrees(c.yaw - Placement::looking_at(c.position, body_centre_3d(p)).yaw)).collect();
        assert!(yaw_err.iter().any(|e| *e < -12.0) && yaw_err.iter().any(|e| *e > 12.0));
    }

    #[test]
    fn operator_cameras_obey_their_documented_ranges() {
        let mut rng = Rng::new(21);
        let (mut rolled, mut close_ups, mut total) = (0usize, 0usize, 0usize);
        let (mut short, mut long) = (false, false);
        for (_, pose) in pose_bank() {
            for _ in 0..8 {
                let (camera, intrinsics) = operator_camera(&pose, &mut rng).expect("a valid operator camera");
                let f = intrinsics.focal_length_mm;
                assert!((OPERATOR_FOCAL_MM[0]..=OPERATOR_FOCAL_MM[1]).contains(&f), "focal {f}");
                short |= f < 20.0;
                long |= f > 150.0;
                assert!(camera.roll.abs() <= OPERATOR_ROLL_DEG, "roll {}", camera.roll);
                rolled += usize::from(camera.roll != 0.0);
                assert!(valid_shot(&pose, &camera, &intrinsics));
                let seen = composition::evaluate(&pose, &camera, &intrinsics, &CompositionParams::default());
                close_ups += usize::from(!seen.visible[Joint::Hips.index()] && seen.visible[Joint::Head.index()]);
                total += 1;
            }
        }
        assert!(short && long, "the lens range is reached at both ends");
        let share = rolled as f32 / total as f32;
        assert!((share - OPERATOR_ROLL_SHARE).abs() < 0.1, "rolled share {share}");
        assert!(close_ups * 20 > total, "close-ups cut by the frame: {close_ups} of {total}");
        let (mut a, mut b) = (Rng::new(4), Rng::new(4));
        let pose = pose_bank()[3].1;
        assert_eq!(operator_camera(&pose, &mut a), operator_camera(&pose, &mut b), "reproducible");
    }

    #[test]
    fn editor_draws_are_reproducible_and_some_are_filtered() {
        let pose = pose_bank()[0].1;
        let (mut a, mut b) = (Rng::new(5), Rng::new(5));
        for _ in 0..50 {
            assert_eq!(editor_camera(&pose, &mut a), editor_camera(&pose, &mut b));
        }
        // Raw draws include invalid ones (a 24–85 mm lens at ±15° yaw can lose the body centre).
        let mut rng = Rng::new(6);
        let invalid = (0..2000)
            .filter(|_| {
                let (c, i) = editor_camera_draw(&pose, &mut rng);
                !valid_shot(&pose, &c, &i)
            })
            .count();
        assert!(invalid > 0 && invalid < 1000, "{invalid} of 2000 raw draws invalid");
    }

    #[test]
    fn the_exact_adjuster_puts_most_editor_cameras_within_a_pixel() {
        let set = editor_set();
        let adjuster = ExactAdjuster::default();
        let within = set
            .iter()
            .filter(|(p, c, i)| adjuster.adjust(p, c, i).is_ok_and(|a| a.metrics.rotsft_after_px.is_some_and(|d| d <= 1.0)))
            .count();
        let share = within as f32 / set.len() as f32;
        assert!(share >= 0.85, "only {:.1} % of {} editor cameras within 1 px", 100.0 * share, set.len());
    }
}
