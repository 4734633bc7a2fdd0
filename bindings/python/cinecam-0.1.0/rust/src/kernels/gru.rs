//! One `torch.nn.GRU` layer (batch_first = False, gate order r, z, n):
//!
//! r = σ(W_ir x + b_ir + W_hr h + b_hr)
//! z = σ(W_iz x + b_iz + W_hz h + b_hz)
//! n = tanh(W_in x + b_in + r ⊙ (W_hn h + b_hn))
//! h' = (1 − z) ⊙ n + z ⊙ h
//!
//! The input projections of all T steps and B sequences are one
//! [`linear`] call (sgemm); b_hr and b_hz are folded into that bias on the
//! SIMD paths. Each step then runs one fused kernel over the packed W_hh
//! (see `pack.rs`): for a block of 16 hidden units it accumulates the three
//! gates of up to 8 sequences in registers and applies the gates before
//! storing h'. The scalar path is the unfused textbook reference.

use super::activation::{sigmoid_approx, tanh_approx};
use super::dense::{Dense, linear};
use super::activation::{sigmoid, tanh};
use super::bf16::{Bf16, round_to_bf16};
use super::dense::axpy;
use super::gemm::{PackedWeights, gemm};
use super::pack::{BLOCK, STRIDE, pack_bf16, pack_hh};
use super::{Isa, Path};

/// From this many sequences on, a step runs as one GEMM (H·W_hhᵀ at the micro-kernel's
/// rate, W_hh read once for all rows) followed by the gates, instead of the fused kernel,
/// whose register tile (4 sequences × 8 units × 3 gates) reuses each weight only 4 times.
pub const GEMM_RECURRENCE_MIN_BATCH: usize = 6;

/// How a layer stores its recurrent weights W_hh, which a step reads whole: at B = 1 the
/// step is bound by reading them, so halving their bytes (and fitting them in L2) is the
/// speed-up. Arithmetic is f32 either way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// The weights as trained.
    #[default]
    F32,
    /// W_hh rounded to bfloat16 (relative error ≤ 2⁻⁸ a weight), widened in registers on
    /// x86-64. The error bound against F32 is in docs/KERNELS.md.
    Bf16,
}

/// Weights of one GRU layer, in torch layout and packed.
#[derive(Clone, Debug)]
pub struct Gru {
    input: usize,
    hidden: usize,
    w_ih: Dense,
    b_ih: Vec<f32>,
    w_hh: Vec<f32>,
    b_hh: Vec<f32>,
    /// b_ih + [b_hr, b_hz, 0]: the input-projection bias of the fused paths.
    b_gi: Vec<f32>,
    /// b_hn padded with zeros to whole blocks.
    b_hn: Vec<f32>,
    packed: Vec<f32>,
    /// `packed` as bf16 when the precision is Bf16 (what the x86-64 fused kernels read).
    packed_bf16: Option<Vec<Bf16>>,
    /// W_hh in GEMM panels, for batches of [`GEMM_RECURRENCE_MIN_BATCH`] and more.
    hh: PackedWeights,
    /// [0, 0, b_hn]: the GEMM recurrence's bias (b_hr and b_hz are folded into `b_gi`).
    b_hh_n: Vec<f32>,
}

/// Caller-owned scratch for [`Gru::forward`] and [`Gru::step`], so the hot
/// path never allocates. Sized by [`GruWorkspace::new`] for `steps`·`batch`
/// rows: 3H·steps·batch floats of input projections, H·batch for the next
/// state of a step, 3H·batch for the recurrent projection (scalar path, GEMM recurrence). A call
/// that needs more grows it once (an allocation), then it fits again.
#[derive(Clone, Debug, Default)]
pub struct GruWorkspace {
    gi: Vec<f32>,
    next: Vec<f32>,
    gh: Vec<f32>,
}

impl GruWorkspace {
    /// Scratch for sequences of up to `steps` steps of `batch` sequences.
    pub fn new(gru: &Gru, steps: usize, batch: usize) -> Self {
        let mut ws = Self::default();
        ws.fit(gru, steps, batch);
        ws
    }

    fn fit(&mut self, gru: &Gru, steps: usize, batch: usize) {
        let h = gru.hidden;
        grow(&mut self.gi, 3 * h * steps * batch);
        grow(&mut self.next, h * batch);
        grow(&mut self.gh, 3 * h * batch);
    }
}

