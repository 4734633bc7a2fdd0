//! Edits of the CMU seed that keep its body and change how the file says it (written +Z up, two
//! copies as two figures, 3ds Max or meaningless joint names), and one that makes it no human
//! body at all. Shared by tests/errors.rs (the C ABI) and tools/tests/hardening.rs
//! (the command line), which feed both the same hostile files.

#![allow(dead_code)]

use std::path::Path;

/// The CMU seed (Daz names, 6 frames at 120 fps), without the fuzz target's options byte.
pub fn cmu(repo: &Path) -> String {
    let bytes = std::fs::read(repo.join("fuzz/corpus/bvh_import/cmu_6frames.bvh")).unwrap();
    String::from_utf8(bytes[1..].to_vec()).unwrap()
}

pub fn split(text: &str) -> (&str, Vec<&str>) {
    let m = text.find("MOTION").unwrap();
    let rows = text[m..].lines().skip(3).filter(|l| !l.trim().is_empty()).collect();
    (&text[..m], rows)
}

pub fn motion_header(text: &str) -> String {
    let m = text.find("MOTION").unwrap();
    text[m..].lines().take(3).map(|l| format!("{l}\n")).collect()
}

/// The file written +Z up: offsets (x, y, z) -> (x, -z, y); each channel about or along Y becomes
/// Z and each about or along Z becomes Y with its sign flipped, so the same body stands along +Z.
pub fn z_up(text: &str) -> String {
    let (head, rows) = split(text);
    let mut out = String::new();
    let mut signs = Vec::new();
    for line in head.lines() {
        let t = line.trim_start();
        let pad = &line[..line.len() - t.len()];
        if let Some(v) = t.strip_prefix("OFFSET") {
            let v: Vec<f32> = v.split_whitespace().map(|x| x.parse().unwrap()).collect();
            out.push_str(&format!("{pad}OFFSET {} {} {}\n", v[0], -v[2], v[1]));
        } else if let Some(rest) = t.strip_prefix("CHANNELS") {
            let mut names = rest.split_whitespace();
            let n = names.next().unwrap();
            let renamed: Vec<String> = names
                .map(|c| {
                    let (axis, kind) = c.split_at(1);
                    signs.push(if axis == "Z" { -1.0f32 } else { 1.0 });
                    format!("{}{kind}", match axis { "Y" => "Z", "Z" => "Y", a => a })
                })
                .collect();
            out.push_str(&format!("{pad}CHANNELS {n} {}\n", renamed.join(" ")));
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    out.push_str(&motion_header(text));
    for row in rows {
        let v: Vec<String> = row.split_whitespace().zip(&signs).map(|(x, s)| (x.parse::<f32>().unwrap() * s).to_string()).collect();
        out.push_str(&v.join(" "));
        out.push('\n');
    }
    out
}

/// Two copies of the figure under one channel-less root, the second's joints suffixed `_2` and
/// 100 units along +X.
pub fn two_figures(text: &str) -> String {
    let (head, rows) = split(text);
    let body = head.trim_start_matches("HIERARCHY").trim_start().replacen("ROOT ", "JOINT ", 1);
    let second: String = body.lines().map(|l| if l.contains("JOINT ") { format!("{l}_2\n") } else { format!("{l}\n") }).collect();
    let mut out = format!("HIERARCHY\nROOT Stage\n{{\nOFFSET 0 0 0\nCHANNELS 0\n{body}{second}}}\n");
    out.push_str(&motion_header(text));
    for row in rows {
        let mut w: Vec<f32> = row.split_whitespace().map(|x| x.parse().unwrap()).collect();
        w[0] += 100.0;
        out.push_str(&format!("{row} {}\n", w.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(" ")));
    }
    out
}


/// The seed's Daz joint names and the 3ds Max names of the same joints (a bone named for the
/// anatomical joint at its start).
pub const THREE_DS_MAX_NAMES: [(&str, &str); 21] = [
    ("hip", "Hips"), ("abdomen", "lowerback"), ("chest", "Chest2"), ("neck", "Neck"), ("head", "Head"), ("lCollar", "LeftCollar"),
    ("lShldr", "LeftShoulder"), ("lForeArm", "LeftElbow"), ("lHand", "LeftWrist"), ("rCollar", "RightCollar"), ("rShldr", "RightShoulder"),
    ("rForeArm", "RightElbow"), ("rHand", "RightWrist"), ("lButtock", "LHipJoint"), ("lThigh", "LeftHip"), ("lShin", "LeftKnee"),
    ("lFoot", "LeftAnkle"), ("rButtock", "RHipJoint"), ("rThigh", "RightHip"), ("rShin", "RightKnee"), ("rFoot", "RightAnkle"),
];

/// The file with each `(from, to)` joint renamed.
pub fn renamed<S: AsRef<str>>(text: &str, pairs: &[(&str, S)]) -> String {
    let mut t = text.to_string();
    for (from, to) in pairs {
        let to = to.as_ref();
        t = t.replace(&format!("JOINT {from}\n"), &format!("JOINT {to}\n")).replace(&format!("ROOT {from}\n"), &format!("ROOT {to}\n"));
    }
    t
}

/// The seed with its spine laid along the ground, as a quadruped's: named like a human, shaped
/// like none.
pub fn spine_along_the_ground(text: &str) -> String {
    let abdomen = text.lines().skip_while(|l| !l.contains("JOINT abdomen")).nth(2).unwrap().to_string();
    text.replacen(&abdomen, "OFFSET 0 0 60", 1)
}
