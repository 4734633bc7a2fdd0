//! The ranges every entry point checks. They live apart from the modules that
//! use them so the scene parser, the director, the networks, BVH import and the
//! live loop agree on one value (and none of them imports another for a constant).

use crate::error::{Error, Result};

/// Longest accepted motion: one hour at 30 fps. Longer requests are refused, not attempted.
pub const MAX_FRAMES: usize = 108_000;

/// The emotions every camera model accepts: E = 1 neutral, below 1 relaxed, above 1 tense. The
/// lower end is the shipped networks' training range (their weight files say so, and a file whose
/// range is not inside this one is refused), so a scene that parses can be shot by every method.
pub const EMOTION_MIN: f32 = 0.05;
/// The largest emotion the director (and the networks trained on it) accept.
pub const EMOTION_MAX: f32 = 3.0;

/// The frame rates a scene, an import or the director run at. Below 1 fps no camera model has a
/// meaningful step (and `1 / fps` overflows to infinity near f32's smallest values); 1000 fps
/// is beyond any capture or display rate.
pub const FPS_MIN: f32 = 1.0;
pub const FPS_MAX: f32 = 1000.0;

/// Whether `e` is an emotion every camera model accepts.
pub fn emotion_in_range(e: f32) -> bool {
    (EMOTION_MIN..=EMOTION_MAX).contains(&e)
}

/// Checks an emotion value, naming where it came from.
pub fn check_emotion(e: f32, place: &str) -> Result<f32> {
    if emotion_in_range(e) {
        Ok(e)
    } else {
        Err(Error::invalid(format!("{place} is {e}; expected {EMOTION_MIN} <= E <= {EMOTION_MAX} (below 1 relaxed, above 1 tense)")))
    }
}

/// Whether `fps` is a frame rate cinecam runs at.
pub fn fps_in_range(fps: f32) -> bool {
    (FPS_MIN..=FPS_MAX).contains(&fps)
}

/// Checks a frame rate, naming where it came from.
pub fn check_fps(fps: f32, place: &str) -> Result<f32> {
    if fps_in_range(fps) {
        Ok(fps)
    } else {
        Err(Error::invalid(format!("{place} is {fps}; expected a frame rate from {FPS_MIN} to {FPS_MAX} fps")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn emotion_range_is_enforced() {
        assert!(check_emotion(0.0, "emotion").is_err());
        assert!(check_emotion(0.01, "emotion").unwrap_err().message.contains("0.05 <= E"));
        assert!(check_emotion(f32::NAN, "emotion").is_err());
        assert!(check_emotion(3.5, "emotion").unwrap_err().message.contains("E <= 3"));
        assert_eq!(check_emotion(1.5, "emotion").unwrap(), 1.5);
        assert_eq!(check_emotion(EMOTION_MIN, "emotion").unwrap(), EMOTION_MIN);
    }

    #[test]
    fn fps_range_is_enforced() {
        for bad in [0.0, 1.4e-45, 0.5, f32::NAN, f32::INFINITY, 1000.5, -30.0] {
            assert!(check_fps(bad, "fps").unwrap_err().message.contains("from 1 to 1000 fps"), "{bad}");
        }
        for good in [1.0, 23.976, 30.0, 1000.0] {
            assert_eq!(check_fps(good, "fps").unwrap(), good);
        }
    }
}
