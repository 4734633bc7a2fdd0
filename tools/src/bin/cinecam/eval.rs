//! `cinecam eval`: the evaluations whose output is recorded in docs/RESULTS.md.

use cinecam::ExactAdjuster;

use crate::common::{CliResult, progress_bar};

/// Run an evaluation and print its table as Markdown.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam eval adjust --pairs 10000 --seed 1\n  cinecam eval adjust ../shared/mocap/bandai-1/data --cameras editor\n  cinecam eval motion --clips 1000\n  cinecam eval director --plot docs/img/director_amplitude_vs_emotion.png\n  cinecam eval shots ../shared/mocap/bandai-1/data --json shots.json")]
pub struct Args {
    #[command(subcommand)]
    which: Which,
}

#[derive(clap::Subcommand)]
enum Which {
    /// The exact adjustment on a seeded benchmark set; with BVH clips, ψ and the exact adjuster on real poses under users' rough cameras.
    Adjust(crate::eval_adjust::AdjustArgs),
    /// The procedural action library's constraints over random clips (bones, limits, feet, torso, floor).
    Motion {
        #[arg(long, default_value_t = 1000, value_parser = crate::common::count(100_000))]
        clips: usize,
        #[arg(long, default_value_t = 90, value_parser = crate::common::count(cinecam_tools::motion::MAX_FRAMES as u64))]
        frames: usize,
        #[arg(long, default_value_t = 2024)]
        seed: u64,
    },
    /// The reference director over every action family: framing, safety, f_amp against E, time per shot.
    Director {
        /// Takes per family (different seeds, styles and cameras).
        #[arg(long, default_value_t = 4)]
        takes: usize,
        /// Also draw mean f_amp against E per family into this PNG.
        #[arg(long)]
        plot: Option<std::path::PathBuf>,
        /// Real capture (BVH files or folders) for two more studies at E = 1: third-to-third
        /// swings with `cinecam import`'s rough camera, and a full shot of every run or dash clip
        /// (name containing "run" or "dash") from a camera on its line of travel, 6 m ahead.
        #[arg(long, num_args = 1..)]
        mocap: Vec<std::path::PathBuf>,
    },
    /// The paper's tables and immersion studies with the trained models (docs/RESULTS.md, "Paper evaluation").
    #[command(after_help = "Model layout (--models DIR): DIR/psi.safetensors and DIR/g.safetensors (the shipped ψ and G) and\n\
DIR/variants/NAME.safetensors for NAME in psi_no_adj_vis, psi_no_vis, psi, pretrain, g_no_feat_shp,\n\
g_no_shp, g, plaincam, emocam. A training run directory works too (DIR/psi/NAME/NAME.safetensors,\n\
DIR/g/NAME.safetensors). Files missing from DIR are taken from models/.\n\n\
The test sets are built into --data on first use (seconds) and reused while their manifest matches.")]
    Paper {
        /// Weight files (layout below).
        #[arg(long, default_value = "models")]
        models: std::path::PathBuf,
        /// Cache directory for the test sets (psi/, g/, real/).
        #[arg(long, default_value = "target/eval-data")]
        data: std::path::PathBuf,
        /// Shared motion capture (bandai-1 for the real-motion set, cmu for the G set).
        #[arg(long, default_value = "../shared/mocap")]
        mocap: std::path::PathBuf,
        /// Replace the "Paper evaluation" section of this Markdown file (between its paper-eval markers).
        #[arg(long)]
        write: Option<std::path::PathBuf>,
        /// Where the figures go.
        #[arg(long, default_value = "docs/img")]
        img: std::path::PathBuf,
        /// ψ test pairs for Table I.
        #[arg(long, default_value_t = 10_000, value_parser = crate::common::count(1_000_000))]
        psi_pairs: usize,
        /// Synthetic G test screenplays for the spatial and emotion studies.
        #[arg(long, default_value_t = 200, value_parser = crate::common::count(100_000))]
        synthetic: usize,
    },
    /// Every camera method on real capture (BVH files or folders) at several emotions: framing, lead room, speed, jerk, shake, jumps.
    Shots(ShotsArgs),
    /// Shot sizes framed from camera-operator cameras on real capture (BVH files or folders): reached, kept after the thirds adjustment, joint-line cuts, headroom.
    #[command(after_help = "Examples:\n  cinecam eval framing ../shared/mocap/bandai-1/data ../shared/mocap/cmu\n  cinecam eval framing my_takes/ --frames 8 --focal-range 18,135")]
    Framing {
        /// BVH files or folders (searched recursively).
        #[arg(required = true)]
        inputs: Vec<std::path::PathBuf>,
        /// Poses per clip: frame 0 and seeded random frames.
        #[arg(long, default_value_t = 4, value_parser = crate::common::count(1000))]
        frames: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Also frame with zoom within MIN,MAX mm (a second table).
        #[arg(long, value_name = "MIN,MAX", value_parser = crate::common::focal_range)]
        focal_range: Option<[f32; 2]>,
    },
}

