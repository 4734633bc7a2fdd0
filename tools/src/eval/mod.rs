//! Evaluations that print the figures recorded in docs/RESULTS.md.

pub mod adjustment;
pub mod director;
pub mod framing;
pub mod paper;
pub mod shots;
