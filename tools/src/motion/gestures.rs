//! Upper-body acting on planted feet: conversation gestures, emotional
//! reactions and poses held with breathing. Hands are placed in the shoulder
//! frame (x outward, y up, z forward) and reached by IK.

use glam::Vec3;

use super::rig::{Hand, Posture};
use super::stage::{Performance, Stage};
use super::style::osc;
use cinecam::rng::Rng;

/// Plants the feet (random stagger) and runs `layer` over the standing posture.
fn in_place(
    st: Stage,
    rng: &mut Rng,
    layer: impl Fn(&Stage, f32, &mut Posture) + 'static,
) -> Performance {
    let stagger = rng.range(-0.12, 0.12) * st.body.scale;
    let (tracks, path) = st.planted(stagger);
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        layer(&st, t, &mut p);
        p
    })
}

fn side(rng: &mut Rng) -> usize {
    rng.below(2)
}

/// Blends hand `s` from its current goal to `goal` by `w`.
fn reach(p: &mut Posture, s: usize, goal: Hand, w: f32) {
    p.hands[s] = p.hands[s].lerp(goal, w);
}

pub(crate) fn idle(st: Stage, rng: &mut Rng) -> Performance {
    // An occasional weight shift on top of the idle layer.
    let shift_at = rng.range(0.5, 2.0);
    let shift = rng.range(-0.03, 0.03);
    in_place(st, rng, move |st, t, p| {
        let w = st.style.ramp(t, shift_at * st.pace(3.0), 1.0);
        p.root += super::steps::right(p.heading) * (shift * w * st.body.scale);
    })
}

pub(crate) fn talk(st: Stage, rng: &mut Rng) -> Performance {
    let both = rng.unit() < 0.5;
    let lead = side(rng);
    let base = [
        rng.range(-0.1, 0.0),
        rng.range(-0.35, -0.2),
        rng.range(0.22, 0.32),
    ];
    let freq = rng.range(0.9, 1.5);
    let phase = rng.unit();
    in_place(st, rng, move |st, t, p| {
        let (a, f) = (st.style.amplitude, freq * st.style.tempo);
        let on = st.style.ramp(t, 0.2, 0.6 * st.pace(1.0));
        for s in 0..2 {
            if s != lead && !both {
                continue;
            }
            let beat = osc(t, f, phase + s as f32 * 0.3);
            let pos = st.v(
                base[0] + 0.04 * a * osc(t, f * 0.6, phase),
                base[1] + 0.05 * a * beat,
                base[2],
            );
            let mut goal = Hand::new(pos, Vec3::new(0.6, -0.6, -0.5));
            goal.wrist = [15.0 * a * beat, 40.0];
            reach(p, s, goal, on);
        }
        p.head[0] += 4.0 * a * osc(t, f, phase) * on;
        p.head[1] += 8.0 * a * osc(t, f * 0.3, phase) * on;
    })
}

/// Repeated head motion (nod or shake) over a few cycles.
fn head_cycles(
    st: Stage,
    rng: &mut Rng,
    axis: usize,
    amp: (f32, f32),
    freq: (f32, f32),
) -> Performance {
    let size = rng.range(amp.0, amp.1);
    let freq = rng.range(freq.0, freq.1);
    let reps = 2.0 + rng.below(3) as f32;
    let start = rng.range(0.1, 0.6);
    in_place(st, rng, move |st, t, p| {
        let f = freq * st.style.tempo;
        let t0 = start * st.pace(2.0);
        let env = st.style.envelope(t, t0, 0.15, reps / f, 0.3);
        let wave = if axis == 0 {
            0.5 - 0.5 * osc(t - t0, f, 0.25)
        } else {
            osc(t - t0, f, 0.0)
        };
        p.head[axis] += size * st.style.amplitude * wave * env;
    })
}

pub(crate) fn agree(st: Stage, rng: &mut Rng) -> Performance {
    head_cycles(st, rng, 0, (10.0, 20.0), (1.5, 2.2))
}

pub(crate) fn refuse_shake(st: Stage, rng: &mut Rng) -> Performance {
    head_cycles(st, rng, 1, (18.0, 30.0), (1.6, 2.4))
}

