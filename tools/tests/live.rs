//! The live loop through the C ABI: scrub-safe trajectories (sampling in any
//! order gives the same bits; baking drops only keys a curve reproduces) and
//! the director streamed at any host frame rate (24, 30, 60, 144 fps and 60 fps
//! with ±30 % jitter stay within 1 cm / 0.1° of the 30 fps reference and add no
//! jerk), on procedural clips and real motion capture.
//!
//! The frame-rate table in docs/RESULTS.md is what
//! `cargo test --release --test live frame_rate -- --nocapture` prints.

mod live_ffi;

use std::path::Path;

use cinecam::ffi::*;
use live_ffi::{Stream, angle_deg, as_core, check, director_stream, start_camera};
use cinecam::live::frame_rate::{FrameRateReport, HostClock, HostRun, compare, run_host};
use cinecam::live::{MAX_GAP_S, MODEL_FPS};
use cinecam::{Intrinsics, Placement, Pose};

// ---------------------------------------------------------------------------------------------
// Thin safe wrappers over the C functions under test

struct Traj(*mut cinecam_trajectory);

impl Traj {
    fn new(cameras: &[Placement], fps: f32) -> Traj {
        let flat: Vec<f32> = cameras.iter().flat_map(|c| c.to_array()).collect();
        let mut raw = std::ptr::null_mut();
        check(unsafe { cinecam_trajectory_new(flat.as_ptr(), flat.len(), fps, &mut raw) }).unwrap();
        Traj(raw)
    }

    fn sample(&self, t: f64) -> [f32; 6] {
        let mut out = [0.0f32; 6];
        check(unsafe { cinecam_trajectory_sample(self.0, t, out.as_mut_ptr(), 6) }).unwrap();
        out
    }

    fn duration(&self) -> f64 {
        let mut d = 0.0;
        check(unsafe { cinecam_trajectory_duration(self.0, &mut d) }).unwrap();
        d
    }

    /// Keys as 13-float rows, through the size query and then the fill.
    fn bake(&self, rate: f32, pos_tol: f32, angle_tol: f32) -> Vec<[f32; 13]> {
        let mut count = 0usize;
        let status = unsafe { cinecam_trajectory_bake(self.0, rate, pos_tol, angle_tol, std::ptr::null_mut(), 0, &mut count) };
        assert_eq!(status, cinecam_status::CINECAM_STATUS_BUFFER_TOO_SMALL);
        let mut flat = vec![0.0f32; count * CINECAM_BAKED_KEY_FLOATS as usize];
        check(unsafe { cinecam_trajectory_bake(self.0, rate, pos_tol, angle_tol, flat.as_mut_ptr(), flat.len(), &mut count) }).unwrap();
        flat.chunks_exact(13).map(|c| c.try_into().unwrap()).collect()
    }
}

impl Drop for Traj {
    fn drop(&mut self) {
        unsafe { cinecam_trajectory_free(self.0) }
    }
}

// ---------------------------------------------------------------------------------------------
// Takes: procedural clips and, where ../shared/mocap is present, real ones

struct Take {
    name: String,
    frames: Vec<Pose>,
    start: Placement,
    style: u32,
    emotion: f32,
}

fn procedural_takes() -> Vec<Take> {
    live_ffi::procedural_takes()
        .into_iter()
        .map(|(name, frames, start, k)| Take { name, frames, start, style: (k % 6) as u32, emotion: [1.0, 1.6, 0.7][k % 3] })
        .collect()
}

fn real_takes() -> Vec<Take> {
    let root = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).join("../shared/mocap");
    let files = [
        "bandai-1/data/dataset-1_walk_normal_001.bvh",
        "bandai-1/data/dataset-1_dance-short_normal_001.bvh",
        "bandai-1/data/dataset-1_punch_normal_001.bvh",
        "cmu/07/07_01.bvh",
    ];
    let mut takes = Vec::new();
    for (k, file) in files.iter().enumerate() {
        let path = root.join(file);
        let Ok(text) = std::fs::read(&path) else {
            println!("skipping {}: not present (real motion lives in ../shared/mocap)", path.display());
            continue;
        };
        let clip = cinecam::bvh::import_bvh(&text, &Default::default()).unwrap();
        let frames: Vec<Pose> = clip.frames.into_iter().take(300).collect();
        takes.push(Take {
            name: Path::new(file).file_stem().unwrap().to_string_lossy().into_owned(),
            start: start_camera(&frames[0], 35.0 + 10.0 * k as f32),
            frames,
            style: [1, 0, 2, 4][k],
            emotion: [1.2, 1.0, 1.8, 0.8][k],
        });
    }
    takes
}

