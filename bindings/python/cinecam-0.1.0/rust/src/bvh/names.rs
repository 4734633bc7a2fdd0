//! Which joint of a BVH file plays which of the 21 cinecam joints: built-in
//! name maps for the common rigs, JSON maps for the rest, and detection.

use std::collections::BTreeMap;

use crate::error::{Error, Result};
use crate::skeleton::{JOINT_COUNT, JOINT_NAMES, Joint};

/// For each cinecam joint (in [`Joint::ALL`] order), the source names that may
/// play it, best first. An empty list leaves the joint to be synthesised.
#[derive(Clone, Debug, PartialEq)]
pub struct JointMap {
    pub name: String,
    pub candidates: [Vec<String>; JOINT_COUNT],
}

/// Joints that can be synthesised when the source lacks them: spine, chest
/// and neck are interpolated along the torso, shoulders between chest and
/// upper arm, toes derived from the foot. Every other joint is required.
pub fn is_optional(joint: Joint) -> bool {
    use Joint::*;
    matches!(joint, Spine | Chest | Neck | LeftShoulder | RightShoulder | LeftToes | RightToes)
}

type Table = [&'static [&'static str]; JOINT_COUNT];

/// Rows in [`Joint::ALL`] order: Hips, Spine, Chest, Neck, Head, L shoulder,
/// upper arm, lower arm, hand, R ..., L upper leg, lower leg, foot, toes, R ....
const BUILT_IN: [(&str, Table); 11] = [
    ("unity", [
        &["Hips"], &["Spine"], &["Chest", "UpperChest"], &["Neck"], &["Head"],
        &["LeftShoulder"], &["LeftUpperArm"], &["LeftLowerArm"], &["LeftHand"],
        &["RightShoulder"], &["RightUpperArm"], &["RightLowerArm"], &["RightHand"],
        &["LeftUpperLeg"], &["LeftLowerLeg"], &["LeftFoot"], &["LeftToes"],
        &["RightUpperLeg"], &["RightLowerLeg"], &["RightFoot"], &["RightToes"],
    ]),
    // Namespaces such as `mixamorig:` are stripped before matching.
    ("mixamo", [
        &["Hips"], &["Spine"], &["Spine2"], &["Neck"], &["Head"],
        &["LeftShoulder"], &["LeftArm"], &["LeftForeArm"], &["LeftHand"],
        &["RightShoulder"], &["RightArm"], &["RightForeArm"], &["RightHand"],
        &["LeftUpLeg"], &["LeftLeg"], &["LeftFoot"], &["LeftToeBase"],
        &["RightUpLeg"], &["RightLeg"], &["RightFoot"], &["RightToeBase"],
    ]),
    ("lafan1", [
        &["Hips"], &["Spine"], &["Spine2"], &["Neck"], &["Head"],
        &["LeftShoulder"], &["LeftArm"], &["LeftForeArm"], &["LeftHand"],
        &["RightShoulder"], &["RightArm"], &["RightForeArm"], &["RightHand"],
        &["LeftUpLeg"], &["LeftLeg"], &["LeftFoot"], &["LeftToe"],
        &["RightUpLeg"], &["RightLeg"], &["RightFoot"], &["RightToe"],
    ]),
    // The cgspeed / MotionBuilder-friendly CMU conversion.
    ("cmu", [
        &["Hips"], &["Spine"], &["Spine1"], &["Neck1", "Neck"], &["Head"],
        &["LeftShoulder"], &["LeftArm"], &["LeftForeArm"], &["LeftHand"],
        &["RightShoulder"], &["RightArm"], &["RightForeArm"], &["RightHand"],
        &["LeftUpLeg"], &["LeftLeg"], &["LeftFoot"], &["LeftToeBase"],
        &["RightUpLeg"], &["RightLeg"], &["RightFoot"], &["RightToeBase"],
    ]),
    // The Daz/Poser-friendly CMU conversion (B. Hahne).
    ("daz", [
        &["hip"], &["abdomen"], &["chest"], &["neck"], &["head"],
        &["lCollar"], &["lShldr"], &["lForeArm"], &["lHand"],
        &["rCollar"], &["rShldr"], &["rForeArm"], &["rHand"],
        &["lThigh"], &["lShin"], &["lFoot"], &["lToe"],
        &["rThigh"], &["rShin"], &["rFoot"], &["rToe"],
    ]),
    // Original CMU ASF names as written by amc2bvh. The clavicles start at
    // the thorax (zero-length bone), so shoulders are synthesised instead.
    ("cmu-amc", [
        &["hip", "root"], &["upperback"], &["thorax"], &["upperneck"], &["head"],
        &[], &["lhumerus"], &["lradius"], &["lwrist"],
        &[], &["rhumerus"], &["rradius"], &["rwrist"],
        &["lfemur"], &["ltibia"], &["lfoot"], &["ltoes"],
        &["rfemur"], &["rtibia"], &["rfoot"], &["rtoes"],
    ]),
    ("bandai", [
        &["Hips"], &["Spine"], &["Chest"], &["Neck"], &["Head"],
        &["Shoulder_L"], &["UpperArm_L"], &["LowerArm_L"], &["Hand_L"],
        &["Shoulder_R"], &["UpperArm_R"], &["LowerArm_R"], &["Hand_R"],
        &["UpperLeg_L"], &["LowerLeg_L"], &["Foot_L"], &["Toes_L"],
        &["UpperLeg_R"], &["LowerLeg_R"], &["Foot_R"], &["Toes_R"],
    ]),
    // The CMU conversion with 3ds Max joint names: each joint is named for the anatomical
    // joint at its start, so "LeftShoulder" is the upper arm and "LeftCollar" the clavicle.
    ("cmu-3dsmax", [
        &["Hips"], &["lowerback", "Spine"], &["Chest2", "Chest", "upperback"], &["Neck", "LowerNeck"], &["Head"],
        &["LeftCollar"], &["LeftShoulder"], &["LeftElbow"], &["LeftWrist"],
        &["RightCollar"], &["RightShoulder"], &["RightElbow"], &["RightWrist"],
        &["LeftHip"], &["LeftKnee"], &["LeftAnkle"], &["LeftToe", "LeftToes"],
        &["RightHip"], &["RightKnee"], &["RightAnkle"], &["RightToe", "RightToes"],
    ]),
    // 3ds Max Biped ("Bip01 L Thigh"; the "Bip01 " / "Bip001 " prefix is stripped before matching).
    ("biped", [
        &["Pelvis"], &["Spine"], &["Spine2", "Spine1"], &["Neck"], &["Head"],
        &["L Clavicle"], &["L UpperArm"], &["L Forearm"], &["L Hand"],
        &["R Clavicle"], &["R UpperArm"], &["R Forearm"], &["R Hand"],
        &["L Thigh"], &["L Calf"], &["L Foot"], &["L Toe0"],
        &["R Thigh"], &["R Calf"], &["R Foot"], &["R Toe0"],
    ]),
    // Blender Rigify, metarig or deform bones ("DEF-" / "ORG-" prefixes are stripped).
    ("rigify", [
        &["spine", "hips", "pelvis"], &["spine.001"], &["spine.003", "spine.002", "chest"], &["spine.004", "neck"], &["spine.006", "head", "spine.005"],
        &["shoulder.L"], &["upper_arm.L"], &["forearm.L"], &["hand.L"],
        &["shoulder.R"], &["upper_arm.R"], &["forearm.R"], &["hand.R"],
        &["thigh.L"], &["shin.L"], &["foot.L"], &["toe.L"],
        &["thigh.R"], &["shin.R"], &["foot.R"], &["toe.R"],
    ]),
    // Unreal Engine's mannequin.
    ("unreal", [
        &["pelvis"], &["spine_01"], &["spine_03", "spine_02"], &["neck_01"], &["head"],
        &["clavicle_l"], &["upperarm_l"], &["lowerarm_l"], &["hand_l"],
        &["clavicle_r"], &["upperarm_r"], &["lowerarm_r"], &["hand_r"],
        &["thigh_l"], &["calf_l"], &["foot_l"], &["ball_l"],
        &["thigh_r"], &["calf_r"], &["foot_r"], &["ball_r"],
    ]),
];

