//! Helpers shared by the subcommands: reading files with errors that name them.

use std::path::Path;

use cinecam::{Scene, error::Error};

pub type CliResult = Result<(), String>;

/// The parser of a count flag: 1 to `max`, so a slip such as `--pairs 18446744073709551615`
/// is refused with the range before anything is allocated for it.
pub fn count(max: u64) -> clap::builder::RangedU64ValueParser<usize> {
    clap::builder::RangedU64ValueParser::<usize>::new().range(1..=max)
}

/// A panic hook that ends the process quietly, as a shell's SIGPIPE would (status 141), when
/// stdout is a pipe closed early (`cinecam shoot ... | head -1`): printing then fails with
/// "Broken pipe", which is not a bug to report with a backtrace.
pub fn exit_quietly_on_broken_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let payload = info.payload();
        let message = payload.downcast_ref::<String>().map(String::as_str).or_else(|| payload.downcast_ref::<&str>().copied()).unwrap_or("");
        if message.contains("Broken pipe") {
            std::process::exit(141);
        }
        default(info)
    }));
}

/// The parser of `--focal-range MIN,MAX` (mm): two numbers and a comma, checked as the adjuster
/// checks `AdjustOptions::focal_range_mm`.
pub fn focal_range(text: &str) -> Result<[f32; 2], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let [min, max] = parts[..] else {
        return Err(format!("expected MIN,MAX in mm (two numbers and a comma, e.g. 18,135), got {} value(s)", parts.len()));
    };
    let number = |t: &str| t.parse::<f32>().map_err(|_| format!("'{t}' is not a number; expected MIN,MAX in mm, e.g. 18,135"));
    let range = [number(min)?, number(max)?];
    cinecam::adjust::check_focal_range(range, "the range").map_err(|e| e.message)?;
    Ok(range)
}

/// `--shot NAME`: a shot size, or `keep` (`None`). A type of its own, as clap reads a
/// bare `Option<Option<_>>` as a flag with an optional value.
#[derive(Clone, Copy, Debug)]
pub struct ShotArg(pub Option<cinecam::shot_size::ShotSize>);

/// The one-line summary `shoot`, `generate` and `direct` print for a trajectory file: the
/// composition, the framing (the most frequent shot size, headroom, joint-line cuts) and what
/// the keep-in-frame guard did.
pub fn trajectory_summary(value: &serde_json::Value) -> String {
    let s = &value["summary"];
    let pct = |key: &str| 100.0 * s[key].as_f64().unwrap_or(0.0);
    let size = s["shot_sizes"].as_object().and_then(|m| m.iter().max_by(|a, b| a.1.as_f64().unwrap_or(0.0).total_cmp(&b.1.as_f64().unwrap_or(0.0))));
    let size = size.map_or(String::new(), |(name, share)| format!(", {name} in {:.0} % of frames", 100.0 * share.as_f64().unwrap_or(0.0)));
    let headroom = s["mean_headroom"].as_f64().map_or(String::new(), |h| format!(", headroom {:.0} %", 100.0 * h));
    format!(
        "mean RoTSft {:.1} px, {:.0} % of frames within 3 % of a third, {:.0} % with the actor fully on frame{size}{headroom}, {:.0} % cut at a joint line{}",
        s["mean_rotsft_px"].as_f64().unwrap_or(f64::NAN),
        pct("frames_within_3pct_of_third"),
        pct("frames_actor_fully_on_frame"),
        pct("frames_cut_at_joint_line"),
        crate::keep_in_frame::summary_line(value)
    )
}

/// The parser of `--shot NAME`.
pub fn shot(text: &str) -> Result<ShotArg, String> {
    cinecam::shot_size::ShotSize::parse(text, "--shot").map(ShotArg).map_err(|e| e.message)
}

/// Loads a scene and applies `--shot` over the scene's and every segment's own.
pub fn load_scene_with_shot(path: &Path, shot: Option<ShotArg>) -> Result<Scene, String> {
    let mut scene = load_scene(path)?;
    if let Some(ShotArg(size)) = shot {
        scene.shot = size;
        scene.segments.iter_mut().for_each(|s| s.shot = size);
    }
    Ok(scene)
}

pub fn read_text(path: &Path) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

pub fn load_scene(path: &Path) -> Result<Scene, String> {
    let text = read_text(path)?;
    Scene::from_json(&text).map_err(|e: Error| format!("{}: {e}", path.display()))
}

pub fn write_text(path: &Path, text: &str) -> CliResult {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

pub fn progress_bar(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({per_sec}, ETA {eta})")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

/// The clips named on a command line, as `(name, path)`: files as given, folders searched
/// recursively for `*.bvh` (named by their path inside the folder, as datasets name them).
pub fn bvh_files(inputs: &[std::path::PathBuf]) -> Result<Vec<(String, std::path::PathBuf)>, String> {
    let mut files = Vec::new();
    for input in inputs {
        if input.is_dir() {
            for rel in cinecam_tools::dataset::bvh_files(input).map_err(|e| e.to_string())? {
                files.push((cinecam_tools::eval::shots::dataset_clip_name(input, &rel), input.join(rel)));
            }
        } else if input.exists() {
            let name = input.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            files.push((name, input.clone()));
        } else {
            return Err(format!("{}: no such file or folder", input.display()));
        }
    }
    Ok(files)
}

/// Imports every `(name, path)` with `import` behind a progress bar: the clips, and a
/// "path: reason" line for each file that did not import; an error if none did.
pub fn import_each<T>(files: &[(String, std::path::PathBuf)], import: impl Fn(&str, &Path, &[u8]) -> Result<T, String>) -> Result<(Vec<T>, Vec<String>), String> {
    let bar = progress_bar(files.len() as u64, "importing");
    let (mut clips, mut skipped) = (Vec::new(), Vec::new());
    for (name, path) in files {
        match std::fs::read(path).map_err(|e| e.to_string()).and_then(|b| import(name, path, &b)) {
            Ok(c) => clips.push(c),
            Err(e) => skipped.push(format!("{}: {e}", path.display())),
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    if clips.is_empty() {
        return Err(format!("none of the {} clips imported: {}", files.len(), skipped.join("; ")));
    }
    Ok((clips, skipped))
}
