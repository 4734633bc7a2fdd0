//! Many-row dense layers: y = x·Wᵀ (+ b) in `torch.nn.Linear` layout, with W
//! repacked once, at load, into the column panels the micro-kernels stream.
//!
//! A panel holds 16 output columns (two AVX2 registers, one AVX-512 one),
//! k-major, so one step of k reads 16 contiguous weights:
//!
//! `panels[(p·in + k)·16 + j] = W[(16p + j)·in + k]`
//!
//! `⌈out/16⌉·in·16` floats; columns past `out` in the last panel are zero, so
//! every kernel computes whole panels and stores only the valid columns. The
//! floats are stored as 64-byte-aligned `Line`s of 16 (line p·in + k, lane
//! j), so the two 8-float loads of a step never straddle a cache line.
//!
//! Loop nest (all paths but scalar), outermost first: blocks of rows whose x
//! stays in L2 (`ROW_BLOCK_BYTES`), groups of panels that stay in L1
//! (`L1_PANEL_BYTES`: one panel for in ≥ 256, all of W for the small layers),
//! tiles of 6 rows (AVX2) or 4 (portable), and each tile runs through the
//! group's panels while its rows of x sit in L1. x is read in place: no
//! packing of x, so no scratch and no allocation.

use super::{Isa, Path};

/// Output columns per panel.
const NR: usize = 16;
/// Rows per AVX2 tile: 6 × 2 accumulators + 2 weights + 1 broadcast = 15 of the 16 ymm registers.
#[cfg(target_arch = "x86_64")]
const MR_AVX2: usize = 6;
/// Rows per portable tile: 4 × 16 accumulators fill 16 of NEON's 32 registers (SSE2, with 16, spills some).
const MR_PORTABLE: usize = 4;
/// Bytes of panels a group may hold: half of a 32 KiB L1d, leaving room for the tile's x and y.
const L1_PANEL_BYTES: usize = 16 * 1024;
/// Bytes of x a row block may hold: an eighth of a 512 KiB L2, so the W panels streaming
/// from L3 and the y lines being written do not evict it (on Zen 2, 48–72 KiB measured
/// best for in = 256; 128 KiB and more lost 3–5 %).
const ROW_BLOCK_BYTES: usize = 64 * 1024;

/// W (out×in, torch layout) repacked once, at load, into column panels for the micro-kernels.
#[derive(Clone, Debug, Default)]
pub struct PackedWeights {
    in_dim: usize,
    out_dim: usize,
    panels: Vec<Line>,
}

/// One step of k of one panel: 16 weights, one cache line.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
struct Line([f32; NR]);

impl PackedWeights {
    /// Packs `w` (out×in row-major) into the panel layout of the module docs.
    ///
    /// # Panics
    /// If `in_dim` is 0 or `w` is not whole rows of `in_dim`.
    pub fn new(w: &[f32], in_dim: usize) -> PackedWeights {
        assert!(in_dim > 0 && w.len().is_multiple_of(in_dim), "PackedWeights: W is not out×in");
        let out_dim = w.len() / in_dim;
        let mut panels = vec![Line([0.0; NR]); out_dim.div_ceil(NR) * in_dim];
        for (o, row) in w.chunks_exact(in_dim).enumerate() {
            let (p, j) = (o / NR, o % NR);
            for (k, &v) in row.iter().enumerate() {
                panels[p * in_dim + k].0[j] = v;
            }
        }
        PackedWeights { in_dim, out_dim, panels }
    }

    /// Repacks `scale`·W (W out×in rows, as [`PackedWeights::new`]) in place, reusing the
    /// storage: for operands made at run time (attention's keys, scaled by 1/√d on the way),
    /// allocation-free once large enough.
    pub fn set(&mut self, w: &[f32], in_dim: usize, scale: f32) {
        assert!(in_dim > 0 && w.len().is_multiple_of(in_dim), "PackedWeights: W is not out×in");
        self.reshape(in_dim, w.len() / in_dim);
        for (o, row) in w.chunks_exact(in_dim).enumerate() {
            let (p, j) = (o / NR, o % NR);
            for (k, &v) in row.iter().enumerate() {
                self.panels[p * in_dim + k].0[j] = v * scale;
            }
        }
    }