const HOSTS: [HostClock; 5] = [
    HostClock::Fixed(24.0),
    HostClock::Fixed(30.0),
    HostClock::Fixed(60.0),
    HostClock::Fixed(144.0),
    HostClock::Jittered { fps: 60.0, jitter: 0.3, seed: 7 },
];

/// One host run of a take through a fresh C ABI stream, `duration` seconds long.
fn host_run(take: &Take, clock: &HostClock, duration: f64) -> (HostRun, f64) {
    let stream = director_stream(&take.start, take.emotion, take.style, 3, 0.0);
    let run = run_host(&take.frames, MODEL_FPS, &clock.frame_times(duration), |p, dt| stream.push(p, dt).map_err(as_core)).unwrap();
    (run, stream.latency())
}

/// Each host's run against the 30 fps run, which lasts a little longer so that it covers
/// every host time.
fn reports(take: &Take) -> Vec<FrameRateReport> {
    let duration = (take.frames.len() - 1) as f64 / MODEL_FPS as f64;
    let (reference, latency) = host_run(take, &HostClock::Fixed(MODEL_FPS), duration);
    HOSTS.iter().map(|h| compare(&reference, &host_run(take, h, duration - 0.1).0, MODEL_FPS, latency).unwrap()).collect()
}

// ---------------------------------------------------------------------------------------------
// Frame-rate independence

