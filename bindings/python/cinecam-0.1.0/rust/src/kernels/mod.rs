//! Hand-optimised CPU kernels for the ψ and G networks (no ML runtime).
//!
//! Every kernel takes an [`Isa`] token and dispatches once per call to one of
//! four paths: a scalar reference, a portable lane-structured path that LLVM
//! autovectorises (what aarch64 hosts run), and AVX2+FMA / AVX-512F paths.
//! The heavy kernels (GEMV, the GRU recurrence, exp/sigmoid/tanh) are written
//! with `std::arch` intrinsics; the light element-wise ones (LayerNorm,
//! LeakyReLU, softmax, axpy) share one lane-structured body recompiled under
//! each path's `#[target_feature]`. Layouts, error bounds and measured speed
//! are in `docs/KERNELS.md`.
//!
//! All `unsafe` is of two kinds, each commented where it occurs: calling a
//! `#[target_feature]` function (sound because an [`Isa`] naming that path
//! exists only on a CPU that has it), and unaligned SIMD loads/stores through
//! pointers into slices whose length was checked just before.

/// Defines `$vis fn $name(isa: Isa, args…)` that runs `$scalar` on the scalar
/// path and the lane-structured `$simd` body on every other path, recompiled
/// with that path's target features so LLVM emits AVX2 or AVX-512 code.
macro_rules! multiversion {
    ($(#[$meta:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?)
        { scalar: $scalar:path, simd: $simd:path $(,)? }) => {
        $(#[$meta])*
        $vis fn $name(isa: $crate::kernels::Isa, $($arg: $ty),*) {
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            fn avx2($($arg: $ty),*) { $simd($($arg),*) }
            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f")]
            fn avx512($($arg: $ty),*) { $simd($($arg),*) }
            match isa.path() {
                $crate::kernels::Path::Scalar => $scalar($($arg),*),
                $crate::kernels::Path::Portable => $simd($($arg),*),
                // SAFETY: an `Isa` naming this path exists only if the CPU has its features.
                #[cfg(target_arch = "x86_64")]
                $crate::kernels::Path::Avx2 => unsafe { avx2($($arg),*) },
                // SAFETY: as above.
                #[cfg(target_arch = "x86_64")]
                $crate::kernels::Path::Avx512 => unsafe { avx512($($arg),*) },
                #[cfg(not(target_arch = "x86_64"))]
                _ => $simd($($arg),*),
            }
        }
    };
}

/// For per-element loops outside the kernels (G's feature normalisation) that want the same
/// dispatch.
pub(crate) use multiversion;

pub mod activation;
pub mod attention;
pub mod dense;
pub mod gemm;
pub mod gru;
pub mod bf16;
mod isa;
pub mod norm;
mod pack;
pub mod softmax;
pub mod trig;

pub use activation::{SIGMOID_MAX_ABS_ERROR, TANH_MAX_ABS_ERROR, leaky_relu, sigmoid, tanh};
pub use attention::{AttentionWorkspace, attention};
pub use dense::{Dense, axpy, linear};
pub use gemm::{PackedWeights, gemm};
pub use gru::{Gru, GruWorkspace, Precision};
pub use isa::{ISA_ENV, Isa, Path};
pub use norm::{layer_norm, layer_norm_leaky_relu};
pub use softmax::softmax;

/// Lanes of the widest path; lane-structured bodies use it as their width.
const LANES: usize = 16;
