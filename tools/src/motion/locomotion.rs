//! Actions that move the feet: walking (straight, curved, stop-start),
//! running, pacing, sneaking, turning, stepping back, dancing, kicking,
//! pushing and stumbling. Footprints come from the walker; arms swing against
//! the opposite leg.

use glam::Vec3;

use super::rig::{Hand, Posture, SIDES};
use super::stage::{Performance, Stage};
use super::steps::{FootTrack, Gait, Place, RootPath, Swing, Walker, forward, right};
use super::style::osc;
use cinecam::rng::Rng;

/// Upper-body style of a gait.
#[derive(Clone, Copy)]
struct Carriage {
    lean: f32,
    crouch: f32,
    swing: f32,
    /// Elbow bend: 0 hanging, 1 bent at 90° (running).
    bent: f32,
}

const WALKING: Carriage = Carriage {
    lean: 3.0,
    crouch: 0.0,
    swing: 0.45,
    bent: 0.2,
};

fn gait(st: &Stage, rng: &mut Rng, period: f32, swing_frac: f32, clearance: f32) -> Gait {
    let period = period * rng.range(0.9, 1.1) / st.style.tempo;
    Gait {
        period,
        swing: period * swing_frac,
        clearance: clearance * st.body.scale,
    }
}

fn step_len(st: &Stage, rng: &mut Rng, lo: f32, hi: f32) -> f32 {
    (rng.range(lo, hi) * st.style.tempo.sqrt()).min(0.85) * st.body.leg_reach()
}

/// Standing on the planned footprints, with arms swinging against the legs.
fn on_tracks(
    st: Stage,
    tracks: [FootTrack; 2],
    carriage: Carriage,
    layer: impl Fn(&Stage, f32, &mut Posture) + 'static,
) -> Performance {
    let path = RootPath::from_tracks(&tracks);
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let fwd = forward(p.heading);
        let a = st.style.amplitude;
        for (s, _) in SIDES {
            let other = (p.feet[1 - s].pos - p.root).dot(fwd);
            let r = st.body.arm_reach();
            let bent = carriage.bent;
            let hang = st.hang();
            let pos = Vec3::new(
                hang.pos.x,
                -r * (0.95 - 0.4 * bent),
                hang.pos.z + 0.3 * bent * r,
            ) + Vec3::Z * (other * carriage.swing * a);
            p.hands[s] = Hand::new(pos, Vec3::new(0.3, -bent, -1.0));
        }
        let twist = (p.feet[0].pos - p.feet[1].pos).dot(fwd);
        p.spine[1] += 12.0 * twist * a;
        p.spine[0] += carriage.lean;
        p.root.y -= carriage.crouch * st.body.scale;
        layer(&st, t, &mut p);
        p
    })
}

/// Keeps adding walking steps until the plan reaches `end` seconds.
fn walk_until(w: &mut Walker, end: f32, len: f32, turn: f32, g: Gait) {
    while w.end() < end {
        w.walk(1, len, turn, g);
    }
}

pub(crate) fn walk(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.55, 0.8, 0.09);
    let len = step_len(&st, rng, 0.6, 0.8);
    let mut w = st.walker(rng.below(2));
    w.pause(rng.range(0.0, 0.4));
    walk_until(&mut w, st.duration + g.period, len, 0.0, g);
    on_tracks(st, w.into_tracks(), WALKING, |_, _, _| {})
}

pub(crate) fn walk_curved(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.55, 0.8, 0.09);
    let len = step_len(&st, rng, 0.55, 0.75);
    let turn = rng.range(8.0, 20.0) * if rng.unit() < 0.5 { -1.0 } else { 1.0 };
    let mut w = st.walker(rng.below(2));
    walk_until(&mut w, st.duration + g.period, len, turn, g);
    on_tracks(st, w.into_tracks(), WALKING, move |_, _, p| {
        p.pelvis[2] += turn * 0.15
    })
}

pub(crate) fn walk_stop_start(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.55, 0.8, 0.09);
    let len = step_len(&st, rng, 0.55, 0.75);
    let mut w = st.walker(rng.below(2));
    let first = 2 + rng.below(3);
    w.walk(first, len, 0.0, g);
    w.close(g);
    w.pause(rng.range(0.4, 1.2) / st.style.tempo);
    walk_until(&mut w, st.duration + g.period, len, 0.0, g);
    on_tracks(st, w.into_tracks(), WALKING, |_, _, _| {})
}

pub(crate) fn run(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.34, 1.45, 0.22);
    let len = step_len(&st, rng, 0.8, 1.0);
    let mut w = st.walker(rng.below(2));
    walk_until(&mut w, st.duration + g.period, len, rng.range(-4.0, 4.0), g);
    let carriage = Carriage {
        lean: 10.0,
        crouch: 0.03,
        swing: 0.35,
        bent: 1.0,
    };
    on_tracks(st, w.into_tracks(), carriage, |_, _, _| {})
}

