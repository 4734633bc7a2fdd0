//! Exact aesthetic adjustment: the analytic counterpart of the paper's ψ.
//!
//! Given a rough camera C0 and a pose M0 it finds C0* whose body centre lies
//! on the thirds line Algorithm 1 picks, with every joint's visibility kept
//! (the shot type) and the camera moved as little as possible. It tries, in
//! order, and stops at the first stage that succeeds:
//! 1. pan/tilt only (a minimum-norm Newton solve of the one line equation,
//!    then a walk along the remaining rotational freedom if a joint would
//!    enter or leave the frame);
//! 2. the same with a little roll;
//! 3. dolly, truck or crane by the smallest distance (bisected) that lets a
//!    pan/tilt solve keep the visibility.
//! If none succeeds it turns towards the line as far as visibility allows and
//! reports the result as unsolved.

use glam::{EulerRot, Mat3, Quat, Vec2, Vec3};

use crate::composition::{self, Composition, CompositionParams, Stance, ShotSide, ThirdsLine};
use crate::error::{Error, ErrorKind, Result};
use crate::intrinsics::Intrinsics;
use crate::metrics::{AdjustmentMetrics, adjustment_metrics};
use crate::placement::{Placement, wrap_degrees};
use crate::pose::Pose;
use crate::skeleton::JOINT_COUNT;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdjustOptions {
    pub composition: CompositionParams,
    /// Largest camera translation the solver may use, metres.
    pub max_translation_m: f32,
    /// A body centre this close to its line (pixels) counts as on it.
    pub tolerance_px: f32,
    /// The camera keeps at least this distance from every joint and this height above y = 0.
    pub clearance_m: f32,
}

impl Default for AdjustOptions {
    fn default() -> Self {
        AdjustOptions {
            composition: CompositionParams::default(),
            max_translation_m: 2.0,
            tolerance_px: 0.05,
            clearance_m: 0.25,
        }
    }
}

impl AdjustOptions {
    pub fn validate(&self) -> Result<()> {
        let checks = [
            (self.composition.body_sigma_m, "body_sigma_m", true),
            (self.composition.lie_threshold_m, "lie_threshold_m", false),
            (self.max_translation_m, "max_translation_m", false),
            (self.tolerance_px, "tolerance_px", true),
            (self.clearance_m, "clearance_m", false),
        ];
        for (v, name, strictly_positive) in checks {
            let ok = v.is_finite() && if strictly_positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                let bound = if strictly_positive { "> 0" } else { ">= 0" };
                return Err(Error::invalid(format!("adjust options.{name} is {v}; expected a finite number {bound}")));
            }
        }
        Ok(())
    }
}

/// Which stage produced the adjustment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum AdjustMethod {
    /// C0 already had its body centre on a line.
    Unchanged = 0,
    Rotation = 1,
    RotationAndRoll = 2,
    Translation = 3,
    /// No stage kept visibility and reached the line; turned part of the way.
    Partial = 4,
}

impl AdjustMethod {
    pub fn name(self) -> &'static str {
        ["unchanged", "pan/tilt", "pan/tilt + roll", "dolly/truck/crane + pan/tilt", "partial"][self as usize]
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adjustment {
    pub placement: Placement,
    pub method: AdjustMethod,
    /// True when the body centre is within tolerance of its line and visibility is unchanged.
    pub solved: bool,
    pub before: Composition,
    pub after: Composition,
    pub metrics: AdjustmentMetrics,
}

/// Stateless apart from its options, so one adjuster is shared freely across threads.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExactAdjuster {
    options: AdjustOptions,
    line_rule: LineRule,
}

/// Which of Algorithm 1's two candidate lines the solver may aim for when there are two.
///
/// `Both` (the default, and what every command uses) takes the one reached by the smallest
/// rotation. A body centre that starts halfway between the lines — a camera aimed straight at
/// the actor, as `cinecam import`'s full shot is — then flips from one line to the other with a
/// few pixels of the pose's asymmetry. That is harmless for the solver but a discontinuity a
/// regressor (ψ, distilled from this solver) cannot follow, so it averages the two and stays in
/// the middle. `NearMiddle` gives such starts one line by a rule that does not depend on those
/// few pixels, so ψ's teacher is smooth there (docs/TRAINING.md, "Round 3").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum LineRule {
    #[default]
    Both,
    /// When the start's body centre lies within `band` × half the gap between the two lines of
    /// the frame's middle (`band` in (0, 1]; 1: always), only one line: for vertical lines the
    /// lead-room third — the left one when the camera is on the actor's right (`ra` in
    /// [0°, 180°)), as Algorithm 1's right-side shots have, the right one otherwise; for
    /// horizontal lines (a lying actor seen from the side) the lower third.
    NearMiddle { band: f32 },
}

