//! `cinecam eval adjust`: the exact adjuster on its seeded benchmark set, or — given BVH clips —
//! ψ and the exact adjuster on real poses under the rough cameras users give.

use std::path::PathBuf;
use std::time::Instant;

use cinecam_tools::eval::adjustment::{self, Adjustor, CameraDistribution, RealReport, evaluate_real, frame0_above, guarantee_rows, import_real_clip, real_cases, real_rows};
use cinecam_tools::motion::ActionFamily;
use cinecam::{AdjustOptions, ExactAdjuster};

use crate::common::{CliResult, progress_bar};

/// The exact adjustment on a seeded benchmark set of (pose, camera) pairs; with BVH clips, ψ and the
/// exact adjuster on their real poses under the rough cameras users give (`--cameras`).
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam eval adjust --pairs 10000 --seed 1\n  cinecam eval adjust ../shared/mocap/bandai-1/data --cameras full-shot\n  cinecam eval adjust ../shared/mocap/bandai-1/data --cameras editor --frames 10 --json editor.json\n  cinecam eval adjust ../shared/mocap/cmu --held-out --cameras sphere\n  cinecam eval adjust --psi-set /work/data/psi --limit 20000 --adjustor default\n  cinecam eval adjust take.bvh --map my_rig_map.json --adjustor default --adjustor /work/runs/psi-r3/psi_distill/psi_distill.safetensors\n  \
cinecam eval adjust ../shared/mocap/cmu --families sit_down,kneel,stand_to_lie,stumble_and_fall --cameras operator --focal-range 18,135 --no-psi\n\n\
Without clips: the exact adjuster on --pairs synthetic pairs (sampling::situations), as before.\n\
With clips (files, or folders searched recursively for *.bvh): each is imported as `cinecam import`\n\
imports it (import_bvh, floor moved to y = 0); frame 0 and --frames − 1 seeded random frames of each\n\
get rough cameras from --cameras:\n\
  full-shot  full_shot::full_shot_camera (35 mm, a `long` shot by the rule: the whole body, crown 20 %\n\
             below the top, soles 20 % above the bottom): at the import's azimuth 30° — exactly the\n\
             camera `cinecam import` writes —\n\
             and, for the same frame, at a uniform azimuth\n\
  editor     hand-placed editor cameras (sampling::editor_camera: any azimuth, 1.5–8 m from the body\n\
             centre, 24–85 mm, 0.3–2.5 m high, aimed at the body then off by ±15° yaw / ±10° pitch)\n\
  sphere     the ψ training set's sphere-mesh cameras (dataset::sphere_camera, default mesh)\n\
  operator   a camera operator's framing (sampling::operator_camera: as editor, but 14–200 mm log-uniform,\n\
             35 % close-ups aimed between the chest and the head, 30 % rolled by up to ±10°)\n\
--families adds one procedural clip per action family (motion::generate_clip, 5 s) beside the BVH clips.\n\
--focal-range MIN,MAX (repeatable) adds the exact adjuster allowed to zoom within MIN–MAX mm (\"exact, zoom MIN–MAX mm\"),\n\
and a second table gives each exact adjuster's guarantees: solved (≤ 1 px, visibility kept), cameras that\n\
change a joint's visibility (0), how far partial results keep from the frame edges (≥ 0.5 px).\n\
Cameras with the body centre off frame or nearer than 0.25 m to a joint are dropped and counted.\n\
ψ (the embedded default, or each --adjustor) and the exact adjuster adjust every case; the table\n\
gives RoTSft before/after (mean, median, p90), VisAcc, AdjDis and counts per camera group, for all\n\
frames and for frame 0 alone (docs/RESULTS.md, \"ψ on users' cameras\").\n\
--psi-set DIR evaluates the same adjustors on a ψ set's test split instead (Table I's pairs).")]
pub struct AdjustArgs {
    /// BVH files, or folders searched recursively for *.bvh (none: the synthetic benchmark).
    inputs: Vec<PathBuf>,
    /// Synthetic benchmark pairs (without clips).
    #[arg(long, default_value_t = 10_000, value_parser = crate::common::count(1_000_000))]
    pairs: usize,
    /// Seed of the benchmark pairs, or of the sampled frames and cameras.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Rough-camera distribution for the clips: full-shot, editor, sphere or operator.
    #[arg(long, default_value = "full-shot")]
    cameras: String,
    /// Frames per clip: frame 0 plus this many − 1 drawn at random (all frames of shorter clips).
    #[arg(long, default_value_t = 10, value_parser = crate::common::count(cinecam::limits::MAX_FRAMES as u64))]
    frames: usize,
    /// ψ weight files to evaluate (repeatable; `default` is the embedded ψ, the default when none is given).
    #[arg(long)]
    adjustor: Vec<String>,
    /// Leave the exact adjuster out.
    #[arg(long)]
    no_exact: bool,
    /// Leave ψ out (only the exact adjusters run).
    #[arg(long, conflicts_with = "adjustor")]
    no_psi: bool,
    /// Procedural action families to add as clips, comma-separated (`cinecam motion --help` lists them).
    #[arg(long, value_delimiter = ',', value_parser = family)]
    families: Vec<ActionFamily>,
    /// Also evaluate the exact adjuster allowed to zoom within MIN,MAX mm (e.g. 18,135); repeatable.
    #[arg(long, value_name = "MIN,MAX", value_parser = crate::common::focal_range)]
    focal_range: Vec<[f32; 2]>,
    /// Also evaluate the exact adjuster with `LineRule::NearMiddle { band }` (ψ's round-3 teacher), per band given.
    #[arg(long, value_delimiter = ',')]
    near_middle_band: Vec<f32>,
    /// A JSON joint map for rigs the built-in maps do not know (as `cinecam import --map`).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Import frame rate (as `cinecam import --fps`).
    #[arg(long, default_value_t = 30.0)]
    fps: f32,
    /// Keep only clips the G/ψ sets hold out of training (split val or test of FOLDER/PATH; give ../shared/mocap/cmu).
    #[arg(long)]
    held_out: bool,
    /// Instead of clips: the test split of this ψ set (`cinecam dataset psi --out DIR`), grouped by camera kind.
    #[arg(long)]
    psi_set: Option<PathBuf>,
    /// With --psi-set: evaluate its first this many test pairs.
    #[arg(long, default_value_t = 20_000)]
    limit: usize,
    /// Write every case's figures per adjustor as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
}

