//! Which way is up in a file, and whether its skeleton is a plausible human body. Both are
//! decided from the mapped joints in the rest pose (offsets only, the pose a rig is built in),
//! with the motion as a second opinion for the up axis: BVH says nothing about either, and a
//! +Z-up file (Blender, 3ds Max) read as +Y up comes in lying on its side.

use glam::{Quat, Vec3};

use super::kinematics::Kinematics;
use super::names::Assignment;
use super::parse::Bvh;
use crate::error::{Error, Result};
use crate::skeleton::Joint;

/// The up axis an import assumes: detected, or given by the caller (`cinecam import --up`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UpAxis {
    #[default]
    Auto,
    /// +Y up (BVH's usual convention: MotionBuilder, CMU, Mixamo).
    Y,
    /// +Z up (Blender, 3ds Max).
    Z,
}

impl UpAxis {
    pub fn parse(s: &str) -> Option<UpAxis> {
        match s.to_ascii_lowercase().as_str() {
            "auto" => Some(UpAxis::Auto),
            "y" | "+y" => Some(UpAxis::Y),
            "z" | "+z" => Some(UpAxis::Z),
            _ => None,
        }
    }
}

/// The up axis an import used, and how it was decided.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orientation {
    /// Turns the file's world so its up is +Y.
    pub up: Quat,
    /// The file's up axis: "+Y", "+Z", "-Y", ...
    pub axis: &'static str,
    /// "given", "rest pose", "rest pose and motion", "motion; ..." or "motion".
    pub source: &'static str,
    /// The axis the rest pose stands along, when it is shaped like a body.
    pub rest_axis: Option<&'static str>,
}

impl Orientation {
    /// Whether the rest pose, turned by `up`, stands upright (so its directions can be checked).
    pub fn rest_upright(&self) -> bool {
        self.rest_axis == Some(self.axis)
    }
}

const AXES: [(&str, Vec3); 6] =
    [("+X", Vec3::X), ("-X", Vec3::NEG_X), ("+Y", Vec3::Y), ("-Y", Vec3::NEG_Y), ("+Z", Vec3::Z), ("-Z", Vec3::NEG_Z)];

/// The axis `v` points along most, and its name.
fn dominant(v: Vec3) -> (&'static str, Vec3) {
    AXES.into_iter().max_by(|a, b| a.1.dot(v).total_cmp(&b.1.dot(v))).unwrap_or(AXES[2])
}

/// The axis a clip's mean head-over-feet direction `m` (a mean of unit vectors) stands along,
/// when it does so clearly: consistent over the clip (|m| >= 0.9) and along one axis (its
/// largest component at least twice the others).
fn clear(m: Vec3) -> Option<(&'static str, Vec3)> {
    let mut a = m.abs().to_array();
    a.sort_by(f32::total_cmp);
    (m.length() >= 0.9 && a[2] >= 2.0 * a[1]).then(|| dominant(m))
}

/// The rotation taking `axis` to +Y. A file whose up is -Y turns about its forward (Z) axis.
fn to_y_up(axis: Vec3) -> Quat {
    if axis == Vec3::NEG_Y { Quat::from_rotation_z(std::f32::consts::PI) } else { Quat::from_rotation_arc(axis, Vec3::Y) }
}

/// Head minus the feet's midpoint for the joints solved in `kin`.
fn body_axis(kin: &Kinematics, a: &Assignment) -> Option<Vec3> {
    let at = |j: Joint| a[j.index()].map(|s| kin.positions[s]);
    Some(at(Joint::Head)? - 0.5 * (at(Joint::LeftFoot)? + at(Joint::RightFoot)?))
}

/// Whether the rest pose is shaped like a body (whichever way it is turned): the spine and the legs leave
/// the hips in roughly opposite directions (at least 100° apart) and the head is away from the
/// hips. Rigs whose every offset lies along one bone axis (Maya-style joint orients, as the
/// Bandai set has) are not: their shape lives in the rotation channels only.
fn rest_is_body(kin: &Kinematics, a: &Assignment) -> bool {
    let at = |j: Joint| a[j.index()].map(|s| kin.positions[s]);
    let (Some(hips), Some(head), Some(lf), Some(rf)) = (at(Joint::Hips), at(Joint::Head), at(Joint::LeftFoot), at(Joint::RightFoot)) else {
        return false;
    };
    let (spine, legs) = (head - hips, 0.5 * (lf + rf) - hips);
    let leg = chain_length(kin, a, [Joint::LeftUpperLeg, Joint::LeftLowerLeg, Joint::LeftFoot]).unwrap_or(0.0);
    spine.length() > 0.25 * leg && legs.length() > 0.25 * leg && spine.normalize().dot(legs.normalize()) < (100f32).to_radians().cos()
}

