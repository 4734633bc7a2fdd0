//! `cinecam eval paper`: the paper's ablation tables and immersion studies
//! (§Ablation study, §Quantitative evaluation of immersion) on cinecam's
//! held-out test sets and the real-motion set, with the trained weights.
//!
//! - Table I: ψ and its variants against the exact adjustment on the ψ test split.
//! - Table II: read from the weight files' provenance (the metrics the
//!   PyTorch training run recorded with its trajectory autoencoder), not recomputed.
//! - Spatial immersion: Hausdorff distance between normalised actor and camera
//!   velocity ([`stats::spatial_hd`]), E = 1.
//! - Emotional immersion: PCC, SRCC, KRCC of the mean f_amp against E, per screenplay, averaged.
//! - Aesthetic immersion: whole-shot composition statistics (replacing the unavailable AVA model).
//! - Latency of each model on one thread.
//!
//! Everything is single-threaded and seeded, so a rerun prints the same
//! quality figures (timings vary with the machine).

pub mod data;
pub mod stats;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use cinecam::adjust::ExactAdjuster;
use crate::baselines::{YuSettings, burelli, yu};
use cinecam::composition::{self, CompositionParams};
use cinecam::director::{DirectorSettings, Emotion, direct};
use cinecam::error::{Error, Result};
use crate::eval::director::{EMOTIONS, FramingStats, framing_stats};
use cinecam::intrinsics::Intrinsics;
use cinecam::kernels::Isa;
use cinecam::metrics::{adjustment_metrics, mean_amplitude};
use cinecam::nn::{Generator, Psi};
use cinecam::placement::Placement;
use cinecam::pose::Pose;
use crate::preview::{self, PreviewOptions, plot};
use cinecam::scene::Scene;
use data::{Loaded, PsiCase, Screenplay};
use stats::{Correlations, spatial_hd};

pub const BEGIN_MARKER: &str = "<!-- paper-eval:begin -->";
pub const END_MARKER: &str = "<!-- paper-eval:end -->";

/// What to evaluate and where things are.
#[derive(Clone, Debug)]
pub struct PaperConfig {
    /// Weight files (layout: [`data::find_model`]); `models/` by default.
    pub models: PathBuf,
    /// Where missing weight files are looked for next (`models/`).
    pub fallback_models: PathBuf,
    /// Cache of the test sets (`target/eval-data`): `psi/`, `g/`, `real/`.
    pub data: PathBuf,
    /// `../shared/mocap` (bandai-1 for the real set, cmu for the G set).
    pub mocap: PathBuf,
    /// Where the figures go (none: no figures).
    pub img: Option<PathBuf>,
    /// How the Markdown links to `img` (e.g. `img` from docs/RESULTS.md).
    pub img_link: String,
    /// ψ test pairs for Table I.
    pub psi_test: usize,
    /// Synthetic G test screenplays for the spatial and emotion studies.
    pub synthetic: usize,
}

impl Default for PaperConfig {
    fn default() -> Self {
        PaperConfig {
            models: PathBuf::from("models"),
            fallback_models: PathBuf::from("models"),
            data: PathBuf::from("target/eval-data"),
            mocap: PathBuf::from("../shared/mocap"),
            img: Some(PathBuf::from("docs/img")),
            img_link: "img".into(),
            psi_test: 10_000,
            synthetic: 200,
        }
    }
}

/// Progress of a long evaluation: named stages of known length.
pub trait Progress {
    fn stage(&mut self, what: &str, total: u64);
    fn set(&mut self, done: u64);
    /// The current stage's length changed (a dataset build reports it as it goes).
    fn length(&mut self, _total: u64) {}
}

/// Reports nothing.
pub struct Quiet;

impl Progress for Quiet {
    fn stage(&mut self, _: &str, _: u64) {}
    fn set(&mut self, _: u64) {}
}

/// The whole-shot composition statistics of the aesthetic study, every frame counted
/// (no transition is excluded, so all systems are measured alike).
pub fn aesthetic_stats(motion: &[Pose], cameras: &[Placement], intrinsics: &Intrinsics) -> FramingStats {
    framing_stats(motion, cameras, &vec![false; cameras.len()], intrinsics)
}

/// Replaces the text between the markers of `document` with `section`, or appends
/// the markers and the section at the end; nothing outside the markers changes.
pub fn replace_section(document: &str, section: &str) -> String {
    let block = format!("{BEGIN_MARKER}\n{}\n{END_MARKER}", section.trim_end());
    match (document.find(BEGIN_MARKER), document.find(END_MARKER)) {
        (Some(b), Some(e)) if e > b => format!("{}{block}{}", &document[..b], &document[e + END_MARKER.len()..]),
        _ => {
            let sep = if document.is_empty() || document.ends_with("\n\n") {
                ""
            } else if document.ends_with('\n') {
                "\n"
            } else {
                "\n\n"
            };
            format!("{document}{sep}{block}\n")
        }
    }
}

// ---------------------------------------------------------------- systems

/// A camera system under test, run from a start camera at a constant E.
#[derive(Clone, Copy)]
enum System<'a> {
    G(&'a Generator),
    Burelli,
    Yu,
    Director,
}

/// Median of a list of timings.
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

