//! The live loop's C ABI (docs/LIVE.md): scrub-safe trajectories, and the two
//! variable-frame-rate streams a host pushes its frames into — the reference
//! director's (`cinecam_director_stream_*`) and G's
//! (`cinecam_generator_live_stream_*`). The streams' exports are one line each
//! into [`stream`], which holds their checks and locking once.

use std::sync::Mutex;

use super::cinecam_status::{CINECAM_STATUS_BUFFER_TOO_SMALL, CINECAM_STATUS_INVALID_ARGUMENT, CINECAM_STATUS_INVALID_LENGTH};
use super::models::cinecam_generator;
use super::{FfiError, cinecam_intrinsics, cinecam_status, expect_len, guard, input, output, read_camera, reference, write};
use crate::error::Result;
use crate::kernels::Isa;
use crate::live::model::GeneratorModel;
use crate::live::{DirectorModel, LiveStream};
use crate::placement::Placement;

/// Floats per baked key: [time, x, y, z, yaw, pitch, roll, then the 6 slopes per second].
pub const CINECAM_BAKED_KEY_FLOATS: u32 = 13;

/// Opaque: a camera trajectory evaluated at any time. Immutable: share one across threads.
pub struct cinecam_trajectory {
    inner: crate::live::Trajectory,
}

/// Opaque: the reference director run live from host frames of any length. Calls on one
/// stream are serialised by a lock; feed it from one thread, since frames must come in order.
pub struct cinecam_director_stream {
    inner: Mutex<LiveStream<DirectorModel>>,
}

/// # Safety
/// As for `input`.
unsafe fn read_cameras(cameras: *const f32, cameras_len: usize) -> std::result::Result<Vec<Placement>, FfiError> {
    let flat = unsafe { input(cameras, cameras_len, "cameras") }?;
    if flat.is_empty() || !flat.len().is_multiple_of(6) {
        return Err(FfiError(CINECAM_STATUS_INVALID_LENGTH, format!("cameras: expected T x 6 floats with T >= 1, got {}", flat.len())));
    }
    Ok(flat
        .chunks_exact(6)
        .enumerate()
        .map(|(t, c)| Placement::from_slice_checked(c, &|| format!("cameras[{t}]")))
        .collect::<Result<Vec<_>>>()?)
}

/// The shared bodies of the two live-stream families (`cinecam_director_stream_*` and
/// `cinecam_generator_live_stream_*`): one lock, one set of checks.
mod stream {
    use std::sync::{Mutex, MutexGuard};

    use crate::ffi::cinecam_status::CINECAM_STATUS_INTERNAL_ERROR;
    use crate::ffi::{FfiError, expect_len, output, read_camera, read_pose, write};
    use crate::live::{CameraModel, LiveStream};

    type Shared<M> = Mutex<LiveStream<M>>;

    fn lock<M: CameraModel>(stream: &Shared<M>) -> std::result::Result<MutexGuard<'_, LiveStream<M>>, FfiError> {
        stream
            .lock()
            .map_err(|_| FfiError(CINECAM_STATUS_INTERNAL_ERROR, "an earlier call on this stream failed inside cinecam; free it and make a new one".into()))
    }

    /// # Safety
    /// `pose` valid for `pose_len` floats, `out_camera` for `out_camera_len`.
    pub(super) unsafe fn push<M: CameraModel>(
        stream: &Shared<M>,
        pose: *const f32,
        pose_len: usize,
        dt_s: f32,
        out_camera: *mut f32,
        out_camera_len: usize,
    ) -> std::result::Result<(), FfiError> {
        let pose = unsafe { read_pose(pose, pose_len) }?;
        expect_len(out_camera_len, 6, "out_camera", "floats")?;
        let out = unsafe { output(out_camera, 6, "out_camera") }?;
        let camera = lock(stream)?.push(&pose, dt_s)?;
        out.copy_from_slice(&camera.to_array());
        Ok(())
    }

    /// # Safety
    /// `camera` NULL or valid for `camera_len` floats.
    pub(super) unsafe fn reset<M: CameraModel>(stream: &Shared<M>, camera: *const f32, camera_len: usize) -> std::result::Result<(), FfiError> {
        let camera = if camera.is_null() { None } else { Some(unsafe { read_camera(camera, camera_len) }?) };
        Ok(lock(stream)?.reset(camera.as_ref())?)
    }

    /// # Safety
    /// `out_seconds` writable.
    pub(super) unsafe fn latency<M: CameraModel>(stream: &Shared<M>, out_seconds: *mut f64) -> std::result::Result<(), FfiError> {
        let latency = lock(stream)?.latency();
        unsafe { write(out_seconds, latency, "out_seconds") }
    }
}

