//! LeakyReLU and the exp / sigmoid / tanh approximations used by every path.
//!
//! `exp` is Cephes-style: the input is clamped to [-87, 88] (so no path can
//! overflow to inf or build a NaN), split as x = n·ln2 + r with |r| ≤ ln2/2
//! (Cody–Waite, two-part ln2), e^r from a degree-7 polynomial, and 2^n put in
//! the exponent bits. sigmoid(x) = 1 / (1 + e^(−x)); tanh(x) = 2·sigmoid(2x) − 1.
//! The AVX-512 path replaces the division with a reciprocal estimate plus one
//! Newton step. Measured maximum absolute errors (every path, the whole f32
//! range; see `docs/KERNELS.md` and `tests/kernels.rs`) are the constants
//! [`SIGMOID_MAX_ABS_ERROR`] and [`TANH_MAX_ABS_ERROR`]. NaN inputs are not propagated (they map to a finite value):
//! callers validate inputs upstream.

use super::{Isa, LANES, Path};

/// Documented bound on |sigmoid(x) − σ(x)| for every f32 x, every path.
pub const SIGMOID_MAX_ABS_ERROR: f32 = 1.2e-7;
/// Documented bound on |tanh(x) − tanh_exact(x)| for every f32 x, every path.
pub const TANH_MAX_ABS_ERROR: f32 = 2.4e-7;

const EXP_LO: f32 = -87.0;
const EXP_HI: f32 = 88.0;
const LOG2E: f32 = std::f32::consts::LOG2_E;
/// ln2 split so that n·LN2_HI is exact for |n| ≤ 2^9.
const LN2_HI: f32 = 0.693_359_4;
const LN2_LO: f32 = -2.121_944_4e-4;
/// 1.5·2^23: adding it rounds to an integer held in the low mantissa bits.
const ROUND: f32 = 12_582_912.0;
/// Cephes expf coefficients: e^r ≈ 1 + r + r²·P(r).
const P: [f32; 6] = [
    1.987_569_1e-4,
    1.398_199_9e-3,
    8.333_452e-3,
    4.166_579_6e-2,
    1.666_666_5e-1,
    0.5,
];

/// e^x, clamped to e^[-87, 88]; relative error ≈ 2 ulp.
#[inline(always)]
pub(crate) fn exp_approx(x: f32) -> f32 {
    // max/min rather than clamp: they map NaN to a bound, exactly like the
    // x86 max_ps/min_ps below, so every path agrees on every input.
    #[allow(clippy::manual_clamp)]
    let x = x.max(EXP_LO).min(EXP_HI);
    let t = x * LOG2E + ROUND;
    let n = t - ROUND;
    let r = x - n * LN2_HI - n * LN2_LO;
    let mut p = P[0];
    for c in &P[1..] {
        p = p * r + c;
    }
    let e = p * (r * r) + r + 1.0;
    // (bits(t) − bits(ROUND)) is n; + 127 then << 23 builds 2^n, n ∈ [-126, 127].
    let n_bits = t.to_bits().wrapping_sub(ROUND.to_bits()).wrapping_add(127) << 23;
    e * f32::from_bits(n_bits)
}

/// σ(x) = 1 / (1 + e^(−x)).
#[inline(always)]
pub(crate) fn sigmoid_approx(x: f32) -> f32 {
    1.0 / (1.0 + exp_approx(-x))
}

/// tanh(x) = 2·σ(2x) − 1.
#[inline(always)]
pub(crate) fn tanh_approx(x: f32) -> f32 {
    2.0 * sigmoid_approx(2.0 * x) - 1.0
}

/// Applies `f` lane-structured so LLVM vectorises the loop.
#[inline(always)]
fn map_lanes(x: &mut [f32], f: impl Fn(f32) -> f32 + Copy) {
    let mut chunks = x.chunks_exact_mut(LANES);
    for c in &mut chunks {
        for v in c.iter_mut() {
            *v = f(*v);
        }
    }
    for v in chunks.into_remainder() {
        *v = f(*v);
    }
}

#[inline(always)]
fn leaky_relu_lanes(x: &mut [f32], slope: f32) {
    map_lanes(x, |v| if v >= 0.0 { v } else { v * slope });
}

fn leaky_relu_scalar(x: &mut [f32], slope: f32) {
    for v in x {
        if *v < 0.0 {
            *v *= slope;
        }
    }
}

