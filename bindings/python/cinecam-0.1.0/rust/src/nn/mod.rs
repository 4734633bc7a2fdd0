//! The paper's two networks on cinecam's own kernels: ψ (the aesthetic
//! adjustor) and G (the trajectory generator), their inputs, their weight
//! files. docs/MODELS.md is the contract with the PyTorch definitions.

pub mod defaults;
pub mod features;
pub mod generator;
pub mod layers;
pub mod psi;
pub mod weights;

pub use generator::{Generator, GeneratorStream, OutputFrame};
pub use psi::Psi;
