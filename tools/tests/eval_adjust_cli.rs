//! `cinecam eval adjust` on real poses: the three camera distributions, the adjustors named,
//! JSON per case, and errors for bad arguments.

use std::path::Path;
use std::process::{Command, Output};

fn cinecam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cinecam")).args(args).current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).output().expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

const CLIP: &str = "bindings/testdata/walk.bvh";

#[test]
fn full_shot_rows_for_psi_and_exact_with_the_import_camera() {
    let o = cinecam(&["eval", "adjust", CLIP, "--cameras", "full-shot", "--frames", "4"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    assert!(out.contains("cameras `full-shot`: 8 cases"), "{out}");
    for row in ["| ψ | import's full shot (30°) | all | 4 |", "| ψ | import's full shot (30°) | frame 0 | 1 |", "| exact | full shot, random azimuth | all | 4 |"] {
        assert!(out.contains(row), "missing {row}:\n{out}");
    }
    assert!(out.contains("ψ: embedded default"), "{out}");
    assert!(out.contains("frame 0 from the import's full shot ends above 120 px on"));
}

#[test]
fn editor_and_sphere_cameras_and_the_json_per_case() {
    let dir = std::env::temp_dir().join(format!("cinecam-eval-adjust-{}", std::process::id()));
    let json = dir.join("cases.json");
    let o = cinecam(&["eval", "adjust", CLIP, "--cameras", "editor", "--frames", "5", "--near-middle-band", "1", "--json", json.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout(&o).contains("| exact, near-middle 1 | editor cameras | all | 5 |"), "{}", stdout(&o));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 5);
    for c in cases {
        assert_eq!(c["cameras"], "editor");
        let f = c["focal_mm"].as_f64().unwrap();
        assert!((24.0..=85.0).contains(&f));
        for name in ["ψ", "exact", "exact, near-middle 1"] {
            assert!(c["adjustors"][name]["after_px"].is_number(), "{c}");
        }
    }
    let o = cinecam(&["eval", "adjust", CLIP, "--cameras", "sphere", "--frames", "3", "--no-exact"]);
    assert!(o.status.success());
    let out = stdout(&o);
    assert!(out.contains("| ψ | sphere-mesh cameras | all | 3 |") && !out.contains("| exact |"), "{out}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn operator_cameras_procedural_families_and_zoom_with_its_guarantees_in_the_json() {
    let dir = std::env::temp_dir().join(format!("cinecam-eval-adjust-zoom-{}", std::process::id()));
    let json = dir.join("cases.json");
    let o = cinecam(&[
        "eval", "adjust", CLIP, "--families", "kneel,stumble_and_fall", "--cameras", "operator", "--frames", "6", "--focal-range", "18,135", "--no-psi", "--json",
        json.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = stdout(&o);
    assert!(out.contains("3 clips") && out.contains("cameras `operator`: 18 cases"), "{out}");
    assert!(out.contains("| exact, zoom 18–135 mm | camera-operator cameras | all | 18 |") && !out.contains("| ψ |"), "{out}");
    assert!(out.contains("The exact adjuster's guarantees") && out.contains("| exact, zoom 18–135 mm | 18 | "), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 18);
    assert!(cases.iter().any(|c| c["clip"] == "procedural:kneel"));
    for c in cases {
        assert_eq!(c["pose"].as_array().unwrap().len(), 126);
        assert_eq!(c["before_visible"].as_array().unwrap().len(), 21);
        let f = c["intrinsics"]["focal_length_mm"].as_f64().unwrap();
        assert!((14.0..=200.0).contains(&f), "{f}");
        for name in ["exact", "exact, zoom 18–135 mm"] {
            let a = &c["adjustors"][name];
            assert_eq!(a["visibility_kept"], true, "{c}");
            assert!(a["method"].is_string() && a["camera_after"].as_array().unwrap().len() == 6, "{a}");
            let after = a["focal_mm_after"].as_f64().unwrap();
            if a["method"] == "zoom + pan/tilt" {
                assert!((18.0..=135.0).contains(&after) && name != "exact", "{a}");
            } else {
                assert_eq!(after, f);
            }
            if a["kept_start"] == false {
                assert!(a["edge_margin_px"].as_f64().unwrap_or(f64::INFINITY) >= 0.5, "{a}");
            }
        }
    }
    // Bad values are refused with the reason.
    for (args, needle) in [
        (vec!["eval", "adjust", CLIP, "--focal-range", "135,18"], "min is larger than max"),
        (vec!["eval", "adjust", CLIP, "--families", "juggle"], "unknown action family 'juggle'"),
        (vec!["eval", "adjust", CLIP, "--no-psi", "--no-exact"], "nothing to evaluate"),
    ] {
        let o = cinecam(&args);
        assert!(!o.status.success(), "{args:?}");
        assert!(String::from_utf8_lossy(&o.stderr).contains(needle), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_are_refused_with_a_reason() {
    for (args, needle) in [
        (vec!["eval", "adjust", CLIP, "--cameras", "drone"], "unknown --cameras 'drone'; expected full-shot, editor, sphere or operator"),
        (vec!["eval", "adjust", CLIP, "--frames", "0"], "invalid value '0' for '--frames <FRAMES>': 0 is not in 1..=108000"),
        (vec!["eval", "adjust", "no/such.bvh"], "no such file or folder"),
        (vec!["eval", "adjust", CLIP, "--adjustor", "no/such.safetensors"], "cannot read no/such.safetensors"),
        (vec!["eval", "adjust", CLIP, "--near-middle-band", "2"], "band is 2"),
    ] {
        let o = cinecam(&args);
        assert!(!o.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn help_has_examples_and_the_synthetic_benchmark_still_runs() {
    let o = cinecam(&["eval", "adjust", "--help"]);
    let help = stdout(&o);
    assert!(help.contains("cinecam eval adjust ../shared/mocap/bandai-1/data --cameras editor") && help.contains("--cameras"), "{help}");
    let o = cinecam(&["eval", "adjust", "--pairs", "20", "--seed", "2"]);
    assert!(o.status.success());
    assert!(stdout(&o).contains("Benchmark set: 20 seeded (pose, camera) pairs, seed 2"));
    // With a focal range the benchmark runs twice: default options, then zoom allowed.
    let o = cinecam(&["eval", "adjust", "--pairs", "20", "--seed", "2", "--focal-range", "18,135"]);
    let out = stdout(&o);
    assert!(o.status.success() && out.matches("Benchmark set: 20 seeded").count() == 2, "{out}");
    assert!(out.contains("With zoom: focal_range_mm = [18, 135].") && out.contains("zoom (18–135 mm) or translation"), "{out}");
    assert!(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).join(CLIP).is_file());
}
