//! The rough camera cinecam starts from when a scene gives none: a full shot
//! of the actor, as `cinecam import` and `cinecam motion` write it and as a
//! later cut of a screenplay starts.

use glam::Vec3;

use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::skeleton::Joint;

/// A full-shot camera for a pose: `azimuth_deg` around the actor from its facing
/// (0 = front, 90 = its right), at a distance where the body fills about
/// 60 % of the frame height, at eye level, looking at the body. What
/// `cinecam import` and `cinecam motion` put in a scene as the rough C0.
pub fn full_shot_camera(pose: &Pose, intrinsics: &Intrinsics, azimuth_deg: f32) -> Placement {
    let ys = pose.positions().map(|p| p.y);
    let (lo, hi) = ys.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), y| (a.min(*y), b.max(*y)));
    let height = (hi - lo + 0.2).max(0.8);
    let half_fov = (intrinsics.vertical_fov_deg() * 0.5).to_radians();
    let distance = (height / 0.6) * 0.5 / half_fov.tan();
    let centre = pose.position(Joint::Spine);
    let facing = pose.facing();
    let heading = facing.x.atan2(facing.z) + azimuth_deg.to_radians();
    let position = Vec3::new(centre.x + heading.sin() * distance, (lo + 1.5).max(1.0), centre.z + heading.cos() * distance);
    Placement::looking_at(position, centre)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::composition::{self, CompositionParams};
    use crate::poses::{PoseKind, PoseParams, build_pose};

    #[test]
    fn the_full_shot_centres_the_body_between_the_two_thirds() {
        // Why ψ's teacher needs a line rule: import's full shot starts halfway between the lines.
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let intrinsics = Intrinsics::default();
        let c = composition::evaluate(&pose, &full_shot_camera(&pose, &intrinsics, 30.0), &intrinsics, &CompositionParams::default());
        let u = c.body_centre.unwrap().x;
        assert!((u - 960.0).abs() < 40.0, "centre at u = {u}");
        assert_eq!(c.line_count, 2);
    }
}
