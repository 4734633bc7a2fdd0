//! The C ABI: a thin layer that checks pointers and lengths, converts to core
//! types, calls the core, and turns errors into a status plus a thread-local
//! message. No export lets a panic unwind into the host.
//!
//! Conventions: every buffer comes with its length in elements; optional
//! pointers are documented as "may be NULL"; handles are immutable after
//! creation, so one handle may be used from many threads at once.

#![allow(non_camel_case_types)]

use std::cell::RefCell;
use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::adjust::{AdjustOptions, ExactAdjuster, check_focal_range};
use crate::composition::{self, CompositionParams};
use crate::error::{Error, ErrorKind, Result};
use crate::intrinsics::{GateFit, Intrinsics};
use crate::placement::Placement;
use crate::pose::{POSE_FLOATS, Pose};
use crate::scene::{self, Scene};
use crate::skeleton::JOINT_COUNT;

pub const CINECAM_VERSION_MAJOR: u32 = 0;
pub const CINECAM_VERSION_MINOR: u32 = 1;
pub const CINECAM_VERSION_PATCH: u32 = 0;
/// Bumped on every incompatible change of a signature, struct layout or enum value.
pub const CINECAM_ABI_VERSION: u32 = 1;
pub const CINECAM_JOINT_COUNT: u32 = 21;
/// Floats in one pose: 21 joints × [x, y, z, yaw, pitch, roll].
pub const CINECAM_POSE_FLOATS: u32 = 126;
pub const CINECAM_PLACEMENT_FLOATS: u32 = 6;

#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum cinecam_status {
    CINECAM_STATUS_OK = 0,
    /// A required pointer was NULL.
    CINECAM_STATUS_NULL_POINTER = 1,
    /// A buffer has the wrong number of elements.
    CINECAM_STATUS_INVALID_LENGTH = 2,
    /// A value is outside its documented range.
    CINECAM_STATUS_INVALID_ARGUMENT = 3,
    /// NaN or infinity in an input.
    CINECAM_STATUS_NON_FINITE = 4,
    /// Malformed JSON or text input.
    CINECAM_STATUS_PARSE_ERROR = 5,
    /// No joint of the actor is on frame from the given camera.
    CINECAM_STATUS_NO_JOINT_ON_FRAME = 6,
    /// The output buffer is too small; the required size was written.
    CINECAM_STATUS_BUFFER_TOO_SMALL = 7,
    /// The caller was built against another ABI version.
    CINECAM_STATUS_ABI_MISMATCH = 8,
    /// Not available in this build.
    CINECAM_STATUS_NOT_AVAILABLE = 9,
    /// A bug in cinecam; the call had no effect. Please report the message.
    CINECAM_STATUS_INTERNAL_ERROR = 10,
}
use cinecam_status::*;

pub mod keep_in_frame;
pub mod live_loop;
pub mod models;
mod scratch;
pub mod shot_size;
pub mod shots;
pub use keep_in_frame::*;
pub use live_loop::*;
pub use models::*;
pub use shot_size::*;
pub use shots::*;

impl From<ErrorKind> for cinecam_status {
    fn from(kind: ErrorKind) -> Self {
        match kind {
            ErrorKind::InvalidArgument => CINECAM_STATUS_INVALID_ARGUMENT,
            ErrorKind::InvalidLength => CINECAM_STATUS_INVALID_LENGTH,
            ErrorKind::NonFinite => CINECAM_STATUS_NON_FINITE,
            ErrorKind::Parse => CINECAM_STATUS_PARSE_ERROR,
            ErrorKind::NoJointOnFrame => CINECAM_STATUS_NO_JOINT_ON_FRAME,
            ErrorKind::NotAvailable => CINECAM_STATUS_NOT_AVAILABLE,
        }
    }
}

/// Failures of the C layer itself, with the status they map to.
struct FfiError(cinecam_status, String);

impl From<Error> for FfiError {
    fn from(e: Error) -> Self {
        FfiError(e.kind.into(), e.message)
    }
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_last_error(message: &str) {
    // `try_with`: during thread teardown (a host's thread-local destructor calling cinecam)
    // the slot may be gone; `with` would panic outside any catch_unwind and abort the host.
    let _ = LAST_ERROR.try_with(|e| {
        let mut e = e.borrow_mut();
        // Every successful call clears the message: when it is already clear that allocates
        // nothing (a live stream is pushed every host frame).
        if message.is_empty() {
            if !e.as_bytes().is_empty() {
                *e = CString::default();
            }
            return;
        }
        *e = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
    });
}

/// Runs `body`, records its error message, and never lets a panic escape. Before it returns OK
/// it checks every output `body` wrote (each one went through [`output`], which recorded it): a
/// non-finite value turns the call into `CINECAM_STATUS_NON_FINITE` naming the output and index,
/// so no export returns OK with NaN or infinity whatever path produced it.
fn guard(function: &str, body: impl FnOnce() -> std::result::Result<(), FfiError>) -> cinecam_status {
    let body = || {
        #[cfg(feature = "test-hooks")]
        test_hooks::maybe_panic(function);
        written::clear();
        body()?;
        written::check_finite()
    };
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            set_last_error("");
            CINECAM_STATUS_OK
        }
        Ok(Err(FfiError(status, message))) => {
            set_last_error(&format!("{function}: {message}"));
            status
        }
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            set_last_error(&format!("{function}: internal error (please report): {what}"));
            CINECAM_STATUS_INTERNAL_ERROR
        }
    }
}

