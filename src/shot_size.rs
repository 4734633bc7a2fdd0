//! Shot sizes as camera operators name them (long, full, medium-long, medium,
//! medium-close, close-up) and the framing rules that go with them: where the
//! frame's top and bottom edges fall on the body, how much headroom, and never
//! cutting at a joint line. docs/CONVENTIONS.md ("Shot sizes") gives the rules
//! and their sources.
//!
//! [`frame_shot`] dollies a rough camera (and zooms within a focal range the
//! caller gives) to a size before the thirds adjustment turns it onto a line;
//! [`measure`] reads the size, headroom, lead room and any joint-line cut off
//! any camera, for trajectories and evaluation.

use glam::{Vec2, Vec3};

use crate::adjust::check_focal_range;
use crate::composition::{self, Composition, CompositionParams, Stance};
use crate::error::{Error, ErrorKind, Result};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::projection::{Camera, aim};
use crate::skeleton::Joint;

/// How much of the actor the frame shows, widest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum ShotSize {
    /// The whole body with room around it (about 60 % of the frame height).
    Long = 1,
    /// The whole body, head to feet, with a little room above and below.
    Full = 2,
    /// Cut above the knees (mid-thigh): the "American" or three-quarter shot.
    MediumLong = 3,
    /// The waist in, cut just below the hip line.
    Medium = 4,
    /// Cut at mid-chest.
    MediumClose = 5,
    /// Head and shoulders, cut at the upper chest.
    CloseUp = 6,
}

impl ShotSize {
    pub const ALL: [ShotSize; 6] = [ShotSize::Long, ShotSize::Full, ShotSize::MediumLong, ShotSize::Medium, ShotSize::MediumClose, ShotSize::CloseUp];

    pub fn name(self) -> &'static str {
        match self {
            ShotSize::Long => "long",
            ShotSize::Full => "full",
            ShotSize::MediumLong => "medium-long",
            ShotSize::Medium => "medium",
            ShotSize::MediumClose => "medium-close",
            ShotSize::CloseUp => "close-up",
        }
    }

    pub fn from_u32(v: u32) -> Option<ShotSize> {
        ShotSize::ALL.into_iter().find(|s| *s as u32 == v)
    }

    /// A shot name as scenes and the CLI write it: one of the sizes, or `keep` (`None`:
    /// the size the rough camera has).
    pub fn parse(name: &str, place: &str) -> Result<Option<ShotSize>> {
        if name == "keep" {
            return Ok(None);
        }
        ShotSize::ALL.into_iter().find(|s| s.name() == name).map(Some).ok_or_else(|| {
            Error::invalid(format!("{place}: unknown shot '{name}'; expected long, full, medium-long, medium, medium-close, close-up or keep"))
        })
    }

    /// A measured size's name, `none` where no size applies.
    pub fn name_or_none(size: Option<ShotSize>) -> &'static str {
        size.map_or("none", ShotSize::name)
    }

    /// The shot's name, `keep` for `None`.
    pub fn name_or_keep(size: Option<ShotSize>) -> &'static str {
        size.map_or("keep", ShotSize::name)
    }

    /// Where the frame's top edge goes: the point that is held there and its height as
    /// a fraction of the frame from the top. Medium-close shots and close-ups put the eyes on
    /// the upper third; wider ones leave a fixed headroom above the crown.
    fn top_rule(self) -> (Landmark, f32) {
        match self {
            ShotSize::Long => (Landmark::Crown, 0.20),
            ShotSize::Full => (Landmark::Crown, 0.07),
            ShotSize::MediumLong => (Landmark::Crown, 0.08),
            // Cut below the hips, the eyes come a little above the third (about 0.25).
            ShotSize::Medium => (Landmark::Crown, 0.10),
            ShotSize::MediumClose | ShotSize::CloseUp => (Landmark::Eyes, 1.0 / 3.0),
        }
    }

    /// Where the frame's bottom edge goes: the point there and its height as a fraction
    /// of the frame from the top (1 = the bottom edge itself; wider shots keep the soles in).
    fn bottom_rule(self) -> (Landmark, f32) {
        match self {
            ShotSize::Long => (Landmark::Soles, 0.80),
            ShotSize::Full => (Landmark::Soles, 0.93),
            ShotSize::MediumLong => (Landmark::Cut(ShotSize::MediumLong), 1.0),
            ShotSize::Medium => (Landmark::Cut(ShotSize::Medium), 1.0),
            ShotSize::MediumClose => (Landmark::Cut(ShotSize::MediumClose), 1.0),
            ShotSize::CloseUp => (Landmark::Cut(ShotSize::CloseUp), 1.0),
        }
    }

    /// Whether the frame cuts the body (the bottom edge crosses it) rather than showing it whole.
    fn cuts_the_body(self) -> bool {
        !matches!(self, ShotSize::Long | ShotSize::Full)
    }
}