/// Makes a trajectory from `cameras` (T × 6 floats, T >= 1) spaced 1/`fps` seconds apart.
/// Positions follow a C1 cubic spline (Catmull-Rom) and rotations a slerp-built spline of
/// unit quaternions. Free with `cinecam_trajectory_free`.
///
/// # Safety
/// `cameras` must be valid for `cameras_len` floats; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_trajectory_new(
    cameras: *const f32,
    cameras_len: usize,
    fps: f32,
    out: *mut *mut cinecam_trajectory,
) -> cinecam_status {
    guard("cinecam_trajectory_new", || unsafe {
        let out = output(out, 1, "out")?;
        out[0] = std::ptr::null_mut();
        let inner = crate::live::Trajectory::new(&read_cameras(cameras, cameras_len)?, fps)?;
        out[0] = Box::into_raw(Box::new(cinecam_trajectory { inner }));
        Ok(())
    })
}

/// Frees a trajectory; NULL is ignored.
///
/// # Safety
/// `trajectory` must come from `cinecam_trajectory_new` and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_trajectory_free(trajectory: *mut cinecam_trajectory) {
    if !trajectory.is_null() {
        // SAFETY: created by Box::into_raw in cinecam_trajectory_new.
        drop(unsafe { Box::from_raw(trajectory) });
    }
}

/// Seconds from the first camera to the last: (T − 1) / fps.
///
/// # Safety
/// `trajectory` must be a live trajectory; `out_seconds` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_trajectory_duration(trajectory: *const cinecam_trajectory, out_seconds: *mut f64) -> cinecam_status {
    guard("cinecam_trajectory_duration", || unsafe {
        let t = &reference(trajectory, "trajectory")?.inner;
        write(out_seconds, t.duration(), "out_seconds")
    })
}

/// Writes the camera at `time_s` seconds (6 floats) to `out_camera`: the same bits for the
/// same time whatever was sampled before, so scrubbing and reverse playback are exact.
/// Held at the first and last cameras outside [0, duration].
///
/// # Safety
/// `trajectory` must be a live trajectory; `out_camera` valid for `out_camera_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_trajectory_sample(
    trajectory: *const cinecam_trajectory,
    time_s: f64,
    out_camera: *mut f32,
    out_camera_len: usize,
) -> cinecam_status {
    guard("cinecam_trajectory_sample", || unsafe {
        let t = &reference(trajectory, "trajectory")?.inner;
        expect_len(out_camera_len, 6, "out_camera", "floats")?;
        let camera = t.sample(time_s)?;
        output(out_camera, 6, "out_camera")?.copy_from_slice(&camera.to_array());
        Ok(())
    })
}

/// Bakes the trajectory to keyframes: samples it at `rate_hz` and keeps only the keys that
/// per-channel cubic Hermite curves through the other keys (Unity's AnimationCurve) cannot
/// reproduce within `pos_tol_m` metres and `angle_tol_deg` degrees at every sample (e.g.
/// 0.001 and 0.05). Each key is `CINECAM_BAKED_KEY_FLOATS` floats. `*out_key_count` receives
/// the number of keys; if `out_keys` is NULL or `out_keys_len` is under key_count × 13,
/// returns `CINECAM_STATUS_BUFFER_TOO_SMALL`, so call once to size the buffer and again to fill it.
///
/// # Safety
/// `trajectory` must be a live trajectory; `out_keys` NULL or valid for `out_keys_len` floats;
/// `out_key_count` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_trajectory_bake(
    trajectory: *const cinecam_trajectory,
    rate_hz: f32,
    pos_tol_m: f32,
    angle_tol_deg: f32,
    out_keys: *mut f32,
    out_keys_len: usize,
    out_key_count: *mut usize,
) -> cinecam_status {
    guard("cinecam_trajectory_bake", || unsafe {
        let t = &reference(trajectory, "trajectory")?.inner;
        let keys = crate::live::bake(t, rate_hz, pos_tol_m, angle_tol_deg)?;
        write(out_key_count, keys.len(), "out_key_count")?;
        let needed = keys.len() * crate::live::BAKED_KEY_FLOATS;
        if out_keys.is_null() || out_keys_len < needed {
            return Err(FfiError(
                CINECAM_STATUS_BUFFER_TOO_SMALL,
                format!("out_keys holds {out_keys_len} floats; the {} keys need {needed}", keys.len()),
            ));
        }
        let buf = output(out_keys, needed, "out_keys")?;
        for (key, chunk) in keys.iter().zip(buf.chunks_exact_mut(crate::live::BAKED_KEY_FLOATS)) {
            chunk.copy_from_slice(&key.to_array());
        }
        Ok(())
    })
}

