//! The paper evaluation's statistics behave as defined (fast, tiny inputs).

use cinecam_tools::baselines::burelli;
use cinecam_tools::demo::demo_scene;
use cinecam::director::{DirectorSettings, Emotion, direct};
use cinecam_tools::eval::paper::stats::{Correlations, actor_velocity, camera_velocity, hausdorff, kendall, normalise_columns, pearson, ranks, spatial_hd, spearman};
use cinecam_tools::eval::paper::{BEGIN_MARKER, END_MARKER, aesthetic_stats, data::find_model, replace_section};
use cinecam::{ExactAdjuster, Placement};
use glam::Vec3;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn hausdorff_of_identical_normalised_features_is_zero() {
    let rows: Vec<[f32; 6]> = (0..40).map(|t| std::array::from_fn(|q| ((t * (q + 1)) as f32 * 0.37).sin())).collect();
    let n = normalise_columns(&rows);
    assert_eq!(hausdorff(&n, &n), 0.0);
    // Scaling and shifting a column does not change its normalised form.
    let scaled: Vec<[f32; 6]> = rows.iter().map(|r| std::array::from_fn(|q| 3.0 * r[q] + 2.0)).collect();
    assert!(hausdorff(&n, &normalise_columns(&scaled)) < 1e-5);
}

#[test]
fn hausdorff_is_symmetric_and_takes_the_worst_point() {
    let a = vec![[0.0; 6]];
    let b = vec![[0.0; 6], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]];
    // Every point of a is on b, but b's second point is 1 away from a.
    assert_eq!(hausdorff(&a, &b), 1.0);
    assert_eq!(hausdorff(&b, &a), 1.0);
    assert!(hausdorff(&a, &[]).is_nan());
}

#[test]
fn normalisation_spans_unit_range_and_zeroes_constant_columns() {
    let rows = vec![[1.0, 5.0, 0.0, 0.0, 0.0, 7.0], [3.0, 5.0, 0.0, 0.0, 0.0, 9.0], [2.0, 5.0, 0.0, 0.0, 0.0, 8.0]];
    let n = normalise_columns(&rows);
    assert_eq!(n.iter().map(|r| r[0]).collect::<Vec<_>>(), vec![0.0, 1.0, 0.5]);
    assert!(n.iter().all(|r| r[1] == 0.0), "a constant column becomes 0");
    assert_eq!(n[1][5], 1.0);
}

#[test]
fn correlations_of_monotone_curves() {
    let e = [0.5f32, 0.75, 1.0, 1.5, 2.0];
    let linear: Vec<f32> = e.iter().map(|x| 0.3 * x + 0.1).collect();
    let c = Correlations::of(&e, &linear);
    assert!(close(c.pcc, 1.0) && close(c.srcc, 1.0) && close(c.krcc, 1.0), "{c:?}");
    // Monotone but not linear: ranks agree perfectly, Pearson a little below 1.
    let convex: Vec<f32> = e.iter().map(|x| x.powi(4)).collect();
    let c = Correlations::of(&e, &convex);
    assert!(close(c.srcc, 1.0) && close(c.krcc, 1.0) && c.pcc < 1.0 && c.pcc > 0.9, "{c:?}");
    let falling: Vec<f32> = e.iter().map(|x| 1.0 / x).collect();
    let c = Correlations::of(&e, &falling);
    assert!(close(c.srcc, -1.0) && close(c.krcc, -1.0) && c.pcc < -0.9, "{c:?}");
    // A flat curve shows no relation.
    assert_eq!(Correlations::of(&e, &[0.2; 5]), Correlations::default());
    let mean = Correlations::mean(&[Correlations { pcc: 1.0, srcc: 0.5, krcc: 0.0 }, Correlations { pcc: 0.0, srcc: 0.5, krcc: 1.0 }]);
    assert_eq!((mean.pcc, mean.srcc, mean.krcc), (0.5, 0.5, 0.5));
}

#[test]
fn rank_statistics_with_ties() {
    assert_eq!(ranks(&[3.0, 1.0, 3.0, 2.0]), vec![3.5, 1.0, 3.5, 2.0]);
    let x = [1.0, 2.0, 3.0, 4.0];
    let y = [1.0, 1.0, 2.0, 3.0];
    // τ-b with one tie in y: (5 − 0) / sqrt(6 · 5).
    assert!(close(kendall(&x, &y), 5.0 / 30f64.sqrt()));
    assert!(spearman(&x, &y) > 0.9 && pearson(&x, &y) > 0.9);
}

