//! The bad-input contract of docs/ERRORS.md, one test per row, through the C ABI
//! (the `pub unsafe extern "C"` functions of `cinecam::ffi`, called as a C host would).
//! Also: the forced-panic proof (feature `test-hooks`), the 108,000-frame limit, the
//! memory-per-frame bound, the BVH rows (Rust API and `cinecam_scene_from_bvh`), the neural
//! API, shots and live loop (weights from tests/common), and a replay
//! of the committed fuzz corpora plus seeded random inputs through the fuzz entry points.

use std::ffi::CStr;

use cinecam::ffi::cinecam_status::{self, *};
use cinecam::ffi::*;

#[path = "common/bvh_edits.rs"]
mod bvh_edits;
#[path = "../fuzz/src/lib.rs"]
#[allow(dead_code)]
mod fuzz_logic;

// ---------------------------------------------------------------------------
// Helpers

fn message() -> String {
    unsafe { CStr::from_ptr(cinecam_last_error_message()) }.to_str().unwrap().to_string()
}

/// Asserts `status` is `expected` and the thread's message names `function` and contains `needle`.
#[track_caller]
fn expect(status: cinecam_status, expected: cinecam_status, function: &str, needle: &str) {
    let m = message();
    assert_eq!(status, expected, "message: {m}");
    if expected == CINECAM_STATUS_OK {
        assert_eq!(m, "");
    } else {
        assert!(m.starts_with(&format!("{function}: ")), "{m:?} should start with {function}");
        assert!(m.contains(needle), "{m:?} should contain {needle:?}");
    }
}

struct Fixture {
    intr: cinecam_intrinsics,
    camera: [f32; 6],
    pose: Vec<f32>,
    frames: usize,
    scene_json: String,
}

fn fixture() -> Fixture {
    let s = cinecam::Scene::from_json(include_str!("../examples/standing_talk.json")).unwrap();
    let mut intr = unsafe { std::mem::zeroed() };
    assert_eq!(unsafe { cinecam_intrinsics_default(&mut intr) }, CINECAM_STATUS_OK);
    let mut short = s.clone();
    short.frames.truncate(3);
    Fixture { intr, camera: s.camera.to_array(), pose: s.frames[0].to_flat(), frames: 3, scene_json: short.to_json() }
}

fn parse(json: &str) -> (cinecam_status, *mut cinecam_scene) {
    let mut scene = std::ptr::dangling_mut();
    let s = unsafe { cinecam_scene_from_json(json.as_ptr().cast(), json.len(), &mut scene) };
    if s != CINECAM_STATUS_OK {
        assert!(scene.is_null(), "a failed parse writes NULL to *out");
    }
    (s, scene)
}

fn adjustor() -> *mut cinecam_exact_adjustor {
    let mut a = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_exact_adjustor_new(std::ptr::null(), &mut a) }, CINECAM_STATUS_OK);
    a
}

fn adjust(a: *const cinecam_exact_adjustor, intr: &cinecam_intrinsics, camera: &[f32], pose: &[f32]) -> (cinecam_status, [f32; 6]) {
    let mut out = [0.0f32; 6];
    let s = unsafe {
        cinecam_exact_adjust(a, intr, camera.as_ptr(), camera.len(), pose.as_ptr(), pose.len(), out.as_mut_ptr(), 6, std::ptr::null_mut())
    };
    (s, out)
}

/// `cinecam_exact_adjust_zoom` with a range; the camera, focal length and report it wrote.
fn adjust_zoom(a: *const cinecam_exact_adjustor, intr: &cinecam_intrinsics, camera: &[f32], pose: &[f32], range: [f32; 2]) -> (cinecam_status, [f32; 6], f32, cinecam_adjust_report) {
    let (mut out, mut focal, mut report) = ([0.0f32; 6], -1.0f32, unsafe { std::mem::zeroed::<cinecam_adjust_report>() });
    let s = unsafe {
        cinecam_exact_adjust_zoom(a, intr, camera.as_ptr(), camera.len(), pose.as_ptr(), pose.len(), range[0], range[1], out.as_mut_ptr(), 6, &mut focal, &mut report)
    };
    (s, out, focal, report)
}

fn project(intr: &cinecam_intrinsics, camera: &[f32], pose: &[f32]) -> cinecam_status {
    let (mut uv, mut vis) = ([0.0f32; 42], [0u8; 21]);
    unsafe {
        cinecam_project_pose(intr, camera.as_ptr(), camera.len(), pose.as_ptr(), pose.len(), uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21)
    }
}

fn evaluate(intr: &cinecam_intrinsics, camera: &[f32], pose: &[f32]) -> (cinecam_status, cinecam_composition) {
    let mut c: cinecam_composition = unsafe { std::mem::zeroed() };
    let s = unsafe { cinecam_evaluate_composition(intr, camera.as_ptr(), camera.len(), pose.as_ptr(), pose.len(), std::ptr::null(), &mut c) };
    (s, c)
}

