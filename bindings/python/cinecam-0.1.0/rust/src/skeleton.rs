//! The 21-joint skeleton, named and ordered like Unity's `HumanBodyBones`,
//! with a rest pose and forward kinematics that the pose generators build on.

use glam::{Quat, Vec3};

pub const JOINT_COUNT: usize = 21;

/// Joints in the order of every pose array (`pose[j]`), Unity `HumanBodyBones` names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Joint {
    Hips,
    Spine,
    Chest,
    Neck,
    Head,
    LeftShoulder,
    LeftUpperArm,
    LeftLowerArm,
    LeftHand,
    RightShoulder,
    RightUpperArm,
    RightLowerArm,
    RightHand,
    LeftUpperLeg,
    LeftLowerLeg,
    LeftFoot,
    LeftToes,
    RightUpperLeg,
    RightLowerLeg,
    RightFoot,
    RightToes,
}

pub const JOINT_NAMES: [&str; JOINT_COUNT] = [
    "Hips",
    "Spine",
    "Chest",
    "Neck",
    "Head",
    "LeftShoulder",
    "LeftUpperArm",
    "LeftLowerArm",
    "LeftHand",
    "RightShoulder",
    "RightUpperArm",
    "RightLowerArm",
    "RightHand",
    "LeftUpperLeg",
    "LeftLowerLeg",
    "LeftFoot",
    "LeftToes",
    "RightUpperLeg",
    "RightLowerLeg",
    "RightFoot",
    "RightToes",
];

/// Parent of each joint; `None` for the root (Hips). Parents precede children.
pub const PARENTS: [Option<usize>; JOINT_COUNT] = [
    None,
    Some(0),
    Some(1),
    Some(2),
    Some(3),
    Some(2),
    Some(5),
    Some(6),
    Some(7),
    Some(2),
    Some(9),
    Some(10),
    Some(11),
    Some(0),
    Some(13),
    Some(14),
    Some(15),
    Some(0),
    Some(17),
    Some(18),
    Some(19),
];

/// The body parts the generator's encoder splits a pose into (paper §C).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyPart {
    Head,
    Arms,
    Torso,
    Legs,
}

impl Joint {
    pub const ALL: [Joint; JOINT_COUNT] = {
        use Joint::*;
        [
            Hips, Spine, Chest, Neck, Head, LeftShoulder, LeftUpperArm, LeftLowerArm, LeftHand,
            RightShoulder, RightUpperArm, RightLowerArm, RightHand, LeftUpperLeg, LeftLowerLeg,
            LeftFoot, LeftToes, RightUpperLeg, RightLowerLeg, RightFoot, RightToes,
        ]
    };

    pub const fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        JOINT_NAMES[self.index()]
    }

    pub fn from_name(name: &str) -> Option<Joint> {
        JOINT_NAMES.iter().position(|n| *n == name).map(|i| Joint::ALL[i])
    }

    pub fn body_part(self) -> BodyPart {
        use Joint::*;
        match self {
            Neck | Head => BodyPart::Head,
            Hips | Spine | Chest => BodyPart::Torso,
            LeftShoulder | LeftUpperArm | LeftLowerArm | LeftHand | RightShoulder
            | RightUpperArm | RightLowerArm | RightHand => BodyPart::Arms,
            _ => BodyPart::Legs,
        }
    }
}

/// Offset of each joint from its parent in the rest pose (T-pose facing +Z,
/// metres, a 1.75 m adult). Index 0 is the hips' position above the ground.
pub const REST_OFFSETS: [Vec3; JOINT_COUNT] = [
    Vec3::new(0.0, 0.97, 0.0),
    Vec3::new(0.0, 0.10, 0.0),
    Vec3::new(0.0, 0.15, 0.0),
    Vec3::new(0.0, 0.22, 0.0),
    Vec3::new(0.0, 0.10, 0.0),
    Vec3::new(-0.04, 0.17, 0.0),
    Vec3::new(-0.14, 0.0, 0.0),
    Vec3::new(-0.28, 0.0, 0.0),
    Vec3::new(-0.25, 0.0, 0.0),
    Vec3::new(0.04, 0.17, 0.0),
    Vec3::new(0.14, 0.0, 0.0),
    Vec3::new(0.28, 0.0, 0.0),
    Vec3::new(0.25, 0.0, 0.0),
    Vec3::new(-0.09, -0.06, 0.0),
    Vec3::new(0.0, -0.42, 0.0),
    Vec3::new(0.0, -0.41, 0.0),
    Vec3::new(0.0, -0.06, 0.13),
    Vec3::new(0.09, -0.06, 0.0),
    Vec3::new(0.0, -0.42, 0.0),
    Vec3::new(0.0, -0.41, 0.0),
    Vec3::new(0.0, -0.06, 0.13),
];

/// World positions and rotations of every joint from a root placement and
/// local (parent-relative) rotations; `scale` stretches the bones uniformly.
pub fn forward_kinematics(
    root_position: Vec3,
    root_rotation: Quat,
    local_rotations: &[Quat; JOINT_COUNT],
    scale: f32,
) -> ([Vec3; JOINT_COUNT], [Quat; JOINT_COUNT]) {
    let mut positions = [Vec3::ZERO; JOINT_COUNT];
    let mut rotations = [Quat::IDENTITY; JOINT_COUNT];
    positions[0] = root_position;
    rotations[0] = root_rotation * local_rotations[0];
    for j in 1..JOINT_COUNT {
        let p = PARENTS[j].expect("only the root has no parent");
        positions[j] = positions[p] + rotations[p] * (REST_OFFSETS[j] * scale);
        rotations[j] = rotations[p] * local_rotations[j];
    }
    (positions, rotations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parents_precede_children_and_names_round_trip() {
        for (j, parent) in PARENTS.iter().enumerate() {
            if let Some(p) = parent {
                assert!(*p < j);
            }
            assert_eq!(Joint::from_name(JOINT_NAMES[j]).unwrap().index(), j);
        }
    }

    #[test]
    fn body_parts_match_the_conventions() {
        let count = |part| Joint::ALL.iter().filter(|j| j.body_part() == part).count();
        assert_eq!(count(BodyPart::Head), 2);
        assert_eq!(count(BodyPart::Arms), 8);
        assert_eq!(count(BodyPart::Torso), 3);
        assert_eq!(count(BodyPart::Legs), 8);
    }

    #[test]
    fn rest_pose_stands_on_the_ground() {
        let (p, _) = forward_kinematics(REST_OFFSETS[0], Quat::IDENTITY, &[Quat::IDENTITY; 21], 1.0);
        assert!((p[Joint::LeftToes.index()].y - 0.02).abs() < 1e-5);
        assert!(p[Joint::LeftHand.index()].x < -0.6, "left is -X");
        assert!(p[Joint::Head.index()].y > 1.5);
    }
}
