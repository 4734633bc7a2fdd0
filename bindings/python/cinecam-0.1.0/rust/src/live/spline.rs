//! The interpolant between camera keys at a fixed rate: positions on a cubic
//! Hermite spline, rotations on a cubic Bézier of unit quaternions built from
//! slerps (Shoemake's De Casteljau construction), so the rotation never takes
//! the long way round the ±180° seam the way an Euler lerp does. Both are C1:
//! each key has one velocity, shared by the segments on either side of it.
//!
//! Velocities are finite differences of the keys, either centred (uniform
//! Catmull-Rom, for whole trajectories) or looking only backwards (second-order
//! backward differences, for a live stream, which cannot see the next key).
//! Arithmetic is in f64 so the only rounding in a sampled camera is its final
//! conversion to f32.

use glam::{DQuat, DVec3, EulerRot};

use crate::placement::Placement;

/// One camera key, in the forms the interpolation needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key {
    pub position: DVec3,
    /// Unit rotation, on the same hemisphere as the previous key's.
    pub rotation: DQuat,
    /// The key's own (continuous) yaw, pitch and roll: they pick the 360° branch of the
    /// angles a sample reports, so yaw stays continuous like the keys'.
    pub angles: DVec3,
}

impl Key {
    pub fn new(camera: &Placement, previous: Option<&Key>) -> Key {
        let angles = DVec3::new(camera.yaw as f64, camera.pitch as f64, camera.roll as f64);
        let mut rotation = rotation_of(camera);
        if previous.is_some_and(|p| p.rotation.dot(rotation) < 0.0) {
            rotation = -rotation;
        }
        Key { position: camera.position.as_dvec3(), rotation, angles }
    }
}

/// Which finite difference gives each key its velocity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tangents {
    /// (k[i+1] − k[i−1]) / 2, one-sided at the ends: uniform Catmull-Rom.
    CatmullRom,
    /// (3k[i] − 4k[i−1] + k[i−2]) / 2, first-order with one key behind, zero at the first:
    /// needs no key after i, so a stream can draw segment i−1..i as soon as key i exists.
    Causal,
}

/// The rotation vector taking `from` to `to`, in `from`'s frame, along the shorter arc.
fn log_between(from: DQuat, to: DQuat) -> DVec3 {
    let d = from.inverse() * to;
    let d = if d.w < 0.0 { -d } else { d };
    d.to_scaled_axis()
}

/// Position and rotation velocity of key `i`, per key interval (rotation in the key's frame).
fn velocity(keys: &[Key], i: usize, tangents: Tangents) -> (DVec3, DVec3) {
    let k = &keys[i];
    let back = |j: usize| (k.position - keys[j].position, -log_between(k.rotation, keys[j].rotation));
    match tangents {
        Tangents::CatmullRom => {
            let (lo, hi) = (i.saturating_sub(1), (i + 1).min(keys.len() - 1));
            if lo == hi {
                return (DVec3::ZERO, DVec3::ZERO);
            }
            let span = (hi - lo) as f64;
            let dp = (keys[hi].position - keys[lo].position) / span;
            let dr = (log_between(k.rotation, keys[hi].rotation) - log_between(k.rotation, keys[lo].rotation)) / span;
            (dp, dr)
        }
        Tangents::Causal => match i {
            0 => (DVec3::ZERO, DVec3::ZERO),
            1 => back(0),
            _ => {
                // With d_j = k[i] − k[i−j]: (3k[i] − 4k[i−1] + k[i−2]) / 2 = 2·d_1 − d_2 / 2.
                let (p1, r1) = back(i - 1);
                let (p2, r2) = back(i - 2);
                (2.0 * p1 - 0.5 * p2, 2.0 * r1 - 0.5 * r2)
            }
        },
    }
}

