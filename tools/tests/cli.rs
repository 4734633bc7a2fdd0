//! The `cinecam` binary: outputs, exit codes and error messages.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

fn cinecam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cinecam")).args(args).current_dir(root()).output().expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cinecam-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const EXAMPLES: [&str; 4] = ["standing_talk", "sitting", "lying", "walking_past"];

#[test]
fn version_names_the_release_and_the_c_abi() {
    let o = cinecam(&["--version"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let want = format!("cinecam {} (C ABI {})\n", env!("CARGO_PKG_VERSION"), cinecam::ffi::CINECAM_ABI_VERSION);
    assert_eq!(String::from_utf8_lossy(&o.stdout), want);
}

#[test]
fn adjust_prints_before_and_after() {
    let o = cinecam(&["adjust", "examples/standing_talk.json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    for needle in ["RoTSft (px)", "VisAcc (%)", "AdjDis (m)", "camera after"] {
        assert!(text.contains(needle), "missing {needle} in\n{text}");
    }
}

#[test]
fn adjust_json_puts_every_example_on_a_third() {
    for name in EXAMPLES {
        let o = cinecam(&["adjust", &format!("examples/{name}.json"), "--json"]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        for block in ["before", "after"] {
            for key in ["rotsft_px", "visacc_pct", "adjdis_m", "camera"] {
                assert!(v[block].get(key).is_some(), "{name}: {block}.{key} missing");
            }
        }
        assert!(v["after"]["rotsft_px"].as_f64().unwrap() <= 1.0, "{name}: {v}");
        assert!(v["before"]["rotsft_px"].as_f64().unwrap() > 10.0, "{name}: the example should need adjusting");
        assert_eq!(v["after"]["visacc_pct"].as_f64().unwrap(), 100.0, "{name}");
        assert_eq!(v["after"]["camera"].as_array().unwrap().len(), 6);
    }
}

/// A scene whose first frame is a trailing-cut close-up (85 mm): only a zoom reaches the third.
fn close_up_scene(dir: &Path) -> PathBuf {
    use cinecam::poses::{PoseKind, PoseParams, build_pose};
    let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
    let mut scene = cinecam::Scene::from_motion("close_up", vec![pose; 2], 30.0, 1.0).unwrap();
    scene.camera = cinecam::Placement::from_array([-0.57, 1.71, -1.92, 8.0, 11.0, 0.0]);
    scene.intrinsics.focal_length_mm = 85.0;
    let path = dir.join("close_up.json");
    std::fs::write(&path, scene.to_json()).unwrap();
    path
}

#[test]
fn adjust_zooms_within_a_focal_range_and_reports_the_focal_length() {
    let dir = temp_dir("zoom");
    let scene = close_up_scene(&dir);
    let scene = scene.to_str().unwrap();
    let json = |args: &[&str]| -> serde_json::Value {
        let o = cinecam(&[&["adjust", scene, "--json"], args].concat());
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    // Without a range: the lens stays, and no turn or move keeps the shot.
    let plain = json(&[]);
    assert_eq!(plain["after"]["focal_length_mm"].as_f64(), Some(85.0), "{plain}");
    assert_eq!(plain["before"]["focal_length_mm"].as_f64(), Some(85.0));
    assert_eq!((plain["solved"].as_bool(), plain["method"].as_str()), (Some(false), Some("partial")), "{plain}");
    assert!(plain["focal_range_mm"].is_null());
    // With 18–135 mm: a longer lens from the same place, on the third, every joint's visibility kept.
    let zoomed = json(&["--focal-range", "18,135"]);
    let focal = zoomed["after"]["focal_length_mm"].as_f64().unwrap();
    assert!(focal > 85.0 && focal <= 135.0, "{zoomed}");
    assert_eq!((zoomed["solved"].as_bool(), zoomed["method"].as_str()), (Some(true), Some("zoom + pan/tilt")), "{zoomed}");
    assert_eq!(zoomed["after"]["visacc_pct"].as_f64(), Some(100.0));
    assert_eq!(zoomed["after"]["adjdis_m"].as_f64(), Some(0.0));
    assert!(zoomed["after"]["rotsft_px"].as_f64().unwrap() <= 0.5);
    assert_eq!(zoomed["focal_range_mm"], serde_json::json!([18.0, 135.0]));
    // Without a shot size the examples pan onto their thirds with or without a range, and keep
    // their lens; with their own shot size the range frames it by zoom, from the same place.
    let o = cinecam(&["adjust", "examples/standing_talk.json", "--json", "--focal-range", "18,135", "--shot", "keep"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!((v["method"].as_str(), v["after"]["focal_length_mm"].as_f64()), (Some("pan/tilt"), v["before"]["focal_length_mm"].as_f64()), "{v}");
    let o = cinecam(&["adjust", "examples/standing_talk.json", "--json", "--focal-range", "18,135"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["after"]["focal_length_mm"].as_f64().unwrap() > 35.0, "{v}");
    assert_eq!((v["shot"]["requested"].as_str(), v["shot"]["size"].as_str(), v["shot"]["cut_at"].as_str()), (Some("medium-close"), Some("medium-close"), None), "{v}");
    assert_eq!(&v["shot"]["sized_camera"].as_array().unwrap()[..3], &v["before"]["camera"].as_array().unwrap()[..3], "a zoom, not a dolly: {v}");
    // The table names the zoom, and an unsolved shot points at the flag.
    let text = String::from_utf8(cinecam(&["adjust", scene, "--focal-range", "18,135"]).stdout).unwrap();
    assert!(text.contains("focal length  85 mm -> ") && text.contains("(zoom)"), "{text}");
    let text = String::from_utf8(cinecam(&["adjust", scene]).stdout).unwrap();
    assert!(text.contains("--focal-range MIN,MAX lets it zoom too"), "{text}");
    // Bad ranges: exit 2, saying what is wrong and what is expected.
    for (range, needle) in [
        ("135,18", "the range is [135, 18] mm (min is larger than max); expected focal lengths in mm with 1 <= min <= max <= 2000"),
        ("0,50", "each must be within 1..=2000 mm"),
        ("18", "expected MIN,MAX in mm (two numbers and a comma, e.g. 18,135), got 1 value(s)"),
        ("18,wide", "'wide' is not a number; expected MIN,MAX in mm, e.g. 18,135"),
        ("NaN,50", "both must be finite"),
    ] {
        let o = cinecam(&["adjust", scene, "--focal-range", range]);
        assert_eq!(o.status.code(), Some(2), "{range}");
        let err = stderr(&o);
        assert!(err.contains(&format!("invalid value '{range}' for '--focal-range <MIN,MAX>'")) && err.contains(needle), "{range}: {err}");
    }
    let help = String::from_utf8(cinecam(&["adjust", "--help"]).stdout).unwrap();
    assert!(help.contains("cinecam adjust examples/standing_talk.json --focal-range 18,135") && help.contains("after.focal_length_mm"), "{help}");
    // bindings/testdata/close_up.json, which the bindings' zoom tests load, is this scene.
    let fixture = root().join("bindings/testdata/close_up.json");
    if std::env::var_os("CINECAM_BLESS").is_some() {
        std::fs::copy(dir.join("close_up.json"), &fixture).unwrap();
    }
    let (ours, theirs) = (std::fs::read_to_string(dir.join("close_up.json")).unwrap(), std::fs::read_to_string(&fixture).unwrap());
    assert_eq!(ours, theirs, "bindings/testdata/close_up.json is stale: rerun with CINECAM_BLESS=1");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_fails_with_a_message_that_names_the_place() {
    let o = cinecam(&["adjust", "no/such/scene.json"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("cannot read no/such/scene.json"), "{}", stderr(&o));

    let dir = temp_dir("bad");
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"format\": \"cinecam-scene\",\n  \"version\": 1,,}").unwrap();
    let o = cinecam(&["adjust", broken.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("line 2, column"), "{}", stderr(&o));

    let text = std::fs::read_to_string(root().join("examples/sitting.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v["actor"]["frames"][12][3] = serde_json::json!([0, 1, 2, 3, 4]);
    let short = dir.join("short.json");
    std::fs::write(&short, v.to_string()).unwrap();
    let o = cinecam(&["adjust", short.to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("actor.frames[12][3]: expected 6 numbers, got 5"), "{}", stderr(&o));

    let o = cinecam(&["adjust", "examples/sitting.json", "--frame", "999"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("out of range"), "{}", stderr(&o));

    v["actor"]["frames"][12][3] = serde_json::json!([0, 1, 2, 3, 4, 5]);
    v["camera"] = serde_json::json!([0, 1, 50, 0, 0, 0]);
    let away = dir.join("away.json");
    std::fs::write(&away, v.to_string()).unwrap();
    // (A shot size would turn the camera to the actor; as given, it sees nothing.)
    let o = cinecam(&["adjust", away.to_str().unwrap(), "--shot", "keep"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no joint of the actor is on frame"), "{}", stderr(&o));
    let o = cinecam(&["adjust", "examples/sitting.json", "--shot", "wide"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("unknown shot 'wide'; expected long, full, medium-long, medium, medium-close, close-up or keep"), "{}", stderr(&o));
}

#[test]
fn help_has_examples() {
    for args in [&["--help"][..], &["shoot", "--help"], &["generate", "--help"], &["adjust", "--help"], &["direct", "--help"], &["import", "--help"], &["motion", "--help"], &["preview", "--help"], &["dataset", "--help"], &["eval", "--help"], &["eval", "shots", "--help"], &["bench", "--help"], &["examples", "--help"]] {
        let o = cinecam(args);
        assert!(o.status.success());
        assert!(String::from_utf8_lossy(&o.stdout).contains("Example"), "{args:?}");
    }
}

/// Numbers may differ in the last printed digit between optimisation levels
/// (constant-folded vs run-time float maths), so compare values, not bytes.
fn same_json(a: &serde_json::Value, b: &serde_json::Value) -> bool {
    use serde_json::Value::*;
    match (a, b) {
        (Number(x), Number(y)) => (x.as_f64().unwrap() - y.as_f64().unwrap()).abs() <= 1e-4,
        (Array(x), Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same_json(p, q)),
        (Object(x), Object(y)) => x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| same_json(v, w))),
        _ => a == b,
    }
}

#[test]
fn committed_examples_are_what_the_generator_writes() {
    let dir = temp_dir("examples");
    let o = cinecam(&["examples", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let read = |p: PathBuf| -> serde_json::Value { serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap() };
    for name in EXAMPLES {
        let fresh = read(dir.join(format!("{name}.json")));
        let committed = read(root().join(format!("examples/{name}.json")));
        assert!(same_json(&fresh, &committed), "examples/{name}.json is stale: run `cinecam examples --out examples`");
    }
}

#[test]
fn examples_use_only_fields_the_schema_knows() {
    let schema: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(root().join("docs/scene.schema.json")).unwrap()).unwrap();
    let known = schema["properties"].as_object().unwrap();
    for name in EXAMPLES {
        let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(root().join(format!("examples/{name}.json"))).unwrap()).unwrap();
        for key in v.as_object().unwrap().keys() {
            assert!(known.contains_key(key), "{name}: field {key} is not in the schema");
        }
        for key in schema["required"].as_array().unwrap() {
            assert!(v.get(key.as_str().unwrap()).is_some(), "{name}: required {key} missing");
        }
    }
}

fn shared_mocap() -> Option<PathBuf> {
    let p = root().join("../shared/mocap");
    if p.is_dir() {
        Some(p)
    } else {
        println!("skipping: ../shared/mocap is absent");
        None
    }
}

#[test]
fn import_writes_a_scene_and_bad_files_name_the_line() {
    let dir = temp_dir("import");
    let bad = dir.join("bad.bvh");
    std::fs::write(&bad, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n").unwrap();
    let o = cinecam(&["import", bad.to_str().unwrap(), "--out", dir.join("x.json").to_str().unwrap()]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("line 5: expected an OFFSET number"), "{}", stderr(&o));
    let Some(mocap) = shared_mocap() else { return };
    let out = dir.join("walk.json");
    let clip = mocap.join("bandai-1/data/dataset-1_walk_normal_001.bvh");
    let o = cinecam(&["import", clip.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let scene = cinecam::Scene::from_json(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(scene.frames.len() > 100);
    let lowest = scene.frames[0].positions().iter().map(|p| p.y).fold(f32::INFINITY, f32::min);
    assert!(lowest.abs() < 0.1, "the floor is at y = 0: lowest joint at {lowest}");
}

#[test]
fn motion_then_direct_gives_a_framed_trajectory() {
    let dir = temp_dir("motion");
    let clip = dir.join("agree.json");
    let o = cinecam(&["motion", "agree", "--seed", "3", "--out", clip.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for extra in [&["--emotion", "1.5"][..], &["--style", "handheld"], &["--baseline", "yu"], &["--baseline", "burelli"]] {
        let mut args = vec!["direct", clip.to_str().unwrap(), "--json"];
        args.extend_from_slice(extra);
        let o = cinecam(&args);
        assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["cameras"].as_array().unwrap().len(), 150);
        assert_eq!(v["metrics"].as_array().unwrap().len(), 150);
        assert!(v["summary"]["frames_within_3pct_of_third"].as_f64().unwrap() > 0.5, "{extra:?}");
    }
    let o = cinecam(&["direct", clip.to_str().unwrap(), "--json", "--style", "wobbly"]);
    assert!(!o.status.success() && stderr(&o).contains("unknown style 'wobbly'"));
    let o = cinecam(&["direct", clip.to_str().unwrap(), "--json", "--emotion=-1"]);
    assert!(!o.status.success() && stderr(&o).contains("--emotion"), "{}", stderr(&o));
    let o = cinecam(&["motion", "moonwalk", "--out", clip.to_str().unwrap()]);
    assert!(!o.status.success() && stderr(&o).contains("unknown action family 'moonwalk'"));
}

#[test]
fn preview_writes_pictures_for_a_directed_shot() {
    let dir = temp_dir("preview");
    let shot = dir.join("shot.json");
    let o = cinecam(&["direct", "examples/sitting.json", "--out", shot.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.join("pictures");
    let o = cinecam(&["preview", "examples/sitting.json", "--trajectory", shot.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for name in ["sheet.png", "shot.gif", "topdown.png"] {
        assert!(std::fs::metadata(out.join(name)).unwrap().len() > 1000, "{name}");
    }
    let broken = dir.join("broken.json");
    std::fs::write(&broken, r#"{"format": "cinecam-trajectory", "cameras": [[0, 1, 2, 3, 4]]}"#).unwrap();
    let o = cinecam(&["preview", "examples/lying.json", "--trajectory", broken.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!o.status.success() && stderr(&o).contains("cameras[0]: expected 6 numbers, got 5"), "{}", stderr(&o));
}

#[test]
fn shoot_runs_the_papers_system_with_the_embedded_models() {
    let dir = temp_dir("shoot");
    let o = cinecam(&["shoot", "examples/sitting.json", "--generator", "--seed", "2", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(dir.join("trajectory.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["source"], "psi+generator+guard", "the keep-in-frame guard is on by default");
    assert_eq!(v["cameras"].as_array().unwrap().len(), 150);
    // The summary's guard figures are the per-frame corrections' count and maximum.
    let per_frame: Vec<f64> = v["metrics"].as_array().unwrap().iter().map(|m| m["guard_correction_deg"].as_f64().unwrap()).collect();
    assert_eq!(v["summary"]["guard"]["corrected_frames"].as_u64().unwrap() as usize, per_frame.iter().filter(|c| **c > 0.0).count());
    assert_eq!(v["summary"]["guard"]["largest_correction_deg"].as_f64().unwrap() as f32, per_frame.iter().copied().fold(0.0, f64::max) as f32);
    assert!(v["metrics"].as_array().unwrap().iter().all(|m| m["head_px"].as_array().is_some_and(|h| h.len() == 2)), "the head's pixel in every frame");
    assert!(v["cameras"].as_array().unwrap().iter().flat_map(|c| c.as_array().unwrap()).all(|x| x.as_f64().unwrap().is_finite()));
    for name in ["sheet.png", "shot.gif", "topdown.png"] {
        assert!(dir.join(name).exists(), "{name}");
    }
    let o = cinecam(&["shoot", "examples/sitting.json", "--generator", "--seed", "2", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let again: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(again["cameras"], v["cameras"], "same scene and seed, same trajectory");
    let o = cinecam(&["shoot", "examples/sitting.json", "--generator", "--seed", "2", "--no-guard", "--json"]);
    let raw: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(raw["source"], "psi+generator");
    assert!(raw["summary"].get("guard").is_none() && raw["metrics"][0].get("guard_correction_deg").is_none());
    // The director is the default mover (README, "Status"); --director still names it.
    let o = cinecam(&["shoot", "examples/sitting.json", "--exact", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let rule_based: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(rule_based["source"], "exact+director+guard");
    assert!(rule_based["summary"]["frames_within_3pct_of_third"].as_f64().unwrap() > 0.9);
    // generate and direct run the guard on request, for G alone and for the director or a baseline.
    for (args, source) in [(&["generate", "examples/sitting.json", "--keep-in-frame", "--json"][..], "generator+guard"), (&["direct", "examples/sitting.json", "--baseline", "yu", "--keep-in-frame", "--json"], "yu+guard")] {
        let o = cinecam(args);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["source"], source);
        assert!(v["summary"]["guard"]["corrected_frames"].is_u64(), "{args:?}");
    }
    let o = cinecam(&["shoot", "examples/sitting.json", "--exact", "--director", "--json"]);
    assert_eq!(serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["cameras"], rule_based["cameras"]);
    let o = cinecam(&["shoot", "examples/sitting.json", "--generator", "--model", "no/such.safetensors", "--json"]);
    assert!(!o.status.success() && stderr(&o).contains("cannot read no/such.safetensors"), "{}", stderr(&o));
    let o = cinecam(&["shoot", "examples/sitting.json", "--model", "g.safetensors", "--json"]);
    assert!(!o.status.success() && stderr(&o).contains("add --generator"), "{}", stderr(&o));
}

#[test]
fn eval_shots_measures_every_method_on_a_bvh_and_matches_shoot_and_direct() {
    let dir = temp_dir("eval-shots");
    let (json, out) = (dir.join("shots.json"), dir.join("shots"));
    let o = cinecam(&["eval", "shots", "bindings/testdata/walk.bvh", "--emotions", "0.5,2", "--json", json.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    for method in ["ψ + G", "exact + G", "director", "ψ + director", "Burelli et al.", "Yu et al."] {
        assert!(text.contains(&format!("### {method} (`cinecam ")), "no table for {method} in\n{text}");
    }
    for column in [
        "centre within 3 % of a third",
        "all joints on frame",
        "head on frame",
        "no joint on frame",
        "lead room kept",
        "mean camera speed (m/s)",
        "RMS jerk, position (m/s³)",
        "RMS jerk, angles (°/s³)",
        "shake, position (mm)",
        "shake, angles (°)",
        "largest jump beyond hips (m)",
        "E-monotonicity over E = 0.5, 2",
    ] {
        assert!(text.contains(column), "missing {column} in\n{text}");
    }
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let shots = v["shots"].as_array().unwrap();
    assert_eq!(shots.len(), 6 * 2, "six methods at two emotions");
    let percentages = ["on_third_pct", "all_joints_pct", "head_pct", "no_joint_pct", "lead_room_pct"];
    let non_negative = ["speed_m_s", "jerk_position_m_s3", "jerk_angle_deg_s3", "shake_position_mm", "shake_angle_deg", "jump_beyond_hips_m"];
    let check = |f: &serde_json::Value, what: &str| {
        for key in percentages {
            let x = f.get(key).unwrap_or_else(|| panic!("{what}: {key} missing"));
            if let Some(x) = x.as_f64() {
                assert!((0.0..=100.0).contains(&x), "{what}: {key} = {x}");
            } else {
                assert!(x.is_null() && key == "lead_room_pct", "{what}: {key} = {x}");
            }
        }
        for key in non_negative {
            let x = f[key].as_f64().unwrap_or_else(|| panic!("{what}: {key} missing"));
            assert!(x.is_finite() && x >= 0.0, "{what}: {key} = {x}");
        }
    };
    for s in shots {
        check(&s["figures"], &format!("{} E {}", s["method"], s["emotion"]));
    }
    for method in ["psi+g", "exact+g", "director", "psi+director", "burelli", "yu"] {
        let a = &v["aggregate"][method];
        check(&a["all"], method);
        check(&a["per_emotion"]["0.5"], method);
        assert_eq!(a["monotonicity"]["clips"], 1, "{method}");
        assert!(a["monotonicity"].get("angle_rising").is_some() && a["monotonicity"].get("mean_angle_ratio").is_some(), "{method}");
        assert_eq!(v["monotonicity_per_clip"][method].as_array().unwrap().len(), 1, "{method}");
    }
    assert_eq!(v["clips"][0]["frames"], 40);
    // The trajectories it wrote are the ones `cinecam shoot` / `direct` give on the imported scene.
    let scene = dir.join("walk.json");
    let o = cinecam(&["import", "bindings/testdata/walk.bvh", "--out", scene.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let cameras = |v: &serde_json::Value| -> Vec<f64> { v["cameras"].as_array().unwrap().iter().flat_map(|c| c.as_array().unwrap().iter().map(|x| x.as_f64().unwrap())).collect() };
    for (method, command) in [
        // eval shots measures each mover as it is, so shoot runs without the keep-in-frame guard.
        ("psi+g", &["shoot", "--generator", "--no-guard", "--emotion", "2"][..]),
        ("exact+g", &["shoot", "--exact", "--generator", "--no-guard", "--emotion", "2"]),
        ("director", &["shoot", "--exact", "--no-guard", "--emotion", "2"]),
        ("psi+director", &["shoot", "--no-guard", "--emotion", "2"]),
        ("burelli", &["direct", "--baseline", "burelli", "--emotion", "2"]),
        ("yu", &["direct", "--baseline", "yu", "--emotion", "2"]),
    ] {
        let mut args = command.to_vec();
        args.extend([scene.to_str().unwrap(), "--json"]);
        let o = cinecam(&args);
        assert!(o.status.success(), "{method}: {}", stderr(&o));
        let cli: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let written: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join(format!("walk/{method}_E2.json"))).unwrap()).unwrap();
        assert_eq!(written["source"], cli["source"], "{method}");
        let (a, b) = (cameras(&written), cameras(&cli));
        assert_eq!(a.len(), 40 * 6, "{method}");
        // The scene file rounds joints to 0.01 mm, so allow a little (G carries such a
        // difference through 40 frames to about 1 cm).
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        assert!(worst < 2e-2, "{method}: eval shots and the CLI differ by {worst}");
    }
    assert!(out.join("walk/scene.json").exists());
    let o = cinecam(&["eval", "shots", "bindings/testdata/walk.bvh", "--methods", "director,steadicam"]);
    assert!(!o.status.success() && stderr(&o).contains("unknown method 'steadicam'"), "{}", stderr(&o));
    let o = cinecam(&["eval", "shots", "bindings/testdata/walk.bvh", "--emotions", "0.5,4"]);
    assert!(!o.status.success() && stderr(&o).contains("--emotions"), "{}", stderr(&o));
}

#[test]
fn eval_shots_searches_folders_and_keeps_the_held_out_cmu_clips() {
    let Some(mocap) = shared_mocap() else { return };
    let cmu = mocap.join("cmu");
    let json = temp_dir("eval-shots-cmu").join("cmu.json");
    let o = cinecam(&["eval", "shots", cmu.to_str().unwrap(), "--held-out", "--limit", "2", "--methods", "director,yu", "--emotions", "0.5,3", "--max-frames", "60", "--json", json.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let clips = v["clips"].as_array().unwrap();
    assert!(!clips.is_empty() && clips.len() + v["skipped"].as_array().unwrap().len() == 2, "{v}");
    for c in clips {
        let name = c["name"].as_str().unwrap();
        assert!(name.starts_with("cmu/") && cinecam_tools::eval::shots::held_out_of_training(name), "{name}");
        assert!(c["frames"].as_u64().unwrap() <= 60);
    }
    assert_eq!(v["shots"].as_array().unwrap().len(), clips.len() * 2 * 2);
}
