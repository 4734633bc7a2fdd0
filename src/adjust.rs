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
//! 3. only when [`AdjustOptions::focal_range_mm`] is given: zoom, the focal
//!    length in that range nearest the start's (bisected) at which a pan/tilt
//!    solve keeps the visibility, then the same with roll. Zoom comes before
//!    translation because it leaves the camera where it stands (AdjDis 0) and
//!    keeps the perspective, as an operator with a zoom lens on a tripod would;
//!    it is what a *trailing cut* needs (a joint cut by the edge the body centre
//!    must move away from: a pan brings it in, a tighter lens keeps it out);
//! 4. dolly, truck or crane by the smallest distance (bisected) that lets a
//!    pan/tilt solve keep the visibility (at the start's focal length).
//! If none succeeds it turns towards the line as far as visibility allows and
//! reports the result as unsolved; if no turn keeps it, the start camera.
//!
//! Visibility is kept *with a margin* ([`EDGE_MARGIN_PX`], [`NEAR_MARGIN_M`]):
//! every joint the start shows ends at least 0.5 px inside every frame edge and
//! clearly in front of the near clip, and every joint it cuts at least 0.5 px
//! outside an edge or clearly behind the near clip, so a float32 host (Unity)
//! projecting the returned camera sees the same shot. A returned camera never
//! changes any joint's visibility: [`ExactAdjuster::adjust`] checks its result
//! through the projection the composition uses and falls back to the start
//! camera (method `Partial`) if it would.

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
    /// Focal lengths `[min, max]` (mm) the zoom stage may choose; `None` (the default): the
    /// lens is never changed. Within [`FOCAL_RANGE_LIMITS_MM`], min ≤ max. The stages that do
    /// not zoom keep the start's focal length even when it lies outside the range.
    pub focal_range_mm: Option<[f32; 2]>,
}

/// The focal lengths (mm) a focal range may span: wider than any cine or photo lens, narrow
/// enough that the field of view stays well inside (0°, 180°) on any sensor of a few mm or more.
pub const FOCAL_RANGE_LIMITS_MM: [f32; 2] = [1.0, 2000.0];

/// An adjusted camera (other than the start camera itself) keeps every joint the start shows at
/// least this far inside every frame edge, and every joint it cuts by an edge at least this far
/// outside, pixels: far more than the float32/float64 disagreement of a projection (~0.01 px),
/// so a float32 host sees the same shot.
pub const EDGE_MARGIN_PX: f32 = 0.5;
/// The same for the near clip plane, metres: a shown joint stays at least this far in front of
/// it, a joint cut by it at least this far behind.
pub const NEAR_MARGIN_M: f32 = 1e-3;
/// The solver checks a little more than the guarantee, so the final check of
/// [`ExactAdjuster::adjust`] (a different evaluation order of the same projection) never trips
/// on rounding.
const SOLVER_EDGE_MARGIN_PX: f32 = EDGE_MARGIN_PX + 1.0 / 64.0;
const SOLVER_NEAR_MARGIN_M: f32 = NEAR_MARGIN_M * 1.01;

/// Checks a focal range: finite, `FOCAL_RANGE_LIMITS_MM[0] <= min <= max <= FOCAL_RANGE_LIMITS_MM[1]`.
/// `what` names it in the message (`adjust options.focal_range_mm`, `--focal-range`, ...).
pub fn check_focal_range(range: [f32; 2], what: &str) -> Result<()> {
    let [min, max] = range;
    let [lo, hi] = FOCAL_RANGE_LIMITS_MM;
    let ok = min.is_finite() && max.is_finite() && min >= lo && max <= hi && min <= max;
    if ok {
        return Ok(());
    }
    let why = if !(min.is_finite() && max.is_finite()) {
        "both must be finite".to_string()
    } else if min > max {
        "min is larger than max".to_string()
    } else {
        format!("each must be within {lo}..={hi} mm")
    };
    Err(Error::invalid(format!("{what} is [{min}, {max}] mm ({why}); expected focal lengths in mm with {lo} <= min <= max <= {hi}")))
}

