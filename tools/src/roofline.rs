//! This machine's physical limits, measured in the same run as a benchmark so
//! its figures can be printed as ratios to them: the FMA peak (a
//! register-only loop) and the L2 read bandwidth (a buffer the size of the
//! H = 256 recurrent weights). Benchmarks only; nothing here is on a hot path.

use std::hint::black_box;
use std::time::Instant;

use cinecam::kernels::{Isa, Path};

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

/// Register-only FMA chains and streaming reads for one vector width. Twelve
/// or more independent chains cover latency × ports on every x86-64 core we
/// bench (Zen 2: 5 × 2, Skylake-X: 4 × 2).
#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    #[target_feature(enable = "avx512f")]
    pub fn fma512(iters: usize) -> f32 {
        let mut acc = [_mm512_set1_ps(1.0); 16];
        let (a, b) = (_mm512_set1_ps(0.999_999), _mm512_set1_ps(1e-7));
        for _ in 0..iters {
            for v in acc.iter_mut() {
                *v = _mm512_fmadd_ps(*v, a, b);
            }
        }
        acc.iter().map(|v| _mm512_reduce_add_ps(*v)).sum()
    }

    #[target_feature(enable = "avx512f")]
    pub fn read512(buf: &[f32]) -> f32 {
        let mut acc = [_mm512_setzero_ps(); 16];
        for c in buf.chunks_exact(256) {
            for (j, a) in acc.iter_mut().enumerate() {
                // SAFETY: c holds 256 floats = 16 × 16.
                *a = _mm512_add_ps(*a, unsafe { _mm512_loadu_ps(c.as_ptr().add(16 * j)) });
            }
        }
        acc.iter().map(|v| _mm512_reduce_add_ps(*v)).sum()
    }

    fn sum256(v: __m256) -> f32 {
        let mut lanes = [0.0f32; 8];
        // SAFETY: lanes holds 8 floats; AVX is present wherever an __m256 was made.
        unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), v) };
        lanes.iter().sum()
    }

    /// Twelve chains: AVX2 has 16 registers, and 16 accumulators plus the two constants spill.
    pub const CHAINS256: usize = 12;

    #[target_feature(enable = "avx2,fma")]
    pub fn fma256(iters: usize) -> f32 {
        let mut acc = [_mm256_set1_ps(1.0); CHAINS256];
        let (a, b) = (_mm256_set1_ps(0.999_999), _mm256_set1_ps(1e-7));
        for _ in 0..iters {
            for v in acc.iter_mut() {
                *v = _mm256_fmadd_ps(*v, a, b);
            }
        }
        acc.iter().map(|v| sum256(*v)).sum()
    }

    #[target_feature(enable = "avx2,fma")]
    pub fn read256(buf: &[f32]) -> f32 {
        let mut acc = [_mm256_setzero_ps(); 16];
        for c in buf.chunks_exact(128) {
            for (j, a) in acc.iter_mut().enumerate() {
                // SAFETY: c holds 128 floats = 16 × 8.
                *a = _mm256_add_ps(*a, unsafe { _mm256_loadu_ps(c.as_ptr().add(8 * j)) });
            }
        }
        acc.iter().map(|v| sum256(*v)).sum()
    }
}

/// This core's limits and the ISA they were measured with.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// FMA peak, FLOP/s, one core.
    pub peak: f64,
    /// Read bandwidth from a 768 KiB buffer, bytes/s, one core.
    pub l2: f64,
    /// The widest FMA path the CPU has (AVX-512, else AVX2): what the peak means.
    pub path: Path,
}

/// The limits with the best vector ISA this CPU has, or `None` on a CPU
/// without AVX2 + FMA (there is no meaningful peak to quote for scalar code).
pub fn measure() -> Option<Limits> {
    #[cfg(target_arch = "x86_64")]
    {
        let (path, lanes, chains) = if Isa::new(Path::Avx512).is_some() {
            (Path::Avx512, 16, 16)
        } else if Isa::new(Path::Avx2).is_some() {
            (Path::Avx2, 8, x86::CHAINS256)
        } else {
            return None;
        };
        let iters = 2_000_000;
        // SAFETY (both closures): the path's features were detected above.
        let wide = path == Path::Avx512;
        let fma = |n| unsafe { if wide { x86::fma512(n) } else { x86::fma256(n) } };
        let read = |b: &[f32]| unsafe { if wide { x86::read512(b) } else { x86::read256(b) } };
        let s = best(20, || {
            black_box(fma(black_box(iters)));
        });
        let peak = (iters * chains * lanes * 2) as f64 / s;
        let buf = vec![1.0f32; 3 * 256 * 256];
        let reps = 200;
        let s = best(20, || {
            for _ in 0..reps {
                black_box(read(black_box(&buf)));
            }
        });
        Some(Limits { peak, l2: (buf.len() * 4 * reps) as f64 / s, path })
    }
    #[cfg(not(target_arch = "x86_64"))]
    None
}

/// The CPU's model name (Linux `/proc/cpuinfo`), for benchmark headers.
pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("model name")).and_then(|l| l.split(':').nth(1)).map(|m| m.trim().to_string()))
        .unwrap_or_else(|| "unknown CPU".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_finite_and_plausible_on_every_x86_path() {
        // What bench/run.sh and kernel_bench divide by: on an AVX2-only CPU this used to be NaN.
        let Some(limits) = measure() else {
            assert!(Isa::new(Path::Avx2).is_none(), "an AVX2 CPU measures its limits");
            return;
        };
        // Finite and positive; how large depends on the build (a debug build reads at < 1 GB/s).
        assert!(limits.peak.is_finite() && limits.peak > 0.0 && limits.peak < 1e13, "peak {}", limits.peak);
        assert!(limits.l2.is_finite() && limits.l2 > 0.0 && limits.l2 < 1e13, "bandwidth {}", limits.l2);
        assert_eq!(limits.path, if Isa::new(Path::Avx512).is_some() { Path::Avx512 } else { Path::Avx2 });
    }
}
