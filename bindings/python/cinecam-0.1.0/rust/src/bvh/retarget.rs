//! From the world placement of the file's joints to cinecam's 21 joints:
//! pick the mapped joints, re-express their rotations relative to a T-pose,
//! synthesise the joints the file lacks, and keep bone lengths constant.

use glam::{Mat3, Quat, Vec3};

use super::kinematics::{Kinematics, detect_unit, mirror_point, mirror_rotation};
use super::names::Assignment;
use super::parse::Bvh;
use crate::pose::Pose;
use crate::skeleton::{JOINT_COUNT, Joint, PARENTS, REST_OFFSETS, forward_kinematics};

/// World positions (metres) and rotations of the 21 joints before the bone
/// lengths are made rigid; what hygiene and resampling work on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldPose {
    pub positions: [Vec3; JOINT_COUNT],
    pub rotations: [Quat; JOINT_COUNT],
}

/// The next joint along the body's chains (the one a joint's bone points to).
fn chain_child(j: usize) -> Option<usize> {
    use Joint::*;
    let next = match Joint::ALL[j] {
        Hips => Spine,
        Spine => Chest,
        Chest => Neck,
        Neck => Head,
        LeftShoulder => LeftUpperArm,
        LeftUpperArm => LeftLowerArm,
        LeftLowerArm => LeftHand,
        RightShoulder => RightUpperArm,
        RightUpperArm => RightLowerArm,
        RightLowerArm => RightHand,
        LeftUpperLeg => LeftLowerLeg,
        LeftLowerLeg => LeftFoot,
        LeftFoot => LeftToes,
        RightUpperLeg => RightLowerLeg,
        RightLowerLeg => RightFoot,
        RightFoot => RightToes,
        Head | LeftHand | RightHand | LeftToes | RightToes => return None,
    };
    Some(next.index())
}

/// How each cinecam joint is obtained.
#[derive(Clone, Copy, Debug)]
enum Plan {
    /// From source joint `src`; `correction` turns its world rotation into one
    /// that is the identity when the body stands in cinecam's T-pose.
    Mapped { src: usize, correction: Quat },
    /// A fraction `f` of the way from the (already computed) parent to `to`.
    Between { from: usize, to: usize, f: f32 },
    /// Toes: the foot plus this offset, rotated with the foot.
    Toes { foot: usize, offset: Vec3 },
}

/// The per-file retargeting recipe, built once from the rest pose.
pub struct Retargeter {
    plan: [Plan; JOINT_COUNT],
    targets: Vec<usize>,
    up: Quat,
    pub scale: f32,
    pub unit: &'static str,
}

/// Cinecam's rest (T-pose) joint positions.
fn cinecam_rest() -> [Vec3; JOINT_COUNT] {
    forward_kinematics(REST_OFFSETS[0], Quat::IDENTITY, &[Quat::IDENTITY; JOINT_COUNT], 1.0).0
}

/// An orthonormal frame with `up` as Y and `lateral` (made perpendicular) as X.
fn frame(up: Vec3, lateral: Vec3) -> Option<Mat3> {
    let y = up.try_normalize()?;
    let x = (lateral - y * lateral.dot(y)).try_normalize()?;
    Some(Mat3::from_cols(x, y, x.cross(y)))
}

fn arc(from: Vec3, to: Vec3) -> Option<Quat> {
    Some(Quat::from_rotation_arc(from.try_normalize()?, to.try_normalize()?))
}

impl Retargeter {
    /// `scale` overrides the detected unit (metres per file unit); `up` turns the file's world
    /// +Y-up (see `orient`).
    pub fn new(bvh: &Bvh, assignment: &Assignment, scale: Option<f32>, up: Quat) -> Retargeter {
        let targets: Vec<usize> = assignment.iter().flatten().copied().collect();
        let mut kin = Kinematics::new(bvh, &targets, up);
        kin.rest();
        let src = |j: Joint| assignment[j.index()];
        let at = |s: usize| mirror_point(kin.positions[s]);
        let chord = |a: Joint, b: Joint| match (src(a), src(b)) {
            (Some(a), Some(b)) => (at(a) - at(b)).length(),
            _ => 0.0,
        };
        use Joint::*;
        let leg = 0.5
            * (chord(LeftUpperLeg, LeftLowerLeg) + chord(LeftLowerLeg, LeftFoot)
                + chord(RightUpperLeg, RightLowerLeg) + chord(RightLowerLeg, RightFoot));
        let (unit, scale) = match scale {
            Some(s) => ("custom", s),
            None => detect_unit(leg),
        };
        let rest = cinecam_rest();
        let cinecam_leg = REST_OFFSETS[LeftLowerLeg.index()].length() + REST_OFFSETS[LeftFoot.index()].length();
        let toe_offset = REST_OFFSETS[LeftToes.index()] * (leg * scale / cinecam_leg);

        // The source joint's world rotation when the body is in cinecam's T-pose.
        let mut tpose = [Quat::IDENTITY; JOINT_COUNT];
        let mut plan = [Plan::Between { from: 0, to: 0, f: 0.0 }; JOINT_COUNT];
        for j in 0..JOINT_COUNT {
            let parent_tpose = PARENTS[j].map_or(Quat::IDENTITY, |p| tpose[p]);
            let Some(s) = assignment[j] else {
                tpose[j] = parent_tpose;
                plan[j] = match Joint::ALL[j] {
                    LeftToes | RightToes => Plan::Toes { foot: j - 1, offset: toe_offset },
                    _ => between(j, assignment),
                };
                continue;
            };
            // The bone this joint drives: to the next mapped joint down its chain.
            let mut down = chain_child(j);
            while let Some(d) = down.filter(|d| assignment[*d].is_none()) {
                down = chain_child(d);
            }
            let bone = down.and_then(|d| assignment[d].map(|ds| (at(ds) - at(s), rest[d] - rest[j])));
            // Feet without toes: the foot's End Site or first child shows the bone.
            let bone = bone.or_else(|| {
                matches!(Joint::ALL[j], LeftFoot | RightFoot).then_some(())?;
                let joint = &bvh.joints[s];
                let tip = joint.end_site.or_else(|| bvh.joints.iter().find(|c| c.parent == Some(s)).map(|c| c.offset))?;
                // A local offset: in the rest pose only the root's turn to +Y up applies.
                Some((mirror_point(up * tip), REST_OFFSETS[LeftToes.index()]))
            });
            let lateral = |l: Joint, r: Joint| Some((at(src(r)?) - at(src(l)?), rest[r.index()] - rest[l.index()]));
            let two_axis = match Joint::ALL[j] {
                Hips => lateral(LeftUpperLeg, RightUpperLeg),
                Chest => lateral(LeftUpperArm, RightUpperArm),
                _ => None,
            };
            tpose[j] = match (bone, two_axis) {
                (Some((bs, bc)), Some((ls, lc))) => match (frame(bs, ls), frame(bc, lc)) {
                    (Some(fs), Some(fc)) => Quat::from_mat3(&(fc * fs.transpose())),
                    _ => arc(bs, bc).unwrap_or(parent_tpose),
                },
                (Some((bs, bc)), None) => arc(bs, bc).unwrap_or(parent_tpose),
                _ => parent_tpose,
            };
            // In the rest pose every joint's world rotation is the root's turn to +Y up (its
            // channels are zero), so the correction undoes that turn as well.
            plan[j] = Plan::Mapped { src: s, correction: (tpose[j] * mirror_rotation(up)).inverse() };
        }
        Retargeter { plan, targets, up, scale, unit }
    }

