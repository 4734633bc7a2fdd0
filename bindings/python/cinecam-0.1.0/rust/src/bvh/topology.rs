//! Rigs by structure: the figures of a file and, when no name map fits one, which of its
//! joints plays which of the 21 — from the skeleton's shape alone. A figure's hips are the
//! joint where two leg-like chains and a spine meet; the spine runs up to the joint where the
//! two arms and the neck branch; along each limb the two longest consecutive bones are the
//! upper and lower limb; the head ends the neck. Left and right come from the joint names'
//! side markers when they have them, else from the rest pose (the limb on the body's left of
//! its facing, which the toes or, lacking them, the file's +Z give).

use glam::{Quat, Vec3};

use super::kinematics::Kinematics;
use super::names::{Assignment, bare};
use super::parse::Bvh;
use crate::skeleton::{JOINT_COUNT, Joint};

/// A branch shorter than this share of its longest sibling is a helper, a prop or a twist
/// joint, not a limb ...
const SIGNIFICANT: f32 = 0.2;
/// ... and so is one shorter than this share of the whole skeleton's reach (eyes, a jaw,
/// finger tips: short branches among themselves, tiny beside a body).
const SIGNIFICANT_OF_BODY: f32 = 0.08;
/// The two legs' lengths agree within this ratio.
const LEG_MATCH: f32 = 1.3;

/// The skeleton as a tree with lengths, built once per file for finding its figures and
/// placing their joints.
pub struct Tree<'a> {
    bvh: &'a Bvh,
    children: Vec<Vec<usize>>,
    /// Longest path (sum of offsets, End Sites included) from a joint down to a leaf.
    reach: Vec<f32>,
    /// The longest reach of any joint: the skeleton's scale.
    scale: f32,
}

impl<'a> Tree<'a> {
    pub fn new(bvh: &'a Bvh) -> Self {
        let n = bvh.joints.len();
        let mut children = vec![Vec::new(); n];
        for (i, j) in bvh.joints.iter().enumerate() {
            if let Some(p) = j.parent {
                children[p].push(i);
            }
        }
        // Parents precede children in a BVH, so one backward pass fills every reach.
        let mut reach = vec![0.0f32; n];
        for i in (0..n).rev() {
            let tip = bvh.joints[i].end_site.map_or(0.0, |e| e.length());
            reach[i] = children[i].iter().map(|&c| bvh.joints[c].offset.length() + reach[c]).fold(tip, f32::max);
        }
        let scale = reach.iter().copied().fold(0.0, f32::max);
        Tree { bvh, children, reach, scale }
    }

    /// Length of the bone from `j`'s parent to `j`.
    fn bone(&self, j: usize) -> f32 {
        self.bvh.joints[j].offset.length()
    }

    /// A branch's length: its first bone plus the longest path below it.
    fn branch(&self, c: usize) -> f32 {
        self.bone(c) + self.reach[c]
    }

    /// `j`'s children that start a significant branch.
    fn limbs(&self, j: usize) -> Vec<usize> {
        let longest = self.children[j].iter().map(|&c| self.branch(c)).fold(0.0, f32::max);
        self.children[j]
            .iter()
            .copied()
            .filter(|&c| longest > 0.0 && self.branch(c) >= SIGNIFICANT * longest && self.branch(c) >= SIGNIFICANT_OF_BODY * self.scale)
            .collect()
    }

    /// The chain from `start` following the longest significant child at each step.
    fn chain(&self, start: usize) -> Vec<usize> {
        let mut out = vec![start];
        let mut j = start;
        while let Some(&next) = self.limbs(j).iter().max_by(|a, b| self.branch(**a).total_cmp(&self.branch(**b))) {
            out.push(next);
            j = next;
        }
        out
    }

    /// Whether the branch from `c` is a simple chain (no joint along it splits into two limbs).
    fn is_chain(&self, c: usize) -> bool {
        self.chain(c).iter().all(|&j| self.limbs(j).len() <= 1)
    }

    /// The first joint from `c` down its longest path that splits into three or more limbs.
    fn fork(&self, c: usize) -> Option<usize> {
        self.chain(c).into_iter().find(|&j| self.limbs(j).len() >= 3)
    }
}

