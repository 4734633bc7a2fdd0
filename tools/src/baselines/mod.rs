//! The systems the paper compares against, run through the same API as the
//! director and the generator so the evaluation can compare them directly.

pub mod burelli;
pub mod yu;

pub use burelli::burelli;
pub use yu::{YuSettings, yu};
