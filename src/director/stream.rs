//! The director as a causal, per-frame stepper: each call takes the actor's
//! pose for the next frame (at the director's fixed rate) and returns the
//! camera for it, so a game loop can run the director live. [`super::direct`]
//! is this stepper run over a whole clip.
//!
//! Everything the director does is causal (springs, the line tracker, noise as
//! a function of time) except the push-in, orbit and crane styles, whose move
//! is eased over the shot: the stepper takes the shot's expected length for
//! them, and eases over [`DEFAULT_RAMP_S`] when it is not known, then holds.

use glam::{Vec2, Vec3};

use super::framing::LineTracker;
use super::spring::{Spring3, omega_for_damping};
use super::style::{EmotionResponse, StyleKind};
use crate::limits::check_emotion;
use super::{DirectorSettings, Noises, TREND_OMEGA, VELOCITY_OMEGA, clear, unwrap_near};
use crate::composition;
use crate::shot_size;
use crate::error::{Error, ErrorKind, Result};
use crate::intrinsics::Intrinsics;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::projection::{Camera, aim};
use crate::skeleton::JOINT_COUNT;

/// How far inside the frame (share of its height) the director holds the crown and soles the
/// start camera shows.
const SIZE_HOLD_MARGIN: f32 = 0.01;

/// Length of the push-in/orbit/crane ease when the shot's length is not known (seconds).
pub const DEFAULT_RAMP_S: f32 = 5.0;

/// One frame of the director: the camera and whether the framing is moving between lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectedFrame {
    pub camera: Placement,
    pub in_transition: bool,
}

/// What the director knows once it has seen the first pose.
struct Tracking {
    /// The joints on frame from the start camera at the first frame; the aim's centre uses them.
    visible: [bool; JOINT_COUNT],
    b0: Vec3,
    offset0: Vec3,
    distance0: f32,
    right0: Vec3,
    previous_centre: Vec3,
    tracker: LineTracker,
    aim_spring: Spring3,
    velocity_spring: Spring3,
    trend_spring: Spring3,
    follow_spring: Spring3,
    position_spring: Spring3,
    yaw: f32,
    pitch: f32,
    /// The clearance kept from every joint: the setting, or less for a close start.
    min_distance: f32,
    /// Whether the start camera shows the crown and the soles: those it shows, the camera keeps
    /// on frame (the shot size holds through a run's bob).
    holds: [bool; 2],
}

/// The reference director, one frame at a time at `settings.fps`.
pub struct DirectorStream {
    start: Placement,
    intrinsics: Intrinsics,
    settings: DirectorSettings,
    /// Frames the push-in/orbit/crane ease spans (the shot's length in frames).
    ramp_frames: usize,
    noises: Noises,
    /// Screen-space shake is the same for every lens: degrees are scaled by the field of view.
    lens_scale: f32,
    frame: usize,
    tracking: Option<Tracking>,
}

impl DirectorStream {
    /// A director that starts from the (adjusted) camera `start`. `shot_frames` is the shot's
    /// expected length in frames, over which the push-in/orbit/crane styles ease their move;
    /// `None` eases over [`DEFAULT_RAMP_S`].
    pub fn new(start: &Placement, intrinsics: &Intrinsics, settings: &DirectorSettings, shot_frames: Option<usize>) -> Result<Self> {
        intrinsics.validate()?;
        settings.validate()?;
        Ok(DirectorStream {
            start: *start,
            intrinsics: *intrinsics,
            settings: *settings,
            ramp_frames: shot_frames.unwrap_or((DEFAULT_RAMP_S * settings.fps).round() as usize + 1),
            noises: Noises::new(settings.seed),
            lens_scale: intrinsics.horizontal_fov_deg() / 54.43,
            frame: 0,
            tracking: None,
        })
    }

