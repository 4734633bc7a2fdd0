//! Fuzz entry points, shared by the cargo-fuzz targets (`fuzz/fuzz_targets/*.rs`,
//! `cargo +nightly fuzz run <target>`) and the corpus replay in `tests/errors.rs`
//! (which includes this file with `#[path]`, so it may use only `cinecam`,
//! `serde_json` and `std`).
//!
//! Each entry takes arbitrary bytes and panics only when cinecam breaks the contract
//! of docs/ERRORS.md:
//! - any panic inside cinecam (libfuzzer-sys's panic hook aborts even when the FFI
//!   `guard` would have caught it, so a caught panic is still a crash here);
//! - `CINECAM_STATUS_INTERNAL_ERROR` from any export;
//! - a failure without a message naming the function, or a success with a stale message;
//! - an OK status with a non-finite or out-of-range output;
//! - the C ABI and the Rust API disagreeing on the same input.
//!
//! Buffers handed to the C ABI are always at least as long as the length passed with
//! them (passing more would be the caller's undefined behaviour, not a finding).

use std::ffi::CStr;
use std::sync::OnceLock;

use cinecam::bvh::{ImportOptions, import_bvh};
use cinecam::ffi::cinecam_status::{self, *};
use cinecam::ffi::*;
use cinecam::scene::Scene;

/// Upper bound on frames a fuzz input may ask the FFI sequence to build, so one
/// input cannot spend seconds (the 108,000-frame limit itself is tested in tests/errors.rs).
const MAX_FUZZ_FRAMES: usize = 8;
const MAX_OPS: usize = 48;

fn last_error() -> String {
    // SAFETY: cinecam returns a valid NUL-terminated string owned by this thread.
    unsafe { CStr::from_ptr(cinecam_last_error_message()) }.to_string_lossy().into_owned()
}

/// Checks the status/message contract; true on OK.
fn check(status: cinecam_status, function: &str) -> bool {
    let msg = last_error();
    assert_ne!(status, CINECAM_STATUS_INTERNAL_ERROR, "{function} hit an internal error: {msg}");
    if status == CINECAM_STATUS_OK {
        assert!(msg.is_empty(), "{function} succeeded but left the message {msg:?}");
        true
    } else {
        assert!(
            msg.starts_with(function) && msg.len() > function.len() + 2,
            "{function} returned {status:?} with message {msg:?}"
        );
        false
    }
}

fn finite(values: &[f32]) -> bool {
    values.iter().all(|v| v.is_finite())
}

// ---------------------------------------------------------------------------
// Scene JSON: Scene::from_json and cinecam_scene_from_json on the same bytes.

pub fn scene_json(data: &[u8]) {
    let mut scene = std::ptr::dangling_mut::<cinecam_scene>();
    // SAFETY: data is valid for data.len() bytes; scene is a writable pointer.
    let status = unsafe { cinecam_scene_from_json(data.as_ptr().cast(), data.len(), &mut scene) };
    let ok = check(status, "cinecam_scene_from_json");
    let rust = std::str::from_utf8(data).ok().map(Scene::from_json);
    match &rust {
        Some(r) => assert_eq!(r.is_ok(), ok, "Rust and C disagree: {:?} vs {status:?}", r.as_ref().err()),
        None => assert_eq!(status, CINECAM_STATUS_PARSE_ERROR, "non-UTF-8 input"),
    }
    if !ok {
        assert!(scene.is_null(), "a failed parse must write NULL to *out");
        assert_eq!(status, CINECAM_STATUS_PARSE_ERROR);
        if let Some(Err(e)) = &rust {
            assert!(!e.message.is_empty());
        }
        return;
    }
    let parsed = rust.unwrap().unwrap();
    // SAFETY: scene is live until the free below; every buffer matches its length.
    unsafe {
        let mut info: cinecam_scene_info = std::mem::zeroed();
        assert!(check(cinecam_scene_get_info(scene, &mut info), "cinecam_scene_get_info"));
        assert!(info.frame_count >= 1 && info.frame_count <= cinecam::limits::MAX_FRAMES);
        assert!(info.fps > 0.0 && info.fps <= 1000.0);
        assert!(info.emotion > 0.0 && info.emotion.is_finite());
        assert!(finite(&info.camera));
        let mut fov = [0.0f32; 2];
        assert!(check(cinecam_intrinsics_fov(&info.intrinsics, &mut fov[0], &mut fov[1]), "cinecam_intrinsics_fov"));
        let n = info.frame_count * CINECAM_POSE_FLOATS as usize;
        let mut frames = vec![0.0f32; n];
        assert!(check(cinecam_scene_get_frames(scene, frames.as_mut_ptr(), n), "cinecam_scene_get_frames"));
        assert!(finite(&frames));
        let flat: Vec<f32> = parsed.frames.iter().flat_map(|p| p.to_flat()).collect();
        assert!(flat.iter().zip(&frames).all(|(a, b)| a.to_bits() == b.to_bits()));
        if info.frame_count <= 64 {
            let cams: Vec<f32> = (0..info.frame_count).flat_map(|_| info.camera).collect();
            let json = trajectory(scene, &cams).expect("the scene's own camera makes a trajectory");
            let v: serde_json::Value = serde_json::from_str(&json).expect("trajectory JSON parses");
            assert_eq!(v["summary"]["frames"].as_u64(), Some(info.frame_count as u64));
        }
        cinecam_scene_free(scene);
    }
}

