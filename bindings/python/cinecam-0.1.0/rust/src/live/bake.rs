//! Baking a trajectory to the fewest keyframes that still reproduce it: what
//! an engine's animation curve (Unity's `AnimationCurve`, one per channel,
//! cubic Hermite between keys with in/out slopes) stores. The trajectory is
//! sampled at the bake rate; a sample is dropped when the Hermite curves
//! through the kept keys reproduce it within the position and angle tolerances,
//! so the baked clip never strays further than that at any sample time.

use glam::{DQuat, EulerRot};

use super::spline::rotation_angle;
use super::trajectory::Trajectory;
use crate::error::{Error, Result};
use crate::placement::Placement;

/// Floats per baked key: time, the 6 placement values, and their 6 slopes per second.
pub const BAKED_KEY_FLOATS: usize = 13;

/// The most samples a bake takes: one hour (the 108,000-frame limit at 30 fps) at the
/// maximum rate of 1000 Hz. Longer bakes are refused before anything is allocated.
pub const MAX_BAKE_SAMPLES: usize = 3_600_001;

/// One keyframe: the camera at `time` and each channel's slope (units per second; degrees
/// per second for angles), Unity's `Keyframe(time, value, inTangent, outTangent)` with
/// inTangent = outTangent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BakedKey {
    pub time: f32,
    pub camera: Placement,
    pub slopes: [f32; 6],
}

impl BakedKey {
    /// `[time, x, y, z, yaw, pitch, roll, dx, dy, dz, dyaw, dpitch, droll]`.
    pub fn to_array(&self) -> [f32; BAKED_KEY_FLOATS] {
        let mut a = [0.0; BAKED_KEY_FLOATS];
        a[0] = self.time;
        a[1..7].copy_from_slice(&self.camera.to_array());
        a[7..].copy_from_slice(&self.slopes);
        a
    }
}

/// The trajectory sampled at the bake rate: times and channel values.
struct Samples {
    times: Vec<f64>,
    values: Vec<[f64; 6]>,
    slopes: Vec<[f64; 6]>,
}

impl Samples {
    fn new(trajectory: &Trajectory, rate_hz: f64) -> Result<Samples> {
        let duration = trajectory.duration();
        let steps = (duration * rate_hz + 1e-9).floor() as usize;
        let mut times: Vec<f64> = (0..=steps).map(|k| k as f64 / rate_hz).collect();
        if duration - times[steps] > 1e-9 {
            times.push(duration);
        }
        let values = times
            .iter()
            .map(|&t| trajectory.sample(t).map(|c| c.to_array().map(f64::from)))
            .collect::<Result<Vec<_>>>()?;
        // Centred differences over the neighbours (one-sided at the ends): the curve's slope there.
        let n = times.len();
        let slopes = (0..n)
            .map(|k| {
                let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
                if lo == hi {
                    return [0.0; 6];
                }
                std::array::from_fn(|c| (values[hi][c] - values[lo][c]) / (times[hi] - times[lo]))
            })
            .collect();
        Ok(Samples { times, values, slopes })
    }

    /// Channel values of the Hermite curves through keys `a` and `b` at time `t`.
    fn hermite(&self, a: usize, b: usize, t: f64) -> [f64; 6] {
        let h = self.times[b] - self.times[a];
        let s = (t - self.times[a]) / h;
        let (s2, s3) = (s * s, s * s * s);
        std::array::from_fn(|c| {
            self.values[a][c] * (2.0 * s3 - 3.0 * s2 + 1.0)
                + self.slopes[a][c] * h * (s3 - 2.0 * s2 + s)
                + self.values[b][c] * (-2.0 * s3 + 3.0 * s2)
                + self.slopes[b][c] * h * (s3 - s2)
        })
    }

    /// Whether keys `a` and `b` alone reproduce every sample between them.
    fn spans(&self, a: usize, b: usize, position_tol: f64, angle_tol_rad: f64) -> bool {
        (a + 1..b).all(|k| {
            let v = self.hermite(a, b, self.times[k]);
            let w = &self.values[k];
            let dp = ((v[0] - w[0]).powi(2) + (v[1] - w[1]).powi(2) + (v[2] - w[2]).powi(2)).sqrt();
            dp <= position_tol && rotation_angle(rotation(&v), rotation(w)) <= angle_tol_rad
        })
    }
}

fn rotation(v: &[f64; 6]) -> DQuat {
    DQuat::from_euler(EulerRot::YXZ, v[3].to_radians(), v[4].to_radians(), v[5].to_radians())
}

/// Keys for `trajectory` sampled at `rate_hz`, keeping only those the Hermite curves through
/// the others cannot reproduce within `position_tol_m` and `angle_tol_deg` (at every sample).
/// The first and last samples are always kept.
pub fn bake(trajectory: &Trajectory, rate_hz: f32, position_tol_m: f32, angle_tol_deg: f32) -> Result<Vec<BakedKey>> {
    if !(rate_hz.is_finite() && rate_hz > 0.0 && rate_hz <= 1000.0) {
        return Err(Error::invalid(format!("rate is {rate_hz} Hz; expected 0 < rate <= 1000")));
    }
    for (name, v) in [("position tolerance", position_tol_m), ("angle tolerance", angle_tol_deg)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::invalid(format!("{name} is {v}; expected a finite value >= 0")));
        }
    }
    let needed = trajectory.duration() * rate_hz as f64 + 1.0;
    if !(needed <= MAX_BAKE_SAMPLES as f64) {
        return Err(Error::invalid(format!(
            "baking {} s at {rate_hz} Hz takes {needed:.0} samples, more than the maximum of {MAX_BAKE_SAMPLES}; lower the rate or split the shot",
            trajectory.duration()
        )));
    }
    let samples = Samples::new(trajectory, rate_hz as f64)?;
    let (ptol, atol) = (position_tol_m as f64, (angle_tol_deg as f64).to_radians());
    let n = samples.times.len();
    let spans = |a: usize, b: usize| samples.spans(a, b, ptol, atol);
    let mut kept = vec![0];
    let mut a = 0;
    while a + 1 < n {
        // Gallop to the first span that fails, then bisect: every accepted span is checked in full.
        let (mut good, mut bad) = (a + 1, n);
        let mut step = 2;
        while a + step < n && spans(a, a + step) {
            good = a + step;
            step *= 2;
        }
        if a + step < n {
            bad = a + step;
        } else if good < n - 1 {
            if spans(a, n - 1) { good = n - 1 } else { bad = n - 1 }
        }
        while bad - good > 1 {
            let mid = (good + bad) / 2;
            if spans(a, mid) { good = mid } else { bad = mid }
        }
        kept.push(good);
        a = good;
    }
    let keys: Vec<BakedKey> = kept
        .into_iter()
        .map(|k| BakedKey {
            time: samples.times[k] as f32,
            camera: Placement::from_array(samples.values[k].map(|v| v as f32)),
            slopes: samples.slopes[k].map(|v| v as f32),
        })
        .collect();
    // Huge but finite cameras (an angle of 1e38 degrees) give slopes beyond f32: refuse them
    // rather than return keys that are not finite.
    if let Some(k) = keys.iter().position(|key| !key.to_array().iter().all(|v| v.is_finite())) {
        return Err(Error::new(
            crate::error::ErrorKind::NonFinite,
            format!("baked key {k} (t = {} s) is not finite: the trajectory's values are too large to bake", keys[k].time),
        ));
    }
    Ok(keys)
}
