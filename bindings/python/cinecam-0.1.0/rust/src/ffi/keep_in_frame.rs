//! The C ABI of the keep-in-frame guard (`crate::keep_in_frame`): one camera at a time, for a
//! live stream or any host-made camera, and a whole trajectory in place.

use super::{FfiError, cinecam_intrinsics, cinecam_status, expect_len, guard, input, output, read_camera, read_pose, reference, write};
use crate::keep_in_frame::{GuardOptions, GuardReport, guard_camera};
use crate::placement::Placement;
use crate::pose::{POSE_FLOATS, Pose};

/// The guard's safe area and knee, as fractions of the frame (`cinecam_keep_in_frame_options_default`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct cinecam_keep_in_frame_options {
    /// Distance of the safe area from each frame edge (default 0.05: the inner 90 %); in [0, 0.4).
    pub margin: f32,
    /// Width of the soft knee on each side of the safe edge (default 0.03); margin + knee < 0.45.
    pub knee: f32,
}

impl From<GuardOptions> for cinecam_keep_in_frame_options {
    fn from(o: GuardOptions) -> Self {
        cinecam_keep_in_frame_options { margin: o.margin, knee: o.knee }
    }
}

/// What the guard did to a trajectory.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct cinecam_keep_in_frame_report {
    pub frames: u32,
    /// Frames it turned (by more than 0.001°).
    pub corrected_frames: u32,
    /// The largest turn, degrees.
    pub largest_correction_deg: f32,
}

impl super::written::Checked for cinecam_keep_in_frame_report {
    fn first_non_finite(&self) -> Option<f64> {
        (!self.largest_correction_deg.is_finite()).then_some(f64::from(self.largest_correction_deg))
    }
}

impl super::written::Checked for cinecam_keep_in_frame_options {
    fn first_non_finite(&self) -> Option<f64> {
        [self.margin, self.knee].into_iter().find(|v| !v.is_finite()).map(f64::from)
    }
}

/// # Safety
/// `options` must be NULL or point to a readable struct.
unsafe fn read_options(options: *const cinecam_keep_in_frame_options) -> Result<GuardOptions, FfiError> {
    let o = if options.is_null() { GuardOptions::default() } else { GuardOptions { margin: unsafe { (*options).margin }, knee: unsafe { (*options).knee } } };
    o.validate()?;
    Ok(o)
}

/// The guard's defaults: the inner 90 % of the frame, a knee 3 % wide.
///
/// # Safety
/// `out` must point to a writable `cinecam_keep_in_frame_options`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_keep_in_frame_options_default(out: *mut cinecam_keep_in_frame_options) -> cinecam_status {
    guard("cinecam_keep_in_frame_options_default", || unsafe { write(out, GuardOptions::default().into(), "out") })
}

/// The keep-in-frame guard on one camera: turns `camera` (6 floats) by the smallest pan/tilt
/// that keeps the head and the body centre of `pose` (126 floats) inside the safe area, and
/// writes it to `out_camera` (6 floats; may equal `camera`). A pure function of its inputs, so
/// calling it on every camera a live stream returns gives the same result as guarding the
/// trajectory afterwards. `options` may be NULL for the defaults. `out_pan_tilt_deg` may be
/// NULL, or 2 floats: the pan (positive right) and tilt (positive up) applied, degrees.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_keep_in_frame(
    intrinsics: *const cinecam_intrinsics,
    options: *const cinecam_keep_in_frame_options,
    pose: *const f32,
    pose_len: usize,
    camera: *const f32,
    camera_len: usize,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_pan_tilt_deg: *mut f32,
) -> cinecam_status {
    guard("cinecam_keep_in_frame", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let options = read_options(options)?;
        let pose = read_pose(pose, pose_len)?;
        let camera = read_camera(camera, camera_len)?;
        expect_len(out_camera_len, 6, "out_camera", "floats [x, y, z, yaw, pitch, roll]")?;
        let (guarded, correction) = guard_camera(&pose, &camera, &i, &options);
        if !out_pan_tilt_deg.is_null() {
            output(out_pan_tilt_deg, 2, "out_pan_tilt_deg")?.copy_from_slice(&[correction.pan_deg, correction.tilt_deg]);
        }
        output(out_camera, 6, "out_camera")?.copy_from_slice(&guarded.to_array());
        Ok(())
    })
}

/// The keep-in-frame guard on a whole trajectory, in place: `cameras` (T × 6 floats) are the
/// cameras for the frames of `motion` (T × 126 floats), from any source (G, the director, a
/// baseline, the host's own). `options` may be NULL; `out_report` may be NULL. When an input is
/// refused the cameras are left as they were.
///
/// # Safety
/// Every pointer must be valid for its stated length; `cameras` must not overlap `motion`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_keep_in_frame_trajectory(
    intrinsics: *const cinecam_intrinsics,
    options: *const cinecam_keep_in_frame_options,
    motion: *const f32,
    motion_len: usize,
    cameras: *mut f32,
    cameras_len: usize,
    out_report: *mut cinecam_keep_in_frame_report,
) -> cinecam_status {
    guard("cinecam_keep_in_frame_trajectory", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let options = read_options(options)?;
        let motion = input(motion, motion_len, "motion")?;
        if !motion_len.is_multiple_of(POSE_FLOATS) {
            return Err(FfiError(super::CINECAM_STATUS_INVALID_LENGTH, format!("motion: expected T x {POSE_FLOATS} floats, got {motion_len}")));
        }
        let frames = motion_len / POSE_FLOATS;
        expect_len(cameras_len, frames * 6, "cameras", "floats (T x 6, one camera per frame of motion)")?;
        // Everything is checked before the first camera changes: nothing the caller gave is lost.
        let cams = input(cameras.cast_const(), cameras_len, "cameras")?;
        for (t, (p, c)) in motion.chunks_exact(POSE_FLOATS).zip(cams.chunks_exact(6)).enumerate() {
            Pose::from_flat_at(p, &|| format!("motion[{t}]"))?;
            Placement::from_slice_checked(c, &|| format!("cameras[{t}]"))?;
        }
        let out = output(cameras, cameras_len, "cameras")?;
        let mut report = GuardReport::default();
        for (p, c) in motion.chunks_exact(POSE_FLOATS).zip(out.chunks_exact_mut(6)) {
            let pose = Pose::from_flat_at(p, &String::new)?;
            let (guarded, correction) = guard_camera(&pose, &Placement::from_slice_checked(c, &String::new)?, &i, &options);
            c.copy_from_slice(&guarded.to_array());
            report.add(correction);
        }
        if !out_report.is_null() {
            let as_u32 = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
            write(
                out_report,
                cinecam_keep_in_frame_report { frames: as_u32(report.frames), corrected_frames: as_u32(report.corrected_frames), largest_correction_deg: report.largest_correction_deg },
                "out_report",
            )?;
        }
        Ok(())
    })
}
