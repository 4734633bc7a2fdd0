//! ψ, the aesthetic adjustor network (paper §B): actor and camera branches of
//! attention blocks, fused into the adjustment Δ with C0* = C0 + Δ.

use std::collections::BTreeMap;

use glam::{Quat, Vec3};

use crate::composition::CompositionParams;
use crate::error::{Error, ErrorKind, Result};
use crate::intrinsics::Intrinsics;
use crate::kernels::Isa;
use crate::nn::features::{PSI_GLOBAL_FEATURES, TOKEN_FEATURES, psi_inputs};
use crate::nn::layers::{AttentionBlock, AttentionScratch, Block, Linear, sized};
use crate::nn::weights::WeightFile;
use crate::placement::Placement;
use crate::pose::Pose;
use crate::skeleton::JOINT_COUNT;

/// How the network's six outputs scale to metres and degrees.
pub const PSI_OUTPUT_SCALE: [f32; 6] = [0.5, 0.5, 0.5, 10.0, 10.0, 10.0];

#[derive(Clone, Debug)]
pub struct Psi {
    actor: AttentionBlock,
    camera: AttentionBlock,
    fuse1: Block,
    fuse2: Linear,
    pub metadata: serde_json::Value,
    params: CompositionParams,
}

/// Named intermediate outputs, for the parity tests against PyTorch.
pub type Trace = BTreeMap<String, Vec<f32>>;

impl Psi {
    pub fn from_bytes(bytes: &[u8]) -> Result<Psi> {
        let mut w = WeightFile::parse(bytes, "psi")?;
        let (a, b, f) = (w.size("A")?, w.size("B")?, w.size("F")?);
        let actor = AttentionBlock::load(&mut w, "psi.actor", TOKEN_FEATURES, a)?;
        let camera = AttentionBlock::load(&mut w, "psi.camera", TOKEN_FEATURES, b)?;
        let fuse1 = Block::load(&mut w, "psi.fuse1", a + b + PSI_GLOBAL_FEATURES, f)?;
        let fuse2 = Linear::load(&mut w, "psi.fuse2", f, 6, true)?;
        let metadata = w.finish()?;
        Ok(Psi { actor, camera, fuse1, fuse2, metadata, params: CompositionParams::default() })
    }

    pub fn trained(&self) -> bool {
        self.metadata["trained"].as_bool() == Some(true)
    }