/// The built-in maps, in the order detection breaks ties.
pub fn built_in_maps() -> Vec<JointMap> {
    BUILT_IN
        .iter()
        .map(|(name, table)| JointMap {
            name: (*name).to_string(),
            candidates: std::array::from_fn(|j| table[j].iter().map(|s| (*s).to_string()).collect()),
        })
        .collect()
}

/// Reads `{"Hips": "pelvis", "LeftHand": ["l_hand", "hand.L"], ...}`: keys are
/// cinecam (Unity `HumanBodyBones`) names, values one source name or a list.
pub fn load_mapping_json(text: &str) -> Result<JointMap> {
    let raw: BTreeMap<String, serde_json::Value> =
        serde_json::from_str(text).map_err(|e| Error::parse(format!("line {}: joint map: {e}", e.line())))?;
    let mut candidates: [Vec<String>; JOINT_COUNT] = Default::default();
    for (key, value) in raw {
        let joint = Joint::from_name(&key).ok_or_else(|| {
            Error::parse(format!("joint map: unknown joint {key:?}; expected one of {}", JOINT_NAMES.join(", ")))
        })?;
        let names = match value {
            serde_json::Value::String(s) => vec![s],
            serde_json::Value::Array(items) => items
                .into_iter()
                .map(|v| match v {
                    serde_json::Value::String(s) => Ok(s),
                    other => Err(Error::parse(format!("joint map: {key}: expected a joint name, got {other}"))),
                })
                .collect::<Result<_>>()?,
            other => {
                return Err(Error::parse(format!(
                    "joint map: {key}: expected a joint name or a list of names, got {other}"
                )));
            }
        };
        candidates[joint.index()] = names;
    }
    Ok(JointMap { name: "custom".to_string(), candidates })
}

