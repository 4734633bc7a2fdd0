//! BVH import: parse a motion-capture file, solve its kinematics, retarget it
//! onto the 21-joint skeleton in cinecam's frame, clean it up and resample it.
//! Conventions are documented in `docs/IMPORT.md`.

mod hygiene;
mod kinematics;
mod names;
mod orient;
mod parse;
mod resample;
mod retarget;

pub use names::{JointMap, built_in_maps, load_mapping_json};
pub use orient::UpAxis;
pub use parse::{Bvh, BvhJoint, Channel, MAX_FRAMES, MAX_JOINTS, parse_bvh};

use crate::error::{Error, Result};
use crate::pose::Pose;
use crate::skeleton::Joint;

/// How to import a clip.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportOptions {
    /// Output frame rate (the model's 30 fps by default).
    pub target_fps: f32,
    /// Refuse clips with fewer output frames than this (e.g. a 150-frame window).
    pub min_frames: usize,
    /// A joint map to use instead of detecting a built-in one.
    pub mapping: Option<JointMap>,
    /// Metres per file unit; `None` detects the unit from the leg length.
    pub scale: Option<f32>,
    /// Drop a leading calibration T-pose (and its blend) when one is detected.
    pub drop_tpose: bool,
    /// Detect and repair single-frame glitches.
    pub repair_glitches: bool,
    /// The file's up axis, or `Auto` to detect it from the rest pose and the motion.
    pub up: UpAxis,
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            target_fps: 30.0,
            min_frames: 1,
            mapping: None,
            scale: None,
            drop_tpose: true,
            repair_glitches: true,
            up: UpAxis::Auto,
        }
    }
}

/// A retargeted clip and what the import did to get it.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportedClip {
    /// One pose per output frame: world positions (metres) and rotations.
    pub frames: Vec<Pose>,
    pub fps: f32,
    pub source_fps: f32,
    /// Frames in the file, before any was dropped or resampled.
    pub source_frames: usize,
    /// The joint map used: a built-in name (`"mixamo"`, `"daz"`, ...) or `"custom"`.
    pub map_name: String,
    /// The unit detected or given (`"cm"`, `"m"`, ..., `"custom"`) and its metres per unit.
    pub unit: String,
    pub scale: f32,
    /// Whether frame 0 was dropped as a calibration T-pose.
    pub dropped_tpose: bool,
    /// Leading frames dropped: the T-pose and the blend out of it (0 if none).
    pub dropped_frames: usize,
    /// File frame indices (0-based, as in the file) repaired as glitches.
    pub repaired_glitches: Vec<usize>,
    /// Joints the file lacks, interpolated or derived (see `docs/IMPORT.md`).
    pub synthesised: Vec<Joint>,
    /// Height of the lowest joint over the clip (the clip's floor: the toes when it stands,
    /// the back when it lies).
    pub floor_height: f32,
    /// The file's up axis ("+Y", "+Z", ...) and how it was decided ("rest pose and motion", "given", ...).
    pub up_axis: String,
    /// What else the import decided that a user should know (a T-pose kept, a frame time
    /// snapped to its rate, figures of the file not imported), one sentence each.
    pub notes: Vec<String>,
}

impl ImportedClip {
    /// The frames with the clip's floor moved to y = 0, as scenes expect.
    pub fn grounded_frames(&self) -> Vec<Pose> {
        let lift = glam::Vec3::new(0.0, -self.floor_height, 0.0);
        self.frames
            .iter()
            .map(|p| Pose { joints: p.joints.map(|j| crate::placement::Placement { position: j.position + lift, ..j }) })
            .collect()
    }
}

/// The most source frames an import reads: one hour at 120 fps. Import holds one world pose
/// (about 600 bytes) per source frame, so this bounds its memory at about 260 MB whatever the
/// file claims; the output is bounded by [`MAX_FRAMES`](crate::limits::MAX_FRAMES).
pub const MAX_SOURCE_FRAMES: usize = 4 * crate::limits::MAX_FRAMES;

/// Refuses, before anything is allocated per frame, a file with more source frames than
/// [`MAX_SOURCE_FRAMES`] or one whose span at `target_fps` is more than the frame limit (a
/// long frame time upsampled: 10,000 frames 1 s apart are 10 million frames at 1000 fps).
fn check_frame_counts(bvh: &Bvh, target_fps: f32) -> Result<()> {
    let limit = crate::limits::MAX_FRAMES;
    if bvh.frame_count > MAX_SOURCE_FRAMES {
        return Err(Error::length(format!(
            "the file has {} frames, more than the {MAX_SOURCE_FRAMES} an import reads (one hour at 120 fps); split it",
            bvh.frame_count
        )));
    }
    let span_s = bvh.frame_count.saturating_sub(1) as f64 * bvh.frame_time;
    let out = (span_s * f64::from(target_fps) + 1e-4).floor() + 1.0;
    if out > limit as f64 {
        return Err(Error::length(format!(
            "the clip lasts {span_s:.1} s ({} frames of {} s): {out:.0} frames at {target_fps} fps, more than the limit of {limit}; \
             import at a lower --fps or split the file",
            bvh.frame_count, bvh.frame_time
        )));
    }
    Ok(())
}

