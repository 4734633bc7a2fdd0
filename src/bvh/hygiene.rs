//! Clean-up of real capture: the calibration T-pose some conversions put in
//! frame 0, and single-frame glitches (a frame that jumps away and back).

use super::retarget::WorldPose;
use crate::skeleton::{JOINT_COUNT, Joint};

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
/// ... or a joint rotation more than this away from its neighbours' halfway
/// rotation, counts as a glitch if it also exceeds the neighbours' own change.
const GLITCH_ANGLE_RAD: f32 = 0.785;

/// Finds frames that jump away from both neighbours and back, replaces each by
/// the average of its neighbours (lerp / slerp at ½), and returns their indices.
pub fn repair_glitches(frames: &mut [WorldPose]) -> Vec<usize> {
    let mut repaired = Vec::new();
    for t in 1..frames.len().saturating_sub(1) {
        let (prev, cur, next) = (frames[t - 1], frames[t], frames[t + 1]);
        let mut glitch = false;
        for j in 0..JOINT_COUNT {
            let mid = prev.positions[j].lerp(next.positions[j], 0.5);
            let out = (cur.positions[j] - mid).length();
            let span = (next.positions[j] - prev.positions[j]).length();
            let half = prev.rotations[j].slerp(next.rotations[j], 0.5);
            let turn = cur.rotations[j].angle_between(half);
            let turn_span = prev.rotations[j].angle_between(next.rotations[j]);
            if (out > GLITCH_POSITION_M && out > span) || (turn > GLITCH_ANGLE_RAD && turn > turn_span) {
                glitch = true;
                break;
            }
        }
        if glitch {
            frames[t] = WorldPose {
                positions: std::array::from_fn(|j| prev.positions[j].lerp(next.positions[j], 0.5)),
                rotations: std::array::from_fn(|j| prev.rotations[j].slerp(next.rotations[j], 0.5)),
            };
            repaired.push(t);
        }
    }
    repaired
}
