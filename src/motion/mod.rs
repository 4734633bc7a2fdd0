//! The procedural action library (in progress).