/// A name without namespace (`mixamorig:Hips` → `Hips`), Biped prefix (`Bip01 L Thigh` →
/// `L Thigh`) or Rigify layer prefix (`DEF-thigh.L` → `thigh.L`), for matching.
pub fn bare(name: &str) -> &str {
    let name = name.rsplit(':').next().unwrap_or(name).trim();
    let name = ["DEF-", "ORG-"].iter().find_map(|p| name.strip_prefix(p)).unwrap_or(name);
    match name.strip_prefix("Bip").map(|r| r.trim_start_matches(|c: char| c.is_ascii_digit())) {
        Some(rest) if rest.len() < name.len() - 3 && rest.starts_with([' ', '_']) => rest[1..].trim_start(),
        _ => name,
    }
}

/// The names with a suffix they all share set aside (`Hips_2`, `Spine_2` → `Hips`, `Spine`):
/// a separator (`_`, `.`, `-`, space) and letters or digits, as a second figure's joints get.
/// Empty names (joints outside a figure) are kept empty and ignored.
pub fn without_shared_suffix(names: &[String]) -> Vec<String> {
    let used: Vec<&str> = names.iter().map(String::as_str).filter(|n| !n.is_empty()).collect();
    let Some(first) = used.first() else { return names.to_vec() };
    let suffix = first
        .char_indices()
        .filter(|(_, c)| matches!(c, '_' | '.' | '-' | ' '))
        .map(|(i, _)| &first[i..])
        .filter(|s| s.len() > 1 && s[1..].chars().all(|c| c.is_ascii_alphanumeric()))
        .find(|s| used.iter().all(|n| n.ends_with(s) && n.len() > s.len()));
    match suffix {
        Some(s) => names.iter().map(|n| n.strip_suffix(s).unwrap_or(n).to_string()).collect(),
        None => names.to_vec(),
    }
}

/// For each cinecam joint, the index of the source joint playing it.
pub type Assignment = [Option<usize>; JOINT_COUNT];

/// Matches one map against the source names: exact bare names first, then
/// ignoring case.
pub fn assign(map: &JointMap, source: &[String]) -> Assignment {
    let find = |want: &str| {
        source
            .iter()
            .position(|s| bare(s) == want)
            .or_else(|| source.iter().position(|s| bare(s).eq_ignore_ascii_case(want)))
    };
    std::array::from_fn(|j| map.candidates[j].iter().find_map(|c| find(bare(c))))
}