pub(crate) fn pace(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.6, 0.8, 0.08);
    let len = step_len(&st, rng, 0.5, 0.7);
    let legs = 2 + rng.below(3);
    let turn = if rng.unit() < 0.5 { 180.0 } else { -180.0 };
    let mut w = st.walker(rng.below(2));
    while w.end() < st.duration {
        w.walk(legs, len, 0.0, g);
        w.close(g);
        w.turn(turn, 3, g);
    }
    let hands_behind = rng.unit() < 0.4;
    on_tracks(st, w.into_tracks(), WALKING, move |st, _, p| {
        if hands_behind {
            for s in 0..2 {
                p.hands[s] = Hand::new(st.v(-0.12, -0.45, -0.16), Vec3::new(0.6, -0.3, -1.0));
            }
        }
        p.head[0] += 10.0;
    })
}

pub(crate) fn sneak(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.9, 0.65, 0.12);
    let len = step_len(&st, rng, 0.35, 0.5);
    let mut w = st.walker(rng.below(2));
    walk_until(&mut w, st.duration + g.period, len, rng.range(-6.0, 6.0), g);
    let carriage = Carriage {
        lean: 18.0,
        crouch: 0.14,
        swing: 0.2,
        bent: 0.6,
    };
    on_tracks(st, w.into_tracks(), carriage, |st, t, p| {
        p.head[1] += 20.0 * osc(t, 0.25 * st.style.tempo, 0.0)
    })
}

pub(crate) fn turn_around(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.5, 0.75, 0.06);
    let angle = rng.range(120.0, 200.0) * if rng.unit() < 0.5 { -1.0 } else { 1.0 };
    let mut w = st.walker(0);
    w.pause(rng.range(0.1, 0.6));
    w.turn(angle, 3 + rng.below(2), g);
    on_tracks(st, w.into_tracks(), WALKING, |_, _, _| {})
}

pub(crate) fn step_back(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.5, 0.8, 0.06);
    let len = -step_len(&st, rng, 0.3, 0.45);
    let mut w = st.walker(rng.below(2));
    let start = rng.range(0.2, 0.7);
    w.pause(start);
    w.walk(1 + rng.below(2), len, 0.0, g);
    w.close(g);
    on_tracks(st, w.into_tracks(), WALKING, move |st, t, p| {
        let env = st.style.ramp(t, start * 0.8, 0.3);
        for s in 0..2 {
            let guard = Hand::new(st.v(-0.06, -0.2, 0.3), Vec3::new(0.6, -1.0, 0.0));
            p.hands[s] = p.hands[s].lerp(guard, env * 0.7);
        }
        p.spine[0] -= 6.0 * env;
        p.head[0] -= 6.0 * env;
    })
}

pub(crate) fn dance_step(st: Stage, rng: &mut Rng) -> Performance {
    let beat = rng.range(0.4, 0.55);
    let g = gait(&st, rng, beat, 0.8, 0.07);
    let dist = rng.range(0.25, 0.4) * st.body.scale;
    let mut w = st.walker(0);
    let mut dir = if rng.unit() < 0.5 { 1.0 } else { -1.0 };
    while w.end() < st.duration {
        w.side(dir * dist, g);
        dir = -dir;
    }
    let bpm = 1.0 / g.period;
    on_tracks(st, w.into_tracks(), WALKING, move |st, t, p| {
        let a = st.style.amplitude;
        p.root.y -= 0.03 * st.body.scale * a * (0.5 + 0.5 * osc(t, bpm, 0.0));
        for s in 0..2 {
            let swing = osc(t, bpm * 0.5, s as f32 * 0.5);
            p.hands[s] = Hand::new(
                st.v(0.1, -0.3 + 0.08 * a * swing, 0.2),
                Vec3::new(0.6, -1.0, -0.3),
            );
        }
        p.head[2] += 6.0 * a * osc(t, bpm * 0.5, 0.0);
    })
}

pub(crate) fn kick(st: Stage, rng: &mut Rng) -> Performance {
    let s = rng.below(2);
    let start = rng.range(0.3, 0.8) * st.pace(2.0);
    let up = rng.range(0.25, 0.45) * st.body.scale * st.style.amplitude;
    let w = st.walker(s);
    let mut tracks = w.into_tracks();
    let fwd = forward(st.heading);
    let dur = 0.7 * st.pace(2.0);
    let home = tracks[s].start;
    tracks[s].swings.push(Swing {
        lift: start,
        land: start + dur,
        to: home,
        clearance: up,
        via: fwd * (0.45 * st.body.scale),
    });
    on_tracks(
        st,
        tracks,
        Carriage {
            swing: 0.0,
            ..WALKING
        },
        move |st, t, p| {
            let env = st.style.envelope(t, start - 0.3, 0.3, dur, 0.3);
            for h in 0..2 {
                let guard = Hand::new(st.v(-0.08, -0.12, 0.26), Vec3::new(0.5, -1.0, 0.0));
                p.hands[h] = p.hands[h].lerp(guard, env);
            }
            p.spine[0] -= 10.0 * env;
        },
    )
}