#[inline(always)]
fn candidate_input_lanes(x_n: &[f32], r: &[f32], h_n: &mut [f32]) {
    for ((a, x), r) in h_n.iter_mut().zip(x_n).zip(r) {
        *a = x + r * *a;
    }
}

multiversion! {
    /// h_n ← x_n + r ⊙ h_n: the candidate's pre-activation from its input and recurrent parts.
    fn candidate_input(x_n: &[f32], r: &[f32], h_n: &mut [f32]) {
        scalar: candidate_input_lanes, simd: candidate_input_lanes,
    }
}

#[inline(always)]
fn blend_state_lanes(c: &[f32], z: &[f32], prev: &[f32], next: &mut [f32]) {
    for (((n, c), z), p) in next.iter_mut().zip(c).zip(z).zip(prev) {
        *n = c + z * (p - c);
    }
}

multiversion! {
    /// h' = (1 − z) ⊙ c + z ⊙ h, written c + z ⊙ (h − c) as the fused kernels do.
    fn blend_state(c: &[f32], z: &[f32], prev: &[f32], next: &mut [f32]) {
        scalar: blend_state_lanes, simd: blend_state_lanes,
    }
}

fn grow(v: &mut Vec<f32>, len: usize) {
    if v.len() < len {
        v.resize(len, 0.0);
    }
}

impl Gru {
    /// Takes torch's `weight_ih_l0` (3H×I), `weight_hh_l0` (3H×H),
    /// `bias_ih_l0` and `bias_hh_l0` (3H) as flat row-major slices.
    ///
    /// # Panics
    /// If a size is 0 or a slice length disagrees with (input, hidden).
    pub fn new(input: usize, hidden: usize, weight_ih: &[f32], weight_hh: &[f32], bias_ih: &[f32], bias_hh: &[f32]) -> Self {
        assert!(input > 0 && hidden > 0, "Gru: sizes must be positive");
        assert_eq!(weight_ih.len(), 3 * hidden * input, "Gru: weight_ih is not 3H×I");
        assert_eq!(weight_hh.len(), 3 * hidden * hidden, "Gru: weight_hh is not 3H×H");
        assert_eq!(bias_ih.len(), 3 * hidden, "Gru: bias_ih is not 3H");
        assert_eq!(bias_hh.len(), 3 * hidden, "Gru: bias_hh is not 3H");
        let mut b_gi = bias_ih.to_vec();
        b_gi[..2 * hidden].iter_mut().zip(bias_hh).for_each(|(a, b)| *a += b);
        let mut b_hn = bias_hh[2 * hidden..].to_vec();
        let mut b_hh_n = vec![0.0; 2 * hidden];
        b_hh_n.extend_from_slice(&b_hn);
        b_hn.resize(hidden.div_ceil(BLOCK) * BLOCK, 0.0);
        Gru {
            input,
            hidden,
            w_ih: Dense::new(weight_ih, input),
            b_ih: bias_ih.to_vec(),
            w_hh: weight_hh.to_vec(),
            b_hh: bias_hh.to_vec(),
            b_gi,
            b_hn,
            packed: pack_hh(weight_hh, hidden),
            packed_bf16: None,
            hh: PackedWeights::new(weight_hh, hidden),
            b_hh_n,
        }
    }

    /// This layer with its recurrent weights stored at `precision`. At Bf16, W_hh itself is
    /// rounded to the values its bf16 copy holds, so the paths that read f32 (scalar, portable,
    /// the batched GEMM) compute what the bf16 kernels do: the scalar path stays the reference.
    pub fn with_precision(mut self, precision: Precision) -> Self {
        if precision == self.precision() {
            return self;
        }
        match precision {
            Precision::F32 => return self, // a rounded layer cannot get its weights back
            Precision::Bf16 => {
                self.w_hh.iter_mut().for_each(|w| *w = round_to_bf16(*w));
                self.packed = pack_hh(&self.w_hh, self.hidden);
                self.packed_bf16 = Some(pack_bf16(&self.packed));
                self.hh = PackedWeights::new(&self.w_hh, self.hidden);
            }
        }
        self
    }

