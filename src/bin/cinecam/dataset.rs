//! `cinecam dataset`: the training and evaluation sets (docs/DATA.md).

use std::path::PathBuf;
use std::time::Instant;

use cinecam::dataset::{GSetConfig, PsiSetConfig, RealSetConfig, build_g_set, build_psi_set, build_real_test_set};

use crate::common::{CliResult, progress_bar};

/// Build the ψ set, the G set, or the real-motion evaluation set as safetensors shards + manifest.
#[derive(clap::Args)]
#[command(after_help = "Examples:\n  cinecam dataset psi --out /work/data/psi\n  cinecam dataset g --out /work/data/g --samples 25000\n  cinecam dataset real --out /work/data/real\n\nThe G set trains on procedural motion and ../shared/mocap/cmu only; the real set (bandai-1) is evaluation only.")]
pub struct Args {
    /// psi, g or real.
    set: String,
    #[arg(long)]
    out: PathBuf,
    /// Number of samples (psi, g).
    #[arg(long)]
    samples: Option<usize>,
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where the shared motion capture lives.
    #[arg(long, default_value = "../shared/mocap")]
    mocap: PathBuf,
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
            let mut cfg = PsiSetConfig { seed: args.seed, ..PsiSetConfig::default() };
            cfg.samples = args.samples.unwrap_or(cfg.samples);
            build_psi_set(&cfg, &args.out, &mut progress)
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