/// Cameras as the C ABI's 6 floats each.
fn write_cameras(cams: &[Placement], out: &mut [f32]) {
    for (c, dst) in cams.iter().zip(out.chunks_exact_mut(6)) {
        dst.copy_from_slice(&c.to_array());
    }
}

fn null(name: &str) -> FfiError {
    FfiError(CINECAM_STATUS_NULL_POINTER, format!("{name} is NULL"))
}

/// # Safety
/// `ptr` must be NULL or point to `len` readable, initialised `T`s.
unsafe fn input<'a, T>(ptr: *const T, len: usize, name: &str) -> std::result::Result<&'a [T], FfiError> {
    if ptr.is_null() {
        return if len == 0 { Ok(&[]) } else { Err(null(name)) };
    }
    if !(ptr as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("{name} is not aligned for its element type")));
    }
    // SAFETY: the caller promises `len` readable elements at `ptr`.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// # Safety
/// `ptr` must be NULL or point to `len` writable `T`s not aliased by any input.
unsafe fn output<'a, T: written::Checked>(ptr: *mut T, len: usize, name: &'static str) -> std::result::Result<&'a mut [T], FfiError> {
    if ptr.is_null() {
        return Err(null(name));
    }
    if !(ptr as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(FfiError(CINECAM_STATUS_INVALID_ARGUMENT, format!("{name} is not aligned for its element type")));
    }
    written::record(ptr, len, name);
    // SAFETY: the caller promises `len` writable elements at `ptr`.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
}

/// The outputs an export wrote, for [`guard`]'s finite check. Each call of [`output`] records
/// (pointer, length, name, checker); the checker knows which of its type's fields are floats.
/// The list lives per thread and keeps its capacity, so recording allocates nothing after the
/// first calls.
mod written {
    use std::cell::RefCell;

    use super::{
        CINECAM_STATUS_NON_FINITE, FfiError, cinecam_adjust_options, cinecam_adjust_report, cinecam_composition, cinecam_intrinsics, cinecam_scene_info,
        cinecam_stream,
    };

    /// An output element type: `first_non_finite` is its first float field that is NaN or
    /// infinite (the message names the element's index and this value).
    pub(super) trait Checked: Sized {
        /// False for types without floats, whose outputs (JSON bytes, counts) need no scan.
        const HAS_FLOATS: bool = true;
        fn first_non_finite(&self) -> Option<f64> {
            None
        }
    }

    fn first(values: &[f32]) -> Option<f64> {
        values.iter().find(|v| !v.is_finite()).map(|v| f64::from(*v))
    }

    impl Checked for f32 {
        fn first_non_finite(&self) -> Option<f64> {
            first(std::slice::from_ref(self))
        }
    }
    impl Checked for f64 {
        fn first_non_finite(&self) -> Option<f64> {
            (!self.is_finite()).then_some(*self)
        }
    }
    impl Checked for u8 {
        const HAS_FLOATS: bool = false;
    }
    impl Checked for usize {
        const HAS_FLOATS: bool = false;
    }
    impl<T> Checked for *mut T {
        const HAS_FLOATS: bool = false;
    }
    /// A stream handle passed for update, not a value the call produces.
    impl Checked for cinecam_stream {
        const HAS_FLOATS: bool = false;
    }
    impl Checked for cinecam_adjust_options {
        fn first_non_finite(&self) -> Option<f64> {
            first(&[self.body_sigma_m, self.lie_threshold_m, self.max_translation_m, self.tolerance_px, self.clearance_m])
        }
    }
    impl Checked for cinecam_intrinsics {
        fn first_non_finite(&self) -> Option<f64> {
            first(&[self.focal_length_mm, self.sensor_width_mm, self.sensor_height_mm, self.near_clip_m])
        }
    }
    impl Checked for cinecam_composition {
        fn first_non_finite(&self) -> Option<f64> {
            first(&self.body_centre_px).or_else(|| first(&self.candidates_px)).or_else(|| first(&[self.rotsft_px, self.relative_angle_deg, self.head_pelvis_height_m]))
        }
    }
    impl Checked for cinecam_adjust_report {
        fn first_non_finite(&self) -> Option<f64> {
            first(&[self.rotsft_before_px, self.rotsft_after_px, self.adjdis_m, self.visacc_pct, self.aesthetic_loss])
        }
    }
    impl Checked for cinecam_scene_info {
        fn first_non_finite(&self) -> Option<f64> {
            first(&[self.fps, self.emotion]).or_else(|| first(&self.camera)).or_else(|| self.intrinsics.first_non_finite())
        }
    }