    /// How W_hh is stored.
    pub fn precision(&self) -> Precision {
        if self.packed_bf16.is_some() { Precision::Bf16 } else { Precision::F32 }
    }

    /// I.
    pub fn input_size(&self) -> usize {
        self.input
    }

    /// H.
    pub fn hidden_size(&self) -> usize {
        self.hidden
    }

    /// Runs the layer over `x` (T×B×I, time-major), writing every step's state
    /// to `out` (T×B×H). `h` (B×H) is the initial state and receives the last.
    ///
    /// # Panics
    /// If the slice lengths disagree with `batch` and the layer's sizes.
    pub fn forward(&self, isa: Isa, x: &[f32], batch: usize, h: &mut [f32], out: &mut [f32], ws: &mut GruWorkspace) {
        let (i, hd) = (self.input, self.hidden);
        assert!(batch > 0 && x.len().is_multiple_of(batch * i), "Gru::forward: x is not T×B×I");
        let steps = x.len() / (batch * i);
        assert_eq!(h.len(), batch * hd, "Gru::forward: h is not B×H");
        assert_eq!(out.len(), steps * batch * hd, "Gru::forward: out is not T×B×H");
        ws.fit(self, steps, batch);
        let gi = &mut ws.gi[..3 * hd * steps * batch];
        linear(isa, x, &self.w_ih, Some(self.gi_bias(isa)), gi);
        let bh = batch * hd;
        for t in 0..steps {
            let (done, rest) = out.split_at_mut(t * bh);
            let prev = if t == 0 { &*h } else { &done[(t - 1) * bh..] };
            self.recur(isa, &gi[t * 3 * bh..][..3 * bh], prev, &mut rest[..bh], &mut ws.gh);
        }
        if steps > 0 {
            h.copy_from_slice(&out[(steps - 1) * bh..]);
        }
    }

    /// One step for B = `h.len() / H` sequences (streaming): `x` is B×I, `h`
    /// (B×H) is updated in place. Allocation-free once `ws` fits B.
    ///
    /// # Panics
    /// If the slice lengths disagree with the layer's sizes.
    pub fn step(&self, isa: Isa, x: &[f32], h: &mut [f32], ws: &mut GruWorkspace) {
        let hd = self.hidden;
        assert!(!h.is_empty() && h.len().is_multiple_of(hd), "Gru::step: h is not B×H");
        let batch = h.len() / hd;
        assert_eq!(x.len(), batch * self.input, "Gru::step: x is not B×I");
        ws.fit(self, 1, batch);
        let gi = &mut ws.gi[..3 * hd * batch];
        linear(isa, x, &self.w_ih, Some(self.gi_bias(isa)), gi);
        let next = &mut ws.next[..hd * batch];
        self.recur(isa, gi, h, next, &mut ws.gh);
        h.copy_from_slice(next);
    }

    fn gi_bias(&self, isa: Isa) -> &[f32] {
        if isa.path() == Path::Scalar { &self.b_ih } else { &self.b_gi }
    }

    /// h_next = GRU cell(gi, prev) for every sequence of the batch.
    fn recur(&self, isa: Isa, gi: &[f32], prev: &[f32], next: &mut [f32], gh: &mut [f32]) {
        let batch = prev.len() / self.hidden;
        match isa.path() {
            Path::Scalar => self.recur_scalar(gi, prev, next, gh),
            _ if batch >= GEMM_RECURRENCE_MIN_BATCH => self.recur_gemm(isa, gi, prev, next, gh),
            Path::Portable => self.recur_portable(gi, prev, next),
            // SAFETY: the token proves the CPU has AVX2, FMA and F16C (an AVX-512 one has them
            // too); bf16 weights go through the AVX2 kernels on both paths (one tested kernel).
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 | Path::Avx512 if self.packed_bf16.is_some() => unsafe { x86::recur_avx2(self, self.packed_bf16.as_deref().unwrap_or_default(), gi, prev, next) },
            // SAFETY: the token proves the CPU has AVX2, FMA and F16C.
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 => unsafe { x86::recur_avx2(self, &self.packed, gi, prev, next) },
            // SAFETY: the token proves the CPU has AVX-512F.
            #[cfg(target_arch = "x86_64")]
            Path::Avx512 => unsafe { x86::recur_avx512(self, gi, prev, next) },
            #[cfg(not(target_arch = "x86_64"))]
            _ => self.recur_portable(gi, prev, next),
        }
    }

