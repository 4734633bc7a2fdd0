//! The body the library animates: randomised proportions, forward kinematics
//! with per-bone lengths, and two-bone IK so hands and feet can be placed
//! exactly (planted feet cannot slide, elbows and knees only bend one way).

use glam::{EulerRot, Mat3, Quat, Vec3};

use cinecam::rng::Rng;
use cinecam::skeleton::{JOINT_COUNT, Joint, PARENTS, REST_OFFSETS};

/// Side index and lateral sign: left is −X in the skeleton's rest pose.
pub(crate) const SIDES: [(usize, f32); 2] = [(0, -1.0), (1, 1.0)];

/// Joint chains per side: (root of limb, middle, end).
const ARMS: [(Joint, Joint, Joint, Joint); 2] = [
    (
        Joint::LeftShoulder,
        Joint::LeftUpperArm,
        Joint::LeftLowerArm,
        Joint::LeftHand,
    ),
    (
        Joint::RightShoulder,
        Joint::RightUpperArm,
        Joint::RightLowerArm,
        Joint::RightHand,
    ),
];
const LEGS: [(Joint, Joint, Joint, Joint); 2] = [
    (
        Joint::LeftUpperLeg,
        Joint::LeftLowerLeg,
        Joint::LeftFoot,
        Joint::LeftToes,
    ),
    (
        Joint::RightUpperLeg,
        Joint::RightLowerLeg,
        Joint::RightFoot,
        Joint::RightToes,
    ),
];

/// Joint rotation from Unity-style euler degrees (`Ry·Rx·Rz`).
pub(crate) fn euler(yaw: f32, pitch: f32, roll: f32) -> Quat {
    Quat::from_euler(
        EulerRot::YXZ,
        yaw.to_radians(),
        pitch.to_radians(),
        roll.to_radians(),
    )
}

/// Bone offsets of one actor. The skeleton's own FK only scales uniformly;
/// limbs, torso and shoulder width vary independently here.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub offsets: [Vec3; JOINT_COUNT],
    pub scale: f32,
}

impl Body {
    pub fn standard() -> Body {
        Body {
            offsets: REST_OFFSETS,
            scale: 1.0,
        }
    }

    /// Random proportions: overall size 0.9–1.1 and ±6 % on arms, legs, torso and width.
    pub fn random(rng: &mut Rng) -> Body {
        let scale = rng.range(0.9, 1.1);
        let arm = rng.range(0.94, 1.06);
        let leg = rng.range(0.94, 1.06);
        let torso = rng.range(0.95, 1.05);
        let width = rng.range(0.92, 1.08);
        let mut offsets = REST_OFFSETS;
        for (j, o) in offsets.iter_mut().enumerate() {
            use Joint::*;
            let f = match Joint::ALL[j] {
                Spine | Chest | Neck | Head => Vec3::splat(torso),
                LeftShoulder | RightShoulder => Vec3::new(width, torso, 1.0),
                LeftUpperArm | RightUpperArm => Vec3::splat(width),
                LeftLowerArm | RightLowerArm | LeftHand | RightHand => Vec3::splat(arm),
                LeftUpperLeg | RightUpperLeg => Vec3::new(width, 1.0, 1.0),
                LeftLowerLeg | RightLowerLeg | LeftFoot | RightFoot | LeftToes | RightToes => {
                    Vec3::splat(leg)
                }
                Hips => Vec3::ONE,
            };
            *o *= f * scale;
        }
        Body { offsets, scale }
    }

    fn len(&self, j: Joint) -> f32 {
        self.offsets[j.index()].length()
    }

    pub fn arm_reach(&self) -> f32 {
        self.len(Joint::LeftLowerArm) + self.len(Joint::LeftHand)
    }

    pub fn leg_reach(&self) -> f32 {
        self.len(Joint::LeftLowerLeg) + self.len(Joint::LeftFoot)
    }

    /// Ankle height above the floor with the foot flat (toe joint 2 cm up).
    pub fn ankle_height(&self) -> f32 {
        -self.offsets[Joint::LeftToes.index()].y + 0.02 * self.scale
    }

    /// Hips height when standing with straight legs on a flat foot.
    pub fn standing_hips(&self) -> f32 {
        self.ankle_height() + self.leg_reach() - self.offsets[Joint::LeftUpperLeg.index()].y
    }

    /// World positions and rotations from the root placement and local rotations.
    pub fn fk(
        &self,
        root: Vec3,
        root_rot: Quat,
        local: &[Quat; JOINT_COUNT],
    ) -> ([Vec3; JOINT_COUNT], [Quat; JOINT_COUNT]) {
        let mut p = [Vec3::ZERO; JOINT_COUNT];
        let mut r = [Quat::IDENTITY; JOINT_COUNT];
        p[0] = root;
        r[0] = root_rot * local[0];
        for j in 1..JOINT_COUNT {
            let parent = PARENTS[j].unwrap_or(0);
            p[j] = p[parent] + r[parent] * self.offsets[j];
            r[j] = r[parent] * local[j];
        }
        (p, r)
    }
}

