//! The round-3 ψ set: the users' camera mixture (import full shots, editor cameras), real CMU
//! poses from the training split only, the stored teacher C0*, and the round-2 set unchanged
//! when the mixture is off. Small sizes; the tests that need `../shared/mocap` skip without it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use cinecam::Intrinsics;
use cinecam_tools::dataset::split::clip_split;
use cinecam_tools::dataset::{CameraKind, Dataset, PsiSetConfig, Split, build_psi_set, build_psi_set_with_capture, open_shards};
use cinecam::full_shot::full_shot_camera;
use cinecam::placement::Placement;
use cinecam::pose::{POSE_FLOATS, Pose};
use cinecam_tools::sampling::{EDITOR_FOCAL_MM, valid_shot};
use cinecam::{ExactAdjuster, LineRule};

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("psi-mixture-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn mocap_dir() -> Option<PathBuf> {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).join("../shared/mocap");
    if dir.join("cmu").is_dir() {
        Some(dir)
    } else {
        eprintln!("NOTICE: {} is absent; skipping this shared-mocap test", dir.display());
        None
    }
}

fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap())
        })
        .collect()
}

fn mixed(teacher_band: f32) -> PsiSetConfig {
    PsiSetConfig {
        samples: 1500,
        seed: 3,
        pose_variations: 6,
        shard_samples: 600,
        full_shot_share: 0.3,
        editor_share: 0.3,
        teacher_band,
        ..PsiSetConfig::default()
    }
}

struct Sample {
    pose: Pose,
    camera: Placement,
    focal: f32,
    kind: i32,
    pose_id: i32,
    c0_star: Option<Placement>,
}

fn samples(d: &Dataset, split: Split) -> Vec<Sample> {
    let mut out = Vec::new();
    for e in d.shards(split) {
        let s = d.read(e).unwrap();
        let (pose, camera, focal) = (s.f32("pose").unwrap(), s.f32("camera").unwrap(), s.f32("focal_mm").unwrap());
        let (kind, pose_id) = (s.i32("camera_kind").unwrap(), s.i32("pose_id").unwrap());
        let star = s.f32("c0_star").ok();
        for k in 0..focal.len() {
            let c = |v: &[f32]| Placement::from_array(v[k * 6..k * 6 + 6].try_into().unwrap());
            out.push(Sample {
                pose: Pose::from_flat(&pose[k * POSE_FLOATS..(k + 1) * POSE_FLOATS], "pose").unwrap(),
                camera: c(&camera),
                focal: focal[k],
                kind: kind[k],
                pose_id: pose_id[k],
                c0_star: star.as_ref().map(|s| c(s)),
            });
        }
    }
    out
}

