//! A fixed-rate camera model in a variable-frame-rate game loop. Each host
//! frame pushes the actor's pose and the frame's `dt`; the stream resamples the
//! poses to the model's rate (positions lerped, rotations slerped between the
//! two host frames around each model time), steps the model, and returns the
//! camera for the host's own time from the spline through the model's cameras
//! (see [`super::spline`], backward velocities).
//!
//! Latency: the camera returned at host time τ is the model's camera at
//! τ − 1/fps (one model step), the least a C1 spline needs, since it can only
//! draw the segment that ends at the newest model camera. The host's time is the
//! sum of its `dt`s since the first push, which is time 0.
//!
//! Bad frame times: a non-finite or negative `dt` is refused with an error and
//! changes nothing; `dt == 0` (a paused game) returns the last camera again; a
//! `dt` over [`MAX_GAP_S`] (a breakpoint, a long hitch) restarts the model from
//! the camera last returned, with this push's pose as the new shot's first frame,
//! so the camera never jumps across the room. If the actor has left that
//! camera's frame meanwhile, the camera stays where it is and turns to the
//! actor's torso, and the model starts from there.

use super::model::CameraModel;
use super::spline::{self, Key, Tangents};
use crate::error::{Error, ErrorKind, Result};
use crate::placement::Placement;
use crate::pose::Pose;
use crate::skeleton::Joint;

/// The longest host frame the stream interpolates across, seconds; longer gaps restart
/// the model. Above Unity's default `Time.maximumDeltaTime` (1/3 s), so a hitch in a Unity
/// game never restarts it, while a breakpoint or an unscaled pause does.
pub const MAX_GAP_S: f64 = 0.5;

/// Model cameras kept: the segment drawn and the keys its velocities look back to.
const KEPT: usize = 5;

/// The state of a running shot.
struct Running {
    /// Host seconds since the shot's first push.
    time: f64,
    /// The host pose at `time`.
    pose: Pose,
    /// Model frames stepped; frame n is at n / fps.
    steps: usize,
    /// The newest model cameras; `keys[0]` is frame `steps - keys.len()`.
    keys: Vec<Key>,
    /// The camera returned by the last push.
    last: Placement,
}

/// A [`CameraModel`] driven by host frames of any length.
pub struct LiveStream<M: CameraModel> {
    model: M,
    fps: f64,
    initial: Placement,
    /// Where the model starts from when the next push starts a shot.
    start_from: Placement,
    running: Option<Running>,
}

/// Pose `w` of the way from `a` to `b`: positions lerped, rotations slerped.
pub fn blend(a: &Pose, b: &Pose, w: f32) -> Pose {
    if w >= 1.0 {
        return *b;
    }
    if w <= 0.0 {
        return *a;
    }
    Pose {
        joints: std::array::from_fn(|j| {
            let (ja, jb) = (&a.joints[j], &b.joints[j]);
            Placement::from_position_rotation(ja.position.lerp(jb.position, w), ja.rotation().slerp(jb.rotation(), w))
        }),
    }
}

impl<M: CameraModel> LiveStream<M> {
    /// A stream whose first push starts `model` from the camera `start`.
    pub fn new(model: M, start: &Placement) -> Result<Self> {
        let fps = model.fps();
        if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
            return Err(Error::invalid(format!("the model's rate is {fps} fps; expected 0 < fps <= 1000")));
        }
        Placement::from_slice_checked(&start.to_array(), &|| "start camera".to_string())?;
        Ok(LiveStream { model, fps: fps as f64, initial: *start, start_from: *start, running: None })
    }

    /// Seconds between the host's time and the time of the camera returned for it.
    pub fn latency(&self) -> f64 {
        1.0 / self.fps
    }

    /// Forgets the running shot: the next push starts a new one from `camera`, or from the
    /// camera the stream was made with.
    pub fn reset(&mut self, camera: Option<&Placement>) -> Result<()> {
        let camera = camera.copied().unwrap_or(self.initial);
        Placement::from_slice_checked(&camera.to_array(), &|| "camera".to_string())?;
        self.start_from = camera;
        self.running = None;
        Ok(())
    }

    /// Takes the host frame's pose and the seconds since the previous push (ignored on the
    /// first), and returns the camera for this frame.
    pub fn push(&mut self, pose: &Pose, dt: f32) -> Result<Placement> {
        if !dt.is_finite() {
            return Err(Error::new(ErrorKind::NonFinite, format!("dt is {dt}; expected the frame's duration in seconds")));
        }
        if dt < 0.0 {
            return Err(Error::invalid(format!("dt is {dt}; time cannot run backwards (reset the stream for a cut)")));
        }
        let Some(running) = &self.running else { return self.begin(pose) };
        if dt == 0.0 {
            return Ok(running.last);
        }
        if dt as f64 > MAX_GAP_S {
            self.start_from = running.last;
            self.running = None;
            return match self.begin(pose) {
                Err(e) if e.kind == ErrorKind::NoJointOnFrame => {
                    // The actor left the frame during the gap: stay put and turn to it.
                    let aimed = Placement::looking_at(self.start_from.position, pose.position(Joint::Spine));
                    self.start_from = Placement { roll: self.start_from.roll, ..aimed };
                    self.begin(pose)
                }
                result => result,
            };
        }
        let result = self.advance(pose, dt as f64);
        if result.is_err() {
            // The model failed mid-frame: the next push starts again from the camera last shown.
            if let Some(r) = self.running.take() {
                self.start_from = r.last;
            }
        }
        result
    }

    /// A new shot: the model starts from `start_from` and this pose is its first frame.
    fn begin(&mut self, pose: &Pose) -> Result<Placement> {
        self.model.start(&self.start_from)?;
        let key = Key::new(&self.model.step(pose)?, None);
        let last = spline::at_key(&key);
        // The keys' storage is kept from shot to shot: a running stream never allocates.
        let mut keys = self.running.take().map(|r| r.keys).unwrap_or_else(|| Vec::with_capacity(KEPT));
        keys.clear();
        keys.push(key);
        self.running = Some(Running { time: 0.0, pose: *pose, steps: 1, keys, last });
        Ok(last)
    }

    fn advance(&mut self, pose: &Pose, dt: f64) -> Result<Placement> {
        let r = self.running.as_mut().expect("advance runs on a started shot");
        let end = r.time + dt;
        loop {
            let at = r.steps as f64 / self.fps;
            if at > end {
                break;
            }
            let camera = self.model.step(&blend(&r.pose, pose, ((at - r.time) / dt) as f32))?;
            let key = Key::new(&camera, r.keys.last());
            if r.keys.len() == KEPT {
                r.keys.remove(0);
            }
            r.keys.push(key);
            r.steps += 1;
        }
        r.time = end;
        r.pose = *pose;
        // As Trajectory::sample does over all the keys, on the ones kept.
        let newest = r.steps - 1;
        let base = r.steps - r.keys.len();
        let f = ((r.time - 1.0 / self.fps) * self.fps).clamp(0.0, newest as f64);
        r.last = if newest == 0 {
            spline::at_key(&r.keys[0])
        } else {
            let i = (f.floor() as usize).clamp(base.max(newest.saturating_sub(2)), newest - 1);
            spline::evaluate(&r.keys, i - base, f - i as f64, Tangents::Causal)
        };
        Ok(r.last)
    }
}