/// Size query, then fill; returns the JSON or None on a non-OK status.
unsafe fn trajectory(scene: *const cinecam_scene, cams: &[f32]) -> Option<String> {
    let mut needed = usize::MAX;
    // SAFETY: forwarded; cams is valid for its length and buffer NULL with length 0.
    let s = unsafe { cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut needed) };
    if s != CINECAM_STATUS_BUFFER_TOO_SMALL {
        check(s, "cinecam_trajectory_to_json");
        return None;
    }
    let _ = check(s, "cinecam_trajectory_to_json");
    let mut buf = vec![0x55u8; needed + 1];
    let mut written = 0usize;
    // SAFETY: buf holds needed + 1 bytes.
    let s = unsafe { cinecam_trajectory_to_json(scene, cams.as_ptr(), cams.len(), buf.as_mut_ptr().cast(), buf.len(), &mut written) };
    assert!(check(s, "cinecam_trajectory_to_json"));
    assert_eq!(written, needed);
    assert_eq!(buf[written], 0);
    Some(String::from_utf8(buf[..written].to_vec()).expect("trajectory JSON is UTF-8"))
}

// ---------------------------------------------------------------------------
// BVH import: the Rust importer, then `cinecam_scene_from_bvh` on the same bytes.

pub fn bvh_import(data: &[u8]) {
    let Some((&b, text)) = data.split_first() else { return };
    let options = ImportOptions {
        target_fps: [30.0, 24.0, 60.0, 7.5][(b & 3) as usize],
        drop_tpose: b & 4 == 0,
        repair_glitches: b & 8 == 0,
        scale: if b & 16 != 0 { Some(0.01) } else { None },
        ..ImportOptions::default()
    };
    match import_bvh(text, &options) {
        Ok(clip) => {
            assert!(!clip.frames.is_empty());
            assert_eq!(clip.fps, options.target_fps);
            assert!(clip.scale.is_finite() && clip.scale > 0.0, "scale {}", clip.scale);
            assert!(clip.source_fps.is_finite() && clip.source_fps > 0.0);
            for (t, p) in clip.frames.iter().enumerate() {
                assert!(finite(&p.to_flat()), "frame {t} of an imported clip is not finite");
            }
            assert!(clip.floor_height.is_finite());
        }
        Err(e) => assert!(!e.message.is_empty()),
    }
    scene_from_bvh(data);
}

// ---------------------------------------------------------------------------
// A sequence of FFI calls with arbitrary sizes and values.

struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()])
    }
    /// Mostly plausible values, often the nasty ones, sometimes raw bits.
    fn f32(&mut self) -> f32 {
        match self.byte() {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => f32::NEG_INFINITY,
            3 => 1e30,
            4 => -1e30,
            5 => f32::MAX,
            6 => f32::MIN,
            7 => 0.0,
            8 => -0.0,
            9 => f32::MIN_POSITIVE / 2.0,
            10 => 1e-30,
            11..=15 => f32::from_bits(self.u32()),
            b => (b as f32 - 136.0) / 16.0,
        }
    }
    /// A length near `nominal`: usually right, sometimes 0, off by one, or up to 255.
    fn len(&mut self, nominal: usize) -> usize {
        match self.byte() % 8 {
            0..=3 => nominal,
            4 => 0,
            5 => nominal + 1,
            6 => nominal.saturating_sub(1),
            _ => self.byte() as usize,
        }
    }
}

struct Base {
    pose: Vec<f32>,
    camera: [f32; 6],
    intrinsics: cinecam_intrinsics,
}

fn base() -> &'static Base {
    static BASE: OnceLock<Base> = OnceLock::new();
    BASE.get_or_init(|| {
        let s = cinecam::Scene::from_json(include_str!("../../examples/standing_talk.json")).expect("example scene");
        Base { pose: s.frames[0].to_flat(), camera: s.camera.to_array(), intrinsics: (&s.intrinsics).into() }
    })
}

/// A buffer of `len` elements taken cyclically from `source` (NULL when `len` is 0 and `null_if_empty`).
fn buffer(source: &[f32], len: usize) -> Vec<f32> {
    (0..len).map(|i| source[i % source.len()]).collect()
}

fn ptr_or_null<T>(v: &[T], null: bool) -> *const T {
    if null { std::ptr::null() } else { v.as_ptr() }
}

