//! The datasets: determinism, the ψ validity filter and split, the G set's
//! split by clip and its augmentations (mirror, offset), shard round trips,
//! and the real-motion set staying out of training. Sizes are small so the
//! whole file runs in seconds in debug; tests that need `../shared/mocap`
//! skip with a notice when it is absent.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use cinecam::Intrinsics;
use cinecam::composition::{self, CompositionParams};
use cinecam_tools::dataset::augment::{Offset, mirror_placement, mirror_pose};
use cinecam_tools::dataset::shards::{Tensor, read_shard, write_shard};
use cinecam_tools::dataset::split::{clip_split, psi_split};
use cinecam_tools::dataset::{
    AUG_MIRROR, AUG_OFFSET, Dataset, GSetConfig, Manifest, PsiSetConfig, RealSetConfig, Split, build_g_set, build_psi_set,
    build_real_test_set, open_shards,
};
use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};
use cinecam::placement::Placement;
use cinecam::pose::{POSE_FLOATS, Pose, motion_from_flat};
use cinecam::rng::Rng;
use cinecam::skeleton::{JOINT_COUNT, Joint, PARENTS, REST_OFFSETS};
use glam::Vec3;

/// A fresh directory under Cargo's per-target scratch space (never the repository).
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("dataset-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn mocap_dir() -> Option<PathBuf> {
    let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/..")).join("../shared/mocap");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("NOTICE: {} is absent; skipping this shared-mocap test", dir.display());
        None
    }
}

fn small_psi() -> PsiSetConfig {
    PsiSetConfig { samples: 3000, seed: 11, pose_variations: 6, shard_samples: 1000, ..PsiSetConfig::default() }
}

fn small_g() -> GSetConfig {
    GSetConfig { samples: 100, seed: 5, clips_per_family: 1, clip_frames: 150, shard_samples: 16, ..GSetConfig::default() }
}

/// One small G set shared by the tests that only read it.
fn shared_g() -> &'static (PathBuf, Manifest) {
    static G: OnceLock<(PathBuf, Manifest)> = OnceLock::new();
    G.get_or_init(|| {
        let dir = scratch("g-shared");
        let m = build_g_set(&small_g(), None, &dir, &mut |_, _| {}).unwrap();
        (dir, m)
    })
}

/// Every file of a directory, by name, as bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap())
        })
        .collect()
}

/// Every sample of a split as (tensor name → values) concatenated over shards.
fn column_f32(d: &Dataset, split: Split, name: &str) -> Vec<f32> {
    d.shards(split).flat_map(|e| d.read(e).unwrap().f32(name).unwrap()).collect()
}
fn column_i32(d: &Dataset, split: Split, name: &str) -> Vec<i32> {
    d.shards(split).flat_map(|e| d.read(e).unwrap().i32(name).unwrap()).collect()
}

fn body_centre(pose: &Pose, camera: &Placement, focal_mm: f32) -> Option<glam::Vec2> {
    let intrinsics = Intrinsics { focal_length_mm: focal_mm, ..Intrinsics::default() };
    composition::evaluate(pose, camera, &intrinsics, &CompositionParams::default()).body_centre
}

fn placement(v: &[f32]) -> Placement {
    Placement::from_array([v[0], v[1], v[2], v[3], v[4], v[5]])
}

#[test]
fn psi_set_is_deterministic_valid_and_split_by_index() {
    let (a, b) = (scratch("psi-a"), scratch("psi-b"));
    let mut reports = Vec::new();
    let m = build_psi_set(&small_psi(), &a, &mut |done, total| reports.push((done, total))).unwrap();
    build_psi_set(&PsiSetConfig { threads: 1, ..small_psi() }, &b, &mut |_, _| {}).unwrap();
    assert_eq!(files(&a), files(&b), "same seed, any thread count: identical bytes");
    assert_eq!(reports.last(), Some(&(3000, 3000)));
    assert_eq!(m.count(Split::Train) + m.count(Split::Test), 3000);
    let test_share = m.count(Split::Test) as f32 / 3000.0;
    assert!((0.17..0.23).contains(&test_share), "test share {test_share}");
    assert_eq!(m.poses.len(), 57 + 6);
    let d = open_shards(&a).unwrap();
    for split in [Split::Train, Split::Test] {
        let (pose, camera, focal) = (column_f32(&d, split, "pose"), column_f32(&d, split, "camera"), column_f32(&d, split, "focal_mm"));
        let index = column_i32(&d, split, "index");
        for (k, i) in index.iter().enumerate() {
            assert_eq!(psi_split(*i as u64), split, "split is a function of the index");
            let p = Pose::from_flat(&pose[k * POSE_FLOATS..(k + 1) * POSE_FLOATS], "pose").unwrap();
            let c = body_centre(&p, &placement(&camera[k * 6..k * 6 + 6]), focal[k]).expect("a joint on frame");
            assert!((0.0..=1920.0).contains(&c.x) && (0.0..=1080.0).contains(&c.y), "invalid shot kept: {c}");
        }
    }
    let focal: BTreeSet<i32> = column_f32(&d, Split::Train, "focal_mm").iter().map(|f| *f as i32).collect();
    assert_eq!(focal, BTreeSet::from([24, 35, 50, 85]));
    let stats = &m.normalisation["pose"];
    assert_eq!((stats.mean.len(), stats.std.len()), (POSE_FLOATS, POSE_FLOATS));
    assert_eq!(stats.count as usize, m.count(Split::Train));
    let _ = (std::fs::remove_dir_all(&a), std::fs::remove_dir_all(&b));
}

