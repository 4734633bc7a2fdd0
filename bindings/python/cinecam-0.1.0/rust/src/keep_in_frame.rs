//! The keep-in-frame guard: a last stage after any trajectory source (G, the director, a
//! baseline, a live stream) that keeps the actor's head and body centre inside a safe area.
//!
//! Each frame gets the smallest pan/tilt (turns about the camera's own up and right axes, so a
//! rolled camera is corrected along its image axes) that brings both points inside the area.
//! The correction is a pure function of the frame's pose and camera, so a live stream and an
//! offline trajectory get the same result and a continuous trajectory stays continuous. A soft
//! knee before the hard edge makes it continuous in velocity too: the camera starts to turn a
//! little before a point reaches the edge instead of stopping dead on it. The camera's position
//! never changes.

use glam::{Quat, Vec3};

use crate::composition::{self, CompositionParams};
use crate::error::{Error, Result};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::skeleton::Joint;

/// The safe area and the knee, as fractions of the frame's width (horizontal) and height
/// (vertical).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuardOptions {
    /// Distance of the safe area from each frame edge (default 0.05: the inner 90 %, the
    /// broadcast "title safe" area).
    pub margin: f32,
    /// Width of the soft knee on each side of the safe area's edge (default 0.03). 0 gives a
    /// hard clamp, continuous in position but with a kink in velocity where it engages.
    pub knee: f32,
}

impl Default for GuardOptions {
    fn default() -> Self {
        GuardOptions { margin: 0.05, knee: 0.03 }
    }
}

impl GuardOptions {
    pub fn validate(&self) -> Result<()> {
        let ok = |v: f32| v.is_finite() && v >= 0.0;
        if !ok(self.margin) || self.margin >= 0.4 {
            return Err(Error::invalid(format!("keep-in-frame options.margin is {}; expected a fraction of the frame in [0, 0.4)", self.margin)));
        }
        if !ok(self.knee) || self.margin + self.knee >= 0.45 {
            return Err(Error::invalid(format!(
                "keep-in-frame options.knee is {}; expected >= 0 with margin + knee < 0.45 (margin is {})",
                self.knee, self.margin
            )));
        }
        Ok(())
    }
}

/// What the guard did to one frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameCorrection {
    /// Pan about the camera's up axis (positive: turns right) and tilt about its right axis
    /// (positive: turns up), degrees; both 0 when the frame was left alone.
    pub pan_deg: f32,
    pub tilt_deg: f32,
}

impl FrameCorrection {
    /// The angle of the whole correction, degrees.
    pub fn angle_deg(&self) -> f32 {
        self.pan_deg.hypot(self.tilt_deg)
    }
}

/// What the guard did to a trajectory: the figures a trajectory summary reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GuardReport {
    pub frames: usize,
    /// Frames turned by more than 0.001°.
    pub corrected_frames: usize,
    pub largest_correction_deg: f32,
}

impl GuardReport {
    /// Counts one more frame and its correction.
    pub fn add(&mut self, correction: FrameCorrection) {
        self.frames += 1;
        if correction != FrameCorrection::default() {
            self.corrected_frames += 1;
            self.largest_correction_deg = self.largest_correction_deg.max(correction.angle_deg());
        }
    }
}

/// Corrections smaller than this are reported as none (float noise on a frame well inside).
const UNCORRECTED_DEG: f32 = 1e-3;
/// Passes: pan changes a point's vertical image position a little and tilt its horizontal one;
/// the passes after the first take that out.
const PASSES: usize = 3;

/// The knee: how far to turn for a point `excess` radians beyond the safe edge (negative:
/// inside). Never less than the excess itself, so the hard limit always holds; C¹ in `excess`.
fn knee(excess: f32, width: f32) -> f32 {
    if width <= 0.0 {
        excess.max(0.0)
    } else if excess <= -width {
        0.0
    } else if excess >= width {
        excess
    } else {
        (excess + width) * (excess + width) / (4.0 * width)
    }
}