/// The camera a fraction `s` ∈ [0, 1] of the way from key `i` to key `i + 1`.
pub fn evaluate(keys: &[Key], i: usize, s: f64, tangents: Tangents) -> Placement {
    let (a, b) = (&keys[i], &keys[i + 1]);
    let (va, wa) = velocity(keys, i, tangents);
    let (vb, wb) = velocity(keys, i + 1, tangents);
    let (s2, s3) = (s * s, s * s * s);
    let position = a.position * (2.0 * s3 - 3.0 * s2 + 1.0)
        + va * (s3 - 2.0 * s2 + s)
        + b.position * (-2.0 * s3 + 3.0 * s2)
        + vb * (s3 - s2);
    // Bézier control rotations a·exp(ω_a/3) and b·exp(−ω_b/3) give the end velocities ω_a, ω_b.
    let ca = a.rotation * DQuat::from_scaled_axis(wa / 3.0);
    let cb = b.rotation * DQuat::from_scaled_axis(-wb / 3.0);
    let (r01, r12, r23) = (a.rotation.slerp(ca, s), ca.slerp(cb, s), cb.slerp(b.rotation, s));
    let rotation = r01.slerp(r12, s).slerp(r12.slerp(r23, s), s);
    let hint = a.angles.lerp(b.angles, s);
    placement(position, rotation, hint)
}

/// The camera at key `i` exactly (as the interpolant gives it, through the quaternion).
pub fn at_key(key: &Key) -> Placement {
    placement(key.position, key.rotation, key.angles)
}

/// The angle of the rotation taking `a` to `b`, radians (accurate near zero).
pub fn rotation_angle(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

/// A placement's rotation in f64.
pub fn rotation_of(p: &Placement) -> DQuat {
    DQuat::from_euler(EulerRot::YXZ, (p.yaw as f64).to_radians(), (p.pitch as f64).to_radians(), (p.roll as f64).to_radians())
}

/// Nearest value to `hint` of `angle + k·360°`.
fn near(angle: f64, hint: f64) -> f64 {
    angle + 360.0 * ((hint - angle) / 360.0).round()
}

fn placement(position: DVec3, rotation: DQuat, hint: DVec3) -> Placement {
    let (yaw, pitch, roll) = rotation.normalize().to_euler(EulerRot::YXZ);
    Placement::new(
        position.as_vec3(),
        near(yaw.to_degrees(), hint.x) as f32,
        pitch.to_degrees() as f32,
        near(roll.to_degrees(), hint.z) as f32,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn keys(cameras: &[Placement]) -> Vec<Key> {
        let mut out: Vec<Key> = Vec::new();
        for c in cameras {
            let k = Key::new(c, out.last());
            out.push(k);
        }
        out
    }

    #[test]
    fn passes_through_the_keys_and_turns_the_short_way_across_the_seam() {
        let cams = [
            Placement::new(Vec3::ZERO, 170.0, 5.0, 0.0),
            Placement::new(Vec3::X, 178.0, 5.0, 0.0),
            Placement::new(Vec3::X * 2.0, 186.0, 5.0, 0.0),
            Placement::new(Vec3::X * 3.0, 194.0, 5.0, 0.0),
        ];
        let k = keys(&cams);
        for tangents in [Tangents::CatmullRom, Tangents::Causal] {
            for (i, cam) in cams.iter().enumerate().take(3) {
                let p = evaluate(&k, i, 0.0, tangents);
                assert!((p.yaw - cam.yaw).abs() < 1e-4 && (p.position - cam.position).length() < 1e-6);
            }
            // Halfway between 178° and 186° is 182° (reported continuous, not −178° or a lerp through 0°).
            let mid = evaluate(&k, 1, 0.5, tangents);
            assert!((mid.yaw - 182.0).abs() < 0.05, "{}", mid.yaw);
            assert!((mid.position.x - 1.5).abs() < 1e-4);
        }
    }

    #[test]
    fn velocity_is_continuous_across_a_key() {
        let cams: Vec<Placement> = (0..6)
            .map(|i| {
                let t = i as f32;
                Placement::new(Vec3::new(t.sin(), 0.3 * t * t, t), 20.0 * t.sin(), 3.0 * t, t.cos())
            })
            .collect();
        let k = keys(&cams);
        for tangents in [Tangents::CatmullRom, Tangents::Causal] {
            let e = 1e-4;
            let before = evaluate(&k, 1, 1.0 - e, tangents);
            let at = evaluate(&k, 2, 0.0, tangents);
            let after = evaluate(&k, 2, e, tangents);
            let v_in = (at.position - before.position) / e as f32;
            let v_out = (after.position - at.position) / e as f32;
            assert!((v_in - v_out).length() < 1e-2 * v_in.length().max(1.0), "{v_in} vs {v_out}");
            let w_in = (at.yaw - before.yaw) / e as f32;
            let w_out = (after.yaw - at.yaw) / e as f32;
            assert!((w_in - w_out).abs() < 1e-2 * w_in.abs().max(1.0), "{w_in} vs {w_out}");
        }
    }
}
