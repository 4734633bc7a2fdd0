//! G, the trajectory generator (paper §C): a body-part encoder with a
//! softmax saliency map, a GRU decoder fed E at every step, and a skip
//! connection that adds the start camera so the network learns only the
//! evolution. Batch and streaming run the same layers; the GRU makes G causal.

use std::sync::Arc;

use glam::Vec3;

use crate::director::Emotion;
use crate::director::spring::{Spring3, omega_for_damping};
use crate::error::{Error, Result};
use crate::kernels::{self, Gru, GruWorkspace, Isa, Precision};
use crate::limits::{EMOTION_MAX, EMOTION_MIN, FPS_MAX, FPS_MIN};
use crate::nn::features::{CAMERA_FEATURES, CanonicalFrame, JOINT_FEATURES, POSE_FEATURES, camera_features, normalise_pose, pose_features};
use crate::nn::layers::{Block, LEAKY_SLOPE, Linear, sized};
use crate::nn::psi::Trace;
use crate::nn::weights::WeightFile;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::rng::Rng;

/// Joint index ranges of the encoder's body parts (9 features per joint).
const PARTS: [(&str, std::ops::Range<usize>); 4] = [("head", 3..5), ("arms", 5..13), ("torso", 0..3), ("legs", 13..21)];
const DECODER_INPUT: usize = 2 * POSE_FEATURES + CAMERA_FEATURES;
/// Rows the encoder and the head run at a time: their activations (≈ 2 KiB a row) stay in L2.
const ENCODER_CHUNK_ROWS: usize = 192;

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

/// The scratch of G's calls: every intermediate of the layers, sized for the largest call so
/// far. A handle or a stream keeps one, so a call after the first of its size allocates nothing.
/// Rows are time-major (row = t·B + b for shot b of a batch of B), as the GRU reads them.
#[derive(Clone, Debug, Default)]
pub struct GeneratorWorkspace {
    /// |velocity| features, the encoder's input.
    d: Vec<f32>,
    /// The decoder's input: velocity, pose and start-camera features.
    dec: Vec<f32>,
    /// ln E per row.
    e: Vec<f32>,
    /// The output frame's displacement F_t per row, canonical (x', 0, z').
    follow: Vec<Vec3>,
    part: Vec<f32>,
    part_out: Vec<f32>,
    zk: Vec<f32>,
    zl: Vec<f32>,
    zs: Vec<f32>,
    dd: Vec<f32>,
    gx: Vec<f32>,
    state: Vec<f32>,
    states: Vec<f32>,
    gru: GruWorkspace,
    h1: Vec<f32>,
    y: Vec<f32>,
}

/// What one shot carries from frame to frame while its features are built.
struct ShotState<'a> {
    frame: CanonicalFrame,
    /// The start camera's normalised features (before noise).
    camera: [f32; CAMERA_FEATURES],
    /// The previous frame's M, valid when `t > 0`.
    previous: [f64; POSE_FEATURES],
    follow: FollowSpring,
    noise: Noise<'a>,
    t: usize,
}

/// The emotion of each shot of a call.
#[derive(Clone, Copy, Debug)]
enum Emotions<'a> {
    /// A single shot's constant value or curve.
    Single(&'a Emotion),
    /// One constant value per shot of a batch.
    PerShot(&'a [f32]),
}

/// The shots of one call: `motion` holds shot b's frame t at b·frames + t.
#[derive(Clone, Copy, Debug)]
struct Request<'a> {
    frames: usize,
    motion: &'a [Pose],
    emotions: Emotions<'a>,
    starts: &'a [Placement],
}