fn family(name: &str) -> Result<ActionFamily, String> {
    ActionFamily::from_name(name).map_err(|e| e.message)
}

pub fn run(a: AdjustArgs) -> CliResult {
    if a.inputs.is_empty() && a.psi_set.is_none() && a.families.is_empty() {
        return benchmark(a.pairs, a.seed, &a.focal_range);
    }
    let clock = Instant::now();
    let cameras = CameraDistribution::from_name(&a.cameras).ok_or_else(|| format!("unknown --cameras '{}'; expected full-shot, editor, sphere or operator", a.cameras))?;
    let (clips, skipped, cases, dropped) = match &a.psi_set {
        Some(dir) => {
            if !a.inputs.is_empty() || !a.families.is_empty() {
                return Err("give BVH clips (and --families) or --psi-set, not both".into());
            }
            let cases = adjustment::psi_set_cases(dir, a.limit).map_err(|e| format!("{}: {e}", dir.display()))?;
            (Vec::new(), Vec::new(), cases, 0)
        }
        None => clip_cases(&a, cameras)?,
    };
    if cases.is_empty() {
        return Err("no valid (pose, camera) case: every camera failed the validity filter".into());
    }
    evaluate(&a, cameras, clips, skipped, cases, dropped, clock)
}

type Cases = (Vec<adjustment::RealClip>, Vec<String>, Vec<adjustment::RealCase>, usize);