/// Makes a live director: push one host frame at a time with `cinecam_director_stream_push`.
/// The director starts from `camera` (6 floats; adjust it onto a third first for the best
/// framing) at the constant emotion `emotion` (0.05 <= E <= 3) in `style` (0 steady, 1 handheld,
/// 2 push-in, 3 lateral-track, 4 orbit-drift, 5 crane) with noise drawn from `seed`.
/// `duration_s` is the shot's expected length, over which push-in, orbit and crane ease
/// their move (0: 5 s; afterwards the move holds). Free with `cinecam_director_stream_free`.
///
/// # Safety
/// `intrinsics` must point to a readable struct; `camera` valid for `camera_len` floats;
/// `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_director_stream_new(
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    emotion: f32,
    style: u32,
    seed: u64,
    duration_s: f32,
    out: *mut *mut cinecam_director_stream,
) -> cinecam_status {
    guard("cinecam_director_stream_new", || unsafe {
        use crate::director::{DirectorSettings, Style, StyleKind};
        let out = output(out, 1, "out")?;
        out[0] = std::ptr::null_mut();
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let camera = read_camera(camera, camera_len)?;
        let kind = *StyleKind::ALL.get(style as usize).ok_or_else(|| {
            FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("style is {style}; expected 0..={}", StyleKind::ALL.len() - 1))
        })?;
        // At most one shot of the frame limit (108,000 frames at 30 fps = 3600 s); a longer
        // duration overflowed the frame count below.
        let max_s = crate::limits::MAX_FRAMES as f32 / crate::live::MODEL_FPS;
        if !(duration_s.is_finite() && duration_s >= 0.0 && duration_s <= max_s) {
            return Err(FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("duration_s is {duration_s}; expected 0 <= duration_s <= {max_s} (0 for 5 s)")));
        }
        let settings = DirectorSettings { style: Style::new(kind), seed, fps: crate::live::MODEL_FPS, ..Default::default() };
        let shot_frames = (duration_s > 0.0).then(|| (duration_s * settings.fps).round() as usize + 1);
        let model = DirectorModel::new(&i, &settings, emotion, shot_frames)?;
        let inner = Mutex::new(LiveStream::new(model, &camera)?);
        out[0] = Box::into_raw(Box::new(cinecam_director_stream { inner }));
        Ok(())
    })
}

/// Frees a director stream; NULL is ignored.
///
/// # Safety
/// `stream` must come from `cinecam_director_stream_new` and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_director_stream_free(stream: *mut cinecam_director_stream) {
    if !stream.is_null() {
        // SAFETY: created by Box::into_raw in cinecam_director_stream_new.
        drop(unsafe { Box::from_raw(stream) });
    }
}

/// Pushes one host frame: the actor's `pose` (126 floats) and `dt_s`, the seconds since the
/// previous push (ignored on the first, which is time 0). Writes the camera for this frame
/// (6 floats), which is the director's camera `cinecam_director_stream_latency` seconds ago.
/// `dt_s` NaN/infinite: `CINECAM_STATUS_NON_FINITE`, negative: `CINECAM_STATUS_INVALID_ARGUMENT`,
/// and nothing changes; 0 (a paused game): the last camera again; over 0.5 s (a breakpoint):
/// the director restarts from the last camera with this pose as its first frame.
///
/// # Safety
/// `stream` must be a live stream; `pose` valid for `pose_len` floats; `out_camera` for
/// `out_camera_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_director_stream_push(
    stream: *const cinecam_director_stream,
    pose: *const f32,
    pose_len: usize,
    dt_s: f32,
    out_camera: *mut f32,
    out_camera_len: usize,
) -> cinecam_status {
    guard("cinecam_director_stream_push", || unsafe {
        stream::push(&reference(stream, "stream")?.inner, pose, pose_len, dt_s, out_camera, out_camera_len)
    })
}

