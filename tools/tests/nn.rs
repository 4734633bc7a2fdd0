//! The network runtime with untrained weights of the right shapes: streaming
//! equals batch, determinism, causality, wrap-invariance, every ISA path
//! against the scalar reference, and strict weight-file validation.
//! (Agreement with PyTorch is tests/parity.rs, on the golden files.)

#[path = "../../tests/common/mod.rs"]
mod common;

use std::sync::Arc;

use cinecam::director::Emotion;
use cinecam::kernels::Isa;
use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};
use cinecam::nn::{Generator, GeneratorStream, OutputFrame, Psi};
use cinecam::full_shot::full_shot_camera;
use cinecam::{Intrinsics, Placement};

fn clip(frames: usize) -> Vec<cinecam::Pose> {
    generate_clip(&ClipParams { frames, ..ClipParams::new(ActionFamily::Wave, 4) }).unwrap().frames
}

fn max_diff(a: &[Placement], b: &[Placement]) -> f32 {
    a.iter().zip(b).flat_map(|(x, y)| x.to_array().into_iter().zip(y.to_array()).map(|(p, q)| (p - q).abs())).fold(0.0, f32::max)
}

#[test]
fn streaming_equals_batch_and_runs_are_bit_identical() {
    let g = Arc::new(Generator::from_bytes(&common::random_g(0.05, 1)).unwrap());
    let motion = clip(40);
    let start = full_shot_camera(&motion[0], &Intrinsics::default(), 30.0);
    let isa = Isa::active();
    let batch = g.generate(isa, &motion, &Emotion::Constant(1.5), &start, 7).unwrap();
    assert_eq!(batch, g.generate(isa, &motion, &Emotion::Constant(1.5), &start, 7).unwrap(), "same seed, same bits");
    assert_ne!(batch, g.generate(isa, &motion, &Emotion::Constant(1.5), &start, 8).unwrap(), "the seed drives the noise");
    let mut stream = GeneratorStream::new(Arc::clone(&g), isa, start, 1.5, 7).unwrap();
    let streamed: Vec<Placement> = motion.iter().map(|p| stream.push(p).unwrap()).collect();
    assert!(max_diff(&batch, &streamed) <= 1e-5, "{}", max_diff(&batch, &streamed));
    stream.reset();
    let again: Vec<Placement> = motion.iter().map(|p| stream.push(p).unwrap()).collect();
    assert_eq!(streamed, again, "reset starts the same shot over");
}

#[test]
fn follow_output_frame_carries_the_start_camera_along_with_the_actor() {
    // Same weights, two output frames, an actor gliding at a steady 1.4 m/s: the cameras differ
    // only in position, by nothing at frame 0, easing in, and by the hips' whole ground
    // displacement once the spring has caught up (it leads by the 2v/ω it trails by; holding
    // each frame's target over the step leaves v·dt/2, 2.4 cm at 1.4 m/s).
    let follow = serde_json::json!({"output_frame": "follow", "follow": {"damping_s": 0.8, "velocity_omega": 4.0}});
    let start_frame = Generator::from_bytes(&common::random_g(0.05, 5)).unwrap();
    let follow_frame = Generator::from_bytes(&common::random_g_with(0.05, 5, follow)).unwrap();
    assert_eq!(start_frame.output_frame, OutputFrame::Start);
    assert_eq!(follow_frame.output_frame, OutputFrame::Follow { damping_s: 0.8, velocity_omega: 4.0 });
    let still = clip(1)[0];
    let step = glam::Vec3::new(1.4, 0.0, 0.3) / 30.0;
    let motion: Vec<cinecam::Pose> = (0..300)
        .map(|t| {
            let mut p = still;
            p.joints.iter_mut().for_each(|j| j.position += step * t as f32);
            p
        })
        .collect();
    let start = full_shot_camera(&motion[0], &Intrinsics::default(), 30.0);
    let e = Emotion::Constant(1.0);
    let a = start_frame.generate(Isa::active(), &motion, &e, &start, 3).unwrap();
    let b = follow_frame.generate(Isa::active(), &motion, &e, &start, 3).unwrap();
    let gap = |t: usize| ((b[t].position - a[t].position) - step * t as f32).length();
    assert!((b[0].position - a[0].position).length() < 1e-5);
    assert!(gap(15) > 0.05, "eases in: {} m behind at frame 15", gap(15));
    assert!(gap(299) < 0.03 && (gap(299) - gap(240)).abs() < 1e-3, "caught up: {} m off after 10 s, {} at 8 s", gap(299), gap(240));
    for (t, (a, b)) in a.iter().zip(&b).enumerate() {
        assert!((b.yaw - a.yaw).abs() + (b.pitch - a.pitch).abs() + (b.roll - a.roll).abs() <= 1e-3, "frame {t}: angles differ");
        assert!((b.position.y - a.position.y).abs() <= 1e-4, "frame {t}: height differs");
    }
}

