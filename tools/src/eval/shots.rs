//! `cinecam eval shots`: every camera method shoots real capture from the same rough
//! camera at several emotions, and each shot is measured for framing (thirds line, joints
//! on frame, lead room) and for movement quality (speed, jerk, shake, jumps). The
//! definitions are in docs/RESULTS.md, "Shot evaluation on real capture".
//!
//! The methods are the CLI's, through the same library calls: `cinecam shoot` (ψ + G),
//! `shoot --exact` (exact + G), `shoot --exact --director` / `direct` (director),
//! `shoot --director` (ψ + director), `direct --baseline burelli|yu`. Each starts from the
//! scene's rough camera, which for an imported clip is `cinecam import`'s full shot.

use std::path::Path;
use std::time::Instant;

use glam::Vec3;
use serde::Serialize;
use serde_json::{Value, json};

use cinecam::adjust::ExactAdjuster;
use crate::baselines::{YuSettings, burelli, yu};
use cinecam::bvh::{ImportOptions, import_bvh};
use cinecam::composition::{self, CompositionParams};
use cinecam::director::{DirectorSettings, Emotion, direct};
use cinecam::error::{Error, Result};
use crate::eval::director::strictly_increasing;
use crate::eval::paper::aesthetic_stats;
use cinecam::intrinsics::Intrinsics;
use cinecam::kernels::Isa;
use cinecam::live::frame_rate::rms_jerk;
use cinecam::nn::{Generator, Psi};
use cinecam::placement::Placement;
use cinecam::shot_size;
use cinecam::pose::Pose;
use cinecam::projection::Camera;
use cinecam::scene::Scene;
use cinecam::skeleton::Joint;

/// The emotions.
pub const DEFAULT_EMOTIONS: [f32; 4] = [0.5, 1.0, 2.0, 3.0];
/// Clips are cut to their first this many frames (10 s at 30 fps) by default.
pub const DEFAULT_MAX_FRAMES: usize = 300;
/// Frames of the centred moving average whose residual is the shake.
pub const SHAKE_WINDOW: usize = 15;
/// Clips shorter than this (two shake windows) are skipped.
pub const MIN_FRAMES: usize = 2 * SHAKE_WINDOW;
/// The actor "moves" on frames whose hips travel faster than this on the ground plane.
pub const MOVING_SPEED_M_S: f32 = 0.3;
/// The hips velocity is a centred difference over ±this many frames (a walk's sway averages out).
pub const VELOCITY_HALF_WINDOW: usize = 5;
/// The on-screen direction of travel is that of the hips' projection moved this far along it.
pub const LEAD_STEP_M: f32 = 0.5;
/// ... and frames where that moves the projection less than this share of the frame width
/// (travel along the view axis) have no on-screen direction and are not counted.
pub const LEAD_MIN_SCREEN_TRAVEL: f32 = 0.005;

// ---------------------------------------------------------------- methods

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Method {
    PsiG,
    ExactG,
    Director,
    PsiDirector,
    Burelli,
    Yu,
}

impl Method {
    pub const ALL: [Method; 6] = [Method::PsiG, Method::ExactG, Method::Director, Method::PsiDirector, Method::Burelli, Method::Yu];

    /// The name `--methods` takes and the JSON uses.
    pub fn key(self) -> &'static str {
        ["psi+g", "exact+g", "director", "psi+director", "burelli", "yu"][self as usize]
    }

    pub fn label(self) -> &'static str {
        ["ψ + G", "exact + G", "director", "ψ + director", "Burelli et al.", "Yu et al."][self as usize]
    }

    /// The CLI command that shoots the same trajectory.
    pub fn command(self) -> &'static str {
        [
            "cinecam shoot --generator",
            "cinecam shoot --exact --generator",
            "cinecam shoot --exact",
            "cinecam shoot",
            "cinecam direct --baseline burelli",
            "cinecam direct --baseline yu",
        ][self as usize]
    }

    /// The trajectory file's `source`, as `shoot` / `direct` write it.
    pub fn source(self) -> &'static str {
        ["psi+generator", "exact+generator", "exact+director", "psi+director", "burelli", "yu"][self as usize]
    }

    pub fn from_key(key: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.key() == key)
    }

    pub fn needs_psi(self) -> bool {
        matches!(self, Method::PsiG | Method::PsiDirector)
    }

    pub fn needs_g(self) -> bool {
        matches!(self, Method::PsiG | Method::ExactG)
    }

    pub fn depends_on_emotion(self) -> bool {
        !matches!(self, Method::Burelli | Method::Yu)
    }
}

/// The networks the methods need (loaded only when a chosen method uses them).
#[derive(Default)]
pub struct Models {
    pub psi: Option<Psi>,
    pub g: Option<Generator>,
}

impl Models {
    fn psi(&self) -> Result<&Psi> {
        self.psi.as_ref().ok_or_else(|| Error::invalid("this method needs ψ and none is loaded"))
    }
    fn g(&self) -> Result<&Generator> {
        self.g.as_ref().ok_or_else(|| Error::invalid("this method needs G and none is loaded"))
    }
}

/// One method's trajectory for a scene at the scene's emotion: `Scene::shoot` with the
/// adjuster and mover `cinecam shoot` / `cinecam direct` give it for that method.
pub fn shoot(method: Method, scene: &Scene, models: &Models, seed: u64) -> Result<Vec<Placement>> {
    let i = &scene.intrinsics;
    let exact = |pose: &Pose, rough: &Placement| ExactAdjuster::default().adjust(pose, rough, i).map(|a| a.placement);
    let psi = |pose: &Pose, rough: &Placement| Ok(models.psi()?.adjust(Isa::active(), pose, rough, i));
    let g = |m: &[Pose], e: f32, s: &Placement| models.g()?.generate(Isa::active(), m, &Emotion::Constant(e), s, seed);
    let settings = DirectorSettings { seed, fps: scene.fps, ..Default::default() };
    let director = |m: &[Pose], e: f32, s: &Placement| direct(m, &Emotion::Constant(e), s, i, &settings).map(|d| d.cameras);
    match method {
        Method::PsiG => scene.shoot(psi, g),
        Method::ExactG => scene.shoot(exact, g),
        Method::Director => scene.shoot(exact, director),
        Method::PsiDirector => scene.shoot(psi, director),
        Method::Burelli => scene.shoot(exact, |m, _, s| burelli(m, s, i)),
        Method::Yu => scene.shoot(exact, |m, _, s| yu(m, s, i, &YuSettings::default())),
    }
}

