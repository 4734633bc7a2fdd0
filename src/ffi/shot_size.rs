//! The C ABI of shot sizes (`crate::shot_size`): frame a camera to a size, and read the size,
//! headroom, lead room and any joint-line cut off a camera.

use super::{AdjustCall, FfiError, cinecam_adjust_report, cinecam_exact_adjustor, cinecam_intrinsics, cinecam_status, expect_len, guard, input, output, read_camera, read_pose, reference, write};
use crate::intrinsics::Intrinsics;
use crate::shot_size::{Framing, ShotOptions, ShotSize, frame_and_adjust, frame_shot, measure};

/// `size` for `cinecam_frame_shot`: keep the camera's own size (the camera is returned as given).
/// In `cinecam_framing.size`: no size applies (the eyes are off frame, or a lying actor is cut).
pub const CINECAM_SHOT_KEEP: u32 = 0;
/// The whole body with room around it.
pub const CINECAM_SHOT_LONG: u32 = 1;
/// Head to feet with a little room.
pub const CINECAM_SHOT_FULL: u32 = 2;
/// Cut above the knees.
pub const CINECAM_SHOT_MEDIUM_LONG: u32 = 3;
/// The waist in, cut just below the hip line.
pub const CINECAM_SHOT_MEDIUM: u32 = 4;
/// Cut at mid-chest.
pub const CINECAM_SHOT_MEDIUM_CLOSE: u32 = 5;
/// Head and shoulders.
pub const CINECAM_SHOT_CLOSE_UP: u32 = 6;

const _: () = assert!(
    CINECAM_SHOT_LONG == ShotSize::Long as u32
        && CINECAM_SHOT_FULL == ShotSize::Full as u32
        && CINECAM_SHOT_MEDIUM_LONG == ShotSize::MediumLong as u32
        && CINECAM_SHOT_MEDIUM == ShotSize::Medium as u32
        && CINECAM_SHOT_MEDIUM_CLOSE == ShotSize::MediumClose as u32
        && CINECAM_SHOT_CLOSE_UP == ShotSize::CloseUp as u32,
    "the C constants are the core's discriminants"
);

/// How a camera frames the actor (`cinecam_measure_framing`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct cinecam_framing {
    /// `CINECAM_SHOT_*`, or `CINECAM_SHOT_KEEP` (0) when no size applies.
    pub size: u32,
    /// 1 when `headroom` applies (an upright actor whose crown is in front of the camera).
    pub has_headroom: u8,
    /// Room above the crown as a share of the frame height; negative when the crown is cut.
    pub headroom: f32,
    /// 1 when `lead_room` applies (the actor faces more than 20° off the camera's axis).
    pub has_lead_room: u8,
    /// Room ahead of the actor (the way it faces), body centre to frame edge, share of the width.
    pub lead_room: f32,
    /// The joint (pose index) whose line — ankle, knee, waist (Hips), elbow — the bottom edge
    /// cuts at within 5 % of the frame height, or -1.
    pub cut_at_joint: i32,
}

impl From<Framing> for cinecam_framing {
    fn from(f: Framing) -> Self {
        cinecam_framing {
            size: f.size.map_or(CINECAM_SHOT_KEEP, |s| s as u32),
            has_headroom: f.headroom.is_some() as u8,
            headroom: f.headroom.unwrap_or(0.0),
            has_lead_room: f.lead_room.is_some() as u8,
            lead_room: f.lead_room.unwrap_or(0.0),
            cut_at_joint: f.cut_at.map_or(-1, |j| j.index() as i32),
        }
    }
}

impl super::written::Checked for cinecam_framing {
    fn first_non_finite(&self) -> Option<f64> {
        [self.headroom, self.lead_room].into_iter().find(|v| !v.is_finite()).map(f64::from)
    }
}

fn read_size(size: u32) -> Result<Option<ShotSize>, FfiError> {
    if size == CINECAM_SHOT_KEEP {
        return Ok(None);
    }
    ShotSize::from_u32(size).map(Some).ok_or_else(|| {
        FfiError(super::CINECAM_STATUS_INVALID_ARGUMENT, format!("size is {size}; expected CINECAM_SHOT_KEEP (0) or a CINECAM_SHOT_* size from 1 (long) to 6 (close-up)"))
    })
}

/// # Safety
/// `focal_range_mm` must be NULL or point to 2 readable floats.
unsafe fn read_range(focal_range_mm: *const f32) -> Result<Option<[f32; 2]>, FfiError> {
    if focal_range_mm.is_null() {
        return Ok(None);
    }
    let r = unsafe { input(focal_range_mm, 2, "focal_range_mm") }?;
    crate::adjust::check_focal_range([r[0], r[1]], "focal range")?;
    Ok(Some([r[0], r[1]]))
}

