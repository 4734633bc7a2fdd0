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
const BUILT_IN: [(&str, Table); 7] = [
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

/// A name without namespace (`mixamorig:Hips` → `Hips`), for matching.
fn bare(name: &str) -> &str {
    name.rsplit(':').next().unwrap_or(name).trim()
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
