//! The paper's geometric augmentations of a whole shot (motion, start camera
//! and trajectory together): offsetting (a turn about the vertical axis plus a
//! floor translation) and mirror flipping (left ↔ right).
//!
//! Both are exact on cinecam's placements. A placement's rotation is
//! `R = Ry(yaw)·Rx(pitch)·Rz(roll)` (joints: relative to the T-pose), so
//! - turning the stage by θ about +Y gives `Ry(θ)·R`, i.e. yaw + θ, pitch and roll unchanged;
//! - mirroring X (`M = diag(-1, 1, 1)`) gives `M·R·M = Ry(-yaw)·Rx(pitch)·Rz(-roll)`,
//!   and because the rest skeleton is itself mirror-symmetric, a mirrored left
//!   joint is a valid right joint: joints swap sides and take `M·R·M`.

use glam::{Quat, Vec3};

use cinecam::placement::{Placement, wrap_degrees};
use cinecam::pose::Pose;
use cinecam::rng::Rng;
use cinecam::skeleton::{JOINT_COUNT, Joint};

/// A rigid change of the stage: turn by `yaw_deg` about the world's +Y axis
/// (through the origin), then move by `translation` along the floor (y stays, so
/// the floor stays at 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Offset {
    pub yaw_deg: f32,
    pub translation: Vec3,
}

impl Offset {
    /// Any heading, and up to ±3 m on each floor axis.
    pub fn random(rng: &mut Rng) -> Offset {
        Offset { yaw_deg: rng.range(-180.0, 180.0), translation: Vec3::new(rng.range(-3.0, 3.0), 0.0, rng.range(-3.0, 3.0)) }
    }

    pub fn point(&self, p: Vec3) -> Vec3 {
        Quat::from_rotation_y(self.yaw_deg.to_radians()) * p + self.translation
    }

    /// A camera keeps its unwrapped yaw continuous (a trajectory's angles are unwrapped).
    pub fn camera(&self, c: &Placement) -> Placement {
        Placement { position: self.point(c.position), yaw: c.yaw + self.yaw_deg, ..*c }
    }

    /// Joint yaws stay in (-180°, 180°], as poses store them.
    pub fn pose(&self, pose: &Pose) -> Pose {
        Pose { joints: pose.joints.map(|j| Placement { position: self.point(j.position), yaw: wrap_degrees(j.yaw + self.yaw_deg), ..j }) }
    }
}

/// The joint each joint becomes in the mirror image (Left* ↔ Right*).
pub const MIRRORED_JOINT: [usize; JOINT_COUNT] = {
    use Joint::*;
    let mut m = [0; JOINT_COUNT];
    let mut j = 0;
    while j < JOINT_COUNT {
        m[j] = j;
        j += 1;
    }
    let pairs = [
        (LeftShoulder, RightShoulder),
        (LeftUpperArm, RightUpperArm),
        (LeftLowerArm, RightLowerArm),
        (LeftHand, RightHand),
        (LeftUpperLeg, RightUpperLeg),
        (LeftLowerLeg, RightLowerLeg),
        (LeftFoot, RightFoot),
        (LeftToes, RightToes),
    ];
    let mut k = 0;
    while k < pairs.len() {
        m[pairs[k].0 as usize] = pairs[k].1 as usize;
        m[pairs[k].1 as usize] = pairs[k].0 as usize;
        k += 1;
    }
    m
};

/// Mirrors a placement across the YZ plane: x, yaw and roll change sign.
/// Pure negation, so mirroring twice gives back the same bits.
pub fn mirror_placement(p: &Placement) -> Placement {
    Placement::new(Vec3::new(-p.position.x, p.position.y, p.position.z), -p.yaw, p.pitch, -p.roll)
}

/// The mirror-image actor: every joint mirrored and Left/Right swapped, so a
/// right-hand wave becomes a left-hand wave.
pub fn mirror_pose(pose: &Pose) -> Pose {
    Pose { joints: std::array::from_fn(|j| mirror_placement(&pose.joints[MIRRORED_JOINT[j]])) }
}
