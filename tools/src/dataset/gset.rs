//! The G set (paper §Dataset, "Samples for training G"): 5-second windows of
//! motion M with an emotion E and an adjusted start C0*, and the reference
//! director's trajectory C as the ground truth, standing in for the artists.
//!
//! Every base sample (a window, E, C0 → C0*, a random artist style and seed)
//! gives five samples, so 20 % are plain director shots and the rest are
//! augmented as the paper did:
//! 1. plain;
//! 2. offset: motion, C0, C0* and C turned about +Y and moved on the floor together;
//! 3. mirrored: left ↔ right (X mirrored, Left*/Right* joints swapped);
//! 4. emotion: the director re-run on the same motion and C0* with another E,
//!    labelled with that E (amplitude follows E exactly as the teacher styles it);
//! 5. all three: the emotion variant, mirrored, then offset.
//!
//! Splits are by source clip (`split::clip_split`), so no window of a test
//! clip, nor any augmented copy of one, is ever in train.

use std::path::Path;

use serde::Serialize;

use super::augment::{Offset, mirror_placement, mirror_pose};
use super::manifest::{ClipInfo, FeatureStats, Manifest, Moments, TensorSpec, counts};
use super::parallel::{parallel_map, thread_count};
use super::shards::{Dtype, ShardWriter, Tensor};
use super::sources::{self, CMU, PROCEDURAL, SourceClip, draw_emotion, window_starts};
use super::split::{Split, mix};
use super::start::random_start;
use cinecam::adjust::ExactAdjuster;
use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
use cinecam::error::{Error, Result};
use crate::motion::WINDOW_FRAMES;
use cinecam::placement::Placement;
use cinecam::pose::{POSE_FLOATS, Pose};
use cinecam::rng::Rng;

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GSetConfig {
    /// Samples to write (plain and augmented, all splits).
    pub samples: usize,
    pub seed: u64,
    /// Procedural clips per action family (each with its own seed and emotion).
    pub clips_per_family: usize,
    /// Length of each procedural clip (frames at 30 fps).
    pub clip_frames: usize,
    /// Window strides (frames) in procedural and in CMU clips.
    pub procedural_stride: usize,
    pub cmu_stride: usize,
    pub shard_samples: usize,
    /// Worker threads (0: all cores); does not change the output.
    #[serde(skip)]
    pub threads: usize,
}

impl Default for GSetConfig {
    fn default() -> Self {
        GSetConfig {
            samples: 25_000,
            seed: 0,
            clips_per_family: 14,
            clip_frames: 300,
            procedural_stride: 75,
            cmu_stride: 15,
            shard_samples: 1024,
            threads: 0,
        }
    }
}

/// Bits of the `augment` tensor.
pub const AUG_OFFSET: i32 = 1;
pub const AUG_MIRROR: i32 = 2;
pub const AUG_EMOTION: i32 = 4;
/// Samples per base: plain, offset, mirror, emotion, all three.
pub const VARIANTS: usize = 5;

/// A shot: the motion window, the rough and adjusted start cameras and the trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Shot {
    pub motion: Vec<Pose>,
    pub c0: Placement,
    pub c0_star: Placement,
    pub cameras: Vec<Placement>,
}

impl Shot {
    pub fn mirrored(&self) -> Shot {
        Shot {
            motion: self.motion.iter().map(mirror_pose).collect(),
            c0: mirror_placement(&self.c0),
            c0_star: mirror_placement(&self.c0_star),
            cameras: self.cameras.iter().map(mirror_placement).collect(),
        }
    }

    pub fn offset(&self, o: &Offset) -> Shot {
        Shot {
            motion: self.motion.iter().map(|p| o.pose(p)).collect(),
            c0: o.camera(&self.c0),
            c0_star: o.camera(&self.c0_star),
            cameras: self.cameras.iter().map(|c| o.camera(c)).collect(),
        }
    }
}

