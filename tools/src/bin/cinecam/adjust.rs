//! `cinecam adjust`: the exact rule-of-thirds adjustment of a scene's initial camera.

use std::path::PathBuf;

use cinecam::shot_size::{ShotOptions, ShotSize, frame_and_adjust, joint_line_name, measure};
use cinecam::{ExactAdjuster, Intrinsics, scene::placement_json};
use serde_json::json;

use crate::common::{CliResult, load_scene_with_shot};

/// Adjust a scene's initial camera so the actor sits on a rule-of-thirds line.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam adjust examples/standing_talk.json\n  cinecam adjust examples/sitting.json --frame 30 --json\n  cinecam adjust examples/standing_talk.json --focal-range 18,135\n  cinecam adjust examples/walking_past.json --shot medium --json\n\n\
With a shot size (the scene's `shot`, or --shot) the camera is first dollied to it: the frame's\n\
edges where docs/CONVENTIONS.md \"Shot sizes\" puts them, never on a joint line. RoTSft and AdjDis\n\
then compare with the scene's camera; VisAcc with the sized one (a size changes what is shown).\n\
The adjuster tries, in order: pan/tilt, pan/tilt + roll, zoom + pan/tilt (only with --focal-range:\n\
the focal length in MIN–MAX mm nearest the scene's that keeps every joint's visibility), then a\n\
dolly/truck/crane of up to 2 m; if none reaches the line it turns part of the way (\"partial\").\n\
It never changes which joints are on frame, and keeps them at least 0.5 px from the frame edges.\n\
--json prints the adjusted focal length as after.focal_length_mm (the scene's when it did not zoom).")]
pub struct Args {
    /// Scene JSON (docs/SCENE_FORMAT.md).
    scene: PathBuf,
    /// Frame whose pose is composed (the paper uses the first).
    #[arg(long, default_value_t = 0)]
    frame: usize,
    /// Print one JSON object with `before` and `after` blocks instead of a table.
    #[arg(long)]
    json: bool,
    /// Let the adjuster zoom: focal lengths from MIN to MAX mm (e.g. 18,135), tried when pan/tilt and roll cannot keep the shot.
    #[arg(long, value_name = "MIN,MAX", value_parser = crate::common::focal_range)]
    focal_range: Option<[f32; 2]>,
    /// Shot size to frame first, over the scene's `shot` (dolly; with --focal-range it zooms
    /// within it first): long, full, medium-long, medium, medium-close, close-up, or keep.
    #[arg(long, value_name = "SIZE", value_parser = crate::common::shot)]
    shot: Option<crate::common::ShotArg>,
}

pub fn run(args: Args) -> CliResult {
    let scene = load_scene_with_shot(&args.scene, args.shot)?;
    let pose = scene.frames.get(args.frame).ok_or_else(|| {
        format!("{}: --frame {} is out of range; the scene has {} frames", args.scene.display(), args.frame, scene.frames.len())
    })?;
    let adjuster = ExactAdjuster::default().with_focal_range(args.focal_range).map_err(|e| e.to_string())?;
    let place = |e: cinecam::Error| format!("{}: {e}", args.scene.display());
    // With a shot size: frame it (dolly, or zoom within --focal-range) and adjust, as `shoot`
    // does; the table shows the last sizing pass's camera as the one adjusted.
    let (rough, lens, a) = match scene.shot {
        None => (scene.camera, scene.intrinsics, adjuster.adjust(pose, &scene.camera, &scene.intrinsics).map_err(place)?),
        Some(size) => {
            let options = ShotOptions { focal_range_mm: args.focal_range };
            let shot = frame_and_adjust(pose, &scene.camera, &scene.intrinsics, size, &options, |c, lens| adjuster.adjust(pose, c, lens)).map_err(place)?;
            (shot.sized, shot.lens, shot.adjusted)
        }
    };
    let framing = measure(pose, &a.placement, &Intrinsics { focal_length_mm: a.focal_length_mm, ..lens });
    // Before = the scene's camera, so RoTSft and AdjDis span the whole job; VisAcc and the
    // losses are the adjustment's own (against the sized camera: a size changes what is shown).
    let m = &a.metrics;
    let rotsft_before = cinecam::composition::evaluate(pose, &scene.camera, &scene.intrinsics, &Default::default()).rotsft_px;
    let adjdis = (a.placement.position - scene.camera.position).length();
    if args.json {
        let out = json!({
            "scene": scene.name,
            "frame": args.frame,
            "method": a.method.name(),
            "solved": a.solved,
            "focal_range_mm": args.focal_range,
            "before": { "rotsft_px": rotsft_before, "visacc_pct": 100.0, "adjdis_m": 0.0, "camera": placement_json(&scene.camera), "focal_length_mm": scene.intrinsics.focal_length_mm },
            "after": { "rotsft_px": m.rotsft_after_px, "visacc_pct": m.visacc_pct, "adjdis_m": adjdis, "camera": placement_json(&a.placement), "focal_length_mm": a.focal_length_mm },
            "shot": {
                "requested": ShotSize::name_or_keep(scene.shot),
                "sized_camera": placement_json(&rough),
                "size": ShotSize::name_or_none(framing.size),
                "headroom": framing.headroom,
                "lead_room": framing.lead_room,
                "cut_at": framing.cut_at.map(joint_line_name),
            },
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
    println!("{:<12}{:>14}{:>14}", "RoTSft (px)", px(rotsft_before), px(m.rotsft_after_px));
    println!("{:<12}{:>14}{:>14.1}", "VisAcc (%)", "-", m.visacc_pct);
    println!("{:<12}{:>14}{:>14.3}", "AdjDis (m)", "-", adjdis);
    println!("camera before {}", cam(&scene.camera));
    println!("camera after  {}", cam(&a.placement));
    if rough != scene.camera {
        println!("sized camera  {} ({})", cam(&rough), ShotSize::name_or_keep(scene.shot));
    }
    if a.focal_length_mm != scene.intrinsics.focal_length_mm {
        println!("focal length  {} mm -> {:.2} mm (zoom)", scene.intrinsics.focal_length_mm, a.focal_length_mm);
    }
    let unsolved = match (a.solved, args.focal_range) {
        (true, _) => String::new(),
        (false, Some([min, max])) => format!(" (not fully solved: no turn, zoom within {min}–{max} mm or move of up to 2 m keeps every joint's visibility)"),
        (false, None) => " (not fully solved: no turn or move of up to 2 m keeps every joint's visibility; --focal-range MIN,MAX lets it zoom too)".to_string(),
    };
    println!("shot: {} side, {:?}; method: {}{unsolved}", a.after.side.name(), a.after.stance, a.method.name());
    let pct = |x: Option<f32>| x.map_or("-".to_string(), |x| format!("{:.0} %", 100.0 * x));
    println!(
        "size: {} (asked: {}), headroom {}, lead room {}{}",
        ShotSize::name_or_none(framing.size),
        ShotSize::name_or_keep(scene.shot),
        pct(framing.headroom),
        pct(framing.lead_room),
        framing.cut_at.map_or(String::new(), |j| format!(", cut at the {}", joint_line_name(j)))
    );
    Ok(())
}