/// `{"format":..., "camera":..., "actor":{"frames":FRAMES}}` with `extra` fields spliced in.
fn scene_with(extra: &str, frames: &str) -> String {
    format!(r#"{{"format":"cinecam-scene","version":1,{extra}"camera":[0,1.5,4,180,5,0],"actor":{{"frames":{frames}}}}}"#)
}

fn one_frame() -> String {
    format!("[[{}]]", vec!["[0,1,0,0,0,0]"; 21].join(","))
}

// ---------------------------------------------------------------------------
// Row: NULL pointers

#[test]
fn row_null_pointers() {
    let f = fixture();
    let a = adjustor();
    let null_f = std::ptr::null::<f32>();
    let (mut uv, mut vis) = ([0.0f32; 42], [0u8; 21]);
    unsafe {
        expect(cinecam_intrinsics_default(std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_intrinsics_default", "out is NULL");
        expect(cinecam_adjust_options_default(std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_adjust_options_default", "out is NULL");
        let mut v = 0.0;
        expect(cinecam_intrinsics_fov(std::ptr::null(), &mut v, &mut v), CINECAM_STATUS_NULL_POINTER, "cinecam_intrinsics_fov", "intrinsics is NULL");
        expect(cinecam_intrinsics_fov(&f.intr, std::ptr::null_mut(), &mut v), CINECAM_STATUS_NULL_POINTER, "cinecam_intrinsics_fov", "out_vertical_deg is NULL");
        let p = f.pose.as_ptr();
        let c = f.camera.as_ptr();
        expect(cinecam_project_pose(std::ptr::null(), c, 6, p, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_NULL_POINTER, "cinecam_project_pose", "intrinsics is NULL");
        expect(cinecam_project_pose(&f.intr, null_f, 6, p, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_NULL_POINTER, "cinecam_project_pose", "camera is NULL");
        expect(cinecam_project_pose(&f.intr, c, 6, null_f, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_NULL_POINTER, "cinecam_project_pose", "pose is NULL");
        expect(cinecam_project_pose(&f.intr, c, 6, p, 126, std::ptr::null_mut(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_NULL_POINTER, "cinecam_project_pose", "out_uv is NULL");
        expect(cinecam_project_pose(&f.intr, c, 6, p, 126, uv.as_mut_ptr(), 42, std::ptr::null_mut(), 21), CINECAM_STATUS_NULL_POINTER, "cinecam_project_pose", "out_visible is NULL");
        // A NULL input with length 0 is an empty buffer, so the length is what is wrong.
        expect(cinecam_project_pose(&f.intr, null_f, 0, p, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_INVALID_LENGTH, "cinecam_project_pose", "camera: expected 6");
        expect(cinecam_evaluate_composition(&f.intr, c, 6, p, 126, std::ptr::null(), std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_evaluate_composition", "out is NULL");
        expect(cinecam_exact_adjustor_new(std::ptr::null(), std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjustor_new", "out is NULL");
        let mut out = [0.0f32; 6];
        expect(cinecam_exact_adjust(std::ptr::null(), &f.intr, c, 6, p, 126, out.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjust", "adjustor is NULL");
        expect(cinecam_exact_adjust(a, &f.intr, c, 6, p, 126, std::ptr::null_mut(), 6, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjust", "out_camera is NULL");
        // Documented optional pointers: options (defaults) and out_report.
        expect(cinecam_exact_adjust(a, &f.intr, c, 6, p, 126, out.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_OK, "", "");
        let mut focal = 0.0f32;
        let zoom = |a, intr, out: *mut f32, focal: *mut f32| cinecam_exact_adjust_zoom(a, intr, c, 6, p, 126, 18.0, 135.0, out, 6, focal, std::ptr::null_mut());
        expect(zoom(std::ptr::null(), &f.intr, out.as_mut_ptr(), &mut focal), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjust_zoom", "adjustor is NULL");
        expect(zoom(a, std::ptr::null(), out.as_mut_ptr(), &mut focal), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjust_zoom", "intrinsics is NULL");
        expect(zoom(a, &f.intr, std::ptr::null_mut(), &mut focal), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjust_zoom", "out_camera is NULL");
        // A NULL focal output is refused before anything is written.
        let mut untouched = [7.0f32; 6];
        expect(zoom(a, &f.intr, untouched.as_mut_ptr(), std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_exact_adjust_zoom", "out_focal_length_mm is NULL");
        assert_eq!(untouched, [7.0; 6]);
        expect(zoom(a, &f.intr, out.as_mut_ptr(), &mut focal), CINECAM_STATUS_OK, "", "");
        assert_eq!(focal, f.intr.focal_length_mm, "a scene pan/tilt solves keeps its lens");
        let mut scene = std::ptr::null_mut();
        expect(cinecam_scene_from_json(std::ptr::null(), 10, &mut scene), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_from_json", "json is NULL");
        expect(cinecam_scene_from_json(c"{}".as_ptr(), 2, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_from_json", "out is NULL");
        let mut info = std::mem::zeroed();
        expect(cinecam_scene_get_info(std::ptr::null(), &mut info), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_get_info", "scene is NULL");
        let (s, scene) = parse(&f.scene_json);
        assert_eq!(s, CINECAM_STATUS_OK);
        expect(cinecam_scene_get_info(scene, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_get_info", "out is NULL");
        expect(cinecam_scene_get_frames(std::ptr::null(), uv.as_mut_ptr(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_get_frames", "scene is NULL");
        expect(cinecam_scene_get_frames(scene, std::ptr::null_mut(), f.frames * 126), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_get_frames", "out is NULL");
        let cams: Vec<f32> = (0..f.frames).flat_map(|_| f.camera).collect();
        let mut n = 0usize;
        expect(cinecam_trajectory_to_json(std::ptr::null(), cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_to_json", "scene is NULL");
        expect(cinecam_trajectory_to_json(scene, std::ptr::null(), cams.len(), std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_to_json", "cameras is NULL");
        expect(cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_to_json", "out_len is NULL");
        // Frees ignore NULL.
        cinecam_scene_free(std::ptr::null_mut());
        cinecam_exact_adjustor_free(std::ptr::null_mut());
        cinecam_scene_free(scene);
        cinecam_exact_adjustor_free(a);
    }
}

#[test]
fn row_misaligned_pointers() {
    let f = fixture();
    let mut raw = vec![0u8; 127 * 4 + 4];
    let misaligned = unsafe { raw.as_mut_ptr().add(1) } as *mut f32;
    // Copy the pose bytes in at the odd address (the ABI only checks, never reads, an unaligned pointer).
    unsafe { std::ptr::copy_nonoverlapping(f.pose.as_ptr().cast::<u8>(), misaligned.cast::<u8>(), 126 * 4) };
    let (mut uv, mut vis) = ([0.0f32; 42], [0u8; 21]);
    let s = unsafe { cinecam_project_pose(&f.intr, f.camera.as_ptr(), 6, misaligned, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21) };
    expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_project_pose", "pose is not aligned");
}

// ---------------------------------------------------------------------------
// Row: wrong lengths

#[test]
fn row_wrong_lengths() {
    let f = fixture();
    let a = adjustor();
    let (mut uv, mut vis) = ([0.0f32; 43], [0u8; 22]);
    let long_pose: Vec<f32> = f.pose.iter().copied().chain([0.0]).collect();
    unsafe {
        let (c, p) = (f.camera.as_ptr(), long_pose.as_ptr());
        expect(cinecam_project_pose(&f.intr, c, 5, p, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_INVALID_LENGTH, "cinecam_project_pose", "camera: expected 6 floats [x, y, z, yaw, pitch, roll], got 5");
        expect(cinecam_project_pose(&f.intr, c, 6, p, 127, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 21), CINECAM_STATUS_INVALID_LENGTH, "cinecam_project_pose", "pose: expected 126 floats (21 joints x 6), got 127");
        expect(cinecam_project_pose(&f.intr, c, 6, p, 126, uv.as_mut_ptr(), 43, vis.as_mut_ptr(), 21), CINECAM_STATUS_INVALID_LENGTH, "cinecam_project_pose", "out_uv: expected 42 floats, got 43");
        expect(cinecam_project_pose(&f.intr, c, 6, p, 126, uv.as_mut_ptr(), 42, vis.as_mut_ptr(), 22), CINECAM_STATUS_INVALID_LENGTH, "cinecam_project_pose", "out_visible: expected 21 bytes, got 22");
        let mut comp = std::mem::zeroed();
        expect(cinecam_evaluate_composition(&f.intr, c, 6, p, 0, std::ptr::null(), &mut comp), CINECAM_STATUS_INVALID_LENGTH, "cinecam_evaluate_composition", "pose: expected 126 floats");
        let mut out = [0.0f32; 7];
        expect(cinecam_exact_adjust(a, &f.intr, c, 6, p, 126, out.as_mut_ptr(), 7, std::ptr::null_mut()), CINECAM_STATUS_INVALID_LENGTH, "cinecam_exact_adjust", "out_camera: expected 6 floats, got 7");
        let (_, scene) = parse(&f.scene_json);
        let mut frames = vec![0.0f32; f.frames * 126 + 1];
        expect(cinecam_scene_get_frames(scene, frames.as_mut_ptr(), frames.len()), CINECAM_STATUS_INVALID_LENGTH, "cinecam_scene_get_frames", "expected 378 floats (frame_count x 126), got 379");
        let cams = vec![0.0f32; 6 * f.frames - 6];
        let mut n = 0;
        expect(cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_INVALID_LENGTH, "cinecam_trajectory_to_json", "cameras: expected 18 floats (frame_count x 6), got 12");
        cinecam_scene_free(scene);
        cinecam_exact_adjustor_free(a);
    }
}

// ---------------------------------------------------------------------------
// Row: T = 0 and T above the maximum (108,000 frames)

#[test]
fn row_zero_frames() {
    let (s, _) = parse(&scene_with("", "[]"));
    expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "actor.frames: expected at least one frame, got 0");
    // A trajectory with no cameras for a non-empty scene is a length error.
    let f = fixture();
    let (_, scene) = parse(&f.scene_json);
    let mut n = 0;
    let s = unsafe { cinecam_trajectory_to_json(scene, std::ptr::null(), 0, std::ptr::null_mut(), 0, &mut n) };
    expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_trajectory_to_json", "got 0");
    unsafe { cinecam_scene_free(scene) };
}

#[test]
fn row_too_many_frames_is_refused_not_attempted() {
    assert_eq!(cinecam::limits::MAX_FRAMES, 108_000);
    // The count is checked before any frame is read, so 108,001 placeholder frames
    // ("0") make a cheap 216 KB string that is refused with the limit in the message.
    let frames = format!("[{}0]", "0,".repeat(108_000));
    let (s, _) = parse(&scene_with("", &frames));
    expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "108001 frames is more than the maximum of 108000; split the shot");
    // Exactly at the limit the count passes and the first frame's content is checked.
    let frames = format!("[{}0]", "0,".repeat(107_999));
    let (s, _) = parse(&scene_with("", &frames));
    expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "actor.frames[0]: expected 21 joints, got a number");
    // The director refuses the same way (Rust API; no C export yet).
    let pose = cinecam::Scene::from_json(include_str!("../examples/standing_talk.json")).unwrap().frames[0];
    let motion = vec![pose; 108_001];
    let e = cinecam::director::direct(
        &motion,
        &cinecam::director::Emotion::Constant(1.0),
        &cinecam::Placement::default(),
        &cinecam::Intrinsics::default(),
        &Default::default(),
    )
    .unwrap_err();
    assert_eq!(e.kind, cinecam::ErrorKind::InvalidLength);
    assert!(e.message.contains("more than the maximum of 108000"), "{}", e.message);
}

// ---------------------------------------------------------------------------
// Row: NaN / Inf anywhere

#[test]
fn row_non_finite_values() {
    let f = fixture();
    let a = adjustor();
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let mut cam = f.camera;
        cam[2] = bad;
        expect(project(&f.intr, &cam, &f.pose), CINECAM_STATUS_NON_FINITE, "cinecam_project_pose", "camera[2] (z) is");
        expect(adjust(a, &f.intr, &cam, &f.pose).0, CINECAM_STATUS_NON_FINITE, "cinecam_exact_adjust", "camera[2] (z) is");
        let mut pose = f.pose.clone();
        pose[20 * 6 + 5] = bad;
        expect(evaluate(&f.intr, &f.camera, &pose).0, CINECAM_STATUS_NON_FINITE, "cinecam_evaluate_composition", "pose[20]");
        expect(adjust(a, &f.intr, &f.camera, &pose).0, CINECAM_STATUS_NON_FINITE, "cinecam_exact_adjust", "(roll) is");
        // Intrinsics and options are range-checked, so a NaN there is an invalid argument.
        let mut intr = f.intr;
        intr.near_clip_m = bad;
        expect(project(&intr, &f.camera, &f.pose), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_project_pose", "intrinsics.near_clip_m is");
        let mut o = unsafe { std::mem::zeroed() };
        unsafe { cinecam_adjust_options_default(&mut o) };
        o.tolerance_px = bad;
        let mut h = std::ptr::dangling_mut();
        expect(unsafe { cinecam_exact_adjustor_new(&o, &mut h) }, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_exact_adjustor_new", "adjust options.tolerance_px is");
        assert!(h.is_null());
    }
    // Trajectory cameras.
    let (_, scene) = parse(&f.scene_json);
    let mut cams: Vec<f32> = (0..f.frames).flat_map(|_| f.camera).collect();
    cams[6 + 4] = f32::NAN;
    let mut n = 0;
    let s = unsafe { cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n) };
    expect(s, CINECAM_STATUS_NON_FINITE, "cinecam_trajectory_to_json", "cameras[1][4] (pitch) is NaN");
    unsafe { cinecam_scene_free(scene) };
    // JSON has no NaN; a number beyond f32 is refused by name.
    let (s, _) = parse(&scene_with("", &one_frame()).replace("[0,1.5,4,180,5,0]", "[0,1.5,4e39,180,5,0]"));
    expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "camera[2]: 4000000000000000000000000000000000000000 does not fit a 32-bit float");
    let (s, _) = parse(&scene_with("", &one_frame()).replace("[0,1.5,4,180,5,0]", "[0,1.5,NaN,180,5,0]"));
    expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "line 1, column");
    unsafe { cinecam_exact_adjustor_free(a) };
}

#[test]
fn row_huge_finite_values_never_give_non_finite_results() {
    // 1e30 m is finite, so it is accepted; the projection must not turn it into NaN
    // pixels on frame or a NaN camera (silently wrong results).
    let f = fixture();
    let a = adjustor();
    for v in [1e30f32, -1e30, f32::MAX, f32::MIN] {
        for axis in 0..6 {
            let mut cam = f.camera;
            cam[axis] = v;
            // Pixels of a camera 1e30 m away overflow: refused (the net in `guard`), never inf.
            let s = project(&f.intr, &cam, &f.pose);
            assert!(matches!(s, CINECAM_STATUS_OK | CINECAM_STATUS_NON_FINITE), "{s:?}: {}", message());
            let (s, c) = evaluate(&f.intr, &cam, &f.pose);
            assert_eq!(s, CINECAM_STATUS_OK);
            if c.has_body_centre == 1 {
                assert!(c.rotsft_px.is_finite() && c.body_centre_px.iter().all(|x| x.is_finite()));
            }
            let (s, out) = adjust(a, &f.intr, &cam, &f.pose);
            assert!(matches!(s, CINECAM_STATUS_OK | CINECAM_STATUS_NO_JOINT_ON_FRAME | CINECAM_STATUS_INVALID_ARGUMENT), "{s:?}: {}", message());
            if s == CINECAM_STATUS_OK {
                assert!(out.iter().all(|x| x.is_finite()), "camera {cam:?} adjusted to {out:?}");
            }
        }
    }
    unsafe { cinecam_exact_adjustor_free(a) };
}

// ---------------------------------------------------------------------------
// Row: E < EMOTION_MIN (0.05) or E > EMOTION_MAX (3), the same range everywhere a scene can go

#[test]
fn row_emotion_out_of_range() {
    assert_eq!((cinecam::limits::EMOTION_MIN, cinecam::limits::EMOTION_MAX), (0.05, 3.0));
    for e in ["0", "-1", "0.01", "0.049", "3.0001", "1e30"] {
        let (s, _) = parse(&scene_with(&format!("\"emotion\":{e},"), &one_frame()));
        expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "emotion: expected 0.05 <= E <= 3");
    }
    for e in ["0.05", "1", "3"] {
        let (s, scene) = parse(&scene_with(&format!("\"emotion\":{e},"), &one_frame()));
        expect(s, CINECAM_STATUS_OK, "", "");
        unsafe { cinecam_scene_free(scene) };
    }
    let e = cinecam::limits::check_emotion(3.5, "emotion").unwrap_err();
    assert_eq!(e.kind, cinecam::ErrorKind::InvalidArgument);
}

// ---------------------------------------------------------------------------
// Row: degenerate intrinsics

#[test]
fn row_degenerate_intrinsics() {
    let f = fixture();
    let cases: [(fn(&mut cinecam_intrinsics), &str); 11] = [
        (|i| i.focal_length_mm = 0.0, "intrinsics.focal_length_mm is 0; expected a finite number > 0"),
        (|i| i.focal_length_mm = -35.0, "intrinsics.focal_length_mm is -35"),
        (|i| i.sensor_width_mm = 0.0, "intrinsics.sensor_width_mm is 0"),
        (|i| i.sensor_height_mm = -1.0, "intrinsics.sensor_height_mm is -1"),
        (|i| i.width_px = 0, "intrinsics.width_px is 0; expected 1..=16384"),
        (|i| i.height_px = 16385, "intrinsics.height_px is 16385"),
        (|i| i.gate_fit = 4, "intrinsics.gate_fit is 4; expected 0..=3"),
        (|i| i.near_clip_m = 0.0, "intrinsics.near_clip_m is 0"),
        (|i| i.sensor_width_mm = f32::INFINITY, "intrinsics.sensor_width_mm is inf"),
        (|i| i.sensor_width_mm = 1e-45, "gives a field of view of 0 x 0 degrees"),
        (|i| i.focal_length_mm = 1e-42, "expected both strictly between 0 and 180"),
    ];
    let a = adjustor();
    for (break_it, needle) in cases {
        let mut intr = f.intr;
        break_it(&mut intr);
        let (mut v, mut h) = (0.0, 0.0);
        expect(unsafe { cinecam_intrinsics_fov(&intr, &mut v, &mut h) }, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_intrinsics_fov", needle);
        expect(project(&intr, &f.camera, &f.pose), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_project_pose", needle);
        expect(evaluate(&intr, &f.camera, &f.pose).0, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_evaluate_composition", needle);
        expect(adjust(a, &intr, &f.camera, &f.pose).0, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_exact_adjust", needle);
    }
    // In a scene file they are parse errors naming the field.
    for (field, needle) in [
        (r#""intrinsics":{"focal_length_mm":0},"#, "intrinsics.focal_length_mm is 0"),
        (r#""intrinsics":{"resolution_px":[0,1080]},"#, "intrinsics.resolution_px[0]: expected a whole number of pixels in 1..=16384, got 0"),
        (r#""intrinsics":{"gate_fit":"none"},"#, "intrinsics.gate_fit: unknown gate fit \"none\""),
    ] {
        let (s, _) = parse(&scene_with(field, &one_frame()));
        expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", needle);
    }
    unsafe { cinecam_exact_adjustor_free(a) };
}

// ---------------------------------------------------------------------------
// Row: bad adjust options

#[test]
fn row_adjust_options_out_of_range() {
    let mut o: cinecam_adjust_options = unsafe { std::mem::zeroed() };
    unsafe { cinecam_adjust_options_default(&mut o) };
    for (break_it, needle) in [
        ((|o: &mut cinecam_adjust_options| o.body_sigma_m = 0.0) as fn(&mut _), "body_sigma_m is 0; expected a finite number > 0"),
        (|o| o.max_translation_m = -1.0, "max_translation_m is -1; expected a finite number >= 0"),
        (|o| o.clearance_m = f32::NAN, "clearance_m is NaN"),
    ] {
        let mut bad = o;
        break_it(&mut bad);
        let mut h = std::ptr::dangling_mut();
        expect(unsafe { cinecam_exact_adjustor_new(&bad, &mut h) }, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_exact_adjustor_new", needle);
        assert!(h.is_null());
        let f = fixture();
        let mut c = unsafe { std::mem::zeroed() };
        let s = unsafe { cinecam_evaluate_composition(&f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, &bad, &mut c) };
        expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_evaluate_composition", needle);
    }
}

// ---------------------------------------------------------------------------
// Row: a focal range out of range (cinecam_exact_adjust_zoom)

#[test]
fn row_focal_range_out_of_range() {
    let f = fixture();
    let a = adjustor();
    for (range, needle) in [
        ([0.0, 50.0], "the focal range [focal_min_mm, focal_max_mm] is [0, 50] mm (each must be within 1..=2000 mm); expected focal lengths in mm with 1 <= min <= max <= 2000"),
        ([18.0, 2500.0], "is [18, 2500] mm (each must be within 1..=2000 mm)"),
        ([135.0, 18.0], "is [135, 18] mm (min is larger than max)"),
        ([f32::NAN, 135.0], "is [NaN, 135] mm (both must be finite)"),
        ([18.0, f32::INFINITY], "is [18, inf] mm (both must be finite)"),
        ([-18.0, 135.0], "each must be within 1..=2000 mm"),
    ] {
        let (s, out, focal, _) = adjust_zoom(a, &f.intr, &f.camera, &f.pose, range);
        expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_exact_adjust_zoom", needle);
        assert_eq!((out, focal), ([0.0; 6], -1.0), "nothing is written on refusal");
    }
    // The other inputs are checked as cinecam_exact_adjust checks them.
    let mut nan = f.camera;
    nan[2] = f32::NAN;
    expect(adjust_zoom(a, &f.intr, &nan, &f.pose, [18.0, 135.0]).0, CINECAM_STATUS_NON_FINITE, "cinecam_exact_adjust_zoom", "camera[2] (z) is NaN");
    expect(adjust_zoom(a, &f.intr, &f.camera[..5], &f.pose, [18.0, 135.0]).0, CINECAM_STATUS_INVALID_LENGTH, "cinecam_exact_adjust_zoom", "camera: expected 6");
    let mut away = f.camera;
    away[3] += 180.0;
    expect(adjust_zoom(a, &f.intr, &away, &f.pose, [18.0, 135.0]).0, CINECAM_STATUS_NO_JOINT_ON_FRAME, "cinecam_exact_adjust_zoom", "no joint of the actor is on frame");
    // A single focal length is a valid range, and a valid call clears the message.
    let (s, _, focal, r) = adjust_zoom(a, &f.intr, &f.camera, &f.pose, [50.0, 50.0]);
    expect(s, CINECAM_STATUS_OK, "", "");
    assert!(focal == f.intr.focal_length_mm || (focal == 50.0 && r.method == CINECAM_ADJUST_METHOD_ZOOM), "{focal} {}", r.method);
    // A trailing-cut close-up (85 mm) that only a zoom solves: the export gives the Rust adjuster's bits.
    let pose = cinecam::poses::build_pose(&cinecam::poses::PoseParams::neutral(cinecam::poses::PoseKind::Standing)).to_flat();
    let camera = [-0.57, 1.71, -1.92, 8.0, 11.0, 0.0];
    let intr = cinecam_intrinsics { focal_length_mm: 85.0, ..f.intr };
    let (s, out, focal, r) = adjust_zoom(a, &intr, &camera, &pose, [18.0, 135.0]);
    expect(s, CINECAM_STATUS_OK, "", "");
    let rust = cinecam::ExactAdjuster::new(cinecam::AdjustOptions { focal_range_mm: Some([18.0, 135.0]), ..Default::default() })
        .unwrap()
        .adjust(&cinecam::pose::Pose::from_flat(&pose, "pose").unwrap(), &cinecam::Placement::from_array(camera), &cinecam::intrinsics::Intrinsics { focal_length_mm: 85.0, ..Default::default() })
        .unwrap();
    assert_eq!((out, focal, r.method, r.solved), (rust.placement.to_array(), rust.focal_length_mm, CINECAM_ADJUST_METHOD_ZOOM, 1));
    assert!(focal > 85.0 && focal <= 135.0);
    let (s, _, focal, r) = adjust_zoom(a, &intr, &camera, &pose, [18.0, 86.0]);
    assert_eq!((s, focal, r.solved), (CINECAM_STATUS_OK, 85.0, 0), "a range that stops short: unsolved, lens kept");
    unsafe { cinecam_exact_adjustor_free(a) };
}

// ---------------------------------------------------------------------------
// Row: a camera with nothing on frame, and a camera inside the actor

#[test]
fn row_no_joint_on_frame() {
    let f = fixture();
    let a = adjustor();
    let mut away = f.camera;
    away[3] += 180.0;
    expect(adjust(a, &f.intr, &away, &f.pose).0, CINECAM_STATUS_NO_JOINT_ON_FRAME, "cinecam_exact_adjust", "no joint of the actor is on frame");
    // Projection and composition still succeed: nothing visible is a valid answer there.
    expect(project(&f.intr, &away, &f.pose), CINECAM_STATUS_OK, "", "");
    let (s, c) = evaluate(&f.intr, &away, &f.pose);
    expect(s, CINECAM_STATUS_OK, "", "");
    assert!(c.has_body_centre == 0 && c.visible_count == 0 && c.rotsft_px == -1.0);
    unsafe { cinecam_exact_adjustor_free(a) };
}

#[test]
fn row_camera_inside_the_actor() {
    let f = fixture();
    let a = adjustor();
    let pose = cinecam::Pose::from_flat(&f.pose, "pose").unwrap();
    // Put the camera 5 cm behind the Spine joint, looking at the Head.
    let spine = pose.position(cinecam::skeleton::Joint::Spine);
    let head = pose.position(cinecam::skeleton::Joint::Head);
    let inside = cinecam::Placement::looking_at(spine + glam::Vec3::new(0.0, 0.0, 0.05), head).to_array();
    let (s, _) = adjust(a, &f.intr, &inside, &f.pose);
    expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_exact_adjust", "inside the actor");
    assert!(message().contains("clearance_m"), "{}", message());
    // Projection/composition describe what such a camera sees and do not refuse it.
    expect(project(&f.intr, &inside, &f.pose), CINECAM_STATUS_OK, "", "");
    // With clearance_m = 0 the caller opts out of the check.
    let mut o: cinecam_adjust_options = unsafe { std::mem::zeroed() };
    unsafe { cinecam_adjust_options_default(&mut o) };
    o.clearance_m = 0.0;
    let mut lax = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_exact_adjustor_new(&o, &mut lax) }, CINECAM_STATUS_OK);
    // ... and gets what every caller got before the check existed: a "solved" pan/tilt
    // that leaves the camera where it was, inside the body.
    let mut out = [0.0f32; 6];
    let mut r: cinecam_adjust_report = unsafe { std::mem::zeroed() };
    let s = unsafe { cinecam_exact_adjust(lax, &f.intr, inside.as_ptr(), 6, f.pose.as_ptr(), 126, out.as_mut_ptr(), 6, &mut r) };
    println!("clearance_m = 0, camera inside: {s:?}, method {}, solved {}, moved {} m, out {out:?}", r.method, r.solved, r.adjdis_m);
    assert!(matches!(s, CINECAM_STATUS_OK | CINECAM_STATUS_NO_JOINT_ON_FRAME), "{s:?}: {}", message());
    unsafe {
        cinecam_exact_adjustor_free(lax);
        cinecam_exact_adjustor_free(a);
    }
}

// ---------------------------------------------------------------------------
// Row: malformed JSON

#[test]
fn row_malformed_json() {
    let good = scene_with("", &one_frame());
    let deep = format!("{}{}", "[".repeat(10_000), "]".repeat(10_000));
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (b"".to_vec(), "line 1, column 0: EOF while parsing"),
        (b"{\"format\": ".to_vec(), "line 1, column 11"),
        (good[..good.len() / 2].as_bytes().to_vec(), "EOF while parsing"),
        (b"{\"format\":\"cinecam-scene\",\"version\":1,\"camera\":[0,0,0,0,0,\"x\"],\"actor\":{\"frames\":[]}}".to_vec(), "camera[5]: expected a number, got a string"),
        (good.replace("cinecam-scene", "cinecam-trajectory").into_bytes(), "format: expected \"cinecam-scene\""),
        (good.replace("\"version\":1", "\"version\":2").into_bytes(), "version: this build reads version 1, got 2"),
        (good.replace(",\"camera\":[0,1.5,4,180,5,0]", "").into_bytes(), "scene: missing required field \"camera\""),
        (good.replace("[0,1,0,0,0,0]]]", "[0,1,0,0,0]]]").into_bytes(), "actor.frames[0][20]: expected 6 numbers, got 5"),
        (scene_with("\"fps\":0,", &one_frame()).into_bytes(), "fps: expected a frame rate from 1 to 1000, got 0"),
        (b"[1,2,3]".to_vec(), "scene: expected an object, got an array"),
        (b"{\"format\":\"cinecam-scene\xff\"}".to_vec(), "json is not UTF-8 at byte 24"),
        (deep.into_bytes(), "recursion limit exceeded"),
    ];
    for (bytes, needle) in cases {
        let mut scene = std::ptr::dangling_mut();
        let s = unsafe { cinecam_scene_from_json(bytes.as_ptr().cast(), bytes.len(), &mut scene) };
        expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", needle);
        assert!(scene.is_null());
    }
}

// ---------------------------------------------------------------------------
// Row: malformed BVH (Rust API `cinecam::bvh::import_bvh`; the C ABI has no BVH import yet)

#[test]
fn row_malformed_bvh_rust_api() {
    use cinecam::bvh::{ImportOptions, import_bvh};
    let o = ImportOptions::default();
    let cases: [(&[u8], cinecam::ErrorKind); 5] = [
        (b"", cinecam::ErrorKind::Parse),
        (b"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n", cinecam::ErrorKind::Parse),
        (b"HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 99999999999\nFrame Time: 0.033\n", cinecam::ErrorKind::Parse),
        (b"\xff\xfe\x00garbage", cinecam::ErrorKind::Parse),
        (b"HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.033\n0 0 0\n", cinecam::ErrorKind::Parse),
    ];
    for (text, kind) in cases {
        let e = import_bvh(text, &o).unwrap_err();
        assert_eq!(e.kind, kind, "{}", e.message);
        assert!(!e.message.is_empty());
    }
}

// ---------------------------------------------------------------------------
// Row: wrong ABI version

#[test]
fn row_wrong_abi_version() {
    expect(cinecam_check_abi(CINECAM_ABI_VERSION), CINECAM_STATUS_OK, "", "");
    assert_eq!(cinecam_abi_version(), CINECAM_ABI_VERSION);
    for v in [0, CINECAM_ABI_VERSION + 1, u32::MAX] {
        expect(cinecam_check_abi(v), CINECAM_STATUS_ABI_MISMATCH, "cinecam_check_abi", &format!("built for ABI {v}, this library is ABI {CINECAM_ABI_VERSION}"));
    }
}

// ---------------------------------------------------------------------------
// Row: buffer too small

#[test]
fn row_buffer_too_small() {
    let f = fixture();
    let (_, scene) = parse(&f.scene_json);
    let cams: Vec<f32> = (0..f.frames).flat_map(|_| f.camera).collect();
    let mut needed = 0;
    let s = unsafe { cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut needed) };
    expect(s, CINECAM_STATUS_BUFFER_TOO_SMALL, "cinecam_trajectory_to_json", "buffer holds 0 bytes");
    assert!(needed > 100);
    // One byte short (room for the JSON but not the NUL): refused, buffer untouched, size reported.
    let mut buf = vec![0xAAu8; needed];
    let mut written = 0;
    let s = unsafe { cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), buf.as_mut_ptr().cast(), buf.len(), &mut written) };
    expect(s, CINECAM_STATUS_BUFFER_TOO_SMALL, "cinecam_trajectory_to_json", &format!("the trajectory needs {}", needed + 1));
    assert_eq!(written, needed);
    assert!(buf.iter().all(|b| *b == 0xAA), "a refused call must not write into the buffer");
    buf.push(0xAA);
    let s = unsafe { cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), buf.as_mut_ptr().cast(), buf.len(), &mut written) };
    expect(s, CINECAM_STATUS_OK, "", "");
    assert_eq!(buf[needed], 0);
    unsafe { cinecam_scene_free(scene) };
}

// ---------------------------------------------------------------------------
// Row: a bug inside cinecam (a panic) -> INTERNAL_ERROR, never an unwind into the host

#[cfg(feature = "test-hooks")]
#[test]
fn row_internal_error_forced_panic_through_every_guarded_export() {
    use cinecam::ffi::test_hooks::cinecam_debug_force_panic;
    let f = fixture();
    let a = adjustor();
    let (_, scene) = parse(&f.scene_json);
    let cams: Vec<f32> = (0..f.frames).flat_map(|_| f.camera).collect();
    let m = models();
    let mo = motion(&f, f.frames);
    let e = [1.0f32];
    let g_bytes = common::random_g(0.0, 1);
    let psi_bytes = common::random_psi(1);
    let bvh = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/bvh_import/cmu_6frames.bvh")).unwrap()[1..].to_vec();
    let path = std::ffi::CString::new(concat!(env!("CARGO_MANIFEST_DIR"), "/models/g.safetensors")).unwrap();
    let (mut traj, mut ds, mut gs, mut ls) = (std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut(), std::ptr::null_mut());
    unsafe {
        assert_eq!(cinecam_trajectory_new(cams.as_ptr(), cams.len(), 30.0, &mut traj), CINECAM_STATUS_OK);
        assert_eq!(cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 0, 1, 0.0, &mut ds), CINECAM_STATUS_OK);
        assert_eq!(cinecam_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 1, &mut gs), CINECAM_STATUS_OK);
        assert_eq!(cinecam_generator_live_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 1, &mut ls), CINECAM_STATUS_OK);
    }
    // Keep the hook quiet for the forced panics only (the hook is process-wide and other
    // tests run in parallel, so it stays installed and forwards every other panic).
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !info.payload_as_str().is_some_and(|s| s.contains("(test hook)")) {
            hook(info)
        }
    }));
    cinecam_debug_force_panic(1);
    let calls: Vec<(&str, Box<dyn Fn() -> cinecam_status>)> = unsafe {
        vec![
            ("cinecam_check_abi", Box::new(|| cinecam_check_abi(CINECAM_ABI_VERSION))),
            ("cinecam_intrinsics_default", Box::new(|| { let mut i = std::mem::zeroed(); cinecam_intrinsics_default(&mut i) })),
            ("cinecam_intrinsics_fov", Box::new(|| { let (mut v, mut h) = (0.0, 0.0); cinecam_intrinsics_fov(&f.intr, &mut v, &mut h) })),
            ("cinecam_adjust_options_default", Box::new(|| { let mut o = std::mem::zeroed(); cinecam_adjust_options_default(&mut o) })),
            ("cinecam_project_pose", Box::new(|| project(&f.intr, &f.camera, &f.pose))),
            ("cinecam_evaluate_composition", Box::new(|| evaluate(&f.intr, &f.camera, &f.pose).0)),
            ("cinecam_exact_adjustor_new", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_exact_adjustor_new(std::ptr::null(), &mut h); assert!(h.is_null()); s })),
            ("cinecam_exact_adjust", Box::new(|| adjust(a, &f.intr, &f.camera, &f.pose).0)),
            ("cinecam_exact_adjust_zoom", Box::new(|| adjust_zoom(a, &f.intr, &f.camera, &f.pose, [18.0, 135.0]).0)),
            ("cinecam_scene_from_json", Box::new(|| {
                let mut sc = std::ptr::null_mut();
                let s = cinecam_scene_from_json(f.scene_json.as_ptr().cast(), f.scene_json.len(), &mut sc);
                assert!(sc.is_null());
                s
            })),
            ("cinecam_scene_get_info", Box::new(|| { let mut i = std::mem::zeroed(); cinecam_scene_get_info(scene, &mut i) })),
            ("cinecam_scene_get_frames", Box::new(|| { let mut v = vec![0.0; f.frames * 126]; cinecam_scene_get_frames(scene, v.as_mut_ptr(), v.len()) })),
            ("cinecam_trajectory_to_json", Box::new(|| { let mut n = 0; cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n) })),
            // ψ and G (src/ffi/models.rs); constructors must leave *out untouched (NULL here).
            ("cinecam_adjustor_new_default", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_adjustor_new_default(&mut h); assert!(h.is_null()); s })),
            ("cinecam_adjustor_new_from_bytes", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_adjustor_new_from_bytes(psi_bytes.as_ptr(), psi_bytes.len(), &mut h); assert!(h.is_null()); s })),
            ("cinecam_adjustor_new_from_file", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_adjustor_new_from_file(path.as_ptr(), &mut h); assert!(h.is_null()); s })),
            ("cinecam_adjustor_metadata_json", Box::new(|| { let mut n = 0; cinecam_adjustor_metadata_json(m.psi, std::ptr::null_mut(), 0, &mut n) })),
            ("cinecam_adjust", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_adjust(m.psi, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, o.as_mut_ptr(), 6, std::ptr::null_mut()) })),
            ("cinecam_adjust_batch", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_adjust_batch(m.psi, &f.intr, 1, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, o.as_mut_ptr(), 6) })),
            ("cinecam_generator_new_default", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_generator_new_default(&mut h); assert!(h.is_null()); s })),
            ("cinecam_generator_new_from_bytes", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_generator_new_from_bytes(g_bytes.as_ptr(), g_bytes.len(), &mut h); assert!(h.is_null()); s })),
            ("cinecam_generator_new_from_file", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_generator_new_from_file(path.as_ptr(), &mut h); assert!(h.is_null()); s })),
            ("cinecam_generator_with_precision", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_generator_with_precision(m.g, CINECAM_PRECISION_BF16, &mut h); assert!(h.is_null()); s })),
            ("cinecam_generator_metadata_json", Box::new(|| { let mut n = 0; cinecam_generator_metadata_json(m.g, std::ptr::null_mut(), 0, &mut n) })),
            ("cinecam_generate", Box::new(|| { let mut o = vec![0.0f32; f.frames * 6]; generate(m.g, &f, &mo, &e, 0, &mut o) })),
            ("cinecam_generate_batch", Box::new(|| {
                let mut o = vec![0.0f32; f.frames * 6];
                cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, 1, f.frames, mo.as_ptr(), mo.len(), e.as_ptr(), 1, f.camera.as_ptr(), 6, 1, 0, 2, o.as_mut_ptr(), o.len())
            })),
            ("cinecam_stream_new", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 1, &mut h); assert!(h.is_null()); s })),
            ("cinecam_stream_push", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_stream_push(gs, f.pose.as_ptr(), 126, o.as_mut_ptr(), 6) })),
            ("cinecam_stream_reset", Box::new(|| cinecam_stream_reset(gs))),
            // Whole shots (src/ffi/shots.rs).
            ("cinecam_scene_from_bvh", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_scene_from_bvh(bvh.as_ptr(), bvh.len(), 0.0, &mut h); assert!(h.is_null()); s })),
            ("cinecam_direct", Box::new(|| { let mut o = vec![0.0f32; f.frames * 6]; cinecam_direct(&f.intr, mo.as_ptr(), mo.len(), e.as_ptr(), 1, f.camera.as_ptr(), 6, 0, 1, o.as_mut_ptr(), o.len()) })),
            ("cinecam_scene_generate", Box::new(|| { let mut o = vec![0.0f32; f.frames * 6]; cinecam_scene_generate(m.g, m.psi, scene, 1, o.as_mut_ptr(), o.len()) })),
            ("cinecam_scene_direct", Box::new(|| { let mut o = vec![0.0f32; f.frames * 6]; cinecam_scene_direct(std::ptr::null(), scene, 0, 1, o.as_mut_ptr(), o.len()) })),
            // The keep-in-frame guard (src/ffi/keep_in_frame.rs).
            ("cinecam_keep_in_frame_options_default", Box::new(|| { let mut o = std::mem::zeroed(); cinecam_keep_in_frame_options_default(&mut o) })),
            ("cinecam_keep_in_frame", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_keep_in_frame(&f.intr, std::ptr::null(), f.pose.as_ptr(), 126, f.camera.as_ptr(), 6, o.as_mut_ptr(), 6, std::ptr::null_mut()) })),
            ("cinecam_keep_in_frame_trajectory", Box::new(|| { let mut c = f.camera.to_vec(); cinecam_keep_in_frame_trajectory(&f.intr, std::ptr::null(), f.pose.as_ptr(), 126, c.as_mut_ptr(), 6, std::ptr::null_mut()) })),
            // Shot sizes (src/ffi/shot_size.rs).
            ("cinecam_frame_shot", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_frame_shot(&f.intr, f.pose.as_ptr(), 126, f.camera.as_ptr(), 6, CINECAM_SHOT_FULL, std::ptr::null(), o.as_mut_ptr(), 6, std::ptr::null_mut(), std::ptr::null_mut()) })),
            ("cinecam_measure_framing", Box::new(|| { let mut o = std::mem::zeroed(); cinecam_measure_framing(&f.intr, f.pose.as_ptr(), 126, f.camera.as_ptr(), 6, &mut o) })),
            ("cinecam_exact_adjust_shot", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_exact_adjust_shot(a, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, CINECAM_SHOT_FULL, std::ptr::null(), o.as_mut_ptr(), 6, std::ptr::null_mut(), std::ptr::null_mut()) })),
            // The live loop (src/ffi.rs, src/ffi/live_generator.rs).
            ("cinecam_trajectory_new", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_trajectory_new(cams.as_ptr(), cams.len(), 30.0, &mut h); assert!(h.is_null()); s })),
            ("cinecam_trajectory_duration", Box::new(|| { let mut d = 0.0; cinecam_trajectory_duration(traj, &mut d) })),
            ("cinecam_trajectory_sample", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_trajectory_sample(traj, 0.01, o.as_mut_ptr(), 6) })),
            ("cinecam_trajectory_bake", Box::new(|| { let mut n = 0; cinecam_trajectory_bake(traj, 30.0, 0.001, 0.05, std::ptr::null_mut(), 0, &mut n) })),
            ("cinecam_director_stream_new", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 0, 1, 0.0, &mut h); assert!(h.is_null()); s })),
            ("cinecam_director_stream_push", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_director_stream_push(ds, f.pose.as_ptr(), 126, 0.02, o.as_mut_ptr(), 6) })),
            ("cinecam_director_stream_reset", Box::new(|| cinecam_director_stream_reset(ds, std::ptr::null(), 0))),
            ("cinecam_director_stream_latency", Box::new(|| { let mut d = 0.0; cinecam_director_stream_latency(ds, &mut d) })),
            ("cinecam_generator_live_stream_new", Box::new(|| { let mut h = std::ptr::null_mut(); let s = cinecam_generator_live_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 1, &mut h); assert!(h.is_null()); s })),
            ("cinecam_generator_live_stream_push", Box::new(|| { let mut o = [0.0f32; 6]; cinecam_generator_live_stream_push(ls, f.pose.as_ptr(), 126, 0.02, o.as_mut_ptr(), 6) })),
            ("cinecam_generator_live_stream_reset", Box::new(|| cinecam_generator_live_stream_reset(ls, std::ptr::null(), 0))),
            ("cinecam_generator_live_stream_latency", Box::new(|| { let mut d = 0.0; cinecam_generator_live_stream_latency(ls, &mut d) })),
        ]
    };
    for (name, call) in &calls {
        let s = call();
        let m = message();
        assert_eq!(s, CINECAM_STATUS_INTERNAL_ERROR, "{name}");
        assert_eq!(m, format!("{name}: internal error (please report): forced panic in {name} (test hook)"));
    }
    cinecam_debug_force_panic(0);
    // The library is fully usable after a caught panic, streams included (a panic before
    // the body ran left them untouched).
    expect(cinecam_check_abi(CINECAM_ABI_VERSION), CINECAM_STATUS_OK, "", "");
    expect(adjust(a, &f.intr, &f.camera, &f.pose).0, CINECAM_STATUS_OK, "", "");
    unsafe {
        let mut o = [0.0f32; 6];
        expect(cinecam_stream_push(gs, f.pose.as_ptr(), 126, o.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
        expect(cinecam_director_stream_push(ds, f.pose.as_ptr(), 126, 0.0, o.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
        expect(cinecam_generator_live_stream_push(ls, f.pose.as_ptr(), 126, 0.0, o.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
        let mut o = vec![0.0f32; f.frames * 6];
        expect(generate(m.g, &f, &mo, &e, 0, &mut o), CINECAM_STATUS_OK, "", "");
    }
    // The guard list above covers every export in the header except the unguarded ones
    // audited in docs/ERRORS.md (version, abi_version, last_error_message, the frees, and
    // this hook, which is not in the header); an export in neither list fails the test.
    let header = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/include/cinecam.h")).unwrap();
    let functions: Vec<&str> = header
        .lines()
        .filter(|l| l.starts_with(|c: char| c.is_ascii_alphabetic()) && !l.starts_with("typedef"))
        .filter_map(|l| l.split_once('(').map(|(head, _)| head))
        .filter_map(|head| head.rsplit(' ').next())
        .map(|name| name.trim_start_matches('*'))
        .filter(|name| name.starts_with("cinecam_"))
        .collect();
    assert!(functions.len() >= 40, "the header walk found only {functions:?}");
    let unguarded = [
        "cinecam_version",
        "cinecam_abi_version",
        "cinecam_last_error_message",
        "cinecam_exact_adjustor_free",
        "cinecam_scene_free",
        "cinecam_adjustor_free",
        "cinecam_generator_free",
        "cinecam_stream_free",
        "cinecam_trajectory_free",
        "cinecam_director_stream_free",
        "cinecam_generator_live_stream_free",
    ];
    // Exports still waiting for their row here (empty: keep it so).
    const NOT_YET_COVERED: &[&str] = &[];
    for name in &functions {
        if NOT_YET_COVERED.contains(name) {
            println!("not yet in the forced-panic sweep: {name}");
            continue;
        }
        assert!(
            unguarded.contains(name) || calls.iter().any(|(n, _)| n == name),
            "{name} is exported but not in the forced-panic list: add it (and a row to docs/ERRORS.md)"
        );
    }
    drop(calls);
    unsafe {
        cinecam_scene_free(scene);
        cinecam_exact_adjustor_free(a);
        cinecam_trajectory_free(traj);
        cinecam_director_stream_free(ds);
        cinecam_stream_free(gs);
        cinecam_generator_live_stream_free(ls);
    }
}

/// Shot sizes through the C ABI: every size is framed and read back, keep returns the camera,
/// a focal range zooms, and refused input names the problem and writes nothing.
#[test]
fn rows_shot_size() {
    let f = fixture();
    let frame = |size: u32, range: Option<[f32; 2]>, out: &mut [f32; 6], focal: &mut f32, framing: &mut cinecam_framing| unsafe {
        let r = range.unwrap_or_default();
        cinecam_frame_shot(&f.intr, f.pose.as_ptr(), 126, f.camera.as_ptr(), 6, size, if range.is_some() { r.as_ptr() } else { std::ptr::null() }, out.as_mut_ptr(), 6, focal, framing)
    };
    let (mut out, mut focal, mut framing) = ([0.0f32; 6], 0.0f32, cinecam_framing::default());
    for size in [CINECAM_SHOT_LONG, CINECAM_SHOT_FULL, CINECAM_SHOT_MEDIUM_LONG, CINECAM_SHOT_MEDIUM, CINECAM_SHOT_MEDIUM_CLOSE, CINECAM_SHOT_CLOSE_UP] {
        expect(frame(size, None, &mut out, &mut focal, &mut framing), CINECAM_STATUS_OK, "", "");
        assert_eq!((framing.size, framing.cut_at_joint, focal), (size, -1, f.intr.focal_length_mm), "size {size}: {framing:?}");
        let mut measured = cinecam_framing::default();
        expect(unsafe { cinecam_measure_framing(&f.intr, f.pose.as_ptr(), 126, out.as_ptr(), 6, &mut measured) }, CINECAM_STATUS_OK, "", "");
        assert_eq!((measured.size, measured.has_headroom), (size, 1));
    }
    expect(frame(CINECAM_SHOT_KEEP, None, &mut out, &mut focal, &mut framing), CINECAM_STATUS_OK, "", "");
    assert_eq!(out, f.camera, "keep returns the camera as given");
    expect(frame(CINECAM_SHOT_CLOSE_UP, Some([18.0, 135.0]), &mut out, &mut focal, &mut framing), CINECAM_STATUS_OK, "", "");
    assert!(focal > f.intr.focal_length_mm && framing.size == CINECAM_SHOT_CLOSE_UP, "{focal} {framing:?}");
    // Refused: nothing written.
    let mut untouched = [7.0f32; 6];
    let s = unsafe { cinecam_frame_shot(&f.intr, f.pose.as_ptr(), 126, f.camera.as_ptr(), 6, 9, std::ptr::null(), untouched.as_mut_ptr(), 6, std::ptr::null_mut(), std::ptr::null_mut()) };
    expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_frame_shot", "size is 9; expected CINECAM_SHOT_KEEP (0)");
    let s = frame(CINECAM_SHOT_FULL, Some([135.0, 18.0]), &mut untouched, &mut focal, &mut framing);
    expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_frame_shot", "focal range is [135, 18] mm (min is larger than max)");
    let mut nan = f.pose.clone();
    nan[9] = f32::NAN;
    let s = unsafe { cinecam_frame_shot(&f.intr, nan.as_ptr(), 126, f.camera.as_ptr(), 6, CINECAM_SHOT_FULL, std::ptr::null(), untouched.as_mut_ptr(), 6, std::ptr::null_mut(), std::ptr::null_mut()) };
    assert_eq!(s, CINECAM_STATUS_NON_FINITE);
    let wide = cinecam_intrinsics { focal_length_mm: 10.0, ..f.intr };
    let s = unsafe { cinecam_frame_shot(&wide, f.pose.as_ptr(), 126, f.camera.as_ptr(), 6, CINECAM_SHOT_CLOSE_UP, std::ptr::null(), untouched.as_mut_ptr(), 6, std::ptr::null_mut(), std::ptr::null_mut()) };
    expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_frame_shot", "give a focal range");
    assert_eq!(untouched, [7.0f32; 6], "refused calls write nothing");
    // The whole pipeline with the exact adjuster: the size, on the third, no joint-line cut.
    let mut adjustor = std::ptr::null_mut();
    expect(unsafe { cinecam_exact_adjustor_new(std::ptr::null(), &mut adjustor) }, CINECAM_STATUS_OK, "", "");
    for size in [CINECAM_SHOT_FULL, CINECAM_SHOT_MEDIUM, CINECAM_SHOT_CLOSE_UP] {
        let mut report = unsafe { std::mem::zeroed::<cinecam_adjust_report>() };
        let s = unsafe { cinecam_exact_adjust_shot(adjustor, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, size, std::ptr::null(), out.as_mut_ptr(), 6, &mut focal, &mut report) };
        expect(s, CINECAM_STATUS_OK, "", "");
        let mut measured = cinecam_framing::default();
        expect(unsafe { cinecam_measure_framing(&f.intr, f.pose.as_ptr(), 126, out.as_ptr(), 6, &mut measured) }, CINECAM_STATUS_OK, "", "");
        assert_eq!((measured.size, measured.cut_at_joint, focal), (size, -1, f.intr.focal_length_mm), "size {size}");
        assert!(report.solved == 1 && report.rotsft_after_px <= 1.0, "size {size}: {report:?}");
    }
    let s = unsafe { cinecam_exact_adjust_shot(adjustor, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, 7, std::ptr::null(), untouched.as_mut_ptr(), 6, std::ptr::null_mut(), std::ptr::null_mut()) };
    expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_exact_adjust_shot", "size is 7");
    assert_eq!(untouched, [7.0f32; 6]);
    unsafe { cinecam_exact_adjustor_free(adjustor) };
}

/// The keep-in-frame guard through the C ABI: it turns a camera that lost the actor, its
/// trajectory form reports what it did, and refused input leaves the caller's cameras untouched.
#[test]
fn rows_keep_in_frame_guard() {
    let f = fixture();
    let mut options = unsafe { std::mem::zeroed::<cinecam_keep_in_frame_options>() };
    expect(unsafe { cinecam_keep_in_frame_options_default(&mut options) }, CINECAM_STATUS_OK, "", "");
    assert_eq!((options.margin, options.knee), (0.05, 0.03));
    // The example's camera turned 40° away: the actor is off frame until the guard turns it back.
    let mut lost = f.camera;
    lost[3] += 40.0;
    let (mut out, mut pan_tilt) = ([0.0f32; 6], [0.0f32; 2]);
    let s = unsafe { cinecam_keep_in_frame(&f.intr, &options, f.pose.as_ptr(), 126, lost.as_ptr(), 6, out.as_mut_ptr(), 6, pan_tilt.as_mut_ptr()) };
    expect(s, CINECAM_STATUS_OK, "", "");
    assert!(pan_tilt[0] < -5.0 && pan_tilt[1].abs() < 0.5, "turned back left: {pan_tilt:?}");
    // About the camera's own up axis, so on this slightly pitched camera yaw moves a little more.
    assert!((out[3] - (lost[3] + pan_tilt[0])).abs() < 0.1, "yaw {} -> {} by the pan it reports", lost[3], out[3]);
    assert_eq!(out[..3], lost[..3], "the guard never moves the camera");
    // A trajectory of that camera and the example's own: one frame turned, the other untouched.
    let motion = [f.pose.clone(), f.pose.clone()].concat();
    let mut cameras = [lost, f.camera].concat();
    let mut report = cinecam_keep_in_frame_report::default();
    let s = unsafe { cinecam_keep_in_frame_trajectory(&f.intr, std::ptr::null(), motion.as_ptr(), motion.len(), cameras.as_mut_ptr(), cameras.len(), &mut report) };
    expect(s, CINECAM_STATUS_OK, "", "");
    assert_eq!((report.frames, report.corrected_frames), (2, 1));
    assert!((report.largest_correction_deg - pan_tilt[0].hypot(pan_tilt[1])).abs() < 1e-4, "{report:?}");
    assert_eq!(cameras[..6], out[..], "the same turn as one camera at a time");
    assert_eq!(cameras[6..], f.camera[..]);
    // Refused input: the status, the message's place, and the cameras as they were.
    let before = [lost, f.camera].concat();
    let run = |motion: &[f32], cameras: &mut Vec<f32>, options: *const cinecam_keep_in_frame_options, intr: *const cinecam_intrinsics| unsafe {
        cinecam_keep_in_frame_trajectory(intr, options, motion.as_ptr(), motion.len(), cameras.as_mut_ptr(), cameras.len(), std::ptr::null_mut())
    };
    let mut c = before.clone();
    expect(run(&motion, &mut c, std::ptr::null(), std::ptr::null()), CINECAM_STATUS_NULL_POINTER, "cinecam_keep_in_frame_trajectory", "intrinsics is NULL");
    let wide = cinecam_keep_in_frame_options { margin: 0.6, knee: 0.0 };
    expect(run(&motion, &mut c, &wide, &f.intr), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_keep_in_frame_trajectory", "keep-in-frame options.margin is 0.6");
    expect(run(&motion[..200], &mut c, std::ptr::null(), &f.intr), CINECAM_STATUS_INVALID_LENGTH, "cinecam_keep_in_frame_trajectory", "motion: expected T x 126 floats, got 200");
    let mut short = before[..6].to_vec();
    expect(run(&motion, &mut short, std::ptr::null(), &f.intr), CINECAM_STATUS_INVALID_LENGTH, "cinecam_keep_in_frame_trajectory", "cameras: expected 12 floats");
    let mut bad_pose = motion.clone();
    bad_pose[126 + 40] = f32::NAN;
    expect(run(&bad_pose, &mut c, std::ptr::null(), &f.intr), CINECAM_STATUS_NON_FINITE, "cinecam_keep_in_frame_trajectory", "motion[1]");
    let mut bad_camera = before.clone();
    bad_camera[6 + 4] = f32::INFINITY;
    let s = run(&motion, &mut bad_camera, std::ptr::null(), &f.intr);
    expect(s, CINECAM_STATUS_NON_FINITE, "cinecam_keep_in_frame_trajectory", "cameras[1]");
    assert_eq!(bad_camera[..6], before[..6], "the frame before the bad one was not turned");
    assert_eq!(c, before, "no refused call changed a camera");
    let s = unsafe { cinecam_keep_in_frame(&f.intr, std::ptr::null(), f.pose.as_ptr(), 125, lost.as_ptr(), 6, out.as_mut_ptr(), 6, std::ptr::null_mut()) };
    expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_keep_in_frame", "pose");
}

#[test]
fn the_message_is_per_thread_and_cleared_by_success() {
    assert_eq!(cinecam_check_abi(999), CINECAM_STATUS_ABI_MISMATCH);
    let other = std::thread::spawn(|| {
        assert_eq!(message(), "");
        assert_eq!(cinecam_check_abi(CINECAM_ABI_VERSION), CINECAM_STATUS_OK);
    });
    other.join().unwrap();
    assert!(message().contains("ABI 999"));
    assert_eq!(cinecam_check_abi(CINECAM_ABI_VERSION), CINECAM_STATUS_OK);
    assert_eq!(message(), "");
}

// ---------------------------------------------------------------------------
// Limits: bytes per frame (docs/ERRORS.md "Limits"), measured with a counting allocator.

mod alloc_count {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    pub struct Counting;

    thread_local! {
        static CURRENT: Cell<isize> = const { Cell::new(0) };
        static PEAK: Cell<isize> = const { Cell::new(0) };
    }

    fn add(d: isize) {
        let _ = CURRENT.try_with(|c| {
            let v = c.get() + d;
            c.set(v);
            let _ = PEAK.try_with(|p| p.set(p.get().max(v)));
        });
    }

    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, l: Layout) -> *mut u8 {
            add(l.size() as isize);
            unsafe { System.alloc(l) }
        }
        unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
            add(-(l.size() as isize));
            unsafe { System.dealloc(p, l) }
        }
        unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
            add(n as isize - l.size() as isize);
            unsafe { System.realloc(p, l, n) }
        }
    }

    /// Bytes still allocated on this thread after `f` (what its result keeps).
    pub fn net<R>(f: impl FnOnce() -> R) -> (R, usize) {
        let base = CURRENT.with(Cell::get);
        let r = f();
        (r, (CURRENT.with(Cell::get) - base).max(0) as usize)
    }

    /// Peak bytes allocated on this thread above the level at the start of `f`.
    pub fn peak<R>(f: impl FnOnce() -> R) -> (R, usize) {
        let base = CURRENT.with(Cell::get);
        PEAK.with(|p| p.set(base));
        let r = f();
        (r, (PEAK.with(Cell::get) - base).max(0) as usize)
    }
}

#[global_allocator]
static ALLOC: alloc_count::Counting = alloc_count::Counting;

/// The documented bounds (docs/ERRORS.md, "Limits"), bytes per frame.
const SCENE_PARSE_BYTES_PER_FRAME: usize = 12_000;
const SCENE_RETAINED_BYTES_PER_FRAME: usize = 1_024;
const TRAJECTORY_BYTES_PER_FRAME: usize = 6_000;
const DIRECTOR_BYTES_PER_FRAME: usize = 256;

#[test]
fn limits_memory_per_frame_is_bounded() {
    let s = cinecam::Scene::from_json(include_str!("../examples/walking_past.json")).unwrap();
    let frames = s.frames.len();
    let json = s.to_json();
    let (scene, parse_peak) = alloc_count::peak(|| parse(&json));
    assert_eq!(scene.0, CINECAM_STATUS_OK);
    let (twin, retained) = alloc_count::net(|| parse(&json));
    assert_eq!(twin.0, CINECAM_STATUS_OK);
    unsafe { cinecam_scene_free(twin.1) };
    let cams: Vec<f32> = (0..frames).flat_map(|_| s.camera.to_array()).collect();
    let (_, traj_peak) = alloc_count::peak(|| {
        let mut n = 0;
        let st = unsafe { cinecam_trajectory_to_json(scene.1, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n) };
        assert_eq!(st, CINECAM_STATUS_BUFFER_TOO_SMALL);
        n
    });
    let start = cinecam::ExactAdjuster::default().adjust(&s.frames[0], &s.camera, &s.intrinsics).unwrap().placement;
    let (_, director_peak) = alloc_count::peak(|| {
        cinecam::director::direct(&s.frames, &cinecam::director::Emotion::Constant(1.0), &start, &s.intrinsics, &Default::default()).unwrap()
    });
    let per = |b: usize| b / frames;
    println!(
        "bytes/frame: JSON text {}, parse peak {}, retained {}, trajectory peak {}, director peak {}",
        json.len() / frames,
        per(parse_peak),
        per(retained),
        per(traj_peak),
        per(director_peak)
    );
    assert!(per(parse_peak) <= SCENE_PARSE_BYTES_PER_FRAME, "parse peak {} B/frame", per(parse_peak));
    assert!(per(retained) <= SCENE_RETAINED_BYTES_PER_FRAME, "retained {} B/frame", per(retained));
    assert!(per(traj_peak) <= TRAJECTORY_BYTES_PER_FRAME, "trajectory {} B/frame", per(traj_peak));
    assert!(per(director_peak) <= DIRECTOR_BYTES_PER_FRAME, "director {} B/frame", per(director_peak));
    unsafe { cinecam_scene_free(scene.1) };
}

// ---------------------------------------------------------------------------
// Fuzz corpus replay and crash regressions (the fuzz entry points of fuzz/src/lib.rs).

fn corpus(target: &str) -> Vec<Vec<u8>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus").join(target);
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())).map(|e| e.unwrap().path()).collect();
    files.sort();
    assert!(!files.is_empty(), "{} has no seeds", dir.display());
    files.iter().map(|p| std::fs::read(p).unwrap()).collect()
}