#[test]
fn unknown_output_frames_and_bad_springs_are_refused_by_name() {
    let err = |meta| Generator::from_bytes(&common::random_g_with(0.0, 5, meta)).unwrap_err().to_string();
    assert!(err(serde_json::json!({"output_frame": "head"})).contains("output_frame"));
    assert!(err(serde_json::json!({"output_frame": "follow"})).contains("follow.damping_s"));
    let e = err(serde_json::json!({"output_frame": "follow", "follow": {"damping_s": 0.8, "velocity_omega": -1}}));
    assert!(e.contains("follow.velocity_omega"), "{e}");
}

#[test]
fn generation_is_causal() {
    let g = Generator::from_bytes(&common::random_g(0.0, 2)).unwrap();
    let mut motion = clip(30);
    let start = full_shot_camera(&motion[0], &Intrinsics::default(), 30.0);
    let before = g.generate(Isa::active(), &motion, &Emotion::Constant(1.0), &start, 0).unwrap();
    for pose in &mut motion[20..] {
        for j in pose.joints.iter_mut() {
            j.position.x += 0.5;
        }
    }
    let after = g.generate(Isa::active(), &motion, &Emotion::Constant(1.0), &start, 0).unwrap();
    assert_eq!(before[..20], after[..20]);
    assert_ne!(before[20..], after[20..]);
}

#[test]
fn adding_360_degrees_to_input_angles_changes_nothing() {
    let g = Generator::from_bytes(&common::random_g(0.0, 3)).unwrap();
    let motion = clip(20);
    let start = full_shot_camera(&motion[0], &Intrinsics::default(), 30.0);
    let mut wrapped = motion.clone();
    for pose in &mut wrapped {
        for j in pose.joints.iter_mut() {
            j.yaw += 360.0;
            j.pitch -= 360.0;
            j.roll += 720.0;
        }
    }
    let a = g.generate(Isa::active(), &motion, &Emotion::Constant(1.0), &start, 0).unwrap();
    let b = g.generate(Isa::active(), &wrapped, &Emotion::Constant(1.0), &start, 0).unwrap();
    assert!(max_diff(&a, &b) < 1e-3, "{}", max_diff(&a, &b));
    let psi = Psi::from_bytes(&common::random_psi(4)).unwrap();
    let i = Intrinsics::default();
    let c = psi.adjust(Isa::active(), &motion[0], &start, &i);
    let spun = Placement { yaw: start.yaw + 360.0, roll: start.roll - 360.0, ..start };
    let d = psi.adjust(Isa::active(), &wrapped[0], &spun, &i);
    assert!((c.position - d.position).length() < 1e-4);
    for (x, y) in [(c.yaw, d.yaw - 360.0), (c.pitch, d.pitch), (c.roll, d.roll + 360.0)] {
        assert!((x - y).abs() < 1e-3, "{x} vs {y}");
    }
}

#[test]
fn every_isa_path_matches_the_scalar_reference() {
    let g = Generator::from_bytes(&common::random_g(0.05, 5)).unwrap();
    let psi = Psi::from_bytes(&common::random_psi(6)).unwrap();
    let motion = clip(24);
    let i = Intrinsics::default();
    let start = full_shot_camera(&motion[0], &i, 30.0);
    let reference = g.generate(Isa::SCALAR, &motion, &Emotion::Constant(0.75), &start, 3).unwrap();
    let psi_reference = psi.adjust(Isa::SCALAR, &motion[0], &start, &i);
    for isa in Isa::available() {
        let out = g.generate(isa, &motion, &Emotion::Constant(0.75), &start, 3).unwrap();
        assert!(max_diff(&reference, &out) <= 1e-4, "{:?}: {}", isa.path(), max_diff(&reference, &out));
        let p = psi.adjust(isa, &motion[0], &start, &i);
        assert!(max_diff(&[psi_reference], &[p]) <= 1e-4, "{:?}", isa.path());
    }
}