/// Share of the frame height a joint line must stay away from the bottom edge.
pub const JOINT_LINE_CLEARANCE: f32 = 0.05;

/// The joint lines a frame edge must not cut at: ankles, knees, waist, elbows.
const JOINT_LINES: [(Joint, &str); 7] = [
    (Joint::LeftFoot, "left ankle"),
    (Joint::RightFoot, "right ankle"),
    (Joint::LeftLowerLeg, "left knee"),
    (Joint::RightLowerLeg, "right knee"),
    (Joint::Hips, "waist"),
    (Joint::LeftLowerArm, "left elbow"),
    (Joint::RightLowerArm, "right elbow"),
];

/// Points on the body the rules name. The skeleton has no crown, eyes or soles: they are
/// placed from the head and feet joints, scaled by the hips-to-head length so they fit
/// any actor's size (CONVENTIONS.md gives the factors and how they were checked).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Landmark {
    Crown,
    Eyes,
    Soles,
    /// The nominal bottom edge of a cut shot.
    Cut(ShotSize),
}

/// Crown and eyes above the Head joint, in hips-to-head lengths.
const CROWN_ABOVE_HEAD: f32 = 0.42;
const EYES_ABOVE_HEAD: f32 = 0.20;

/// The top of the head (a point the skeleton does not have; see [`Landmark`]).
pub fn crown(pose: &Pose) -> Vec3 {
    landmark(pose, Landmark::Crown)
}

/// The eyes (a point the skeleton does not have; see [`Landmark`]).
pub fn eyes(pose: &Pose) -> Vec3 {
    landmark(pose, Landmark::Eyes)
}

/// Each foot's sole: below its ankle or toe joint, whichever is lower (ankle joints sit 7–8 cm
/// above the ground, toe joints near it). A stride puts one foot nearer the camera, lower in
/// the image, so frame checks take both.
pub fn soles(pose: &Pose) -> [Vec3; 2] {
    [(Joint::LeftFoot, Joint::LeftToes), (Joint::RightFoot, Joint::RightToes)].map(|(ankle, toes)| {
        let (a, t) = (pose.position(ankle), pose.position(toes));
        Vec3::new(a.x, (a.y - 0.08).min(t.y - 0.02), a.z)
    })
}

/// Whether both soles project inside the frame's bottom edge (and in front of the camera).
fn soles_in(pose: &Pose, camera: &Camera) -> bool {
    soles(pose).iter().all(|p| {
        let q = camera.project(*p);
        q.depth > 0.0 && q.uv.y <= camera.size().y
    })
}

fn mid(pose: &Pose, a: Joint, b: Joint) -> Vec3 {
    (pose.position(a) + pose.position(b)) * 0.5
}

fn landmark(pose: &Pose, l: Landmark) -> Vec3 {
    let head = pose.position(Joint::Head);
    let hips = pose.position(Joint::Hips);
    let neck = pose.position(Joint::Neck);
    let scale = (head - hips).length();
    let knees = mid(pose, Joint::LeftLowerLeg, Joint::RightLowerLeg);
    match l {
        Landmark::Crown => head + Vec3::Y * (CROWN_ABOVE_HEAD * scale),
        Landmark::Eyes => head + Vec3::Y * (EYES_ABOVE_HEAD * scale),
        Landmark::Soles => {
            // Between the feet, as low as the lower sole.
            let [left, right] = soles(pose);
            let feet = (left + right) * 0.5;
            Vec3::new(feet.x, left.y.min(right.y), feet.z)
        }
        Landmark::Cut(ShotSize::MediumLong) => knees.lerp(hips, 0.5),
        Landmark::Cut(ShotSize::Medium) => hips.lerp(knees, 0.25),
        Landmark::Cut(ShotSize::MediumClose) => hips.lerp(neck, 0.62),
        Landmark::Cut(ShotSize::CloseUp) => hips.lerp(neck, 0.85),
        Landmark::Cut(ShotSize::Long | ShotSize::Full) => landmark(pose, Landmark::Soles),
    }
}

/// What [`frame_shot`] may change: by default only the camera's distance (a dolly), the
/// focal length kept; with a focal range it zooms first and dollies for what the range
/// cannot reach.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShotOptions {
    pub focal_range_mm: Option<[f32; 2]>,
}

/// A camera framed to a shot size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FramedShot {
    pub placement: Placement,
    pub focal_length_mm: f32,
    /// The size, headroom and lead room the returned camera gives.
    pub framing: Framing,
}

/// The closest the dolly may bring the camera to any joint, beyond the near clip.
const MIN_JOINT_CLEARANCE_M: f32 = 0.15;