const ROLL_STEPS_DEG: [f32; 8] = [3.0, -3.0, 6.0, -6.0, 10.0, -10.0, 15.0, -15.0];
const SECONDARY_STEPS_DEG: [f32; 12] = [1.0, -1.0, 2.0, -2.0, 4.0, -4.0, 8.0, -8.0, 16.0, -16.0, 30.0, -30.0];
const TRANSLATION_STEPS_M: [f32; 9] = [0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0];

impl ExactAdjuster {
    pub fn new(options: AdjustOptions) -> Result<Self> {
        options.validate()?;
        Ok(ExactAdjuster { options, line_rule: LineRule::Both })
    }

    pub fn options(&self) -> &AdjustOptions {
        &self.options
    }

    /// The same adjuster choosing between two candidate lines by `rule` (see [`LineRule`]).
    pub fn with_line_rule(self, rule: LineRule) -> Result<Self> {
        if let LineRule::NearMiddle { band } = rule
            && !(band > 0.0 && band <= 1.0)
        {
            return Err(Error::invalid(format!("line rule: band is {band}; expected a number in (0, 1]")));
        }
        Ok(ExactAdjuster { line_rule: rule, ..self })
    }

    pub fn line_rule(&self) -> LineRule {
        self.line_rule
    }

    pub fn adjust(&self, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> Result<Adjustment> {
        intrinsics.validate()?;
        self.check_outside_actor(pose, camera)?;
        let params = &self.options.composition;
        let before = composition::evaluate(pose, camera, intrinsics, params);
        if before.body_centre.is_none() {
            return Err(Error::new(
                ErrorKind::NoJointOnFrame,
                "no joint of the actor is on frame from the initial camera; aim the camera at the actor first",
            ));
        }
        let problem = Problem::new(pose, &before, intrinsics, &self.options).with_rule(self.line_rule, before.body_centre);
        let (placement, method) = if before.rotsft_px.unwrap_or(f32::INFINITY) <= self.options.tolerance_px {
            (*camera, AdjustMethod::Unchanged)
        } else {
            problem.solve(camera)
        };
        let placement = Placement { yaw: wrap_degrees(placement.yaw), roll: wrap_degrees(placement.roll), ..placement };
        let after = composition::evaluate(pose, &placement, intrinsics, params);
        let metrics = adjustment_metrics(camera, &before, &placement, &after, intrinsics.width_px);
        let solved = after.visible == before.visible
            && after.rotsft_px.is_some_and(|d| d <= self.options.tolerance_px.max(0.5));
        Ok(Adjustment { placement, method, solved, before, after, metrics })
    }
}

impl ExactAdjuster {
    /// A start camera closer than `clearance_m` to a joint is inside the actor: every
    /// stage would keep (or start its search from) that position, so the "adjusted"
    /// camera would stay inside the body. Refused instead; `clearance_m = 0` opts out.
    fn check_outside_actor(&self, pose: &Pose, camera: &Placement) -> Result<()> {
        let clearance = self.options.clearance_m;
        let nearest = pose
            .joints
            .iter()
            .enumerate()
            .map(|(j, p)| (j, (p.position - camera.position).length()))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        match nearest {
            Some((j, d)) if d < clearance => Err(Error::invalid(format!(
                "camera is {d:.3} m from joint {j} ({}), inside the actor; the adjuster keeps clearance_m = {clearance} m from every joint: move the camera out first (or set clearance_m to 0)",
                crate::skeleton::JOINT_NAMES[j]
            ))),
            _ => Ok(()),
        }
    }

