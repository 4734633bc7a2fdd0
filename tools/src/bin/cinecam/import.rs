//! `cinecam import`: a BVH file retargeted onto the 21-joint skeleton, written as a scene.

use std::path::PathBuf;

use cinecam::Scene;
use cinecam::bvh::{ImportOptions, UpAxis, import_bvh, load_mapping_json};

use crate::common::{CliResult, read_text, write_text};

/// Import a BVH clip (any rig with a known or mapped skeleton) as a scene JSON.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam import ../shared/mocap/bandai-1/data/dataset-1_walk_normal_001.bvh --out walk.json\n  cinecam import rig.bvh --map my_rig_map.json --min-frames 150 --out take.json\n\nThe floor of the clip is moved to y = 0 and a rough full-shot camera is added; see docs/IMPORT.md.")]
pub struct Args {
    /// The BVH file.
    bvh: PathBuf,
    /// Where to write the scene JSON.
    #[arg(long)]
    out: PathBuf,
    /// A JSON joint map for rigs the built-in maps do not know ({"Hips": "pelvis", ...}).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Output frame rate.
    #[arg(long, default_value_t = 30.0)]
    fps: f32,
    /// Refuse clips shorter than this many output frames.
    #[arg(long, default_value_t = 1, value_parser = crate::common::count(cinecam::limits::MAX_FRAMES as u64))]
    min_frames: usize,
    /// The scene's emotion E (0.05 to 3).
    #[arg(long, default_value_t = 1.0)]
    emotion: f32,
    /// The file's up axis: auto (detected from the rest pose and the motion, and reported), y or z.
    #[arg(long, default_value = "auto", value_parser = parse_up)]
    up: UpAxis,
    /// Keep a leading calibration T-pose instead of dropping it.
    #[arg(long)]
    keep_tpose: bool,
    /// Leave single-frame glitches as they are instead of repairing them.
    #[arg(long)]
    no_glitch_repair: bool,
}

fn parse_up(s: &str) -> Result<UpAxis, String> {
    UpAxis::parse(s).ok_or_else(|| format!("expected auto, y or z, got {s:?}"))
}

pub fn run(args: Args) -> CliResult {
    let bytes = std::fs::read(&args.bvh).map_err(|e| format!("cannot read {}: {e}", args.bvh.display()))?;
    let mapping = match &args.map {
        Some(path) => Some(load_mapping_json(&read_text(path)?).map_err(|e| format!("{}: {e}", path.display()))?),
        None => None,
    };
    let options = ImportOptions {
        target_fps: args.fps,
        min_frames: args.min_frames,
        mapping,
        up: args.up,
        drop_tpose: !args.keep_tpose,
        repair_glitches: !args.no_glitch_repair,
        ..ImportOptions::default()
    };
    cinecam::limits::check_emotion(args.emotion, "--emotion").map_err(|e| e.to_string())?;
    let clip = import_bvh(&bytes, &options).map_err(|e| format!("{}: {e}", args.bvh.display()))?;
    let name = args.bvh.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let mut scene = Scene::from_motion(&name, clip.grounded_frames(), clip.fps, args.emotion).map_err(|e| e.to_string())?;
    scene.other_actors = clip.grounded_others();
    write_text(&args.out, &(scene.to_json() + "\n"))?;
    println!(
        "wrote {}: {} frames at {} fps (from {} at {:.1} fps), map {}, unit {}, up {}{}{}",
        args.out.display(),
        scene.frames.len(),
        clip.fps,
        clip.source_frames,
        clip.source_fps,
        clip.map_name,
        clip.unit,
        clip.up_axis,
        if clip.dropped_tpose { format!(", dropped a leading T-pose ({} frames)", clip.dropped_frames) } else { String::new() },
        if clip.repaired_glitches.is_empty() { String::new() } else { format!(", repaired glitches at file frames {:?}", clip.repaired_glitches) },
    );
    if clip.map_name == "structure" {
        let placed: Vec<String> = cinecam::skeleton::Joint::ALL
            .iter()
            .zip(&clip.joint_sources)
            .map(|(j, s)| format!("{} = {}", j.name(), s.as_deref().unwrap_or("(synthesised)")))
            .collect();
        println!("joints placed by structure: {}", placed.join(", "));
    }
    for figure in &clip.others {
        println!("also imported figure {} (map {}) as a second actor", figure.name, figure.map_name);
    }
    for note in &clip.notes {
        println!("note: {note}");
    }
    Ok(())
}
