//! Numerically stable softmax: e^(x − max) / Σ e^(x − max), with the shared
//! exp approximation (relative error ≈ 2 ulp, so each output is within a few
//! ulp of the exact value).

use super::LANES;
use super::activation::exp_approx;
use super::norm::sum_lanes;

#[inline(always)]
fn softmax_lanes(x: &mut [f32]) {
    let mut acc = [f32::NEG_INFINITY; LANES];
    let mut chunks = x.chunks_exact(LANES);
    for c in &mut chunks {
        for (a, v) in acc.iter_mut().zip(c) {
            *a = a.max(*v);
        }
    }
    let max = chunks.remainder().iter().chain(&acc).fold(f32::NEG_INFINITY, |m, v| m.max(*v));
    let mut chunks = x.chunks_exact_mut(LANES);
    for c in &mut chunks {
        for v in c.iter_mut() {
            *v = exp_approx(*v - max);
        }
    }
    for v in chunks.into_remainder() {
        *v = exp_approx(*v - max);
    }
    let inv = 1.0 / sum_lanes(x, |v| v);
    for v in x.iter_mut() {
        *v *= inv;
    }
}

fn softmax_scalar(x: &mut [f32]) {
    let max = x.iter().fold(f32::NEG_INFINITY, |m, v| m.max(*v));
    let mut sum = 0.0;
    for v in x.iter_mut() {
        *v = exp_approx(*v - max);
        sum += *v;
    }
    for v in x.iter_mut() {
        *v /= sum;
    }
}

multiversion! {
    /// In place over one row. An empty row is left as is.
    pub fn softmax(x: &mut [f32]) {
        scalar: softmax_scalar, simd: softmax_lanes,
    }
}

/// Each row's max subtracted, then one exp pass over the whole matrix (long, so it
/// vectorises without a scalar tail per row), then each row scaled by its sum.
#[inline(always)]
fn softmax_rows_lanes(x: &mut [f32], n: usize) {
    for row in x.chunks_exact_mut(n) {
        let max = row.iter().fold(f32::NEG_INFINITY, |m, v| m.max(*v));
        row.iter_mut().for_each(|v| *v -= max);
    }
    let mut chunks = x.chunks_exact_mut(LANES);
    for c in &mut chunks {
        for v in c.iter_mut() {
            *v = exp_approx(*v);
        }
    }
    for v in chunks.into_remainder() {
        *v = exp_approx(*v);
    }
    for row in x.chunks_exact_mut(n) {
        let inv = 1.0 / sum_lanes(row, |v| v);
        row.iter_mut().for_each(|v| *v *= inv);
    }
}

fn softmax_rows_scalar(x: &mut [f32], n: usize) {
    x.chunks_exact_mut(n).for_each(softmax_scalar);
}

multiversion! {
    /// In place over each row of `n` values (`x.len()` a multiple of n > 0): many short rows,
    /// such as attention's scores, in one call.
    pub fn softmax_rows(x: &mut [f32], n: usize) {
        scalar: softmax_rows_scalar, simd: softmax_rows_lanes,
    }
}
