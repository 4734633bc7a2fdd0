//! Footstep planning: a walker lays footprints (walk, turn, side-step, close)
//! with swing timing, each foot's goal follows from its footprints, and the
//! hips follow the support between the feet. A foot is exactly still from its
//! landing to its next lift, which is what keeps planted feet from sliding.

use glam::Vec3;

use super::rig::{Foot, lerp};
use super::style::smooth;

/// Where a foot rests: ankle position (y = ankle height) and heading.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Place {
    pub pos: Vec3,
    pub yaw: f32,
    /// Toe-down pitch of a planted foot (heel raised when kneeling), degrees.
    pub pitch: f32,
}

/// One swing of a foot to a new place; `via` bulges the path (a kick).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Swing {
    pub lift: f32,
    pub land: f32,
    pub to: Place,
    pub clearance: f32,
    pub via: Vec3,
}

#[derive(Clone, Debug)]
pub(crate) struct FootTrack {
    pub start: Place,
    pub swings: Vec<Swing>,
}

impl FootTrack {
    fn planted(place: Place) -> (Vec3, f32, f32, bool) {
        (place.pos, place.yaw, place.pitch, true)
    }

    /// Ankle position, yaw, pitch and whether the foot is planted at time `t`.
    pub fn at(&self, t: f32) -> (Vec3, f32, f32, bool) {
        let mut cur = self.start;
        for s in &self.swings {
            if t < s.lift {
                return Self::planted(cur);
            }
            if t < s.land {
                let u = (t - s.lift) / (s.land - s.lift);
                let arc = (std::f32::consts::PI * u).sin();
                let pos = cur.pos.lerp(s.to.pos, smooth(u))
                    + Vec3::Y * (s.clearance * arc)
                    + s.via * (arc * arc);
                let yaw = lerp(cur.yaw, cur.yaw + wrap(s.to.yaw - cur.yaw), smooth(u));
                let pitch = lerp(cur.pitch, s.to.pitch, smooth(u)) + 25.0 * (1.0 - u) * arc;
                return (pos, yaw, pitch, false);
            }
            cur = s.to;
        }
        Self::planted(cur)
    }

    pub fn foot(&self, t: f32, pole: Vec3) -> Foot {
        let (pos, yaw, pitch, planted) = self.at(t);
        Foot {
            pos,
            yaw,
            pitch,
            planted,
            pole,
            relax: 0.0,
        }
    }
}

pub(crate) fn wrap(a: f32) -> f32 {
    (a + 180.0).rem_euclid(360.0) - 180.0
}

pub(crate) fn forward(yaw: f32) -> Vec3 {
    let r = yaw.to_radians();
    Vec3::new(r.sin(), 0.0, r.cos())
}

pub(crate) fn right(yaw: f32) -> Vec3 {
    let r = yaw.to_radians();
    Vec3::new(r.cos(), 0.0, -r.sin())
}

/// Step timing: `period` between landings, `swing` in the air per step.
/// `swing > period` gives a flight phase (running).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Gait {
    pub period: f32,
    pub swing: f32,
    pub clearance: f32,
}

/// Lays footprints from commands; the body frame is the centre between the feet.
pub(crate) struct Walker {
    pub center: Vec3,
    pub heading: f32,
    half_width: f32,
    ankle: f32,
    tracks: [FootTrack; 2],
    last_land: f32,
    /// Time from which a step from rest may start; `None` while in gait.
    rest_since: Option<f32>,
    next: usize,
}

impl Walker {
    pub fn new(center: Vec3, heading: f32, half_width: f32, ankle: f32, lead: usize) -> Walker {
        let mut w = Walker {
            center: Vec3::new(center.x, 0.0, center.z),
            heading,
            half_width,
            ankle,
            tracks: [
                FootTrack {
                    start: Place {
                        pos: Vec3::ZERO,
                        yaw: heading,
                        pitch: 0.0,
                    },
                    swings: Vec::new(),
                },
                FootTrack {
                    start: Place {
                        pos: Vec3::ZERO,
                        yaw: heading,
                        pitch: 0.0,
                    },
                    swings: Vec::new(),
                },
            ],
            last_land: 0.0,
            rest_since: Some(0.0),
            next: lead,
        };
        for s in 0..2 {
            w.tracks[s].start = w.place(s);
        }
        w
    }

    fn place(&self, side: usize) -> Place {
        let sx = if side == 0 { -1.0 } else { 1.0 };
        Place {
            pos: self.center + right(self.heading) * (sx * self.half_width) + Vec3::Y * self.ankle,
            yaw: self.heading,
            pitch: 0.0,
        }
    }

    /// Time after which nothing moves any more.
    pub fn end(&self) -> f32 {
        self.last_land
    }

    pub fn step_to(&mut self, side: usize, to: Place, gait: Gait, via: Vec3) {
        let own_last = self.tracks[side].swings.last().map_or(0.0, |s| s.land);
        let lift = match self.rest_since {
            Some(t) => t,
            None => self.last_land + gait.period - gait.swing,
        }
        .max(own_last + 0.05);
        let land = lift + gait.swing;
        self.tracks[side].swings.push(Swing {
            lift,
            land,
            to,
            clearance: gait.clearance,
            via,
        });
        self.last_land = self.last_land.max(land);
        self.rest_since = None;
        self.next = 1 - side;
    }

    fn step(&mut self, side: usize, gait: Gait) {
        let to = self.place(side);
        self.step_to(side, to, gait, Vec3::ZERO);
    }

