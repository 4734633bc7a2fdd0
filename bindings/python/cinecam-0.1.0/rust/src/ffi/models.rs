//! The C ABI of the networks: ψ (`cinecam_adjustor`), G (`cinecam_generator`)
//! and G's frame-by-frame stream (`cinecam_stream`). Handles of ψ and G are
//! immutable and may be shared by threads; a stream belongs to one thread.

use std::ffi::{CStr, c_char};
use std::sync::Arc;

use super::{
    AdjustCall, CINECAM_STATUS_BUFFER_TOO_SMALL, CINECAM_STATUS_INVALID_ARGUMENT, CINECAM_STATUS_NULL_POINTER, FfiError, cinecam_adjust_report,
    cinecam_intrinsics, cinecam_status, expect_len, guard, input, output, read_camera, read_pose, reference, write, write_cameras,
};
use crate::adjust::ExactAdjuster;
use crate::composition::{self, CompositionParams};
use crate::director::Emotion;
use crate::error::Result;
use crate::kernels::{Isa, Precision};
use crate::metrics::adjustment_metrics;
use crate::nn::defaults::{default_generator, default_psi};
use crate::nn::{Generator, GeneratorStream, Psi};
use crate::placement::Placement;
use crate::nn::layers::sized;
use crate::pose::{POSE_FLOATS, Pose, motion_into};

use super::scratch::{AdjustScratch, GenerateScratch, Pool};

/// `flags` bit for `cinecam_generate`: adjust the start camera onto a third first (the paper's
/// flag 2), with the given ψ or, when it is NULL, the exact adjuster.
pub const CINECAM_GENERATE_ADJUST: u32 = 1;
/// `precision` of `cinecam_generator_with_precision`: the recurrent weights as trained (f32).
pub const CINECAM_PRECISION_F32: u32 = 0;
/// `precision` of `cinecam_generator_with_precision`: the GRU's recurrent weights rounded to
/// bfloat16 (arithmetic stays f32; docs/KERNELS.md gives the error bound against f32).
pub const CINECAM_PRECISION_BF16: u32 = 1;
/// `method` of a report from `cinecam_adjust`: the network ψ.
pub const CINECAM_ADJUST_METHOD_NETWORK: u32 = 5;

/// Opaque: the aesthetic adjustor network ψ, with its calls' scratch.
pub struct cinecam_adjustor {
    pub(super) inner: Psi,
    scratch: Pool<AdjustScratch>,
}

/// Opaque: the trajectory generator network G, with its calls' scratch.
pub struct cinecam_generator {
    pub(super) inner: Arc<Generator>,
    scratch: Pool<GenerateScratch>,
}

impl cinecam_adjustor {
    fn new(inner: Psi) -> Self {
        cinecam_adjustor { inner, scratch: Pool::default() }
    }

    /// ψ on one pair with the handle's scratch.
    pub(super) fn adjust_pose(&self, pose: &Pose, rough: &Placement, i: &crate::intrinsics::Intrinsics) -> Result<Placement> {
        let mut out = [Placement::default()];
        self.scratch.with(|s| self.inner.adjust_batch_into(Isa::active(), std::slice::from_ref(pose), std::slice::from_ref(rough), i, &mut s.network, &mut out))?;
        Ok(out[0])
    }
}

impl cinecam_generator {
    fn new(inner: Generator) -> Self {
        cinecam_generator { inner: Arc::new(inner), scratch: Pool::default() }
    }
}

/// Opaque: G one frame at a time, for a live game (one stream per thread).
pub struct cinecam_stream {
    inner: GeneratorStream,
}

type FfiResult<T> = std::result::Result<T, FfiError>;

/// # Safety
/// `path` must be NULL or a NUL-terminated string.
unsafe fn read_file(path: *const c_char) -> FfiResult<Vec<u8>> {
    if path.is_null() {
        return Err(FfiError(CINECAM_STATUS_NULL_POINTER, "path is NULL".into()));
    }
    // SAFETY: the caller promises a NUL-terminated string.
    let path = unsafe { CStr::from_ptr(path) }.to_str().map_err(|_| FfiError(CINECAM_STATUS_INVALID_ARGUMENT, "path is not UTF-8".into()))?;
    std::fs::read(path).map_err(|e| FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("cannot read {path}: {e}")))
}

