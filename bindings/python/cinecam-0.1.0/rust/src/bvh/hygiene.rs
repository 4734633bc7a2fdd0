//! Clean-up of real capture: the calibration T-pose some conversions put in
//! frame 0, and single-frame glitches (a frame that jumps away and back).

use super::retarget::WorldPose;
use crate::skeleton::{JOINT_COUNT, Joint, PARENTS};

/// An arm counts as horizontal within this angle, and as straight when the
/// shoulder-to-hand distance is at least this share of the arm's bones.
const TPOSE_ARM_TILT_DEG: f32 = 20.0;
const TPOSE_ARM_STRAIGHT: f32 = 0.95;
/// Faster than this (a joint relative to the hips) is not human motion but
/// the blend some conversions insert from the T-pose to the first real pose.
const TPOSE_BLEND_SPEED: f32 = 4.0;
/// The blend is never longer than this.
const TPOSE_BLEND_MAX_S: f64 = 0.25;

/// How many leading frames are a calibration T-pose and its blend into the
/// motion: none unless frame 0 has both arms straight and horizontal and the
/// body then moves implausibly fast (some joint > 4 m/s relative to the hips);
/// then frame 0 and every following frame still moving that fast (the blend,
/// at most 0.25 s) are dropped.
pub fn leading_tpose(frames: &[WorldPose], fps: f64) -> usize {
    let Some(first) = frames.first() else { return 0 };
    let arm_out = |upper: Joint, lower: Joint, hand: Joint| {
        let p = &first.positions;
        let (u, l, h) = (p[upper.index()], p[lower.index()], p[hand.index()]);
        let reach = (h - u).length();
        let bones = (l - u).length() + (h - l).length();
        reach > 0.0
            && reach >= TPOSE_ARM_STRAIGHT * bones
            && ((h - u).y / reach).abs() < TPOSE_ARM_TILT_DEG.to_radians().sin()
    };
    use Joint::*;
    if !(arm_out(LeftUpperArm, LeftLowerArm, LeftHand) && arm_out(RightUpperArm, RightLowerArm, RightHand)) {
        return 0;
    }
    let step = TPOSE_BLEND_SPEED / fps as f32;
    let relative = |p: &WorldPose, j: usize| p.positions[j] - p.positions[0];
    let fast = |t: usize| {
        (1..JOINT_COUNT).any(|j| (relative(&frames[t + 1], j) - relative(&frames[t], j)).length() > step)
    };
    let limit = ((TPOSE_BLEND_MAX_S * fps).ceil() as usize).min(frames.len().saturating_sub(1));
    (0..limit).take_while(|t| fast(*t)).count()
}

/// A frame sticking out by more than this from its neighbours' midpoint ...
const GLITCH_POSITION_M: f32 = 0.1;
/// ... and faster than a hand can move there and back (metres per second × the frame time) ...
const GLITCH_SPEED_M_S: f32 = 6.0;
/// ... or a joint rotation more than this away from its neighbours' halfway
/// rotation, counts as a glitch if it also exceeds twice the neighbours' own change
/// (a swing that goes out and comes back at the frame rate is motion, not a glitch).
const GLITCH_ANGLE_RAD: f32 = 0.785;
const GLITCH_OVER_SPAN: f32 = 2.0;

/// Glitches are rare: when more of a clip's frames than this share would be repaired, the
/// "glitches" are the motion itself (a fast or synthetic clip) and none is repaired.
const GLITCH_MAX_SHARE: f64 = 0.05;

/// What [`repair_glitches`] did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GlitchRepair {
    /// Frames repaired (indices into the frames given).
    pub repaired: Vec<usize>,
    /// Frames that looked like glitches but were left alone because there were too many.
    pub left_alone: usize,
}

/// Finds frames where a joint jumps away from both neighbours and back, replaces that joint
/// and the joints below it by the average of the neighbours (lerp / slerp at ½) — the rest of
/// the body, its hips' bob included, keeps its motion — and returns the frames repaired.
pub fn repair_glitches(frames: &mut [WorldPose], fps: f64) -> GlitchRepair {
    let jump = GLITCH_POSITION_M.max(GLITCH_SPEED_M_S / fps as f32);
    let glitched = |t: usize, frames: &[WorldPose]| -> [bool; JOINT_COUNT] {
        let (prev, cur, next) = (&frames[t - 1], &frames[t], &frames[t + 1]);
        let mut hit = [false; JOINT_COUNT];
        for j in 0..JOINT_COUNT {
            let mid = prev.positions[j].lerp(next.positions[j], 0.5);
            let out = (cur.positions[j] - mid).length();
            let span = (next.positions[j] - prev.positions[j]).length();
            let half = prev.rotations[j].slerp(next.rotations[j], 0.5);
            let turn = cur.rotations[j].angle_between(half);
            let turn_span = prev.rotations[j].angle_between(next.rotations[j]);
            let parent_hit = PARENTS[j].is_some_and(|p| hit[p]);
            hit[j] = parent_hit || (out > jump && out > GLITCH_OVER_SPAN * span) || (turn > GLITCH_ANGLE_RAD && turn > GLITCH_OVER_SPAN * turn_span);
        }
        hit
    };
    let candidates: Vec<usize> = (1..frames.len().saturating_sub(1)).filter(|t| glitched(*t, frames).iter().any(|h| *h)).collect();
    if candidates.len() as f64 > GLITCH_MAX_SHARE * frames.len() as f64 {
        return GlitchRepair { repaired: Vec::new(), left_alone: candidates.len() };
    }
    let mut repaired = Vec::new();
    for t in candidates {
        // Re-tested in order: repairing frame t can settle frame t + 1.
        let hit = glitched(t, frames);
        if !hit.iter().any(|h| *h) {
            continue;
        }
        let (prev, next) = (frames[t - 1], frames[t + 1]);
        for j in (0..JOINT_COUNT).filter(|j| hit[*j]) {
            frames[t].positions[j] = prev.positions[j].lerp(next.positions[j], 0.5);
            frames[t].rotations[j] = prev.rotations[j].slerp(next.rotations[j], 0.5);
        }
        repaired.push(t);
    }
    GlitchRepair { repaired, left_alone: 0 }
}
