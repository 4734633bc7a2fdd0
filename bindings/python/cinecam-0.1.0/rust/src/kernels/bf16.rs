//! bfloat16 storage for weights: the top half of an f32 (8 bits of mantissa), so widening is
//! a 16-bit shift, one integer unpack per 8 lanes on AVX2, where F16C's conversion costs two
//! cycles per 8 lanes on Zen 2 and ate the bandwidth saved. Only storage: arithmetic stays f32.

/// A bfloat16 value's bits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(transparent)]
pub struct Bf16(pub u16);

impl Bf16 {
    /// The bf16 nearest to `x` (ties to even); NaN stays NaN.
    pub fn from_f32(x: f32) -> Bf16 {
        let bits = x.to_bits();
        if x.is_nan() {
            return Bf16((bits >> 16) as u16 | 0x40);
        }
        let rounded = bits.wrapping_add(0x7fff + ((bits >> 16) & 1));
        Bf16((rounded >> 16) as u16)
    }

    /// The f32 this bf16 stands for (exact).
    pub fn to_f32(self) -> f32 {
        f32::from_bits((self.0 as u32) << 16)
    }
}

/// `x` rounded to the nearest bf16 and back: the value a bf16 weight stands for.
pub fn round_to_bf16(x: f32) -> f32 {
    Bf16::from_f32(x).to_f32()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bf16_round_trips_exactly() {
        for h in 0..=u16::MAX {
            let x = Bf16(h).to_f32();
            if x.is_nan() {
                assert!(Bf16::from_f32(x).to_f32().is_nan());
            } else {
                assert_eq!(Bf16::from_f32(x), Bf16(h), "{h:#06x} -> {x:e}");
            }
        }
    }

    #[test]
    fn rounding_is_to_nearest_even_within_half_an_ulp() {
        let mut x = 1.0e-30f32;
        while x < 1.0e30 {
            for v in [x, -x] {
                let r = round_to_bf16(v);
                assert!((r - v).abs() <= v.abs() * 2f32.powi(-8), "{v:e} -> {r:e}");
            }
            x *= 1.0137;
        }
        assert_eq!(Bf16::from_f32(1.0 + 2f32.powi(-8)), Bf16(0x3f80), "a tie goes to the even mantissa");
        assert_eq!(Bf16::from_f32(1.0 + 3.0 * 2f32.powi(-8)), Bf16(0x3f82));
        assert_eq!(Bf16::from_f32(f32::MAX).to_f32(), f32::INFINITY);
    }
}