    /// Repacks W = Mᵀ in place, M given in×out row-major (attention's values): each line of
    /// a panel is a contiguous piece of a row of M, so no transpose is needed.
    pub fn set_transposed(&mut self, m: &[f32], out_dim: usize) {
        assert!(out_dim > 0 && m.len().is_multiple_of(out_dim), "PackedWeights: M is not in×out");
        self.reshape(m.len() / out_dim, out_dim);
        let in_dim = self.in_dim;
        for (k, row) in m.chunks_exact(out_dim).enumerate() {
            for (p, cols) in row.chunks(NR).enumerate() {
                self.panels[p * in_dim + k].0[..cols.len()].copy_from_slice(cols);
            }
        }
    }

    /// Sizes the panels for in×out, every weight zero (the padding stays zero).
    fn reshape(&mut self, in_dim: usize, out_dim: usize) {
        (self.in_dim, self.out_dim) = (in_dim, out_dim);
        self.panels.clear();
        self.panels.resize(out_dim.div_ceil(NR) * in_dim, Line([0.0; NR]));
    }

    /// Input features per row (columns of W).
    pub fn in_dim(&self) -> usize {
        self.in_dim
    }

    /// Output features per row (rows of W).
    pub fn out_dim(&self) -> usize {
        self.out_dim
    }

    /// W[o][k], read back from its panel slot.
    fn weight(&self, o: usize, k: usize) -> f32 {
        self.panels[(o / NR) * self.in_dim + k].0[o % NR]
    }
}

/// y (rows×out) = x (rows×in)·Wᵀ (+ bias); never allocates.
///
/// # Panics
/// If `x` is not whole rows of `w.in_dim()`, `y` is not rows×out or `bias` is not `out` long.
pub fn gemm(isa: Isa, x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32]) {
    assert_eq!(x.len() % w.in_dim, 0, "gemm: x is not whole rows");
    assert_eq!(y.len(), x.len() / w.in_dim * w.out_dim, "gemm: y is not rows×out");
    if let Some(b) = bias {
        assert_eq!(b.len(), w.out_dim, "gemm: bias length");
    }
    if y.is_empty() {
        return;
    }
    match isa.path() {
        Path::Scalar => gemm_scalar(x, w, bias, y),
        Path::Portable => gemm_portable(x, w, bias, y),
        // SAFETY: the token proves the CPU has AVX2+FMA.
        #[cfg(target_arch = "x86_64")]
        Path::Avx2 => unsafe { x86::gemm_avx2(x, w, bias, y) },
        // AVX-512 runs the AVX2 micro-kernel: one micro-kernel, tested here on AVX2
        // hardware, rather than an untestable zmm one (future work).
        // SAFETY: every AVX-512F CPU has AVX2+FMA, and an Avx512 token is issued only where both are detected.
        #[cfg(target_arch = "x86_64")]
        Path::Avx512 => unsafe { x86::gemm_avx2(x, w, bias, y) },
        #[cfg(not(target_arch = "x86_64"))]
        _ => gemm_portable(x, w, bias, y),
    }
}

/// The reference: one dot product per output, in order, W read back from the panels.
fn gemm_scalar(x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32]) {
    for (xr, yr) in x.chunks_exact(w.in_dim).zip(y.chunks_exact_mut(w.out_dim)) {
        for (o, yo) in yr.iter_mut().enumerate() {
            let dot: f32 = xr.iter().enumerate().map(|(k, v)| v * w.weight(o, k)).sum();
            *yo = dot + bias.map_or(0.0, |b| b[o]);
        }
    }
}

/// A panel's bias (its valid columns) zero-padded to a whole panel.
#[inline(always)]
fn padded_bias(bias: &[f32]) -> [f32; NR] {
    let mut padded = [0.0; NR];
    padded[..bias.len()].copy_from_slice(bias);
    padded
}

/// Panels per group: as many as fit in `L1_PANEL_BYTES`, so a tile's rows of x stay in L1
/// while it runs through the whole group.
fn panel_group(in_dim: usize) -> usize {
    (L1_PANEL_BYTES / (4 * NR * in_dim)).max(1)
}

/// Rows per cache block: as many whole `mr`-row tiles as keep the block's x within `ROW_BLOCK_BYTES`.
fn row_block(in_dim: usize, mr: usize) -> usize {
    (ROW_BLOCK_BYTES / (4 * in_dim)).max(mr) / mr * mr
}