fn mut_ptr_or_null<T>(v: &mut [T], null: bool) -> *mut T {
    if null { std::ptr::null_mut() } else { v.as_mut_ptr() }
}

fn scene_text(frames: usize, pose: &[f32], camera: &[f32; 6], emotion: f32, fps: f32) -> String {
    let num = |x: f32| if x.is_finite() { format!("{x:?}") } else { "0".to_string() };
    let joints: Vec<String> = pose.chunks(6).map(|c| format!("[{}]", c.iter().map(|x| num(*x)).collect::<Vec<_>>().join(","))).collect();
    let frame = format!("[{}]", joints.join(","));
    format!(
        r#"{{"format":"cinecam-scene","version":1,"fps":{},"emotion":{},"camera":[{}],"actor":{{"frames":[{}]}}}}"#,
        num(fps),
        num(emotion),
        camera.iter().map(|x| num(*x)).collect::<Vec<_>>().join(","),
        vec![frame; frames].join(",")
    )
}

pub fn ffi_calls(data: &[u8]) {
    let b = base();
    let mut input = Bytes(data);
    let mut pose = b.pose.clone();
    let mut camera = b.camera;
    let mut intrinsics = b.intrinsics;
    let mut options: Option<cinecam_adjust_options> = None;
    for _ in 0..MAX_OPS {
        if input.0.is_empty() {
            break;
        }
        let op = input.byte() % 19;
        // Which pointer (if any) this call passes as NULL: 0 = none.
        let null_mask = if input.byte() % 8 == 0 { 1u32 << (input.byte() % 6) } else { 0 };
        let null = |k: u32| null_mask & (1 << k) != 0;
        // SAFETY (all blocks below): every pointer is NULL or points to a live buffer
        // at least as long as the length passed with it.
        match op {
            0 => match input.byte() % 7 {
                0 => intrinsics.focal_length_mm = input.f32(),
                1 => intrinsics.sensor_width_mm = input.f32(),
                2 => intrinsics.sensor_height_mm = input.f32(),
                3 => intrinsics.width_px = if input.byte() & 1 == 0 { input.byte() as u32 * 64 } else { input.u32() },
                4 => intrinsics.height_px = if input.byte() & 1 == 0 { input.byte() as u32 * 64 } else { input.u32() },
                5 => intrinsics.gate_fit = input.byte() as u32 % 6,
                _ => intrinsics.near_clip_m = input.f32(),
            },
            1 => camera[input.byte() as usize % 6] = input.f32(),
            2 => {
                if input.byte() & 1 == 0 {
                    let i = input.byte() as usize % pose.len();
                    pose[i] = input.f32();
                } else {
                    // Move one joint's position (e.g. onto the camera: "inside the actor").
                    let j = input.byte() as usize % 21;
                    let onto_camera = input.byte() & 1 == 0;
                    for a in 0..3 {
                        pose[6 * j + a] = if onto_camera { camera[a] } else { input.f32() };
                    }
                }
            }
            3 => {
                if input.byte() & 1 == 0 {
                    options = None;
                } else {
                    let mut o = options.unwrap_or_else(|| unsafe {
                        let mut o = std::mem::zeroed();
                        assert!(check(cinecam_adjust_options_default(&mut o), "cinecam_adjust_options_default"));
                        o
                    });
                    match input.byte() % 5 {
                        0 => o.body_sigma_m = input.f32(),
                        1 => o.lie_threshold_m = input.f32(),
                        2 => o.max_translation_m = input.f32().clamp(-1.0, 4.0),
                        3 => o.tolerance_px = input.f32(),
                        _ => o.clearance_m = input.f32(),
                    }
                    options = Some(o);
                }
            }
            4 => {
                let mut fov = [0.0f32; 2];
                let s = unsafe {
                    cinecam_intrinsics_fov(
                        ptr_or_null(std::slice::from_ref(&intrinsics), null(0)),
                        mut_ptr_or_null(&mut fov[..1], null(1)),
                        mut_ptr_or_null(&mut fov[1..], null(2)),
                    )
                };
                if check(s, "cinecam_intrinsics_fov") {
                    assert!(fov.iter().all(|f| f.is_finite() && *f > 0.0 && *f < 180.0), "fov {fov:?}");
                }
            }
            5 => {
                let (cl, pl, ul, vl) = (input.len(6), input.len(126), input.len(42), input.len(21));
                let cam = buffer(&camera, cl);
                let p = buffer(&pose, pl);
                let mut uv = vec![0.0f32; ul];
                let mut vis = vec![7u8; vl];
                let s = unsafe {
                    cinecam_project_pose(
                        ptr_or_null(std::slice::from_ref(&intrinsics), null(0)),
                        ptr_or_null(&cam, null(1)),
                        cl,
                        ptr_or_null(&p, null(2)),
                        pl,
                        mut_ptr_or_null(&mut uv, null(3)),
                        ul,
                        mut_ptr_or_null(&mut vis, null(4)),
                        vl,
                    )
                };
                if check(s, "cinecam_project_pose") {
                    // The oracle of every export: OK means every output is finite.
                    assert!(finite(&uv), "OK with pixels {uv:?}");
                    let (w, h) = (intrinsics.width_px as f32, intrinsics.height_px as f32);
                    for j in 0..21 {
                        assert!(vis[j] <= 1);
                        let (u, v) = (uv[2 * j], uv[2 * j + 1]);
                        if vis[j] == 1 {
                            assert!(u.is_finite() && v.is_finite() && (0.0..=w).contains(&u) && (0.0..=h).contains(&v), "on-frame joint {j} at ({u}, {v})");
                        }
                    }
                }
            }
            6 => {
                let (cl, pl) = (input.len(6), input.len(126));
                let cam = buffer(&camera, cl);
                let p = buffer(&pose, pl);
                let mut out: cinecam_composition = unsafe { std::mem::zeroed() };
                let opt = options.as_ref().map_or(std::ptr::null(), |o| o as *const _);
                let s = unsafe {
                    cinecam_evaluate_composition(
                        ptr_or_null(std::slice::from_ref(&intrinsics), null(0)),
                        ptr_or_null(&cam, null(1)),
                        cl,
                        ptr_or_null(&p, null(2)),
                        pl,
                        opt,
                        mut_ptr_or_null(std::slice::from_mut(&mut out), null(4)),
                    )
                };
                if check(s, "cinecam_evaluate_composition") {
                    check_composition(&out);
                }
            }
            7 => {
                let (cl, pl, ol) = (input.len(6), input.len(126), input.len(6));
                let cam = buffer(&camera, cl);
                let p = buffer(&pose, pl);
                let mut out = vec![0.0f32; ol];
                let mut report: cinecam_adjust_report = unsafe { std::mem::zeroed() };
                let opt = options.as_ref().map_or(std::ptr::null(), |o| o as *const _);
                let mut adj = std::ptr::null_mut();
                let created = unsafe { cinecam_exact_adjustor_new(opt, &mut adj) };
                let created = check(created, "cinecam_exact_adjustor_new");
                assert_eq!(created, !adj.is_null());
                let s = unsafe {
                    cinecam_exact_adjust(
                        if null(0) { std::ptr::null() } else { adj },
                        ptr_or_null(std::slice::from_ref(&intrinsics), null(1)),
                        ptr_or_null(&cam, null(2)),
                        cl,
                        ptr_or_null(&p, null(3)),
                        pl,
                        mut_ptr_or_null(&mut out, null(4)),
                        ol,
                        if null(5) { std::ptr::null_mut() } else { &mut report },
                    )
                };
                if check(s, "cinecam_exact_adjust") {
                    assert!(created);
                    assert!(finite(&out), "adjusted camera {out:?}");
                    if !null(5) {
                        assert!(finite(&[report.rotsft_before_px, report.rotsft_after_px, report.aesthetic_loss]), "report {report:?}");
                        assert!(report.method <= 4 && report.solved <= 1);
                        assert!(report.adjdis_m.is_finite() && report.adjdis_m >= 0.0, "adjdis {}", report.adjdis_m);
                        assert!((0.0..=100.0).contains(&report.visacc_pct));
                    }
                }
                unsafe { cinecam_exact_adjustor_free(adj) };
            }
            8 => {
                let frames = 1 + input.byte() as usize % MAX_FUZZ_FRAMES;
                let emotion = input.f32();
                // Any fps the parser lets through must give the director a finite step.
                let fps = if input.byte() & 1 == 0 { 30.0 } else { input.f32() };
                let text = scene_text(frames, &pose, &camera, emotion, fps);
                let mut scene = std::ptr::null_mut();
                let s = unsafe { cinecam_scene_from_json(text.as_ptr().cast(), text.len(), &mut scene) };
                if !check(s, "cinecam_scene_from_json") {
                    continue;
                }
                let cams_len = input.len(frames * 6);
                let cams = buffer(&camera, cams_len);
                let buf_len = match input.byte() % 4 {
                    0 => 0,
                    1 => input.byte() as usize,
                    _ => 1 << 20,
                };
                let mut buf = vec![0u8; buf_len];
                let buffer_null = null(2) || buf_len == 0;
                let mut written = usize::MAX;
                let s = unsafe {
                    cinecam_trajectory_to_json(
                        if null(0) { std::ptr::null() } else { scene },
                        ptr_or_null(&cams, null(1)),
                        cams_len,
                        if buffer_null { std::ptr::null_mut() } else { buf.as_mut_ptr().cast() },
                        buf_len,
                        if null(3) { std::ptr::null_mut() } else { &mut written },
                    )
                };
                if check(s, "cinecam_trajectory_to_json") {
                    assert!(written < buf_len && buf[written] == 0);
                    serde_json::from_slice::<serde_json::Value>(&buf[..written]).expect("trajectory JSON parses");
                } else if s == CINECAM_STATUS_BUFFER_TOO_SMALL {
                    assert!(written != usize::MAX && (buffer_null || written + 1 > buf_len), "written {written}, buffer {buf_len}");
                }
                let fl = input.len(frames * 126);
                let mut fb = vec![0.0f32; fl];
                let s = unsafe { cinecam_scene_get_frames(scene, mut_ptr_or_null(&mut fb, null(4)), fl) };
                if check(s, "cinecam_scene_get_frames") {
                    assert!(finite(&fb));
                }
                let mut cams = vec![0.0f32; frames * 6];
                let s = unsafe { cinecam_scene_direct(std::ptr::null(), scene, input.byte() as u32 % 7, 1, cams.as_mut_ptr(), cams.len()) };
                if check(s, "cinecam_scene_direct") {
                    assert!(finite(&cams), "the director returned OK with {cams:?}");
                }
                unsafe { cinecam_scene_free(scene) };
            }
            9 => {
                let v = input.u32();
                let ok = check(cinecam_check_abi(v), "cinecam_check_abi");
                assert_eq!(ok, v == cinecam_abi_version());
            }
            11..=18 => neural_op(op, &mut input, null_mask, &pose, &camera, &intrinsics),
            _ => {
                // Reset to the plausible base so later calls reach the solver again.
                pose.copy_from_slice(&b.pose);
                camera = b.camera;
                intrinsics = b.intrinsics;
            }
        }
    }
}

