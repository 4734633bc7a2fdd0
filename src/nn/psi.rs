//! ψ, the aesthetic adjustor network (paper §B): actor and camera branches of
//! attention blocks, fused into the adjustment Δ with C0* = C0 + Δ.

use std::collections::BTreeMap;

use glam::{Quat, Vec3};

use crate::composition::CompositionParams;
use crate::error::Result;
use crate::intrinsics::Intrinsics;
use crate::kernels::Isa;
use crate::nn::features::{PSI_GLOBAL_FEATURES, TOKEN_FEATURES, psi_inputs};
use crate::nn::layers::{AttentionBlock, Block, Linear};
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
        self.run(isa, pose, camera, intrinsics, None)
    }

    /// As [`Psi::adjust`], refusing a non-finite camera (finite weights can still overflow).
    pub fn adjust_checked(&self, isa: Isa, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> Result<Placement> {
        let c = self.adjust(isa, pose, camera, intrinsics);
        if c.to_array().iter().all(|v| v.is_finite()) {
            Ok(c)
        } else {
            Err(crate::error::Error::new(crate::error::ErrorKind::NonFinite, "ψ produced a non-finite camera: its weights overflow on this input"))
        }
    }

    pub fn adjust_traced(&self, isa: Isa, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics) -> (Placement, Trace) {
        let mut trace = Trace::new();
        let out = self.run(isa, pose, camera, intrinsics, Some(&mut trace));
        (out, trace)
    }

    fn run(&self, isa: Isa, pose: &Pose, camera: &Placement, intrinsics: &Intrinsics, mut trace: Option<&mut Trace>) -> Placement {
        let inputs = psi_inputs(pose, camera, intrinsics, &self.params);
        let actor_tokens: Vec<f32> = inputs.actor.iter().flatten().copied().collect();
        let camera_tokens: Vec<f32> = inputs.camera.iter().flatten().copied().collect();
        debug_assert_eq!(actor_tokens.len(), JOINT_COUNT * TOKEN_FEATURES);
        let mut fused = vec![0.0; self.actor.width + self.camera.width + PSI_GLOBAL_FEATURES];
        let (a, rest) = fused.split_at_mut(self.actor.width);
        let (b, g) = rest.split_at_mut(self.camera.width);
        self.actor.forward(isa, &actor_tokens, a);
        self.camera.forward(isa, &camera_tokens, b);
        g.copy_from_slice(&inputs.global);
        let mut hidden = vec![0.0; self.fuse1.linear.output];
        self.fuse1.forward(isa, &fused, &mut hidden);
        let mut y = [0.0; 6];
        self.fuse2.forward(isa, &hidden, &mut y);
        if let Some(t) = trace.as_deref_mut() {
            t.insert("in.psi.actor".into(), actor_tokens);
            t.insert("in.psi.camera".into(), camera_tokens);
            t.insert("in.psi.global".into(), inputs.global.to_vec());
            t.insert("psi.actor".into(), fused[..self.actor.width].to_vec());
            t.insert("psi.camera".into(), fused[self.actor.width..self.actor.width + self.camera.width].to_vec());
            t.insert("psi.fuse1".into(), hidden.clone());
            t.insert("psi.fuse2".into(), y.to_vec());
        }
        let delta: [f32; 6] = std::array::from_fn(|i| y[i] * PSI_OUTPUT_SCALE[i]);
        let turn = Quat::from_rotation_y(inputs.frame.heading_deg.to_radians());
        Placement::new(
            camera.position + turn * Vec3::new(delta[0], delta[1], delta[2]),
            camera.yaw + delta[3],
            camera.pitch + delta[4],
            camera.roll + delta[5],
        )
    }
}