// ---------------------------------------------------------------- per-shot figures

/// The figures of one shot (definitions in docs/RESULTS.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ShotFigures {
    pub frames: usize,
    /// % of frames whose body centre is within 3 % of the frame width of its Algorithm 1 line.
    pub on_third_pct: f64,
    /// % of frames with all 21 joints on frame.
    pub all_joints_pct: f64,
    pub head_pct: f64,
    /// % of frames with no joint on frame.
    pub no_joint_pct: f64,
    /// Mean RoTSft (px; a frame with no joint on frame counts as the frame width).
    pub mean_rotsft_px: f64,
    /// Frames where the actor moves with an on-screen direction (the lead-room frames) ...
    pub moving_frames: usize,
    /// ... and those of them with more room ahead of the body centre than behind it.
    pub lead_room_frames: usize,
    pub lead_room_pct: Option<f64>,
    /// Mean camera speed, m/s.
    pub speed_m_s: f64,
    pub jerk_position_m_s3: f64,
    pub jerk_angle_deg_s3: f64,
    /// RMS residual after a centred 15-frame moving average, mm and degrees.
    pub shake_position_mm: f64,
    pub shake_angle_deg: f64,
    /// max over t of |ΔC_t| − |Δhips_t|, clamped at 0, metres.
    pub jump_beyond_hips_m: f64,
    /// % of frames that read as the shot size of the first frame (`shot_size::measure`).
    pub size_kept_pct: f64,
    /// % of frames whose bottom edge cuts at a joint line (ankle, knee, waist, elbow).
    pub joint_line_cut_pct: f64,
    /// Mean headroom (room above the crown, % of the frame height) over the frames it applies to.
    pub headroom_pct: Option<f64>,
}

/// Angles made continuous across ±180° (each the nearest `a + k·360°` to the one before).
pub fn unwrap_angles(cameras: &[Placement]) -> Vec<Placement> {
    let mut out = cameras.to_vec();
    for t in 1..out.len() {
        let (prev, cur) = (out[t - 1], &mut out[t]);
        for (p, c) in [(prev.yaw, &mut cur.yaw), (prev.pitch, &mut cur.pitch), (prev.roll, &mut cur.roll)] {
            *c += 360.0 * ((p - *c) / 360.0).round();
        }
    }
    out
}

/// RMS over the frames with a full window of the length of `x_t − mean(x_{t−h..t+h})`,
/// `h = window / 2` (a vector's residual is its Euclidean length).
pub fn shake_rms<const N: usize>(values: &[[f64; N]], window: usize) -> f64 {
    let h = window / 2;
    if values.len() < 2 * h + 1 {
        return 0.0;
    }
    let (mut sum, mut n) = (0.0, 0usize);
    for t in h..values.len() - h {
        // The mean of the differences to x_t, so a constant path has exactly no residual.
        let mut residual = [0.0; N];
        for v in &values[t - h..=t + h] {
            for ((r, x), c) in residual.iter_mut().zip(v).zip(&values[t]) {
                *r += (x - c) / (2 * h + 1) as f64;
            }
        }
        sum += residual.iter().map(|r| r * r).sum::<f64>();
        n += 1;
    }
    (sum / n as f64).sqrt()
}

/// Largest one-frame camera move beyond the actor's own hips move: max over t of
/// |C_t − C_{t−1}| − |H_t − H_{t−1}|, clamped at 0 (metres).
pub fn max_jump_beyond(cameras: &[Vec3], hips: &[Vec3]) -> f64 {
    (1..cameras.len().min(hips.len()))
        .map(|t| f64::from((cameras[t] - cameras[t - 1]).length()) - f64::from((hips[t] - hips[t - 1]).length()))
        .fold(0.0, f64::max)
}

/// Mean speed of a path sampled at `fps`, units per second.
pub fn mean_speed(points: &[Vec3], fps: f32) -> f64 {
    if points.len() < 2 {
        return 0.0;
    }
    let sum: f64 = points.windows(2).map(|w| f64::from((w[1] - w[0]).length())).sum();
    sum / (points.len() - 1) as f64 * f64::from(fps)
}

/// The hips' ground-plane velocity at each frame (m/s): a centred difference over
/// ±[`VELOCITY_HALF_WINDOW`] frames, shortened at the ends of the clip.
pub fn hips_ground_velocity(motion: &[Pose], fps: f32) -> Vec<Vec3> {
    let n = motion.len();
    (0..n)
        .map(|t| {
            let (a, b) = (t.saturating_sub(VELOCITY_HALF_WINDOW), (t + VELOCITY_HALF_WINDOW).min(n.saturating_sub(1)));
            if b <= a {
                return Vec3::ZERO;
            }
            let d = motion[b].position(Joint::Hips) - motion[a].position(Joint::Hips);
            Vec3::new(d.x, 0.0, d.z) * (fps / (b - a) as f32)
        })
        .collect()
}

/// Lead room on one frame: `None` when the actor is not moving (hips slower than
/// [`MOVING_SPEED_M_S`]), its hips are behind the camera, or its travel has no on-screen
/// direction; otherwise whether the body centre leaves more of the frame width ahead of it
/// (in the on-screen direction of travel) than behind it (false with no joint on frame).
pub fn lead_room(pose: &Pose, velocity: Vec3, camera: &Placement, intrinsics: &Intrinsics, body_centre_u: Option<f32>) -> Option<bool> {
    let speed = velocity.length();
    if speed <= MOVING_SPEED_M_S {
        return None;
    }
    let cam = Camera::new(camera, intrinsics);
    let hips = pose.position(Joint::Hips);
    let (a, b) = (cam.project(hips), cam.project(hips + velocity / speed * LEAD_STEP_M));
    if a.depth <= intrinsics.near_clip_m || b.depth <= intrinsics.near_clip_m {
        return None;
    }
    let width = intrinsics.width_px as f32;
    let du = b.uv.x - a.uv.x;
    if du.abs() < LEAD_MIN_SCREEN_TRAVEL * width {
        return None;
    }
    Some(body_centre_u.is_some_and(|u| if du > 0.0 { width - u > u } else { u > width - u }))
}

