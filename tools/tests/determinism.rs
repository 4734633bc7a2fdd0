//! Determinism claims, one test each (docs/ERRORS.md, "Determinism"):
//! - the exact adjuster (C ABI), the director and the dataset-free generators
//!   (motion clips, random situations, demo scenes, trajectory JSON) give bit-identical
//!   output for the same inputs and seed: twice in one process, on 8 threads at once,
//!   and in a second process (this test binary re-executed);
//! - every kernel agrees with the scalar reference within 1e-5 on every ISA path this
//!   CPU has (`Isa::available()`), and each path is bit-identical with itself run to run;
//! - at the kernel level, the GRU run step by step (streaming) matches the whole-sequence
//!   forward (batch) within 1e-5;
//! - the generator G (C ABI, the embedded trained model): the same seed gives the same bits
//!   (twice, on 8 threads, in a second process), different seeds differ; `cinecam_stream`
//!   pushed frame by frame matches `cinecam_generate` within 1e-5; ψ and G on every ISA path
//!   agree with the scalar path within 1e-4 and are bit-identical with themselves.

use std::process::Command;

use cinecam::director::{DirectorSettings, Emotion, Style, StyleKind, direct};
use cinecam::ffi::cinecam_status::*;
use cinecam::ffi::*;
use cinecam::kernels::{self, Gru, GruWorkspace, Isa};
use cinecam::rng::Rng;

/// FNV-1a over the bit patterns, so "identical" means every bit.
fn hash_f32(values: impl IntoIterator<Item = f32>) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for v in values {
        for b in v.to_bits().to_le_bytes() {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

fn hash_bytes(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3))
}

/// The exact adjuster through the C ABI over 40 random situations.
fn adjust_outputs(seed: u64) -> Vec<f32> {
    let mut adj = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_exact_adjustor_new(std::ptr::null(), &mut adj) }, CINECAM_STATUS_OK);
    let mut out = Vec::new();
    for s in cinecam_tools::sampling::situations(40, seed) {
        let intr: cinecam_intrinsics = (&s.intrinsics).into();
        let (cam, pose) = (s.camera.to_array(), s.pose.to_flat());
        let mut c = [0.0f32; 6];
        let mut r: cinecam_adjust_report = unsafe { std::mem::zeroed() };
        let st = unsafe { cinecam_exact_adjust(adj, &intr, cam.as_ptr(), 6, pose.as_ptr(), 126, c.as_mut_ptr(), 6, &mut r) };
        out.push(st as u32 as f32);
        out.extend(c);
        out.extend([r.rotsft_after_px, r.adjdis_m, r.visacc_pct, r.aesthetic_loss, r.method as f32, r.solved as f32]);
    }
    unsafe { cinecam_exact_adjustor_free(adj) };
    out
}

/// The director over a demo scene with a shaky style, so the seed matters.
fn director_outputs(seed: u64, emotion: f32) -> Vec<f32> {
    let s = cinecam_tools::demo::demo_scene("walking_past").unwrap();
    let start = cinecam::ExactAdjuster::default().adjust(&s.frames[0], &s.camera, &s.intrinsics).unwrap().placement;
    let mut rng = Rng::new(seed);
    let settings = DirectorSettings { style: Style::random(StyleKind::Handheld, &mut rng), seed, ..Default::default() };
    let shot = direct(&s.frames, &Emotion::Constant(emotion), &start, &s.intrinsics, &settings).unwrap();
    shot.cameras.iter().flat_map(|c| c.to_array()).chain(shot.in_transition.iter().map(|b| *b as u8 as f32)).collect()
}

