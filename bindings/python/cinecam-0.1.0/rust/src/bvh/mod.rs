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
mod topology;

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

/// A figure of a file after the first: its name, how its joints were mapped, its frames.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportedFigure {
    pub name: String,
    pub map_name: String,
    pub frames: Vec<Pose>,
}

/// A retargeted clip and what the import did to get it.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportedClip {
    /// One pose per output frame of the file's first figure: world positions (metres) and rotations.
    pub frames: Vec<Pose>,
    /// The file's other figures, on the same timeline (empty for a one-person file).
    pub others: Vec<ImportedFigure>,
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
    /// For each of the 21 joints (in `Joint::ALL` order), the file joint that plays it (`None`:
    /// synthesised): the mapping `map_name` chose, which `cinecam import` prints for `structure`.
    pub joint_sources: Vec<Option<String>>,
    /// What else the import decided that a user should know (a T-pose kept, a frame time
    /// snapped to its rate, figures of the file not imported), one sentence each.
    pub notes: Vec<String>,
}

impl ImportedClip {
    /// The frames with the clip's floor moved to y = 0, as scenes expect.
    pub fn grounded_frames(&self) -> Vec<Pose> {
        self.grounded(&self.frames)
    }

    /// The other figures, named, with the same floor moved to y = 0 (a scene's `actors`).
    pub fn grounded_others(&self) -> Vec<(String, Vec<Pose>)> {
        self.others.iter().map(|f| (f.name.clone(), self.grounded(&f.frames))).collect()
    }