    struct Record {
        ptr: *const u8,
        len: usize,
        name: &'static str,
        /// The index of the first element holding a non-finite float, and that value.
        check: unsafe fn(*const u8, usize) -> Option<(usize, f64)>,
    }

    /// # Safety
    /// `ptr` must be valid for `len` initialised `T`.
    unsafe fn check_slice<T: Checked>(ptr: *const u8, len: usize) -> Option<(usize, f64)> {
        // SAFETY: recorded by `record` from a `*mut T` the export wrote `len` elements to.
        let values = unsafe { std::slice::from_raw_parts(ptr.cast::<T>(), len) };
        values.iter().enumerate().find_map(|(i, v)| v.first_non_finite().map(|x| (i, x)))
    }

    thread_local! {
        static WRITTEN: RefCell<Vec<Record>> = const { RefCell::new(Vec::new()) };
    }

    pub(super) fn clear() {
        WRITTEN.with(|w| w.borrow_mut().clear());
    }

    pub(super) fn record<T: Checked>(ptr: *mut T, len: usize, name: &'static str) {
        if !T::HAS_FLOATS {
            return;
        }
        WRITTEN.with(|w| w.borrow_mut().push(Record { ptr: ptr.cast::<u8>().cast_const(), len, name, check: check_slice::<T> }));
    }

    /// The net: the first recorded output holding a non-finite value fails the call.
    pub(super) fn check_finite() -> Result<(), FfiError> {
        WRITTEN.with(|w| {
            for r in w.borrow().iter() {
                // SAFETY: every record is an output the export just wrote, still owned by the caller.
                if let Some((i, v)) = unsafe { (r.check)(r.ptr, r.len) } {
                    return Err(FfiError(
                        CINECAM_STATUS_NON_FINITE,
                        format!("{}[{i}] came out {v}: cinecam does not return non-finite values (the inputs are beyond what it can shoot; please report them)", r.name),
                    ));
                }
            }
            Ok(())
        })
    }
}

/// # Safety
/// `ptr` must be NULL or point to a readable `T`.
unsafe fn reference<'a, T>(ptr: *const T, name: &str) -> std::result::Result<&'a T, FfiError> {
    // SAFETY: forwarded to the caller's contract.
    unsafe { input(ptr, 1, name) }?.first().ok_or_else(|| null(name))
}

/// # Safety
/// `ptr` must be NULL or point to a writable `T`.
unsafe fn write<T: written::Checked>(ptr: *mut T, value: T, name: &'static str) -> std::result::Result<(), FfiError> {
    // SAFETY: forwarded to the caller's contract.
    unsafe { output(ptr, 1, name) }?[0] = value;
    Ok(())
}

fn expect_len(len: usize, expected: usize, name: &str, what: &str) -> std::result::Result<(), FfiError> {
    if len == expected {
        Ok(())
    } else {
        Err(FfiError(CINECAM_STATUS_INVALID_LENGTH, format!("{name}: expected {expected} {what}, got {len}")))
    }
}

// ---------------------------------------------------------------------------
// Plain structs

/// Like Unity's physical camera. Get the defaults from `cinecam_intrinsics_default`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct cinecam_intrinsics {
    pub focal_length_mm: f32,
    pub sensor_width_mm: f32,
    pub sensor_height_mm: f32,
    pub width_px: u32,
    pub height_px: u32,
    /// 0 vertical, 1 horizontal (Unity's default), 2 fill, 3 overscan.
    pub gate_fit: u32,
    pub near_clip_m: f32,
}

impl From<&Intrinsics> for cinecam_intrinsics {
    fn from(i: &Intrinsics) -> Self {
        cinecam_intrinsics {
            focal_length_mm: i.focal_length_mm,
            sensor_width_mm: i.sensor_width_mm,
            sensor_height_mm: i.sensor_height_mm,
            width_px: i.width_px,
            height_px: i.height_px,
            gate_fit: i.gate_fit as u32,
            near_clip_m: i.near_clip_m,
        }
    }
}

impl cinecam_intrinsics {
    fn to_core(self) -> Result<Intrinsics> {
        let gate_fit = GateFit::from_u32(self.gate_fit)
            .ok_or_else(|| Error::invalid(format!("intrinsics.gate_fit is {}; expected 0..=3", self.gate_fit)))?;
        let i = Intrinsics {
            focal_length_mm: self.focal_length_mm,
            sensor_width_mm: self.sensor_width_mm,
            sensor_height_mm: self.sensor_height_mm,
            width_px: self.width_px,
            height_px: self.height_px,
            gate_fit,
            near_clip_m: self.near_clip_m,
        };
        i.validate()?;
        Ok(i)
    }
}

/// Options of the composition analysis and the exact adjuster.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct cinecam_adjust_options {
    /// σ of the body-centre weights around the torso, metres (default 0.35).
    pub body_sigma_m: f32,
    /// Head-minus-hips height at or above which the actor counts as standing (default 0.35).
    pub lie_threshold_m: f32,
    /// Largest camera translation the adjuster may use, metres (default 2).
    pub max_translation_m: f32,
    /// Distance to the line counted as on it, pixels (default 0.05).
    pub tolerance_px: f32,
    /// Minimum distance from the camera to any joint and to the ground, metres (default 0.25).
    pub clearance_m: f32,
}

