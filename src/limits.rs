//! The ranges every entry point checks. They live apart from the modules that
//! use them so the scene parser, the director, the networks and the live loop
//! agree on one value (and none of them imports another for a constant).

use crate::error::{Error, Result};

/// Longest accepted motion: one hour at 30 fps. Longer requests are refused, not attempted.
pub const MAX_FRAMES: usize = 108_000;

/// The largest emotion the director (and the networks trained on it) accept.
pub const EMOTION_MAX: f32 = 3.0;

/// Checks an emotion value, naming where it came from.
pub fn check_emotion(e: f32, place: &str) -> Result<f32> {
    if e.is_finite() && e > 0.0 && e <= EMOTION_MAX {
        Ok(e)
    } else {
        Err(Error::invalid(format!("{place} is {e}; expected 0 < E <= {EMOTION_MAX} (below 1 relaxed, above 1 tense)")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn emotion_range_is_enforced() {
        assert!(check_emotion(0.0, "emotion").is_err());
        assert!(check_emotion(f32::NAN, "emotion").is_err());
        assert!(check_emotion(3.5, "emotion").unwrap_err().message.contains("E <= 3"));
        assert_eq!(check_emotion(1.5, "emotion").unwrap(), 1.5);
    }
}
