//! The C ABI of whole shots: BVH import into a scene, the reference director
//! on raw arrays, and a scene's screenplay (all its segments) shot by G or by
//! the director.

use super::models::{cinecam_adjustor, cinecam_generator, lend_emotion};
use super::{
    CINECAM_STATUS_INVALID_ARGUMENT, FfiError, cinecam_intrinsics, cinecam_scene, cinecam_status, expect_len, guard, input, output, read_camera,
    reference, write_cameras,
};
use crate::adjust::ExactAdjuster;
use crate::bvh::{ImportOptions, import_bvh};
use crate::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
use crate::kernels::Isa;
use crate::placement::Placement;
use crate::pose::{Pose, motion_from_flat};
use crate::scene::Scene;

type FfiResult<T> = std::result::Result<T, FfiError>;

fn style(code: u32) -> FfiResult<Style> {
    StyleKind::ALL
        .get(code as usize)
        .map(|k| Style::new(*k))
        .ok_or_else(|| FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("style is {code}; expected 0..=5 (steady, handheld, push-in, lateral-track, orbit-drift, crane)")))
}


/// A scene from BVH bytes (any rig the built-in maps know: Unity, Mixamo, CMU, Daz, Bandai,
/// LAFAN1), retargeted to the 21 joints, resampled to `fps` (0 for 30), the floor at y = 0,
/// with a rough full-shot camera. Malformed files give `CINECAM_STATUS_PARSE_ERROR` with the line.
///
/// # Safety
/// `bytes` must be valid for `len` bytes; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_from_bvh(bytes: *const u8, len: usize, fps: f32, out: *mut *mut cinecam_scene) -> cinecam_status {
    guard("cinecam_scene_from_bvh", || unsafe {
        let out = output(out, 1, "out")?;
        out[0] = std::ptr::null_mut();
        let bytes = input(bytes, len, "bytes")?;
        let target_fps = if fps == 0.0 { 30.0 } else { fps };
        let clip = import_bvh(bytes, &ImportOptions { target_fps, ..ImportOptions::default() })?;
        let mut inner = Scene::from_motion("bvh", clip.grounded_frames(), clip.fps, 1.0)?;
        inner.other_actors = clip.grounded_others();
        out[0] = Box::into_raw(Box::new(cinecam_scene { inner }));
        Ok(())
    })
}

/// The reference director: a camera per frame of `motion` (T × 126) into `out_cameras` (T × 6),
/// from the start camera `camera` (used as given: adjust it first if you want it on a third).
/// `emotion` holds 1 or T values; `style` 0..=5 (steady, handheld, push-in, lateral-track,
/// orbit-drift, crane). Deterministic for a seed.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_direct(
    intrinsics: *const cinecam_intrinsics,
    motion: *const f32,
    motion_len: usize,
    emotion: *const f32,
    emotion_len: usize,
    camera: *const f32,
    camera_len: usize,
    style_code: u32,
    seed: u64,
    out_cameras: *mut f32,
    out_cameras_len: usize,
) -> cinecam_status {
    guard("cinecam_direct", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let motion = motion_from_flat(input(motion, motion_len, "motion")?, "motion")?;
        let emotion = lend_emotion(input(emotion, emotion_len, "emotion")?, motion.len(), &mut Vec::new())?;
        let start = read_camera(camera, camera_len)?;
        expect_len(out_cameras_len, motion.len() * 6, "out_cameras", "floats (T x 6)")?;
        let settings = DirectorSettings { style: style(style_code)?, seed, ..Default::default() };
        let shot = direct(&motion, &emotion, &start, &i, &settings)?;
        write_cameras(&shot.cameras, output(out_cameras, out_cameras_len, "out_cameras")?);
        Ok(())
    })
}

/// Shoots a scene's whole screenplay with G (its segments: continue from the last camera, or cut
/// to a freshly adjusted placement; one continuous shot when it has none). Cuts are adjusted with
/// `adjustor` (ψ), or the exact adjuster when it is NULL. Writes frame_count × 6 floats.
///
/// # Safety
/// `generator` and `scene` must be live; `adjustor` may be NULL; `out_cameras` valid for its length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_generate(
    generator: *const cinecam_generator,
    adjustor: *const cinecam_adjustor,
    scene: *const cinecam_scene,
    seed: u64,
    out_cameras: *mut f32,
    out_cameras_len: usize,
) -> cinecam_status {
    guard("cinecam_scene_generate", || unsafe {
        let g = reference(generator, "generator")?;
        let psi = if adjustor.is_null() { None } else { Some(&(*adjustor)) };
        let s = &reference(scene, "scene")?.inner;
        expect_len(out_cameras_len, s.frames.len() * 6, "out_cameras", "floats (frame_count x 6)")?;
        let cams = s.shoot(|pose, rough| adjust_cut(psi, pose, rough, s), |m, e, start| g.generate_for(m, e, start, seed))?;
        write_cameras(&cams, output(out_cameras, out_cameras_len, "out_cameras")?);
        Ok(())
    })
}

/// As `cinecam_scene_generate` with the reference director (`style` 0..=5) instead of G.
///
/// # Safety
/// `scene` must be live; `adjustor` may be NULL; `out_cameras` valid for its length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_direct(
    adjustor: *const cinecam_adjustor,
    scene: *const cinecam_scene,
    style_code: u32,
    seed: u64,
    out_cameras: *mut f32,
    out_cameras_len: usize,
) -> cinecam_status {
    guard("cinecam_scene_direct", || unsafe {
        let psi = if adjustor.is_null() { None } else { Some(&(*adjustor)) };
        let s = &reference(scene, "scene")?.inner;
        expect_len(out_cameras_len, s.frames.len() * 6, "out_cameras", "floats (frame_count x 6)")?;
        let settings = DirectorSettings { style: style(style_code)?, seed, fps: s.fps, ..Default::default() };
        let cams = s.shoot(|pose, rough| adjust_cut(psi, pose, rough, s), |m, e, start| direct(m, &Emotion::Constant(e), start, &s.intrinsics, &settings).map(|d| d.cameras))?;
        write_cameras(&cams, output(out_cameras, out_cameras_len, "out_cameras")?);
        Ok(())
    })
}

fn adjust_cut(psi: Option<&cinecam_adjustor>, pose: &Pose, rough: &Placement, s: &Scene) -> crate::error::Result<Placement> {
    match psi {
        Some(a) => a.adjust_pose(pose, rough, &s.intrinsics),
        None => Ok(ExactAdjuster::default().adjust(pose, rough, &s.intrinsics)?.placement),
    }
}

impl cinecam_generator {
    fn generate_for(&self, motion: &[Pose], emotion: f32, start: &Placement, seed: u64) -> crate::error::Result<Vec<Placement>> {
        self.inner.generate(Isa::active(), motion, &Emotion::Constant(emotion), start, seed)
    }
}