fn clip_cases(a: &AdjustArgs, cameras: CameraDistribution) -> Result<Cases, String> {
    let mut files = crate::common::bvh_files(&a.inputs)?;
    if a.held_out {
        files.retain(|(name, _)| cinecam_tools::eval::shots::held_out_of_training(name));
    }
    if files.is_empty() && a.families.is_empty() {
        return Err("no BVH clips to evaluate".into());
    }
    let mapping = match &a.map {
        Some(path) => Some(cinecam::bvh::load_mapping_json(&crate::common::read_text(path)?).map_err(|e| format!("{}: {e}", path.display()))?),
        None => None,
    };
    let options = cinecam::bvh::ImportOptions { target_fps: a.fps, mapping, ..Default::default() };
    let (mut clips, skipped) = if files.is_empty() {
        (Vec::new(), Vec::new())
    } else {
        crate::common::import_each(&files, |name, _, b| import_real_clip(name, b, &options).map_err(|e| e.to_string()))?
    };
    clips.extend(adjustment::procedural_clips(&a.families, a.seed).map_err(|e| e.to_string())?);
    let (cases, dropped) = real_cases(&clips, cameras, a.frames, a.seed);
    Ok((clips, skipped, cases, dropped))
}

fn evaluate(
    a: &AdjustArgs,
    cameras: CameraDistribution,
    clips: Vec<adjustment::RealClip>,
    skipped: Vec<String>,
    cases: Vec<adjustment::RealCase>,
    dropped: usize,
    clock: Instant,
) -> CliResult {
    // The adjustors: ψ weight files (or the embedded default), then the exact adjuster.
    let specs = if a.no_psi {
        Vec::new()
    } else if a.adjustor.is_empty() {
        vec!["default".to_string()]
    } else {
        a.adjustor.clone()
    };
    let mut psis = Vec::new();
    let mut described = Vec::new();
    for (k, spec) in specs.iter().enumerate() {
        let path = (spec != "default").then(|| PathBuf::from(spec));
        let psi = crate::generate::load(&path, cinecam::nn::Psi::from_bytes, cinecam::nn::defaults::default_psi)?;
        let name = if specs.len() == 1 { "ψ".to_string() } else { format!("ψ{}", k + 1) };
        described.push((name, crate::eval::model_description(&path, &psi.metadata)));
        psis.push(psi);
    }
    let exact = ExactAdjuster::new(AdjustOptions::default()).map_err(|e| e.to_string())?;
    let ruled = a
        .near_middle_band
        .iter()
        .map(|&band| exact.with_line_rule(cinecam::LineRule::NearMiddle { band }).map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    let zooms = a
        .focal_range
        .iter()
        .map(|&range| ExactAdjuster::new(AdjustOptions { focal_range_mm: Some(range), ..AdjustOptions::default() }).map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    let mut adjustors: Vec<Adjustor> = psis.iter().map(Adjustor::Psi).collect();
    if !a.no_exact {
        adjustors.push(Adjustor::Exact(&exact));
        described.push(("exact".to_string(), "ExactAdjuster (src/adjust.rs), default options".to_string()));
    }
    for (z, [min, max]) in zooms.iter().zip(&a.focal_range) {
        adjustors.push(Adjustor::Exact(z));
        described.push((format!("exact, zoom {min}–{max} mm"), format!("ExactAdjuster with focal_range_mm = [{min}, {max}]")));
    }
    if adjustors.is_empty() && a.near_middle_band.is_empty() {
        return Err("nothing to evaluate: --no-psi and --no-exact leave no adjustor (add --focal-range or --near-middle-band, or drop one)".into());
    }
    for (r, band) in ruled.iter().zip(&a.near_middle_band) {
        adjustors.push(Adjustor::Exact(r));
        described.push((format!("exact, near-middle {band}"), format!("ExactAdjuster with LineRule::NearMiddle {{ band: {band} }}")));
    }
    let names: Vec<String> = described.iter().map(|(n, _)| n.clone()).collect();
    let bar = progress_bar(cases.len() as u64, "adjusting");
    let results = evaluate_real(&cases, &adjustors, |done| {
        if done % 32 == 0 || done == cases.len() {
            bar.set_position(done as u64);
        }
    });
    bar.finish_and_clear();
    let report = RealReport {
        psi_set: a.psi_set.as_ref().map(|d| d.display().to_string()),
        cameras,
        seed: a.seed,
        frames_per_clip: a.frames,
        clips: clips.len(),
        skipped,
        dropped,
        adjustors: described,
        rows: real_rows(&cases, &names, &results, a.psi_set.is_none()),
        frame0_above_120: frame0_above(&cases, &names, &results, 120.0),
        guarantees: guarantee_rows(&cases, &names, &results),
        wall_s: clock.elapsed().as_secs_f64(),
    };
    println!("{}", report.to_markdown());
    if let Some(path) = &a.json {
        let per_case: Vec<serde_json::Value> = cases
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let by: serde_json::Map<String, serde_json::Value> = names
                    .iter()
                    .zip(&results)
                    .map(|(n, r)| {
                        let r = r[i];
                        let finite = |v: f32| if v.is_finite() { serde_json::json!(v) } else { serde_json::Value::Null };
                        (
                            n.clone(),
                            serde_json::json!({
                                "after_px": r.after_px, "visacc_pct": r.visacc_pct, "adjdis_m": r.adjdis_m, "no_centre": r.no_centre, "refused": r.error,
                                "camera_after": r.camera.to_array(), "focal_mm_after": r.focal_mm, "method": r.method.map(|m| m.name()),
                                "visibility_kept": r.visibility_kept, "kept_start": r.kept_start,
                                "edge_margin_px": finite(r.margins.edge_px), "near_margin_m": finite(r.margins.near_m),
                            }),
                        )
                    })
                    .collect();
                let before = cinecam::composition::evaluate(&c.pose, &c.camera, &c.intrinsics, &Default::default());
                let pose = c.pose.to_flat();
                let lens = &c.intrinsics;
                serde_json::json!({
                    "clip": clips.get(c.clip).map(|c| c.name.clone()), "frame": c.frame, "cameras": c.group.key(), "focal_mm": lens.focal_length_mm,
                    "intrinsics": {"focal_length_mm": lens.focal_length_mm, "sensor_width_mm": lens.sensor_width_mm, "sensor_height_mm": lens.sensor_height_mm,
                                   "width_px": lens.width_px, "height_px": lens.height_px, "gate_fit": lens.gate_fit as u32, "near_clip_m": lens.near_clip_m},
                    "camera": c.camera.to_array(), "before_px": results.first().map(|r| r[i].before_px), "before_visible": before.visible,
                    "lines": before.lines[..before.line_count].iter().map(|l| serde_json::json!({"axis": if l.axis == cinecam::composition::LineAxis::U { "u" } else { "v" }, "value": l.value})).collect::<Vec<_>>(),
                    "trailing_cut": results.first().is_some_and(|r| r[i].trailing_cut), "pose": pose, "adjustors": by,
                })
            })
            .collect();
        let value = serde_json::json!({
            "cameras": cameras.name(), "seed": a.seed, "frames_per_clip": a.frames, "clips": clips.len(), "dropped": report.dropped,
            "adjustors": report.adjustors.iter().map(|(n, f)| serde_json::json!({"name": n, "from": f})).collect::<Vec<_>>(),
            "cases": per_case,
        });
        crate::common::write_text(path, &(serde_json::to_string_pretty(&value).expect("a Value serialises") + "\n"))?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The synthetic benchmark with default options, then once more per `--focal-range`.
fn benchmark(pairs: usize, seed: u64, ranges: &[[f32; 2]]) -> CliResult {
    let set = adjustment::benchmark_set(pairs, seed);
    for range in std::iter::once(None).chain(ranges.iter().copied().map(Some)) {
        let adjuster = ExactAdjuster::new(AdjustOptions { focal_range_mm: range, ..AdjustOptions::default() }).map_err(|e| e.to_string())?;
        let bar = progress_bar(pairs as u64, "adjusting");
        let report = adjustment::evaluate_exact(&adjuster, &set, |i| {
            if i % 64 == 0 {
                bar.set_position(i as u64);
            }
        });
        bar.finish_and_clear();
        if let Some([min, max]) = range {
            println!("With zoom: focal_range_mm = [{min}, {max}].\n");
        }
        println!("{}", report.to_markdown(seed));
    }
    Ok(())
}