    /// The nearest-line pan/tilt solution with visibility ignored: what a
    /// rotation-only adjuster would do. The evaluation uses it to explain
    /// unsolved pairs (which joints that turn would reveal or cut).
    pub fn pan_tilt_ignoring_visibility(&self, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> Result<Option<Placement>> {
        intrinsics.validate()?;
        let before = composition::evaluate(pose, camera, intrinsics, &self.options.composition);
        if before.body_centre.is_none() {
            return Err(Error::new(ErrorKind::NoJointOnFrame, "no joint of the actor is on frame from the initial camera"));
        }
        let problem = Problem::new(pose, &before, intrinsics, &self.options).with_rule(self.line_rule, before.body_centre);
        let start = Angles { yaw: camera.yaw, pitch: camera.pitch, roll: camera.roll };
        Ok(problem.nearest_pan_tilt(camera.position, start).map(|a| Placement::new(camera.position, a.yaw, a.pitch, a.roll)))
    }
}

/// What the solver evaluates thousands of times, precomputed once.
struct Problem<'a> {
    positions: [Vec3; JOINT_COUNT],
    weights: [f32; JOINT_COUNT],
    visible: [bool; JOINT_COUNT],
    pose: &'a Pose,
    stance: Stance,
    focal_px: f32,
    size: Vec2,
    near: f32,
    options: &'a AdjustOptions,
    line_rule: LineRule,
    /// The start's body centre (for `LineRule::NearMiddle`).
    start_centre: Option<Vec2>,
}

#[derive(Clone, Copy)]
struct Angles {
    yaw: f32,
    pitch: f32,
    roll: f32,
}

impl<'a> Problem<'a> {
    fn new(pose: &'a Pose, before: &Composition, intrinsics: &Intrinsics, options: &'a AdjustOptions) -> Self {
        let mut weights = composition::body_weights(pose, options.composition.body_sigma_m);
        for (w, v) in weights.iter_mut().zip(before.visible) {
            if !v {
                *w = 0.0;
            }
        }
        Problem {
            positions: pose.positions(),
            weights,
            visible: before.visible,
            pose,
            stance: before.stance,
            focal_px: intrinsics.focal_length_px(),
            size: Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32),
            near: intrinsics.near_clip_m,
            options,
            line_rule: LineRule::Both,
            start_centre: None,
        }
    }

    fn with_rule(self, line_rule: LineRule, start_centre: Option<Vec2>) -> Self {
        Problem { line_rule, start_centre, ..self }
    }

    fn world_to_camera(a: Angles) -> Mat3 {
        Mat3::from_quat(Quat::from_euler(EulerRot::YXZ, a.yaw.to_radians(), a.pitch.to_radians(), a.roll.to_radians()))
            .transpose()
    }

    /// Body centre of the originally visible joints, unclipped; `None` if one is behind the camera.
    fn centre(&self, position: Vec3, a: Angles) -> Option<Vec2> {
        let r = Self::world_to_camera(a);
        let half = self.size * 0.5;
        let (mut sum, mut total) = (Vec2::ZERO, 0.0);
        for j in 0..JOINT_COUNT {
            let w = self.weights[j];
            if w == 0.0 {
                continue;
            }
            let c = r * (self.positions[j] - position);
            if c.z <= self.near {
                return None;
            }
            sum += Vec2::new(half.x + self.focal_px * c.x / c.z, half.y - self.focal_px * c.y / c.z) * w;
            total += w;
        }
        Some(sum / total)
    }

    fn keeps_visibility(&self, position: Vec3, a: Angles) -> bool {
        let r = Self::world_to_camera(a);
        let half = self.size * 0.5;
        (0..JOINT_COUNT).all(|j| {
            let c = r * (self.positions[j] - position);
            let on = c.z > self.near && {
                let u = half.x + self.focal_px * c.x / c.z;
                let v = half.y - self.focal_px * c.y / c.z;
                (0.0..=self.size.x).contains(&u) && (0.0..=self.size.y).contains(&v)
            };
            on == self.visible[j]
        })
    }

    fn residual(&self, position: Vec3, a: Angles, line: &ThirdsLine) -> Option<f32> {
        self.centre(position, a).map(|c| line.signed_distance(c))
    }

    /// Pan/tilt Newton solve from `start`; returns the angles and the line's gradient there.
    fn solve_pan_tilt(&self, position: Vec3, start: Angles, line: &ThirdsLine) -> Option<(Angles, Vec2)> {
        const H: f32 = 1e-2;
        let mut a = start;
        for _ in 0..24 {
            let r = self.residual(position, a, line)?;
            let ry = (self.residual(position, Angles { yaw: a.yaw + H, ..a }, line)? - r) / H;
            let rx = (self.residual(position, Angles { pitch: a.pitch + H, ..a }, line)? - r) / H;
            let grad = Vec2::new(ry, rx);
            if r.abs() <= self.options.tolerance_px {
                return Some((a, grad));
            }
            let g2 = grad.length_squared();
            if g2 < 1e-9 {
                return None;
            }
            let mut step = grad * (-r / g2);
            let len = step.length();
            if len > 20.0 {
                step *= 20.0 / len;
            }
            a.yaw += step.x;
            a.pitch = (a.pitch + step.y).clamp(-89.0, 89.0);
        }
        None
    }