/// Every figure of one shot of `motion` (the focused actor, one pose per camera) at `fps`.
pub fn shot_figures(motion: &[Pose], cameras: &[Placement], intrinsics: &Intrinsics, fps: f32) -> ShotFigures {
    let n = cameras.len().min(motion.len());
    let (motion, cameras) = (&motion[..n], &cameras[..n]);
    let pct = |k: usize| 100.0 * k as f64 / n.max(1) as f64;
    // Thirds, all joints and RoTSft exactly as the paper evaluation's aesthetic study counts them.
    let framing = aesthetic_stats(motion, cameras, intrinsics);
    let params = CompositionParams::default();
    let velocity = hips_ground_velocity(motion, fps);
    let (mut head, mut none, mut moving, mut kept) = (0usize, 0usize, 0usize, 0usize);
    let (mut size_kept, mut cuts, mut headroom, mut headroom_frames) = (0usize, 0usize, 0.0f64, 0usize);
    let mut first_size = None;
    for ((pose, cam), v) in motion.iter().zip(cameras).zip(&velocity) {
        let c = composition::evaluate(pose, cam, intrinsics, &params);
        let shot = shot_size::measure_composed(pose, cam, intrinsics, &c);
        size_kept += usize::from(shot.size == *first_size.get_or_insert(shot.size));
        cuts += usize::from(shot.cut_at.is_some());
        if let Some(h) = shot.headroom {
            (headroom, headroom_frames) = (headroom + f64::from(h), headroom_frames + 1);
        }
        head += usize::from(c.visible[Joint::Head.index()]);
        none += usize::from(c.visible_count() == 0);
        if let Some(k) = lead_room(pose, *v, cam, intrinsics, c.body_centre.map(|b| b.x)) {
            moving += 1;
            kept += usize::from(k);
        }
    }
    let unwrapped = unwrap_angles(cameras);
    let times: Vec<f64> = (0..n).map(|t| t as f64 / f64::from(fps)).collect();
    let (jerk_position, jerk_angle) = rms_jerk(&times, &unwrapped);
    let positions: Vec<Vec3> = cameras.iter().map(|c| c.position).collect();
    let hips: Vec<Vec3> = motion.iter().map(|p| p.position(Joint::Hips)).collect();
    let position_mm: Vec<[f64; 3]> = positions.iter().map(|p| p.to_array().map(|x| 1000.0 * f64::from(x))).collect();
    let angles: Vec<[f64; 3]> = unwrapped.iter().map(|c| [c.yaw, c.pitch, c.roll].map(f64::from)).collect();
    ShotFigures {
        frames: n,
        on_third_pct: 100.0 * f64::from(framing.on_third),
        all_joints_pct: 100.0 * f64::from(framing.fully_on_frame),
        head_pct: pct(head),
        no_joint_pct: pct(none),
        mean_rotsft_px: f64::from(framing.mean_rotsft_px),
        moving_frames: moving,
        lead_room_frames: kept,
        lead_room_pct: (moving > 0).then(|| 100.0 * kept as f64 / moving as f64),
        speed_m_s: mean_speed(&positions, fps),
        jerk_position_m_s3: jerk_position,
        jerk_angle_deg_s3: jerk_angle,
        shake_position_mm: shake_rms(&position_mm, SHAKE_WINDOW),
        shake_angle_deg: shake_rms(&angles, SHAKE_WINDOW),
        jump_beyond_hips_m: max_jump_beyond(&positions, &hips),
        size_kept_pct: pct(size_kept),
        joint_line_cut_pct: pct(cuts),
        headroom_pct: (headroom_frames > 0).then(|| 100.0 * headroom / headroom_frames as f64),
    }
}

// ---------------------------------------------------------------- clips

/// What the report says of one clip.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ClipInfo {
    /// Path inside the folder it was found in, prefixed with that folder's name (`cmu/02/02_01.bvh`),
    /// or the file name for a file given directly.
    pub name: String,
    pub path: String,
    /// Frames shot (after any cut).
    pub frames: usize,
    /// Frames the import gave, before the cut to `max_frames`.
    pub imported_frames: usize,
    pub fps: f32,
    pub map: String,
}

#[derive(Clone, Debug)]
pub struct Clip {
    pub info: ClipInfo,
    /// The scene `cinecam import` writes for the clip (its rough full-shot camera included), cut.
    pub scene: Scene,
}

/// Imports a BVH file as `cinecam import` does (`import_bvh`, the floor moved to y = 0,
/// `Scene::from_motion`'s rough full-shot camera of frame 0) and keeps its first
/// `max_frames` frames. Clips shorter than [`MIN_FRAMES`] are refused.
pub fn import_clip(name: &str, path: &Path, bytes: &[u8], options: &ImportOptions, max_frames: usize) -> Result<Clip> {
    let clip = import_bvh(bytes, options)?;
    let mut frames = clip.grounded_frames();
    let imported = frames.len();
    if imported < MIN_FRAMES {
        return Err(Error::length(format!("{imported} frames after import; the shot figures need at least {MIN_FRAMES}")));
    }
    frames.truncate(max_frames.max(MIN_FRAMES));
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let scene = Scene::from_motion(&stem, frames, clip.fps, 1.0)?;
    let info = ClipInfo { name: name.into(), path: path.display().to_string(), frames: scene.frames.len(), imported_frames: imported, fps: clip.fps, map: clip.map_name };
    Ok(Clip { info, scene })
}

/// The name `cinecam dataset g` gives a clip found at `relative` inside the source folder
/// `folder` (`cmu` + `02/02_01.bvh` → `cmu/02/02_01.bvh`): the key of its train/val/test split.
pub fn dataset_clip_name(folder: &Path, relative: &Path) -> String {
    let top = folder.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    format!("{top}/{}", relative.to_string_lossy().replace('\\', "/"))
}

/// Whether the G set keeps a clip of this name out of training (its split is val or test).
pub fn held_out_of_training(dataset_name: &str) -> bool {
    !crate::dataset::split::clip_split(dataset_name).is_training()
}

// ---------------------------------------------------------------- running

#[derive(Clone, Debug, PartialEq)]
pub struct ShotsConfig {
    pub emotions: Vec<f32>,
    pub methods: Vec<Method>,
    pub seed: u64,
}

impl Default for ShotsConfig {
    fn default() -> Self {
        ShotsConfig { emotions: DEFAULT_EMOTIONS.to_vec(), methods: Method::ALL.to_vec(), seed: 0 }
    }
}

/// One shot: a clip shot by a method at an emotion, measured (or the error that stopped it).
#[derive(Clone, Debug, PartialEq)]
pub struct ShotRecord {
    pub clip: usize,
    pub method: Method,
    pub emotion: f32,
    pub figures: std::result::Result<ShotFigures, String>,
    pub millis: f64,
}

