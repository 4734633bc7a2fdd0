//! A camera trajectory as a function of time: what Timeline scrubbing, reverse
//! playback and baking need. Built once from cameras at a model rate (from
//! `direct`, a baseline or the generator) and immutable afterwards, so a sample
//! depends on `t` alone: the same `t` gives the same bits in any order.

use super::spline::{self, Key, Tangents};
use crate::error::{Error, Result, require_finite};
use crate::placement::Placement;
use crate::limits::MAX_FRAMES;

#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    fps: f64,
    keys: Vec<Key>,
    tangents: Tangents,
}

impl Trajectory {
    /// Cameras at `fps`, interpolated with centred (Catmull-Rom) velocities.
    pub fn new(cameras: &[Placement], fps: f32) -> Result<Self> {
        Self::with_tangents(cameras, fps, Tangents::CatmullRom)
    }

    /// Cameras at `fps`, interpolated exactly as a [`super::LiveStream`] interpolates its
    /// model's output (backward velocities): sampling this at a host's times minus the
    /// stream's latency gives what the stream would have returned for the same model cameras.
    pub fn causal(cameras: &[Placement], fps: f32) -> Result<Self> {
        Self::with_tangents(cameras, fps, Tangents::Causal)
    }

    fn with_tangents(cameras: &[Placement], fps: f32, tangents: Tangents) -> Result<Self> {
        if cameras.is_empty() || cameras.len() > MAX_FRAMES {
            return Err(Error::length(format!("cameras: expected 1..={MAX_FRAMES} cameras, got {}", cameras.len())));
        }
        if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
            return Err(Error::invalid(format!("fps is {fps}; expected 0 < fps <= 1000")));
        }
        let mut keys: Vec<Key> = Vec::with_capacity(cameras.len());
        for (t, c) in cameras.iter().enumerate() {
            for (axis, v) in c.to_array().into_iter().enumerate() {
                require_finite(v, || format!("cameras[{t}][{axis}]"))?;
            }
            let key = Key::new(c, keys.last());
            keys.push(key);
        }
        Ok(Trajectory { fps: fps as f64, keys, tangents })
    }

    /// Seconds from the first camera to the last.
    pub fn duration(&self) -> f64 {
        (self.keys.len() - 1) as f64 / self.fps
    }

    /// The camera at `t` seconds; held at the first and last cameras outside [0, duration].
    pub fn sample(&self, t: f64) -> Result<Placement> {
        if !t.is_finite() {
            return Err(Error::new(crate::ErrorKind::NonFinite, format!("t is {t}; expected a finite time in seconds")));
        }
        let last = self.keys.len() - 1;
        let f = (t * self.fps).clamp(0.0, last as f64);
        let i = (f.floor() as usize).min(last.saturating_sub(1));
        if last == 0 {
            return Ok(spline::at_key(&self.keys[0]));
        }
        Ok(spline::evaluate(&self.keys, i, f - i as f64, self.tangents))
    }
}
