//! G, the trajectory generator (paper §C): a body-part encoder with a
//! softmax saliency map, a GRU decoder fed E at every step, and a skip
//! connection that adds the start camera so the network learns only the
//! evolution. Batch and streaming run the same layers; the GRU makes G causal.

use std::sync::Arc;

use glam::Vec3;

use crate::director::Emotion;
use crate::director::spring::{Spring3, omega_for_damping};
use crate::error::{Error, Result};
use crate::kernels::{self, Gru, GruWorkspace, Isa};
use crate::limits::{EMOTION_MAX, EMOTION_MIN, FPS_MAX, FPS_MIN};
use crate::nn::features::{CAMERA_FEATURES, CanonicalFrame, JOINT_FEATURES, POSE_FEATURES, camera_features, pose_features};
use crate::nn::layers::{Block, LEAKY_SLOPE, Linear};
use crate::nn::psi::Trace;
use crate::nn::weights::WeightFile;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::rng::Rng;

/// Joint index ranges of the encoder's body parts (9 features per joint).
const PARTS: [(&str, std::ops::Range<usize>); 4] = [("head", 3..5), ("arms", 5..13), ("torso", 0..3), ("legs", 13..21)];
const DECODER_INPUT: usize = 2 * POSE_FEATURES + CAMERA_FEATURES;

#[derive(Clone, Debug)]
struct Normalisation {
    m_mean: Vec<f32>,
    m_std: Vec<f32>,
    v_std: Vec<f32>,
    c_mean: Vec<f32>,
    c_std: Vec<f32>,
    out_std: Vec<f32>,
}

/// What G's output Δ is relative to (docs/MODELS.md, "Output"; metadata `output_frame`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OutputFrame {
    /// The start camera C0*, fixed (weight files of rounds 1–2; the default when absent).
    Start,
    /// C0* carried along by a critically damped spring that tracks the hips on the ground, led
    /// by their smoothed velocity: a travelling actor is followed by construction, the hips'
    /// step-by-step sway never reaches the camera, and the network learns only how an
    /// operator deviates from that follow.
    Follow { damping_s: f32, velocity_omega: f32 },
}

impl OutputFrame {
    fn parse(metadata: &serde_json::Value) -> Result<OutputFrame> {
        match &metadata["output_frame"] {
            serde_json::Value::Null => Ok(OutputFrame::Start),
            serde_json::Value::String(s) if s == "start" => Ok(OutputFrame::Start),
            serde_json::Value::String(s) if s == "follow" => {
                let positive = |key: &str| match metadata["follow"][key].as_f64() {
                    Some(v) if v.is_finite() && v > 0.0 => Ok(v as f32),
                    _ => Err(Error::parse(format!("weights: metadata follow.{key} is {}; expected a number > 0", metadata["follow"][key]))),
                };
                Ok(OutputFrame::Follow { damping_s: positive("damping_s")?, velocity_omega: positive("velocity_omega")? })
            }
            other => Err(Error::parse(format!("weights: metadata output_frame is {other}; expected \"start\" or \"follow\""))),
        }
    }
}

/// The follow spring's state between frames (docs/MODELS.md, "Output"): the director's springs
/// on the ground plane (y = 0), the position one and the one on the hips' velocity.
#[derive(Clone, Copy, Debug)]
struct FollowSpring {
    position: Spring3,
    velocity: Spring3,
}

impl Default for FollowSpring {
    fn default() -> Self {
        FollowSpring { position: Spring3::at(Vec3::ZERO), velocity: Spring3::at(Vec3::ZERO) }
    }
}

impl FollowSpring {
    /// F_t's canonical (x', z') for this frame's hips, given the previous frame's (`None` on the
    /// shot's first frame, which starts the spring on the hips at rest).
    fn step(&mut self, frame: OutputFrame, hips: Vec3, previous: Option<Vec3>, fps: f32) -> Vec3 {
        let OutputFrame::Follow { damping_s, velocity_omega } = frame else {
            return Vec3::ZERO;
        };
        let Some(previous) = previous else {
            *self = FollowSpring { position: Spring3::at(hips), velocity: Spring3::at(Vec3::ZERO) };
            return hips;
        };
        let (dt, omega) = (1.0 / fps, omega_for_damping(damping_s));
        let velocity = self.velocity.update((hips - previous) * fps, velocity_omega, dt);
        self.position.update(hips + velocity * (2.0 / omega), omega, dt)
    }
}

