//! The cinecam side of bench/run.sh: times ψ, G (batch and streaming) and the
//! reference GRU on this runtime with the weights bench/peers.py wrote, measures
//! the machine's FMA peak and L2 bandwidth in the same run, reads the peers'
//! timings and prints the comparison table of docs/PERFORMANCE.md.
//!
//! `cargo run --release --example nn_bench -- DIR` (DIR from `bench/peers.py --out DIR`).

use std::hint::black_box;
use std::sync::Arc;
use std::time::{Duration, Instant};

use cinecam::director::Emotion;
use cinecam::kernels::{Gru, GruWorkspace, Isa, Precision};
use cinecam::nn::generator::GeneratorWorkspace;
use cinecam::nn::psi::PsiWorkspace;
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use cinecam_tools::roofline;
use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};
use cinecam::nn::{Generator, GeneratorStream, Psi};
use cinecam::rng::Rng;
use cinecam::full_shot::full_shot_camera;

fn median(min_reps: usize, min_time: Duration, mut f: impl FnMut()) -> f64 {
    f();
    let (mut samples, start) = (Vec::new(), Instant::now());
    while samples.len() < min_reps || start.elapsed() < min_time {
        let t = Instant::now();
        f();
        samples.push(t.elapsed().as_secs_f64());
    }
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

/// Multiply-accumulates per frame of G outside the recurrence, and the recurrent weights' bytes.
fn g_costs(g: &serde_json::Value) -> (f64, f64) {
    let s = |k: &str| g["sizes"][k].as_f64().unwrap_or(0.0);
    let (p, l, h, k) = (s("P"), s("L"), s("H"), s("K"));
    let macs = (18.0 + 72.0 + 27.0 + 72.0) * p + 2.0 * 4.0 * p * l + 387.0 * l + 3.0 * h * (l + 1.0) + h * k + 6.0 * k;
    (2.0 * macs, 3.0 * h * h * 4.0)
}

fn main() {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).expect("usage: nn_bench DIR"));
    let read = |n: &str| std::fs::read(dir.join(n)).unwrap_or_else(|e| panic!("{}: {e}", dir.join(n).display()));
    let g = Arc::new(Generator::from_bytes(&read("g.safetensors")).expect("G weights"));
    let psi = Psi::from_bytes(&read("psi.safetensors")).expect("ψ weights");
    let peers: serde_json::Value = serde_json::from_slice(&read("peers.json")).expect("peers.json");
    let isa = Isa::active();
    let limits = roofline::measure();
    let (peak, l2) = limits.map_or((f64::NAN, f64::NAN), |l| (l.peak, l.l2));
    let peak_isa = limits.map_or("none: no AVX2/FMA", |l| l.path.name());
    let intrinsics = cinecam::Intrinsics::default();
    let clips: Vec<_> = (0..64).map(|s| generate_clip(&ClipParams::new(ActionFamily::ALL[s % ActionFamily::ALL.len()], s as u64)).unwrap().frames).collect();
    let starts: Vec<_> = clips.iter().map(|c| full_shot_camera(&c[0], &intrinsics, 30.0)).collect();
    let e = Emotion::Constant(1.0);
    let t = Duration::from_secs(1);
    let mut ours = serde_json::Map::new();
    let mut put = |k: &str, v: f64| {
        ours.insert(k.to_string(), v.into());
    };
    // As a host calls them: through a workspace that lives as long as the handle.
    let mut gws = GeneratorWorkspace::default();
    let mut cams = vec![Placement::default(); 64 * 150];
    put("g.b1", median(10, t, || {
        g.generate_into(isa, &clips[0], &e, &starts[0], 0, &mut gws, &mut cams[..150]).unwrap();
        black_box(&cams);
    }));
    let flat: Vec<Pose> = clips.iter().flatten().copied().collect();
    let emotions = vec![1.0f32; 64];
    put("g.b64", median(3, t, || {
        g.generate_batch_into(isa, 150, &flat, &emotions, &starts, 0, &mut gws, &mut cams).unwrap();
        black_box(&cams);
    }));
    let mut stream = GeneratorStream::new(Arc::clone(&g), isa, starts[0], 1.0, 0).unwrap();
    let mut frame = 0;
    put("g.step", median(2000, t, || {
        black_box(stream.push(&clips[0][frame % 150]).unwrap());
        frame += 1;
    }));
    let mut pws = PsiWorkspace::default();
    let mut adjusted = vec![Placement::default(); 1024];
    put("psi.b1", median(2000, t, || {
        psi.adjust_batch_into(isa, &flat[..1], &starts[..1], &intrinsics, &mut pws, &mut adjusted[..1]).unwrap();
        black_box(&adjusted);
    }));
    let poses: Vec<Pose> = (0..1024).map(|k| clips[k % 64][k % 150]).collect();
    let rough: Vec<Placement> = (0..1024).map(|k| starts[k % 64]).collect();
    put("psi.b1024", median(3, t, || {
        psi.adjust_batch_into(isa, &poses, &rough, &intrinsics, &mut pws, &mut adjusted).unwrap();
        black_box(&adjusted);
    }));
    let mut rng = Rng::new(3);
    let mut r = |n: usize| (0..n).map(|_| rng.range(-0.06, 0.06)).collect::<Vec<f32>>();
    let (n, steps) = (256usize, 150usize);
    let gru = Gru::new(n, n, &r(3 * n * n), &r(3 * n * n), &r(3 * n), &r(3 * n));
    let half = gru.clone().with_precision(Precision::Bf16);
    for (b, layer, key) in [(1usize, &gru, "gru.b1"), (64, &gru, "gru.b64"), (1, &half, "gru.b1.bf16")] {
        let x = r(steps * b * n);
        let (mut h, mut out) = (vec![0.0; b * n], vec![0.0; steps * b * n]);
        let mut ws = GruWorkspace::new(layer, steps, b);
        put(key, median(5, t, || {
            h.fill(0.0);
            layer.forward(isa, black_box(&x), b, &mut h, &mut out, &mut ws);
        }));
    }

    let (flops_frame, rec_bytes) = g_costs(&g.metadata);
    let g_roof = steps as f64 * (flops_frame / peak + rec_bytes / l2);
    let gru_b1_roof = steps as f64 * (3.0 * (n * n) as f64 * 4.0 / l2) + 2.0 * (steps * 3 * n * n) as f64 / peak;
    let gru_b64_flops = 2.0 * (steps * 64 * 3 * n * 2 * n) as f64;
    println!("Machine: {}; FMA peak {:.1} GFLOP/s ({peak_isa}, one core), L2 read {:.1} GB/s; cinecam path {:?}; one thread everywhere.\n", cinecam_tools::roofline::cpu_model(), peak / 1e9, l2 / 1e9, isa.path());
    println!("| case | cinecam | PyTorch eager | ONNX Runtime | vs PyTorch | vs ORT | vs limit |\n|---|---|---|---|---|---|---|");
    let row = |case: &str, key: &str, limit: String| {
        let c = ours[key].as_f64().unwrap();
        // Peers run f32 only: a reduced-precision row compares with their f32 time.
        let peer_key = key.trim_end_matches(".bf16");
        let p = peers[format!("torch.{peer_key}")].as_f64().unwrap_or(f64::NAN);
        let o = peers[format!("ort.{peer_key}")].as_f64().unwrap_or(f64::NAN);
        let fmt = |s: f64| if s < 1e-3 { format!("{:.1} µs", s * 1e6) } else { format!("{:.3} ms", s * 1e3) };
        println!("| {case} | {} | {} | {} | {:.2}× | {:.2}× | {limit} |", fmt(c), fmt(p), fmt(o), p / c, o / c);
    };
    let c = |k: &str| ours[k].as_f64().unwrap();
    row("G, T = 150, B = 1", "g.b1", format!("{:.2}× own roofline ({:.3} ms)", c("g.b1") / g_roof, g_roof * 1e3));
    row("G, T = 150, B = 64", "g.b64", format!("{:.2}× own roofline", c("g.b64") / (64.0 * g_roof)));
    row("G, one streaming step", "g.step", String::from("-"));
    row("ψ, single adjust", "psi.b1", String::from("-"));
    row("ψ, batch of 1024", "psi.b1024", String::from("-"));
    row("GRU I = H = 256, T = 150, B = 1", "gru.b1", format!("{:.2}× roofline ({:.3} ms)", c("gru.b1") / gru_b1_roof, gru_b1_roof * 1e3));
    row("GRU I = H = 256, T = 150, B = 1, bf16 W_hh (peers f32)", "gru.b1.bf16", format!("{:.2}× f32 roofline", c("gru.b1.bf16") / gru_b1_roof));
    row("GRU I = H = 256, T = 150, B = 64", "gru.b64", format!("{:.0} % of FMA peak", gru_b64_flops / c("gru.b64") / peak * 100.0));
    println!("\ncinecam's G and ψ times include computing the features from raw poses; the peers start from precomputed, normalised features.");
}
