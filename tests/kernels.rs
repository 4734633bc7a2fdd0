//! Every kernel on every path this CPU has, against the scalar reference and
//! against exact (f64) or textbook implementations. Behaviour only, no timing.

use cinecam::kernels::{Precision, self, Gru, GruWorkspace, Isa, Path};

/// xorshift64*: deterministic inputs without a dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40) as f32 / (1u64 << 24) as f32;
        2.0 * u - 1.0
    }
    fn vec(&mut self, n: usize, scale: f32) -> Vec<f32> {
        (0..n).map(|_| self.next() * scale).collect()
    }
}

fn paths() -> Vec<Isa> {
    let all = Isa::available();
    assert!(all.contains(&Isa::SCALAR) && all.contains(&Isa::PORTABLE));
    all
}

fn max_abs_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max)
}

#[test]
fn dispatch_matches_cpu_features() {
    let all = paths();
    assert_eq!(Isa::best(), *all.last().unwrap());
    #[cfg(target_arch = "x86_64")]
    {
        let avx2 = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") && is_x86_feature_detected!("f16c");
        assert_eq!(Isa::new(Path::Avx2).is_some(), avx2);
        assert_eq!(Isa::new(Path::Avx512).is_some(), is_x86_feature_detected!("avx512f") && avx2);
    }
    #[cfg(not(target_arch = "x86_64"))]
    assert_eq!(all, vec![Isa::SCALAR, Isa::PORTABLE]);
}

#[test]
fn env_value_resolution() {
    assert_eq!(Isa::from_env_value(None), Ok(Isa::best()));
    assert_eq!(Isa::from_env_value(Some("scalar")), Ok(Isa::SCALAR));
    assert_eq!(Isa::from_env_value(Some(" Portable ")), Ok(Isa::PORTABLE));
    let bad = Isa::from_env_value(Some("sse9")).unwrap_err();
    assert!(bad.contains("CINECAM_ISA") && bad.contains("scalar, portable, avx2, avx512"), "{bad}");
    for path in [Path::Avx2, Path::Avx512] {
        match Isa::new(path) {
            Some(isa) => assert_eq!(Isa::from_env_value(Some(path.name())), Ok(isa)),
            None => {
                let why = Isa::from_env_value(Some(path.name())).unwrap_err();
                assert!(why.contains("lacks"), "{why}");
            }
        }
    }
}

/// Runs in a child process with `CINECAM_ISA` set (see `env_override_forces_path`).
#[test]
#[ignore = "spawned by env_override_forces_path"]
fn env_override_child() {
    let want = std::env::var("CINECAM_EXPECT").expect("run by env_override_forces_path");
    assert_eq!(Isa::active().path().name(), want);
    assert_eq!(Isa::active(), Isa::active());
}

#[test]
fn env_override_forces_path() {
    let exe = std::env::current_exe().unwrap();
    let mut cases: Vec<(String, String)> = paths().iter().map(|i| (i.path().name().into(), i.path().name().into())).collect();
    // An unknown name falls back to the fastest path.
    cases.push(("bogus".into(), Isa::best().path().name().into()));
    for (value, expect) in cases {
        let out = std::process::Command::new(&exe)
            .args(["--exact", "env_override_child", "--ignored", "--nocapture"])
            .env("CINECAM_ISA", &value)
            .env("CINECAM_EXPECT", &expect)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success() && text.contains("1 passed"), "CINECAM_ISA={value}: {text}");
        if value == "bogus" {
            assert!(String::from_utf8_lossy(&out.stderr).contains("is not one of"));
        }
    }
}

/// Classical worst-case bound for two summation orders of n products:
/// |Δ| ≤ 2·(n + 2)·2⁻²⁴·Σ|w·x|.
fn dot_tolerance(n: usize, abs_sum: f32) -> f32 {
    2.0 * (n as f32 + 2.0) * f32::EPSILON / 2.0 * abs_sum + 1e-30
}