    /// Pan/tilt onto `line` keeping visibility, walking along the free rotational
    /// direction (along the line) when the direct solve changes the shot.
    fn solve_on_line(&self, position: Vec3, start: Angles, line: &ThirdsLine) -> Option<Angles> {
        let (direct, grad) = self.solve_pan_tilt(position, start, line)?;
        if self.keeps_visibility(position, direct) {
            return Some(direct);
        }
        let along = Vec2::new(-grad.y, grad.x).normalize_or_zero();
        SECONDARY_STEPS_DEG.iter().find_map(|s| {
            let shifted = Angles { yaw: direct.yaw + along.x * s, pitch: (direct.pitch + along.y * s).clamp(-89.0, 89.0), ..direct };
            let (a, _) = self.solve_pan_tilt(position, shifted, line)?;
            self.keeps_visibility(position, a).then_some(a)
        })
    }

    fn lines_at(&self, position: Vec3) -> Vec<ThirdsLine> {
        let ra = composition::relative_angle_deg(self.pose, position);
        let (lines, n) = composition::target_lines(self.stance, ShotSide::from_relative_angle(ra), self.size);
        if let (LineRule::NearMiddle { band }, Some(c), 2) = (self.line_rule, self.start_centre, n) {
            let vertical = lines[0].axis == composition::LineAxis::U;
            let (at, middle) = if vertical { (c.x, self.size.x * 0.5) } else { (c.y, self.size.y * 0.5) };
            let half_gap = (lines[1].value - lines[0].value).abs() * 0.5;
            if (at - middle).abs() < band * half_gap {
                // lines[0] is the first third (left / upper), lines[1] the second (right / lower).
                let pick = if vertical { usize::from(ra >= 180.0) } else { 1 };
                return vec![lines[pick]];
            }
        }
        lines[..n].to_vec()
    }