    /// A step as GEMM + gates: gh = prev·W_hhᵀ + [0, 0, b_hn] for all sequences at once, then
    /// r, z, n and h' row by row on the dispatched element-wise kernels.
    fn recur_gemm(&self, isa: Isa, gi: &[f32], prev: &[f32], next: &mut [f32], gh: &mut [f32]) {
        let hd = self.hidden;
        let gh = &mut gh[..prev.len() * 3];
        gemm(isa, prev, &self.hh, Some(&self.b_hh_n), gh);
        #[cfg(target_arch = "x86_64")]
        if matches!(isa.path(), Path::Avx2 | Path::Avx512) {
            // SAFETY: the token proves the CPU has AVX2 and FMA (an AVX-512 one has them too).
            unsafe { x86::gates_rows_avx2(hd, gi, gh, prev, next) };
            return;
        }
        for (((g, a), p), n) in gi.chunks_exact(3 * hd).zip(gh.chunks_exact_mut(3 * hd)).zip(prev.chunks_exact(hd)).zip(next.chunks_exact_mut(hd)) {
            let (rz, a_n) = a.split_at_mut(2 * hd);
            axpy(isa, 1.0, &g[..2 * hd], rz);
            sigmoid(isa, rz);
            let (r, z) = rz.split_at(hd);
            candidate_input(isa, &g[2 * hd..], r, a_n);
            tanh(isa, a_n);
            blend_state(isa, a_n, z, p, n);
        }
    }

    /// Textbook reference on torch's layout and biases.
    fn recur_scalar(&self, gi: &[f32], prev: &[f32], next: &mut [f32], gh: &mut [f32]) {
        let hd = self.hidden;
        for ((g, p), n) in gi.chunks_exact(3 * hd).zip(prev.chunks_exact(hd)).zip(next.chunks_exact_mut(hd)) {
            for (j, ghj) in gh.iter_mut().enumerate().take(3 * hd) {
                let w = &self.w_hh[j * hd..][..hd];
                *ghj = self.b_hh[j] + w.iter().zip(p).map(|(a, b)| a * b).sum::<f32>();
            }
            for j in 0..hd {
                let r = sigmoid_approx(g[j] + gh[j]);
                let z = sigmoid_approx(g[hd + j] + gh[hd + j]);
                let c = tanh_approx(g[2 * hd + j] + r * gh[2 * hd + j]);
                n[j] = (1.0 - z) * c + z * p[j];
            }
        }
    }

