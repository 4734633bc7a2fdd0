//! The start of a shot: a rough, valid C0 (body centre on frame) as a user
//! would place it, and the exact adjuster's C0* that the director starts from.

use cinecam::adjust::ExactAdjuster;
use cinecam::composition::{self, CompositionParams};
use cinecam::error::{Error, Result};
use cinecam::intrinsics::Intrinsics;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam::rng::Rng;
use crate::sampling::{FOCAL_LENGTHS_MM, random_camera};

/// The paper's validity filter: the body centre projects inside the frame.
pub fn body_centre_on_frame(pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> bool {
    let c = composition::evaluate(pose, camera, intrinsics, &CompositionParams::default());
    c.body_centre.is_some_and(|b| b.x >= 0.0 && b.y >= 0.0 && b.x <= intrinsics.width_px as f32 && b.y <= intrinsics.height_px as f32)
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    pub intrinsics: Intrinsics,
    pub c0: Placement,
    pub c0_star: Placement,
    /// Whether the adjuster reached the thirds line with the visibility kept.
    pub solved: bool,
}

const TRIES: usize = 64;

/// Draws rough cameras (`sampling::random_camera`, one of the usual focal
/// lengths) until one is valid and its adjustment is solved; after `TRIES`
/// it settles for the last valid one, flagged unsolved.
pub fn random_start(pose: &Pose, adjuster: &ExactAdjuster, rng: &mut Rng) -> Result<Start> {
    let mut fallback = None;
    for _ in 0..TRIES {
        let intrinsics = Intrinsics { focal_length_mm: FOCAL_LENGTHS_MM[rng.below(FOCAL_LENGTHS_MM.len())], ..Intrinsics::default() };
        let c0 = random_camera(pose, &intrinsics, rng);
        if !body_centre_on_frame(pose, &c0, &intrinsics) {
            continue;
        }
        let Ok(a) = adjuster.adjust(pose, &c0, &intrinsics) else { continue };
        let start = Start { intrinsics, c0, c0_star: a.placement, solved: a.solved };
        if a.solved {
            return Ok(start);
        }
        fallback = Some(start);
    }
    fallback.ok_or_else(|| Error::new(cinecam::ErrorKind::NoJointOnFrame, format!("no valid start camera in {TRIES} tries")))
}
