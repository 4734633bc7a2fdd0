//! Screenplays (paper §Discussion): long and multi-person scenes shot as
//! independent segments. Each segment names its focused actor, its frames and
//! its emotion, and either continues from the previous segment's last camera
//! or cuts to a freshly adjusted placement.

use crate::error::{Error, Result};
use crate::placement::Placement;
use crate::pose::Pose;
use crate::shot_size::ShotSize;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Transition {
    /// Start from the previous segment's last camera (no jump).
    Continue,
    /// Start from a new placement, adjusted onto a third for the focused actor.
    Cut,
}

impl Transition {
    pub fn name(self) -> &'static str {
        match self {
            Transition::Continue => "continue",
            Transition::Cut => "cut",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Index into the scene's actors (0 = `actor`, 1.. = `actors`).
    pub actor: usize,
    /// Frames `start..end` of the scene's timeline.
    pub start: usize,
    pub end: usize,
    pub emotion: f32,
    pub transition: Transition,
    /// The rough camera a cut starts from; without one, the scene's camera for the
    /// first segment and a full shot of the focused actor for later cuts.
    pub camera: Option<Placement>,
    /// The shot size a cut frames (dolly before the thirds adjustment); `None` keeps the
    /// rough camera's. A continued segment keeps the camera it continues from.
    pub shot: Option<ShotSize>,
}

/// Checks that segments tile `0..frames` in order and name existing actors.
pub fn validate(segments: &[Segment], frames: usize, actors: usize) -> Result<()> {
    let mut next = 0;
    for (i, s) in segments.iter().enumerate() {
        let place = format!("segments[{i}]");
        if s.actor >= actors {
            return Err(Error::invalid(format!("{place}.actor is {}; the scene has {actors} actors", s.actor)));
        }
        if s.start != next || s.end <= s.start {
            return Err(Error::invalid(format!("{place}: frames {}..{} must start at {next} and be non-empty (segments tile the timeline in order)", s.start, s.end)));
        }
        if i == 0 && s.transition == Transition::Continue && s.camera.is_some() {
            return Err(Error::invalid(format!("{place}: a continued segment cannot give its own camera")));
        }
        next = s.end;
    }
    if next != frames {
        return Err(Error::invalid(format!("segments cover frames 0..{next}; the scene has {frames}")));
    }
    Ok(())
}

/// Shoots every segment in order and joins the cameras into one trajectory.
/// `rough(i, pose)` gives the rough camera of cut `i`, `adjust(pose, rough, shot)` sizes
/// it and puts it on a third, and `shoot(motion, emotion, start)` moves the camera
/// through a segment.
pub fn shoot_segments(
    segments: &[Segment],
    actors: &[&[Pose]],
    mut rough: impl FnMut(usize, &Pose) -> Placement,
    mut adjust: impl FnMut(&Pose, &Placement, Option<ShotSize>) -> Result<Placement>,
    mut shoot: impl FnMut(&[Pose], f32, &Placement) -> Result<Vec<Placement>>,
) -> Result<Vec<Placement>> {
    let mut out: Vec<Placement> = Vec::new();
    for (i, s) in segments.iter().enumerate() {
        let motion = &actors[s.actor][s.start..s.end];
        let start = match (s.transition, out.last()) {
            (Transition::Continue, Some(last)) => *last,
            _ => {
                let r = s.camera.unwrap_or_else(|| rough(i, &motion[0]));
                adjust(&motion[0], &r, s.shot).map_err(|e| e.context(format!("segments[{i}]")))?
            }
        };
        out.extend(shoot(motion, s.emotion, &start).map_err(|e| e.context(format!("segments[{i}]")))?);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(start: usize, end: usize, transition: Transition) -> Segment {
        Segment { actor: 0, start, end, emotion: 1.0, transition, camera: None, shot: None }
    }

    #[test]
    fn segments_must_tile_the_timeline() {
        assert!(validate(&[seg(0, 5, Transition::Cut), seg(5, 9, Transition::Continue)], 9, 1).is_ok());
        assert!(validate(&[seg(0, 5, Transition::Cut), seg(6, 9, Transition::Cut)], 9, 1).unwrap_err().message.contains("segments[1]"));
        assert!(validate(&[seg(0, 5, Transition::Cut)], 9, 1).unwrap_err().message.contains("cover frames 0..5"));
        assert!(validate(&[Segment { actor: 2, ..seg(0, 9, Transition::Cut) }], 9, 2).unwrap_err().message.contains("2 actors"));
    }

    #[test]
    fn continue_starts_from_the_last_camera_and_cut_from_a_new_one() {
        let pose = crate::poses::build_pose(&crate::poses::PoseParams::neutral(crate::poses::PoseKind::Standing));
        let motion = vec![pose; 6];
        let segments = [seg(0, 2, Transition::Cut), seg(2, 4, Transition::Continue), seg(4, 6, Transition::Cut)];
        let mut starts = Vec::new();
        let cams = shoot_segments(
            &segments,
            &[&motion],
            |i, _| Placement::new(glam::Vec3::new(i as f32, 1.0, 3.0), 180.0, 0.0, 0.0),
            |_, r, _| Ok(*r),
            |m, _, s| {
                starts.push(*s);
                Ok((0..m.len()).map(|k| Placement { yaw: s.yaw + 1.0 + k as f32, ..*s }).collect())
            },
        )
        .unwrap();
        assert_eq!(cams.len(), 6);
        assert_eq!(starts[1], cams[1], "continue starts where the last segment ended");
        assert_eq!(starts[2].position.x, 2.0, "the cut starts from its own rough camera");
    }
}