/// Shoots every clip with every method at every emotion and measures each shot; `each`
/// sees every trajectory (to write it, to count progress). A method's error on a clip
/// is recorded in its shot; an error from `each` stops the run.
pub fn run(clips: &[Clip], cfg: &ShotsConfig, models: &Models, mut each: impl FnMut(&Clip, Method, f32, Option<&[Placement]>) -> Result<()>) -> Result<Vec<ShotRecord>> {
    let mut records = Vec::with_capacity(clips.len() * cfg.methods.len() * cfg.emotions.len());
    for (k, clip) in clips.iter().enumerate() {
        let mut scene = clip.scene.clone();
        for &method in &cfg.methods {
            for &e in &cfg.emotions {
                scene.emotion = e;
                let clock = Instant::now();
                let shot = shoot(method, &scene, models, cfg.seed);
                let millis = clock.elapsed().as_secs_f64() * 1e3;
                let figures = match &shot {
                    Ok(cams) => Ok(shot_figures(&scene.frames, cams, &scene.intrinsics, scene.fps)),
                    Err(err) => Err(err.to_string()),
                };
                each(clip, method, e, shot.as_deref().ok())?;
                records.push(ShotRecord { clip: k, method, emotion: e, figures, millis });
            }
        }
    }
    Ok(records)
}

// ---------------------------------------------------------------- aggregation

/// Figures of a set of shots: frame shares pooled over their frames, the rest averaged
/// over shots (the jump also as its worst shot).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Aggregate {
    pub shots: usize,
    pub frames: usize,
    pub on_third_pct: f64,
    pub all_joints_pct: f64,
    pub head_pct: f64,
    pub no_joint_pct: f64,
    pub mean_rotsft_px: f64,
    pub moving_frames: usize,
    pub lead_room_pct: Option<f64>,
    pub speed_m_s: f64,
    pub jerk_position_m_s3: f64,
    pub jerk_angle_deg_s3: f64,
    pub shake_position_mm: f64,
    pub shake_angle_deg: f64,
    pub jump_beyond_hips_m: f64,
    pub jump_beyond_hips_worst_m: f64,
    pub size_kept_pct: f64,
    pub joint_line_cut_pct: f64,
    pub headroom_pct: Option<f64>,
}

pub fn aggregate<'a>(shots: impl IntoIterator<Item = &'a ShotFigures>) -> Aggregate {
    let mut a = Aggregate::default();
    let mut kept = 0usize;
    let (mut headroom, mut headroom_frames) = (0.0f64, 0.0f64);
    for s in shots {
        let f = s.frames as f64;
        a.shots += 1;
        a.frames += s.frames;
        a.on_third_pct += s.on_third_pct * f;
        a.all_joints_pct += s.all_joints_pct * f;
        a.head_pct += s.head_pct * f;
        a.no_joint_pct += s.no_joint_pct * f;
        a.mean_rotsft_px += s.mean_rotsft_px * f;
        a.moving_frames += s.moving_frames;
        kept += s.lead_room_frames;
        a.speed_m_s += s.speed_m_s;
        a.jerk_position_m_s3 += s.jerk_position_m_s3;
        a.jerk_angle_deg_s3 += s.jerk_angle_deg_s3;
        a.shake_position_mm += s.shake_position_mm;
        a.shake_angle_deg += s.shake_angle_deg;
        a.jump_beyond_hips_m += s.jump_beyond_hips_m;
        a.jump_beyond_hips_worst_m = a.jump_beyond_hips_worst_m.max(s.jump_beyond_hips_m);
        a.size_kept_pct += s.size_kept_pct * f;
        a.joint_line_cut_pct += s.joint_line_cut_pct * f;
        if let Some(h) = s.headroom_pct {
            (headroom, headroom_frames) = (headroom + h * f, headroom_frames + f);
        }
    }
    a.headroom_pct = (headroom_frames > 0.0).then(|| headroom / headroom_frames);
    let (frames, shots) = (a.frames.max(1) as f64, a.shots.max(1) as f64);
    for x in [&mut a.on_third_pct, &mut a.all_joints_pct, &mut a.head_pct, &mut a.no_joint_pct, &mut a.mean_rotsft_px, &mut a.size_kept_pct, &mut a.joint_line_cut_pct] {
        *x /= frames;
    }
    for x in [&mut a.speed_m_s, &mut a.jerk_position_m_s3, &mut a.jerk_angle_deg_s3, &mut a.shake_position_mm, &mut a.shake_angle_deg, &mut a.jump_beyond_hips_m] {
        *x /= shots;
    }
    a.lead_room_pct = (a.moving_frames > 0).then(|| 100.0 * kept as f64 / a.moving_frames as f64);
    a
}

/// How one clip's shake answers E under one method (emotions in ascending order).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ClipMonotonicity {
    pub clip: usize,
    pub method: &'static str,
    pub emotions: Vec<f32>,
    pub shake_angle_deg: Vec<f64>,
    pub shake_position_mm: Vec<f64>,
    /// Strictly rising over the emotions.
    pub angle_rising: bool,
    pub position_rising: bool,
    /// shake_angle(E max) / shake_angle(E min); `None` when the latter is 0.
    pub angle_ratio: Option<f64>,
}

/// Per clip, for `method`: the shakes over ascending E, for the clips shot at every E.
pub fn monotonicity(records: &[ShotRecord], clips: usize, method: Method, emotions: &[f32]) -> Vec<ClipMonotonicity> {
    let mut es = emotions.to_vec();
    es.sort_by(f32::total_cmp);
    es.dedup();
    (0..clips)
        .filter_map(|clip| {
            let at = |e: f32| records.iter().find(|r| r.clip == clip && r.method == method && r.emotion == e).and_then(|r| r.figures.as_ref().ok());
            let shots: Vec<&ShotFigures> = es.iter().map(|&e| at(e)).collect::<Option<_>>()?;
            let angle: Vec<f64> = shots.iter().map(|s| s.shake_angle_deg).collect();
            let position: Vec<f64> = shots.iter().map(|s| s.shake_position_mm).collect();
            let rising = |v: &[f64]| v.len() >= 2 && strictly_increasing(&v.iter().map(|x| *x as f32).collect::<Vec<_>>());
            let (first, last) = (angle[0], angle[angle.len() - 1]);
            Some(ClipMonotonicity {
                clip,
                method: method.key(),
                emotions: es.clone(),
                angle_rising: rising(&angle),
                position_rising: rising(&position),
                angle_ratio: (first > 0.0).then(|| last / first),
                shake_angle_deg: angle,
                shake_position_mm: position,
            })
        })
        .collect()
}

