//! End-to-end tests of the import on small files written here.

use glam::{Quat, Vec3};

use super::*;
use crate::skeleton::{JOINT_COUNT, JOINT_NAMES, PARENTS, REST_OFFSETS};

#[path = "../../tests/common/bvh_edits.rs"]
mod bvh_edits;
use bvh_edits::{two_figures, z_up};

const MIXAMO: [&str; JOINT_COUNT] = [
    "mixamorig:Hips", "mixamorig:Spine", "mixamorig:Spine2", "mixamorig:Neck", "mixamorig:Head",
    "mixamorig:LeftShoulder", "mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:LeftHand",
    "mixamorig:RightShoulder", "mixamorig:RightArm", "mixamorig:RightForeArm", "mixamorig:RightHand",
    "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot", "mixamorig:LeftToeBase",
    "mixamorig:RightUpLeg", "mixamorig:RightLeg", "mixamorig:RightFoot", "mixamorig:RightToeBase",
];

/// Per frame: the root position (file units) and each joint's Z, X, Y angles.
type Frame = (Vec3, [[f32; 3]; JOINT_COUNT]);

/// A right-handed file in cm of cinecam's rest skeleton (left side at +X,
/// facing +Z), root with 6 channels and the others with 3, ZXY order.
fn write_bvh(names: &[&str], skip: &[usize], frames: &[Frame]) -> String {
    let mut out = String::from("HIERARCHY\n");
    let kept: Vec<usize> = (0..JOINT_COUNT).filter(|j| !skip.contains(j)).collect();
    fn write(out: &mut String, j: usize, depth: usize, names: &[&str], kept: &[usize], offset: Vec3) {
        let pad = "  ".repeat(depth);
        let kind = if j == 0 { "ROOT" } else { "JOINT" };
        let channels = if j == 0 {
            "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
        } else {
            "3 Zrotation Xrotation Yrotation"
        };
        let o = Vec3::new(-offset.x, offset.y, offset.z) * 100.0;
        let o = if j == 0 { Vec3::ZERO } else { o };
        out.push_str(&format!("{pad}{kind} {}\n{pad}{{\n{pad}  OFFSET {} {} {}\n{pad}  CHANNELS {channels}\n", names[j], o.x, o.y, o.z));
        let children: Vec<usize> = (0..JOINT_COUNT).filter(|c| PARENTS[*c] == Some(j)).collect();
        let mut any = false;
        for c in children {
            // A skipped joint's offset is folded into its kept children.
            let mut stack = vec![(c, REST_OFFSETS[c])];
            while let Some((c, off)) = stack.pop() {
                if kept.contains(&c) {
                    write(out, c, depth + 1, names, kept, off);
                    any = true;
                } else {
                    for g in (0..JOINT_COUNT).filter(|g| PARENTS[*g] == Some(c)) {
                        stack.push((g, off + REST_OFFSETS[g]));
                    }
                }
            }
        }
        if !any {
            // Feet end at the toes (forward and down), other leaves above.
            let tip = if matches!(j, 15 | 19) { "0 -6 13" } else { "0 5 0" };
            out.push_str(&format!("{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {tip}\n{pad}  }}\n"));
        }
        out.push_str(&format!("{pad}}}\n"));
    }
    write(&mut out, 0, 0, names, &kept, Vec3::ZERO);
    out.push_str(&format!("MOTION\nFrames: {}\nFrame Time: 0.0333333\n", frames.len()));
    for (root, angles) in frames {
        let mut row = vec![root.x, root.y, root.z];
        for j in &kept {
            row.extend_from_slice(&angles[*j]);
        }
        let row: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        out.push_str(&row.join(" "));
        out.push('\n');
    }
    out
}