/// # Safety
/// `out` must point to a writable pointer.
unsafe fn create<T>(out: *mut *mut T, make: impl FnOnce() -> Result<T>) -> FfiResult<()> {
    let out = unsafe { output(out, 1, "out") }?;
    out[0] = std::ptr::null_mut();
    out[0] = Box::into_raw(Box::new(make()?));
    Ok(())
}

/// Writes NULL to `*out` (when `out` is usable) before anything else can fail, so a failed
/// constructor always leaves `*out` = NULL, as the contract says (docs/ERRORS.md).
///
/// # Safety
/// `out` must be NULL or point to a writable pointer.
unsafe fn clear<T>(out: *mut *mut T) {
    if let Ok(o) = unsafe { output(out, 1, "out") } {
        o[0] = std::ptr::null_mut();
    }
}

/// # Safety
/// `ptr` must come from `Box::into_raw` of a `T` (or be NULL) and not be used afterwards.
unsafe fn destroy<T>(ptr: *mut T) {
    if !ptr.is_null() {
        // SAFETY: created by `create`.
        drop(unsafe { Box::from_raw(ptr) });
    }
}

/// Writes `json` + NUL to a caller buffer with the size-query convention of `cinecam_trajectory_to_json`.
unsafe fn write_string(json: &str, buffer: *mut c_char, buffer_len: usize, out_len: *mut usize) -> FfiResult<()> {
    unsafe { write(out_len, json.len(), "out_len") }?;
    if buffer.is_null() || buffer_len < json.len() + 1 {
        return Err(FfiError(CINECAM_STATUS_BUFFER_TOO_SMALL, format!("buffer holds {buffer_len} bytes; {} are needed (JSON plus NUL)", json.len() + 1)));
    }
    let buf = unsafe { output(buffer.cast::<u8>(), buffer_len, "buffer") }?;
    buf[..json.len()].copy_from_slice(json.as_bytes());
    buf[json.len()] = 0;
    Ok(())
}

// --- ψ ---------------------------------------------------------------------------------------

/// The trained ψ compiled into the library; `CINECAM_STATUS_NOT_AVAILABLE` if this build has none.
///
/// # Safety
/// `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjustor_new_default(out: *mut *mut cinecam_adjustor) -> cinecam_status {
    guard("cinecam_adjustor_new_default", || unsafe { create(out, || Ok(cinecam_adjustor::new(default_psi()?))) })
}

/// ψ from a weight file in memory (safetensors, docs/MODELS.md).
///
/// # Safety
/// `bytes` must be valid for `len` bytes; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjustor_new_from_bytes(bytes: *const u8, len: usize, out: *mut *mut cinecam_adjustor) -> cinecam_status {
    guard("cinecam_adjustor_new_from_bytes", || unsafe {
        clear(out);
        let bytes = input(bytes, len, "bytes")?;
        create(out, || Ok(cinecam_adjustor::new(Psi::from_bytes(bytes)?)))
    })
}

/// ψ from a weight file on disk (`path` is NUL-terminated UTF-8).
///
/// # Safety
/// `path` must be a NUL-terminated string; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjustor_new_from_file(path: *const c_char, out: *mut *mut cinecam_adjustor) -> cinecam_status {
    guard("cinecam_adjustor_new_from_file", || unsafe {
        clear(out);
        let bytes = read_file(path)?;
        create(out, || Ok(cinecam_adjustor::new(Psi::from_bytes(&bytes)?)))
    })
}

/// Frees ψ; NULL is ignored.
///
/// # Safety
/// `adjustor` must come from a `cinecam_adjustor_new_*` function and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjustor_free(adjustor: *mut cinecam_adjustor) {
    unsafe { destroy(adjustor) }
}

/// ψ's metadata (architecture, provenance) as JSON, with the size-query convention.
///
/// # Safety
/// `adjustor` must be live; `buffer` NULL or valid for `buffer_len` bytes; `out_len` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjustor_metadata_json(adjustor: *const cinecam_adjustor, buffer: *mut c_char, buffer_len: usize, out_len: *mut usize) -> cinecam_status {
    guard("cinecam_adjustor_metadata_json", || unsafe {
        let a = reference(adjustor, "adjustor")?;
        write_string(&a.inner.metadata.to_string(), buffer, buffer_len, out_len)
    })
}