/// Share of the safe area's half height the head-to-body line may take: a close shot holds a
/// point partway down it, so the guard does not pull a close-up down to the waist.
const BODY_REACH: f32 = 0.45;

/// The two points the guard keeps inside: the head joint and the body centre (the 3-D mean
/// with the weights the image body centre uses, so it does not depend on the camera) or, when
/// the shot is too close to show both, the point on the way from the head to it that is
/// `BODY_REACH` of the safe half height away. Both vary continuously with pose and camera.
fn guarded_points(pose: &Pose, camera: Vec3, limit_v: f32) -> [Vec3; 2] {
    let head = pose.position(Joint::Head);
    let centre = composition::body_centre_3d(pose, CompositionParams::default().body_sigma_m);
    let (a, b) = ((head - camera).normalize_or_zero(), (centre - camera).normalize_or_zero());
    let apart = a.dot(b).clamp(-1.0, 1.0).acos();
    let reach = if apart > 1e-6 { (BODY_REACH * limit_v / apart).min(1.0) } else { 1.0 };
    [head, head.lerp(centre, reach)]
}

/// Signed turn about one axis that brings every point's angle inside ±`limit` (radians): the
/// largest push one way plus the largest push the other (they only both exist when the points
/// are wider apart than the safe area; then the correction splits the difference).
fn axis_turn(angles: &[f32; 2], limit: f32, width: f32) -> f32 {
    let (mut up, mut down) = (0.0f32, 0.0f32);
    for &a in angles {
        up = up.max(knee(a - limit, width));
        down = down.max(knee(-a - limit, width));
    }
    up - down
}

/// The guarded camera for one frame and the correction applied.
pub fn guard_camera(pose: &Pose, camera: &Placement, intrinsics: &Intrinsics, options: &GuardOptions) -> (Placement, FrameCorrection) {
    let f = intrinsics.focal_length_px();
    let (w, h) = (intrinsics.width_px as f32, intrinsics.height_px as f32);
    // Safe edges and knee widths as angles off the optical axis.
    let limit_u = ((0.5 - options.margin) * w / f).atan();
    let limit_v = ((0.5 - options.margin) * h / f).atan();
    let knee_u = limit_u - ((0.5 - options.margin - options.knee) * w / f).atan();
    let knee_v = limit_v - ((0.5 - options.margin - options.knee) * h / f).atan();
    let points = guarded_points(pose, camera.position, limit_v);
    let mut rotation = camera.rotation();
    let (mut pan, mut tilt) = (0.0f32, 0.0f32);
    // The first pass turns by the knee of where the points are; the later ones only take out
    // what pan and tilt do to each other's axis (a hard clamp, so the knee is not applied twice).
    for pass in 0..PASSES {
        let (ku, kv) = if pass == 0 { (knee_u, knee_v) } else { (0.0, 0.0) };
        let to_camera = rotation.inverse();
        // Horizontal: u - cx = f·x/z, so the angle about the up axis is exact for any y.
        let du = axis_turn(&points.map(|p| to_camera * (p - camera.position)).map(|c| c.x.atan2(c.z)), limit_u, ku);
        // Positive du: a point is too far right, turn right (about the camera's +Y).
        rotation = (rotation * Quat::from_rotation_y(du)).normalize();
        // Vertical, after the pan: v depends on y/z, the tangent of the angle in the y-z plane.
        let to_camera = rotation.inverse();
        let dv = axis_turn(&points.map(|p| to_camera * (p - camera.position)).map(|c| c.y.atan2(c.z)), limit_v, kv);
        // Positive dv: a point is too high, tilt up: a negative turn about +X (+pitch looks down).
        rotation = (rotation * Quat::from_rotation_x(-dv)).normalize();
        pan += du.to_degrees();
        tilt += dv.to_degrees();
        if pass > 0 && du == 0.0 && dv == 0.0 {
            break;
        }
    }
    let correction = FrameCorrection { pan_deg: pan, tilt_deg: tilt };
    if correction.angle_deg() <= UNCORRECTED_DEG {
        return (*camera, FrameCorrection::default());
    }
    (Placement::from_position_rotation(camera.position, rotation), correction)
}