impl From<&AdjustOptions> for cinecam_adjust_options {
    fn from(o: &AdjustOptions) -> Self {
        cinecam_adjust_options {
            body_sigma_m: o.composition.body_sigma_m,
            lie_threshold_m: o.composition.lie_threshold_m,
            max_translation_m: o.max_translation_m,
            tolerance_px: o.tolerance_px,
            clearance_m: o.clearance_m,
        }
    }
}

impl cinecam_adjust_options {
    fn to_core(self) -> Result<AdjustOptions> {
        let o = AdjustOptions {
            composition: CompositionParams { body_sigma_m: self.body_sigma_m, lie_threshold_m: self.lie_threshold_m },
            max_translation_m: self.max_translation_m,
            tolerance_px: self.tolerance_px,
            clearance_m: self.clearance_m,
            focal_range_mm: None,
        };
        o.validate()?;
        Ok(o)
    }
}

/// The composition of one pose seen from one camera.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct cinecam_composition {
    /// Weighted mean of the on-frame joints, pixels (u right, v down); valid if `has_body_centre`.
    pub body_centre_px: [f32; 2],
    /// Algorithm 1's two alignment candidates (u1, v1, u2, v2); equal when one line applies.
    pub candidates_px: [f32; 4],
    /// RoTSft: distance of the body centre to the nearer candidate, pixels (−1 without a centre).
    pub rotsft_px: f32,
    /// `ra`: angle about +Y from the actor's facing to the camera, degrees in [0, 360).
    pub relative_angle_deg: f32,
    /// `hpd`: head height minus hips height, metres.
    pub head_pelvis_height_m: f32,
    pub visible_count: u32,
    /// M_b: 1 if joint j is on frame.
    pub visible: [u8; 21],
    pub has_body_centre: u8,
    /// 1 standing, 0 lying.
    pub standing: u8,
    /// 0 front, 1 right, 2 back, 3 left.
    pub shot_side: u8,
}

/// What an adjustment achieved (the paper's Table I metrics for one pair).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct cinecam_adjust_report {
    pub rotsft_before_px: f32,
    pub rotsft_after_px: f32,
    /// How far the camera moved, metres.
    pub adjdis_m: f32,
    /// Share of joints whose visibility is unchanged, percent.
    pub visacc_pct: f32,
    /// λ-weighted aesthetic loss L_aes of the result.
    pub aesthetic_loss: f32,
    /// 0 unchanged, 1 pan/tilt, 2 pan/tilt + roll, 3 dolly/truck/crane + pan/tilt, 4 partial (turned
    /// part of the way, or the start camera itself), 5 the network ψ (`CINECAM_ADJUST_METHOD_NETWORK`),
    /// 6 zoom + pan/tilt (`CINECAM_ADJUST_METHOD_ZOOM`, only from `cinecam_exact_adjust_zoom`).
    pub method: u32,
    /// 1 when the centre is on its line and every joint kept its visibility.
    pub solved: u8,
}

/// A parsed scene: frames, camera, intrinsics and emotion.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct cinecam_scene_info {
    pub frame_count: usize,
    pub fps: f32,
    pub emotion: f32,
    pub camera: [f32; 6],
    pub intrinsics: cinecam_intrinsics,
}

impl cinecam_adjust_report {
    fn new(m: &crate::metrics::AdjustmentMetrics, method: u32, solved: bool) -> Self {
        cinecam_adjust_report {
            rotsft_before_px: m.rotsft_before_px.unwrap_or(-1.0),
            rotsft_after_px: m.rotsft_after_px.unwrap_or(-1.0),
            adjdis_m: m.adjdis_m,
            visacc_pct: m.visacc_pct,
            aesthetic_loss: m.l_aes,
            method,
            solved: solved as u8,
        }
    }
}

/// `cinecam_adjust_report.method` when `cinecam_exact_adjust_zoom` changed the focal length.
pub const CINECAM_ADJUST_METHOD_ZOOM: u32 = 6;
const _: () = assert!(
    crate::adjust::FOCAL_RANGE_LIMITS_MM[0] == 1.0 && crate::adjust::FOCAL_RANGE_LIMITS_MM[1] == 2000.0,
    "cinecam_exact_adjust_zoom's documentation names the accepted focal range: update it"
);

/// Opaque: the exact rule-of-thirds adjuster.
pub struct cinecam_exact_adjustor {
    inner: ExactAdjuster,
}

/// Opaque: a parsed scene.
pub struct cinecam_scene {
    inner: Scene,
}

// ---------------------------------------------------------------------------
// Version and errors

static VERSION: &std::ffi::CStr = c"0.1.0";

