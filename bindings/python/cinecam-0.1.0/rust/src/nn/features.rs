//! Network inputs exactly as docs/MODELS.md defines them (the contract with
//! training/cinecam_train/features.py): the canonical frame of a shot, the
//! wrap-free rot6 encoding, G's per-frame features and ψ's tokens.

use glam::{Mat3, Quat, Vec3};

use crate::composition::{self, CompositionParams, LineAxis, Stance};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::projection::Camera;
use crate::kernels::{Isa, trig};
use crate::skeleton::{JOINT_COUNT, Joint};

/// Features per joint in G's inputs: position (3) and rot6 (6).
pub const JOINT_FEATURES: usize = 9;
pub const POSE_FEATURES: usize = JOINT_COUNT * JOINT_FEATURES;
pub const CAMERA_FEATURES: usize = 9;
pub const TOKEN_FEATURES: usize = 8;
pub const PSI_GLOBAL_FEATURES: usize = 10;

/// The first two columns of the rotation matrix: continuous, so 360° wraps vanish.
pub fn rot6(q: Quat) -> [f32; 6] {
    let m = Mat3::from_quat(q);
    [m.x_axis.x, m.x_axis.y, m.x_axis.z, m.y_axis.x, m.y_axis.y, m.y_axis.z]
}

/// The actor's start position on the ground and heading: shots are learned
/// in this frame so they do not depend on where the scene was staged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanonicalFrame {
    pub origin: Vec3,
    pub heading_deg: f32,
    to_canonical: Quat,
}

impl CanonicalFrame {
    pub fn of(first: &Pose) -> Self {
        let hips = first.position(Joint::Hips);
        let f = first.facing();
        let heading_deg = f.x.atan2(f.z).to_degrees();
        CanonicalFrame { origin: Vec3::new(hips.x, 0.0, hips.z), heading_deg, to_canonical: Quat::from_rotation_y(-heading_deg.to_radians()) }
    }

    pub fn point(&self, p: Vec3) -> Vec3 {
        self.to_canonical * (p - self.origin)
    }

    pub fn rotation(&self, q: Quat) -> Quat {
        self.to_canonical * q
    }

    pub fn point_to_world(&self, p: Vec3) -> Vec3 {
        self.to_canonical.inverse() * p + self.origin
    }

    /// A world placement as `[x', y', z', yaw − h, pitch, roll]`.
    pub fn placement(&self, c: &Placement) -> [f32; 6] {
        let p = self.point(c.position);
        [p.x, p.y, p.z, c.yaw - self.heading_deg, c.pitch, c.roll]
    }

    pub fn placement_to_world(&self, c: &[f32; 6]) -> Placement {
        Placement::new(self.point_to_world(Vec3::new(c[0], c[1], c[2])), c[3] + self.heading_deg, c[4], c[5])
    }
}

/// Placements' canonical positions and rot6, computed in f64: G's velocity
/// input differences consecutive frames and scales by the frame rate, which
/// would amplify f32 rounding past the 1e-5 parity budget. The canonical
/// rotation is Ry(−h)·Ry(yaw)·Rx(pitch)·Rz(roll) = Ry(yaw − h)·Rx(pitch)·Rz(roll),
/// whose first two columns are written out in closed form; the sines and
/// cosines of all placements are taken in one vectorised pass.
fn placements_features(frame: &CanonicalFrame, placements: &[Placement], out: &mut [f64]) {
    const N: usize = JOINT_COUNT;
    debug_assert!(placements.len() <= N && out.len() == placements.len() * JOINT_FEATURES);
    let n = placements.len();
    let mut angles = [0.0f64; 3 * N];
    for (k, p) in placements.iter().enumerate() {
        angles[3 * k] = (p.yaw as f64 - frame.heading_deg as f64).to_radians();
        angles[3 * k + 1] = (p.pitch as f64).to_radians();
        angles[3 * k + 2] = (p.roll as f64).to_radians();
    }
    let (mut sin, mut cos) = ([0.0f64; 3 * N], [0.0f64; 3 * N]);
    trig::sin_cos(Isa::active(), &angles[..3 * n], &mut sin[..3 * n], &mut cos[..3 * n]);
    let (sh, ch) = (-(frame.heading_deg as f64).to_radians()).sin_cos();
    for (k, (p, o)) in placements.iter().zip(out.chunks_exact_mut(JOINT_FEATURES)).enumerate() {
        let d = [(p.position.x - frame.origin.x) as f64, (p.position.y - frame.origin.y) as f64, (p.position.z - frame.origin.z) as f64];
        let (sa, ca, sb, cb, sc, cc) = (sin[3 * k], cos[3 * k], sin[3 * k + 1], cos[3 * k + 1], sin[3 * k + 2], cos[3 * k + 2]);
        o.copy_from_slice(&[
            ch * d[0] + sh * d[2],
            d[1],
            -sh * d[0] + ch * d[2],
            ca * cc + sa * sb * sc,
            cb * sc,
            -sa * cc + ca * sb * sc,
            -ca * sc + sa * sb * cc,
            cb * cc,
            sa * sc + ca * sb * cc,
        ]);
    }
}

