//! The pose bank: 57 typical initial poses (standing, sitting, lying,
//! kneeling, crouching, mid-gesture, mid-stride), each a frame of a
//! procedural clip with a fixed seed, so the bank is identical on every run.

use super::{ActionFamily, ClipParams, WINDOW_FRAMES, generate_clip};
use cinecam::pose::Pose;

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

/// Captured poses for the bank: CMU clips (training allowed) and the frame to take from each,
/// spread over standing, walking, gesturing and reaching. Bandai clips are evaluation-only and
/// never enter the bank.
const CMU_POSES: [(&str, f32); 8] = [
    ("cmu/02/02_01.bvh", 0.5),
    ("cmu/05/05_01.bvh", 0.5),
    ("cmu/07/07_01.bvh", 0.5),
    ("cmu/08/08_01.bvh", 0.5),
    ("cmu/09/09_01.bvh", 0.3),
    ("cmu/12/12_01.bvh", 0.5),
    ("cmu/13/13_10.bvh", 0.5),
    ("cmu/14/14_07.bvh", 0.5),
];

/// The procedural bank plus real poses from `mocap_root` (`../shared/mocap`): each listed CMU clip
/// that exists and imports adds one pose, labelled `cmu:<file>`, its floor moved to y = 0. Clips
/// that are absent are skipped, so the result depends only on which files exist.
pub fn pose_bank_with_capture(mocap_root: &std::path::Path) -> Vec<(String, Pose)> {
    let mut bank = pose_bank();
    for (file, at) in CMU_POSES {
        let Ok(bytes) = std::fs::read(mocap_root.join(file)) else { continue };
        let Ok(clip) = cinecam::bvh::import_bvh(&bytes, &cinecam::bvh::ImportOptions::default()) else { continue };
        let frames = clip.grounded_frames();
        if let Some(pose) = frames.get(((frames.len() - 1) as f32 * at) as usize) {
            bank.push((format!("cmu:{file}"), *pose));
        }
    }
    bank
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capture_poses_join_the_bank_when_the_clips_exist() {
        let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).join("../shared/mocap");
        if !root.is_dir() {
            println!("skipping: ../shared/mocap is absent");
            return;
        }
        let bank = pose_bank_with_capture(&root);
        let captured: Vec<_> = bank.iter().filter(|(l, _)| l.starts_with("cmu:")).collect();
        println!("{} captured poses", captured.len());
        assert!(!captured.is_empty() && bank.len() == BANK_SIZE + captured.len());
        for (label, pose) in captured {
            let lowest = pose.positions().iter().map(|p| p.y).fold(f32::INFINITY, f32::min);
            assert!(lowest.abs() < 0.1, "{label}: lowest joint at {lowest}");
        }
    }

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
