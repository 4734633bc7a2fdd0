//! What the paper evaluation reads: the held-out test sets (built into a
//! cache directory on first use) and the trained weight files.

use std::path::{Path, PathBuf};

use crate::dataset::{self, Dataset, GSetConfig, PsiSetConfig, RealSetConfig, Split};
use cinecam::error::{Error, Result};
use cinecam::intrinsics::Intrinsics;
use cinecam::nn::{Generator, Psi};
use cinecam::placement::Placement;
use cinecam::pose::{POSE_FLOATS, Pose, motion_from_flat};

/// A file the evaluator writes next to a set it built, so it may rebuild it later.
pub const CACHE_MARKER: &str = "eval-cache.txt";

/// One (pose, rough camera) pair of the ψ test split.
#[derive(Clone, Copy, Debug)]
pub struct PsiCase {
    pub pose: Pose,
    pub camera: Placement,
    pub intrinsics: Intrinsics,
}

/// A screenplay: motion, the rough start camera C0, its exact adjustment C0*, the lens.
#[derive(Clone, Debug)]
pub struct Screenplay {
    pub name: String,
    pub motion: Vec<Pose>,
    pub c0: Placement,
    pub c0_star: Placement,
    pub intrinsics: Intrinsics,
}

fn config_matches(manifest: &dataset::Manifest, wanted: &serde_json::Value, set: &str, min_samples: Option<usize>) -> bool {
    if manifest.set != set {
        return false;
    }
    let strip = |v: &serde_json::Value| {
        let mut v = v.clone();
        if let Some(o) = v.as_object_mut() {
            o.remove("samples");
        }
        v
    };
    let enough = match min_samples {
        Some(n) => manifest.config["samples"].as_u64().is_some_and(|s| s as usize >= n),
        None => true,
    };
    strip(&manifest.config) == strip(wanted) && enough
}

/// Opens `dir` if it holds the set `wanted` describes (the sample count may
/// be larger), else builds it there — only into a fresh directory or one the
/// evaluator built before (it never overwrites a set someone else made).
fn open_or_build(
    dir: &Path,
    set: &str,
    wanted: serde_json::Value,
    min_samples: Option<usize>,
    notes: &mut Vec<String>,
    build: impl FnOnce() -> Result<()>,
) -> Result<Dataset> {
    if dir.join(dataset::manifest::MANIFEST_FILE).is_file() {
        let d = dataset::open_shards(dir)?;
        if config_matches(&d.manifest, &wanted, set, min_samples) {
            notes.push(format!("{set} set: reused {}", dir.display()));
            return Ok(d);
        }
        if !dir.join(CACHE_MARKER).is_file() {
            return Err(Error::invalid(format!(
                "{}: holds a '{}' set whose configuration differs from the evaluation's ({wanted}); \
                 point --data at another directory (the evaluator only rebuilds sets it built itself)",
                dir.display(),
                d.manifest.set
            )));
        }
    }
    let start = std::time::Instant::now();
    build()?;
    std::fs::write(dir.join(CACHE_MARKER), "built by `cinecam eval paper`; safe to delete\n")
        .map_err(|e| Error::invalid(format!("{}: {e}", dir.display())))?;
    notes.push(format!("{set} set: built into {} in {:.1} s", dir.display(), start.elapsed().as_secs_f64()));
    dataset::open_shards(dir)
}

/// The ψ set with seed 0 (the training run's), large enough for `test` test pairs.
/// Its split is a hash of the candidate index, so these pairs are held out of
/// the training set too, whatever its size.
pub fn psi_test(root: &Path, test: usize, notes: &mut Vec<String>, progress: &mut dyn FnMut(usize, usize)) -> Result<Vec<PsiCase>> {
    let cfg = PsiSetConfig { samples: test * 5 + test / 10 + 1000, ..PsiSetConfig::default() };
    let dir = root.join("psi");
    let wanted = serde_json::to_value(&cfg).map_err(|e| Error::invalid(e.to_string()))?;
    let d = open_or_build(&dir, "psi", wanted, None, notes, || dataset::build_psi_set(&cfg, &dir, progress).map(|_| ()))?;
    let mut out = Vec::with_capacity(test);
    for entry in d.shards(Split::Test) {
        let shard = d.read(entry)?;
        let (pose, camera, focal) = (shard.f32("pose")?, shard.f32("camera")?, shard.f32("focal_mm")?);
        for i in 0..shard.samples {
            if out.len() == test {
                break;
            }
            out.push(PsiCase {
                pose: Pose::from_flat(&pose[i * POSE_FLOATS..(i + 1) * POSE_FLOATS], "psi test pose")?,
                camera: Placement::from_array(std::array::from_fn(|q| camera[i * 6 + q])),
                intrinsics: Intrinsics { focal_length_mm: focal[i], ..Intrinsics::default() },
            });
        }
    }
    if out.len() < test {
        notes.push(format!("ψ test split holds {} pairs (asked for {test})", out.len()));
    }
    Ok(out)
}