    /// Takes the first pose: what the start camera sees fixes the tracked joints and the offsets.
    fn begin(&self, pose: &Pose) -> Result<Tracking> {
        let first = composition::evaluate(pose, &self.start, &self.intrinsics, &self.settings.composition);
        if first.body_centre.is_none() {
            return Err(Error::new(ErrorKind::NoJointOnFrame, "no joint of the actor is on frame from the start camera"));
        }
        // Aiming at this (smoothed) rather than correcting on the exact projected centre every
        // frame is what keeps a walk's bob out of the tilt.
        let b0 = composition::masked_body_centre_3d(pose, self.settings.composition.body_sigma_m, &first.visible);
        let offset0 = self.start.position - b0;
        let right0 = {
            let r = self.start.rotation() * Vec3::X;
            Vec3::new(r.x, 0.0, r.z).normalize_or_zero()
        };
        Ok(Tracking {
            visible: first.visible,
            b0,
            offset0,
            distance0: offset0.length(),
            right0,
            previous_centre: b0,
            tracker: LineTracker::new(&first, &self.intrinsics, self.settings.fps),
            aim_spring: Spring3::at(b0),
            velocity_spring: Spring3::at(Vec3::ZERO),
            trend_spring: Spring3::at(b0),
            follow_spring: Spring3::at(b0),
            position_spring: Spring3::at(self.start.position),
            yaw: self.start.yaw,
            pitch: self.start.pitch,
            holds: {
                let camera = Camera::new(&self.start, &self.intrinsics);
                [camera.project(shot_size::crown(pose)).on_frame, shot_size::soles(pose).iter().all(|p| camera.project(*p).on_frame)]
            },
            min_distance: pose.joints.iter().map(|j| 0.8 * (j.position - self.start.position).length()).fold(self.settings.min_distance_m, f32::min),
        })
    }

    /// The camera for the next frame, given the actor's pose at it and the emotion E.
    pub fn step(&mut self, pose: &Pose, emotion: f32) -> Result<DirectedFrame> {
        check_emotion(emotion, "emotion")?;
        let first = self.tracking.is_none();
        let mut s = match self.tracking.take() {
            Some(s) => s,
            None => self.begin(pose)?,
        };
        let frame = self.step_tracking(&mut s, pose, emotion, first);
        self.tracking = Some(s);
        self.frame += 1;
        Ok(frame)
    }

    /// Cinemachine's zones on the body centre. `seen` and `actual` are where the smoothed aim
    /// point and the body centre itself fall if the camera does not turn. Inside the dead zone
    /// the aim point stays where it is (the zone's edge is soft, d·tanh(x/d), so the camera
    /// never starts turning with a jolt); beyond it the aim spring's damping takes it back; the
    /// soft zone is a hard limit on the body centre itself, which the spring may not let lag
    /// past it. A tense operator (g(E) > 1) has a smaller dead zone. Returns the pixel to aim
    /// the aim point at.
    fn zoned(&self, target: Vec2, seen: Vec2, actual: Option<Vec2>, movement_gain: f32) -> Vec2 {
        let style = &self.settings.style;
        let size = Vec2::new(self.intrinsics.width_px as f32, self.intrinsics.height_px as f32);
        let dead = style.dead_zone * size * 0.5 / movement_gain.max(1.0);
        let soft = (style.soft_zone * size * 0.5).max(dead);
        let offset = seen - target;
        let pixel = target + Vec2::new(dead.x * (offset.x / dead.x).tanh(), dead.y * (offset.y / dead.y).tanh());
        let Some(actual) = actual else { return pixel };
        // Turning moves the body centre by about what it moves the aim point.
        let moved = actual + (pixel - seen) - target;
        pixel - (moved - moved.clamp(-soft, soft))
    }