    /// C0* for a pose and a rough camera.
    pub fn adjust(&self, isa: Isa, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> Placement {
        let mut out = [Placement::default()];
        self.run(isa, std::slice::from_ref(pose), std::slice::from_ref(camera), intrinsics, &mut PsiWorkspace::default(), None, &mut out);
        out[0]
    }

    /// As [`Psi::adjust`], refusing a non-finite camera (finite weights can still overflow).
    pub fn adjust_checked(&self, isa: Isa, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> Result<Placement> {
        let mut out = [Placement::default()];
        self.adjust_batch_into(isa, std::slice::from_ref(pose), std::slice::from_ref(camera), intrinsics, &mut PsiWorkspace::default(), &mut out)?;
        Ok(out[0])
    }

    /// ψ for every (pose, camera) pair into `out`, all pairs through each layer together,
    /// refusing a non-finite camera with its index. Allocation-free once `ws` has served a
    /// batch this large.
    pub fn adjust_batch_into(&self, isa: Isa, poses: &[Pose], cameras: &[Placement], intrinsics: &Intrinsics, ws: &mut PsiWorkspace, out: &mut [Placement]) -> Result<()> {
        if poses.len() != cameras.len() || out.len() != poses.len() {
            return Err(Error::length(format!("ψ batch: {} poses, {} cameras and {} outputs; expected one camera and one output per pose", poses.len(), cameras.len(), out.len())));
        }
        self.run(isa, poses, cameras, intrinsics, ws, None, out);
        match out.iter().position(|c| !c.to_array().iter().all(|v| v.is_finite())) {
            None => Ok(()),
            Some(k) => {
                let which = if out.len() == 1 { String::new() } else { format!(" for pair {k}") };
                Err(Error::new(ErrorKind::NonFinite, format!("ψ produced a non-finite camera{which}: its weights overflow on this input")))
            }
        }
    }

    pub fn adjust_traced(&self, isa: Isa, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> (Placement, Trace) {
        let mut trace = Trace::new();
        let mut out = [Placement::default()];
        self.run(isa, std::slice::from_ref(pose), std::slice::from_ref(camera), intrinsics, &mut PsiWorkspace::default(), Some(&mut trace), &mut out);
        (out[0], trace)
    }

    #[allow(clippy::too_many_arguments)]
    fn run(&self, isa: Isa, poses: &[Pose], cameras: &[Placement], intrinsics: &Intrinsics, ws: &mut PsiWorkspace, trace: Option<&mut Trace>, out: &mut [Placement]) {
        let count = poses.len();
        let (aw, bw) = (self.actor.width, self.camera.width);
        let fused_width = aw + bw + PSI_GLOBAL_FEATURES;
        let actor_tokens = sized(&mut ws.actor_tokens, count * JOINT_COUNT * TOKEN_FEATURES);
        let camera_tokens = sized(&mut ws.camera_tokens, count * 6 * TOKEN_FEATURES);
        let fused = sized(&mut ws.fused, count * fused_width);
        let headings = sized(&mut ws.headings, count);
        for (s, (pose, camera)) in poses.iter().zip(cameras).enumerate() {
            let inputs = psi_inputs(pose, camera, intrinsics, &self.params);
            let actor = actor_tokens[s * JOINT_COUNT * TOKEN_FEATURES..].iter_mut().zip(inputs.actor.iter().flatten());
            actor.for_each(|(d, v)| *d = *v);
            let cam = camera_tokens[s * 6 * TOKEN_FEATURES..].iter_mut().zip(inputs.camera.iter().flatten());
            cam.for_each(|(d, v)| *d = *v);
            fused[s * fused_width + aw + bw..(s + 1) * fused_width].copy_from_slice(&inputs.global);
            headings[s] = inputs.frame.heading_deg;
        }
        self.actor.forward(isa, actor_tokens, JOINT_COUNT, fused, fused_width, &mut ws.attention);
        self.camera.forward(isa, camera_tokens, 6, &mut fused[aw..], fused_width, &mut ws.attention);
        let hidden = sized(&mut ws.hidden, count * self.fuse1.linear.output);
        self.fuse1.forward(isa, fused, hidden);
        let y = sized(&mut ws.y, count * 6);
        self.fuse2.forward(isa, hidden, y);
        if let Some(t) = trace {
            t.insert("in.psi.actor".into(), actor_tokens.to_vec());
            t.insert("in.psi.camera".into(), camera_tokens.to_vec());
            t.insert("in.psi.global".into(), fused[aw + bw..].to_vec());
            t.insert("psi.actor".into(), fused[..aw].to_vec());
            t.insert("psi.camera".into(), fused[aw..aw + bw].to_vec());
            t.insert("psi.fuse1".into(), hidden.to_vec());
            t.insert("psi.fuse2".into(), y.to_vec());
        }
        for (((dst, camera), y), heading) in out.iter_mut().zip(cameras).zip(y.chunks_exact(6)).zip(headings.iter()) {
            let delta: [f32; 6] = std::array::from_fn(|i| y[i] * PSI_OUTPUT_SCALE[i]);
            let turn = Quat::from_rotation_y(heading.to_radians());
            *dst = Placement::new(
                camera.position + turn * Vec3::new(delta[0], delta[1], delta[2]),
                camera.yaw + delta[3],
                camera.pitch + delta[4],
                camera.roll + delta[5],
            );
        }
    }
}

/// The scratch of ψ's calls, kept by a handle so a call after the first of its size allocates nothing.
#[derive(Clone, Debug, Default)]
pub struct PsiWorkspace {
    actor_tokens: Vec<f32>,
    camera_tokens: Vec<f32>,
    fused: Vec<f32>,
    headings: Vec<f32>,
    hidden: Vec<f32>,
    y: Vec<f32>,
    attention: AttentionScratch,
}