/// The whole evaluation: what was shot and how every shot measured.
#[derive(Clone, Debug)]
pub struct ShotsReport {
    pub config: ShotsConfig,
    pub max_frames: usize,
    pub clips: Vec<ClipInfo>,
    /// Files that did not import or are too short, as `"path: reason"`.
    pub skipped: Vec<String>,
    pub records: Vec<ShotRecord>,
    /// Where the networks came from (method → description).
    pub models: Vec<(String, String)>,
    pub wall_s: f64,
}

fn num(x: f64, digits: usize) -> String {
    format!("{x:.digits$}")
}

fn pct(x: Option<f64>) -> String {
    x.map_or("–".into(), |v| format!("{v:.1} %"))
}

const TABLE_HEAD: &str = "centre within 3 % of a third | all joints on frame | head on frame | no joint on frame | lead room kept (moving frames) | mean camera speed (m/s) | RMS jerk, position (m/s³) | RMS jerk, angles (°/s³) | shake, position (mm) | shake, angles (°) | largest jump beyond hips (m): mean / worst shot | shot size kept | cut at a joint line | headroom |";

fn row(a: &Aggregate) -> String {
    format!(
        "{} | {} | {} | {} | {} ({}) | {} | {} | {} | {} | {} | {} / {} | {} | {} | {} |",
        pct(Some(a.on_third_pct)),
        pct(Some(a.all_joints_pct)),
        pct(Some(a.head_pct)),
        pct(Some(a.no_joint_pct)),
        pct(a.lead_room_pct),
        a.moving_frames,
        num(a.speed_m_s, 3),
        num(a.jerk_position_m_s3, 2),
        num(a.jerk_angle_deg_s3, 1),
        num(a.shake_position_mm, 2),
        num(a.shake_angle_deg, 3),
        num(a.jump_beyond_hips_m, 3),
        num(a.jump_beyond_hips_worst_m, 3),
        pct(Some(a.size_kept_pct)),
        pct(Some(a.joint_line_cut_pct)),
        pct(a.headroom_pct),
    )
}

fn emotions_text(es: &[f32]) -> String {
    es.iter().map(|e| e.to_string()).collect::<Vec<_>>().join(", ")
}

/// Each shot's RMS position jerk over the director's on the same clip and E (the issue's
/// smoothness target is per shot), for shots where both exist and the director's is > 0.
pub fn jerk_ratios_to_director(records: &[ShotRecord], method: Method) -> Vec<f64> {
    let director = |clip: usize, e: f32| {
        records.iter().find(|r| r.method == Method::Director && r.clip == clip && r.emotion == e).and_then(|r| r.figures.as_ref().ok())
    };
    records
        .iter()
        .filter(|r| r.method == method)
        .filter_map(|r| Some((r.figures.as_ref().ok()?, director(r.clip, r.emotion)?)))
        .filter(|(_, d)| d.jerk_position_m_s3 > 0.0)
        .map(|(f, d)| f.jerk_position_m_s3 / d.jerk_position_m_s3)
        .collect()
}

fn jerk_line(mut ratios: Vec<f64>) -> String {
    ratios.sort_by(f64::total_cmp);
    let within = ratios.iter().filter(|r| **r <= 2.0).count();
    format!(
        "Position jerk against the director on the same shot (clip and E): ≤ 2× on **{within}/{} shots**; ratio median **{:.2}**, 90th percentile {:.2}.",
        ratios.len(),
        ratios[ratios.len() / 2],
        ratios[(ratios.len() * 9 / 10).min(ratios.len() - 1)]
    )
}

/// A method's E-monotonicity in one sentence.
fn monotonicity_line(m: &[ClipMonotonicity], method: Method) -> String {
    let Some(first) = m.first() else { return "E-monotonicity: no clip was shot at every E.".into() };
    if first.emotions.len() < 2 {
        return "E-monotonicity: needs at least two emotions.".into();
    }
    let (lo, hi) = (first.emotions[0], first.emotions[first.emotions.len() - 1]);
    let angle = m.iter().filter(|c| c.angle_rising).count();
    let position = m.iter().filter(|c| c.position_rising).count();
    let ratios: Vec<f64> = m.iter().filter_map(|c| c.angle_ratio).collect();
    let ratio = if ratios.is_empty() { "–".to_string() } else { format!("{:.2}", ratios.iter().sum::<f64>() / ratios.len() as f64) };
    let zero = m.len() - ratios.len();
    let mut notes = Vec::new();
    if zero > 0 {
        notes.push(format!("{zero} clips without angle shake at E = {lo} left out of the ratio"));
    }
    if !method.depends_on_emotion() {
        notes.push("this method ignores E".to_string());
    }
    format!(
        "E-monotonicity over E = {}: angle shake strictly rising on **{angle}/{n} clips**, position shake on **{position}/{n}**; mean angle-shake ratio shake(E = {hi}) / shake(E = {lo}) = **{ratio}**{}.",
        emotions_text(&first.emotions),
        if notes.is_empty() { String::new() } else { format!(" ({})", notes.join("; ")) },
        n = m.len(),
    )
}

impl ShotsReport {
    fn ok(&self, method: Method, emotion: Option<f32>) -> impl Iterator<Item = &ShotFigures> {
        self.records.iter().filter(move |r| r.method == method && emotion.is_none_or(|e| r.emotion == e)).filter_map(|r| r.figures.as_ref().ok())
    }

    pub fn failures(&self) -> Vec<String> {
        self.records
            .iter()
            .filter_map(|r| r.figures.as_ref().err().map(|e| format!("{} / {} / E = {}: {e}", self.clips[r.clip].name, r.method.key(), r.emotion)))
            .collect()
    }

    fn sorted_emotions(&self) -> Vec<f32> {
        let mut es = self.config.emotions.clone();
        es.sort_by(f32::total_cmp);
        es.dedup();
        es
    }