#[test]
fn linear_every_path_matches_scalar() {
    let mut rng = Rng(7);
    for &(rows, i, o) in &[(1, 1, 1), (1, 17, 5), (2, 16, 16), (3, 33, 7), (4, 8, 32), (5, 65, 33), (7, 31, 19), (8, 33, 19), (9, 1, 3), (21, 32, 32), (64, 100, 13), (150, 256, 96), (13, 58, 64)] {
        let x = rng.vec(rows * i, 1.0);
        let w = rng.vec(o * i, 0.5);
        let b = rng.vec(o, 0.5);
        let dense = kernels::Dense::new(&w, i);
        for bias in [None, Some(&b[..])] {
            let mut want = vec![0.0; rows * o];
            kernels::linear(Isa::SCALAR, &x, &dense, bias, &mut want);
            // The reference itself against f64.
            for r in 0..rows {
                for j in 0..o {
                    let exact: f64 = (0..i).map(|k| w[j * i + k] as f64 * x[r * i + k] as f64).sum::<f64>()
                        + bias.map_or(0.0, |b| b[j] as f64);
                    let abs: f32 = (0..i).map(|k| (w[j * i + k] * x[r * i + k]).abs()).sum();
                    assert!((want[r * o + j] as f64 - exact).abs() <= dot_tolerance(i, abs) as f64 + 1e-7);
                }
            }
            for isa in paths() {
                let mut got = vec![f32::NAN; rows * o];
                kernels::linear(isa, &x, &dense, bias, &mut got);
                for r in 0..rows {
                    for j in 0..o {
                        let abs: f32 = (0..i).map(|k| (w[j * i + k] * x[r * i + k]).abs()).sum();
                        let d = (got[r * o + j] - want[r * o + j]).abs();
                        assert!(d <= dot_tolerance(i, abs) + 1e-7, "{isa:?} rows={rows} in={i} out={o}: Δ={d}");
                    }
                }
            }
        }
    }
}

#[test]
fn axpy_every_path() {
    let mut rng = Rng(8);
    for n in [0, 1, 15, 16, 17, 100] {
        let x = rng.vec(n, 1.0);
        let y0 = rng.vec(n, 1.0);
        let mut want = y0.clone();
        kernels::axpy(Isa::SCALAR, 0.37, &x, &mut want);
        for isa in paths() {
            let mut got = y0.clone();
            kernels::axpy(isa, 0.37, &x, &mut got);
            assert!(max_abs_diff(&got, &want) <= 1e-7, "{isa:?} n={n}");
        }
    }
}

#[test]
fn layer_norm_every_path() {
    let mut rng = Rng(9);
    for &(rows, n) in &[(1, 1), (3, 5), (2, 16), (4, 17), (5, 64), (2, 255), (1, 1000)] {
        let x: Vec<f32> = rng.vec(rows * n, 3.0).iter().map(|v| v + 2.0).collect();
        let g = rng.vec(n, 1.5);
        let b = rng.vec(n, 0.5);
        let mut want = x.clone();
        kernels::layer_norm(Isa::SCALAR, &mut want, &g, &b, 1e-5);
        // torch semantics in f64: biased variance, eps inside the sqrt.
        for (r, row) in x.chunks(n).enumerate() {
            let mean = row.iter().map(|v| *v as f64).sum::<f64>() / n as f64;
            let var = row.iter().map(|v| (*v as f64 - mean).powi(2)).sum::<f64>() / n as f64;
            for j in 0..n {
                let exact = (row[j] as f64 - mean) / (var + 1e-5).sqrt() * g[j] as f64 + b[j] as f64;
                assert!((want[r * n + j] as f64 - exact).abs() <= 1e-5, "n={n}");
            }
        }
        for isa in paths() {
            let mut got = x.clone();
            kernels::layer_norm(isa, &mut got, &g, &b, 1e-5);
            assert!(max_abs_diff(&got, &want) <= 1e-5, "{isa:?} n={n}");
        }
    }
}

#[test]
fn leaky_relu_every_path_is_exact() {
    let mut x = Rng(10).vec(1037, 4.0);
    x.extend([0.0, -0.0, f32::INFINITY, f32::NEG_INFINITY, f32::MAX, -f32::MAX]);
    for slope in [0.01, 0.2, 1.0] {
        let want: Vec<f32> = x.iter().map(|v| if *v >= 0.0 { *v } else { v * slope }).collect();
        for isa in paths() {
            let mut got = x.clone();
            kernels::leaky_relu(isa, &mut got, slope);
            assert!(got.iter().zip(&want).all(|(a, b)| a.to_bits() == b.to_bits() || a == b), "{isa:?}");
        }
    }
}

