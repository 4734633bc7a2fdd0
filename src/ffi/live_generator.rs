//! The C ABI of G in the live loop: `cinecam_generator_live_stream_*`, the
//! generator driven from host frames of any length, exactly as
//! `cinecam_director_stream_*` drives the director (docs/LIVE.md).

use std::sync::Mutex;

use super::models::cinecam_generator;
use super::{cinecam_status, guard, live_stream, output, read_camera, reference};
use crate::kernels::Isa;
use crate::live::LiveStream;
use crate::live::model::GeneratorModel;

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

/// Pushes one host frame: the actor's `pose` (126 floats) and `dt_s`, the seconds since the
/// previous push (ignored on the first, which is time 0). Writes the camera for this frame
/// (6 floats), which is G's camera `cinecam_generator_live_stream_latency` seconds ago. The
/// frame-time rules are those of `cinecam_director_stream_push`: `dt_s` NaN/infinite:
/// `CINECAM_STATUS_NON_FINITE`, negative: `CINECAM_STATUS_INVALID_ARGUMENT`, and nothing
/// changes; 0: the last camera again; over 0.5 s: G restarts from the last camera.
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
        live_stream::push(&reference(stream, "stream")?.inner, pose, pose_len, dt_s, out_camera, out_camera_len)
    })
}

/// Ends the running shot (a cut): the next push starts G again from `camera` (6 floats), or,
/// when `camera` is NULL, from the camera the stream was made with.
///
/// # Safety
/// `stream` must be a live stream; `camera` NULL or valid for `camera_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_reset(
    stream: *const cinecam_generator_live_stream,
    camera: *const f32,
    camera_len: usize,
) -> cinecam_status {
    guard("cinecam_generator_live_stream_reset", || unsafe { live_stream::reset(&reference(stream, "stream")?.inner, camera, camera_len) })
}

/// How far the returned camera lags the host's time, seconds: one G step (1/30 s).
///
/// # Safety
/// `stream` must be a live stream; `out_seconds` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_generator_live_stream_latency(stream: *const cinecam_generator_live_stream, out_seconds: *mut f64) -> cinecam_status {
    guard("cinecam_generator_live_stream_latency", || unsafe { live_stream::latency(&reference(stream, "stream")?.inner, out_seconds) })
}
