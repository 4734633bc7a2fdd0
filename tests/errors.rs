//! The bad-input contract of docs/ERRORS.md, one test per row, through the C ABI
//! (the `pub unsafe extern "C"` functions of `cinecam::ffi`, called as a C host would).
//! Also: the forced-panic proof (feature `test-hooks`), the 108,000-frame limit, the
//! memory-per-frame bound, the BVH rows (Rust API only: no C import yet), and a replay
//! of the committed fuzz corpora plus seeded random inputs through the fuzz entry points.

use std::ffi::CStr;

use cinecam::ffi::cinecam_status::{self, *};
use cinecam::ffi::*;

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
    let s = cinecam::demo::demo_scene("standing_talk").unwrap();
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
    assert_eq!(cinecam::scene::MAX_FRAMES, 108_000);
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
    let pose = cinecam::demo::demo_scene("standing_talk").unwrap().frames[0];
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
            let s = project(&f.intr, &cam, &f.pose);
            assert!(matches!(s, CINECAM_STATUS_OK), "{s:?}: {}", message());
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
// Row: E <= 0 or E > EMOTION_MAX (3)

#[test]
fn row_emotion_out_of_range() {
    assert_eq!(cinecam::director::EMOTION_MAX, 3.0);
    for e in ["0", "-1", "3.0001", "1e30"] {
        let (s, _) = parse(&scene_with(&format!("\"emotion\":{e},"), &one_frame()));
        expect(s, CINECAM_STATUS_PARSE_ERROR, "cinecam_scene_from_json", "emotion: expected 0 < E <= 3");
    }
    for e in ["0.01", "1", "3"] {
        let (s, scene) = parse(&scene_with(&format!("\"emotion\":{e},"), &one_frame()));
        expect(s, CINECAM_STATUS_OK, "", "");
        unsafe { cinecam_scene_free(scene) };
    }
    let e = cinecam::director::check_emotion(3.5, "emotion").unwrap_err();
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
        (scene_with("\"fps\":0,", &one_frame()).into_bytes(), "fps: expected a frame rate in (0, 1000], got 0"),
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
            ("cinecam_scene_from_json", Box::new(|| {
                let mut sc = std::ptr::null_mut();
                let s = cinecam_scene_from_json(f.scene_json.as_ptr().cast(), f.scene_json.len(), &mut sc);
                assert!(sc.is_null());
                s
            })),
            ("cinecam_scene_get_info", Box::new(|| { let mut i = std::mem::zeroed(); cinecam_scene_get_info(scene, &mut i) })),
            ("cinecam_scene_get_frames", Box::new(|| { let mut v = vec![0.0; f.frames * 126]; cinecam_scene_get_frames(scene, v.as_mut_ptr(), v.len()) })),
            ("cinecam_trajectory_to_json", Box::new(|| { let mut n = 0; cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n) })),
        ]
    };
    for (name, call) in &calls {
        let s = call();
        let m = message();
        assert_eq!(s, CINECAM_STATUS_INTERNAL_ERROR, "{name}");
        assert_eq!(m, format!("{name}: internal error (please report): forced panic in {name} (test hook)"));
    }
    cinecam_debug_force_panic(0);
    // The library is fully usable after a caught panic.
    expect(cinecam_check_abi(CINECAM_ABI_VERSION), CINECAM_STATUS_OK, "", "");
    expect(adjust(a, &f.intr, &f.camera, &f.pose).0, CINECAM_STATUS_OK, "", "");
    // The guard list above covers every export in the header except the six unguarded
    // ones audited in docs/ERRORS.md (version, abi_version, last_error_message, two frees,
    // and this hook); the count catches an export added without a row here.
    let header = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/include/cinecam.h")).unwrap();
    let functions: Vec<&str> = header
        .lines()
        .filter(|l| l.starts_with(|c: char| c.is_ascii_alphabetic()) && !l.starts_with("typedef"))
        .filter_map(|l| l.split_once('(').map(|(head, _)| head))
        .filter_map(|head| head.rsplit(' ').next())
        .map(|name| name.trim_start_matches('*'))
        .filter(|name| name.starts_with("cinecam_"))
        .collect();
    let unguarded = ["cinecam_version", "cinecam_abi_version", "cinecam_last_error_message", "cinecam_exact_adjustor_free", "cinecam_scene_free"];
    // Exports of the neural/streaming API, landing while this harness was written: each must
    // move into `calls` above (frees into `unguarded`, with a line in the audit table of
    // docs/ERRORS.md) as its rows are added. Anything exported and in none of the lists fails.
    const NOT_YET_COVERED: &[&str] = &[
        "cinecam_trajectory_new", "cinecam_trajectory_free", "cinecam_trajectory_duration", "cinecam_trajectory_sample",
        "cinecam_trajectory_bake", "cinecam_director_stream_new", "cinecam_director_stream_free", "cinecam_director_stream_push",
        "cinecam_director_stream_reset", "cinecam_director_stream_latency", "cinecam_adjustor_new_default",
        "cinecam_adjustor_new_from_bytes", "cinecam_adjustor_new_from_file", "cinecam_adjustor_free",
        "cinecam_adjustor_metadata_json", "cinecam_adjust", "cinecam_adjust_batch", "cinecam_generator_new_default",
        "cinecam_generator_new_from_bytes", "cinecam_generator_new_from_file", "cinecam_generator_free",
        "cinecam_generator_metadata_json", "cinecam_generate", "cinecam_generate_batch", "cinecam_stream_new",
        "cinecam_stream_push", "cinecam_stream_reset", "cinecam_stream_free",
    ];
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
    unsafe {
        cinecam_scene_free(scene);
        cinecam_exact_adjustor_free(a);
    }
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
    let s = cinecam::demo::demo_scene("walking_past").unwrap();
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
