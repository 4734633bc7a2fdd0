//! Artist styles (the variety several camera operators would bring) and the
//! emotional response g(E) that every style shares.

use glam::Vec2;

use crate::rng::Rng;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StyleKind {
    /// Follows the actor with smooth springs; little drift.
    SteadyFollow,
    /// Follows with looser springs and a constant operator sway, even when calm.
    Handheld,
    /// Follows while dollying in over the shot.
    PushIn,
    /// Trucks along with the actor's travel, keeping height.
    LateralTrack,
    /// Follows while slowly orbiting the actor.
    OrbitDrift,
    /// Follows while craning up or down over the shot.
    Crane,
}

impl StyleKind {
    pub const ALL: [StyleKind; 6] =
        [StyleKind::SteadyFollow, StyleKind::Handheld, StyleKind::PushIn, StyleKind::LateralTrack, StyleKind::OrbitDrift, StyleKind::Crane];

    pub fn name(self) -> &'static str {
        match self {
            StyleKind::SteadyFollow => "steady",
            StyleKind::Handheld => "handheld",
            StyleKind::PushIn => "push-in",
            StyleKind::LateralTrack => "lateral-track",
            StyleKind::OrbitDrift => "orbit-drift",
            StyleKind::Crane => "crane",
        }
    }

    pub fn from_name(name: &str) -> Option<StyleKind> {
        StyleKind::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// A style with its randomised parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    pub kind: StyleKind,
    /// Position damping at E = 1 (seconds to 1 % residual).
    pub position_damping_s: f32,
    /// Damping of the aim point at E = 1.
    pub aim_damping_s: f32,
    /// How much of the actor's vertical travel the camera follows (0 = tilt only).
    pub crane_follow: f32,
    /// Lookahead along the actor's velocity, seconds.
    pub lookahead_s: f32,
    /// Sway amplitude at E = 1 (degrees), the handheld style's signature.
    pub base_sway_deg: f32,
    /// Push-in: fraction of the distance closed over the shot.
    pub push_in: f32,
    /// Orbit drift: degrees about the actor over the shot.
    pub orbit_deg: f32,
    /// Crane: metres up (+) or down (−) over the shot.
    pub crane_m: f32,
    /// Cinemachine's dead zone, as fractions of the frame (width, height): while the body
    /// centre is this close to its target the camera does not turn (it stops chasing gestures).
    pub dead_zone: Vec2,
    /// Cinemachine's soft zone (width, height): beyond the dead zone the camera turns back with
    /// a short lag; the body centre never leaves this zone (beyond it the turn is immediate).
    pub soft_zone: Vec2,
}

impl Style {
    pub fn new(kind: StyleKind) -> Style {
        Style {
            kind,
            position_damping_s: 0.8,
            aim_damping_s: 0.25,
            crane_follow: 0.4,
            lookahead_s: 0.15,
            base_sway_deg: if kind == StyleKind::Handheld { 0.35 } else { 0.0 },
            push_in: if kind == StyleKind::PushIn { 0.18 } else { 0.0 },
            orbit_deg: if kind == StyleKind::OrbitDrift { 20.0 } else { 0.0 },
            crane_m: if kind == StyleKind::Crane { 0.5 } else { 0.0 },
            // A hand-held operator lets the actor drift further before correcting.
            dead_zone: if kind == StyleKind::Handheld { Vec2::new(0.03, 0.08) } else { Vec2::new(0.03, 0.06) },
            soft_zone: if kind == StyleKind::Handheld { Vec2::new(0.6, 0.6) } else { Vec2::new(0.5, 0.5) },
        }
    }

    /// The style's parameters drawn around their defaults, as different artists would set them.
    pub fn random(kind: StyleKind, rng: &mut Rng) -> Style {
        let mut s = Style::new(kind);
        s.position_damping_s = rng.range(0.5, 1.3);
        s.aim_damping_s = rng.range(0.15, 0.35);
        s.crane_follow = rng.range(0.2, 0.6);
        s.lookahead_s = rng.range(0.05, 0.3);
        let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        match kind {
            StyleKind::Handheld => s.base_sway_deg = rng.range(0.2, 0.5),
            StyleKind::PushIn => s.push_in = rng.range(0.1, 0.25),
            StyleKind::OrbitDrift => s.orbit_deg = sign * rng.range(10.0, 30.0),
            StyleKind::Crane => s.crane_m = sign * rng.range(0.3, 0.8),
            StyleKind::SteadyFollow | StyleKind::LateralTrack => {}
        }
        s
    }
}

/// How a style's motion answers the emotion E (the paper's emotional styling).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EmotionResponse {
    /// Multiplies the damping times: tense is snappier.
    pub damping_scale: f32,
    /// g(E): how much of the actor's small motion the aim follows (1 at E = 1).
    pub movement_gain: f32,
    /// Slow drift amplitude in degrees (and ×0.02 m): grows with E over the whole range.
    pub drift_deg: f32,
    /// Shake amplitudes (degrees) of the sway, bob and tremble bands.
    pub sway_deg: f32,
    pub bob_deg: f32,
    pub tremble_deg: f32,
}

impl EmotionResponse {
    pub fn new(e: f32, style: &Style) -> Self {
        let tension = (e - 1.0).max(0.0);
        let trembling = (e - 1.5).max(0.0);
        // Every band grows with E over the whole range, so the trajectory's amplitude rises
        // strictly with E; tension (E > 1) adds handheld shake, and E > 1.5 a tremble.
        EmotionResponse {
            damping_scale: e.powf(-0.25).clamp(0.6, 1.5),
            movement_gain: e.sqrt().clamp(0.4, 1.8),
            drift_deg: 0.3 * e,
            sway_deg: style.base_sway_deg * e + 0.3 * e + 0.5 * tension,
            bob_deg: 0.1 * e + 0.3 * tension,
            tremble_deg: 0.03 * e + 0.1 * tension + 0.5 * trembling,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn response_grows_with_tension() {
        let s = Style::new(StyleKind::SteadyFollow);
        let calm = EmotionResponse::new(0.5, &s);
        let tense = EmotionResponse::new(2.0, &s);
        assert!(tense.damping_scale < calm.damping_scale);
        assert!(tense.movement_gain > calm.movement_gain);
        assert!(tense.drift_deg > calm.drift_deg);
        assert!(calm.bob_deg <= 0.05 && calm.tremble_deg <= 0.02, "barely any shake when relaxed");
        assert!(tense.tremble_deg > 0.0);
    }
}