/// Motion clips of every family, random situations and the trajectory JSON of a demo scene.
fn dataset_free_outputs(seed: u64) -> Vec<u64> {
    let mut hashes = Vec::new();
    for family in cinecam_tools::motion::ActionFamily::ALL.iter().copied() {
        let clip = cinecam_tools::motion::generate_clip(&cinecam_tools::motion::ClipParams { family, frames: 60, emotion: 1.3, seed }).unwrap();
        hashes.push(hash_f32(clip.frames.iter().flat_map(|p| p.to_flat())));
    }
    hashes.push(hash_f32(cinecam_tools::sampling::situations(50, seed).iter().flat_map(|s| {
        s.camera.to_array().into_iter().chain(s.pose.to_flat()).chain([s.intrinsics.focal_length_mm])
    })));
    for name in cinecam_tools::demo::DEMO_NAMES {
        let scene = cinecam_tools::demo::demo_scene(name).unwrap();
        let json = scene.to_json();
        hashes.push(hash_bytes(json.as_bytes()));
        // The trajectory JSON through the C ABI.
        let mut h = std::ptr::null_mut();
        assert_eq!(unsafe { cinecam_scene_from_json(json.as_ptr().cast(), json.len(), &mut h) }, CINECAM_STATUS_OK);
        let cams: Vec<f32> = (0..scene.frames.len()).flat_map(|_| scene.camera.to_array()).collect();
        let mut n = 0;
        unsafe { cinecam_trajectory_to_json(h, cams.as_ptr(), cams.len(), std::ptr::null_mut(), 0, &mut n) };
        let mut buf = vec![0u8; n + 1];
        let st = unsafe { cinecam_trajectory_to_json(h, cams.as_ptr(), cams.len(), buf.as_mut_ptr().cast(), buf.len(), &mut n) };
        assert_eq!(st, CINECAM_STATUS_OK);
        hashes.push(hash_bytes(&buf));
        unsafe { cinecam_scene_free(h) };
    }
    hashes
}

fn everything(seed: u64) -> Vec<u64> {
    let mut v = vec![hash_f32(adjust_outputs(seed)), hash_f32(director_outputs(seed, 2.0)), hash_f32(generator_outputs(seed))];
    v.extend(dataset_free_outputs(seed));
    v
}

#[test]
fn adjust_is_bit_identical_across_runs_and_threads() {
    let reference = adjust_outputs(11);
    assert_eq!(reference.len(), 40 * 13);
    assert_eq!(adjust_outputs(11).iter().map(|v| v.to_bits()).collect::<Vec<_>>(), reference.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    let threads: Vec<_> = (0..8).map(|_| std::thread::spawn(|| hash_f32(adjust_outputs(11)))).collect();
    for t in threads {
        assert_eq!(t.join().unwrap(), hash_f32(reference.iter().copied()));
    }
}

#[test]
fn director_is_bit_identical_for_a_seed_and_differs_across_seeds() {
    let a = director_outputs(5, 2.0);
    assert_eq!(hash_f32(director_outputs(5, 2.0)), hash_f32(a.iter().copied()));
    let threads: Vec<_> = (0..4).map(|_| std::thread::spawn(|| hash_f32(director_outputs(5, 2.0)))).collect();
    for t in threads {
        assert_eq!(t.join().unwrap(), hash_f32(a.iter().copied()));
    }
    assert_ne!(hash_f32(director_outputs(6, 2.0)), hash_f32(a.iter().copied()), "the seed must matter for a handheld style");
}

#[test]
fn dataset_free_paths_are_bit_identical_across_runs_and_threads() {
    let reference = dataset_free_outputs(21);
    assert_eq!(dataset_free_outputs(21), reference);
    let threads: Vec<_> = (0..4).map(|_| std::thread::spawn(|| dataset_free_outputs(21))).collect();
    for t in threads {
        assert_eq!(t.join().unwrap(), reference);
    }
}

const CHILD_ENV: &str = "CINECAM_DETERMINISM_CHILD";

/// Run by `a_second_process_gets_the_same_bits` in a fresh process; prints the hashes.
#[test]
fn determinism_child() {
    if std::env::var_os(CHILD_ENV).is_some() {
        println!("HASHES {:?}", everything(31));
    }
}

#[test]
fn a_second_process_gets_the_same_bits() {
    let out = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "determinism_child", "--nocapture", "--test-threads=1"])
        .env(CHILD_ENV, "1")
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let at = text.find("HASHES ").unwrap_or_else(|| panic!("no hashes in {text}"));
    let line = text[at..].lines().next().unwrap();
    assert_eq!(line, format!("HASHES {:?}", everything(31)));
}

// ---------------------------------------------------------------------------
// Kernels across ISA paths

const TOL: f32 = 1e-5;

fn random(rng: &mut Rng, n: usize, scale: f32) -> Vec<f32> {
    (0..n).map(|_| rng.range(-scale, scale)).collect()
}

#[track_caller]
fn close(name: &str, isa: Isa, got: &[f32], want: &[f32]) {
    assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() <= TOL, "{name} on {}: [{i}] {g} vs scalar {w}", isa.path());
    }
}

