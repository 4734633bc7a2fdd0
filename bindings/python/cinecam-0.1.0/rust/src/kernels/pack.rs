//! The packed recurrent-weight layout of the GRU kernels.
//!
//! torch stores `weight_hh` as 3H×H rows (r, z, n gates). The recurrent step
//! wants, for a block of [`BLOCK`] hidden units, all three gates' weights for
//! input k side by side, so one pass over k fills r, z and n accumulators for
//! the whole block and the gates are applied in registers. Layout:
//!
//! `packed[((blk·H + k)·3 + gate)·BLOCK + lane] = weight_hh[(gate·H + blk·BLOCK + lane)·H + k]`
//!
//! `⌈H/BLOCK⌉·H·3·BLOCK` floats; lanes past H in the last block are zero.

use super::bf16::Bf16;

/// Hidden units per packed block (one AVX-512 register, two AVX2 ones).
pub(crate) const BLOCK: usize = 16;
/// Floats per input k of a block: three gates × BLOCK lanes.
pub(crate) const STRIDE: usize = 3 * BLOCK;

/// Repacks torch's `weight_hh` (3H×H) into the blocked layout above.
pub(crate) fn pack_hh(weight_hh: &[f32], hidden: usize) -> Vec<f32> {
    let blocks = hidden.div_ceil(BLOCK);
    let mut packed = vec![0.0; blocks * hidden * STRIDE];
    for blk in 0..blocks {
        for k in 0..hidden {
            for gate in 0..3 {
                for lane in 0..BLOCK.min(hidden - blk * BLOCK) {
                    let unit = blk * BLOCK + lane;
                    packed[((blk * hidden + k) * 3 + gate) * BLOCK + lane] =
                        weight_hh[(gate * hidden + unit) * hidden + k];
                }
            }
        }
    }
    packed
}

/// Position of hidden unit `lane` (0..16) inside a gate's 16 bf16 weights: the middle two
/// quads swapped, so AVX2's in-lane `unpacklo_epi16` of the 16 yields units 0..8 in order
/// and `unpackhi_epi16` units 8..16 (each 128-bit half contributes four of each).
pub(crate) fn bf16_slot(lane: usize) -> usize {
    match lane / 4 {
        1 => lane + 4,
        2 => lane - 4,
        _ => lane,
    }
}

/// The packed f32 layout above as bf16, each gate's 16 lanes in [`bf16_slot`] order.
pub(crate) fn pack_bf16(packed: &[f32]) -> Vec<Bf16> {
    let mut out = vec![Bf16::default(); packed.len()];
    for (src, dst) in packed.chunks_exact(BLOCK).zip(out.chunks_exact_mut(BLOCK)) {
        for (lane, v) in src.iter().enumerate() {
            dst[bf16_slot(lane)] = Bf16::from_f32(*v);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_weight_lands_in_its_documented_slot() {
        for hidden in [1, 5, 16, 17, 33] {
            let w: Vec<f32> = (0..3 * hidden * hidden).map(|i| i as f32 + 1.0).collect();
            let packed = pack_hh(&w, hidden);
            assert_eq!(packed.len(), hidden.div_ceil(BLOCK) * hidden * STRIDE);
            let mut seen = 0;
            for (i, v) in packed.iter().enumerate() {
                let (lane, rest) = (i % BLOCK, i / BLOCK);
                let (gate, rest) = (rest % 3, rest / 3);
                let (k, blk) = (rest % hidden, rest / hidden);
                let unit = blk * BLOCK + lane;
                if unit < hidden {
                    assert_eq!(*v, w[(gate * hidden + unit) * hidden + k]);
                    seen += 1;
                } else {
                    assert_eq!(*v, 0.0, "padding lanes are zero");
                }
            }
            assert_eq!(seen, w.len());
        }
    }

    #[test]
    fn bf16_slots_are_a_permutation_that_unpacks_in_order() {
        let mut seen = [false; BLOCK];
        for lane in 0..BLOCK {
            seen[bf16_slot(lane)] = true;
        }
        assert!(seen.iter().all(|s| *s));
        // unpacklo of 16-bit elements takes slots 0..4 and 8..12, unpackhi 4..8 and 12..16.
        let lo: Vec<usize> = (0..4).chain(8..12).collect();
        let hi: Vec<usize> = (4..8).chain(12..16).collect();
        for u in 0..8 {
            assert_eq!(bf16_slot(u), lo[u]);
            assert_eq!(bf16_slot(8 + u), hi[u]);
        }
    }
}
