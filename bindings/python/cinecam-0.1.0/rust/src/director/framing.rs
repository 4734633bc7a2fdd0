//! Aesthetic framing for a moving camera: which thirds line the body centre
//! keeps to (Algorithm 1, re-chosen with hysteresis and a smooth transition
//! when the shot side or stance changes), and the pan/tilt that puts a world
//! point on a chosen pixel.

use glam::{EulerRot, Quat, Vec2, Vec3};

use crate::composition::{self, CompositionParams, LineAxis, ShotSide, ThirdsLine};
use crate::intrinsics::Intrinsics;
use crate::pose::Pose;

/// Yaw and pitch (degrees) that make the world direction `dir` appear at pixel `pixel`,
/// for a camera with the given roll; the pitch root nearest `pitch_hint` is chosen.
pub fn aim(dir: Vec3, pixel: Vec2, roll_deg: f32, intrinsics: &Intrinsics, pitch_hint: f32) -> Option<(f32, f32)> {
    let f = intrinsics.focal_length_px();
    let half = Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32) * 0.5;
    let ray = Vec3::new((pixel.x - half.x) / f, -(pixel.y - half.y) / f, 1.0).normalize();
    let ray = Quat::from_euler(EulerRot::YXZ, 0.0, 0.0, roll_deg.to_radians()) * ray;
    let d = dir.try_normalize()?;
    // After Rx(pitch) the ray's height must equal the direction's: A cos p − B sin p = d.y.
    let (a, b) = (ray.y, ray.z);
    let r = (a * a + b * b).sqrt();
    if r < 1e-6 || (d.y / r).abs() > 1.0 {
        return None;
    }
    let phi = b.atan2(a);
    let base = (d.y / r).acos();
    let hint = pitch_hint.to_radians();
    let pitch = [base - phi, -base - phi]
        .into_iter()
        .map(|p| p + std::f32::consts::TAU * ((hint - p) / std::f32::consts::TAU).round())
        .min_by(|x, y| (x - hint).abs().total_cmp(&(y - hint).abs()))?;
    let rotated = Quat::from_rotation_x(pitch) * ray;
    let yaw = d.x.atan2(d.z) - rotated.x.atan2(rotated.z);
    Some((yaw.to_degrees(), pitch.to_degrees()))
}

/// How close (degrees of `ra`) to a shot-side boundary the tracker starts preferring a line
/// that both sides share.
const BOUNDARY_MARGIN_DEG: f32 = 12.0;

/// How far ahead (seconds along the actor's velocity) the shot side is read.
const LOOKAHEAD_S: f32 = 0.5;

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
    use crate::projection::Camera;

    #[test]
    fn aim_puts_the_point_on_the_pixel() {
        let i = Intrinsics::default();
        let position = Vec3::new(2.0, 1.6, 3.0);
        let point = Vec3::new(-0.3, 1.1, 0.2);
        for (pixel, roll) in [(Vec2::new(640.0, 400.0), 0.0), (Vec2::new(1280.0, 700.0), 4.0), (Vec2::new(960.0, 360.0), -8.0)] {
            let (yaw, pitch) = aim(point - position, pixel, roll, &i, 10.0).unwrap();
            let cam = Camera::new(&Placement::new(position, yaw, pitch, roll), &i);
            let p = cam.project(point);
            assert!((p.uv - pixel).length() < 0.05, "{:?} vs {pixel:?}", p.uv);
            assert!(p.depth > 0.0);
        }
    }
}
