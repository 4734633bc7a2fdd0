//! `cinecam motion`: a clip from the procedural action library, written as a scene.

use std::path::PathBuf;

use cinecam::Scene;
use cinecam_tools::motion::{ActionFamily, ClipParams, FPS, generate_clip};

use crate::common::{CliResult, write_text};

/// Generate a procedural action clip (42 families) as a scene JSON.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam motion agree --seed 3 --out agree.json\n  cinecam motion walk_curved --seed 1 --frames 300 --emotion 1.5 --out walk.json\n  cinecam motion --list")]
pub struct Args {
    /// The action family (see --list).
    #[arg(required_unless_present = "list")]
    family: Option<String>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    #[arg(long, default_value_t = 150, value_parser = crate::common::count(cinecam_tools::motion::MAX_FRAMES as u64))]
    frames: usize,
    /// Emotion E (0.05 to 3): tense E > 1 plays faster and larger, relaxed E < 1 slower and smaller.
    #[arg(long, default_value_t = 1.0)]
    emotion: f32,
    /// Where to write the scene JSON.
    #[arg(long, required_unless_present = "list")]
    out: Option<PathBuf>,
    /// List the families and exit.
    #[arg(long)]
    list: bool,
}

pub fn run(args: Args) -> CliResult {
    if args.list {
        for f in ActionFamily::ALL {
            println!("{}", f.name());
        }
        return Ok(());
    }
    let (Some(name), Some(out)) = (args.family, args.out) else { unreachable!("clap requires both without --list") };
    let family = ActionFamily::from_name(&name).map_err(|e| e.to_string())?;
    cinecam::limits::check_emotion(args.emotion, "--emotion").map_err(|e| e.to_string())?;
    let clip = generate_clip(&ClipParams { family, frames: args.frames, emotion: args.emotion, seed: args.seed }).map_err(|e| e.to_string())?;
    let scene = Scene::from_motion(&format!("{}_{}", family.name(), args.seed), clip.frames, FPS, args.emotion).map_err(|e| e.to_string())?;
    write_text(&out, &(scene.to_json() + "\n"))?;
    println!("wrote {}: {} ({} frames, E = {}, seed {})", out.display(), family.name(), scene.frames.len(), args.emotion, args.seed);
    Ok(())
}
