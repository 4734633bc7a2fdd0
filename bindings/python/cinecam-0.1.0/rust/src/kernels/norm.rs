//! LayerNorm over the last dimension, with `torch.nn.LayerNorm` semantics:
//! y = (x − mean) / sqrt(var + eps) · gamma + beta, var biased (divides by n).

use super::LANES;

/// Σ x with `LANES` independent partial sums, so LLVM vectorises it.
#[inline(always)]
pub(crate) fn sum_lanes(x: &[f32], f: impl Fn(f32) -> f32) -> f32 {
    let mut acc = [0.0f32; LANES];
    let mut chunks = x.chunks_exact(LANES);
    for c in &mut chunks {
        for (a, v) in acc.iter_mut().zip(c) {
            *a += f(*v);
        }
    }
    let tail: f32 = chunks.remainder().iter().map(|v| f(*v)).sum();
    // Halving tree over the lanes (vector adds), not 15 dependent scalar adds: for the short
    // rows of ψ and G (16–64 features) that chain was most of a LayerNorm's time.
    let mut width = LANES / 2;
    while width > 0 {
        for i in 0..width {
            acc[i] += acc[i + width];
        }
        width /= 2;
    }
    acc[0] + tail
}

/// LeakyReLU with `slope` on the normalised value (slope 1 leaves it as is, bit for bit).
#[inline(always)]
fn leaky(v: f32, slope: f32) -> f32 {
    if v >= 0.0 { v } else { v * slope }
}

#[inline(always)]
fn layer_norm_lanes(x: &mut [f32], gamma: &[f32], beta: &[f32], eps: f32, slope: f32) {
    let n = gamma.len();
    for row in x.chunks_exact_mut(n) {
        let mean = sum_lanes(row, |v| v) / n as f32;
        let var = sum_lanes(row, |v| (v - mean) * (v - mean)) / n as f32;
        let inv = 1.0 / (var + eps).sqrt();
        for ((v, g), b) in row.iter_mut().zip(gamma).zip(beta) {
            *v = leaky((*v - mean) * inv * g + b, slope);
        }
    }
}

fn layer_norm_scalar(x: &mut [f32], gamma: &[f32], beta: &[f32], eps: f32, slope: f32) {
    let n = gamma.len();
    for row in x.chunks_exact_mut(n) {
        let mean = row.iter().sum::<f32>() / n as f32;
        let var = row.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / n as f32;
        let inv = 1.0 / (var + eps).sqrt();
        for ((v, g), b) in row.iter_mut().zip(gamma).zip(beta) {
            *v = leaky((*v - mean) * inv * g + b, slope);
        }
    }
}

multiversion! {
    fn layer_norm_dispatch(x: &mut [f32], gamma: &[f32], beta: &[f32], eps: f32, slope: f32) {
        scalar: layer_norm_scalar, simd: layer_norm_lanes,
    }
}

/// In place over each row of `x` (rows of `gamma.len()` features).
///
/// # Panics
/// If `gamma` and `beta` differ in length, are empty, or `x` is not whole rows.
pub fn layer_norm(isa: super::Isa, x: &mut [f32], gamma: &[f32], beta: &[f32], eps: f32) {
    layer_norm_leaky_relu(isa, x, gamma, beta, eps, 1.0);
}

/// [`layer_norm`] then LeakyReLU(`slope`) in the same pass over each row: what every
/// Linear → LayerNorm → LeakyReLU block of ψ and G runs (the same bits as the two kernels).
///
/// # Panics
/// As [`layer_norm`].
pub fn layer_norm_leaky_relu(isa: super::Isa, x: &mut [f32], gamma: &[f32], beta: &[f32], eps: f32, slope: f32) {
    assert!(!gamma.is_empty() && gamma.len() == beta.len(), "layer_norm: gamma/beta lengths");
    assert_eq!(x.len() % gamma.len(), 0, "layer_norm: x is not whole rows");
    layer_norm_dispatch(isa, x, gamma, beta, eps, slope);
}
