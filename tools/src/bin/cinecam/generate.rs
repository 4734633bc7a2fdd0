//! `cinecam generate` and `cinecam shoot`: the paper's system, ψ then G, on a scene.

use std::path::{Path, PathBuf};

use cinecam::director::{DirectorSettings, Emotion, direct};
use cinecam::limits::check_emotion;
use cinecam::kernels::Isa;
use cinecam::nn::defaults::{default_generator, default_psi};
use cinecam::nn::{Generator, Psi};
use cinecam::scene::trajectory_value;
use cinecam::{CompositionParams, ExactAdjuster, Placement, Scene};

use crate::common::{CliResult, load_scene_with_shot, write_text};
use crate::keep_in_frame::{Guarded, annotate, guard_shot};

/// Generate a camera trajectory with the generator network G (after the aesthetic adjustment).
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam generate examples/walking_past.json --emotion 1.5 --out traj.json\n  cinecam generate examples/sitting.json --seed 3 --no-adjust --json\n  cinecam generate examples/walking_past.json --keep-in-frame --out guarded.json\n  cinecam generate examples/lying.json --model models/variants/g_pretrain.safetensors --out pre.json")]
pub struct GenerateArgs {
    scene: PathBuf,
    #[command(flatten)]
    common: Common,
    /// Use the scene's camera as the start instead of adjusting it onto a third.
    #[arg(long)]
    no_adjust: bool,
    /// Run the keep-in-frame guard over G's trajectory (as `cinecam shoot` does by default).
    #[arg(long)]
    keep_in_frame: bool,
    /// Print the trajectory JSON to stdout.
    #[arg(long, conflicts_with = "out")]
    json: bool,
    /// Write the trajectory JSON here.
    #[arg(long, required_unless_present = "json")]
    out: Option<PathBuf>,
}

/// The main job: adjust the camera (ψ), move it with the action (the reference director, or G
/// with --generator), write the trajectory with per-frame composition metrics and preview pictures.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam shoot examples/standing_talk.json --out shot/\n  cinecam shoot examples/walking_past.json --emotion 2 --seed 1 --out tense/\n  cinecam shoot examples/walking_past.json --generator --out learned/\n  cinecam shoot examples/sitting.json --exact --out rule_based/\n  cinecam shoot examples/lying.json --json\n  cinecam shoot examples/walking_past.json --shot medium-long --out closer/\n  cinecam shoot examples/walking_past.json --generator --no-guard --out raw_g/\n\n\
The director is the default mover until G meets every target of docs/RESULTS.md, \"Shot evaluation\non real capture\" (it is closer than before but still jerkier and less reliable about lead room).")]
pub struct ShootArgs {
    scene: PathBuf,
    #[command(flatten)]
    common: Common,
    /// Adjust with the exact solver instead of ψ.
    #[arg(long)]
    exact: bool,
    /// Move the camera with the learned generator G instead of the reference director.
    #[arg(long, conflicts_with = "director")]
    generator: bool,
    /// Move the camera with the rule-based reference director (the default; kept for scripts).
    #[arg(long)]
    director: bool,
    /// Leave the trajectory as the director or G made it: no keep-in-frame guard (by default the
    /// head and body centre are kept in the inner 90 % of the frame by the smallest pan/tilt).
    #[arg(long)]
    no_guard: bool,
    /// Print the trajectory JSON (with metrics) to stdout instead of writing files.
    #[arg(long, conflicts_with = "out")]
    json: bool,
    /// Output directory: trajectory.json and the preview pictures.
    #[arg(long, required_unless_present = "json")]
    out: Option<PathBuf>,
}

#[derive(clap::Args)]
struct Common {
    /// Shot size to frame each cut to (dolly, the lens kept), over the scene's `shot`: long,
    /// full, medium-long, medium, medium-close, close-up, or keep (the rough camera's own).
    #[arg(long, value_name = "SIZE", value_parser = crate::common::shot)]
    shot: Option<crate::common::ShotArg>,
    /// Override the scene's emotion E (> 0; below 1 relaxed, above 1 tense).
    #[arg(long)]
    emotion: Option<f32>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// A G weight file instead of the embedded default.
    #[arg(long)]
    model: Option<PathBuf>,
    /// A ψ weight file instead of the embedded default.
    #[arg(long)]
    adjustor: Option<PathBuf>,
}

pub(crate) fn load<T>(path: &Option<PathBuf>, from_bytes: fn(&[u8]) -> cinecam::Result<T>, default: fn() -> cinecam::Result<T>) -> Result<T, String> {
    match path {
        Some(p) => {
            let bytes = std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?;
            from_bytes(&bytes).map_err(|e| format!("{}: {e}", p.display()))
        }
        None => default().map_err(|e| e.to_string()),
    }
}

