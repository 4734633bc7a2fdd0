//! The rough camera cinecam starts from when a scene gives none: a full shot
//! of the actor, as `cinecam import` and `cinecam motion` write it and as a
//! later cut of a screenplay starts.

use glam::Vec3;

use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::shot_size::{ShotOptions, ShotSize, frame_shot};
use crate::skeleton::Joint;

/// A full-body camera for a pose: `azimuth_deg` around the actor from its facing
/// (0 = front, 90 = its right), at eye level, dollied to a [`ShotSize::Long`] shot by the
/// rule (the whole body, crown 20 % below the top, soles 20 % above the bottom): room for
/// whatever the clip does next (a raised arm, a jump) with headroom by the rule. What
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
    let start = Placement::looking_at(position, centre);
    // A pose the rule cannot frame from here (none of the library's) keeps the loose start.
    frame_shot(pose, &start, intrinsics, ShotSize::Long, &ShotOptions::default()).map_or(start, |s| s.placement)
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

    #[test]
    fn the_full_body_shot_is_a_long_shot_by_the_rule() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let intrinsics = Intrinsics::default();
        for azimuth in [0.0, 30.0, 90.0, 200.0] {
            let f = crate::shot_size::measure(&pose, &full_shot_camera(&pose, &intrinsics, azimuth), &intrinsics);
            assert_eq!(f.size, Some(ShotSize::Long), "{azimuth}°");
            assert!((f.headroom.unwrap() - 0.20).abs() < 0.01, "{azimuth}°: {f:?}");
        }
    }
}