/// Deterministic mutations of the seeds: byte flips, truncations, splices.
fn mutations(seeds: &[Vec<u8>], count: usize, seed: u64) -> Vec<Vec<u8>> {
    let mut rng = cinecam::rng::Rng::new(seed);
    (0..count)
        .map(|_| {
            let mut v = seeds[rng.below(seeds.len())].clone();
            for _ in 0..1 + rng.below(4) {
                if v.is_empty() {
                    v.push(rng.below(256) as u8);
                }
                match rng.below(4) {
                    0 => {
                        let i = rng.below(v.len());
                        v[i] = rng.below(256) as u8;
                    }
                    1 => v.truncate(rng.below(v.len())),
                    2 => {
                        let i = rng.below(v.len() + 1);
                        v.insert(i, b"0,-[]{}\"e9.\n "[rng.below(13)]);
                    }
                    _ => {
                        let other = &seeds[rng.below(seeds.len())];
                        let i = rng.below(v.len());
                        v.truncate(i);
                        v.extend_from_slice(&other[rng.below(other.len().max(1)).min(other.len())..]);
                    }
                }
            }
            v
        })
        .collect()
}

#[test]
fn fuzz_replay_scene_json() {
    let seeds = corpus("scene_json");
    for s in &seeds {
        fuzz_logic::scene_json(s);
    }
    for m in mutations(&seeds, 2000, 1) {
        fuzz_logic::scene_json(&m);
    }
}