impl Default for AdjustOptions {
    fn default() -> Self {
        AdjustOptions {
            composition: CompositionParams::default(),
            max_translation_m: 2.0,
            tolerance_px: 0.05,
            clearance_m: 0.25,
            focal_range_mm: None,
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
        match self.focal_range_mm {
            Some(range) => check_focal_range(range, "adjust options.focal_range_mm"),
            None => Ok(()),
        }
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
    /// No stage kept visibility and reached the line; turned part of the way (or not at all:
    /// the start camera).
    Partial = 4,
    /// A focal length from `focal_range_mm`, with pan/tilt (and roll where needed). 5 is the
    /// C ABI's `CINECAM_ADJUST_METHOD_NETWORK` (ψ), so zoom is 6.
    Zoom = 6,
}

impl AdjustMethod {
    /// Every method the exact adjuster reports, in the order of its stages' numbers.
    pub const ALL: [AdjustMethod; 6] =
        [AdjustMethod::Unchanged, AdjustMethod::Rotation, AdjustMethod::RotationAndRoll, AdjustMethod::Translation, AdjustMethod::Partial, AdjustMethod::Zoom];

    pub fn name(self) -> &'static str {
        match self {
            AdjustMethod::Unchanged => "unchanged",
            AdjustMethod::Rotation => "pan/tilt",
            AdjustMethod::RotationAndRoll => "pan/tilt + roll",
            AdjustMethod::Translation => "dolly/truck/crane + pan/tilt",
            AdjustMethod::Partial => "partial",
            AdjustMethod::Zoom => "zoom + pan/tilt",
        }
    }

    /// The position of this method in [`AdjustMethod::ALL`].
    pub fn index(self) -> usize {
        AdjustMethod::ALL.iter().position(|m| *m == self).expect("every method is in ALL")
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adjustment {
    pub placement: Placement,
    /// The focal length of the adjusted camera, mm: the intrinsics' unless the zoom stage ran.
    pub focal_length_mm: f32,
    pub method: AdjustMethod,
    /// True when the body centre is within tolerance of its line and visibility is unchanged.
    pub solved: bool,
    pub before: Composition,
    /// The composition through the adjusted camera and focal length.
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
/// The zoom stage's walk along the line: 0.5° steps up to 30° each way.
const MARCH_STEP_DEG: f32 = 0.5;
const MARCH_STEPS: usize = 60;
/// The zoom stage's focal-length ratios, as |ln(f / f0)|: 2 % first, up to 12× (e^2.5).
const ZOOM_STEPS_LOG: [f32; 16] = [0.02, 0.05, 0.1, 0.15, 0.22, 0.3, 0.4, 0.52, 0.66, 0.82, 1.0, 1.2, 1.45, 1.75, 2.1, 2.5];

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

    /// The same adjuster allowed to zoom within `range` (mm; `None`: never), its other options and
    /// line rule kept.
    pub fn with_focal_range(self, range: Option<[f32; 2]>) -> Result<Self> {
        let options = AdjustOptions { focal_range_mm: range, ..self.options };
        options.validate()?;
        Ok(ExactAdjuster { options, ..self })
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
        let (placement, focal, method) = if before.rotsft_px.unwrap_or(f32::INFINITY) <= self.options.tolerance_px {
            (*camera, intrinsics.focal_length_mm, AdjustMethod::Unchanged)
        } else {
            problem.solve(camera)
        };
        // Angles already in (−180°, 180°] are kept bit for bit: wrapping rounds them (by up to
        // 3e-5°), which would turn a start camera returned as it is into a slightly different one.
        let wrap = |a: f32| if a > -180.0 && a <= 180.0 { a } else { wrap_degrees(a) };
        let placement = Placement { yaw: wrap(placement.yaw), roll: wrap(placement.roll), ..placement };
        let (placement, focal_length_mm, method, after) = self.keep_or_fall_back(pose, camera, intrinsics, &before, (placement, focal, method));
        let metrics = adjustment_metrics(camera, &before, &placement, &after, intrinsics.width_px);
        let solved = after.visible == before.visible
            && after.rotsft_px.is_some_and(|d| d <= self.options.tolerance_px.max(0.5));
        Ok(Adjustment { placement, focal_length_mm, method, solved, before, after, metrics })
    }

    /// The adjuster's guarantee, checked on what it is about to return: a camera other than the
    /// start must show exactly the joints the start shows, through the same projection the
    /// composition (and so every host) uses, and — unless the start was already on its line —
    /// keep each of them [`EDGE_MARGIN_PX`] / [`NEAR_MARGIN_M`] from flipping. The solver checks
    /// that with its own arithmetic, so this never trips in practice; if it did, the start camera
    /// is returned (method `Partial`), exactly as given.
    fn keep_or_fall_back(
        &self,
        pose: &Pose,
        c0: &Placement,
        intrinsics: &Intrinsics,
        before: &Composition,
        (placement, focal, method): (Placement, f32, AdjustMethod),
    ) -> (Placement, f32, AdjustMethod, Composition) {
        let f0 = intrinsics.focal_length_mm;
        let lens = Intrinsics { focal_length_mm: focal, ..*intrinsics };
        let after = composition::evaluate(pose, &placement, &lens, &self.options.composition);
        if placement == *c0 && focal == f0 {
            return (placement, focal, method, after);
        }
        let kept = after.visible == before.visible;
        let robust = method == AdjustMethod::Unchanged
            || visibility_margins(pose, &placement, &lens, &before.visible).holds(EDGE_MARGIN_PX, NEAR_MARGIN_M);
        if kept && robust {
            return (placement, focal, method, after);
        }
        #[cfg(test)]
        tests::GUARD_TRIPS.with(|n| n.set(n.get() + 1));
        let method = if method == AdjustMethod::Unchanged { AdjustMethod::Unchanged } else { AdjustMethod::Partial };
        (*c0, f0, method, *before)
    }
}

/// How far a camera is from changing a visibility pattern (one flag per joint, e.g. a start
/// camera's `Composition::visible`): the distances [`ExactAdjuster::adjust`] keeps at least
/// [`EDGE_MARGIN_PX`] and [`NEAR_MARGIN_M`] on every camera it returns other than the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VisibilityMargins {
    /// The smallest distance (px) from a joint the frame edges decide — a shown joint, or a cut
    /// one in front of the near clip — to the edge it must stay inside (shown: the nearest edge)
    /// or outside (cut: the edge it is farthest beyond). Negative when a joint's visibility
    /// differs from the pattern; +∞ when no joint counts.
    pub edge_px: f32,
    /// The smallest distance (m) from the near clip plane of a shown joint (in front of it) or of
    /// a joint cut by it (behind it); negative when one has crossed; +∞ when no joint counts.
    pub near_m: f32,
}

impl VisibilityMargins {
    pub fn holds(&self, edge_px: f32, near_m: f32) -> bool {
        self.edge_px >= edge_px && self.near_m >= near_m
    }
}

/// The margins of `camera` (with `intrinsics`) for the pattern `visible`; see [`VisibilityMargins`].
pub fn visibility_margins(pose: &Pose, camera: &Placement, intrinsics: &Intrinsics, visible: &[bool; JOINT_COUNT]) -> VisibilityMargins {
    let cam = crate::projection::Camera::new(camera, intrinsics);
    let mut m = VisibilityMargins { edge_px: f32::INFINITY, near_m: f32::INFINITY };
    for (joint, shown) in pose.joints.iter().zip(visible) {
        let p = cam.project(joint.position);
        let (edge, near) = joint_margin(p.depth, p.uv, cam.size(), intrinsics.near_clip_m, *shown, NEAR_MARGIN_M);
        m.edge_px = m.edge_px.min(edge);
        m.near_m = m.near_m.min(near);
    }
    m
}

/// One joint's (edge px, near m) margins (+∞ where it does not count). A cut joint at least
/// `behind` metres behind the near plane is cut by depth; otherwise the edges must cut it.
fn joint_margin(depth: f32, uv: Vec2, size: Vec2, near: f32, shown: bool, behind: f32) -> (f32, f32) {
    if shown {
        let inside = if depth > 0.0 { uv.x.min(size.x - uv.x).min(uv.y).min(size.y - uv.y) } else { f32::NEG_INFINITY };
        (inside, depth - near)
    } else if near - depth >= behind {
        (f32::INFINITY, near - depth)
    } else {
        let outside = if depth > 0.0 { (-uv.x).max(uv.x - size.x).max(-uv.y).max(uv.y - size.y) } else { f32::NEG_INFINITY };
        (outside, f32::INFINITY)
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
#[derive(Clone, Copy)]
struct Problem<'a> {
    positions: [Vec3; JOINT_COUNT],
    weights: [f32; JOINT_COUNT],
    visible: [bool; JOINT_COUNT],
    pose: &'a Pose,
    stance: Stance,
    /// The lens the solve uses: the start's, or a zoom stage's candidate.
    intrinsics: Intrinsics,
    focal_px: f32,
    size: Vec2,
    near: f32,
    options: &'a AdjustOptions,
    line_rule: LineRule,
    /// The start's body centre (for `LineRule::NearMiddle`).
    start_centre: Option<Vec2>,
    /// Walk along the line densely (`MARCH_STEP_DEG` steps) rather than at `SECONDARY_STEPS_DEG`:
    /// the zoom stage's search, where the feasible stretch of a tight shot can be narrow.
    dense: bool,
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
            intrinsics: *intrinsics,
            focal_px: intrinsics.focal_length_px(),
            size: Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32),
            near: intrinsics.near_clip_m,
            options,
            line_rule: LineRule::Both,
            start_centre: None,
            dense: false,
        }
    }

