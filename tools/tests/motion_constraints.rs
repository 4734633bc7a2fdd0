//! Plausibility of the procedural action library over 1,000 random clips
//! (every family, random seeds and emotions): constant bone lengths, joint
//! limits, planted feet that neither slide nor float, no limb through the
//! torso, nothing below the floor; and emotion changing the performance.

use std::time::Instant;

use cinecam_tools::motion::constraints::{ClipReport, check_set};
use cinecam_tools::motion::{ActionFamily, Clip, ClipParams, generate_clip};

const CLIPS: usize = 1_000;
const FRAMES: usize = 90;

#[test]
fn a_thousand_random_clips_are_plausible() {
    let started = Instant::now();
    let mut failures = Vec::new();
    for params in check_set(CLIPS, FRAMES, 2024) {
        let clip = generate_clip(&params).expect("valid parameters");
        assert_eq!(clip.frames.len(), FRAMES);
        let r = ClipReport::measure(&clip);
        if !r.within_tolerance() {
            failures.push(format!("{} seed {} E {:.2}: {r:?}", params.family.name(), params.seed, params.emotion));
        }
    }
    let secs = started.elapsed().as_secs_f32();
    println!("{CLIPS} clips of {FRAMES} frames checked in {secs:.1} s");
    assert!(failures.is_empty(), "{} of {CLIPS} clips fail:\n{}", failures.len(), failures.join("\n"));
}

fn mean_joint_speed(clip: &Clip) -> f32 {
    let mut total = 0.0;
    for pair in clip.frames.windows(2) {
        for j in 0..21 {
            total += (pair[1].joints[j].position - pair[0].joints[j].position).length();
        }
    }
    total * clip.fps / ((clip.frames.len() - 1) as f32 * 21.0)
}

#[test]
fn tense_performances_are_faster_than_relaxed_ones() {
    for &family in ActionFamily::ALL {
        for seed in 0..3 {
            let clip = |emotion| {
                generate_clip(&ClipParams {
                    family,
                    frames: FRAMES,
                    emotion,
                    seed,
                })
                .unwrap()
            };
            let (tense, relaxed) = (mean_joint_speed(&clip(2.0)), mean_joint_speed(&clip(0.5)));
            assert!(
                tense > relaxed,
                "{} seed {seed}: tense {tense:.3} m/s <= relaxed {relaxed:.3} m/s",
                family.name()
            );
        }
    }
}

#[test]
fn clips_are_reproducible_and_parameters_are_checked() {
    let p = ClipParams::new(ActionFamily::Walk, 9);
    assert_eq!(generate_clip(&p).unwrap(), generate_clip(&p).unwrap());
    assert_ne!(
        generate_clip(&p).unwrap().frames,
        generate_clip(&ClipParams { seed: 10, ..p }).unwrap().frames
    );
    assert!(generate_clip(&ClipParams { frames: 0, ..p }).is_err());
    assert!(generate_clip(&ClipParams { emotion: 0.0, ..p }).is_err());
    assert!(
        generate_clip(&ClipParams {
            emotion: f32::NAN,
            ..p
        })
        .is_err()
    );
}

#[test]
fn walking_moves_forward_and_lying_down_ends_on_the_floor() {
    let walk = generate_clip(&ClipParams::new(ActionFamily::Walk, 3)).unwrap();
    let (a, b) = (
        walk.frames[0].position(cinecam::skeleton::Joint::Hips),
        walk.frames[149].position(cinecam::skeleton::Joint::Hips),
    );
    assert!(
        (b - a).length() > 2.0,
        "walked {} m in 5 s",
        (b - a).length()
    );
    let lie = generate_clip(&ClipParams::new(ActionFamily::StandToLie, 3)).unwrap();
    let last = lie.frames.last().unwrap();
    assert!(
        last.head_pelvis_height().abs() < 0.3
            && last.position(cinecam::skeleton::Joint::Hips).y < 0.3
    );
}