impl Request<'_> {
    fn emotion(&self, b: usize, t: usize) -> f32 {
        match self.emotions {
            Emotions::Single(e) => e.at(t),
            Emotions::PerShot(e) => e[b],
        }
    }

    fn shot(&self, b: usize) -> &[Pose] {
        &self.motion[b * self.frames..(b + 1) * self.frames]
    }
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

    /// This network with its GRU's recurrent weights stored at `precision` (opt-in: bf16
    /// halves the bytes a streaming step reads; the error bound is in docs/KERNELS.md).
    pub fn with_precision(mut self, precision: Precision) -> Generator {
        self.gru = self.gru.with_precision(precision);
        self
    }

    /// How the GRU's recurrent weights are stored.
    pub fn precision(&self) -> Precision {
        self.gru.precision()
    }

    fn check_emotion(&self, e: f32, place: impl FnOnce() -> String) -> Result<f32> {
        let (lo, hi) = self.emotion_range;
        // The range is checked at load to lie within limits' 0.05..=3, so this also refuses
        // NaN, infinities and E <= 0.
        if (lo..=hi).contains(&e) {
            Ok(e.ln())
        } else {
            Err(Error::invalid(format!("{} is {e}; this model accepts {lo} <= E <= {hi}", place())))
        }
    }

    fn shot_state<'a>(&self, first: &Pose, start: &Placement, noise: Noise<'a>) -> ShotState<'a> {
        let frame = CanonicalFrame::of(first);
        let cf = camera_features(&frame, start);
        let camera = std::array::from_fn(|i| (cf[i] - self.norm.c_mean[i]) / self.norm.c_std[i]);
        ShotState { frame, camera, previous: [0.0; POSE_FEATURES], follow: FollowSpring::default(), noise, t: 0 }
    }

    /// The normalised inputs of the shot's next frame into row `row` of `ws`; `ln_e` is ln E.
    fn frame_inputs(&self, shot: &mut ShotState, pose: &Pose, ln_e: f32, row: usize, ws: &mut GeneratorWorkspace) {
        let mut m = [0.0f64; POSE_FEATURES];
        pose_features(&shot.frame, pose, &mut m);
        let dec = &mut ws.dec[row * DECODER_INPUT..(row + 1) * DECODER_INPUT];
        let (v_part, rest) = dec.split_at_mut(POSE_FEATURES);
        let (m_part, c_part) = rest.split_at_mut(POSE_FEATURES);
        let d = &mut ws.d[row * POSE_FEATURES..(row + 1) * POSE_FEATURES];
        let has_previous = shot.t > 0;
        let n = &self.norm;
        normalise_pose(Isa::active(), &m, has_previous.then_some(&shot.previous[..]), self.fps as f64, &n.m_mean, &n.m_std, &n.v_std, v_part, d, m_part);
        for (c, base) in c_part.iter_mut().zip(shot.camera) {
            *c = base + shot.noise.next(self.noise_std);
        }
        ws.e[row] = ln_e;
        ws.follow[row] = shot.follow.step(self.output_frame, ground_hips(&m), has_previous.then(|| ground_hips(&shot.previous)), self.fps);
        shot.previous = m;
        shot.t += 1;
    }

    /// Sizes every buffer of `ws` for `rows` rows, the per-layer scratch for `chunk` of them.
    fn fit(&self, ws: &mut GeneratorWorkspace, rows: usize, batch: usize, chunk: usize) {
        let (l, h, p) = (self.latent_width, self.gru.hidden_size(), self.parts[0].linear.output);
        sized(&mut ws.d, rows * POSE_FEATURES);
        sized(&mut ws.dec, rows * DECODER_INPUT);
        sized(&mut ws.e, rows);
        sized(&mut ws.follow, rows);
        let widest = PARTS.iter().map(|(_, j)| j.len()).max().unwrap_or(0) * JOINT_FEATURES;
        sized(&mut ws.part, chunk * widest);
        sized(&mut ws.part_out, chunk * p);
        sized(&mut ws.zk, chunk * 4 * p);
        for v in [&mut ws.zl, &mut ws.zs, &mut ws.dd] {
            sized(v, chunk * l);
        }
        sized(&mut ws.gx, rows * (l + 1));
        sized(&mut ws.state, batch * h);
        sized(&mut ws.states, rows * h);
        sized(&mut ws.h1, chunk * self.head1.output);
        sized(&mut ws.y, rows * 6);
    }

    /// Everything from the features to the GRU's input, `chunk` rows at a time (one GEMM per
    /// layer and chunk): a batch's activations stay in L2 rather than streaming through memory.
    fn gru_inputs(&self, isa: Isa, rows: usize, chunk: usize, ws: &mut GeneratorWorkspace, trace: &mut Option<&mut Trace>) {
        for r0 in (0..rows).step_by(chunk) {
            self.encode(isa, r0..rows.min(r0 + chunk), ws, trace);
        }
        if let Some(t) = trace.as_deref_mut() {
            t.insert("in.g.d".into(), ws.d[..rows * POSE_FEATURES].to_vec());
            t.insert("in.g.dec".into(), ws.dec[..rows * DECODER_INPUT].to_vec());
            t.insert("in.g.e".into(), ws.e[..rows].to_vec());
            t.insert("g.dec.x".into(), ws.gx[..rows * (self.latent_width + 1)].to_vec());
        }
    }

    /// The encoder and the decoder's input layer on rows `span` (a trace sees one span: all rows).
    fn encode(&self, isa: Isa, span: std::ops::Range<usize>, ws: &mut GeneratorWorkspace, trace: &mut Option<&mut Trace>) {
        let (l, p, rows) = (self.latent_width, self.parts[0].linear.output, span.len());
        let zk = &mut ws.zk[..rows * 4 * p];
        let d = &ws.d[span.start * POSE_FEATURES..span.end * POSE_FEATURES];
        for (k, (block, (name, joints))) in self.parts.iter().zip(PARTS.iter()).enumerate() {
            let width = joints.len() * JOINT_FEATURES;
            let first = joints.start * JOINT_FEATURES;
            let part = &mut ws.part[..rows * width];
            for (dst, src) in part.chunks_exact_mut(width).zip(d.chunks_exact(POSE_FEATURES)) {
                dst.copy_from_slice(&src[first..first + width]);
            }
            let out = &mut ws.part_out[..rows * p];
            block.forward(isa, part, out);
            for (dst, src) in zk.chunks_exact_mut(4 * p).zip(out.chunks_exact(p)) {
                dst[k * p..(k + 1) * p].copy_from_slice(src);
            }
            if let Some(t) = trace.as_deref_mut() {
                t.insert(format!("g.enc.{name}"), out.to_vec());
            }
        }
        let (zl, zs, dd) = (&mut ws.zl[..rows * l], &mut ws.zs[..rows * l], &mut ws.dd[..rows * l]);
        self.latent.forward(isa, zk, zl);
        self.saliency.forward(isa, zk, zs);
        kernels::softmax::softmax_rows(isa, zs, l);
        self.input.forward(isa, &ws.dec[span.start * DECODER_INPUT..span.end * DECODER_INPUT], dd);
        let gx = &mut ws.gx[span.start * (l + 1)..span.end * (l + 1)];
        for (r, out) in gx.chunks_exact_mut(l + 1).enumerate() {
            for i in 0..l {
                out[i] = dd[r * l + i] * zs[r * l + i] + zl[r * l + i];
            }
            out[l] = ws.e[span.start + r];
        }
        if let Some(t) = trace.as_deref_mut() {
            t.insert("g.enc.latent".into(), zl.to_vec());
            t.insert("g.enc.saliency".into(), zs.to_vec());
            t.insert("g.dec.input".into(), dd.to_vec());
        }
    }

    /// The output head on `rows` rows of GRU states (in `ws.states`) into `ws.y`, `chunk` rows at a time.
    fn heads(&self, isa: Isa, rows: usize, chunk: usize, ws: &mut GeneratorWorkspace, trace: &mut Option<&mut Trace>) {
        let (h, k) = (self.gru.hidden_size(), self.head1.output);
        for r0 in (0..rows).step_by(chunk) {
            let span = r0..rows.min(r0 + chunk);
            let h1 = &mut ws.h1[..span.len() * k];
            self.head1.forward(isa, &ws.states[span.start * h..span.end * h], h1);
            kernels::leaky_relu(isa, h1, LEAKY_SLOPE);
            self.head2.forward(isa, h1, &mut ws.y[span.start * 6..span.end * 6]);
            if let Some(t) = trace.as_deref_mut() {
                t.insert("g.dec.head1".into(), h1.to_vec());
            }
        }
        if let Some(t) = trace.as_deref_mut() {
            t.insert("g.dec.head2".into(), ws.y[..rows * 6].to_vec());
        }
    }

    /// The skip connection: the camera of row `row` of `ws.y`, refused when not finite (finite
    /// weights can still overflow; docs/ERRORS.md, "non-finite network output").
    fn camera(&self, frame: &CanonicalFrame, start: &Placement, row: usize, ws: &GeneratorWorkspace, place: impl FnOnce() -> String) -> Result<Placement> {
        let mut origin = frame.placement(start);
        origin[0] += ws.follow[row].x;
        origin[2] += ws.follow[row].z;
        let y = &ws.y[row * 6..row * 6 + 6];
        let c: [f32; 6] = std::array::from_fn(|i| origin[i] + y[i] * self.norm.out_std[i]);
        let camera = frame.placement_to_world(&c);
        if camera.to_array().iter().all(|v| v.is_finite()) {
            Ok(camera)
        } else {
            Err(Error::new(crate::error::ErrorKind::NonFinite, format!("G produced a non-finite camera at {}: its weights overflow on this input", place())))
        }
    }

    fn noise(&self, seed: u64) -> Noise<'static> {
        if self.noise_std > 0.0 { Noise::Seeded(Rng::new(seed)) } else { Noise::None }
    }

    /// A camera per frame of `motion`, starting from the (adjusted) camera `start`.
    pub fn generate(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, seed: u64) -> Result<Vec<Placement>> {
        let mut out = vec![Placement::default(); motion.len()];
        self.generate_into(isa, motion, emotion, start, seed, &mut GeneratorWorkspace::default(), &mut out)?;
        Ok(out)
    }

    /// As [`Generator::generate`] into `out` (one camera per frame), with the caller's scratch:
    /// allocation-free once `ws` has served a shot this long.
    #[allow(clippy::too_many_arguments)]
    pub fn generate_into(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, seed: u64, ws: &mut GeneratorWorkspace, out: &mut [Placement]) -> Result<()> {
        let request = Request { frames: motion.len(), motion, emotions: Emotions::Single(emotion), starts: std::slice::from_ref(start) };
        self.run(isa, &request, |_| self.noise(seed), ws, None, out)
    }

    /// `starts.len()` shots of `frames` frames together: each layer runs once for all of them
    /// (one GEMM per layer, the GRU over the whole batch). `motion` and `out` are shot-major
    /// (shot b's frame t at b·frames + t); shot b has emotion `emotions[b]` and seed `seed + b`.
    /// Each shot equals [`Generator::generate`] of it alone up to the batched kernels' rounding.
    #[allow(clippy::too_many_arguments)]
    pub fn generate_batch_into(&self, isa: Isa, frames: usize, motion: &[Pose], emotions: &[f32], starts: &[Placement], seed: u64, ws: &mut GeneratorWorkspace, out: &mut [Placement]) -> Result<()> {
        if emotions.len() != starts.len() {
            return Err(Error::length(format!("emotions: expected one per shot ({}), got {}", starts.len(), emotions.len())));
        }
        let request = Request { frames, motion, emotions: Emotions::PerShot(emotions), starts };
        self.run(isa, &request, |b| self.noise(seed.wrapping_add(b as u64)), ws, None, out)
    }

    pub fn generate_traced(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, seed: u64) -> Result<(Vec<Placement>, Trace)> {
        self.traced(isa, motion, emotion, start, self.noise(seed))
    }

    /// As [`Generator::generate_traced`] with the noise given (T × 9 values, already scaled):
    /// what the parity tests against PyTorch use, and hosts that bring their own noise.
    pub fn generate_with_noise(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, noise: &[f32]) -> Result<(Vec<Placement>, Trace)> {
        if noise.len() != motion.len() * CAMERA_FEATURES {
            return Err(Error::length(format!("noise: expected T x {CAMERA_FEATURES} = {} values, got {}", motion.len() * CAMERA_FEATURES, noise.len())));
        }
        self.traced(isa, motion, emotion, start, Noise::Given(noise.iter()))
    }

    fn traced(&self, isa: Isa, motion: &[Pose], emotion: &Emotion, start: &Placement, noise: Noise) -> Result<(Vec<Placement>, Trace)> {
        let mut trace = Trace::new();
        let mut out = vec![Placement::default(); motion.len()];
        let request = Request { frames: motion.len(), motion, emotions: Emotions::Single(emotion), starts: std::slice::from_ref(start) };
        let mut noise = Some(noise);
        self.run(isa, &request, |_| noise.take().unwrap_or(Noise::None), &mut GeneratorWorkspace::default(), Some(&mut trace), &mut out)?;
        Ok((out, trace))
    }

    /// Checks a call's shapes and emotions before anything runs.
    fn check(&self, r: &Request, out: &[Placement]) -> Result<()> {
        let (shots, frames) = (r.starts.len(), r.frames);
        let single = matches!(r.emotions, Emotions::Single(_));
        if frames == 0 {
            return Err(Error::length(format!("{}: expected at least one frame, got 0", if single { "motion" } else { "frames" })));
        }
        if frames > crate::limits::MAX_FRAMES {
            return Err(Error::length(format!("motion: {frames} frames is more than the maximum of {}", crate::limits::MAX_FRAMES)));
        }
        if r.motion.len() != shots * frames {
            return Err(Error::length(format!("motion: expected {shots} shots x {frames} frames = {} poses, got {}", shots * frames, r.motion.len())));
        }
        if out.len() != shots * frames {
            return Err(Error::length(format!("out: expected {} cameras (shots x frames), got {}", shots * frames, out.len())));
        }
        match r.emotions {
            Emotions::Single(Emotion::PerFrame(v)) if v.len() != frames => {
                Err(Error::length(format!("emotion curve: expected one value per frame ({frames}), got {}", v.len())))
            }
            Emotions::Single(Emotion::PerFrame(v)) => v.iter().enumerate().try_for_each(|(t, e)| self.check_emotion(*e, || format!("emotion[{t}]")).map(drop)),
            Emotions::Single(Emotion::Constant(e)) => self.check_emotion(*e, || "emotion[0]".into()).map(drop),
            Emotions::PerShot(v) => self.check_shot_emotions(v),
        }
    }

    /// Refuses a batch's emotions (one per shot) outside the model's range, naming the shot:
    /// what a caller splitting a batch over threads checks first.
    pub fn check_shot_emotions(&self, emotions: &[f32]) -> Result<()> {
        emotions.iter().enumerate().try_for_each(|(b, e)| self.check_emotion(*e, || format!("emotions[{b}] (shot {b})")).map(drop))
    }

    fn run<'n>(&self, isa: Isa, r: &Request, mut noise: impl FnMut(usize) -> Noise<'n>, ws: &mut GeneratorWorkspace, mut trace: Option<&mut Trace>, out: &mut [Placement]) -> Result<()> {
        self.check(r, out)?;
        let (batch, frames, h) = (r.starts.len(), r.frames, self.gru.hidden_size());
        if batch == 0 {
            return Ok(());
        }
        let rows = batch * frames;
        // A trace records whole layers, so it runs them on all rows at once.
        let chunk = if trace.is_some() { rows } else { rows.min(ENCODER_CHUNK_ROWS) };
        self.fit(ws, rows, batch, chunk);
        for (b, start) in r.starts.iter().enumerate() {
            let motion = r.shot(b);
            let mut state = self.shot_state(&motion[0], start, noise(b));
            for (t, pose) in motion.iter().enumerate() {
                self.frame_inputs(&mut state, pose, r.emotion(b, t).ln(), t * batch + b, ws);
            }
        }
        self.gru_inputs(isa, rows, chunk, ws, &mut trace);
        let state = &mut ws.state[..batch * h];
        state.fill(0.0);
        self.gru.forward(isa, &ws.gx[..rows * (self.latent_width + 1)], batch, state, &mut ws.states[..rows * h], &mut ws.gru);
        if let Some(t) = trace.as_deref_mut() {
            t.insert("g.dec.gru".into(), ws.states[..rows * h].to_vec());
        }
        self.heads(isa, rows, chunk, ws, &mut trace);
        for (b, (start, dst)) in r.starts.iter().zip(out.chunks_exact_mut(frames)).enumerate() {
            let frame = CanonicalFrame::of(&r.shot(b)[0]);
            for (t, camera) in dst.iter_mut().enumerate() {
                *camera = self.camera(&frame, start, t * batch + b, ws, || if batch == 1 { format!("frame {t}") } else { format!("shot {b}, frame {t}") })?;
            }
        }
        Ok(())
    }
}