pub fn run(args: Args) -> CliResult {
    match args.which {
        Which::Adjust(a) => crate::eval_adjust::run(a),
        Which::Motion { clips, frames, seed } => motion(clips, frames, seed),
        Which::Director { takes, plot, mocap } => director(takes, plot, &mocap),
        Which::Paper { models, data, mocap, write, img, psi_pairs, synthetic } => paper(models, data, mocap, write, img, psi_pairs, synthetic),
        Which::Shots(a) => shots(a),
        Which::Framing { inputs, frames, seed, focal_range } => framing(&inputs, frames, seed, focal_range),
    }
}

fn motion(clips: usize, frames: usize, seed: u64) -> CliResult {
    use cinecam_tools::motion::constraints::{ClipReport, check_set, tolerance::*};
    use cinecam_tools::motion::generate_clip;
    let set = check_set(clips, frames, seed);
    let bar = progress_bar(set.len() as u64, "checking clips");
    let start = std::time::Instant::now();
    let (mut worst, mut failing) = (ClipReport::default(), 0usize);
    for (i, params) in set.iter().enumerate() {
        let r = ClipReport::measure(&generate_clip(params).map_err(|e| e.to_string())?);
        failing += usize::from(!r.within_tolerance());
        worst = worst.worst(r);
        bar.set_position(i as u64 + 1);
    }
    bar.finish_and_clear();
    println!("{clips} clips x {frames} frames (all 42 families, E = e^U(-1.2, 1.2), seed {seed}) in {:.1} s; {failing} outside tolerance.\n", start.elapsed().as_secs_f64());
    println!("| constraint | worst over all clips | tolerance |\n|---|---|---|");
    println!("| bone length drift | {:.2e} m | {BONE_DRIFT_M} m |", worst.bone_drift_m);
    println!("| joint limit excess | {:.3}° ({}) | {LIMIT_EXCESS_DEG}° |", worst.limit_excess_deg, worst.limit_joint.map_or("-", |j| j.name()));
    println!("| planted foot slide | {:.4} m | {FOOT_DRIFT_M} m |", worst.foot_drift_m);
    println!("| planted foot height | {:.4} m | {FOOT_HEIGHT_M} m |", worst.foot_height_m);
    println!("| limb into torso | {:.4} m | {TORSO_OVERLAP_M} m |", worst.torso_overlap_m);
    println!("| below the floor | {:.4} m | {BELOW_FLOOR_M} m |", worst.below_floor_m);
    println!("| standing frames with no foot planted | {} | 0 |", worst.unsupported_frames);
    Ok(())
}