multiversion! {
    /// In place: x ← x if x ≥ 0 else slope·x (`torch.nn.LeakyReLU(slope)`).
    pub fn leaky_relu(x: &mut [f32], slope: f32) {
        scalar: leaky_relu_scalar, simd: leaky_relu_lanes,
    }
}

/// In place: x ← σ(x), with the error bound in the module docs.
pub fn sigmoid(isa: Isa, x: &mut [f32]) {
    match isa.path() {
        Path::Scalar => x.iter_mut().for_each(|v| *v = sigmoid_approx(*v)),
        Path::Portable => map_lanes(x, sigmoid_approx),
        // SAFETY: the token proves the CPU has AVX2+FMA.
        #[cfg(target_arch = "x86_64")]
        Path::Avx2 => unsafe { x86::map_avx2::<false>(x) },
        // SAFETY: the token proves the CPU has AVX-512F.
        #[cfg(target_arch = "x86_64")]
        Path::Avx512 => unsafe { x86::map_avx512::<false>(x) },
        #[cfg(not(target_arch = "x86_64"))]
        _ => map_lanes(x, sigmoid_approx),
    }
}

/// In place: x ← tanh(x), with the error bound in the module docs.
pub fn tanh(isa: Isa, x: &mut [f32]) {
    match isa.path() {
        Path::Scalar => x.iter_mut().for_each(|v| *v = tanh_approx(*v)),
        Path::Portable => map_lanes(x, tanh_approx),
        // SAFETY: the token proves the CPU has AVX2+FMA.
        #[cfg(target_arch = "x86_64")]
        Path::Avx2 => unsafe { x86::map_avx2::<true>(x) },
        // SAFETY: the token proves the CPU has AVX-512F.
        #[cfg(target_arch = "x86_64")]
        Path::Avx512 => unsafe { x86::map_avx512::<true>(x) },
        #[cfg(not(target_arch = "x86_64"))]
        _ => map_lanes(x, tanh_approx),
    }
}