fn scene_with_emotion(path: &Path, emotion: Option<f32>, shot: Option<crate::common::ShotArg>) -> Result<Scene, String> {
    let mut scene = load_scene_with_shot(path, shot)?;
    if let Some(e) = emotion {
        scene.emotion = check_emotion(e, "--emotion").map_err(|e| e.to_string())?;
    }
    Ok(scene)
}

fn emit(scene: &Scene, cameras: &[Placement], source: &str, guard: Option<&Guarded>, json: bool, out: Option<&Path>) -> Result<serde_json::Value, String> {
    let mut value = trajectory_value(scene, cameras, source, &CompositionParams::default()).map_err(|e| e.to_string())?;
    if let Some(g) = guard {
        annotate(&mut value, g);
    }
    if json {
        println!("{value}");
    } else if let Some(path) = out {
        write_text(path, &(value.to_string() + "\n"))?;
    }
    Ok(value)
}

pub fn run_generate(args: GenerateArgs) -> CliResult {
    let scene = scene_with_emotion(&args.scene, args.common.emotion, args.common.shot)?;
    let g = load(&args.common.model, Generator::from_bytes, default_generator)?;
    let psi = if args.no_adjust { None } else { Some(load(&args.common.adjustor, Psi::from_bytes, default_psi)?) };
    let mut cameras = scene
        .shoot(
        |pose, rough| Ok(psi.as_ref().map_or(*rough, |p| p.adjust(Isa::active(), pose, rough, &scene.intrinsics))),
        |motion, e, start| g.generate(Isa::active(), motion, &Emotion::Constant(e), start, args.common.seed),
    )
    .map_err(|e| format!("{}: {e}", args.scene.display()))?;
    let guard = args.keep_in_frame.then(|| guard_shot(&scene, &mut cameras)).transpose()?;
    let source = if guard.is_some() { "generator+guard" } else { "generator" };
    let value = emit(&scene, &cameras, source, guard.as_ref(), args.json, args.out.as_deref())?;
    if let Some(out) = &args.out {
        println!("wrote {}: {} cameras (G, E = {}); {}", out.display(), cameras.len(), scene.emotion, crate::common::trajectory_summary(&value));
    }
    Ok(())
}

pub fn run_shoot(args: ShootArgs) -> CliResult {
    if args.common.model.is_some() && !args.generator {
        return Err("--model is a weight file for G, which moves the camera only with --generator: add --generator (the reference director is the default)".into());
    }
    let scene = scene_with_emotion(&args.scene, args.common.emotion, args.common.shot)?;
    let place = |e: cinecam::Error| format!("{}: {e}", args.scene.display());
    let psi = if args.exact { None } else { Some(load(&args.common.adjustor, Psi::from_bytes, default_psi)?) };
    let adjusted_by = if args.exact { "exact" } else { "psi" };
    let adjust = |pose: &cinecam::Pose, rough: &Placement| match &psi {
        Some(p) => Ok(p.adjust(Isa::active(), pose, rough, &scene.intrinsics)),
        None => ExactAdjuster::default().adjust(pose, rough, &scene.intrinsics).map(|a| a.placement),
    };
    let (mut cameras, moved_by) = if !args.generator {
        let settings = DirectorSettings { seed: args.common.seed, fps: scene.fps, ..Default::default() };
        let shoot = |m: &[cinecam::Pose], e: f32, s: &Placement| direct(m, &Emotion::Constant(e), s, &scene.intrinsics, &settings).map(|d| d.cameras);
        (scene.shoot(adjust, shoot).map_err(place)?, "director")
    } else {
        let g = load(&args.common.model, Generator::from_bytes, default_generator)?;
        let shoot = |m: &[cinecam::Pose], e: f32, s: &Placement| g.generate(Isa::active(), m, &Emotion::Constant(e), s, args.common.seed);
        (scene.shoot(adjust, shoot).map_err(place)?, "generator")
    };
    let guard = (!args.no_guard).then(|| guard_shot(&scene, &mut cameras)).transpose()?;
    let source = format!("{adjusted_by}+{moved_by}{}", if guard.is_some() { "+guard" } else { "" });
    let Some(dir) = args.out.as_deref() else {
        emit(&scene, &cameras, &source, guard.as_ref(), true, None)?;
        return Ok(());
    };
    let value = emit(&scene, &cameras, &source, guard.as_ref(), false, Some(&dir.join("trajectory.json")))?;
    let pictures = cinecam_tools::preview::write_previews(&scene, &[(moved_by, &cameras)], dir).map_err(|e| e.to_string())?;
    println!("shot {} ({} frames, E = {}): {source}; {}", scene.name, cameras.len(), scene.emotion, crate::common::trajectory_summary(&value));
    println!("wrote {}", dir.join("trajectory.json").display());
    for p in pictures {
        println!("wrote {}", p.display());
    }
    Ok(())
}
