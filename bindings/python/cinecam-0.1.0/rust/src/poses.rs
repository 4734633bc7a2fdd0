//! Parametric whole-body poses (standing, sitting, lying, kneeling, crouching)
//! built by forward kinematics on the rest skeleton, so every joint has a
//! consistent position and rotation and bone lengths stay constant.

use glam::{EulerRot, Quat, Vec3};

use crate::pose::Pose;
use crate::rng::Rng;
use crate::skeleton::{JOINT_COUNT, Joint, forward_kinematics};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseKind {
    Standing,
    Sitting,
    Kneeling,
    Crouching,
    LyingBack,
    LyingSide,
}

impl PoseKind {
    pub const ALL: [PoseKind; 6] = [
        PoseKind::Standing,
        PoseKind::Sitting,
        PoseKind::Kneeling,
        PoseKind::Crouching,
        PoseKind::LyingBack,
        PoseKind::LyingSide,
    ];
}

/// Joint angles in degrees on top of a base posture; zero is the neutral pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseParams {
    pub kind: PoseKind,
    /// Root position on the ground plane (x, z) and heading (yaw, degrees).
    pub ground_position: [f32; 2],
    pub heading_deg: f32,
    /// Uniform body scale (1 = 1.75 m).
    pub scale: f32,
    /// Arm abduction from hanging (0) to horizontal (90), left and right.
    pub arm_raise: [f32; 2],
    /// Arm swing forward (+) or back (−).
    pub arm_flex: [f32; 2],
    pub elbow_bend: [f32; 2],
    /// Thigh swing forward (+) or back (−) and knee bend added to the posture's own.
    pub leg_flex: [f32; 2],
    pub knee_bend: [f32; 2],
    pub spine_lean: f32,
    pub spine_twist: f32,
    pub head_yaw: f32,
    pub head_pitch: f32,
    /// Extra root height (a bounce in a walk), metres.
    pub root_lift: f32,
}

impl PoseParams {
    pub fn neutral(kind: PoseKind) -> Self {
        PoseParams {
            kind,
            ground_position: [0.0, 0.0],
            heading_deg: 0.0,
            scale: 1.0,
            arm_raise: [8.0, 8.0],
            arm_flex: [0.0, 0.0],
            elbow_bend: [10.0, 10.0],
            leg_flex: [0.0, 0.0],
            knee_bend: [0.0, 0.0],
            spine_lean: 0.0,
            spine_twist: 0.0,
            head_yaw: 0.0,
            head_pitch: 0.0,
            root_lift: 0.0,
        }
    }

    /// A random variation of `kind`: gestures, head turns, lean, proportions and heading.
    pub fn random(kind: PoseKind, rng: &mut Rng) -> Self {
        let mut p = PoseParams::neutral(kind);
        p.heading_deg = rng.range(-180.0, 180.0);
        p.scale = rng.range(0.9, 1.1);
        for s in 0..2 {
            p.arm_raise[s] = rng.range(0.0, 80.0);
            p.arm_flex[s] = rng.range(-20.0, 70.0);
            p.elbow_bend[s] = rng.range(0.0, 110.0);
        }
        p.spine_lean = rng.range(-10.0, 20.0);
        p.spine_twist = rng.range(-20.0, 20.0);
        p.head_yaw = rng.range(-45.0, 45.0);
        p.head_pitch = rng.range(-20.0, 25.0);
        if kind == PoseKind::LyingSide {
            // The left arm is underneath: raising it would push it into the floor.
            p.arm_raise[0] = rng.range(0.0, 10.0);
            p.elbow_bend[0] = rng.range(0.0, 30.0);
        }
        if kind == PoseKind::Standing {
            let step = rng.range(-20.0, 20.0);
            p.leg_flex = [step, -step * 0.5];
        }
        p
    }
}

fn deg_quat(yaw: f32, pitch: f32, roll: f32) -> Quat {
    Quat::from_euler(EulerRot::YXZ, yaw.to_radians(), pitch.to_radians(), roll.to_radians())
}