/// A walk along +Z of the file: legs swinging, arms down, 2 m in 60 frames.
fn walk(frames: usize) -> Vec<Frame> {
    (0..frames)
        .map(|t| {
            let mut a = [[0.0; 3]; JOINT_COUNT];
            let swing = 25.0 * (t as f32 * 0.3).sin();
            a[Joint::LeftUpperLeg.index()] = [0.0, swing, 0.0];
            a[Joint::RightUpperLeg.index()] = [0.0, -swing, 0.0];
            // Arms down: rotate about Z (file frame), left arm (+X) down is -90°.
            a[Joint::LeftUpperArm.index()] = [-80.0, 0.0, 0.0];
            a[Joint::RightUpperArm.index()] = [80.0, 0.0, 0.0];
            (Vec3::new(0.0, 97.0, t as f32 * 3.4), a)
        })
        .collect()
}

fn import(text: &str) -> ImportedClip {
    import_bvh(text.as_bytes(), &ImportOptions::default()).unwrap()
}

#[test]
fn a_walk_forward_in_the_file_walks_plus_z() {
    let clip = import(&write_bvh(&MIXAMO, &[], &walk(60)));
    assert_eq!(clip.map_name, "mixamo");
    assert_eq!(clip.unit, "cm");
    assert_eq!(clip.frames.len(), 60);
    let (first, last) = (&clip.frames[0], &clip.frames[59]);
    let travel = last.position(Joint::Hips) - first.position(Joint::Hips);
    assert!((travel - Vec3::new(0.0, 0.0, 2.006)).length() < 1e-3, "{travel}");
    assert!((first.facing() - Vec3::Z).length() < 1e-3, "{}", first.facing());
    assert!(first.position(Joint::LeftHand).x < -0.05, "left is -X");
    assert!((first.position(Joint::Hips).y - 0.97).abs() < 1e-4);
}

#[test]
fn a_t_pose_has_identity_rotations_and_yaw_follows_unity() {
    let still = vec![(Vec3::new(0.0, 97.0, 0.0), [[0.0; 3]; JOINT_COUNT]); 2];
    let clip = import(&write_bvh(&JOINT_NAMES, &[], &still));
    assert_eq!(clip.map_name, "unity");
    for j in 0..JOINT_COUNT {
        let q = clip.frames[0].joints[j].rotation();
        assert!(q.angle_between(Quat::IDENTITY) < 1e-3, "{} {q}", JOINT_NAMES[j]);
        let rest = crate::skeleton::forward_kinematics(REST_OFFSETS[0], Quat::IDENTITY, &[Quat::IDENTITY; 21], 1.0).0;
        assert!((clip.frames[0].joints[j].position - rest[j]).length() < 1e-4, "{}", JOINT_NAMES[j]);
    }
    // Turning +Z towards +X in the right-handed file turns the actor to its
    // left, which is yaw -90° in cinecam (left-handed, yaw +90° faces +X).
    let mut turned = still.clone();
    for frame in &mut turned {
        frame.1[0] = [0.0, 0.0, 90.0];
    }
    let clip = import(&write_bvh(&JOINT_NAMES, &[], &turned));
    let hips = clip.frames[0].joints[0];
    assert!((hips.yaw + 90.0).abs() < 1e-2, "{hips:?}");
    assert!((clip.frames[0].facing() + Vec3::X).length() < 1e-3);
    assert!(clip.frames[0].position(Joint::LeftHand).z < -0.5, "left arm now points back");
}

#[test]
fn missing_spine_chest_shoulders_and_toes_are_synthesised() {
    let skip = [1, 2, 5, 9, 16, 20];
    let clip = import(&write_bvh(&JOINT_NAMES, &skip, &walk(3)));
    let synth: Vec<usize> = clip.synthesised.iter().map(|j| j.index()).collect();
    assert_eq!(synth, skip);
    let p = &clip.frames[0];
    // Spine lies on the hips-neck line; toes ahead of and below the foot.
    let (h, n, s) = (p.position(Joint::Hips), p.position(Joint::Neck), p.position(Joint::Spine));
    assert!((s - h).cross(n - h).length() < 1e-4 && s.y > h.y && s.y < n.y);
    let (f, t) = (p.position(Joint::RightFoot), p.position(Joint::RightToes));
    assert!(t.z > f.z + 0.1 && t.y < f.y, "{f} {t}");
}

