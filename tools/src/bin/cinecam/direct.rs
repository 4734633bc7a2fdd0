//! `cinecam direct`: the reference director's camera trajectory for a scene
//! (or one of the paper's baselines), with per-frame composition metrics.

use std::path::PathBuf;

use cinecam_tools::baselines::{YuSettings, burelli, yu};
use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
use cinecam::limits::check_emotion;
use cinecam::scene::trajectory_value;
use cinecam::{CompositionParams, ExactAdjuster};

use crate::common::{CliResult, load_scene_with_shot, write_text};
use crate::keep_in_frame::{annotate, guard_shot};

/// Shoot a scene with the rule-based reference director (or a baseline).
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam direct examples/walking_past.json --emotion 1.5 --out shot.json\n  cinecam direct examples/sitting.json --style handheld --seed 4 --json\n  cinecam direct examples/standing_talk.json --baseline yu --out yu.json\n  cinecam direct examples/walking_past.json --baseline burelli --keep-in-frame --json\n\nStyles: steady, handheld, push-in, lateral-track, orbit-drift, crane.")]
pub struct Args {
    scene: PathBuf,
    /// Override the scene's emotion E (0.05 <= E <= 3; below 1 relaxed, above 1 tense).
    #[arg(long)]
    emotion: Option<f32>,
    /// Shot size to frame each cut to (dolly, the lens kept), over the scene's `shot`: long,
    /// full, medium-long, medium, medium-close, close-up, or keep (the rough camera's own).
    #[arg(long, value_name = "SIZE", value_parser = crate::common::shot)]
    shot: Option<crate::common::ShotArg>,
    /// Artist style.
    #[arg(long, default_value = "steady")]
    style: String,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Start from the scene's camera as given instead of the exact rule-of-thirds adjustment.
    #[arg(long)]
    no_adjust: bool,
    /// Shoot with a baseline instead of the director: burelli or yu.
    #[arg(long)]
    baseline: Option<String>,
    /// Run the keep-in-frame guard over the trajectory (as `cinecam shoot` does by default).
    #[arg(long)]
    keep_in_frame: bool,
    /// Print the trajectory JSON to stdout.
    #[arg(long, conflicts_with = "out")]
    json: bool,
    /// Write the trajectory JSON here.
    #[arg(long, required_unless_present = "json")]
    out: Option<PathBuf>,
}

pub fn run(args: Args) -> CliResult {
    let mut scene = load_scene_with_shot(&args.scene, args.shot)?;
    if let Some(e) = args.emotion {
        scene.emotion = check_emotion(e, "--emotion").map_err(|e| e.to_string())?;
    }
    let kind = StyleKind::from_name(&args.style)
        .ok_or_else(|| format!("unknown style '{}'; expected steady, handheld, push-in, lateral-track, orbit-drift or crane", args.style))?;
    let place = |e: cinecam::Error| format!("{}: {e}", args.scene.display());
    let adjust = |pose: &cinecam::Pose, rough: &cinecam::Placement| {
        if args.no_adjust { Ok(*rough) } else { ExactAdjuster::default().adjust(pose, rough, &scene.intrinsics).map(|a| a.placement) }
    };
    let i = &scene.intrinsics;
    let settings = DirectorSettings { style: Style::new(kind), seed: args.seed, fps: scene.fps, ..Default::default() };
    let (mut cameras, mut source) = match args.baseline.as_deref() {
        None => {
            let shoot = |m: &[cinecam::Pose], e: f32, s: &cinecam::Placement| direct(m, &Emotion::Constant(e), s, i, &settings).map(|d| d.cameras);
            (scene.shoot(adjust, shoot).map_err(place)?, format!("director/{}", kind.name()))
        }
        Some("burelli") => (scene.shoot(adjust, |m, _, s| burelli(m, s, i)).map_err(place)?, "burelli".to_string()),
        Some("yu") => (scene.shoot(adjust, |m, _, s| yu(m, s, i, &YuSettings::default())).map_err(place)?, "yu".to_string()),
        Some(other) => return Err(format!("unknown baseline '{other}'; expected burelli or yu")),
    };
    let guard = args.keep_in_frame.then(|| guard_shot(&scene, &mut cameras)).transpose()?;
    if guard.is_some() {
        source.push_str("+guard");
    }
    let mut value = trajectory_value(&scene, &cameras, &source, &CompositionParams::default()).map_err(|e| e.to_string())?;
    if let Some(g) = &guard {
        annotate(&mut value, g);
    }
    let text = serde_json::to_string(&value).expect("a Value serialises") + "\n";
    match args.out {
        Some(path) => {
            write_text(&path, &text)?;
            println!("wrote {}: {} cameras ({source}, E = {}); {}", path.display(), cameras.len(), scene.emotion, crate::common::trajectory_summary(&value));
        }
        None => print!("{text}"),
    }
    Ok(())
}