#[test]
fn g_set_is_deterministic() {
    let (dir, _) = shared_g();
    let again = scratch("g-again");
    build_g_set(&GSetConfig { threads: 1, ..small_g() }, None, &again, &mut |_, _| {}).unwrap();
    assert_eq!(files(dir), files(&again), "same seed, any thread count: identical bytes");
    let other = scratch("g-other");
    build_g_set(&GSetConfig { seed: 6, ..small_g() }, None, &other, &mut |_, _| {}).unwrap();
    assert_ne!(files(dir)["manifest.json"], files(&other)["manifest.json"]);
    // Regenerating a smaller set in place leaves no stale shard behind.
    let m = build_g_set(&GSetConfig { samples: 10, ..small_g() }, None, &other, &mut |_, _| {}).unwrap();
    let listed: BTreeSet<String> = m.shards.iter().map(|s| s.file.clone()).chain(["manifest.json".to_string()]).collect();
    assert_eq!(files(&other).into_keys().collect::<BTreeSet<_>>(), listed);
    let _ = (std::fs::remove_dir_all(&again), std::fs::remove_dir_all(&other));
}

#[test]
fn g_set_splits_by_source_clip() {
    let (dir, m) = shared_g();
    let d = open_shards(dir).unwrap();
    let mut clips_of: BTreeMap<Split, BTreeSet<i32>> = BTreeMap::new();
    for split in [Split::Train, Split::Val, Split::Test] {
        let clips = column_i32(&d, split, "clip");
        assert_eq!(clips.len(), m.count(split));
        for c in &clips {
            assert_eq!(m.clips[*c as usize].split, split, "clip {} is in the {:?} split", m.clips[*c as usize].name, split);
            assert_eq!(clip_split(&m.clips[*c as usize].name), split, "split is a function of the clip name");
        }
        clips_of.insert(split, clips.into_iter().collect());
    }
    assert!(clips_of.values().all(|c| !c.is_empty()), "every split has clips: {clips_of:?}");
    assert!(clips_of[&Split::Train].is_disjoint(&clips_of[&Split::Test]), "a test clip is trained on");
    assert!(clips_of[&Split::Train].is_disjoint(&clips_of[&Split::Val]));
    assert!(clips_of[&Split::Val].is_disjoint(&clips_of[&Split::Test]));
    assert_eq!(m.count(Split::Train) + m.count(Split::Val) + m.count(Split::Test), 100);
    // 20 % plain director shots, the rest augmented.
    let augment: Vec<i32> = [Split::Train, Split::Val, Split::Test].iter().flat_map(|s| column_i32(&d, *s, "augment")).collect();
    assert_eq!(augment.iter().filter(|a| **a == 0).count(), 20);
    let emotions: Vec<f32> = [Split::Train, Split::Val, Split::Test].iter().flat_map(|s| column_f32(&d, *s, "emotion")).collect();
    assert!(emotions.iter().all(|e| (0.4..=2.2).contains(e)));
}

/// (augment bits, motion, trajectory, focal length) of one sample.
type Variant = (i32, Vec<Pose>, Vec<Placement>, f32);

/// The shots of one split grouped by base.
fn shots(d: &Dataset, split: Split) -> BTreeMap<i32, Vec<Variant>> {
    let (motion, camera, focal) = (column_f32(d, split, "motion"), column_f32(d, split, "camera"), column_f32(d, split, "focal_mm"));
    let (base, augment) = (column_i32(d, split, "base"), column_i32(d, split, "augment"));
    let mut out: BTreeMap<i32, Vec<_>> = BTreeMap::new();
    let (mf, cf) = (150 * POSE_FLOATS, 150 * 6);
    for k in 0..base.len() {
        let m = motion_from_flat(&motion[k * mf..(k + 1) * mf], "motion").unwrap();
        let c = camera[k * cf..(k + 1) * cf].chunks_exact(6).map(placement).collect();
        out.entry(base[k]).or_default().push((augment[k], m, c, focal[k]));
    }
    out
}