#[test]
fn softmax_every_path_is_stable_and_exact() {
    let mut rng = Rng(11);
    for n in [1, 2, 15, 16, 17, 100, 1000] {
        for scale in [1.0, 50.0, 1000.0] {
            let x = rng.vec(n, scale);
            let max = x.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v as f64));
            let sum: f64 = x.iter().map(|v| (*v as f64 - max).exp()).sum();
            for isa in paths() {
                let mut got = x.clone();
                kernels::softmax(isa, &mut got);
                let total: f32 = got.iter().sum();
                assert!((total - 1.0).abs() <= 1e-5, "{isa:?} n={n}: Σ = {total}");
                for (g, v) in got.iter().zip(&x) {
                    let exact = (*v as f64 - max).exp() / sum;
                    assert!(g.is_finite() && (*g as f64 - exact).abs() <= 1e-6, "{isa:?} n={n} scale={scale}");
                }
            }
        }
    }
}

#[test]
fn softmax_rows_every_path_equals_softmax_of_each_row() {
    let mut rng = Rng(17);
    for (rows, n) in [(1, 1), (21, 21), (6, 6), (3, 17), (5, 40)] {
        let x = rng.vec(rows * n, 30.0);
        for isa in paths() {
            let mut got = x.clone();
            kernels::softmax::softmax_rows(isa, &mut got, n);
            for (g, row) in got.chunks_exact(n).zip(x.chunks_exact(n)) {
                let mut want = row.to_vec();
                kernels::softmax(Isa::SCALAR, &mut want);
                assert!(max_abs_diff(g, &want) <= 1e-6, "{isa:?} rows={rows} n={n}");
            }
        }
    }
}

/// Every 509th f32 bit pattern of both signs (≈ 8.4 M values spanning the
/// whole range), a 1e-4 grid over [-20, 20], and the special values.
fn sweep_inputs() -> Vec<f32> {
    let mut x: Vec<f32> = (0..0x7F80_0000u32).step_by(509).flat_map(|b| [f32::from_bits(b), -f32::from_bits(b)]).collect();
    x.extend((-200_000..=200_000).map(|i| i as f32 * 1e-4));
    x.extend([0.0, -0.0, f32::MIN_POSITIVE, -f32::MIN_POSITIVE, 1e-45, -1e-45, f32::MAX, f32::MIN, 87.0, 88.0, 89.0, -87.0, -88.0, -89.0, 44.0, -44.0]);
    x
}

fn check_approximation(name: &str, f: fn(Isa, &mut [f32]), exact: fn(f64) -> f64, bound: f32, lo: f32, hi: f32) {
    let x = sweep_inputs();
    for isa in paths() {
        let mut y = x.clone();
        f(isa, &mut y);
        let mut worst = (0.0f64, 0.0f32);
        for (xv, yv) in x.iter().zip(&y) {
            assert!(!yv.is_nan() && (lo..=hi).contains(yv), "{name} {isa:?}: f({xv}) = {yv}");
            let e = (*yv as f64 - exact(*xv as f64)).abs();
            if e > worst.0 {
                worst = (e, *xv);
            }
        }
        println!("{name} {:?}: max abs error {:.3e} at x = {}", isa.path(), worst.0, worst.1);
        assert!(worst.0 <= bound as f64, "{name} {isa:?}: error {:e} at {} exceeds {bound:e}", worst.0, worst.1);
        let mut inf = [f32::INFINITY, f32::NEG_INFINITY];
        f(isa, &mut inf);
        for (y, limit) in inf.iter().zip([exact(f64::INFINITY), exact(f64::NEG_INFINITY)]) {
            assert!((*y as f64 - limit).abs() <= bound as f64, "{name} {isa:?}: {y} at ±inf");
        }
    }
}

#[test]
fn sigmoid_error_bound_over_whole_range() {
    check_approximation("sigmoid", kernels::sigmoid, |x| 1.0 / (1.0 + (-x).exp()), kernels::SIGMOID_MAX_ABS_ERROR, 0.0, 1.0);
}

#[test]
fn tanh_error_bound_over_whole_range() {
    check_approximation("tanh", kernels::tanh, f64::tanh, kernels::TANH_MAX_ABS_ERROR, -1.0, 1.0);
}

