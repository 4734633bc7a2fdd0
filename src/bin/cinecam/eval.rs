//! `cinecam eval`: the evaluations whose output is recorded in docs/RESULTS.md.

use cinecam::{AdjustOptions, ExactAdjuster, eval::adjustment};

use crate::common::{CliResult, progress_bar};

/// Run an evaluation and print its table as Markdown.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam eval adjust --pairs 10000 --seed 1\n  cinecam eval motion --clips 1000\n  cinecam eval director --plot docs/img/director_amplitude_vs_emotion.png")]
pub struct Args {
    #[command(subcommand)]
    which: Which,
}

#[derive(clap::Subcommand)]
enum Which {
    /// The exact adjustment on a seeded benchmark set of (pose, camera) pairs.
    Adjust {
        #[arg(long, default_value_t = 10_000)]
        pairs: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// The procedural action library's constraints over random clips (bones, limits, feet, torso, floor).
    Motion {
        #[arg(long, default_value_t = 1000)]
        clips: usize,
        #[arg(long, default_value_t = 90)]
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
        #[arg(long, default_value_t = 10_000)]
        psi_pairs: usize,
        /// Synthetic G test screenplays for the spatial and emotion studies.
        #[arg(long, default_value_t = 200)]
        synthetic: usize,
    },
}

pub fn run(args: Args) -> CliResult {
    match args.which {
        Which::Adjust { pairs, seed } => {
            if pairs == 0 {
                return Err("--pairs must be at least 1".into());
            }
            let set = adjustment::benchmark_set(pairs, seed);
            let adjuster = ExactAdjuster::new(AdjustOptions::default()).map_err(|e| e.to_string())?;
            let bar = progress_bar(pairs as u64, "adjusting");
            let report = adjustment::evaluate_exact(&adjuster, &set, |i| {
                if i % 64 == 0 {
                    bar.set_position(i as u64);
                }
            });
            bar.finish_and_clear();
            println!("{}", report.to_markdown(seed));
            Ok(())
        }
        Which::Motion { clips, frames, seed } => motion(clips, frames, seed),
        Which::Director { takes, plot } => director(takes, plot),
        Which::Paper { models, data, mocap, write, img, psi_pairs, synthetic } => paper(models, data, mocap, write, img, psi_pairs, synthetic),
    }
}

fn motion(clips: usize, frames: usize, seed: u64) -> CliResult {
    use cinecam::motion::constraints::{ClipReport, check_set, tolerance::*};
    use cinecam::motion::generate_clip;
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

fn director(takes: usize, plot: Option<std::path::PathBuf>) -> CliResult {
    use cinecam::eval::director::{EMOTIONS, amplitude_curve, framing_stats, strictly_increasing};
    use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
    use cinecam::motion::{ActionFamily, ClipParams, generate_clip};
    let intrinsics = cinecam::Intrinsics::default();
    let bar = progress_bar((ActionFamily::ALL.len() * takes) as u64, "directing");
    let (mut rows, mut series) = (Vec::new(), Vec::new());
    let (mut times, mut on_third, mut on_frame, mut monotone) = (Vec::new(), Vec::new(), Vec::new(), 0usize);
    for (i, &family) in ActionFamily::ALL.iter().enumerate() {
        let mut mean = [0.0f32; 5];
        let mut worst_third = 1.0f32;
        for variant in 0..takes {
            let clip = generate_clip(&ClipParams::new(family, 11 + i as u64 + 1000 * variant as u64)).map_err(|e| e.to_string())?;
            let rough = cinecam::sampling::full_shot_camera(&clip.frames[0], &intrinsics, 35.0 + 10.0 * ((i + variant) % 5) as f32);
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
        let chart = cinecam::preview::plot::LineChart {
            title: "Reference director: mean trajectory amplitude f_amp against emotion E (42 families)".into(),
            x_label: "emotion E".into(),
            y_label: "mean f_amp".into(),
            series,
        };
        cinecam::preview::save_png(&chart.render(1100, 700), &path).map_err(|e| e.to_string())?;
        println!("\nwrote {}", path.display());
    }
    Ok(())
}

/// An indicatif bar per stage of the paper evaluation.
struct Bars(Option<indicatif::ProgressBar>);

impl cinecam::eval::paper::Progress for Bars {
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
    use cinecam::eval::paper::{PaperConfig, replace_section, run};
    if psi_pairs == 0 || synthetic == 0 {
        return Err("--psi-pairs and --synthetic must be at least 1".into());
    }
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
