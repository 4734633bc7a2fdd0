//! 6-DoF placements `[x, y, z, yaw, pitch, roll]` in Unity's conventions:
//! left-handed, +Y up, +Z forward, metres, angles in degrees applied like
//! `Transform.eulerAngles` (`R = Ry(yaw)·Rx(pitch)·Rz(roll)`).

use glam::{EulerRot, Quat, Vec3};

use crate::error::{Result, require_finite};

#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Placement {
    pub position: Vec3,
    pub yaw: f32,
    pub pitch: f32,
    pub roll: f32,
}

const AXIS_NAMES: [&str; 6] = ["x", "y", "z", "yaw", "pitch", "roll"];

impl Placement {
    pub fn new(position: Vec3, yaw: f32, pitch: f32, roll: f32) -> Self {
        Placement { position, yaw, pitch, roll }
    }

    pub fn from_array(a: [f32; 6]) -> Self {
        Placement::new(Vec3::new(a[0], a[1], a[2]), a[3], a[4], a[5])
    }

    /// Like [`Placement::from_array`] but refuses NaN/Inf, naming `place[axis]`.
    pub fn from_slice_checked(a: &[f32], place: &dyn Fn() -> String) -> Result<Self> {
        debug_assert_eq!(a.len(), 6);
        for (i, v) in a.iter().enumerate() {
            require_finite(*v, || format!("{}[{i}] ({})", place(), AXIS_NAMES[i]))?;
        }
        Ok(Placement::from_array([a[0], a[1], a[2], a[3], a[4], a[5]]))
    }

    pub fn to_array(&self) -> [f32; 6] {
        [self.position.x, self.position.y, self.position.z, self.yaw, self.pitch, self.roll]
    }

    pub fn rotation(&self) -> Quat {
        Quat::from_euler(
            EulerRot::YXZ,
            self.yaw.to_radians(),
            self.pitch.to_radians(),
            self.roll.to_radians(),
        )
    }

    /// The placement of a rotation; angles come back in (-180°, 180°], pitch in [-90°, 90°].
    pub fn from_position_rotation(position: Vec3, rotation: Quat) -> Self {
        let (y, p, r) = rotation.normalize().to_euler(EulerRot::YXZ);
        Placement::new(position, y.to_degrees(), p.to_degrees(), r.to_degrees())
    }

    /// A placement at `position` looking at `target` (no roll); +Y stays up.
    pub fn looking_at(position: Vec3, target: Vec3) -> Self {
        let d = target - position;
        let yaw = d.x.atan2(d.z).to_degrees();
        let pitch = (-d.y).atan2((d.x * d.x + d.z * d.z).sqrt()).to_degrees();
        Placement::new(position, yaw, pitch, 0.0)
    }

    pub fn forward(&self) -> Vec3 {
        self.rotation() * Vec3::Z
    }
}

/// Wraps an angle in degrees into (-180°, 180°].
pub fn wrap_degrees(a: f32) -> f32 {
    let w = (a + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 { 180.0 } else { w }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-5
    }

    #[test]
    fn unity_euler_directions() {
        // Positive yaw turns +Z towards +X (clockwise seen from above in a left-handed world).
        assert!(close(Placement::new(Vec3::ZERO, 90.0, 0.0, 0.0).forward(), Vec3::X));
        // Positive pitch looks down, as in Unity.
        assert!(close(Placement::new(Vec3::ZERO, 0.0, 90.0, 0.0).forward(), -Vec3::Y));
        // Roll is applied first: it spins about the camera's own forward axis.
        let q = Placement::new(Vec3::ZERO, 90.0, 0.0, 90.0).rotation();
        assert!(close(q * Vec3::X, Vec3::Y), "roll 90° takes local right to up");
    }

    #[test]
    fn euler_round_trip() {
        let p = Placement::new(Vec3::new(1.0, 2.0, 3.0), -120.0, 35.0, 10.0);
        let q = Placement::from_position_rotation(p.position, p.rotation());
        for (a, b) in p.to_array().iter().zip(q.to_array()) {
            assert!((a - b).abs() < 1e-3, "{a} vs {b}");
        }
    }

    #[test]
    fn looking_at_points_forward_at_the_target() {
        let p = Placement::looking_at(Vec3::new(3.0, 2.0, -4.0), Vec3::new(0.0, 1.0, 0.0));
        let d = (Vec3::new(0.0, 1.0, 0.0) - p.position).normalize();
        assert!(close(p.forward(), d));
    }

    #[test]
    fn wrapping() {
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-180.0), 180.0);
        assert_eq!(wrap_degrees(540.0), 180.0);
    }
}
