//! sin and cos of many f64 angles at once, branch-free so LLVM vectorises the
//! loop: G's features need f64 rotations of every joint of every frame, and
//! the scalar libm calls were half the generator's time. Accurate to about
//! 1e-15 for |x| ≤ 1e5 radians (Cody–Waite reduction by π/2 in two parts,
//! then Taylor polynomials on [−π/4, π/4]).

const TWO_OVER_PI: f64 = std::f64::consts::FRAC_2_PI;
/// π/2 split so `k · PIO2_HI` is exact for the k that occur.
const PIO2_HI: f64 = 1.570_796_326_734_125_6;
const PIO2_LO: f64 = 6.077_100_506_506_192e-11;

#[inline(always)]
fn poly(r: f64) -> (f64, f64) {
    let r2 = r * r;
    // sin r = r(1 − r²/3! + r⁴/5! − … − r¹⁴/15!), cos r = 1 − r²/2! + … + r¹⁶/16!
    let s = r
        * (1.0
            + r2 * (-1.0 / 6.0
                + r2 * (1.0 / 120.0
                    + r2 * (-1.0 / 5040.0
                        + r2 * (1.0 / 362_880.0 + r2 * (-1.0 / 39_916_800.0 + r2 * (1.0 / 6_227_020_800.0 + r2 * (-1.0 / 1_307_674_368_000.0))))))));
    let c = 1.0
        + r2 * (-0.5
            + r2 * (1.0 / 24.0
                + r2 * (-1.0 / 720.0
                    + r2 * (1.0 / 40_320.0
                        + r2 * (-1.0 / 3_628_800.0 + r2 * (1.0 / 479_001_600.0 + r2 * (-1.0 / 87_178_291_200.0 + r2 * (1.0 / 20_922_789_888_000.0))))))));
    (s, c)
}

/// The loop every path runs. `round_ties_even` (not `round`, which has no SSE/AVX
/// instruction and became a libm call per angle) and no FMA contraction: every path gives
/// the same bits, so G's features do not depend on the CPU.
#[inline(always)]
fn sin_cos_lanes(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    for ((x, s), c) in x.iter().zip(sin.iter_mut()).zip(cos.iter_mut()) {
        let k = (x * TWO_OVER_PI).round_ties_even();
        let r = (x - k * PIO2_HI) - k * PIO2_LO;
        let (ps, pc) = poly(r);
        let q = (k as i64) & 3;
        // Quadrant q: (sin, cos) = (ps, pc), (pc, −ps), (−ps, −pc), (−pc, ps).
        let swap = q & 1 == 1;
        let (a, b) = if swap { (pc, ps) } else { (ps, pc) };
        *s = if q == 2 || q == 3 { -a } else { a };
        *c = if q == 1 || q == 2 { -b } else { b };
    }
}

multiversion! {
    /// `sin[i], cos[i]` of `x[i]` (radians).
    ///
    /// # Panics
    /// If the lengths differ.
    pub fn sin_cos(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
        scalar: checked_sin_cos, simd: checked_sin_cos,
    }
}

#[inline(always)]
fn checked_sin_cos(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    assert!(sin.len() == x.len() && cos.len() == x.len(), "sin_cos: lengths differ");
    sin_cos_lanes(x, sin, cos);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_libm_to_1e_14_over_the_range_angles_come_in() {
        let x: Vec<f64> = (0..200_001).map(|i| (i as f64 - 100_000.0) * 0.013_7).collect();
        let (mut s, mut c) = (vec![0.0; x.len()], vec![0.0; x.len()]);
        sin_cos(crate::kernels::Isa::SCALAR, &x, &mut s, &mut c);
        for isa in crate::kernels::Isa::available() {
            let (mut si, mut ci) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            sin_cos(isa, &x, &mut si, &mut ci);
            assert!(si == s && ci == c, "{isa:?} differs from the scalar path");
        }
        for i in 0..x.len() {
            let (es, ec) = x[i].sin_cos();
            assert!((s[i] - es).abs() < 1e-14 && (c[i] - ec).abs() < 1e-14, "x = {}: {} {} vs {es} {ec}", x[i], s[i], c[i]);
        }
    }
}