/// G one frame at a time: the same layers and the same seeded noise as
/// [`Generator::generate`], so a live game gets the batch result frame by frame.
pub struct GeneratorStream {
    generator: Arc<Generator>,
    isa: Isa,
    start: Placement,
    seed: u64,
    ln_emotion: f32,
    shot: Option<ShotState<'static>>,
    state: Vec<f32>,
    ws: GeneratorWorkspace,
}

impl GeneratorStream {
    pub fn new(generator: Arc<Generator>, isa: Isa, start: Placement, emotion: f32, seed: u64) -> Result<Self> {
        let ln_emotion = generator.check_emotion(emotion, || "emotion".into())?;
        let mut ws = GeneratorWorkspace::default();
        generator.fit(&mut ws, 1, 1, 1);
        ws.gru = GruWorkspace::new(&generator.gru, 1, 1);
        let state = vec![0.0; generator.gru.hidden_size()];
        Ok(GeneratorStream { generator, isa, start, seed, ln_emotion, shot: None, state, ws })
    }

    /// The camera for the next pose; allocation-free.
    pub fn push(&mut self, pose: &Pose) -> Result<Placement> {
        let g = &*self.generator;
        let shot = self.shot.get_or_insert_with(|| g.shot_state(pose, &self.start, g.noise(self.seed)));
        let t = shot.t;
        g.frame_inputs(shot, pose, self.ln_emotion, 0, &mut self.ws);
        g.gru_inputs(self.isa, 1, 1, &mut self.ws, &mut None);
        g.gru.step(self.isa, &self.ws.gx[..g.latent_width + 1], &mut self.state, &mut self.ws.gru);
        self.ws.states[..self.state.len()].copy_from_slice(&self.state);
        g.heads(self.isa, 1, 1, &mut self.ws, &mut None);
        g.camera(&shot.frame, &self.start, 0, &self.ws, || format!("frame {t}"))
    }

    /// Back to the first frame: the next push starts a new shot (and its follow spring and noise).
    pub fn reset(&mut self) {
        self.shot = None;
        self.state.fill(0.0);
    }

    /// As [`GeneratorStream::reset`], the new shot starting from `start`; keeps the scratch.
    pub fn restart(&mut self, start: Placement) {
        self.start = start;
        self.reset();
    }

    pub fn frames_pushed(&self) -> usize {
        self.shot.as_ref().map_or(0, |s| s.t)
    }
}
