//! `cinecam bench`: ns/op of the hot functions. A benchmark prints figures; it asserts nothing.

use std::hint::black_box;
use std::time::Instant;

use cinecam::{CompositionParams, ExactAdjuster, composition, eval::adjustment::benchmark_set, projection::Camera};

use crate::common::CliResult;

/// Print nanoseconds per operation for projection, composition and exact adjustment.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  cinecam bench --pairs 2000")]
pub struct Args {
    /// Benchmark pairs to cycle through.
    #[arg(long, default_value_t = 2000)]
    pairs: usize,
}

fn time_per_op(iterations: usize, mut f: impl FnMut(usize)) -> f64 {
    let start = Instant::now();
    for i in 0..iterations {
        f(i);
    }
    start.elapsed().as_secs_f64() * 1e9 / iterations as f64
}

pub fn run(args: Args) -> CliResult {
    let set = benchmark_set(args.pairs.max(1), 7);
    let n = set.len();
    let params = CompositionParams::default();
    let projection = time_per_op(200_000, |i| {
        let s = &set[i % n];
        black_box(Camera::new(&s.camera, &s.intrinsics).project_pose(black_box(&s.pose)));
    });
    let comp = time_per_op(200_000, |i| {
        let s = &set[i % n];
        black_box(composition::evaluate(black_box(&s.pose), &s.camera, &s.intrinsics, &params));
    });
    let adjuster = ExactAdjuster::default();
    let mut times: Vec<f64> = set
        .iter()
        .map(|s| {
            let t = Instant::now();
            let _ = black_box(adjuster.adjust(black_box(&s.pose), &s.camera, &s.intrinsics));
            t.elapsed().as_secs_f64() * 1e9
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let mean = times.iter().sum::<f64>() / n as f64;
    println!("| operation | ns/op |\n|---|---|");
    println!("| project a 21-joint pose | {projection:.0} |");
    println!("| evaluate composition (projection, centre, Algorithm 1) | {comp:.0} |");
    println!("| exact adjustment, median of {n} pairs | {:.0} |", times[n / 2]);
    println!("| exact adjustment, mean | {mean:.0} |");
    println!("| exact adjustment, p99 | {:.0} |", times[(n * 99 / 100).min(n - 1)]);
    Ok(())
}