/// C0* = ψ(M0, C0): the network's rule-of-thirds adjustment of `camera` (6 floats) for `pose`
/// (126 floats). `out_report` may be NULL; its `method` is `CINECAM_ADJUST_METHOD_NETWORK`.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjust(
    adjustor: *const cinecam_adjustor,
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_report: *mut cinecam_adjust_report,
) -> cinecam_status {
    guard("cinecam_adjust", || unsafe {
        let a = reference(adjustor, "adjustor")?;
        let one = AdjustCall { intrinsics, camera, camera_len, pose, pose_len, out_camera, out_camera_len, out_report };
        one.run(|pose, c0, i, report_wanted| {
            let c1 = a.adjust_pose(pose, c0, i)?;
            // The report costs two composition evaluations: only when asked for.
            let report = report_wanted.then(|| {
                let params = CompositionParams::default();
                let (before, after) = (composition::evaluate(pose, c0, i, &params), composition::evaluate(pose, &c1, i, &params));
                let m = adjustment_metrics(c0, &before, &c1, &after, i.width_px);
                let solved = m.rotsft_after_px.is_some_and(|d| d <= 1.0) && before.visible == after.visible;
                cinecam_adjust_report::new(&m, CINECAM_ADJUST_METHOD_NETWORK, solved)
            });
            Ok((c1, report))
        })
    })
}

/// ψ over `count` (pose, camera) pairs: `cameras` count × 6, `poses` count × 126, `out_cameras` count × 6.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjust_batch(
    adjustor: *const cinecam_adjustor,
    intrinsics: *const cinecam_intrinsics,
    count: usize,
    cameras: *const f32,
    cameras_len: usize,
    poses: *const f32,
    poses_len: usize,
    out_cameras: *mut f32,
    out_cameras_len: usize,
) -> cinecam_status {
    guard("cinecam_adjust_batch", || unsafe {
        let a = reference(adjustor, "adjustor")?;
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let too_many = || FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("count {count} is too large"));
        expect_len(cameras_len, count.checked_mul(6).ok_or_else(too_many)?, "cameras", "floats (count x 6)")?;
        expect_len(poses_len, count.checked_mul(POSE_FLOATS).ok_or_else(too_many)?, "poses", "floats (count x 126)")?;
        expect_len(out_cameras_len, count * 6, "out_cameras", "floats (count x 6)")?;
        if count == 0 {
            return Ok(());
        }
        let cams = input(cameras, cameras_len, "cameras")?;
        let poses = input(poses, poses_len, "poses")?;
        let out = output(out_cameras, out_cameras_len, "out_cameras")?;
        a.scratch.with(|scratch| {
            motion_into(poses, "poses", &mut scratch.poses)?;
            scratch.cameras.clear();
            for (k, c) in cams.chunks_exact(6).enumerate() {
                scratch.cameras.push(Placement::from_slice_checked(c, &|| format!("cameras[{k}]"))?);
            }
            let adjusted = sized(&mut scratch.adjusted, count);
            a.inner.adjust_batch_into(Isa::active(), &scratch.poses, &scratch.cameras, &i, &mut scratch.network, adjusted)?;
            write_cameras(adjusted, out);
            Ok(())
        })
    })
}

// --- G ---------------------------------------------------------------------------------------

/// The trained G compiled into the library; `CINECAM_STATUS_NOT_AVAILABLE` if this build has none.
///
/// # Safety
/// `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_new_default(out: *mut *mut cinecam_generator) -> cinecam_status {
    guard("cinecam_generator_new_default", || unsafe { create(out, || Ok(cinecam_generator::new(default_generator()?))) })
}

/// G from a weight file in memory.
///
/// # Safety
/// `bytes` must be valid for `len` bytes; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_new_from_bytes(bytes: *const u8, len: usize, out: *mut *mut cinecam_generator) -> cinecam_status {
    guard("cinecam_generator_new_from_bytes", || unsafe {
        clear(out);
        let bytes = input(bytes, len, "bytes")?;
        create(out, || Ok(cinecam_generator::new(Generator::from_bytes(bytes)?)))
    })
}

