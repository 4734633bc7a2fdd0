//! The pose bank: 57 typical initial poses (standing, sitting, lying,
//! kneeling, crouching, mid-gesture, mid-stride), each a frame of a
//! procedural clip with a fixed seed, so the bank is identical on every run.

use super::{ActionFamily, ClipParams, WINDOW_FRAMES, generate_clip};
use crate::pose::Pose;

pub const BANK_SIZE: usize = 57;

/// (label, family, how many seeds, where in the 5 s clip to take the frame: 0–1).
const ENTRIES: [(&str, ActionFamily, usize, f32); 20] = {
    use ActionFamily::*;
    [
        ("standing", Idle, 5, 0.5),
        ("sitting", SitDown, 4, 0.98),
        ("lying_back", StandToLie, 3, 0.99),
        ("lying_front", StumbleFall, 3, 0.99),
        ("kneeling", Kneel, 4, 0.9),
        ("crouching", Crouch, 4, 0.45),
        ("walking", Walk, 4, 0.6),
        ("running", Run, 3, 0.6),
        ("sneaking", Sneak, 2, 0.6),
        ("jumping", Jump, 1, 0.42),
        ("dancing", DanceStep, 1, 0.5),
        ("talking", Talk, 3, 0.5),
        ("pointing", Point, 3, 0.4),
        ("waving", Wave, 2, 0.35),
        ("arms_crossed", CrossArms, 2, 0.7),
        ("hands_on_hips", HandsOnHips, 2, 0.7),
        ("shrugging", Shrug, 2, 0.3),
        ("bowing", Bow, 2, 0.3),
        ("saluting", Salute, 2, 0.3),
        ("gesturing", Curse, 5, 0.4),
    ]
};

/// The 57 labelled poses, in a fixed order.
pub fn pose_bank() -> Vec<(String, Pose)> {
    let mut bank = Vec::with_capacity(BANK_SIZE);
    for (label, family, count, at) in ENTRIES {
        for k in 0..count {
            let seed = 0xBA4C_0000 + bank.len() as u64;
            let params = ClipParams {
                family,
                frames: WINDOW_FRAMES,
                emotion: 1.0,
                seed,
            };
            if let Ok(clip) = generate_clip(&params) {
                let frame = ((at * (WINDOW_FRAMES - 1) as f32) as usize).min(clip.frames.len() - 1);
                bank.push((format!("{label}_{k}"), clip.frames[frame]));
            }
        }
    }
    bank
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bank_has_57_distinct_reproducible_poses() {
        let a = pose_bank();
        assert_eq!(a.len(), BANK_SIZE);
        assert_eq!(a, pose_bank());
        let mut names: Vec<&String> = a.iter().map(|(n, _)| n).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), BANK_SIZE);
        let lying = a
            .iter()
            .filter(|(n, p)| n.starts_with("lying") && p.head_pelvis_height().abs() < 0.3)
            .count();
        assert_eq!(
            lying, 6,
            "lying poses have head and hips at a similar height"
        );
    }
}