/// The library version, e.g. "0.1.0"; a static string.
#[unsafe(no_mangle)]
pub extern "C" fn cinecam_version() -> *const c_char {
    VERSION.as_ptr()
}

/// The ABI version the library was built with; compare with `CINECAM_ABI_VERSION`.
#[unsafe(no_mangle)]
pub extern "C" fn cinecam_abi_version() -> u32 {
    CINECAM_ABI_VERSION
}

/// Returns `CINECAM_STATUS_ABI_MISMATCH` unless `expected` (pass `CINECAM_ABI_VERSION`) matches the library.
#[unsafe(no_mangle)]
pub extern "C" fn cinecam_check_abi(expected: u32) -> cinecam_status {
    guard("cinecam_check_abi", || {
        if expected == CINECAM_ABI_VERSION {
            Ok(())
        } else {
            Err(FfiError(
                CINECAM_STATUS_ABI_MISMATCH,
                format!("the caller was built for ABI {expected}, this library is ABI {CINECAM_ABI_VERSION}; rebuild the bindings against include/cinecam.h"),
            ))
        }
    })
}

/// The message of the last failed call on this thread ("" after a success).
/// Valid until the next cinecam call on the same thread; copy it to keep it.
#[unsafe(no_mangle)]
pub extern "C" fn cinecam_last_error_message() -> *const c_char {
    LAST_ERROR.try_with(|e| e.borrow().as_ptr()).unwrap_or(c"".as_ptr())
}

/// Test-only hook (cargo feature `test-hooks`, never in a default build or in
/// include/cinecam.h): makes every guarded export panic inside its `guard`, to prove
/// the panic becomes `CINECAM_STATUS_INTERNAL_ERROR` plus a message (tests/errors.rs).
#[cfg(feature = "test-hooks")]
pub mod test_hooks {
    use std::cell::Cell;

    thread_local! {
        static FORCE_PANIC: Cell<bool> = const { Cell::new(false) };
    }

    pub(super) fn maybe_panic(function: &str) {
        if FORCE_PANIC.with(Cell::get) {
            panic!("forced panic in {function} (test hook)");
        }
    }

    /// While `enabled` is non-zero, every guarded export called on this thread panics.
    /// cbindgen:ignore
    #[unsafe(no_mangle)]
    pub extern "C" fn cinecam_debug_force_panic(enabled: u8) {
        FORCE_PANIC.with(|f| f.set(enabled != 0));
    }
}

// ---------------------------------------------------------------------------
// Intrinsics and options

/// Writes the default intrinsics: 35 mm, 36×24 mm sensor, 1920×1080, horizontal fit, near 0.1 m.
///
/// # Safety
/// `out` must be NULL or point to a writable `cinecam_intrinsics`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_intrinsics_default(out: *mut cinecam_intrinsics) -> cinecam_status {
    guard("cinecam_intrinsics_default", || unsafe { write(out, (&Intrinsics::default()).into(), "out") })
}

/// Vertical and horizontal field of view in degrees (set Unity's `Camera.fieldOfView` to the vertical one).
///
/// # Safety
/// `intrinsics` must point to a readable struct; the outputs to writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_intrinsics_fov(
    intrinsics: *const cinecam_intrinsics,
    out_vertical_deg: *mut f32,
    out_horizontal_deg: *mut f32,
) -> cinecam_status {
    guard("cinecam_intrinsics_fov", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        write(out_vertical_deg, i.vertical_fov_deg(), "out_vertical_deg")?;
        write(out_horizontal_deg, i.horizontal_fov_deg(), "out_horizontal_deg")
    })
}

/// Writes the default adjustment options.
///
/// # Safety
/// `out` must be NULL or point to a writable `cinecam_adjust_options`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_adjust_options_default(out: *mut cinecam_adjust_options) -> cinecam_status {
    guard("cinecam_adjust_options_default", || unsafe { write(out, (&AdjustOptions::default()).into(), "out") })
}

/// # Safety
/// As for `input`.
unsafe fn read_camera(camera: *const f32, camera_len: usize) -> std::result::Result<Placement, FfiError> {
    let c = unsafe { input(camera, camera_len, "camera") }?;
    expect_len(c.len(), 6, "camera", "floats [x, y, z, yaw, pitch, roll]")?;
    Ok(Placement::from_slice_checked(c, &|| "camera".to_string())?)
}

/// # Safety
/// As for `input`.
unsafe fn read_pose(pose: *const f32, pose_len: usize) -> std::result::Result<Pose, FfiError> {
    let p = unsafe { input(pose, pose_len, "pose") }?;
    Ok(Pose::from_flat(p, "pose")?)
}

unsafe fn read_options(options: *const cinecam_adjust_options) -> std::result::Result<AdjustOptions, FfiError> {
    if options.is_null() { Ok(AdjustOptions::default()) } else { Ok(unsafe { *options }.to_core()?) }
}

// ---------------------------------------------------------------------------
// Projection and composition