/// Ends the running shot (a cut): the next push starts the director again from `camera`
/// (6 floats), or, when `camera` is NULL, from the camera the stream was made with.
///
/// # Safety
/// `stream` must be a live stream; `camera` NULL or valid for `camera_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_director_stream_reset(
    stream: *const cinecam_director_stream,
    camera: *const f32,
    camera_len: usize,
) -> cinecam_status {
    guard("cinecam_director_stream_reset", || unsafe { stream::reset(&reference(stream, "stream")?.inner, camera, camera_len) })
}

/// How far the returned camera lags the host's time, seconds: one director step (1/30 s).
///
/// # Safety
/// `stream` must be a live stream; `out_seconds` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_director_stream_latency(stream: *const cinecam_director_stream, out_seconds: *mut f64) -> cinecam_status {
    guard("cinecam_director_stream_latency", || unsafe { stream::latency(&reference(stream, "stream")?.inner, out_seconds) })
}

/// Opaque: G run live from host frames of any length. Calls on one stream are serialised by a
/// lock; feed it from one thread, since frames must come in order.
pub struct cinecam_generator_live_stream {
    inner: Mutex<LiveStream<GeneratorModel>>,
}

/// Makes G live: push one host frame at a time with `cinecam_generator_live_stream_push`.
/// G starts from `camera` (6 floats; adjust it onto a third first for the best framing) at the
/// constant emotion `emotion` (in G's range) with noise drawn from `seed`. The stream shares G's
/// weights, so `generator` may be freed afterwards. Free with `cinecam_generator_live_stream_free`.
///
/// # Safety
/// `generator` must be live; `camera` valid for `camera_len` floats; `out` must point to a
/// writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_new(
    generator: *const cinecam_generator,
    camera: *const f32,
    camera_len: usize,
    emotion: f32,
    seed: u64,
    out: *mut *mut cinecam_generator_live_stream,
) -> cinecam_status {
    guard("cinecam_generator_live_stream_new", || unsafe {
        let out = output(out, 1, "out")?;
        out[0] = std::ptr::null_mut();
        let g = reference(generator, "generator")?;
        let camera = read_camera(camera, camera_len)?;
        let model = GeneratorModel::new(g.inner.clone(), Isa::active(), emotion, seed)?;
        let inner = Mutex::new(LiveStream::new(model, &camera)?);
        out[0] = Box::into_raw(Box::new(cinecam_generator_live_stream { inner }));
        Ok(())
    })
}

/// Frees a G live stream; NULL is ignored.
///
/// # Safety
/// `stream` must come from `cinecam_generator_live_stream_new` and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_free(stream: *mut cinecam_generator_live_stream) {
    if !stream.is_null() {
        // SAFETY: created by Box::into_raw in cinecam_generator_live_stream_new.
        drop(unsafe { Box::from_raw(stream) });
    }
}

/// `cinecam_director_stream_push` for G: one host frame in, G's camera
/// `cinecam_generator_live_stream_latency` seconds ago out, with the same frame-time rules.
///
/// # Safety
/// `stream` must be a live stream; `pose` valid for `pose_len` floats; `out_camera` for
/// `out_camera_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_push(
    stream: *const cinecam_generator_live_stream,
    pose: *const f32,
    pose_len: usize,
    dt_s: f32,
    out_camera: *mut f32,
    out_camera_len: usize,
) -> cinecam_status {
    guard("cinecam_generator_live_stream_push", || unsafe {
        stream::push(&reference(stream, "stream")?.inner, pose, pose_len, dt_s, out_camera, out_camera_len)
    })
}

/// `cinecam_director_stream_reset` for G: a cut, restarting from `camera` (or the first camera).
///
/// # Safety
/// `stream` must be a live stream; `camera` NULL or valid for `camera_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_reset(
    stream: *const cinecam_generator_live_stream,
    camera: *const f32,
    camera_len: usize,
) -> cinecam_status {
    guard("cinecam_generator_live_stream_reset", || unsafe { stream::reset(&reference(stream, "stream")?.inner, camera, camera_len) })
}

/// How far the returned camera lags the host's time, seconds: one G step (1/30 s).
///
/// # Safety
/// `stream` must be a live stream; `out_seconds` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_latency(stream: *const cinecam_generator_live_stream, out_seconds: *mut f64) -> cinecam_status {
    guard("cinecam_generator_live_stream_latency", || unsafe { stream::latency(&reference(stream, "stream")?.inner, out_seconds) })
}