#[derive(Clone, Debug)]
struct GSample {
    shot: Shot,
    emotion: f32,
    focal_mm: f32,
    clip: usize,
    window_start: usize,
    base: usize,
    augment: i32,
    style: usize,
    solved: bool,
}

/// A window of a clip.
#[derive(Clone, Copy, Debug)]
struct Window {
    clip: usize,
    start: usize,
}

/// Another emotion at least 0.25 away, so the amplitude change is real.
fn other_emotion(e: f32, rng: &mut Rng) -> f32 {
    for _ in 0..16 {
        let e2 = draw_emotion(rng);
        if (e2 - e).abs() >= 0.25 {
            return e2;
        }
    }
    if e < 1.3 { e + 0.5 } else { e - 0.5 }
}

const START_TRIES: usize = 8;

fn base_samples(base: usize, w: Window, clip: &SourceClip, seed: u64, variants: usize, adjuster: &ExactAdjuster) -> Result<Vec<GSample>> {
    let mut rng = Rng::new(mix(seed, 0x6773_6574_0000_0000 ^ base as u64));
    let motion = &clip.frames[w.start..w.start + WINDOW_FRAMES];
    let emotion = clip.info.motion_emotion.unwrap_or_else(|| draw_emotion(&mut rng));
    let style_index = rng.below(StyleKind::ALL.len());
    let settings =
        DirectorSettings { style: Style::random(StyleKind::ALL[style_index], &mut rng), seed: rng.next_u64(), ..Default::default() };
    let mut last_error = None;
    for _ in 0..START_TRIES {
        let start = random_start(&motion[0], adjuster, &mut rng)?;
        let shoot = |e: f32| direct(motion, &Emotion::Constant(e), &start.c0_star, &start.intrinsics, &settings);
        let other = other_emotion(emotion, &mut rng);
        let (plain, tense) = match (shoot(emotion), shoot(other)) {
            (Ok(a), Ok(b)) => ((a, emotion), (b, other)),
            (Err(e), _) | (_, Err(e)) => {
                last_error = Some(e);
                continue;
            }
        };
        let shot = |cameras| Shot { motion: motion.to_vec(), c0: start.c0, c0_star: start.c0_star, cameras };
        let plain_shot = shot(plain.0.cameras);
        let emotion_shot = shot(tense.0.cameras);
        let (o1, o2) = (Offset::random(&mut rng), Offset::random(&mut rng));
        let variants_all = [
            (plain_shot.clone(), plain.1, 0),
            (plain_shot.offset(&o1), plain.1, AUG_OFFSET),
            (plain_shot.mirrored(), plain.1, AUG_MIRROR),
            (emotion_shot.clone(), tense.1, AUG_EMOTION),
            (emotion_shot.mirrored().offset(&o2), tense.1, AUG_OFFSET | AUG_MIRROR | AUG_EMOTION),
        ];
        return Ok(variants_all
            .into_iter()
            .take(variants)
            .map(|(shot, emotion, augment)| GSample {
                shot,
                emotion,
                focal_mm: start.intrinsics.focal_length_mm,
                clip: w.clip,
                window_start: w.start,
                base,
                augment,
                style: style_index,
                solved: start.solved,
            })
            .collect());
    }
    Err(last_error.unwrap_or_else(|| Error::invalid("no start camera")).context(format!("G base sample {base} ({})", clip.info.name)))
}

