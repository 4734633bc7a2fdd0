//! Forward kinematics of a BVH hierarchy, and the change of frame from the
//! file (right-handed, +Y up, arbitrary unit) to cinecam (left-handed, +Y up,
//! +Z forward, metres).

use glam::{Quat, Vec3};

use super::parse::{Bvh, Channel};

/// Right-handed → left-handed by mirroring X: a character facing +Z in the
/// file (left hand at +X) faces +Z in cinecam (left hand at -X), and a walk
/// towards +Z stays a walk towards +Z.
pub fn mirror_point(p: Vec3) -> Vec3 {
    Vec3::new(-p.x, p.y, p.z)
}

/// The same mirror applied to a rotation: `M·R·M` with `M = diag(-1, 1, 1)`.
pub fn mirror_rotation(q: Quat) -> Quat {
    Quat::from_xyzw(q.x, -q.y, -q.z, q.w)
}

/// A joint's local rotation from its channels, composed in the listed order
/// (`Zrotation Xrotation Yrotation` means `Rz·Rx·Ry`), angles in degrees.
fn local_rotation(channels: &[Channel], values: &[f32]) -> Quat {
    let mut q = Quat::IDENTITY;
    for (c, v) in channels.iter().zip(values) {
        let (s, co) = (v.to_radians() * 0.5).sin_cos();
        let r = match c {
            Channel::Xrotation => Quat::from_xyzw(s, 0.0, 0.0, co),
            Channel::Yrotation => Quat::from_xyzw(0.0, s, 0.0, co),
            Channel::Zrotation => Quat::from_xyzw(0.0, 0.0, s, co),
            _ => continue,
        };
        q *= r;
    }
    q
}

/// Computes world positions and rotations (file frame and units) of the
/// joints flagged in `needed`, which must be closed under "parent of".
pub struct Kinematics<'a> {
    bvh: &'a Bvh,
    needed: Vec<bool>,
    /// Turns the file's world into a +Y-up one (identity for +Y-up files), applied at the roots.
    up: Quat,
    pub positions: Vec<Vec3>,
    pub rotations: Vec<Quat>,
}

impl<'a> Kinematics<'a> {
    /// `targets` are the joints whose placement is wanted; their ancestors are added. `up`
    /// turns the file's world into a +Y-up one (see `orient`).
    pub fn new(bvh: &'a Bvh, targets: &[usize], up: Quat) -> Self {
        let n = bvh.joints.len();
        let mut needed = vec![false; n];
        for &t in targets {
            let mut j = Some(t);
            while let Some(i) = j {
                if needed[i] {
                    break;
                }
                needed[i] = true;
                j = bvh.joints[i].parent;
            }
        }
        Kinematics { bvh, needed, up, positions: vec![Vec3::ZERO; n], rotations: vec![Quat::IDENTITY; n] }
    }

    /// The rest pose: offsets only, no rotation.
    pub fn rest(&mut self) {
        self.solve(None);
    }

    /// The pose of frame `t`. Position channels replace the matching OFFSET
    /// component (so a root's channels are its absolute position).
    pub fn frame(&mut self, t: usize) {
        self.solve(Some(t));
    }

    fn solve(&mut self, t: Option<usize>) {
        let values = t.map(|t| self.bvh.frame(t));
        for (i, joint) in self.bvh.joints.iter().enumerate() {
            if !self.needed[i] {
                continue;
            }
            let mut offset = joint.offset;
            let mut local = Quat::IDENTITY;
            if let Some(values) = values {
                let v = &values[joint.first_channel..joint.first_channel + joint.channels.len()];
                for (c, x) in joint.channels.iter().zip(v) {
                    if !c.is_rotation() {
                        offset[c.axis()] = *x;
                    }
                }
                local = local_rotation(&joint.channels, v);
            }
            match joint.parent {
                Some(p) => {
                    self.positions[i] = self.positions[p] + self.rotations[p] * offset;
                    self.rotations[i] = (self.rotations[p] * local).normalize();
                }
                None => {
                    self.positions[i] = self.up * offset;
                    self.rotations[i] = (self.up * local).normalize();
                }
            }
        }
    }
}

/// Units a BVH file is likely written in, as metres per unit.
const UNITS: [(&str, f32); 5] = [
    ("m", 1.0),
    ("cm", 0.01),
    ("mm", 0.001),
    ("inch", 0.0254),
    // CMU ASF "length 0.45" units, as amc2bvh writes them: 1/0.45 inch.
    ("cmu-asf", 0.0254 / 0.45),
];

/// Hip-to-ankle length of an adult, the yardstick for guessing the unit.
const TYPICAL_LEG_M: f32 = 0.82;

/// The unit whose scale makes `leg_length` (hip to ankle, file units) closest
/// to an adult's leg, on a log scale.
pub fn detect_unit(leg_length: f32) -> (&'static str, f32) {
    let cost = |s: f32| (leg_length * s / TYPICAL_LEG_M).ln().abs();
    UNITS
        .iter()
        .copied()
        .min_by(|a, b| cost(a.1).total_cmp(&cost(b.1)))
        .unwrap_or(UNITS[1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bvh::parse::parse_bvh;

    #[test]
    fn channel_order_is_respected() {
        // Zrotation 90 then Xrotation 90, as matrices Rz·Rx.
        let q = local_rotation(&[Channel::Zrotation, Channel::Xrotation], &[90.0, 90.0]);
        let expected = Quat::from_rotation_z(90f32.to_radians()) * Quat::from_rotation_x(90f32.to_radians());
        assert!(q.abs_diff_eq(expected, 1e-6));
        let p = local_rotation(&[Channel::Xrotation, Channel::Zrotation], &[90.0, 90.0]);
        assert!(!p.abs_diff_eq(expected, 1e-3));
    }

    #[test]
    fn mirror_is_a_conjugation() {
        let q = Quat::from_euler(glam::EulerRot::XYZ, 0.3, -0.7, 1.1);
        let v = Vec3::new(0.2, -0.5, 0.9);
        let lhs = mirror_point(q * v);
        let rhs = mirror_rotation(q) * mirror_point(v);
        assert!((lhs - rhs).length() < 1e-6);
    }

    #[test]
    fn units_are_detected_from_the_leg() {
        assert_eq!(detect_unit(80.0).0, "cm");
        assert_eq!(detect_unit(0.9).0, "m");
        assert_eq!(detect_unit(14.8).0, "cmu-asf");
        assert_eq!(detect_unit(33.0).0, "inch");
        assert_eq!(detect_unit(850.0).0, "mm");
    }

    #[test]
    fn forward_kinematics_of_a_chain() {
        let text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\nJOINT b\n{\nOFFSET 0 0 10\nCHANNELS 3 Yrotation Xrotation Zrotation\nEnd Site\n{\nOFFSET 0 0 5\n}\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 90 0 0 0 90 0\n";
        let bvh = parse_bvh(text.as_bytes()).unwrap();
        let mut k = Kinematics::new(&bvh, &[1], glam::Quat::IDENTITY);
        k.frame(0);
        // Root yaw 90° about +Y (right-handed) takes +Z to +X.
        assert!((k.positions[1] - Vec3::new(11.0, 2.0, 3.0)).length() < 1e-4, "{}", k.positions[1]);
        k.rest();
        assert!((k.positions[1] - Vec3::new(0.0, 0.0, 10.0)).length() < 1e-6);
    }
}