/// The hips' canonical ground position (x', 0, z') from a frame's M (hips first).
fn ground_hips(m: &[f64]) -> Vec3 {
    Vec3::new(m[0] as f32, 0.0, m[2] as f32)
}

#[derive(Clone, Debug)]
pub struct Generator {
    parts: Vec<Block>,
    latent: Block,
    saliency: Linear,
    input: Block,
    gru: Gru,
    head1: Linear,
    head2: Linear,
    norm: Normalisation,
    latent_width: usize,
    noise_std: f32,
    pub output_frame: OutputFrame,
    pub fps: f32,
    pub emotion_range: (f32, f32),
    pub metadata: serde_json::Value,
}

/// Where the noise on the start-camera features comes from (frame-major, feature-minor).
enum Noise<'a> {
    None,
    Seeded(Rng),
    Given(std::slice::Iter<'a, f32>),
}

impl Noise<'_> {
    fn next(&mut self, std: f32) -> f32 {
        match self {
            Noise::None => 0.0,
            Noise::Seeded(rng) => rng.normal() * std,
            Noise::Given(values) => values.next().copied().unwrap_or(0.0),
        }
    }
}

/// Everything one frame needs before the recurrence, for T rows at once.
struct FrameInputs {
    rows: usize,
    d: Vec<f32>,
    dec: Vec<f32>,
    e: Vec<f32>,
    /// The output frame's displacement F_t per row, canonical (x', 0, z').
    follow: Vec<Vec3>,
}

/// The metadata's `emotion_range` [lo, hi] (absent: the whole accepted range), refused unless
/// lo < hi inside [`EMOTION_MIN`, `EMOTION_MAX`]: a file claiming more than any scene can ask for,
/// or an empty range, fails at load.
fn emotion_range(v: &serde_json::Value) -> Result<(f32, f32)> {
    if v.is_null() {
        return Ok((EMOTION_MIN, EMOTION_MAX));
    }
    match (v.as_array().map(Vec::len), v[0].as_f64(), v[1].as_f64()) {
        // Compared in f32, the precision the range is used at (0.05 is not exact in either).
        (Some(2), Some(lo), Some(hi)) if lo < hi && lo as f32 >= EMOTION_MIN && hi as f32 <= EMOTION_MAX => Ok((lo as f32, hi as f32)),
        _ => Err(Error::parse(format!("weights: metadata emotion_range is {v}; expected [lo, hi] with {EMOTION_MIN} <= lo < hi <= {EMOTION_MAX}"))),
    }
}

impl Generator {
    pub fn from_bytes(bytes: &[u8]) -> Result<Generator> {
        let mut w = WeightFile::parse(bytes, "g")?;
        let (p, l, h, k) = (w.size("P")?, w.size("L")?, w.size("H")?, w.size("K")?);
        let parts = PARTS
            .iter()
            .map(|(name, joints)| Block::load(&mut w, &format!("g.enc.{name}"), joints.len() * JOINT_FEATURES, p))
            .collect::<Result<Vec<_>>>()?;
        let latent = Block::load(&mut w, "g.enc.latent", 4 * p, l)?;
        let saliency = Linear::load(&mut w, "g.enc.saliency", 4 * p, l, true)?;
        let input = Block::load(&mut w, "g.dec.input", DECODER_INPUT, l)?;
        let gi = l + 1;
        let gru = Gru::new(
            gi,
            h,
            &w.take("g.dec.gru.weight_ih_l0", &[3 * h, gi])?,
            &w.take("g.dec.gru.weight_hh_l0", &[3 * h, h])?,
            &w.take("g.dec.gru.bias_ih_l0", &[3 * h])?,
            &w.take("g.dec.gru.bias_hh_l0", &[3 * h])?,
        );
        let head1 = Linear::load(&mut w, "g.dec.head1", h, k, true)?;
        let head2 = Linear::load(&mut w, "g.dec.head2", k, 6, true)?;
        let norm = Normalisation {
            m_mean: w.take("g.norm.m_mean", &[POSE_FEATURES])?,
            m_std: w.take("g.norm.m_std", &[POSE_FEATURES])?,
            v_std: w.take("g.norm.v_std", &[POSE_FEATURES])?,
            c_mean: w.take("g.norm.c_mean", &[CAMERA_FEATURES])?,
            c_std: w.take("g.norm.c_std", &[CAMERA_FEATURES])?,
            out_std: w.take("g.norm.out_std", &[6])?,
        };
        let stds = norm.m_std.iter().chain(&norm.v_std).chain(&norm.c_std);
        if stds.clone().any(|s| *s <= 0.0) {
            return Err(Error::parse("weights: a normalisation std in g.norm is not positive"));
        }
        // G's noise is in normalised units: a few σ at most; beyond that the trajectory is noise.
        let noise_std = w.number_in("noise_std", 0.0, 0.0, 10.0)?;
        let output_frame = OutputFrame::parse(&w.metadata)?;
        let fps = w.number_in("fps", 30.0, FPS_MIN, FPS_MAX)?;
        let emotion_range = emotion_range(&w.metadata["emotion_range"])?;
        let metadata = w.finish()?;
        Ok(Generator { parts, latent, saliency, input, gru, head1, head2, norm, latent_width: l, noise_std, output_frame, fps, emotion_range, metadata })
    }