/// Projects the 21 joints of `pose` (126 floats) through `camera` (6 floats).
/// Writes 42 floats (u, v per joint, pixels, top-left origin) to `out_uv` and
/// 21 bytes (1 on frame, 0 off) to `out_visible`. Joints behind the camera get (0, 0).
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_project_pose(
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    out_uv: *mut f32,
    out_uv_len: usize,
    out_visible: *mut u8,
    out_visible_len: usize,
) -> cinecam_status {
    guard("cinecam_project_pose", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let camera = read_camera(camera, camera_len)?;
        let pose = read_pose(pose, pose_len)?;
        expect_len(out_uv_len, 2 * JOINT_COUNT, "out_uv", "floats")?;
        expect_len(out_visible_len, JOINT_COUNT, "out_visible", "bytes")?;
        let uv = output(out_uv, out_uv_len, "out_uv")?;
        let vis = output(out_visible, out_visible_len, "out_visible")?;
        let projected = crate::projection::Camera::new(&camera, &i).project_pose(&pose);
        for (j, p) in projected.iter().enumerate() {
            uv[2 * j] = p.uv.x;
            uv[2 * j + 1] = p.uv.y;
            vis[j] = p.on_frame as u8;
        }
        Ok(())
    })
}

/// Body centre, visibility, shot side and Algorithm 1's candidates for a pose and a camera.
/// `options` may be NULL for the defaults.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_evaluate_composition(
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    options: *const cinecam_adjust_options,
    out: *mut cinecam_composition,
) -> cinecam_status {
    guard("cinecam_evaluate_composition", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let camera = read_camera(camera, camera_len)?;
        let pose = read_pose(pose, pose_len)?;
        let params = read_options(options)?.composition;
        let c = composition::evaluate(&pose, &camera, &i, &params);
        write(out, composition_to_c(&c), "out")
    })
}

fn composition_to_c(c: &composition::Composition) -> cinecam_composition {
    let centre = c.body_centre.unwrap_or_default();
    let cand = c.candidates().unwrap_or_default();
    cinecam_composition {
        body_centre_px: [centre.x, centre.y],
        candidates_px: [cand[0].x, cand[0].y, cand[1].x, cand[1].y],
        rotsft_px: c.rotsft_px.unwrap_or(-1.0),
        relative_angle_deg: c.relative_angle_deg,
        head_pelvis_height_m: c.head_pelvis_height_m,
        visible_count: c.visible_count() as u32,
        visible: c.visible.map(u8::from),
        has_body_centre: c.body_centre.is_some() as u8,
        standing: (c.stance == composition::Stance::Standing) as u8,
        shot_side: c.side as u8,
    }
}

// ---------------------------------------------------------------------------
// Exact adjustment

/// Creates an exact adjuster; `options` may be NULL for the defaults. Free with `cinecam_exact_adjustor_free`.
///
/// # Safety
/// `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_exact_adjustor_new(
    options: *const cinecam_adjust_options,
    out: *mut *mut cinecam_exact_adjustor,
) -> cinecam_status {
    guard("cinecam_exact_adjustor_new", || unsafe {
        let out = output(out, 1, "out")?;
        out[0] = std::ptr::null_mut();
        let inner = ExactAdjuster::new(read_options(options)?)?;
        out[0] = Box::into_raw(Box::new(cinecam_exact_adjustor { inner }));
        Ok(())
    })
}

/// Frees an adjuster; NULL is ignored.
///
/// # Safety
/// `adjustor` must come from `cinecam_exact_adjustor_new` and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_exact_adjustor_free(adjustor: *mut cinecam_exact_adjustor) {
    if !adjustor.is_null() {
        // SAFETY: created by Box::into_raw in cinecam_exact_adjustor_new.
        drop(unsafe { Box::from_raw(adjustor) });
    }
}

/// Adjusts `camera` (6 floats) so the actor's body centre in `pose` (126 floats) lies on its
/// rule-of-thirds line with every joint's visibility kept, moving as little as possible.
/// Writes 6 floats to `out_camera`; `out_report` may be NULL. `out_camera` may equal `camera`.
/// When `solved` is 0 the result is the best partial turn that keeps visibility, or the start
/// camera when no turn keeps it. The returned camera never changes a joint's visibility, and
/// unless it is the start camera it keeps every joint at least 0.5 px from the frame edges and
/// 1 mm from the near clip (inside for shown joints, outside for cut ones), so a float32 host
/// sees the same shot. The focal length never changes; `cinecam_exact_adjust_zoom` may zoom.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_exact_adjust(
    adjustor: *const cinecam_exact_adjustor,
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_report: *mut cinecam_adjust_report,
) -> cinecam_status {
    guard("cinecam_exact_adjust", || unsafe {
        let adjustor = &reference(adjustor, "adjustor")?.inner;
        let one = AdjustCall { intrinsics, camera, camera_len, pose, pose_len, out_camera, out_camera_len, out_report };
        one.run(|pose, c0, i, _| {
            let a = adjustor.adjust(pose, c0, i)?;
            Ok((a.placement, Some(cinecam_adjust_report::new(&a.metrics, a.method as u32, a.solved))))
        })
    })
}