/// Posture-specific root height, root tilt and leg angles (thigh flex, knee bend, foot pitch).
fn base_posture(kind: PoseKind) -> (f32, Quat, f32, f32, f32) {
    match kind {
        PoseKind::Standing => (0.97, Quat::IDENTITY, 0.0, 0.0, 0.0),
        PoseKind::Sitting => (0.55, Quat::IDENTITY, 90.0, 90.0, 0.0),
        PoseKind::Kneeling => (0.57, Quat::IDENTITY, 0.0, 90.0, 30.0),
        PoseKind::Crouching => (0.50, Quat::IDENTITY, 100.0, 125.0, -25.0),
        // On the back: the body's up turns to −Z, the face to +Y.
        PoseKind::LyingBack => (0.12, deg_quat(0.0, -90.0, 0.0), 0.0, 0.0, 0.0),
        // On the left side: the body's up turns to −X, the face stays horizontal.
        PoseKind::LyingSide => (0.30, deg_quat(0.0, 0.0, 90.0), 20.0, 30.0, 0.0),
    }
}

pub fn build_pose(p: &PoseParams) -> Pose {
    let (height, tilt, thigh, knee, foot) = base_posture(p.kind);
    let mut local = [Quat::IDENTITY; JOINT_COUNT];
    let half_lean = p.spine_lean * 0.5;
    local[Joint::Spine.index()] = deg_quat(p.spine_twist * 0.5, half_lean, 0.0);
    local[Joint::Chest.index()] = deg_quat(p.spine_twist * 0.5, half_lean, 0.0);
    local[Joint::Neck.index()] = deg_quat(p.head_yaw * 0.4, p.head_pitch * 0.4, 0.0);
    local[Joint::Head.index()] = deg_quat(p.head_yaw * 0.6, p.head_pitch * 0.6, 0.0);
    let arms = [
        (Joint::LeftUpperArm, Joint::LeftLowerArm, 1.0),
        (Joint::RightUpperArm, Joint::RightLowerArm, -1.0),
    ];
    for (s, (upper, lower, sign)) in arms.into_iter().enumerate() {
        // Rz lowers the T-pose arm to hang; Rx swings it forward; the elbow bends about local Y.
        local[upper.index()] = deg_quat(0.0, -p.arm_flex[s], sign * (90.0 - p.arm_raise[s]));
        local[lower.index()] = deg_quat(sign * p.elbow_bend[s], 0.0, 0.0);
    }
    let legs = [
        (Joint::LeftUpperLeg, Joint::LeftLowerLeg, Joint::LeftFoot),
        (Joint::RightUpperLeg, Joint::RightLowerLeg, Joint::RightFoot),
    ];
    for (s, (upper, lower, ankle)) in legs.into_iter().enumerate() {
        local[upper.index()] = deg_quat(0.0, -(thigh + p.leg_flex[s]), 0.0);
        local[lower.index()] = deg_quat(0.0, knee + p.knee_bend[s], 0.0);
        local[ankle.index()] = deg_quat(0.0, foot, 0.0);
    }
    let heading = deg_quat(p.heading_deg, 0.0, 0.0);
    let root = Vec3::new(p.ground_position[0], height * p.scale + p.root_lift, p.ground_position[1]);
    let (positions, rotations) = forward_kinematics(root, heading * tilt, &local, p.scale);
    Pose::from_world(&positions, &rotations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn postures_rest_on_the_ground_and_keep_bone_lengths() {
        let mut rng = Rng::new(3);
        for kind in PoseKind::ALL {
            for _ in 0..20 {
                let params = PoseParams::random(kind, &mut rng);
                let pose = build_pose(&params);
                let lowest = pose.positions().iter().map(|p| p.y).fold(f32::INFINITY, f32::min);
                let low = pose.positions().iter().enumerate().min_by(|a, b| a.1.y.total_cmp(&b.1.y)).unwrap().0;
                assert!(lowest > -0.05 && lowest < 0.35, "{kind:?}: lowest joint {} at {lowest}", crate::skeleton::JOINT_NAMES[low]);
                let upper = pose.position(Joint::LeftLowerArm) - pose.position(Joint::LeftUpperArm);
                assert!((upper.length() - 0.28 * params.scale).abs() < 1e-4);
            }
        }
    }

    #[test]
    fn neutral_standing_faces_forward() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        assert!((pose.facing() - Vec3::Z).length() < 1e-5);
        assert!(pose.position(Joint::LeftHand).y < 1.0, "arms hang down");
        assert!(pose.head_pelvis_height() > 0.5);
    }
}
