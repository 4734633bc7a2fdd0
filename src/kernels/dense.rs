//! Dense layers with `torch.nn.Linear` layout: y = x·Wᵀ + b, W is out×in
//! row-major, x and y hold whole rows. A [`Dense`] keeps W both ways: few rows
//! go through the hand-written GEMV of the chosen path over torch's rows, many
//! rows through the packed-panel GEMM of `gemm.rs`. Neither allocates.

use super::gemm::{PackedWeights, gemm};
use super::{Isa, LANES, Path};

/// From this many rows on, a non-scalar [`linear`] runs the GEMM.
pub const GEMM_MIN_ROWS: usize = 4;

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
    if isa.path() != Path::Scalar && rows >= GEMM_MIN_ROWS {
        gemm(isa, x, &w.packed, bias, y);
        return;
    }
    for (xr, yr) in x.chunks_exact(in_dim).zip(y.chunks_exact_mut(out_dim.max(1))) {
        matvec(isa, xr, &w.rows, yr);
        if let Some(b) = bias {
            yr.iter_mut().zip(b).for_each(|(v, b)| *v += b);
        }
    }
}

/// y = W·x for one row `x` and W (y.len() × x.len(), row-major) as given: the GEMV of
/// [`linear`], for operands made at run time (attention's keys).
///
/// # Panics
/// If `x` is empty or `w` is not y.len() rows of x.len().
pub fn matvec(isa: Isa, x: &[f32], w: &[f32], y: &mut [f32]) {
    assert!(!x.is_empty() && w.len() == x.len() * y.len(), "matvec: W is not y.len() × x.len()");
    match isa.path() {
        Path::Scalar => gemv_scalar(x, w, y),
        Path::Portable => gemv_portable(x, w, y),
        // SAFETY: the token proves the CPU has AVX2+FMA.
        #[cfg(target_arch = "x86_64")]
        Path::Avx2 => unsafe { x86::gemv_avx2(x, w, y) },
        // SAFETY: the token proves the CPU has AVX-512F.
        #[cfg(target_arch = "x86_64")]
        Path::Avx512 => unsafe { x86::gemv_avx512(x, w, y) },
        #[cfg(not(target_arch = "x86_64"))]
        _ => gemv_portable(x, w, y),
    }
}

fn gemv_scalar(x: &[f32], w: &[f32], y: &mut [f32]) {
    for (yo, wo) in y.iter_mut().zip(w.chunks_exact(x.len())) {
        *yo = wo.iter().zip(x).map(|(a, b)| a * b).sum();
    }
}

/// Dot product with `LANES` partial sums (LLVM keeps them in vectors).
#[inline(always)]
fn dot_lanes(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; LANES];
    let (mut ca, mut cb) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    for (xa, xb) in (&mut ca).zip(&mut cb) {
        for i in 0..LANES {
            acc[i] += xa[i] * xb[i];
        }
    }
    let tail: f32 = ca.remainder().iter().zip(cb.remainder()).map(|(a, b)| a * b).sum();
    acc.iter().sum::<f32>() + tail
}

fn gemv_portable(x: &[f32], w: &[f32], y: &mut [f32]) {
    for (yo, wo) in y.iter_mut().zip(w.chunks_exact(x.len())) {
        *yo = dot_lanes(wo, x);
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

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    /// Four output rows at a time share each load of x; a masked load
    /// handles the last `in % 16` columns.
    #[target_feature(enable = "avx512f")]
    pub(super) fn gemv_avx512(x: &[f32], w: &[f32], y: &mut [f32]) {
        let n = x.len();
        let full = n - n % 16;
        let mask = ((1u32 << (n % 16)) - 1) as u16;
        let mut rows = w.chunks_exact(n);
        for yo in y.chunks_mut(4) {
            let mut acc = [_mm512_setzero_ps(); 4];
            let ws: [&[f32]; 4] = std::array::from_fn(|i| if i < yo.len() { rows.next().unwrap_or(x) } else { x });
            for k in (0..full).step_by(16) {
                // SAFETY: k + 16 ≤ full ≤ n, and every row in `ws` has n floats.
                unsafe {
                    let xv = _mm512_loadu_ps(x.as_ptr().add(k));
                    for (a, r) in acc.iter_mut().zip(&ws) {
                        *a = _mm512_fmadd_ps(_mm512_loadu_ps(r.as_ptr().add(k)), xv, *a);
                    }
                }
            }
            // SAFETY: the mask covers only columns full..n.
            unsafe {
                let xv = _mm512_maskz_loadu_ps(mask, x.as_ptr().add(full));
                for (a, r) in acc.iter_mut().zip(&ws) {
                    *a = _mm512_fmadd_ps(_mm512_maskz_loadu_ps(mask, r.as_ptr().add(full)), xv, *a);
                }
            }
            for (v, a) in yo.iter_mut().zip(acc) {
                *v = _mm512_reduce_add_ps(a);
            }
        }
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn hsum8(v: __m256) -> f32 {
        let s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps::<1>(v));
        let s = _mm_add_ps(s, _mm_movehl_ps(s, s));
        _mm_cvtss_f32(_mm_add_ss(s, _mm_movehdup_ps(s)))
    }

    /// As the AVX-512 version with 8 lanes; the tail columns are scalar.
    #[target_feature(enable = "avx2,fma")]
    pub(super) fn gemv_avx2(x: &[f32], w: &[f32], y: &mut [f32]) {
        let n = x.len();
        let full = n - n % 8;
        let mut rows = w.chunks_exact(n);
        for yo in y.chunks_mut(4) {
            let mut acc = [_mm256_setzero_ps(); 4];
            let ws: [&[f32]; 4] = std::array::from_fn(|i| if i < yo.len() { rows.next().unwrap_or(x) } else { x });
            for k in (0..full).step_by(8) {
                // SAFETY: k + 8 ≤ full ≤ n, and every row in `ws` has n floats.
                unsafe {
                    let xv = _mm256_loadu_ps(x.as_ptr().add(k));
                    for (a, r) in acc.iter_mut().zip(&ws) {
                        *a = _mm256_fmadd_ps(_mm256_loadu_ps(r.as_ptr().add(k)), xv, *a);
                    }
                }
            }
            for ((v, a), r) in yo.iter_mut().zip(acc).zip(&ws) {
                let tail: f32 = r[full..].iter().zip(&x[full..]).map(|(a, b)| a * b).sum();
                *v = hsum8(a) + tail;
            }
        }
    }
}
