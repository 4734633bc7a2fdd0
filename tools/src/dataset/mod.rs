//! Training and evaluation datasets (paper §Dataset), written as safetensors
//! shards plus a JSON manifest (layout in `docs/DATA.md`, "Datasets"):
//! - the ψ set: rough cameras on sphere meshes around typical poses ([`build_psi_set`]);
//! - the G set: motion windows, emotion, C0* and the reference director's
//!   trajectory, 20 % plain and 80 % augmented ([`build_g_set`]);
//! - the real-motion evaluation set from Bandai Namco's data ([`build_real_test_set`]).
//!
//! Everything is a pure function of the configuration and seed: the same
//! inputs give the same bytes on every platform and thread count.

pub mod augment;
mod gset;
pub mod manifest;
mod parallel;
mod psi;
mod real;
pub mod shards;
mod sources;
pub mod split;
mod start;

use std::path::{Path, PathBuf};

pub use gset::{AUG_EMOTION, AUG_MIRROR, AUG_OFFSET, GSetConfig, Shot, VARIANTS, build_g_set};
pub use manifest::{ClipInfo, FeatureStats, Manifest, Source, TensorSpec};
pub use psi::{CameraKind, IMPORT_AZIMUTH_DEG, PsiSetConfig, USERS_MIXTURE, build_psi_set, build_psi_set_with_capture, sphere_camera};
pub use real::{RealSetConfig, build_real_test_set};
pub use shards::{Shard, ShardEntry};
pub use sources::{TYPICAL_EMOTIONS, bvh_files};
pub use split::Split;

use cinecam::error::{Error, Result};

/// The frame every set stores values in (recorded in each manifest).
pub const WORLD_FRAME: &str = "world frame, no canonicalisation: left-handed, +Y up, +Z forward, metres, \
angles in degrees (Unity eulerAngles, R = Ry(yaw) Rx(pitch) Rz(roll)); the floor is y = 0. Joint angles are \
in (-180, 180]; trajectory angles are unwrapped. Offsetting moves whole scenes, so positions are not \
actor-centred; normalisation statistics are per feature over the train split in this frame.";

/// Creates `dir` and removes shards a previous, larger run left there, so a
/// reader globbing `*.safetensors` sees only what the new manifest lists.
fn prepare_dir(dir: &Path) -> Result<()> {
    let fail = |e: std::io::Error| Error::invalid(format!("{}: cannot prepare: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(fail)?;
    let splits = [Split::Train, Split::Val, Split::Test, Split::EvalSpatialEmotion, Split::EvalAesthetic];
    for entry in std::fs::read_dir(dir).map_err(fail)? {
        let path = entry.map_err(fail)?.path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        let ours = name
            .strip_suffix(".safetensors")
            .and_then(|stem| stem.rsplit_once('-'))
            .is_some_and(|(split, k)| k.len() == 5 && k.bytes().all(|b| b.is_ascii_digit()) && splits.iter().any(|s| s.name() == split));
        if ours {
            std::fs::remove_file(&path).map_err(fail)?;
        }
    }
    Ok(())
}

/// A dataset on disk: its manifest and the way to its shards.
#[derive(Clone, Debug)]
pub struct Dataset {
    pub dir: PathBuf,
    pub manifest: Manifest,
}

/// Opens a dataset directory written by one of the builders, checking that
/// its manifest is this format and that no evaluation-only data is marked trainable.
pub fn open_shards(dir: &Path) -> Result<Dataset> {
    let manifest = Manifest::read(dir)?;
    let restricted = manifest.evaluation_only || manifest.sources.iter().any(|s| !s.training_allowed);
    if restricted && manifest.shards.iter().any(|s| s.split.is_training() || s.split == Split::Val) {
        return Err(Error::parse(format!("{}: evaluation-only data has train/val shards", dir.display())));
    }
    Ok(Dataset { dir: dir.to_path_buf(), manifest })
}

impl Dataset {
    /// The shards of one split, in order.
    pub fn shards(&self, split: Split) -> impl Iterator<Item = &ShardEntry> {
        self.manifest.shards.iter().filter(move |s| s.split == split)
    }

    /// The shards a trainer may fit on; an error for evaluation-only sets, so
    /// the real-motion test set can never be mistaken for training data.
    pub fn training_shards(&self) -> Result<Vec<&ShardEntry>> {
        if self.manifest.evaluation_only || self.manifest.sources.iter().any(|s| !s.training_allowed) {
            return Err(Error::invalid(format!(
                "{}: the '{}' set is evaluation only (licence: {}); it must not be trained on",
                self.dir.display(),
                self.manifest.set,
                self.manifest.sources.iter().map(|s| s.licence.as_str()).collect::<Vec<_>>().join("; ")
            )));
        }
        Ok(self.shards(Split::Train).collect())
    }

    /// Reads one shard, checking it holds what the manifest says.
    pub fn read(&self, entry: &ShardEntry) -> Result<Shard> {
        let path = self.dir.join(&entry.file);
        let shard = shards::read_shard(&path)?;
        if shard.samples != entry.samples {
            return Err(Error::parse(format!("{}: {} samples, manifest says {}", path.display(), shard.samples, entry.samples)));
        }
        for spec in &self.manifest.tensors {
            let t = shard.tensor(&spec.name).map_err(|e| e.context(path.display()))?;
            let expected: Vec<usize> = std::iter::once(entry.samples).chain(spec.shape.iter().copied()).collect();
            if t.shape != expected || t.dtype != spec.dtype {
                return Err(Error::parse(format!(
                    "{}: tensor '{}' is {:?} {:?}, manifest says {:?} {expected:?}",
                    path.display(),
                    spec.name,
                    t.dtype,
                    t.shape,
                    spec.dtype
                )));
            }
        }
        Ok(shard)
    }
}