/// Register-level versions, shared with the fused GRU gates.
#[cfg(target_arch = "x86_64")]
pub(crate) mod x86 {
    use super::*;
    use std::arch::x86_64::*;

    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(crate) fn exp16(x: __m512) -> __m512 {
        let x = _mm512_min_ps(_mm512_max_ps(x, _mm512_set1_ps(EXP_LO)), _mm512_set1_ps(EXP_HI));
        let t = _mm512_fmadd_ps(x, _mm512_set1_ps(LOG2E), _mm512_set1_ps(ROUND));
        let n = _mm512_sub_ps(t, _mm512_set1_ps(ROUND));
        let r = _mm512_fnmadd_ps(n, _mm512_set1_ps(LN2_HI), x);
        let r = _mm512_fnmadd_ps(n, _mm512_set1_ps(LN2_LO), r);
        let mut p = _mm512_set1_ps(P[0]);
        for c in &P[1..] {
            p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(*c));
        }
        let e = _mm512_add_ps(_mm512_fmadd_ps(p, _mm512_mul_ps(r, r), r), _mm512_set1_ps(1.0));
        _mm512_scalef_ps(e, n)
    }

    /// 1/d from the 14-bit estimate plus one Newton step written as
    /// y + y·(1 − d·y), so 1/1 comes out exactly 1 (≈ 2^-27 relative; a
    /// 512-bit division would cost ~12 % of a batched GRU step).
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn recip16(d: __m512) -> __m512 {
        let y = _mm512_rcp14_ps(d);
        _mm512_fmadd_ps(y, _mm512_fnmadd_ps(d, y, _mm512_set1_ps(1.0)), y)
    }

    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(crate) fn sigmoid16(x: __m512) -> __m512 {
        let e = exp16(_mm512_sub_ps(_mm512_setzero_ps(), x));
        recip16(_mm512_add_ps(e, _mm512_set1_ps(1.0)))
    }

    #[inline]
    #[target_feature(enable = "avx512f")]
    pub(crate) fn tanh16(x: __m512) -> __m512 {
        let s = sigmoid16(_mm512_add_ps(x, x));
        _mm512_fmsub_ps(s, _mm512_set1_ps(2.0), _mm512_set1_ps(1.0))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn exp8(x: __m256) -> __m256 {
        let x = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(EXP_LO)), _mm256_set1_ps(EXP_HI));
        let t = _mm256_fmadd_ps(x, _mm256_set1_ps(LOG2E), _mm256_set1_ps(ROUND));
        let n = _mm256_sub_ps(t, _mm256_set1_ps(ROUND));
        let r = _mm256_fnmadd_ps(n, _mm256_set1_ps(LN2_HI), x);
        let r = _mm256_fnmadd_ps(n, _mm256_set1_ps(LN2_LO), r);
        let mut p = _mm256_set1_ps(P[0]);
        for c in &P[1..] {
            p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(*c));
        }
        let e = _mm256_add_ps(_mm256_fmadd_ps(p, _mm256_mul_ps(r, r), r), _mm256_set1_ps(1.0));
        let bias = _mm256_set1_epi32(ROUND.to_bits() as i32 - 127);
        let scale = _mm256_slli_epi32::<23>(_mm256_sub_epi32(_mm256_castps_si256(t), bias));
        _mm256_mul_ps(e, _mm256_castsi256_ps(scale))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn sigmoid8(x: __m256) -> __m256 {
        // A true division: the 12-bit rcp estimate plus Newton leaves 1 ulp
        // errors at saturation, and 256-bit division is cheap enough.
        let e = exp8(_mm256_sub_ps(_mm256_setzero_ps(), x));
        _mm256_div_ps(_mm256_set1_ps(1.0), _mm256_add_ps(e, _mm256_set1_ps(1.0)))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn tanh8(x: __m256) -> __m256 {
        let s = sigmoid8(_mm256_add_ps(x, x));
        _mm256_fmsub_ps(s, _mm256_set1_ps(2.0), _mm256_set1_ps(1.0))
    }

    /// tanh if `TANH`, else sigmoid.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn act16<const TANH: bool>(v: __m512) -> __m512 {
        if TANH { tanh16(v) } else { sigmoid16(v) }
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn act8<const TANH: bool>(v: __m256) -> __m256 {
        if TANH { tanh8(v) } else { sigmoid8(v) }
    }

    #[target_feature(enable = "avx512f")]
    pub(crate) fn map_avx512<const TANH: bool>(x: &mut [f32]) {
        let f = act16::<TANH>;
        let mut chunks = x.chunks_exact_mut(16);
        for c in &mut chunks {
            // SAFETY: `c` holds exactly 16 floats; `f` needs AVX-512F, enabled here.
            unsafe { _mm512_storeu_ps(c.as_mut_ptr(), f(_mm512_loadu_ps(c.as_ptr()))) }
        }
        let rest = chunks.into_remainder();
        let mask = ((1u32 << rest.len()) - 1) as u16;
        // SAFETY: the mask covers only `rest.len()` lanes; masked lanes are not touched.
        unsafe {
            let v = f(_mm512_maskz_loadu_ps(mask, rest.as_ptr()));
            _mm512_mask_storeu_ps(rest.as_mut_ptr(), mask, v);
        }
    }

    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn map_avx2<const TANH: bool>(x: &mut [f32]) {
        let f = act8::<TANH>;
        let mut chunks = x.chunks_exact_mut(8);
        for c in &mut chunks {
            // SAFETY: `c` holds exactly 8 floats; `f` needs AVX2+FMA, enabled here.
            unsafe { _mm256_storeu_ps(c.as_mut_ptr(), f(_mm256_loadu_ps(c.as_ptr()))) }
        }
        let rest = chunks.into_remainder();
        let mut buf = [0.0f32; 8];
        buf[..rest.len()].copy_from_slice(rest);
        // SAFETY: `buf` holds 8 floats; `f` needs AVX2+FMA, enabled here.
        unsafe { _mm256_storeu_ps(buf.as_mut_ptr(), f(_mm256_loadu_ps(buf.as_ptr()))) }
        rest.copy_from_slice(&buf[..rest.len()]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_approx_is_within_a_few_ulp() {
        assert_eq!(exp_approx(0.0), 1.0);
        for i in -870..=880 {
            let x = i as f32 * 0.1;
            let exact = (x as f64).exp();
            let rel = ((exp_approx(x) as f64 - exact) / exact).abs();
            assert!(rel < 3.0 * f32::EPSILON as f64, "exp({x}): rel {rel:e}");
        }
        assert!(exp_approx(1e30).is_finite() && exp_approx(-1e30) > 0.0);
    }
}
