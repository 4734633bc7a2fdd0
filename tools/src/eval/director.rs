//! Quality of a directed shot: framing (thirds line, on frame), safety
//! (distance to the actor, height), and emotion response (f_amp against E).

use cinecam::composition::{self, CompositionParams};
use cinecam::intrinsics::Intrinsics;
use cinecam::metrics::mean_amplitude;
use cinecam::placement::Placement;
use cinecam::pose::Pose;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FramingStats {
    /// Share of frames outside line transitions whose centre is within 3 % of the width of its line.
    pub on_third: f32,
    /// Share of frames with the body centre on frame.
    pub centre_on_frame: f32,
    /// Share of frames with every joint on frame.
    pub fully_on_frame: f32,
    pub mean_rotsft_px: f32,
    pub min_distance_m: f32,
    pub min_height_m: f32,
}

pub fn framing_stats(motion: &[Pose], cameras: &[Placement], in_transition: &[bool], intrinsics: &Intrinsics) -> FramingStats {
    let params = CompositionParams::default();
    let tolerance = 0.03 * intrinsics.width_px as f32;
    let (mut on_third, mut counted, mut centre_on, mut full, mut rotsft) = (0usize, 0usize, 0usize, 0usize, 0.0f64);
    let (mut min_d, mut min_h) = (f32::INFINITY, f32::INFINITY);
    let size = glam::Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32);
    for (t, (pose, cam)) in motion.iter().zip(cameras).enumerate() {
        let c = composition::evaluate(pose, cam, intrinsics, &params);
        if let Some(b) = c.body_centre {
            centre_on += (b.x >= 0.0 && b.y >= 0.0 && b.x <= size.x && b.y <= size.y) as usize;
        }
        full += c.visible.iter().all(|v| *v) as usize;
        let d = c.rotsft_px.unwrap_or(f32::INFINITY);
        rotsft += d.min(size.x) as f64;
        if !in_transition.get(t).copied().unwrap_or(false) {
            counted += 1;
            on_third += (d <= tolerance) as usize;
        }
        for j in &pose.joints {
            min_d = min_d.min((j.position - cam.position).length());
        }
        min_h = min_h.min(cam.position.y);
    }
    let n = cameras.len().max(1) as f32;
    FramingStats {
        on_third: on_third as f32 / counted.max(1) as f32,
        centre_on_frame: centre_on as f32 / n,
        fully_on_frame: full as f32 / n,
        mean_rotsft_px: (rotsft / n as f64) as f32,
        min_distance_m: min_d,
        min_height_m: min_h,
    }
}

/// The paper's five emotion values.
pub const EMOTIONS: [f32; 5] = [0.5, 0.75, 1.0, 1.5, 2.0];

/// Mean f_amp of a trajectory for each E, from a function that shoots one E.
pub fn amplitude_curve(mut shoot: impl FnMut(f32) -> Vec<Placement>) -> [f32; 5] {
    EMOTIONS.map(|e| mean_amplitude(&shoot(e)))
}

pub fn strictly_increasing(v: &[f32]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

/// Third-to-third swings in a shot: the framing's moves from one line to another (the starts of
/// `in_transition` runs), and how many of them start within `quick_frames` of the previous one's
/// end (a swing straight back or on again: what a lasting shot-side change does not cause).
pub fn swings(in_transition: &[bool], quick_frames: usize) -> (usize, usize) {
    let (mut count, mut quick, mut last_end) = (0usize, 0usize, None::<usize>);
    for t in 0..in_transition.len() {
        let starts = in_transition[t] && (t == 0 || !in_transition[t - 1]);
        if starts {
            count += 1;
            quick += last_end.is_some_and(|e| t - e <= quick_frames) as usize;
        }
        if !in_transition[t] && t > 0 && in_transition[t - 1] {
            last_end = Some(t);
        }
    }
    (count, quick)
}

/// A camera placed the way an operator stands for a run towards the lens: on the actor's line
/// of travel (first to last hips position), `ahead_m` in front of where it starts, at 1.5 m,
/// looking back along the line; `None` when the actor travels under a metre.
pub fn camera_ahead_of_travel(motion: &[Pose], ahead_m: f32) -> Option<Placement> {
    use cinecam::skeleton::Joint;
    let (a, b) = (motion.first()?.position(Joint::Hips), motion.last()?.position(Joint::Hips));
    let travel = glam::Vec3::new(b.x - a.x, 0.0, b.z - a.z);
    let dir = travel.try_normalize().filter(|_| travel.length() >= 1.0)?;
    let position = glam::Vec3::new(a.x + dir.x * ahead_m, 1.5, a.z + dir.z * ahead_m);
    Some(Placement::new(position, (-dir.x).atan2(-dir.z).to_degrees(), 5.0, 0.0))
}

/// Issue 15's run study: a `full` shot of a run towards the camera, from a camera on the line
/// of travel 6 m ahead ([`camera_ahead_of_travel`]) framed to `full` and put on a third by the
/// exact adjuster, directed at E = 1 with the default settings. Returns the frames with every
/// joint on frame and the frames shot; `None` when the actor travels under a metre or no full
/// shot can be framed from there.
pub fn run_towards_camera(motion: &[Pose], intrinsics: &Intrinsics) -> cinecam::error::Result<Option<(usize, usize)>> {
    use cinecam::director::{DirectorSettings, Emotion, direct};
    use cinecam::shot_size::{ShotOptions, ShotSize, frame_shot};
    let Some(ahead) = camera_ahead_of_travel(motion, 6.0) else { return Ok(None) };
    let Ok(sized) = frame_shot(&motion[0], &ahead, intrinsics, ShotSize::Full, &ShotOptions::default()) else { return Ok(None) };
    let start = cinecam::adjust::ExactAdjuster::default().adjust(&motion[0], &sized.placement, intrinsics)?.placement;
    let shot = direct(motion, &Emotion::Constant(1.0), &start, intrinsics, &DirectorSettings::default())?;
    let params = CompositionParams::default();
    let whole = motion.iter().zip(&shot.cameras).filter(|(p, c)| composition::evaluate(p, c, intrinsics, &params).visible.iter().all(|v| *v)).count();
    Ok(Some((whole, motion.len())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn swings_and_quick_returns_are_counted() {
        let mut t = vec![false; 200];
        t[10..30].fill(true); // a swing
        t[50..70].fill(true); // back 20 frames later: quick
        t[150..170].fill(true); // 80 frames on: not quick
        assert_eq!(swings(&t, 60), (3, 1));
        assert_eq!(swings(&[false; 10], 60), (0, 0));
    }
}
