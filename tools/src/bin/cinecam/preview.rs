//! `cinecam preview`: pictures of a shot (contact sheet, GIF, top-down paths, side by side).

use std::path::PathBuf;

use cinecam_tools::preview::write_previews;
use cinecam::scene::trajectory_from_json;

use crate::common::{CliResult, load_scene, read_text};

/// Render preview pictures of a scene and its trajectories.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam direct examples/walking_past.json --out shot.json\n  cinecam preview examples/walking_past.json --trajectory shot.json --out preview/\n  cinecam direct examples/walking_past.json --baseline yu --out yu.json\n  cinecam preview examples/walking_past.json --trajectory shot.json --trajectory yu.json --out compare/\n\nWithout --trajectory the scene's own camera is shown held still. See docs/PREVIEW.md.")]
pub struct Args {
    scene: PathBuf,
    /// A trajectory JSON (from `cinecam direct`, `generate` or `shoot`); repeat to compare several.
    #[arg(long)]
    trajectory: Vec<PathBuf>,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
}

pub fn run(args: Args) -> CliResult {
    let scene = load_scene(&args.scene)?;
    let mut loaded = Vec::new();
    for path in &args.trajectory {
        let (name, cameras) = trajectory_from_json(&read_text(path)?).map_err(|e| format!("{}: {e}", path.display()))?;
        if cameras.len() != scene.frames.len() {
            return Err(format!("{}: {} cameras for a scene of {} frames", path.display(), cameras.len(), scene.frames.len()));
        }
        loaded.push((name.replace('/', "-"), cameras));
    }
    let trajectories: Vec<(&str, &[cinecam::Placement])> = loaded.iter().map(|(n, c)| (n.as_str(), c.as_slice())).collect();
    let written = write_previews(&scene, &trajectories, &args.out).map_err(|e| e.to_string())?;
    for path in written {
        println!("wrote {}", path.display());
    }
    Ok(())
}
