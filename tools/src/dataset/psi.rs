//! The ψ set (paper §Dataset, "Samples for training ψ"): rough camera
//! placements on sphere meshes around the actor, paired with typical poses,
//! invalid shots (body centre off frame) filtered out.
//!
//! Candidate `c` is a pure function of (seed, c): pose `c mod P`, mesh node
//! `perm[(c / P) mod N]` (a seeded permutation, so a small set still spreads
//! over the whole mesh), jittered within its cell; after all P × N candidates a
//! new round jitters them afresh. Its split is a hash of `c` alone.
//!
//! Round 3 (issue 13) can mix in the rough cameras users give — `cinecam
//! import`'s full shot and hand-placed editor cameras — and real poses, frames
//! of the CMU clips in the training split. Which camera and which pose a
//! candidate gets is drawn from a second stream seeded by (seed, c), so with
//! the mixture off the set is the round-2 set, byte for byte.

use std::path::Path;

use glam::Vec3;
use serde::Serialize;

use super::manifest::{ClipInfo, FeatureStats, Manifest, Moments, TensorSpec, counts};
use super::sources;
use super::parallel::{parallel_map, thread_count};
use super::shards::{Dtype, ShardWriter, Tensor};
use super::split::{Split, mix, psi_split};
use super::start::body_centre_on_frame;
use cinecam::error::{Error, Result};
use cinecam::intrinsics::Intrinsics;
use crate::motion::pose_bank;
use cinecam::placement::Placement;
use cinecam::pose::{POSE_FLOATS, Pose};
use cinecam::poses::{PoseKind, PoseParams, build_pose};
use cinecam::rng::Rng;
use cinecam::skeleton::Joint;

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PsiSetConfig {
    /// Valid (pose, camera) pairs to write, train and test together.
    pub samples: usize,
    pub seed: u64,
    /// Sphere radii around the actor's centre (metres).
    pub radii_m: Vec<f32>,
    /// Azimuth cells per ring (360° / steps each).
    pub azimuth_steps: usize,
    /// Elevation rings (degrees above the horizontal through the actor's centre).
    pub elevations_deg: Vec<f32>,
    pub focal_lengths_mm: Vec<f32>,
    /// Random `PoseParams` variations added to the 57 bank poses.
    pub pose_variations: usize,
    /// σ of the aiming error in yaw and pitch, as a fraction of the field of view. Wider than
    /// `sampling::random_camera`'s 0.12 so the set also holds actors near the frame's edge
    /// (what ψ must learn to correct) and the validity filter has shots to remove.
    pub aim_error_fov: f32,
    pub shard_samples: usize,
    /// Share of the candidates whose rough camera is `sampling::full_shot_camera` (what
    /// `cinecam import` writes): a quarter at its 30° azimuth, the rest at a uniform azimuth,
    /// the lens drawn from `focal_lengths_mm`. 0 in round 2 (absent from its manifest).
    #[serde(skip_serializing_if = "is_zero")]
    pub full_shot_share: f32,
    /// Share of the candidates whose rough camera is a hand-placed editor camera
    /// (`sampling::editor_camera_draw`: any azimuth, 1.5–8 m, 24–85 mm, aimed at the body
    /// within ±15° yaw / ±10° pitch). The rest of the candidates are sphere-mesh cameras.
    #[serde(skip_serializing_if = "is_zero")]
    pub editor_share: f32,
    /// Real poses: this many evenly spaced frames (frame 0 first) of every CMU clip under
    /// `mocap_root/cmu` whose G/ψ split (`split::clip_split` of `cmu/<path>`) is train, each also
    /// mirrored. Never Bandai, never a held-out CMU clip. 0: none (round 2).
    #[serde(skip_serializing_if = "is_zero_usize")]
    pub cmu_frames_per_clip: usize,
    /// Share of the candidates posed by a real frame (when there are any); the rest cycle
    /// through the procedural poses as in round 2.
    #[serde(skip_serializing_if = "is_zero")]
    pub real_pose_share: f32,
    /// Every sample also stores the exact adjuster's C0* and whether it solved the pair
    /// (`c0_star`, `solved`), ψ's distillation target (round 3). Off in round 2, whose trainer
    /// computes the default adjuster's C0* through the bindings.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub store_teacher: bool,
    /// The stored teacher's line rule: 0 the default (`LineRule::Both`, the nearest line), above 0
    /// `LineRule::NearMiddle { band: teacher_band }`. Setting it stores the teacher.
    #[serde(skip_serializing_if = "is_zero")]
    pub teacher_band: f32,
    /// Worker threads (0: all cores); does not change the output.
    #[serde(skip)]
    pub threads: usize,
}