pub(crate) fn refuse_wave_off(st: Stage, rng: &mut Rng) -> Performance {
    let s = side(rng);
    let start = rng.range(0.1, 0.5);
    let sweeps = 1.0 + rng.below(2) as f32;
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(2.5);
        let env = st
            .style
            .envelope(t, start * k, 0.35 * k, 1.0 * k * sweeps, 0.5 * k);
        let sweep = 0.5 + 0.5 * osc(t, 1.1 * st.style.tempo, 0.0);
        let a = st.style.amplitude;
        let mut goal = Hand::new(
            st.v(-0.05 + 0.3 * a * sweep, -0.12, 0.3),
            Vec3::new(0.8, -0.5, -0.3),
        );
        goal.wrist = [-20.0, 0.0];
        reach(p, s, goal, env);
        let away = if s == 0 { 1.0 } else { -1.0 };
        p.head[1] += 25.0 * a * away * env;
        p.spine[0] -= 5.0 * a * env;
    })
}

pub(crate) fn shrug(st: Stage, rng: &mut Rng) -> Performance {
    let start = rng.range(0.1, 0.8);
    let hold = rng.range(0.3, 0.8);
    let tilt = rng.range(-12.0, 12.0);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(2.5);
        let env = st.style.envelope(t, start * k, 0.4 * k, hold * k, 0.6 * k);
        let a = st.style.amplitude;
        for s in 0..2 {
            let mut goal = Hand::new(st.v(0.16, -0.36, 0.22 * a), Vec3::new(0.2, -1.0, -0.3));
            goal.wrist = [-10.0, 70.0];
            reach(p, s, goal, env);
            p.shrug[s] += 18.0 * a * env;
        }
        p.head[2] += tilt * a * env;
        p.head[0] -= 5.0 * env;
    })
}

pub(crate) fn point(st: Stage, rng: &mut Rng) -> Performance {
    let s = side(rng);
    let yaw = rng.range(-25.0f32, 50.0).to_radians();
    let pitch = rng.range(-25.0f32, 15.0).to_radians();
    let start = rng.range(0.1, 0.6);
    let hold = rng.range(0.6, 1.5);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.4 * k, hold * k, 0.6 * k);
        let dir = Vec3::new(
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            yaw.cos() * pitch.cos(),
        );
        reach(
            p,
            s,
            Hand::new(
                dir * (0.97 * st.body.arm_reach()),
                Vec3::new(0.4, -1.0, 0.0),
            ),
            env,
        );
        let sx = if s == 0 { -1.0 } else { 1.0 };
        p.head[1] += sx * yaw.to_degrees() * 0.7 * env;
        p.head[0] -= pitch.to_degrees() * 0.5 * env;
        p.spine[1] += sx * yaw.to_degrees() * 0.2 * env;
    })
}

pub(crate) fn wave(st: Stage, rng: &mut Rng) -> Performance {
    let s = side(rng);
    let start = rng.range(0.1, 0.5);
    let freq = rng.range(1.8, 2.8);
    let height = rng.range(0.12, 0.25);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.4 * k, 1.6 * k, 0.5 * k);
        let a = st.style.amplitude;
        let w = osc(t, freq * st.style.tempo, 0.0);
        let mut goal = Hand::new(
            st.v(0.26 + 0.08 * a * w, height, 0.12),
            Vec3::new(1.0, -1.0, 0.0),
        );
        goal.wrist = [0.0, 20.0 * a * w];
        reach(p, s, goal, env);
        p.head[2] += 4.0 * env;
    })
}

pub(crate) fn beckon(st: Stage, rng: &mut Rng) -> Performance {
    let s = side(rng);
    let start = rng.range(0.1, 0.5);
    let freq = rng.range(1.2, 2.0);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.4 * k, 1.5 * k, 0.5 * k);
        let a = st.style.amplitude;
        let pull = 0.5 + 0.5 * osc(t, freq * st.style.tempo, 0.0);
        let mut goal = Hand::new(
            st.v(0.05, -0.2, 0.4 - 0.12 * a * pull),
            Vec3::new(0.3, -1.0, 0.0),
        );
        goal.wrist = [-35.0 * a * pull, 70.0];
        reach(p, s, goal, env);
        p.head[0] -= 5.0 * env;
    })
}