/// Whether `j` is a figure's hips: two leg-like chains of matching length and a spine that
/// forks into arms and neck.
fn is_hips(t: &Tree, j: usize) -> Option<(usize, [usize; 2])> {
    let limbs = t.limbs(j);
    let legs: Vec<usize> = limbs.iter().copied().filter(|&c| t.is_chain(c) && t.chain(c).len() >= 3).collect();
    let spine = limbs.iter().copied().find(|&c| t.fork(c).is_some() && !legs.contains(&c))?;
    // The two legs: the pair of matching length closest to each other in length.
    let mut best: Option<(f32, [usize; 2])> = None;
    for (i, &a) in legs.iter().enumerate() {
        for &b in &legs[i + 1..] {
            let ratio = t.branch(a).max(t.branch(b)) / t.branch(a).min(t.branch(b)).max(f32::MIN_POSITIVE);
            if ratio <= LEG_MATCH && best.is_none_or(|(r, _)| ratio < r) {
                best = Some((ratio, [a, b]));
            }
        }
    }
    best.map(|(_, legs)| (spine, legs))
}

impl Tree<'_> {
    /// Every figure's hips, in file order: a file may hold several people under one root.
    pub fn figure_hips(&self) -> Vec<usize> {
        (0..self.bvh.joints.len()).filter(|&j| is_hips(self, j).is_some()).collect()
    }
}

/// The joints of the subtree at `root`.
pub fn subtree(bvh: &Bvh, root: usize) -> Vec<bool> {
    let mut inside = vec![false; bvh.joints.len()];
    inside[root] = true;
    for (i, j) in bvh.joints.iter().enumerate().skip(root + 1) {
        inside[i] = j.parent.is_some_and(|p| inside[p]);
    }
    inside
}

/// The joints of one limb chain: the upper and lower limb are its two longest consecutive bones.
struct Limb {
    /// The joint before the upper limb (a clavicle), if any.
    before: Option<usize>,
    upper: usize,
    lower: usize,
    /// The hand or foot.
    end: usize,
    /// The joint after the end (toes), if any.
    after: Option<usize>,
}

fn limb_joints(t: &Tree, chain: &[usize]) -> Option<Limb> {
    // Bone k runs from chain[k] to chain[k + 1].
    let bones: Vec<f32> = chain.windows(2).map(|w| t.bone(w[1])).collect();
    let k = (0..bones.len().checked_sub(1)?).max_by(|a, b| (bones[*a] + bones[a + 1]).total_cmp(&(bones[*b] + bones[b + 1])))?;
    Some(Limb { before: k.checked_sub(1).map(|i| chain[i]), upper: chain[k], lower: chain[k + 1], end: chain[k + 2], after: chain.get(k + 3).copied() })
}

/// A side marker in a joint name: `Some(true)` left, `Some(false)` right.
fn side_from_name(name: &str) -> Option<bool> {
    let n = bare(name);
    let lower = n.to_ascii_lowercase();
    let has = |words: &[&str]| words.iter().any(|w| lower.contains(w));
    if has(&["left"]) {
        return Some(true);
    }
    if has(&["right"]) {
        return Some(false);
    }
    let tokens: Vec<&str> = n.split(|c: char| !c.is_ascii_alphanumeric()).filter(|s| !s.is_empty()).collect();
    let marked = |m: &str| tokens.iter().any(|t| t.eq_ignore_ascii_case(m));
    match (marked("l"), marked("r")) {
        (true, false) => return Some(true),
        (false, true) => return Some(false),
        _ => {}
    }
    // "lShldr", "rfemur": a lone lower-case l/r before an upper-case letter or a known part.
    let first = n.chars().next()?;
    let second = n.chars().nth(1)?;
    if (first == 'l' || first == 'r') && (second.is_ascii_uppercase() || ["femur", "tibia", "humerus", "radius", "wrist", "foot", "hand"].iter().any(|p| lower[1..].starts_with(p))) {
        return Some(first == 'l');
    }
    None
}

/// Orders two limbs (left, right): by their names' side markers, else by the rest pose.
fn sides(bvh: &Bvh, pair: [usize; 2], chains: [&[usize]; 2], left_dir: Vec3, hips: Vec3, rest: &[Vec3]) -> [usize; 2] {
    let named = |chain: &[usize]| chain.iter().find_map(|&j| side_from_name(&bvh.joints[j].name));
    match (named(chains[0]), named(chains[1])) {
        (Some(true), Some(false)) => return pair,
        (Some(false), Some(true)) => return [pair[1], pair[0]],
        _ => {}
    }
    let side = |chain: &[usize]| chain.iter().map(|&j| (rest[j] - hips).dot(left_dir)).sum::<f32>();
    if side(chains[0]) >= side(chains[1]) { pair } else { [pair[1], pair[0]] }
}

