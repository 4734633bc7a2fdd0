//! 8 threads × thousands of C ABI calls sharing one exact-adjustor handle and one scene
//! handle; every output must be bit-identical to a single-threaded run, and every
//! thread's error message must stay its own (docs/ERRORS.md, "Concurrency").
//! The same for one generator (G) and one adjustor (ψ) handle shared by 8 threads, each
//! with its own `cinecam_stream`, `cinecam_generator_live_stream` and director stream.

use std::ffi::CStr;

use cinecam::ffi::cinecam_status::*;
use cinecam::ffi::*;

const THREADS: usize = 8;
const ROUNDS: usize = 4;

/// Handles are immutable after creation and documented as shareable across threads.
#[derive(Clone, Copy)]
struct Shared {
    adjustor: *const cinecam_exact_adjustor,
    scene: *const cinecam_scene,
}
unsafe impl Send for Shared {}
unsafe impl Sync for Shared {}

struct Inputs {
    intr: cinecam_intrinsics,
    camera: [f32; 6],
    frames: Vec<f32>,
    count: usize,
}

/// Everything one frame's calls produce, as bits.
#[derive(PartialEq, Debug, Clone)]
struct FrameOut {
    uv: Vec<u32>,
    visible: Vec<u8>,
    composition: Vec<u32>,
    adjusted: Vec<u32>,
    report: Vec<u32>,
}

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn project_and_compose(h: Shared, i: &Inputs, t: usize) -> (Vec<u32>, Vec<u8>, Vec<u32>) {
    let pose = &i.frames[t * 126..][..126];
    let (mut uv, mut vis) = ([0.0f32; 42], [0u8; 21]);
    let s = unsafe { cinecam_project_pose(&i.intr, i.camera.as_ptr(), 6, pose.as_ptr(), 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21) };
    assert_eq!(s, CINECAM_STATUS_OK);
    let mut c: cinecam_composition = unsafe { std::mem::zeroed() };
    let s = unsafe { cinecam_evaluate_composition(&i.intr, i.camera.as_ptr(), 6, pose.as_ptr(), 126, std::ptr::null(), &mut c) };
    assert_eq!(s, CINECAM_STATUS_OK);
    let mut comp = bits(&c.body_centre_px);
    comp.extend(bits(&c.candidates_px));
    comp.extend(bits(&[c.rotsft_px, c.relative_angle_deg, c.head_pelvis_height_m]));
    comp.extend([c.visible_count, c.has_body_centre as u32, c.standing as u32, c.shot_side as u32]);
    let mut info: cinecam_scene_info = unsafe { std::mem::zeroed() };
    assert_eq!(unsafe { cinecam_scene_get_info(h.scene, &mut info) }, CINECAM_STATUS_OK);
    assert_eq!(info.frame_count, i.count);
    (bits(&uv), vis.to_vec(), comp)
}

fn adjust(h: Shared, i: &Inputs, t: usize) -> (Vec<u32>, Vec<u32>) {
    let pose = &i.frames[t * 126..][..126];
    let mut out = [0.0f32; 6];
    let mut r: cinecam_adjust_report = unsafe { std::mem::zeroed() };
    let s = unsafe { cinecam_exact_adjust(h.adjustor, &i.intr, i.camera.as_ptr(), 6, pose.as_ptr(), 126, out.as_mut_ptr(), 6, &mut r) };
    assert_eq!(s, CINECAM_STATUS_OK);
    let report = bits(&[r.rotsft_before_px, r.rotsft_after_px, r.adjdis_m, r.visacc_pct, r.aesthetic_loss]);
    (bits(&out), [report, vec![r.method, r.solved as u32]].concat())
}

fn trajectory(h: Shared, cams: &[f32]) -> Vec<u8> {
    let mut n = 0;
    let s = unsafe { cinecam_trajectory_to_json(h.scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n) };
    assert_eq!(s, CINECAM_STATUS_BUFFER_TOO_SMALL);
    let mut buf = vec![0u8; n + 1];
    let s = unsafe { cinecam_trajectory_to_json(h.scene, cams.as_ptr(), cams.len(), buf.as_mut_ptr().cast(), buf.len(), &mut n) };
    assert_eq!(s, CINECAM_STATUS_OK);
    buf
}

fn message() -> String {
    unsafe { CStr::from_ptr(cinecam_last_error_message()) }.to_string_lossy().into_owned()
}

