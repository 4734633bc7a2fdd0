//! Single-head scaled dot-product self-attention over a small token set:
//! out = softmax(Q·Kᵀ / √d) · V, with Q, K, V already projected (n×d, n×d,
//! n×dv row-major), as `torch.nn.functional.scaled_dot_product_attention`
//! computes for one head without mask or dropout.
//!
//! The SIMD paths pack K (scaled by 1/√d) and V into GEMM panels in the caller's
//! workspace and run two GEMMs around one softmax per row; the scalar path is the
//! textbook loop of dot products and axpys.

use super::gemm::{PackedWeights, gemm};
use super::softmax::softmax_rows;
use super::dense::gemv_scalar;
use super::{Isa, Path, axpy, softmax};

/// Scratch of [`attention`]: the packed keys and values and the n×n scores.
#[derive(Clone, Debug, Default)]
pub struct AttentionWorkspace {
    keys: PackedWeights,
    values: PackedWeights,
    scores: Vec<f32>,
}

/// Self-attention within each sample of `tokens` tokens: q, k (samples·tokens × d) and v
/// (samples·tokens × dv) hold the samples one after another, and `out` gets each sample's
/// softmax(QKᵀ/√d)·V. All samples' scores go through one softmax pass. Allocation-free once
/// `ws` has served a call this large.
///
/// # Panics
/// If `d` or `tokens` is 0, there are no tokens, or a slice length disagrees with them.
#[allow(clippy::too_many_arguments)]
pub fn attention(isa: Isa, q: &[f32], k: &[f32], v: &[f32], tokens: usize, d: usize, ws: &mut AttentionWorkspace, out: &mut [f32]) {
    let n = tokens;
    assert!(d > 0 && n > 0 && !q.is_empty() && q.len().is_multiple_of(n * d), "attention: q is not samples×tokens×d");
    let samples = q.len() / (n * d);
    assert_eq!(k.len(), q.len(), "attention: k is not samples×tokens×d");
    assert_eq!(v.len() % (samples * n), 0, "attention: v is not samples×tokens×dv");
    let dv = v.len() / (samples * n);
    assert_eq!(out.len(), samples * n * dv, "attention: out is not samples×tokens×dv");
    if dv == 0 {
        return;
    }
    let scale = 1.0 / (d as f32).sqrt();
    if ws.scores.len() < samples * n * n {
        ws.scores.resize(samples * n * n, 0.0);
    }
    let scores = &mut ws.scores[..samples * n * n];
    let span = |s: usize, width: usize| s * n * width..(s + 1) * n * width;
    if isa.path() == Path::Scalar {
        for s in 0..samples {
            let (ks, vs) = (&k[span(s, d)], &v[span(s, dv)]);
            for (qi, oi) in q[span(s, d)].chunks_exact(d).zip(out[span(s, dv)].chunks_exact_mut(dv)) {
                let row = &mut scores[..n];
                gemv_scalar(qi, ks, row);
                row.iter_mut().for_each(|x| *x *= scale);
                softmax(isa, row);
                oi.fill(0.0);
                for (p, vj) in row.iter().zip(vs.chunks_exact(dv)) {
                    axpy(isa, *p, vj, oi);
                }
            }
        }
        return;
    }
    for s in 0..samples {
        ws.keys.set(&k[span(s, d)], d, scale);
        gemm(isa, &q[span(s, d)], &ws.keys, None, &mut scores[span(s, n)]);
    }
    softmax_rows(isa, scores, n);
    for s in 0..samples {
        ws.values.set_transposed(&v[span(s, dv)], dv);
        gemm(isa, &scores[span(s, n)], &ws.values, None, &mut out[span(s, dv)]);
    }
}