fn check_composition(c: &cinecam_composition) {
    assert!(c.visible.iter().all(|v| *v <= 1));
    assert_eq!(c.visible_count, c.visible.iter().map(|v| *v as u32).sum::<u32>());
    assert!(c.shot_side <= 3 && c.standing <= 1 && c.has_body_centre <= 1);
    // A centre needs a visible joint; visible joints may still have no centre when all their
    // weights underflow (joints > ~5 m from the Spine), which cinecam reports as "no centre".
    assert!(c.has_body_centre == 0 || c.visible_count > 0);
    if c.has_body_centre == 1 {
        assert!(finite(&c.body_centre_px) && finite(&c.candidates_px), "composition {c:?}");
        assert!(c.rotsft_px.is_finite() && c.rotsft_px >= 0.0, "rotsft {}", c.rotsft_px);
    } else {
        assert_eq!(c.rotsft_px, -1.0);
    }
}

// ---------------------------------------------------------------------------
// Weight files: the loaders of ψ and G, in Rust and through the C ABI, on the same bytes.

/// ψ and G from `data`: Rust and C must agree, a failure must carry a message, and a model
/// that loads must give finite cameras (or a clean error) for a plausible request.
pub fn weights(data: &[u8]) {
    let b = base();
    let psi = cinecam::nn::Psi::from_bytes(data);
    let g = cinecam::nn::Generator::from_bytes(data);
    if let Err(e) = &psi {
        assert!(!e.message.is_empty());
    }
    if let Err(e) = &g {
        assert!(!e.message.is_empty());
    }
    // SAFETY: data is valid for its length; every buffer below matches the length passed.
    unsafe {
        let mut a = std::ptr::dangling_mut::<cinecam_adjustor>();
        let ok = check(cinecam_adjustor_new_from_bytes(data.as_ptr(), data.len(), &mut a), "cinecam_adjustor_new_from_bytes");
        assert_eq!(ok, psi.is_ok(), "Rust and C disagree on ψ: {:?}", psi.as_ref().err());
        assert_eq!(ok, !a.is_null(), "a failed load must write NULL to *out");
        if ok {
            let mut out = [0.0f32; 6];
            let s = cinecam_adjust(a, &b.intrinsics, b.camera.as_ptr(), 6, b.pose.as_ptr(), 126, out.as_mut_ptr(), 6, std::ptr::null_mut());
            if check(s, "cinecam_adjust") {
                assert!(finite(&out), "ψ from a loaded file gave {out:?} with OK");
            }
            cinecam_adjustor_free(a);
        }
        let mut h = std::ptr::dangling_mut::<cinecam_generator>();
        let ok = check(cinecam_generator_new_from_bytes(data.as_ptr(), data.len(), &mut h), "cinecam_generator_new_from_bytes");
        assert_eq!(ok, g.is_ok(), "Rust and C disagree on G: {:?}", g.as_ref().err());
        assert_eq!(ok, !h.is_null(), "a failed load must write NULL to *out");
        if ok {
            let motion: Vec<f32> = (0..3).flat_map(|_| b.pose.iter().copied()).collect();
            let mut out = [0.0f32; 18];
            let e = [1.0f32];
            let s = cinecam_generate(h, std::ptr::null(), &b.intrinsics, motion.as_ptr(), motion.len(), e.as_ptr(), 1, b.camera.as_ptr(), 6, 7, 0, out.as_mut_ptr(), 18);
            if check(s, "cinecam_generate") {
                assert!(finite(&out), "G from a loaded file gave {out:?} with OK");
            }
            let mut st = std::ptr::null_mut();
            if check(cinecam_stream_new(h, b.camera.as_ptr(), 6, 1.0, 7, &mut st), "cinecam_stream_new") {
                let mut c = [0.0f32; 6];
                if check(cinecam_stream_push(st, b.pose.as_ptr(), 126, c.as_mut_ptr(), 6), "cinecam_stream_push") {
                    assert!(finite(&c), "G's stream gave {c:?} with OK");
                }
                cinecam_stream_free(st);
            }
            cinecam_generator_free(h);
        }
    }
}