/// Runs `f` on every available path; checks each against the scalar path and against itself.
fn sweep(name: &str, f: impl Fn(Isa) -> Vec<f32>) {
    let paths = Isa::available();
    assert!(paths.contains(&Isa::SCALAR) && paths.contains(&Isa::PORTABLE));
    let reference = f(Isa::SCALAR);
    for isa in paths {
        let a = f(isa);
        close(name, isa, &a, &reference);
        let b = f(isa);
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{name} on {} is not bit-identical run to run", isa.path());
    }
}

#[test]
fn kernels_agree_across_isa_paths_within_1e5() {
    let mut rng = Rng::new(9);
    // Odd sizes so every path runs its remainder loop too.
    let (rows_few, rows_many, i, o) = (3, 13, 67, 37);
    let w = random(&mut rng, o * i, 1.0 / (i as f32).sqrt());
    let b = random(&mut rng, o, 0.1);
    let dense = kernels::Dense::new(&w, i);
    for rows in [rows_few, rows_many] {
        let x = random(&mut rng, rows * i, 1.0);
        sweep("linear", |isa| {
            let mut y = vec![0.0; rows * o];
            kernels::linear(isa, &x, &dense, Some(&b), &mut y);
            y
        });
    }
    let x = random(&mut rng, 1000, 12.0);
    sweep("sigmoid", |isa| {
        let mut v = x.clone();
        kernels::sigmoid(isa, &mut v);
        v
    });
    sweep("tanh", |isa| {
        let mut v = x.clone();
        kernels::tanh(isa, &mut v);
        v
    });
    sweep("leaky_relu", |isa| {
        let mut v = x.clone();
        kernels::leaky_relu(isa, &mut v, 0.2);
        v
    });
    let soft = random(&mut rng, 77, 5.0);
    sweep("softmax", |isa| {
        let mut v = soft.clone();
        kernels::softmax(isa, &mut v);
        v
    });
    let (gamma, beta) = (random(&mut rng, 45, 1.0), random(&mut rng, 45, 0.5));
    let ln = random(&mut rng, 45 * 3, 3.0);
    sweep("layer_norm", |isa| {
        let mut v = ln.clone();
        kernels::layer_norm(isa, &mut v, &gamma, &beta, 1e-5);
        v
    });
    let (n, d, dv) = (9, 24, 19);
    let (q, k, v) = (random(&mut rng, n * d, 1.0), random(&mut rng, n * d, 1.0), random(&mut rng, n * dv, 1.0));
    sweep("attention", |isa| {
        let mut out = vec![0.0; n * dv];
        kernels::attention(isa, &q, &k, &v, n, d, &mut kernels::AttentionWorkspace::default(), &mut out);
        out
    });
    let gru = test_gru(&mut rng, 21, 33);
    let (steps, batch) = (17, 2);
    let xs = random(&mut rng, steps * batch * 21, 1.0);
    sweep("gru.forward", |isa| {
        let mut h = vec![0.0; batch * 33];
        let mut out = vec![0.0; steps * batch * 33];
        let mut ws = GruWorkspace::new(&gru, steps, batch);
        gru.forward(isa, &xs, batch, &mut h, &mut out, &mut ws);
        out
    });
}

fn test_gru(rng: &mut Rng, input: usize, hidden: usize) -> Gru {
    let s = 1.0 / (hidden as f32).sqrt();
    Gru::new(
        input,
        hidden,
        &random(rng, 3 * hidden * input, s),
        &random(rng, 3 * hidden * hidden, s),
        &random(rng, 3 * hidden, s),
        &random(rng, 3 * hidden, s),
    )
}

#[test]
fn gru_streaming_matches_batch_within_1e5_on_every_path() {
    let mut rng = Rng::new(12);
    let (input, hidden, steps, batch) = (19, 31, 40, 3);
    let gru = test_gru(&mut rng, input, hidden);
    let xs = random(&mut rng, steps * batch * input, 1.0);
    for isa in Isa::available() {
        let mut h = vec![0.0; batch * hidden];
        let mut out = vec![0.0; steps * batch * hidden];
        let mut ws = GruWorkspace::new(&gru, steps, batch);
        gru.forward(isa, &xs, batch, &mut h, &mut out, &mut ws);
        let mut hs = vec![0.0; batch * hidden];
        let mut ws1 = GruWorkspace::new(&gru, 1, batch);
        for t in 0..steps {
            gru.step(isa, &xs[t * batch * input..][..batch * input], &mut hs, &mut ws1);
            close("gru.step vs forward", isa, &hs, &out[t * batch * hidden..][..batch * hidden]);
        }
        close("gru final state", isa, &hs, &h);
    }
}