#[test]
fn a_camera_moving_with_the_actor_has_zero_hd() {
    let scene = demo_scene("standing_talk").expect("a demo scene");
    let base = scene.frames[0];
    let (mut motion, mut cameras) = (Vec::new(), Vec::new());
    for t in 0..60 {
        // An uneven speed so no column is constant; every joint turns with the whole body.
        let s = t as f32 * 0.05 + (t as f32 * 0.3).sin() * 0.1;
        let mut pose = base;
        for j in &mut pose.joints {
            j.position += Vec3::new(s, 0.2 * s, -s);
            j.yaw += 10.0 * s;
            j.pitch += 3.0 * s;
            j.roll -= 2.0 * s;
        }
        motion.push(pose);
        cameras.push(Placement::new(scene.camera.position + Vec3::new(s, 0.2 * s, -s), scene.camera.yaw + 10.0 * s, 3.0 * s, -2.0 * s));
    }
    assert_eq!(actor_velocity(&motion).len(), 59);
    assert_eq!(camera_velocity(&cameras).len(), 59);
    assert!(spatial_hd(&motion, &cameras) < 1e-4, "{}", spatial_hd(&motion, &cameras));
    // A camera that stands still is far from a moving actor.
    let still = vec![scene.camera; 60];
    assert!(spatial_hd(&motion, &still) > 1.0);
}

#[test]
fn angle_rates_are_wrap_safe() {
    let a = Placement::new(Vec3::ZERO, 179.0, 0.0, 0.0);
    let b = Placement::new(Vec3::ZERO, -179.0, 0.0, 0.0);
    let v = camera_velocity(&[a, b]);
    assert!((v[0][3] - 2.0).abs() < 1e-4, "{:?}", v[0]);
}

#[test]
fn baselines_and_director_on_an_example() {
    let scene = demo_scene("walking_past").expect("a demo scene");
    let start = ExactAdjuster::default().adjust(&scene.frames[0], &scene.camera, &scene.intrinsics).unwrap().placement;
    let b = burelli(&scene.frames, &start, &scene.intrinsics).unwrap();
    let hd = spatial_hd(&scene.frames, &b);
    assert!(hd.is_finite() && (0.0..=6f32.sqrt()).contains(&hd), "{hd}");
    let shot = direct(&scene.frames, &Emotion::Constant(1.0), &start, &scene.intrinsics, &DirectorSettings::default()).unwrap();
    let s = aesthetic_stats(&scene.frames, &shot.cameras, &scene.intrinsics);
    assert!(s.centre_on_frame >= 0.99, "{s:?}");
    assert!(s.on_third >= 0.8, "{s:?}");
    assert!(s.mean_rotsft_px <= 60.0, "{s:?}");
}

#[test]
fn the_section_is_replaced_between_markers_only() {
    let doc = "# Results\n\nkept\n";
    let once = replace_section(doc, "## Paper\n\nfirst\n");
    assert!(once.starts_with(doc) && once.contains(BEGIN_MARKER) && once.contains("first") && once.trim_end().ends_with(END_MARKER));
    let twice = replace_section(&format!("{once}\ntrailing\n"), "## Paper\n\nsecond");
    assert!(twice.starts_with(doc) && twice.contains("second") && !twice.contains("first") && twice.ends_with("\ntrailing\n"));
    assert_eq!(replace_section(&twice, "## Paper\n\nsecond"), twice);
}

#[test]
fn models_are_found_in_both_layouts() {
    let dir = std::env::temp_dir().join(format!("cinecam-eval-paper-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("variants")).unwrap();
    std::fs::create_dir_all(dir.join("psi/psi_no_vis")).unwrap();
    std::fs::write(dir.join("variants/plaincam.safetensors"), b"x").unwrap();
    std::fs::write(dir.join("psi/psi_no_vis/psi_no_vis.safetensors"), b"x").unwrap();
    assert_eq!(find_model(&dir, "plaincam"), Some(dir.join("variants/plaincam.safetensors")));
    assert_eq!(find_model(&dir, "psi_no_vis"), Some(dir.join("psi/psi_no_vis/psi_no_vis.safetensors")));
    assert_eq!(find_model(&dir, "emocam"), None);
    std::fs::remove_dir_all(&dir).unwrap();
}