    pub fn trained(&self) -> bool {
        self.metadata["trained"].as_bool() == Some(true)
    }

    fn check_emotion(&self, e: f32, place: &str) -> Result<f32> {
        let (lo, hi) = self.emotion_range;
        // The range is checked at load to lie within limits' 0.05..=3, so this also refuses
        // NaN, infinities and E <= 0.
        if (lo..=hi).contains(&e) {
            Ok(e.ln())
        } else {
            Err(Error::invalid(format!("{place} is {e}; this model accepts {lo} <= E <= {hi}")))
        }
    }

    /// The start camera's normalised features plus the next noise values.
    fn camera_inputs(&self, cf: &[f32; CAMERA_FEATURES], noise: &mut Noise, out: &mut [f32]) {
        for i in 0..CAMERA_FEATURES {
            out[i] = (cf[i] - self.norm.c_mean[i]) / self.norm.c_std[i] + noise.next(self.noise_std);
        }
    }

    /// Normalised inputs for `motion`, whose first frame is frame `t0` of the shot; `prev` holds
    /// the previous frame's M (empty at the start).
    #[allow(clippy::too_many_arguments)]
    fn inputs(&self, frame: &CanonicalFrame, motion: &[Pose], emotion: &Emotion, start: &Placement, prev: &mut Vec<f64>, spring: &mut FollowSpring, t0: usize, noise: &mut Noise) -> Result<FrameInputs> {
        let rows = motion.len();
        let cf = camera_features(frame, start);
        let (mut d, mut dec, mut e) = (vec![0.0; rows * POSE_FEATURES], vec![0.0; rows * DECODER_INPUT], vec![0.0; rows]);
        let mut follow = Vec::with_capacity(rows);
        let mut m = vec![0.0f64; POSE_FEATURES];
        for (r, pose) in motion.iter().enumerate() {
            pose_features(frame, pose, &mut m);
            let row = &mut dec[r * DECODER_INPUT..(r + 1) * DECODER_INPUT];
            let (v_part, rest) = row.split_at_mut(POSE_FEATURES);
            let (m_part, c_part) = rest.split_at_mut(POSE_FEATURES);
            for i in 0..POSE_FEATURES {
                let velocity = if prev.is_empty() { 0.0 } else { (m[i] - prev[i]) * self.fps as f64 };
                v_part[i] = (velocity / self.norm.v_std[i] as f64) as f32;
                d[r * POSE_FEATURES + i] = v_part[i].abs();
                m_part[i] = (m[i] as f32 - self.norm.m_mean[i]) / self.norm.m_std[i];
            }
            self.camera_inputs(&cf, noise, c_part);
            e[r] = self.check_emotion(emotion.at(t0 + r), &format!("emotion[{}]", t0 + r))?;
            follow.push(spring.step(self.output_frame, ground_hips(&m), (!prev.is_empty()).then(|| ground_hips(prev)), self.fps));
            prev.clone_from(&m);
        }
        Ok(FrameInputs { rows, d, dec, e, follow })
    }