/// A hand goal in the chest frame centred on that side's shoulder; `x` is
/// outward-positive (mirrored per side), `pole` is where the elbow points.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hand {
    pub pos: Vec3,
    pub pole: Vec3,
    /// Wrist flex and twist, degrees.
    pub wrist: [f32; 2],
}

impl Hand {
    pub fn new(pos: Vec3, pole: Vec3) -> Hand {
        Hand {
            pos,
            pole,
            wrist: [0.0, 0.0],
        }
    }

    /// Blends two goals; the hand swings round the shoulder (length and
    /// direction blended apart, bulging outward-forward between opposite
    /// directions) instead of cutting through it.
    pub fn lerp(self, o: Hand, w: f32) -> Hand {
        let (la, lb) = (self.pos.length(), o.pos.length());
        let pos = if la > 1e-4 && lb > 1e-4 {
            let (a, b) = (self.pos / la, o.pos / lb);
            let opposed = (1.0 - a.dot(b)) * 0.5;
            let bulge = Vec3::new(0.7, 0.0, 0.7) * (4.0 * w * (1.0 - w) * opposed);
            (a * (1.0 - w) + b * w + bulge).normalize_or_zero() * lerp(la, lb, w)
        } else {
            self.pos.lerp(o.pos, w)
        };
        Hand {
            pos,
            pole: self.pole.lerp(o.pole, w),
            wrist: [
                lerp(self.wrist[0], o.wrist[0], w),
                lerp(self.wrist[1], o.wrist[1], w),
            ],
        }
    }
}

/// A foot goal in world space: ankle position, heading and toe-down pitch.
/// `pole` (pelvis frame) is where the knee points.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Foot {
    pub pos: Vec3,
    pub yaw: f32,
    pub pitch: f32,
    pub planted: bool,
    pub pole: Vec3,
    /// 0: the foot takes `yaw`/`pitch` in the world (standing); 1: it hangs
    /// relaxed from the shin, slightly pointed (lying, falling).
    pub relax: f32,
}

/// Ankle plantar flexion of a relaxed foot, degrees.
const RELAXED_ANKLE: f32 = 35.0;

/// Everything that decides one frame, in the terms families think in.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Posture {
    /// Hips position in the world; lowered automatically when the feet are out of reach.
    pub root: Vec3,
    pub heading: f32,
    /// Pelvis pitch (forward +), yaw and roll on top of the heading.
    pub pelvis: [f32; 3],
    /// Spine lean (forward +), twist and side bend, split over Spine and Chest.
    pub spine: [f32; 3],
    /// Head pitch (down +), yaw and roll, split over Neck and Head.
    pub head: [f32; 3],
    /// Clavicle raise per side, degrees.
    pub shrug: [f32; 2],
    pub hands: [Hand; 2],
    pub feet: [Foot; 2],
}

pub(crate) fn lerp(a: f32, b: f32, w: f32) -> f32 {
    a + (b - a) * w
}

/// Rotation taking the orthonormal pair (a0, b0) onto (a1, b1).
fn frame_rotation(a0: Vec3, b0: Vec3, a1: Vec3, b1: Vec3) -> Quat {
    let src = Mat3::from_cols(a0, b0, a0.cross(b0));
    let dst = Mat3::from_cols(a1, b1, a1.cross(b1));
    Quat::from_mat3(&(dst * src.transpose())).normalize()
}

fn any_perpendicular(v: Vec3) -> Vec3 {
    v.any_orthonormal_vector()
}

/// Two-bone IK: world rotation of the upper bone and the hinge angle (radians).
/// `rest_dir` is the upper bone's rest direction and `bend_dir` the local
/// direction the lower bone swings to as the hinge bends.
fn two_bone(
    root: Vec3,
    target: Vec3,
    (l1, l2): (f32, f32),
    pole: Vec3,
    (rest_dir, bend_dir): (Vec3, Vec3),
) -> (Quat, f32) {
    let d = target - root;
    let dist = d.length().clamp((l1 - l2).abs() + 1e-3, l1 + l2 - 1e-4);
    let dir = if d.length() > 1e-6 {
        d / d.length()
    } else {
        -pole.normalize_or_zero()
    };
    let mut side = pole - dir * pole.dot(dir);
    if side.length_squared() < 1e-8 {
        side = any_perpendicular(dir);
    }
    let side = side.normalize();
    let a = (l1 * l1 - l2 * l2 + dist * dist) / (2.0 * dist);
    let h = (l1 * l1 - a * a).max(0.0).sqrt();
    let mid = root + dir * a + side * h;
    let upper = (mid - root).normalize();
    let lower = (root + dir * dist - mid).normalize();
    let mut bend = lower - upper * lower.dot(upper);
    if bend.length_squared() < 1e-8 {
        bend = -(side - upper * side.dot(upper));
    }
    let bend = bend.normalize_or_zero();
    let bend = if bend == Vec3::ZERO {
        any_perpendicular(upper)
    } else {
        bend
    };
    let angle = upper.dot(lower).clamp(-1.0, 1.0).acos();
    (frame_rotation(rest_dir, bend_dir, upper, bend), angle)
}