/// As `cinecam_exact_adjust`, and the adjuster may also zoom: when neither pan/tilt nor pan/tilt
/// + roll keeps every joint's visibility, it tries the focal length in
/// [`focal_min_mm`, `focal_max_mm`] nearest `intrinsics->focal_length_mm` (with pan/tilt, then
/// with roll) before it would dolly, truck or crane. Writes the adjusted camera (6 floats) to
/// `out_camera` and its focal length in mm to `*out_focal_length_mm`: the intrinsics' own unless
/// it zoomed, and then the report's `method` is `CINECAM_ADJUST_METHOD_ZOOM`. The range must
/// satisfy 1 <= `focal_min_mm` <= `focal_max_mm` <= 2000 (finite, mm), or the call fails with
/// `CINECAM_STATUS_INVALID_ARGUMENT`; the intrinsics' focal length may lie outside it (the
/// stages that do not zoom keep it). The adjustor's options and line rule apply. `out_report` may be NULL; `out_camera`
/// may equal `camera`.
///
/// Like `cinecam_exact_adjust`, the returned camera never changes a joint's visibility, and
/// unless it is the start camera it keeps every joint at least 0.5 px from the frame edges and
/// 1 mm from the near clip (inside for shown joints, outside for cut ones), so a float32 host
/// projecting it sees the same shot.
///
/// # Safety
/// Every pointer must be valid for its stated length; `out_focal_length_mm` for one float.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_exact_adjust_zoom(
    adjustor: *const cinecam_exact_adjustor,
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    focal_min_mm: f32,
    focal_max_mm: f32,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_focal_length_mm: *mut f32,
    out_report: *mut cinecam_adjust_report,
) -> cinecam_status {
    guard("cinecam_exact_adjust_zoom", || unsafe {
        let base = &reference(adjustor, "adjustor")?.inner;
        check_focal_range([focal_min_mm, focal_max_mm], "the focal range [focal_min_mm, focal_max_mm]")?;
        // Checked before anything is written, so a NULL focal output leaves out_camera untouched.
        let out_focal = output(out_focal_length_mm, 1, "out_focal_length_mm")?;
        let zoom = base.with_focal_range(Some([focal_min_mm, focal_max_mm]))?;
        let mut focal = f32::NAN;
        let one = AdjustCall { intrinsics, camera, camera_len, pose, pose_len, out_camera, out_camera_len, out_report };
        one.run(|pose, c0, i, _| {
            let a = zoom.adjust(pose, c0, i)?;
            focal = a.focal_length_mm;
            Ok((a.placement, Some(cinecam_adjust_report::new(&a.metrics, a.method as u32, a.solved))))
        })?;
        out_focal[0] = focal;
        Ok(())
    })
}

/// The arguments of one adjustment export (`cinecam_exact_adjust`, `cinecam_adjust`), read,
/// checked and written back the same way whichever adjuster runs.
struct AdjustCall {
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_report: *mut cinecam_adjust_report,
}

impl AdjustCall {
    /// Runs `adjust(pose, rough camera, intrinsics, report wanted)` on the checked inputs and
    /// writes its camera and, when the caller asked for one, its report.
    ///
    /// # Safety
    /// Every pointer must be valid for its stated length (`out_report` may be NULL).
    unsafe fn run(
        self,
        adjust: impl FnOnce(&Pose, &Placement, &Intrinsics, bool) -> Result<(Placement, Option<cinecam_adjust_report>)>,
    ) -> std::result::Result<(), FfiError> {
        let i = unsafe { reference(self.intrinsics, "intrinsics") }?.to_core()?;
        let c0 = unsafe { read_camera(self.camera, self.camera_len) }?;
        let pose = unsafe { read_pose(self.pose, self.pose_len) }?;
        expect_len(self.out_camera_len, 6, "out_camera", "floats")?;
        let (camera, report) = adjust(&pose, &c0, &i, !self.out_report.is_null())?;
        unsafe { output(self.out_camera, 6, "out_camera") }?.copy_from_slice(&camera.to_array());
        if let (Some(report), false) = (report, self.out_report.is_null()) {
            unsafe { write(self.out_report, report, "out_report") }?;
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------
// Scenes and trajectories as JSON

/// Parses a scene from UTF-8 JSON (`json_len` bytes, no terminator needed). Free with `cinecam_scene_free`.
///
/// # Safety
/// `json` must be valid for `json_len` bytes; `out` must point to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_from_json(json: *const c_char, json_len: usize, out: *mut *mut cinecam_scene) -> cinecam_status {
    guard("cinecam_scene_from_json", || unsafe {
        let out = output(out, 1, "out")?;
        out[0] = std::ptr::null_mut();
        let bytes = input(json.cast::<u8>(), json_len, "json")?;
        let text = std::str::from_utf8(bytes)
            .map_err(|e| FfiError(CINECAM_STATUS_PARSE_ERROR, format!("json is not UTF-8 at byte {}", e.valid_up_to())))?;
        let inner = Scene::from_json(text)?;
        out[0] = Box::into_raw(Box::new(cinecam_scene { inner }));
        Ok(())
    })
}

/// Frees a scene; NULL is ignored.
///
/// # Safety
/// `scene` must come from `cinecam_scene_from_json` and not be used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_free(scene: *mut cinecam_scene) {
    if !scene.is_null() {
        // SAFETY: created by Box::into_raw in cinecam_scene_from_json.
        drop(unsafe { Box::from_raw(scene) });
    }
}

/// Frame count, fps, emotion, initial camera and intrinsics of a scene.
///
/// # Safety
/// `scene` must be a live scene; `out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_get_info(scene: *const cinecam_scene, out: *mut cinecam_scene_info) -> cinecam_status {
    guard("cinecam_scene_get_info", || unsafe {
        let s = &reference(scene, "scene")?.inner;
        let info = cinecam_scene_info {
            frame_count: s.frames.len(),
            fps: s.fps,
            emotion: s.emotion,
            camera: s.camera.to_array(),
            intrinsics: (&s.intrinsics).into(),
        };
        write(out, info, "out")
    })
}