#[test]
fn the_round_2_set_is_unchanged_when_the_mixture_is_off() {
    let dir = scratch("round2");
    let m = build_psi_set(&PsiSetConfig { samples: 500, pose_variations: 6, ..PsiSetConfig::default() }, &dir, &mut |_, _| {}).unwrap();
    let config = m.config.as_object().unwrap();
    for key in ["full_shot_share", "editor_share", "cmu_frames_per_clip", "real_pose_share", "store_teacher", "teacher_band"] {
        assert!(!config.contains_key(key), "{key} would change the round-2 manifest");
    }
    assert!(!m.tensors.iter().any(|t| t.name == "camera_kind" || t.name == "c0_star"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_users_mixture_is_deterministic_and_holds_every_kind_of_camera() {
    let (a, b) = (scratch("mixed-a"), scratch("mixed-b"));
    let m = build_psi_set(&mixed(0.0), &a, &mut |_, _| {}).unwrap();
    build_psi_set(&PsiSetConfig { threads: 1, ..mixed(0.0) }, &b, &mut |_, _| {}).unwrap();
    assert_eq!(files(&a), files(&b), "same seed, any thread count: identical bytes");
    assert_eq!(m.count(Split::Train) + m.count(Split::Test), 1500);
    assert_eq!(m.config["full_shot_share"].as_f64().map(|x| (x * 10.0).round()), Some(3.0));
    let d = open_shards(&a).unwrap();
    let all: Vec<Sample> = [Split::Train, Split::Test].iter().flat_map(|s| samples(&d, *s)).collect();
    let share = |k: CameraKind| all.iter().filter(|s| s.kind == k as i32).count() as f32 / all.len() as f32;
    let full = share(CameraKind::FullShot) + share(CameraKind::FullShotImport);
    assert!((0.25..0.35).contains(&full), "full shots {full}");
    assert!((0.25..0.35).contains(&share(CameraKind::Editor)), "editor {}", share(CameraKind::Editor));
    assert!((0.05..0.11).contains(&share(CameraKind::FullShotImport)), "import's own azimuth: a quarter of the full shots");
    for s in &all {
        let intrinsics = Intrinsics { focal_length_mm: s.focal, ..Intrinsics::default() };
        assert!(valid_shot(&s.pose, &s.camera, &intrinsics), "invalid shot kept");
        if s.kind == CameraKind::FullShotImport as i32 {
            assert_eq!(s.camera, full_shot_camera(&s.pose, &intrinsics, 30.0), "exactly cinecam import's camera");
        }
        if s.kind == CameraKind::Editor as i32 {
            assert!((EDITOR_FOCAL_MM[0]..=EDITOR_FOCAL_MM[1]).contains(&s.focal));
            assert_eq!(s.camera.roll, 0.0);
        }
        assert!(s.c0_star.is_none());
        assert!((s.pose_id as usize) < m.poses.len());
    }
    let _ = (std::fs::remove_dir_all(&a), std::fs::remove_dir_all(&b));
}

#[test]
fn the_stored_teacher_is_the_exact_adjuster_with_its_line_rule() {
    for (cfg, rule) in [
        (PsiSetConfig { samples: 150, ..mixed(1.0) }, LineRule::NearMiddle { band: 1.0 }),
        (PsiSetConfig { samples: 150, store_teacher: true, ..mixed(0.0) }, LineRule::Both),
    ] {
        let dir = scratch("teacher");
        let m = build_psi_set(&cfg, &dir, &mut |_, _| {}).unwrap();
        assert!(m.tensors.iter().any(|t| t.name == "c0_star") && m.tensors.iter().any(|t| t.name == "solved"));
        let d = open_shards(&dir).unwrap();
        let teacher = ExactAdjuster::default().with_line_rule(rule).unwrap();
        let (mut solved, mut n) = (0, 0);
        for s in samples(&d, Split::Train) {
            let intrinsics = Intrinsics { focal_length_mm: s.focal, ..Intrinsics::default() };
            let a = teacher.adjust(&s.pose, &s.camera, &intrinsics).unwrap();
            assert_eq!(Some(a.placement), s.c0_star);
            solved += usize::from(a.solved);
            n += 1;
        }
        assert!(solved * 10 >= n * 8, "{solved} of {n} teacher targets solved");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn real_poses_come_only_from_cmu_clips_of_the_training_split() {
    let Some(mocap) = mocap_dir() else { return };
    let dir = scratch("real");
    let cfg = PsiSetConfig { cmu_frames_per_clip: 3, real_pose_share: 0.5, ..mixed(0.0) };
    assert!(build_psi_set(&cfg, &dir, &mut |_, _| {}).is_err(), "real poses need the mocap root");
    let m = build_psi_set_with_capture(&cfg, Some(&mocap), &dir, &mut |_, _| {}).unwrap();
    assert!(!m.clips.is_empty());
    for c in &m.clips {
        assert!(c.name.starts_with("cmu/"), "{}", c.name);
        assert_eq!(c.split, Split::Train);
        assert_eq!(clip_split(&c.name), Split::Train, "{} is held out of training", c.name);
    }
    let real_labels: Vec<&String> = m.poses.iter().filter(|p| p.starts_with("cmu/")).collect();
    assert!(!real_labels.is_empty());
    assert!(m.poses.iter().all(|p| !p.contains("bandai")));
    for label in &real_labels {
        let clip = label.split('#').next().unwrap();
        assert_eq!(clip_split(clip), Split::Train, "{label}");
    }
    // Every held-out CMU clip is listed as skipped, none is used.
    assert!(m.skipped.iter().any(|s| s.contains("held out of training")));
    assert!(m.sources.iter().any(|s| s.name == "cmu" && s.training_allowed && s.samples > 0));
    let d = open_shards(&dir).unwrap();
    let real = samples(&d, Split::Train).iter().filter(|s| m.poses[s.pose_id as usize].starts_with("cmu/")).count();
    let share = real as f32 / m.count(Split::Train) as f32;
    assert!((0.4..0.6).contains(&share), "real-pose share {share}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_mixtures_are_refused() {
    let dir = scratch("bad");
    for cfg in [
        PsiSetConfig { full_shot_share: 0.7, editor_share: 0.5, ..mixed(0.0) },
        PsiSetConfig { editor_share: -0.1, ..mixed(0.0) },
        PsiSetConfig { real_pose_share: 1.5, ..mixed(0.0) },
        PsiSetConfig { teacher_band: 2.0, ..mixed(0.0) },
    ] {
        assert!(build_psi_set(&cfg, &dir, &mut |_, _| {}).is_err());
    }
}
