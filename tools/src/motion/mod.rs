//! The procedural action library: seeded, parametric full-body motion in the
//! 21-joint skeleton at 30 fps for 42 action families, the pose bank drawn
//! from it, and the windowing that cuts clips into training windows.
//!
//! A family is a function of time to a [`rig::Posture`] (root, spine, head,
//! hand and foot goals); the rig solves it with two-bone IK and forward
//! kinematics, so bone lengths are exact, elbows and knees bend one way and a
//! planted foot stays exactly where it landed.

mod bank;
pub mod constraints;
mod family;
mod gestures;
mod locomotion;
mod rig;
mod stage;
mod steps;
mod style;
mod transitions;
mod window;

pub use bank::{BANK_SIZE, pose_bank, pose_bank_with_capture};
pub use family::ActionFamily;
pub use rig::Body;
pub use style::Style;
pub use window::{WINDOW_FRAMES, windows};

use cinecam::error::{Error, Result};
use cinecam::pose::Pose;
use cinecam::rng::Rng;
use stage::{Performance, Stage};

/// Frame rate of every generated clip.
pub const FPS: f32 = 30.0;
/// Longest clip `generate_clip` accepts (10 minutes), to bound memory.
pub const MAX_FRAMES: usize = 18_000;

/// What to generate: the family, the length, the emotion E (positive; 1 is
/// neutral, above 1 tense, below 1 relaxed) and the seed that draws everything
/// else (timing, amplitude, direction, place on the floor, body proportions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipParams {
    pub family: ActionFamily,
    pub frames: usize,
    pub emotion: f32,
    pub seed: u64,
}

impl ClipParams {
    /// A 5 s (150-frame) neutral clip.
    pub fn new(family: ActionFamily, seed: u64) -> Self {
        ClipParams {
            family,
            frames: WINDOW_FRAMES,
            emotion: 1.0,
            seed,
        }
    }
}

/// A generated clip: poses at [`FPS`], and per frame whether each foot
/// (left, right) is planted on the ground.
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    pub family: ActionFamily,
    pub fps: f32,
    pub emotion: f32,
    pub seed: u64,
    pub frames: Vec<Pose>,
    pub contacts: Vec<[bool; 2]>,
    /// The actor's bone offsets (its proportions).
    pub body: Body,
}


fn perform(family: ActionFamily, st: Stage, rng: &mut Rng) -> Performance {
    use ActionFamily::*;
    let f: fn(Stage, &mut Rng) -> Performance = match family {
        Idle => gestures::idle,
        Talk => gestures::talk,
        Agree => gestures::agree,
        RefuseShake => gestures::refuse_shake,
        RefuseWaveOff => gestures::refuse_wave_off,
        Shrug => gestures::shrug,
        Point => gestures::point,
        Wave => gestures::wave,
        Beckon => gestures::beckon,
        Curse => gestures::curse,
        FistShake => gestures::fist_shake,
        CrossArms => gestures::cross_arms,
        HandsOnHips => gestures::hands_on_hips,
        Clap => gestures::clap,
        Bow => gestures::bow,
        Salute => gestures::salute,
        LookAround => gestures::look_around,
        Flinch => gestures::flinch,
        Tremble => gestures::tremble,
        Sob => gestures::sob,
        Laugh => gestures::laugh,
        Stretch => gestures::stretch,
        Punch => gestures::punch,
        TurnAround => locomotion::turn_around,
        StepBack => locomotion::step_back,
        Walk => locomotion::walk,
        WalkCurved => locomotion::walk_curved,
        WalkStopStart => locomotion::walk_stop_start,
        Run => locomotion::run,
        Pace => locomotion::pace,
        Sneak => locomotion::sneak,
        DanceStep => locomotion::dance_step,
        Kick => locomotion::kick,
        Push => locomotion::push,
        StumbleFall => locomotion::stumble_and_fall,
        RiseFromChair => transitions::rise_from_chair,
        SitDown => transitions::sit_down,
        StandToLie => transitions::stand_to_lie,
        LieToStand => transitions::lie_to_stand,
        Kneel => transitions::kneel,
        Crouch => transitions::crouch,
        Jump => transitions::jump,
    };
    f(st, rng)
}

/// Generates one clip. Deterministic: the same parameters give the same clip.
pub fn generate_clip(params: &ClipParams) -> Result<Clip> {
    if params.frames == 0 || params.frames > MAX_FRAMES {
        return Err(Error::invalid(format!(
            "frames must be in 1..={MAX_FRAMES}, got {}",
            params.frames
        )));
    }
    // The actor's tension is any finite E > 0 here (the action library's test set reaches 3.3);
    // `cinecam motion` and `Scene::from_motion` hold a clip written as a scene to the range
    // every camera model accepts.
    if !(params.emotion.is_finite() && params.emotion > 0.0) {
        return Err(Error::invalid(format!("emotion must be finite and > 0, got {}", params.emotion)));
    }
    let mut rng = Rng::new(params.seed);
    let body = Body::random(&mut rng);
    let duration = params.frames as f32 / FPS;
    let st = Stage::new(
        body.clone(),
        Style::from_emotion(params.emotion),
        duration,
        &mut rng,
    );
    let performance = perform(params.family, st, &mut rng);
    let mut frames = Vec::with_capacity(params.frames);
    let mut contacts = Vec::with_capacity(params.frames);
    for i in 0..params.frames {
        let posture = performance(i as f32 / FPS);
        let (mut pos, rot) = rig::solve(&body, &posture);
        let planted = [posture.feet[0].planted, posture.feet[1].planted];
        if !planted[0] && !planted[1] {
            // Nothing holds the body up: keep every joint above the floor.
            let lowest = pos.iter().map(|p| p.y).fold(f32::INFINITY, f32::min);
            let lift = (constraints::JOINT_RADIUS * body.scale - lowest).max(0.0);
            pos.iter_mut().for_each(|p| p.y += lift);
        }
        frames.push(Pose::from_world(&pos, &rot));
        contacts.push(planted);
    }
    Ok(Clip {
        family: params.family,
        fps: FPS,
        emotion: params.emotion,
        seed: params.seed,
        frames,
        contacts,
        body,
    })
}