/// Copies the actor's frames (frame_count × 126 floats) into `out`.
///
/// # Safety
/// `scene` must be a live scene; `out` valid for `out_len` floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_scene_get_frames(scene: *const cinecam_scene, out: *mut f32, out_len: usize) -> cinecam_status {
    guard("cinecam_scene_get_frames", || unsafe {
        let s = &reference(scene, "scene")?.inner;
        expect_len(out_len, s.frames.len() * POSE_FLOATS, "out", "floats (frame_count x 126)")?;
        let out = output(out, out_len, "out")?;
        for (pose, chunk) in s.frames.iter().zip(out.chunks_exact_mut(POSE_FLOATS)) {
            pose.write_flat(chunk);
        }
        Ok(())
    })
}

/// Writes a trajectory JSON (cameras plus per-frame composition metrics) for `scene`.
/// `cameras` holds frame_count × 6 floats. The JSON and a terminating NUL go to `buffer`;
/// `*out_len` receives the JSON's length in bytes without the NUL. If `buffer` is NULL or
/// `buffer_len` is too small, returns `CINECAM_STATUS_BUFFER_TOO_SMALL` with `*out_len` set,
/// so call once to size the buffer and again to fill it.
///
/// # Safety
/// `scene` must be a live scene; `cameras` valid for `cameras_len` floats;
/// `buffer` NULL or valid for `buffer_len` bytes; `out_len` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_trajectory_to_json(
    scene: *const cinecam_scene,
    cameras: *const f32,
    cameras_len: usize,
    buffer: *mut c_char,
    buffer_len: usize,
    out_len: *mut usize,
) -> cinecam_status {
    guard("cinecam_trajectory_to_json", || unsafe {
        let s = &reference(scene, "scene")?.inner;
        let flat = input(cameras, cameras_len, "cameras")?;
        expect_len(flat.len(), s.frames.len() * 6, "cameras", "floats (frame_count x 6)")?;
        let cams = flat
            .chunks_exact(6)
            .enumerate()
            .map(|(t, c)| Placement::from_slice_checked(c, &|| format!("cameras[{t}]")))
            .collect::<Result<Vec<_>>>()?;
        let json = scene::trajectory_value(s, &cams, "host", &CompositionParams::default())?.to_string();
        write(out_len, json.len(), "out_len")?;
        if buffer.is_null() || buffer_len < json.len() + 1 {
            return Err(FfiError(
                CINECAM_STATUS_BUFFER_TOO_SMALL,
                format!("buffer holds {buffer_len} bytes; the trajectory needs {} (JSON plus NUL)", json.len() + 1),
            ));
        }
        let buf = output(buffer.cast::<u8>(), buffer_len, "buffer")?;
        buf[..json.len()].copy_from_slice(json.as_bytes());
        buf[json.len()] = 0;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_constants_match_the_crate() {
        assert_eq!(CINECAM_VERSION_MAJOR.to_string(), env!("CARGO_PKG_VERSION_MAJOR"));
        assert_eq!(CINECAM_VERSION_MINOR.to_string(), env!("CARGO_PKG_VERSION_MINOR"));
        assert_eq!(CINECAM_VERSION_PATCH.to_string(), env!("CARGO_PKG_VERSION_PATCH"));
        assert_eq!(VERSION.to_str().unwrap(), env!("CARGO_PKG_VERSION"));
        assert_eq!(CINECAM_JOINT_COUNT as usize, JOINT_COUNT);
        assert_eq!(CINECAM_POSE_FLOATS as usize, POSE_FLOATS);
    }

    #[test]
    fn a_panic_becomes_a_status_and_a_message() {
        let status = guard("test", || panic!("boom"));
        assert_eq!(status, CINECAM_STATUS_INTERNAL_ERROR);
        let msg = unsafe { std::ffi::CStr::from_ptr(cinecam_last_error_message()) };
        assert!(msg.to_str().unwrap().contains("boom"));
    }
}