    fn grounded(&self, frames: &[Pose]) -> Vec<Pose> {
        let lift = glam::Vec3::new(0.0, -self.floor_height, 0.0);
        frames.iter().map(|p| Pose { joints: p.joints.map(|j| crate::placement::Placement { position: j.position + lift, ..j }) }).collect()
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
    let out = resample::output_len(bvh.frame_count, 1.0 / bvh.frame_time, f64::from(target_fps));
    if out > limit {
        let span_s = bvh.frame_count.saturating_sub(1) as f64 * bvh.frame_time;
        return Err(Error::length(format!(
            "the clip lasts {span_s:.1} s ({} frames of {} s): {out} frames at {target_fps} fps, more than the limit of {limit}; \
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

/// At most this many figures are imported from one file (the rest are named in a note), which
/// keeps import's memory bounded by [`MAX_SOURCE_FRAMES`] × this.
pub const MAX_FIGURES: usize = 4;

/// One figure of a file, mapped onto the 21 joints.
struct MappedFigure {
    /// The figure's name: its hips joint's.
    name: String,
    map_name: String,
    assignment: names::Assignment,
}

/// The figures of a file (each hips the structure finds, or the whole file when it finds none)
/// mapped by name — a built-in or given map, matched within the figure with a suffix its joints
/// share (`Hips_2`) set aside — or else by structure. The error, when a figure fits neither,
/// names what is missing both ways.
fn map_figures(bvh: &Bvh, mapping: Option<&JointMap>) -> Result<(Vec<MappedFigure>, Vec<String>)> {
    let tree = topology::Tree::new(bvh);
    let hips = tree.figure_hips();
    let all: Vec<String> = bvh.joints.iter().map(|j| j.name.clone()).collect();
    if hips.is_empty() {
        let (map_name, assignment) = names::choose(mapping, &all).map_err(|e| {
            Error::invalid(format!(
                "{}; nor does its structure hold a human figure (hips with two legs and a spine that forks into two arms and a neck)",
                e.message.trim_end_matches("; pass a JSON joint map")
            ))
        })?;
        return Ok((vec![MappedFigure { name: all[assignment[0].unwrap_or(0)].clone(), map_name, assignment }], Vec::new()));
    }
    let mut figures = Vec::new();
    let mut skipped = Vec::new();
    for &h in &hips {
        if figures.len() == MAX_FIGURES {
            skipped.push(all[h].clone());
            continue;
        }
        let inside = topology::subtree(bvh, h);
        let local: Vec<String> = all.iter().zip(&inside).map(|(n, &i)| if i { n.clone() } else { String::new() }).collect();
        let local = names::without_shared_suffix(&local);
        let by_name = names::choose(mapping, &local);
        let (map_name, assignment) = match (by_name, mapping) {
            (Ok(found), _) => found,
            // A given map is the caller's word: no guessing past it.
            (Err(e), Some(_)) => return Err(e),
            (Err(e), None) => match topology::assign_by_structure(&tree, h) {
                Ok(a) => ("structure".to_string(), a),
                Err(missing) => {
                    return Err(Error::invalid(format!(
                        "{}; nor could the skeleton's structure place {} (the figure at joint {})",
                        e.message.trim_end_matches("; pass a JSON joint map"),
                        missing.join(", "),
                        all[h]
                    )));
                }
            },
        };
        figures.push(MappedFigure { name: all[h].clone(), map_name, assignment });
    }
    Ok((figures, skipped))
}

/// Imports a BVH file given as bytes (see `docs/IMPORT.md`). Every figure the file holds is
/// imported, the first as [`ImportedClip::frames`] and the rest in [`ImportedClip::others`].
pub fn import_bvh(text: &[u8], options: &ImportOptions) -> Result<ImportedClip> {
    crate::limits::check_fps(options.target_fps, "target fps")?;
    if let Some(s) = options.scale.filter(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(Error::invalid(format!("scale must be a positive number of metres per unit, got {s}")));
    }
    let bvh = parse_bvh(text)?;
    check_frame_counts(&bvh, options.target_fps)?;
    let (figures, skipped) = map_figures(&bvh, options.mapping.as_ref())?;
    let mut notes = Vec::new();
    if !skipped.is_empty() {
        notes.push(format!("imported the first {MAX_FIGURES} figures; not imported: {}", skipped.join(", ")));
    }
    let source_fps = 1.0 / bvh.frame_time;
    if bvh.frame_time != bvh.frame_time_written {
        notes.push(format!("frame time {} s taken as 1/{} s, the rate it rounds", bvh.frame_time_written, (source_fps * 1000.0).round() / 1000.0));
    }
    // The first figure decides the up axis for all: they share one world.
    let first = &figures[0];
    let orientation = orient::orient(&bvh, &first.assignment, options.up);
    if let Some(rest) = orientation.rest_axis.filter(|r| orientation.source == "given" && *r != orientation.axis) {
        notes.push(format!("the rest pose stands along {rest}; imported {} up as asked", orientation.axis));
    }
    for f in &figures {
        orient::check_humanoid(&bvh, &f.assignment, &orientation).map_err(|e| if figures.len() > 1 { e.context(format!("figure {}", f.name)) } else { e })?;
    }
    let retargeters: Vec<retarget::Retargeter> =
        figures.iter().map(|f| retarget::Retargeter::new(&bvh, &f.assignment, options.scale, orientation.up)).collect();
    let mut raws: Vec<Vec<retarget::WorldPose>> = retargeters
        .iter()
        .map(|r| {
            let mut kin = r.kinematics(&bvh);
            (0..bvh.frame_count)
                .map(|t| {
                    kin.frame(t);
                    r.pose(&kin)
                })
                .collect()
        })
        .collect();

    // A leading T-pose is the first figure's calibration; the figures share one timeline.
    let frame_count = bvh.frame_count;
    let tpose = if options.drop_tpose { hygiene::leading_tpose(&raws[0], source_fps) } else { 0 };
    // Dropping must leave the clip its motion: at least four times what goes, and half a second.
    let dropped_frames = if tpose > 0 && (frame_count - tpose < 4 * tpose || ((frame_count - tpose) as f64) < 0.5 * source_fps) {
        notes.push(format!("kept a leading T-pose ({tpose} frames): dropping it would leave only {} of {frame_count} frames", frame_count - tpose));
        0
    } else {
        tpose
    };
    let mut repaired_glitches = Vec::new();
    let mut takes = Vec::new();
    for (k, raw) in raws.iter_mut().enumerate() {
        raw.drain(..dropped_frames);
        if options.repair_glitches {
            let repair = hygiene::repair_glitches(raw, source_fps);
            if repair.left_alone > 0 {
                let n = repair.left_alone;
                notes.push(format!(
                    "left {n} frame{} that jump{} like glitches as {}: so many is the motion itself, not capture errors",
                    if n == 1 { "" } else { "s" },
                    if n == 1 { "s" } else { "" },
                    if n == 1 { "it is" } else { "they are" }
                ));
            }
            if k == 0 {
                repaired_glitches = repair.repaired.into_iter().map(|t| t + dropped_frames).collect();
            }
        }
        let resampled = resample::resample(raw, source_fps, f64::from(options.target_fps));
        let needed = options.min_frames.max(1);
        if resampled.len() < needed {
            return Err(Error::invalid(format!(
                "clip too short: {} frames at {} fps after clean-up, {needed} required",
                resampled.len(),
                options.target_fps
            )));
        }
        let lengths = retarget::mean_bone_lengths(raw);
        let frames: Vec<Pose> = resampled.iter().map(|p| retarget::rigid_pose(p, &lengths)).collect();
        check_finite(&frames)?;
        takes.push(frames);
    }
    // The lowest joint over the clip: the toes of a standing clip, the back of a lying one.
    let floor_height = takes.iter().flatten().flat_map(|p| p.joints.iter().map(|j| j.position.y)).fold(f32::INFINITY, f32::min);
    let mut takes = takes.into_iter();
    let frames = takes.next().unwrap_or_default();
    let others = figures[1..].iter().zip(takes).map(|(f, frames)| ImportedFigure { name: f.name.clone(), map_name: f.map_name.clone(), frames }).collect();
    Ok(ImportedClip {
        frames,
        others,
        fps: options.target_fps,
        source_fps: source_fps as f32,
        source_frames: bvh.frame_count,
        map_name: first.map_name.clone(),
        unit: retargeters[0].unit.to_string(),
        scale: retargeters[0].scale,
        dropped_tpose: dropped_frames > 0,
        dropped_frames,
        repaired_glitches,
        synthesised: retargeters[0].synthesised(),
        floor_height,
        up_axis: format!("{} ({})", orientation.axis, orientation.source),
        joint_sources: first.assignment.iter().map(|s| s.map(|i| bvh.joints[i].name.clone())).collect(),
        notes,
    })
}

#[cfg(test)]
mod tests;