fn encode(s: &[GSample]) -> Vec<(&'static str, Tensor)> {
    let n = s.len();
    let t = WINDOW_FRAMES;
    let mut motion = vec![0.0; n * t * POSE_FLOATS];
    for (x, chunk) in s.iter().flat_map(|x| &x.shot.motion).zip(motion.chunks_exact_mut(POSE_FLOATS)) {
        x.write_flat(chunk);
    }
    let int = |f: fn(&GSample) -> i32| Tensor::i32(vec![n], s.iter().map(f));
    vec![
        ("motion", Tensor::f32(vec![n, t, POSE_FLOATS], motion)),
        ("camera", Tensor::f32(vec![n, t, 6], s.iter().flat_map(|x| x.shot.cameras.iter().flat_map(Placement::to_array)))),
        ("c0", Tensor::f32(vec![n, 6], s.iter().flat_map(|x| x.shot.c0.to_array()))),
        ("c0_star", Tensor::f32(vec![n, 6], s.iter().flat_map(|x| x.shot.c0_star.to_array()))),
        ("emotion", Tensor::f32(vec![n], s.iter().map(|x| x.emotion))),
        ("focal_mm", Tensor::f32(vec![n], s.iter().map(|x| x.focal_mm))),
        ("clip", int(|x| x.clip as i32)),
        ("window_start", int(|x| x.window_start as i32)),
        ("base", int(|x| x.base as i32)),
        ("augment", int(|x| x.augment)),
        ("style", int(|x| x.style as i32)),
        ("solved", int(|x| i32::from(x.solved))),
    ]
}

fn tensor_specs() -> Vec<TensorSpec> {
    let t = WINDOW_FRAMES;
    vec![
        TensorSpec::new(
            "motion",
            Dtype::F32,
            &[t, POSE_FLOATS],
            "M: 150 frames (30 fps) x 21 joints x [x, y, z, yaw, pitch, roll], world frame, floor y = 0",
        ),
        TensorSpec::new(
            "camera",
            Dtype::F32,
            &[t, 6],
            "ground-truth C from the reference director; angles unwrapped (continuous); C[0] is c0_star plus the first frame of the style's shake",
        ),
        TensorSpec::new("c0", Dtype::F32, &[6], "the rough start camera C0 before adjustment"),
        TensorSpec::new("c0_star", Dtype::F32, &[6], "C0*: C0 after the exact aesthetic adjustment (src/adjust.rs)"),
        TensorSpec::new("emotion", Dtype::F32, &[], "E > 0 (1 neutral, < 1 relaxed, > 1 tense), constant over the window"),
        TensorSpec::new("focal_mm", Dtype::F32, &[], "focal length; sensor 36 x 24 mm, 1920 x 1080, horizontal gate fit"),
        TensorSpec::new("clip", Dtype::I32, &[], "source clip id (manifest.clips), the unit of the split"),
        TensorSpec::new("window_start", Dtype::I32, &[], "first frame of the window in its clip"),
        TensorSpec::new("base", Dtype::I32, &[], "base sample the sample was made from (its plain variant has augment 0)"),
        TensorSpec::new("augment", Dtype::I32, &[], "bits: 1 offset, 2 mirror, 4 emotion (director re-run with another E); 0 plain"),
        TensorSpec::new("style", Dtype::I32, &[], "artist style index into director::StyleKind::ALL"),
        TensorSpec::new("solved", Dtype::I32, &[], "1 if the adjuster put the body centre on its thirds line with visibility kept"),
    ]
}

/// Every window of every clip (procedural and CMU at their own strides) in
/// a fixed, seeded order; base samples cycle through it, so every window is
/// used before any is used twice.
fn window_order(clips: &[SourceClip], cfg: &GSetConfig) -> Vec<Window> {
    let mut w: Vec<Window> = clips
        .iter()
        .enumerate()
        .flat_map(|(i, c)| {
            let stride = if c.info.source == CMU { cfg.cmu_stride } else { cfg.procedural_stride };
            window_starts(&c.frames, stride).into_iter().map(move |start| Window { clip: i, start })
        })
        .collect();
    let mut rng = Rng::new(mix(cfg.seed, 0x6f72_6465_72));
    for i in (1..w.len()).rev() {
        w.swap(i, rng.below(i + 1));
    }
    w
}

/// Base samples computed between progress reports (bounds the memory held).
const BATCH: usize = 128;