/// The 21-joint assignment of the figure whose hips are `hips`, from its structure; the error
/// names the joints it could not place.
pub fn assign_by_structure(t: &Tree, hips: usize) -> std::result::Result<Assignment, Vec<&'static str>> {
    let bvh = t.bvh;
    let Some((spine_start, legs)) = is_hips(t, hips) else {
        return Err(vec!["Hips", "LeftUpperLeg", "RightUpperLeg"]);
    };
    let mut a: Assignment = [None; JOINT_COUNT];
    a[Joint::Hips.index()] = Some(hips);
    // The rest pose of every joint, in the file's frame.
    let mut kin = Kinematics::new(bvh, &(0..bvh.joints.len()).collect::<Vec<_>>(), Quat::IDENTITY);
    kin.rest();
    let rest = kin.positions;
    let mut missing = Vec::new();

    // Spine: hips .. fork (chest); the joint after the hips is the spine when there is one.
    let spine_chain = t.chain(spine_start);
    let fork_at = spine_chain.iter().position(|&j| t.limbs(j).len() >= 3).unwrap_or(spine_chain.len() - 1);
    let chest = spine_chain[fork_at];
    a[Joint::Chest.index()] = Some(chest);
    if fork_at >= 1 {
        a[Joint::Spine.index()] = Some(spine_chain[0]);
    }
    // At the fork: the neck is the shortest limb (arms are longer than neck and head).
    let mut branches = t.limbs(chest);
    branches.sort_by(|x, y| t.branch(*x).total_cmp(&t.branch(*y)));
    let neck_chain = t.chain(branches[0]);
    let arms = [branches[branches.len() - 2], branches[branches.len() - 1]];
    // The head: where the neck chain splits into a face (eyes, jaw), else its last joint with
    // channels (a channel-less tip is a head-top marker).
    let head = neck_chain
        .iter()
        .copied()
        .find(|&j| t.limbs(j).len() >= 2)
        .or_else(|| neck_chain.iter().rev().copied().find(|&j| !bvh.joints[j].channels.is_empty()))
        .unwrap_or(neck_chain[0]);
    a[Joint::Head.index()] = Some(head);
    if head != neck_chain[0] {
        a[Joint::Neck.index()] = Some(neck_chain[0]);
    }

    // Facing: toes ahead of the feet, else the file's +Z; up: hips to chest.
    let up = (rest[chest] - rest[hips]).normalize_or_zero();
    let leg_chains = [t.chain(legs[0]), t.chain(legs[1])];
    let toe_dir: Vec3 = leg_chains
        .iter()
        .filter_map(|c| limb_joints(t, c).and_then(|l| Some(rest[l.after?] - rest[l.end])))
        .sum();
    let forward = {
        let f = toe_dir - up * toe_dir.dot(up);
        if f.length() > 1e-6 { f.normalize() } else { (Vec3::Z - up * up.z).normalize_or_zero() }
    };
    // Right-handed file frame: the body's left is up × forward (+X for +Y up, +Z forward).
    let left_dir = up.cross(forward);

    let [left_leg, right_leg] = sides(bvh, legs, [&leg_chains[0], &leg_chains[1]], left_dir, rest[hips], &rest);
    let arm_chains = [t.chain(arms[0]), t.chain(arms[1])];
    let [left_arm, right_arm] = sides(bvh, arms, [&arm_chains[0], &arm_chains[1]], left_dir, rest[hips], &rest);
    use Joint::*;
    let limbs = [
        (left_leg, [None, Some(LeftUpperLeg), Some(LeftLowerLeg), Some(LeftFoot), Some(LeftToes)]),
        (right_leg, [None, Some(RightUpperLeg), Some(RightLowerLeg), Some(RightFoot), Some(RightToes)]),
        (left_arm, [Some(LeftShoulder), Some(LeftUpperArm), Some(LeftLowerArm), Some(LeftHand), None]),
        (right_arm, [Some(RightShoulder), Some(RightUpperArm), Some(RightLowerArm), Some(RightHand), None]),
    ];
    for (start, roles) in limbs {
        let chain = t.chain(start);
        match limb_joints(t, &chain) {
            Some(l) => {
                for (role, joint) in roles.iter().zip([l.before, Some(l.upper), Some(l.lower), Some(l.end), l.after]) {
                    if let (Some(role), Some(joint)) = (role, joint) {
                        a[role.index()] = Some(joint);
                    }
                }
            }
            None => missing.extend(roles.iter().flatten().skip(1).take(3).map(|r| r.name())),
        }
    }
    if missing.is_empty() { Ok(a) } else { Err(missing) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_markers_in_names() {
        for (name, side) in [("LeftArm", Some(true)), ("Bip01 R Thigh", Some(false)), ("thigh.L", Some(true)), ("upperarm_r", Some(false)),
            ("lShldr", Some(true)), ("rfemur", Some(false)), ("mixamorig:RightHand", Some(false)), ("Spine", None), ("limb_a", None), ("radius", None)]
        {
            assert_eq!(side_from_name(name), side, "{name}");
        }
    }
}