    /// Lane-structured fused kernel: one sequence at a time, a block at a time.
    fn recur_portable(&self, gi: &[f32], prev: &[f32], next: &mut [f32]) {
        let hd = self.hidden;
        for ((g, p), n) in gi.chunks_exact(3 * hd).zip(prev.chunks_exact(hd)).zip(next.chunks_exact_mut(hd)) {
            for (blk, wb) in self.packed.chunks_exact(hd * STRIDE).enumerate() {
                let mut acc = [[0.0f32; BLOCK]; 3];
                for (w, hk) in wb.chunks_exact(STRIDE).zip(p) {
                    let w: &[f32; STRIDE] = w.try_into().expect("chunks_exact");
                    for l in 0..BLOCK {
                        acc[0][l] += w[l] * hk;
                        acc[1][l] += w[BLOCK + l] * hk;
                        acc[2][l] += w[2 * BLOCK + l] * hk;
                    }
                }
                let u0 = blk * BLOCK;
                let valid = BLOCK.min(hd - u0);
                let mut out = [0.0f32; BLOCK];
                for l in 0..valid {
                    let u = u0 + l;
                    let r = sigmoid_approx(g[u] + acc[0][l]);
                    let z = sigmoid_approx(g[hd + u] + acc[1][l]);
                    let c = tanh_approx(g[2 * hd + u] + r * (acc[2][l] + self.b_hn[u]));
                    out[l] = c + z * (p[u] - c);
                }
                n[u0..u0 + valid].copy_from_slice(&out[..valid]);
            }
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::super::activation::x86::{sigmoid8, sigmoid16, tanh8, tanh16};
    use super::*;
    use std::arch::x86_64::*;

    /// Block-major: each 16-unit block of the packed weights (48 KiB) is read
    /// from L3 once a step and stays in L2 while every sequence uses it,
    /// sequences 8 at a time (24 accumulators), then 4, then 1.
    #[target_feature(enable = "avx512f")]
    pub(super) fn recur_avx512(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32]) {
        let batch = prev.len() / g.hidden;
        for (blk, wb) in g.packed.chunks_exact(g.hidden * STRIDE).enumerate() {
            let mut b0 = 0;
            while b0 + 8 <= batch {
                tile512::<8>(g, gi, prev, next, b0, blk, wb);
                b0 += 8;
            }
            while b0 + 4 <= batch {
                tile512::<4>(g, gi, prev, next, b0, blk, wb);
                b0 += 4;
            }
            for b in b0..batch {
                row512(g, gi, prev, next, b, blk, wb);
            }
        }
    }

    /// R sequences × block `blk` × three gates in registers, one pass over k.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn tile512<const R: usize>(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32], b0: usize, blk: usize, wb: &[f32]) {
        let hd = g.hidden;
        let rows = &prev[b0 * hd..(b0 + R) * hd];
        let mut acc = [[_mm512_setzero_ps(); 3]; R];
        for (k, w) in wb.chunks_exact(STRIDE).enumerate() {
            // SAFETY: `w` holds STRIDE = 48 floats; k < hd and `rows` holds R rows of hd.
            unsafe {
                let wr = _mm512_loadu_ps(w.as_ptr());
                let wz = _mm512_loadu_ps(w.as_ptr().add(BLOCK));
                let wn = _mm512_loadu_ps(w.as_ptr().add(2 * BLOCK));
                for (i, a) in acc.iter_mut().enumerate() {
                    let hk = _mm512_set1_ps(*rows.get_unchecked(i * hd + k));
                    a[0] = _mm512_fmadd_ps(wr, hk, a[0]);
                    a[1] = _mm512_fmadd_ps(wz, hk, a[1]);
                    a[2] = _mm512_fmadd_ps(wn, hk, a[2]);
                }
            }
        }
        for (i, a) in acc.into_iter().enumerate() {
            gates512(g, gi, prev, next, b0 + i, blk * BLOCK, a);
        }
    }

