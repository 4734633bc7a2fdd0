//! `cinecam eval framing`: shot sizes framed from cameras placed the way camera operators
//! place them (`sampling::operator_camera`), on real or procedural poses. For every case and
//! size: did `frame_shot` make the shot (or refuse, and why), does the camera read back as the
//! size, before and after the thirds adjustment, does it cut at a joint line, how far is the
//! headroom (or the eye line) from the rule, and how far did the camera move.

use cinecam::adjust::ExactAdjuster;
use cinecam::intrinsics::Intrinsics;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam::projection::Camera;
use cinecam::rng::Rng;
use cinecam::shot_size::{ShotOptions, ShotSize, frame_and_adjust, frame_shot, measure};

use crate::sampling::operator_camera;

/// One pose and the operator camera drawn for it.
#[derive(Clone, Debug)]
pub struct FramingCase {
    pub clip: String,
    pub frame: usize,
    pub pose: Pose,
    pub camera: Placement,
    pub intrinsics: Intrinsics,
}

/// Cases for `frames` frames of each clip (frame 0 and seeded random ones), one operator camera
/// each; poses for which no valid camera is drawn are left out.
pub fn cases(clips: &[(String, Vec<Pose>)], frames: usize, seed: u64) -> Vec<FramingCase> {
    let mut rng = Rng::new(seed);
    let mut out = Vec::new();
    for (name, motion) in clips {
        for k in 0..frames.min(motion.len()) {
            let frame = if k == 0 { 0 } else { (rng.unit() * motion.len() as f32) as usize % motion.len() };
            let pose = motion[frame];
            if let Some((camera, intrinsics)) = operator_camera(&pose, &mut rng) {
                out.push(FramingCase { clip: name.clone(), frame, pose, camera, intrinsics });
            }
        }
    }
    out
}

/// What became of one size on one case.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SizeOutcome {
    pub framed: bool,
    /// Refused because the camera would come too close to the actor.
    pub refused_too_close: bool,
    /// The framed camera reads back as the size asked for.
    pub reached: bool,
    /// ... and still does after the exact thirds adjustment.
    pub kept_after_adjust: bool,
    pub cut_at_joint_line: bool,
    /// After the adjustment: |headroom − rule| (long to medium) or |eye row − 1/3| (medium-close,
    /// close-up), share of the frame height.
    pub top_error: f32,
    pub moved_m: f32,
}

/// Frames `case` to `size` (with `options`), adjusts it onto a third, and measures both.
pub fn outcome(case: &FramingCase, size: ShotSize, options: &ShotOptions) -> SizeOutcome {
    let shot = match frame_shot(&case.pose, &case.camera, &case.intrinsics, size, options) {
        Ok(shot) => shot,
        Err(e) => return SizeOutcome { refused_too_close: e.message.contains("from the actor"), ..Default::default() },
    };
    // The adjuster `cinecam adjust --shot` uses: the same focal range as the sizing.
    let adjuster = ExactAdjuster::default().with_focal_range(options.focal_range_mm).expect("a checked range");
    let exact = |c: &Placement, lens: &Intrinsics| Ok(adjuster.adjust(&case.pose, c, lens).map(|a| a.placement).unwrap_or(*c));
    let (adjusted, lens) = frame_and_adjust(&case.pose, &case.camera, &case.intrinsics, size, options, exact)
        .map_or((shot.placement, Intrinsics { focal_length_mm: shot.focal_length_mm, ..case.intrinsics }), |s| (s.adjusted, s.lens));
    let after = measure(&case.pose, &adjusted, &lens);
    let headroom_off = |rule: f32| (after.headroom.unwrap_or(0.0) - rule).abs();
    let top_error = match size {
        ShotSize::Long => headroom_off(0.20),
        ShotSize::Full => headroom_off(0.07),
        ShotSize::MediumLong => headroom_off(0.08),
        ShotSize::Medium => headroom_off(0.10),
        ShotSize::MediumClose | ShotSize::CloseUp => {
            let eyes = Camera::new(&adjusted, &lens).project(cinecam::shot_size::eyes(&case.pose));
            (eyes.uv.y / lens.height_px as f32 - 1.0 / 3.0).abs()
        }
    };
    SizeOutcome {
        framed: true,
        refused_too_close: false,
        reached: shot.framing.size == Some(size),
        kept_after_adjust: after.size == Some(size),
        cut_at_joint_line: after.cut_at.is_some(),
        top_error,
        moved_m: (adjusted.position - case.camera.position).length(),
    }
}

/// The figures of one size over all cases.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SizeSummary {
    pub cases: usize,
    pub framed: usize,
    pub refused_too_close: usize,
    pub reached: usize,
    pub kept_after_adjust: usize,
    pub cut_at_joint_line: usize,
    pub top_error_median: f32,
    pub moved_median_m: f32,
}

pub fn summarise(outcomes: &[SizeOutcome]) -> SizeSummary {
    let median = |mut v: Vec<f32>| {
        v.sort_by(f32::total_cmp);
        v.get(v.len() / 2).copied().unwrap_or(0.0)
    };
    let framed: Vec<&SizeOutcome> = outcomes.iter().filter(|o| o.framed).collect();
    SizeSummary {
        cases: outcomes.len(),
        framed: framed.len(),
        refused_too_close: outcomes.iter().filter(|o| o.refused_too_close).count(),
        reached: framed.iter().filter(|o| o.reached).count(),
        kept_after_adjust: framed.iter().filter(|o| o.kept_after_adjust).count(),
        cut_at_joint_line: framed.iter().filter(|o| o.cut_at_joint_line).count(),
        top_error_median: median(framed.iter().map(|o| o.top_error).collect()),
        moved_median_m: median(framed.iter().map(|o| o.moved_m).collect()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::{ActionFamily, ClipParams, generate_clip};

    #[test]
    fn procedural_poses_reach_every_size_from_operator_cameras() {
        let clips: Vec<(String, Vec<Pose>)> = [ActionFamily::ALL[0], ActionFamily::ALL[1], ActionFamily::ALL[6]]
            .iter()
            .map(|f| (f.name().to_string(), generate_clip(&ClipParams::new(*f, 3)).unwrap().frames))
            .collect();
        let cases = cases(&clips, 4, 7);
        assert!(cases.len() >= 10);
        for size in ShotSize::ALL {
            let s = summarise(&cases.iter().map(|c| outcome(c, size, &ShotOptions::default())).collect::<Vec<_>>());
            assert!(s.reached as f32 >= 0.9 * s.framed as f32 && s.cut_at_joint_line == 0, "{size:?}: {s:?}");
            assert!(s.top_error_median < 0.01, "{size:?}: {s:?}");
        }
    }
}