#[test]
fn emotion_outside_the_model_range_is_refused() {
    let g = Generator::from_bytes(&common::random_g(0.0, 7)).unwrap();
    let motion = clip(5);
    let start = full_shot_camera(&motion[0], &Intrinsics::default(), 30.0);
    for e in [0.0, -1.0, 3.5, f32::NAN] {
        let err = g.generate(Isa::active(), &motion, &Emotion::Constant(e), &start, 0).unwrap_err();
        assert!(err.message.contains("emotion[0]"), "{}", err.message);
    }
    let err = g.generate(Isa::active(), &motion, &Emotion::PerFrame(vec![1.0; 3]), &start, 0).unwrap_err();
    assert!(err.message.contains("one value per frame"));
}

#[test]
fn bad_weight_files_name_the_problem() {
    let good = common::random_g(0.0, 8);
    let err = |bytes: &[u8]| Generator::from_bytes(bytes).unwrap_err().message;
    assert!(err(&good[..good.len() - 10]).contains("truncated"), "{}", err(&good[..good.len() - 10]));
    assert!(err(b"definitely not safetensors").contains("not a valid safetensors"));
    assert!(Psi::from_bytes(&good).unwrap_err().message.contains("model \"g\", expected \"psi\""));
    let mut tensors = common::g_tensors(&common::SMALL_G);
    tensors.retain(|(n, _)| n != "g.dec.head2.bias");
    let sizes = serde_json::json!({"P": 8, "L": 16, "H": 12, "K": 8});
    let missing = common::weight_file("g", sizes.clone(), &tensors, 0.0, 1);
    assert!(err(&missing).contains("tensor g.dec.head2.bias is missing"));
    let mut tensors = common::g_tensors(&common::SMALL_G);
    tensors.iter_mut().find(|(n, _)| n == "g.enc.latent.linear.weight").unwrap().1 = vec![16, 31];
    assert!(err(&common::weight_file("g", sizes.clone(), &tensors, 0.0, 1)).contains("tensor g.enc.latent.linear.weight has shape [16, 31], expected [16, 32]"));
    let mut tensors = common::g_tensors(&common::SMALL_G);
    tensors.push(("g.extra".into(), vec![3]));
    assert!(err(&common::weight_file("g", sizes, &tensors, 0.0, 1)).contains("unexpected tensor g.extra"));
}

/// Issue 13: a host's poses differ from the clip's by float rounding (1e-7 m after a round trip
/// through its own transforms); the shipped G must not amplify that into visible motion.
#[test]
fn shipped_g_ignores_float_level_pose_differences() {
    let Ok(g) = cinecam::nn::defaults::default_generator() else {
        println!("skipping: this build embeds no trained G");
        return;
    };
    let mut rng = cinecam::rng::Rng::new(9);
    let mut worst = (0.0f32, 0.0f32);
    for name in ["lying", "walking_past", "standing_talk"] {
        let text = std::fs::read_to_string(format!("{}/examples/{name}.json", concat!(env!("CARGO_MANIFEST_DIR"), "/.."))).unwrap();
        let scene = cinecam::Scene::from_json(&text).unwrap();
        let start = cinecam::ExactAdjuster::default().adjust(&scene.frames[0], &scene.camera, &scene.intrinsics).unwrap().placement;
        let mut nudged = scene.frames.clone();
        for pose in &mut nudged {
            for j in pose.joints.iter_mut() {
                j.position += glam::Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * 1e-6;
            }
        }
        let e = Emotion::Constant(1.5);
        let a = g.generate(Isa::active(), &scene.frames, &e, &start, 4).unwrap();
        let b = g.generate(Isa::active(), &nudged, &e, &start, 4).unwrap();
        for (x, y) in a.iter().zip(&b) {
            worst.0 = worst.0.max((x.position - y.position).length());
            worst.1 = worst.1.max((x.yaw - y.yaw).abs().max((x.pitch - y.pitch).abs()).max((x.roll - y.roll).abs()));
        }
    }
    println!("poses nudged by up to 1e-6 m: cameras moved by up to {:.4} mm and {:.5}°", worst.0 * 1e3, worst.1);
    assert!(worst.0 <= 1e-4 && worst.1 <= 1e-2, "{:.4} mm, {:.5}°", worst.0 * 1e3, worst.1);
}
