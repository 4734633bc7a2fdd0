//! The Rust runtime against PyTorch: tests/fixtures/golden_*.safetensors hold
//! random weights, inputs, and every layer's output computed by
//! training/cinecam_train (`python -m cinecam_train golden`). Every ISA path
//! must agree layer by layer to 1e-5 (absolute, or relative to magnitudes
//! above 1, since cameras in degrees carry ~1e-5 of f32 rounding on their own).

use std::collections::HashMap;
use std::path::Path;

use cinecam::director::Emotion;
use cinecam::kernels::Isa;
use cinecam::nn::{Generator, Psi};
use cinecam::pose::motion_from_flat;
use cinecam::{GateFit, Intrinsics, Placement};
use safetensors::SafeTensors;
use safetensors::tensor::TensorView;

const TOLERANCE: f32 = 1e-5;

struct Golden {
    tensors: HashMap<String, Vec<f32>>,
    /// The weights alone, re-serialised as a weight file the runtime loads.
    weights: Vec<u8>,
}

fn golden(name: &str) -> Golden {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name);
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let st = SafeTensors::deserialize(&bytes).unwrap();
    let (_, header) = SafeTensors::read_metadata(&bytes).unwrap();
    let mut tensors = HashMap::new();
    let mut raw = Vec::new();
    for (n, view) in st.tensors() {
        let data: Vec<f32> = view.data().chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
        if !n.starts_with("in.") && !n.starts_with("out.") {
            raw.push((n.clone(), view.shape().to_vec(), view.data().to_vec()));
        }
        tensors.insert(n, data);
    }
    let views: Vec<(String, TensorView)> = raw.iter().map(|(n, s, d)| (n.clone(), TensorView::new(safetensors::Dtype::F32, s.clone(), d).unwrap())).collect();
    let weights = safetensors::tensor::serialize(views, header.metadata().clone()).unwrap();
    Golden { tensors, weights }
}

fn close(what: &str, isa: Isa, ours: &[f32], theirs: &[f32]) {
    assert_eq!(ours.len(), theirs.len(), "{what}: length");
    let (mut worst, mut at) = (0.0f32, 0);
    for (i, (a, b)) in ours.iter().zip(theirs).enumerate() {
        let err = (a - b).abs() / b.abs().max(1.0);
        if err > worst {
            (worst, at) = (err, i);
        }
    }
    assert!(worst <= TOLERANCE, "{what} on {:?}: error {worst:e} at {at} (ours {}, torch {})", isa.path(), ours[at], theirs[at]);
}

/// Columns `range` of every row of a row-major matrix with `width` columns.
fn columns(m: &[f32], width: usize, range: std::ops::Range<usize>) -> Vec<f32> {
    m.chunks_exact(width).flat_map(|r| r[range.clone()].to_vec()).collect()
}

#[test]
fn generator_matches_pytorch_layer_by_layer_on_every_path() {
    let g = golden("golden_g.safetensors");
    let model = Generator::from_bytes(&g.weights).unwrap();
    let t = &g.tensors;
    let motion = motion_from_flat(&t["in.motion"], "in.motion").unwrap();
    let c0 = &t["in.c0_star"];
    let start = Placement::from_array([c0[0], c0[1], c0[2], c0[3], c0[4], c0[5]]);
    let emotion = Emotion::PerFrame(t["in.emotion"].clone());
    for isa in Isa::available() {
        let (cams, trace) = model.generate_with_noise(isa, &motion, &emotion, &start, &t["in.noise"]).unwrap();
        let dec = &trace["in.g.dec"];
        close("features.v", isa, &columns(dec, 387, 0..189), &t["out.g.features.v"]);
        close("features.m", isa, &columns(dec, 387, 189..378), &t["out.g.features.m"]);
        close("features.c", isa, &columns(dec, 387, 378..387), &t["out.g.features.c"]);
        close("features.d", isa, &trace["in.g.d"], &t["out.g.features.d"]);
        close("features.e", isa, &trace["in.g.e"], &t["out.g.features.e"]);
        for layer in ["g.enc.head", "g.enc.arms", "g.enc.torso", "g.enc.legs", "g.enc.latent", "g.enc.saliency", "g.dec.input", "g.dec.gru", "g.dec.head1", "g.dec.head2"] {
            close(layer, isa, &trace[layer], &t[&format!("out.{layer}")]);
        }
        close("g.dec.mixed", isa, &columns(&trace["g.dec.x"], 65, 0..64), &t["out.g.dec.mixed"]);
        let flat: Vec<f32> = cams.iter().flat_map(|c| c.to_array()).collect();
        close("cameras", isa, &flat, &t["out.g.cameras"]);
    }
}

fn intrinsics(v: &[f32]) -> Intrinsics {
    Intrinsics {
        focal_length_mm: v[0],
        sensor_width_mm: v[1],
        sensor_height_mm: v[2],
        width_px: v[3] as u32,
        height_px: v[4] as u32,
        gate_fit: GateFit::from_u32(v[5] as u32).unwrap(),
        near_clip_m: v[6],
    }
}

#[test]
fn adjustor_matches_pytorch_layer_by_layer_on_every_path() {
    let g = golden("golden_psi.safetensors");
    let model = Psi::from_bytes(&g.weights).unwrap();
    let t = &g.tensors;
    let i = intrinsics(&t["in.intrinsics"]);
    let poses = motion_from_flat(&t["in.pose"], "in.pose").unwrap();
    for isa in Isa::available() {
        for (k, pose) in poses.iter().enumerate() {
            let c = &t["in.camera"][k * 6..k * 6 + 6];
            let camera = Placement::from_array([c[0], c[1], c[2], c[3], c[4], c[5]]);
            let (star, trace) = model.adjust_traced(isa, pose, &camera, &i);
            let row = |name: &str, width: usize| t[name][k * width..(k + 1) * width].to_vec();
            close("features.actor", isa, &trace["in.psi.actor"], &row("out.psi.features.actor", 21 * 8));
            close("features.camera", isa, &trace["in.psi.camera"], &row("out.psi.features.camera", 6 * 8));
            close("features.globals", isa, &trace["in.psi.global"], &row("out.psi.features.globals", 10));
            close("psi.actor", isa, &trace["psi.actor"], &row("out.psi.actor", 32));
            close("psi.camera", isa, &trace["psi.camera"], &row("out.psi.camera", 16));
            close("psi.fuse1", isa, &trace["psi.fuse1"], &row("out.psi.fuse1", 64));
            close("psi.fuse2", isa, &trace["psi.fuse2"], &row("out.psi.fuse2", 6));
            close("camera_star", isa, &star.to_array(), &row("out.psi.camera_star", 6));
        }
    }
}

#[test]
fn golden_files_are_not_trained_models() {
    for name in ["golden_g.safetensors", "golden_psi.safetensors"] {
        let g = golden(name);
        let trained = if name.contains("_g") { Generator::from_bytes(&g.weights).unwrap().trained() } else { Psi::from_bytes(&g.weights).unwrap().trained() };
        assert!(!trained, "{name} must be marked untrained");
    }
}
