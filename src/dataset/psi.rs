//! The ψ set (paper §Dataset, "Samples for training ψ"): rough camera
//! placements on sphere meshes around the actor, paired with typical poses,
//! invalid shots (body centre off frame) filtered out.
//!
//! Candidate `c` is a pure function of (seed, c): pose `c mod P`, mesh node
//! `perm[(c / P) mod N]` (a seeded permutation, so a small set still spreads
//! over the whole mesh), jittered within its cell; after all P × N candidates a
//! new round jitters them afresh. Its split is a hash of `c` alone.

use std::path::Path;

use glam::Vec3;
use serde::Serialize;

use super::manifest::{FeatureStats, Manifest, Moments, TensorSpec, counts};
use super::parallel::{parallel_map, thread_count};
use super::shards::{Dtype, ShardWriter, Tensor};
use super::split::{Split, mix, psi_split};
use super::start::body_centre_on_frame;
use crate::error::{Error, Result};
use crate::intrinsics::Intrinsics;
use crate::motion::pose_bank;
use crate::placement::Placement;
use crate::pose::{POSE_FLOATS, Pose};
use crate::poses::{PoseKind, PoseParams, build_pose};
use crate::rng::Rng;
use crate::skeleton::Joint;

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
    /// Worker threads (0: all cores); does not change the output.
    #[serde(skip)]
    pub threads: usize,
}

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
            threads: 0,
        }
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
const CLEARANCE_M: f32 = 0.25;

fn candidate(c: u64, cfg: &PsiSetConfig, poses: &[(String, Pose)], nodes: &[Node], perm: &[usize]) -> Option<PsiSample> {
    let (p, n) = (poses.len() as u64, nodes.len() as u64);
    let pose_id = (c % p) as usize;
    let node = &nodes[perm[((c / p) % n) as usize]];
    let pose = poses[pose_id].1;
    let mut rng = Rng::new(mix(cfg.seed, c));
    let intrinsics = Intrinsics { focal_length_mm: node.focal_mm, ..Intrinsics::default() };
    let camera = camera(&pose, node, &intrinsics, &mut rng, 360.0 / cfg.azimuth_steps as f32, cfg.aim_error_fov);
    let clear = pose.joints.iter().all(|j| j.position.distance(camera.position) >= CLEARANCE_M);
    (clear && body_centre_on_frame(&pose, &camera, &intrinsics)).then_some(PsiSample {
        index: c,
        pose_id,
        pose,
        camera,
        focal_mm: node.focal_mm,
    })
}

fn encode(s: &[PsiSample]) -> Vec<(&'static str, Tensor)> {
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

fn tensor_specs() -> Vec<TensorSpec> {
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
    cfg.validate()?;
    super::prepare_dir(out_dir)?;
    let threads = thread_count(cfg.threads);
    let poses = poses(cfg);
    let nodes = mesh(cfg);
    let perm = permutation(nodes.len(), cfg.seed);
    let mut writers = [Split::Train, Split::Test].map(|s| ShardWriter::new(out_dir, "psi", s, cfg.shard_samples, encode));
    let mut moments = [Moments::new(POSE_FLOATS), Moments::new(6), Moments::new(1)];
    let (mut done, mut next) = (0usize, 0u64);
    // A mesh that yields nothing in a whole round never will.
    let round = (poses.len() * nodes.len()) as u64;
    while done < cfg.samples {
        if next >= round && done == 0 {
            return Err(Error::invalid("psi config: no candidate of the mesh is a valid shot"));
        }
        let batch = parallel_map(next as usize, (next + BATCH) as usize, threads, |c| candidate(c as u64, cfg, &poses, &nodes, &perm));
        next += BATCH;
        for s in batch.into_iter().flatten().take(cfg.samples - done) {
            let split = psi_split(s.index);
            if split == Split::Train {
                moments[0].add_rows(&s.pose.to_flat());
                moments[1].add_rows(&s.camera.to_array());
                moments[2].add_rows(&[s.focal_mm]);
            }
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
        tensors: tensor_specs(),
        normalisation: normalisation.collect::<std::collections::BTreeMap<String, FeatureStats>>(),
        sources: vec![super::sources::source_record(super::sources::PROCEDURAL, poses.len(), done)],
        clips: Vec::new(),
        poses: poses.into_iter().map(|(label, _)| label).collect(),
        skipped: Vec::new(),
        shards,
    };
    manifest.write(out_dir)?;
    Ok(manifest)
}