pub(crate) fn curse(st: Stage, rng: &mut Rng) -> Performance {
    let s = side(rng);
    let start = rng.range(0.1, 0.4);
    let freq = rng.range(1.8, 2.6);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.3 * k, 1.8 * k, 0.5 * k);
        let a = st.style.amplitude;
        let jab = 0.5 + 0.5 * osc(t, freq * st.style.tempo, 0.0);
        reach(
            p,
            s,
            Hand::new(
                st.v(-0.04, -0.12, 0.28 + 0.14 * a * jab),
                Vec3::new(0.5, -1.0, 0.0),
            ),
            env,
        );
        reach(
            p,
            1 - s,
            Hand::new(st.v(0.06, -0.38, 0.14), Vec3::new(0.3, -0.3, -1.0)),
            env,
        );
        p.spine[0] += 10.0 * a * env;
        p.head[0] -= 8.0 * env;
        p.head[1] += 6.0 * a * osc(t, freq * 0.5 * st.style.tempo, 0.2) * env;
        p.shrug[0] += 8.0 * env;
        p.shrug[1] += 8.0 * env;
    })
}

pub(crate) fn fist_shake(st: Stage, rng: &mut Rng) -> Performance {
    let s = side(rng);
    let start = rng.range(0.1, 0.5);
    let freq = rng.range(3.0, 4.0);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(2.5);
        let env = st.style.envelope(t, start * k, 0.3 * k, 1.4 * k, 0.5 * k);
        let a = st.style.amplitude;
        let shake = osc(t, freq * st.style.tempo, 0.0);
        reach(
            p,
            s,
            Hand::new(
                st.v(0.1, 0.26 + 0.05 * a * shake, 0.22),
                Vec3::new(0.7, -1.0, 0.0),
            ),
            env,
        );
        p.head[0] -= 10.0 * env;
        p.spine[0] -= 4.0 * env;
    })
}

/// A pose reached, held with breathing, and maybe released before the end.
fn hold_pose(
    st: Stage,
    rng: &mut Rng,
    goals: [Hand; 2],
    extra: fn(&mut Posture, f32, f32),
) -> Performance {
    let start = rng.range(0.1, 0.6);
    let release = rng.unit() < 0.4;
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let fall = if release { 0.7 * k } else { 1e3 };
        let env = st.style.envelope(t, start * k, 0.7 * k, 1.2 * k, fall);
        for (s, goal) in goals.iter().enumerate() {
            let mut g = *goal;
            g.pos *= st.body.scale;
            reach(p, s, g, env);
        }
        extra(p, env, st.style.amplitude);
    })
}

pub(crate) fn cross_arms(st: Stage, rng: &mut Rng) -> Performance {
    let top = side(rng);
    let mut goals = [Hand::new(Vec3::new(-0.31, -0.27, 0.27), Vec3::new(0.6, -1.0, 0.3)); 2];
    goals[top].pos += Vec3::new(0.0, 0.03, 0.04);
    hold_pose(st, rng, goals, |p, env, a| p.spine[0] -= 3.0 * a * env)
}

pub(crate) fn hands_on_hips(st: Stage, rng: &mut Rng) -> Performance {
    let goals = [Hand::new(Vec3::new(0.0, -0.40, -0.01), Vec3::new(1.0, 0.0, -0.4)); 2];
    hold_pose(st, rng, goals, |p, env, a| {
        p.spine[0] -= 4.0 * a * env;
        p.head[0] -= 4.0 * env;
    })
}

pub(crate) fn clap(st: Stage, rng: &mut Rng) -> Performance {
    let start = rng.range(0.1, 0.5);
    let freq = rng.range(2.0, 3.0);
    let height = rng.range(-0.28, -0.1);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.4 * k, 1.8 * k, 0.5 * k);
        let open = 0.5 + 0.5 * osc(t, freq * st.style.tempo, 0.0);
        for s in 0..2 {
            let x = -0.15 + 0.12 * st.style.amplitude * open;
            let mut goal = Hand::new(st.v(x, height, 0.32), Vec3::new(0.6, -1.0, -0.2));
            goal.wrist = [0.0, 80.0];
            reach(p, s, goal, env);
        }
    })
}

pub(crate) fn bow(st: Stage, rng: &mut Rng) -> Performance {
    let depth = rng.range(20.0, 40.0);
    let start = rng.range(0.1, 0.5);
    let hold = rng.range(0.3, 0.9);
    let hand_on_belly = rng.unit() < 0.3;
    let s = side(rng);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.8 * k, hold * k, 0.9 * k);
        let d = depth * st.style.amplitude * env;
        p.pelvis[0] += d * 0.45;
        p.spine[0] += d * 0.55;
        p.head[0] += d * 0.3;
        p.root -= super::steps::forward(p.heading) * (0.12 * st.body.scale * d / 40.0);
        if hand_on_belly {
            reach(
                p,
                s,
                Hand::new(st.v(-0.12, -0.34, 0.2), Vec3::new(0.6, -0.6, -0.6)),
                env,
            );
        }
    })
}

