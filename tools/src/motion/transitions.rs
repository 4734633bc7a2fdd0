//! Changes of posture: sitting down on and rising from a chair, lying down
//! and getting up, kneeling, crouching and jumping. Each is a posture of a
//! progress value, so the reverse transition is the same curve run backwards.

use glam::Vec3;

use super::locomotion::place;
use super::rig::{Hand, Posture, SIDES, euler};
use super::stage::{Performance, Stage};
use super::steps::{FootTrack, RootPath, Swing, forward};
use super::style::smooth;
use cinecam::rng::Rng;

/// Progress 0 → 1 over `[start, start + dur]`.
fn progress(st: &Stage, t: f32, start: f32, dur: f32) -> f32 {
    st.style.ramp(t, start, dur)
}

fn window(x: f32, a: f32, b: f32) -> f32 {
    smooth((x - a) / (b - a))
}

/// Standing (p = 0) to seated on a chair (p = 1); feet stay planted.
fn chair(st: Stage, rng: &mut Rng, sitting_down: bool) -> Performance {
    let (tracks, path) = st.planted(rng.range(-0.05, 0.05) * st.body.scale);
    let start = rng.range(0.1, 0.5);
    let dur = rng.range(1.4, 2.0);
    let lean_max = rng.range(25.0, 40.0);
    let hands_on_knees = rng.unit() < 0.5;
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let k = st.pace(start + dur);
        let q = progress(&st, t, start * k, dur * k);
        let seated = if sitting_down { q } else { 1.0 - q };
        let b = &st.body;
        let fwd = forward(p.heading);
        let seat_y = b.ankle_height() + 0.41 * b.scale * 1.05 + 0.06 * b.scale;
        let back = window(seated, 0.0, 0.7) * 0.42 * b.scale;
        let down = window(seated, 0.25, 1.0);
        p.root -= fwd * back;
        p.root.y += (seat_y - p.root.y) * down;
        let lean = lean_max * (4.0 * seated * (1.0 - seated)).powf(0.7) * st.style.amplitude;
        p.pelvis[0] += lean * 0.5;
        p.spine[0] += lean * 0.5;
        p.head[0] -= lean * 0.3;
        if hands_on_knees {
            let knee = Hand::new(st.v(-0.06, -0.5, 0.35), Vec3::new(0.6, 0.0, -1.0));
            for s in 0..2 {
                p.hands[s] = p.hands[s].lerp(knee, window(seated, 0.2, 0.8));
            }
        }
        p
    })
}

pub(crate) fn sit_down(st: Stage, rng: &mut Rng) -> Performance {
    chair(st, rng, true)
}

pub(crate) fn rise_from_chair(st: Stage, rng: &mut Rng) -> Performance {
    chair(st, rng, false)
}