// ---------------------------------------------------------------------------
// G and ψ (the embedded trained models).

struct Shot {
    intr: cinecam_intrinsics,
    camera: [f32; 6],
    motion: Vec<f32>,
    frames: usize,
    rust_motion: Vec<cinecam::Pose>,
    rust_camera: cinecam::Placement,
    rust_intr: cinecam::Intrinsics,
}

fn shot() -> Shot {
    let s = cinecam_tools::demo::demo_scene("walking_past").unwrap();
    let frames = s.frames.len().min(90);
    let motion: Vec<f32> = s.frames[..frames].iter().flat_map(|p| p.to_flat()).collect();
    Shot {
        intr: (&s.intrinsics).into(),
        camera: s.camera.to_array(),
        motion,
        frames,
        rust_motion: s.frames[..frames].to_vec(),
        rust_camera: s.camera,
        rust_intr: s.intrinsics,
    }
}

fn default_g() -> *mut cinecam_generator {
    let mut g = std::ptr::null_mut();
    assert_eq!(unsafe { cinecam_generator_new_default(&mut g) }, CINECAM_STATUS_OK);
    g
}

/// `cinecam_generate` on the shot with a per-frame emotion curve and seed `seed`.
fn generate_c(g: *const cinecam_generator, s: &Shot, seed: u64, flags: u32) -> Vec<f32> {
    let emotion: Vec<f32> = (0..s.frames).map(|t| 0.4 + 2.0 * t as f32 / s.frames as f32).collect();
    let mut out = vec![0.0f32; s.frames * 6];
    let st = unsafe {
        cinecam_generate(g, std::ptr::null(), &s.intr, s.motion.as_ptr(), s.motion.len(), emotion.as_ptr(), emotion.len(), s.camera.as_ptr(), 6, seed, flags, out.as_mut_ptr(), out.len())
    };
    assert_eq!(st, CINECAM_STATUS_OK);
    out
}

fn generator_outputs(seed: u64) -> Vec<f32> {
    let s = shot();
    let g = default_g();
    let mut out = generate_c(g, &s, seed, 0);
    out.extend(generate_c(g, &s, seed, CINECAM_GENERATE_ADJUST));
    unsafe { cinecam_generator_free(g) };
    out
}

#[test]
fn generator_is_bit_identical_for_a_seed_across_runs_and_threads_and_differs_across_seeds() {
    let reference = generator_outputs(21);
    assert!(reference.iter().all(|v| v.is_finite()));
    let h = hash_f32(reference.iter().copied());
    assert_eq!(hash_f32(generator_outputs(21)), h);
    let threads: Vec<_> = (0..8).map(|_| std::thread::spawn(|| hash_f32(generator_outputs(21)))).collect();
    for t in threads {
        assert_eq!(t.join().unwrap(), h);
    }
    // With noise (noise_std > 0 in the metadata, 0.05 for the shipped G) another seed gives
    // another trajectory; without, the seed has no effect.
    let noise_std = cinecam::nn::defaults::default_generator().unwrap().metadata["noise_std"].as_f64().unwrap_or(0.0);
    assert_eq!(hash_f32(generator_outputs(22)) != h, noise_std > 0.0, "noise_std {noise_std}");
    // The batch export: shot k uses seed + k, the same bits as cinecam_generate with that seed,
    // whatever the number of threads.
    let s = shot();
    let g = default_g();
    let one = |seed: u64| {
        let mut out = vec![0.0f32; s.frames * 6];
        let st = unsafe { cinecam_generate(g, std::ptr::null(), &s.intr, s.motion.as_ptr(), s.motion.len(), [1.5f32].as_ptr(), 1, s.camera.as_ptr(), 6, seed, 0, out.as_mut_ptr(), out.len()) };
        assert_eq!(st, CINECAM_STATUS_OK);
        out
    };
    let batch = 3;
    let motion: Vec<f32> = (0..batch).flat_map(|_| s.motion.iter().copied()).collect();
    let cams: Vec<f32> = (0..batch).flat_map(|_| s.camera).collect();
    let expected: Vec<f32> = (0..batch as u64).flat_map(|k| one(40 + k)).collect();
    for threads in [1u32, 2, 3] {
        let mut out = vec![0.0f32; batch * s.frames * 6];
        let st = unsafe {
            cinecam_generate_batch(g, std::ptr::null(), &s.intr, batch, s.frames, motion.as_ptr(), motion.len(), [1.5f32; 3].as_ptr(), 3, cams.as_ptr(), cams.len(), 40, 0, threads, out.as_mut_ptr(), out.len())
        };
        assert_eq!(st, CINECAM_STATUS_OK);
        assert_eq!(hash_f32(out), hash_f32(expected.iter().copied()), "generate_batch on {threads} threads");
    }
    unsafe { cinecam_generator_free(g) };
}

