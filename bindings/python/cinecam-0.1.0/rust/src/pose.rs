//! An actor pose: the world placement of each of the 21 joints, and motion as
//! a sequence of poses. Flat layouts (`T × 21 × 6` floats) are what the C ABI,
//! the scene files and the networks exchange.

use glam::{Quat, Vec3};

use crate::error::{Error, Result};
use crate::placement::Placement;
use crate::skeleton::{JOINT_COUNT, JOINT_NAMES, Joint};

/// Floats per pose in the flat layout.
pub const POSE_FLOATS: usize = JOINT_COUNT * 6;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub joints: [Placement; JOINT_COUNT],
}

impl Pose {
    pub fn from_world(positions: &[Vec3; JOINT_COUNT], rotations: &[Quat; JOINT_COUNT]) -> Self {
        Pose {
            joints: std::array::from_fn(|j| Placement::from_position_rotation(positions[j], rotations[j])),
        }
    }

    pub fn position(&self, joint: Joint) -> Vec3 {
        self.joints[joint.index()].position
    }

    pub fn positions(&self) -> [Vec3; JOINT_COUNT] {
        std::array::from_fn(|j| self.joints[j].position)
    }

    /// Reads 126 floats, refusing NaN/Inf with the joint's index and name in the message.
    pub fn from_flat(values: &[f32], place: &str) -> Result<Pose> {
        Pose::from_flat_at(values, &|| place.to_string())
    }

    /// As [`Pose::from_flat`], naming the place only when a value is refused (no allocation).
    pub fn from_flat_at(values: &[f32], place: &dyn Fn() -> String) -> Result<Pose> {
        if values.len() != POSE_FLOATS {
            return Err(Error::length(format!(
                "{}: expected {POSE_FLOATS} floats (21 joints x 6), got {}",
                place(),
                values.len()
            )));
        }
        let mut joints = [Placement::default(); JOINT_COUNT];
        for (j, chunk) in values.chunks_exact(6).enumerate() {
            joints[j] = Placement::from_slice_checked(chunk, &|| format!("{}[{j}] ({})", place(), JOINT_NAMES[j]))?;
        }
        Ok(Pose { joints })
    }

    pub fn write_flat(&self, out: &mut [f32]) {
        for (j, chunk) in out.chunks_exact_mut(6).enumerate().take(JOINT_COUNT) {
            chunk.copy_from_slice(&self.joints[j].to_array());
        }
    }

    pub fn to_flat(&self) -> Vec<f32> {
        let mut v = vec![0.0; POSE_FLOATS];
        self.write_flat(&mut v);
        v
    }

    /// Head height minus hips height (`hpd`), which tells standing from lying.
    pub fn head_pelvis_height(&self) -> f32 {
        self.position(Joint::Head).y - self.position(Joint::Hips).y
    }

    /// The direction the actor faces, on the ground plane: perpendicular to the
    /// hip line. Taken from the hips rather than the head so a turned head does
    /// not change the shot side, and so a lying actor's facing runs along the body.
    pub fn facing(&self) -> Vec3 {
        let right = self.position(Joint::RightUpperLeg) - self.position(Joint::LeftUpperLeg);
        // In a left-handed +Y-up world, forward = right × up (as +X × +Y = +Z).
        let f = right.cross(Vec3::Y);
        let f = Vec3::new(f.x, 0.0, f.z);
        if f.length_squared() > 1e-10 { f.normalize() } else { Vec3::Z }
    }
}

/// Reads `T × 126` floats into poses, naming the frame of any bad value.
pub fn motion_from_flat(values: &[f32], place: &str) -> Result<Vec<Pose>> {
    let mut motion = Vec::new();
    motion_into(values, place, &mut motion)?;
    Ok(motion)
}

/// As [`motion_from_flat`] into `motion` (cleared first), reusing its storage.
pub fn motion_into(values: &[f32], place: &str, motion: &mut Vec<Pose>) -> Result<()> {
    if values.is_empty() || !values.len().is_multiple_of(POSE_FLOATS) {
        return Err(Error::length(format!(
            "{place}: expected T x {POSE_FLOATS} floats with T >= 1, got {}",
            values.len()
        )));
    }
    motion.clear();
    for (t, c) in values.chunks_exact(POSE_FLOATS).enumerate() {
        motion.push(Pose::from_flat_at(c, &|| format!("{place}[{t}]"))?);
    }
    Ok(())
}
