//! Dense layers with `torch.nn.Linear` layout: y = x·Wᵀ + b, W is out×in
//! row-major, x and y hold whole rows. A [`Dense`] keeps W both ways: the
//! SIMD paths run the packed-panel GEMM of `gemm.rs` (which has its own
//! single-row kernel), the scalar reference dot products over torch's rows.
//! Neither allocates.

use super::gemm::{PackedWeights, gemm};
use super::{Isa, Path};

/// A dense layer's weights, in torch's rows (for the GEMV) and in panels (for the GEMM).
#[derive(Clone, Debug)]
pub struct Dense {
    rows: Vec<f32>,
    packed: PackedWeights,
}

impl Dense {
    /// W as torch stores it: out×in row-major.
    ///
    /// # Panics
    /// If `in_dim` is 0 or `w` is not whole rows of `in_dim`.
    pub fn new(w: &[f32], in_dim: usize) -> Dense {
        Dense { rows: w.to_vec(), packed: PackedWeights::new(w, in_dim) }
    }

    pub fn in_dim(&self) -> usize {
        self.packed.in_dim()
    }

    pub fn out_dim(&self) -> usize {
        self.packed.out_dim()
    }

    /// W in torch's layout.
    pub fn weights(&self) -> &[f32] {
        &self.rows
    }
}

/// y[r] = W·x[r] + b for every row r of `x`; never allocates.
///
/// # Panics
/// If the slice lengths disagree with the shapes.
pub fn linear(isa: Isa, x: &[f32], w: &Dense, bias: Option<&[f32]>, y: &mut [f32]) {
    let (in_dim, out_dim) = (w.in_dim(), w.out_dim());
    assert_eq!(x.len() % in_dim, 0, "linear: x is not whole rows");
    let rows = x.len() / in_dim;
    assert_eq!(y.len(), rows * out_dim, "linear: y is not rows×out");
    if let Some(b) = bias {
        assert_eq!(b.len(), out_dim, "linear: bias length");
    }
    if isa.path() != Path::Scalar {
        gemm(isa, x, &w.packed, bias, y);
        return;
    }
    for (xr, yr) in x.chunks_exact(in_dim).zip(y.chunks_exact_mut(out_dim.max(1))) {
        gemv_scalar(xr, &w.rows, yr);
        if let Some(b) = bias {
            yr.iter_mut().zip(b).for_each(|(v, b)| *v += b);
        }
    }
}

/// y = W·x, one dot product per row of W in order: the scalar reference.
pub(super) fn gemv_scalar(x: &[f32], w: &[f32], y: &mut [f32]) {
    for (yo, wo) in y.iter_mut().zip(w.chunks_exact(x.len())) {
        *yo = wo.iter().zip(x).map(|(a, b)| a * b).sum();
    }
}

#[inline(always)]
fn axpy_lanes(alpha: f32, x: &[f32], y: &mut [f32]) {
    for (yv, xv) in y.iter_mut().zip(x) {
        *yv += alpha * xv;
    }
}

fn axpy_scalar(alpha: f32, x: &[f32], y: &mut [f32]) {
    for i in 0..y.len().min(x.len()) {
        y[i] += alpha * x[i];
    }
}

multiversion! {
    /// y ← y + alpha·x over the common length.
    pub fn axpy(alpha: f32, x: &[f32], y: &mut [f32]) {
        scalar: axpy_scalar, simd: axpy_lanes,
    }
}