    /// The joints the recipe synthesises because the file lacks them.
    pub fn synthesised(&self) -> Vec<Joint> {
        (0..JOINT_COUNT).filter(|j| !matches!(self.plan[*j], Plan::Mapped { .. })).map(|j| Joint::ALL[j]).collect()
    }

    pub fn kinematics<'a>(&self, bvh: &'a Bvh) -> Kinematics<'a> {
        Kinematics::new(bvh, &self.targets, self.up)
    }

    /// The 21-joint pose of the frame last solved in `kin`.
    pub fn pose(&self, kin: &Kinematics) -> WorldPose {
        let mut p = WorldPose { positions: [Vec3::ZERO; JOINT_COUNT], rotations: [Quat::IDENTITY; JOINT_COUNT] };
        // Mapped joints first: synthesised ones lean on them (parents precede).
        for j in 0..JOINT_COUNT {
            if let Plan::Mapped { src, correction } = self.plan[j] {
                p.positions[j] = mirror_point(kin.positions[src]) * self.scale;
                p.rotations[j] = (mirror_rotation(kin.rotations[src]) * correction).normalize();
            }
        }
        for j in 0..JOINT_COUNT {
            match self.plan[j] {
                Plan::Mapped { .. } => {}
                Plan::Between { from, to, f } => {
                    p.positions[j] = p.positions[from].lerp(p.positions[to], f);
                    p.rotations[j] = p.rotations[from].slerp(p.rotations[to], f);
                }
                Plan::Toes { foot, offset } => {
                    p.positions[j] = p.positions[foot] + p.rotations[foot] * offset;
                    p.rotations[j] = p.rotations[foot];
                }
            }
        }
        p
    }
}

/// A missing torso or shoulder joint: between its parent and the next mapped
/// joint down its chain, at the fraction cinecam's rest lengths give.
fn between(j: usize, assignment: &Assignment) -> Plan {
    let from = PARENTS[j].unwrap_or(0);
    let mut lengths = vec![REST_OFFSETS[j].length()];
    let mut to = chain_child(j);
    while let Some(d) = to.filter(|d| assignment[*d].is_none()) {
        lengths.push(REST_OFFSETS[d].length());
        to = chain_child(d);
    }
    // Chains with optional joints end in required ones (Head, upper arms).
    let Some(to) = to else { return Plan::Between { from, to: from, f: 0.0 } };
    let total = lengths.iter().sum::<f32>() + REST_OFFSETS[to].length();
    Plan::Between { from, to, f: lengths[0] / total }
}

/// Mean length of each bone (parent → joint) over the clip; index 0 unused.
pub fn mean_bone_lengths(frames: &[WorldPose]) -> [f32; JOINT_COUNT] {
    let mut sum = [0.0f64; JOINT_COUNT];
    for p in frames {
        for j in 1..JOINT_COUNT {
            let parent = PARENTS[j].unwrap_or(0);
            sum[j] += f64::from((p.positions[j] - p.positions[parent]).length());
        }
    }
    let n = frames.len().max(1) as f64;
    std::array::from_fn(|j| (sum[j] / n) as f32)
}

/// The final pose: every bone keeps its direction but gets its fixed length,
/// so bone lengths are exactly constant over the clip.
pub fn rigid_pose(p: &WorldPose, lengths: &[f32; JOINT_COUNT]) -> Pose {
    let mut positions = [Vec3::ZERO; JOINT_COUNT];
    positions[0] = p.positions[0];
    for j in 1..JOINT_COUNT {
        let parent = PARENTS[j].unwrap_or(0);
        let dir = (p.positions[j] - p.positions[parent])
            .try_normalize()
            .unwrap_or_else(|| (p.rotations[parent] * REST_OFFSETS[j]).normalize_or_zero());
        positions[j] = positions[parent] + dir * lengths[j];
    }
    Pose::from_world(&positions, &p.rotations)
}
