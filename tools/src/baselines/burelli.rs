//! Burelli et al. 2016: the camera rigidly attached to one actor joint chosen
//! by the shot type, keeping the offset it had at the first frame. The view
//! direction stays fixed (the rig translates with the joint, it does not turn
//! with it), which is what makes it follow one joint rather than the action.

use cinecam::composition::{self, CompositionParams};
use cinecam::error::{Error, ErrorKind, Result};
use cinecam::intrinsics::Intrinsics;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam::skeleton::Joint;

/// The joint a shot type attaches to: the feet in frame → a full shot → Hips;
/// the hips in frame → a medium shot → Chest; otherwise a close-up → Head.
pub fn anchor_joint(visible: &[bool; 21]) -> Joint {
    let feet = visible[Joint::LeftFoot.index()] || visible[Joint::RightFoot.index()];
    if feet {
        Joint::Hips
    } else if visible[Joint::Hips.index()] {
        Joint::Chest
    } else {
        Joint::Head
    }
}

pub fn burelli(motion: &[Pose], start: &Placement, intrinsics: &Intrinsics) -> Result<Vec<Placement>> {
    let first = motion.first().ok_or_else(|| Error::length("motion: expected at least one frame, got 0"))?;
    intrinsics.validate()?;
    let c = composition::evaluate(first, start, intrinsics, &CompositionParams::default());
    if c.body_centre.is_none() {
        return Err(Error::new(ErrorKind::NoJointOnFrame, "no joint of the actor is on frame from the start camera"));
    }
    let anchor = anchor_joint(&c.visible);
    let offset = start.position - first.position(anchor);
    Ok(motion.iter().map(|p| Placement { position: p.position(anchor) + offset, ..*start }).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demo::demo_scene;

    #[test]
    fn follows_its_joint_with_a_fixed_offset() {
        let scene = demo_scene("walking_past").unwrap();
        let cams = burelli(&scene.frames, &scene.camera, &scene.intrinsics).unwrap();
        let offset = |t: usize| cams[t].position - scene.frames[t].position(Joint::Hips);
        assert!((offset(0) - offset(120)).length() < 1e-5);
        assert_eq!(cams[0].yaw, cams[120].yaw);
    }
}