fn director(takes: usize, plot: Option<std::path::PathBuf>, mocap: &[std::path::PathBuf]) -> CliResult {
    use cinecam_tools::eval::director::{EMOTIONS, amplitude_curve, framing_stats, strictly_increasing};
    use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
    use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};
    let intrinsics = cinecam::Intrinsics::default();
    let bar = progress_bar((ActionFamily::ALL.len() * takes) as u64, "directing");
    let (mut rows, mut series) = (Vec::new(), Vec::new());
    let (mut times, mut on_third, mut on_frame, mut monotone) = (Vec::new(), Vec::new(), Vec::new(), 0usize);
    for (i, &family) in ActionFamily::ALL.iter().enumerate() {
        let mut mean = [0.0f32; 5];
        let mut worst_third = 1.0f32;
        for variant in 0..takes {
            let clip = generate_clip(&ClipParams::new(family, 11 + i as u64 + 1000 * variant as u64)).map_err(|e| e.to_string())?;
            let rough = cinecam::full_shot::full_shot_camera(&clip.frames[0], &intrinsics, 35.0 + 10.0 * ((i + variant) % 5) as f32);
            let start = ExactAdjuster::default().adjust(&clip.frames[0], &rough, &intrinsics).map_err(|e| e.to_string())?.placement;
            let settings = DirectorSettings { style: Style::new(StyleKind::ALL[(i + variant) % 6]), seed: 5 + variant as u64, ..Default::default() };
            let curve = amplitude_curve(|e| {
                let t = std::time::Instant::now();
                let shot = direct(&clip.frames, &Emotion::Constant(e), &start, &intrinsics, &settings).expect("valid take");
                times.push(t.elapsed().as_secs_f64() * 1e3);
                let s = framing_stats(&clip.frames, &shot.cameras, &shot.in_transition, &intrinsics);
                worst_third = worst_third.min(s.on_third);
                on_third.push(s.on_third);
                on_frame.push(s.centre_on_frame);
                shot.cameras
            });
            for (m, c) in mean.iter_mut().zip(curve) {
                *m += c / takes as f32;
            }
            bar.inc(1);
        }
        monotone += usize::from(strictly_increasing(&mean));
        rows.push(format!("| {} | {} | {} | {:.0} % |", family.name(), mean.iter().map(|a| format!("{a:.3}")).collect::<Vec<_>>().join(" | "), if strictly_increasing(&mean) { "yes" } else { "**no**" }, 100.0 * worst_third));
        series.push((family.name().to_string(), EMOTIONS.iter().copied().zip(mean).collect::<Vec<_>>()));
    }
    bar.finish_and_clear();
    times.sort_by(f64::total_cmp);
    let mean = |v: &[f32]| v.iter().sum::<f32>() / v.len().max(1) as f32;
    println!("42 families x {takes} takes x 5 emotions = {} shots of 150 frames (35 mm, 1920x1080).\n", times.len());
    println!("- mean f_amp strictly increasing over E = {EMOTIONS:?}: {monotone} of 42 families");
    println!("- frames within 3 % of the width of the thirds line, outside transitions: mean {:.1} %, worst shot {:.1} %", 100.0 * mean(&on_third), 100.0 * on_third.iter().copied().fold(1.0, f32::min));
    println!("- body centre on frame: worst shot {:.1} %", 100.0 * on_frame.iter().copied().fold(1.0, f32::min));
    println!("- time per 150-frame shot: median {:.3} ms, p99 {:.3} ms (one core, release)\n", times[times.len() / 2], times[times.len() * 99 / 100]);
    println!("| family | f_amp E=0.5 | 0.75 | 1 | 1.5 | 2 | strictly increasing | worst on-third |\n|---|---|---|---|---|---|---|---|");
    for r in rows {
        println!("{r}");
    }
    if let Some(path) = plot {
        let chart = cinecam_tools::preview::plot::LineChart {
            title: "Reference director: mean trajectory amplitude f_amp against emotion E (42 families)".into(),
            x_label: "emotion E".into(),
            y_label: "mean f_amp".into(),
            series,
        };
        cinecam_tools::preview::save_png(&chart.render(1100, 700), &path).map_err(|e| e.to_string())?;
        println!("\nwrote {}", path.display());
    }
    if !mocap.is_empty() {
        director_on_capture(mocap)?;
    }
    Ok(())
}