/// G from a weight file on disk (`path` is NUL-terminated UTF-8).
///
/// # Safety
/// `path` must be a NUL-terminated string; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_new_from_file(path: *const c_char, out: *mut *mut cinecam_generator) -> cinecam_status {
    guard("cinecam_generator_new_from_file", || unsafe {
        clear(out);
        let bytes = read_file(path)?;
        create(out, || Ok(cinecam_generator::new(Generator::from_bytes(&bytes)?)))
    })
}

/// Frees G; NULL is ignored. Streams made from it stay valid (they share the weights).
///
/// # Safety
/// `generator` must come from a `cinecam_generator_new_*` function and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_free(generator: *mut cinecam_generator) {
    unsafe { destroy(generator) }
}

/// A new G with the weights of `generator` and its recurrent weights stored at `precision`
/// (`CINECAM_PRECISION_F32` or `CINECAM_PRECISION_BF16`); `generator` itself is unchanged, so
/// every handle has one precision for its whole life. Free the new one with `cinecam_generator_free`.
/// Going back from bf16 to f32 is refused: the rounded weights cannot be restored.
///
/// # Safety
/// `generator` must be live; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_with_precision(generator: *const cinecam_generator, precision: u32, out: *mut *mut cinecam_generator) -> cinecam_status {
    guard("cinecam_generator_with_precision", || unsafe {
        clear(out);
        let g = reference(generator, "generator")?;
        let precision = match precision {
            CINECAM_PRECISION_F32 => Precision::F32,
            CINECAM_PRECISION_BF16 => Precision::Bf16,
            other => return Err(FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("precision is {other}; expected 0 (CINECAM_PRECISION_F32) or 1 (CINECAM_PRECISION_BF16)"))),
        };
        if precision == Precision::F32 && g.inner.precision() != Precision::F32 {
            return Err(FfiError(CINECAM_STATUS_INVALID_ARGUMENT, "precision: this generator's recurrent weights are bf16 already; load the weights again for f32".into()));
        }
        create(out, || Ok(cinecam_generator::new((*g.inner).clone().with_precision(precision))))
    })
}

/// G's metadata as JSON, with the size-query convention.
///
/// # Safety
/// `generator` must be live; `buffer` NULL or valid for `buffer_len` bytes; `out_len` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_metadata_json(generator: *const cinecam_generator, buffer: *mut c_char, buffer_len: usize, out_len: *mut usize) -> cinecam_status {
    guard("cinecam_generator_metadata_json", || unsafe {
        let g = reference(generator, "generator")?;
        write_string(&g.inner.metadata.to_string(), buffer, buffer_len, out_len)
    })
}

/// The emotion of a request: one value for the shot or one per frame. A curve is copied into
/// `storage`'s buffer, which the caller takes back from the `Emotion::PerFrame` after the call.
pub(super) fn lend_emotion(e: &[f32], frames: usize, storage: &mut Vec<f32>) -> FfiResult<Emotion> {
    match e.len() {
        1 => Ok(Emotion::Constant(e[0])),
        n if n == frames => {
            let mut curve = std::mem::take(storage);
            curve.clear();
            curve.extend_from_slice(e);
            Ok(Emotion::PerFrame(curve))
        }
        n => Err(FfiError(super::CINECAM_STATUS_INVALID_LENGTH, format!("emotion: expected 1 value or one per frame ({frames}), got {n}"))),
    }
}

/// The start camera: `camera` as given, or adjusted onto a third when `flags` asks.
fn start_camera(adjustor: Option<&cinecam_adjustor>, flags: u32, pose: &crate::pose::Pose, c0: Placement, i: &crate::intrinsics::Intrinsics) -> FfiResult<Placement> {
    if flags & !CINECAM_GENERATE_ADJUST != 0 {
        return Err(FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("flags has unknown bits 0x{:x}", flags & !CINECAM_GENERATE_ADJUST)));
    }
    if flags & CINECAM_GENERATE_ADJUST == 0 {
        return Ok(c0);
    }
    Ok(match adjustor {
        Some(a) => a.adjust_pose(pose, &c0, i)?,
        None => ExactAdjuster::default().adjust(pose, &c0, i)?.placement,
    })
}