pub(crate) fn push(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.6, 0.8, 0.06);
    let mut w = st.walker(rng.below(2));
    let start = rng.range(0.2, 0.6);
    w.pause(start);
    w.walk(1, step_len(&st, rng, 0.35, 0.5), 0.0, g);
    let land = w.end();
    let height = rng.range(-0.15, 0.0);
    on_tracks(
        st,
        w.into_tracks(),
        Carriage {
            swing: 0.1,
            ..WALKING
        },
        move |st, t, p| {
            let k = st.pace(2.0);
            let load = st.style.envelope(t, start, (land - start) * 0.6, 10.0, 0.0);
            let thrust = st
                .style
                .envelope(t, land - 0.1 * k, 0.25 * k, 0.5 * k, 0.6 * k);
            let r = st.body.arm_reach();
            for s in 0..2 {
                let chest = Hand::new(st.v(-0.08, -0.2, 0.18), Vec3::new(0.6, -1.0, 0.0));
                let out = Hand::new(
                    Vec3::new(-0.08 * st.body.scale, height * st.body.scale, 0.92 * r),
                    Vec3::new(0.6, -1.0, 0.0),
                );
                let goal = chest.lerp(out, thrust);
                p.hands[s] = p.hands[s].lerp(goal, load);
            }
            p.spine[0] += 12.0 * thrust * st.style.amplitude;
        },
    )
}

pub(crate) fn stumble_and_fall(st: Stage, rng: &mut Rng) -> Performance {
    let g = gait(&st, rng, 0.55, 0.8, 0.09);
    let hurried = Gait {
        period: g.period * 0.55,
        swing: g.period * 0.45,
        clearance: g.clearance * 0.6,
    };
    let len = step_len(&st, rng, 0.5, 0.7);
    let mut w = st.walker(rng.below(2));
    w.walk(1 + rng.below(2), len, 0.0, g);
    w.walk(2, len * 0.7, rng.range(-10.0, 10.0), hurried);
    let fall_at = w.end();
    let tracks = w.into_tracks();
    let path = RootPath::from_tracks(&tracks);
    let fall_dur = rng.range(0.6, 0.9) / st.style.tempo.sqrt();
    let roll = rng.range(-15.0, 15.0);
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let w = st.style.ramp(t, fall_at - 0.1, fall_dur);
        if w <= 0.0 {
            return p;
        }
        let (ground, heading) = path.at(fall_at);
        let fwd = forward(heading);
        let lying =
            ground + fwd * (0.55 * st.body.standing_hips()) + Vec3::Y * (0.14 * st.body.scale);
        p.root = p.root.lerp(lying, w);
        p.pelvis[0] += 85.0 * w;
        p.pelvis[2] += roll * w;
        p.spine[0] += 10.0 * (w * (1.0 - w)) * 4.0;
        p.head[0] -= 30.0 * w;
        let r = st.body.arm_reach();
        for s in 0..2 {
            let brace = Hand::new(
                Vec3::new(0.12 * st.body.scale, -0.1 * r, 0.6 * r),
                Vec3::new(1.0, 0.0, -0.3),
            );
            p.hands[s] = p.hands[s].lerp(brace, w);
        }
        let rot = super::rig::euler(heading + p.pelvis[1], p.pelvis[0], p.pelvis[2]);
        for (s, sx) in SIDES {
            let hip =
                p.root + rot * Vec3::new(sx * 0.09 * st.body.scale, -0.06 * st.body.scale, 0.0);
            let mut flat = hip + rot * Vec3::new(0.0, -0.97 * st.body.leg_reach(), 0.0);
            flat.y = flat.y.max(st.body.ankle_height());
            p.feet[s].pos = p.feet[s].pos.lerp(flat, w);
            p.feet[s].relax = w;
            p.feet[s].planted = false;
            p.feet[s].pole = Vec3::new(0.0, 0.0, 1.0);
        }
        p
    })
}

/// A foot place beside `center` on side `s`, for actions that build tracks by hand.
pub(crate) fn place(
    st: &Stage,
    center: Vec3,
    heading: f32,
    s: usize,
    pitch: f32,
    ankle: f32,
) -> Place {
    let sx = SIDES[s].1;
    Place {
        pos: Vec3::new(center.x, ankle, center.z) + right(heading) * (sx * st.half_width),
        yaw: heading,
        pitch,
    }
}
