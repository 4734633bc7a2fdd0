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
    scaled: Vec<f32>,
    scores: Vec<f32>,
}

/// Writes `out` (n×dv) for n = q.len() / d tokens; allocation-free once `ws` has served n, d, dv.
///
/// # Panics
/// If `d` is 0, there are no tokens, or a slice length disagrees with n, d, dv.
pub fn attention(isa: Isa, q: &[f32], k: &[f32], v: &[f32], d: usize, ws: &mut AttentionWorkspace, out: &mut [f32]) {
    assert!(d > 0 && !q.is_empty() && q.len().is_multiple_of(d), "attention: q is not n×d");
    let n = q.len() / d;
    assert_eq!(k.len(), n * d, "attention: k is not n×d");
    assert_eq!(v.len() % n, 0, "attention: v is not n×dv");
    let dv = v.len() / n;
    assert_eq!(out.len(), n * dv, "attention: out is not n×dv");
    if dv == 0 {
        return;
    }
    let scale = 1.0 / (d as f32).sqrt();
    if ws.scores.len() < n * n {
        ws.scores.resize(n * n, 0.0);
    }
    let scores = &mut ws.scores[..n * n];
    if isa.path() == Path::Scalar {
        for (qi, oi) in q.chunks_exact(d).zip(out.chunks_exact_mut(dv)) {
            let s = &mut scores[..n];
            gemv_scalar(qi, k, s);
            s.iter_mut().for_each(|s| *s *= scale);
            softmax(isa, s);
            oi.fill(0.0);
            for (p, vj) in s.iter().zip(v.chunks_exact(dv)) {
                axpy(isa, *p, vj, oi);
            }
        }
        return;
    }
    ws.scaled.clear();
    ws.scaled.extend(k.iter().map(|x| x * scale));
    ws.keys.set(&ws.scaled, d);
    gemm(isa, q, &ws.keys, None, scores);
    softmax_rows(isa, scores, n);
    ws.values.set_transposed(v, dv);
    gemm(isa, scores, &ws.values, None, out);
}