/// Runs the loop nest of the module docs, calling `tile(rows, x, panel, bias, y, c0)` for
/// each tile of at most `mr` rows: `x` and `y` hold exactly the tile's rows, `panel` is
/// `in` lines, `bias` the panel's valid columns of the bias, and the tile writes columns
/// `c0..min(c0 + 16, out)` of `y`.
#[inline(always)]
fn for_each_tile(
    x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32], mr: usize,
    mut tile: impl FnMut(usize, &[f32], &[Line], Option<&[f32]>, &mut [f32], usize),
) {
    let (n, out) = (w.in_dim, w.out_dim);
    let (rows, panels) = (x.len() / n, out.div_ceil(NR));
    let (mc, group) = (row_block(n, mr), panel_group(n));
    let mut r0 = 0;
    while r0 < rows {
        // A short last block joins the one before (up to 1.5 blocks): a GRU step's 64 rows
        // run as one block rather than 60 + 4, which would stream W twice for 4 rows.
        let r1 = if rows - r0 < mc + mc / 2 { rows } else { r0 + mc };
        for p0 in (0..panels).step_by(group) {
            for r in (r0..r1).step_by(mr) {
                let m = mr.min(r1 - r);
                let (xt, yt) = (&x[r * n..(r + m) * n], &mut y[r * out..(r + m) * out]);
                for p in p0..panels.min(p0 + group) {
                    let c0 = p * NR;
                    tile(m, xt, &w.panels[p * n..(p + 1) * n], bias.map(|b| &b[c0..out.min(c0 + NR)]), yt, c0);
                }
            }
        }
        r0 = r1;
    }
}

fn gemm_portable(x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32]) {
    let (n, out) = (w.in_dim, w.out_dim);
    for_each_tile(x, w, bias, y, MR_PORTABLE, |rows, xt, panel, b, yt, c0| match rows {
        4 => tile_portable::<4>(xt, n, panel, b, yt, out, c0),
        3 => tile_portable::<3>(xt, n, panel, b, yt, out, c0),
        2 => tile_portable::<2>(xt, n, panel, b, yt, out, c0),
        _ => tile_portable::<1>(xt, n, panel, b, yt, out, c0),
    });
}

