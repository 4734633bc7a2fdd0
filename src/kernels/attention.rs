//! Single-head scaled dot-product self-attention over a small token set:
//! out = softmax(Q·Kᵀ / √d) · V, with Q, K, V already projected (n×d, n×d,
//! n×dv row-major), as `torch.nn.functional.scaled_dot_product_attention`
//! computes for one head without mask or dropout. Built from the dispatched
//! GEMV, softmax and axpy, so it runs on whichever path `isa` names.

use super::{Isa, axpy, matvec, softmax};

/// Writes `out` (n×dv) for n = q.len() / d tokens; `scores` is caller
/// scratch of at least n floats.
///
/// # Panics
/// If `d` is 0, there are no tokens, or a slice length disagrees with n, d, dv.
pub fn attention(isa: Isa, q: &[f32], k: &[f32], v: &[f32], d: usize, scores: &mut [f32], out: &mut [f32]) {
    assert!(d > 0 && !q.is_empty() && q.len().is_multiple_of(d), "attention: q is not n×d");
    let n = q.len() / d;
    assert_eq!(k.len(), n * d, "attention: k is not n×d");
    assert_eq!(v.len() % n, 0, "attention: v is not n×dv");
    let dv = v.len() / n;
    assert_eq!(out.len(), n * dv, "attention: out is not n×dv");
    if dv == 0 {
        return;
    }
    let scores = &mut scores[..n];
    let scale = 1.0 / (d as f32).sqrt();
    for (qi, oi) in q.chunks_exact(d).zip(out.chunks_exact_mut(dv)) {
        matvec(isa, qi, k, scores);
        scores.iter_mut().for_each(|s| *s *= scale);
        softmax(isa, scores);
        oi.fill(0.0);
        for (p, vj) in scores.iter().zip(v.chunks_exact(dv)) {
            axpy(isa, *p, vj, oi);
        }
    }
}
