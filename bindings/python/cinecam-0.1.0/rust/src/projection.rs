//! The camera projection f_p (paper, Supplementary "Camera projection"):
//! world → camera → sensor → pixel, with Unity's `Camera.WorldToScreenPoint`
//! conventions except that v grows downward from the top-left corner.

use glam::{Mat3, Vec2, Vec3};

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
}
