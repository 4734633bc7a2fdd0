//! The building blocks of ψ and G over the dispatched kernels: `Linear`
//! (torch's nn.Linear), `Block` (Linear → LayerNorm → LeakyReLU) and the
//! attention block of ψ.

use crate::error::Result;
use crate::kernels::{self, Isa};
use crate::nn::weights::WeightFile;

pub const LEAKY_SLOPE: f32 = 0.2;
pub const LN_EPS: f32 = 1e-5;

#[derive(Clone, Debug)]
pub struct Linear {
    pub input: usize,
    pub output: usize,
    weight: kernels::Dense,
    bias: Option<Vec<f32>>,
}

impl Linear {
    pub fn load(w: &mut WeightFile, name: &str, input: usize, output: usize, bias: bool) -> Result<Linear> {
        let weight = kernels::Dense::new(&w.take(&format!("{name}.weight"), &[output, input])?, input);
        let bias = if bias { Some(w.take(&format!("{name}.bias"), &[output])?) } else { None };
        Ok(Linear { input, output, weight, bias })
    }

    /// `y` (rows × output) from `x` (rows × input).
    pub fn forward(&self, isa: Isa, x: &[f32], y: &mut [f32]) {
        kernels::linear(isa, x, &self.weight, self.bias.as_deref(), y);
    }
}

#[derive(Clone, Debug)]
pub struct LayerNorm {
    gamma: Vec<f32>,
    beta: Vec<f32>,
}

impl LayerNorm {
    pub fn load(w: &mut WeightFile, name: &str, width: usize) -> Result<LayerNorm> {
        Ok(LayerNorm { gamma: w.take(&format!("{name}.weight"), &[width])?, beta: w.take(&format!("{name}.bias"), &[width])? })
    }
    /// LayerNorm then LeakyReLU, in one pass (every use in ψ and G is followed by it).
    pub fn forward_leaky(&self, isa: Isa, x: &mut [f32]) {
        kernels::layer_norm_leaky_relu(isa, x, &self.gamma, &self.beta, LN_EPS, LEAKY_SLOPE);
    }
}

/// Linear → LayerNorm → LeakyReLU; tensor names `<name>.linear.*` and `<name>.norm.*`.
#[derive(Clone, Debug)]
pub struct Block {
    pub linear: Linear,
    norm: LayerNorm,
}

impl Block {
    pub fn load(w: &mut WeightFile, name: &str, input: usize, output: usize) -> Result<Block> {
        Ok(Block { linear: Linear::load(w, &format!("{name}.linear"), input, output, true)?, norm: LayerNorm::load(w, &format!("{name}.norm"), output)? })
    }
    pub fn forward(&self, isa: Isa, x: &[f32], y: &mut [f32]) {
        self.linear.forward(isa, x, y);
        self.norm.forward_leaky(isa, y);
    }
}

/// ψ's branch block: dense features Zγ, self-attention Zω over them,
/// `LReLU(LN(Zγ + α·Zω))`, then the mean over tokens.
#[derive(Clone, Debug)]
pub struct AttentionBlock {
    gamma: Linear,
    q: Linear,
    k: Linear,
    v: Linear,
    alpha: f32,
    norm: LayerNorm,
    pub width: usize,
}

impl AttentionBlock {
    pub fn load(w: &mut WeightFile, name: &str, input: usize, width: usize) -> Result<AttentionBlock> {
        Ok(AttentionBlock {
            gamma: Linear::load(w, &format!("{name}.gamma"), input, width, true)?,
            q: Linear::load(w, &format!("{name}.q"), width, width, false)?,
            k: Linear::load(w, &format!("{name}.k"), width, width, false)?,
            v: Linear::load(w, &format!("{name}.v"), width, width, false)?,
            alpha: w.take(&format!("{name}.alpha"), &[1])?[0],
            norm: LayerNorm::load(w, &format!("{name}.norm"), width)?,
            width,
        })
    }

    /// The pooled output of each sample: `tokens` holds samples of `n` tokens (rows × input),
    /// and sample s's `width` values go to `out[s·stride..]`. All samples' dense layers run as
    /// one GEMM each; attention, which mixes tokens, runs sample by sample.
    pub fn forward(&self, isa: Isa, tokens: &[f32], n: usize, out: &mut [f32], stride: usize, ws: &mut AttentionScratch) {
        let rows = tokens.len() / self.gamma.input;
        let d = self.width;
        let zg = sized(&mut ws.zg, rows * d);
        self.gamma.forward(isa, tokens, zg);
        let (q, k, v) = (sized(&mut ws.q, rows * d), sized(&mut ws.k, rows * d), sized(&mut ws.v, rows * d));
        self.q.forward(isa, zg, q);
        self.k.forward(isa, zg, k);
        self.v.forward(isa, zg, v);
        let zw = sized(&mut ws.zw, rows * d);
        kernels::attention(isa, q, k, v, n, d, &mut ws.attention, zw);
        kernels::axpy(isa, self.alpha, zw, zg);
        self.norm.forward_leaky(isa, zg);
        for (zg_s, pooled) in zg.chunks_exact(n * d).zip(out.chunks_mut(stride)) {
            let pooled = &mut pooled[..d];
            pooled.fill(0.0);
            for row in zg_s.chunks_exact(d) {
                kernels::axpy(isa, 1.0 / n as f32, row, pooled);
            }
        }
    }
}

/// The intermediates of [`AttentionBlock::forward`], kept between calls.
#[derive(Clone, Debug, Default)]
pub struct AttentionScratch {
    zg: Vec<f32>,
    q: Vec<f32>,
    k: Vec<f32>,
    v: Vec<f32>,
    zw: Vec<f32>,
    attention: kernels::AttentionWorkspace,
}

/// The first `len` elements of `v`, grown (once) when it is shorter: the workspaces' buffers.
pub fn sized<T: Clone + Default>(v: &mut Vec<T>, len: usize) -> &mut [T] {
    if v.len() < len {
        v.resize(len, T::default());
    }
    &mut v[..len]
}