/// `eval director --mocap`: swings with import's rough camera, and full shots of runs towards the camera.
fn director_on_capture(mocap: &[std::path::PathBuf]) -> CliResult {
    use cinecam::director::{DirectorSettings, Emotion, direct};
    use cinecam_tools::eval::director::{run_towards_camera, swings};
    let files = crate::common::bvh_files(mocap)?;
    let options = cinecam::bvh::ImportOptions::default();
    let (clips, skipped) = crate::common::import_each(&files, |name, _, bytes| {
        cinecam::bvh::import_bvh(bytes, &options).map(|c| (name.to_string(), c.grounded_frames())).map_err(|e| format!("{name}: {e}"))
    })?;
    let intrinsics = cinecam::Intrinsics::default();
    let settings = DirectorSettings::default();
    let bar = progress_bar(clips.len() as u64, "directing real capture");
    let (mut swing_total, mut quick_total, mut runs) = (0usize, 0usize, Vec::new());
    for (name, frames) in &clips {
        bar.inc(1);
        if frames.len() < 30 {
            continue;
        }
        // Swings: `cinecam shoot --exact` on the imported scene.
        let rough = cinecam::full_shot::full_shot_camera(&frames[0], &intrinsics, 30.0);
        let start = ExactAdjuster::default().adjust(&frames[0], &rough, &intrinsics).map_err(|e| format!("{name}: {e}"))?.placement;
        let shot = direct(frames, &Emotion::Constant(1.0), &start, &intrinsics, &settings).map_err(|e| format!("{name}: {e}"))?;
        let (n, quick) = swings(&shot.in_transition, (2.0 * settings.fps) as usize);
        swing_total += n;
        quick_total += quick;
        // A full shot of a run towards the camera.
        let lower = name.to_lowercase();
        if !(lower.contains("run") || lower.contains("dash")) {
            continue;
        }
        if let Some((whole, total)) = run_towards_camera(frames, &intrinsics).map_err(|e| format!("{name}: {e}"))? {
            runs.push((name.clone(), whole, total));
        }
    }
    bar.finish_and_clear();
    let directed = clips.iter().filter(|(_, f)| f.len() >= 30).count();
    println!("\nReal capture, E = 1, steady style ({directed} clips of 30 frames or more; {} files not imported):\n", skipped.len());
    println!("- third-to-third swings with import's rough camera (`cinecam shoot --exact`): {swing_total} over {directed} clips, {quick_total} of them within 2 s of the previous one");
    let (whole, total) = runs.iter().fold((0, 0), |(a, b), (_, w, t)| (a + w, b + t));
    let at_least = runs.iter().filter(|(_, w, t)| *w as f64 >= 0.95 * *t as f64).count();
    let worst = runs.iter().map(|(n, w, t)| (*w as f64 / *t as f64, n)).min_by(|a, b| a.0.total_cmp(&b.0));
    println!(
        "- full shot of a run towards the camera (camera 6 m ahead on the line of travel, sized to `full`): every joint on frame in {:.1} % of {total} frames over {} clips; {at_least} clips at 95 % or more; worst {}",
        100.0 * whole as f64 / total.max(1) as f64,
        runs.len(),
        worst.map_or("-".to_string(), |(r, n)| format!("{:.1} % ({n})", 100.0 * r))
    );
    Ok(())
}

/// An indicatif bar per stage of the paper evaluation.
struct Bars(Option<indicatif::ProgressBar>);

impl cinecam_tools::eval::paper::Progress for Bars {
    fn stage(&mut self, what: &str, total: u64) {
        if let Some(b) = self.0.take() {
            b.finish_and_clear();
        }
        self.0 = Some(progress_bar(total, what));
    }
    fn set(&mut self, done: u64) {
        if let Some(b) = &self.0 {
            b.set_position(done);
        }
    }
    fn length(&mut self, total: u64) {
        if let Some(b) = &self.0 {
            b.set_length(total);
        }
    }
}

/// How `write` (a Markdown file) links to a file in `img`: relative when `img` is under its folder.
fn link_prefix(write: Option<&std::path::Path>, img: &std::path::Path) -> String {
    let parent = write.and_then(|w| w.parent()).unwrap_or(std::path::Path::new(""));
    let rel = img.strip_prefix(parent).unwrap_or(img);
    let text = rel.to_string_lossy().replace('\\', "/");
    if text.is_empty() { ".".into() } else { text }
}

