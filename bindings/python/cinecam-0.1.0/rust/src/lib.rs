//! cinecam: an automatic virtual cinematographer — the runtime a host loads.
//!
//! The core is plain safe Rust, one module per concept; [`ffi`] is the only
//! place that touches raw pointers, and the CLI (the `cinecam-tools` crate in
//! `tools/`) and the bindings call the same core functions. What builds and
//! judges the runtime — motion library, datasets, evaluation, baselines,
//! previews — lives in `tools/`; docs/ARCHITECTURE.md has the map.

pub mod adjust;
pub mod bvh;
pub mod composition;
pub mod director;
pub mod error;
pub mod ffi;
pub mod full_shot;
pub mod intrinsics;
pub mod keep_in_frame;
pub mod kernels;
pub mod limits;
pub mod live;
pub mod metrics;
pub mod nn;
pub mod placement;
pub mod pose;
pub mod poses;
pub mod projection;
pub mod rng;
pub mod scene;
pub mod screenplay;
pub mod shot_size;
pub mod skeleton;

pub use adjust::{AdjustMethod, AdjustOptions, Adjustment, ExactAdjuster, LineRule};
pub use composition::{Composition, CompositionParams};
pub use error::{Error, ErrorKind, Result};
pub use intrinsics::{GateFit, Intrinsics};
pub use placement::Placement;
pub use pose::Pose;
pub use scene::Scene;