fn is_zero(x: &f32) -> bool {
    *x == 0.0
}

fn is_zero_usize(x: &usize) -> bool {
    *x == 0
}

/// The round-3 mixture (docs/DATA.md, "ψ set"): 30 % import full shots, 30 % editor cameras,
/// 40 % sphere-mesh cameras; half the candidates posed by real CMU frames (40 per training clip,
/// and their mirror images).
pub const USERS_MIXTURE: (f32, f32, usize, f32) = (0.3, 0.3, 40, 0.5);

/// Which distribution a sample's rough camera came from (`camera_kind` of a mixed set).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(i32)]
pub enum CameraKind {
    Sphere = 0,
    /// `sampling::full_shot_camera` at `cinecam import`'s azimuth, 30°.
    FullShotImport = 1,
    /// `sampling::full_shot_camera` at a uniform azimuth.
    FullShot = 2,
    Editor = 3,
}

/// The full-shot azimuth `cinecam import` uses (`Scene::from_motion`).
pub const IMPORT_AZIMUTH_DEG: f32 = 30.0;
/// Share of the full-shot candidates at the import's own azimuth.
const IMPORT_AZIMUTH_SHARE: f32 = 0.25;
const MIXTURE_SALT: u64 = 0x6d69_7874_7572_6533;

impl Default for PsiSetConfig {
    fn default() -> Self {
        PsiSetConfig {
            samples: 200_000,
            seed: 0,
            radii_m: vec![1.5, 2.5, 4.0, 6.0, 9.0],
            azimuth_steps: 24,
            elevations_deg: vec![-10.0, 0.0, 10.0, 20.0, 30.0, 45.0, 60.0],
            focal_lengths_mm: crate::sampling::FOCAL_LENGTHS_MM.to_vec(),
            pose_variations: 57,
            aim_error_fov: 0.2,
            shard_samples: 16_384,
            full_shot_share: 0.0,
            editor_share: 0.0,
            cmu_frames_per_clip: 0,
            real_pose_share: 0.0,
            store_teacher: false,
            teacher_band: 0.0,
            threads: 0,
        }
    }
}

impl PsiSetConfig {
    /// The default set with the round-3 users' mixture ([`USERS_MIXTURE`]).
    pub fn users_mixture() -> PsiSetConfig {
        let (full_shot_share, editor_share, cmu_frames_per_clip, real_pose_share) = USERS_MIXTURE;
        PsiSetConfig { full_shot_share, editor_share, cmu_frames_per_clip, real_pose_share, ..PsiSetConfig::default() }
    }

    /// Whether any round-3 component is on (the set then has a `camera_kind` tensor).
    pub fn mixed(&self) -> bool {
        self.full_shot_share > 0.0 || self.editor_share > 0.0 || self.cmu_frames_per_clip > 0 || self.teacher()
    }

    /// Whether the samples store the teacher's C0*.
    pub fn teacher(&self) -> bool {
        self.store_teacher || self.teacher_band > 0.0
    }
}