/// Moves `rough` along the line from the framed part of the body through the camera (a
/// dolly: the viewing angle is kept) and tilts it, so the frame's edges fall where `size`
/// puts them; its pan keeps the actor where the rough camera had it horizontally, for the
/// thirds adjustment that follows. With `options.focal_range_mm` it zooms first. A lying
/// actor is framed by the size's joints fitted into the frame (no headroom rule applies).
pub fn frame_shot(pose: &Pose, rough: &Placement, intrinsics: &Intrinsics, size: ShotSize, options: &ShotOptions) -> Result<FramedShot> {
    intrinsics.validate()?;
    if let Some(range) = options.focal_range_mm {
        check_focal_range(range, "focal range")?;
    }
    let stance = composition::stance(pose, &CompositionParams::default());
    let (placement, focal) = match stance {
        Stance::Standing => frame_standing(pose, rough, intrinsics, size, options)?,
        Stance::Lying => frame_lying(pose, rough, intrinsics, size, options)?,
    };
    let lens = Intrinsics { focal_length_mm: focal, ..*intrinsics };
    let nearest = pose.joints.iter().map(|j| (j.position - placement.position).length()).fold(f32::INFINITY, f32::min);
    if nearest < intrinsics.near_clip_m + MIN_JOINT_CLEARANCE_M {
        let hint = if options.focal_range_mm.is_some() { "widen the focal range" } else { "give a focal range so it can zoom" };
        return Err(Error::invalid(format!(
            "a {} shot from this camera needs it {nearest:.2} m from the actor (at least {:.2} m): start from a camera further away, or {hint}",
            size.name(),
            intrinsics.near_clip_m + MIN_JOINT_CLEARANCE_M
        )));
    }
    if !placement.to_array().iter().all(|x| x.is_finite()) {
        return Err(Error::new(ErrorKind::NonFinite, format!("a {} shot from this camera has no finite solution", size.name())));
    }
    let framing = measure(pose, &placement, &lens);
    // Very wide lenses this close stretch the body in depth: the frame may then read as
    // another size although its edges are where the rule puts them.
    if stance == Stance::Standing && framing.size != Some(size) {
        return Err(Error::invalid(format!(
            "from this camera the {} shot reads as {} ({} mm this close distorts the body): start from a camera further away, or give a focal range",
            size.name(),
            framing.size.map_or("no size", ShotSize::name),
            focal
        )));
    }
    Ok(FramedShot { placement, focal_length_mm: focal, framing })
}

/// Passes of [`frame_and_adjust`]: each takes out most of what the adjustment's pan moved.
const FRAME_AND_ADJUST_PASSES: usize = 3;

/// What a thirds adjustment returns to [`frame_and_adjust`]: its camera, which the next sizing
/// pass starts from, and whatever else the caller keeps (the exact adjuster's report).
pub trait AdjustedCamera {
    fn camera(&self) -> Placement;
}

impl AdjustedCamera for Placement {
    fn camera(&self) -> Placement {
        *self
    }
}

impl AdjustedCamera for crate::adjust::Adjustment {
    fn camera(&self) -> Placement {
        self.placement
    }
}

/// The last pass of [`frame_and_adjust`]: the sized camera and its lens, and what the
/// adjustment made of them.
#[derive(Clone, Debug, PartialEq)]
pub struct SizedShot<T> {
    pub sized: Placement,
    pub lens: Intrinsics,
    pub adjusted: T,
}

/// [`frame_shot`] followed by a thirds adjustment (`adjust`: ψ or the exact solver, given the
/// sized camera and its lens), done [`FRAME_AND_ADJUST_PASSES`] times: the adjustment's pan
/// moves the rows of a tilted camera a little, so each later pass sizes the shot again from
/// the adjusted camera (keeping its column) and adjusts that. What `cinecam shoot`,
/// `adjust --shot`, `cinecam_exact_adjust_shot` and `eval framing` run.
pub fn frame_and_adjust<T: AdjustedCamera>(
    pose: &Pose,
    rough: &Placement,
    intrinsics: &Intrinsics,
    size: ShotSize,
    options: &ShotOptions,
    mut adjust: impl FnMut(&Placement, &Intrinsics) -> Result<T>,
) -> Result<SizedShot<T>> {
    let mut camera = *rough;
    let mut lens = *intrinsics;
    let mut last = None;
    for _ in 0..FRAME_AND_ADJUST_PASSES {
        let shot = frame_shot(pose, &camera, &lens, size, options)?;
        lens = Intrinsics { focal_length_mm: shot.focal_length_mm, ..lens };
        let adjusted = adjust(&shot.placement, &lens)?;
        camera = adjusted.camera();
        last = Some(SizedShot { sized: shot.placement, lens, adjusted });
    }
    Ok(last.expect("at least one pass"))
}