#[test]
fn fuzz_replay_bvh_import() {
    let seeds = corpus("bvh_import");
    for s in &seeds {
        fuzz_logic::bvh_import(s);
    }
    for m in mutations(&seeds, 300, 2) {
        fuzz_logic::bvh_import(&m);
    }
}

#[test]
fn fuzz_replay_ffi_calls() {
    let seeds = corpus("ffi_calls");
    for s in &seeds {
        fuzz_logic::ffi_calls(s);
    }
    let mut rng = cinecam::rng::Rng::new(3);
    for _ in 0..1500 {
        let n = 1 + rng.below(96);
        let v: Vec<u8> = (0..n).map(|_| rng.below(256) as u8).collect();
        fuzz_logic::ffi_calls(&v);
    }
    for m in mutations(&seeds, 1500, 4) {
        fuzz_logic::ffi_calls(&m);
    }
}

// ---------------------------------------------------------------------------
// The neural API (ψ `cinecam_adjustor_*`, G `cinecam_generator_*`, `cinecam_stream_*`), the
// shot exports (`cinecam_scene_from_bvh`, `cinecam_direct`, `cinecam_scene_generate`,
// `cinecam_scene_direct`) and the live loop (`cinecam_trajectory_*`,
// `cinecam_director_stream_*`). Weight files come from tests/common (random, untrained).

mod common;