#[test]
fn generator_streaming_matches_batch_within_1e5() {
    let s = shot();
    let g = default_g();
    for seed in [0u64, 5] {
        for e in [0.3f32, 1.0, 2.7] {
            let mut batch = vec![0.0f32; s.frames * 6];
            let st = unsafe { cinecam_generate(g, std::ptr::null(), &s.intr, s.motion.as_ptr(), s.motion.len(), [e].as_ptr(), 1, s.camera.as_ptr(), 6, seed, 0, batch.as_mut_ptr(), batch.len()) };
            assert_eq!(st, CINECAM_STATUS_OK);
            let mut stream = std::ptr::null_mut();
            assert_eq!(unsafe { cinecam_stream_new(g, s.camera.as_ptr(), 6, e, seed, &mut stream) }, CINECAM_STATUS_OK);
            for pass in 0..2 {
                for t in 0..s.frames {
                    let mut c = [0.0f32; 6];
                    assert_eq!(unsafe { cinecam_stream_push(stream, s.motion[t * 126..].as_ptr(), 126, c.as_mut_ptr(), 6) }, CINECAM_STATUS_OK);
                    for (a, b) in c.iter().zip(&batch[t * 6..t * 6 + 6]) {
                        assert!((a - b).abs() <= 1e-5 * (1.0 + b.abs()), "seed {seed} E {e} pass {pass} frame {t}: stream {a} vs batch {b}");
                    }
                }
                // After a reset the stream is a new shot with the same seed: the same again.
                assert_eq!(unsafe { cinecam_stream_reset(stream) }, CINECAM_STATUS_OK);
            }
            unsafe { cinecam_stream_free(stream) };
        }
    }
    unsafe { cinecam_generator_free(g) };
    // The same claim on every ISA path through the Rust API.
    let model = std::sync::Arc::new(cinecam::nn::defaults::default_generator().unwrap());
    for isa in Isa::available() {
        let batch = model.generate(isa, &s.rust_motion, &Emotion::Constant(1.3), &s.rust_camera, 9).unwrap();
        let mut stream = cinecam::nn::GeneratorStream::new(model.clone(), isa, s.rust_camera, 1.3, 9).unwrap();
        for (t, (p, b)) in s.rust_motion.iter().zip(&batch).enumerate() {
            let c = stream.push(p).unwrap().to_array();
            for (a, b) in c.iter().zip(b.to_array()) {
                assert!((a - b).abs() <= 1e-5 * (1.0 + b.abs()), "{} frame {t}: stream {a} vs batch {b}", isa.path());
            }
        }
    }
}

#[test]
fn generator_and_adjustor_agree_across_isa_paths_within_1e4() {
    let s = shot();
    let g = cinecam::nn::defaults::default_generator().unwrap();
    let psi = cinecam::nn::defaults::default_psi().unwrap();
    let paths = Isa::available();
    assert!(paths.contains(&Isa::SCALAR) && paths.contains(&Isa::PORTABLE));
    let run = |isa: Isa| -> Vec<f32> {
        let mut out: Vec<f32> = g.generate(isa, &s.rust_motion, &Emotion::Constant(1.7), &s.rust_camera, 3).unwrap().iter().flat_map(|c| c.to_array()).collect();
        for p in s.rust_motion.iter().step_by(10) {
            out.extend(psi.adjust(isa, p, &s.rust_camera, &s.rust_intr).to_array());
        }
        out
    };
    let reference = run(Isa::SCALAR);
    assert!(reference.iter().all(|v| v.is_finite()));
    for isa in paths {
        let a = run(isa);
        for (i, (x, r)) in a.iter().zip(&reference).enumerate() {
            assert!((x - r).abs() <= 1e-4 * (1.0 + r.abs()), "{} [{i}]: {x} vs scalar {r}", isa.path());
        }
        let b = run(isa);
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{} is not bit-identical run to run", isa.path());
    }
    println!("ISA paths checked: {:?}", Isa::available().iter().map(|i| i.path()).collect::<Vec<_>>());
}