pub(crate) fn salute(st: Stage, rng: &mut Rng) -> Performance {
    let s = if rng.unit() < 0.85 { 1 } else { 0 };
    let start = rng.range(0.1, 0.5);
    let hold = rng.range(0.6, 1.4);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(2.5);
        let env = st.style.envelope(t, start * k, 0.35 * k, hold * k, 0.5 * k);
        let mut goal = Hand::new(st.v(-0.1, 0.27, 0.15), Vec3::new(1.0, 0.0, -0.2));
        goal.wrist = [-10.0, -20.0];
        reach(p, s, goal, env);
        p.head[0] -= 3.0 * env;
        p.spine[0] -= 2.0 * env;
    })
}

pub(crate) fn look_around(st: Stage, rng: &mut Rng) -> Performance {
    let count = 2 + rng.below(3);
    let targets: Vec<(f32, f32)> = (0..count)
        .map(|_| (rng.range(-70.0, 70.0), rng.range(-15.0, 10.0)))
        .collect();
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(count as f32 * 1.0 + 0.5);
        let (mut yaw, mut pitch) = (0.0, 0.0);
        for (i, (y, pi)) in targets.iter().enumerate() {
            let w = st.style.ramp(t, (0.2 + i as f32) * k, 0.5 * k);
            yaw += (y * st.style.amplitude - yaw) * w;
            pitch += (pi - pitch) * w;
        }
        p.head[1] += yaw * 0.75;
        p.head[0] += pitch;
        p.spine[1] += yaw * 0.25;
    })
}

pub(crate) fn flinch(st: Stage, rng: &mut Rng) -> Performance {
    let start = rng.range(0.2, 0.8);
    let away = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(2.5);
        let env = st.style.envelope(t, start * k, 0.15 * k, 0.5 * k, 1.0 * k);
        let a = st.style.amplitude;
        reach(
            p,
            0,
            Hand::new(st.v(-0.1, 0.04, 0.26), Vec3::new(1.0, -1.0, 0.0)),
            env,
        );
        reach(
            p,
            1,
            Hand::new(st.v(-0.06, -0.06, 0.3), Vec3::new(1.0, -1.0, 0.0)),
            env,
        );
        p.spine[0] -= 8.0 * a * env;
        p.spine[1] += 12.0 * away * a * env;
        p.head[1] += 30.0 * away * a * env;
        p.head[0] += 12.0 * env;
        p.shrug[0] += 18.0 * env;
        p.shrug[1] += 18.0 * env;
        p.root.y -= 0.05 * st.body.scale * env;
    })
}

pub(crate) fn tremble(st: Stage, rng: &mut Rng) -> Performance {
    let freq = rng.range(6.0, 9.0);
    let close = rng.unit() < 0.6;
    in_place(st, rng, move |st, t, p| {
        let env = st.style.ramp(t, 0.1, 0.6 * st.pace(1.0));
        let a = st.style.amplitude * st.style.tempo;
        let f = freq;
        let shake = |ph: f32| 0.5 * osc(t, f, ph) + 0.5 * osc(t, f * 1.37, ph * 2.0);
        if close {
            for s in 0..2 {
                let pos = st.v(-0.12, -0.26 + 0.012 * a * shake(s as f32 * 0.3), 0.2);
                reach(p, s, Hand::new(pos, Vec3::new(0.4, -1.0, -0.3)), env);
            }
        } else {
            for s in 0..2 {
                p.hands[s].pos.z += 0.01 * a * shake(s as f32 * 0.4) * env;
            }
        }
        p.shrug[0] += (12.0 + 2.0 * a * shake(0.1)) * env;
        p.shrug[1] += (12.0 + 2.0 * a * shake(0.6)) * env;
        p.head[0] += (6.0 + 1.5 * a * shake(0.2)) * env;
        p.root += Vec3::new(0.003 * a * shake(0.7), -0.03 * st.body.scale, 0.0) * env;
        p.spine[0] += 6.0 * env;
    })
}

