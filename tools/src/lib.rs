//! What builds and judges cinecam, apart from the runtime a host loads (the
//! `cinecam` crate at the repository root): the procedural motion library and
//! the camera samplers that make the training sets, the datasets, the
//! evaluations and the paper's baselines, previews, the example scenes, the
//! roofline the benchmarks compare against, and the `cinecam` command line.
//! Everything here uses the runtime's public Rust API, as any host would.

pub mod baselines;
pub mod dataset;
pub mod demo;
pub mod eval;
pub mod motion;
pub mod preview;
pub mod roofline;
pub mod sampling;
