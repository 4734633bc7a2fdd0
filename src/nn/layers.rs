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
    weight: Vec<f32>,
    bias: Option<Vec<f32>>,
}

impl Linear {
    pub fn load(w: &mut WeightFile, name: &str, input: usize, output: usize, bias: bool) -> Result<Linear> {
        let weight = w.take(&format!("{name}.weight"), &[output, input])?;
        let bias = if bias { Some(w.take(&format!("{name}.bias"), &[output])?) } else { None };
        Ok(Linear { input, output, weight, bias })
    }

    /// `y` (rows × output) from `x` (rows × input).
    pub fn forward(&self, isa: Isa, x: &[f32], y: &mut [f32]) {
        kernels::linear(isa, x, &self.weight, self.bias.as_deref(), self.input, y);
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
    pub fn forward(&self, isa: Isa, x: &mut [f32]) {
        kernels::layer_norm(isa, x, &self.gamma, &self.beta, LN_EPS);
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
        self.norm.forward(isa, y);
        kernels::leaky_relu(isa, y, LEAKY_SLOPE);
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

    /// Pooled output (width) for `tokens` (n × input).
    pub fn forward(&self, isa: Isa, tokens: &[f32], pooled: &mut [f32]) {
        let n = tokens.len() / self.gamma.input;
        let d = self.width;
        let mut zg = vec![0.0; n * d];
        self.gamma.forward(isa, tokens, &mut zg);
        let (mut q, mut k, mut v) = (vec![0.0; n * d], vec![0.0; n * d], vec![0.0; n * d]);
        self.q.forward(isa, &zg, &mut q);
        self.k.forward(isa, &zg, &mut k);
        self.v.forward(isa, &zg, &mut v);
        let mut zw = vec![0.0; n * d];
        let mut scores = vec![0.0; n];
        kernels::attention(isa, &q, &k, &v, d, &mut scores, &mut zw);
        kernels::axpy(isa, self.alpha, &zw, &mut zg);
        self.norm.forward(isa, &mut zg);
        kernels::leaky_relu(isa, &mut zg, LEAKY_SLOPE);
        pooled.fill(0.0);
        for row in zg.chunks_exact(d) {
            kernels::axpy(isa, 1.0 / n as f32, row, pooled);
        }
    }
}
