//! The "Hardening, round 2" cases through the command line, as a user meets them: each hostile
//! scene, BVH file or flag of that issue, and what cinecam now does with it. tests/errors.rs
//! runs the same cases through the C ABI. Files are built here from the CMU seed of the fuzz
//! corpus, so nothing needs ../shared.

#[path = "../../tests/common/bvh_edits.rs"]
mod bvh_edits;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use bvh_edits::{THREE_DS_MAX_NAMES, motion_header, renamed, spine_along_the_ground, split, two_figures, z_up};

fn cmu() -> String {
    bvh_edits::cmu(root())
}

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn cinecam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cinecam")).args(args).current_dir(root()).output().expect("the binary runs")
}

/// `cinecam` with 1 GB of address space (`ulimit -v`): a run that tried to allocate what a
/// hostile file declares is killed instead of refusing it.
fn cinecam_limited(args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 1000000; exec \"$@\"")
        .arg("sh")
        .arg(env!("CARGO_BIN_EXE_cinecam"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cinecam-hardening-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn write(name: &str, content: &str) -> String {
    let path = temp(name);
    std::fs::write(&path, content).unwrap();
    path.to_string_lossy().into_owned()
}

fn scene_frames(path: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Hips and head heights of frame 0 of a scene written by import.
fn heights(scene: &serde_json::Value) -> (f64, f64) {
    let f = &scene["actor"]["frames"][0];
    (f[0][1].as_f64().unwrap(), f[4][1].as_f64().unwrap())
}

#[test]
fn a_subnormal_fps_or_tiny_emotion_is_refused_where_it_enters() {
    let base: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(root().join("examples/sitting.json")).unwrap()).unwrap();
    for (key, value, needle) in [("fps", 1.4e-45, "fps: expected a frame rate from 1 to 1000"), ("emotion", 0.01, "emotion: expected 0.05 <= E <= 3")] {
        let mut s = base.clone();
        s[key] = serde_json::json!(value);
        let path = write(&format!("{key}.json"), &s.to_string());
        for cmd in ["direct", "shoot"] {
            let o = cinecam(&[cmd, &path, "--json"]);
            assert!(!o.status.success() && text(&o).contains(needle), "{cmd} {key}: {}", text(&o));
        }
    }
}

#[test]
fn wrong_json_types_and_a_byte_order_mark() {
    let base = std::fs::read_to_string(root().join("examples/sitting.json")).unwrap();
    let mut s: serde_json::Value = serde_json::from_str(&base).unwrap();
    s["name"] = serde_json::json!(7);
    let o = cinecam(&["adjust", &write("name.json", &s.to_string())]);
    assert!(!o.status.success() && text(&o).contains("name: expected a string, got a number"), "{}", text(&o));
    let o = cinecam(&["adjust", &write("bom.json", &format!("\u{feff}{base}"))]);
    assert!(o.status.success(), "a byte-order mark is skipped: {}", text(&o));
}

#[test]
fn a_huge_bvh_channel_never_gives_a_scene_of_nulls() {
    let t = cmu();
    let (head, rows) = split(&t);
    let hostile: String = rows
        .iter()
        .map(|r| r.split_whitespace().enumerate().map(|(i, v)| if i < 3 { v.to_string() } else { "1e30".into() }).collect::<Vec<_>>().join(" ") + "\n")
        .collect();
    let file = write("huge.bvh", &format!("{head}{}{hostile}", motion_header(&t)));
    let out = temp("huge.json");
    let o = cinecam(&["import", &file, "--out", out.to_str().unwrap()]);
    if o.status.success() {
        let scene = std::fs::read_to_string(&out).unwrap();
        assert!(!scene.contains("null"), "a scene of nulls");
        let a = cinecam(&["adjust", out.to_str().unwrap()]);
        assert!(a.status.success() || text(&a).contains("no joint"), "the imported scene is one cinecam shoots: {}", text(&a));
    } else {
        assert!(text(&o).contains("not finite after import"), "{}", text(&o));
    }
}

#[test]
fn an_inflating_bvh_is_refused_under_a_memory_limit() {
    // 10,000 frames 1 s apart at 1000 fps asked for 5.9 GB and aborted the process.
    let t = cmu();
    let (head, rows) = split(&t);
    let long: String = (0..10_000).map(|i| format!("{}\n", rows[i % rows.len()])).collect();
    let file = write("long.bvh", &format!("{head}MOTION\nFrames: 10000\nFrame Time: 1\n{long}"));
    // A declared count far beyond the data, and the same long frame time at 30 fps.
    let lying = write("declared.bvh", &format!("{head}MOTION\nFrames: 9000000\nFrame Time: 1\n{}\n", rows[0]));
    let out = temp("never.json");
    for (path, fps, needle) in [(&file, "1000", "more than the limit of 108000"), (&file, "30", "more than the limit of 108000"), (&lying, "30", "frames")] {
        // 1 GB of address space: the old import needed 5.9 GB here.
        let o = cinecam_limited(&["import", path, "--fps", fps, "--out", out.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(1), "refused, not killed: {}", text(&o));
        assert!(text(&o).contains(needle), "{}", text(&o));
        assert!(!out.exists());
    }
}

#[test]
fn a_z_up_file_comes_in_standing_and_says_so() {
    let out = temp("zup.json");
    let o = cinecam(&["import", &write("zup.bvh", &z_up(&cmu())), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("up +Z (rest pose"), "reported: {}", text(&o));
    let (hips, head) = heights(&scene_frames(out.to_str().unwrap()));
    assert!(hips > 0.6 && head > hips + 0.4, "standing: hips {hips} m, head {head} m");
    let y = temp("yup.json");
    assert!(cinecam(&["import", &write("yup.bvh", &cmu()), "--out", y.to_str().unwrap()]).status.success());
    let (yh, yd) = heights(&scene_frames(y.to_str().unwrap()));
    assert!((yh - hips).abs() < 1e-3 && (yd - head).abs() < 1e-3, "the same body as the +Y file");
    // --up y on the +Z file does as told and says what the rest pose says.
    let o = cinecam(&["import", &write("zup2.bvh", &z_up(&cmu())), "--up", "y", "--out", out.to_str().unwrap()]);
    assert!(text(&o).contains("the rest pose stands along +Z"), "{}", text(&o));
}

#[test]
fn a_second_figure_is_imported_as_a_second_actor() {
    let out = temp("two.json");
    let o = cinecam(&["import", &write("two.bvh", &two_figures(&cmu())), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("also imported figure hip_2"), "{}", text(&o));
    let scene = scene_frames(out.to_str().unwrap());
    assert_eq!(scene["actors"].as_array().map(Vec::len), Some(1));
    assert_eq!(scene["actors"][0]["name"], "hip_2");
    let a = scene["actor"]["frames"][0][0][0].as_f64().unwrap();
    let b = scene["actors"][0]["frames"][0][0][0].as_f64().unwrap();
    assert!((a - b - 1.0).abs() < 1e-3, "100 cm apart (cinecam mirrors X): {a} vs {b}");
}

#[test]
fn rigs_by_name_scheme_and_by_structure() {
    // 3ds Max names for the CMU skeleton: imported without a map.
    let out = temp("max.json");
    let o = cinecam(&["import", &write("max.bvh", &renamed(&cmu(), &THREE_DS_MAX_NAMES)), "--out", out.to_str().unwrap()]);
    assert!(o.status.success() && text(&o).contains("map cmu-3dsmax"), "{}", text(&o));
    let named = heights(&scene_frames(out.to_str().unwrap()));
    // Every joint renamed to nothing: placed by structure, the same body.
    let anonymous: Vec<(&str, String)> = THREE_DS_MAX_NAMES.iter().enumerate().map(|(k, (a, _))| (*a, format!("bone{k}"))).collect();
    let o = cinecam(&["import", &write("anon.bvh", &renamed(&cmu(), &anonymous)), "--out", out.to_str().unwrap()]);
    assert!(o.status.success() && text(&o).contains("map structure"), "{}", text(&o));
    assert!(text(&o).contains("joints placed by structure: Hips = bone0, Spine = bone1"), "the mapping is reported: {}", text(&o));
    let by_structure = heights(&scene_frames(out.to_str().unwrap()));
    assert!((named.0 - by_structure.0).abs() < 1e-3 && (named.1 - by_structure.1).abs() < 1e-3, "{named:?} vs {by_structure:?}");
}

#[test]
fn a_body_that_is_not_human_is_refused_with_the_reason() {
    let o = cinecam(&["import", &write("flat.bvh", &spine_along_the_ground(&cmu())), "--out", temp("flat.json").to_str().unwrap()]);
    assert!(!o.status.success() && text(&o).contains("not a plausible human body"), "{}", text(&o));
}

#[test]
fn flags_are_bounded_and_a_closed_pipe_ends_quietly() {
    for args in [
        &["eval", "adjust", "--pairs", "18446744073709551615"][..],
        &["eval", "adjust", "--pairs", "100000000"],
        &["eval", "motion", "--clips", "18446744073709551615"],
        &["bench", "--pairs", "0"],
        &["dataset", "psi", "--samples", "18446744073709551615", "--out", "/nonexistent"],
    ] {
        let o = cinecam(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", text(&o));
        assert!(text(&o).contains("is not in 1..="), "{args:?}: {}", text(&o));
    }
    let o = cinecam(&["motion", "walk", "--emotion", "1e30", "--out", temp("m.json").to_str().unwrap()]);
    assert!(!o.status.success() && text(&o).contains("expected 0.05 <= E <= 3"), "{}", text(&o));
    let mut child = Command::new(env!("CARGO_BIN_EXE_cinecam"))
        .args(["shoot", "examples/walking_past.json", "--json"])
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_very_tall_frame_can_be_shot_and_previewed() {
    let mut s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(root().join("examples/sitting.json")).unwrap()).unwrap();
    s["intrinsics"]["resolution_px"] = serde_json::json!([1, 16384]);
    let dir = temp("tall");
    let scene = write("tall.json", &s.to_string());
    // The example's full shot cannot be framed in a 1-pixel-wide frame from outside the actor:
    // refused with what to change, not attempted.
    let o = cinecam(&["shoot", &scene, "--out", dir.to_str().unwrap()]);
    assert!(!o.status.success() && text(&o).contains("a full shot from this camera needs it"), "{}", text(&o));
    let o = cinecam(&["shoot", &scene, "--shot", "keep", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(dir.join("trajectory.json").is_file() && dir.join("sheet.png").is_file());
}

#[test]
fn short_clips_and_rounded_frame_times_keep_their_frames() {
    // 0.008333 for 1/120 s: the last frame of a span of whole output frames is kept.
    let t = cmu();
    let (head, rows) = split(&t);
    let many: String = (0..121).map(|i| format!("{}\n", rows[i % rows.len()])).collect();
    let out = temp("rounded.json");
    let o = cinecam(&["import", &write("rounded.bvh", &format!("{head}MOTION\nFrames: 121\nFrame Time: 0.008333\n{many}")), "--out", out.to_str().unwrap(), "--keep-tpose", "--no-glitch-repair"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("31 frames at 30 fps"), "{}", text(&o));
    assert!(text(&o).contains("0.008333 s taken as 1/120 s"), "{}", text(&o));
    // Lone-CR line ends parse as lines.
    let o = cinecam(&["import", &write("cr.bvh", &t.replace('\n', "\r")), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
}

/// The shipped G with its safetensors header edited by `edit`. Data offsets are relative to
/// the end of the header, so the tensors stay where they are.
fn g_with_header(edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let bytes = std::fs::read(root().join("models/g.safetensors")).unwrap();
    let n = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let mut header: serde_json::Value = serde_json::from_slice(&bytes[8..8 + n]).unwrap();
    edit(&mut header);
    let json = header.to_string().into_bytes();
    let mut out = (json.len() as u64).to_le_bytes().to_vec();
    out.extend(json);
    out.extend(&bytes[8 + n..]);
    out
}

/// The shipped G with its "cinecam" metadata edited by `edit`.
fn edited_g(edit: impl Fn(&mut serde_json::Value)) -> Vec<u8> {
    g_with_header(|header| {
        let mut meta: serde_json::Value = serde_json::from_str(header["__metadata__"]["cinecam"].as_str().unwrap()).unwrap();
        edit(&mut meta);
        header["__metadata__"]["cinecam"] = serde_json::Value::String(meta.to_string());
    })
}

#[test]
fn weight_metadata_out_of_range_is_refused_when_the_file_loads() {
    for (edit, needle) in [
        (serde_json::json!({"emotion_range": [3.0, 0.05]}), "emotion_range is [3.0,0.05]"),
        (serde_json::json!({"fps": -30.0}), "metadata fps is -30"),
        (serde_json::json!({"noise_std": 1e300}), "metadata noise_std is inf"),
    ] {
        let bytes = edited_g(|m| {
            for (k, v) in edit.as_object().unwrap() {
                m[k] = v.clone();
            }
        });
        let path = temp("bad_g.safetensors");
        std::fs::write(&path, bytes).unwrap();
        let o = cinecam(&["shoot", "examples/sitting.json", "--generator", "--model", path.to_str().unwrap(), "--json"]);
        assert!(!o.status.success() && text(&o).contains(needle), "{needle}: {}", text(&o));
    }
    // The edit itself keeps a valid file: the unedited metadata loads and shoots.
    let path = temp("same_g.safetensors");
    std::fs::write(&path, edited_g(|_| {})).unwrap();
    let o = cinecam(&["shoot", "examples/sitting.json", "--generator", "--model", path.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
}

#[test]
fn a_weight_file_declaring_a_huge_tensor_is_refused_under_a_memory_limit() {
    // A header that claims 2^40 floats over a few bytes of data.
    let out = g_with_header(|header| {
        let name = header.as_object().unwrap().keys().find(|k| *k != "__metadata__").unwrap().clone();
        header[&name]["shape"] = serde_json::json!([1u64 << 20, 1u64 << 20]);
    });
    let path = temp("huge_g.safetensors");
    std::fs::write(&path, out).unwrap();
    let o = cinecam_limited(&["shoot", "examples/sitting.json", "--generator", "--model", path.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(1), "refused, not killed: {}", text(&o));
    assert!(text(&o).contains("weights"), "{}", text(&o));
}