impl PsiSetConfig {
    fn validate(&self) -> Result<()> {
        let positive = |v: &[f32], what: &str| {
            if !v.is_empty() && v.iter().all(|x| x.is_finite() && *x > 0.0) {
                Ok(())
            } else {
                Err(Error::invalid(format!("psi config: {what} must be a non-empty list of positive numbers")))
            }
        };
        positive(&self.radii_m, "radii_m")?;
        positive(&self.focal_lengths_mm, "focal_lengths_mm")?;
        if !(self.aim_error_fov.is_finite() && self.aim_error_fov >= 0.0) {
            return Err(Error::invalid(format!("psi config: aim_error_fov is {}; expected a finite number >= 0", self.aim_error_fov)));
        }
        if self.elevations_deg.is_empty() || self.elevations_deg.iter().any(|e| !e.is_finite() || e.abs() >= 90.0) {
            return Err(Error::invalid("psi config: elevations_deg must be a non-empty list inside (-90, 90)"));
        }
        if self.azimuth_steps == 0 || self.samples == 0 {
            return Err(Error::invalid("psi config: samples and azimuth_steps must be > 0"));
        }
        let share = |x: f32| x.is_finite() && (0.0..=1.0).contains(&x);
        if !(self.teacher_band == 0.0 || (self.teacher_band > 0.0 && self.teacher_band <= 1.0)) {
            return Err(Error::invalid(format!("psi config: teacher_band is {}; expected 0 (none) or a number in (0, 1]", self.teacher_band)));
        }
        if !(share(self.full_shot_share) && share(self.editor_share) && share(self.real_pose_share))
            || self.full_shot_share + self.editor_share > 1.0
        {
            return Err(Error::invalid(format!(
                "psi config: full_shot_share {}, editor_share {} and real_pose_share {} must lie in [0, 1], the first two summing to at most 1",
                self.full_shot_share, self.editor_share, self.real_pose_share
            )));
        }
        Ok(())
    }
}

/// One valid pair.
#[derive(Clone, Copy, Debug)]
struct PsiSample {
    index: u64,
    pose_id: usize,
    pose: Pose,
    camera: Placement,
    focal_mm: f32,
    kind: CameraKind,
    /// The teacher's C0* and whether it solved the pair (`store_teacher` or `teacher_band` > 0).
    c0_star: Option<(Placement, bool)>,
}

/// A node of the sphere mesh: ring, cell and lens.
#[derive(Clone, Copy, Debug)]
struct Node {
    radius: f32,
    azimuth_deg: f32,
    elevation_deg: f32,
    /// Half the gap to the neighbouring rings, for the jitter.
    elevation_half_cell: f32,
    focal_mm: f32,
}

fn mesh(cfg: &PsiSetConfig) -> Vec<Node> {
    let mut rings = cfg.elevations_deg.clone();
    rings.sort_by(f32::total_cmp);
    let half_cell = |i: usize| {
        let gap = |a: usize, b: usize| (rings[b] - rings[a]).abs() * 0.5;
        match (i.checked_sub(1), (i + 1 < rings.len()).then_some(i + 1)) {
            (Some(p), Some(n)) => gap(p, i).min(gap(i, n)),
            (Some(p), None) => gap(p, i),
            (None, Some(n)) => gap(i, n),
            (None, None) => 5.0,
        }
    };
    let mut nodes = Vec::new();
    for &radius in &cfg.radii_m {
        for (e, &elevation_deg) in rings.iter().enumerate() {
            for a in 0..cfg.azimuth_steps {
                for &focal_mm in &cfg.focal_lengths_mm {
                    let azimuth_deg = 360.0 * a as f32 / cfg.azimuth_steps as f32;
                    nodes.push(Node { radius, azimuth_deg, elevation_deg, elevation_half_cell: half_cell(e), focal_mm });
                }
            }
        }
    }
    nodes
}

fn permutation(n: usize, seed: u64) -> Vec<usize> {
    let mut rng = Rng::new(mix(seed, 0x6d65_7368));
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        p.swap(i, rng.below(i + 1));
    }
    p
}