#[test]
fn three_channel_root_and_other_orders() {
    let text = write_bvh(&MIXAMO, &[], &walk(4));
    // Root with rotations only (and YXZ order), fed the same angles.
    let text = text
        .replacen("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation Yrotation", 1);
    let lines: Vec<String> = text
        .lines()
        .map(|l| match l.split_once(' ').filter(|_| l.starts_with(char::is_numeric) || l.starts_with('-')) {
            Some(_) => l.split(' ').skip(3).collect::<Vec<_>>().join("\t"),
            None => l.to_string(),
        })
        .collect();
    let clip = import(&lines.join("\r\n"));
    assert_eq!(clip.frames.len(), 4);
    assert!(clip.frames[3].position(Joint::Hips).length() < 1e-5, "root stays at its offset");
}

#[test]
fn leading_tpose_is_dropped_and_glitches_repaired() {
    let mut frames = vec![(Vec3::new(0.0, 97.0, 0.0), [[0.0; 3]; JOINT_COUNT])];
    frames.extend(walk(40));
    frames[20].1[Joint::LeftLowerLeg.index()] = [0.0, 120.0, 0.0];
    let clip = import(&write_bvh(&MIXAMO, &[], &frames));
    assert!(clip.dropped_tpose);
    assert_eq!(clip.dropped_frames, 1);
    assert_eq!(clip.repaired_glitches, vec![20]);
    assert_eq!(clip.frames.len(), 40);
    // A walk starting with arms out but no jump is not a calibration frame.
    let clip = import(&write_bvh(&MIXAMO, &[], &frames[..1].repeat(3)));
    assert!(!clip.dropped_tpose && clip.repaired_glitches.is_empty());
}

#[test]
fn short_clips_and_unknown_rigs_are_refused() {
    let text = write_bvh(&MIXAMO, &[], &walk(10));
    let options = ImportOptions { min_frames: 150, ..ImportOptions::default() };
    let e = import_bvh(text.as_bytes(), &options).unwrap_err();
    assert_eq!(e.kind, crate::ErrorKind::InvalidArgument);
    assert!(e.message.contains("10 frames at 30 fps"), "{}", e.message);
    // An unknown name is placed by structure (the left arm's third joint is its hand).
    let renamed = text.replace("LeftHand", "Paw_L");
    let clip = import_bvh(renamed.as_bytes(), &ImportOptions::default()).unwrap();
    assert_eq!(clip.map_name, "structure");
    assert_eq!(clip.frames, import(&text).frames);
    let map = load_mapping_json(
        r#"{"Hips":"Hips","Spine":"Spine","Chest":"Spine2","Neck":"Neck","Head":"Head",
        "LeftShoulder":"LeftShoulder","LeftUpperArm":"LeftArm","LeftLowerArm":"LeftForeArm","LeftHand":"Paw_L",
        "RightShoulder":"RightShoulder","RightUpperArm":"RightArm","RightLowerArm":"RightForeArm","RightHand":"RightHand",
        "LeftUpperLeg":"LeftUpLeg","LeftLowerLeg":"LeftLeg","LeftFoot":"LeftFoot",
        "RightUpperLeg":"RightUpLeg","RightLowerLeg":"RightLeg","RightFoot":"RightFoot"}"#,
    )
    .unwrap();
    let options = ImportOptions { mapping: Some(map), ..ImportOptions::default() };
    let clip = import_bvh(renamed.as_bytes(), &options).unwrap();
    assert_eq!(clip.map_name, "custom");
    assert_eq!(clip.synthesised, vec![Joint::LeftToes, Joint::RightToes]);
}

