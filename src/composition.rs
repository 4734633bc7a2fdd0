//! Rule-of-thirds composition: the on-frame body centre, the visibility vector
//! M_b, the shot side, and Algorithm 1's alignment candidates A_l.

use glam::{Vec2, Vec3};

use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::projection::{Camera, Projected};
use crate::skeleton::{JOINT_COUNT, Joint};

/// Parameters of the composition analysis; the defaults are documented in CONVENTIONS.md.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompositionParams {
    /// σ (metres) of the normal weights around the torso centre for the body centre.
    pub body_sigma_m: f32,
    /// `hpd` at or above which the actor counts as standing (Algorithm 1's threshold).
    pub lie_threshold_m: f32,
}

impl Default for CompositionParams {
    fn default() -> Self {
        CompositionParams { body_sigma_m: 0.35, lie_threshold_m: 0.35 }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stance {
    Standing,
    Lying,
}

/// Which side of the actor the camera is on; `ra` sectors of Algorithm 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum ShotSide {
    Front = 0,
    Right = 1,
    Back = 2,
    Left = 3,
}

impl ShotSide {
    pub fn from_relative_angle(ra_deg: f32) -> ShotSide {
        if (45.0..=135.0).contains(&ra_deg) {
            ShotSide::Right
        } else if (225.0..=315.0).contains(&ra_deg) {
            ShotSide::Left
        } else if (135.0..225.0).contains(&ra_deg) {
            ShotSide::Back
        } else {
            ShotSide::Front
        }
    }
    pub fn name(self) -> &'static str {
        ["front", "right", "back", "left"][self as usize]
    }
}

/// Image axis a thirds line constrains: `U` lines are vertical (u = const).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineAxis {
    U,
    V,
}

/// A thirds line: the body centre should satisfy `centre[axis] == value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThirdsLine {
    pub axis: LineAxis,
    pub value: f32,
}

impl ThirdsLine {
    pub fn signed_distance(&self, p: Vec2) -> f32 {
        match self.axis {
            LineAxis::U => p.x - self.value,
            LineAxis::V => p.y - self.value,
        }
    }
    /// The point of the line nearest `p`: Algorithm 1's candidate (u_i, v_i).
    pub fn candidate_for(&self, p: Vec2) -> Vec2 {
        match self.axis {
            LineAxis::U => Vec2::new(self.value, p.y),
            LineAxis::V => Vec2::new(p.x, self.value),
        }
    }
}

/// Algorithm 1's target lines for a stance and shot side: one or two lines
/// (the paper sets A_l^0 = A_l^1 when only one applies).
pub fn target_lines(stance: Stance, side: ShotSide, size: Vec2) -> ([ThirdsLine; 2], usize) {
    let u = |f: f32| ThirdsLine { axis: LineAxis::U, value: size.x * f };
    let v = |f: f32| ThirdsLine { axis: LineAxis::V, value: size.y * f };
    match (stance, side) {
        // Leading room: seen from its right the actor faces screen right, so it sits on the left third.
        (Stance::Standing, ShotSide::Right) => ([u(1.0 / 3.0); 2], 1),
        (Stance::Standing, ShotSide::Left) => ([u(2.0 / 3.0); 2], 1),
        (Stance::Standing, _) => ([u(1.0 / 3.0), u(2.0 / 3.0)], 2),
        // Lying, seen from the side: the body runs across the frame, so use the horizontal thirds.
        (Stance::Lying, ShotSide::Right | ShotSide::Left) => ([v(1.0 / 3.0), v(2.0 / 3.0)], 2),
        (Stance::Lying, _) => ([u(1.0 / 3.0), u(2.0 / 3.0)], 2),
    }
}

/// Algorithm 1 as the paper writes it: the two candidate points A_l for a body centre.
pub fn alignment_candidates(stance: Stance, side: ShotSide, centre: Vec2, size: Vec2) -> [Vec2; 2] {
    let (lines, n) = target_lines(stance, side, size);
    [lines[0].candidate_for(centre), lines[(n - 1).min(1)].candidate_for(centre)]
}

/// Per-joint weights of the body centre: a normal falloff with each joint's
/// 3-D distance to the torso centre (the Spine joint). They depend on the pose
/// only, never on the camera, so the centre moves smoothly as the camera turns.
pub fn body_weights(pose: &Pose, sigma_m: f32) -> [f32; JOINT_COUNT] {
    let torso = pose.position(Joint::Spine);
    let inv = 1.0 / (2.0 * sigma_m * sigma_m);
    std::array::from_fn(|j| (-(pose.joints[j].position - torso).length_squared() * inv).exp())
}