fn load_psi(bytes: &[u8]) -> (cinecam_status, *mut cinecam_adjustor) {
    let mut a = std::ptr::dangling_mut();
    let s = unsafe { cinecam_adjustor_new_from_bytes(bytes.as_ptr(), bytes.len(), &mut a) };
    if s != CINECAM_STATUS_OK {
        assert!(a.is_null(), "a failed load writes NULL to *out");
    }
    (s, a)
}

fn load_g(bytes: &[u8]) -> (cinecam_status, *mut cinecam_generator) {
    let mut g = std::ptr::dangling_mut();
    let s = unsafe { cinecam_generator_new_from_bytes(bytes.as_ptr(), bytes.len(), &mut g) };
    if s != CINECAM_STATUS_OK {
        assert!(g.is_null(), "a failed load writes NULL to *out");
    }
    (s, g)
}

/// A weight file with the tensors of `tensors` edited by `edit` (name, shape, f32 values).
fn edited_file(model: &str, sizes: serde_json::Value, tensors: &[(String, Vec<usize>)], edit: impl Fn(&mut Vec<(String, Vec<usize>, Vec<u8>, safetensors::Dtype)>), meta: impl Fn(&mut serde_json::Value)) -> Vec<u8> {
    let valid = common::weight_file(model, sizes, tensors, 0.0, 5);
    let st = safetensors::SafeTensors::deserialize(&valid).unwrap();
    let (_, header) = safetensors::SafeTensors::read_metadata(&valid).unwrap();
    let mut m: serde_json::Value = serde_json::from_str(&header.metadata().as_ref().unwrap()["cinecam"]).unwrap();
    meta(&mut m);
    let mut data: Vec<(String, Vec<usize>, Vec<u8>, safetensors::Dtype)> =
        st.tensors().into_iter().map(|(n, v)| (n, v.shape().to_vec(), v.data().to_vec(), v.dtype())).collect();
    data.sort_by(|a, b| a.0.cmp(&b.0));
    edit(&mut data);
    let views: Vec<(String, safetensors::tensor::TensorView)> =
        data.iter().map(|(n, s, b, d)| (n.clone(), safetensors::tensor::TensorView::new(*d, s.clone(), b).unwrap())).collect();
    let info = std::collections::HashMap::from([("cinecam".to_string(), m.to_string())]);
    safetensors::tensor::serialize(views, Some(info)).unwrap()
}

fn g_sizes() -> serde_json::Value {
    let s = common::SMALL_G;
    serde_json::json!({"P": s.p, "L": s.l, "H": s.h, "K": s.k})
}

fn g_file(edit: impl Fn(&mut Vec<(String, Vec<usize>, Vec<u8>, safetensors::Dtype)>), meta: impl Fn(&mut serde_json::Value)) -> Vec<u8> {
    edited_file("g", g_sizes(), &common::g_tensors(&common::SMALL_G), edit, meta)
}

fn psi_file(edit: impl Fn(&mut Vec<(String, Vec<usize>, Vec<u8>, safetensors::Dtype)>), meta: impl Fn(&mut serde_json::Value)) -> Vec<u8> {
    edited_file("psi", serde_json::json!({"A": 12, "B": 8, "F": 16}), &common::psi_tensors(12, 8, 16), edit, meta)
}

/// Both loaders on `bytes` (as ψ and as G) fail with `status` and `needle`.
#[track_caller]
fn refuse_weights(bytes: &[u8], status: cinecam_status, needle: &str, psi: bool, g: bool) {
    if psi {
        let (s, _) = load_psi(bytes);
        expect(s, status, "cinecam_adjustor_new_from_bytes", needle);
    }
    if g {
        let (s, _) = load_g(bytes);
        expect(s, status, "cinecam_generator_new_from_bytes", needle);
    }
}

#[test]
fn row_weight_files_truncated_or_corrupted() {
    let (g, psi) = (common::random_g(0.1, 1), common::random_psi(2));
    // The valid files load (and the harness's edit round-trips).
    let (s, h) = load_g(&g);
    expect(s, CINECAM_STATUS_OK, "", "");
    unsafe { cinecam_generator_free(h) };
    let (s, a) = load_psi(&psi);
    expect(s, CINECAM_STATUS_OK, "", "");
    unsafe { cinecam_adjustor_free(a) };
    let (s, h) = load_g(&g_file(|_| {}, |_| {}));
    expect(s, CINECAM_STATUS_OK, "", "");
    unsafe { cinecam_generator_free(h) };
    // Empty, a few bytes, cut inside the header, cut inside the data, one byte short.
    for file in [&g, &psi] {
        let header_len = u64::from_le_bytes(file[..8].try_into().unwrap()) as usize;
        for cut in [0, 3, 8, 8 + header_len / 2, 8 + header_len + 10, file.len() - 1] {
            let (s, _) = load_g(&file[..cut]);
            assert_eq!(s, CINECAM_STATUS_PARSE_ERROR, "cut at {cut}: {}", message());
            assert!(message().contains("truncated"), "{}", message());
            let (s, _) = load_psi(&file[..cut]);
            assert_eq!(s, CINECAM_STATUS_PARSE_ERROR, "cut at {cut}: {}", message());
        }
    }
    // A corrupted header: a flipped byte in the JSON, a header length beyond the file.
    let mut flipped = g.clone();
    flipped[9] ^= 0x20; // `{"` -> `{\x02`
    refuse_weights(&flipped, CINECAM_STATUS_PARSE_ERROR, "not a valid safetensors file", true, true);
    let mut long = g.clone();
    long[..8].copy_from_slice(&(g.len() as u64 * 4).to_le_bytes());
    refuse_weights(&long, CINECAM_STATUS_PARSE_ERROR, "truncated", true, true);
    // Not a safetensors file at all; a safetensors file that is not cinecam's.
    refuse_weights(b"this is not a weight file", CINECAM_STATUS_PARSE_ERROR, "not a valid safetensors file", true, true);
    let foreign = safetensors::tensor::serialize(Vec::<(String, safetensors::tensor::TensorView)>::new(), None).unwrap();
    refuse_weights(&foreign, CINECAM_STATUS_PARSE_ERROR, "no \"cinecam\" entry", true, true);
    let not_json = edited_file("g", g_sizes(), &common::g_tensors(&common::SMALL_G), |_| {}, |m| *m = serde_json::json!("x"));
    refuse_weights(&not_json, CINECAM_STATUS_PARSE_ERROR, "expected format \"cinecam-weights\" version 1", true, true);
}

#[test]
fn row_weight_files_mismatched() {
    use safetensors::Dtype;
    // Wrong format version, wrong format name.
    refuse_weights(&g_file(|_| {}, |m| m["version"] = 2.into()), CINECAM_STATUS_PARSE_ERROR, "expected format \"cinecam-weights\" version 1, got \"cinecam-weights\" 2", false, true);
    refuse_weights(&psi_file(|_| {}, |m| m["format"] = "onnx".into()), CINECAM_STATUS_PARSE_ERROR, "expected format \"cinecam-weights\" version 1, got \"onnx\" 1", true, false);
    // The wrong model kind: a G file given to ψ and the other way round.
    refuse_weights(&common::random_g(0.0, 1), CINECAM_STATUS_PARSE_ERROR, "this file holds model \"g\", expected \"psi\"", true, false);
    refuse_weights(&common::random_psi(1), CINECAM_STATUS_PARSE_ERROR, "this file holds model \"psi\", expected \"g\"", false, true);
    // Wrong dtype (F16 bytes under an F32 name).
    let f16 = |d: &mut Vec<(String, Vec<usize>, Vec<u8>, Dtype)>| {
        let t = d.iter_mut().find(|t| t.0 == "g.dec.head2.bias").unwrap();
        t.2.truncate(t.2.len() / 2);
        t.3 = Dtype::F16;
    };
    refuse_weights(&g_file(f16, |_| {}), CINECAM_STATUS_PARSE_ERROR, "tensor g.dec.head2.bias is F16, expected F32", false, true);
    // Wrong shape (the right number of values, transposed).
    let transposed = |d: &mut Vec<(String, Vec<usize>, Vec<u8>, Dtype)>| {
        let t = d.iter_mut().find(|t| t.0 == "psi.fuse2.weight").unwrap();
        t.1.reverse();
    };
    refuse_weights(&psi_file(transposed, |_| {}), CINECAM_STATUS_PARSE_ERROR, "tensor psi.fuse2.weight has shape [16, 6], expected [6, 16]", true, false);
    // Metadata sizes that do not match the tensors.
    refuse_weights(&g_file(|_| {}, |m| m["sizes"]["H"] = 13.into()), CINECAM_STATUS_PARSE_ERROR, "has shape", false, true);
    refuse_weights(&g_file(|_| {}, |m| m["sizes"]["H"] = 0.into()), CINECAM_STATUS_PARSE_ERROR, "metadata sizes.H is missing or out of range", false, true);
    // A missing tensor, an extra tensor.
    refuse_weights(&g_file(|d| d.retain(|t| t.0 != "g.dec.gru.bias_hh_l0"), |_| {}), CINECAM_STATUS_PARSE_ERROR, "tensor g.dec.gru.bias_hh_l0 is missing", false, true);
    let extra = |d: &mut Vec<(String, Vec<usize>, Vec<u8>, Dtype)>| d.push(("psi.extra".into(), vec![1], vec![0; 4], Dtype::F32));
    refuse_weights(&psi_file(extra, |_| {}), CINECAM_STATUS_PARSE_ERROR, "unexpected tensor psi.extra (1 unused); the file does not match this architecture", true, false);
    // Non-finite weights (NaN, +Inf) anywhere.
    for (bits, what) in [(f32::NAN, "NaN"), (f32::INFINITY, "Inf")] {
        let poison = move |d: &mut Vec<(String, Vec<usize>, Vec<u8>, Dtype)>| {
            let t = d.iter_mut().find(|t| t.0.ends_with("fuse1.linear.weight") || t.0 == "g.dec.gru.weight_hh_l0").unwrap();
            t.2[8..12].copy_from_slice(&bits.to_le_bytes());
        };
        refuse_weights(&psi_file(poison, |_| {}), CINECAM_STATUS_NON_FINITE, "tensor psi.fuse1.linear.weight holds a non-finite value at index 2", true, false);
        refuse_weights(&g_file(poison, |_| {}), CINECAM_STATUS_NON_FINITE, "tensor g.dec.gru.weight_hh_l0 holds a non-finite value at index 2", false, true);
        let _ = what;
    }
    // A normalisation std that is not positive (a division by zero later).
    let zero_std = |d: &mut Vec<(String, Vec<usize>, Vec<u8>, Dtype)>| {
        let t = d.iter_mut().find(|t| t.0 == "g.norm.c_std").unwrap();
        t.2[..4].copy_from_slice(&0.0f32.to_le_bytes());
    };
    refuse_weights(&g_file(zero_std, |_| {}), CINECAM_STATUS_PARSE_ERROR, "a normalisation std in g.norm is not positive", false, true);
}