/// The 57 bank poses, then `variations` random postures of every kind, each
/// somewhere on the floor (±2 m) with any heading, as the bank's are.
fn poses(cfg: &PsiSetConfig) -> Vec<(String, Pose)> {
    let mut all = pose_bank();
    for k in 0..cfg.pose_variations {
        let kind = PoseKind::ALL[k % PoseKind::ALL.len()];
        let mut rng = Rng::new(mix(cfg.seed, 0x706f_7365_0000 + k as u64));
        let mut params = PoseParams::random(kind, &mut rng);
        params.ground_position = [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)];
        all.push((format!("variation_{k}_{kind:?}").to_lowercase(), build_pose(&params)));
    }
    all
}

/// The camera of node `node` for `pose`: a point in the node's cell on the
/// sphere around the actor's centre, aimed near the body like a user would
/// (as `sampling::random_camera` does: a point between hips and head, then
/// yaw/pitch errors of σ = `aim_error` × the field of view and σ = 2° of
/// roll), kept at least 0.2 m above the floor.
fn camera(pose: &Pose, node: &Node, intrinsics: &Intrinsics, rng: &mut Rng, azimuth_cell: f32, aim_error: f32) -> Placement {
    let hips = pose.position(Joint::Hips);
    let head = pose.position(Joint::Head);
    let centre = hips.lerp(head, 0.5);
    let azimuth = (node.azimuth_deg + rng.range(-0.5, 0.5) * azimuth_cell).to_radians();
    let elevation = (node.elevation_deg + rng.range(-1.0, 1.0) * node.elevation_half_cell).clamp(-85.0, 85.0).to_radians();
    let radius = node.radius * rng.range(0.9, 1.1);
    let dir = Vec3::new(azimuth.sin() * elevation.cos(), elevation.sin(), azimuth.cos() * elevation.cos());
    let mut position = centre + dir * radius;
    position.y = position.y.max(0.2);
    let target = hips.lerp(head, rng.unit()) + Vec3::new(rng.normal(), rng.normal(), rng.normal()) * 0.08;
    let aim = Placement::looking_at(position, target);
    Placement::new(
        position,
        aim.yaw + rng.normal() * aim_error * intrinsics.horizontal_fov_deg(),
        aim.pitch + rng.normal() * aim_error * intrinsics.vertical_fov_deg(),
        rng.normal() * 2.0,
    )
}

/// The camera keeps this far from every joint (the adjuster's clearance).
const CLEARANCE_M: f32 = crate::sampling::CLEARANCE_M;

/// One draw of the ψ set's sphere-mesh camera for any pose (valid or not): a node of `cfg`'s mesh
/// drawn uniformly, jittered in its cell and aimed as [`build_psi_set`] does. `cinecam eval adjust
/// --cameras sphere` puts these around real poses.
pub fn sphere_camera(pose: &Pose, cfg: &PsiSetConfig, rng: &mut Rng) -> (Placement, Intrinsics) {
    let nodes = mesh(cfg);
    let node = &nodes[rng.below(nodes.len())];
    let intrinsics = Intrinsics { focal_length_mm: node.focal_mm, ..Intrinsics::default() };
    (camera(pose, node, &intrinsics, rng, 360.0 / cfg.azimuth_steps as f32, cfg.aim_error_fov), intrinsics)
}

/// The poses of the set: the procedural ones (bank + variations) first, then the real ones.
struct Poses {
    all: Vec<(String, Pose)>,
    procedural: usize,
}