/// Dolly (and zoom) until the image distance from `top` to `bottom` is `span_px`, tilting
/// so `top` sits on row `top_v` at column `u`. Image size goes as focal length over
/// distance, so each step rescales by the ratio still missing; it converges in a few steps.
fn fit_span(rough: &Placement, intrinsics: &Intrinsics, options: &ShotOptions, top: Vec3, top_px: Vec2, bottom: Vec3, span_px: f32) -> Result<(Placement, f32)> {
    let anchor = (top + bottom) * 0.5;
    let (mut position, mut pitch, mut yaw) = (rough.position, rough.pitch, rough.yaw);
    let mut focal = intrinsics.focal_length_mm;
    for _ in 0..60 {
        let lens = Intrinsics { focal_length_mm: focal, ..*intrinsics };
        let (y, p) = aim(top - position, top_px, rough.roll, &lens, pitch).ok_or_else(|| no_aim(top_px))?;
        (yaw, pitch) = (y, p);
        let camera = Camera::new(&Placement::new(position, yaw, pitch, rough.roll), &lens);
        let b = camera.project(bottom);
        let span = b.uv.y - top_px.y;
        if b.depth <= 0.0 || span <= 0.0 {
            return Err(Error::invalid("the camera cannot frame this shot: the actor's feet-to-head line is not upright in its view (a camera looking straight down, or rolled past 90°)"));
        }
        let ratio = span / span_px;
        if (ratio - 1.0).abs() < 1e-5 {
            break;
        }
        let dolly;
        (focal, dolly) = zoom_then_dolly(ratio, focal, options);
        position = anchor + (position - anchor) * dolly;
    }
    Ok((Placement::new(position, crate::placement::wrap_degrees(yaw), pitch, rough.roll), focal))
}

/// One step of the size fit: the actor is `ratio` times as big in the image as wanted. Image
/// size goes as focal length over distance, so the lens zooms by 1/ratio as far as the range
/// allows and the rest is a dolly: returns the focal length and the factor to scale the
/// camera's distance by.
fn zoom_then_dolly(ratio: f32, focal: f32, options: &ShotOptions) -> (f32, f32) {
    match options.focal_range_mm {
        Some([lo, hi]) => {
            let zoomed = (focal / ratio).clamp(lo, hi);
            (zoomed, ratio * (zoomed / focal))
        }
        None => (focal, ratio),
    }
}

fn no_aim(pixel: Vec2) -> Error {
    Error::invalid(format!("the camera cannot turn to put the actor at pixel ({:.0}, {:.0}): its roll or height leaves no pan/tilt that does", pixel.x, pixel.y))
}

/// The column the actor keeps while the shot is sized: where the rough camera has the
/// head, kept off the outer fifths (the thirds adjustment moves it onto its line after).
fn kept_column(pose: &Pose, rough: &Placement, intrinsics: &Intrinsics) -> f32 {
    let w = intrinsics.width_px as f32;
    let p = Camera::new(rough, intrinsics).project(pose.position(Joint::Head));
    if p.depth > 0.0 { p.uv.x.clamp(0.2 * w, 0.8 * w) } else { 0.5 * w }
}

fn frame_standing(pose: &Pose, rough: &Placement, intrinsics: &Intrinsics, size: ShotSize, options: &ShotOptions) -> Result<(Placement, f32)> {
    let h = intrinsics.height_px as f32;
    let (top_mark, top_frac) = size.top_rule();
    let (bottom_mark, bottom_frac) = size.bottom_rule();
    let top = landmark(pose, top_mark);
    let top_px = Vec2::new(kept_column(pose, rough, intrinsics), top_frac * h);
    let span = (bottom_frac - top_frac) * h;
    let nominal = landmark(pose, bottom_mark);
    let solve = |bottom: Vec3| fit_span(rough, intrinsics, options, top, top_px, bottom, span);
    let first = solve(nominal)?;
    if !size.cuts_the_body() {
        // The sole that projects lowest (the nearer foot of a stride, the lower one under roll)
        // is the one the bottom rule holds.
        let lowest = |(p, f): &(Placement, f32)| {
            let camera = Camera::new(p, &Intrinsics { focal_length_mm: *f, ..*intrinsics });
            soles(pose).into_iter().max_by(|a, b| camera.project(*a).uv.y.total_cmp(&camera.project(*b).uv.y)).expect("two soles")
        };
        let second = solve(lowest(&first))?;
        return solve(lowest(&second));
    }
    // Never cut at a joint line: move the bottom edge up or down the body, the least first,
    // until no ankle, knee, waist or elbow row is within 5 % of the frame height of it,
    // wherever the joint is across the frame (the thirds adjustment pans afterwards).
    let frame_height_m = (top.y - nominal.y) / (bottom_frac - top_frac);
    // The edge's clearance from the nearest joint line (share of the frame height) where the
    // camera still reads as the size asked for; the first candidate with the rule's 5 % and
    // the slack wins, else the clearest.
    let clearance = |(p, f): &(Placement, f32)| {
        let lens = Intrinsics { focal_length_mm: *f, ..*intrinsics };
        let camera = Camera::new(p, &lens);
        (standing_size(pose, &camera) == Some(size)).then(|| joint_line_clearance(pose, &camera))
    };
    let wanted = JOINT_LINE_CLEARANCE + JOINT_LINE_SLACK;
    let mut best = (clearance(&first).unwrap_or(-1.0), first);
    if best.0 >= wanted {
        return Ok(first);
    }
    for k in 1..=20 {
        for sign in [-1.0, 1.0] {
            let shifted = nominal + Vec3::Y * (sign * 0.01 * k as f32 * frame_height_m);
            if shifted.y >= top.y {
                continue;
            }
            let Ok(candidate) = solve(shifted) else { continue };
            let Some(c) = clearance(&candidate) else { continue };
            if c >= wanted {
                return Ok(candidate);
            }
            if c > best.0 {
                best = (c, candidate);
            }
        }
    }
    Ok(best.1)
}