/// Decides the up axis: the direction from the feet to the head in the rest pose when that is
/// shaped like a body, or else the same averaged over the motion.
pub fn orient(bvh: &Bvh, a: &Assignment, option: UpAxis) -> Orientation {
    let targets: Vec<usize> = a.iter().flatten().copied().collect();
    let mut kin = Kinematics::new(bvh, &targets, Quat::IDENTITY);
    kin.rest();
    let rest = body_axis(&kin, a).unwrap_or(Vec3::ZERO);
    let rest_axis = rest_is_body(&kin, a).then(|| dominant(rest));
    let given = |(axis, direction): (&'static str, Vec3)| Orientation { up: to_y_up(direction), axis, source: "given", rest_axis: rest_axis.map(|r| r.0) };
    match option {
        UpAxis::Y => return given(("+Y", Vec3::Y)),
        UpAxis::Z => return given(("+Z", Vec3::Z)),
        UpAxis::Auto => {}
    }
    let step = (bvh.frame_count / 64).max(1);
    let (mut motion, mut frames) = (Vec3::ZERO, 0usize);
    for t in (0..bvh.frame_count).step_by(step) {
        kin.frame(t);
        motion += body_axis(&kin, a).unwrap_or(Vec3::ZERO).normalize_or_zero();
        frames += 1;
    }
    let motion = motion / frames.max(1) as f32;
    let ((axis, direction), source) = match (rest_axis, clear(motion)) {
        // The motion stands clearly along an axis exporters use as up, over the whole clip,
        // where the rest pose points elsewhere: a rig built +Y up animated in a +Z-up world.
        (Some(r), Some(m)) if m.0 != r.0 && matches!(m.0, "+Y" | "+Z") => (m, "motion; the rest pose points elsewhere"),
        (Some(r), m) => (r, if m.is_some_and(|m| m.0 == r.0) { "rest pose and motion" } else { "rest pose" }),
        (None, _) => (dominant(motion), "motion"),
    };
    Orientation { up: to_y_up(direction), axis, source, rest_axis: rest_axis.map(|r| r.0) }
}

/// The length of a three-joint chain (e.g. hip, knee, ankle) in the pose last solved in `kin`.
fn chain_length(kin: &Kinematics, a: &Assignment, joints: [Joint; 3]) -> Option<f32> {
    let p = joints.map(|j| a[j.index()].map(|s| kin.positions[s]));
    Some((p[1]? - p[0]?).length() + (p[2]? - p[1]?).length())
}

/// Refuses a skeleton that is not a plausible human body in its rest pose (turned +Y up by
/// `up`): when the rest pose is shaped like a body, the spine must point up and both legs down
/// (within 50°); always, left and right limbs must match (within 30 %) and the torso and arms
/// must be in human proportion to the legs. A
/// quadruped with human joint names, a prop rig or a mislabelled file fails here with the
/// reason, instead of being imported as a twisted person.
pub fn check_humanoid(bvh: &Bvh, a: &Assignment, orientation: &Orientation) -> Result<()> {
    let targets: Vec<usize> = a.iter().flatten().copied().collect();
    let mut kin = Kinematics::new(bvh, &targets, orientation.up);
    kin.rest();
    let at = |j: Joint| a[j.index()].map(|s| kin.positions[s]);
    use Joint::*;
    let refuse = |why: String| {
        Err(Error::invalid(format!(
            "the skeleton is not a plausible human body in its rest pose: {why}; cinecam imports humanoid rigs only \
             (if the up axis is wrong, pass --up y or --up z)"
        )))
    };
    let (Some(hips), Some(head)) = (at(Hips), at(Head)) else { return Ok(()) };
    let tilt = |v: Vec3| v.normalize_or_zero().dot(Vec3::Y).clamp(-1.0, 1.0).acos().to_degrees();
    // Directions only mean something in a rest pose shaped like a body and standing along the
    // up axis used; lengths always do.
    let shaped = orientation.rest_upright();
    let spine = tilt(head - hips);
    if shaped && spine > 50.0 {
        return refuse(format!("the spine (hips to head) leans {spine:.0}° from up, a standing body's within 50°"));
    }
    let chain = |joints: [Joint; 3]| chain_length(&kin, a, joints);
    for (side, upper, foot) in [("left", LeftUpperLeg, LeftFoot), ("right", RightUpperLeg, RightFoot)] {
        if let (true, Some(u), Some(f)) = (shaped, at(upper), at(foot)) {
            let down = 180.0 - tilt(f - u);
            if down > 50.0 {
                return refuse(format!("the {side} leg (hip to ankle) points {down:.0}° away from down, a standing body's within 50°"));
            }
        }
    }
    let legs = (chain([LeftUpperLeg, LeftLowerLeg, LeftFoot]), chain([RightUpperLeg, RightLowerLeg, RightFoot]));
    let arms = (chain([LeftUpperArm, LeftLowerArm, LeftHand]), chain([RightUpperArm, RightLowerArm, RightHand]));
    for (what, pair) in [("legs", legs), ("arms", arms)] {
        if let (Some(l), Some(r)) = pair {
            let ratio = l.max(r) / l.min(r).max(f32::MIN_POSITIVE);
            if ratio > 1.3 {
                return refuse(format!("the {what} differ in length by {:.0} % (left {l:.3}, right {r:.3} file units)", (ratio - 1.0) * 100.0));
            }
        }
    }
    if let ((Some(ll), Some(rl)), (Some(la), Some(ra))) = (legs, arms) {
        let leg = 0.5 * (ll + rl);
        let torso = (head - hips).length() / leg;
        let arm = 0.5 * (la + ra) / leg;
        if !(0.3..=2.0).contains(&torso) {
            return refuse(format!("the torso (hips to head) is {torso:.2} leg lengths, a human's 0.3 to 2"));
        }
        if !(0.3..=1.5).contains(&arm) {
            return refuse(format!("the arms are {arm:.2} leg lengths, a human's 0.3 to 1.5"));
        }
    }
    Ok(())
}