/// Guards every frame of a trajectory in place; `pose(t)` is the actor the frame `t` shows, and
/// `each(t, correction)` hears what was done to frame `t` (for per-frame figures).
pub fn guard_trajectory<'p>(
    pose: impl Fn(usize) -> &'p Pose,
    cameras: &mut [Placement],
    intrinsics: &Intrinsics,
    options: &GuardOptions,
    mut each: impl FnMut(usize, FrameCorrection),
) -> Result<GuardReport> {
    options.validate()?;
    intrinsics.validate()?;
    let mut report = GuardReport::default();
    for (t, camera) in cameras.iter_mut().enumerate() {
        let (guarded, correction) = guard_camera(pose(t), camera, intrinsics, options);
        report.add(correction);
        each(t, correction);
        *camera = guarded;
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poses::{PoseKind, PoseParams, build_pose};
    use crate::projection::Camera;

    fn standing() -> Pose {
        build_pose(&PoseParams::neutral(PoseKind::Standing))
    }

    /// Image positions of the two guarded points.
    fn projected(pose: &Pose, camera: &Placement, i: &Intrinsics) -> [glam::Vec2; 2] {
        let cam = Camera::new(camera, i);
        let limit_v = ((0.5 - GuardOptions::default().margin) * i.height_px as f32 / i.focal_length_px()).atan();
        guarded_points(pose, camera.position, limit_v).map(|p| cam.project(p).uv)
    }

    fn inside_safe_area(pose: &Pose, camera: &Placement, i: &Intrinsics, margin: f32, slack_px: f32) -> bool {
        let (w, h) = (i.width_px as f32, i.height_px as f32);
        projected(pose, camera, i).iter().all(|uv| {
            (margin * w - slack_px..=(1.0 - margin) * w + slack_px).contains(&uv.x)
                && (margin * h - slack_px..=(1.0 - margin) * h + slack_px).contains(&uv.y)
        })
    }

    #[test]
    fn a_well_framed_shot_is_left_alone() {
        let pose = standing();
        let i = Intrinsics::default();
        let c = Placement::looking_at(Vec3::new(0.5, 1.4, 5.0), pose.position(Joint::Spine));
        let (g, correction) = guard_camera(&pose, &c, &i, &GuardOptions::default());
        assert_eq!(g, c);
        assert_eq!(correction, FrameCorrection::default());
    }

    #[test]
    fn a_camera_that_lost_the_actor_turns_just_onto_the_safe_edge() {
        let pose = standing();
        let i = Intrinsics::default();
        let o = GuardOptions::default();
        let aimed = Placement::looking_at(Vec3::new(0.0, 1.4, 4.0), pose.position(Joint::Spine));
        // Off to either side, above, below, rolled, and with the actor behind the camera.
        for (dyaw, dpitch, roll) in [(35.0, 0.0, 0.0), (-35.0, 0.0, 0.0), (0.0, 25.0, 0.0), (0.0, -25.0, 0.0), (30.0, 15.0, 12.0), (150.0, 0.0, 0.0)] {
            let c = Placement { yaw: aimed.yaw + dyaw, pitch: aimed.pitch + dpitch, roll, ..aimed };
            assert!(!inside_safe_area(&pose, &c, &i, o.margin, 0.0), "starts outside ({dyaw}, {dpitch}, {roll})");
            let (g, correction) = guard_camera(&pose, &c, &i, &o);
            assert!(inside_safe_area(&pose, &g, &i, o.margin, 0.5), "({dyaw}, {dpitch}, {roll}) -> {:?}", projected(&pose, &g, &i));
            assert_eq!(g.position, c.position, "the guard only turns");
            assert!(correction.angle_deg() > 1.0);
            // Smallest turn: a point sits on the safe edge (within the knee's early start).
            let (w, h) = (i.width_px as f32, i.height_px as f32);
            let edge_gap = projected(&pose, &g, &i)
                .iter()
                .flat_map(|uv| [uv.x - o.margin * w, (1.0 - o.margin) * w - uv.x, uv.y - o.margin * h, (1.0 - o.margin) * h - uv.y])
                .fold(f32::INFINITY, f32::min);
            assert!(edge_gap < 1.0, "({dyaw}, {dpitch}, {roll}) turned further than needed: {edge_gap} px inside");
        }
    }

    #[test]
    fn the_correction_is_continuous_in_position_and_velocity() {
        // Pan a camera steadily past the actor: the guarded camera's yaw must change smoothly,
        // with no step and no kink where the guard engages.
        let pose = standing();
        let i = Intrinsics::default();
        let aimed = Placement::looking_at(Vec3::new(0.0, 1.4, 4.0), pose.position(Joint::Spine));
        let yaws: Vec<f32> = (0..400)
            .map(|k| {
                let c = Placement { yaw: aimed.yaw + k as f32 * 0.1, ..aimed };
                guard_camera(&pose, &c, &i, &GuardOptions::default()).0.yaw
            })
            .collect();
        let steps: Vec<f32> = yaws.windows(2).map(|w| crate::placement::wrap_degrees(w[1] - w[0])).collect();
        let bad: Vec<(usize, f32)> = steps.iter().copied().enumerate().filter(|(_, s)| !(-1e-3..=0.1 + 1e-3).contains(s)).collect();
        assert!(bad.is_empty(), "never jumps, never turns back: {bad:?}");
        let largest_kink = steps.windows(2).map(|s| (s[1] - s[0]).abs()).fold(0.0, f32::max);
        assert!(largest_kink < 0.01, "velocity changes gradually: {largest_kink}° per step²");
        assert!(yaws[0] == aimed.yaw && steps[398].abs() < 1e-3, "free at first, held at the edge at the end");
    }

    #[test]
    fn a_trajectory_report_counts_corrected_frames() {
        let pose = standing();
        let i = Intrinsics::default();
        let aimed = Placement::looking_at(Vec3::new(0.0, 1.4, 4.0), pose.position(Joint::Spine));
        let mut cameras: Vec<Placement> = (0..30).map(|k| Placement { yaw: aimed.yaw + k as f32 * 2.0, ..aimed }).collect();
        let report = guard_trajectory(|_| &pose, &mut cameras, &i, &GuardOptions::default(), |_, _| {}).unwrap();
        assert_eq!(report.frames, 30);
        assert!(report.corrected_frames > 5 && report.corrected_frames < 30, "{report:?}");
        assert!(report.largest_correction_deg > 20.0, "{report:?}");
        assert!(cameras.iter().all(|c| inside_safe_area(&pose, c, &i, 0.05, 0.5)));
    }

    #[test]
    fn bad_options_are_refused_by_name() {
        let pose = standing();
        let mut cameras = [Placement::default()];
        for o in [GuardOptions { margin: -0.1, knee: 0.0 }, GuardOptions { margin: 0.5, knee: 0.0 }, GuardOptions { margin: 0.1, knee: f32::NAN }] {
            let e = guard_trajectory(|_| &pose, &mut cameras, &Intrinsics::default(), &o, |_, _| {}).unwrap_err();
            assert!(e.message.starts_with("keep-in-frame options."), "{}", e.message);
        }
    }

    #[test]
    fn a_close_up_is_left_a_close_up() {
        // The body centre is below a close-up's frame by design: the guard must not tilt to it.
        let pose = standing();
        let i = Intrinsics::default();
        let rough = Placement::looking_at(Vec3::new(1.0, 1.5, 3.0), pose.position(Joint::Spine));
        for size in crate::shot_size::ShotSize::ALL {
            let shot = crate::shot_size::frame_shot(&pose, &rough, &i, size, &Default::default()).unwrap();
            let (_, correction) = guard_camera(&pose, &shot.placement, &i, &GuardOptions::default());
            assert_eq!(correction, FrameCorrection::default(), "{size:?}");
        }
    }
}
