//! cinecam: an automatic virtual cinematographer.
//!
//! The core is plain safe Rust, one module per concept; [`ffi`] is the only
//! place that touches raw pointers, and the CLI and bindings call the same
//! core functions.

pub mod adjust;
pub mod baselines;
pub mod bvh;
pub mod composition;
pub mod dataset;
pub mod demo;
pub mod director;
pub mod error;
pub mod eval;
pub mod ffi;
pub mod intrinsics;
pub mod kernels;
pub mod live;
pub mod metrics;
pub mod motion;
pub mod nn;
pub mod placement;
pub mod pose;
pub mod poses;
pub mod preview;
pub mod projection;
pub mod rng;
pub mod scene;
pub mod screenplay;
pub mod sampling;
pub mod skeleton;

pub use adjust::{AdjustMethod, AdjustOptions, Adjustment, ExactAdjuster, LineRule};
pub use composition::{Composition, CompositionParams};
pub use error::{Error, ErrorKind, Result};
pub use intrinsics::{GateFit, Intrinsics};
pub use placement::Placement;
pub use pose::Pose;
pub use scene::Scene;