/// Frames `camera` (6 floats) to shot `size` for `pose` (126 floats): dollies it along its line
/// to the framed part of the body and tilts it, so the frame's edges fall where the size puts
/// them (docs/CONVENTIONS.md, "Shot sizes"), never on a joint line. Its pan keeps the actor
/// where `camera` had it horizontally; run an adjuster after it to put the body on a third.
/// `focal_range_mm` is NULL (dolly only, the focal length kept) or 2 floats [min, max] (mm,
/// 1–2000): it zooms within them first and dollies for the rest. Writes the camera to
/// `out_camera` (6 floats; may equal `camera`), the focal length to `out_focal_length_mm`
/// (NULL allowed) and what the camera gives to `out_framing` (NULL allowed).
/// `CINECAM_SHOT_KEEP` returns the camera as given. When no camera can make the shot (it
/// would come closer than the near clip + 0.15 m, or a very wide lens this close reads as
/// another size) the status is `INVALID_ARGUMENT` with what to change, and nothing is written.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_frame_shot(
    intrinsics: *const cinecam_intrinsics,
    pose: *const f32,
    pose_len: usize,
    camera: *const f32,
    camera_len: usize,
    size: u32,
    focal_range_mm: *const f32,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_focal_length_mm: *mut f32,
    out_framing: *mut cinecam_framing,
) -> cinecam_status {
    guard("cinecam_frame_shot", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let size = read_size(size)?;
        let range = read_range(focal_range_mm)?;
        let pose = read_pose(pose, pose_len)?;
        let camera = read_camera(camera, camera_len)?;
        expect_len(out_camera_len, 6, "out_camera", "floats [x, y, z, yaw, pitch, roll]")?;
        let (placement, focal) = match size {
            None => (camera, i.focal_length_mm),
            Some(size) => {
                let shot = frame_shot(&pose, &camera, &i, size, &ShotOptions { focal_range_mm: range })?;
                (shot.placement, shot.focal_length_mm)
            }
        };
        let out = output(out_camera, 6, "out_camera")?;
        if !out_focal_length_mm.is_null() {
            write(out_focal_length_mm, focal, "out_focal_length_mm")?;
        }
        if !out_framing.is_null() {
            write(out_framing, measure(&pose, &placement, &Intrinsics { focal_length_mm: focal, ..i }).into(), "out_framing")?;
        }
        out.copy_from_slice(&placement.to_array());
        Ok(())
    })
}

/// What `camera` (6 floats) shows of `pose` (126 floats): the shot size, headroom, lead room
/// and any joint-line cut, written to `out_framing`.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_measure_framing(
    intrinsics: *const cinecam_intrinsics,
    pose: *const f32,
    pose_len: usize,
    camera: *const f32,
    camera_len: usize,
    out_framing: *mut cinecam_framing,
) -> cinecam_status {
    guard("cinecam_measure_framing", || unsafe {
        let i = reference(intrinsics, "intrinsics")?.to_core()?;
        let pose = read_pose(pose, pose_len)?;
        let camera = read_camera(camera, camera_len)?;
        write(out_framing, measure(&pose, &camera, &i).into(), "out_framing")
    })
}

/// What `cinecam shoot` and `cinecam adjust --shot` do to a cut's rough camera, with the exact
/// adjuster: `cinecam_frame_shot` to `size`, then the thirds adjustment, a few passes (the
/// adjustment's pan moves the rows of a tilted camera, so each pass sizes again from the adjusted
/// camera; `shot_size::frame_and_adjust`). With `focal_range_mm` (NULL or 2 floats, mm) both the
/// sizing and the adjustment may zoom within it, as `cinecam_exact_adjust_zoom`.
/// `CINECAM_SHOT_KEEP` is `cinecam_exact_adjust` (or `_zoom` with a range). Writes the camera to
/// `out_camera` (6 floats; may equal `camera`), its focal length to `out_focal_length_mm` and the
/// last adjustment's report to `out_report` (both may be NULL). Refused shots as
/// `cinecam_frame_shot`; nothing is written.
///
/// # Safety
/// Every pointer must be valid for its stated length.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cinecam_exact_adjust_shot(
    adjustor: *const cinecam_exact_adjustor,
    intrinsics: *const cinecam_intrinsics,
    camera: *const f32,
    camera_len: usize,
    pose: *const f32,
    pose_len: usize,
    size: u32,
    focal_range_mm: *const f32,
    out_camera: *mut f32,
    out_camera_len: usize,
    out_focal_length_mm: *mut f32,
    out_report: *mut cinecam_adjust_report,
) -> cinecam_status {
    guard("cinecam_exact_adjust_shot", || unsafe {
        let base = &reference(adjustor, "adjustor")?.inner;
        let size = read_size(size)?;
        let range = read_range(focal_range_mm)?;
        let adjuster = if range.is_some() { base.with_focal_range(range)? } else { *base };
        let mut focal = f32::NAN;
        let one = AdjustCall { intrinsics, camera, camera_len, pose, pose_len, out_camera, out_camera_len, out_report };
        one.run(|pose, c0, i, _| {
            let a = match size {
                None => adjuster.adjust(pose, c0, i)?,
                Some(size) => frame_and_adjust(pose, c0, i, size, &ShotOptions { focal_range_mm: range }, |c, lens| adjuster.adjust(pose, c, lens))?.adjusted,
            };
            focal = a.focal_length_mm;
            Ok((a.placement, Some(cinecam_adjust_report::new(&a.metrics, a.method as u32, a.solved))))
        })?;
        if !out_focal_length_mm.is_null() {
            write(out_focal_length_mm, focal, "out_focal_length_mm")?;
        }
        Ok(())
    })
}