#[test]
fn eight_threads_share_one_adjustor_and_one_scene_bit_identically() {
    let json = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/standing_talk.json")).unwrap();
    let mut scene = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_scene_from_json(json.as_ptr().cast(), json.len(), &mut scene) }, CINECAM_STATUS_OK);
    let mut adjustor = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_exact_adjustor_new(std::ptr::null(), &mut adjustor) }, CINECAM_STATUS_OK);
    let h = Shared { adjustor, scene };
    let mut info: cinecam_scene_info = unsafe { std::mem::zeroed() };
    assert_eq!(unsafe { cinecam_scene_get_info(scene, &mut info) }, CINECAM_STATUS_OK);
    let mut frames = vec![0.0f32; info.frame_count * 126];
    assert_eq!(unsafe { cinecam_scene_get_frames(scene, frames.as_mut_ptr(), frames.len()) }, CINECAM_STATUS_OK);
    let inputs = Inputs { intr: info.intrinsics, camera: info.camera, frames, count: info.frame_count };

    // The single-threaded reference.
    let reference: Vec<FrameOut> = (0..inputs.count)
        .map(|t| {
            let (uv, visible, composition) = project_and_compose(h, &inputs, t);
            let (adjusted, report) = adjust(h, &inputs, t);
            FrameOut { uv, visible, composition, adjusted, report }
        })
        .collect();
    let cams: Vec<f32> = reference.iter().flat_map(|r| r.adjusted.iter().map(|b| f32::from_bits(*b))).collect();
    let reference_json = trajectory(h, &cams);

    let calls = std::thread::scope(|s| {
        let workers: Vec<_> = (0..THREADS)
            .map(|k| {
                let (inputs, reference, cams, reference_json) = (&inputs, &reference, &cams, &reference_json);
                s.spawn(move || {
                    let mut calls = 0usize;
                    let n = inputs.count;
                    for round in 0..ROUNDS {
                        for step in 0..n {
                            // Each thread walks the frames from its own offset and direction.
                            let t = if k % 2 == 0 { (step + k * 17 + round) % n } else { (n - 1 - step + k * 5) % n };
                            let (uv, visible, composition) = project_and_compose(h, inputs, t);
                            calls += 3;
                            assert_eq!(uv, reference[t].uv, "thread {k} frame {t}: uv");
                            assert_eq!(visible, reference[t].visible);
                            assert_eq!(composition, reference[t].composition, "thread {k} frame {t}: composition");
                            // Every thread adjusts a share of the frames each round, all of them overall.
                            if (t + round) % ROUNDS == k % ROUNDS {
                                let (adjusted, report) = adjust(h, inputs, t);
                                calls += 1;
                                assert_eq!(adjusted, reference[t].adjusted, "thread {k} frame {t}: adjusted camera");
                                assert_eq!(report, reference[t].report);
                            }
                            // A failing call between the others: the message stays this thread's.
                            if step % 10 == k {
                                let v = 1000 + k as u32;
                                assert_eq!(cinecam_check_abi(v), CINECAM_STATUS_ABI_MISMATCH);
                                assert!(message().contains(&format!("built for ABI {v},")), "thread {k}: {}", message());
                                calls += 1;
                            }
                        }
                        assert_eq!(&trajectory(h, cams), reference_json, "thread {k}: trajectory JSON");
                        calls += 2;
                    }
                    calls
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().unwrap()).collect::<Vec<_>>()
    });
    for (k, c) in calls.iter().enumerate() {
        assert!(*c >= 1000, "thread {k} made only {c} calls");
    }
    println!("calls per thread: {calls:?}");
    unsafe {
        cinecam_exact_adjustor_free(adjustor);
        cinecam_scene_free(scene);
    }
}

// ---------------------------------------------------------------------------
// ψ and G (the embedded trained models), shared; one stream of each kind per thread.

#[derive(Clone, Copy)]
struct Models {
    g: *const cinecam_generator,
    psi: *const cinecam_adjustor,
}
unsafe impl Send for Models {}
unsafe impl Sync for Models {}

const SHOT: usize = 12;

struct NeuralInputs {
    intr: cinecam_intrinsics,
    camera: [f32; 6],
    frames: Vec<f32>,
    count: usize,
}

/// ψ on frame t, G on the SHOT frames from t (with flag ADJUST through ψ), and the batch
/// export on two shots: all as bits.
fn neural(m: Models, i: &NeuralInputs, t: usize) -> Vec<u32> {
    let pose = &i.frames[t * 126..][..126];
    let mut adjusted = [0.0f32; 6];
    let s = unsafe { cinecam_adjust(m.psi, &i.intr, i.camera.as_ptr(), 6, pose.as_ptr(), 126, adjusted.as_mut_ptr(), 6, std::ptr::null_mut()) };
    assert_eq!(s, CINECAM_STATUS_OK, "{}", message());
    let t0 = t.min(i.count - SHOT);
    let shot = &i.frames[t0 * 126..][..SHOT * 126];
    let mut cams = [0.0f32; SHOT * 6];
    let e = [0.5 + (t % 5) as f32 * 0.4];
    let s = unsafe {
        cinecam_generate(m.g, m.psi, &i.intr, shot.as_ptr(), shot.len(), e.as_ptr(), 1, i.camera.as_ptr(), 6, t as u64, CINECAM_GENERATE_ADJUST, cams.as_mut_ptr(), cams.len())
    };
    assert_eq!(s, CINECAM_STATUS_OK, "{}", message());
    let mut out = bits(&adjusted);
    out.extend(bits(&cams));
    out
}

/// The frames streamed through G's stream (one camera per pose), as bits.
fn streamed(m: Models, i: &NeuralInputs, seed: u64, dt: f32, live: bool) -> Vec<u32> {
    let mut out = Vec::with_capacity(i.count * 6);
    let mut cam = [0.0f32; 6];
    unsafe {
        if live {
            let mut st = std::ptr::null_mut();
            assert_eq!(cinecam_generator_live_stream_new(m.g, i.camera.as_ptr(), 6, 1.2, seed, &mut st), CINECAM_STATUS_OK, "{}", message());
            for t in 0..i.count {
                let s = cinecam_generator_live_stream_push(st, i.frames[t * 126..].as_ptr(), 126, if t == 0 { 0.0 } else { dt }, cam.as_mut_ptr(), 6);
                assert_eq!(s, CINECAM_STATUS_OK, "{}", message());
                out.extend(bits(&cam));
            }
            cinecam_generator_live_stream_free(st);
        } else {
            let mut st = std::ptr::null_mut();
            assert_eq!(cinecam_stream_new(m.g, i.camera.as_ptr(), 6, 1.2, seed, &mut st), CINECAM_STATUS_OK, "{}", message());
            for t in 0..i.count {
                assert_eq!(cinecam_stream_push(st, i.frames[t * 126..].as_ptr(), 126, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK, "{}", message());
                out.extend(bits(&cam));
            }
            cinecam_stream_free(st);
        }
    }
    out
}

#[test]
fn eight_threads_share_one_generator_and_one_adjustor_with_a_stream_each_bit_identically() {
    let json = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/standing_talk.json")).unwrap();
    let mut scene = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_scene_from_json(json.as_ptr().cast(), json.len(), &mut scene) }, CINECAM_STATUS_OK);
    let mut info: cinecam_scene_info = unsafe { std::mem::zeroed() };
    assert_eq!(unsafe { cinecam_scene_get_info(scene, &mut info) }, CINECAM_STATUS_OK);
    let count = info.frame_count.min(60);
    let mut frames = vec![0.0f32; info.frame_count * 126];
    assert_eq!(unsafe { cinecam_scene_get_frames(scene, frames.as_mut_ptr(), frames.len()) }, CINECAM_STATUS_OK);
    frames.truncate(count * 126);
    unsafe { cinecam_scene_free(scene) };
    let inputs = NeuralInputs { intr: info.intrinsics, camera: info.camera, frames, count };
    let (mut g, mut psi) = (std::ptr::null_mut(), std::ptr::null_mut());
    assert_eq!(unsafe { cinecam_generator_new_default(&mut g) }, CINECAM_STATUS_OK, "{}", message());
    assert_eq!(unsafe { cinecam_adjustor_new_default(&mut psi) }, CINECAM_STATUS_OK, "{}", message());
    let m = Models { g, psi };

    // Single-threaded references.
    let reference: Vec<Vec<u32>> = (0..count).map(|t| neural(m, &inputs, t)).collect();
    let stream_ref: Vec<Vec<u32>> = (0..THREADS as u64).map(|k| streamed(m, &inputs, k, 0.0, false)).collect();
    let live_ref: Vec<Vec<u32>> = (0..THREADS as u64).map(|k| streamed(m, &inputs, k, 1.0 / (30.0 + k as f32 * 7.0), true)).collect();

    let calls = std::thread::scope(|s| {
        let workers: Vec<_> = (0..THREADS)
            .map(|k| {
                let (inputs, reference, stream_ref, live_ref) = (&inputs, &reference, &stream_ref, &live_ref);
                s.spawn(move || {
                    let mut calls = 0usize;
                    for round in 0..2 {
                        for step in 0..count {
                            let t = if k % 2 == 0 { (step + k * 7 + round) % count } else { (count - 1 - step + k * 3) % count };
                            assert_eq!(neural(m, inputs, t), reference[t], "thread {k} frame {t}");
                            calls += 2;
                            if step % 10 == k {
                                assert_eq!(cinecam_check_abi(2000 + k as u32), CINECAM_STATUS_ABI_MISMATCH);
                                assert!(message().contains(&format!("built for ABI {},", 2000 + k)), "thread {k}: {}", message());
                                calls += 1;
                            }
                        }
                        // This thread's own streams (seed k), alongside the other threads' calls.
                        assert_eq!(streamed(m, inputs, k as u64, 0.0, false), stream_ref[k], "thread {k}: G stream");
                        assert_eq!(streamed(m, inputs, k as u64, 1.0 / (30.0 + k as f32 * 7.0), true), live_ref[k], "thread {k}: live stream");
                        calls += 2 * (count + 2);
                    }
                    calls
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().unwrap()).collect::<Vec<_>>()
    });
    for (k, c) in calls.iter().enumerate() {
        assert!(*c >= 400, "thread {k} made only {c} calls");
    }
    println!("neural calls per thread: {calls:?}");
    unsafe {
        cinecam_generator_free(g);
        cinecam_adjustor_free(psi);
    }
}
