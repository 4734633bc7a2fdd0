//! Aesthetic framing for a moving camera: which thirds line the body centre
//! keeps to (Algorithm 1, re-chosen with hysteresis and a smooth transition
//! when the shot side or stance changes).

use glam::{Vec2, Vec3};

use crate::composition::{self, CompositionParams, LineAxis, ShotSide, ThirdsLine};
use crate::intrinsics::Intrinsics;
use crate::pose::Pose;

/// How close (degrees of `ra`) to a shot-side boundary the tracker starts preferring a line
/// that both sides share.
const BOUNDARY_MARGIN_DEG: f32 = 12.0;

/// How far ahead (seconds along the actor's velocity) the shot side is read.
const LOOKAHEAD_S: f32 = 1.0;

/// Screen-crossing speed (m/s along the camera's right axis) from which the travel picks the line.
const TRAVEL_M_S: f32 = 0.6;

/// How long (seconds) a new line must stay Algorithm 1's choice before the framing moves to
/// it: a shot-side change that lasts, not a hip swing.
pub const LINE_HOLD_S: f32 = 1.0;

/// How long (seconds) a stance change (standing to lying or back) must last before the line follows.
const STANCE_HOLD_S: f32 = 0.4;

/// The smoothstep blend 3t² − 2t³ used for line transitions.
fn smoothstep(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// Keeps the framing target (a pixel for the body centre) on one thirds line and
/// moves it smoothly to another when Algorithm 1's choice changes for long enough.
#[derive(Clone, Debug)]
pub struct LineTracker {
    line: ThirdsLine,
    /// The coordinate along the line the centre keeps (v for a u-line, u for a v-line).
    along: f32,
    size: Vec2,
    pending: Option<(ThirdsLine, usize)>,
    transition: Option<(Vec2, usize)>,
    hold_frames: usize,
    stance_hold_frames: usize,
    transition_frames: usize,
}

impl LineTracker {
    /// Starts on the line nearest the body centre at the first frame.
    pub fn new(first: &composition::Composition, intrinsics: &Intrinsics, fps: f32) -> Self {
        let size = Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32);
        let centre = first.body_centre.unwrap_or(size * 0.5);
        let line = *first.lines[..first.line_count]
            .iter()
            .min_by(|a, b| a.signed_distance(centre).abs().total_cmp(&b.signed_distance(centre).abs()))
            .expect("Algorithm 1 gives at least one line");
        // The start camera's framing along the line is kept as it is (the shot size decided
        // it), short of the outer tenths.
        let along = match line.axis {
            LineAxis::U => centre.y.clamp(0.1 * size.y, 0.9 * size.y),
            LineAxis::V => centre.x.clamp(0.1 * size.x, 0.9 * size.x),
        };
        LineTracker {
            line,
            along,
            size,
            pending: None,
            transition: None,
            hold_frames: (LINE_HOLD_S * fps).round().max(1.0) as usize,
            stance_hold_frames: (STANCE_HOLD_S * fps).round().max(1.0) as usize,
            transition_frames: (0.8 * fps).round().max(1.0) as usize,
        }
    }

    fn point_on(&self, line: &ThirdsLine, along: f32) -> Vec2 {
        match line.axis {
            LineAxis::U => Vec2::new(line.value, along),
            LineAxis::V => Vec2::new(along, line.value),
        }
    }

    fn settled_target(&self) -> Vec2 {
        self.point_on(&self.line, self.along)
    }

    /// Advances one frame given the pose, the camera position, the actor's (smoothed) velocity
    /// and the camera's right axis; returns the target pixel and whether a transition is under
    /// way. The shot side is read `LOOKAHEAD_S` ahead along the velocity, so a runner passing
    /// the camera gets the line with room ahead in time; an actor crossing the frame faster
    /// than `TRAVEL_M_S` takes, of two lines, the one that leaves room where it is going.
    pub fn update(&mut self, pose: &Pose, camera_position: Vec3, velocity: Vec3, camera_right: Vec3, params: &CompositionParams) -> (Vec2, bool) {
        let ra = composition::relative_angle_deg(pose, camera_position - velocity * LOOKAHEAD_S);
        let stance = composition::stance(pose, params);
        let lines_at = |ra: f32| composition::target_lines(stance, ShotSide::from_relative_angle(ra.rem_euclid(360.0)), self.size);
        let (lines, n) = lines_at(ra);
        let candidates = &lines[..n];
        // Near a sector boundary the side can flicker; prefer a line valid on both sides of it
        // (a front shot's left third is also the right shot's line), so flicker costs nothing.
        // At most the two candidates, kept in place (the director's step allocates nothing).
        let (mut kept, mut safe_count) = (lines, 0);
        for l in candidates {
            if [ra - BOUNDARY_MARGIN_DEG, ra + BOUNDARY_MARGIN_DEG].iter().all(|r| {
                let (near, m) = lines_at(*r);
                near[..m].contains(l)
            }) {
                kept[safe_count] = *l;
                safe_count += 1;
            }
        }
        let safe = &kept[..safe_count];
        let candidates: &[ThirdsLine] = if safe.is_empty() { candidates } else { safe };
        // Crossing the frame: of two vertical lines keep only the one behind the travel.
        let travel = velocity.dot(camera_right);
        let behind = |l: &&ThirdsLine| l.axis == LineAxis::U && (l.value < 0.5 * self.size.x) == (travel > 0.0);
        let led = candidates.iter().find(behind).copied();
        let candidates: &[ThirdsLine] = match led {
            Some(ref l) if candidates.len() == 2 && travel.abs() > TRAVEL_M_S => std::slice::from_ref(l),
            _ => candidates,
        };
        let settled = candidates.contains(&self.line);
        if settled {
            self.pending = None;
        } else {
            let current = self.settled_target();
            let nearest = *candidates
                .iter()
                .min_by(|a, b| a.signed_distance(current).abs().total_cmp(&b.signed_distance(current).abs()))
                .expect("at least one line");
            let count = match self.pending {
                Some((l, c)) if l == nearest => c + 1,
                _ => 1,
            };
            self.pending = Some((nearest, count));
            // A stance change (the line turns from vertical to horizontal) follows at once-ish;
            // a shot-side change only once it has lasted LINE_HOLD_S.
            let hold = if nearest.axis == self.line.axis { self.hold_frames } else { self.stance_hold_frames };
            if count >= hold {
                let from = self.transition.map_or(current, |(from, k)| from.lerp(current, smoothstep(k as f32 / self.transition_frames as f32)));
                if nearest.axis != self.line.axis {
                    self.along = match nearest.axis {
                        LineAxis::U => current.y.clamp(0.3 * self.size.y, 0.7 * self.size.y),
                        LineAxis::V => current.x.clamp(0.3 * self.size.x, 0.7 * self.size.x),
                    };
                }
                self.line = nearest;
                self.transition = Some((from, 0));
                self.pending = None;
            }
        }
        let target = self.settled_target();
        match self.transition {
            Some((from, k)) if k < self.transition_frames => {
                self.transition = Some((from, k + 1));
                (from.lerp(target, smoothstep((k + 1) as f32 / self.transition_frames as f32)), true)
            }
            _ => {
                self.transition = None;
                (target, false)
            }
        }
    }

    pub fn line(&self) -> ThirdsLine {
        self.line
    }
}