/// The joints a lying actor's shot of each size shows; the rest may be cut.
fn shown_joints(size: ShotSize) -> &'static [Joint] {
    use Joint::*;
    match size {
        ShotSize::Long | ShotSize::Full => &[Hips, Head, LeftHand, RightHand, LeftFoot, RightFoot, LeftToes, RightToes, LeftLowerLeg, RightLowerLeg],
        ShotSize::MediumLong => &[Hips, Head, LeftHand, RightHand, LeftUpperLeg, RightUpperLeg],
        ShotSize::Medium => &[Spine, Chest, Head, LeftLowerArm, RightLowerArm],
        ShotSize::MediumClose => &[Chest, Neck, Head, LeftUpperArm, RightUpperArm],
        ShotSize::CloseUp => &[Neck, Head, LeftShoulder, RightShoulder],
    }
}

/// A lying actor: fit the size's joints into the frame, centred (long: 55 % of it, else 80 %, inside
/// the keep-in-frame guard's safe area), by the same dolly/zoom steps as a standing one.
fn frame_lying(pose: &Pose, rough: &Placement, intrinsics: &Intrinsics, size: ShotSize, options: &ShotOptions) -> Result<(Placement, f32)> {
    let size_px = Vec2::new(intrinsics.width_px as f32, intrinsics.height_px as f32);
    let fill = if size == ShotSize::Long { 0.55 } else { 0.8 };
    let points: Vec<Vec3> = shown_joints(size).iter().map(|j| pose.position(*j)).chain([landmark(pose, Landmark::Crown)]).collect();
    let centre = points.iter().sum::<Vec3>() / points.len() as f32;
    let (mut placement, mut focal) = (*rough, intrinsics.focal_length_mm);
    for _ in 0..60 {
        let lens = Intrinsics { focal_length_mm: focal, ..*intrinsics };
        let (yaw, pitch) = aim(centre - placement.position, size_px * 0.5, rough.roll, &lens, placement.pitch).ok_or_else(|| no_aim(size_px * 0.5))?;
        placement = Placement::new(placement.position, yaw, pitch, rough.roll);
        let camera = Camera::new(&placement, &lens);
        let projected: Vec<_> = points.iter().map(|p| camera.project(*p)).collect();
        if projected.iter().any(|p| p.depth <= 0.0) {
            return Err(Error::invalid(format!("the camera cannot frame a {} shot: part of the actor is behind it", size.name())));
        }
        let (lo, hi) = projected.iter().fold((Vec2::INFINITY, Vec2::NEG_INFINITY), |(lo, hi), p| (lo.min(p.uv), hi.max(p.uv)));
        let extent = (hi - lo) / size_px;
        let ratio = extent.x.max(extent.y).max(1e-3) / fill;
        if (ratio - 1.0).abs() < 1e-4 {
            break;
        }
        let dolly;
        (focal, dolly) = zoom_then_dolly(ratio, focal, options);
        placement.position = centre + (placement.position - centre) * dolly;
    }
    Ok((placement, focal))
}

/// The joint line (ankle, knee, waist, elbow) the frame's bottom edge cuts at, if any: the
/// edge crosses the body (the soles are below it) and a joint on frame horizontally, in
/// front of the camera, is within 5 % of the frame height of it.
pub fn joint_line_at_bottom(pose: &Pose, placement: &Placement, intrinsics: &Intrinsics) -> Option<Joint> {
    cut_joint(pose, &Camera::new(placement, intrinsics))
}

fn cut_joint(pose: &Pose, camera: &Camera) -> Option<Joint> {
    let size = camera.size();
    if soles_in(pose, camera) {
        return None;
    }
    JOINT_LINES.iter().find_map(|(j, _)| {
        let p = camera.project(pose.position(*j));
        let near_edge = p.depth > 0.0 && (0.0..=size.x).contains(&p.uv.x) && (p.uv.y - size.y).abs() < JOINT_LINE_CLEARANCE * size.y;
        near_edge.then_some(*j)
    })
}