    /// Everything up to the GRU input, for all rows at once (one GEMM per layer).
    fn gru_inputs(&self, isa: Isa, x: &FrameInputs, trace: &mut Option<&mut Trace>) -> Vec<f32> {
        let (rows, l) = (x.rows, self.latent_width);
        let p = self.parts[0].linear.output;
        let mut zk = vec![0.0; rows * 4 * p];
        for (k, (block, (name, joints))) in self.parts.iter().zip(PARTS.iter()).enumerate() {
            let width = joints.len() * JOINT_FEATURES;
            let part: Vec<f32> = x.d.chunks_exact(POSE_FEATURES).flat_map(|row| &row[joints.start * JOINT_FEATURES..joints.start * JOINT_FEATURES + width]).copied().collect();
            let mut out = vec![0.0; rows * p];
            block.forward(isa, &part, &mut out);
            for r in 0..rows {
                zk[r * 4 * p + k * p..r * 4 * p + (k + 1) * p].copy_from_slice(&out[r * p..(r + 1) * p]);
            }
            if let Some(t) = trace.as_deref_mut() {
                t.insert(format!("g.enc.{name}"), out);
            }
        }
        let (mut zl, mut zs, mut dd) = (vec![0.0; rows * l], vec![0.0; rows * l], vec![0.0; rows * l]);
        self.latent.forward(isa, &zk, &mut zl);
        self.saliency.forward(isa, &zk, &mut zs);
        for row in zs.chunks_exact_mut(l) {
            kernels::softmax(isa, row);
        }
        self.input.forward(isa, &x.dec, &mut dd);
        let mut gx = vec![0.0; rows * (l + 1)];
        for r in 0..rows {
            let out = &mut gx[r * (l + 1)..(r + 1) * (l + 1)];
            for i in 0..l {
                out[i] = dd[r * l + i] * zs[r * l + i] + zl[r * l + i];
            }
            out[l] = x.e[r];
        }
        if let Some(t) = trace.as_deref_mut() {
            t.insert("in.g.d".into(), x.d.clone());
            t.insert("in.g.dec".into(), x.dec.clone());
            t.insert("in.g.e".into(), x.e.clone());
            t.insert("g.enc.latent".into(), zl);
            t.insert("g.enc.saliency".into(), zs);
            t.insert("g.dec.input".into(), dd);
            t.insert("g.dec.x".into(), gx.clone());
        }
        gx
    }

    /// The output head and the skip connection, for rows of GRU states.
    fn cameras(&self, isa: Isa, frame: &CanonicalFrame, start: &Placement, follow: &[Vec3], states: &[f32], trace: &mut Option<&mut Trace>) -> Vec<Placement> {
        let rows = states.len() / self.gru.hidden_size();
        let k = self.head1.output;
        let (mut h1, mut y) = (vec![0.0; rows * k], vec![0.0; rows * 6]);
        self.head1.forward(isa, states, &mut h1);
        kernels::leaky_relu(isa, &mut h1, LEAKY_SLOPE);
        self.head2.forward(isa, &h1, &mut y);
        let base = frame.placement(start);
        let out = y
            .chunks_exact(6)
            .zip(follow)
            .map(|(row, f)| {
                let mut origin = base;
                origin[0] += f.x;
                origin[2] += f.z;
                let c: [f32; 6] = std::array::from_fn(|i| origin[i] + row[i] * self.norm.out_std[i]);
                frame.placement_to_world(&c)
            })
            .collect();
        if let Some(t) = trace.as_deref_mut() {
            t.insert("g.dec.head1".into(), h1);
            t.insert("g.dec.head2".into(), y);
        }
        out
    }

