//! Yu et al. 2023, an optimisation-based controller: every N frames it
//! re-solves the placement (keep the shot size, then the exact rule-of-thirds
//! adjustment) and interpolates between the solutions — the "periodic
//! updating strategy" the paper criticises for lagging the action.

use glam::Vec3;

use cinecam::adjust::ExactAdjuster;
use cinecam::composition::{self, CompositionParams};
use cinecam::error::{Error, ErrorKind, Result};
use cinecam::intrinsics::Intrinsics;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam::skeleton::Joint;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YuSettings {
    /// Frames between two solves.
    pub period: usize,
}

impl Default for YuSettings {
    fn default() -> Self {
        YuSettings { period: 30 }
    }
}

/// One solve: move with the actor to keep the start distance (the shot-size term),
/// look at it, then put it on a third.
fn solve(pose: &Pose, previous: &Placement, distance: f32, intrinsics: &Intrinsics, adjuster: &ExactAdjuster) -> Placement {
    let target = pose.position(Joint::Chest);
    let away = (previous.position - target).normalize_or(Vec3::Z);
    let position = target + away * distance;
    let aimed = Placement { roll: previous.roll, ..Placement::looking_at(position, target) };
    adjuster.adjust(pose, &aimed, intrinsics).map(|a| a.placement).unwrap_or(aimed)
}

fn lerp_placement(a: &Placement, b: &Placement, t: f32) -> Placement {
    let q = a.rotation().slerp(b.rotation(), t);
    Placement::from_position_rotation(a.position.lerp(b.position, t), q)
}

pub fn yu(motion: &[Pose], start: &Placement, intrinsics: &Intrinsics, settings: &YuSettings) -> Result<Vec<Placement>> {
    let first = motion.first().ok_or_else(|| Error::length("motion: expected at least one frame, got 0"))?;
    if settings.period == 0 {
        return Err(Error::invalid("yu.period is 0; expected at least 1 frame"));
    }
    intrinsics.validate()?;
    if composition::evaluate(first, start, intrinsics, &CompositionParams::default()).body_centre.is_none() {
        return Err(Error::new(ErrorKind::NoJointOnFrame, "no joint of the actor is on frame from the start camera"));
    }
    let adjuster = ExactAdjuster::default();
    let distance = (start.position - first.position(Joint::Chest)).length();
    let mut keys = vec![(0usize, *start)];
    let mut t = settings.period;
    while t < motion.len() + settings.period - 1 {
        let frame = t.min(motion.len() - 1);
        let previous = keys.last().expect("keys start non-empty").1;
        keys.push((frame, solve(&motion[frame], &previous, distance, intrinsics, &adjuster)));
        if frame == motion.len() - 1 {
            break;
        }
        t += settings.period;
    }
    let mut out = Vec::with_capacity(motion.len());
    for pair in keys.windows(2) {
        let ((t0, a), (t1, b)) = (pair[0], pair[1]);
        out.push(a);
        for t in t0 + 1..t1 {
            out.push(lerp_placement(&a, &b, (t - t0) as f32 / (t1 - t0) as f32));
        }
    }
    out.push(keys.last().expect("keys start non-empty").1);
    out.truncate(motion.len());
    let mut unwrapped = out;
    for i in 1..unwrapped.len() {
        let prev = unwrapped[i - 1].yaw;
        unwrapped[i].yaw += 360.0 * ((prev - unwrapped[i].yaw) / 360.0).round();
    }
    Ok(unwrapped)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demo::demo_scene;

    #[test]
    fn one_camera_per_frame_and_keys_every_period() {
        let scene = demo_scene("walking_past").unwrap();
        let cams = yu(&scene.frames, &scene.camera, &scene.intrinsics, &YuSettings::default()).unwrap();
        assert_eq!(cams.len(), scene.frames.len());
        assert_eq!(cams[0], scene.camera);
        // At a key the actor is on a third (the solve), in between it drifts.
        let c = composition::evaluate(&scene.frames[30], &cams[30], &scene.intrinsics, &CompositionParams::default());
        assert!(c.rotsft_px.unwrap() < 2.0, "{:?}", c.rotsft_px);
    }
}