/// The net under import: every output coordinate finite, or an error naming the first bad
/// frame and joint (channel values so large that the kinematics overflow, e.g. 1e30 degrees).
fn check_finite(frames: &[Pose]) -> Result<()> {
    for (t, pose) in frames.iter().enumerate() {
        if let Some((j, _)) = pose.joints.iter().enumerate().find(|(_, p)| !p.to_array().iter().all(|x| x.is_finite())) {
            return Err(Error::new(
                crate::error::ErrorKind::NonFinite,
                format!(
                "frame {t}: joint {} is not finite after import; the file's channel values are too large to be angles or offsets",
                    crate::skeleton::JOINT_NAMES[j]
                ),
            ));
        }
    }
    Ok(())
}

/// Imports a BVH file given as bytes (see `docs/IMPORT.md`).
pub fn import_bvh(text: &[u8], options: &ImportOptions) -> Result<ImportedClip> {
    crate::limits::check_fps(options.target_fps, "target fps")?;
    if let Some(s) = options.scale.filter(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(Error::invalid(format!("scale must be a positive number of metres per unit, got {s}")));
    }
    let bvh = parse_bvh(text)?;
    check_frame_counts(&bvh, options.target_fps)?;
    let source_names: Vec<String> = bvh.joints.iter().map(|j| j.name.clone()).collect();
    let (map_name, assignment) = names::choose(options.mapping.as_ref(), &source_names)?;
    let orientation = orient::orient(&bvh, &assignment, options.up);
    orient::check_humanoid(&bvh, &assignment, &orientation)?;
    let retargeter = retarget::Retargeter::new(&bvh, &assignment, options.scale, orientation.up);
    let mut kin = retargeter.kinematics(&bvh);
    let mut raw: Vec<retarget::WorldPose> = (0..bvh.frame_count)
        .map(|t| {
            kin.frame(t);
            retargeter.pose(&kin)
        })
        .collect();

    let source_fps = 1.0 / bvh.frame_time;
    let mut notes = Vec::new();
    if bvh.frame_time != bvh.frame_time_written {
        notes.push(format!("frame time {} s taken as 1/{} s, the rate it rounds", bvh.frame_time_written, (source_fps * 1000.0).round() / 1000.0));
    }
    let tpose = if options.drop_tpose { hygiene::leading_tpose(&raw, source_fps) } else { 0 };
    // Dropping must leave the clip its motion: at least four times what goes, and half a second.
    let dropped_frames = if tpose > 0 && (raw.len() - tpose < 4 * tpose || ((raw.len() - tpose) as f64) < 0.5 * source_fps) {
        notes.push(format!(
            "kept a leading T-pose ({tpose} frames): dropping it would leave only {} of {} frames",
            raw.len() - tpose,
            raw.len()
        ));
        0
    } else {
        tpose
    };
    raw.drain(..dropped_frames);
    let repaired_glitches = if options.repair_glitches {
        let repair = hygiene::repair_glitches(&mut raw, source_fps);
        if repair.left_alone > 0 {
            let n = repair.left_alone;
            notes.push(format!(
                "left {n} frame{} that jump{} like glitches as {}: so many is the motion itself, not capture errors",
                if n == 1 { "" } else { "s" },
                if n == 1 { "s" } else { "" },
                if n == 1 { "it is" } else { "they are" }
            ));
        }
        repair.repaired.into_iter().map(|t| t + dropped_frames).collect()
    } else {
        Vec::new()
    };
    let resampled = resample::resample(&raw, source_fps, f64::from(options.target_fps));
    let needed = options.min_frames.max(1);
    if resampled.len() < needed {
        return Err(Error::invalid(format!(
            "clip too short: {} frames at {} fps after clean-up, {needed} required",
            resampled.len(),
            options.target_fps
        )));
    }
    let lengths = retarget::mean_bone_lengths(&raw);
    let frames: Vec<Pose> = resampled.iter().map(|p| retarget::rigid_pose(p, &lengths)).collect();
    check_finite(&frames)?;
    // The lowest joint over the clip: the toes of a standing clip, the back of a lying one.
    let floor_height = frames.iter().flat_map(|p| p.joints.iter().map(|j| j.position.y)).fold(f32::INFINITY, f32::min);
    Ok(ImportedClip {
        frames,
        fps: options.target_fps,
        source_fps: source_fps as f32,
        source_frames: bvh.frame_count,
        map_name,
        unit: retargeter.unit.to_string(),
        scale: retargeter.scale,
        dropped_tpose: dropped_frames > 0,
        dropped_frames,
        repaired_glitches,
        synthesised: retargeter.synthesised(),
        floor_height,
        up_axis: format!("{} ({})", orientation.axis, orientation.source),
        notes,
    })
}

#[cfg(test)]
mod tests;
