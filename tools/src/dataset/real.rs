//! The real-motion test set: screenplays cut from the Bandai Namco Research
//! Motion Dataset 1 (CC BY-NC 4.0), for evaluation only. As in the paper:
//! 37 screenplays for the spatial and emotion studies (E = 1; the emotion
//! study replays them at E ∈ {0.5, 0.75, 1, 1.5, 2}) and 24 others for the
//! aesthetic study, each on its own stage (the scene turned and moved).
//!
//! The manifest says `evaluation_only: true`, its splits are `eval_*` (never
//! train/val/test), its source says `training_allowed: false`, and
//! [`super::Dataset::training_shards`] refuses it.

use std::collections::BTreeMap;
use std::path::Path;

use serde::Serialize;

use super::augment::Offset;
use super::manifest::{Manifest, TensorSpec, counts};
use super::parallel::thread_count;
use super::shards::{Dtype, ShardWriter, Tensor};
use super::sources::{self, BANDAI, SourceClip, TYPICAL_EMOTIONS};
use super::split::{Split, mix};
use super::start::random_start;
use cinecam::adjust::ExactAdjuster;
use cinecam::error::{Error, Result};
use crate::motion::WINDOW_FRAMES;
use cinecam::placement::Placement;
use cinecam::pose::{POSE_FLOATS, Pose};
use cinecam::rng::Rng;

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RealSetConfig {
    pub seed: u64,
    /// Screenplays for the spatial and emotion studies.
    pub spatial_emotion: usize,
    /// Screenplays for the aesthetic study (other clips where there are enough).
    pub aesthetic: usize,
    /// The emotions the emotion study replays each spatial screenplay at.
    pub study_emotions: Vec<f32>,
    #[serde(skip)]
    pub threads: usize,
}

impl Default for RealSetConfig {
    fn default() -> Self {
        RealSetConfig { seed: 0, spatial_emotion: 37, aesthetic: 24, study_emotions: TYPICAL_EMOTIONS.to_vec(), threads: 0 }
    }
}

#[derive(Clone, Debug)]
struct Screenplay {
    motion: Vec<Pose>,
    c0: Placement,
    c0_star: Placement,
    focal_mm: f32,
    clip: usize,
    window_start: usize,
    solved: bool,
}

/// `dataset-1_<content>_<style>_<take>.bvh` → `content=<content> style=<style>`.
fn labels(file: &Path) -> Option<String> {
    let stem = file.file_stem()?.to_str()?;
    let parts: Vec<&str> = stem.split('_').collect();
    (parts.len() >= 4).then(|| format!("content={} style={}", parts[1], parts[2]))
}

/// Clips in a seeded order that visits every content label in turn, so the
/// screenplays cover walks, runs, bows, waves, punches ... rather than 30 walks.
fn varied_order(clips: &[SourceClip], seed: u64) -> Vec<usize> {
    let mut by_content: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
    for (i, c) in clips.iter().enumerate() {
        let content = c.info.labels.as_deref().and_then(|l| l.split(' ').next()).unwrap_or("");
        by_content.entry(content).or_default().push(i);
    }
    let mut rng = Rng::new(mix(seed, 0x6261_6e64));
    let mut queues: Vec<std::collections::VecDeque<usize>> = by_content
        .into_values()
        .map(|mut g| {
            for i in (1..g.len()).rev() {
                g.swap(i, rng.below(i + 1));
            }
            g.into()
        })
        .collect();
    let mut order = Vec::with_capacity(clips.len());
    while order.len() < clips.len() {
        for q in &mut queues {
            order.extend(q.pop_front());
        }
    }
    order
}

fn encode(s: &[Screenplay]) -> Vec<(&'static str, Tensor)> {
    let n = s.len();
    let mut motion = vec![0.0; n * WINDOW_FRAMES * POSE_FLOATS];
    for (p, chunk) in s.iter().flat_map(|x| &x.motion).zip(motion.chunks_exact_mut(POSE_FLOATS)) {
        p.write_flat(chunk);
    }
    vec![
        ("motion", Tensor::f32(vec![n, WINDOW_FRAMES, POSE_FLOATS], motion)),
        ("c0", Tensor::f32(vec![n, 6], s.iter().flat_map(|x| x.c0.to_array()))),
        ("c0_star", Tensor::f32(vec![n, 6], s.iter().flat_map(|x| x.c0_star.to_array()))),
        ("emotion", Tensor::f32(vec![n], s.iter().map(|_| 1.0))),
        ("focal_mm", Tensor::f32(vec![n], s.iter().map(|x| x.focal_mm))),
        ("clip", Tensor::i32(vec![n], s.iter().map(|x| x.clip as i32))),
        ("window_start", Tensor::i32(vec![n], s.iter().map(|x| x.window_start as i32))),
        ("solved", Tensor::i32(vec![n], s.iter().map(|x| i32::from(x.solved)))),
    ]
}