#[test]
fn augmented_shots_keep_the_framing() {
    let (dir, _) = shared_g();
    let d = open_shards(dir).unwrap();
    let mut checked = 0;
    for (_, variants) in shots(&d, Split::Train) {
        let Some(plain) = variants.iter().find(|v| v.0 == 0) else { continue };
        for v in variants.iter().filter(|v| v.0 == AUG_OFFSET || v.0 == AUG_MIRROR) {
            for t in (0..150).step_by(7) {
                let (a, b) = (body_centre(&plain.1[t], &plain.2[t], plain.3), body_centre(&v.1[t], &v.2[t], v.3));
                let (a, b) = (a.unwrap(), b.unwrap());
                let expected = if v.0 == AUG_MIRROR { glam::Vec2::new(1920.0 - a.x, a.y) } else { a };
                assert!((b - expected).length() < 0.5, "augment {}: body centre {b} vs {expected} at frame {t}", v.0);
            }
            checked += 1;
        }
    }
    assert!(checked >= 4, "only {checked} augmented shots checked");
}

#[test]
fn offset_moves_actor_and_camera_rigidly() {
    let mut rng = Rng::new(3);
    for _ in 0..50 {
        let s = cinecam_tools::sampling::random_situation(&mut rng);
        let offset = Offset::random(&mut rng);
        let before = body_centre(&s.pose, &s.camera, s.intrinsics.focal_length_mm).unwrap();
        let after = body_centre(&offset.pose(&s.pose), &offset.camera(&s.camera), s.intrinsics.focal_length_mm).unwrap();
        assert!((before - after).length() < 0.05, "{before} vs {after} under {offset:?}");
        // Rotations turn with the stage: a joint's forward axis turns by the offset's yaw.
        for j in [Joint::Head, Joint::LeftHand, Joint::RightFoot] {
            let f = s.pose.joints[j.index()].rotation() * Vec3::Z;
            let g = offset.pose(&s.pose).joints[j.index()].rotation() * Vec3::Z;
            let turned = glam::Quat::from_rotation_y(offset.yaw_deg.to_radians()) * f;
            assert!((g - turned).length() < 1e-4);
        }
    }
}

/// How well each bone's rotation points along the bone (1 = exactly): the
/// rotation convention holds only if mirroring handles rotations correctly.
fn worst_bone_alignment(p: &Pose) -> f32 {
    (1..JOINT_COUNT)
        .filter_map(|c| {
            let j = PARENTS[c]?;
            let actual = (p.joints[c].position - p.joints[j].position).normalize();
            let predicted = (p.joints[j].rotation() * REST_OFFSETS[c]).normalize();
            Some(actual.dot(predicted))
        })
        .fold(1.0, f32::min)
}

#[test]
fn mirror_twice_is_the_identity_and_swaps_a_right_hand_wave() {
    let right_wave = (0..40)
        .filter_map(|seed| generate_clip(&ClipParams::new(ActionFamily::Wave, seed)).ok())
        .find(|c| {
            let peak = |j: Joint| c.frames.iter().map(|p| p.position(j).y - p.position(Joint::Head).y).fold(f32::MIN, f32::max);
            peak(Joint::RightHand) > 0.0 && peak(Joint::LeftHand) < -0.3
        })
        .expect("a right-hand wave among 40 seeds");
    for p in &right_wave.frames {
        assert_eq!(mirror_pose(&mirror_pose(p)), *p, "mirroring twice gives the same bits");
        let m = mirror_pose(p);
        let flip = |v: Vec3| Vec3::new(-v.x, v.y, v.z);
        assert_eq!(m.position(Joint::LeftHand), flip(p.position(Joint::RightHand)));
        assert_eq!(m.position(Joint::RightToes), flip(p.position(Joint::LeftToes)));
        assert_eq!(m.position(Joint::Head), flip(p.position(Joint::Head)));
        let (before, after) = (worst_bone_alignment(p), worst_bone_alignment(&m));
        assert!(after > before - 1e-4, "mirrored rotations no longer point along the bones: {after} vs {before}");
        // The facing turns as a mirror image does: x flips, z stays.
        let (f, g) = (p.facing(), m.facing());
        assert!((g - flip(f)).length() < 1e-4, "{g} vs mirrored {f}");
    }
    let peak = |frames: &[Pose], j: Joint| frames.iter().map(|p| p.position(j).y).fold(f32::MIN, f32::max);
    let mirrored: Vec<Pose> = right_wave.frames.iter().map(mirror_pose).collect();
    assert!(peak(&mirrored, Joint::LeftHand) > peak(&mirrored, Joint::RightHand) + 0.3, "the wave moved to the left hand");
    let c = Placement::new(Vec3::new(1.0, 1.6, -3.0), 200.5, 12.0, -3.0);
    assert_eq!(mirror_placement(&mirror_placement(&c)), c);
}

