//! How emotion E shapes a performance, and the easing curves families use.
//! Tense (E > 1) is faster, sharper and larger; relaxed (E < 1) slower and smaller.

use std::f32::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Speed multiplier on all timing.
    pub tempo: f32,
    /// Multiplier on gesture and secondary-motion amplitude.
    pub amplitude: f32,
    /// > 1 shortens each eased transition around its middle.
    pub sharpness: f32,
}

impl Style {
    /// E is clamped to [0.25, 4] so extreme values stay within joint limits.
    pub fn from_emotion(e: f32) -> Style {
        let e = e.clamp(0.25, 4.0);
        Style {
            tempo: e.powf(0.35),
            amplitude: e.powf(0.25).clamp(0.75, 1.3),
            sharpness: e.sqrt().clamp(0.7, 2.0),
        }
    }

    /// 0 → 1 over `[start, start + dur]` (seconds), eased with this style's sharpness.
    pub fn ramp(&self, t: f32, start: f32, dur: f32) -> f32 {
        let x = if dur > 0.0 {
            (t - start) / dur
        } else if t >= start {
            1.0
        } else {
            0.0
        };
        let x = ((x.clamp(0.0, 1.0) - 0.5) * self.sharpness.max(1.0) + 0.5).clamp(0.0, 1.0);
        smooth(x)
    }

    /// 0 → 1 → 0: rises over `rise`, holds `hold`, falls over `fall`.
    pub fn envelope(&self, t: f32, start: f32, rise: f32, hold: f32, fall: f32) -> f32 {
        self.ramp(t, start, rise) * (1.0 - self.ramp(t, start + rise + hold, fall))
    }
}

pub(crate) fn smooth(x: f32) -> f32 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// A sine oscillation of `freq` Hz with phase `phase` (turns).
pub(crate) fn osc(t: f32, freq: f32, phase: f32) -> f32 {
    (2.0 * PI * (freq * t + phase)).sin()
}
