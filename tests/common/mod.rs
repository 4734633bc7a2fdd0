//! Test support: weight files with random (untrained) weights for the shapes of
//! docs/MODELS.md, so the runtime's plumbing is tested without trained models.
//! They are marked `"trained": false` and never used as defaults.

#![allow(dead_code)]

use std::collections::HashMap;

use cinecam::rng::Rng;
use safetensors::tensor::TensorView;

pub struct Sizes {
    pub p: usize,
    pub l: usize,
    pub h: usize,
    pub k: usize,
}

pub const SMALL_G: Sizes = Sizes { p: 8, l: 16, h: 12, k: 8 };

fn block(t: &mut Vec<(String, Vec<usize>)>, name: &str, input: usize, output: usize) {
    t.push((format!("{name}.linear.weight"), vec![output, input]));
    t.push((format!("{name}.linear.bias"), vec![output]));
    t.push((format!("{name}.norm.weight"), vec![output]));
    t.push((format!("{name}.norm.bias"), vec![output]));
}

pub fn g_tensors(s: &Sizes) -> Vec<(String, Vec<usize>)> {
    let mut t = Vec::new();
    for (name, joints) in [("head", 2), ("arms", 8), ("torso", 3), ("legs", 8)] {
        block(&mut t, &format!("g.enc.{name}"), joints * 9, s.p);
    }
    block(&mut t, "g.enc.latent", 4 * s.p, s.l);
    t.push(("g.enc.saliency.weight".into(), vec![s.l, 4 * s.p]));
    t.push(("g.enc.saliency.bias".into(), vec![s.l]));
    block(&mut t, "g.dec.input", 387, s.l);
    t.push(("g.dec.gru.weight_ih_l0".into(), vec![3 * s.h, s.l + 1]));
    t.push(("g.dec.gru.weight_hh_l0".into(), vec![3 * s.h, s.h]));
    t.push(("g.dec.gru.bias_ih_l0".into(), vec![3 * s.h]));
    t.push(("g.dec.gru.bias_hh_l0".into(), vec![3 * s.h]));
    t.push(("g.dec.head1.weight".into(), vec![s.k, s.h]));
    t.push(("g.dec.head1.bias".into(), vec![s.k]));
    t.push(("g.dec.head2.weight".into(), vec![6, s.k]));
    t.push(("g.dec.head2.bias".into(), vec![6]));
    for (name, n) in [("m_mean", 189), ("m_std", 189), ("v_std", 189), ("c_mean", 9), ("c_std", 9), ("out_std", 6)] {
        t.push((format!("g.norm.{name}"), vec![n]));
    }
    t
}

pub fn psi_tensors(a: usize, b: usize, f: usize) -> Vec<(String, Vec<usize>)> {
    let mut t = Vec::new();
    for (name, d) in [("psi.actor", a), ("psi.camera", b)] {
        t.push((format!("{name}.gamma.weight"), vec![d, 8]));
        t.push((format!("{name}.gamma.bias"), vec![d]));
        for m in ["q", "k", "v"] {
            t.push((format!("{name}.{m}.weight"), vec![d, d]));
        }
        t.push((format!("{name}.alpha"), vec![1]));
        t.push((format!("{name}.norm.weight"), vec![d]));
        t.push((format!("{name}.norm.bias"), vec![d]));
    }
    block(&mut t, "psi.fuse1", a + b + 10, f);
    t.push(("psi.fuse2.weight".into(), vec![6, f]));
    t.push(("psi.fuse2.bias".into(), vec![6]));
    t
}

/// Random values: stds positive, LayerNorm gains near 1, weights ~ U(±1/√fan_in).
fn values(name: &str, shape: &[usize], rng: &mut Rng) -> Vec<f32> {
    let n: usize = shape.iter().product();
    let fan_in = *shape.last().unwrap_or(&1) as f32;
    (0..n)
        .map(|_| {
            if name.ends_with("std") {
                rng.range(0.5, 2.0)
            } else if name.contains(".norm.weight") {
                rng.range(0.8, 1.2)
            } else {
                rng.range(-1.0, 1.0) / fan_in.sqrt()
            }
        })
        .collect()
}

pub fn weight_file(model: &str, sizes: serde_json::Value, tensors: &[(String, Vec<usize>)], noise_std: f32, seed: u64) -> Vec<u8> {
    weight_file_with(model, sizes, tensors, noise_std, seed, serde_json::json!({}))
}

/// As [`weight_file`], with `extra` merged into the metadata (e.g. G's `output_frame`).
pub fn weight_file_with(model: &str, sizes: serde_json::Value, tensors: &[(String, Vec<usize>)], noise_std: f32, seed: u64, extra: serde_json::Value) -> Vec<u8> {
    let mut rng = Rng::new(seed);
    let data: Vec<(String, Vec<usize>, Vec<u8>)> = tensors
        .iter()
        .map(|(name, shape)| (name.clone(), shape.clone(), values(name, shape, &mut rng).iter().flat_map(|v| v.to_le_bytes()).collect()))
        .collect();
    let views: Vec<(String, TensorView)> =
        data.iter().map(|(n, s, b)| (n.clone(), TensorView::new(safetensors::Dtype::F32, s.clone(), b).unwrap())).collect();
    let mut meta = serde_json::json!({
        "format": "cinecam-weights", "version": 1, "model": model, "sizes": sizes,
        "skeleton": "unity-humanoid-21", "conventions": 1, "fps": 30, "emotion_range": [0.05, 3.0],
        "noise_std": noise_std, "trained": false, "provenance": {"data": "random test weights"}
    });
    if let (Some(m), Some(e)) = (meta.as_object_mut(), extra.as_object()) {
        m.extend(e.clone());
    }
    let info = HashMap::from([("cinecam".to_string(), meta.to_string())]);
    safetensors::tensor::serialize(views, Some(info)).unwrap()
}

pub fn random_g(noise_std: f32, seed: u64) -> Vec<u8> {
    random_g_with(noise_std, seed, serde_json::json!({}))
}

pub fn random_g_with(noise_std: f32, seed: u64, extra: serde_json::Value) -> Vec<u8> {
    let s = SMALL_G;
    weight_file_with("g", serde_json::json!({"P": s.p, "L": s.l, "H": s.h, "K": s.k}), &g_tensors(&s), noise_std, seed, extra)
}

pub fn random_psi(seed: u64) -> Vec<u8> {
    weight_file("psi", serde_json::json!({"A": 12, "B": 8, "F": 16}), &psi_tensors(12, 8, 16), 0.0, seed)
}