/// Solves a posture into world joint positions and rotations.
pub(crate) fn solve(body: &Body, p: &Posture) -> ([Vec3; JOINT_COUNT], [Quat; JOINT_COUNT]) {
    let mut local = [Quat::IDENTITY; JOINT_COUNT];
    let root_rot = euler(p.heading + p.pelvis[1], p.pelvis[0], p.pelvis[2]);
    let half = |v: f32| v * 0.5;
    local[Joint::Spine.index()] = euler(half(p.spine[1]), half(p.spine[0]), half(p.spine[2]));
    local[Joint::Chest.index()] = local[Joint::Spine.index()];
    local[Joint::Neck.index()] = euler(p.head[1] * 0.4, p.head[0] * 0.4, p.head[2] * 0.4);
    local[Joint::Head.index()] = euler(p.head[1] * 0.6, p.head[0] * 0.6, p.head[2] * 0.6);
    for (s, sx) in SIDES {
        local[ARMS[s].0.index()] = euler(0.0, 0.0, -sx * p.shrug[s]);
    }
    let mut root = p.root;
    let (pos, rot) = body.fk(root, root_rot, &local);
    let (thigh, shin) = (body.len(Joint::LeftLowerLeg), body.len(Joint::LeftFoot));
    // Lower the hips until every foot goal is within reach of its hip.
    let reach = (thigh + shin) * 0.999;
    let mut drop = 0.0f32;
    for (s, _) in SIDES {
        let hip = pos[LEGS[s].0.index()];
        let d = p.feet[s].pos - hip;
        let horizontal = Vec3::new(d.x, 0.0, d.z).length().min(reach);
        let vertical = (reach * reach - horizontal * horizontal).sqrt();
        drop = drop.max(-d.y - vertical);
    }
    root.y -= drop.max(0.0);
    let shift = Vec3::Y * drop.max(0.0);
    for (s, _) in SIDES {
        let (hip_j, knee_j, ankle_j, _) = LEGS[s];
        let f = &p.feet[s];
        let pole = rot[0] * f.pole;
        let (upper, bend) = two_bone(
            pos[hip_j.index()] - shift,
            f.pos,
            (thigh, shin),
            pole,
            (-Vec3::Y, -Vec3::Z),
        );
        local[hip_j.index()] = rot[0].inverse() * upper;
        local[knee_j.index()] = Quat::from_rotation_x(bend);
        let shin_rot = upper * local[knee_j.index()];
        let placed = shin_rot.inverse() * euler(f.yaw, f.pitch, 0.0);
        local[ankle_j.index()] = placed.slerp(
            Quat::from_rotation_x(RELAXED_ANKLE.to_radians()),
            f.relax.clamp(0.0, 1.0),
        );
    }
    let (upper_len, fore_len) = (body.len(Joint::LeftLowerArm), body.len(Joint::LeftHand));
    for (s, sx) in SIDES {
        let (clav, shoulder_j, elbow_j, hand_j) = ARMS[s];
        let h = &p.hands[s];
        let chest = rot[Joint::Chest.index()];
        let mirror = Vec3::new(sx, 1.0, 1.0);
        let shoulder = pos[shoulder_j.index()] - shift;
        let target = shoulder + chest * (h.pos * mirror);
        let pole = chest * (h.pole * mirror);
        let (upper, bend) = two_bone(
            shoulder,
            target,
            (upper_len, fore_len),
            pole,
            (Vec3::X * sx, Vec3::Z),
        );
        let parent = rot[Joint::Chest.index()] * local[clav.index()];
        local[shoulder_j.index()] = parent.inverse() * upper;
        local[elbow_j.index()] = Quat::from_rotation_y(-sx * bend);
        // Twist about the forearm's axis, then flex the palm.
        local[hand_j.index()] = Quat::from_rotation_x(sx * h.wrist[1].to_radians())
            * Quat::from_rotation_z(sx * h.wrist[0].to_radians());
    }
    body.fk(root, root_rot, &local)
}
