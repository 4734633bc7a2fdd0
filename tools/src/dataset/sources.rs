//! Where motion comes from: the procedural action library (generated here)
//! and BVH folders under the shared mocap root (imported, floor moved to
//! y = 0). Each clip gets a stable name, the key of its split.

use std::path::{Path, PathBuf};

use super::manifest::{ClipInfo, Source};
use super::parallel::parallel_map;
use super::split::{mix, name_hash};
use cinecam::bvh::{ImportOptions, import_bvh};
use cinecam::error::{Error, Result};
use crate::motion::{ActionFamily, ClipParams, WINDOW_FRAMES, generate_clip};
use cinecam::pose::Pose;
use cinecam::rng::Rng;

pub const PROCEDURAL: &str = "procedural";
pub const CMU: &str = "cmu";
pub const BANDAI: &str = "bandai-1";

/// A clip's frames (30 fps, floor at y = 0) and what the manifest says of it.
#[derive(Clone, Debug)]
pub struct SourceClip {
    pub info: ClipInfo,
    pub frames: Vec<Pose>,
}

/// The five typical emotions of the paper, and how often a draw takes one of
/// them rather than a continuous value in [0.4, 2.2].
pub const TYPICAL_EMOTIONS: [f32; 5] = [0.5, 0.75, 1.0, 1.5, 2.0];
const TYPICAL_SHARE: f32 = 0.7;

pub fn draw_emotion(rng: &mut Rng) -> f32 {
    if rng.unit() < TYPICAL_SHARE { TYPICAL_EMOTIONS[rng.below(TYPICAL_EMOTIONS.len())] } else { rng.range(0.4, 2.2) }
}

/// `per_family` clips of every action family, each `frames` long with its own
/// seed and emotion (drawn like the labels, so tense screenplays get tense acting).
pub fn procedural_clips(seed: u64, per_family: usize, frames: usize, threads: usize) -> Result<Vec<SourceClip>> {
    let families = ActionFamily::ALL;
    let clips = parallel_map(0, families.len() * per_family, threads, |i| {
        let (family, k) = (families[i / per_family], i % per_family);
        let name = format!("{PROCEDURAL}/{}/{k}", family.name());
        let mut rng = Rng::new(mix(seed, name_hash(&name)));
        let emotion = draw_emotion(&mut rng);
        let clip = generate_clip(&ClipParams { family, frames, emotion, seed: rng.next_u64() }).map_err(|e| e.context(&name))?;
        Ok(SourceClip { info: info(i, name, PROCEDURAL, clip.frames.len(), Some(emotion), None), frames: clip.frames })
    });
    clips.into_iter().collect()
}

fn info(id: usize, name: String, source: &str, frames: usize, motion_emotion: Option<f32>, labels: Option<String>) -> ClipInfo {
    let split = super::split::clip_split(&name);
    ClipInfo { id, name, source: source.into(), split, frames, motion_emotion, labels }
}

/// Every `*.bvh` under `dir` (recursively), sorted, as paths relative to `dir`.
pub fn bvh_files(dir: &Path) -> Result<Vec<PathBuf>> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
        for entry in std::fs::read_dir(dir)? {
            let path = entry?.path();
            if path.is_dir() {
                walk(root, &path, out)?;
            } else if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("bvh")) {
                out.push(path.strip_prefix(root).unwrap_or(&path).to_path_buf());
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out).map_err(|e| Error::invalid(format!("{}: cannot list: {e}", dir.display())))?;
    out.sort();
    Ok(out)
}

/// Imports one file at 30 fps (refusing fewer than `min_frames` frames) and puts its floor at y = 0.
fn import_file(path: &Path, min_frames: usize) -> Result<Vec<Pose>> {
    let bytes = std::fs::read(path).map_err(|e| Error::invalid(format!("cannot read: {e}")))?;
    let options = ImportOptions { min_frames, ..ImportOptions::default() };
    Ok(import_bvh(&bytes, &options)?.grounded_frames())
}

/// Imports every BVH under `mocap_root/source/sub` that yields at least one
/// window; the rest are returned as `"name: reason"`. `labels` names a clip's labels.
pub fn import_source(
    mocap_root: &Path,
    source: &str,
    sub: &str,
    first_id: usize,
    threads: usize,
    labels: fn(&Path) -> Option<String>,
) -> Result<(Vec<SourceClip>, Vec<String>)> {
    import_source_min(mocap_root, source, sub, first_id, threads, labels, WINDOW_FRAMES)
}

/// As [`import_source`], keeping every clip of at least `min_frames` frames (the ψ set's real poses need one).
pub fn import_source_min(
    mocap_root: &Path,
    source: &str,
    sub: &str,
    first_id: usize,
    threads: usize,
    labels: fn(&Path) -> Option<String>,
    min_frames: usize,
) -> Result<(Vec<SourceClip>, Vec<String>)> {
    let dir = mocap_root.join(source).join(sub);
    let files = bvh_files(&dir)?;
    let results = parallel_map(0, files.len(), threads, |i| import_file(&dir.join(&files[i]), min_frames));
    let (mut clips, mut skipped) = (Vec::new(), Vec::new());
    for (file, result) in files.iter().zip(results) {
        let name = format!("{source}/{}", Path::new(sub).join(file).to_string_lossy().replace('\\', "/"));
        match result {
            Ok(frames) => {
                clips.push(SourceClip { info: info(first_id + clips.len(), name, source, frames.len(), None, labels(file)), frames });
            }
            Err(e) => skipped.push(format!("{name}: {e}")),
        }
    }
    Ok((clips, skipped))
}

/// Licence and provenance of each source, as the manifest records them.
pub fn source_record(source: &str, clips: usize, samples: usize) -> Source {
    let (licence, provenance, training_allowed) = match source {
        PROCEDURAL => {
            ("MIT OR Apache-2.0 (cinecam's own work)", "cinecam procedural action library (tools/src/motion), generated from the seed", true)
        }
        CMU => (
            "CMU Graphics Lab Motion Capture Database terms: free for research and commercial use; acknowledge \"The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with funding from NSF EIA-0196217.\"",
            "../shared/mocap/cmu (BVH conversion, subset of github.com/Przestr/motion-capture data/), imported with cinecam::bvh",
            true,
        ),
        _ => (
            "CC BY-NC 4.0, (c) Bandai Namco Research Inc.; evaluation only, never training",
            "../shared/mocap/bandai-1 (Bandai Namco Research Motion Dataset 1; Kobayashi et al., arXiv:2306.08861), imported with cinecam::bvh",
            false,
        ),
    };
    Source { name: source.into(), licence: licence.into(), provenance: provenance.into(), training_allowed, clips, samples }
}

/// Start frames of every full window of a clip, as `motion::windows` cuts it.
pub fn window_starts(frames: &[Pose], stride: usize) -> Vec<usize> {
    let n = crate::motion::windows(frames, WINDOW_FRAMES, stride).len();
    (0..n).map(|k| k * stride).collect()
}