/// G's normalised per-frame pose inputs from M_t (and M_{t−1}): velocity (f64, then
/// /v_std), |velocity| and (M − mean)/std. Every path computes the same bits (IEEE
/// division, no FMA contraction), so the features do not depend on the CPU.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn normalise_pose_lanes(m: &[f64], previous: Option<&[f64]>, fps: f64, m_mean: &[f32], m_std: &[f32], v_std: &[f32], velocity: &mut [f32], speed: &mut [f32], pose: &mut [f32]) {
    let n = m.len();
    let (m_mean, m_std, v_std, velocity, speed, pose) = (&m_mean[..n], &m_std[..n], &v_std[..n], &mut velocity[..n], &mut speed[..n], &mut pose[..n]);
    match previous {
        Some(p) => {
            let p = &p[..n];
            for i in 0..n {
                velocity[i] = ((m[i] - p[i]) * fps / v_std[i] as f64) as f32;
            }
        }
        None => velocity.fill(0.0),
    }
    for i in 0..n {
        speed[i] = velocity[i].abs();
        pose[i] = (m[i] as f32 - m_mean[i]) / m_std[i];
    }
}

crate::kernels::multiversion! {
    /// Writes `velocity`, `speed` = |velocity| and `pose` (all m.len() long) for G's inputs.
    #[allow(clippy::too_many_arguments)]
    pub fn normalise_pose(m: &[f64], previous: Option<&[f64]>, fps: f64, m_mean: &[f32], m_std: &[f32], v_std: &[f32], velocity: &mut [f32], speed: &mut [f32], pose: &mut [f32]) {
        scalar: normalise_pose_lanes, simd: normalise_pose_lanes,
    }
}

/// `M_t`: each joint's canonical position and rot6 (f64, see `placements_features`).
pub fn pose_features(frame: &CanonicalFrame, pose: &Pose, out: &mut [f64]) {
    placements_features(frame, &pose.joints, out);
}

/// `Cf`: the start camera's canonical position and rot6.
pub fn camera_features(frame: &CanonicalFrame, camera: &Placement) -> [f32; CAMERA_FEATURES] {
    let mut out = [0.0f64; CAMERA_FEATURES];
    placements_features(frame, std::slice::from_ref(camera), &mut out);
    out.map(|x| x as f32)
}

/// ψ's inputs: 21 actor tokens, 6 camera-axis tokens and the global features.
#[derive(Clone, Debug, PartialEq)]
pub struct PsiInputs {
    pub actor: [[f32; TOKEN_FEATURES]; JOINT_COUNT],
    pub camera: [[f32; TOKEN_FEATURES]; 6],
    pub global: [f32; PSI_GLOBAL_FEATURES],
    pub frame: CanonicalFrame,
}

fn normalised(x: f32, size: f32) -> f32 {
    (2.0 * x / size - 1.0).clamp(-2.0, 2.0)
}

