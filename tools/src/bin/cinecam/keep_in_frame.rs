//! The keep-in-frame guard as the commands run it (`shoot` by default, `generate` and `direct`
//! with `--keep-in-frame`), and what it adds to a trajectory file.

use cinecam::keep_in_frame::{FrameCorrection, GuardOptions, GuardReport, guard_trajectory};
use cinecam::{Placement, Scene};

/// What the guard did to a shot.
pub struct Guarded {
    report: GuardReport,
    per_frame: Vec<FrameCorrection>,
}

/// Runs the guard over a shot's cameras in place.
pub fn guard_shot(scene: &Scene, cameras: &mut [Placement]) -> Result<Guarded, String> {
    let mut per_frame = Vec::with_capacity(cameras.len());
    let report = guard_trajectory(|t| scene.focused_pose(t), cameras, &scene.intrinsics, &GuardOptions::default(), |_, c| per_frame.push(c))
        .map_err(|e| e.to_string())?;
    Ok(Guarded { report, per_frame })
}

/// `summary.guard` (frames turned, the largest turn) and each frame's `guard_correction_deg`.
pub fn annotate(value: &mut serde_json::Value, guarded: &Guarded) {
    value["summary"]["guard"] = serde_json::json!({
        "corrected_frames": guarded.report.corrected_frames,
        "largest_correction_deg": guarded.report.largest_correction_deg,
    });
    for (metrics, c) in value["metrics"].as_array_mut().into_iter().flatten().zip(&guarded.per_frame) {
        metrics["guard_correction_deg"] = serde_json::json!(c.angle_deg());
    }
}

/// The line a command prints about the guard, empty when it did not run.
pub fn summary_line(value: &serde_json::Value) -> String {
    match value["summary"].get("guard") {
        Some(g) => format!(
            "; keep-in-frame guard turned {} frames, by at most {:.2}°",
            g["corrected_frames"].as_u64().unwrap_or(0),
            g["largest_correction_deg"].as_f64().unwrap_or(0.0)
        ),
        None => String::new(),
    }
}
