//! IEEE 754 binary16 storage for weights: f32 → f16 with round-to-nearest-even at pack time,
//! f16 → f32 (exact) where a path has no F16C. Only storage: arithmetic stays f32.

/// The f16 nearest to `x` (ties to even); overflow gives ±inf, NaN stays NaN.
pub fn f16_from_f32(x: f32) -> u16 {
    let bits = x.to_bits();
    let sign = ((bits >> 16) & 0x8000) as u16;
    let exp = ((bits >> 23) & 0xff) as i32;
    let mantissa = bits & 0x7f_ffff;
    if exp == 0xff {
        return sign | 0x7c00 | if mantissa != 0 { 0x200 } else { 0 };
    }
    let e = exp - 127 + 15;
    if e >= 0x1f {
        return sign | 0x7c00;
    }
    if e <= 0 {
        // Subnormal f16 (or zero): shift the implicit-one mantissa into place, rounding.
        if e < -10 {
            return sign;
        }
        let m = mantissa | 0x80_0000;
        let shift = (14 - e) as u32;
        let half = 1 << (shift - 1);
        let rest = m & ((1 << shift) - 1);
        let mut r = m >> shift;
        if rest > half || (rest == half && r & 1 == 1) {
            r += 1;
        }
        return sign | r as u16;
    }
    let mut r = ((e as u32) << 10) | (mantissa >> 13);
    let rest = mantissa & 0x1fff;
    if rest > 0x1000 || (rest == 0x1000 && r & 1 == 1) {
        r += 1; // may carry into the exponent, up to inf: still the right rounding
    }
    sign | r as u16
}

/// The f32 equal to the f16 `h`.
pub fn f32_from_f16(h: u16) -> f32 {
    let sign = ((h & 0x8000) as u32) << 16;
    let exp = ((h >> 10) & 0x1f) as u32;
    let mantissa = (h & 0x3ff) as u32;
    let bits = match (exp, mantissa) {
        (0, 0) => sign,
        (0, m) => {
            // Subnormal: normalise.
            let shift = m.leading_zeros() - 21;
            sign | ((113 - shift) << 23) | ((m << shift) & 0x3ff) << 13
        }
        (0x1f, m) => sign | 0x7f80_0000 | (m << 13),
        (e, m) => sign | ((e + 112) << 23) | (m << 13),
    };
    f32::from_bits(bits)
}

/// `x` rounded to the nearest f16 and back: the value an f16 weight stands for.
pub fn round_to_f16(x: f32) -> f32 {
    f32_from_f16(f16_from_f32(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_f16_round_trips_exactly() {
        for h in 0..=u16::MAX {
            let x = f32_from_f16(h);
            if x.is_nan() {
                assert!(f32_from_f16(f16_from_f32(x)).is_nan());
            } else {
                assert_eq!(f16_from_f32(x), h, "{h:#06x} -> {x:e}");
            }
        }
    }

    #[test]
    fn rounding_is_to_nearest_even_and_within_half_an_ulp() {
        let mut x = 1.0e-8f32;
        while x < 65_504.0 {
            for v in [x, -x] {
                let r = round_to_f16(v);
                // Half an ulp of f16: 2^-11 relative for normals, 2^-25 absolute for subnormals.
                let bound = (v.abs() * 2f32.powi(-11)).max(2f32.powi(-25)) * 1.000_001;
                assert!((r - v).abs() <= bound, "{v:e} -> {r:e}");
            }
            x *= 1.0137;
        }
        assert_eq!(f16_from_f32(1.0 + 2f32.powi(-11)), 0x3c00, "a tie goes to the even mantissa");
        assert_eq!(f16_from_f32(1.0 + 3.0 * 2f32.powi(-11)), 0x3c02);
        assert_eq!(f16_from_f32(1.0e6), 0x7c00);
    }

    #[cfg(target_arch = "x86_64")]
    #[test]
    fn matches_the_cpu_conversion() {
        if !is_x86_feature_detected!("f16c") {
            return;
        }
        use std::arch::x86_64::*;
        for h in (0..=u16::MAX).step_by(8) {
            let lanes: [u16; 8] = std::array::from_fn(|i| h.wrapping_add(i as u16));
            let mut got = [0f32; 8];
            // SAFETY: F16C checked above; both arrays hold 8 elements.
            unsafe { _mm256_storeu_ps(got.as_mut_ptr(), _mm256_cvtph_ps(_mm_loadu_si128(lanes.as_ptr().cast()))) };
            for (l, g) in lanes.iter().zip(got) {
                let want = f32_from_f16(*l);
                assert!(want.to_bits() == g.to_bits() || (want.is_nan() && g.is_nan()), "{l:#06x}");
            }
        }
    }
}
