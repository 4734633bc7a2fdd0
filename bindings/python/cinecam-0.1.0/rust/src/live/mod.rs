//! The live loop: camera models (the reference director and the generator G) in
//! a real game loop at any frame rate, and trajectories an editor can scrub.
//!
//! - [`LiveStream`] drives a fixed-rate [`CameraModel`] from host frames of any
//!   length and returns the camera for the host's own time, one model step late.
//! - [`Trajectory`] evaluates a camera sequence at any time, in any order, with
//!   the same bits each time; [`bake`] reduces it to the keyframes a curve needs.
//!
//! Both interpolate with [`spline`]: C1 cubic Hermite positions and slerp-built
//! Bézier rotations. docs/LIVE.md has the latency, gap and reset rules.

pub mod bake;
pub mod frame_rate;
pub mod model;
pub mod spline;
pub mod stream;
pub mod trajectory;

pub use bake::{BAKED_KEY_FLOATS, BakedKey, MAX_BAKE_SAMPLES, bake};
pub use model::{CameraModel, DirectorModel};
pub use stream::{LiveStream, MAX_GAP_S};
pub use trajectory::Trajectory;

/// The rate the camera models run at, frames per second.
pub const MODEL_FPS: f32 = 30.0;