#[test]
fn attention_every_path_matches_exact() {
    let mut rng = Rng(12);
    for &(n, d, dv) in &[(1, 1, 1), (6, 8, 8), (21, 13, 5), (7, 32, 17)] {
        let (q, k, v) = (rng.vec(n * d, 1.0), rng.vec(n * d, 1.0), rng.vec(n * dv, 1.0));
        for isa in paths() {
            let mut out = vec![f32::NAN; n * dv];
            kernels::attention(isa, &q, &k, &v, n, d, &mut kernels::AttentionWorkspace::default(), &mut out);
            for i in 0..n {
                let s: Vec<f64> = (0..n)
                    .map(|j| (0..d).map(|c| q[i * d + c] as f64 * k[j * d + c] as f64).sum::<f64>() / (d as f64).sqrt())
                    .collect();
                let m = s.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                let z: f64 = s.iter().map(|v| (v - m).exp()).sum();
                for c in 0..dv {
                    let exact: f64 = (0..n).map(|j| (s[j] - m).exp() / z * v[j * dv + c] as f64).sum();
                    assert!((out[i * dv + c] as f64 - exact).abs() <= 1e-5, "{isa:?} n={n} d={d}");
                }
            }
        }
    }
}

#[test]
fn attention_over_several_samples_equals_each_sample_alone() {
    let mut rng = Rng(18);
    let (samples, n, d, dv) = (5, 21, 32, 32);
    let (q, k, v) = (rng.vec(samples * n * d, 1.0), rng.vec(samples * n * d, 1.0), rng.vec(samples * n * dv, 1.0));
    for isa in paths() {
        let mut ws = kernels::AttentionWorkspace::default();
        let mut all = vec![f32::NAN; samples * n * dv];
        kernels::attention(isa, &q, &k, &v, n, d, &mut ws, &mut all);
        for s in 0..samples {
            let mut one = vec![f32::NAN; n * dv];
            let (a, b) = (s * n * d..(s + 1) * n * d, s * n * dv..(s + 1) * n * dv);
            kernels::attention(isa, &q[a.clone()], &k[a], &v[b.clone()], n, d, &mut ws, &mut one);
            assert_eq!(&all[b], &one[..], "{isa:?} sample {s}: a batch gives each sample the bits it gets alone");
        }
    }
}

/// A GRU layer with torch's default init, U(−1/√H, 1/√H).
fn random_gru(rng: &mut Rng, i: usize, h: usize) -> (Gru, [Vec<f32>; 4]) {
    let s = 1.0 / (h as f32).sqrt();
    let t = [rng.vec(3 * h * i, s), rng.vec(3 * h * h, s), rng.vec(3 * h, s), rng.vec(3 * h, s)];
    (Gru::new(i, h, &t[0], &t[1], &t[2], &t[3]), t)
}

/// The torch.nn.GRU equations, literally, in f64 with exact σ and tanh.
fn textbook_gru(i: usize, h: usize, [wih, whh, bih, bhh]: &[Vec<f32>; 4], x: &[f32], batch: usize, h0: &[f32]) -> Vec<f64> {
    let sig = |v: f64| 1.0 / (1.0 + (-v).exp());
    let mut state: Vec<f64> = h0.iter().map(|v| *v as f64).collect();
    let mut out = Vec::new();
    for xt in x.chunks(batch * i) {
        let mut next = vec![0.0; batch * h];
        for b in 0..batch {
            let xb = &xt[b * i..][..i];
            let hb = &state[b * h..][..h];
            let gi = |row: usize| bih[row] as f64 + (0..i).map(|k| wih[row * i + k] as f64 * xb[k] as f64).sum::<f64>();
            let gh = |row: usize| bhh[row] as f64 + (0..h).map(|k| whh[row * h + k] as f64 * hb[k]).sum::<f64>();
            for j in 0..h {
                let r = sig(gi(j) + gh(j));
                let z = sig(gi(h + j) + gh(h + j));
                let n = (gi(2 * h + j) + r * gh(2 * h + j)).tanh();
                next[b * h + j] = (1.0 - z) * n + z * hb[j];
            }
        }
        out.extend_from_slice(&next);
        state = next;
    }
    out
}

const GRU_CASES: [(usize, usize, usize, usize); 7] =
    [(1, 1, 1, 1), (5, 3, 4, 2), (7, 17, 5, 3), (16, 16, 3, 9), (33, 40, 6, 13), (64, 48, 5, 17), (20, 256, 3, 2)];