pub(crate) fn sob(st: Stage, rng: &mut Rng) -> Performance {
    let freq = rng.range(0.9, 1.5);
    let hands_to_face = rng.unit() < 0.7;
    in_place(st, rng, move |st, t, p| {
        let env = st.style.ramp(t, 0.2, 0.8 * st.pace(1.2));
        let a = st.style.amplitude;
        let heave = 0.5 + 0.5 * osc(t, freq * st.style.tempo, 0.0);
        if hands_to_face {
            for s in 0..2 {
                reach(
                    p,
                    s,
                    Hand::new(st.v(-0.13, 0.06, 0.3), Vec3::new(0.3, -1.0, 0.0)),
                    env,
                );
            }
        }
        p.head[0] += (25.0 + 5.0 * a * heave) * env;
        p.spine[0] += (12.0 + 3.0 * a * heave) * env;
        p.shrug[0] += (6.0 + 8.0 * a * heave) * env;
        p.shrug[1] += (6.0 + 8.0 * a * heave) * env;
    })
}

pub(crate) fn laugh(st: Stage, rng: &mut Rng) -> Performance {
    let freq = rng.range(3.5, 5.0);
    let s = side(rng);
    let start = rng.range(0.1, 0.5);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(2.5);
        let env = st.style.envelope(t, start * k, 0.3 * k, 1.6 * k, 0.6 * k);
        let a = st.style.amplitude;
        let bounce = osc(t, freq * st.style.tempo, 0.0);
        reach(
            p,
            s,
            Hand::new(st.v(-0.12, -0.38, 0.2), Vec3::new(0.6, -0.6, -0.6)),
            env,
        );
        p.head[0] -= (15.0 + 4.0 * a * bounce) * env;
        p.spine[0] -= (6.0 + 3.0 * a * bounce) * env;
        p.shrug[0] += 6.0 * a * bounce * env;
        p.shrug[1] += 6.0 * a * bounce * env;
    })
}

pub(crate) fn stretch(st: Stage, rng: &mut Rng) -> Performance {
    let start = rng.range(0.1, 0.5);
    let hold = rng.range(0.4, 1.0);
    let lean = rng.range(-8.0, 8.0);
    in_place(st, rng, move |st, t, p| {
        let k = st.pace(3.0);
        let env = st.style.envelope(t, start * k, 0.9 * k, hold * k, 0.9 * k);
        let r = st.body.arm_reach();
        for s in 0..2 {
            let goal = Hand::new(
                Vec3::new(0.06 * st.body.scale, 0.93 * r, 0.03 * st.body.scale),
                Vec3::new(1.0, 0.0, 0.0),
            );
            reach(p, s, goal, env);
            p.shrug[s] += 15.0 * env;
        }
        p.spine[0] -= 8.0 * st.style.amplitude * env;
        p.spine[2] += lean * env;
        p.head[0] -= 12.0 * env;
    })
}

pub(crate) fn punch(st: Stage, rng: &mut Rng) -> Performance {
    let count = 2 + rng.below(3);
    let first = side(rng);
    let start = rng.range(0.2, 0.6);
    let lead = rng.range(0.15, 0.25) * if first == 0 { 1.0 } else { -1.0 };
    let stagger = lead * st.body.scale;
    let (tracks, path) = st.planted(stagger);
    Box::new(move |t| {
        let mut p = st.stand(t, &tracks, &path);
        let k = st.pace(count as f32 * 0.5 + 1.0);
        let guard = st.style.ramp(t, 0.0, 0.4 * k);
        let guards = [
            Hand::new(st.v(-0.1, -0.12, 0.25), Vec3::new(0.5, -1.0, 0.0)),
            Hand::new(st.v(-0.12, -0.04, 0.22), Vec3::new(0.5, -1.0, 0.0)),
        ];
        let a = st.style.amplitude;
        for s in 0..2 {
            reach(&mut p, s, guards[(s + first) % 2], guard);
        }
        for i in 0..count {
            let s = (first + i) % 2;
            let env =
                st.style
                    .envelope(t, (start + i as f32 * 0.5) * k, 0.12 * k, 0.05 * k, 0.2 * k);
            let sx = if s == 0 { -1.0 } else { 1.0 };
            reach(
                &mut p,
                s,
                Hand::new(
                    Vec3::new(-0.12 * st.body.scale, 0.0, 0.97 * st.body.arm_reach()),
                    Vec3::new(0.8, -1.0, 0.0),
                ),
                env,
            );
            p.spine[1] -= sx * 18.0 * a * env;
        }
        p.spine[0] += 8.0 * guard;
        p.head[0] += 5.0 * guard;
        p
    })
}
