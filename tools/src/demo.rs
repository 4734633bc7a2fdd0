//! The example scenes shipped in `examples/` (`cinecam examples` rewrites
//! them): short procedural takes with a deliberately rough initial camera, so
//! the adjustment has something to fix.

use glam::Vec3;

use cinecam::intrinsics::Intrinsics;
use cinecam::placement::Placement;
use cinecam::shot_size::ShotSize;
use cinecam::pose::Pose;
use cinecam::poses::{PoseKind, PoseParams, build_pose};
use cinecam::scene::Scene;
use cinecam::skeleton::Joint;

pub const DEMO_FRAMES: usize = 150;
pub const DEMO_FPS: f32 = 30.0;
pub const DEMO_NAMES: [&str; 4] = ["standing_talk", "sitting", "lying", "walking_past"];

fn wave(t: f32, hz: f32, phase: f32) -> f32 {
    (std::f32::consts::TAU * hz * t + phase).sin()
}

fn take(kind: PoseKind, animate: impl Fn(f32, &mut PoseParams)) -> Vec<Pose> {
    (0..DEMO_FRAMES)
        .map(|f| {
            let mut p = PoseParams::neutral(kind);
            animate(f as f32 / DEMO_FPS, &mut p);
            build_pose(&p)
        })
        .collect()
}

fn standing_talk() -> (Vec<Pose>, Placement, f32) {
    let frames = take(PoseKind::Standing, |t, p| {
        p.heading_deg = 20.0;
        p.arm_flex = [35.0 + 20.0 * wave(t, 0.7, 0.0), 10.0 + 8.0 * wave(t, 0.5, 1.0)];
        p.arm_raise = [15.0 + 10.0 * wave(t, 0.9, 0.5), 10.0];
        p.elbow_bend = [70.0 + 25.0 * wave(t, 1.1, 0.0), 20.0];
        p.head_yaw = 15.0 * wave(t, 0.3, 0.0);
        p.head_pitch = 6.0 * wave(t, 1.6, 0.0);
        p.spine_twist = 5.0 * wave(t, 0.35, 0.3);
    });
    let aim = frames[0].position(Joint::Chest) + Vec3::new(0.15, 0.1, 0.0);
    (frames, Placement::looking_at(Vec3::new(1.6, 1.55, 3.0), aim), 1.0)
}

fn sitting() -> (Vec<Pose>, Placement, f32) {
    let frames = take(PoseKind::Sitting, |t, p| {
        p.heading_deg = -30.0;
        p.head_pitch = 10.0 + 12.0 * wave(t, 0.8, 0.0).max(0.0);
        p.head_yaw = -10.0 + 8.0 * wave(t, 0.25, 0.0);
        p.arm_flex = [50.0, 45.0 + 15.0 * wave(t, 0.6, 0.0)];
        p.elbow_bend = [80.0, 60.0 + 30.0 * wave(t, 0.6, 0.5)];
        p.spine_lean = 10.0;
    });
    let aim = frames[0].position(Joint::Spine);
    (frames, Placement::looking_at(Vec3::new(-2.2, 1.3, 1.5), aim), 0.75)
}

fn lying() -> (Vec<Pose>, Placement, f32) {
    let frames = take(PoseKind::LyingBack, |t, p| {
        p.heading_deg = 90.0;
        p.spine_lean = 3.0 * wave(t, 0.25, 0.0);
        p.arm_raise = [10.0, 20.0 + 25.0 * wave(t, 0.4, 0.0).max(0.0)];
        p.head_yaw = 20.0 * wave(t, 0.2, 0.0);
    });
    let aim = frames[0].position(Joint::Hips);
    (frames, Placement::looking_at(Vec3::new(0.4, 2.2, 3.0), aim), 0.5)
}

fn walking_past() -> (Vec<Pose>, Placement, f32) {
    let speed = 1.2;
    let stride_hz = 0.9;
    let frames = take(PoseKind::Standing, |t, p| {
        p.heading_deg = 90.0;
        p.ground_position = [-3.0 + speed * t, 0.0];
        let s = wave(t, stride_hz, 0.0);
        p.leg_flex = [25.0 * s, -25.0 * s];
        p.knee_bend = [35.0 * (-s).max(0.0) + 5.0, 35.0 * s.max(0.0) + 5.0];
        p.arm_flex = [-20.0 * s, 20.0 * s];
        p.root_lift = -0.03 * wave(t, 2.0 * stride_hz, 0.0).abs();
        p.head_yaw = -15.0;
    });
    (frames, Placement::looking_at(Vec3::new(0.5, 1.6, 4.5), Vec3::new(-2.0, 1.2, 0.0)), 1.5)
}

pub fn demo_scene(name: &str) -> Option<Scene> {
    // Each take names the size a camera operator would give it; the rough camera stays
    // rough, and `cinecam shoot`/`adjust` frame the size before the thirds adjustment.
    let ((frames, camera, emotion), shot) = match name {
        "standing_talk" => (standing_talk(), ShotSize::MediumClose),
        "sitting" => (sitting(), ShotSize::Full),
        "lying" => (lying(), ShotSize::Full),
        "walking_past" => (walking_past(), ShotSize::Full),
        _ => return None,
    };
    Some(Scene {
        name: name.to_string(),
        fps: DEMO_FPS,
        intrinsics: Intrinsics::default(),
        emotion,
        camera,
        shot: Some(shot),
        actor_name: "procedural actor".to_string(),
        frames,
        other_actors: Vec::new(),
        segments: Vec::new(),
    })
}