// ---------------------------------------------------------------------------
// ffi_calls: the neural, shot and live-loop exports.

struct Models {
    psi: usize,
    g: usize,
}

/// The embedded ψ and G, made once (handles are shareable; never freed).
fn models() -> &'static Models {
    static M: OnceLock<Models> = OnceLock::new();
    M.get_or_init(|| {
        let (mut a, mut g) = (std::ptr::null_mut(), std::ptr::null_mut());
        // SAFETY: writable out pointers.
        unsafe {
            assert!(check(cinecam_adjustor_new_default(&mut a), "cinecam_adjustor_new_default"));
            assert!(check(cinecam_generator_new_default(&mut g), "cinecam_generator_new_default"));
        }
        Models { psi: a as usize, g: g as usize }
    })
}

fn emotion_value(input: &mut Bytes) -> f32 {
    match input.byte() % 4 {
        0 => input.f32(),
        1 => 3.0 + input.byte() as f32 / 64.0,
        _ => 0.05 + input.byte() as f32 / 90.0,
    }
}

fn neural_op(op: u8, input: &mut Bytes, null_mask: u32, pose: &[f32], camera: &[f32; 6], intrinsics: &cinecam_intrinsics) {
    let m = models();
    let null = |k: u32| null_mask & (1 << k) != 0;
    let psi = if null(0) { std::ptr::null() } else { m.psi as *const cinecam_adjustor };
    let g = if null(0) { std::ptr::null() } else { m.g as *const cinecam_generator };
    let intr = ptr_or_null(std::slice::from_ref(intrinsics), null(1));
    // SAFETY (all blocks): every pointer is NULL or valid for the length passed with it.
    unsafe {
        match op {
            11 => {
                let (cl, pl, ol) = (input.len(6), input.len(126), input.len(6));
                let (cam, p) = (buffer(camera, cl), buffer(pose, pl));
                let mut out = vec![0.0f32; ol];
                let mut report: cinecam_adjust_report = std::mem::zeroed();
                let s = cinecam_adjust(psi, intr, ptr_or_null(&cam, null(2)), cl, ptr_or_null(&p, null(3)), pl, mut_ptr_or_null(&mut out, null(4)), ol, if null(5) { std::ptr::null_mut() } else { &mut report });
                if check(s, "cinecam_adjust") {
                    assert!(finite(&out), "ψ gave {out:?}");
                    if !null(5) {
                        assert_eq!(report.method, CINECAM_ADJUST_METHOD_NETWORK);
                        assert!(report.adjdis_m.is_finite() && (0.0..=100.0).contains(&report.visacc_pct));
                    }
                }
            }
            12 => {
                let count = input.byte() as usize % 4;
                let (cl, pl, ol) = (input.len(count * 6), input.len(count * 126), input.len(count * 6));
                let (cam, p) = (buffer(camera, cl), buffer(pose, pl));
                let mut out = vec![0.0f32; ol];
                let s = cinecam_adjust_batch(psi, intr, count, ptr_or_null(&cam, null(2)), cl, ptr_or_null(&p, null(3)), pl, mut_ptr_or_null(&mut out, null(4)), ol);
                if check(s, "cinecam_adjust_batch") {
                    assert!(finite(&out));
                }
            }
            13 | 14 => {
                let frames = input.byte() as usize % (MAX_FUZZ_FRAMES + 1);
                let (ml, cl, ol) = (input.len(frames * 126), input.len(6), input.len(frames * 6));
                let el = match input.byte() % 4 {
                    0 => frames,
                    1 => input.byte() as usize % 10,
                    _ => 1,
                };
                let emotion: Vec<f32> = (0..el).map(|_| emotion_value(input)).collect();
                let (mo, cam) = (buffer(pose, ml), buffer(camera, cl));
                let mut out = vec![0.0f32; ol];
                let seed = input.u32() as u64;
                let flags = input.byte() as u32 % 4;
                let with_psi = input.byte() & 1 == 0;
                if op == 13 {
                    let s = cinecam_generate(g, if with_psi { m.psi as *const _ } else { std::ptr::null() }, intr, ptr_or_null(&mo, null(2)), ml, ptr_or_null(&emotion, null(3)), el, ptr_or_null(&cam, null(4)), cl, seed, flags, mut_ptr_or_null(&mut out, null(5)), ol);
                    if check(s, "cinecam_generate") {
                        assert!(finite(&out), "G gave {out:?}");
                    }
                } else {
                    let s = cinecam_direct(intr, ptr_or_null(&mo, null(2)), ml, ptr_or_null(&emotion, null(3)), el, ptr_or_null(&cam, null(4)), cl, input.byte() as u32 % 8, seed, mut_ptr_or_null(&mut out, null(5)), ol);
                    if check(s, "cinecam_direct") {
                        assert!(finite(&out), "the director gave {out:?}");
                    }
                }
            }
            15 => {
                let batch = input.byte() as usize % 3;
                let frames = input.byte() as usize % 4;
                let (ml, el, cl, ol) = (input.len(batch * frames * 126), input.len(batch), input.len(batch * 6), input.len(batch * frames * 6));
                let emotion: Vec<f32> = (0..el).map(|_| emotion_value(input)).collect();
                let (mo, cam) = (buffer(pose, ml), buffer(camera, cl));
                let mut out = vec![0.0f32; ol];
                let (flags, threads) = (input.byte() as u32 % 4, input.byte() as u32 % 4);
                let s = cinecam_generate_batch(g, std::ptr::null(), intr, batch, frames, ptr_or_null(&mo, null(2)), ml, ptr_or_null(&emotion, null(3)), el, ptr_or_null(&cam, null(4)), cl, 3, flags, threads, mut_ptr_or_null(&mut out, null(5)), ol);
                if check(s, "cinecam_generate_batch") {
                    assert!(finite(&out));
                }
            }
            16 => {
                // G's stream: new, a few pushes (poses possibly NaN), reset, push, free.
                let cl = input.len(6);
                let cam = buffer(camera, cl);
                let e = emotion_value(input);
                let mut st = std::ptr::dangling_mut::<cinecam_stream>();
                let ok = check(cinecam_stream_new(g, ptr_or_null(&cam, null(2)), cl, e, 5, &mut st), "cinecam_stream_new");
                assert_eq!(ok, !st.is_null());
                if !ok {
                    let mut c = [0.0f32; 6];
                    check(cinecam_stream_push(std::ptr::null_mut(), pose.as_ptr(), 126, c.as_mut_ptr(), 6), "cinecam_stream_push");
                    return;
                }
                for _ in 0..1 + input.byte() % 4 {
                    let mut p = pose.to_vec();
                    if input.byte() % 4 == 0 {
                        let i = input.byte() as usize % 126;
                        p[i] = input.f32();
                    }
                    let (pl, ol) = (input.len(126), input.len(6));
                    let p = buffer(&p, pl);
                    let mut c = vec![0.0f32; ol];
                    if input.byte() % 8 == 0 {
                        check(cinecam_stream_reset(st), "cinecam_stream_reset");
                    }
                    if check(cinecam_stream_push(st, ptr_or_null(&p, null(3)), pl, mut_ptr_or_null(&mut c, null(4)), ol), "cinecam_stream_push") {
                        assert!(finite(&c), "G's stream gave {c:?}");
                    }
                }
                cinecam_stream_free(st);
            }
            17 => {
                // The director stream with fuzzed dt (NaN, negative, 0, > 0.5 s) and resets.
                let cl = input.len(6);
                let cam = buffer(camera, cl);
                let (e, style, duration) = (emotion_value(input), input.byte() as u32 % 8, input.f32());
                let mut st = std::ptr::dangling_mut::<cinecam_director_stream>();
                let ok = check(cinecam_director_stream_new(intr, ptr_or_null(&cam, null(2)), cl, e, style, 9, duration, &mut st), "cinecam_director_stream_new");
                assert_eq!(ok, !st.is_null());
                if !ok {
                    return;
                }
                for _ in 0..1 + input.byte() % 6 {
                    let dt = match input.byte() % 4 {
                        0 => input.f32(),
                        1 => 1.0 / 60.0,
                        _ => input.byte() as f32 / 256.0,
                    };
                    let (pl, ol) = (input.len(126), input.len(6));
                    let p = buffer(pose, pl);
                    let mut c = vec![0.0f32; ol];
                    if check(cinecam_director_stream_push(st, ptr_or_null(&p, null(3)), pl, dt, mut_ptr_or_null(&mut c, null(4)), ol), "cinecam_director_stream_push") {
                        assert!(finite(&c), "the director stream gave {c:?}");
                    }
                    if input.byte() % 6 == 0 {
                        let rl = input.len(6);
                        let rc = buffer(camera, rl);
                        check(cinecam_director_stream_reset(st, ptr_or_null(&rc, null(5)), rl), "cinecam_director_stream_reset");
                    }
                }
                let mut lat = -1.0f64;
                if check(cinecam_director_stream_latency(st, &mut lat), "cinecam_director_stream_latency") {
                    assert!(lat.is_finite() && lat >= 0.0);
                }
                cinecam_director_stream_free(st);
            }
            _ => {
                // Trajectories: fuzzed cameras and fps, sampling at fuzzed times, baking.
                let n = 1 + input.byte() as usize % MAX_FUZZ_FRAMES;
                let cl = input.len(n * 6);
                let mut cams = buffer(camera, cl);
                if input.byte() % 4 == 0 && !cams.is_empty() {
                    let i = input.byte() as usize % cams.len();
                    cams[i] = input.f32();
                }
                let fps = match input.byte() % 3 {
                    0 => input.f32(),
                    _ => 30.0,
                };
                let mut t = std::ptr::dangling_mut::<cinecam_trajectory>();
                let ok = check(cinecam_trajectory_new(ptr_or_null(&cams, null(2)), cl, fps, &mut t), "cinecam_trajectory_new");
                assert_eq!(ok, !t.is_null());
                if !ok {
                    return;
                }
                let mut d = -1.0f64;
                assert!(check(cinecam_trajectory_duration(t, &mut d), "cinecam_trajectory_duration"));
                assert!(d.is_finite() && d >= 0.0);
                for _ in 0..1 + input.byte() % 3 {
                    let time = input.f32() as f64;
                    let ol = input.len(6);
                    let mut c = vec![0.0f32; ol];
                    if check(cinecam_trajectory_sample(t, time, mut_ptr_or_null(&mut c, null(3)), ol), "cinecam_trajectory_sample") {
                        assert!(finite(&c), "sample at {time} gave {c:?}");
                    }
                }
                let rate = match input.byte() % 3 {
                    0 => input.f32(),
                    _ => 30.0,
                };
                let (pt, at) = (input.f32(), input.f32());
                let mut count = usize::MAX;
                let s = cinecam_trajectory_bake(t, rate, pt, at, std::ptr::null_mut(), 0, &mut count);
                if s == CINECAM_STATUS_BUFFER_TOO_SMALL {
                    let _ = check(s, "cinecam_trajectory_bake");
                    let mut keys = vec![0.0f32; count * 13];
                    let s = cinecam_trajectory_bake(t, rate, pt, at, keys.as_mut_ptr(), keys.len(), &mut count);
                    assert!(check(s, "cinecam_trajectory_bake"));
                    assert!(finite(&keys), "fps {fps} rate {rate} tol {pt} {at} cams {cams:?}: keys {keys:?}");
                } else {
                    assert!(!check(s, "cinecam_trajectory_bake") || count == 0);
                }
                cinecam_trajectory_free(t);
            }
        }
    }
}

