//! Kernel benchmark: `cargo run --release --example kernel_bench`.
//!
//! Measures this machine's FMA peak (register-only FMA loop) and L2 read
//! bandwidth (a 768 KiB buffer, the size of the H = 256 recurrent weights)
//! in the same run, then times the reference GRU (I = H = 256, T = 150,
//! B = 1 and 64) and a few dense layers on every path, printing medians and
//! ratios to those physical limits. Single thread.

use cinecam::kernels::{self, Gru, GruWorkspace, Isa};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// (median, fastest) seconds per call: at least `min_reps` calls and
/// `min_time` of calls. On a shared machine the fastest shows the kernel,
/// the median what a co-scheduled process leaves of it.
fn time(min_reps: usize, min_time: Duration, mut f: impl FnMut()) -> (f64, f64) {
    f();
    let mut samples = Vec::new();
    let start = Instant::now();
    while samples.len() < min_reps || start.elapsed() < min_time {
        let t = Instant::now();
        f();
        samples.push(t.elapsed().as_secs_f64());
    }
    samples.sort_by(f64::total_cmp);
    (samples[samples.len() / 2], samples[0])
}

fn rng_vec(seed: &mut u64, n: usize, scale: f32) -> Vec<f32> {
    (0..n)
        .map(|_| {
            *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((*seed >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0) * scale
        })
        .collect()
}

fn main() {
    println!("cinecam kernel benchmark, 1 thread, paths: {:?}", Isa::available().iter().map(|i| i.path().name()).collect::<Vec<_>>());

    // Physical limits.
    let limits = cinecam_tools::roofline::measure();
    let (peak, l2) = limits.map_or((f64::NAN, f64::NAN), |l| (l.peak, l.l2));
    println!("CPU: {}", cinecam_tools::roofline::cpu_model());
    println!("FMA peak ({}, register-only): {:.1} GFLOP/s", limits.map_or("none: no AVX2/FMA", |l| l.path.name()), peak / 1e9);
    println!("L2 read bandwidth (768 KiB buffer): {:.1} GB/s\n", l2 / 1e9);

    // Reference GRU.
    let (i, h, t) = (256usize, 256usize, 150usize);
    let mut seed = 1u64;
    let s = 1.0 / (h as f32).sqrt();
    let gru = Gru::new(i, h, &rng_vec(&mut seed, 3 * h * i, s), &rng_vec(&mut seed, 3 * h * h, s), &rng_vec(&mut seed, 3 * h, s), &rng_vec(&mut seed, 3 * h, s));
    let w_ih = kernels::Dense::new(&rng_vec(&mut seed, 3 * h * i, s), i);
    println!("| case | path | median | fastest | GFLOP/s (median) | vs limit (median) |");
    println!("|---|---|---|---|---|---|");
    for b in [1usize, 64] {
        let x = rng_vec(&mut seed, t * b * i, 1.0);
        let flops = 2.0 * (t * b * 3 * h * (i + h)) as f64;
        let gemm_flops = 2.0 * (t * b * 3 * h * i) as f64;
        let weight_bytes = (t * 3 * h * h * 4) as f64;
        for isa in Isa::available() {
            let mut ws = GruWorkspace::new(&gru, t, b);
            let mut state = vec![0.0; b * h];
            let mut out = vec![0.0; t * b * h];
            let reps = if isa == Isa::SCALAR { 1 } else { 5 };
            let (sec, fastest) = time(reps, Duration::from_millis(if reps == 1 { 0 } else { 500 }), || {
                state.fill(0.0);
                gru.forward(isa, black_box(&x), b, &mut state, &mut out, &mut ws);
            });
            let mut gi = vec![0.0; t * b * 3 * h];
            let (gemm, _) = time(reps, Duration::from_millis(if reps == 1 { 0 } else { 300 }), || kernels::linear(isa, black_box(&x), &w_ih, None, &mut gi));
            let recur = sec - gemm;
            let vs = if b == 1 {
                let roof = weight_bytes / l2 + gemm_flops / peak;
                format!("{:.2}× roofline ({:.3} ms); recurrence {:.3} ms = {:.1} GB/s = {:.0} % of L2; input GEMM {:.3} ms", sec / roof, roof * 1e3, recur * 1e3, weight_bytes / recur / 1e9, weight_bytes / recur / l2 * 100.0, gemm * 1e3)
            } else {
                format!("{:.0} % of FMA peak; recurrence {:.0} %, input GEMM {:.0} %", flops / sec / peak * 100.0, (flops - gemm_flops) / recur / peak * 100.0, gemm_flops / gemm / peak * 100.0)
            };
            println!("| GRU I=H=256 T=150 B={b} | {} | {:.3} ms | {:.3} ms | {:.1} | {vs} |", isa.path(), sec * 1e3, fastest * 1e3, flops / sec / 1e9);
        }
    }

    // Dense layers.
    for &(rows, n_in, n_out) in &[(1usize, 64usize, 64usize), (1, 256, 768), (21, 64, 64), (64, 256, 256), (9600, 256, 768)] {
        let x = rng_vec(&mut seed, rows * n_in, 1.0);
        let w = rng_vec(&mut seed, n_out * n_in, 0.1);
        let bias = rng_vec(&mut seed, n_out, 0.1);
        let w = kernels::Dense::new(&w, n_in);
        let mut y = vec![0.0; rows * n_out];
        let flops = 2.0 * (rows * n_in * n_out) as f64;
        for isa in Isa::available() {
            let quick = isa == Isa::SCALAR && rows > 1000;
            let (sec, fastest) = time(if quick { 1 } else { 20 }, Duration::from_millis(if quick { 0 } else { 200 }), || kernels::linear(isa, black_box(&x), &w, Some(&bias), &mut y));
            println!("| dense {rows}×{n_in}→{n_out} | {} | {:.0} ns | {:.0} ns | {:.1} | {:.0} % of FMA peak |", isa.path(), sec * 1e9, fastest * 1e9, flops / sec / 1e9, flops / sec / peak * 100.0);
        }
    }
}