fn candidate(c: u64, cfg: &PsiSetConfig, poses: &Poses, nodes: &[Node], perm: &[usize]) -> Option<PsiSample> {
    let (p, n) = (poses.procedural as u64, nodes.len() as u64);
    let real = poses.all.len() - poses.procedural;
    // The mixture's own stream, so the sphere candidates draw exactly what they drew in round 2.
    let mut pick = Rng::new(mix(cfg.seed ^ MIXTURE_SALT, c));
    let (u_camera, u_pose) = (pick.unit(), pick.unit());
    let pose_id = if real > 0 && u_pose < cfg.real_pose_share { poses.procedural + pick.below(real) } else { (c % p) as usize };
    let pose = poses.all[pose_id].1;
    let (camera, intrinsics, kind) = if u_camera < cfg.full_shot_share {
        let focal_length_mm = cfg.focal_lengths_mm[pick.below(cfg.focal_lengths_mm.len())];
        let intrinsics = Intrinsics { focal_length_mm, ..Intrinsics::default() };
        let (azimuth, kind) =
            if pick.unit() < IMPORT_AZIMUTH_SHARE { (IMPORT_AZIMUTH_DEG, CameraKind::FullShotImport) } else { (pick.range(0.0, 360.0), CameraKind::FullShot) };
        (cinecam::full_shot::full_shot_camera(&pose, &intrinsics, azimuth), intrinsics, kind)
    } else if u_camera < cfg.full_shot_share + cfg.editor_share {
        let (camera, intrinsics) = crate::sampling::editor_camera_draw(&pose, &mut pick);
        (camera, intrinsics, CameraKind::Editor)
    } else {
        let node = &nodes[perm[((c / p) % n) as usize]];
        let mut rng = Rng::new(mix(cfg.seed, c));
        let intrinsics = Intrinsics { focal_length_mm: node.focal_mm, ..Intrinsics::default() };
        (camera(&pose, node, &intrinsics, &mut rng, 360.0 / cfg.azimuth_steps as f32, cfg.aim_error_fov), intrinsics, CameraKind::Sphere)
    };
    let clear = pose.joints.iter().all(|j| j.position.distance(camera.position) >= CLEARANCE_M);
    if !(clear && body_centre_on_frame(&pose, &camera, &intrinsics)) {
        return None;
    }
    let c0_star = if cfg.teacher() {
        let rule = if cfg.teacher_band > 0.0 { cinecam::adjust::LineRule::NearMiddle { band: cfg.teacher_band } } else { cinecam::adjust::LineRule::Both };
        let teacher = cinecam::adjust::ExactAdjuster::default().with_line_rule(rule).ok()?;
        let a = teacher.adjust(&pose, &camera, &intrinsics).ok()?;
        Some((a.placement, a.solved))
    } else {
        None
    };
    Some(PsiSample { index: c, pose_id, pose, camera, focal_mm: intrinsics.focal_length_mm, kind, c0_star })
}

/// `per_clip` evenly spaced frames (frame 0 first) of every CMU clip in the training split, and
/// each frame mirrored; the clips' manifest records; the files not used and why.
/// Labelled real poses, the clips they came from, and the files not used (with why).
type RealPoses = (Vec<(String, Pose)>, Vec<ClipInfo>, Vec<String>);

fn real_poses(mocap_root: &Path, per_clip: usize, threads: usize) -> Result<RealPoses> {
    let (clips, mut skipped) = sources::import_source_min(mocap_root, sources::CMU, "", 0, threads, |_| None, 1)?;
    let (mut poses, mut infos) = (Vec::new(), Vec::new());
    for clip in clips {
        if clip.info.split != Split::Train {
            skipped.push(format!("{}: {} split, held out of training", clip.info.name, clip.info.split.name()));
            continue;
        }
        let len = clip.frames.len();
        let take = per_clip.min(len);
        for k in 0..take {
            let f = k * len / take;
            let pose = clip.frames[f];
            poses.push((format!("{}#{f}", clip.info.name), pose));
            poses.push((format!("{}#{f}:mirrored", clip.info.name), super::augment::mirror_pose(&pose)));
        }
        infos.push(ClipInfo { id: infos.len(), ..clip.info });
    }
    Ok((poses, infos, skipped))
}

