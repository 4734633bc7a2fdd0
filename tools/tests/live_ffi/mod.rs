//! Thin safe wrappers over the live loop's C functions, shared by tests/live.rs (the director
//! stream and trajectories) and tests/live_generator.rs (G's stream): both stream families have
//! the same push / reset / latency / free calls, so one wrapper drives either. Also the takes
//! both feed their streams: the same procedural clips from the same adjusted start cameras.

#![allow(dead_code)]

use cinecam::ffi::*;
use cinecam::full_shot::full_shot_camera;
use cinecam::pose::POSE_FLOATS;
use cinecam::{Error, ErrorKind, ExactAdjuster, Intrinsics, Placement, Pose};
use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};

pub type FfiResult<T> = Result<T, (cinecam_status, String)>;

pub fn check(status: cinecam_status) -> FfiResult<()> {
    if status == cinecam_status::CINECAM_STATUS_OK {
        Ok(())
    } else {
        let message = unsafe { std::ffi::CStr::from_ptr(cinecam_last_error_message()) };
        Err((status, message.to_string_lossy().into_owned()))
    }
}

/// A C status and message as a core error, for `run_host`'s callback.
pub fn as_core(e: (cinecam_status, String)) -> Error {
    Error::new(ErrorKind::InvalidArgument, format!("{:?}: {}", e.0, e.1))
}

/// One stream family's C functions.
pub struct Family<H> {
    pub push: unsafe extern "C" fn(*const H, *const f32, usize, f32, *mut f32, usize) -> cinecam_status,
    pub reset: unsafe extern "C" fn(*const H, *const f32, usize) -> cinecam_status,
    pub latency: unsafe extern "C" fn(*const H, *mut f64) -> cinecam_status,
    pub free: unsafe extern "C" fn(*mut H),
}

pub const DIRECTOR: Family<cinecam_director_stream> = Family {
    push: cinecam_director_stream_push,
    reset: cinecam_director_stream_reset,
    latency: cinecam_director_stream_latency,
    free: cinecam_director_stream_free,
};

pub const GENERATOR: Family<cinecam_generator_live_stream> = Family {
    push: cinecam_generator_live_stream_push,
    reset: cinecam_generator_live_stream_reset,
    latency: cinecam_generator_live_stream_latency,
    free: cinecam_generator_live_stream_free,
};

/// An owned stream of either family; freed on drop.
pub struct Stream<H: 'static> {
    raw: *mut H,
    family: &'static Family<H>,
}

impl<H> Stream<H> {
    /// Adopts a stream a `_new` function wrote.
    pub fn adopt(raw: *mut H, family: &'static Family<H>) -> Self {
        assert!(!raw.is_null(), "a stream constructor returned OK with NULL");
        Stream { raw, family }
    }

    /// The C handle, for calls the wrapper does not cover.
    pub fn raw(&self) -> *const H {
        self.raw
    }

    pub fn push(&self, pose: &Pose, dt: f32) -> FfiResult<Placement> {
        let flat = pose.to_flat();
        let mut out = [0.0f32; 6];
        check(unsafe { (self.family.push)(self.raw, flat.as_ptr(), POSE_FLOATS, dt, out.as_mut_ptr(), 6) })?;
        Ok(Placement::from_array(out))
    }

    pub fn latency(&self) -> f64 {
        let mut l = 0.0;
        check(unsafe { (self.family.latency)(self.raw, &mut l) }).unwrap();
        l
    }

    pub fn reset(&self, camera: Option<&Placement>) {
        let c = camera.map(|c| c.to_array());
        let ptr = c.as_ref().map_or(std::ptr::null(), |c| c.as_ptr());
        check(unsafe { (self.family.reset)(self.raw, ptr, if c.is_some() { 6 } else { 0 }) }).unwrap();
    }
}

impl<H> Drop for Stream<H> {
    fn drop(&mut self) {
        unsafe { (self.family.free)(self.raw) }
    }
}

/// The director streamed live from `start` (default intrinsics; `duration_s` 0 for 5 s).
pub fn director_stream(start: &Placement, emotion: f32, style: u32, seed: u64, duration_s: f32) -> Stream<cinecam_director_stream> {
    let i: cinecam_intrinsics = (&Intrinsics::default()).into();
    let c = start.to_array();
    let mut raw = std::ptr::null_mut();
    check(unsafe { cinecam_director_stream_new(&i, c.as_ptr(), 6, emotion, style, seed, duration_s, &mut raw) }).unwrap();
    Stream::adopt(raw, &DIRECTOR)
}

/// G streamed live from `start`; the error when G refuses the arguments.
pub fn generator_stream(g: *const cinecam_generator, start: &Placement, emotion: f32, seed: u64) -> FfiResult<Stream<cinecam_generator_live_stream>> {
    let c = start.to_array();
    let mut raw = std::ptr::null_mut();
    check(unsafe { cinecam_generator_live_stream_new(g, c.as_ptr(), 6, emotion, seed, &mut raw) })?;
    Ok(Stream::adopt(raw, &GENERATOR))
}

/// The rotation between two cameras, degrees (in f64: an f32 acos cannot resolve 0.05°).
pub fn angle_deg(a: &Placement, b: &Placement) -> f64 {
    use cinecam::live::spline::{rotation_angle, rotation_of};
    rotation_angle(rotation_of(a), rotation_of(b)).to_degrees()
}

/// The exact adjuster's camera for `pose` from import's full shot at `azimuth`.
pub fn start_camera(pose: &Pose, azimuth: f32) -> Placement {
    let i = Intrinsics::default();
    ExactAdjuster::default().adjust(pose, &full_shot_camera(pose, &i, azimuth), &i).unwrap().placement
}

/// Six procedural 300-frame clips (walk, talk, turn, dance, run, sit down), each with its start
/// camera and its index: (name, frames, start, k).
pub fn procedural_takes() -> Vec<(String, Vec<Pose>, Placement, usize)> {
    let families = [ActionFamily::Walk, ActionFamily::Talk, ActionFamily::TurnAround, ActionFamily::DanceStep, ActionFamily::Run, ActionFamily::SitDown];
    families
        .iter()
        .enumerate()
        .map(|(k, &family)| {
            let clip = generate_clip(&ClipParams { frames: 300, ..ClipParams::new(family, 40 + k as u64) }).unwrap();
            let start = start_camera(&clip.frames[0], 30.0 + 15.0 * k as f32);
            (family.name().to_string(), clip.frames, start, k)
        })
        .collect()
}