/// Standing (p = 0) through squatting and sitting on the floor to lying on the back (p = 1).
fn floor(st: Stage, rng: &mut Rng, lying_down: bool) -> Performance {
    let (tracks, path) = st.planted(0.0);
    let start = rng.range(0.1, 0.4);
    let dur = rng.range(2.2, 3.0);
    let splay = rng.range(-8.0, 8.0);
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let k = st.pace(start + dur);
        let q = progress(&st, t, start * k, dur * k);
        let x = if lying_down { q } else { 1.0 - q };
        let b = &st.body;
        let fwd = forward(p.heading);
        let squat = window(x, 0.0, 0.35);
        let sit = window(x, 0.3, 0.65);
        let lie = window(x, 0.66, 1.0);
        let stretch_legs = window(x, 0.6, 0.9);
        let a = st.style.amplitude;
        let ground_y = 0.13 * b.scale;
        p.root -= fwd * (0.12 * b.scale * squat + 0.5 * b.scale * sit);
        let squat_y = p.root.y - 0.4 * b.scale;
        p.root.y += (squat_y - p.root.y) * squat;
        p.root.y += (ground_y - p.root.y) * sit;
        p.spine[0] += 30.0 * a * squat * (1.0 - sit) + 12.0 * a * sit * (1.0 - lie);
        p.pelvis[0] += 10.0 * squat * (1.0 - sit) - 85.0 * lie;
        p.head[0] -= 10.0 * sit - 10.0 * lie;
        let r = b.arm_reach();
        let support = Hand::new(
            Vec3::new(0.12 * b.scale * a, -0.9 * r, -0.25 * r * a),
            Vec3::new(0.5, 0.0, -1.0),
        );
        let beside = Hand::new(
            Vec3::new(0.15 * b.scale, -0.9 * r, -0.05 * r),
            Vec3::new(1.0, 0.0, 0.0),
        );
        for s in 0..2 {
            p.hands[s] = p.hands[s]
                .lerp(support, window(x, 0.15, 0.45))
                .lerp(beside, lie);
        }
        for f in &mut p.feet {
            // Knees point up from the pelvis whether squatting, sitting or lying.
            f.pole = Vec3::new(0.0, 0.7, 1.0);
        }
        if stretch_legs > 0.0 {
            let rot = euler(p.heading, p.pelvis[0], p.pelvis[2]);
            for (s, sx) in SIDES {
                let hip = p.root + rot * Vec3::new(sx * 0.09 * b.scale, -0.06 * b.scale, 0.0);
                let out = hip
                    + rot
                        * (euler(sx * splay * a, 0.0, 0.0)
                            * Vec3::new(0.0, -0.97 * b.leg_reach(), 0.0));
                let out = Vec3::new(out.x, b.ankle_height(), out.z);
                p.feet[s].pos = p.feet[s].pos.lerp(out, stretch_legs);
                p.feet[s].relax = stretch_legs;
                p.feet[s].planted = false;
            }
        }
        p
    })
}

pub(crate) fn stand_to_lie(st: Stage, rng: &mut Rng) -> Performance {
    floor(st, rng, true)
}

pub(crate) fn lie_to_stand(st: Stage, rng: &mut Rng) -> Performance {
    floor(st, rng, false)
}

/// Ankle height of a foot pitched `deg` toes-down with the toes on the floor.
fn raised_ankle(st: &Stage, deg: f32) -> f32 {
    let r = deg.to_radians();
    let s = st.body.scale;
    0.02 * s + 0.06 * s * r.cos() + 0.13 * s * r.sin()
}

pub(crate) fn kneel(st: Stage, rng: &mut Rng) -> Performance {
    let back = rng.below(2);
    let start = rng.range(0.1, 0.5);
    let bow = rng.range(0.0, 25.0);
    let b = st.body.clone();
    let fwd = forward(st.heading);
    let center = st.origin;
    let mut tracks = st.walker(0).into_tracks();
    tracks[1 - back].start.pos += fwd * (0.22 * b.scale);
    let k = st.pace(start + 2.5);
    let (lift, land) = (start * k, (start + 0.6) * k);
    let toes = 50.0;
    let kneel_xz = center - fwd * (0.04 * b.scale);
    let to = place(
        &st,
        kneel_xz - fwd * (0.38 * b.scale),
        st.heading,
        back,
        toes,
        raised_ankle(&st, toes),
    );
    tracks[back].swings.push(Swing {
        lift,
        land,
        to,
        clearance: 0.06 * b.scale,
        via: Vec3::ZERO,
    });
    let path = RootPath::from_tracks(&[
        FootTrack {
            start: tracks[0].start,
            swings: Vec::new(),
        },
        FootTrack {
            start: tracks[1].start,
            swings: Vec::new(),
        },
    ]);
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let down = st.style.ramp(t, land - 0.2 * k, 1.0 * k);
        let knee_y = b.ankle_height() * 0.6 + 0.42 * b.scale + 0.06 * b.scale;
        let target = Vec3::new(kneel_xz.x, knee_y, kneel_xz.z);
        p.root = p.root.lerp(target, down);
        p.feet[back].pole = Vec3::new(0.0, -0.3, 1.0);
        p.head[0] += bow * down;
        p.spine[0] += 0.4 * bow * down;
        p
    })
}