fn paper(
    models: std::path::PathBuf,
    data: std::path::PathBuf,
    mocap: std::path::PathBuf,
    write: Option<std::path::PathBuf>,
    img: std::path::PathBuf,
    psi_pairs: usize,
    synthetic: usize,
) -> CliResult {
    use cinecam_tools::eval::paper::{PaperConfig, replace_section, run};
    let cfg = PaperConfig {
        img_link: link_prefix(write.as_deref(), &img),
        models,
        data,
        mocap,
        img: Some(img),
        psi_test: psi_pairs,
        synthetic,
        ..PaperConfig::default()
    };
    let mut bars = Bars(None);
    let report = run(&cfg, &mut bars).map_err(|e| e.to_string());
    if let Some(b) = bars.0.take() {
        b.finish_and_clear();
    }
    let markdown = report?.to_markdown();
    println!("{markdown}");
    if let Some(path) = write {
        let old = if path.exists() { crate::common::read_text(&path)? } else { String::new() };
        crate::common::write_text(&path, &replace_section(&old, &markdown))?;
        eprintln!("wrote the paper-eval section of {}", path.display());
    }
    Ok(())
}

/// `cinecam eval shots`: every camera method on the user's own capture.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam eval shots ../shared/mocap/bandai-1/data --json bandai_shots.json\n  cinecam eval shots ../shared/mocap/cmu --held-out\n  cinecam eval shots take1.bvh take2.bvh --map my_rig_map.json --emotions 0.5,2 --out shots/\n  cinecam eval shots captures/ --methods director,yu --limit 10 --max-frames 600 --per-clip\n  cinecam eval shots captures/ --model g.safetensors --adjustor psi.safetensors --seed 3\n\n\
Each clip is imported as `cinecam import` imports it (floor at y = 0, a rough full-shot camera) and\n\
shot by every method from that camera: psi+g (cinecam shoot), exact+g (shoot --exact), director\n\
(shoot --exact --director), psi+director (shoot --director), burelli and yu (direct --baseline).\n\
It prints a Markdown table per method (one row per E and one for all) and the E-monotonicity of\n\
the shake per clip; the definitions are in docs/RESULTS.md, \"Shot evaluation on real capture\".")]
pub struct ShotsArgs {
    /// BVH files, or folders searched recursively for *.bvh.
    #[arg(required = true)]
    inputs: Vec<std::path::PathBuf>,
    /// A JSON joint map for rigs the built-in maps do not know (as `cinecam import --map`).
    #[arg(long)]
    map: Option<std::path::PathBuf>,
    /// Import frame rate (as `cinecam import --fps`).
    #[arg(long, default_value_t = 30.0)]
    fps: f32,
    /// The emotions E every method shoots each clip at (comma-separated, 0.05 <= E <= 3).
    #[arg(long, value_delimiter = ',', default_value = "0.5,1,2,3")]
    emotions: Vec<f32>,
    /// Seed of G's noise and the director's shake.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Clips longer than this are cut to their first this many frames (keeps the run short).
    #[arg(long, default_value_t = cinecam_tools::eval::shots::DEFAULT_MAX_FRAMES, value_parser = crate::common::count(cinecam::limits::MAX_FRAMES as u64))]
    max_frames: usize,
    /// A G weight file instead of the embedded default.
    #[arg(long)]
    model: Option<std::path::PathBuf>,
    /// A ψ weight file instead of the embedded default.
    #[arg(long)]
    adjustor: Option<std::path::PathBuf>,
    /// Methods to run (comma-separated): psi+g, exact+g, director, psi+director, burelli, yu.
    #[arg(long, value_delimiter = ',', default_value = "psi+g,exact+g,director,psi+director,burelli,yu")]
    methods: Vec<String>,
    /// Write every shot's figures and the aggregates as JSON here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
    /// Write each clip's scene (DIR/CLIP/scene.json) and each shot's trajectory
    /// (DIR/CLIP/METHOD_E<E>.json, the format `cinecam shoot` and `direct` write).
    #[arg(long)]
    out: Option<std::path::PathBuf>,
    /// Shoot only the first N clips (in sorted order, after --held-out).
    #[arg(long)]
    limit: Option<usize>,
    /// Keep only clips the G set holds out of training: its split (val or test) of the clip's name
    /// FOLDER/PATH, as `cinecam dataset g` names the clips of a source folder (give ../shared/mocap/cmu).
    #[arg(long)]
    held_out: bool,
    /// Also print each clip's angle shake over E for every method.
    #[arg(long)]
    per_clip: bool,
}