#[test]
fn row_weight_files_from_disk() {
    let dir = std::env::temp_dir().join(format!("cinecam-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("g.safetensors");
    std::fs::write(&good, common::random_g(0.0, 3)).unwrap();
    let bad = dir.join("cut.safetensors");
    std::fs::write(&bad, &common::random_psi(3)[..40]).unwrap();
    let c = |p: &std::path::Path| std::ffi::CString::new(p.to_str().unwrap()).unwrap();
    unsafe {
        let (mut g, mut a) = (std::ptr::dangling_mut(), std::ptr::dangling_mut());
        expect(cinecam_generator_new_from_file(c(&good).as_ptr(), &mut g), CINECAM_STATUS_OK, "", "");
        cinecam_generator_free(g);
        expect(cinecam_adjustor_new_from_file(c(&bad).as_ptr(), &mut a), CINECAM_STATUS_PARSE_ERROR, "cinecam_adjustor_new_from_file", "truncated");
        assert!(a.is_null());
        let missing = dir.join("missing.safetensors");
        expect(cinecam_generator_new_from_file(c(&missing).as_ptr(), &mut g), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generator_new_from_file", "cannot read");
        assert!(g.is_null());
        expect(cinecam_adjustor_new_from_file(c(&dir).as_ptr(), &mut a), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_adjustor_new_from_file", "cannot read");
        expect(cinecam_adjustor_new_from_file(std::ptr::null(), &mut a), CINECAM_STATUS_NULL_POINTER, "cinecam_adjustor_new_from_file", "path is NULL");
        expect(cinecam_generator_new_from_file(c"\xff\xfe.bin".as_ptr(), &mut g), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generator_new_from_file", "path is not UTF-8");
        expect(cinecam_generator_new_from_file(c(&good).as_ptr(), std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_new_from_file", "out is NULL");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

struct Models {
    g: *mut cinecam_generator,
    psi: *mut cinecam_adjustor,
}

impl Drop for Models {
    fn drop(&mut self) {
        unsafe {
            cinecam_generator_free(self.g);
            cinecam_adjustor_free(self.psi);
        }
    }
}

fn models() -> Models {
    let (s, g) = load_g(&common::random_g(0.05, 11));
    assert_eq!(s, CINECAM_STATUS_OK);
    let (s, psi) = load_psi(&common::random_psi(12));
    assert_eq!(s, CINECAM_STATUS_OK);
    Models { g, psi }
}

fn motion(f: &Fixture, frames: usize) -> Vec<f32> {
    (0..frames).flat_map(|_| f.pose.iter().copied()).collect()
}

unsafe fn generate(g: *const cinecam_generator, f: &Fixture, motion: &[f32], emotion: &[f32], flags: u32, out: &mut [f32]) -> cinecam_status {
    unsafe {
        cinecam_generate(g, std::ptr::null(), &f.intr, motion.as_ptr(), motion.len(), emotion.as_ptr(), emotion.len(), f.camera.as_ptr(), 6, 7, flags, out.as_mut_ptr(), out.len())
    }
}

#[test]
fn row_neural_null_handles_and_pointers() {
    let f = fixture();
    let m = models();
    let mo = motion(&f, 4);
    let e = [1.0f32];
    let mut out = vec![0.0f32; 24];
    let mut cam = [0.0f32; 6];
    let mut n = 0usize;
    let null_g = std::ptr::null::<cinecam_generator>();
    let null_a = std::ptr::null::<cinecam_adjustor>();
    unsafe {
        for make in [cinecam_adjustor_new_default as unsafe extern "C" fn(*mut *mut cinecam_adjustor) -> cinecam_status] {
            expect(make(std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_adjustor_new_default", "out is NULL");
        }
        expect(cinecam_generator_new_default(std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_new_default", "out is NULL");
        let mut h = std::ptr::dangling_mut();
        expect(cinecam_generator_new_from_bytes(std::ptr::null(), 10, &mut h), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_new_from_bytes", "bytes is NULL");
        let mut a = std::ptr::dangling_mut();
        expect(cinecam_adjustor_new_from_bytes(std::ptr::null(), 0, &mut a), CINECAM_STATUS_PARSE_ERROR, "cinecam_adjustor_new_from_bytes", "truncated");
        assert!(a.is_null());
        expect(cinecam_adjust(null_a, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, cam.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_adjust", "adjustor is NULL");
        expect(cinecam_adjust(m.psi, std::ptr::null(), f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, cam.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_adjust", "intrinsics is NULL");
        expect(cinecam_adjust(m.psi, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, std::ptr::null_mut(), 6, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_adjust", "out_camera is NULL");
        expect(cinecam_adjust_batch(null_a, &f.intr, 0, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null_mut(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_adjust_batch", "adjustor is NULL");
        expect(cinecam_adjust_batch(m.psi, &f.intr, 1, std::ptr::null(), 6, f.pose.as_ptr(), 126, cam.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_adjust_batch", "cameras is NULL");
        expect(generate(null_g, &f, &mo, &e, 0, &mut out), CINECAM_STATUS_NULL_POINTER, "cinecam_generate", "generator is NULL");
        expect(cinecam_generate(m.g, null_a, &f.intr, std::ptr::null(), 126, e.as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_generate", "motion is NULL");
        expect(cinecam_generate(m.g, null_a, &f.intr, mo.as_ptr(), 126, std::ptr::null(), 1, f.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_generate", "emotion is NULL");
        expect(cinecam_generate(m.g, null_a, &f.intr, mo.as_ptr(), 126, e.as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, std::ptr::null_mut(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_generate", "out_cameras is NULL");
        // A NULL adjustor is documented as optional (the exact adjuster adjusts the start).
        expect(cinecam_generate(m.g, null_a, &f.intr, mo.as_ptr(), 126, e.as_ptr(), 1, f.camera.as_ptr(), 6, 7, CINECAM_GENERATE_ADJUST, out.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
        expect(cinecam_generate_batch(null_g, null_a, &f.intr, 1, 1, mo.as_ptr(), 126, e.as_ptr(), 1, f.camera.as_ptr(), 6, 1, 0, 1, out.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_generate_batch", "generator is NULL");
        expect(cinecam_generator_metadata_json(null_g, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_metadata_json", "generator is NULL");
        expect(cinecam_adjustor_metadata_json(m.psi, std::ptr::null_mut(), 0, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_adjustor_metadata_json", "out_len is NULL");
        let mut st = std::ptr::dangling_mut();
        expect(cinecam_stream_new(null_g, f.camera.as_ptr(), 6, 1.0, 1, &mut st), CINECAM_STATUS_NULL_POINTER, "cinecam_stream_new", "generator is NULL");
        expect(cinecam_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 1, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_stream_new", "out is NULL");
        expect(cinecam_stream_push(std::ptr::null_mut(), f.pose.as_ptr(), 126, cam.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_stream_push", "stream is NULL");
        expect(cinecam_stream_reset(std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_stream_reset", "stream is NULL");
        expect(cinecam_scene_generate(null_g, null_a, std::ptr::null(), 1, out.as_mut_ptr(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_generate", "generator is NULL");
        expect(cinecam_scene_generate(m.g, null_a, std::ptr::null(), 1, out.as_mut_ptr(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_generate", "scene is NULL");
        expect(cinecam_scene_direct(null_a, std::ptr::null(), 0, 1, out.as_mut_ptr(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_direct", "scene is NULL");
        expect(cinecam_direct(std::ptr::null(), mo.as_ptr(), 126, e.as_ptr(), 1, f.camera.as_ptr(), 6, 0, 1, out.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_direct", "intrinsics is NULL");
        let mut t = std::ptr::dangling_mut();
        expect(cinecam_trajectory_new(std::ptr::null(), 6, 30.0, &mut t), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_new", "cameras is NULL");
        assert!(t.is_null());
        let mut d = 0.0f64;
        expect(cinecam_trajectory_duration(std::ptr::null(), &mut d), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_duration", "trajectory is NULL");
        expect(cinecam_trajectory_sample(std::ptr::null(), 0.0, cam.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_sample", "trajectory is NULL");
        expect(cinecam_trajectory_bake(std::ptr::null(), 30.0, 0.001, 0.05, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_NULL_POINTER, "cinecam_trajectory_bake", "trajectory is NULL");
        let mut ds = std::ptr::dangling_mut();
        expect(cinecam_director_stream_new(std::ptr::null(), f.camera.as_ptr(), 6, 1.0, 0, 1, 0.0, &mut ds), CINECAM_STATUS_NULL_POINTER, "cinecam_director_stream_new", "intrinsics is NULL");
        assert!(ds.is_null());
        expect(cinecam_director_stream_push(std::ptr::null(), f.pose.as_ptr(), 126, 0.03, cam.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_director_stream_push", "stream is NULL");
        expect(cinecam_director_stream_reset(std::ptr::null(), std::ptr::null(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_director_stream_reset", "stream is NULL");
        expect(cinecam_director_stream_latency(std::ptr::null(), &mut d), CINECAM_STATUS_NULL_POINTER, "cinecam_director_stream_latency", "stream is NULL");
        let mut bs = std::ptr::dangling_mut();
        expect(cinecam_scene_from_bvh(std::ptr::null(), 5, 0.0, &mut bs), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_from_bvh", "bytes is NULL");
        assert!(bs.is_null());
        // Frees ignore NULL.
        cinecam_adjustor_free(std::ptr::null_mut());
        cinecam_generator_free(std::ptr::null_mut());
        cinecam_stream_free(std::ptr::null_mut());
        cinecam_trajectory_free(std::ptr::null_mut());
        cinecam_director_stream_free(std::ptr::null_mut());
        // Metadata: size query, then fill; unknown flags bits are refused.
        expect(cinecam_generator_metadata_json(m.g, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_BUFFER_TOO_SMALL, "cinecam_generator_metadata_json", "are needed (JSON plus NUL)");
        let mut buf = vec![0u8; n + 1];
        expect(cinecam_generator_metadata_json(m.g, buf.as_mut_ptr().cast(), buf.len(), &mut n), CINECAM_STATUS_OK, "", "");
        let v: serde_json::Value = serde_json::from_slice(&buf[..n]).unwrap();
        assert_eq!(v["model"], "g");
        expect(generate(m.g, &f, &mo, &e, 6, &mut out), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generate", "flags has unknown bits 0x6");
    }
}

#[test]
fn row_neural_wrong_lengths() {
    let f = fixture();
    let m = models();
    let mo = motion(&f, 4);
    let mut out = vec![0.0f32; 25];
    let mut cam = [0.0f32; 7];
    unsafe {
        expect(cinecam_adjust(m.psi, &f.intr, f.camera.as_ptr(), 5, f.pose.as_ptr(), 126, cam.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_INVALID_LENGTH, "cinecam_adjust", "camera: expected 6 floats");
        expect(cinecam_adjust(m.psi, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 125, cam.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_INVALID_LENGTH, "cinecam_adjust", "pose: expected 126 floats");
        expect(cinecam_adjust(m.psi, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, cam.as_mut_ptr(), 7, std::ptr::null_mut()), CINECAM_STATUS_INVALID_LENGTH, "cinecam_adjust", "out_camera: expected 6 floats, got 7");
        expect(cinecam_adjust_batch(m.psi, &f.intr, 2, f.camera.as_ptr(), 6, mo.as_ptr(), 252, out.as_mut_ptr(), 12), CINECAM_STATUS_INVALID_LENGTH, "cinecam_adjust_batch", "cameras: expected 12 floats (count x 6), got 6");
        expect(cinecam_adjust_batch(m.psi, &f.intr, usize::MAX, f.camera.as_ptr(), 6, mo.as_ptr(), 252, out.as_mut_ptr(), 12), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_adjust_batch", "is too large");
        // count = 0 is an empty batch (inputs may be NULL with length 0; the output pointer is required).
        expect(cinecam_adjust_batch(m.psi, &f.intr, 0, std::ptr::null(), 0, std::ptr::null(), 0, out.as_mut_ptr(), 0), CINECAM_STATUS_OK, "", "");
        expect(generate(m.g, &f, &mo[..500], &[1.0], 0, &mut out[..24]), CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate", "motion: expected T x 126 floats with T >= 1, got 500");
        expect(generate(m.g, &f, &mo, &[1.0], 0, &mut out[..25]), CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate", "out_cameras: expected 24 floats (T x 6), got 25");
        let s = cinecam_generate(m.g, std::ptr::null(), &f.intr, mo.as_ptr(), mo.len(), [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 7, 7, 0, out.as_mut_ptr(), 24);
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate", "camera: expected 6 floats");
        let e = [1.0f32; 2];
        let s = cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, 2, 2, mo.as_ptr(), mo.len(), e.as_ptr(), 1, f.camera.as_ptr(), 6, 1, 0, 1, out.as_mut_ptr(), 24);
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate_batch", "emotions: expected 2 values (one per shot), got 1");
        let s = cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, usize::MAX, 2, mo.as_ptr(), mo.len(), e.as_ptr(), 2, f.camera.as_ptr(), 6, 1, 0, 1, out.as_mut_ptr(), 24);
        expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generate_batch", "is too large");
        let mut st = std::ptr::null_mut();
        expect(cinecam_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 1, &mut st), CINECAM_STATUS_OK, "", "");
        expect(cinecam_stream_push(st, f.pose.as_ptr(), 127, cam.as_mut_ptr(), 6), CINECAM_STATUS_INVALID_LENGTH, "cinecam_stream_push", "pose: expected 126 floats");
        expect(cinecam_stream_push(st, f.pose.as_ptr(), 126, cam.as_mut_ptr(), 7), CINECAM_STATUS_INVALID_LENGTH, "cinecam_stream_push", "out_camera: expected 6 floats, got 7");
        cinecam_stream_free(st);
        let s = cinecam_direct(&f.intr, mo.as_ptr(), mo.len(), e.as_ptr(), 2, f.camera.as_ptr(), 6, 0, 1, out.as_mut_ptr(), 24);
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_direct", "emotion: expected 1 value or one per frame (4), got 2");
        let (_, scene) = parse(&f.scene_json);
        expect(cinecam_scene_generate(m.g, m.psi, scene, 1, out.as_mut_ptr(), 17), CINECAM_STATUS_INVALID_LENGTH, "cinecam_scene_generate", "out_cameras: expected 18 floats (frame_count x 6), got 17");
        expect(cinecam_scene_direct(m.psi, scene, 0, 1, out.as_mut_ptr(), 19), CINECAM_STATUS_INVALID_LENGTH, "cinecam_scene_direct", "out_cameras: expected 18 floats (frame_count x 6), got 19");
        expect(cinecam_scene_direct(m.psi, scene, 6, 1, out.as_mut_ptr(), 18), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_scene_direct", "style is 6; expected 0..=5");
        expect(cinecam_scene_generate(m.g, m.psi, scene, 1, out.as_mut_ptr(), 18), CINECAM_STATUS_OK, "", "");
        assert!(out[..18].iter().all(|v| v.is_finite()));
        cinecam_scene_free(scene);
    }
}

#[test]
fn row_neural_emotion_out_of_range_or_wrong_length() {
    let f = fixture();
    let m = models();
    let mo = motion(&f, 4);
    let mut out = vec![0.0f32; 24];
    unsafe {
        // A curve of the wrong length (neither 1 nor T values).
        for n in [0usize, 2, 3, 5] {
            let e = vec![1.0f32; n];
            let s = cinecam_generate(m.g, std::ptr::null(), &f.intr, mo.as_ptr(), mo.len(), if n == 0 { std::ptr::null() } else { e.as_ptr() }, n, f.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), 24);
            expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate", &format!("emotion: expected 1 value or one per frame (4), got {n}"));
        }
        // Values outside the model's range (its metadata says 0.05 <= E <= 3), NaN, ±Inf.
        for (k, bad) in [(0usize, 0.0f32), (3, -1.0), (2, 3.0001), (1, 0.04), (0, f32::NAN), (3, f32::INFINITY)] {
            let mut e = vec![1.0f32; 4];
            e[k] = bad;
            expect(generate(m.g, &f, &mo, &e, 0, &mut out), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generate", &format!("emotion[{k}] is {bad}; this model accepts 0.05 <= E <= 3"));
            expect(generate(m.g, &f, &mo, &[bad], 0, &mut out), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generate", "this model accepts 0.05 <= E <= 3");
            let mut st = std::ptr::dangling_mut();
            expect(cinecam_stream_new(m.g, f.camera.as_ptr(), 6, bad, 1, &mut st), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_stream_new", &format!("emotion is {bad}; this model accepts 0.05 <= E <= 3"));
            assert!(st.is_null());
            let s = cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, 2, 2, mo.as_ptr(), mo.len(), [1.0, bad].as_ptr(), 2, [f.camera, f.camera].as_flattened().as_ptr(), 12, 1, 0, 2, out.as_mut_ptr(), 24);
            expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generate_batch", "shot 1");
            // The director's range is G's (limits::EMOTION_MIN..=EMOTION_MAX): a scene that
            // parses can be shot by every method.
            let s = cinecam_direct(&f.intr, mo.as_ptr(), mo.len(), e.as_ptr(), 4, f.camera.as_ptr(), 6, 0, 1, out.as_mut_ptr(), 24);
            assert_eq!(s, CINECAM_STATUS_INVALID_ARGUMENT, "{bad}: {}", message());
            let mut ds = std::ptr::dangling_mut();
            let s = cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, bad, 0, 1, 0.0, &mut ds);
            assert_eq!(s, CINECAM_STATUS_INVALID_ARGUMENT, "{bad}: {}", message());
            assert!(ds.is_null());
        }
        // Every value at the ends of the range is accepted.
        expect(generate(m.g, &f, &mo, &[0.05, 3.0, 1.0, 0.05], 0, &mut out), CINECAM_STATUS_OK, "", "");
    }
}

#[test]
fn row_neural_zero_and_too_many_frames() {
    let f = fixture();
    let m = models();
    let mut out = vec![0.0f32; 6];
    unsafe {
        // T = 0: no motion.
        let s = cinecam_generate(m.g, std::ptr::null(), &f.intr, std::ptr::null(), 0, [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, std::ptr::null_mut(), 0);
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate", "motion: expected T x 126 floats with T >= 1, got 0");
        let s = cinecam_direct(&f.intr, std::ptr::null(), 0, [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 0, 1, std::ptr::null_mut(), 0);
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_direct", "motion: expected T x 126 floats with T >= 1, got 0");
        // A batch of shots with 0 frames each; an empty batch is OK.
        let s = cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, 1, 0, std::ptr::null(), 0, [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 1, 0, 1, out.as_mut_ptr(), 0);
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate_batch", "frames: expected at least one frame per shot, got 0");
        let s = cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, 0, 5, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null(), 0, 1, 0, 4, out.as_mut_ptr(), 0);
        expect(s, CINECAM_STATUS_OK, "", "");
        // T = 108,001 (above scene::MAX_FRAMES) is refused before anything runs.
        let t = cinecam::limits::MAX_FRAMES + 1;
        let mo: Vec<f32> = motion(&f, t);
        out.resize(t * 6, 0.0);
        let s = cinecam_generate(m.g, std::ptr::null(), &f.intr, mo.as_ptr(), mo.len(), [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), out.len());
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate", "motion: 108001 frames is more than the maximum of 108000");
        let s = cinecam_direct(&f.intr, mo.as_ptr(), mo.len(), [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 0, 1, out.as_mut_ptr(), out.len());
        assert_eq!(s, CINECAM_STATUS_INVALID_LENGTH, "{}", message());
        assert!(message().contains("108000"), "{}", message());
        // Trajectories: no cameras, more than the maximum.
        let mut tr = std::ptr::dangling_mut();
        expect(cinecam_trajectory_new(std::ptr::null(), 0, 30.0, &mut tr), CINECAM_STATUS_INVALID_LENGTH, "cinecam_trajectory_new", "T >= 1, got 0");
        let cams: Vec<f32> = (0..t).flat_map(|_| f.camera).collect();
        expect(cinecam_trajectory_new(cams.as_ptr(), cams.len(), 30.0, &mut tr), CINECAM_STATUS_INVALID_LENGTH, "cinecam_trajectory_new", "expected 1..=108000 cameras, got 108001");
        assert!(tr.is_null());
    }
}

#[test]
fn row_neural_non_finite_inputs() {
    let f = fixture();
    let m = models();
    let mut bad_pose = f.pose.clone();
    bad_pose[20 * 6 + 5] = f32::NAN;
    let mut bad_cam = f.camera;
    bad_cam[1] = f32::INFINITY;
    let mut out = vec![0.0f32; 12];
    unsafe {
        expect(cinecam_adjust(m.psi, &f.intr, f.camera.as_ptr(), 6, bad_pose.as_ptr(), 126, out.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_NON_FINITE, "cinecam_adjust", "pose[20] (RightToes)[5] (roll) is NaN");
        expect(cinecam_adjust(m.psi, &f.intr, bad_cam.as_ptr(), 6, f.pose.as_ptr(), 126, out.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_NON_FINITE, "cinecam_adjust", "is inf");
        let mo: Vec<f32> = f.pose.iter().chain(&bad_pose).copied().collect();
        let s = cinecam_generate(m.g, std::ptr::null(), &f.intr, mo.as_ptr(), mo.len(), [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), 12);
        expect(s, CINECAM_STATUS_NON_FINITE, "cinecam_generate", "motion[1][20] (RightToes)[5] (roll) is NaN");
        let s = cinecam_adjust_batch(m.psi, &f.intr, 2, [f.camera, bad_cam].as_flattened().as_ptr(), 12, motion(&f, 2).as_ptr(), 252, out.as_mut_ptr(), 12);
        expect(s, CINECAM_STATUS_NON_FINITE, "cinecam_adjust_batch", "cameras[1]");
        let mut st = std::ptr::dangling_mut();
        expect(cinecam_stream_new(m.g, bad_cam.as_ptr(), 6, 1.0, 1, &mut st), CINECAM_STATUS_NON_FINITE, "cinecam_stream_new", "is inf");
        assert!(st.is_null());
        let mut tr = std::ptr::dangling_mut();
        expect(cinecam_trajectory_new(bad_cam.as_ptr(), 6, 30.0, &mut tr), CINECAM_STATUS_NON_FINITE, "cinecam_trajectory_new", "cameras[0]");
    }
}

/// G's stream: a NaN pose is refused and changes nothing; reset starts over; a stream
/// outlives its generator handle (it shares the weights).
#[test]
fn row_stream_misuse() {
    let f = fixture();
    let m = models();
    let frames = 5;
    let mo = motion(&f, frames);
    let mut batch = vec![0.0f32; frames * 6];
    unsafe {
        let s = cinecam_generate(m.g, std::ptr::null(), &f.intr, mo.as_ptr(), mo.len(), [1.5f32].as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, batch.as_mut_ptr(), batch.len());
        expect(s, CINECAM_STATUS_OK, "", "");
        // A second generator from the same file, freed while its stream runs.
        let (_, g2) = load_g(&common::random_g(0.05, 11));
        let mut st = std::ptr::null_mut();
        expect(cinecam_stream_new(g2, f.camera.as_ptr(), 6, 1.5, 7, &mut st), CINECAM_STATUS_OK, "", "");
        cinecam_generator_free(g2);
        let mut nan_pose = f.pose.clone();
        nan_pose[0] = f32::NAN;
        let mut streamed = vec![0.0f32; frames * 6];
        for pass in 0..2 {
            for t in 0..frames {
                let mut cam = [7.0f32; 6];
                expect(cinecam_stream_push(st, nan_pose.as_ptr(), 126, cam.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_stream_push", "pose[0] (Hips)[0] (x) is NaN");
                assert_eq!(cam, [7.0; 6], "a refused push writes nothing");
                expect(cinecam_stream_push(st, mo[t * 126..].as_ptr(), 126, streamed[t * 6..].as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
            }
            // Streaming equals batch (within 1e-5), around the refused pushes, before and after a reset.
            for (a, b) in streamed.iter().zip(&batch) {
                assert!((a - b).abs() <= 1e-5 * (1.0 + b.abs()), "pass {pass}: stream {a} vs batch {b}");
            }
            expect(cinecam_stream_reset(st), CINECAM_STATUS_OK, "", "");
        }
        cinecam_stream_free(st);
    }
}

/// The director stream: bad dt (NaN/Inf: NON_FINITE, negative: INVALID_ARGUMENT, nothing
/// changes), bad style, duration or emotion at creation, reset with a bad camera.
#[test]
fn row_director_stream_bad_dt_and_arguments() {
    let f = fixture();
    let mut cam = [0.0f32; 6];
    unsafe {
        let mut ds = std::ptr::dangling_mut();
        expect(cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 6, 1, 0.0, &mut ds), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_director_stream_new", "style is 6; expected 0..=5");
        assert!(ds.is_null());
        for d in [f32::NAN, -1.0, f32::INFINITY] {
            expect(cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 0, 1, d, &mut ds), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_director_stream_new", &format!("duration_s is {d}"));
        }
        expect(cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 5, 1.0, 0, 1, 0.0, &mut ds), CINECAM_STATUS_INVALID_LENGTH, "cinecam_director_stream_new", "camera: expected 6 floats");
        expect(cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 1, 3, 2.0, &mut ds), CINECAM_STATUS_OK, "", "");
        let mut reference_run = Vec::new();
        let mut ds2 = std::ptr::null_mut();
        expect(cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 1, 3, 2.0, &mut ds2), CINECAM_STATUS_OK, "", "");
        for t in 0..6 {
            let dt = if t == 0 { 0.0 } else { 1.0 / 45.0 };
            expect(cinecam_director_stream_push(ds2, f.pose.as_ptr(), 126, dt, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
            reference_run.push(cam);
        }
        for t in 0..6 {
            let dt = if t == 0 { 0.0 } else { 1.0 / 45.0 };
            for (bad, status, needle) in [
                (f32::NAN, CINECAM_STATUS_NON_FINITE, "dt is NaN; expected the frame's duration in seconds"),
                (f32::NEG_INFINITY, CINECAM_STATUS_NON_FINITE, "dt is -inf"),
                (-0.01, CINECAM_STATUS_INVALID_ARGUMENT, "dt is -0.01; time cannot run backwards"),
            ] {
                if t > 0 {
                    let mut c = [9.0f32; 6];
                    expect(cinecam_director_stream_push(ds, f.pose.as_ptr(), 126, bad, c.as_mut_ptr(), 6), status, "cinecam_director_stream_push", needle);
                    assert_eq!(c, [9.0; 6]);
                }
            }
            let mut nan_pose = f.pose.clone();
            nan_pose[7] = f32::NAN;
            expect(cinecam_director_stream_push(ds, nan_pose.as_ptr(), 126, dt, cam.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_director_stream_push", "is NaN");
            expect(cinecam_director_stream_push(ds, f.pose.as_ptr(), 126, dt, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
            // The refused pushes changed nothing: the same cameras as the clean run.
            assert_eq!(cam.map(f32::to_bits), reference_run[t].map(f32::to_bits), "frame {t}");
        }
        let mut bad = f.camera;
        bad[3] = f32::NAN;
        expect(cinecam_director_stream_reset(ds, bad.as_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_director_stream_reset", "is NaN");
        expect(cinecam_director_stream_reset(ds, f.camera.as_ptr(), 5), CINECAM_STATUS_INVALID_LENGTH, "cinecam_director_stream_reset", "camera: expected 6 floats");
        expect(cinecam_director_stream_reset(ds, std::ptr::null(), 0), CINECAM_STATUS_OK, "", "");
        let mut lat = 0.0f64;
        expect(cinecam_director_stream_latency(ds, &mut lat), CINECAM_STATUS_OK, "", "");
        assert!(lat > 0.0 && lat.is_finite());
        cinecam_director_stream_free(ds);
        cinecam_director_stream_free(ds2);
    }
}

#[test]
fn row_trajectory_bad_arguments() {
    let f = fixture();
    let cams: Vec<f32> = (0..4).flat_map(|_| f.camera).collect();
    let mut cam = [0.0f32; 6];
    let mut n = 0usize;
    unsafe {
        let mut t = std::ptr::dangling_mut();
        for fps in [0.0f32, -30.0, f32::NAN, 1000.5] {
            expect(cinecam_trajectory_new(cams.as_ptr(), cams.len(), fps, &mut t), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_trajectory_new", "expected 0 < fps <= 1000");
            assert!(t.is_null());
        }
        expect(cinecam_trajectory_new(cams.as_ptr(), 23, 30.0, &mut t), CINECAM_STATUS_INVALID_LENGTH, "cinecam_trajectory_new", "cameras: expected T x 6 floats with T >= 1, got 23");
        expect(cinecam_trajectory_new(cams.as_ptr(), cams.len(), 30.0, &mut t), CINECAM_STATUS_OK, "", "");
        expect(cinecam_trajectory_sample(t, f64::NAN, cam.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_trajectory_sample", "NaN");
        expect(cinecam_trajectory_sample(t, 1e300, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
        // Held at the last camera (to rounding: rotations go through quaternions).
        assert!(cam.iter().zip(&cams[18..]).all(|(a, b)| (a - b).abs() < 1e-4), "held at the last camera: {cam:?}");
        expect(cinecam_trajectory_sample(t, 0.0, cam.as_mut_ptr(), 5), CINECAM_STATUS_INVALID_LENGTH, "cinecam_trajectory_sample", "out_camera: expected 6 floats, got 5");
        for rate in [0.0f32, f32::NAN, 1001.0] {
            expect(cinecam_trajectory_bake(t, rate, 0.001, 0.05, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_trajectory_bake", "expected 0 < rate <= 1000");
        }
        expect(cinecam_trajectory_bake(t, 30.0, -1.0, 0.05, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_trajectory_bake", "expected a finite value >= 0");
        expect(cinecam_trajectory_bake(t, 30.0, 0.001, 0.05, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_BUFFER_TOO_SMALL, "cinecam_trajectory_bake", "out_keys holds 0 floats");
        cinecam_trajectory_free(t);
    }
}

/// Found by the ffi_calls replay (op 15): a batch of shots with 0 frames each made
/// `chunks_exact_mut(0)` panic inside `cinecam_generate_batch` (INTERNAL_ERROR, caught by
/// `guard`). It is now an `INVALID_LENGTH`.
#[test]
fn regression_generate_batch_with_zero_frames_per_shot() {
    let f = fixture();
    let m = models();
    let mut out = [0.0f32; 1];
    for (batch, threads) in [(1usize, 1u32), (3, 2)] {
        let e = vec![1.0f32; batch];
        let cams: Vec<f32> = (0..batch).flat_map(|_| f.camera).collect();
        let s = unsafe { cinecam_generate_batch(m.g, std::ptr::null(), &f.intr, batch, 0, std::ptr::null(), 0, e.as_ptr(), batch, cams.as_ptr(), cams.len(), 1, 0, threads, out.as_mut_ptr(), 0) };
        expect(s, CINECAM_STATUS_INVALID_LENGTH, "cinecam_generate_batch", "frames: expected at least one frame per shot, got 0");
    }
}

/// Found by the ffi_calls replay (op 17): `cinecam_director_stream_new` with a huge finite
/// `duration_s` (1e30) overflowed `frames + 1` (INTERNAL_ERROR in a debug build, a wrapped
/// frame count in release). Durations above 3600 s (108,000 frames) are now refused.
#[test]
fn regression_director_stream_with_a_huge_duration() {
    let f = fixture();
    for d in [1e30f32, f32::MAX, 3600.5] {
        let mut ds = std::ptr::dangling_mut();
        let s = unsafe { cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 2, 1, d, &mut ds) };
        expect(s, CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_director_stream_new", "expected 0 <= duration_s <= 3600 (0 for 5 s)");
        assert!(ds.is_null());
    }
    let mut ds = std::ptr::null_mut();
    expect(unsafe { cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 2, 1, 3600.0, &mut ds) }, CINECAM_STATUS_OK, "", "");
    unsafe { cinecam_director_stream_free(ds) };
}

/// Found by the weights fuzzer (fuzz/corpus/weights/regression_overflow_psi.bin): finite
/// weights near f32::MAX loaded fine, and ψ then returned NaN cameras with OK. ψ and G now
/// refuse a non-finite camera with NON_FINITE, in every export that runs them.
#[test]
fn regression_finite_but_huge_weights_never_give_non_finite_cameras() {
    use safetensors::Dtype;
    let f = fixture();
    let huge = |names: &'static [&'static str]| {
        move |d: &mut Vec<(String, Vec<usize>, Vec<u8>, Dtype)>| {
            for t in d.iter_mut().filter(|t| names.contains(&t.0.as_str())) {
                for c in t.2.chunks_exact_mut(4) {
                    c.copy_from_slice(&3e38f32.to_le_bytes());
                }
            }
        }
    };
    let (s, psi) = load_psi(&psi_file(huge(&["psi.fuse1.linear.weight", "psi.fuse2.weight"]), |_| {}));
    expect(s, CINECAM_STATUS_OK, "", "");
    let (s, g) = load_g(&g_file(huge(&["g.dec.head1.weight", "g.dec.head2.weight"]), |_| {}));
    expect(s, CINECAM_STATUS_OK, "", "");
    let mo = motion(&f, 3);
    let mut out = vec![0.0f32; 18];
    unsafe {
        expect(cinecam_adjust(psi, &f.intr, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, out.as_mut_ptr(), 6, std::ptr::null_mut()), CINECAM_STATUS_NON_FINITE, "cinecam_adjust", "ψ produced a non-finite camera");
        expect(cinecam_adjust_batch(psi, &f.intr, 1, f.camera.as_ptr(), 6, f.pose.as_ptr(), 126, out.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_adjust_batch", "ψ produced a non-finite camera");
        let s = cinecam_generate(g, psi, &f.intr, mo.as_ptr(), mo.len(), [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 7, CINECAM_GENERATE_ADJUST, out.as_mut_ptr(), 18);
        expect(s, CINECAM_STATUS_NON_FINITE, "cinecam_generate", "ψ produced a non-finite camera");
        let s = cinecam_generate(g, std::ptr::null(), &f.intr, mo.as_ptr(), mo.len(), [1.0f32].as_ptr(), 1, f.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), 18);
        expect(s, CINECAM_STATUS_NON_FINITE, "cinecam_generate", "G produced a non-finite camera at frame 0");
        let mut st = std::ptr::null_mut();
        expect(cinecam_stream_new(g, f.camera.as_ptr(), 6, 1.0, 7, &mut st), CINECAM_STATUS_OK, "", "");
        expect(cinecam_stream_push(st, f.pose.as_ptr(), 126, out.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_stream_push", "G produced a non-finite camera at frame 0");
        cinecam_stream_free(st);
        let (_, scene) = parse(&f.scene_json);
        expect(cinecam_scene_generate(g, std::ptr::null(), scene, 1, out.as_mut_ptr(), 18), CINECAM_STATUS_NON_FINITE, "cinecam_scene_generate", "G produced a non-finite camera");
        cinecam_scene_free(scene);
        cinecam_generator_free(g);
        cinecam_adjustor_free(psi);
    }
    fuzz_logic::weights(&std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/weights/regression_overflow_psi.bin")).unwrap());
}

/// Found while writing the trajectory op of the ffi_calls fuzzer: a trajectory at a tiny fps
/// lasts up to ~1e30 s, and baking it tried to allocate one sample per 1/rate s (a hang, then
/// an abort on allocation failure, which `guard` cannot catch). Bake now refuses more than
/// `live::MAX_BAKE_SAMPLES` samples before allocating anything.
#[test]
fn regression_bake_of_a_very_long_trajectory_is_refused_not_attempted() {
    let f = fixture();
    let cams: Vec<f32> = (0..2).flat_map(|_| f.camera).collect();
    let mut n = 0usize;
    unsafe {
        for fps in [1e-30f32, 1e-4] {
            let mut t = std::ptr::null_mut();
            expect(cinecam_trajectory_new(cams.as_ptr(), cams.len(), fps, &mut t), CINECAM_STATUS_OK, "", "");
            expect(cinecam_trajectory_bake(t, 1000.0, 0.001, 0.05, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_trajectory_bake", "samples, more than the maximum");
            cinecam_trajectory_free(t);
        }
    }
}

#[test]
fn row_malformed_bvh_through_the_c_abi() {
    // The bvh_import seeds start with the fuzz target's options byte.
    let good = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/bvh_import/cmu_6frames.bvh")).unwrap()[1..].to_vec();
    let cases: [&[u8]; 6] = [
        b"",
        b"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n",
        b"HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 99999999999\nFrame Time: 0.033\n",
        b"\xff\xfe\x00garbage",
        b"HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.033\n0 0 0\n",
        &good[..good.len() / 2],
    ];
    unsafe {
        for text in cases {
            let mut s = std::ptr::dangling_mut();
            let st = cinecam_scene_from_bvh(text.as_ptr(), text.len(), 0.0, &mut s);
            assert_eq!(st, CINECAM_STATUS_PARSE_ERROR, "{}", message());
            assert!(message().starts_with("cinecam_scene_from_bvh: "), "{}", message());
            assert!(s.is_null());
        }
        let mut s = std::ptr::dangling_mut();
        for fps in [-1.0f32, f32::NAN, 1001.0] {
            expect(cinecam_scene_from_bvh(good.as_ptr(), good.len(), fps, &mut s), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_scene_from_bvh", "expected a frame rate from 1 to 1000 fps");
            assert!(s.is_null());
        }
        expect(cinecam_scene_from_bvh(good.as_ptr(), good.len(), 0.0, std::ptr::null_mut()), CINECAM_STATUS_NULL_POINTER, "cinecam_scene_from_bvh", "out is NULL");
        // A good file gives a scene with finite frames.
        expect(cinecam_scene_from_bvh(good.as_ptr(), good.len(), 0.0, &mut s), CINECAM_STATUS_OK, "", "");
        let mut info: cinecam_scene_info = std::mem::zeroed();
        expect(cinecam_scene_get_info(s, &mut info), CINECAM_STATUS_OK, "", "");
        assert!(info.frame_count >= 1 && info.fps == 30.0);
        cinecam_scene_free(s);
    }
}

/// The weights fuzz seeds (fuzz/corpus/weights): a tiny valid ψ and G in tests/common's
/// layout, a truncated one and one with a flipped header byte. `CINECAM_WRITE_SEEDS=1`
/// rewrites them.
#[test]
fn fuzz_weights_seeds_and_replay() {
    let tiny = common::Sizes { p: 1, l: 2, h: 2, k: 1 };
    let g = common::weight_file("g", serde_json::json!({"P": tiny.p, "L": tiny.l, "H": tiny.h, "K": tiny.k}), &common::g_tensors(&tiny), 0.1, 1);
    let psi = common::weight_file("psi", serde_json::json!({"A": 1, "B": 1, "F": 2}), &common::psi_tensors(1, 1, 2), 0.0, 2);
    let mut flipped = psi.clone();
    flipped[12] ^= 0x01;
    let seeds: [(&str, Vec<u8>); 4] =
        [("tiny_g.safetensors", g.clone()), ("tiny_psi.safetensors", psi.clone()), ("truncated_psi.bin", psi[..psi.len() - 7].to_vec()), ("flipped_header_psi.bin", flipped)];
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/weights");
    if std::env::var_os("CINECAM_WRITE_SEEDS").is_some() {
        std::fs::create_dir_all(&dir).unwrap();
        for (name, bytes) in &seeds {
            std::fs::write(dir.join(name), bytes).unwrap();
        }
    }
    assert!(cinecam::nn::Generator::from_bytes(&g).is_ok() && cinecam::nn::Psi::from_bytes(&psi).is_ok());
    let committed = corpus("weights");
    for (_, bytes) in &seeds {
        assert!(committed.contains(bytes), "fuzz/corpus/weights is stale: rerun with CINECAM_WRITE_SEEDS=1");
    }
    for s in &committed {
        fuzz_logic::weights(s);
    }
    for m in mutations(&committed, 400, 5) {
        fuzz_logic::weights(&m);
    }
}

/// Found by the ffi_calls fuzzer (fuzz/corpus/ffi_calls/regression_bake_non_finite.bin): a
/// trajectory whose first camera has roll = f32::MAX baked to keys with a slope of -inf,
/// returned with OK. Bake now refuses keys that are not finite (NON_FINITE).
#[test]
fn regression_bake_of_huge_angles_never_gives_non_finite_keys() {
    fuzz_logic::ffi_calls(&std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/corpus/ffi_calls/regression_bake_non_finite.bin")).unwrap());
    let f = fixture();
    let mut cams: Vec<f32> = (0..7).flat_map(|_| f.camera).collect();
    cams[5] = f32::MAX;
    let mut n = 0usize;
    unsafe {
        let mut t = std::ptr::null_mut();
        expect(cinecam_trajectory_new(cams.as_ptr(), cams.len(), 30.0, &mut t), CINECAM_STATUS_OK, "", "");
        expect(cinecam_trajectory_bake(t, 30.0, f32::MAX, f32::MAX, std::ptr::null_mut(), 0, &mut n), CINECAM_STATUS_NON_FINITE, "cinecam_trajectory_bake", "is not finite: the trajectory's values are too large to bake");
        cinecam_trajectory_free(t);
    }
}

/// G's live stream (`cinecam_generator_live_stream_*`): the director stream's frame-time
/// rules (rows 23a), G's emotion range (row 20a), NULL handles (row 19), *out = NULL.
#[test]
fn row_generator_live_stream_misuse() {
    let f = fixture();
    let m = models();
    let mut cam = [0.0f32; 6];
    unsafe {
        let mut ls = std::ptr::dangling_mut();
        expect(cinecam_generator_live_stream_new(std::ptr::null(), f.camera.as_ptr(), 6, 1.0, 1, &mut ls), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_live_stream_new", "generator is NULL");
        assert!(ls.is_null());
        expect(cinecam_generator_live_stream_new(m.g, f.camera.as_ptr(), 6, 3.5, 1, &mut ls), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generator_live_stream_new", "emotion is 3.5; this model accepts 0.05 <= E <= 3");
        assert!(ls.is_null());
        expect(cinecam_generator_live_stream_new(m.g, f.camera.as_ptr(), 5, 1.0, 1, &mut ls), CINECAM_STATUS_INVALID_LENGTH, "cinecam_generator_live_stream_new", "camera: expected 6 floats");
        expect(cinecam_generator_live_stream_push(std::ptr::null(), f.pose.as_ptr(), 126, 0.0, cam.as_mut_ptr(), 6), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_live_stream_push", "stream is NULL");
        expect(cinecam_generator_live_stream_reset(std::ptr::null(), std::ptr::null(), 0), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_live_stream_reset", "stream is NULL");
        let mut d = 0.0f64;
        expect(cinecam_generator_live_stream_latency(std::ptr::null(), &mut d), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_live_stream_latency", "stream is NULL");
        cinecam_generator_live_stream_free(std::ptr::null_mut());
        let (mut a, mut b) = (std::ptr::null_mut(), std::ptr::null_mut());
        expect(cinecam_generator_live_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 4, &mut a), CINECAM_STATUS_OK, "", "");
        expect(cinecam_generator_live_stream_new(m.g, f.camera.as_ptr(), 6, 1.0, 4, &mut b), CINECAM_STATUS_OK, "", "");
        let mut nan_pose = f.pose.clone();
        nan_pose[3] = f32::NAN;
        for t in 0..8 {
            let dt = if t == 0 { 0.0 } else { 1.0 / 50.0 };
            let mut want = [0.0f32; 6];
            expect(cinecam_generator_live_stream_push(b, f.pose.as_ptr(), 126, dt, want.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
            if t > 0 {
                let mut c = [9.0f32; 6];
                expect(cinecam_generator_live_stream_push(a, f.pose.as_ptr(), 126, f32::NAN, c.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_generator_live_stream_push", "dt is NaN");
                expect(cinecam_generator_live_stream_push(a, f.pose.as_ptr(), 126, -1.0, c.as_mut_ptr(), 6), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generator_live_stream_push", "time cannot run backwards");
                assert_eq!(c, [9.0; 6]);
            }
            expect(cinecam_generator_live_stream_push(a, nan_pose.as_ptr(), 126, dt, cam.as_mut_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_generator_live_stream_push", "is NaN");
            expect(cinecam_generator_live_stream_push(a, f.pose.as_ptr(), 126, dt, cam.as_mut_ptr(), 6), CINECAM_STATUS_OK, "", "");
            assert_eq!(cam.map(f32::to_bits), want.map(f32::to_bits), "frame {t}: the refused pushes changed nothing");
        }
        let mut bad = f.camera;
        bad[0] = f32::INFINITY;
        expect(cinecam_generator_live_stream_reset(a, bad.as_ptr(), 6), CINECAM_STATUS_NON_FINITE, "cinecam_generator_live_stream_reset", "is inf");
        expect(cinecam_generator_live_stream_reset(a, std::ptr::null(), 0), CINECAM_STATUS_OK, "", "");
        expect(cinecam_generator_live_stream_latency(a, &mut d), CINECAM_STATUS_OK, "", "");
        assert!(d.is_finite() && d >= 0.0);
        cinecam_generator_live_stream_free(a);
        cinecam_generator_live_stream_free(b);
    }
}

// ---------------------------------------------------------------------------
// Hardening round 2 (the adversarial pass of the "Hardening, round 2" issue): each case through
// the C ABI; tools/tests/cli.rs runs the same files through the command line.

/// The CMU seed of the bvh_import corpus, split into its HIERARCHY text and its frame lines.
fn cmu_seed() -> (String, Vec<String>) {
    let text = bvh_edits::cmu(std::path::Path::new(env!("CARGO_MANIFEST_DIR")));
    let (head, rows) = bvh_edits::split(&text);
    (head.to_string(), rows.into_iter().map(str::to_string).collect())
}

fn bvh(hierarchy: &str, frame_time: f64, frames: &[String]) -> Vec<u8> {
    format!("{hierarchy}MOTION\nFrames: {}\nFrame Time: {frame_time}\n{}\n", frames.len(), frames.join("\n")).into_bytes()
}

fn from_bvh(bytes: &[u8], fps: f32) -> (cinecam_status, *mut cinecam_scene) {
    let mut s = std::ptr::dangling_mut();
    let st = unsafe { cinecam_scene_from_bvh(bytes.as_ptr(), bytes.len(), fps, &mut s) };
    (st, s)
}

#[test]
fn round2_a_subnormal_fps_is_refused_where_it_enters() {
    // fps 1.4e-45 made dt = 1/fps infinite: the director returned OK with NaN cameras.
    for fps in ["1.4e-45", "1e-30", "0.5"] {
        let json = scene_with(&format!(r#""fps": {fps},"#), &one_frame());
        let (st, s) = parse(&json);
        assert_eq!(st, CINECAM_STATUS_PARSE_ERROR, "fps {fps}: {}", message());
        assert!(message().contains("fps: expected a frame rate from 1 to 1000"), "{}", message());
        assert!(s.is_null());
    }
    let pose = fixture().pose;
    let frames: Vec<cinecam::Pose> = vec![cinecam::Pose::from_flat(&pose, "pose").unwrap(); 3];
    let e = cinecam::Scene::from_motion("m", frames, 1.4e-45, 1.0).unwrap_err();
    assert!(e.message.contains("expected a frame rate from 1 to 1000 fps"), "{e}");
    let settings = cinecam::director::DirectorSettings { fps: 1.4e-45, ..Default::default() };
    assert!(settings.validate().is_err());
}

#[test]
fn round2_huge_bvh_channels_are_refused_not_imported_as_nan() {
    let (hierarchy, frames) = cmu_seed();
    // Root positions kept, every rotation channel 1e30 (finite, so the parser accepts it).
    let hostile: Vec<String> = frames
        .iter()
        .map(|l| l.split_whitespace().enumerate().map(|(i, v)| if i < 3 { v.to_string() } else { "1e30".into() }).collect::<Vec<_>>().join(" "))
        .collect();
    let (st, s) = from_bvh(&bvh(&hierarchy, 1.0 / 30.0, &hostile), 0.0);
    if st == CINECAM_STATUS_OK {
        // Accepted only if every coordinate is finite.
        let mut info: cinecam_scene_info = unsafe { std::mem::zeroed() };
        assert_eq!(unsafe { cinecam_scene_get_info(s, &mut info) }, CINECAM_STATUS_OK);
        let mut out = vec![0.0f32; info.frame_count * 126];
        assert_eq!(unsafe { cinecam_scene_get_frames(s, out.as_mut_ptr(), out.len()) }, CINECAM_STATUS_OK, "{}", message());
        assert!(out.iter().all(|x| x.is_finite()), "OK with non-finite poses");
        unsafe { cinecam_scene_free(s) };
    } else {
        println!("refused: {}", message());
        assert_eq!(st, CINECAM_STATUS_NON_FINITE, "{}", message());
        assert!(message().contains("frame 0: joint") && message().contains("too large"), "{}", message());
        assert!(s.is_null());
    }
}

#[test]
fn round2_an_upsampled_long_frame_time_is_refused_before_it_allocates() {
    // 10,000 frames 1 s apart asked for at 1000 fps: 10 million frames, 5.9 GB, and SIGABRT.
    let (hierarchy, frames) = cmu_seed();
    let long: Vec<String> = (0..10_000).map(|i| frames[i % frames.len()].clone()).collect();
    let file = bvh(&hierarchy, 1.0, &long);
    for fps in [1000.0f32, 30.0] {
        let ((st, s), peak) = alloc_count::peak(|| from_bvh(&file, fps));
        assert_eq!(st, CINECAM_STATUS_INVALID_LENGTH, "{fps} fps: {}", message());
        assert!(message().contains("more than the limit of 108000") && message().contains("lower --fps"), "{}", message());
        assert!(s.is_null());
        // The parsed channels (62 floats a frame) and no more: well under 5 x the file's size.
        println!("refused at {fps} fps: peak {peak} B for a {} B file ({:.2} x)", file.len(), peak as f64 / file.len() as f64);
        assert!(peak < 5 * file.len(), "{fps} fps: peak {peak} B for a {} B file", file.len());
    }
    // The same frames at 0.1 s resample to 30,000 frames: accepted, and bounded by the output.
    let ((st, s), peak) = alloc_count::peak(|| from_bvh(&bvh(&hierarchy, 0.1, &long), 30.0));
    assert_eq!(st, CINECAM_STATUS_OK, "{}", message());
    println!("imported 10,000 source frames as 30,000 at 30 fps: peak {:.1} MB", peak as f64 / 1e6);
    // ERRORS.md, "Limits": import's peak is at most 600 B a source frame + 2,500 B an output frame.
    assert!(peak < 600 * 10_000 + 2_500 * 30_000, "peak {peak} B for 10,000 source and 30,000 output frames");
    unsafe { cinecam_scene_free(s) };
}

#[test]
fn round2_wrong_json_types_are_refused_not_defaulted() {
    for (extra, needle) in [
        (r#""name": 7,"#, "name: expected a string, got a number"),
        (r#""segments": [{"actor": 0, "frames": [0, 1], "transition": 5}],"#, "segments[0].transition: expected a string, got a number"),
    ] {
        let (st, s) = parse(&scene_with(extra, &one_frame()));
        assert_eq!(st, CINECAM_STATUS_PARSE_ERROR, "{extra}: {}", message());
        assert!(message().contains(needle), "{}", message());
        assert!(s.is_null());
    }
    // A byte-order mark is skipped.
    let (st, s) = parse(&format!("\u{feff}{}", scene_with("", &one_frame())));
    assert_eq!(st, CINECAM_STATUS_OK, "{}", message());
    unsafe { cinecam_scene_free(s) };
}

#[test]
fn round2_weight_metadata_out_of_range_is_refused_at_load() {
    // Each loaded before and failed on every later call ("accepts 3 <= E <= 0.05").
    let cases: [(&str, serde_json::Value, &str); 7] = [
        ("emotion_range", serde_json::json!([3.0, 0.05]), "emotion_range is [3.0,0.05]; expected [lo, hi] with 0.05 <= lo < hi <= 3"),
        ("emotion_range", serde_json::json!([0.01, 3.0]), "emotion_range is [0.01,3.0]"),
        ("emotion_range", serde_json::json!("wide"), "emotion_range is \"wide\""),
        ("fps", serde_json::json!(-30.0), "metadata fps is -30; expected 1 to 1000"),
        ("fps", serde_json::json!(1e300), "metadata fps is inf; expected 1 to 1000"),
        ("noise_std", serde_json::json!(1e300), "metadata noise_std is inf; expected 0 to 10"),
        ("noise_std", serde_json::json!("x"), "metadata noise_std is \"x\"; expected a number"),
    ];
    for (key, value, needle) in cases {
        refuse_weights(&g_file(|_| {}, |m| m[key] = value.clone()), CINECAM_STATUS_PARSE_ERROR, needle, false, true);
    }
    // The ends of the ranges load.
    let ok = g_file(|_| {}, |m| {
        m["emotion_range"] = serde_json::json!([0.05, 3.0]);
        m["fps"] = 1000.0.into();
        m["noise_std"] = 0.0.into();
    });
    let (st, g) = load_g(&ok);
    assert_eq!(st, CINECAM_STATUS_OK, "{}", message());
    unsafe { cinecam_generator_free(g) };
}

#[test]
fn round2_import_through_the_c_abi_never_distorts() {
    let text = bvh_edits::cmu(std::path::Path::new(env!("CARGO_MANIFEST_DIR")));
    let hips_and_head = |bytes: &[u8]| -> (f32, f32, usize) {
        let (st, s) = from_bvh(bytes, 0.0);
        assert_eq!(st, CINECAM_STATUS_OK, "{}", message());
        let mut info: cinecam_scene_info = unsafe { std::mem::zeroed() };
        assert_eq!(unsafe { cinecam_scene_get_info(s, &mut info) }, CINECAM_STATUS_OK);
        let mut out = vec![0.0f32; info.frame_count * 126];
        assert_eq!(unsafe { cinecam_scene_get_frames(s, out.as_mut_ptr(), out.len()) }, CINECAM_STATUS_OK);
        let mut n = 0;
        let mut buf = vec![0u8; 1 << 20];
        let cams: Vec<f32> = (0..info.frame_count).flat_map(|_| info.camera).collect();
        assert_eq!(unsafe { cinecam_trajectory_to_json(s, cams.as_ptr(), cams.len(), buf.as_mut_ptr().cast(), buf.len(), &mut n) }, CINECAM_STATUS_OK);
        unsafe { cinecam_scene_free(s) };
        (out[1], out[4 * 6 + 1], info.frame_count)
    };
    // +Z up: the same standing body as the +Y file.
    let y = hips_and_head(text.as_bytes());
    let z = hips_and_head(bvh_edits::z_up(&text).as_bytes());
    assert!((y.0 - z.0).abs() < 1e-3 && (y.1 - z.1).abs() < 1e-3 && y.1 > y.0 + 0.4, "{y:?} vs {z:?}");
    // Two figures: both imported (the scene's first actor is the first figure).
    let two = hips_and_head(bvh_edits::two_figures(&text).as_bytes());
    assert!((two.1 - y.1).abs() < 1e-3, "{two:?}");
    // 3ds Max names for the same skeleton: mapped by name, the same body.
    let m = hips_and_head(bvh_edits::renamed(&text, &bvh_edits::THREE_DS_MAX_NAMES).as_bytes());
    assert!((m.0 - y.0).abs() < 1e-3 && (m.1 - y.1).abs() < 1e-3, "{m:?} vs {y:?}");
    // Not a human body: refused with the reason.
    let (st, s) = from_bvh(bvh_edits::spine_along_the_ground(&text).as_bytes(), 0.0);
    assert_eq!(st, CINECAM_STATUS_INVALID_ARGUMENT);
    assert!(message().contains("not a plausible human body"), "{}", message());
    assert!(s.is_null());
}

#[test]
fn a_successful_call_on_a_warm_stream_allocates_nothing() {
    // Clearing the message on success, and the outputs `guard` checks, reuse their storage: a
    // director-stream push with dt = 0 (a paused game, every frame) and its latency query
    // allocate no bytes once the stream has run.
    let f = fixture();
    let mut s = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_director_stream_new(&f.intr, f.camera.as_ptr(), 6, 1.0, 0, 1, 0.0, &mut s) }, CINECAM_STATUS_OK);
    let mut cam = [0.0f32; 6];
    let push = |dt: f32, cam: &mut [f32; 6]| unsafe { cinecam_director_stream_push(s, f.pose.as_ptr(), f.pose.len(), dt, cam.as_mut_ptr(), 6) };
    for _ in 0..3 {
        assert_eq!(push(1.0 / 30.0, &mut cam), CINECAM_STATUS_OK);
    }
    let (status, peak) = alloc_count::peak(|| push(0.0, &mut cam));
    assert_eq!(status, CINECAM_STATUS_OK);
    assert_eq!(peak, 0, "a paused push allocated {peak} bytes");
    let mut l = 0.0;
    let (status, peak) = alloc_count::peak(|| unsafe { cinecam_director_stream_latency(s, &mut l) });
    assert_eq!((status, peak), (CINECAM_STATUS_OK, 0));
    unsafe { cinecam_director_stream_free(s) };
}

#[test]
fn a_bf16_generator_stays_close_to_f32_and_bad_precisions_are_refused() {
    let f = fixture();
    let (mut g, mut half) = (std::ptr::null_mut(), std::ptr::dangling_mut());
    unsafe {
        assert_eq!(cinecam_generator_new_default(&mut g), CINECAM_STATUS_OK);
        assert_eq!(cinecam_generator_with_precision(g, CINECAM_PRECISION_BF16, &mut half), CINECAM_STATUS_OK, "{}", message());
        let s = cinecam::Scene::from_json(include_str!("../examples/standing_talk.json")).unwrap();
        let mo: Vec<f32> = s.frames.iter().take(150).flat_map(|p| p.to_flat()).collect();
        let (mut a, mut b) = (vec![0.0f32; mo.len() / 126 * 6], vec![0.0f32; mo.len() / 126 * 6]);
        assert_eq!(generate(g, &f, &mo, &[1.5], 0, &mut a), CINECAM_STATUS_OK);
        assert_eq!(generate(half, &f, &mo, &[1.5], 0, &mut b), CINECAM_STATUS_OK);
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
        // docs/KERNELS.md, "bf16 recurrent weights": the shipped G over a 5 s shot.
        assert!(worst > 0.0 && worst <= 5e-3, "bf16 moved a camera value by {worst}");
        let mut again = std::ptr::dangling_mut();
        expect(cinecam_generator_with_precision(half, CINECAM_PRECISION_F32, &mut again), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generator_with_precision", "bf16 already");
        assert!(again.is_null());
        expect(cinecam_generator_with_precision(g, 7, &mut again), CINECAM_STATUS_INVALID_ARGUMENT, "cinecam_generator_with_precision", "precision is 7; expected 0");
        expect(cinecam_generator_with_precision(std::ptr::null(), 1, &mut again), CINECAM_STATUS_NULL_POINTER, "cinecam_generator_with_precision", "generator is NULL");
        cinecam_generator_free(half);
        cinecam_generator_free(g);
    }
}