    /// One sequence (B = 1 and leftovers): k unrolled by 4 so twelve
    /// independent FMA chains hide the latency while weights stream from L2.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn row512(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32], b: usize, blk: usize, wb: &[f32]) {
        let hd = g.hidden;
        let p = &prev[b * hd..][..hd];
        let mut acc = [[_mm512_setzero_ps(); 3]; 4];
        let mut w4 = wb.chunks_exact(4 * STRIDE);
        let mut h4 = p.chunks_exact(4);
        for (w, hk) in (&mut w4).zip(&mut h4) {
            for (j, a) in acc.iter_mut().enumerate() {
                let hv = _mm512_set1_ps(hk[j]);
                for (q, ag) in a.iter_mut().enumerate() {
                    // SAFETY: (3j + q)·16 + 16 ≤ 4·STRIDE = w.len().
                    let wv = unsafe { _mm512_loadu_ps(w.as_ptr().add((3 * j + q) * BLOCK)) };
                    *ag = _mm512_fmadd_ps(wv, hv, *ag);
                }
            }
        }
        for (w, hk) in w4.remainder().chunks_exact(STRIDE).zip(h4.remainder()) {
            let hv = _mm512_set1_ps(*hk);
            for (q, ag) in acc[0].iter_mut().enumerate() {
                // SAFETY: q·16 + 16 ≤ STRIDE = w.len().
                let wv = unsafe { _mm512_loadu_ps(w.as_ptr().add(q * BLOCK)) };
                *ag = _mm512_fmadd_ps(wv, hv, *ag);
            }
        }
        let sum = |q: usize| _mm512_add_ps(_mm512_add_ps(acc[0][q], acc[1][q]), _mm512_add_ps(acc[2][q], acc[3][q]));
        gates512(g, gi, prev, next, b, blk * BLOCK, [sum(0), sum(1), sum(2)]);
    }

    /// Applies the gates to units u0.. of sequence b and stores h'.
    #[inline]
    #[target_feature(enable = "avx512f")]
    fn gates512(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32], b: usize, u0: usize, acc: [__m512; 3]) {
        let hd = g.hidden;
        let m = ((1u32 << BLOCK.min(hd - u0)) - 1) as u16;
        let gr = &gi[b * 3 * hd..][..3 * hd];
        let hp = &prev[b * hd..][..hd];
        let hn = &mut next[b * hd..][..hd];
        // SAFETY: u0 < hd; the mask limits every access to units u0..hd of a
        // row of hd (state) or of each gate's hd (gi); b_hn is padded to blocks.
        unsafe {
            let xr = _mm512_maskz_loadu_ps(m, gr.as_ptr().add(u0));
            let xz = _mm512_maskz_loadu_ps(m, gr.as_ptr().add(hd + u0));
            let xn = _mm512_maskz_loadu_ps(m, gr.as_ptr().add(2 * hd + u0));
            let h = _mm512_maskz_loadu_ps(m, hp.as_ptr().add(u0));
            let bn = _mm512_loadu_ps(g.b_hn.as_ptr().add(u0));
            let r = sigmoid16(_mm512_add_ps(xr, acc[0]));
            let z = sigmoid16(_mm512_add_ps(xz, acc[1]));
            let c = tanh16(_mm512_fmadd_ps(r, _mm512_add_ps(acc[2], bn), xn));
            let out = _mm512_fmadd_ps(z, _mm512_sub_ps(h, c), c);
            _mm512_mask_storeu_ps(hn.as_mut_ptr().add(u0), m, out);
        }
    }

    /// Block-major like the AVX-512 path (a block is read from L3 once a step).
    /// Sequences 4 at a time, each 8-unit half of the block in turn (12
    /// accumulators + 3 weights + 1 broadcast = the 16 ymm registers); then
    /// one at a time over the whole block with k unrolled by 2 (12 chains).
    #[target_feature(enable = "avx2,fma,f16c")]
    pub(super) fn recur_avx2<W: Packed>(g: &Gru, packed: &[W], gi: &[f32], prev: &[f32], next: &mut [f32]) {
        let batch = prev.len() / g.hidden;
        for (blk, wb) in packed.chunks_exact(g.hidden * STRIDE).enumerate() {
            let mut b0 = 0;
            while b0 + 4 <= batch {
                tile256::<W, 4, 0>(g, gi, prev, next, b0, blk, wb);
                tile256::<W, 4, 1>(g, gi, prev, next, b0, blk, wb);
                b0 += 4;
            }
            for b in b0..batch {
                row256(g, gi, prev, next, b, blk, wb);
            }
        }
    }

    /// R sequences × the 8 units of half HALF of block `blk` × three gates.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    fn tile256<W: Packed, const R: usize, const HALF: usize>(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32], b0: usize, blk: usize, wb: &[W]) {
        let hd = g.hidden;
        let u0 = blk * BLOCK + HALF * 8;
        if u0 >= hd {
            return;
        }
        let rows = &prev[b0 * hd..(b0 + R) * hd];
        let mut acc = [[_mm256_setzero_ps(); 3]; R];
        for (k, w) in wb.chunks_exact(STRIDE).enumerate() {
            // SAFETY: `w` holds STRIDE = 3 gates × 16 weights; k < hd and `rows` holds R rows of hd.
            unsafe {
                let wr = W::load8::<HALF>(w.as_ptr());
                let wz = W::load8::<HALF>(w.as_ptr().add(BLOCK));
                let wn = W::load8::<HALF>(w.as_ptr().add(2 * BLOCK));
                for (i, a) in acc.iter_mut().enumerate() {
                    let hk = _mm256_set1_ps(*rows.get_unchecked(i * hd + k));
                    a[0] = _mm256_fmadd_ps(wr, hk, a[0]);
                    a[1] = _mm256_fmadd_ps(wz, hk, a[1]);
                    a[2] = _mm256_fmadd_ps(wn, hk, a[2]);
                }
            }
        }
        for (i, a) in acc.into_iter().enumerate() {
            gates256(g, gi, prev, next, b0 + i, u0, a);
        }
    }

    /// One sequence over the whole block: six accumulators (3 gates × 2
    /// halves) for even k and six for odd k, so the weights stream at the
    /// load ports' rate rather than the FMA latency's.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    fn row256<W: Packed>(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32], b: usize, blk: usize, wb: &[W]) {
        let hd = g.hidden;
        let p = &prev[b * hd..][..hd];
        // acc[j][2·gate + half] for input k of parity j.
        let mut acc = [[_mm256_setzero_ps(); 6]; 2];
        let fma = |a: &mut [__m256; 6], w: &[W], hv: __m256| {
            for gate in 0..3 {
                // SAFETY: gate·16 + 16 ≤ STRIDE ≤ w.len(); the CPU has the kernel's features.
                let (lo, hi) = unsafe { (W::load8::<0>(w.as_ptr().add(gate * BLOCK)), W::load8::<1>(w.as_ptr().add(gate * BLOCK))) };
                a[2 * gate] = _mm256_fmadd_ps(lo, hv, a[2 * gate]);
                a[2 * gate + 1] = _mm256_fmadd_ps(hi, hv, a[2 * gate + 1]);
            }
        };
        let mut w2 = wb.chunks_exact(2 * STRIDE);
        let mut h2 = p.chunks_exact(2);
        for (w, hk) in (&mut w2).zip(&mut h2) {
            // The weights stream from L3 (786 KiB at H = 256): ask for the lines PREFETCH_AHEAD on.
            _mm_prefetch::<_MM_HINT_T0>(w.as_ptr().wrapping_add(PREFETCH_AHEAD).cast());
            _mm_prefetch::<_MM_HINT_T0>(w.as_ptr().wrapping_add(PREFETCH_AHEAD + 32).cast());
            _mm_prefetch::<_MM_HINT_T0>(w.as_ptr().wrapping_add(PREFETCH_AHEAD + 64).cast());
            let (even, odd) = acc.split_at_mut(1);
            fma(&mut even[0], w, _mm256_set1_ps(hk[0]));
            fma(&mut odd[0], &w[STRIDE..], _mm256_set1_ps(hk[1]));
        }
        for (w, hk) in w2.remainder().chunks_exact(STRIDE).zip(h2.remainder()) {
            fma(&mut acc[0], w, _mm256_set1_ps(*hk));
        }
        let sum = |q: usize| _mm256_add_ps(acc[0][q], acc[1][q]);
        for half in 0..2 {
            let u0 = blk * BLOCK + half * 8;
            if u0 < hd {
                gates256(g, gi, prev, next, b, u0, [sum(half), sum(2 + half), sum(4 + half)]);
            }
        }
    }

    /// Weights ahead of the one being read that `row256` prefetches (elements: 2 KiB of f32).
    const PREFETCH_AHEAD: usize = 512;

    /// A packed weight type the AVX2 kernels widen to f32, 8 lanes at a time.
    pub(super) trait Packed: Copy {
        /// Units HALF·8..HALF·8 + 8 of the 16 weights of one gate starting at `gate`.
        ///
        /// # Safety
        /// `gate` must be valid for 16 reads; the CPU must have AVX2 and F16C.
        unsafe fn load8<const HALF: usize>(gate: *const Self) -> __m256;
    }

    impl Packed for f32 {
        #[inline]
        #[target_feature(enable = "avx2,fma,f16c")]
        unsafe fn load8<const HALF: usize>(gate: *const f32) -> __m256 {
            // SAFETY: the caller's contract.
            unsafe { _mm256_loadu_ps(gate.add(HALF * 8)) }
        }
    }

    impl Packed for Bf16 {
        /// One 32-byte load of the 16 bf16 (stored in `bf16_slot` order) and one in-lane
        /// unpack with zeros: bf16 bits become the high half of each f32.
        #[inline]
        #[target_feature(enable = "avx2,fma,f16c")]
        unsafe fn load8<const HALF: usize>(gate: *const Bf16) -> __m256 {
            // SAFETY: the caller's contract (16 bf16 are 32 bytes).
            let v = unsafe { _mm256_loadu_si256(gate.cast()) };
            let zero = _mm256_setzero_si256();
            _mm256_castsi256_ps(if HALF == 0 { _mm256_unpacklo_epi16(zero, v) } else { _mm256_unpackhi_epi16(zero, v) })
        }
    }

    /// The GEMM recurrence's gates in one pass: for each sequence and 8 units at a time,
    /// r, z, n and h' from gi and gh in registers (what the portable path does in five).
    #[target_feature(enable = "avx2,fma,f16c")]
    pub(super) fn gates_rows_avx2(hd: usize, gi: &[f32], gh: &[f32], prev: &[f32], next: &mut [f32]) {
        for (((g, a), p), n) in gi.chunks_exact(3 * hd).zip(gh.chunks_exact(3 * hd)).zip(prev.chunks_exact(hd)).zip(next.chunks_exact_mut(hd)) {
            for u0 in (0..hd).step_by(8) {
                let valid = 8.min(hd - u0);
                let load = |s: &[f32]| {
                    if valid == 8 {
                        // SAFETY: the slice holds at least 8 floats (units u0..u0 + 8 ≤ hd).
                        return unsafe { _mm256_loadu_ps(s.as_ptr()) };
                    }
                    let mut buf = [0.0f32; 8];
                    buf[..valid].copy_from_slice(&s[..valid]);
                    // SAFETY: `buf` holds 8 floats.
                    unsafe { _mm256_loadu_ps(buf.as_ptr()) }
                };
                let r = sigmoid8(_mm256_add_ps(load(&g[u0..]), load(&a[u0..])));
                let z = sigmoid8(_mm256_add_ps(load(&g[hd + u0..]), load(&a[hd + u0..])));
                let c = tanh8(_mm256_fmadd_ps(r, load(&a[2 * hd + u0..]), load(&g[2 * hd + u0..])));
                let out = _mm256_fmadd_ps(z, _mm256_sub_ps(load(&p[u0..]), c), c);
                if valid == 8 {
                    // SAFETY: units u0..u0 + 8 ≤ hd lie in `n`.
                    unsafe { _mm256_storeu_ps(n.as_mut_ptr().add(u0), out) };
                } else {
                    let mut buf = [0.0f32; 8];
                    // SAFETY: `buf` holds 8 floats.
                    unsafe { _mm256_storeu_ps(buf.as_mut_ptr(), out) };
                    n[u0..u0 + valid].copy_from_slice(&buf[..valid]);
                }
            }
        }
    }

    /// Applies the gates to units u0..u0+8 (fewer at the end) of sequence b.
    #[inline]
    #[target_feature(enable = "avx2,fma,f16c")]
    fn gates256(g: &Gru, gi: &[f32], prev: &[f32], next: &mut [f32], b: usize, u0: usize, acc: [__m256; 3]) {
        let hd = g.hidden;
        let valid = 8.min(hd - u0);
        let gr = &gi[b * 3 * hd..][..3 * hd];
        // Whole halves load in place; only the last, partial one goes through a buffer.
        let load = |s: &[f32]| {
            if valid == 8 {
                // SAFETY: the slice holds at least 8 floats (units u0..u0 + 8 < hd).
                return unsafe { _mm256_loadu_ps(s.as_ptr()) };
            }
            let mut buf = [0.0f32; 8];
            buf[..valid].copy_from_slice(&s[..valid]);
            // SAFETY: `buf` holds 8 floats.
            unsafe { _mm256_loadu_ps(buf.as_ptr()) }
        };
        let xr = load(&gr[u0..]);
        let xz = load(&gr[hd + u0..]);
        let xn = load(&gr[2 * hd + u0..]);
        let h = load(&prev[b * hd + u0..]);
        let bn = load(&g.b_hn[u0..]);
        let r = sigmoid8(_mm256_add_ps(xr, acc[0]));
        let z = sigmoid8(_mm256_add_ps(xz, acc[1]));
        let c = tanh8(_mm256_fmadd_ps(r, _mm256_add_ps(acc[2], bn), xn));
        let out = _mm256_fmadd_ps(z, _mm256_sub_ps(h, c), c);
        let dst = &mut next[b * hd + u0..][..valid];
        if valid == 8 {
            // SAFETY: `dst` holds 8 floats.
            unsafe { _mm256_storeu_ps(dst.as_mut_ptr(), out) };
        } else {
            let mut buf = [0.0f32; 8];
            // SAFETY: `buf` holds 8 floats.
            unsafe { _mm256_storeu_ps(buf.as_mut_ptr(), out) };
            dst.copy_from_slice(&buf[..valid]);
        }
    }
}
