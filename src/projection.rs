//! The camera projection f_p (paper, Supplementary "Camera projection"):
//! world → camera → sensor → pixel, with Unity's `Camera.WorldToScreenPoint`
//! conventions except that v grows downward from the top-left corner.

use glam::{EulerRot, Mat3, Quat, Vec2, Vec3};

use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::skeleton::JOINT_COUNT;

/// A placement and intrinsics folded into what projecting a point needs.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    /// World → camera rotation (the transpose of the placement's rotation).
    world_to_camera: Mat3,
    position: Vec3,
    focal_px: f32,
    centre: Vec2,
    size: Vec2,
    near: f32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projected {
    /// Pixel coordinates (u right, v down); meaningless when `depth <= 0`.
    pub uv: Vec2,
    /// Distance along the optical axis, metres; negative behind the camera.
    pub depth: f32,
    pub on_frame: bool,
}

impl Camera {
    pub fn new(placement: &Placement, intrinsics: &Intrinsics) -> Self {
        let size = Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32);
        Camera {
            world_to_camera: Mat3::from_quat(placement.rotation()).transpose(),
            position: placement.position,
            focal_px: intrinsics.focal_length_px(),
            centre: size * 0.5,
            size,
            near: intrinsics.near_clip_m,
        }
    }

    pub fn size(&self) -> Vec2 {
        self.size
    }

    pub fn to_camera_space(&self, world: Vec3) -> Vec3 {
        self.world_to_camera * (world - self.position)
    }

    pub fn project(&self, world: Vec3) -> Projected {
        let c = self.to_camera_space(world);
        let uv = if c.z > 0.0 {
            Vec2::new(self.centre.x + self.focal_px * c.x / c.z, self.centre.y - self.focal_px * c.y / c.z)
        } else {
            Vec2::ZERO
        };
        let on_frame = c.z > self.near && uv.x >= 0.0 && uv.x <= self.size.x && uv.y >= 0.0 && uv.y <= self.size.y;
        Projected { uv, depth: c.z, on_frame }
    }

    pub fn project_pose(&self, pose: &Pose) -> [Projected; JOINT_COUNT] {
        std::array::from_fn(|j| self.project(pose.joints[j].position))
    }
}

/// Yaw and pitch (degrees) that make the world direction `dir` appear at pixel `pixel`,
/// for a camera with the given roll; the pitch root nearest `pitch_hint` is chosen.
pub fn aim(dir: Vec3, pixel: Vec2, roll_deg: f32, intrinsics: &Intrinsics, pitch_hint: f32) -> Option<(f32, f32)> {
    let f = intrinsics.focal_length_px();
    let half = Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32) * 0.5;
    let ray = Vec3::new((pixel.x - half.x) / f, -(pixel.y - half.y) / f, 1.0).normalize();
    let ray = Quat::from_euler(EulerRot::YXZ, 0.0, 0.0, roll_deg.to_radians()) * ray;
    let d = dir.try_normalize()?;
    // After Rx(pitch) the ray's height must equal the direction's: A cos p − B sin p = d.y.
    let (a, b) = (ray.y, ray.z);
    let r = (a * a + b * b).sqrt();
    if r < 1e-6 || (d.y / r).abs() > 1.0 {
        return None;
    }
    let phi = b.atan2(a);
    let base = (d.y / r).acos();
    let hint = pitch_hint.to_radians();
    let pitch = [base - phi, -base - phi]
        .into_iter()
        .map(|p| p + std::f32::consts::TAU * ((hint - p) / std::f32::consts::TAU).round())
        .min_by(|x, y| (x - hint).abs().total_cmp(&(y - hint).abs()))?;
    let rotated = Quat::from_rotation_x(pitch) * ray;
    let yaw = d.x.atan2(d.z) - rotated.x.atan2(rotated.z);
    Some((yaw.to_degrees(), pitch.to_degrees()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera_at_origin() -> (Camera, Intrinsics) {
        let i = Intrinsics::default();
        (Camera::new(&Placement::default(), &i), i)
    }

    #[test]
    fn optical_axis_lands_in_the_centre() {
        let (cam, _) = camera_at_origin();
        let p = cam.project(Vec3::new(0.0, 0.0, 5.0));
        assert_eq!(p.uv, Vec2::new(960.0, 540.0));
        assert!(p.on_frame);
    }

    #[test]
    fn horizontal_fov_edges_land_on_the_frame_edges() {
        let (cam, i) = camera_at_origin();
        let half = (i.horizontal_fov_deg() / 2.0).to_radians();
        let right = cam.project(Vec3::new(half.tan() * 4.0, 0.0, 4.0));
        let left = cam.project(Vec3::new(-half.tan() * 4.0, 0.0, 4.0));
        assert!((right.uv.x - 1920.0).abs() < 1e-2, "{:?}", right.uv);
        assert!(left.uv.x.abs() < 1e-2, "{:?}", left.uv);
        let vhalf = (i.vertical_fov_deg() / 2.0).to_radians();
        let top = cam.project(Vec3::new(0.0, vhalf.tan() * 4.0, 4.0));
        assert!(top.uv.y.abs() < 1e-2, "+Y is up, so it lands at v = 0: {:?}", top.uv);
    }

    #[test]
    fn behind_and_outside_are_off_frame() {
        let (cam, _) = camera_at_origin();
        assert!(!cam.project(Vec3::new(0.0, 0.0, -1.0)).on_frame);
        assert!(!cam.project(Vec3::new(10.0, 0.0, 1.0)).on_frame);
        assert!(!cam.project(Vec3::new(0.0, 0.0, 0.05)).on_frame, "inside the near clip");
    }

    #[test]
    fn camera_rotation_is_respected() {
        // A camera at +X looking back along -X (yaw -90°) sees the origin in its centre,
        // and a point at +Z (towards the camera's right) on the right half.
        let placement = Placement::new(Vec3::new(5.0, 0.0, 0.0), -90.0, 0.0, 0.0);
        let cam = Camera::new(&placement, &Intrinsics::default());
        assert!((cam.project(Vec3::ZERO).uv - Vec2::new(960.0, 540.0)).length() < 1e-3);
        assert!(cam.project(Vec3::new(0.0, 0.0, 1.0)).uv.x > 960.0);
    }

    #[test]
    fn aim_puts_the_point_on_the_pixel() {
        let i = Intrinsics::default();
        let position = Vec3::new(2.0, 1.6, 3.0);
        let point = Vec3::new(-0.3, 1.1, 0.2);
        for (pixel, roll) in [(Vec2::new(640.0, 400.0), 0.0), (Vec2::new(1280.0, 700.0), 4.0), (Vec2::new(960.0, 360.0), -8.0)] {
            let (yaw, pitch) = aim(point - position, pixel, roll, &i, 10.0).unwrap();
            let cam = Camera::new(&Placement::new(position, yaw, pitch, roll), &i);
            let p = cam.project(point);
            assert!((p.uv - pixel).length() < 0.05, "{:?} vs {pixel:?}", p.uv);
            assert!(p.depth > 0.0);
        }
    }
}