#[cfg(test)]
mod tests {
    use super::*;
    use crate::placement::Placement;
    use crate::poses::{PoseKind, PoseParams, build_pose};

    #[test]
    fn the_line_follows_only_a_shot_side_change_that_lasts() {
        // Seen from its right the actor sits on the left third; from its left, on the right one.
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let i = Intrinsics::default();
        let (right, left) = (Vec3::new(4.0, 1.4, 0.0), Vec3::new(-4.0, 1.4, 0.0));
        let params = CompositionParams::default();
        let first = composition::evaluate(&pose, &Placement::looking_at(right, pose.position(crate::skeleton::Joint::Spine)), &i, &params);
        let run = |flip_frames: usize| {
            let mut tracker = LineTracker::new(&first, &i, 30.0);
            let start = tracker.line();
            for t in 0..120 {
                let camera = if (10..10 + flip_frames).contains(&t) { left } else { right };
                tracker.update(&pose, camera, Vec3::ZERO, Vec3::X, &params);
            }
            (start, tracker.line())
        };
        let (start, after_short) = run(25); // under LINE_HOLD_S
        assert_eq!(start.value, 640.0);
        assert_eq!(after_short, start, "a 0.8 s flip of the side leaves the line alone");
        let mut tracker = LineTracker::new(&first, &i, 30.0);
        for _ in 0..40 {
            tracker.update(&pose, left, Vec3::ZERO, Vec3::X, &params);
        }
        assert_eq!(tracker.line().value, 1280.0, "a side change that lasts moves the framing");
    }

    #[test]
    fn an_actor_crossing_the_frame_gets_room_ahead() {
        // A front shot offers both thirds; crossing to screen right, the actor takes the left one.
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let i = Intrinsics::default();
        let camera = Vec3::new(0.0, 1.4, 4.0);
        let params = CompositionParams::default();
        let mut aimed = Placement::looking_at(camera, pose.position(crate::skeleton::Joint::Spine));
        aimed.yaw -= 8.0; // turned left, the centre starts nearer the right third
        let first = composition::evaluate(&pose, &aimed, &i, &params);
        let mut tracker = LineTracker::new(&first, &i, 30.0);
        assert_eq!(tracker.line().value, 1280.0);
        let right_axis = (aimed.rotation() * Vec3::X).normalize();
        for _ in 0..40 {
            tracker.update(&pose, camera, right_axis * 1.5, right_axis, &params);
        }
        assert_eq!(tracker.line().value, 640.0, "moving right, it sits on the left third");
    }
}
