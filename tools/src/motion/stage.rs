//! What every family shares: the actor's body, the emotion style, where it
//! stands, and the idle layer (breathing, sway) under every standing action.

use glam::Vec3;

use super::rig::{Body, Foot, Hand, Posture};
use super::steps::{FootTrack, RootPath, Walker, forward, right};
use super::style::{Style, osc};
use cinecam::rng::Rng;

/// A family's performance: the posture at time `t` seconds.
pub(crate) type Performance = Box<dyn Fn(f32) -> Posture>;

#[derive(Clone, Debug)]
pub(crate) struct Stage {
    pub body: Body,
    pub style: Style,
    /// Clip length in seconds.
    pub duration: f32,
    pub origin: Vec3,
    pub heading: f32,
    pub half_width: f32,
    /// How much the knees are softened (hips lowered), metres.
    pub soft: f32,
    /// Random phase of the idle layer, turns.
    pub phase: f32,
}

impl Stage {
    pub fn new(body: Body, style: Style, duration: f32, rng: &mut Rng) -> Stage {
        let s = body.scale;
        Stage {
            origin: Vec3::new(rng.range(-2.0, 2.0), 0.0, rng.range(-2.0, 2.0)),
            heading: rng.range(-180.0, 180.0),
            half_width: rng.range(0.09, 0.15) * s,
            soft: rng.range(0.005, 0.03) * s,
            phase: rng.unit(),
            body,
            style,
            duration,
        }
    }

    /// Scales a shoulder-frame vector given for a 1.75 m actor.
    pub fn v(&self, x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::new(x, y, z) * self.body.scale
    }

    pub fn walker(&self, lead: usize) -> Walker {
        Walker::new(
            self.origin,
            self.heading,
            self.half_width,
            self.body.ankle_height(),
            lead,
        )
    }

    /// A relaxed hanging arm, elbow pointing back.
    pub fn hang(&self) -> Hand {
        let r = self.body.arm_reach();
        Hand::new(
            Vec3::new(0.04 * self.body.scale, -0.95 * r, 0.04 * self.body.scale),
            Vec3::new(0.3, 0.0, -1.0),
        )
    }

    /// Standing posture on the given feet, with hips above the support and idle motion.
    pub fn stand(&self, t: f32, tracks: &[FootTrack; 2], path: &RootPath) -> Posture {
        let (ground, heading) = path.at(t);
        let knee = Vec3::new(0.0, 0.0, 1.0);
        let feet: [Foot; 2] = [tracks[0].foot(t, knee), tracks[1].foot(t, knee)];
        let root = ground + Vec3::Y * (self.body.standing_hips() - self.soft);
        let mut p = Posture {
            root,
            heading,
            pelvis: [0.0; 3],
            spine: [0.0; 3],
            head: [0.0; 3],
            shrug: [0.0; 2],
            hands: [self.hang(), self.hang()],
            feet,
        };
        self.idle(t, &mut p);
        p
    }

    /// Breathing, postural sway and small head motion, scaled by the style.
    pub fn idle(&self, t: f32, p: &mut Posture) {
        let (a, f) = (self.style.amplitude, self.style.tempo);
        let breath = osc(t, 0.25 * f, self.phase);
        p.spine[0] -= 1.5 * a * breath;
        p.shrug[0] += 1.5 * a * breath;
        p.shrug[1] += 1.5 * a * breath;
        p.root += right(p.heading) * (0.012 * a * osc(t, 0.2 * f, self.phase * 2.0));
        p.root += forward(p.heading) * (0.006 * a * osc(t, 0.17 * f, self.phase * 3.0));
        p.head[1] += 3.0 * a * osc(t, 0.13 * f, self.phase * 5.0);
        p.head[0] += 2.0 * a * osc(t, 0.21 * f, self.phase * 7.0);
    }

    /// Time factor for an action of `total` seconds: slower when relaxed,
    /// compressed when the clip is too short to hold it.
    pub fn pace(&self, total: f32) -> f32 {
        (1.0 / self.style.tempo).min(0.95 * self.duration / total.max(1e-3))
    }

    /// Feet planted where the actor stands, the left one `stagger` metres forward.
    pub fn planted(&self, stagger: f32) -> ([FootTrack; 2], RootPath) {
        let mut tracks = self.walker(0).into_tracks();
        tracks[0].start.pos += forward(self.heading) * (stagger * 0.5);
        tracks[1].start.pos -= forward(self.heading) * (stagger * 0.5);
        let path = RootPath::from_tracks(&tracks);
        (tracks, path)
    }
}