/// The 3-D body centre: the joints' mean with the [`body_weights`] the image body centre uses,
/// so it does not depend on the camera (where a camera aims, what the keep-in-frame guard holds).
pub fn body_centre_3d(pose: &Pose, sigma_m: f32) -> Vec3 {
    masked_body_centre_3d(pose, sigma_m, &[true; JOINT_COUNT])
}

/// [`body_centre_3d`] of the joints in `mask` only (the director's: those its start camera shows).
pub fn masked_body_centre_3d(pose: &Pose, sigma_m: f32, mask: &[bool; JOINT_COUNT]) -> Vec3 {
    let w = body_weights(pose, sigma_m);
    let (mut sum, mut total) = (Vec3::ZERO, 0.0f32);
    for (j, (joint, w)) in pose.joints.iter().zip(w).enumerate() {
        if mask[j] {
            sum += joint.position * w;
            total += w;
        }
    }
    sum / total.max(1e-9)
}

/// Weighted mean of the projections of the joints in `mask`; `None` if the mask is empty.
pub fn weighted_centre(projected: &[Projected; JOINT_COUNT], weights: &[f32; JOINT_COUNT], mask: &[bool; JOINT_COUNT]) -> Option<Vec2> {
    let mut sum = Vec2::ZERO;
    let mut total = 0.0;
    for j in 0..JOINT_COUNT {
        if mask[j] {
            sum += projected[j].uv * weights[j];
            total += weights[j];
        }
    }
    (total > 0.0).then(|| sum / total)
}

pub fn visibility(projected: &[Projected; JOINT_COUNT]) -> [bool; JOINT_COUNT] {
    std::array::from_fn(|j| projected[j].on_frame)
}

/// `ra` in [0°, 360°): angle about +Y from the actor's facing to the direction actor → camera.
pub fn relative_angle_deg(pose: &Pose, camera_position: Vec3) -> f32 {
    let facing = pose.facing();
    let to_camera = camera_position - pose.position(Joint::Hips);
    let heading = |d: Vec3| d.x.atan2(d.z);
    let ra = (heading(to_camera) - heading(facing)).to_degrees();
    let ra = ra.rem_euclid(360.0);
    if ra >= 360.0 { 0.0 } else { ra }
}

pub fn stance(pose: &Pose, params: &CompositionParams) -> Stance {
    if pose.head_pelvis_height() >= params.lie_threshold_m { Stance::Standing } else { Stance::Lying }
}

/// Everything the paper's composition terms need for one pose and one camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Composition {
    pub projected: [Projected; JOINT_COUNT],
    pub visible: [bool; JOINT_COUNT],
    pub body_centre: Option<Vec2>,
    pub stance: Stance,
    pub side: ShotSide,
    pub relative_angle_deg: f32,
    pub head_pelvis_height_m: f32,
    pub lines: [ThirdsLine; 2],
    pub line_count: usize,
    /// RoTSft (= L_cmp in pixels): distance of the body centre to the nearer candidate;
    /// `None` when no joint is on frame.
    pub rotsft_px: Option<f32>,
}

impl Composition {
    pub fn visible_count(&self) -> usize {
        self.visible.iter().filter(|v| **v).count()
    }
    pub fn candidates(&self) -> Option<[Vec2; 2]> {
        let c = self.body_centre?;
        Some([self.lines[0].candidate_for(c), self.lines[1].candidate_for(c)])
    }
}

pub fn evaluate(pose: &Pose, placement: &Placement, intrinsics: &Intrinsics, params: &CompositionParams) -> Composition {
    let camera = Camera::new(placement, intrinsics);
    let projected = camera.project_pose(pose);
    let visible = visibility(&projected);
    let weights = body_weights(pose, params.body_sigma_m);
    let body_centre = weighted_centre(&projected, &weights, &visible);
    let stance = stance(pose, params);
    let ra = relative_angle_deg(pose, placement.position);
    let side = ShotSide::from_relative_angle(ra);
    let (lines, line_count) = target_lines(stance, side, camera.size());
    let rotsft_px = body_centre.map(|c| line_distance(&lines[..line_count], c));
    Composition {
        projected,
        visible,
        body_centre,
        stance,
        side,
        relative_angle_deg: ra,
        head_pelvis_height_m: pose.head_pelvis_height(),
        lines,
        line_count,
        rotsft_px,
    }
}