fn tensor_specs() -> Vec<TensorSpec> {
    vec![
        TensorSpec::new(
            "motion",
            Dtype::F32,
            &[WINDOW_FRAMES, POSE_FLOATS],
            "M: 150 frames (30 fps) of real motion, world frame, floor y = 0",
        ),
        TensorSpec::new("c0", Dtype::F32, &[6], "the rough start camera C0"),
        TensorSpec::new("c0_star", Dtype::F32, &[6], "C0* (exact adjustment of C0)"),
        TensorSpec::new("emotion", Dtype::F32, &[], "E = 1 (the emotion study replays the spatial screenplays at config.study_emotions)"),
        TensorSpec::new("focal_mm", Dtype::F32, &[], "focal length; sensor 36 x 24 mm, 1920 x 1080, horizontal gate fit"),
        TensorSpec::new("clip", Dtype::I32, &[], "source clip id (manifest.clips)"),
        TensorSpec::new("window_start", Dtype::I32, &[], "first frame of the window in its clip"),
        TensorSpec::new("solved", Dtype::I32, &[], "1 if the adjuster reached the thirds line with visibility kept"),
    ]
}

/// Writes the real-motion evaluation set from `mocap_root/bandai-1/data`.
pub fn build_real_test_set(
    cfg: &RealSetConfig,
    mocap_root: &Path,
    out_dir: &Path,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Manifest> {
    let total = cfg.spatial_emotion + cfg.aesthetic;
    if total == 0 {
        return Err(Error::invalid("real set config: no screenplays requested"));
    }
    super::prepare_dir(out_dir)?;
    let (all, skipped) = sources::import_source(mocap_root, BANDAI, "data", 0, thread_count(cfg.threads), labels)?;
    if all.is_empty() {
        return Err(Error::invalid(format!("{}: no Bandai clip has a full {WINDOW_FRAMES}-frame window", mocap_root.display())));
    }
    let order = varied_order(&all, cfg.seed);
    let adjuster = ExactAdjuster::default();
    let mut writers = [Split::EvalSpatialEmotion, Split::EvalAesthetic].map(|s| ShardWriter::new(out_dir, "real", s, total, encode));
    // Clips in order of first use, renumbered, each labelled with the study that used it first.
    let mut used: Vec<(usize, Split)> = Vec::new();
    for i in 0..total {
        let split = if i < cfg.spatial_emotion { Split::EvalSpatialEmotion } else { Split::EvalAesthetic };
        let source = order[i % order.len()];
        let clip = &all[source];
        let id = used.iter().position(|(s, _)| *s == source).unwrap_or_else(|| {
            used.push((source, split));
            used.len() - 1
        });
        let mut rng = Rng::new(mix(cfg.seed, 0x7265_616c_0000 + i as u64));
        let window_start = rng.below(clip.frames.len() - WINDOW_FRAMES + 1);
        let mut motion = clip.frames[window_start..window_start + WINDOW_FRAMES].to_vec();
        let start = random_start(&motion[0], &adjuster, &mut rng).map_err(|e| e.context(&clip.info.name))?;
        let (mut c0, mut c0_star) = (start.c0, start.c0_star);
        if split == Split::EvalAesthetic {
            let stage = Offset::random(&mut rng);
            motion = motion.iter().map(|p| stage.pose(p)).collect();
            (c0, c0_star) = (stage.camera(&c0), stage.camera(&c0_star));
        }
        let s =
            Screenplay { motion, c0, c0_star, focal_mm: start.intrinsics.focal_length_mm, clip: id, window_start, solved: start.solved };
        writers[usize::from(split == Split::EvalAesthetic)].push(s)?;
        progress(i + 1, total);
    }
    let mut shards = Vec::new();
    for w in writers {
        shards.extend(w.finish()?);
    }
    let clips = used
        .iter()
        .enumerate()
        .map(|(id, (source, split))| {
            let mut info = all[*source].info.clone();
            info.id = id;
            info.split = *split;
            info
        })
        .collect::<Vec<_>>();
    let manifest = Manifest {
        format: super::manifest::FORMAT.into(),
        set: "real".into(),
        evaluation_only: true,
        seed: cfg.seed,
        config: serde_json::to_value(cfg).map_err(|e| Error::invalid(e.to_string()))?,
        frame: super::WORLD_FRAME.into(),
        counts: counts(&shards),
        tensors: tensor_specs(),
        normalisation: BTreeMap::new(),
        sources: vec![sources::source_record(BANDAI, clips.len(), total)],
        clips,
        poses: Vec::new(),
        skipped,
        shards,
    };
    manifest.write(out_dir)?;
    Ok(manifest)
}