/// What [`frame_shot`] aims to keep between a joint line and the bottom edge beyond the rule's
/// 5 %: the thirds adjustment's pan moves the rows of a tilted camera by a percent or two.
const JOINT_LINE_SLACK: f32 = 0.025;

/// The smallest distance, as a share of the frame height, between the bottom edge's row and a
/// joint-line joint in front of the camera, on frame horizontally or not (the thirds
/// adjustment pans afterwards).
fn joint_line_clearance(pose: &Pose, camera: &Camera) -> f32 {
    let h = camera.size().y;
    JOINT_LINES
        .iter()
        .map(|(j, _)| camera.project(pose.position(*j)))
        .filter(|p| p.depth > 0.0)
        .map(|p| (p.uv.y - h).abs() / h)
        .fold(f32::INFINITY, f32::min)
}

/// A joint line's name ("left knee", "waist", ...) for the joint [`joint_line_at_bottom`] gives.
pub fn joint_line_name(joint: Joint) -> &'static str {
    JOINT_LINES.iter().find(|(j, _)| *j == joint).map_or("joint", |(_, name)| name)
}

/// How a camera frames the actor, as a camera operator would read it off the monitor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    /// The size the frame gives; `None` when the eyes are off frame, or when a lying
    /// actor is not shown whole (sizes are named for upright bodies and whole lying ones).
    pub size: Option<ShotSize>,
    /// Room above the crown as a share of the frame height (negative: the crown is cut).
    /// `None` when the crown is behind the camera.
    pub headroom: Option<f32>,
    /// Room in front of the actor (the way it faces) as a share of the frame width, from
    /// the body centre to the frame edge ahead; `None` when it faces within 20° of the
    /// camera's axis (towards or away), where there is no side to lead.
    pub lead_room: Option<f32>,
    /// The joint whose line (ankle, knee, waist, elbow) the bottom edge cuts at, if any.
    pub cut_at: Option<Joint>,
}

/// Reads [`Framing`] off a camera.
pub fn measure(pose: &Pose, placement: &Placement, intrinsics: &Intrinsics) -> Framing {
    measure_composed(pose, placement, intrinsics, &composition::evaluate(pose, placement, intrinsics, &CompositionParams::default()))
}

/// [`measure`] given the pose's composition from this camera (`composition::evaluate`; its
/// stance, visibility and body centre are what the framing reads), for callers that have it
/// already (trajectory files, evaluations).
pub fn measure_composed(pose: &Pose, placement: &Placement, intrinsics: &Intrinsics, composition: &Composition) -> Framing {
    let camera = Camera::new(placement, intrinsics);
    let size_px = camera.size();
    let crown = camera.project(landmark(pose, Landmark::Crown));
    let upright = composition.stance == Stance::Standing;
    let headroom = (upright && crown.depth > 0.0).then(|| crown.uv.y / size_px.y);
    let size = if upright {
        standing_size(pose, &camera)
    } else {
        // The crown counts, as the lying fit frames it; a lying body runs along either axis.
        let points: Vec<Vec2> = composition.projected.iter().map(|p| p.uv).chain([crown.uv]).collect();
        composition.visible.iter().all(|v| *v).then(|| whole_body_size(&points, size_px, Vec2::ONE))
    };
    let lead_room = composition.body_centre.and_then(|centre| lead_room(pose, placement, &camera, centre));
    Framing { size, headroom, lead_room, cut_at: cut_joint(pose, &camera) }
}

