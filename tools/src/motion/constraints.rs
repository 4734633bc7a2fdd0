//! Plausibility measures for any motion in the 21-joint skeleton (generated
//! or imported): bone lengths, per-joint angular limits, foot contact and
//! limb–torso interpenetration. Each returns a number so tests and importers
//! choose their own tolerance.

use glam::{Quat, Vec3};

use cinecam::pose::Pose;
use cinecam::skeleton::{JOINT_COUNT, Joint, PARENTS, REST_OFFSETS};

/// Radius of a joint's flesh around its centre at scale 1 (the floor clearance of a lying body).
pub const JOINT_RADIUS: f32 = 0.03;
/// Torso capsule radius (hips–chest–neck) and limb radius at scale 1.
pub const TORSO_RADIUS: f32 = 0.11;
pub const LIMB_RADIUS: f32 = 0.04;
/// Height of the toe joint above the floor for a foot standing flat, at scale 1.
pub const TOE_HEIGHT: f32 = 0.02;

/// An angular limit on a joint's local rotation (relative to its parent).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limit {
    /// The bone (rest direction `bone`) stays within `cone_deg` of `centre`,
    /// and twists about itself by at most `twist_deg`.
    Ball {
        bone: Vec3,
        centre: Vec3,
        cone_deg: f32,
        twist_deg: f32,
    },
    /// Rotation about `axis` within `[min_deg, max_deg]`, off-axis at most `slack_deg`.
    Hinge {
        axis: Vec3,
        min_deg: f32,
        max_deg: f32,
        slack_deg: f32,
    },
}

/// Plausible limits per joint; `None` for the root. Sided vectors are mirrored in x.
pub fn joint_limit(joint: Joint) -> Option<Limit> {
    use Joint::*;
    let side = match joint {
        LeftShoulder | LeftUpperArm | LeftLowerArm | LeftHand | LeftUpperLeg | LeftLowerLeg
        | LeftFoot | LeftToes => -1.0,
        _ => 1.0,
    };
    let ball = |bone: Vec3, centre: Vec3, cone_deg, twist_deg| {
        Some(Limit::Ball {
            bone: bone.normalize(),
            centre: centre.normalize(),
            cone_deg,
            twist_deg,
        })
    };
    let out = |x: f32, y: f32, z: f32| Vec3::new(side * x, y, z);
    match joint {
        Hips => None,
        Spine | Chest => ball(Vec3::Y, Vec3::Y, 45.0, 40.0),
        Neck | Head => ball(Vec3::Y, Vec3::Y, 50.0, 60.0),
        LeftShoulder | RightShoulder => ball(out(1.0, 0.0, 0.0), out(1.0, 0.2, 0.0), 40.0, 30.0),
        LeftUpperArm | RightUpperArm => ball(out(1.0, 0.0, 0.0), out(0.6, 0.0, 1.0), 125.0, 135.0),
        LeftLowerArm | RightLowerArm => Some(Limit::Hinge {
            axis: Vec3::new(0.0, -side, 0.0),
            min_deg: 0.0,
            max_deg: 160.0,
            slack_deg: 2.0,
        }),
        LeftHand | RightHand => ball(out(1.0, 0.0, 0.0), out(1.0, 0.0, 0.0), 70.0, 100.0),
        LeftUpperLeg | RightUpperLeg => ball(-Vec3::Y, Vec3::new(0.0, -0.6, 0.8), 100.0, 70.0),
        LeftLowerLeg | RightLowerLeg => Some(Limit::Hinge {
            axis: Vec3::X,
            min_deg: 0.0,
            max_deg: 160.0,
            slack_deg: 2.0,
        }),
        LeftFoot | RightFoot => ball(
            REST_OFFSETS[LeftToes.index()],
            REST_OFFSETS[LeftToes.index()],
            65.0,
            45.0,
        ),
        LeftToes | RightToes => ball(Vec3::Z, Vec3::Z, 45.0, 20.0),
    }
}