    /// `n` steps of `len` metres (negative walks backwards), turning `turn` degrees per step.
    pub fn walk(&mut self, n: usize, len: f32, turn: f32, gait: Gait) {
        for _ in 0..n {
            self.heading += turn * 0.5;
            self.center += forward(self.heading) * len;
            self.heading += turn * 0.5;
            self.step(self.next, gait);
        }
    }

    /// Brings the trailing foot beside the leading one and comes to rest.
    pub fn close(&mut self, gait: Gait) {
        if self.rest_since.is_none() {
            self.step(self.next, gait);
            self.rest_since = Some(self.last_land);
        }
    }

    /// Turns on the spot in `steps` steps, leading with the foot on the turning side.
    pub fn turn(&mut self, degrees: f32, steps: usize, gait: Gait) {
        self.next = if degrees > 0.0 { 1 } else { 0 };
        for _ in 0..steps.max(1) {
            self.heading += degrees / steps.max(1) as f32;
            self.step(self.next, gait);
        }
        self.close(gait);
    }

    /// Steps sideways by `dist` (right +) and closes.
    pub fn side(&mut self, dist: f32, gait: Gait) {
        self.center += right(self.heading) * dist;
        self.step(if dist > 0.0 { 1 } else { 0 }, gait);
        self.close(gait);
    }

    pub fn pause(&mut self, secs: f32) {
        if let Some(t) = self.rest_since {
            self.rest_since = Some(t + secs);
        }
    }

    pub fn into_tracks(self) -> [FootTrack; 2] {
        self.tracks
    }
}

/// Hips trajectory on the ground plane, keyed where the support changes.
#[derive(Clone, Debug)]
pub(crate) struct RootPath {
    keys: Vec<(f32, Vec3, f32)>,
}

impl RootPath {
    pub fn from_tracks(tracks: &[FootTrack; 2]) -> RootPath {
        let mid = |a: Place, b: Place| {
            let p = (a.pos + b.pos) * 0.5;
            (Vec3::new(p.x, 0.0, p.z), a.yaw + wrap(b.yaw - a.yaw) * 0.5)
        };
        let mut events: Vec<(f32, bool, usize, Place)> = Vec::new();
        for (f, tr) in tracks.iter().enumerate() {
            for s in &tr.swings {
                events.push((s.lift, false, f, s.to));
                events.push((s.land, true, f, s.to));
            }
        }
        events.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)));
        let mut places = [tracks[0].start, tracks[1].start];
        let mut airborne = [false, false];
        let mut both_since = Some(0.0f32);
        let mut keys = Vec::new();
        for (t, landing, f, to) in events {
            let (p, y) = mid(places[0], places[1]);
            if landing {
                places[f] = to;
                airborne[f] = false;
                if airborne[1 - f] {
                    let (p, y) = mid(places[0], places[1]);
                    keys.push((t, p, y));
                } else {
                    both_since = Some(t);
                }
            } else {
                if let Some(s) = both_since.take() {
                    if t - s < 0.3 {
                        keys.push(((s + t) * 0.5, p, y));
                    } else {
                        keys.push((s, p, y));
                        keys.push((t, p, y));
                    }
                }
                airborne[f] = true;
            }
        }
        if let Some(s) = both_since {
            let (p, y) = mid(places[0], places[1]);
            keys.push((s, p, y));
        }
        // Unwrap the yaw so interpolation never spins the long way round.
        for k in 1..keys.len() {
            keys[k].2 = keys[k - 1].2 + wrap(keys[k].2 - keys[k - 1].2);
        }
        keys.dedup_by(|b, a| (b.0 - a.0).abs() < 1e-4);
        RootPath { keys }
    }

    /// Hips ground position and heading at `t` (cubic Hermite, still at rests).
    pub fn at(&self, t: f32) -> (Vec3, f32) {
        let k = &self.keys;
        if k.len() == 1 || t <= k[0].0 {
            return (k[0].1, k[0].2);
        }
        let last = k.len() - 1;
        if t >= k[last].0 {
            return (k[last].1, k[last].2);
        }
        let i = k.iter().position(|key| key.0 > t).unwrap_or(last) - 1;
        let tangent = |j: usize| -> (Vec3, f32) {
            if j == 0 || j == last {
                return (Vec3::ZERO, 0.0);
            }
            let (a, b) = (&k[j - 1], &k[j + 1]);
            let still = (k[j].1 - a.1).length() < 1e-4 || (k[j].1 - b.1).length() < 1e-4;
            if still {
                return (Vec3::ZERO, 0.0);
            }
            let dt = b.0 - a.0;
            ((b.1 - a.1) / dt, (b.2 - a.2) / dt)
        };
        let (t0, p0, y0) = k[i];
        let (t1, p1, y1) = k[i + 1];
        let dt = t1 - t0;
        let (m0, n0) = tangent(i);
        let (m1, n1) = tangent(i + 1);
        let u = (t - t0) / dt;
        let (u2, u3) = (u * u, u * u * u);
        let h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
        let h10 = u3 - 2.0 * u2 + u;
        let h01 = -2.0 * u3 + 3.0 * u2;
        let h11 = u3 - u2;
        let p = p0 * h00 + m0 * (h10 * dt) + p1 * h01 + m1 * (h11 * dt);
        let y = y0 * h00 + n0 * h10 * dt + y1 * h01 + n1 * h11 * dt;
        (p, y)
    }
}