/// Writes the G set: train/val/test shards and `manifest.json`. `mocap_root`
/// (e.g. `../shared/mocap`) adds the CMU clips under `cmu/`; nothing else
/// under it is read.
pub fn build_g_set(
    cfg: &GSetConfig,
    mocap_root: Option<&Path>,
    out_dir: &Path,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Manifest> {
    if cfg.samples == 0 || cfg.clips_per_family == 0 || cfg.clip_frames < WINDOW_FRAMES || cfg.procedural_stride == 0 || cfg.cmu_stride == 0
    {
        return Err(Error::invalid(format!(
            "G config: samples, clips_per_family and strides must be > 0 and clip_frames >= {WINDOW_FRAMES}"
        )));
    }
    super::prepare_dir(out_dir)?;
    let threads = thread_count(cfg.threads);
    let mut clips = sources::procedural_clips(cfg.seed, cfg.clips_per_family, cfg.clip_frames, threads)?;
    let n_procedural = clips.len();
    let mut skipped = Vec::new();
    if let Some(root) = mocap_root {
        let (cmu, s) = sources::import_source(root, CMU, "", clips.len(), threads, |_| None)?;
        clips.extend(cmu);
        skipped = s;
    }
    let order = window_order(&clips, cfg);
    let bases = cfg.samples.div_ceil(VARIANTS);
    let adjuster = ExactAdjuster::default();
    let mut writers = [Split::Train, Split::Val, Split::Test].map(|s| ShardWriter::new(out_dir, "g", s, cfg.shard_samples, encode));
    let mut moments = [Moments::new(POSE_FLOATS), Moments::new(6), Moments::new(6), Moments::new(1)];
    let mut per_source = [0usize; 2];
    for first in (0..bases).step_by(BATCH) {
        let end = (first + BATCH).min(bases);
        let batch = parallel_map(first, end, threads, |b| {
            let w = order[b % order.len()];
            base_samples(b, w, &clips[w.clip], cfg.seed, VARIANTS.min(cfg.samples - b * VARIANTS), &adjuster)
        });
        for samples in batch {
            for s in samples? {
                let info = &clips[s.clip].info;
                per_source[usize::from(info.source == CMU)] += 1;
                if info.split == Split::Train {
                    for p in &s.shot.motion {
                        moments[0].add_rows(&p.to_flat());
                    }
                    s.shot.cameras.iter().for_each(|c| moments[1].add_rows(&c.to_array()));
                    moments[2].add_rows(&s.shot.c0_star.to_array());
                    moments[3].add_rows(&[s.emotion]);
                }
                let w = match info.split {
                    Split::Train => 0,
                    Split::Val => 1,
                    _ => 2,
                };
                writers[w].push(s)?;
            }
        }
        progress((end * VARIANTS).min(cfg.samples), cfg.samples);
    }
    let mut shards = Vec::new();
    for w in writers {
        shards.extend(w.finish()?);
    }
    let normalisation: std::collections::BTreeMap<String, FeatureStats> =
        ["motion", "camera", "c0_star", "emotion"].into_iter().map(String::from).zip(moments.iter().map(Moments::stats)).collect();
    let mut source_list = vec![sources::source_record(PROCEDURAL, n_procedural, per_source[0])];
    if mocap_root.is_some() {
        source_list.push(sources::source_record(CMU, clips.len() - n_procedural, per_source[1]));
    }
    let manifest = Manifest {
        format: super::manifest::FORMAT.into(),
        set: "g".into(),
        evaluation_only: false,
        seed: cfg.seed,
        config: serde_json::to_value(cfg).map_err(|e| Error::invalid(e.to_string()))?,
        frame: super::WORLD_FRAME.into(),
        counts: counts(&shards),
        tensors: tensor_specs(),
        normalisation,
        sources: source_list,
        clips: clips.into_iter().map(|c| c.info).collect::<Vec<ClipInfo>>(),
        poses: Vec::new(),
        skipped,
        shards,
    };
    manifest.write(out_dir)?;
    Ok(manifest)
}
