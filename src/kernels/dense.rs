//! Dense layers with `torch.nn.Linear` layout: y = x·Wᵀ + b, W is out×in
//! row-major, x and y hold whole rows. Few rows go through the hand-written
//! GEMV of the chosen path; many rows through `matrixmultiply::sgemm`, whose
//! packed micro-kernels (with their own AVX-512/AVX2/NEON detection) win
//! once there is reuse across rows.

use super::{Isa, LANES, Path};

/// From this many rows on, a non-scalar [`linear`] calls sgemm.
pub const GEMM_MIN_ROWS: usize = 8;

/// y[r] = W·x[r] + b for every row r of `x` (`in_dim` features each).
///
/// Allocation: none for fewer than [`GEMM_MIN_ROWS`] rows; above, sgemm
/// allocates its packing buffers once per call (per layer, never per element).
///
/// # Panics
/// If `in_dim` is 0 or the slice lengths disagree with the shapes.
pub fn linear(isa: Isa, x: &[f32], w: &[f32], bias: Option<&[f32]>, in_dim: usize, y: &mut [f32]) {
    assert!(in_dim > 0 && w.len().is_multiple_of(in_dim), "linear: W is not out×in");
    let out_dim = w.len() / in_dim;
    assert_eq!(x.len() % in_dim, 0, "linear: x is not whole rows");
    let rows = x.len() / in_dim;
    assert_eq!(y.len(), rows * out_dim, "linear: y is not rows×out");
    if let Some(b) = bias {
        assert_eq!(b.len(), out_dim, "linear: bias length");
    }
    if isa.path() != Path::Scalar && rows >= GEMM_MIN_ROWS {
        gemm(x, w, bias, in_dim, y);
        return;
    }
    for (xr, yr) in x.chunks_exact(in_dim).zip(y.chunks_exact_mut(out_dim.max(1))) {
        match isa.path() {
            Path::Scalar => gemv_scalar(xr, w, yr),
            Path::Portable => gemv_portable(xr, w, yr),
            // SAFETY: the token proves the CPU has AVX2+FMA.
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 => unsafe { x86::gemv_avx2(xr, w, yr) },
            // SAFETY: the token proves the CPU has AVX-512F.
            #[cfg(target_arch = "x86_64")]
            Path::Avx512 => unsafe { x86::gemv_avx512(xr, w, yr) },
            #[cfg(not(target_arch = "x86_64"))]
            _ => gemv_portable(xr, w, yr),
        }
        if let Some(b) = bias {
            yr.iter_mut().zip(b).for_each(|(v, b)| *v += b);
        }
    }
}

/// C = X·Wᵀ (+ b) through sgemm, Wᵀ read in place through its strides.
fn gemm(x: &[f32], w: &[f32], bias: Option<&[f32]>, in_dim: usize, y: &mut [f32]) {
    let out_dim = w.len() / in_dim;
    let rows = x.len() / in_dim;
    let beta = match bias {
        Some(b) => {
            y.chunks_exact_mut(out_dim).for_each(|r| r.copy_from_slice(b));
            1.0
        }
        None => 0.0,
    };
    // SAFETY: the strides describe exactly x (rows×in), Wᵀ (in×out, element
    // [k][j] at j·in + k) and y (rows×out), whose lengths `linear` checked.
    unsafe {
        matrixmultiply::sgemm(
            rows, in_dim, out_dim, 1.0,
            x.as_ptr(), in_dim as isize, 1,
            w.as_ptr(), 1, in_dim as isize,
            beta, y.as_mut_ptr(), out_dim as isize, 1,
        );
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
