//! `cinecam dataset`: the training and evaluation sets (docs/DATA.md).

use std::path::PathBuf;
use std::time::Instant;

use cinecam_tools::dataset::{GSetConfig, PsiSetConfig, RealSetConfig, build_g_set, build_psi_set_with_capture, build_real_test_set};

use crate::common::{CliResult, progress_bar};

/// Build the ψ set, the G set, or the real-motion evaluation set as safetensors shards + manifest.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam dataset psi --out /work/data/psi\n  cinecam dataset psi --users --out /work/data/psi-r3\n  cinecam dataset g --out /work/data/g --samples 25000\n  cinecam dataset real --out /work/data/real\n\nThe G set trains on procedural motion and ../shared/mocap/cmu only; the real set (bandai-1) is evaluation only.\n--users mixes import full shots, editor cameras and CMU training-split poses into the ψ set (docs/DATA.md).")]
pub struct Args {
    /// psi, g or real.
    set: String,
    #[arg(long)]
    out: PathBuf,
    /// Number of samples (psi, g), 1 to 10,000,000.
    #[arg(long, value_parser = crate::common::count(10_000_000))]
    samples: Option<usize>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where the shared motion capture lives.
    #[arg(long, default_value = "../shared/mocap")]
    mocap: PathBuf,
    /// ψ: the round-3 users' mixture (import full shots, editor cameras, real CMU training-split
    /// poses; docs/DATA.md); the four options below override its parts.
    #[arg(long)]
    users: bool,
    /// ψ: share of candidates with `cinecam import`'s full-shot camera (0..1).
    #[arg(long)]
    full_shot_share: Option<f32>,
    /// ψ: share of candidates with a hand-placed editor camera (0..1).
    #[arg(long)]
    editor_share: Option<f32>,
    /// ψ: real poses, this many frames of every CMU clip in the training split (and their mirror images).
    #[arg(long)]
    cmu_frames: Option<usize>,
    /// ψ: share of candidates posed by a real frame (0..1).
    #[arg(long)]
    real_pose_share: Option<f32>,
    /// ψ: store the exact adjuster's C0* (default line rule) as the distillation target.
    #[arg(long)]
    teacher: bool,
    /// ψ: store the exact adjuster's C0* with LineRule::NearMiddle { band } as the distillation target.
    #[arg(long)]
    teacher_band: Option<f32>,
}

pub fn run(args: Args) -> CliResult {
    let bar = progress_bar(1, &format!("building the {} set", args.set));
    let mut progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let start = Instant::now();
    let mocap = args.mocap.is_dir().then_some(args.mocap.as_path());
    let manifest = match args.set.as_str() {
        "psi" => {
            let base = if args.users { PsiSetConfig::users_mixture() } else { PsiSetConfig::default() };
            let mut cfg = PsiSetConfig { seed: args.seed, ..base };
            cfg.samples = args.samples.unwrap_or(cfg.samples);
            cfg.full_shot_share = args.full_shot_share.unwrap_or(cfg.full_shot_share);
            cfg.editor_share = args.editor_share.unwrap_or(cfg.editor_share);
            cfg.cmu_frames_per_clip = args.cmu_frames.unwrap_or(cfg.cmu_frames_per_clip);
            cfg.real_pose_share = args.real_pose_share.unwrap_or(cfg.real_pose_share);
            cfg.teacher_band = args.teacher_band.unwrap_or(cfg.teacher_band);
            cfg.store_teacher |= args.teacher;
            if cfg.cmu_frames_per_clip > 0 && mocap.is_none() {
                return Err(format!("{} is absent; real ψ poses need ../shared/mocap/cmu (or --cmu-frames 0)", args.mocap.display()));
            }
            build_psi_set_with_capture(&cfg, mocap, &args.out, &mut progress)
        }
        "g" => {
            let mut cfg = GSetConfig { seed: args.seed, ..GSetConfig::default() };
            cfg.samples = args.samples.unwrap_or(cfg.samples);
            if mocap.is_none() {
                eprintln!("note: {} is absent; the G set uses procedural motion only", args.mocap.display());
            }
            build_g_set(&cfg, mocap, &args.out, &mut progress)
        }
        "real" => {
            let root = mocap.ok_or_else(|| format!("{} is absent; the real-motion set needs ../shared/mocap/bandai-1", args.mocap.display()))?;
            build_real_test_set(&RealSetConfig { seed: args.seed, ..RealSetConfig::default() }, root, &args.out, &mut progress)
        }
        other => return Err(format!("unknown set '{other}'; expected psi, g or real")),
    }
    .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    println!("wrote {}: {:?} in {:.1} s", args.out.display(), manifest.counts, start.elapsed().as_secs_f64());
    Ok(())
}