#[test]
fn bad_files_give_parse_errors_with_lines() {
    let text = write_bvh(&MIXAMO, &[], &walk(3)).replace("End Site", "End Sight");
    let e = import_bvh(text.as_bytes(), &ImportOptions::default()).unwrap_err();
    assert_eq!(e.kind, crate::ErrorKind::Parse);
    assert!(e.message.starts_with("line "), "{}", e.message);
    assert!(import_bvh(b"", &ImportOptions::default()).is_err());
}

/// The file's text with every joint renamed `j00`, `j01`, ... (names that say nothing).
fn anonymous(text: &str) -> String {
    let mut out = text.to_string();
    for (k, name) in MIXAMO.iter().enumerate() {
        out = out.replace(&format!(" {name}\n"), &format!(" j{k:02}\n"));
    }
    out
}

fn close(a: &[Pose], b: &[Pose], tol: f32) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| p.joints.iter().zip(&q.joints).all(|(j, k)| j.position.distance(k.position) < tol))
}

#[test]
fn a_rig_whose_names_say_nothing_is_placed_by_structure() {
    let text = write_bvh(&MIXAMO, &[], &walk(30));
    let clip = import(&anonymous(&text));
    assert_eq!(clip.map_name, "structure");
    // Sides from the rest pose (the toes point forward): the same body as the named file.
    assert!(close(&clip.frames, &import(&text).frames, 1e-5));
    // Names that match no map and a structure with no arms: the error names what is missing.
    let armless = anonymous(&write_bvh(&MIXAMO, &[6, 7, 8, 10, 11, 12], &walk(3)));
    let Err(e) = import_bvh(armless.as_bytes(), &ImportOptions::default()) else { panic!("an armless rig was imported") };
    assert!(e.message.contains("nor could the skeleton's structure place LeftUpperArm, LeftLowerArm, LeftHand"), "{}", e.message);
    let legless = anonymous(&write_bvh(&MIXAMO, &[14, 15, 16, 18, 19, 20], &walk(3)));
    let Err(e) = import_bvh(legless.as_bytes(), &ImportOptions::default()) else { panic!("a legless rig was imported") };
    assert!(e.message.contains("nor does its structure hold a human figure"), "{}", e.message);
}

#[test]
fn three_ds_max_cmu_names_import_without_a_map() {
    const MAX: [&str; JOINT_COUNT] = [
        "Hips", "lowerback", "Chest2", "Neck", "Head", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist",
        "RightCollar", "RightShoulder", "RightElbow", "RightWrist", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe",
        "RightHip", "RightKnee", "RightAnkle", "RightToe",
    ];
    let frames = walk(20);
    let clip = import(&write_bvh(&MAX, &[], &frames));
    assert_eq!(clip.map_name, "cmu-3dsmax");
    assert!(close(&clip.frames, &import(&write_bvh(&MIXAMO, &[], &frames)).frames, 1e-5));
}

#[test]
fn a_z_up_file_is_detected_and_comes_in_standing() {
    let text = write_bvh(&MIXAMO, &[], &walk(30));
    let clip = import(&z_up(&text));
    assert!(clip.up_axis.starts_with("+Z (rest pose"), "{}", clip.up_axis);
    let y_up = import(&text);
    assert!(y_up.up_axis.starts_with("+Y"), "{}", y_up.up_axis);
    assert!(close(&clip.frames, &y_up.frames, 1e-4), "the Z-up file is the same walk");
    // Told another axis, the import does as told and says what the rest pose says.
    let options = ImportOptions { up: UpAxis::Y, ..ImportOptions::default() };
    let told = import_bvh(z_up(&text).as_bytes(), &options).unwrap();
    assert_eq!(told.up_axis, "+Y (given)");
    assert!(told.notes.iter().any(|n| n.contains("the rest pose stands along +Z")), "{:?}", told.notes);
}