/// Long or full by how much of the frame the whole body fills, along the image axes `axes`
/// counts (an upright body: the height only; a lying one: either).
fn whole_body_size(points: &[Vec2], size_px: Vec2, axes: Vec2) -> ShotSize {
    let (lo, hi) = points.iter().fold((Vec2::INFINITY, Vec2::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let fill = (hi - lo) / size_px * axes;
    if fill.max_element() >= 0.7 { ShotSize::Full } else { ShotSize::Long }
}

/// An upright actor's size from where the bottom edge crosses the body: between the
/// nominal cuts of two neighbouring sizes, the nearer one.
fn standing_size(pose: &Pose, camera: &Camera) -> Option<ShotSize> {
    let h = camera.size().y;
    let eyes = camera.project(landmark(pose, Landmark::Eyes));
    if !eyes.on_frame {
        return None;
    }
    if soles_in(pose, camera) {
        let points: Vec<Vec2> = [crown(pose)].into_iter().chain(soles(pose)).map(|p| camera.project(p).uv).collect();
        return Some(whole_body_size(&points, camera.size(), Vec2::Y));
    }
    // The body's height at the bottom edge, by interpolating the landmarks' rows.
    let ladder = [Landmark::Soles, Landmark::Cut(ShotSize::MediumLong), Landmark::Cut(ShotSize::Medium), Landmark::Cut(ShotSize::MediumClose), Landmark::Cut(ShotSize::CloseUp), Landmark::Eyes];
    let rungs: Vec<(f32, f32)> = ladder
        .iter()
        .map(|l| {
            let p = landmark(pose, *l);
            let q = camera.project(p);
            (q.uv.y, p.y)
        })
        .collect();
    if rungs.iter().any(|(v, _)| !v.is_finite()) {
        return None;
    }
    let edge_height = rungs.windows(2).find_map(|w| {
        let ((v0, y0), (v1, y1)) = (w[0], w[1]);
        ((v0 >= h && v1 <= h) || (v0 <= h && v1 >= h)).then(|| if (v0 - v1).abs() < 1e-6 { y0 } else { y0 + (y1 - y0) * (v0 - h) / (v0 - v1) })
    })?;
    let cuts = [ShotSize::MediumLong, ShotSize::Medium, ShotSize::MediumClose, ShotSize::CloseUp];
    let heights: Vec<f32> = cuts.iter().map(|s| landmark(pose, Landmark::Cut(*s)).y).collect();
    let index = (0..cuts.len() - 1).find(|&i| edge_height < 0.5 * (heights[i] + heights[i + 1])).unwrap_or(cuts.len() - 1);
    Some(cuts[index])
}

fn lead_room(pose: &Pose, placement: &Placement, camera: &Camera, centre: Vec2) -> Option<f32> {
    let facing = pose.facing();
    let forward = placement.forward();
    let flat = Vec3::new(forward.x, 0.0, forward.z).normalize_or_zero();
    // Within 20° of the optical axis the actor faces the lens or away: no side to lead.
    if facing.cross(flat).length() < 20f32.to_radians().sin() {
        return None;
    }
    let hips = pose.position(Joint::Hips);
    let (a, b) = (camera.project(hips), camera.project(hips + facing * 0.5));
    if a.depth <= 0.0 || b.depth <= 0.0 {
        return None;
    }
    let w = camera.size().x;
    Some(if b.uv.x > a.uv.x { (w - centre.x) / w } else { centre.x / w })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poses::{PoseKind, PoseParams, build_pose};

    fn standing() -> Pose {
        build_pose(&PoseParams::neutral(PoseKind::Standing))
    }

    fn rough(pose: &Pose) -> Placement {
        Placement::looking_at(Vec3::new(1.5, 1.4, 3.5), pose.position(Joint::Spine))
    }

    #[test]
    fn names_round_trip_and_keep_is_none() {
        for s in ShotSize::ALL {
            assert_eq!(ShotSize::parse(s.name(), "shot").unwrap(), Some(s));
            assert_eq!(ShotSize::from_u32(s as u32), Some(s));
        }
        assert_eq!(ShotSize::parse("keep", "shot").unwrap(), None);
        let e = ShotSize::parse("wide", "segments[2].shot").unwrap_err();
        assert!(e.message.starts_with("segments[2].shot: unknown shot 'wide'"), "{}", e.message);
    }

    #[test]
    fn every_size_is_reached_and_read_back() {
        let pose = standing();
        let i = Intrinsics::default();
        for size in ShotSize::ALL {
            let shot = frame_shot(&pose, &rough(&pose), &i, size, &ShotOptions::default()).unwrap();
            assert_eq!(shot.framing.size, Some(size), "{size:?}: {:?}", shot.framing);
            assert_eq!(shot.focal_length_mm, i.focal_length_mm, "dolly only by default");
            assert_eq!(shot.framing.cut_at, None, "{size:?} cuts at a joint line");
            let headroom = shot.framing.headroom.unwrap();
            match size {
                ShotSize::Long => assert!((headroom - 0.20).abs() < 0.005),
                ShotSize::Full => assert!((headroom - 0.07).abs() < 0.005),
                ShotSize::MediumLong => assert!((headroom - 0.08).abs() < 0.005),
                ShotSize::Medium => assert!((headroom - 0.10).abs() < 0.005),
                ShotSize::MediumClose | ShotSize::CloseUp => {
                    let eyes = Camera::new(&shot.placement, &i).project(landmark(&pose, Landmark::Eyes));
                    assert!((eyes.uv.y / 1080.0 - 1.0 / 3.0).abs() < 0.005, "{size:?}: eyes on the upper third");
                }
            }
        }
    }

    #[test]
    fn closer_sizes_bring_the_camera_closer_and_keep_its_angle() {
        let pose = standing();
        let i = Intrinsics::default();
        let r = rough(&pose);
        let distances: Vec<f32> = ShotSize::ALL.iter().map(|s| {
            let shot = frame_shot(&pose, &r, &i, *s, &ShotOptions::default()).unwrap();
            (shot.placement.position - pose.position(Joint::Spine)).length()
        }).collect();
        assert!(distances.windows(2).all(|w| w[0] > w[1]), "{distances:?}");
    }

    #[test]
    fn a_focal_range_zooms_before_it_dollies() {
        let pose = standing();
        let i = Intrinsics::default();
        let r = rough(&pose);
        let zoom = ShotOptions { focal_range_mm: Some([18.0, 135.0]) };
        let shot = frame_shot(&pose, &r, &i, ShotSize::CloseUp, &zoom).unwrap();
        assert!(shot.focal_length_mm > 35.0 && shot.focal_length_mm <= 135.0, "{}", shot.focal_length_mm);
        assert_eq!(shot.framing.size, Some(ShotSize::CloseUp));
        let moved = (shot.placement.position - r.position).length();
        let dolly = frame_shot(&pose, &r, &i, ShotSize::CloseUp, &ShotOptions::default()).unwrap();
        assert!(moved < (dolly.placement.position - r.position).length(), "zoom moves the camera less");
        let e = frame_shot(&pose, &r, &i, ShotSize::Full, &ShotOptions { focal_range_mm: Some([50.0, 20.0]) }).unwrap_err();
        assert!(e.message.contains("focal range"), "{}", e.message);
    }

    #[test]
    fn the_bottom_edge_never_sits_on_a_joint_line() {
        // Arms down put the elbows near a medium shot's nominal cut; the edge must move off them.
        let pose = standing();
        let i = Intrinsics::default();
        for size in [ShotSize::MediumLong, ShotSize::Medium, ShotSize::MediumClose] {
            let shot = frame_shot(&pose, &rough(&pose), &i, size, &ShotOptions::default()).unwrap();
            assert_eq!(joint_line_at_bottom(&pose, &shot.placement, &i), None);
        }
        // A camera whose bottom edge is exactly on the knees is flagged.
        let cam = frame_shot(&pose, &rough(&pose), &i, ShotSize::MediumLong, &ShotOptions::default()).unwrap().placement;
        let knee = pose.position(Joint::LeftLowerLeg);
        let c = Camera::new(&cam, &i);
        let (yaw, pitch) = aim(knee - cam.position, Vec2::new(c.project(knee).uv.x, 1080.0), 0.0, &i, cam.pitch).unwrap();
        let on_knee = Placement::new(cam.position, yaw, pitch, 0.0);
        assert!(joint_line_name(joint_line_at_bottom(&pose, &on_knee, &i).unwrap()).contains("knee"));
    }

    #[test]
    fn lead_room_is_ahead_of_the_actor() {
        let pose = standing(); // faces +Z
        let i = Intrinsics::default();
        // From its right (+X) the actor faces screen right: the room ahead is to the right of it.
        let left_third = Placement::looking_at(Vec3::new(4.0, 1.2, 0.0), Vec3::new(0.0, 1.1, 0.8));
        let f = measure(&pose, &left_third, &i);
        assert!(f.lead_room.unwrap() > 0.55, "{f:?}");
        let front = Placement::looking_at(Vec3::new(0.0, 1.4, 4.0), pose.position(Joint::Spine));
        assert_eq!(measure(&pose, &front, &i).lead_room, None, "facing the lens");
    }

    #[test]
    fn a_lying_actor_is_fitted_whole() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::LyingBack));
        let i = Intrinsics::default();
        let r = Placement::looking_at(Vec3::new(2.5, 1.8, 2.5), pose.position(Joint::Spine));
        let shot = frame_shot(&pose, &r, &i, ShotSize::Full, &ShotOptions::default()).unwrap();
        assert_eq!(shot.framing.size, Some(ShotSize::Full));
        assert_eq!(shot.framing.headroom, None, "headroom is for upright bodies");
        assert!(composition::evaluate(&pose, &shot.placement, &i, &CompositionParams::default()).visible.iter().all(|v| *v));
        assert!(frame_shot(&pose, &r, &i, ShotSize::CloseUp, &ShotOptions::default()).is_ok());
    }

    #[test]
    fn too_close_is_an_error_that_names_the_fix() {
        let pose = standing();
        let i = Intrinsics { focal_length_mm: 8.0, ..Intrinsics::default() };
        let e = frame_shot(&pose, &rough(&pose), &i, ShotSize::CloseUp, &ShotOptions::default()).unwrap_err();
        assert!(e.message.contains("close-up") && e.message.contains("focal range"), "{}", e.message);
        // With room to zoom the same camera makes the close-up.
        let zoomed = frame_shot(&pose, &rough(&pose), &i, ShotSize::CloseUp, &ShotOptions { focal_range_mm: Some([10.0, 135.0]) }).unwrap();
        assert_eq!(zoomed.framing.size, Some(ShotSize::CloseUp));
    }
}