#[test]
fn shards_round_trip() {
    let dir = scratch("shard");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("x.safetensors");
    let a: Vec<f32> = (0..24).map(|i| i as f32 * 0.5 - 3.0).collect();
    let b: Vec<i32> = vec![-7, 0, 42, i32::MAX];
    write_shard(&path, &[("a", Tensor::f32(vec![4, 2, 3], a.clone())), ("b", Tensor::i32(vec![4], b.clone()))], "test train").unwrap();
    let s = read_shard(&path).unwrap();
    assert_eq!(s.samples, 4);
    assert_eq!((s.f32("a").unwrap(), s.i32("b").unwrap()), (a, b));
    assert_eq!(s.tensor("a").unwrap().shape, vec![4, 2, 3]);
    assert!(s.f32("b").is_err() && s.tensor("c").is_err());
    // A G shard agrees with its manifest, and its tensors decode to valid scenes.
    let (g, m) = shared_g();
    let d = open_shards(g).unwrap();
    let e = d.shards(Split::Train).next().unwrap();
    let shard = d.read(e).unwrap();
    assert_eq!(shard.tensors.keys().cloned().collect::<BTreeSet<_>>(), m.tensors.iter().map(|t| t.name.clone()).collect());
    let camera = shard.f32("camera").unwrap();
    let c0_star = shard.f32("c0_star").unwrap();
    for (c, s) in camera[..6].iter().zip(&c0_star[..6]) {
        assert!((c - s).abs() < 1.0, "the trajectory starts at C0* (up to the first frame's shake): {c} vs {s}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn evaluation_only_data_is_never_training_data() {
    // A manifest that marks evaluation-only data with a train shard is refused outright.
    let (g, _) = shared_g();
    let tampered = scratch("tampered");
    std::fs::create_dir_all(&tampered).unwrap();
    let mut m = Manifest::read(g).unwrap();
    assert!(open_shards(g).unwrap().training_shards().is_ok());
    m.evaluation_only = true;
    m.write(&tampered).unwrap();
    assert!(open_shards(&tampered).is_err(), "evaluation-only set with train shards must not open");
    let _ = std::fs::remove_dir_all(&tampered);

    let Some(mocap) = mocap_dir() else { return };
    let dir = scratch("real");
    let cfg = RealSetConfig { spatial_emotion: 4, aesthetic: 3, ..RealSetConfig::default() };
    let m = build_real_test_set(&cfg, &mocap, &dir, &mut |_, _| {}).unwrap();
    assert!(m.evaluation_only);
    assert_eq!((m.count(Split::EvalSpatialEmotion), m.count(Split::EvalAesthetic)), (4, 3));
    assert_eq!(m.count(Split::Train) + m.count(Split::Val) + m.count(Split::Test), 0);
    assert!(m.sources.iter().all(|s| !s.training_allowed && s.licence.contains("CC BY-NC 4.0")));
    assert!(m.clips.iter().all(|c| c.name.starts_with("bandai-1/")));
    let d = open_shards(&dir).unwrap();
    let err = d.training_shards().unwrap_err();
    assert!(err.message.contains("evaluation only"), "{}", err.message);
    let motion = column_f32(&d, Split::EvalSpatialEmotion, "motion");
    let c0_star = column_f32(&d, Split::EvalSpatialEmotion, "c0_star");
    let focal = column_f32(&d, Split::EvalSpatialEmotion, "focal_mm");
    for k in 0..4 {
        let first = Pose::from_flat(&motion[k * 150 * POSE_FLOATS..k * 150 * POSE_FLOATS + POSE_FLOATS], "m").unwrap();
        assert!(body_centre(&first, &placement(&c0_star[k * 6..k * 6 + 6]), focal[k]).is_some());
        let lowest = first.joints.iter().map(|j| j.position.y).fold(f32::MAX, f32::min);
        assert!(lowest > -0.05, "floor moved to y = 0 ({lowest})");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn g_set_reads_only_cmu_from_the_mocap_root() {
    let Some(mocap) = mocap_dir() else { return };
    let dir = scratch("g-cmu");
    let cfg = GSetConfig { samples: 200, ..small_g() };
    let m = build_g_set(&cfg, Some(&mocap), &dir, &mut |_, _| {}).unwrap();
    assert!(m.clips.iter().all(|c| c.name.starts_with("procedural/") || c.name.starts_with("cmu/")));
    assert!(m.clips.iter().any(|c| c.source == "cmu"));
    assert!(m.sources.iter().all(|s| s.training_allowed));
    let cmu = m.sources.iter().find(|s| s.name == "cmu").unwrap();
    assert!(cmu.samples > 0 && cmu.licence.contains("mocap.cs.cmu.edu"));
    let _ = std::fs::remove_dir_all(&dir);
}