pub(crate) fn crouch(st: Stage, rng: &mut Rng) -> Performance {
    let (tracks, path) = st.planted(rng.range(-0.08, 0.08) * st.body.scale);
    let start = rng.range(0.1, 0.5);
    let depth = rng.range(0.38, 0.46);
    let rise_again = rng.unit() < 0.5;
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let k = st.pace(start + 2.6);
        let fall = if rise_again { 0.9 * k } else { 1e3 };
        let w = st.style.envelope(t, start * k, 0.9 * k, 0.8 * k, fall);
        let b = &st.body;
        p.root.y -= depth * b.scale * w;
        p.root -= forward(p.heading) * (0.1 * b.scale * w);
        p.pelvis[0] += 20.0 * w;
        p.spine[0] += 15.0 * w;
        p.head[0] -= 20.0 * w;
        for (s, sx) in SIDES {
            p.feet[s].pole = Vec3::new(sx * 0.4 * w, 0.0, 1.0);
            let knee = Hand::new(st.v(-0.04, -0.45, 0.4), Vec3::new(0.8, 0.0, -1.0));
            p.hands[s] = p.hands[s].lerp(knee, w);
        }
        p
    })
}

pub(crate) fn jump(st: Stage, rng: &mut Rng) -> Performance {
    let b = st.body.clone();
    let start = rng.range(0.2, 0.6);
    let height = rng.range(0.15, 0.35) * b.scale * st.style.amplitude;
    let dist = rng.range(0.0, 0.6) * b.scale;
    let flight = (2.0 * height / 9.81).sqrt() * 2.0;
    let fwd = forward(st.heading);
    let mut tracks = st.walker(0).into_tracks();
    let k = st.pace(start + 2.0);
    let takeoff = (start + 0.45) * k;
    for tr in &mut tracks {
        let mut to = tr.start;
        to.pos += fwd * dist;
        tr.swings.push(Swing {
            lift: takeoff,
            land: takeoff + flight,
            to,
            clearance: height + 0.1 * b.scale,
            via: Vec3::ZERO,
        });
    }
    let path = RootPath::from_tracks(&[
        FootTrack {
            start: tracks[0].start,
            swings: Vec::new(),
        },
        FootTrack {
            start: tracks[1].start,
            swings: Vec::new(),
        },
    ]);
    Box::new(move |t| {
        let mut p: Posture = st.stand(t, &tracks, &path);
        let prep = st.style.envelope(t, start * k, 0.4 * k, 0.0, 0.15 * k);
        let land = st
            .style
            .envelope(t, takeoff + flight, 0.1 * k, 0.05 * k, 0.5 * k);
        let u = ((t - takeoff) / flight).clamp(0.0, 1.0);
        p.root.y += height * 4.0 * u * (1.0 - u) - 0.15 * b.scale * (prep + land);
        p.root += fwd * (dist * smooth(u));
        p.pelvis[0] += 15.0 * (prep + land);
        p.spine[0] += 10.0 * (prep + land);
        let r = b.arm_reach();
        let back = Hand::new(
            Vec3::new(0.1 * b.scale, -0.85 * r, -0.35 * r),
            Vec3::new(0.3, 0.0, -1.0),
        );
        let up = Hand::new(
            Vec3::new(0.1 * b.scale, 0.3 * r, 0.5 * r),
            Vec3::new(1.0, -1.0, 0.0),
        );
        for s in 0..2 {
            p.hands[s] = p.hands[s]
                .lerp(back, prep)
                .lerp(up, (4.0 * u * (1.0 - u)).min(1.0));
        }
        p
    })
}