    /// The printed report: a header, a table per method (one row per E and one for all),
    /// its E-monotonicity, and an overview of every method over all E.
    pub fn to_markdown(&self, per_clip: bool) -> String {
        let mut s = String::new();
        let cut = self.clips.iter().filter(|c| c.imported_frames > c.frames).count();
        let frames: usize = self.clips.iter().map(|c| c.frames).sum();
        s += &format!(
            "{} clips, {frames} frames shot ({cut} clips longer than {} frames cut to their first {}: --max-frames), E = {}, seed {}, {} shots in {:.1} s.\n",
            self.clips.len(),
            self.max_frames,
            self.max_frames,
            emotions_text(&self.config.emotions),
            self.config.seed,
            self.records.len(),
            self.wall_s
        );
        s += "Every method starts from the clip's rough full shot (as `cinecam import` writes it).\n";
        for (what, from) in &self.models {
            s += &format!("{what}: {from}.\n");
        }
        if !self.skipped.is_empty() {
            s += &format!("\nSkipped {} files (not importable, or too short):\n", self.skipped.len());
            for k in &self.skipped {
                s += &format!("- {k}\n");
            }
        }
        let failures = self.failures();
        if !failures.is_empty() {
            s += &format!("\n{} shots failed (left out of the tables):\n", failures.len());
            for f in &failures {
                s += &format!("- {f}\n");
            }
        }
        let es = self.sorted_emotions();
        for &method in &self.config.methods {
            s += &format!("\n### {} (`{}`)\n\n| E | shots | {TABLE_HEAD}\n|---|---|{}\n", method.label(), method.command(), "---|".repeat(14));
            for &e in &es {
                let a = aggregate(self.ok(method, Some(e)));
                s += &format!("| {e} | {} | {}\n", a.shots, row(&a));
            }
            let a = aggregate(self.ok(method, None));
            s += &format!("| all | {} | {}\n", a.shots, row(&a));
            s += &format!("\n{}\n", monotonicity_line(&monotonicity(&self.records, self.clips.len(), method, &es), method));
            let ratios = jerk_ratios_to_director(&self.records, method);
            if method != Method::Director && !ratios.is_empty() {
                s += &format!("{}\n", jerk_line(ratios));
            }
        }
        s += &format!("\n### All methods, all E pooled\n\n| method | shots | {TABLE_HEAD} angle shake rising with E |\n|---|---|{}\n", "---|".repeat(15));
        for &method in &self.config.methods {
            let a = aggregate(self.ok(method, None));
            let m = monotonicity(&self.records, self.clips.len(), method, &es);
            s += &format!("| {} | {} | {} {}/{} |\n", method.label(), a.shots, row(&a), m.iter().filter(|c| c.angle_rising).count(), m.len());
        }
        if per_clip {
            s += "\n### E-monotonicity per clip (angle shake ° over ascending E; ✓ strictly rising)\n\n| clip |";
            for m in &self.config.methods {
                s += &format!(" {} |", m.label());
            }
            s += &format!("\n|---|{}\n", "---|".repeat(self.config.methods.len()));
            let per: Vec<Vec<ClipMonotonicity>> = self.config.methods.iter().map(|&m| monotonicity(&self.records, self.clips.len(), m, &es)).collect();
            for (k, clip) in self.clips.iter().enumerate() {
                s += &format!("| {} |", clip.name);
                for m in &per {
                    match m.iter().find(|c| c.clip == k) {
                        Some(c) => {
                            let v = c.shake_angle_deg.iter().map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(" → ");
                            s += &format!(" {v} {} |", if c.angle_rising { "✓" } else { "✗" });
                        }
                        None => s += " – |",
                    }
                }
                s += "\n";
            }
        }
        s
    }