/// R rows × one panel with `[f32; 16]` accumulators; fixed-width inner loops LLVM vectorises.
#[inline(always)]
fn tile_portable<const R: usize>(x: &[f32], n: usize, panel: &[Line], bias: Option<&[f32]>, y: &mut [f32], out: usize, c0: usize) {
    let mut acc = [bias.map_or([0.0; NR], padded_bias); R];
    let (panel, xs) = (&panel[..n], std::array::from_fn::<&[f32], R, _>(|i| &x[i * n..][..n]));
    for (k, Line(wk)) in panel.iter().enumerate() {
        for (a, xr) in acc.iter_mut().zip(xs) {
            for j in 0..NR {
                a[j] += xr[k] * wk[j];
            }
        }
    }
    let cols = NR.min(out - c0);
    for (i, a) in acc.iter().enumerate() {
        y[i * out + c0..][..cols].copy_from_slice(&a[..cols]);
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{Line, MR_AVX2, NR, PackedWeights, for_each_tile, padded_bias};
    use std::arch::x86_64::*;

    /// Below this many rows each row runs alone through [`row`]: a tile of few rows has too
    /// few independent FMA chains (2 per row) to hide the FMA latency.
    const ROW_KERNEL_MAX_ROWS: usize = 3;

    /// One row (a streaming step's layer): up to six panels at once, so up to twelve
    /// accumulator chains are in flight (2 FMA ports × 5 cycles of latency needs ten). Each
    /// output is summed exactly as [`tile`] sums it (from the bias, k in order), so a row
    /// gives the same bits alone as inside a batch.
    #[target_feature(enable = "avx2,fma")]
    fn row(x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32]) {
        let panels = w.out_dim.div_ceil(NR);
        for p0 in (0..panels).step_by(6) {
            match panels - p0 {
                1 => row_panels::<1>(x, w, bias, y, p0),
                2 => row_panels::<2>(x, w, bias, y, p0),
                3 => row_panels::<3>(x, w, bias, y, p0),
                4 => row_panels::<4>(x, w, bias, y, p0),
                5 => row_panels::<5>(x, w, bias, y, p0),
                _ => row_panels::<6>(x, w, bias, y, p0),
            }
        }
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn row_panels<const P: usize>(x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32], p0: usize) {
        let (n, out) = (w.in_dim, w.out_dim);
        let lines = &w.panels[p0 * n..(p0 + P) * n];
        let wp = lines.as_ptr().cast::<f32>();
        let mut acc = [[_mm256_setzero_ps(); 2]; P];
        if let Some(b) = bias {
            for (p, a) in acc.iter_mut().enumerate() {
                let c0 = (p0 + p) * NR;
                let pb = padded_bias(&b[c0..out.min(c0 + NR)]);
                // SAFETY: `pb` is 16 floats.
                *a = unsafe { [_mm256_loadu_ps(pb.as_ptr()), _mm256_loadu_ps(pb.as_ptr().add(8))] };
            }
        }
        for (k, &xk) in x.iter().enumerate().take(n) {
            let xv = _mm256_set1_ps(xk);
            for (p, a) in acc.iter_mut().enumerate() {
                // SAFETY: line p·n + k < P·n = lines.len(), and a line is 16 floats without padding.
                unsafe {
                    a[0] = _mm256_fmadd_ps(xv, _mm256_loadu_ps(wp.add((p * n + k) * NR)), a[0]);
                    a[1] = _mm256_fmadd_ps(xv, _mm256_loadu_ps(wp.add((p * n + k) * NR + 8)), a[1]);
                }
            }
        }
        for (p, a) in acc.iter().enumerate() {
            let c0 = (p0 + p) * NR;
            let cols = NR.min(out - c0);
            let mut buf = [0.0f32; NR];
            // SAFETY: `buf` is 16 floats.
            unsafe {
                _mm256_storeu_ps(buf.as_mut_ptr(), a[0]);
                _mm256_storeu_ps(buf.as_mut_ptr().add(8), a[1]);
            }
            y[c0..c0 + cols].copy_from_slice(&buf[..cols]);
        }
    }

    #[target_feature(enable = "avx2,fma")]
    pub(super) fn gemm_avx2(x: &[f32], w: &PackedWeights, bias: Option<&[f32]>, y: &mut [f32]) {
        let (n, out) = (w.in_dim, w.out_dim);
        if x.len() < ROW_KERNEL_MAX_ROWS * n {
            for (xr, yr) in x.chunks_exact(n).zip(y.chunks_exact_mut(out)) {
                row(xr, w, bias, yr);
            }
            return;
        }
        for_each_tile(x, w, bias, y, MR_AVX2, |rows, xt, panel, b, yt, c0| match rows {
            6 => tile::<6>(xt, n, panel, b, yt, out, c0),
            5 => tile::<5>(xt, n, panel, b, yt, out, c0),
            4 => tile::<4>(xt, n, panel, b, yt, out, c0),
            3 => tile::<3>(xt, n, panel, b, yt, out, c0),
            2 => tile::<2>(xt, n, panel, b, yt, out, c0),
            _ => tile::<1>(xt, n, panel, b, yt, out, c0),
        });
    }

    /// R ≤ 6 rows × one panel: per k, two panel loads and R broadcasts feed 2R
    /// FMAs into accumulators that start from the bias. A partial last panel
    /// goes through a stack buffer so only the valid columns are stored.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn tile<const R: usize>(x: &[f32], n: usize, panel: &[Line], bias: Option<&[f32]>, y: &mut [f32], out: usize, c0: usize) {
        assert!(x.len() >= R * n && panel.len() >= n);
        // SAFETY: `b` is 16 floats.
        let load = |b: &[f32; NR]| unsafe { [_mm256_loadu_ps(b.as_ptr()), _mm256_loadu_ps(b.as_ptr().add(8))] };
        let b = match bias {
            None => [_mm256_setzero_ps(); 2],
            Some(b) => match b.try_into() {
                Ok(full) => load(full),
                Err(_) => load(&padded_bias(b)),
            },
        };
        let mut acc = [b; R];
        let (xp, wp) = (x.as_ptr(), panel.as_ptr().cast::<f32>());
        for k in 0..n {
            // SAFETY: k < n ≤ panel.len(), so floats k·16..k·16 + 16 lie in `panel` (a `Line` is 16 floats
            // with no padding), and i·n + k < x.len() for i < R (asserted above).
            unsafe {
                let w0 = _mm256_loadu_ps(wp.add(k * NR));
                let w1 = _mm256_loadu_ps(wp.add(k * NR + 8));
                for (i, a) in acc.iter_mut().enumerate() {
                    let xv = _mm256_broadcast_ss(&*xp.add(i * n + k));
                    a[0] = _mm256_fmadd_ps(xv, w0, a[0]);
                    a[1] = _mm256_fmadd_ps(xv, w1, a[1]);
                }
            }
        }
        let cols = NR.min(out - c0);
        for (i, a) in acc.iter().enumerate() {
            let dst = &mut y[i * out + c0..][..cols];
            if cols == NR {
                // SAFETY: `dst` is 16 floats.
                unsafe {
                    _mm256_storeu_ps(dst.as_mut_ptr(), a[0]);
                    _mm256_storeu_ps(dst.as_mut_ptr().add(8), a[1]);
                }
            } else {
                let mut buf = [0.0; NR];
                // SAFETY: `buf` is 16 floats.
                unsafe {
                    _mm256_storeu_ps(buf.as_mut_ptr(), a[0]);
                    _mm256_storeu_ps(buf.as_mut_ptr().add(8), a[1]);
                }
                dst.copy_from_slice(&buf[..cols]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pseudo-random values in [−1, 1) from a 64-bit LCG.
    fn lcg(seed: u64, n: usize) -> Vec<f32> {
        let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        (0..n)
            .map(|_| {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                ((s >> 40) as f32 / (1u64 << 24) as f32) * 2.0 - 1.0
            })
            .collect()
    }

    #[test]
    fn every_weight_lands_in_its_documented_slot() {
        for (out, n) in [(1, 1), (5, 3), (16, 4), (17, 2), (33, 7)] {
            let w: Vec<f32> = (0..out * n).map(|i| i as f32 + 1.0).collect();
            let packed = PackedWeights::new(&w, n);
            assert_eq!((packed.in_dim(), packed.out_dim()), (n, out));
            assert_eq!(packed.panels.len(), out.div_ceil(NR) * n);
            let mut seen = 0;
            for (i, v) in packed.panels.iter().flat_map(|l| l.0).enumerate() {
                let (j, rest) = (i % NR, i / NR);
                let (k, p) = (rest % n, rest / n);
                let o = p * NR + j;
                if o < out {
                    assert_eq!(v, w[o * n + k]);
                    seen += 1;
                } else {
                    assert_eq!(v, 0.0, "padding columns are zero");
                }
            }
            assert_eq!(seen, w.len());
        }
    }

    #[test]
    fn every_path_matches_an_f64_reference() {
        let mut seed = 0;
        for rows in [1, 2, 5, 6, 7, 13, 64, 150] {
            for n in [1, 3, 8, 17, 64, 65, 256] {
                for out in [1, 6, 15, 16, 17, 32, 33, 192] {
                    seed += 1;
                    let (x, w, b) = (lcg(seed, rows * n), lcg(seed + 1000, out * n), lcg(seed + 2000, out));
                    let packed = PackedWeights::new(&w, n);
                    for bias in [None, Some(&b[..])] {
                        // (value, Σ|terms|) of every output, in f64.
                        let want: Vec<(f64, f64)> = (0..rows * out)
                            .map(|i| {
                                let (r, o) = (i / out, i % out);
                                let terms = (0..n).map(|k| x[r * n + k] as f64 * w[o * n + k] as f64);
                                let bo = bias.map_or(0.0, |b| b[o] as f64);
                                (terms.clone().sum::<f64>() + bo, terms.map(f64::abs).sum::<f64>() + bo.abs())
                            })
                            .collect();
                        for isa in Isa::available() {
                            let mut y = vec![f32::NAN; rows * out];
                            gemm(isa, &x, &packed, bias, &mut y);
                            for (i, (&got, &(value, scale))) in y.iter().zip(&want).enumerate() {
                                assert!(
                                    (got as f64 - value).abs() <= 1e-5 * scale + 1e-6,
                                    "{} rows={rows} in={n} out={out} bias={} y[{}][{}] = {got}, want {value}",
                                    isa.path(), bias.is_some(), i / out, i % out
                                );
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn zero_rows_or_zero_outputs_is_a_no_op() {
        let (packed, empty) = (PackedWeights::new(&lcg(1, 3 * 5), 5), PackedWeights::new(&[], 5));
        assert_eq!(empty.out_dim(), 0);
        for isa in Isa::available() {
            gemm(isa, &[], &packed, Some(&[1.0, 2.0, 3.0]), &mut []);
            gemm(isa, &lcg(2, 2 * 5), &empty, Some(&[]), &mut []);
        }
    }
}
