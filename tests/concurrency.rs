//! 8 threads × thousands of C ABI calls sharing one exact-adjustor handle and one scene
//! handle; every output must be bit-identical to a single-threaded run, and every
//! thread's error message must stay its own (docs/ERRORS.md, "Concurrency").
//! Per-thread generator streams come with the generator's C API: add them here then.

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
