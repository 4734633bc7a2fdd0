//! `cinecam adjust`: the exact rule-of-thirds adjustment of a scene's initial camera.

use std::path::PathBuf;

use cinecam::{AdjustOptions, ExactAdjuster, scene::placement_json};
use serde_json::json;

use crate::common::{CliResult, load_scene};

/// Adjust a scene's initial camera so the actor sits on a rule-of-thirds line.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam adjust examples/standing_talk.json\n  cinecam adjust examples/sitting.json --frame 30 --json")]
pub struct Args {
    /// Scene JSON (docs/SCENE_FORMAT.md).
    scene: PathBuf,
    /// Frame whose pose is composed (the paper uses the first).
    #[arg(long, default_value_t = 0)]
    frame: usize,
    /// Print one JSON object with `before` and `after` blocks instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(args: Args) -> CliResult {
    let scene = load_scene(&args.scene)?;
    let pose = scene.frames.get(args.frame).ok_or_else(|| {
        format!("{}: --frame {} is out of range; the scene has {} frames", args.scene.display(), args.frame, scene.frames.len())
    })?;
    let adjuster = ExactAdjuster::new(AdjustOptions::default()).map_err(|e| e.to_string())?;
    let a = adjuster
        .adjust(pose, &scene.camera, &scene.intrinsics)
        .map_err(|e| format!("{}: {e}", args.scene.display()))?;
    let m = &a.metrics;
    if args.json {
        let out = json!({
            "scene": scene.name,
            "frame": args.frame,
            "method": a.method.name(),
            "solved": a.solved,
            "before": { "rotsft_px": m.rotsft_before_px, "visacc_pct": 100.0, "adjdis_m": 0.0, "camera": placement_json(&scene.camera) },
            "after": { "rotsft_px": m.rotsft_after_px, "visacc_pct": m.visacc_pct, "adjdis_m": m.adjdis_m, "camera": placement_json(&a.placement) },
            "aesthetic_loss_after": { "l_aes": m.l_aes, "l_cmp": m.l_cmp, "l_adj": m.l_adj, "l_vis": m.l_vis },
        });
        println!("{}", serde_json::to_string_pretty(&out).expect("a Value serialises"));
        return Ok(());
    }
    let px = |d: Option<f32>| d.map_or("off frame".to_string(), |d| format!("{d:.2}"));
    let cam = |p: &cinecam::Placement| {
        let a = p.to_array();
        format!("[{:.3}, {:.3}, {:.3}, {:.2}, {:.2}, {:.2}]", a[0], a[1], a[2], a[3], a[4], a[5])
    };
    println!("scene {} (frame {} of {}), {} mm, {}x{}", scene.name, args.frame, scene.frames.len(), scene.intrinsics.focal_length_mm, scene.intrinsics.width_px, scene.intrinsics.height_px);
    println!("{:<12}{:>14}{:>14}", "", "before", "after");
    println!("{:<12}{:>14}{:>14}", "RoTSft (px)", px(m.rotsft_before_px), px(m.rotsft_after_px));
    println!("{:<12}{:>14}{:>14.1}", "VisAcc (%)", "-", m.visacc_pct);
    println!("{:<12}{:>14}{:>14.3}", "AdjDis (m)", "-", m.adjdis_m);
    println!("camera before {}", cam(&scene.camera));
    println!("camera after  {}", cam(&a.placement));
    println!("shot: {} side, {:?}; method: {}{}", a.after.side.name(), a.after.stance, a.method.name(), if a.solved { "" } else { " (not fully solved: no move keeps every joint's visibility)" });
    Ok(())
}