    /// The smallest tilt (degrees, + looks down) that keeps the crown and the soles the start
    /// camera showed at least `SIZE_HOLD_MARGIN` of the frame height inside it; splits the
    /// difference when both are out.
    fn size_hold_tilt(&self, s: &Tracking, pose: &Pose, position: Vec3, roll: f32) -> f32 {
        // Only an upright actor's crown and soles are the frame's top and bottom.
        if !s.holds.iter().any(|h| *h) || composition::stance(pose, &self.settings.composition) != composition::Stance::Standing {
            return 0.0;
        }
        let camera = Camera::new(&Placement::new(position, s.yaw, s.pitch, roll), &self.intrinsics);
        let h = self.intrinsics.height_px as f32;
        let f = self.intrinsics.focal_length_px();
        let centre = 0.5 * h;
        let angle = |v: f32| ((v - centre) / f).atan();
        let (top, bottom) = (angle(SIZE_HOLD_MARGIN * h), angle((1.0 - SIZE_HOLD_MARGIN) * h));
        let (mut down, mut up) = (0.0f32, 0.0f32);
        let crown = camera.project(shot_size::crown(pose));
        if s.holds[0] && crown.depth > 0.0 {
            up = up.max(top - angle(crown.uv.y));
        }
        for sole in shot_size::soles(pose).map(|p| camera.project(p)) {
            if s.holds[1] && sole.depth > 0.0 {
                down = down.max(angle(sole.uv.y) - bottom);
            }
        }
        (down - up).to_degrees()
    }