fn encode(s: &[PsiSample]) -> Vec<(&'static str, Tensor)> {
    let mut t = encode_round2(s);
    t.push(("camera_kind", Tensor::i32(vec![s.len()], s.iter().map(|x| x.kind as i32))));
    if s.iter().all(|x| x.c0_star.is_some()) && !s.is_empty() {
        let star = s.iter().flat_map(|x| x.c0_star.map_or([0.0; 6], |c| c.0.to_array()));
        t.push(("c0_star", Tensor::f32(vec![s.len(), 6], star)));
        t.push(("solved", Tensor::i32(vec![s.len()], s.iter().map(|x| i32::from(x.c0_star.is_some_and(|c| c.1))))));
    }
    t
}

fn encode_round2(s: &[PsiSample]) -> Vec<(&'static str, Tensor)> {
    let n = s.len();
    let mut pose = vec![0.0; n * POSE_FLOATS];
    for (x, chunk) in s.iter().zip(pose.chunks_exact_mut(POSE_FLOATS)) {
        x.pose.write_flat(chunk);
    }
    vec![
        ("pose", Tensor::f32(vec![n, POSE_FLOATS], pose)),
        ("camera", Tensor::f32(vec![n, 6], s.iter().flat_map(|x| x.camera.to_array()))),
        ("focal_mm", Tensor::f32(vec![n], s.iter().map(|x| x.focal_mm))),
        ("pose_id", Tensor::i32(vec![n], s.iter().map(|x| x.pose_id as i32))),
        ("index", Tensor::i32(vec![n], s.iter().map(|x| x.index as i32))),
    ]
}

fn tensor_specs(mixed: bool, teacher: bool) -> Vec<TensorSpec> {
    let mut specs = round2_specs();
    if teacher {
        specs.push(TensorSpec::new(
            "c0_star",
            Dtype::F32,
            &[6],
            "the exact adjuster's C0* (psi's distillation target; line rule NearMiddle { band: config.teacher_band } when that is set, else the default), world frame",
        ));
        specs.push(TensorSpec::new("solved", Dtype::I32, &[], "1 if that C0* is on its line with every joint's visibility kept"));
    }
    if mixed {
        specs[3].description = "index into the manifest's poses (0..57: the pose bank, then the variations, then real CMU frames)".into();
        specs.push(TensorSpec::new(
            "camera_kind",
            Dtype::I32,
            &[],
            "where C0 came from: 0 sphere mesh, 1 import's full shot (30 deg), 2 full shot at a random azimuth, 3 hand-placed editor camera",
        ));
    }
    specs
}

fn round2_specs() -> Vec<TensorSpec> {
    vec![
        TensorSpec::new(
            "pose",
            Dtype::F32,
            &[POSE_FLOATS],
            "M0: 21 joints x [x, y, z, yaw, pitch, roll] (src/pose.rs layout), world frame",
        ),
        TensorSpec::new("camera", Dtype::F32, &[6], "rough C0 [x, y, z, yaw, pitch, roll], world frame"),
        TensorSpec::new("focal_mm", Dtype::F32, &[], "focal length; sensor 36 x 24 mm, 1920 x 1080, horizontal gate fit, near clip 0.1 m"),
        TensorSpec::new("pose_id", Dtype::I32, &[], "index into the manifest's poses (0..57: the pose bank)"),
        TensorSpec::new(
            "index",
            Dtype::I32,
            &[],
            "candidate index: the sample is a function of (seed, index) and its split of index alone",
        ),
    ]
}

/// Candidates evaluated between progress reports.
const BATCH: u64 = 1 << 15;

/// Writes the ψ set to `out_dir` (train and test shards and `manifest.json`).
pub fn build_psi_set(cfg: &PsiSetConfig, out_dir: &Path, progress: &mut dyn FnMut(usize, usize)) -> Result<Manifest> {
    build_psi_set_with_capture(cfg, None, out_dir, progress)
}

