//! `cinecam eval`: the evaluations whose output is recorded in docs/RESULTS.md.

use cinecam::{AdjustOptions, ExactAdjuster, eval::adjustment};

use crate::common::{CliResult, progress_bar};

/// Run an evaluation and print its table as Markdown.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  cinecam eval adjust --pairs 10000 --seed 1")]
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
    }
}