fn screenplays(d: &Dataset, split: Split, limit: usize, keep: impl Fn(&dataset::Shard, usize) -> Result<bool>) -> Result<Vec<Screenplay>> {
    let mut out = Vec::new();
    for entry in d.shards(split) {
        let shard = d.read(entry)?;
        let (motion, c0, c0_star, focal, clip) =
            (shard.f32("motion")?, shard.f32("c0")?, shard.f32("c0_star")?, shard.f32("focal_mm")?, shard.i32("clip")?);
        let starts = shard.i32("window_start")?;
        let frames = motion.len() / shard.samples.max(1) / POSE_FLOATS;
        for i in 0..shard.samples {
            if out.len() == limit {
                return Ok(out);
            }
            if !keep(&shard, i)? {
                continue;
            }
            let clip_name = d.manifest.clips.get(clip[i] as usize).map_or_else(|| format!("clip {}", clip[i]), |c| c.name.clone());
            let span = i * frames * POSE_FLOATS..(i + 1) * frames * POSE_FLOATS;
            out.push(Screenplay {
                name: format!("{clip_name} @{}", starts[i]),
                motion: motion_from_flat(&motion[span], &clip_name)?,
                c0: Placement::from_array(std::array::from_fn(|q| c0[i * 6 + q])),
                c0_star: Placement::from_array(std::array::from_fn(|q| c0_star[i * 6 + q])),
                intrinsics: Intrinsics { focal_length_mm: focal[i], ..Intrinsics::default() },
            });
        }
    }
    Ok(out)
}

/// `count` screenplays from the G set's test split (seed 0, split by source
/// clip, so no window of these clips was trained on): the plain, offset and
/// mirrored samples (the emotion-augmented ones repeat a plain sample's motion).
pub fn g_test(
    root: &Path,
    mocap: Option<&Path>,
    count: usize,
    notes: &mut Vec<String>,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<Screenplay>> {
    // About 20 % of the samples are test and 3 in 5 of those carry no emotion change.
    let cfg = GSetConfig { samples: (count * 10).max(500), ..GSetConfig::default() };
    let dir = root.join("g");
    let wanted = serde_json::to_value(&cfg).map_err(|e| Error::invalid(e.to_string()))?;
    let d = open_or_build(&dir, "g", wanted, None, notes, || dataset::build_g_set(&cfg, mocap, &dir, progress).map(|_| ()))?;
    let sources: Vec<&str> = d.manifest.sources.iter().map(|s| s.name.as_str()).collect();
    notes.push(format!("g set sources: {}", sources.join(", ")));
    screenplays(&d, Split::Test, count, |shard, i| Ok(shard.i32("augment")?[i] & dataset::AUG_EMOTION == 0))
}

/// The real-motion screenplays: (spatial/emotion, aesthetic).
pub fn real_sets(root: &Path, mocap: &Path, notes: &mut Vec<String>, progress: &mut dyn FnMut(usize, usize)) -> Result<(Vec<Screenplay>, Vec<Screenplay>)> {
    let cfg = RealSetConfig::default();
    let dir = root.join("real");
    let wanted = serde_json::to_value(&cfg).map_err(|e| Error::invalid(e.to_string()))?;
    let d = open_or_build(&dir, "real", wanted, None, notes, || dataset::build_real_test_set(&cfg, mocap, &dir, progress).map(|_| ()))?;
    Ok((screenplays(&d, Split::EvalSpatialEmotion, usize::MAX, |_, _| Ok(true))?, screenplays(&d, Split::EvalAesthetic, usize::MAX, |_, _| Ok(true))?))
}

/// Where a model named `name` lives under `dir`, in the layouts the training
/// pipeline writes: `DIR/variants/NAME.safetensors` (models/), `DIR/NAME.safetensors`,
/// `DIR/psi/NAME/NAME.safetensors` and `DIR/g/NAME.safetensors` (a run directory).
pub fn find_model(dir: &Path, name: &str) -> Option<PathBuf> {
    let file = format!("{name}.safetensors");
    [dir.join("variants").join(&file), dir.join(&file), dir.join("psi").join(name).join(&file), dir.join("g").join(&file)]
        .into_iter()
        .find(|p| p.is_file())
}

/// A loaded model and where it came from.
#[derive(Clone, Debug)]
pub struct Loaded<M> {
    pub model: M,
    pub path: PathBuf,
}

fn read(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| Error::invalid(format!("cannot read {}: {e}", path.display())))
}

pub fn load_psi(path: &Path) -> Result<Loaded<Psi>> {
    Ok(Loaded { model: Psi::from_bytes(&read(path)?).map_err(|e| e.context(path.display()))?, path: path.to_path_buf() })
}

pub fn load_g(path: &Path) -> Result<Loaded<Generator>> {
    Ok(Loaded { model: Generator::from_bytes(&read(path)?).map_err(|e| e.context(path.display()))?, path: path.to_path_buf() })
}

/// The training variant a weight file says it is (`provenance.variant`).
pub fn variant_of(metadata: &serde_json::Value) -> Option<&str> {
    metadata["provenance"]["variant"].as_str()
}
