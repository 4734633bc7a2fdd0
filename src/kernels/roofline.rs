//! This machine's physical limits, measured in the same run as a benchmark so
//! its figures can be printed as ratios to them: the FMA peak (a
//! register-only loop) and the L2 read bandwidth (a buffer the size of the
//! H = 256 recurrent weights). Benchmarks only; nothing here is on a hot path.

use std::hint::black_box;
use std::time::Instant;

use super::{Isa, Path};

/// Fastest seconds per call over `reps` calls: limits are best cases.
fn best(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use std::arch::x86_64::*;

    /// 16 independent FMA chains (more than latency × ports), registers only.
    #[target_feature(enable = "avx512f")]
    pub fn fma(iters: usize) -> f32 {
        let mut acc = [_mm512_set1_ps(1.0); 16];
        let (a, b) = (_mm512_set1_ps(0.999_999), _mm512_set1_ps(1e-7));
        for _ in 0..iters {
            for v in acc.iter_mut() {
                *v = _mm512_fmadd_ps(*v, a, b);
            }
        }
        acc.iter().map(|v| _mm512_reduce_add_ps(*v)).sum()
    }

    /// Streaming 64-byte reads into sixteen accumulators.
    #[target_feature(enable = "avx512f")]
    pub fn read(buf: &[f32]) -> f32 {
        let mut acc = [_mm512_setzero_ps(); 16];
        for c in buf.chunks_exact(256) {
            for (j, a) in acc.iter_mut().enumerate() {
                // SAFETY: c holds 256 floats = 16 × 16.
                *a = _mm512_add_ps(*a, unsafe { _mm512_loadu_ps(c.as_ptr().add(16 * j)) });
            }
        }
        acc.iter().map(|v| _mm512_reduce_add_ps(*v)).sum()
    }
}

/// (FMA peak FLOP/s, L2 read bytes/s) on one core, or `None` without AVX-512.
pub fn measure() -> Option<(f64, f64)> {
    Isa::new(Path::Avx512)?;
    #[cfg(target_arch = "x86_64")]
    {
        let iters = 2_000_000;
        // SAFETY: AVX-512F is present (checked above).
        let s = best(20, || {
            black_box(unsafe { avx512::fma(black_box(iters)) });
        });
        let peak = (iters * 16 * 16 * 2) as f64 / s;
        let buf = vec![1.0f32; 3 * 256 * 256];
        let reps = 200;
        // SAFETY: as above.
        let s = best(20, || {
            for _ in 0..reps {
                black_box(unsafe { avx512::read(black_box(&buf)) });
            }
        });
        Some((peak, (buf.len() * 4 * reps) as f64 / s))
    }
    #[cfg(not(target_arch = "x86_64"))]
    None
}