#[test]
fn a_body_that_is_not_human_is_refused_with_the_reason() {
    // The spine along the ground, as a quadruped's: named like a human, shaped like none.
    let text = write_bvh(&MIXAMO, &[], &walk(5));
    let spine_line = text.lines().skip_while(|l| !l.contains("JOINT mixamorig:Spine")).nth(2).unwrap().to_string();
    let flat = text.replacen(&spine_line, "    OFFSET 0 0 60", 1);
    let e = import_bvh(flat.as_bytes(), &ImportOptions::default()).unwrap_err();
    assert!(e.message.contains("not a plausible human body") && e.message.contains("spine"), "{}", e.message);
}

#[test]
fn every_figure_of_a_file_becomes_an_actor() {
    // The second figure: the same motion 100 cm along +X.
    let file = two_figures(&write_bvh(&MIXAMO, &[], &walk(20)));
    let clip = import(&file);
    assert_eq!(clip.others.len(), 1, "two figures");
    assert_eq!(clip.others[0].name, "mixamorig:Hips_2");
    assert_eq!(clip.others[0].map_name, "mixamo", "the shared suffix set aside");
    let shifted: Vec<Pose> = clip.frames.iter().map(|p| Pose { joints: p.joints.map(|j| crate::placement::Placement { position: j.position - Vec3::X, ..j }) }).collect();
    assert!(close(&clip.others[0].frames, &shifted, 1e-4), "the second figure 1 m to the first's right (cinecam mirrors X)");
}

#[test]
fn short_clips_keep_their_frames_and_their_motion() {
    // A T-pose then 4 frames: dropping the T-pose and its blend would leave one frame.
    let mut frames = vec![(Vec3::new(0.0, 97.0, 0.0), [[0.0; 3]; JOINT_COUNT])];
    frames.extend(walk(4));
    let clip = import(&write_bvh(&MIXAMO, &[], &frames));
    assert_eq!((clip.dropped_frames, clip.frames.len()), (0, 5));
    assert!(clip.notes.iter().any(|n| n.contains("kept a leading T-pose")), "{:?}", clip.notes);
    // A glitch in a 6-frame clip is a sixth of it: motion, not a capture error; left alone.
    let mut frames = walk(6);
    frames[3].1[Joint::LeftLowerLeg.index()] = [0.0, 120.0, 0.0];
    let clip = import(&write_bvh(&MIXAMO, &[], &frames));
    assert!(clip.repaired_glitches.is_empty());
    assert!(clip.notes.iter().any(|n| n.contains("like glitches")), "{:?}", clip.notes);
    // Either rule off by option.
    let options = ImportOptions { drop_tpose: false, repair_glitches: false, ..ImportOptions::default() };
    let mut long = vec![(Vec3::new(0.0, 97.0, 0.0), [[0.0; 3]; JOINT_COUNT])];
    long.extend(walk(40));
    long[20].1[Joint::LeftLowerLeg.index()] = [0.0, 120.0, 0.0];
    let clip = import_bvh(write_bvh(&MIXAMO, &[], &long).as_bytes(), &options).unwrap();
    assert_eq!((clip.dropped_frames, clip.repaired_glitches.len(), clip.frames.len()), (0, 0, 41));
}

#[test]
fn a_rounded_frame_time_keeps_the_last_frame_and_lone_cr_lines_parse() {
    // 121 frames written 0.008333 s apart are one second at 120 fps: 31 frames at 30 fps.
    let text = write_bvh(&MIXAMO, &[], &walk(121)).replace("Frame Time: 0.0333333", "Frame Time: 0.008333");
    let clip = import(&text);
    assert_eq!(clip.frames.len(), 31);
    assert!(clip.notes.iter().any(|n| n.contains("0.008333 s taken as 1/120 s")), "{:?}", clip.notes);
    // Classic Mac line ends: the same clip.
    let cr = text.replace('\n', "\r");
    assert_eq!(import(&cr).frames, clip.frames);
    let e = import_bvh(cr.replace("End Site", "End Sight").as_bytes(), &ImportOptions::default()).unwrap_err();
    assert!(!e.message.starts_with("line 1:"), "{}", e.message);
}
