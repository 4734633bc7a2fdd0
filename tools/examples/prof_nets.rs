use std::hint::black_box;
use cinecam::director::Emotion;
use cinecam::kernels::Isa;
use cinecam::nn::generator::GeneratorWorkspace;
use cinecam::nn::psi::PsiWorkspace;
use cinecam::placement::Placement;
use cinecam_tools::motion::{ActionFamily, ClipParams, generate_clip};
use cinecam::full_shot::full_shot_camera;
fn main() {
    let which = std::env::args().nth(1).unwrap_or_default();
    let g = cinecam::nn::Generator::from_bytes(&std::fs::read(std::env::var("G").unwrap_or("models/g.safetensors".into())).unwrap()).unwrap();
    let psi = cinecam::nn::Psi::from_bytes(&std::fs::read("models/psi.safetensors").unwrap()).unwrap();
    let i = cinecam::Intrinsics::default();
    let clip = generate_clip(&ClipParams::new(ActionFamily::ALL[0], 1)).unwrap().frames;
    let cam = full_shot_camera(&clip[0], &i, 30.0);
    let isa = Isa::active();
    let mut ws = GeneratorWorkspace::default();
    let mut out = vec![Placement::default(); 150];
    let mut pws = PsiWorkspace::default();
    if which == "gru64" {
        let n = 256;
        let r: Vec<f32> = (0..3 * n * n).map(|i| ((i * 7919 % 1000) as f32 / 1000.0 - 0.5) * 0.12).collect();
        let b: Vec<f32> = vec![0.01; 3 * n];
        let gru = cinecam::kernels::Gru::new(n, n, &r, &r, &b, &b);
        let x: Vec<f32> = (0..150 * 64 * n).map(|i| (i * 31 % 997) as f32 / 997.0 - 0.5).collect();
        let (mut h, mut out) = (vec![0.0; 64 * n], vec![0.0; 150 * 64 * n]);
        let mut ws = cinecam::kernels::GruWorkspace::new(&gru, 150, 64);
        let t = std::time::Instant::now();
        for _ in 0..20 { h.fill(0.0); gru.forward(isa, &x, 64, &mut h, &mut out, &mut ws); }
        eprintln!("{:.1} ms per forward", t.elapsed().as_secs_f64() / 20.0 * 1e3);
        return;
    }
    let t = std::time::Instant::now();
    for k in 0..4000 {
        if which == "batch" {
            let flat: Vec<_> = (0..64).flat_map(|_| clip.iter().copied()).collect();
            let starts = vec![cam; 64];
            let mut outb = vec![Placement::default(); 64 * 150];
            g.generate_batch_into(isa, 150, &flat, &[1.0; 64], &starts, k, &mut ws, &mut outb).unwrap();
            if k == 20 { break; }
        } else if which == "psi" {
            for j in 0..150 { psi.adjust_batch_into(isa, &clip[j..j+1], std::slice::from_ref(&cam), &i, &mut pws, &mut out[..1]).unwrap(); }
        } else {
            g.generate_into(isa, &clip, &Emotion::Constant(1.0), &cam, k, &mut ws, &mut out).unwrap();
        }
        black_box(&out);
    }
    eprintln!("{:.1} µs per call", t.elapsed().as_secs_f64() / 4000.0 * 1e6);
}