#[derive(Default)]
struct Timings(BTreeMap<&'static str, Vec<f64>>);

impl Timings {
    fn add(&mut self, key: &'static str, seconds: f64) {
        self.0.entry(key).or_default().push(seconds);
    }
    fn median(&mut self, key: &str) -> Option<f64> {
        self.0.get_mut(key).filter(|v| !v.is_empty()).map(|v| median(v))
    }
}

fn shoot(system: System, timing: &'static str, t: &mut Timings, sp: &Screenplay, start: &Placement, e: f32, seed: u64) -> Result<Vec<Placement>> {
    let clock = Instant::now();
    let out = match system {
        System::G(g) => g.generate(Isa::active(), &sp.motion, &Emotion::Constant(e), start, seed),
        System::Burelli => burelli(&sp.motion, start, &sp.intrinsics),
        System::Yu => yu(&sp.motion, start, &sp.intrinsics, &YuSettings::default()),
        System::Director => {
            let settings = DirectorSettings { seed, ..DirectorSettings::default() };
            direct(&sp.motion, &Emotion::Constant(e), start, &sp.intrinsics, &settings).map(|s| s.cameras)
        }
    }
    .map_err(|err| err.context(&sp.name))?;
    t.add(timing, clock.elapsed().as_secs_f64());
    Ok(out)
}

// ---------------------------------------------------------------- results

/// One row of Table I.
#[derive(Clone, Debug)]
pub struct AdjustRow {
    pub name: String,
    pub file: Option<PathBuf>,
    pub paper: &'static str,
    pub rotsft_mean_px: f64,
    pub rotsft_median_px: f64,
    pub adjdis_m: f64,
    pub visacc_pct: f64,
    /// Pairs whose adjusted camera shows no joint at all (excluded from the RoTSft mean).
    pub no_centre_pct: f64,
    pub median_us: f64,
}

#[derive(Clone, Debug)]
pub struct SpatialRow {
    pub system: String,
    pub mean: f64,
    pub std: f64,
    pub median: f64,
}

#[derive(Clone, Debug)]
pub struct SpatialSet {
    pub set: String,
    pub screenplays: usize,
    pub rows: Vec<SpatialRow>,
}

#[derive(Clone, Debug)]
pub struct EmotionRow {
    pub system: String,
    pub paper: Option<[f64; 3]>,
    pub mean: Correlations,
    /// Mean over screenplays of mean C'_amp at each E.
    pub curve: [f64; 5],
    pub increasing: usize,
}

#[derive(Clone, Debug)]
pub struct EmotionSet {
    pub set: String,
    pub screenplays: usize,
    pub rows: Vec<EmotionRow>,
}

#[derive(Clone, Debug)]
pub struct AestheticRow {
    pub system: String,
    pub mean_rotsft_px: f64,
    pub on_third_pct: f64,
    pub fully_on_frame_pct: f64,
    pub centre_on_frame_pct: f64,
    /// Fully on frame over the screenplays whose exact C0* shows every joint at frame 0.
    pub fully_on_frame_full_start_pct: f64,
}

#[derive(Clone, Debug)]
pub struct AestheticSet {
    pub set: String,
    pub screenplays: usize,
    /// Screenplays whose exact C0* shows every joint at frame 0 (a full shot).
    pub full_start: usize,
    pub rows: Vec<AestheticRow>,
}

#[derive(Clone, Debug)]
pub struct GMetricsRow {
    pub name: String,
    pub file: Option<PathBuf>,
    pub paper: Option<[f64; 4]>,
    /// MSE, CosD_A, LPIPS-like, FID-like as the training run recorded them.
    pub metrics: Option<[f64; 4]>,
    pub note: String,
}

#[derive(Clone, Debug, Default)]
pub struct PaperReport {
    pub isa: String,
    pub notes: Vec<String>,
    pub psi_pairs: usize,
    pub table1: Vec<AdjustRow>,
    pub table2: Vec<GMetricsRow>,
    pub spatial: Vec<SpatialSet>,
    pub emotion: Vec<EmotionSet>,
    pub aesthetic: Vec<AestheticSet>,
    /// (model, median latency in ms, what it was measured on).
    pub latency: Vec<(String, f64, String)>,
    pub figures: Vec<(String, String)>,
    pub data_seconds: f64,
    pub wall_seconds: f64,
}

// ---------------------------------------------------------------- models

struct Models {
    psi_variants: Vec<(&'static str, &'static str, Loaded<Psi>)>,
    shipped_psi: Option<Loaded<Psi>>,
    g: Loaded<Generator>,
    plaincam: Option<Loaded<Generator>>,
    emocam: Option<Loaded<Generator>>,
    table2: Vec<GMetricsRow>,
}

fn locate(cfg: &PaperConfig, name: &str, notes: &mut Vec<String>) -> Option<PathBuf> {
    data::find_model(&cfg.models, name).or_else(|| {
        let p = data::find_model(&cfg.fallback_models, name);
        if let Some(p) = &p {
            notes.push(format!("{name}: not under {}, using {}", cfg.models.display(), p.display()));
        }
        p
    })
}

fn load_models(cfg: &PaperConfig, notes: &mut Vec<String>) -> Result<Models> {
    let mut psi_variants = Vec::new();
    let psi_names: [(&str, &str, &str); 3] = [
        ("psi_no_adj_vis", "ψ w/o L_adj & L_vis", "97.8 / 0.7860 / 46.11 %"),
        ("psi_no_vis", "ψ w/o L_vis", "116.0 / 0.1191 / 47.87 %"),
        ("psi", "ψ", "129.5 / 0.1473 / 71.08 %"),
    ];
    for (file, label, paper) in psi_names {
        match locate(cfg, file, notes) {
            Some(p) => psi_variants.push((label, paper, data::load_psi(&p)?)),
            None => notes.push(format!("ψ variant {file}: no weight file found; row left out")),
        }
    }
    // The shipped ψ is DIR/psi.safetensors (models/ ships the distilled one); a run directory has psi_distill.
    let shipped = [cfg.models.join("psi.safetensors"), cfg.models.join("psi").join("psi_distill").join("psi_distill.safetensors")]
        .into_iter()
        .find(|p| p.is_file())
        .or_else(|| Some(cfg.fallback_models.join("psi.safetensors")).filter(|p| p.is_file()));
    let shipped_psi = shipped.map(|p| data::load_psi(&p)).transpose()?;
    let g_path = [cfg.models.join("g.safetensors"), cfg.models.join("g").join("g.safetensors")]
        .into_iter()
        .find(|p| p.is_file())
        .or_else(|| Some(cfg.fallback_models.join("g.safetensors")).filter(|p| p.is_file()))
        .ok_or_else(|| Error::invalid(format!("no G weight file (g.safetensors) under {} or {}", cfg.models.display(), cfg.fallback_models.display())))?;
    let g = data::load_g(&g_path)?;
    let optional = |name: &str, notes: &mut Vec<String>| -> Result<Option<Loaded<Generator>>> {
        match locate(cfg, name, notes) {
            Some(p) => data::load_g(&p).map(Some),
            None => {
                notes.push(format!("{name}: no weight file found; left out"));
                Ok(None)
            }
        }
    };
    let plaincam = optional("plaincam", notes)?;
    let emocam = optional("emocam", notes)?;
    let paper_g: [(&str, &str, [f64; 4]); 4] = [
        ("pretrain", "Pretrain (L_mse + TV)", [0.0082, 0.2935, 0.0510, 0.0702]),
        ("g_no_feat_shp", "G w/o L_feat & L_shp", [0.0149, 0.2569, 0.0477, 0.0739]),
        ("g_no_shp", "G w/o L_shp", [0.0135, 0.2509, 0.0385, 0.0681]),
        ("g", "G", [0.0124, 0.2380, 0.0405, 0.0634]),
    ];
    let mut table2 = Vec::new();
    let extra: [(&str, &str); 2] = [("emocam", "EmoCam (no L_shp)"), ("plaincam", "PlainCam (no emotion variance)")];
    let rows = paper_g.iter().map(|(f, l, p)| (*f, *l, Some(*p))).chain(extra.iter().map(|(f, l)| (*f, *l, None)));
    for (file, label, paper) in rows {
        let path = if file == "g" { Some(g.path.clone()) } else { locate(cfg, file, notes) };
        let metadata = match &path {
            Some(p) => Some(data::load_g(p)?.model.metadata),
            None => None,
        };
        let m = metadata.as_ref().map(|m| &m["provenance"]["metrics"]);
        let metrics = m.and_then(|m| {
            let v: Vec<f64> = ["mse", "cosd_a", "lpips_like", "fid_like"].iter().filter_map(|k| m[*k].as_f64()).collect();
            <[f64; 4]>::try_from(v).ok()
        });
        let mut note = String::new();
        if let Some(m) = m {
            if let Some(s) = m["same_as"].as_str() {
                note = format!("same weights as {s}");
            }
            if let Some(n) = m["test_windows"].as_u64() {
                note = if note.is_empty() { format!("{n} test windows") } else { format!("{note}; {n} test windows") };
            }
        }
        table2.push(GMetricsRow { name: label.into(), file: path, paper, metrics, note });
    }
    Ok(Models { psi_variants, shipped_psi, g, plaincam, emocam, table2 })
}

// ---------------------------------------------------------------- studies

fn table1(models: &Models, cases: &[PsiCase], progress: &mut dyn Progress) -> Result<Vec<AdjustRow>> {
    let params = CompositionParams::default();
    let isa = Isa::active();
    let befores: Vec<_> = cases.iter().map(|c| composition::evaluate(&c.pose, &c.camera, &c.intrinsics, &params)).collect();
    let mut rows = Vec::new();
    // Original: no adjustment.
    {
        let mut d: Vec<f64> = befores.iter().filter_map(|b| b.rotsft_px).map(f64::from).collect();
        let mean = d.iter().sum::<f64>() / d.len().max(1) as f64;
        rows.push(AdjustRow {
            name: "Original (C0, no adjustment)".into(),
            file: None,
            paper: "412.4 / n/a / n/a",
            rotsft_mean_px: mean,
            rotsft_median_px: median(&mut d),
            adjdis_m: f64::NAN,
            visacc_pct: f64::NAN,
            no_centre_pct: 100.0 * (cases.len() - d.len()) as f64 / cases.len().max(1) as f64,
            median_us: f64::NAN,
        });
    }
    let mut psis: Vec<(String, &'static str, &Loaded<Psi>)> = models.psi_variants.iter().map(|(l, p, m)| (l.to_string(), *p, m)).collect();
    if let Some(s) = &models.shipped_psi {
        let variant = data::variant_of(&s.model.metadata).unwrap_or("?");
        psis.push((format!("ψ shipped ({}: {variant})", s.path.file_name().map_or(String::new(), |f| f.to_string_lossy().into_owned())), "–", s));
    }
    let exact = ExactAdjuster::default();
    let total = (psis.len() + 1) as u64 * cases.len() as u64;
    progress.stage("Table I: ψ variants and the exact adjustment", total);
    let mut done = 0u64;
    let mut measure = |adjust: &mut dyn FnMut(&PsiCase) -> Placement, name: String, paper: &'static str, file: Option<PathBuf>, done: &mut u64| {
        let (mut d, mut times) = (Vec::with_capacity(cases.len()), Vec::with_capacity(cases.len()));
        let (mut adjdis, mut visacc, mut none) = (0.0f64, 0.0f64, 0usize);
        for (c, before) in cases.iter().zip(&befores) {
            let clock = Instant::now();
            let after = adjust(c);
            times.push(clock.elapsed().as_secs_f64() * 1e6);
            let ac = composition::evaluate(&c.pose, &after, &c.intrinsics, &params);
            let m = adjustment_metrics(&c.camera, before, &after, &ac, c.intrinsics.width_px);
            match m.rotsft_after_px {
                Some(x) => d.push(f64::from(x)),
                None => none += 1,
            }
            adjdis += f64::from(m.adjdis_m);
            visacc += f64::from(m.visacc_pct);
            *done += 1;
            if *done % 256 == 0 {
                progress.set(*done);
            }
        }
        let n = cases.len().max(1) as f64;
        AdjustRow {
            name,
            file,
            paper,
            rotsft_mean_px: d.iter().sum::<f64>() / d.len().max(1) as f64,
            rotsft_median_px: median(&mut d),
            adjdis_m: adjdis / n,
            visacc_pct: visacc / n,
            no_centre_pct: 100.0 * none as f64 / n,
            median_us: median(&mut times),
        }
    };
    for (name, paper, psi) in psis {
        let mut f = |c: &PsiCase| psi.model.adjust(isa, &c.pose, &c.camera, &c.intrinsics);
        rows.push(measure(&mut f, name, paper, Some(psi.path.clone()), &mut done));
    }
    let mut f = |c: &PsiCase| exact.adjust(&c.pose, &c.camera, &c.intrinsics).map(|a| a.placement).unwrap_or(c.camera);
    rows.push(measure(&mut f, "exact adjustment (ExactAdjuster)".into(), "–", None, &mut done));
    Ok(rows)
}

fn spread(v: &[f64]) -> (f64, f64, f64) {
    let n = v.len().max(1) as f64;
    let mean = v.iter().sum::<f64>() / n;
    let std = (v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt();
    let mut s = v.to_vec();
    (mean, std, median(&mut s))
}

fn spatial(set: &str, screenplays: &[Screenplay], g: &Generator, t: &mut Timings, progress: &mut dyn Progress) -> Result<SpatialSet> {
    let systems: [(&str, &'static str, System); 4] =
        [("G", "G", System::G(g)), ("Burelli et al.", "Burelli", System::Burelli), ("Yu et al.", "Yu", System::Yu), ("director", "director", System::Director)];
    progress.stage(&format!("spatial immersion ({set})"), (screenplays.len() * systems.len()) as u64);
    let mut rows = Vec::new();
    for (k, (name, key, system)) in systems.iter().enumerate() {
        let mut hd = Vec::with_capacity(screenplays.len());
        for (i, sp) in screenplays.iter().enumerate() {
            let cams = shoot(*system, key, t, sp, &sp.c0_star, 1.0, i as u64)?;
            hd.push(f64::from(spatial_hd(&sp.motion, &cams)));
            progress.set((k * screenplays.len() + i + 1) as u64);
        }
        let (mean, std, med) = spread(&hd);
        rows.push(SpatialRow { system: name.to_string(), mean, std, median: med });
    }
    Ok(SpatialSet { set: set.into(), screenplays: screenplays.len(), rows })
}

fn emotion(set: &str, screenplays: &[Screenplay], models: &Models, t: &mut Timings, progress: &mut dyn Progress) -> Result<EmotionSet> {
    let mut systems: Vec<(&str, &'static str, System, Option<[f64; 3]>)> = Vec::new();
    if let Some(m) = &models.plaincam {
        systems.push(("PlainCam", "PlainCam", System::G(&m.model), Some([0.7748, 0.7822, 0.7607])));
    }
    if let Some(m) = &models.emocam {
        systems.push(("EmoCam", "EmoCam", System::G(&m.model), Some([0.8017, 0.8112, 0.7652])));
    }
    systems.push(("G", "G", System::G(&models.g.model), Some([0.9235, 0.9356, 0.9153])));
    systems.push(("director", "director", System::Director, None));
    progress.stage(&format!("emotional immersion ({set})"), (screenplays.len() * systems.len()) as u64);
    let mut rows = Vec::new();
    for (k, (name, key, system, paper)) in systems.iter().enumerate() {
        let (mut all, mut curve, mut increasing) = (Vec::new(), [0.0f64; 5], 0usize);
        for (i, sp) in screenplays.iter().enumerate() {
            let mut amp = [0.0f32; 5];
            for (a, e) in amp.iter_mut().zip(EMOTIONS) {
                *a = mean_amplitude(&shoot(*system, key, t, sp, &sp.c0_star, e, i as u64)?);
            }
            all.push(Correlations::of(&EMOTIONS, &amp));
            for (c, a) in curve.iter_mut().zip(amp) {
                *c += f64::from(a) / screenplays.len() as f64;
            }
            increasing += usize::from(amp.windows(2).all(|w| w[1] > w[0]));
            progress.set((k * screenplays.len() + i + 1) as u64);
        }
        rows.push(EmotionRow { system: name.to_string(), paper: *paper, mean: Correlations::mean(&all), curve, increasing });
    }
    Ok(EmotionSet { set: set.into(), screenplays: screenplays.len(), rows })
}

fn aesthetic(set: &str, screenplays: &[Screenplay], models: &Models, t: &mut Timings, progress: &mut dyn Progress) -> Result<AestheticSet> {
    let isa = Isa::active();
    let psi = models.shipped_psi.as_ref().or(models.psi_variants.last().map(|v| &v.2));
    let psi_start = |sp: &Screenplay| psi.map(|p| p.model.adjust(isa, &sp.motion[0], &sp.c0, &sp.intrinsics));
    #[derive(Clone, Copy)]
    enum Start {
        Exact,
        Psi,
    }
    let mut systems: Vec<(&str, &'static str, System, Start)> = vec![
        ("Yu et al. (from exact C0*)", "Yu", System::Yu, Start::Exact),
        ("Burelli et al. (from exact C0*)", "Burelli", System::Burelli, Start::Exact),
        ("director (from exact C0*)", "director", System::Director, Start::Exact),
    ];
    if psi.is_some() {
        systems.push(("G from ψ's C0* (full system Υ)", "G", System::G(&models.g.model), Start::Psi));
    }
    systems.push(("G from exact C0*", "G", System::G(&models.g.model), Start::Exact));
    progress.stage(&format!("aesthetic immersion ({set})"), (screenplays.len() * systems.len()) as u64);
    let params = CompositionParams::default();
    let full_start: Vec<bool> =
        screenplays.iter().map(|sp| composition::evaluate(&sp.motion[0], &sp.c0_star, &sp.intrinsics, &params).visible.iter().all(|v| *v)).collect();
    let mut rows = Vec::new();
    for (k, (name, key, system, start)) in systems.iter().enumerate() {
        let (mut rot, mut third, mut full, mut centre, mut frames) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0usize);
        let (mut full_kept, mut full_frames) = (0.0f64, 0usize);
        for (i, sp) in screenplays.iter().enumerate() {
            let c0 = match start {
                Start::Exact => sp.c0_star,
                Start::Psi => psi_start(sp).unwrap_or(sp.c0_star),
            };
            let cams = shoot(*system, key, t, sp, &c0, 1.0, i as u64)?;
            let s = aesthetic_stats(&sp.motion, &cams, &sp.intrinsics);
            let n = cams.len() as f64;
            rot += f64::from(s.mean_rotsft_px) * n;
            third += f64::from(s.on_third) * n;
            full += f64::from(s.fully_on_frame) * n;
            centre += f64::from(s.centre_on_frame) * n;
            frames += cams.len();
            if full_start[i] {
                full_kept += f64::from(s.fully_on_frame) * n;
                full_frames += cams.len();
            }
            progress.set((k * screenplays.len() + i + 1) as u64);
        }
        let n = frames.max(1) as f64;
        rows.push(AestheticRow {
            system: name.to_string(),
            mean_rotsft_px: rot / n,
            on_third_pct: 100.0 * third / n,
            fully_on_frame_pct: 100.0 * full / n,
            centre_on_frame_pct: 100.0 * centre / n,
            fully_on_frame_full_start_pct: if full_frames == 0 { f64::NAN } else { 100.0 * full_kept / full_frames as f64 },
        });
    }
    Ok(AestheticSet { set: set.into(), screenplays: screenplays.len(), full_start: full_start.iter().filter(|f| **f).count(), rows })
}

fn previews(cfg: &PaperConfig, img: &Path, screenplays: &[Screenplay], g: &Generator, t: &mut Timings, report: &mut PaperReport) -> Result<()> {
    for (k, sp) in screenplays.iter().take(2).enumerate() {
        let mut rows: Vec<(&str, Vec<Placement>)> = Vec::new();
        let systems: [(&str, &'static str, System); 4] =
            [("G", "G", System::G(g)), ("Burelli", "Burelli", System::Burelli), ("Yu", "Yu", System::Yu), ("director", "director", System::Director)];
        for (name, key, system) in systems {
            rows.push((name, shoot(system, key, t, sp, &sp.c0_star, 1.0, k as u64)?));
        }
        let mut scene = Scene::from_motion(&sp.name, sp.motion.clone(), 30.0, 1.0)?;
        scene.intrinsics = sp.intrinsics;
        scene.camera = sp.c0_star;
        let traj: Vec<(&str, &[Placement])> = rows.iter().map(|(n, c)| (*n, c.as_slice())).collect();
        let options = PreviewOptions { cell_width: 256, ..PreviewOptions::default() };
        let sheet = preview::side_by_side(&scene, &traj, 30, &options)?;
        let file = format!("screenplay_{}.png", k + 1);
        preview::save_png(&sheet.image, &img.join(&file))?;
        report.figures.push((format!("{}/{file}", cfg.img_link), format!("Screenplay {}: {} (E = 1), every 30th frame", k + 1, sp.name)));
    }
    Ok(())
}

/// Runs the whole evaluation.
pub fn run(cfg: &PaperConfig, progress: &mut dyn Progress) -> Result<PaperReport> {
    let wall = Instant::now();
    let mut report = PaperReport { isa: Isa::active().path().name().to_string(), ..Default::default() };
    let mut notes = Vec::new();
    let models = load_models(cfg, &mut notes)?;
    report.table2 = models.table2.clone();

    // Data (built into the cache on first use).
    let data_clock = Instant::now();
    let mocap = cfg.mocap.is_dir().then_some(cfg.mocap.as_path());
    let psi_cases = {
        progress.stage("data: ψ test split", 1);
        data::psi_test(&cfg.data, cfg.psi_test, &mut notes, &mut |d, t| {
            progress.length(t as u64);
            progress.set(d as u64);
        })?
    };
    let synthetic = {
        progress.stage("data: G test split", 1);
        data::g_test(&cfg.data, mocap.filter(|m| m.join("cmu").is_dir()), cfg.synthetic, &mut notes, &mut |d, t| {
            progress.length(t as u64);
            progress.set(d as u64);
        })?
    };
    let (real_spatial, real_aesthetic) = match mocap.filter(|m| m.join("bandai-1").is_dir()) {
        Some(m) => {
            progress.stage("data: real-motion set", 1);
            data::real_sets(&cfg.data, m, &mut notes, &mut |d, t| {
                progress.length(t as u64);
                progress.set(d as u64);
            })?
        }
        None => {
            notes.push(format!("{}: no bandai-1 motion; the real-motion studies are left out", cfg.mocap.display()));
            (Vec::new(), Vec::new())
        }
    };
    report.data_seconds = data_clock.elapsed().as_secs_f64();

    report.psi_pairs = psi_cases.len();
    report.table1 = table1(&models, &psi_cases, progress)?;

    let mut t = Timings::default();
    let g = &models.g.model;
    if !real_spatial.is_empty() {
        report.spatial.push(spatial("real (bandai-1)", &real_spatial, g, &mut t, progress)?);
    }
    report.spatial.push(spatial("synthetic (G test split)", &synthetic, g, &mut t, progress)?);
    if !real_spatial.is_empty() {
        report.emotion.push(emotion("real (bandai-1)", &real_spatial, &models, &mut t, progress)?);
    }
    report.emotion.push(emotion("synthetic (G test split)", &synthetic, &models, &mut t, progress)?);
    if !real_aesthetic.is_empty() {
        report.aesthetic.push(aesthetic("real (bandai-1), aesthetic screenplays", &real_aesthetic, &models, &mut t, progress)?);
    }
    report.aesthetic.push(aesthetic("synthetic (G test split)", &synthetic, &models, &mut t, progress)?);

    if let Some(img) = &cfg.img {
        progress.stage("figures", 1);
        std::fs::create_dir_all(img).map_err(|e| Error::invalid(format!("{}: {e}", img.display())))?;
        let systems: Vec<String> = report.spatial[0].rows.iter().map(|r| r.system.clone()).collect();
        let chart = plot::BarChart {
            title: "Spatial immersion: HD of normalised actor vs camera velocity (lower is better)".into(),
            x_label: "test set".into(),
            y_label: "mean HD".into(),
            groups: report.spatial.iter().map(|s| format!("{} ({})", s.set, s.screenplays)).collect(),
            series: systems.iter().map(|name| (name.clone(), report.spatial.iter().map(|s| s.rows.iter().find(|r| &r.system == name).map_or(f32::NAN, |r| r.mean as f32)).collect())).collect(),
        };
        preview::save_png(&chart.render(1100, 650), &img.join("spatial_hd.png"))?;
        report.figures.push((format!("{}/spatial_hd.png", cfg.img_link), "Spatial immersion (HD, lower is better)".into()));
        let e = &report.emotion[0];
        let chart = plot::LineChart {
            title: format!("Mean C'_amp against E ({}, {} screenplays)", e.set, e.screenplays),
            x_label: "emotion E".into(),
            y_label: "mean f_amp (m, deg per frame)".into(),
            series: e.rows.iter().map(|r| (r.system.clone(), EMOTIONS.iter().zip(r.curve).map(|(x, y)| (*x, y as f32)).collect())).collect(),
        };
        preview::save_png(&chart.render(1100, 650), &img.join("emotion_amplitude.png"))?;
        report.figures.push((format!("{}/emotion_amplitude.png", cfg.img_link), "Mean amplitude against E".into()));
        let sheets = if real_spatial.len() >= 2 { &real_spatial } else { &synthetic };
        previews(cfg, img, sheets, g, &mut t, &mut report)?;
    }

    // Latency, one thread, next to the quality figure each model earned.
    let row = |name: &str| report.table1.iter().find(|r| r.name.starts_with(name)).cloned();
    if let Some(r) = row("ψ shipped").or_else(|| row("ψ")) {
        report.latency.push(("ψ adjust (shipped)".into(), r.median_us / 1e3, format!("RoTSft {:.1} px, AdjDis {:.3} m, VisAcc {:.1} %", r.rotsft_mean_px, r.adjdis_m, r.visacc_pct)));
    }
    if let Some(r) = row("exact") {
        report.latency.push(("exact adjustment".into(), r.median_us / 1e3, format!("RoTSft {:.1} px, AdjDis {:.3} m, VisAcc {:.1} %", r.rotsft_mean_px, r.adjdis_m, r.visacc_pct)));
    }
    let hd = |sys: &str| report.spatial.first().and_then(|s| s.rows.iter().find(|r| r.system == sys)).map(|r| r.mean);
    let pcc = |sys: &str| report.emotion.first().and_then(|s| s.rows.iter().find(|r| r.system == sys)).map(|r| r.mean.pcc);
    let quality = |sys: &str| {
        let mut q = Vec::new();
        if let Some(h) = hd(sys) {
            q.push(format!("HD {h:.3}"));
        }
        if let Some(p) = pcc(sys) {
            q.push(format!("PCC {p:.3}"));
        }
        q.join(", ")
    };
    for (key, label, sys) in [
        ("G", "G generate (150-frame shot)", "G"),
        ("PlainCam", "PlainCam generate", "PlainCam"),
        ("EmoCam", "EmoCam generate", "EmoCam"),
        ("director", "director (150-frame shot)", "director"),
        ("Yu", "Yu et al. (150-frame shot)", "Yu et al."),
        ("Burelli", "Burelli et al. (150-frame shot)", "Burelli et al."),
    ] {
        if let Some(ms) = t.median(key) {
            report.latency.push((label.into(), ms * 1e3, quality(sys)));
        }
    }
    report.notes = notes;
    report.wall_seconds = wall.elapsed().as_secs_f64();
    Ok(report)
}

// ---------------------------------------------------------------- Markdown

fn verdict(hit: bool) -> &'static str {
    if hit { "**hit**" } else { "**missed**" }
}

fn num(v: f64, digits: usize) -> String {
    if v.is_finite() { format!("{v:.digits$}") } else { "n/a".into() }
}

impl PaperReport {
    fn spatial_row(&self, set: usize, sys: &str) -> Option<&SpatialRow> {
        self.spatial.get(set).and_then(|s| s.rows.iter().find(|r| r.system == sys))
    }

    /// The "Paper evaluation" section of docs/RESULTS.md.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let mut targets: Vec<String> = Vec::new();
        s += "## Paper evaluation (`cinecam eval paper`)\n\n";
        s += "```sh\ncargo run --release -- eval paper --write docs/RESULTS.md --img docs/img\n```\n\n";
        s += &format!(
            "Regenerated by the command above (this section only, between the `paper-eval` markers). This run: {:.0} s wall \
             ({:.0} s of it building or reading the test sets in the `--data` cache, which uses every core), the evaluation itself on one thread, kernels `{}`. Every figure below is \
             computed in Rust on the runtime except Table II. Seeds are fixed: a rerun gives the same quality figures.\n\n",
            self.wall_seconds, self.data_seconds, self.isa
        );
        for n in &self.notes {
            s += &format!("- {n}\n");
        }
        s += "\n";

        // Table I
        s += &format!(
            "### Table I — aesthetic adjustment (ψ test split, {} held-out pairs)\n\n\
             The ψ set with the training run's seed (0); its split hashes the candidate index, so these pairs are held out of \
             the 200,000-pair training set. RoTSft is the distance (px, 1920×1080) from the body centre to its Algorithm 1 \
             line, averaged over pairs whose adjusted camera still shows a joint (the share that shows none is its own column); \
             AdjDis the camera's move (m); VisAcc the share of joints whose on/off-frame state is unchanged. The Original row is \
             smaller than the paper's 412.4 px because cinecam's rough cameras are aimed near the actor (99.4 % pass the validity \
             filter, the paper's 48 %; docs/DATA.md).\n\n",
            self.psi_pairs
        );
        s += "| model | RoTSft mean (px) | RoTSft median (px) | AdjDis (m) | VisAcc (%) | no joint on frame (%) | median time (µs, 1 thread) | paper: RoTSft / AdjDis / VisAcc |\n|---|---|---|---|---|---|---|---|\n";
        for r in &self.table1 {
            s += &format!(
                "| {} | {} | {} | {} | {} | {} | {} | {} |\n",
                r.name,
                num(r.rotsft_mean_px, 1),
                num(r.rotsft_median_px, 1),
                num(r.adjdis_m, 4),
                num(r.visacc_pct, 2),
                num(r.no_centre_pct, 2),
                num(r.median_us, 1),
                r.paper
            );
        }
        let shipped = self.table1.iter().find(|r| r.name.starts_with("ψ shipped")).or_else(|| self.table1.iter().rev().find(|r| r.name == "ψ"));
        if let Some(r) = shipped {
            let hit = r.rotsft_mean_px <= 25.0 && r.adjdis_m <= 0.10 && r.visacc_pct >= 95.0;
            let line = format!(
                "ψ: RoTSft ≤ 25 px with AdjDis ≤ 0.10 m and VisAcc ≥ 95 % — {} ({}: RoTSft {:.1} px, AdjDis {:.4} m, VisAcc {:.2} %)",
                verdict(hit),
                r.name,
                r.rotsft_mean_px,
                r.adjdis_m,
                r.visacc_pct
            );
            s += &format!("\nTarget: {line}.");
            if !hit {
                let exact = self.table1.iter().find(|r| r.name.starts_with("exact"));
                if let Some(e) = exact {
                    s += &format!(
                        " The exact adjustment reaches RoTSft {:.1} px, AdjDis {:.4} m, VisAcc {:.2} % on the same pairs in {:.0} µs; the network \
                         trades precision for a fixed, small cost.",
                        e.rotsft_mean_px, e.adjdis_m, e.visacc_pct, e.median_us
                    );
                }
            }
            s += "\n\n";
            targets.push(line);
        }

        // Table II
        s += "### Table II — trajectory synthesis (from the training run, not recomputed here)\n\n\
              These four metrics need the trajectory autoencoder that exists only in the PyTorch package \
              (`training/cinecam_train/models.py::TrajectoryAE`, `losses.py::g_metrics`), so they are **read from the weight files' \
              provenance metadata** (`provenance.metrics`, the same numbers as the run's `metrics.json`), as recorded by \
              `python -m cinecam_train all --preset cpu` (or `python -m cinecam_train g --preset cpu --out DIR`) on the G test split, \
              normalised trajectories. MSE is on normalised camera features, CosD_A the cosine distance of f_amp, LPIPS-like and \
              FID-like use the autoencoder's layers/latents in place of VGG features; the scales are not the paper's, only the \
              ordering is comparable.\n\n";
        s += "| model | MSE | CosD_A | LPIPS-like | FID-like | paper: MSE / CosD_A / LPIPS / FID | note |\n|---|---|---|---|---|---|---|\n";
        for r in &self.table2 {
            let m = r.metrics.map_or(["–".to_string(), "–".into(), "–".into(), "–".into()], |m| [num(m[0], 4), num(m[1], 4), num(m[2], 4), num(m[3], 3)]);
            let p = r.paper.map_or("–".to_string(), |p| format!("{:.4} / {:.4} / {:.4} / {:.4}", p[0], p[1], p[2], p[3]));
            s += &format!("| {} | {} | {} | {} | {} | {} | {} |\n", r.name, m[0], m[1], m[2], m[3], p, r.note);
        }
        let four: Vec<&GMetricsRow> = self.table2.iter().filter(|r| r.paper.is_some()).collect();
        if let Some(g) = four.iter().find(|r| r.name == "G").and_then(|r| r.metrics) {
            let best = |k: usize| four.iter().filter_map(|r| r.metrics).all(|m| g[k] <= m[k] + 1e-12);
            let (cos, fid) = (best(1), best(3));
            let line = format!(
                "Table II ordering (full G best on CosD_A and FID-like) — {} (G CosD_A {:.4}, FID-like {:.3}; best on CosD_A: {}, on FID-like: {})",
                verdict(cos && fid),
                g[1],
                g[3],
                if cos { "yes" } else { "no" },
                if fid { "yes" } else { "no" }
            );
            let cos: Vec<f64> = four.iter().filter_map(|r| r.metrics.map(|m| m[1])).collect();
            let span = cos.iter().copied().fold(f64::NEG_INFINITY, f64::max) - cos.iter().copied().fold(f64::INFINITY, f64::min);
            s += &format!(
                "\nTarget: {line}. The four variants' CosD_A values span {span:.4} (the paper's span 0.0555), so a lead this small says little about shape.\n\n"
            );
            targets.push(line);
        }

        // Spatial
        s += "### Spatial immersion (paper Fig. \"spatial\")\n\n\
              Each system shoots each screenplay from its C0* at E = 1. Z_s^a: per frame t = 1..T−1, the mean over the 21 joints \
              of the joint's velocity (position difference in m/frame, and the wrap-safe difference of its world yaw, pitch, roll in \
              deg/frame); Z_s^c: the camera's velocity on the same six axes. Both are (T−1)×6 = 149×6; each of the six columns is \
              min–max normalised to [0, 1] over the shot (a column with range < 1e-6, e.g. a camera that never turns, becomes 0), \
              and HD is the symmetric Hausdorff distance between the two sets of 149 points in R^6 (Euclidean). Mean ± std over \
              screenplays (median in brackets). The paper gives HD only as a bar chart, without numbers. Director: default style \
              (steady follow), seed = screenplay index; G: noise seed = screenplay index.\n\n";
        if !self.spatial.is_empty() {
            s += "| system |";
            for set in &self.spatial {
                s += &format!(" {} ({} screenplays) |", set.set, set.screenplays);
            }
            s += "\n|---|";
            s += &"---|".repeat(self.spatial.len());
            s += "\n";
            for (k, r) in self.spatial[0].rows.iter().enumerate() {
                s += &format!("| {} |", r.system);
                for set in &self.spatial {
                    let x = &set.rows[k];
                    s += &format!(" {:.3} ± {:.3} ({:.3}) |", x.mean, x.std, x.median);
                }
                s += "\n";
            }
            for (i, set) in self.spatial.iter().enumerate() {
                let (Some(g), Some(b), Some(y)) = (self.spatial_row(i, "G"), self.spatial_row(i, "Burelli et al."), self.spatial_row(i, "Yu et al.")) else { continue };
                let hit = g.mean <= 0.75 * b.mean && g.mean <= 0.75 * y.mean;
                let line = format!(
                    "spatial HD ≥ 25 % lower than Burelli and Yu, {} — {} (G {:.3}: {:+.1} % vs Burelli {:.3}, {:+.1} % vs Yu {:.3})",
                    set.set,
                    verdict(hit),
                    g.mean,
                    100.0 * (g.mean / b.mean - 1.0),
                    b.mean,
                    100.0 * (g.mean / y.mean - 1.0),
                    y.mean
                );
                s += &format!("\nTarget: {line}.");
                targets.push(line);
            }
            if self.spatial.len() >= 2 {
                if let (Some(r), Some(y)) = (self.spatial_row(0, "G"), self.spatial_row(1, "G")) {
                    let rel = (r.mean - y.mean).abs() / y.mean;
                    let line = format!(
                        "G's HD on real motion within 20 % of the synthetic test set — {} (real {:.3}, synthetic {:.3}: {:.1} % apart)",
                        verdict(rel <= 0.2),
                        r.mean,
                        y.mean,
                        100.0 * rel
                    );
                    s += &format!("\nTarget: {line}.");
                    targets.push(line);
                }
            }
            if let Some(d) = self.spatial_row(0, "director") {
                s += &format!(" For reference the director, G's teacher, scores {:.3} on the first set.", d.mean);
            }
            s += "\n\n";
        }
        if let Some((link, _)) = self.figures.iter().find(|(l, _)| l.ends_with("spatial_hd.png")) {
            s += &format!("![spatial HD]({link})\n\n");
        }

        // Emotion
        s += "### Emotional immersion (Table III)\n\n\
              The spatial study's screenplays, each shot at E ∈ {0.5, 0.75, 1, 1.5, 2} from its C0* (same seed for all five, so \
              only E changes). Per screenplay: mean C'_amp (`metrics::mean_amplitude`, the mean over the six axes of f_amp) at each \
              E, then PCC, SRCC (tie-averaged ranks) and KRCC (τ-b) between that 5-vector and E; the table averages them over \
              screenplays, as the paper does (a constant curve counts as 0). \"increasing\": screenplays whose curve rises strictly.\n\n";
        for set in &self.emotion {
            s += &format!("**{}, {} screenplays**\n\n", set.set, set.screenplays);
            s += "| system | PCC | SRCC | KRCC | paper PCC / SRCC / KRCC | mean C'_amp at E = 0.5 … 2 | increasing |\n|---|---|---|---|---|---|---|\n";
            for r in &set.rows {
                let p = r.paper.map_or("–".to_string(), |p| format!("{:.4} / {:.4} / {:.4}", p[0], p[1], p[2]));
                let c: Vec<String> = r.curve.iter().map(|v| format!("{v:.3}")).collect();
                s += &format!(
                    "| {} | {:.4} | {:.4} | {:.4} | {} | {} | {}/{} |\n",
                    r.system,
                    r.mean.pcc,
                    r.mean.srcc,
                    r.mean.krcc,
                    p,
                    c.join(", "),
                    r.increasing,
                    set.screenplays
                );
            }
            s += "\n";
        }
        for set in &self.emotion {
            if let Some(g) = set.rows.iter().find(|r| r.system == "G") {
                let c = g.mean;
                let hit = c.pcc >= 0.98 && c.srcc >= 0.98 && c.krcc >= 0.98;
                let line = format!(
                    "emotion PCC, SRCC, KRCC ≥ 0.98, {} — {} (G {:.4} / {:.4} / {:.4}; paper 0.9235 / 0.9356 / 0.9153)",
                    set.set,
                    verdict(hit),
                    c.pcc,
                    c.srcc,
                    c.krcc
                );
                s += &format!("Target: {line}.\n");
                targets.push(line);
            }
        }
        s += "\n";
        if let Some((link, _)) = self.figures.iter().find(|(l, _)| l.ends_with("emotion_amplitude.png")) {
            s += &format!("![mean amplitude against E]({link})\n\n");
        }

        // Aesthetic
        if !self.aesthetic.is_empty() {
            s += "### Aesthetic immersion (replaces Table IV)\n\n\
                 **This replaces the paper's AVA aesthetic score**: the AVA model (Zhao et al. 2020) is not available here, so whole-shot \
                 composition is reported instead, over every frame, E = 1: mean RoTSft (px; a frame with no joint on frame counts as \
                 1920 px), the share of frames whose body centre is within 3 % of the frame width (57.6 px) of its thirds line, and \
                 the shares with every joint / the body centre on frame. Many screenplays start from a medium or close shot (C0 is \
                 a user's rough placement, C0* keeps its visibility), where \"every joint on frame\" is false from frame 0 for any \
                 system; the last column therefore also counts it over the screenplays whose C0* is a full shot. The full system Υ \
                 is G starting from ψ's C0* (ψ applied to the rough C0); the others start from the exact adjuster's C0*. The first \
                 table is the paper's setting: its 24 aesthetic screenplays (real motion, each on its own stage). Paper (AVA scores, \
                 not comparable): Yu et al. 4.5645, Υ 4.7923 on average.\n\n";
            for set in &self.aesthetic {
                s += &format!("**{}, {} screenplays ({} start as a full shot)**\n\n", set.set, set.screenplays, set.full_start);
                s += "| system | mean RoTSft (px) | within 3 % of a thirds line | body centre on frame | every joint on frame | every joint on frame, full-shot starts |\n|---|---|---|---|---|---|\n";
                for r in &set.rows {
                    s += &format!(
                        "| {} | {:.1} | {:.1} % | {:.1} % | {:.1} % | {} % |\n",
                        r.system,
                        r.mean_rotsft_px,
                        r.on_third_pct,
                        r.centre_on_frame_pct,
                        r.fully_on_frame_pct,
                        num(r.fully_on_frame_full_start_pct, 1)
                    );
                }
                s += "\n";
            }
            let set = &self.aesthetic[0];
            if let Some(g) = set.rows.iter().find(|r| r.system.starts_with("G from ψ")).or_else(|| set.rows.iter().find(|r| r.system.starts_with("G"))) {
                let line = format!(
                    "G: actor fully on frame ≥ 98 %, {} — {} ({}: {:.1} % of all frames; {} % over the full-shot starts; body centre on frame {:.1} %)",
                    set.set,
                    verdict(g.fully_on_frame_pct >= 98.0),
                    g.system,
                    g.fully_on_frame_pct,
                    num(g.fully_on_frame_full_start_pct, 1),
                    g.centre_on_frame_pct
                );
                s += &format!("Target: {line}.\n\n");
                targets.push(line);
            }
        }

        // Latency
        s += "### Latency (this machine, one thread, release build)\n\nMedian over every call the studies above made; quality from the first set of each study.\n\n| model | median time | quality |\n|---|---|---|\n";
        for (name, ms, q) in &self.latency {
            s += &format!("| {name} | {} | {q} |\n", if *ms < 1.0 { format!("{:.1} µs", ms * 1e3) } else { format!("{:.2} ms", ms) });
        }
        s += "\n";

        // Previews
        let sheets: Vec<&(String, String)> = self.figures.iter().filter(|(l, _)| l.contains("screenplay_")).collect();
        if !sheets.is_empty() {
            s += "### Preview sheets\n\nRows: G, Burelli et al., Yu et al., the director, from the same C0*; columns every 30th frame.\n\n";
            for (link, caption) in sheets {
                s += &format!("{caption}:\n\n![{caption}]({link})\n\n");
            }
        }

        s += "### Targets\n\n";
        for t in &targets {
            s += &format!("- {t}\n");
        }
        s
    }
}