/// C' = G(M, E, C0*): a camera per frame of `motion` (T × 126 floats) into `out_cameras` (T × 6).
/// `emotion` holds 1 value or T values. With `CINECAM_GENERATE_ADJUST` in `flags` the start camera
/// is first adjusted onto a third by `adjustor` (ψ), or by the exact adjuster when it is NULL.
/// The same inputs and seed give bit-identical output.
///
/// # Safety
/// Every pointer must be valid for its stated length; `adjustor` may be NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generate(
    generator: *const cinecam_generator,
    adjustor: *const cinecam_adjustor,
    intrinsics: *const cinecam_intrinsics,
    motion: *const f32,
    motion_len: usize,
    emotion: *const f32,
    emotion_len: usize,
    camera: *const f32,
    camera_len: usize,
    seed: u64,
    flags: u32,
    out_cameras: *mut f32,
    out_cameras_len: usize,
) -> cinecam_status {
    guard("cinecam_generate", || unsafe {
        let g = reference(generator, "generator")?;
        let adjustor = if adjustor.is_null() { None } else { Some(&*adjustor) };
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let motion = input(motion, motion_len, "motion")?;
        let c0 = read_camera(camera, camera_len)?;
        let emotion = input(emotion, emotion_len, "emotion")?;
        g.scratch.with(|scratch| {
            motion_into(motion, "motion", &mut scratch.poses)?;
            let frames = scratch.poses.len();
            let emotion = lend_emotion(emotion, frames, &mut scratch.curve)?;
            expect_len(out_cameras_len, frames * 6, "out_cameras", "floats (T x 6)")?;
            let out = output(out_cameras, out_cameras_len, "out_cameras")?;
            let start = start_camera(adjustor, flags, &scratch.poses[0], c0, &i)?;
            let cameras = sized(&mut scratch.cameras, frames);
            let result = g.inner.generate_into(Isa::active(), &scratch.poses, &emotion, &start, seed, &mut scratch.network, cameras);
            if let Emotion::PerFrame(curve) = emotion {
                scratch.curve = curve;
            }
            result?;
            write_cameras(cameras, out);
            Ok(())
        })
    })
}

/// `batch` shots of `frames` frames each: `motion` batch × frames × 126, `emotions` batch values,
/// `cameras` batch × 6, `out_cameras` batch × frames × 6; shot k uses seed `seed + k`. `threads`
/// (0 or 1: the calling thread only) splits the batch over that many threads.
///
/// # Safety
/// Every pointer must be valid for its stated length; `adjustor` may be NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generate_batch(
    generator: *const cinecam_generator,
    adjustor: *const cinecam_adjustor,
    intrinsics: *const cinecam_intrinsics,
    batch: usize,
    frames: usize,
    motion: *const f32,
    motion_len: usize,
    emotions: *const f32,
    emotions_len: usize,
    cameras: *const f32,
    cameras_len: usize,
    seed: u64,
    flags: u32,
    threads: u32,
    out_cameras: *mut f32,
    out_cameras_len: usize,
) -> cinecam_status {
    guard("cinecam_generate_batch", || unsafe {
        let g = reference(generator, "generator")?;
        let adjustor = if adjustor.is_null() { None } else { Some(&*adjustor) };
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let too_many = || FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("batch {batch} x frames {frames} is too large"));
        let per_shot = frames.checked_mul(POSE_FLOATS).ok_or_else(too_many)?;
        expect_len(motion_len, batch.checked_mul(per_shot).ok_or_else(too_many)?, "motion", "floats (batch x frames x 126)")?;
        expect_len(emotions_len, batch, "emotions", "values (one per shot)")?;
        expect_len(cameras_len, batch * 6, "cameras", "floats (batch x 6)")?;
        expect_len(out_cameras_len, batch * frames * 6, "out_cameras", "floats (batch x frames x 6)")?;
        if batch == 0 {
            return Ok(());
        }
        if frames == 0 {
            return Err(FfiError(super::CINECAM_STATUS_INVALID_LENGTH, "frames: expected at least one frame per shot, got 0".into()));
        }
        let flat = input(motion, motion_len, "motion")?;
        let e = input(emotions, emotions_len, "emotions")?;
        let c = input(cameras, cameras_len, "cameras")?;
        let out = output(out_cameras, out_cameras_len, "out_cameras")?;
        // Shots first..first + count, all together through the network, into `part`.
        let run = |first: usize, count: usize, part: &mut [f32]| -> FfiResult<()> {
            g.scratch.with(|scratch| {
                motion_into(&flat[first * per_shot..(first + count) * per_shot], "motion", &mut scratch.poses)?;
                scratch.starts.clear();
                for k in first..first + count {
                    let c0 = Placement::from_slice_checked(&c[k * 6..k * 6 + 6], &|| format!("cameras[{k}]"))?;
                    let shot = &scratch.poses[(k - first) * frames];
                    scratch.starts.push(start_camera(adjustor, flags, shot, c0, &i).map_err(|FfiError(s, m)| FfiError(s, format!("shot {k}: {m}")))?);
                }
                let cameras = sized(&mut scratch.cameras, count * frames);
                let emotions = &e[first..first + count];
                let shot_seed = seed.wrapping_add(first as u64);
                // The network numbers the shots of this part from 0: name the part when it is not the whole batch.
                let part_name = |e: crate::error::Error| if count == batch { e } else { e.context(format!("shots {first}..{}", first + count)) };
                g.inner.generate_batch_into(Isa::active(), frames, &scratch.poses, emotions, &scratch.starts, shot_seed, &mut scratch.network, cameras).map_err(part_name)?;
                write_cameras(cameras, part);
                Ok(())
            })
        };
        let workers = (threads.max(1) as usize).min(batch);
        if workers == 1 {
            return run(0, batch, out);
        }
        // Each part numbers its shots from 0: check what names a shot before splitting.
        g.inner.check_shot_emotions(e)?;
        let chunk = batch.div_ceil(workers);
        std::thread::scope(|s| {
            let handles: Vec<_> = out
                .chunks_mut(chunk * frames * 6)
                .enumerate()
                .map(|(w, part)| s.spawn(move || run(w * chunk, part.len() / (frames * 6), part)))
                .collect();
            handles.into_iter().try_for_each(|h| {
                h.join().unwrap_or_else(|_| Err(FfiError(super::CINECAM_STATUS_INTERNAL_ERROR, "a batch worker panicked".into())))
            })
        })
    })
}