fn missing_required(a: &Assignment) -> Vec<&'static str> {
    Joint::ALL.iter().filter(|j| !is_optional(**j) && a[j.index()].is_none()).map(|j| j.name()).collect()
}

/// Picks the given map, or else the built-in map that covers every required
/// joint and the most joints overall; the error names what is missing.
pub fn choose(custom: Option<&JointMap>, source: &[String]) -> Result<(String, Assignment)> {
    let maps = match custom {
        Some(m) => vec![m.clone()],
        None => built_in_maps(),
    };
    let mut best: Option<(usize, String, Assignment)> = None;
    let mut closest: Option<(usize, String, Vec<&'static str>)> = None;
    for map in &maps {
        let a = assign(map, source);
        let count = a.iter().filter(|s| s.is_some()).count();
        let missing = missing_required(&a);
        if missing.is_empty() {
            if best.as_ref().is_none_or(|b| count > b.0) {
                best = Some((count, map.name.clone(), a));
            }
        } else if closest.as_ref().is_none_or(|c| missing.len() < c.0) {
            closest = Some((missing.len(), map.name.clone(), missing));
        }
    }
    if let Some((_, name, a)) = best {
        return Ok((name, a));
    }
    let (_, name, missing) = closest.unwrap_or_default();
    let mut names: Vec<&str> = source.iter().map(String::as_str).take(30).collect();
    if source.len() > 30 {
        names.push("...");
    }
    Err(Error::invalid(format!(
        "no joint map fits this skeleton: the closest, '{name}', leaves the required joints {} unmapped \
         (file joints: {}); pass a JSON joint map",
        missing.join(", "),
        names.join(", ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    fn detect(list: &[&str]) -> String {
        choose(None, &names(list)).unwrap().0
    }

    const MIXAMO: [&str; 21] = [
        "Hips", "Spine", "Spine1", "Spine2", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm",
        "LeftHand", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "LeftUpLeg", "LeftLeg",
        "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg", "RightFoot",
    ];

    #[test]
    fn detects_each_rig() {
        assert_eq!(detect(&JOINT_NAMES), "unity");
        assert_eq!(detect(&MIXAMO), "mixamo");
        let prefixed: Vec<String> = MIXAMO.iter().map(|n| format!("mixamorig:{n}")).collect();
        let refs: Vec<&str> = prefixed.iter().map(String::as_str).collect();
        assert_eq!(detect(&refs), "mixamo");
        let lafan: Vec<&str> =
            MIXAMO.iter().map(|n| if *n == "LeftToeBase" { "LeftToe" } else { n }).chain(["RightToe"]).collect();
        assert_eq!(detect(&lafan), "lafan1");
        let cgspeed: Vec<&str> = MIXAMO.iter().copied().filter(|n| *n != "Spine2").chain(["LHipJoint", "Neck1"]).collect();
        assert_eq!(detect(&cgspeed), "cmu");
        let daz = ["hip", "abdomen", "chest", "neck", "head", "lCollar", "lShldr", "lForeArm", "lHand", "rCollar",
            "rShldr", "rForeArm", "rHand", "lButtock", "lThigh", "lShin", "lFoot", "rButtock", "rThigh", "rShin", "rFoot"];
        assert_eq!(detect(&daz), "daz");
        let amc = ["hip", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rfemur", "rtibia", "rfoot", "lowerback",
            "upperback", "thorax", "upperneck", "head", "lclavicle", "lhumerus", "lradius", "lwrist", "rhumerus",
            "rradius", "rwrist"];
        assert_eq!(detect(&amc), "cmu-amc");
        let bandai = ["joint_Root", "Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L", "LowerArm_L",
            "Hand_L", "Shoulder_R", "UpperArm_R", "LowerArm_R", "Hand_R", "UpperLeg_L", "LowerLeg_L", "Foot_L",
            "Toes_L", "UpperLeg_R", "LowerLeg_R", "Foot_R"];
        assert_eq!(detect(&bandai), "bandai");
    }

    #[test]
    fn detects_3ds_max_biped_rigify_and_unreal_names() {
        let max = ["Hips", "LHipJoint", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "RHipJoint", "RightHip", "RightKnee",
            "RightAnkle", "RightToe", "lowerback", "Chest", "Chest2", "Neck", "Head", "LeftCollar", "LeftShoulder",
            "LeftElbow", "LeftWrist", "RightCollar", "RightShoulder", "RightElbow", "RightWrist"];
        let (name, a) = choose(None, &names(&max)).unwrap();
        assert_eq!(name, "cmu-3dsmax");
        assert_eq!(max[a[Joint::LeftUpperArm.index()].unwrap()], "LeftShoulder", "3ds Max names a bone by the joint it starts at");
        assert_eq!(max[a[Joint::LeftShoulder.index()].unwrap()], "LeftCollar");
        let biped: Vec<String> = ["", "Pelvis", "Spine", "Spine1", "Neck", "Head", "L Clavicle", "L UpperArm", "L Forearm",
            "L Hand", "R Clavicle", "R UpperArm", "R Forearm", "R Hand", "L Thigh", "L Calf", "L Foot", "L Toe0", "R Thigh",
            "R Calf", "R Foot", "R Toe0"]
        .iter()
        .map(|n| if n.is_empty() { "Bip01".to_string() } else { format!("Bip01 {n}") })
        .collect();
        let (name, a) = choose(None, &biped).unwrap();
        assert_eq!(name, "biped");
        assert_eq!(biped[a[Joint::Hips.index()].unwrap()], "Bip01 Pelvis");
        assert_eq!(bare("Bip001 R Calf"), "R Calf");
        let rigify: Vec<String> = ["spine", "spine.001", "spine.002", "spine.003", "spine.004", "spine.005", "spine.006",
            "shoulder.L", "upper_arm.L", "forearm.L", "hand.L", "shoulder.R", "upper_arm.R", "forearm.R", "hand.R", "thigh.L",
            "shin.L", "foot.L", "toe.L", "thigh.R", "shin.R", "foot.R", "toe.R"]
        .iter()
        .map(|n| format!("DEF-{n}"))
        .collect();
        let (name, a) = choose(None, &rigify).unwrap();
        assert_eq!(name, "rigify");
        assert_eq!(rigify[a[Joint::Head.index()].unwrap()], "DEF-spine.006");
        let unreal = ["root", "pelvis", "spine_01", "spine_02", "spine_03", "neck_01", "head", "clavicle_l", "upperarm_l",
            "lowerarm_l", "hand_l", "clavicle_r", "upperarm_r", "lowerarm_r", "hand_r", "thigh_l", "calf_l", "foot_l", "ball_l",
            "thigh_r", "calf_r", "foot_r", "ball_r"];
        assert_eq!(detect(&unreal), "unreal");
    }

    #[test]
    fn unmapped_required_joints_are_listed() {
        let e = choose(None, &names(&MIXAMO[..9])).unwrap_err();
        assert!(e.message.contains("RightUpperArm, RightLowerArm, RightHand"), "{}", e.message);
        assert!(e.message.contains("'mixamo'"), "{}", e.message);
    }

    #[test]
    fn json_maps() {
        let map = load_mapping_json(r#"{"Hips": "pelvis", "Head": ["skull", "head"]}"#).unwrap();
        assert_eq!(map.candidates[0], vec!["pelvis"]);
        assert_eq!(map.candidates[Joint::Head.index()], vec!["skull", "head"]);
        let a = assign(&map, &names(&["x:head", "pelvis"]));
        assert_eq!(a[0], Some(1));
        assert_eq!(a[Joint::Head.index()], Some(0));
        let e = load_mapping_json(r#"{"Pelvis": "hips"}"#).unwrap_err();
        assert!(e.message.contains("unknown joint \"Pelvis\""));
        let e = load_mapping_json("{\n\"Hips\": 3}").unwrap_err();
        assert!(e.message.contains("expected a joint name"));
        let e = load_mapping_json("{\n\"Hips\": ").unwrap_err();
        assert!(e.message.starts_with("line 2: "), "{}", e.message);
    }
}
