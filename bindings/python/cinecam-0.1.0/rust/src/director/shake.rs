//! Handheld shake and slow drift as sums of seeded sinusoids: smooth,
//! deterministic, and band-limited to the bands operators' hands produce
//! (0.1–0.5 Hz sway, 0.8–1.5 Hz bob, 3–4 Hz tremble).

use crate::rng::Rng;

const PARTIALS: usize = 3;

/// Band-limited noise on one axis: a few sinusoids with random frequencies in a band.
#[derive(Clone, Debug)]
pub struct BandNoise {
    partials: [(f32, f32, f32); PARTIALS],
}

impl BandNoise {
    pub fn new(rng: &mut Rng, lo_hz: f32, hi_hz: f32) -> Self {
        let partials = std::array::from_fn(|_| {
            let hz = rng.range(lo_hz, hi_hz);
            let phase = rng.range(0.0, std::f32::consts::TAU);
            let weight = rng.range(0.6, 1.0);
            (hz, phase, weight)
        });
        BandNoise { partials }
    }

    /// Unit-scale value at time `t` seconds (|value| ≤ 1).
    pub fn at(&self, t: f32) -> f32 {
        let total: f32 = self.partials.iter().map(|p| p.2).sum();
        self.partials.iter().map(|(hz, phase, w)| w * (std::f32::consts::TAU * hz * t + phase).sin()).sum::<f32>() / total
    }
}

/// The three shake bands on one axis.
#[derive(Clone, Debug)]
pub struct Shake {
    sway: BandNoise,
    bob: BandNoise,
    tremble: BandNoise,
}

impl Shake {
    pub fn new(rng: &mut Rng) -> Self {
        Shake { sway: BandNoise::new(rng, 0.1, 0.5), bob: BandNoise::new(rng, 0.8, 1.5), tremble: BandNoise::new(rng, 3.0, 4.0) }
    }

    /// Shake with per-band amplitudes.
    pub fn at(&self, t: f32, sway: f32, bob: f32, tremble: f32) -> f32 {
        sway * self.sway.at(t) + bob * self.bob.at(t) + tremble * self.tremble.at(t)
    }
}
