//! The reference director over every procedural action family: emotion
//! monotonicity of f_amp, framing, and safety.

use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
use cinecam_tools::eval::director::{EMOTIONS, amplitude_curve, framing_stats, strictly_increasing};
use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};
use cinecam::full_shot::full_shot_camera;
use cinecam::{ExactAdjuster, Intrinsics};

struct Take {
    family: ActionFamily,
    frames: Vec<cinecam::Pose>,
    start: cinecam::Placement,
    style: Style,
}

/// One take per family and `variant`: a clip, a rough three-quarter camera adjusted onto a third,
/// and an artist style.
fn take(index: usize, family: ActionFamily, variant: usize) -> Take {
    let intrinsics = Intrinsics::default();
    let clip = generate_clip(&ClipParams::new(family, 11 + index as u64 + 1000 * variant as u64)).unwrap();
    let rough = full_shot_camera(&clip.frames[0], &intrinsics, 35.0 + 10.0 * ((index + variant) % 5) as f32);
    let start = ExactAdjuster::default().adjust(&clip.frames[0], &rough, &intrinsics).unwrap().placement;
    let kind = StyleKind::ALL[(index + variant) % StyleKind::ALL.len()];
    Take { family, frames: clip.frames, start, style: Style::new(kind) }
}

fn takes() -> Vec<Take> {
    ActionFamily::ALL.iter().enumerate().map(|(i, &family)| take(i, family, 0)).collect()
}

/// The family's mean trajectory amplitude (mean f_amp over its takes, as the paper averages
/// C'_amp over screenplays) must rise strictly with E.
#[test]
fn mean_amplitude_rises_strictly_with_emotion_for_every_family() {
    const TAKES: usize = 4;
    let intrinsics = Intrinsics::default();
    let mut failures = Vec::new();
    for (i, &family) in ActionFamily::ALL.iter().enumerate() {
        let mut mean = [0.0f32; 5];
        for variant in 0..TAKES {
            let take = take(i, family, variant);
            let settings = DirectorSettings { style: take.style, seed: 5 + variant as u64, ..Default::default() };
            let curve = amplitude_curve(|e| direct(&take.frames, &Emotion::Constant(e), &take.start, &intrinsics, &settings).unwrap().cameras);
            for (m, c) in mean.iter_mut().zip(curve) {
                *m += c / TAKES as f32;
            }
        }
        if !strictly_increasing(&mean) {
            failures.push(format!("{}: {mean:?} over E = {EMOTIONS:?}", family.name()));
        }
    }
    assert!(failures.is_empty(), "mean f_amp not strictly increasing:\n{}", failures.join("\n"));
}

#[test]
fn framing_and_safety_hold_for_every_family() {
    let intrinsics = Intrinsics::default();
    let mut failures = Vec::new();
    for take in takes() {
        for e in [0.5, 1.0, 2.0] {
            let settings = DirectorSettings { style: take.style, seed: 9, ..Default::default() };
            let shot = direct(&take.frames, &Emotion::Constant(e), &take.start, &intrinsics, &settings).unwrap();
            let s = framing_stats(&take.frames, &shot.cameras, &shot.in_transition, &intrinsics);
            // 80 %: the framing holds its line through a shot-side change for a second before
            // it follows (issue 15's hysteresis), and those frames count against the line.
            let ok = s.on_third >= 0.8 && s.centre_on_frame == 1.0 && s.min_distance_m >= settings.min_distance_m - 1e-3 && s.min_height_m >= settings.min_height_m - 1e-3;
            if !ok {
                failures.push(format!("{} ({}, E {e}): {s:?}", take.family.name(), take.style.kind.name()));
            }
        }
    }
    assert!(failures.is_empty(), "framing/safety failures:\n{}", failures.join("\n"));
}

#[test]
fn a_per_frame_emotion_curve_is_accepted() {
    let intrinsics = Intrinsics::default();
    let take = &takes()[0];
    let curve: Vec<f32> = (0..take.frames.len()).map(|t| 0.5 + 1.5 * t as f32 / take.frames.len() as f32).collect();
    let shot = direct(&take.frames, &Emotion::PerFrame(curve), &take.start, &intrinsics, &DirectorSettings::default()).unwrap();
    assert_eq!(shot.cameras.len(), take.frames.len());
    // The tense end shakes more than the calm start.
    let half = take.frames.len() / 2;
    let amp = |c: &[cinecam::Placement]| cinecam::metrics::mean_amplitude(c);
    assert!(amp(&shot.cameras[half..]) > amp(&shot.cameras[..half]));
}

/// Issue 15: a `full` shot of a run towards the camera keeps the whole actor on frame in at least
/// 95 % of the frames (pooled over the Bandai run and dash clips, as `eval director --mocap`).
#[test]
fn a_full_shot_of_a_run_towards_the_camera_keeps_the_feet() {
    use cinecam_tools::eval::director::run_towards_camera;
    let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../shared/mocap/bandai-1/data"));
    let Ok(entries) = std::fs::read_dir(dir) else {
        println!("skipping: {} is absent", dir.display());
        return;
    };
    let intrinsics = Intrinsics::default();
    let (mut whole, mut total) = (0usize, 0usize);
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !name.ends_with(".bvh") || !(name.contains("_run_") || name.contains("_dash_")) {
            continue;
        }
        let clip = cinecam::bvh::import_bvh(&std::fs::read(entry.path()).unwrap(), &Default::default()).unwrap();
        let frames = clip.grounded_frames();
        if frames.len() < 30 {
            continue;
        }
        if let Some((w, t)) = run_towards_camera(&frames, &intrinsics).unwrap() {
            (whole, total) = (whole + w, total + t);
        }
    }
    assert!(total > 1000, "the run and dash clips: {total} frames");
    let share = whole as f64 / total as f64;
    assert!(share >= 0.95, "every joint on frame in {:.1} % of {total} frames", 100.0 * share);
}