/// As [`build_psi_set`], with the real poses of `cfg.cmu_frames_per_clip` read from
/// `mocap_root/cmu` (only there; required when that is above 0).
pub fn build_psi_set_with_capture(
    cfg: &PsiSetConfig,
    mocap_root: Option<&Path>,
    out_dir: &Path,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Manifest> {
    cfg.validate()?;
    let threads = thread_count(cfg.threads);
    let (real, clips, skipped) = match (cfg.cmu_frames_per_clip, mocap_root) {
        (0, _) => (Vec::new(), Vec::new(), Vec::new()),
        (k, Some(root)) => real_poses(root, k, threads)?,
        (_, None) => return Err(Error::invalid("psi config: cmu_frames_per_clip > 0 needs the mocap root (../shared/mocap with cmu/)")),
    };
    if cfg.cmu_frames_per_clip > 0 && real.is_empty() {
        return Err(Error::invalid("psi config: no CMU clip of the training split imported"));
    }
    super::prepare_dir(out_dir)?;
    let mut all = poses(cfg);
    let procedural = all.len();
    all.extend(real);
    let poses = Poses { all, procedural };
    let nodes = mesh(cfg);
    let perm = permutation(nodes.len(), cfg.seed);
    let encoder: fn(&[PsiSample]) -> Vec<(&'static str, Tensor)> = if cfg.mixed() { encode } else { encode_round2 };
    let mut writers = [Split::Train, Split::Test].map(|s| ShardWriter::new(out_dir, "psi", s, cfg.shard_samples, encoder));
    let mut real_samples = 0usize;
    let mut moments = [Moments::new(POSE_FLOATS), Moments::new(6), Moments::new(1)];
    let (mut done, mut next) = (0usize, 0u64);
    // A mesh that yields nothing in a whole round never will.
    let round = (poses.all.len() * nodes.len()) as u64;
    while done < cfg.samples {
        if next >= round && done == 0 {
            return Err(Error::invalid("psi config: no candidate of the mesh is a valid shot"));
        }
        // Candidates are taken in index order, so the batch size changes only the work done, never
        // the set: a small set (or one with the teacher's exact adjustment per candidate) evaluates
        // about as many candidates as it keeps.
        let size = BATCH.min((((cfg.samples - done) as u64) * 5 / 4).max(1024));
        let batch = parallel_map(next as usize, (next + size) as usize, threads, |c| candidate(c as u64, cfg, &poses, &nodes, &perm));
        next += size;
        for s in batch.into_iter().flatten().take(cfg.samples - done) {
            let split = psi_split(s.index);
            if split == Split::Train {
                moments[0].add_rows(&s.pose.to_flat());
                moments[1].add_rows(&s.camera.to_array());
                moments[2].add_rows(&[s.focal_mm]);
            }
            real_samples += usize::from(s.pose_id >= poses.procedural);
            writers[usize::from(split == Split::Test)].push(s)?;
            done += 1;
        }
        progress(done, cfg.samples);
    }
    let mut shards = Vec::new();
    for w in writers {
        shards.extend(w.finish()?);
    }
    let normalisation = ["pose", "camera", "focal_mm"].into_iter().map(String::from).zip(moments.iter().map(Moments::stats));
    let manifest = Manifest {
        format: super::manifest::FORMAT.into(),
        set: "psi".into(),
        evaluation_only: false,
        seed: cfg.seed,
        config: serde_json::to_value(cfg).map_err(|e| Error::invalid(e.to_string()))?,
        frame: super::WORLD_FRAME.into(),
        counts: counts(&shards),
        tensors: tensor_specs(cfg.mixed(), cfg.teacher()),
        normalisation: normalisation.collect::<std::collections::BTreeMap<String, FeatureStats>>(),
        sources: {
            let mut s = vec![sources::source_record(sources::PROCEDURAL, poses.procedural, done - real_samples)];
            if !clips.is_empty() {
                s.push(sources::source_record(sources::CMU, clips.len(), real_samples));
            }
            s
        },
        clips,
        poses: poses.all.into_iter().map(|(label, _)| label).collect(),
        skipped,
        shards,
    };
    manifest.write(out_dir)?;
    Ok(manifest)
}
