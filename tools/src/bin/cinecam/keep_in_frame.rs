//! The keep-in-frame guard as the commands run it (`shoot` by default, `generate` and `direct`
//! with `--keep-in-frame`), and what it adds to a trajectory file.

use cinecam::keep_in_frame::{FrameCorrection, GuardOptions, GuardReport, guard_camera};
use cinecam::{Placement, Scene};

/// What the guard did to a shot.
pub struct Guarded {
    report: GuardReport,
    per_frame: Vec<FrameCorrection>,
}

/// Runs the guard over a shot's cameras in place.
pub fn guard_shot(scene: &Scene, cameras: &mut [Placement]) -> Guarded {
    let options = GuardOptions::default();
    let mut guarded = Guarded { report: GuardReport::default(), per_frame: Vec::with_capacity(cameras.len()) };
    for (t, camera) in cameras.iter_mut().enumerate() {
        let (turned, correction) = guard_camera(scene.focused_pose(t), camera, &scene.intrinsics, &options);
        *camera = turned;
        guarded.report.add(correction);
        guarded.per_frame.push(correction);
    }
    guarded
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
