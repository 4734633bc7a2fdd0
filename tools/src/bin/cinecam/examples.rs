//! `cinecam examples`: rewrite the example scenes from the procedural generator.

use std::path::PathBuf;

use cinecam_tools::demo::{DEMO_NAMES, demo_scene};

use crate::common::{CliResult, write_text};

/// Write the example scenes (standing talk, sitting, lying, walking past).
#[derive(clap::Args)]
#[command(after_help = "Example:\n  cinecam examples --out examples")]
pub struct Args {
    /// Directory to write `<name>.json` into.
    #[arg(long, default_value = "examples")]
    out: PathBuf,
}

pub fn run(args: Args) -> CliResult {
    for name in DEMO_NAMES {
        let scene = demo_scene(name).expect("every demo name has a scene");
        let path = args.out.join(format!("{name}.json"));
        write_text(&path, &(scene.to_json() + "\n"))?;
        println!("wrote {} ({} frames)", path.display(), scene.frames.len());
    }
    Ok(())
}