    fn step_tracking(&self, s: &mut Tracking, pose: &Pose, emotion: f32, first: bool) -> DirectedFrame {
        let settings = &self.settings;
        let style = &settings.style;
        let noises = &self.noises;
        let lens_scale = self.lens_scale;
        let dt = 1.0 / settings.fps;
        let t = self.frame;
        let time = t as f32 * dt;
        let progress = if self.ramp_frames > 1 { (t as f32 / (self.ramp_frames - 1) as f32).min(1.0) } else { 0.0 };
        let ease = progress * progress * (3.0 - 2.0 * progress);
        let response = EmotionResponse::new(emotion, style);
        let centre = composition::masked_body_centre_3d(pose, settings.composition.body_sigma_m, &s.visible);
        let b0 = s.b0;
        // Emotion changes how snappily the camera body moves; the aim's smoothing stays put
        // so the tracked tilt/pan is the same shape at every E and the styling layers alone
        // decide how the amplitude grows.
        let aim_omega = omega_for_damping(style.aim_damping_s);
        let position_omega = omega_for_damping(style.position_damping_s * response.damping_scale);
        // A critically damped spring trails a target moving at v by 2v/ω: lead the aim by
        // exactly that, so smoothing costs no framing. (The style's anticipation moves the
        // camera body, not the aim, which must keep the centre on its line.) The first frame
        // holds everything at the start.
        let measured = (centre - s.previous_centre) / dt;
        if t == 1 {
            // The first velocity is taken as it is, and the camera body starts moving with the
            // actor's travel: a clip that begins mid-run does not leave the camera behind.
            let ground = Vec3::new(measured.x, 0.0, measured.z);
            s.velocity_spring = Spring3::at(measured);
            s.follow_spring.velocity = ground;
            s.position_spring.velocity = ground;
        }
        let velocity = if first { Vec3::ZERO } else { s.velocity_spring.update(measured, VELOCITY_OMEGA, dt) };
        s.previous_centre = centre;
        let tracked = if first { b0 } else { s.aim_spring.update(centre + velocity * (2.0 / aim_omega), aim_omega, dt) };
        // The movement gain g(E): how much of the actor's small motion (a walk's bob, a
        // gesture's sway) the aim follows, around a slower, equally lag-free trend.
        let trend = if first { b0 } else { s.trend_spring.update(centre + velocity * (2.0 / TREND_OMEGA), TREND_OMEGA, dt) };
        let aim_point = trend + (tracked - trend) * response.movement_gain;
        // The camera body's springs are led by their own lag (2v/ω each, as the aim is) along
        // the line to the actor only: one running towards or away from the camera stays at the
        // start distance, so the shot size holds; travel across the frame keeps its lag, which
        // is smoother and leaves room ahead. The vertical is never led (it would amplify a bob).
        let position_lag_s = 2.0 / position_omega;
        let line = {
            let d = centre - s.position_spring.position;
            Vec3::new(d.x, 0.0, d.z).normalize_or_zero()
        };
        let along_line = |v: Vec3| line * v.dot(line);
        let lead = centre + velocity * style.lookahead_s + along_line(velocity) * position_lag_s;
        let follow = if first { b0 } else { s.follow_spring.update(lead, position_omega, dt) };
        let follow_velocity = along_line(s.follow_spring.velocity);

        // Where the operator wants to stand: the start offset carried along with the actor.
        let travel = follow - b0;
        let mut desired = match style.kind {
            StyleKind::LateralTrack => b0 + s.right0 * travel.dot(s.right0) + s.offset0,
            _ => b0 + Vec3::new(travel.x, travel.y * style.crane_follow, travel.z) + s.offset0,
        };
        match style.kind {
            StyleKind::PushIn => desired = follow + (desired - follow) * (1.0 - style.push_in * ease),
            StyleKind::OrbitDrift => {
                let turned = glam::Quat::from_rotation_y((style.orbit_deg * ease).to_radians()) * (desired - follow);
                desired = follow + turned;
            }
            StyleKind::Crane => desired.y += style.crane_m * ease,
            StyleKind::LateralTrack => {
                // Dolly to keep the shot size while trucking.
                let d = desired - follow;
                desired = follow + d.normalize_or_zero() * s.distance0;
            }
            StyleKind::SteadyFollow | StyleKind::Handheld => {}
        }
        let drift = Vec3::new(noises.drift[0].at(time), 0.5 * noises.drift[1].at(time), noises.drift[2].at(time));
        desired += drift * (0.04 * response.drift_deg);
        let mut position = if first { self.start.position } else { s.position_spring.update(desired + follow_velocity * position_lag_s, position_omega, dt) };
        let shake_m = 0.004 * lens_scale;
        position += Vec3::new(
            noises.position[0].at(time, response.sway_deg, response.bob_deg, response.tremble_deg),
            noises.position[1].at(time, response.sway_deg, response.bob_deg, response.tremble_deg),
            noises.position[2].at(time, response.sway_deg, response.bob_deg, response.tremble_deg),
        ) * shake_m;
        let position = clear(position, pose, s.min_distance, settings);

        // Pan/tilt so the (smoothed) body centre sits on the target pixel, within the style's
        // dead and soft zones.
        let roll0 = self.start.roll;
        let right = (glam::Quat::from_rotation_y(s.yaw.to_radians()) * Vec3::X).normalize();
        let (target, transition) = s.tracker.update(pose, position, velocity, right, &settings.composition);
        let unturned = Camera::new(&Placement::new(position, s.yaw, s.pitch, roll0), &self.intrinsics);
        let (seen, actual) = (unturned.project(aim_point), unturned.project(centre));
        let pixel = if seen.depth > 0.0 { self.zoned(target, seen.uv, (actual.depth > 0.0).then_some(actual.uv), response.movement_gain) } else { target };
        if let Some((y, p)) = aim(aim_point - position, pixel, roll0, &self.intrinsics, s.pitch) {
            s.yaw = unwrap_near(y, s.yaw);
            s.pitch = p;
        }
        s.pitch += self.size_hold_tilt(s, pose, position, roll0);
        let shake = |axis: usize| noises.rotation[axis].at(time, response.sway_deg, response.bob_deg, response.tremble_deg) * lens_scale;
        let drift_yaw = noises.drift_yaw.at(time) * response.drift_deg * 0.3 * lens_scale;
        let camera = Placement::new(position, s.yaw + shake(0) + drift_yaw, (s.pitch + 0.8 * shake(1)).clamp(-89.0, 89.0), roll0 + 0.5 * shake(2));
        DirectedFrame { camera, in_transition: transition }
    }
}
