//! Frame-rate independence, measured: a simulated host plays a clip at its own
//! frame times and pushes each frame into a stream; the result is compared with
//! the same stream fed at the model's rate (the reference), sampled at the
//! host's times by the same spline, so any difference is what the host's frame
//! times did: how far the camera strays and how much jerk (jitter) they add.

use super::spline::{rotation_angle, rotation_of};
use super::stream::blend;
use super::trajectory::Trajectory;
use crate::error::{Error, Result};
use crate::placement::Placement;
use crate::pose::Pose;
use crate::rng::Rng;

/// How a host's frame times run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HostClock {
    Fixed(f32),
    /// Frames of 1/fps × (1 ± up to `jitter`), uniformly drawn from `seed`.
    Jittered { fps: f32, jitter: f32, seed: u64 },
    /// `from` fps until `at_s` seconds, then `to` fps (a game whose frame rate changes mid-shot).
    Switch { from: f32, to: f32, at_s: f32 },
}

impl HostClock {
    pub fn label(&self) -> String {
        match self {
            HostClock::Fixed(fps) => format!("{fps} fps"),
            HostClock::Jittered { fps, jitter, .. } => format!("{fps} fps ±{:.0} %", jitter * 100.0),
            HostClock::Switch { from, to, at_s } => format!("{from} → {to} fps at {at_s} s"),
        }
    }

    /// Frame durations covering `duration` seconds; the first is the first frame's own
    /// (a stream ignores it: its first push is time 0).
    pub fn frame_times(&self, duration: f64) -> Vec<f32> {
        let mut rng = Rng::new(match *self {
            HostClock::Jittered { seed, .. } => seed,
            _ => 0,
        });
        // The next frame's duration, for a frame that starts at `t` seconds.
        let mut next = |t: f64| match *self {
            HostClock::Fixed(fps) => 1.0 / fps,
            HostClock::Jittered { fps, jitter, .. } => (1.0 + jitter * rng.range(-1.0, 1.0)) / fps,
            HostClock::Switch { from, to, at_s } => 1.0 / if t < at_s as f64 { from } else { to },
        };
        let mut dts = vec![match *self {
            HostClock::Fixed(fps) | HostClock::Jittered { fps, .. } => 1.0 / fps,
            HostClock::Switch { from, .. } => 1.0 / from,
        }];
        let mut t = 0.0;
        loop {
            let dt = next(t);
            if t + dt as f64 > duration {
                return dts;
            }
            t += dt as f64;
            dts.push(dt);
        }
    }
}

/// The actor's pose at `t` seconds of a clip at `fps`: what a host's animation shows then
/// (positions lerped, rotations slerped between the clip's frames; held at the ends).
pub fn pose_at(frames: &[Pose], fps: f32, t: f64) -> Pose {
    let f = (t * fps as f64).clamp(0.0, (frames.len() - 1) as f64);
    let i = (f.floor() as usize).min(frames.len().saturating_sub(2));
    match frames.get(i + 1) {
        Some(next) => blend(&frames[i], next, (f - i as f64) as f32),
        None => frames[i],
    }
}

/// What a host saw: its frame times (seconds since its first frame) and the cameras it got.
#[derive(Clone, Debug, PartialEq)]
pub struct HostRun {
    pub times: Vec<f64>,
    pub cameras: Vec<Placement>,
}

/// Plays `frames` (at `fps`) with the frame durations `dts`, pushing each host frame's pose
/// and `dt` through `push` (a stream, through whichever API is under test).
pub fn run_host(frames: &[Pose], fps: f32, dts: &[f32], mut push: impl FnMut(&Pose, f32) -> Result<Placement>) -> Result<HostRun> {
    let mut run = HostRun { times: Vec::with_capacity(dts.len()), cameras: Vec::with_capacity(dts.len()) };
    let mut time = 0.0f64;
    for (k, &dt) in dts.iter().enumerate() {
        if k > 0 {
            time += dt as f64;
        }
        run.cameras.push(push(&pose_at(frames, fps, time), dt)?);
        run.times.push(time);
    }
    Ok(run)
}

