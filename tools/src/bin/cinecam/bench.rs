//! `cinecam bench`: ns/op of the hot functions. A benchmark prints figures; it asserts nothing.

use std::hint::black_box;
use std::time::Instant;

use cinecam::{CompositionParams, ExactAdjuster, composition, projection::Camera};
use cinecam_tools::eval::adjustment::benchmark_set;

use crate::common::CliResult;

/// Print nanoseconds per operation for projection, composition, exact adjustment and the director,
/// and the BVH import throughput.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  cinecam bench --pairs 2000")]
pub struct Args {
    /// Benchmark pairs to cycle through.
    #[arg(long, default_value_t = 2000, value_parser = crate::common::count(1_000_000))]
    pairs: usize,
    /// Motion capture to measure BVH import throughput on (skipped if absent).
    #[arg(long, default_value = "../shared/mocap")]
    mocap: std::path::PathBuf,
}

fn bvh_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut paths: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            bvh_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "bvh") {
            out.push(p);
        }
    }
}

/// MB/s of `import_bvh` over every clip under `dir`, read into memory first (best of 3 rounds).
fn import_throughput(dir: &std::path::Path) -> Option<(usize, f64, f64)> {
    let mut paths = Vec::new();
    bvh_files(dir, &mut paths);
    let texts: Vec<Vec<u8>> = paths.iter().filter_map(|p| std::fs::read(p).ok()).collect();
    if texts.is_empty() {
        return None;
    }
    let bytes: usize = texts.iter().map(Vec::len).sum();
    let options = cinecam::bvh::ImportOptions::default();
    let best = (0..3)
        .map(|_| {
            let t = Instant::now();
            for text in &texts {
                let _ = black_box(cinecam::bvh::import_bvh(black_box(text), &options));
            }
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min);
    Some((texts.len(), bytes as f64 / 1e6, bytes as f64 / 1e6 / best))
}

fn time_per_op(iterations: usize, mut f: impl FnMut(usize)) -> f64 {
    let start = Instant::now();
    for i in 0..iterations {
        f(i);
    }
    start.elapsed().as_secs_f64() * 1e9 / iterations as f64
}

pub fn run(args: Args) -> CliResult {
    let set = benchmark_set(args.pairs, 7);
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
    let scene = cinecam_tools::demo::demo_scene("walking_past").expect("a demo scene");
    let settings = cinecam::director::DirectorSettings::default();
    let emotion = cinecam::director::Emotion::Constant(1.5);
    let shot = time_per_op(200, |_| {
        black_box(cinecam::director::direct(black_box(&scene.frames), &emotion, &scene.camera, &scene.intrinsics, &settings).ok());
    });
    println!("| reference director, one 150-frame shot | {shot:.0} |");
    match import_throughput(&args.mocap) {
        Some((files, mb, rate)) => println!("\nBVH import: {files} files, {mb:.1} MB of text, {rate:.0} MB/s (import_bvh from memory, best of 3)."),
        None => println!("\nBVH import: skipped ({} has no .bvh files)", args.mocap.display()),
    }
    Ok(())
}