/// `cinecam_scene_from_bvh` on fuzzed bytes (the first byte picks the fps), then the scene's
/// screenplay shot by G and by the director.
pub fn scene_from_bvh(data: &[u8]) {
    let Some((&b, text)) = data.split_first() else { return };
    let fps = [0.0, 24.0, 60.0, f32::NAN, -1.0, 1e9, 7.5, 30.0][(b & 7) as usize];
    let mut scene = std::ptr::dangling_mut::<cinecam_scene>();
    // SAFETY: text is valid for its length; the out pointers are writable.
    unsafe {
        let ok = check(cinecam_scene_from_bvh(text.as_ptr(), text.len(), fps, &mut scene), "cinecam_scene_from_bvh");
        assert_eq!(ok, !scene.is_null());
        if !ok {
            return;
        }
        let mut info: cinecam_scene_info = std::mem::zeroed();
        assert!(check(cinecam_scene_get_info(scene, &mut info), "cinecam_scene_get_info"));
        let n = info.frame_count * CINECAM_POSE_FLOATS as usize;
        let mut frames = vec![0.0f32; n];
        assert!(check(cinecam_scene_get_frames(scene, frames.as_mut_ptr(), n), "cinecam_scene_get_frames"));
        assert!(finite(&frames) && finite(&info.camera));
        if info.frame_count <= 64 {
            let m = models();
            let mut out = vec![0.0f32; info.frame_count * 6];
            if check(cinecam_scene_generate(m.g as *const _, m.psi as *const _, scene, 1, out.as_mut_ptr(), out.len()), "cinecam_scene_generate") {
                assert!(finite(&out));
            }
            if check(cinecam_scene_direct(std::ptr::null(), scene, b as u32 % 6, 1, out.as_mut_ptr(), out.len()), "cinecam_scene_direct") {
                assert!(finite(&out));
            }
        }
        cinecam_scene_free(scene);
    }
}