/// RMS jerk of a sampled camera path: third divided differences (×6, so a cubic's exact
/// third derivative) of position (m/s³) and of yaw, pitch and roll (°/s³), as vector norms.
pub fn rms_jerk(times: &[f64], cameras: &[Placement]) -> (f64, f64) {
    let channels: Vec<[f64; 6]> = cameras.iter().map(|c| c.to_array().map(f64::from)).collect();
    let (mut position, mut angle, mut n) = (0.0, 0.0, 0usize);
    for k in 0..times.len().saturating_sub(3) {
        let t = &times[k..k + 4];
        let v = &channels[k..k + 4];
        let jerk = |c: usize| {
            let d1: Vec<f64> = (0..3).map(|i| (v[i + 1][c] - v[i][c]) / (t[i + 1] - t[i])).collect();
            let d2: Vec<f64> = (0..2).map(|i| (d1[i + 1] - d1[i]) / (t[i + 2] - t[i])).collect();
            6.0 * (d2[1] - d2[0]) / (t[3] - t[0])
        };
        position += (0..3).map(|c| jerk(c).powi(2)).sum::<f64>();
        angle += (3..6).map(|c| jerk(c).powi(2)).sum::<f64>();
        n += 1;
    }
    let n = n.max(1) as f64;
    ((position / n).sqrt(), (angle / n).sqrt())
}

/// How a host run compares with the reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameRateReport {
    /// Largest distance from the reference camera at the same host time, metres.
    pub max_position_m: f64,
    /// Largest rotation from the reference camera at the same host time, degrees.
    pub max_angle_deg: f64,
    /// RMS jerk of the host's cameras over that of the reference at the host's times.
    pub position_jerk_ratio: f64,
    pub angle_jerk_ratio: f64,
}

/// Compares `run` with `reference`, a run of the same stream at exactly the model's rate
/// `model_fps` (whose camera k is the model's camera k − 1, `latency` = 1/model_fps late):
/// the reference's model cameras are put on the stream's spline and sampled at the run's
/// times minus the latency. The reference must cover the run's last time.
pub fn compare(reference: &HostRun, run: &HostRun, model_fps: f32, latency: f64) -> Result<FrameRateReport> {
    if reference.cameras.len() < 2 {
        return Err(Error::length("the reference run needs at least two frames"));
    }
    let spline = Trajectory::causal(&reference.cameras[1..], model_fps)?;
    if run.times.last().is_some_and(|&t| t - latency > spline.duration()) {
        return Err(Error::invalid("the run outlasts the reference: make the reference the longer run"));
    }
    let expected = run.times.iter().map(|&t| spline.sample(t - latency)).collect::<Result<Vec<_>>>()?;
    let (mut max_position_m, mut max_angle_deg) = (0.0f64, 0.0f64);
    for (a, b) in run.cameras.iter().zip(&expected) {
        max_position_m = max_position_m.max((a.position.as_dvec3() - b.position.as_dvec3()).length());
        max_angle_deg = max_angle_deg.max(rotation_angle(rotation_of(a), rotation_of(b)).to_degrees());
    }
    let (pj, aj) = rms_jerk(&run.times, &run.cameras);
    let (pr, ar) = rms_jerk(&run.times, &expected);
    Ok(FrameRateReport { max_position_m, max_angle_deg, position_jerk_ratio: pj / pr, angle_jerk_ratio: aj / ar })
}

#[cfg(test)]
mod tests {
    use super::HostClock;

    #[test]
    fn a_switching_host_runs_each_rate_on_its_side_of_the_switch() {
        let dts = HostClock::Switch { from: 60.0, to: 144.0, at_s: 1.0 }.frame_times(2.0);
        let mut t = 0.0f64;
        for dt in &dts[1..] {
            let expected = if t < 1.0 { 1.0 / 60.0 } else { 1.0 / 144.0 };
            assert_eq!(*dt, expected, "at {t} s");
            t += *dt as f64;
        }
        assert!(t <= 2.0 && t > 2.0 - 1.0 / 144.0, "covers the duration: {t}");
        assert_eq!(HostClock::Switch { from: 60.0, to: 144.0, at_s: 1.0 }.label(), "60 → 144 fps at 1 s");
    }
}