// --- streaming ---------------------------------------------------------------------------------

/// A stream of G from the start camera `camera` (6 floats, already adjusted), emotion E and seed:
/// push one pose per model frame (30 fps), get one camera back, equal to `cinecam_generate` on the
/// same frames and seed.
///
/// # Safety
/// `generator` must be live; `camera` valid for `camera_len` floats; `out` a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_stream_new(
    generator: *const cinecam_generator,
    camera: *const f32,
    camera_len: usize,
    emotion: f32,
    seed: u64,
    out: *mut *mut cinecam_stream,
) -> cinecam_status {
    guard("cinecam_stream_new", || unsafe {
        clear(out);
        let g = reference(generator, "generator")?;
        let start = read_camera(camera, camera_len)?;
        create(out, || Ok(cinecam_stream { inner: GeneratorStream::new(Arc::clone(&g.inner), Isa::active(), start, emotion, seed)? }))
    })
}

/// The camera (6 floats) for the next pose (126 floats).
///
/// # Safety
/// `stream` must be live and used by one thread at a time; the buffers valid for their lengths.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_stream_push(stream: *mut cinecam_stream, pose: *const f32, pose_len: usize, out_camera: *mut f32, out_camera_len: usize) -> cinecam_status {
    guard("cinecam_stream_push", || unsafe {
        let s = output(stream, 1, "stream")?;
        let pose = read_pose(pose, pose_len)?;
        expect_len(out_camera_len, 6, "out_camera", "floats")?;
        let cam = s[0].inner.push(&pose)?;
        output(out_camera, 6, "out_camera")?.copy_from_slice(&cam.to_array());
        Ok(())
    })
}

/// Starts the stream over (the next pose is frame 0 of a new shot).
///
/// # Safety
/// `stream` must be live.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_stream_reset(stream: *mut cinecam_stream) -> cinecam_status {
    guard("cinecam_stream_reset", || unsafe {
        output(stream, 1, "stream")?[0].inner.reset();
        Ok(())
    })
}

/// Frees a stream; NULL is ignored.
///
/// # Safety
/// `stream` must come from `cinecam_stream_new` and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_stream_free(stream: *mut cinecam_stream) {
    unsafe { destroy(stream) }
}