#[test]
fn frame_rate_independence_on_procedural_and_real_clips() {
    let mut takes = procedural_takes();
    let real = real_takes();
    let real_count = real.len();
    takes.extend(real);
    // Worst case per host over the takes.
    let mut worst = vec![FrameRateReport { max_position_m: 0.0, max_angle_deg: 0.0, position_jerk_ratio: 0.0, angle_jerk_ratio: 0.0 }; HOSTS.len()];
    let mut failures = Vec::new();
    for take in &takes {
        for ((host, r), w) in HOSTS.iter().zip(reports(take)).zip(&mut worst) {
            w.max_position_m = w.max_position_m.max(r.max_position_m);
            w.max_angle_deg = w.max_angle_deg.max(r.max_angle_deg);
            w.position_jerk_ratio = w.position_jerk_ratio.max(r.position_jerk_ratio);
            w.angle_jerk_ratio = w.angle_jerk_ratio.max(r.angle_jerk_ratio);
            if r.max_position_m > 0.01 || r.max_angle_deg > 0.1 {
                failures.push(format!("{} at {}: {:.4} m, {:.4}° from the 30 fps reference", take.name, host.label(), r.max_position_m, r.max_angle_deg));
            }
            let jerk_checked = matches!(host, HostClock::Fixed(144.0) | HostClock::Jittered { .. });
            if jerk_checked && (r.position_jerk_ratio > 1.1 || r.angle_jerk_ratio > 1.1) {
                failures.push(format!("{} at {}: jerk ratio {:.3} (position), {:.3} (angle)", take.name, host.label(), r.position_jerk_ratio, r.angle_jerk_ratio));
            }
        }
    }
    println!("\n{} takes ({} procedural, {real_count} real), 10 s each; worst over the takes:\n", takes.len(), takes.len() - real_count);
    println!("| host | max position deviation | max angle deviation | RMS jerk ratio (position) | RMS jerk ratio (angle) |");
    println!("|---|---|---|---|---|");
    for (host, w) in HOSTS.iter().zip(&worst) {
        println!(
            "| {} | {:.3} mm | {:.4}° | {:.3} | {:.3} |",
            host.label(),
            w.max_position_m * 1000.0,
            w.max_angle_deg,
            w.position_jerk_ratio,
            w.angle_jerk_ratio
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The jerk measure has teeth: a camera held between model steps (what a host that only
/// reads the newest model camera shows) is far jerkier than the spline at 144 fps.
#[test]
fn jerk_measure_catches_a_stepping_camera() {
    let take = &procedural_takes()[0];
    let duration = (take.frames.len() - 1) as f64 / MODEL_FPS as f64;
    let (reference, latency) = host_run(take, &HostClock::Fixed(MODEL_FPS), duration);
    let (mut run, _) = host_run(take, &HostClock::Fixed(144.0), duration - 0.1);
    for (t, c) in run.times.iter().zip(&mut run.cameras) {
        *c = reference.cameras[((t - latency) * MODEL_FPS as f64).floor().max(0.0) as usize + 1];
    }
    let r = compare(&reference, &run, MODEL_FPS, latency).unwrap();
    assert!(r.position_jerk_ratio > 3.0 && r.angle_jerk_ratio > 3.0, "{r:?}");
}

// ---------------------------------------------------------------------------------------------
// The stream's contract

fn walk_take() -> Take {
    procedural_takes().remove(0)
}

/// Pushes a clip at 60 fps through a stream, returning its cameras.
fn play(stream: &Stream<cinecam_director_stream>, frames: &[Pose], from: usize, to: usize) -> Vec<Placement> {
    (from..to).map(|k| stream.push(&cinecam::live::frame_rate::pose_at(frames, MODEL_FPS, k as f64 / 60.0), 1.0 / 60.0).unwrap()).collect()
}

#[test]
fn latency_is_one_model_step() {
    let take = walk_take();
    let stream = director_stream(&take.start, 1.0, 0, 1, 0.0);
    assert_eq!(stream.latency(), 1.0 / MODEL_FPS as f64);
}

#[test]
fn at_the_model_rate_the_stream_is_the_director_one_step_late() {
    use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
    let take = walk_take();
    let frames = &take.frames[..150];
    for (style, kind) in [(0u32, StyleKind::SteadyFollow), (2, StyleKind::PushIn)] {
        let settings = DirectorSettings { style: Style::new(kind), seed: 9, ..Default::default() };
        let offline = direct(frames, &Emotion::Constant(1.3), &take.start, &Intrinsics::default(), &settings).unwrap().cameras;
        // The push-in eases over the shot: tell the stream its length.
        let duration = (frames.len() - 1) as f32 / MODEL_FPS;
        let stream = director_stream(&take.start, 1.3, style, 9, duration);
        let live: Vec<Placement> = frames.iter().map(|p| stream.push(p, 1.0 / MODEL_FPS).unwrap()).collect();
        for (t, (a, b)) in offline.iter().zip(&live[1..]).enumerate() {
            let (a, b) = (a.to_array(), b.to_array());
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 2e-3), "{kind:?} frame {t}: {a:?} vs {b:?}");
        }
    }
}

#[test]
fn bad_frame_times_get_a_status_and_change_nothing() {
    let take = walk_take();
    let clean = director_stream(&take.start, 1.2, 1, 5, 0.0);
    let poked = director_stream(&take.start, 1.2, 1, 5, 0.0);
    let expected = play(&clean, &take.frames, 0, 90);
    let mut got = play(&poked, &take.frames, 0, 45);
    let pose = cinecam::live::frame_rate::pose_at(&take.frames, MODEL_FPS, 45.0 / 60.0);
    let nan = poked.push(&pose, f32::NAN).unwrap_err();
    assert_eq!(nan.0, cinecam_status::CINECAM_STATUS_NON_FINITE);
    assert!(nan.1.contains("dt"), "{}", nan.1);
    assert_eq!(poked.push(&pose, f32::INFINITY).unwrap_err().0, cinecam_status::CINECAM_STATUS_NON_FINITE);
    let negative = poked.push(&pose, -0.01).unwrap_err();
    assert_eq!(negative.0, cinecam_status::CINECAM_STATUS_INVALID_ARGUMENT);
    // A paused frame (dt = 0) returns the last camera again and moves nothing on.
    assert_eq!(poked.push(&pose, 0.0).unwrap(), got[44]);
    got.extend(play(&poked, &take.frames, 45, 90));
    assert_eq!(got, expected, "refused and paused frames must leave the stream as it was");
}

#[test]
fn a_long_gap_restarts_from_the_camera_last_shown_without_a_jump() {
    let take = walk_take();
    let stream = director_stream(&take.start, 1.0, 0, 2, 0.0);
    let before = *play(&stream, &take.frames, 0, 120).last().unwrap();
    // A 3 s breakpoint: the actor has walked on meanwhile.
    let after_gap = cinecam::live::frame_rate::pose_at(&take.frames, MODEL_FPS, 2.0 + 3.0);
    let after = stream.push(&after_gap, 3.0).unwrap();
    const { assert!(3.0 > MAX_GAP_S) };
    assert!((after.position - before.position).length() < 0.05, "{before:?} -> {after:?}");
    // And the shot goes on normally from there.
    let next = stream.push(&cinecam::live::frame_rate::pose_at(&take.frames, MODEL_FPS, 5.0 + 1.0 / 60.0), 1.0 / 60.0).unwrap();
    assert!((next.position - after.position).length() < 0.01);
}

#[test]
fn reset_starts_a_new_shot() {
    let take = walk_take();
    let stream = director_stream(&take.start, 1.0, 0, 2, 0.0);
    let first = play(&stream, &take.frames, 0, 30);
    stream.reset(None);
    assert_eq!(play(&stream, &take.frames, 0, 30), first, "reset(NULL) replays the shot from the creation camera");
    let elsewhere = start_camera(&take.frames[0], 200.0);
    stream.reset(Some(&elsewhere));
    let cut = play(&stream, &take.frames, 0, 1)[0];
    assert!((cut.position - elsewhere.position).length() < 0.02, "{cut:?} vs {elsewhere:?}");
}

// ---------------------------------------------------------------------------------------------
// Trajectories

fn directed_cameras() -> Vec<Placement> {
    use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
    let take = walk_take();
    let settings = DirectorSettings { style: Style::new(StyleKind::Handheld), seed: 4, ..Default::default() };
    direct(&take.frames, &Emotion::Constant(1.8), &take.start, &Intrinsics::default(), &settings).unwrap().cameras
}

#[test]
fn sampling_gives_the_same_bits_forwards_backwards_and_at_random() {
    let traj = Traj::new(&directed_cameras(), MODEL_FPS);
    let duration = traj.duration();
    assert!((duration - 299.0 / 30.0).abs() < 1e-12);
    let times: Vec<f64> = (0..=1200).map(|k| -0.5 + k as f64 * (duration + 1.0) / 1200.0).collect();
    let forwards: Vec<[u32; 6]> = times.iter().map(|&t| traj.sample(t).map(f32::to_bits)).collect();
    let mut backwards: Vec<[u32; 6]> = times.iter().rev().map(|&t| traj.sample(t).map(f32::to_bits)).collect();
    backwards.reverse();
    assert_eq!(forwards, backwards);
    let mut rng = cinecam::rng::Rng::new(17);
    for _ in 0..3000 {
        let k = (rng.unit() * times.len() as f32) as usize % times.len();
        assert_eq!(traj.sample(times[k]).map(f32::to_bits), forwards[k], "t = {}", times[k]);
    }
}

#[test]
fn sampling_passes_through_the_cameras_and_holds_outside() {
    let cameras = directed_cameras();
    let traj = Traj::new(&cameras, MODEL_FPS);
    for (k, c) in cameras.iter().enumerate() {
        let s = Placement::from_array(traj.sample(k as f64 / 30.0));
        assert!((s.position - c.position).length() < 1e-5, "frame {k}");
        assert!((s.yaw - c.yaw).abs() < 1e-3 && (s.pitch - c.pitch).abs() < 1e-3 && (s.roll - c.roll).abs() < 1e-3, "frame {k}: {s:?} vs {c:?}");
    }
    assert_eq!(traj.sample(-3.0), traj.sample(0.0));
    assert_eq!(traj.sample(1e6), traj.sample(traj.duration()));
}

#[test]
fn rotations_take_the_short_way_across_the_seam() {
    use glam::Vec3;
    // The same turn written continuously (170° → 190°) and wrapped (170° → −170°).
    let continuous: Vec<Placement> = (0..6).map(|k| Placement::new(Vec3::ZERO, 170.0 + 4.0 * k as f32, 10.0, 0.0)).collect();
    let wrapped: Vec<Placement> = continuous.iter().map(|c| Placement { yaw: cinecam::placement::wrap_degrees(c.yaw), ..*c }).collect();
    let (a, b) = (Traj::new(&continuous, 30.0), Traj::new(&wrapped, 30.0));
    for k in 0..=50 {
        let t = k as f64 / 300.0;
        let (pa, pb) = (Placement::from_array(a.sample(t)), Placement::from_array(b.sample(t)));
        let expected = 170.0 + 4.0 * 30.0 * t as f32;
        assert!((pa.yaw - expected).abs() < 0.01, "t = {t}: {} vs {expected}", pa.yaw);
        let turn = angle_deg(&pa, &pb);
        assert!(turn < 1e-3, "t = {t}: wrapped input turned {turn}° away");
    }
}

#[test]
fn bad_trajectory_inputs_get_a_status() {
    let mut raw = std::ptr::null_mut();
    let status = unsafe { cinecam_trajectory_new([0.0f32; 5].as_ptr(), 5, 30.0, &mut raw) };
    assert_eq!(status, cinecam_status::CINECAM_STATUS_INVALID_LENGTH);
    assert!(raw.is_null());
    let status = unsafe { cinecam_trajectory_new([0.0f32; 6].as_ptr(), 6, 0.0, &mut raw) };
    assert_eq!(status, cinecam_status::CINECAM_STATUS_INVALID_ARGUMENT);
    let traj = Traj::new(&[Placement::default()], 30.0);
    let mut out = [0.0f32; 6];
    assert_eq!(unsafe { cinecam_trajectory_sample(traj.0, f64::NAN, out.as_mut_ptr(), 6) }, cinecam_status::CINECAM_STATUS_NON_FINITE);
    assert_eq!(traj.duration(), 0.0);
    assert_eq!(traj.sample(1.0), [0.0; 6]);
}

/// Unity's AnimationCurve between two keys: cubic Hermite with slopes per second.
fn curve_at(a: &[f32; 13], b: &[f32; 13], channel: usize, t: f64) -> f64 {
    let (ta, tb) = (a[0] as f64, b[0] as f64);
    let h = tb - ta;
    let s = (t - ta) / h;
    let (s2, s3) = (s * s, s * s * s);
    let (va, vb, ma, mb) = (a[1 + channel] as f64, b[1 + channel] as f64, a[7 + channel] as f64, b[7 + channel] as f64);
    va * (2.0 * s3 - 3.0 * s2 + 1.0) + ma * h * (s3 - 2.0 * s2 + s) + vb * (-2.0 * s3 + 3.0 * s2) + mb * h * (s3 - s2)
}

#[test]
fn baking_drops_only_keys_the_curves_reproduce() {
    let traj = Traj::new(&directed_cameras(), MODEL_FPS);
    let rate = 60.0;
    let keys = traj.bake(rate, 0.001, 0.05);
    let samples = (traj.duration() * rate as f64).floor() as usize + 1;
    println!("baked {} keys from {samples} samples at {rate} Hz", keys.len());
    assert!(keys.len() < samples / 2, "{} keys of {samples}", keys.len());
    assert_eq!(keys[0][0], 0.0);
    assert!((keys.last().unwrap()[0] as f64 - traj.duration()).abs() < 1e-5);
    // Every sample of the bake rate is within the tolerances of the curves through the keys.
    let mut segment = 0;
    for k in 0..samples {
        let t = k as f64 / rate as f64;
        while keys[segment + 1][0] as f64 <= t && segment + 2 < keys.len() {
            segment += 1;
        }
        let (a, b) = (&keys[segment], &keys[segment + 1]);
        let v: Vec<f64> = (0..6).map(|c| curve_at(a, b, c, t)).collect();
        let got = Placement::from_array(std::array::from_fn(|c| v[c] as f32));
        let want = Placement::from_array(traj.sample(t));
        assert!((got.position - want.position).length() < 0.001 + 1e-5, "t = {t}");
        let angle = angle_deg(&got, &want);
        assert!(angle < 0.05 + 1e-4, "t = {t}: {angle}°");
    }
    // A camera that does not move needs its two end keys only.
    let still = Traj::new(&vec![directed_cameras()[0]; 90], MODEL_FPS);
    assert_eq!(still.bake(60.0, 0.001, 0.05).len(), 2);
}