    fn with_rule(self, line_rule: LineRule, start_centre: Option<Vec2>) -> Self {
        Problem { line_rule, start_centre, ..self }
    }

    /// The same problem through a lens of `focal_mm` (pixels computed as the composition does),
    /// walking along the line densely.
    fn with_focal(&self, focal_mm: f32) -> Self {
        let intrinsics = Intrinsics { focal_length_mm: focal_mm, ..self.intrinsics };
        Problem { intrinsics, focal_px: intrinsics.focal_length_px(), dense: true, ..*self }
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

    /// Every joint keeps its visibility with the solver's margins (a shown joint at least
    /// `SOLVER_EDGE_MARGIN_PX` inside every edge and `SOLVER_NEAR_MARGIN_M` in front of the near
    /// clip; a cut one as far outside an edge or behind the near clip).
    fn keeps_visibility(&self, position: Vec3, a: Angles) -> bool {
        let r = Self::world_to_camera(a);
        let half = self.size * 0.5;
        (0..JOINT_COUNT).all(|j| {
            let c = r * (self.positions[j] - position);
            let uv = if c.z > 0.0 { Vec2::new(half.x + self.focal_px * c.x / c.z, half.y - self.focal_px * c.y / c.z) } else { Vec2::ZERO };
            let (edge, near) = joint_margin(c.z, uv, self.size, self.near, self.visible[j], SOLVER_NEAR_MARGIN_M);
            edge >= SOLVER_EDGE_MARGIN_PX && near >= SOLVER_NEAR_MARGIN_M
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
        if self.dense {
            return self.march_on_line(position, direct, grad, line);
        }
        let along = Vec2::new(-grad.y, grad.x).normalize_or_zero();
        SECONDARY_STEPS_DEG.iter().find_map(|s| {
            let shifted = Angles { yaw: direct.yaw + along.x * s, pitch: (direct.pitch + along.y * s).clamp(-89.0, 89.0), ..direct };
            let (a, _) = self.solve_pan_tilt(position, shifted, line)?;
            self.keeps_visibility(position, a).then_some(a)
        })
    }

    /// Follows the pan/tilt solutions of `line` from `direct` both ways at once, `MARCH_STEP_DEG`
    /// at a time (each step re-solved onto the line from the last), up to `MARCH_STEPS` steps
    /// each way; the first that keeps visibility, so the nearest along the line.
    fn march_on_line(&self, position: Vec3, direct: Angles, grad: Vec2, line: &ThirdsLine) -> Option<Angles> {
        let perp = |g: Vec2| Vec2::new(-g.y, g.x).normalize_or_zero();
        let mut ends = [(direct, perp(grad)), (direct, -perp(grad))];
        let mut alive = [true, true];
        for _ in 0..MARCH_STEPS {
            for k in 0..2 {
                if !alive[k] {
                    continue;
                }
                let (a, dir) = ends[k];
                let shifted = Angles { yaw: a.yaw + dir.x * MARCH_STEP_DEG, pitch: (a.pitch + dir.y * MARCH_STEP_DEG).clamp(-89.0, 89.0), ..a };
                let Some((b, g)) = self.solve_pan_tilt(position, shifted, line) else {
                    alive[k] = false;
                    continue;
                };
                if self.keeps_visibility(position, b) {
                    return Some(b);
                }
                // Keep walking the same way along the (slowly turning) line.
                let along = perp(g);
                ends[k] = (b, if along.dot(dir) < 0.0 { -along } else { along });
            }
            if !alive[0] && !alive[1] {
                break;
            }
        }
        None
    }

    /// The candidate lines at a camera position: `lines[..n]`.
    fn lines_at(&self, position: Vec3) -> ([ThirdsLine; 2], usize) {
        let ra = composition::relative_angle_deg(self.pose, position);
        let (lines, n) = composition::target_lines(self.stance, ShotSide::from_relative_angle(ra), self.size);
        if let (LineRule::NearMiddle { band }, Some(c), 2) = (self.line_rule, self.start_centre, n) {
            let vertical = lines[0].axis == composition::LineAxis::U;
            let (at, middle) = if vertical { (c.x, self.size.x * 0.5) } else { (c.y, self.size.y * 0.5) };
            let half_gap = (lines[1].value - lines[0].value).abs() * 0.5;
            if (at - middle).abs() < band * half_gap {
                // lines[0] is the first third (left / upper), lines[1] the second (right / lower).
                let pick = if vertical { usize::from(ra >= 180.0) } else { 1 };
                return ([lines[pick]; 2], 1);
            }
        }
        (lines, n)
    }

    /// Best pan/tilt solution over the candidate lines at a position and roll.
    fn best_rotation(&self, position: Vec3, start: Angles) -> Option<Angles> {
        let q0 = Quat::from_euler(EulerRot::YXZ, start.yaw.to_radians(), start.pitch.to_radians(), start.roll.to_radians());
        let (lines, n) = self.lines_at(position);
        lines[..n]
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

    /// The stages in order (module docs): the camera, its focal length (mm) and the stage.
    fn solve(&self, c0: &Placement) -> (Placement, f32, AdjustMethod) {
        let start = Angles { yaw: c0.yaw, pitch: c0.pitch, roll: c0.roll };
        let place = |p: Vec3, a: Angles| Placement::new(p, a.yaw, a.pitch, a.roll);
        let f0 = self.intrinsics.focal_length_mm;
        if let Some(a) = self.best_rotation(c0.position, start) {
            return (place(c0.position, a), f0, AdjustMethod::Rotation);
        }
        if let Some(a) = self.best_rolled_rotation(c0.position, start) {
            return (place(c0.position, a), f0, AdjustMethod::RotationAndRoll);
        }
        if let Some(range) = self.options.focal_range_mm
            && let Some((f, a)) = self.solve_with_zoom(c0.position, start, range)
        {
            return (place(c0.position, a), f, AdjustMethod::Zoom);
        }
        if let Some((p, a)) = self.solve_with_translation(c0, start) {
            return (place(p, a), f0, AdjustMethod::Translation);
        }
        (self.partial(c0, start), f0, AdjustMethod::Partial)
    }

    /// Stage 2: pan/tilt with the smallest roll of `ROLL_STEPS_DEG` that keeps visibility.
    fn best_rolled_rotation(&self, position: Vec3, start: Angles) -> Option<Angles> {
        ROLL_STEPS_DEG.iter().find_map(|droll| self.best_rotation(position, Angles { roll: start.roll + droll, ..start }))
    }

    /// Stage 3: the focal length in `range` nearest the start's (in ratio: `ZOOM_STEPS_LOG`
    /// outwards, zooming in before out at each step, then bisected 5 times towards the start's)
    /// at which a pan/tilt solve keeps visibility; only then the same with roll, so a zoom
    /// is preferred to a Dutch angle. A start focal length outside `range` tries the nearer
    /// bound first.
    fn solve_with_zoom(&self, position: Vec3, start: Angles, range: [f32; 2]) -> Option<(f32, Angles)> {
        let f0 = self.intrinsics.focal_length_mm;
        let home = f0.clamp(range[0], range[1]);
        for rolled in [false, true] {
            let at = |f: f32| {
                let p = self.with_focal(f);
                if rolled { p.best_rolled_rotation(position, start) } else { p.best_rotation(position, start) }
            };
            if home != f0
                && let Some(a) = at(home)
            {
                return Some((home, a));
            }
            // The last focal length found infeasible zooming in and zooming out.
            let mut last = [home, home];
            for step in ZOOM_STEPS_LOG {
                for (k, sign) in [(0, 1.0f32), (1, -1.0)] {
                    let f = (f0 * (sign * step).exp()).clamp(range[0], range[1]);
                    if f == last[k] {
                        continue; // at a bound already tried
                    }
                    let Some(found) = at(f) else {
                        last[k] = f;
                        continue;
                    };
                    let (mut lo, mut hi, mut best) = (last[k], f, found);
                    for _ in 0..5 {
                        let mid = (0.5 * (lo.ln() + hi.ln())).exp();
                        match at(mid) {
                            Some(a) => (hi, best) = (mid, a),
                            None => lo = mid,
                        }
                    }
                    return Some((hi, best));
                }
            }
        }
        None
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
        let mut directions = [Vec3::ZERO; 18];
        for (slot, d) in directions.iter_mut().zip(axes.into_iter().chain(diagonals)) {
            *slot = rot * d;
        }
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
        let (lines, n) = self.lines_at(position);
        lines[..n]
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

    thread_local! {
        /// How often `keep_or_fall_back` replaced a result on this thread (the solver's own checks should leave it nothing to do).
        pub(super) static GUARD_TRIPS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }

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

    /// A close-up (85 mm, 2 m) of the head, chest and left arm, whose body centre must move
    /// away from the edge that cuts the left hand: every pan brings the hand in.
    fn trailing_cut_close_up() -> (Pose, Placement, Intrinsics) {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        (pose, Placement::new(Vec3::new(-0.57, 1.71, -1.92), 8.0, 11.0, 0.0), Intrinsics { focal_length_mm: 85.0, ..Intrinsics::default() })
    }

    fn zoom_adjuster(range: [f32; 2]) -> ExactAdjuster {
        ExactAdjuster::new(AdjustOptions { focal_range_mm: Some(range), ..AdjustOptions::default() }).unwrap()
    }

    /// The joints the start cuts beyond the frame edge its body centre must move away from.
    fn trailing_cuts(a: &Adjustment, intrinsics: &Intrinsics) -> Vec<usize> {
        let centre = a.before.body_centre.unwrap();
        let c = a.before.candidates().unwrap();
        let target = if (c[0] - centre).length() <= (c[1] - centre).length() { c[0] } else { c[1] };
        let w = intrinsics.width_px as f32;
        (0..JOINT_COUNT)
            .filter(|&j| {
                let p = a.before.projected[j];
                !a.before.visible[j] && p.depth > intrinsics.near_clip_m && ((target.x > centre.x && p.uv.x < 0.0) || (target.x < centre.x && p.uv.x > w))
            })
            .collect()
    }

    #[test]
    fn a_trailing_cut_close_up_is_solved_only_by_zooming_in() {
        let (pose, c0, lens) = trailing_cut_close_up();
        let plain = ExactAdjuster::default().adjust(&pose, &c0, &lens).unwrap();
        assert!(!trailing_cuts(&plain, &lens).is_empty(), "a joint is cut beyond the trailing edge");
        assert!(plain.before.visible[Joint::Head.index()] && !plain.before.visible[Joint::Hips.index()], "a close-up");
        // Without a focal range: no pan, roll or move of up to 2 m keeps the shot.
        assert!(!plain.solved && plain.method == AdjustMethod::Partial, "{plain:?}");
        assert_eq!(plain.focal_length_mm, 85.0);
        // With 18–135 mm: a tighter lens from where the camera stands.
        let zoomed = zoom_adjuster([18.0, 135.0]).adjust(&pose, &c0, &lens).unwrap();
        assert!(zoomed.solved && zoomed.method == AdjustMethod::Zoom, "{zoomed:?}");
        assert!(zoomed.focal_length_mm > 85.0 && zoomed.focal_length_mm <= 135.0, "zooms in: {}", zoomed.focal_length_mm);
        assert_eq!(zoomed.placement.position, c0.position);
        assert_eq!(zoomed.metrics.adjdis_m, 0.0);
        assert_eq!(zoomed.after.visible, zoomed.before.visible);
        assert!(zoomed.after.rotsft_px.unwrap() <= 0.5);
        // `after` is seen through the adjusted lens, and that lens keeps the margins.
        let lens_after = Intrinsics { focal_length_mm: zoomed.focal_length_mm, ..lens };
        assert_eq!(zoomed.after, composition::evaluate(&pose, &zoomed.placement, &lens_after, &CompositionParams::default()));
        let m = visibility_margins(&pose, &zoomed.placement, &lens_after, &zoomed.before.visible);
        assert!(m.holds(EDGE_MARGIN_PX, NEAR_MARGIN_M), "{m:?}");
        // The focal length is the smallest zoom that works: 2 % less does not (bisected to < 1 %).
        let less = zoom_adjuster([18.0, zoomed.focal_length_mm / 1.02]).adjust(&pose, &c0, &lens).unwrap();
        assert!(!less.solved, "{less:?}");
        // A range that stops short of it cannot solve the shot either, and then the lens stays.
        let short = zoom_adjuster([18.0, 86.0]).adjust(&pose, &c0, &lens).unwrap();
        assert!(!short.solved && short.focal_length_mm == 85.0 && short.method == AdjustMethod::Partial, "{short:?}");
    }

    #[test]
    fn zoom_is_a_fallback_and_a_start_lens_outside_the_range_is_kept_when_it_need_not_change() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let c0 = Placement::looking_at(Vec3::new(0.3, 1.4, 5.0), pose.position(Joint::Spine));
        let plain = adjust(&pose, c0);
        for (range, focal) in [([18.0, 135.0], 35.0), ([50.0, 70.0], 35.0)] {
            let lens = Intrinsics { focal_length_mm: focal, ..Intrinsics::default() };
            let a = zoom_adjuster(range).adjust(&pose, &c0, &lens).unwrap();
            assert_eq!((a.method, a.focal_length_mm, a.placement), (plain.method, 35.0, plain.placement), "pan/tilt first, lens unchanged");
        }
        // A start lens outside the range: the zoom stage starts from the nearer bound.
        let (pose, c0, lens) = trailing_cut_close_up();
        let a = zoom_adjuster([100.0, 135.0]).adjust(&pose, &c0, &lens).unwrap();
        assert!(a.solved && a.method == AdjustMethod::Zoom && (100.0..=135.0).contains(&a.focal_length_mm), "{a:?}");
    }

    #[test]
    fn focal_ranges_are_validated_with_the_field_the_value_and_the_range() {
        for (range, needle) in [
            ([0.0, 50.0], "each must be within 1..=2000 mm"),
            ([18.0, 5000.0], "each must be within 1..=2000 mm"),
            ([135.0, 18.0], "min is larger than max"),
            ([f32::NAN, 50.0], "both must be finite"),
            ([18.0, f32::INFINITY], "both must be finite"),
        ] {
            let e = ExactAdjuster::new(AdjustOptions { focal_range_mm: Some(range), ..AdjustOptions::default() }).unwrap_err();
            assert_eq!(e.kind, ErrorKind::InvalidArgument);
            let m = &e.message;
            assert!(m.starts_with("adjust options.focal_range_mm is [") && m.contains(needle) && m.contains("1 <= min <= max <= 2000"), "{m}");
        }
        assert!(zoom_adjuster([50.0, 50.0]).options().focal_range_mm.is_some(), "a single focal length is a range");
    }

    #[test]
    fn visibility_margins_measure_the_distance_to_flipping() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let lens = Intrinsics::default();
        let c0 = Placement::looking_at(Vec3::new(0.0, 1.0, 6.0), pose.position(Joint::Spine));
        let seen = composition::evaluate(&pose, &c0, &lens, &CompositionParams::default());
        assert!(seen.visible.iter().all(|v| *v));
        let head_v = seen.projected[Joint::Head.index()].uv.y;
        let m = visibility_margins(&pose, &c0, &lens, &seen.visible);
        assert!(m.edge_px > 0.0 && m.edge_px <= head_v + 1e-3 && m.near_m > 5.0, "{m:?}");
        // Claiming the head is cut: it is head_v inside the frame, so the margin is negative.
        let mut wrong = seen.visible;
        wrong[Joint::Head.index()] = false;
        let m = visibility_margins(&pose, &c0, &lens, &wrong);
        assert!((m.edge_px + head_v).abs() < 1e-3, "{m:?} vs {head_v}");
        // Tilt until the head sits 0.2 px inside the top edge: visible, yet not robustly.
        let at = |pitch: f32| composition::evaluate(&pose, &Placement { pitch, ..c0 }, &lens, &CompositionParams::default()).projected[Joint::Head.index()].uv.y;
        let (mut lo, mut hi) = (c0.pitch, c0.pitch + 20.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if at(mid) > 0.2 { lo = mid } else { hi = mid }
        }
        let edge = Placement { pitch: lo, ..c0 };
        let m = visibility_margins(&pose, &edge, &lens, &seen.visible);
        assert!(m.edge_px > 0.0 && m.edge_px < EDGE_MARGIN_PX && !m.holds(EDGE_MARGIN_PX, NEAR_MARGIN_M), "{m:?}");
    }

    #[test]
    fn a_partial_turn_keeps_its_margin_and_with_none_to_spare_the_start_camera_comes_back() {
        let (pose, c0, lens) = trailing_cut_close_up();
        let partial = ExactAdjuster::default().adjust(&pose, &c0, &lens).unwrap();
        assert_eq!(partial.method, AdjustMethod::Partial);
        assert_ne!(partial.placement, c0, "it turned part of the way");
        assert!(partial.metrics.rotsft_after_px.unwrap() < partial.metrics.rotsft_before_px.unwrap());
        let m = visibility_margins(&pose, &partial.placement, &lens, &partial.before.visible);
        assert!(m.holds(EDGE_MARGIN_PX, NEAR_MARGIN_M), "{m:?}");
        // It stopped where the trailing joint is about to come in: a little further and it is within 0.5 px.
        let cut = trailing_cuts(&partial, &lens);
        let u = |c: &Placement| cut.iter().map(|&j| {
            let p = crate::projection::Camera::new(c, &lens).project(pose.joints[j].position);
            p.uv.x.min(lens.width_px as f32 - p.uv.x).abs()
        }).fold(f32::INFINITY, f32::min);
        assert!(u(&partial.placement) < 2.0, "stops within a couple of pixels of the edge: {}", u(&partial.placement));
        // Start with the trailing joint 0.2 px outside the edge: any turn towards the line brings it
        // within the margin, so the adjuster returns the start camera exactly as given.
        let j = cut[0];
        let side = |c: &Placement| {
            let p = crate::projection::Camera::new(c, &lens).project(pose.joints[j].position);
            if p.uv.x < 0.0 { -p.uv.x } else { p.uv.x - lens.width_px as f32 }
        };
        let toward = partial.placement.yaw - c0.yaw;
        let (mut lo, mut hi) = (0.0f32, 3.0f32);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if side(&Placement { yaw: c0.yaw + toward * mid, ..c0 }) > 0.2 { lo = mid } else { hi = mid }
        }
        let tight = Placement { yaw: c0.yaw + toward * lo, ..c0 };
        assert!((0.0..EDGE_MARGIN_PX).contains(&side(&tight)), "{}", side(&tight));
        let a = ExactAdjuster::default().adjust(&pose, &tight, &lens).unwrap();
        assert_eq!(a.before.visible, partial.before.visible);
        assert_eq!((a.method, a.placement, a.focal_length_mm), (AdjustMethod::Partial, tight, 85.0), "{a:?}");
        assert_eq!(a.after, a.before);
    }

    /// Rough cameras as an operator frames them (14–200 mm, close-ups, roll): seeded, in the core.
    fn operator_sweep(count: usize, seed: u64) -> Vec<(Pose, Placement, Intrinsics)> {
        let mut rng = crate::rng::Rng::new(seed);
        let mut out = Vec::new();
        while out.len() < count {
            let kind = PoseKind::ALL[rng.below(PoseKind::ALL.len())];
            let pose = build_pose(&PoseParams::random(kind, &mut rng));
            let target = if rng.unit() < 0.4 { pose.position(Joint::Chest).lerp(pose.position(Joint::Head), rng.unit()) } else { pose.position(Joint::Spine) };
            let az = rng.range(0.0, 360.0).to_radians();
            let d = (1.5f32.ln() + rng.unit() * (8.0f32.ln() - 1.5f32.ln())).exp();
            let pos = target + Vec3::new(az.sin() * d, rng.range(-0.6, 0.8), az.cos() * d);
            let aim = Placement::looking_at(Vec3::new(pos.x, pos.y.max(0.3), pos.z), target);
            let roll = if rng.unit() < 0.3 { rng.range(-10.0, 10.0) } else { 0.0 };
            let c0 = Placement::new(aim.position, aim.yaw + rng.range(-15.0, 15.0), aim.pitch + rng.range(-10.0, 10.0), roll);
            let lens = Intrinsics { focal_length_mm: (14.0f32.ln() + rng.unit() * (200.0f32.ln() - 14.0f32.ln())).exp(), ..Intrinsics::default() };
            let seen = composition::evaluate(&pose, &c0, &lens, &CompositionParams::default());
            let clear = pose.joints.iter().all(|j| (j.position - c0.position).length() >= 0.25);
            if seen.body_centre.is_some() && clear {
                out.push((pose, c0, lens));
            }
        }
        out
    }

    #[test]
    fn no_returned_camera_changes_visibility_or_comes_within_the_margin_on_a_seeded_sweep() {
        let sweep = operator_sweep(400, 15);
        let (plain, zoom) = (ExactAdjuster::default(), zoom_adjuster([18.0, 135.0]));
        let (mut solved, mut partial, mut zoomed) = ([0usize; 2], 0usize, 0usize);
        GUARD_TRIPS.with(|n| n.set(0));
        for (pose, c0, lens) in &sweep {
            for (k, adjuster) in [&plain, &zoom].into_iter().enumerate() {
                let a = adjuster.adjust(pose, c0, lens).unwrap();
                let lens_after = Intrinsics { focal_length_mm: a.focal_length_mm, ..*lens };
                let after = composition::evaluate(pose, &a.placement, &lens_after, &CompositionParams::default());
                assert_eq!(after.visible, a.before.visible, "{c0:?} {lens:?} -> {a:?}");
                if a.placement != *c0 || a.focal_length_mm != lens.focal_length_mm {
                    let m = visibility_margins(pose, &a.placement, &lens_after, &a.before.visible);
                    assert!(m.holds(EDGE_MARGIN_PX, NEAR_MARGIN_M), "{c0:?} {lens:?} -> {a:?}: {m:?}");
                }
                if k == 0 {
                    assert_eq!(a.focal_length_mm, lens.focal_length_mm);
                    assert_ne!(a.method, AdjustMethod::Zoom);
                    partial += usize::from(a.method == AdjustMethod::Partial);
                } else {
                    zoomed += usize::from(a.method == AdjustMethod::Zoom);
                    assert!(a.method != AdjustMethod::Zoom || (18.0..=135.0).contains(&a.focal_length_mm));
                }
                solved[k] += usize::from(a.solved);
                assert_eq!(a, adjuster.adjust(pose, c0, lens).unwrap(), "deterministic");
            }
        }
        // The solver kept the guarantees itself: the final check never had to fall back.
        assert_eq!(GUARD_TRIPS.with(|n| n.get()), 0);
        // The sweep reaches the cases the guarantees are about, and zoom solves some of them.
        assert!(partial >= 10 && zoomed >= 1 && solved[1] > solved[0], "partial {partial}, zoomed {zoomed}, solved {solved:?}");
    }

    #[test]
    fn a_band_outside_zero_to_one_is_refused() {
        for band in [0.0, -0.5, 1.5, f32::NAN] {
            assert!(ExactAdjuster::default().with_line_rule(LineRule::NearMiddle { band }).is_err(), "{band}");
        }
        assert_eq!(ExactAdjuster::default().line_rule(), LineRule::Both);
    }
}