    /// Best pan/tilt solution over the candidate lines at a position and roll.
    fn best_rotation(&self, position: Vec3, start: Angles) -> Option<Angles> {
        let q0 = Quat::from_euler(EulerRot::YXZ, start.yaw.to_radians(), start.pitch.to_radians(), start.roll.to_radians());
        self.lines_at(position)
            .iter()
            .filter_map(|line| self.solve_on_line(position, start, line))
            .map(|a| {
                let q = Quat::from_euler(EulerRot::YXZ, a.yaw.to_radians(), a.pitch.to_radians(), a.roll.to_radians());
                (q0.angle_between(q), a)
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .map(|(_, a)| a)
    }

    fn clear_of_actor_and_ground(&self, position: Vec3) -> bool {
        let c = self.options.clearance_m;
        position.y >= c.min(0.05) && self.positions.iter().all(|p| (*p - position).length() >= c)
    }

    fn solve(&self, c0: &Placement) -> (Placement, AdjustMethod) {
        let start = Angles { yaw: c0.yaw, pitch: c0.pitch, roll: c0.roll };
        let place = |p: Vec3, a: Angles| Placement::new(p, a.yaw, a.pitch, a.roll);
        if let Some(a) = self.best_rotation(c0.position, start) {
            return (place(c0.position, a), AdjustMethod::Rotation);
        }
        for droll in ROLL_STEPS_DEG {
            if let Some(a) = self.best_rotation(c0.position, Angles { roll: c0.roll + droll, ..start }) {
                return (place(c0.position, a), AdjustMethod::RotationAndRoll);
            }
        }
        if let Some((p, a)) = self.solve_with_translation(c0, start) {
            return (place(p, a), AdjustMethod::Translation);
        }
        (self.partial(c0, start), AdjustMethod::Partial)
    }

    fn solve_with_translation(&self, c0: &Placement, start: Angles) -> Option<(Vec3, Angles)> {
        let rot = c0.rotation();
        // The six camera axes first, then their pairwise diagonals (dolly + truck, truck + crane, ...).
        let axes = [-Vec3::Z, Vec3::Z, -Vec3::X, Vec3::X, Vec3::Y, -Vec3::Y];
        let opposite = |i: usize, j: usize| i / 2 == j / 2;
        let diagonals = (0..6)
            .flat_map(|i| (i + 1..6).map(move |j| (i, j)))
            .filter(|&(i, j)| !opposite(i, j))
            .map(|(i, j)| (axes[i] + axes[j]).normalize());
        let directions: Vec<Vec3> = axes.into_iter().chain(diagonals).map(|d| rot * d).collect();
        let feasible = |d: Vec3, m: f32| {
            let p = c0.position + d * m;
            if !self.clear_of_actor_and_ground(p) {
                return None;
            }
            self.best_rotation(p, start).map(|a| (p, a))
        };
        let mut best: Option<(f32, Vec3, Angles)> = None;
        for d in directions {
            let limit = best.map_or(self.options.max_translation_m, |b| b.0);
            let mut lo = 0.0;
            for m in TRANSLATION_STEPS_M.into_iter().filter(|m| *m <= limit) {
                if let Some(mut found) = feasible(d, m) {
                    let mut hi = m;
                    for _ in 0..5 {
                        let mid = 0.5 * (lo + hi);
                        match feasible(d, mid) {
                            Some(f) => {
                                hi = mid;
                                found = f;
                            }
                            None => lo = mid,
                        }
                    }
                    if best.is_none_or(|b| hi < b.0) {
                        best = Some((hi, found.0, found.1));
                    }
                    break;
                }
                lo = m;
            }
        }
        best.map(|(_, p, a)| (p, a))
    }

    /// The pan/tilt solution of the nearest line, visibility ignored.
    fn nearest_pan_tilt(&self, position: Vec3, start: Angles) -> Option<Angles> {
        self.lines_at(position)
            .iter()
            .filter_map(|line| self.solve_pan_tilt(position, start, line).map(|s| s.0))
            .min_by(|x, y| {
                let d = |a: &Angles| (a.yaw - start.yaw).hypot(a.pitch - start.pitch);
                d(x).total_cmp(&d(y))
            })
    }

    /// Turn from C0 towards the nearest line's pan/tilt solution as far as visibility allows.
    fn partial(&self, c0: &Placement, start: Angles) -> Placement {
        let Some(target) = self.nearest_pan_tilt(c0.position, start) else { return *c0 };
        let lerp = |t: f32| Angles {
            yaw: start.yaw + (target.yaw - start.yaw) * t,
            pitch: start.pitch + (target.pitch - start.pitch) * t,
            roll: start.roll,
        };
        let (mut lo, mut hi) = (0.0f32, 1.0f32);
        for _ in 0..16 {
            let mid = 0.5 * (lo + hi);
            if self.keeps_visibility(c0.position, lerp(mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let a = lerp(lo);
        Placement::new(c0.position, a.yaw, a.pitch, a.roll)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poses::{PoseKind, PoseParams, build_pose};
    use crate::skeleton::Joint;

    fn adjust(pose: &Pose, camera: Placement) -> Adjustment {
        ExactAdjuster::default().adjust(pose, &camera, &Intrinsics::default()).unwrap()
    }

    #[test]
    fn a_centred_front_shot_pans_onto_a_third_without_moving() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let c0 = Placement::looking_at(Vec3::new(0.3, 1.4, 5.0), pose.position(Joint::Spine));
        let a = adjust(&pose, c0);
        assert!(a.solved, "{a:?}");
        assert_eq!(a.method, AdjustMethod::Rotation);
        assert!(a.after.rotsft_px.unwrap() <= 0.5);
        assert_eq!(a.metrics.adjdis_m, 0.0);
        assert_eq!(a.metrics.visacc_pct, 100.0);
        assert!(a.before.rotsft_px.unwrap() > 200.0);
    }

    #[test]
    fn a_right_shot_lands_on_the_left_third() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let c0 = Placement::looking_at(Vec3::new(4.0, 1.3, 0.5), pose.position(Joint::Spine));
        let a = adjust(&pose, c0);
        assert!(a.solved);
        assert!((a.after.body_centre.unwrap().x - 640.0).abs() <= 0.5);
    }

    #[test]
    fn a_wide_gesture_that_fills_the_frame_needs_a_dolly() {
        // Arms spread across most of the frame width: a pan alone would push a hand out.
        let pose = build_pose(&PoseParams { arm_raise: [88.0, 88.0], elbow_bend: [0.0, 0.0], ..PoseParams::neutral(PoseKind::Standing) });
        let c0 = Placement::looking_at(Vec3::new(0.0, 1.3, 2.1), Vec3::new(0.0, 1.3, 0.0));
        let a = adjust(&pose, c0);
        assert!(a.before.visible[Joint::LeftHand.index()] && a.before.visible[Joint::RightHand.index()]);
        assert!(!a.before.visible[Joint::LeftFoot.index()], "a medium shot");
        assert!(a.solved);
        assert_ne!(a.method, AdjustMethod::Rotation, "pan/tilt alone cannot keep both hands in");
        assert_eq!(a.after.visible, a.before.visible);
        // Without roll, the translation stage must find a short move.
        let options = AdjustOptions::default();
        let problem = Problem::new(&pose, &a.before, &Intrinsics::default(), &options);
        let start = Angles { yaw: c0.yaw, pitch: c0.pitch, roll: c0.roll };
        let (p, angles) = problem.solve_with_translation(&c0, start).expect("a dolly/truck solution");
        let moved = (p - c0.position).length();
        assert!(moved > 0.0 && moved <= 2.0, "{moved}");
        assert!(problem.keeps_visibility(p, angles));
    }

    #[test]
    fn no_joint_on_frame_is_an_error() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let away = Placement::new(Vec3::new(0.0, 1.0, 5.0), 0.0, 0.0, 0.0); // looks along +Z, away from the actor
        let e = ExactAdjuster::default().adjust(&pose, &away, &Intrinsics::default()).unwrap_err();
        assert_eq!(e.kind, ErrorKind::NoJointOnFrame);
    }

    #[test]
    fn deterministic() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Sitting));
        let c0 = Placement::looking_at(Vec3::new(-2.0, 1.2, 3.0), pose.position(Joint::Chest));
        assert_eq!(adjust(&pose, c0).placement, adjust(&pose, c0).placement);
    }