    fn noise(&self, seed: u64) -> Noise<'static> {
        if self.noise_std > 0.0 { Noise::Seeded(Rng::new(seed)) } else { Noise::None }
    }

    /// A camera per frame of `motion`, starting from the (adjusted) camera `start`.
    pub fn generate(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, seed: u64) -> Result<Vec<Placement>> {
        self.run(isa, motion, emotion, start, seed, None)
    }

    pub fn generate_traced(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, seed: u64) -> Result<(Vec<Placement>, Trace)> {
        let mut trace = Trace::new();
        let out = self.run(isa, motion, emotion, start, seed, Some(&mut trace))?;
        Ok((out, trace))
    }

    /// As [`Generator::generate_traced`] with the noise given (T × 9 values, already scaled):
    /// what the parity tests against PyTorch use, and hosts that bring their own noise.
    pub fn generate_with_noise(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, noise: &[f32]) -> Result<(Vec<Placement>, Trace)> {
        if noise.len() != motion.len() * CAMERA_FEATURES {
            return Err(Error::length(format!("noise: expected T x {CAMERA_FEATURES} = {} values, got {}", motion.len() * CAMERA_FEATURES, noise.len())));
        }
        let mut trace = Trace::new();
        let out = self.run_with(isa, motion, emotion, start, Noise::Given(noise.iter()), Some(&mut trace))?;
        Ok((out, trace))
    }

    fn run(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, seed: u64, trace: Option<&mut Trace>) -> Result<Vec<Placement>> {
        self.run_with(isa, motion, emotion, start, self.noise(seed), trace)
    }

    fn run_with(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, mut noise: Noise, mut trace: Option<&mut Trace>) -> Result<Vec<Placement>> {
        let first = motion.first().ok_or_else(|| Error::length("motion: expected at least one frame, got 0"))?;
        if motion.len() > crate::limits::MAX_FRAMES {
            return Err(Error::length(format!("motion: {} frames is more than the maximum of {}", motion.len(), crate::limits::MAX_FRAMES)));
        }
        if let Emotion::PerFrame(v) = emotion {
            if v.len() != motion.len() {
                return Err(Error::length(format!("emotion curve: expected one value per frame ({}), got {}", motion.len(), v.len())));
            }
        }
        let frame = CanonicalFrame::of(first);
        let x = self.inputs(&frame, motion, emotion, start, &mut Vec::new(), &mut FollowSpring::default(), 0, &mut noise)?;
        let gx = self.gru_inputs(isa, &x, &mut trace);
        let h = self.gru.hidden_size();
        let mut state = vec![0.0; h];
        let mut states = vec![0.0; x.rows * h];
        let mut ws = GruWorkspace::new(&self.gru, x.rows, 1);
        self.gru.forward(isa, &gx, 1, &mut state, &mut states, &mut ws);
        if let Some(t) = trace.as_deref_mut() {
            t.insert("g.dec.gru".into(), states.clone());
        }
        finite_cameras(self.cameras(isa, &frame, start, &x.follow, &states, &mut trace), 0)
    }
}

/// G one frame at a time: the same layers and the same seeded noise as
/// [`Generator::generate`], so a live game gets the batch result frame by frame.
pub struct GeneratorStream {
    generator: Arc<Generator>,
    isa: Isa,
    start: Placement,
    seed: u64,
    emotion: f32,
    frame: Option<CanonicalFrame>,
    previous: Vec<f64>,
    follow: FollowSpring,
    state: Vec<f32>,
    noise: Noise<'static>,
    ws: GruWorkspace,
    t: usize,
}

impl GeneratorStream {
    pub fn new(generator: Arc<Generator>, isa: Isa, start: Placement, emotion: f32, seed: u64) -> Result<Self> {
        generator.check_emotion(emotion, "emotion")?;
        let noise = generator.noise(seed);
        let ws = GruWorkspace::new(&generator.gru, 1, 1);
        let state = vec![0.0; generator.gru.hidden_size()];
        Ok(GeneratorStream {
            generator,
            isa,
            start,
            seed,
            emotion,
            frame: None,
            previous: Vec::new(),
            follow: FollowSpring::default(),
            state,
            noise,
            ws,
            t: 0,
        })
    }

    /// The camera for the next pose.
    pub fn push(&mut self, pose: &Pose) -> Result<Placement> {
        let g = &*self.generator;
        let frame = *self.frame.get_or_insert_with(|| CanonicalFrame::of(pose));
        let x = g.inputs(&frame, std::slice::from_ref(pose), &Emotion::Constant(self.emotion), &self.start, &mut self.previous, &mut self.follow, self.t, &mut self.noise)?;
        let gx = g.gru_inputs(self.isa, &x, &mut None);
        g.gru.step(self.isa, &gx, &mut self.state, &mut self.ws);
        self.t += 1;
        Ok(finite_cameras(g.cameras(self.isa, &frame, &self.start, &x.follow, &self.state, &mut None), self.t - 1)?[0])
    }

    /// Back to the first frame: the next push starts a new shot.
    pub fn reset(&mut self) {
        self.frame = None;
        self.previous.clear(); // so the next push restarts the follow spring too
        self.state.fill(0.0);
        self.noise = self.generator.noise(self.seed);
        self.t = 0;
    }

    pub fn frames_pushed(&self) -> usize {
        self.t
    }
}

/// Finite weights can still overflow (values near f32::MAX): refuse a non-finite camera
/// instead of returning it (docs/ERRORS.md, "non-finite network output").
fn finite_cameras(cams: Vec<Placement>, first: usize) -> Result<Vec<Placement>> {
    match cams.iter().position(|c| !c.to_array().iter().all(|v| v.is_finite())) {
        None => Ok(cams),
        Some(t) => Err(Error::new(
            crate::error::ErrorKind::NonFinite,
            format!("G produced a non-finite camera at frame {}: its weights overflow on this input", first + t),
        )),
    }
}
