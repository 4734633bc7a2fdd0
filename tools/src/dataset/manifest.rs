//! The JSON manifest next to the shards: what each tensor is, how many samples
//! each split has, the normalisation statistics, the seeds and configuration,
//! and where every sample came from under which licence.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::shards::{Dtype, ShardEntry};
use super::split::Split;
use cinecam::error::{Error, Result};

/// Version tag of the on-disk layout; readers refuse other values.
pub const FORMAT: &str = "cinecam-dataset/1";
pub const MANIFEST_FILE: &str = "manifest.json";

/// What a tensor holds; `shape` is per sample (the shard adds the sample axis first).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TensorSpec {
    pub name: String,
    pub dtype: Dtype,
    pub shape: Vec<usize>,
    pub description: String,
}

impl TensorSpec {
    pub fn new(name: &str, dtype: Dtype, shape: &[usize], description: &str) -> Self {
        TensorSpec { name: name.into(), dtype, shape: shape.to_vec(), description: description.into() }
    }
}

/// Per-feature mean and standard deviation over the training split.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeatureStats {
    pub mean: Vec<f32>,
    /// Population standard deviation, floored at 1e-6 so dividing by it is safe.
    pub std: Vec<f32>,
    /// How many feature vectors (frames or samples) the statistics cover.
    pub count: u64,
}

/// Streaming sums for [`FeatureStats`], in f64 so millions of frames stay exact enough.
#[derive(Clone, Debug)]
pub struct Moments {
    count: u64,
    sum: Vec<f64>,
    sum_sq: Vec<f64>,
}

impl Moments {
    pub fn new(features: usize) -> Self {
        Moments { count: 0, sum: vec![0.0; features], sum_sq: vec![0.0; features] }
    }

    /// Adds every `features`-long row of `values`.
    pub fn add_rows(&mut self, values: &[f32]) {
        let n = self.sum.len();
        for row in values.chunks_exact(n) {
            for ((s, q), v) in self.sum.iter_mut().zip(&mut self.sum_sq).zip(row) {
                let v = f64::from(*v);
                *s += v;
                *q += v * v;
            }
            self.count += 1;
        }
    }

    pub fn stats(&self) -> FeatureStats {
        let n = self.count.max(1) as f64;
        let mean: Vec<f64> = self.sum.iter().map(|s| s / n).collect();
        let std = self.sum_sq.iter().zip(&mean).map(|(q, m)| ((q / n - m * m).max(0.0).sqrt() as f32).max(1e-6)).collect();
        FeatureStats { mean: mean.into_iter().map(|m| m as f32).collect(), std, count: self.count }
    }
}

/// A source of motion and its terms.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Source {
    pub name: String,
    pub licence: String,
    pub provenance: String,
    /// False for data that must never be trained on (Bandai Namco: CC BY-NC 4.0, evaluation only).
    pub training_allowed: bool,
    pub clips: usize,
    pub samples: usize,
}

/// One source clip of the G or real set; samples refer to it by `id`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClipInfo {
    pub id: usize,
    /// Stable name (`procedural/walk/3`, `cmu/02/02_01.bvh`, `bandai-1/dataset-1_bow_active_001.bvh`).
    pub name: String,
    pub source: String,
    pub split: Split,
    /// Frames at 30 fps after import (floor moved to y = 0).
    pub frames: usize,
    /// The emotion a procedural clip was generated with.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion_emotion: Option<f32>,
    /// A Bandai clip's content and style labels.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labels: Option<String>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: String,
    /// `psi`, `g` or `real`.
    pub set: String,
    /// True for the real-motion test set: no split of it may be trained on.
    pub evaluation_only: bool,
    pub seed: u64,
    /// The generation settings, as given.
    pub config: serde_json::Value,
    /// The coordinate frame and units of the stored values.
    pub frame: String,
    pub counts: BTreeMap<String, usize>,
    pub tensors: Vec<TensorSpec>,
    /// Statistics over the train split, keyed by tensor name (empty for the real set:
    /// normalise it with the G set's statistics).
    pub normalisation: BTreeMap<String, FeatureStats>,
    pub sources: Vec<Source>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub clips: Vec<ClipInfo>,
    /// ψ: the label of each `pose_id`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub poses: Vec<String>,
    /// Files skipped while importing, with the reason.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub skipped: Vec<String>,
    pub shards: Vec<ShardEntry>,
}

impl Manifest {
    pub fn count(&self, split: Split) -> usize {
        self.counts.get(split.name()).copied().unwrap_or(0)
    }

    pub fn write(&self, dir: &Path) -> Result<()> {
        let path = dir.join(MANIFEST_FILE);
        let text = serde_json::to_string_pretty(self).map_err(|e| Error::invalid(format!("manifest: {e}")))?;
        std::fs::write(&path, text + "\n").map_err(|e| Error::invalid(format!("{}: cannot write: {e}", path.display())))
    }

    pub fn read(dir: &Path) -> Result<Manifest> {
        let path = dir.join(MANIFEST_FILE);
        let text = std::fs::read_to_string(&path).map_err(|e| Error::invalid(format!("{}: cannot read: {e}", path.display())))?;
        let m: Manifest = serde_json::from_str(&text).map_err(|e| Error::parse(format!("{}: {e}", path.display())))?;
        if m.format != FORMAT {
            return Err(Error::parse(format!("{}: format '{}', expected '{FORMAT}'", path.display(), m.format)));
        }
        Ok(m)
    }
}

/// Counts per split name, from the shards written.
pub fn counts(shards: &[ShardEntry]) -> BTreeMap<String, usize> {
    let mut c = BTreeMap::new();
    for s in shards {
        *c.entry(s.split.name().to_string()).or_insert(0) += s.samples;
    }
    c
}