    fn centre_u(pose: &Pose, c: &Placement) -> f32 {
        composition::evaluate(pose, c, &Intrinsics::default(), &CompositionParams::default()).body_centre.unwrap().x
    }

    #[test]
    fn the_near_middle_rule_gives_a_centred_front_shot_its_lead_room_third() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let rule = ExactAdjuster::default().with_line_rule(LineRule::NearMiddle { band: 0.5 }).unwrap();
        let mut landed = Vec::new();
        for x in [2.0, -2.0] {
            let c0 = Placement::looking_at(Vec3::new(x, 1.4, 5.0), pose.position(Joint::Spine));
            assert!((centre_u(&pose, &c0) - 960.0).abs() < 30.0, "starts mid-frame");
            let a = rule.adjust(&pose, &c0, &Intrinsics::default()).unwrap();
            assert!(a.solved && a.before.line_count == 2, "{a:?}");
            let u = a.after.body_centre.unwrap().x;
            let lead = if a.before.relative_angle_deg < 180.0 { 640.0 } else { 1280.0 };
            assert!((u - lead).abs() <= 0.5, "ra {} landed at u = {u}", a.before.relative_angle_deg);
            landed.push(lead);
        }
        assert_ne!(landed[0], landed[1], "the two sides of the actor get the two thirds");
    }

    #[test]
    fn outside_its_band_the_near_middle_rule_takes_the_nearest_line() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let aimed = Placement::looking_at(Vec3::new(2.0, 1.4, 5.0), pose.position(Joint::Spine));
        let ra = composition::relative_angle_deg(&pose, aimed.position);
        let (lead, other) = if ra < 180.0 { (640.0, 1280.0) } else { (1280.0, 640.0) };
        // Turn until the centre sits 40 px from the other (non-lead) third.
        let c0 = (1..200)
            .flat_map(|k| [k as f32 * 0.1, -(k as f32) * 0.1])
            .map(|d| Placement { yaw: aimed.yaw + d, ..aimed })
            .find(|c| (centre_u(&pose, c) - other).abs() < 40.0)
            .unwrap();
        let land = |band| {
            let a = ExactAdjuster::default().with_line_rule(LineRule::NearMiddle { band }).unwrap().adjust(&pose, &c0, &Intrinsics::default()).unwrap();
            assert!(a.solved);
            a.after.body_centre.unwrap().x
        };
        assert!((land(0.5) - other).abs() <= 0.5, "near a line: that line");
        assert!((land(1.0) - lead).abs() <= 0.5, "band 1: always the lead-room third");
        assert!((adjust(&pose, c0).after.body_centre.unwrap().x - other).abs() <= 0.5, "the default takes the nearest");
    }

    #[test]
    fn a_band_outside_zero_to_one_is_refused() {
        for band in [0.0, -0.5, 1.5, f32::NAN] {
            assert!(ExactAdjuster::default().with_line_rule(LineRule::NearMiddle { band }).is_err(), "{band}");
        }
        assert_eq!(ExactAdjuster::default().line_rule(), LineRule::Both);
    }
}