fn twist_about(q: Quat, axis: Vec3) -> (f32, f32) {
    let swing = Quat::from_rotation_arc(axis, (q * axis).normalize());
    let twist = swing.inverse() * q;
    let along = Vec3::new(twist.x, twist.y, twist.z).dot(axis);
    let angle = 2.0 * along.atan2(twist.w);
    let angle =
        (angle + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI;
    (swing.angle_between(Quat::IDENTITY), angle)
}

/// How far (degrees) a local rotation lies outside `limit`; 0 inside.
pub fn limit_excess(limit: &Limit, local: Quat) -> f32 {
    match *limit {
        Limit::Ball {
            bone,
            centre,
            cone_deg,
            twist_deg,
        } => {
            let dir = (local * bone).normalize();
            let cone = dir.dot(centre).clamp(-1.0, 1.0).acos().to_degrees() - cone_deg;
            let (_, twist) = twist_about(local, bone);
            cone.max(twist.to_degrees().abs() - twist_deg).max(0.0)
        }
        Limit::Hinge {
            axis,
            min_deg,
            max_deg,
            slack_deg,
        } => {
            // The hinge angle is the twist about the axis; anything else is off-axis swing.
            let (off, angle) = twist_about(local, axis);
            let a = angle.to_degrees();
            (min_deg - a)
                .max(a - max_deg)
                .max(off.to_degrees() - slack_deg)
                .max(0.0)
        }
    }
}

/// Local (parent-relative) rotation of every joint of a pose.
pub fn local_rotations(pose: &Pose) -> [Quat; JOINT_COUNT] {
    let world: [Quat; JOINT_COUNT] = std::array::from_fn(|j| pose.joints[j].rotation());
    std::array::from_fn(|j| match PARENTS[j] {
        Some(p) => world[p].inverse() * world[j],
        None => world[j],
    })
}

/// The joint furthest outside its limit and by how many degrees.
pub fn worst_limit(pose: &Pose) -> (Joint, f32) {
    let local = local_rotations(pose);
    Joint::ALL
        .iter()
        .filter_map(|&j| joint_limit(j).map(|l| (j, limit_excess(&l, local[j.index()]))))
        .fold((Joint::Hips, 0.0), |a, b| if b.1 > a.1 { b } else { a })
}

/// Largest change of any bone's length from the first frame, metres.
pub fn bone_length_drift(frames: &[Pose]) -> f32 {
    let lengths = |p: &Pose| -> [f32; JOINT_COUNT] {
        std::array::from_fn(|j| {
            PARENTS[j].map_or(0.0, |q| {
                (p.joints[j].position - p.joints[q].position).length()
            })
        })
    };
    let Some(first) = frames.first().map(lengths) else {
        return 0.0;
    };
    frames
        .iter()
        .flat_map(|p| {
            lengths(p)
                .into_iter()
                .zip(first)
                .map(|(a, b)| (a - b).abs())
        })
        .fold(0.0, f32::max)
}

fn segment_distance(p1: Vec3, q1: Vec3, p2: Vec3, q2: Vec3) -> f32 {
    // Closest points of two segments (Ericson, Real-Time Collision Detection §5.1.9).
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.dot(d1), d2.dot(d2), d2.dot(r));
    let (s, t) = if a <= 1e-9 && e <= 1e-9 {
        (0.0, 0.0)
    } else if a <= 1e-9 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(r);
        if e <= 1e-9 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            let mut s = if denom > 1e-9 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p1 + d1 * s) - (p2 + d2 * t)).length()
}

/// Deepest overlap (metres) of a forearm, hand, shin or knee with the torso
/// capsule (hips–chest–neck), for an actor of body scale `scale`.
pub fn torso_overlap(pose: &Pose, scale: f32) -> f32 {
    use Joint::*;
    let at = |j: Joint| pose.position(j);
    let torso = [(at(Hips), at(Chest)), (at(Chest), at(Neck))];
    let limbs = [
        (at(LeftLowerArm), at(LeftHand)),
        (at(RightLowerArm), at(RightHand)),
        (at(LeftLowerLeg), at(LeftFoot)),
        (at(RightLowerLeg), at(RightFoot)),
    ];
    let reach = (TORSO_RADIUS + LIMB_RADIUS) * scale;
    let mut worst = 0.0f32;
    for (a, b) in torso {
        for (c, d) in limbs {
            worst = worst.max(reach - segment_distance(a, b, c, d));
        }
    }
    worst
}

/// Lowest point of a foot above the floor, as a flat foot's toe joint would stand.
fn foot_sole(pose: &Pose, side: usize, scale: f32) -> f32 {
    let (ankle, toes) = if side == 0 {
        (Joint::LeftFoot, Joint::LeftToes)
    } else {
        (Joint::RightFoot, Joint::RightToes)
    };
    pose.position(ankle).y.min(pose.position(toes).y) - TOE_HEIGHT * scale
}

/// For planted feet: the largest drift of the ankle from where it was planted
/// (metres) and the largest distance of the sole from the floor (metres).
pub fn planted_foot_error(frames: &[Pose], contacts: &[[bool; 2]], scale: f32) -> (f32, f32) {
    let ankles = [Joint::LeftFoot, Joint::RightFoot];
    let (mut drift, mut height) = (0.0f32, 0.0f32);
    for side in 0..2 {
        let mut anchor: Option<Vec3> = None;
        for (pose, c) in frames.iter().zip(contacts) {
            if !c[side] {
                anchor = None;
                continue;
            }
            let p = pose.position(ankles[side]);
            let a = *anchor.get_or_insert(p);
            drift = drift.max((p - a).length());
            height = height.max(foot_sole(pose, side, scale).abs());
        }
    }
    (drift, height)
}