pub(crate) fn model_description(path: &Option<std::path::PathBuf>, metadata: &serde_json::Value) -> String {
    let p = &metadata["provenance"];
    let commit = p["commit"].as_str().unwrap_or("?");
    format!(
        "{} (variant {}, trained at commit {}, {} steps)",
        path.as_ref().map_or("embedded default".to_string(), |p| p.display().to_string()),
        p["variant"].as_str().unwrap_or("?"),
        &commit[..commit.len().min(7)],
        p["steps"]
    )
}

fn shots(args: ShotsArgs) -> CliResult {
    use cinecam::bvh::{ImportOptions, load_mapping_json};
    use cinecam_tools::eval::shots::{Method, Models, ShotsConfig, ShotsReport, held_out_of_training, import_clip, run};
    use cinecam::nn::defaults::{default_generator, default_psi};
    use cinecam::nn::{Generator, Psi};
    let clock = std::time::Instant::now();
    let methods = args
        .methods
        .iter()
        .map(|k| Method::from_key(k.trim()).ok_or_else(|| format!("unknown method '{k}'; expected psi+g, exact+g, director, psi+director, burelli or yu")))
        .collect::<Result<Vec<_>, _>>()?;
    for &e in &args.emotions {
        cinecam::limits::check_emotion(e, "--emotions").map_err(|e| e.to_string())?;
    }
    if args.max_frames < cinecam_tools::eval::shots::MIN_FRAMES {
        return Err(format!("--max-frames must be at least {}", cinecam_tools::eval::shots::MIN_FRAMES));
    }
    let mut files = crate::common::bvh_files(&args.inputs)?;
    if args.held_out {
        files.retain(|(name, _)| held_out_of_training(name));
    }
    files.truncate(args.limit.unwrap_or(usize::MAX));
    if files.is_empty() {
        return Err("no BVH clips to shoot".into());
    }
    let mapping = match &args.map {
        Some(path) => Some(load_mapping_json(&crate::common::read_text(path)?).map_err(|e| format!("{}: {e}", path.display()))?),
        None => None,
    };
    let options = ImportOptions { target_fps: args.fps, mapping, ..ImportOptions::default() };
    let (clips, skipped) = crate::common::import_each(&files, |name, path, b| import_clip(name, path, b, &options, args.max_frames).map_err(|e| e.to_string()))?;
    let mut models = Models::default();
    let mut described = Vec::new();
    if methods.iter().any(|m| m.needs_psi()) {
        let psi = crate::generate::load(&args.adjustor, Psi::from_bytes, default_psi)?;
        described.push(("ψ".to_string(), model_description(&args.adjustor, &psi.metadata)));
        models.psi = Some(psi);
    }
    if methods.iter().any(|m| m.needs_g()) {
        let g = crate::generate::load(&args.model, Generator::from_bytes, default_generator)?;
        described.push(("G".to_string(), model_description(&args.model, &g.metadata)));
        models.g = Some(g);
    }
    let cfg = ShotsConfig { emotions: args.emotions.clone(), methods, seed: args.seed };
    let stem = |name: &str| name.strip_suffix(".bvh").or_else(|| name.strip_suffix(".BVH")).unwrap_or(name).to_string();
    if let Some(dir) = &args.out {
        for c in &clips {
            crate::common::write_text(&dir.join(stem(&c.info.name)).join("scene.json"), &(c.scene.to_json() + "\n"))?;
        }
    }
    let bar = progress_bar((clips.len() * cfg.methods.len() * cfg.emotions.len()) as u64, "shooting");
    let records = run(&clips, &cfg, &models, |clip, method, e, cameras| {
        if let (Some(dir), Some(cameras)) = (&args.out, cameras) {
            let value = cinecam::scene::trajectory_value(&clip.scene, cameras, method.source(), &cinecam::CompositionParams::default())?;
            let path = dir.join(stem(&clip.info.name)).join(format!("{}_E{e}.json", method.key()));
            crate::common::write_text(&path, &(value.to_string() + "\n")).map_err(cinecam::Error::invalid)?;
        }
        bar.inc(1);
        Ok(())
    })
    .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let report = ShotsReport {
        config: cfg,
        max_frames: args.max_frames,
        clips: clips.into_iter().map(|c| c.info).collect(),
        skipped,
        records,
        models: described,
        wall_s: clock.elapsed().as_secs_f64(),
    };
    println!("{}", report.to_markdown(args.per_clip));
    if let Some(path) = &args.json {
        crate::common::write_text(path, &(serde_json::to_string_pretty(&report.to_json()).expect("a Value serialises") + "\n"))?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(dir) = &args.out {
        eprintln!("wrote the scenes and trajectories under {}", dir.display());
    }
    Ok(())
}

/// `eval framing`: every shot size from camera-operator cameras on real poses.
fn framing(inputs: &[std::path::PathBuf], frames: usize, seed: u64, focal_range: Option<[f32; 2]>) -> CliResult {
    use cinecam::shot_size::{ShotOptions, ShotSize};
    use cinecam_tools::eval::framing::{cases, outcome, summarise};
    let files = crate::common::bvh_files(inputs)?;
    let options = cinecam::bvh::ImportOptions::default();
    let (clips, skipped) = crate::common::import_each(&files, |name, _, bytes| {
        cinecam::bvh::import_bvh(bytes, &options).map(|c| (name.to_string(), c.grounded_frames())).map_err(|e| format!("{name}: {e}"))
    })?;
    let cases = cases(&clips, frames, seed);
    let start = std::time::Instant::now();
    let lenses: Vec<(String, ShotOptions)> = std::iter::once(("dolly only (the lens kept)".to_string(), ShotOptions::default()))
        .chain(focal_range.map(|[a, b]| (format!("zoom within {a}–{b} mm, then dolly"), ShotOptions { focal_range_mm: Some([a, b]) })))
        .collect();
    let bar = progress_bar((lenses.len() * ShotSize::ALL.len()) as u64, "framing");
    let mut tables = Vec::new();
    for (label, lens) in &lenses {
        let mut rows = Vec::new();
        for size in ShotSize::ALL {
            let s = summarise(&cases.iter().map(|c| outcome(c, size, lens)).collect::<Vec<_>>());
            let pct = |k: usize, of: usize| format!("{:.1} %", 100.0 * k as f64 / of.max(1) as f64);
            rows.push(format!(
                "| {} | {} | {} | {} | {} | {} | {} | {:.2} % | {:.2} |",
                size.name(),
                s.cases,
                pct(s.framed, s.cases),
                pct(s.refused_too_close, s.cases),
                pct(s.reached, s.framed),
                pct(s.kept_after_adjust, s.framed),
                pct(s.cut_at_joint_line, s.framed),
                100.0 * s.top_error_median,
                s.moved_median_m
            ));
            bar.inc(1);
        }
        tables.push((label.clone(), rows));
    }
    bar.finish_and_clear();
    println!(
        "{} clips ({} files not imported), {} poses with a camera-operator camera each (`sampling::operator_camera`, seed {seed}), {} sizes each, in {:.1} s.\n",
        clips.len(),
        skipped.len(),
        cases.len(),
        ShotSize::ALL.len(),
        start.elapsed().as_secs_f64()
    );
    for (label, rows) in tables {
        println!("{label}:\n");
        println!("| size | cases | framed | refused: too close | reads as the size | still after the thirds adjustment | cut at a joint line | headroom / eye-line error (median, % of height) | camera moved (median, m) |");
        println!("|---|---|---|---|---|---|---|---|---|");
        for r in rows {
            println!("{r}");
        }
        println!();
    }
    Ok(())
}