#[test]
fn gru_every_path_matches_textbook_torch_equations() {
    let mut rng = Rng(13);
    for &(i, h, t, b) in &GRU_CASES {
        let (gru, tensors) = random_gru(&mut rng, i, h);
        let x = rng.vec(t * b * i, 1.5);
        let h0 = rng.vec(b * h, 0.8);
        let want = textbook_gru(i, h, &tensors, &x, b, &h0);
        let mut reference = vec![0.0; t * b * h];
        for isa in paths() {
            let mut ws = GruWorkspace::new(&gru, t, b);
            let mut state = h0.clone();
            let mut out = vec![f32::NAN; t * b * h];
            gru.forward(isa, &x, b, &mut state, &mut out, &mut ws);
            let worst = out.iter().zip(&want).map(|(a, e)| (*a as f64 - e).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-5, "{isa:?} I={i} H={h} T={t} B={b}: {worst:e} from textbook");
            assert_eq!(&state[..], &out[(t - 1) * b * h..], "{isa:?}: final state");
            if isa == Isa::SCALAR {
                reference = out;
            } else {
                let d = max_abs_diff(&out, &reference);
                assert!(d <= 2e-6, "{isa:?} I={i} H={h} T={t} B={b}: {d:e} from scalar");
            }
        }
    }
}

#[test]
fn gru_step_matches_forward() {
    let mut rng = Rng(14);
    for &(i, h, t, b) in &GRU_CASES {
        let (gru, _) = random_gru(&mut rng, i, h);
        let x = rng.vec(t * b * i, 1.0);
        let h0 = rng.vec(b * h, 0.5);
        for isa in paths() {
            let mut ws = GruWorkspace::new(&gru, t, b);
            let mut out = vec![0.0; t * b * h];
            let mut state = h0.clone();
            gru.forward(isa, &x, b, &mut state, &mut out, &mut ws);
            let mut streamed = h0.clone();
            for (s, xt) in x.chunks(b * i).enumerate() {
                gru.step(isa, xt, &mut streamed, &mut ws);
                let d = max_abs_diff(&streamed, &out[s * b * h..][..b * h]);
                assert!(d <= 1e-6, "{isa:?} I={i} H={h} B={b} step {s}: {d:e}");
            }
        }
    }
}

/// The documented bound (docs/KERNELS.md, "f16 weights") on |h_f16 − h_f32| over a whole
/// sequence, for torch's default init: each weight moves by ≤ 2⁻⁸ of itself, so a gate's
/// pre-activation by ≤ 2⁻⁸·Σ|w·h|, and the state's contraction keeps
/// the steps' errors from adding up.
const GRU_BF16_MAX_ABS_ERROR: f64 = 2e-3;

#[test]
fn gru_bf16_weights_every_path_matches_scalar_and_stays_within_the_bound_of_f32() {
    let mut rng = Rng(16);
    for &(i, h, t, b) in GRU_CASES.iter().chain(&[(256, 256, 150, 1), (64, 64, 150, 5)]) {
        let (gru, _) = random_gru(&mut rng, i, h);
        let half = gru.clone().with_precision(Precision::Bf16);
        assert_eq!((gru.precision(), half.precision()), (Precision::F32, Precision::Bf16));
        let x = rng.vec(t * b * i, 1.5);
        let h0 = rng.vec(b * h, 0.8);
        let run = |g: &Gru, isa: Isa| {
            let (mut state, mut out) = (h0.clone(), vec![f32::NAN; t * b * h]);
            g.forward(isa, &x, b, &mut state, &mut out, &mut GruWorkspace::new(g, t, b));
            out
        };
        let (exact, reference) = (run(&gru, Isa::SCALAR), run(&half, Isa::SCALAR));
        let worst = exact.iter().zip(&reference).map(|(a, e)| (*a as f64 - *e as f64).abs()).fold(0.0, f64::max);
        assert!(worst <= GRU_BF16_MAX_ABS_ERROR, "I={i} H={h} T={t} B={b}: bf16 is {worst:e} from f32");
        for isa in paths() {
            let d = max_abs_diff(&run(&half, isa), &reference);
            assert!(d <= 2e-6, "{isa:?} I={i} H={h} T={t} B={b}: bf16 {d:e} from the scalar bf16 reference");
        }
    }
}

#[test]
fn gru_workspace_grows_when_too_small() {
    let mut rng = Rng(15);
    let (gru, _) = random_gru(&mut rng, 3, 5);
    let mut ws = GruWorkspace::default();
    let (x, mut state, mut out) = (rng.vec(4 * 2 * 3, 1.0), vec![0.0; 2 * 5], vec![0.0; 4 * 2 * 5]);
    gru.forward(Isa::best(), &x, 2, &mut state, &mut out, &mut ws);
    assert!(out.iter().all(|v| v.is_finite() && v.abs() < 1.0));
}