    /// Machine-readable: the configuration, the clips, every shot's figures, the aggregates
    /// (per method, per E and all) and the per-clip monotonicity.
    pub fn to_json(&self) -> Value {
        let es = self.sorted_emotions();
        let shots: Vec<Value> = self
            .records
            .iter()
            .map(|r| {
                let mut v = json!({"clip": self.clips[r.clip].name, "method": r.method.key(), "emotion": r.emotion, "millis": r.millis});
                match &r.figures {
                    Ok(f) => v["figures"] = serde_json::to_value(f).expect("figures serialise"),
                    Err(e) => v["error"] = json!(e),
                }
                v
            })
            .collect();
        let mut aggregate_json = serde_json::Map::new();
        let mut mono_json = serde_json::Map::new();
        for &method in &self.config.methods {
            let per_e: serde_json::Map<String, Value> =
                es.iter().map(|&e| (e.to_string(), serde_json::to_value(aggregate(self.ok(method, Some(e)))).expect("serialises"))).collect();
            let m = monotonicity(&self.records, self.clips.len(), method, &es);
            let ratios: Vec<f64> = m.iter().filter_map(|c| c.angle_ratio).collect();
            aggregate_json.insert(
                method.key().into(),
                json!({
                    "label": method.label(),
                    "command": method.command(),
                    "all": aggregate(self.ok(method, None)),
                    "per_emotion": per_e,
                    "monotonicity": {
                        "clips": m.len(),
                        "angle_rising": m.iter().filter(|c| c.angle_rising).count(),
                        "position_rising": m.iter().filter(|c| c.position_rising).count(),
                        "mean_angle_ratio": if ratios.is_empty() { None } else { Some(ratios.iter().sum::<f64>() / ratios.len() as f64) },
                        "clips_in_ratio": ratios.len(),
                    },
                }),
            );
            let per_clip: Vec<Value> = m
                .iter()
                .map(|c| {
                    let mut v = serde_json::to_value(c).expect("serialises");
                    v["clip"] = json!(self.clips[c.clip].name);
                    v
                })
                .collect();
            mono_json.insert(method.key().into(), Value::Array(per_clip));
        }
        json!({
            "format": "cinecam-eval-shots",
            "version": 1,
            "config": {
                "emotions": self.config.emotions,
                "methods": self.config.methods.iter().map(|m| m.key()).collect::<Vec<_>>(),
                "seed": self.config.seed,
                "max_frames": self.max_frames,
                "shake_window": SHAKE_WINDOW,
                "moving_speed_m_s": MOVING_SPEED_M_S,
            },
            "models": self.models.iter().map(|(k, v)| (k.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "clips": self.clips,
            "skipped": self.skipped,
            "shots": shots,
            "aggregate": aggregate_json,
            "monotonicity_per_clip": mono_json,
            "wall_s": self.wall_s,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demo::demo_scene;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-12)
    }

    /// The neutral standing pose sliding along +X at `speed_m_s`.
    fn walker(frames: usize, speed_m_s: f32, fps: f32) -> Vec<Pose> {
        let base = cinecam::poses::build_pose(&cinecam::poses::PoseParams::neutral(cinecam::poses::PoseKind::Standing));
        (0..frames)
            .map(|t| {
                let dx = Vec3::new(speed_m_s * t as f32 / fps, 0.0, 0.0);
                Pose { joints: base.joints.map(|j| Placement { position: j.position + dx, ..j }) }
            })
            .collect()
    }

    #[test]
    fn a_still_camera_on_an_actor_walking_out_of_frame_loses_the_head() {
        let fps = 30.0;
        let motion = walker(150, 1.8, fps); // 9 m along +X in 5 s
        let i = Intrinsics::default();
        let cam = Placement::looking_at(Vec3::new(0.0, 1.2, 5.0), Vec3::new(0.0, 1.0, 0.0));
        let f = shot_figures(&motion, &vec![cam; motion.len()], &i, fps);
        // The frame is ~5.1 m wide at 5 m: the actor's head leaves it after ~2.6 m of the 9.
        assert!(f.head_pct < 40.0, "{f:?}");
        assert!(f.no_joint_pct > 50.0, "{f:?}");
        assert_eq!(f.speed_m_s, 0.0);
        assert_eq!(f.shake_position_mm, 0.0);
        assert_eq!(f.jump_beyond_hips_m, 0.0);
        // Seen from +Z looking −Z, walking +X goes screen left; the actor starts in the
        // middle and leaves to the left, so the room ahead shrinks: lead room mostly lost.
        assert!(f.moving_frames > 100, "{f:?}");
        assert!(f.lead_room_pct.unwrap() < 10.0, "{f:?}");
        // The same camera with the actor walking the other way keeps the room ahead until it leaves.
        let back: Vec<Pose> = motion.iter().rev().cloned().collect();
        let g = shot_figures(&back, &vec![cam; back.len()], &i, fps);
        // (it enters from screen left and has room ahead while left of the middle: ~2.6 of 9 m).
        assert!(g.lead_room_pct.unwrap() > 25.0, "{g:?}");
    }

    #[test]
    fn a_camera_rigidly_following_the_hips_jumps_nothing_beyond_them() {
        let scene = demo_scene("walking_past").unwrap();
        let offset = scene.camera.position - scene.frames[0].position(Joint::Hips);
        let cams: Vec<Placement> = scene.frames.iter().map(|p| Placement { position: p.position(Joint::Hips) + offset, ..scene.camera }).collect();
        let f = shot_figures(&scene.frames, &cams, &scene.intrinsics, scene.fps);
        assert!(f.jump_beyond_hips_m < 1e-5, "{f:?}");
        assert!(f.speed_m_s > 0.5, "the demo walks: {f:?}");
        // A 1 m teleport on one frame is a 1 m jump beyond the hips (less the hips' own step).
        let mut jumped = cams.clone();
        for c in &mut jumped[60..] {
            c.position.x += 1.0;
        }
        let hips_step = (scene.frames[60].position(Joint::Hips) - scene.frames[59].position(Joint::Hips)).length() as f64;
        let j = shot_figures(&scene.frames, &jumped, &scene.intrinsics, scene.fps).jump_beyond_hips_m;
        assert!(j >= 1.0 - 2.0 * hips_step - 1e-4 && j < 1.0 + 1e-4, "{j} (hips step {hips_step})");
    }

    #[test]
    fn shake_of_a_sinusoid_on_a_smooth_path_is_its_analytic_residual() {
        // A linear path plus A·sin(ωt): the centred 15-frame mean keeps the line and scales the
        // sinusoid by the Dirichlet kernel D = sin(15ω/2) / (15 sin(ω/2)), so the residual's RMS
        // is A·|1 − D| / √2 (over whole periods).
        for (amplitude, period) in [(0.004f64, 4.0f64), (0.01, 6.0), (0.002, 10.0)] {
            let w = std::f64::consts::TAU / period;
            let d = (15.0 * w / 2.0).sin() / (15.0 * (w / 2.0).sin());
            let expected = amplitude * (1.0 - d).abs() / 2f64.sqrt();
            let frames = 7 + 60 * period as usize + 7; // whole periods inside the full windows
            let values: Vec<[f64; 3]> = (0..frames).map(|t| [0.03 * t as f64, 1.5, amplitude * (w * t as f64).sin()]).collect();
            let got = shake_rms(&values, SHAKE_WINDOW);
            assert!(rel(got, expected) < 0.01, "A {amplitude} period {period}: {got} vs {expected}");
        }
        // Without the sinusoid the line has no shake.
        let line: Vec<[f64; 1]> = (0..50).map(|t| [2.0 - 0.1 * t as f64]).collect();
        assert!(shake_rms(&line, SHAKE_WINDOW) < 1e-12);
        assert_eq!(shake_rms(&[[170.3f64, -4.1, 0.07]; 40], SHAKE_WINDOW), 0.0, "a still camera has no shake at all");
        // Through shot_figures, in millimetres and degrees.
        let scene = demo_scene("standing_talk").unwrap();
        let cams: Vec<Placement> = (0..scene.frames.len())
            .map(|t| {
                let s = (std::f32::consts::TAU * t as f32 / 4.0).sin();
                Placement { position: scene.camera.position + Vec3::new(0.004 * s, 0.0, 0.0), yaw: scene.camera.yaw + 0.5 * s, ..scene.camera }
            })
            .collect();
        let f = shot_figures(&scene.frames, &cams, &scene.intrinsics, scene.fps);
        let k = (1.0 + 1.0 / 15.0) / 2f64.sqrt(); // D = −1/15 for a 4-frame period
        assert!(rel(f.shake_position_mm, 4.0 * k) < 0.03, "{}", f.shake_position_mm);
        assert!(rel(f.shake_angle_deg, 0.5 * k) < 0.03, "{}", f.shake_angle_deg);
    }

    #[test]
    fn jerk_of_a_cubic_path_is_six_times_its_cubic_coefficient() {
        let scene = demo_scene("standing_talk").unwrap();
        let fps = scene.fps;
        let (ax, ay, ayaw) = (0.05f32, -0.02f32, 3.0f32);
        let cams: Vec<Placement> = (0..scene.frames.len())
            .map(|t| {
                let s = t as f32 / fps;
                Placement { position: scene.camera.position + Vec3::new(ax * s.powi(3), ay * s.powi(3), 0.0), yaw: scene.camera.yaw + ayaw * s.powi(3), ..scene.camera }
            })
            .collect();
        let f = shot_figures(&scene.frames, &cams, &scene.intrinsics, fps);
        let expected_position = 6.0 * ((ax * ax + ay * ay) as f64).sqrt();
        assert!(rel(f.jerk_position_m_s3, expected_position) < 0.02, "{} vs {expected_position}", f.jerk_position_m_s3);
        assert!(rel(f.jerk_angle_deg_s3, 6.0 * ayaw as f64) < 0.02, "{}", f.jerk_angle_deg_s3);
    }

    #[test]
    fn angles_are_unwrapped_before_they_are_measured() {
        let scene = demo_scene("standing_talk").unwrap();
        // A steady pan across ±180°, written wrapped: no shake, a constant angular speed.
        let cams: Vec<Placement> = (0..scene.frames.len()).map(|t| Placement { yaw: cinecam::placement::wrap_degrees(170.0 + 0.5 * t as f32), ..scene.camera }).collect();
        let f = shot_figures(&scene.frames, &cams, &scene.intrinsics, scene.fps);
        assert!(f.shake_angle_deg < 1e-3 && f.jerk_angle_deg_s3 < 1.0, "{f:?}");
    }

    #[test]
    fn the_methods_shoot_what_the_cli_commands_shoot() {
        // Director and baselines through `shoot` equal the direct library calls from the exact C0*.
        let mut scene = demo_scene("walking_past").unwrap();
        scene.emotion = 2.0;
        let models = Models::default();
        // The example names a shot size: the start is framed to it and adjusted, as `shoot` does.
        let exact = |c: &Placement, i: &Intrinsics| ExactAdjuster::default().adjust(&scene.frames[0], c, i).map(|a| a.placement);
        let start = cinecam::shot_size::frame_and_adjust(&scene.frames[0], &scene.camera, &scene.intrinsics, scene.shot.unwrap(), &Default::default(), exact).unwrap().adjusted;
        let settings = DirectorSettings { seed: 3, fps: scene.fps, ..Default::default() };
        let d = direct(&scene.frames, &Emotion::Constant(2.0), &start, &scene.intrinsics, &settings).unwrap().cameras;
        assert_eq!(shoot(Method::Director, &scene, &models, 3).unwrap(), d);
        assert_eq!(shoot(Method::Burelli, &scene, &models, 3).unwrap(), burelli(&scene.frames, &start, &scene.intrinsics).unwrap());
        assert_eq!(shoot(Method::Yu, &scene, &models, 3).unwrap(), yu(&scene.frames, &start, &scene.intrinsics, &YuSettings::default()).unwrap());
        // A network method without its network says so instead of panicking.
        assert!(shoot(Method::PsiG, &scene, &models, 3).unwrap_err().message.contains("ψ"));
    }

    #[test]
    fn aggregates_pool_frames_and_average_shots() {
        let a = ShotFigures { frames: 100, on_third_pct: 100.0, moving_frames: 10, lead_room_frames: 10, speed_m_s: 1.0, jump_beyond_hips_m: 0.5, ..Default::default() };
        let b = ShotFigures { frames: 300, on_third_pct: 0.0, moving_frames: 30, lead_room_frames: 0, speed_m_s: 3.0, jump_beyond_hips_m: 0.1, ..Default::default() };
        let g = aggregate([&a, &b]);
        assert_eq!((g.shots, g.frames), (2, 400));
        assert!((g.on_third_pct - 25.0).abs() < 1e-9);
        assert!((g.lead_room_pct.unwrap() - 25.0).abs() < 1e-9);
        assert!((g.speed_m_s - 2.0).abs() < 1e-9);
        assert!((g.jump_beyond_hips_m - 0.3).abs() < 1e-9 && g.jump_beyond_hips_worst_m == 0.5);
        assert_eq!(aggregate([]).lead_room_pct, None);
    }

    #[test]
    fn monotonicity_needs_a_strict_rise_over_ascending_emotions() {
        let rec = |clip, e: f32, shake| ShotRecord {
            clip,
            method: Method::Director,
            emotion: e,
            figures: Ok(ShotFigures { frames: 30, shake_angle_deg: shake, shake_position_mm: 1.0, ..Default::default() }),
            millis: 0.0,
        };
        // Given out of order; clip 0 rises (1 → 2 → 4), clip 1 does not.
        let records = vec![rec(0, 2.0, 4.0), rec(0, 0.5, 1.0), rec(0, 1.0, 2.0), rec(1, 0.5, 1.0), rec(1, 1.0, 0.5), rec(1, 2.0, 3.0)];
        let m = monotonicity(&records, 2, Method::Director, &[2.0, 0.5, 1.0]);
        assert!(m[0].angle_rising && !m[1].angle_rising);
        assert!(!m[0].position_rising, "a flat position shake is not rising");
        assert_eq!(m[0].angle_ratio, Some(4.0));
        assert_eq!(m[1].angle_ratio, Some(3.0));
    }

    #[test]
    fn jerk_ratios_pair_each_shot_with_the_directors_same_clip_and_emotion() {
        let rec = |clip, method, e: f32, jerk| ShotRecord {
            clip,
            method,
            emotion: e,
            figures: Ok(ShotFigures { frames: 30, jerk_position_m_s3: jerk, ..Default::default() }),
            millis: 0.0,
        };
        let records = vec![
            rec(0, Method::Director, 1.0, 10.0),
            rec(0, Method::Director, 2.0, 20.0),
            rec(1, Method::Director, 1.0, 0.0), // no ratio against a still director
            rec(0, Method::ExactG, 2.0, 30.0),
            rec(0, Method::ExactG, 1.0, 15.0),
            rec(1, Method::ExactG, 1.0, 5.0),
            rec(2, Method::ExactG, 1.0, 5.0), // no director shot of clip 2
        ];
        assert_eq!(jerk_ratios_to_director(&records, Method::ExactG), vec![1.5, 1.5]);
        assert!(jerk_line(vec![1.5, 3.0, 1.0]).contains("≤ 2× on **2/3 shots**; ratio median **1.50**"));
    }

    #[test]
    fn held_out_names_follow_the_g_sets_split() {
        let name = dataset_clip_name(Path::new("../shared/mocap/cmu"), Path::new("02/02_01.bvh"));
        assert_eq!(name, "cmu/02/02_01.bvh");
        assert_eq!(held_out_of_training(&name), crate::dataset::split::clip_split("cmu/02/02_01.bvh") != crate::dataset::split::Split::Train);
    }
}