/// L_cmp: distance from `p` to the nearest of `lines`, in pixels.
pub fn line_distance(lines: &[ThirdsLine], p: Vec2) -> f32 {
    lines.iter().map(|l| l.signed_distance(p).abs()).fold(f32::INFINITY, f32::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poses::{PoseKind, PoseParams, build_pose};

    fn standing() -> Pose {
        build_pose(&PoseParams::neutral(PoseKind::Standing))
    }

    #[test]
    fn shot_sides_follow_the_relative_angle() {
        let pose = standing(); // faces +Z, hips at the origin's vertical
        let ra = |p: Vec3| relative_angle_deg(&pose, p);
        assert!(ra(Vec3::new(0.0, 1.0, 4.0)) < 1.0);
        assert!((ra(Vec3::new(4.0, 1.0, 0.0)) - 90.0).abs() < 1.0, "camera on the actor's right");
        assert!((ra(Vec3::new(0.0, 1.0, -4.0)) - 180.0).abs() < 1.0);
        assert!((ra(Vec3::new(-4.0, 1.0, 0.0)) - 270.0).abs() < 1.0);
        assert_eq!(ShotSide::from_relative_angle(90.0), ShotSide::Right);
        assert_eq!(ShotSide::from_relative_angle(300.0), ShotSide::Left);
        assert_eq!(ShotSide::from_relative_angle(10.0), ShotSide::Front);
        assert_eq!(ShotSide::from_relative_angle(180.0), ShotSide::Back);
    }

    #[test]
    fn a_right_shot_puts_the_actor_on_the_left_third_with_room_ahead() {
        let pose = standing();
        let camera = Placement::looking_at(Vec3::new(4.0, 1.2, 0.0), Vec3::new(0.0, 1.1, 0.0));
        let c = evaluate(&pose, &camera, &Intrinsics::default(), &CompositionParams::default());
        assert_eq!(c.side, ShotSide::Right);
        assert_eq!(c.line_count, 1);
        assert!((c.lines[0].value - 640.0).abs() < 1e-3, "left third of 1920 px");
        // The actor faces +Z, which this camera sees towards screen right: the room is ahead of it.
        let cam = Camera::new(&camera, &Intrinsics::default());
        let ahead = cam.project(pose.position(Joint::Hips) + pose.facing());
        assert!(ahead.uv.x > cam.project(pose.position(Joint::Hips)).uv.x);
    }

    #[test]
    fn algorithm_one_branches() {
        let size = Vec2::new(1920.0, 1080.0);
        let c = Vec2::new(900.0, 500.0);
        let cands = |st, side| alignment_candidates(st, side, c, size);
        assert_eq!(cands(Stance::Standing, ShotSide::Right), [Vec2::new(640.0, 500.0); 2]);
        assert_eq!(cands(Stance::Standing, ShotSide::Left), [Vec2::new(1280.0, 500.0); 2]);
        assert_eq!(cands(Stance::Standing, ShotSide::Front), [Vec2::new(640.0, 500.0), Vec2::new(1280.0, 500.0)]);
        assert_eq!(cands(Stance::Lying, ShotSide::Left), [Vec2::new(900.0, 360.0), Vec2::new(900.0, 720.0)]);
        assert_eq!(cands(Stance::Lying, ShotSide::Back), [Vec2::new(640.0, 500.0), Vec2::new(1280.0, 500.0)]);
    }

    #[test]
    fn body_centre_ignores_off_frame_joints_and_peaks_at_the_torso() {
        let pose = standing();
        let w = body_weights(&pose, 0.35);
        assert!((w[Joint::Spine.index()] - 1.0).abs() < 1e-6);
        assert!(w[Joint::LeftToes.index()] < 0.02);
        // A close-up of the head: only upper joints visible, the centre is theirs.
        let camera = Placement::looking_at(Vec3::new(0.0, 1.6, 0.8), pose.position(Joint::Head));
        let c = evaluate(&pose, &camera, &Intrinsics::default(), &CompositionParams::default());
        assert!(!c.visible[Joint::LeftFoot.index()]);
        let centre = c.body_centre.unwrap();
        assert!(centre.x >= 0.0 && centre.x <= 1920.0 && centre.y >= 0.0 && centre.y <= 1080.0);
    }

    #[test]
    fn lying_is_told_from_standing() {
        let p = CompositionParams::default();
        assert_eq!(stance(&standing(), &p), Stance::Standing);
        assert_eq!(stance(&build_pose(&PoseParams::neutral(PoseKind::Sitting)), &p), Stance::Standing);
        assert_eq!(stance(&build_pose(&PoseParams::neutral(PoseKind::LyingBack)), &p), Stance::Lying);
    }
}