/// Height of the lowest joint centre (negative when below the floor).
pub fn lowest_joint(pose: &Pose) -> f32 {
    pose.positions()
        .iter()
        .map(|p| p.y)
        .fold(f32::INFINITY, f32::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cinecam::poses::{PoseKind, PoseParams, build_pose};

    #[test]
    fn the_neutral_pose_is_within_limits_and_a_bent_back_knee_is_not() {
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        assert!(worst_limit(&pose).1 < 1e-3, "{:?}", worst_limit(&pose));
        let knee = joint_limit(Joint::LeftLowerLeg).unwrap();
        assert!(limit_excess(&knee, Quat::from_rotation_x(-0.5)) > 20.0);
        assert!(limit_excess(&knee, Quat::from_rotation_x(1.5)) < 1e-3);
        let elbow = joint_limit(Joint::LeftLowerArm).unwrap();
        assert!(
            limit_excess(&elbow, Quat::from_rotation_y(1.0)) < 1e-3,
            "left elbow bends with +Y"
        );
        assert!(limit_excess(&elbow, Quat::from_rotation_y(-1.0)) > 50.0);
    }

    #[test]
    fn segment_distance_handles_crossing_and_parallel_segments() {
        let d = segment_distance(
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(0.5, 1.0, -1.0),
            Vec3::new(0.5, 1.0, 1.0),
        );
        assert!((d - 1.0).abs() < 1e-6);
        let d = segment_distance(
            Vec3::ZERO,
            Vec3::X,
            Vec3::new(0.0, 0.5, 0.0),
            Vec3::new(1.0, 0.5, 0.0),
        );
        assert!((d - 0.5).abs() < 1e-6);
    }
}

/// Tolerances the action library is held to (metres, degrees); tools/tests/motion_constraints.rs
/// and `cinecam eval motion` use the same numbers.
pub mod tolerance {
    pub const BONE_DRIFT_M: f32 = 1e-3;
    pub const LIMIT_EXCESS_DEG: f32 = 1.0;
    pub const FOOT_DRIFT_M: f32 = 0.005;
    pub const FOOT_HEIGHT_M: f32 = 0.02;
    pub const TORSO_OVERLAP_M: f32 = 0.02;
    pub const BELOW_FLOOR_M: f32 = 0.01;
}

/// The worst value of every constraint over one clip.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClipReport {
    pub bone_drift_m: f32,
    pub limit_excess_deg: f32,
    pub limit_joint: Option<Joint>,
    pub foot_drift_m: f32,
    pub foot_height_m: f32,
    pub torso_overlap_m: f32,
    pub below_floor_m: f32,
    /// Frames of a family that always stands with neither foot planted.
    pub unsupported_frames: usize,
}

impl ClipReport {
    pub fn measure(clip: &crate::motion::Clip) -> ClipReport {
        let scale = clip.body.scale;
        let mut r = ClipReport { bone_drift_m: bone_length_drift(&clip.frames), ..ClipReport::default() };
        for (pose, c) in clip.frames.iter().zip(&clip.contacts) {
            let (j, e) = worst_limit(pose);
            if e > r.limit_excess_deg {
                r.limit_excess_deg = e;
                r.limit_joint = Some(j);
            }
            r.torso_overlap_m = r.torso_overlap_m.max(torso_overlap(pose, scale));
            r.below_floor_m = r.below_floor_m.max(-lowest_joint(pose));
            if clip.family.always_supported() && !c[0] && !c[1] {
                r.unsupported_frames += 1;
            }
        }
        (r.foot_drift_m, r.foot_height_m) = planted_foot_error(&clip.frames, &clip.contacts, scale);
        r
    }

    pub fn within_tolerance(&self) -> bool {
        use tolerance::*;
        self.bone_drift_m <= BONE_DRIFT_M
            && self.limit_excess_deg <= LIMIT_EXCESS_DEG
            && self.foot_drift_m <= FOOT_DRIFT_M
            && self.foot_height_m <= FOOT_HEIGHT_M
            && self.torso_overlap_m <= TORSO_OVERLAP_M
            && self.below_floor_m <= BELOW_FLOOR_M
            && self.unsupported_frames == 0
    }

    /// The elementwise worst of two reports.
    pub fn worst(self, o: ClipReport) -> ClipReport {
        ClipReport {
            bone_drift_m: self.bone_drift_m.max(o.bone_drift_m),
            limit_excess_deg: self.limit_excess_deg.max(o.limit_excess_deg),
            limit_joint: if o.limit_excess_deg > self.limit_excess_deg { o.limit_joint } else { self.limit_joint },
            foot_drift_m: self.foot_drift_m.max(o.foot_drift_m),
            foot_height_m: self.foot_height_m.max(o.foot_height_m),
            torso_overlap_m: self.torso_overlap_m.max(o.torso_overlap_m),
            below_floor_m: self.below_floor_m.max(o.below_floor_m),
            unsupported_frames: self.unsupported_frames + o.unsupported_frames,
        }
    }
}

/// The clip parameters of the 1,000-clip check: every family in turn, random seeds and E.
pub fn check_set(clips: usize, frames: usize, seed: u64) -> Vec<crate::motion::ClipParams> {
    let mut rng = cinecam::rng::Rng::new(seed);
    let families = crate::motion::ActionFamily::ALL;
    (0..clips)
        .map(|i| crate::motion::ClipParams { family: families[i % families.len()], frames, emotion: rng.range(-1.2, 1.2).exp(), seed: rng.next_u64() })
        .collect()
}