pub fn psi_inputs(pose: &Pose, camera: &Placement, intrinsics: &Intrinsics, params: &CompositionParams) -> PsiInputs {
    let cam = Camera::new(camera, intrinsics);
    let (w, h) = (intrinsics.width_px as f32, intrinsics.height_px as f32);
    let c = composition::evaluate(pose, camera, intrinsics, params);
    let weights = composition::body_weights(pose, params.body_sigma_m);
    let actor = std::array::from_fn(|j| {
        let p = cam.to_camera_space(pose.joints[j].position);
        let front = p.z > 0.0;
        // f_p puts points behind the camera at pixel (0, 0), so they read as (−1, −1) here.
        let (u, v) = (normalised(c.projected[j].uv.x, w), normalised(c.projected[j].uv.y, h));
        [p.x / 5.0, p.y / 5.0, p.z / 5.0, u, v, f32::from(c.visible[j]), weights[j], f32::from(front)]
    });
    let frame = CanonicalFrame::of(pose);
    let placed = frame.placement(camera);
    let camera_tokens = std::array::from_fn(|q| {
        let mut token = [0.0; TOKEN_FEATURES];
        if q < 3 {
            token[0] = placed[q] / 5.0;
        } else {
            let a = placed[q].to_radians();
            token[0] = a.sin();
            token[1] = a.cos();
        }
        token[2 + q] = 1.0;
        token
    });
    let ra = c.relative_angle_deg.to_radians();
    let distance = (camera.position - pose.position(Joint::Hips)).length().max(1e-3);
    let (s1, s2, cu, cv) = match c.body_centre {
        Some(b) => (c.lines[0].signed_distance(b) / w, c.lines[1].signed_distance(b) / w, normalised(b.x, w), normalised(b.y, h)),
        None => (0.0, 0.0, 0.0, 0.0),
    };
    let global = [
        intrinsics.focal_length_px() / w,
        distance.ln(),
        ra.sin(),
        ra.cos(),
        f32::from(c.stance == Stance::Standing),
        s1,
        s2,
        f32::from(c.lines[0].axis == LineAxis::U),
        cu,
        cv,
    ];
    PsiInputs { actor, camera: camera_tokens, global, frame }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poses::{PoseKind, PoseParams, build_pose};

    #[test]
    fn adding_360_degrees_changes_no_feature() {
        let mut params = PoseParams::neutral(PoseKind::Standing);
        params.heading_deg = 40.0;
        let pose = build_pose(&params);
        let frame = CanonicalFrame::of(&pose);
        let mut wrapped = pose;
        for j in wrapped.joints.iter_mut() {
            j.yaw += 360.0;
            j.roll -= 720.0;
        }
        let (mut a, mut b) = (vec![0.0; POSE_FEATURES], vec![0.0; POSE_FEATURES]);
        pose_features(&frame, &pose, &mut a);
        pose_features(&frame, &wrapped, &mut b);
        assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6));
        let cam = Placement::looking_at(Vec3::new(2.0, 1.5, 3.0), Vec3::Y);
        let cam_wrapped = Placement { yaw: cam.yaw + 360.0, pitch: cam.pitch - 360.0, ..cam };
        let (x, y) = (camera_features(&frame, &cam), camera_features(&frame, &cam_wrapped));
        assert!(x.iter().zip(&y).all(|(p, q)| (p - q).abs() < 1e-5));
        let i = Intrinsics::default();
        let (p, q) = (psi_inputs(&pose, &cam, &i, &Default::default()), psi_inputs(&pose, &cam_wrapped, &i, &Default::default()));
        for (s, t) in p.camera.iter().flatten().zip(q.camera.iter().flatten()) {
            assert!((s - t).abs() < 1e-5);
        }
    }

    #[test]
    fn canonical_frame_round_trips_and_faces_plus_z() {
        let mut params = PoseParams::neutral(PoseKind::Standing);
        params.heading_deg = -75.0;
        params.ground_position = [3.0, -2.0];
        let pose = build_pose(&params);
        let frame = CanonicalFrame::of(&pose);
        assert!((frame.heading_deg + 75.0).abs() < 1e-3);
        let ahead = pose.position(Joint::Hips) + pose.facing();
        let local = frame.point(ahead);
        assert!(local.x.abs() < 1e-5 && local.z > 0.99, "{local:?}");
        let c = Placement::new(Vec3::new(1.0, 1.5, 2.0), 30.0, 5.0, -2.0);
        let back = frame.placement_to_world(&frame.placement(&c));
        assert!((back.position - c.position).length() < 1e-5 && (back.yaw - c.yaw).abs() < 1e-4);
    }
}
