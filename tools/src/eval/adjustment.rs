//! The exact adjuster on a seeded benchmark set: share of pairs brought to
//! RoTSft ≤ 1 px, VisAcc, AdjDis, and the solve time.

use std::time::Instant;

use cinecam::adjust::{AdjustMethod, ExactAdjuster};
use cinecam::composition;
use cinecam::poses::PoseKind;
use crate::sampling::{Situation, situations};

#[derive(Clone, Debug, Default)]
pub struct ExactReport {
    pub pairs: usize,
    pub within_1px: usize,
    pub solved: usize,
    pub rotsft_before_mean: f32,
    pub rotsft_after_mean: f32,
    pub rotsft_after_median: f32,
    pub visacc_mean: f32,
    pub adjdis_mean: f32,
    pub adjdis_moved_share: f32,
    /// Pairs per method, in `AdjustMethod::ALL` order.
    pub methods: [usize; 6],
    /// Unsolved pairs by posture, in `PoseKind::ALL` order.
    pub unsolved_by_kind: [usize; 6],
    pub errors: usize,
    /// Unsolved pairs whose direct pan/tilt would bring a cut-off joint into frame,
    /// push a visible joint out, or both; `unsolved_other` had no pan/tilt solution at all.
    pub unsolved_reveals: usize,
    pub unsolved_cuts: usize,
    pub unsolved_both: usize,
    pub unsolved_other: usize,
    pub median_solve_us: f64,
    pub p90_solve_us: f64,
    /// The adjuster's zoom range, if it had one.
    pub focal_range_mm: Option<[f32; 2]>,
}

/// Why a pair is unsolved: what the visibility-blind pan/tilt would do to the shot.
fn diagnose(adjuster: &ExactAdjuster, s: &Situation, visible: &[bool; 21], r: &mut ExactReport) {
    let turned = adjuster.pan_tilt_ignoring_visibility(&s.pose, &s.camera, &s.intrinsics).ok().flatten();
    let Some(turned) = turned else {
        r.unsolved_other += 1;
        return;
    };
    let after = composition::evaluate(&s.pose, &turned, &s.intrinsics, &adjuster.options().composition);
    let reveals = visible.iter().zip(after.visible).any(|(b, a)| !b && a);
    let cuts = visible.iter().zip(after.visible).any(|(b, a)| *b && !a);
    match (reveals, cuts) {
        (true, true) => r.unsolved_both += 1,
        (true, false) => r.unsolved_reveals += 1,
        (false, true) => r.unsolved_cuts += 1,
        (false, false) => r.unsolved_other += 1,
    }
}

fn median(v: &mut [f32]) -> f32 {
    v.sort_by(f32::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f32::NAN)
}

pub fn evaluate_exact(adjuster: &ExactAdjuster, set: &[Situation], mut progress: impl FnMut(usize)) -> ExactReport {
    let mut r = ExactReport { pairs: set.len(), focal_range_mm: adjuster.options().focal_range_mm, ..Default::default() };
    let (mut before, mut after, mut times) = (Vec::new(), Vec::new(), Vec::new());
    let (mut visacc, mut adjdis, mut moved) = (0.0f64, 0.0f64, 0usize);
    for (i, s) in set.iter().enumerate() {
        let start = Instant::now();
        let result = adjuster.adjust(&s.pose, &s.camera, &s.intrinsics);
        times.push(start.elapsed().as_secs_f64() * 1e6);
        progress(i);
        let Ok(a) = result else {
            r.errors += 1;
            continue;
        };
        let b = a.metrics.rotsft_before_px.unwrap_or(f32::NAN);
        let d = a.metrics.rotsft_after_px.unwrap_or(f32::INFINITY);
        before.push(b);
        after.push(d);
        if d <= 1.0 {
            r.within_1px += 1;
        }
        if a.solved {
            r.solved += 1;
        } else {
            let k = PoseKind::ALL.iter().position(|k| *k == s.kind).unwrap_or(0);
            r.unsolved_by_kind[k] += 1;
            diagnose(adjuster, s, &a.before.visible, &mut r);
        }
        r.methods[a.method.index()] += 1;
        visacc += a.metrics.visacc_pct as f64;
        adjdis += a.metrics.adjdis_m as f64;
        if a.metrics.adjdis_m > 0.0 {
            moved += 1;
        }
    }
    let n = before.len().max(1) as f32;
    r.rotsft_before_mean = before.iter().sum::<f32>() / n;
    r.rotsft_after_mean = after.iter().filter(|d| d.is_finite()).sum::<f32>() / n;
    r.rotsft_after_median = median(&mut after);
    r.visacc_mean = (visacc / n as f64) as f32;
    r.adjdis_mean = (adjdis / n as f64) as f32;
    r.adjdis_moved_share = moved as f32 / n;
    times.sort_by(f64::total_cmp);
    r.median_solve_us = times.get(times.len() / 2).copied().unwrap_or(f64::NAN);
    r.p90_solve_us = times.get(times.len() * 9 / 10).copied().unwrap_or(f64::NAN);
    r
}

impl ExactReport {
    pub fn to_markdown(&self, seed: u64) -> String {
        let pct = |k: usize| 100.0 * k as f64 / self.pairs.max(1) as f64;
        let mut s = String::new();
        s += &format!("Benchmark set: {} seeded (pose, camera) pairs, seed {seed}, body centre on frame.\n\n", self.pairs);
        s += "| metric | exact adjustment | paper's ψ |\n|---|---|---|\n";
        s += &format!("| RoTSft before (mean, px) | {:.1} | 412.4 (Original) |\n", self.rotsft_before_mean);
        s += &format!("| RoTSft after (mean, px) | {:.2} | 129.5 |\n", self.rotsft_after_mean);
        s += &format!("| RoTSft after (median, px) | {:.3} | – |\n", self.rotsft_after_median);
        s += &format!("| pairs with RoTSft ≤ 1 px | {:.2} % | – |\n", pct(self.within_1px));
        s += &format!("| pairs solved (≤ 0.5 px, visibility kept) | {:.2} % | – |\n", pct(self.solved));
        s += &format!("| VisAcc (mean) | {:.2} % | 71.08 % |\n", self.visacc_mean);
        s += &format!("| AdjDis (mean, m) | {:.4} | 0.1473 |\n", self.adjdis_mean);
        s += &format!("| pairs where the camera moved | {:.2} % | – |\n", 100.0 * self.adjdis_moved_share);
        s += &format!("| median solve time (µs, one core) | {:.1} | – |\n", self.median_solve_us);
        s += &format!("| p90 solve time (µs) | {:.1} | – |\n", self.p90_solve_us);
        s += "\nMethod used: ";
        let names: Vec<String> = AdjustMethod::ALL
            .iter()
            .filter(|m| **m != AdjustMethod::Zoom || self.methods[m.index()] > 0)
            .map(|m| format!("{} {:.2} %", m.name(), pct(self.methods[m.index()])))
            .collect();
        s += &names.join(", ");
        s += ".\n\nUnsolved by posture: ";
        let kinds: Vec<String> = PoseKind::ALL.iter().enumerate().map(|(i, k)| format!("{k:?} {}", self.unsolved_by_kind[i])).collect();
        s += &kinds.join(", ");
        s += &format!(". Errors: {}.\n", self.errors);
        s += &format!(
            "\nWhy the unsolved pairs are unsolved — what a pan/tilt straight onto the line would do to the shot: \
             bring a cut-off joint into frame {}, push a visible joint out {}, both {}, other {}. No roll (≤ 15°){} \
             or translation (≤ 2 m along the camera axes and their diagonals) found keeps every joint's visibility.\n",
            self.unsolved_reveals,
            self.unsolved_cuts,
            self.unsolved_both,
            self.unsolved_other,
            self.focal_range_mm.map_or(String::new(), |[min, max]| format!(", zoom ({min}–{max} mm)"))
        );
        s
    }
}

/// The default benchmark set, so the CLI and tests draw the same pairs.
pub fn benchmark_set(pairs: usize, seed: u64) -> Vec<Situation> {
    situations(pairs, seed)
}

// ---------------------------------------------------------------- real poses, users' cameras

/// The rough-camera distributions of `cinecam eval adjust --cameras` (docs/RESULTS.md,
/// "ψ on users' cameras").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraDistribution {
    /// `sampling::full_shot_camera`, what `cinecam import` writes: at its azimuth 30° and,
    /// for the same frame, at a uniform azimuth.
    FullShot,
    /// Hand-placed editor cameras (`sampling::editor_camera`).
    Editor,
    /// The ψ set's sphere-mesh cameras (`dataset::sphere_camera`, default mesh).
    Sphere,
    /// The camera-operator distribution (`sampling::operator_camera`: 14–200 mm, close-ups, some roll).
    Operator,
}

impl CameraDistribution {
    pub fn from_name(name: &str) -> Option<CameraDistribution> {
        match name {
            "full-shot" => Some(CameraDistribution::FullShot),
            "editor" => Some(CameraDistribution::Editor),
            "sphere" => Some(CameraDistribution::Sphere),
            "operator" => Some(CameraDistribution::Operator),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            CameraDistribution::FullShot => "full-shot",
            CameraDistribution::Editor => "editor",
            CameraDistribution::Sphere => "sphere",
            CameraDistribution::Operator => "operator",
        }
    }
}

/// The group a case reports under.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum CaseGroup {
    /// `full_shot_camera` at 30°, exactly the rough camera `cinecam import` gives the frame.
    ImportFullShot,
    FullShotAnyAzimuth,
    Editor,
    Sphere,
    Operator,
}

impl CaseGroup {
    pub fn label(self) -> &'static str {
        match self {
            CaseGroup::ImportFullShot => "import's full shot (30°)",
            CaseGroup::FullShotAnyAzimuth => "full shot, random azimuth",
            CaseGroup::Editor => "editor cameras",
            CaseGroup::Sphere => "sphere-mesh cameras",
            CaseGroup::Operator => "camera-operator cameras",
        }
    }
    pub fn key(self) -> &'static str {
        match self {
            CaseGroup::ImportFullShot => "import_full_shot",
            CaseGroup::FullShotAnyAzimuth => "full_shot_any_azimuth",
            CaseGroup::Editor => "editor",
            CaseGroup::Sphere => "sphere",
            CaseGroup::Operator => "operator",
        }
    }
}

/// A clip's frames as `cinecam import` makes them (30 fps by default, floor at y = 0).
#[derive(Clone, Debug)]
pub struct RealClip {
    pub name: String,
    pub frames: Vec<cinecam::pose::Pose>,
}

/// Imports a BVH file exactly as `cinecam import` does: `import_bvh`, then the floor moved to y = 0.
pub fn import_real_clip(name: &str, bytes: &[u8], options: &cinecam::bvh::ImportOptions) -> cinecam::error::Result<RealClip> {
    let clip = cinecam::bvh::import_bvh(bytes, options)?;
    Ok(RealClip { name: name.to_string(), frames: clip.grounded_frames() })
}

/// One clip per procedural family (`motion::generate_clip`, 5 s at 30 fps, neutral emotion, a
/// seed from `seed` and the family), named `procedural:<family>`, to sit beside imported clips.
pub fn procedural_clips(families: &[crate::motion::ActionFamily], seed: u64) -> cinecam::error::Result<Vec<RealClip>> {
    families
        .iter()
        .map(|&family| {
            let name = format!("procedural:{}", family.name());
            let clip_seed = crate::dataset::split::mix(seed, crate::dataset::split::name_hash(&name));
            let clip = crate::motion::generate_clip(&crate::motion::ClipParams::new(family, clip_seed))?;
            Ok(RealClip { name, frames: clip.frames })
        })
        .collect()
}

/// One (real pose, rough camera) pair.
#[derive(Clone, Copy, Debug)]
pub struct RealCase {
    pub clip: usize,
    pub frame: usize,
    pub group: CaseGroup,
    pub pose: cinecam::pose::Pose,
    pub camera: cinecam::placement::Placement,
    pub intrinsics: cinecam::intrinsics::Intrinsics,
}

/// Frame 0 (a shot's start, where `cinecam import` puts its camera) and `count − 1` other
/// distinct frames drawn uniformly, in ascending order; every frame when the clip is shorter.
pub fn sample_frames(len: usize, count: usize, rng: &mut cinecam::rng::Rng) -> Vec<usize> {
    if len == 0 || count == 0 {
        return Vec::new();
    }
    if count >= len {
        return (0..len).collect();
    }
    let mut pool: Vec<usize> = (1..len).collect();
    for i in 0..count - 1 {
        let j = i + rng.below(pool.len() - i);
        pool.swap(i, j);
    }
    let mut frames: Vec<usize> = std::iter::once(0).chain(pool[..count - 1].iter().copied()).collect();
    frames.sort_unstable();
    frames
}

/// Draws per frame for a valid sphere-mesh camera before the frame is dropped.
const SPHERE_TRIES: usize = 200;

/// The cases of a distribution: `frames_per_clip` frames of every clip ([`sample_frames`]), each
/// with its camera(s) — two for `FullShot` (30° and a uniform azimuth), one otherwise. Cameras
/// failing the validity filter (`sampling::valid_shot`: body centre on frame, ≥ 0.25 m from every
/// joint) are dropped (editor and sphere redraw first) and counted. A pure function of the inputs.
pub fn real_cases(clips: &[RealClip], cameras: CameraDistribution, frames_per_clip: usize, seed: u64) -> (Vec<RealCase>, usize) {
    use cinecam::rng::Rng;
    use crate::sampling::{editor_camera, operator_camera, valid_shot};
    let (mut cases, mut dropped) = (Vec::new(), 0usize);
    let sphere = crate::dataset::PsiSetConfig::default();
    for (k, clip) in clips.iter().enumerate() {
        let mut rng = Rng::new(crate::dataset::split::mix(seed, crate::dataset::split::name_hash(&clip.name)));
        for frame in sample_frames(clip.frames.len(), frames_per_clip, &mut rng) {
            let pose = clip.frames[frame];
            let mut push = |group, camera, intrinsics, cases: &mut Vec<RealCase>| {
                if valid_shot(&pose, &camera, &intrinsics) {
                    cases.push(RealCase { clip: k, frame, group, pose, camera, intrinsics });
                } else {
                    dropped += 1;
                }
            };
            match cameras {
                CameraDistribution::FullShot => {
                    let intrinsics = cinecam::intrinsics::Intrinsics::default();
                    let azimuth = rng.range(0.0, 360.0);
                    push(CaseGroup::ImportFullShot, cinecam::full_shot::full_shot_camera(&pose, &intrinsics, crate::dataset::IMPORT_AZIMUTH_DEG), intrinsics, &mut cases);
                    push(CaseGroup::FullShotAnyAzimuth, cinecam::full_shot::full_shot_camera(&pose, &intrinsics, azimuth), intrinsics, &mut cases);
                }
                CameraDistribution::Editor => match editor_camera(&pose, &mut rng) {
                    Some((camera, intrinsics)) => cases.push(RealCase { clip: k, frame, group: CaseGroup::Editor, pose, camera, intrinsics }),
                    None => dropped += 1,
                },
                CameraDistribution::Operator => match operator_camera(&pose, &mut rng) {
                    Some((camera, intrinsics)) => cases.push(RealCase { clip: k, frame, group: CaseGroup::Operator, pose, camera, intrinsics }),
                    None => dropped += 1,
                },
                CameraDistribution::Sphere => {
                    let found = (0..SPHERE_TRIES)
                        .map(|_| crate::dataset::sphere_camera(&pose, &sphere, &mut rng))
                        .find(|(c, i)| valid_shot(&pose, c, i));
                    match found {
                        Some((camera, intrinsics)) => cases.push(RealCase { clip: k, frame, group: CaseGroup::Sphere, pose, camera, intrinsics }),
                        None => dropped += 1,
                    }
                }
            }
        }
    }
    (cases, dropped)
}

/// What one adjustor did to one case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CaseResult {
    /// RoTSft of C0 (px); C0 always has its body centre on frame (the validity filter).
    pub before_px: f32,
    /// RoTSft of the adjusted camera (px); a camera with no joint on frame counts as the frame
    /// width (as L_cmp does) and sets `no_centre`.
    pub after_px: f32,
    pub visacc_pct: f32,
    pub adjdis_m: f32,
    pub no_centre: bool,
    /// The adjustor refused the case (exact: an error; ψ: a non-finite output); C0 is kept.
    pub error: bool,
    /// The adjusted camera and its focal length (mm; the case's unless the adjustor zoomed).
    pub camera: cinecam::placement::Placement,
    pub focal_mm: f32,
    /// The exact adjuster's stage (`None` for ψ).
    pub method: Option<AdjustMethod>,
    /// Every joint's on-frame state is C0's.
    pub visibility_kept: bool,
    /// The adjusted camera is C0 itself, lens included.
    pub kept_start: bool,
    /// How far the adjusted camera is from changing C0's visibility (`adjust::visibility_margins`).
    pub margins: cinecam::adjust::VisibilityMargins,
    /// C0 has a trailing cut: a joint beyond the frame edge the body centre must move away from
    /// to reach its nearer line (what needs a zoom; see [`trailing_cut`]).
    pub trailing_cut: bool,
    /// The adjustor's call, microseconds (one core; set by [`evaluate_real`], 0 otherwise).
    pub solve_us: f32,
}

/// What an adjustor returned for a case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    pub camera: cinecam::placement::Placement,
    pub focal_mm: f32,
    pub method: Option<AdjustMethod>,
}

/// Whether C0 has a *trailing cut*: a joint that is off frame beyond the edge (left/right for a
/// vertical line, top/bottom for a horizontal one) on the side the body centre must move away
/// from to reach its nearer candidate line.
pub fn trailing_cut(case: &RealCase) -> bool {
    trailing_cut_of(case, &composition::evaluate(&case.pose, &case.camera, &case.intrinsics, &Default::default()))
}

/// [`trailing_cut`] from C0's composition `before`, already evaluated.
fn trailing_cut_of(case: &RealCase, before: &composition::Composition) -> bool {
    let (Some(centre), Some(candidates)) = (before.body_centre, before.candidates()) else { return false };
    let target = if (candidates[0] - centre).length() <= (candidates[1] - centre).length() { candidates[0] } else { candidates[1] };
    let shift = target - centre;
    let size = glam::Vec2::new(case.intrinsics.width_px as f32, case.intrinsics.height_px as f32);
    before.projected.iter().zip(before.visible).any(|(p, shown)| {
        !shown && p.depth > case.intrinsics.near_clip_m && {
            // Moving right (shift > 0) the centre leaves the left edge behind: a joint beyond it trails.
            (shift.x > 0.5 && p.uv.x < 0.0) || (shift.x < -0.5 && p.uv.x > size.x) || (shift.y > 0.5 && p.uv.y < 0.0) || (shift.y < -0.5 && p.uv.y > size.y)
        }
    })
}

/// Measures the adjusted camera `after` of a case (`None`: refused, C0 kept).
pub fn measure_case(case: &RealCase, after: Option<Outcome>) -> CaseResult {
    let params = cinecam::composition::CompositionParams::default();
    let before = composition::evaluate(&case.pose, &case.camera, &case.intrinsics, &params);
    let outcome = after.unwrap_or(Outcome { camera: case.camera, focal_mm: case.intrinsics.focal_length_mm, method: None });
    let lens = cinecam::intrinsics::Intrinsics { focal_length_mm: outcome.focal_mm, ..case.intrinsics };
    let ac = composition::evaluate(&case.pose, &outcome.camera, &lens, &params);
    let m = cinecam::metrics::adjustment_metrics(&case.camera, &before, &outcome.camera, &ac, case.intrinsics.width_px);
    CaseResult {
        before_px: m.rotsft_before_px.unwrap_or(case.intrinsics.width_px as f32),
        after_px: m.rotsft_after_px.unwrap_or(case.intrinsics.width_px as f32),
        visacc_pct: m.visacc_pct,
        adjdis_m: m.adjdis_m,
        no_centre: m.rotsft_after_px.is_none(),
        error: after.is_none(),
        camera: outcome.camera,
        focal_mm: outcome.focal_mm,
        method: outcome.method,
        visibility_kept: ac.visible == before.visible,
        kept_start: outcome.camera == case.camera && outcome.focal_mm == case.intrinsics.focal_length_mm,
        margins: cinecam::adjust::visibility_margins(&case.pose, &outcome.camera, &lens, &before.visible),
        trailing_cut: trailing_cut_of(case, &before),
        solve_us: 0.0,
    }
}

/// An adjustor under evaluation.
pub enum Adjustor<'a> {
    Psi(&'a cinecam::nn::Psi),
    Exact(&'a ExactAdjuster),
}

impl Adjustor<'_> {
    pub fn adjust(&self, case: &RealCase) -> Option<Outcome> {
        match self {
            Adjustor::Psi(p) => p
                .adjust_checked(cinecam::kernels::Isa::active(), &case.pose, &case.camera, &case.intrinsics)
                .ok()
                .map(|camera| Outcome { camera, focal_mm: case.intrinsics.focal_length_mm, method: None }),
            Adjustor::Exact(e) => e
                .adjust(&case.pose, &case.camera, &case.intrinsics)
                .ok()
                .map(|a| Outcome { camera: a.placement, focal_mm: a.focal_length_mm, method: Some(a.method) }),
        }
    }
}

/// Every adjustor on every case (`progress(done)` after each case), in the order given.
pub fn evaluate_real(cases: &[RealCase], adjustors: &[Adjustor], mut progress: impl FnMut(usize)) -> Vec<Vec<CaseResult>> {
    let mut out = vec![Vec::with_capacity(cases.len()); adjustors.len()];
    for (i, case) in cases.iter().enumerate() {
        for (a, results) in adjustors.iter().zip(out.iter_mut()) {
            let clock = Instant::now();
            let outcome = a.adjust(case);
            let solve_us = clock.elapsed().as_secs_f32() * 1e6;
            results.push(CaseResult { solve_us, ..measure_case(case, outcome) });
        }
        progress(i + 1);
    }
    out
}

/// Mean, median (the middle value, or the mean of the two middle ones) and 90th percentile
/// (nearest rank: the ⌈0.9 n⌉-th smallest) of a sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Summary {
    pub mean: f64,
    pub median: f64,
    pub p90: f64,
}

pub fn summarise(values: &[f32]) -> Summary {
    if values.is_empty() {
        return Summary { mean: f64::NAN, median: f64::NAN, p90: f64::NAN };
    }
    let mut v: Vec<f64> = values.iter().map(|x| f64::from(*x)).collect();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) };
    let rank = (0.9 * n as f64).ceil() as usize;
    Summary { mean: v.iter().sum::<f64>() / n as f64, median, p90: v[rank.clamp(1, n) - 1] }
}

/// The targets of issue 13 for ψ on users' cameras.
pub const TARGET_MEDIAN_PX: f64 = 15.0;
pub const TARGET_P90_PX: f64 = 60.0;
pub const TARGET_VISACC_PCT: f64 = 98.0;

/// One row: an adjustor on one group of cases (all sampled frames, or frame 0 only).
#[derive(Clone, Debug, PartialEq)]
pub struct RealRow {
    pub adjustor: String,
    pub group: CaseGroup,
    pub frame0_only: bool,
    pub cases: usize,
    pub before: Summary,
    pub after: Summary,
    /// Table I's mean: over the cases whose adjusted camera still shows a joint.
    pub after_mean_on_frame: f64,
    pub visacc_pct: f64,
    pub adjdis_m: f64,
    pub no_centre: usize,
    pub errors: usize,
    /// Cases brought within 1 px of the line.
    pub within_1px: usize,
}

impl RealRow {
    pub fn meets_targets(&self) -> bool {
        self.after.median <= TARGET_MEDIAN_PX && self.after.p90 <= TARGET_P90_PX && self.visacc_pct >= TARGET_VISACC_PCT
    }
}

/// Rows per adjustor × group, for all frames and (with `frame0`) for frame 0 alone.
pub fn real_rows(cases: &[RealCase], names: &[String], results: &[Vec<CaseResult>], frame0: bool) -> Vec<RealRow> {
    let mut groups: Vec<CaseGroup> = cases.iter().map(|c| c.group).collect();
    groups.sort();
    groups.dedup();
    let mut rows = Vec::new();
    for (name, res) in names.iter().zip(results) {
        for &group in &groups {
            for frame0_only in [false, true] {
                if frame0_only && !frame0 {
                    continue;
                }
                let pick: Vec<&CaseResult> =
                    cases.iter().zip(res).filter(|(c, _)| c.group == group && (!frame0_only || c.frame == 0)).map(|(_, r)| r).collect();
                if pick.is_empty() {
                    continue;
                }
                let n = pick.len() as f64;
                rows.push(RealRow {
                    adjustor: name.clone(),
                    group,
                    frame0_only,
                    cases: pick.len(),
                    before: summarise(&pick.iter().map(|r| r.before_px).collect::<Vec<_>>()),
                    after: summarise(&pick.iter().map(|r| r.after_px).collect::<Vec<_>>()),
                    after_mean_on_frame: {
                        let on: Vec<f64> = pick.iter().filter(|r| !r.no_centre).map(|r| f64::from(r.after_px)).collect();
                        on.iter().sum::<f64>() / on.len().max(1) as f64
                    },
                    visacc_pct: pick.iter().map(|r| f64::from(r.visacc_pct)).sum::<f64>() / n,
                    adjdis_m: pick.iter().map(|r| f64::from(r.adjdis_m)).sum::<f64>() / n,
                    no_centre: pick.iter().filter(|r| r.no_centre).count(),
                    errors: pick.iter().filter(|r| r.error).count(),
                    within_1px: pick.iter().filter(|r| r.after_px <= 1.0).count(),
                });
            }
        }
    }
    rows
}

/// The exact adjuster's guarantees over a set of cases (issue 15): what it solved, whether any
/// returned camera changes a joint's visibility, and how far partial results keep from the edges.
#[derive(Clone, Debug, PartialEq)]
pub struct GuaranteeRow {
    pub adjustor: String,
    pub cases: usize,
    /// RoTSft ≤ 1 px with every joint's visibility kept.
    pub solved: usize,
    /// Returned cameras whose visibility differs from C0's (the guarantee: 0).
    pub changed_visibility: usize,
    /// Per `AdjustMethod::ALL`.
    pub methods: [usize; 6],
    /// Partial results that turned, and those that returned C0 itself.
    pub partial_turned: usize,
    pub partial_start: usize,
    /// The smallest edge margin (px) of a partial result that turned (the guarantee: ≥ 0.5), and
    /// of any returned camera other than C0 (+∞ when there is none).
    pub min_partial_edge_px: f32,
    pub min_moved_edge_px: f32,
    /// The smallest near-clip margin (m) of any returned camera other than C0.
    pub min_moved_near_m: f32,
    /// Not solved, and C0 has a trailing cut.
    pub unsolved_trailing_cut: usize,
    /// Zoomed results: the median focal-length ratio (adjusted / C0's, > 1: zoomed in) and the
    /// largest change as a ratio ≥ 1 (in or out).
    pub zoom_ratio_median: f64,
    pub zoom_ratio_max: f64,
    /// Solve time per call (µs): median over all cases, and median and largest over the unsolved.
    pub solve_us_median: f64,
    pub unsolved_us_median: f64,
    pub unsolved_us_max: f64,
}

/// One [`GuaranteeRow`] per exact adjustor (results with a method); ψ rows are left out.
pub fn guarantee_rows(cases: &[RealCase], names: &[String], results: &[Vec<CaseResult>]) -> Vec<GuaranteeRow> {
    names
        .iter()
        .zip(results)
        .filter(|(_, res)| res.iter().any(|r| r.method.is_some()))
        .map(|(name, res)| {
            let mut row = GuaranteeRow {
                adjustor: name.clone(),
                cases: res.len(),
                solved: 0,
                changed_visibility: 0,
                methods: [0; 6],
                partial_turned: 0,
                partial_start: 0,
                min_partial_edge_px: f32::INFINITY,
                min_moved_edge_px: f32::INFINITY,
                min_moved_near_m: f32::INFINITY,
                unsolved_trailing_cut: 0,
                zoom_ratio_median: f64::NAN,
                zoom_ratio_max: f64::NAN,
                solve_us_median: summarise(&res.iter().map(|r| r.solve_us).collect::<Vec<_>>()).median,
                unsolved_us_median: f64::NAN,
                unsolved_us_max: f64::NAN,
            };
            let unsolved: Vec<f32> = res.iter().filter(|r| !(r.after_px <= 1.0 && r.visibility_kept)).map(|r| r.solve_us).collect();
            if !unsolved.is_empty() {
                row.unsolved_us_median = summarise(&unsolved).median;
                row.unsolved_us_max = unsolved.iter().copied().fold(0.0f32, f32::max).into();
            }
            let mut ratios = Vec::new();
            for (case, r) in cases.iter().zip(res) {
                let solved = r.after_px <= 1.0 && r.visibility_kept;
                row.solved += usize::from(solved);
                row.changed_visibility += usize::from(!r.visibility_kept);
                if !solved && r.trailing_cut {
                    row.unsolved_trailing_cut += 1;
                }
                if let Some(m) = r.method {
                    row.methods[m.index()] += 1;
                    if m == AdjustMethod::Zoom {
                        ratios.push(f64::from(r.focal_mm) / f64::from(case.intrinsics.focal_length_mm));
                    }
                    if m == AdjustMethod::Partial {
                        if r.kept_start {
                            row.partial_start += 1;
                        } else {
                            row.partial_turned += 1;
                            row.min_partial_edge_px = row.min_partial_edge_px.min(r.margins.edge_px);
                        }
                    }
                }
                if !r.kept_start {
                    row.min_moved_edge_px = row.min_moved_edge_px.min(r.margins.edge_px);
                    row.min_moved_near_m = row.min_moved_near_m.min(r.margins.near_m);
                }
            }
            if !ratios.is_empty() {
                ratios.sort_by(f64::total_cmp);
                row.zoom_ratio_median = ratios[ratios.len() / 2];
                row.zoom_ratio_max = ratios.iter().copied().fold(f64::NEG_INFINITY, |a, b| a.max(if b >= 1.0 { b } else { 1.0 / b }));
            }
            row
        })
        .collect()
}

impl GuaranteeRow {
    pub fn to_markdown(rows: &[GuaranteeRow]) -> String {
        if rows.is_empty() {
            return String::new();
        }
        let mut s = String::from(
            "\nThe exact adjuster's guarantees (issue 15): solved = RoTSft ≤ 1 px with every joint's visibility kept; \
             a returned camera never changes a joint's visibility; a partial result keeps every joint ≥ 0.5 px from the \
             frame edges (`adjust::visibility_margins`: inside for shown joints, outside for cut ones) and ≥ 1 mm from the near clip.\n\n\
             | adjustor | cases | solved | changes visibility | methods | partial: turned / start camera | min edge margin, partial (px) | min edge margin, any moved camera (px) | min near-clip margin (m) | zoom ratio median / max | unsolved with a trailing cut | solve µs: median / unsolved median / unsolved max |\n\
             |---|---|---|---|---|---|---|---|---|---|---|---|\n",
        );
        let num = |v: f32, digits: usize| if v.is_finite() { format!("{v:.digits$}") } else { "–".to_string() };
        for r in rows {
            let methods: Vec<String> =
                AdjustMethod::ALL.iter().filter(|m| r.methods[m.index()] > 0).map(|m| format!("{} {}", m.name(), r.methods[m.index()])).collect();
            let zoom = if r.zoom_ratio_median.is_nan() { "–".to_string() } else { format!("{:.3} / {:.2}", r.zoom_ratio_median, r.zoom_ratio_max) };
            s += &format!(
                "| {} | {} | {} ({:.2} %) | {} | {} | {} / {} | {} | {} | {} | {} | {} | {} / {} / {} |\n",
                r.adjustor,
                r.cases,
                r.solved,
                100.0 * r.solved as f64 / r.cases.max(1) as f64,
                r.changed_visibility,
                methods.join(", "),
                r.partial_turned,
                r.partial_start,
                num(r.min_partial_edge_px, 3),
                num(r.min_moved_edge_px, 3),
                num(r.min_moved_near_m, 4),
                zoom,
                r.unsolved_trailing_cut,
                num(r.solve_us_median as f32, 0),
                num(r.unsolved_us_median as f32, 0),
                num(r.unsolved_us_max as f32, 0)
            );
        }
        s
    }
}

/// The whole `eval adjust` run on real poses, for printing.
#[derive(Clone, Debug)]
pub struct RealReport {
    /// The ψ set whose test split was evaluated instead of clips (`--psi-set`).
    pub psi_set: Option<String>,
    pub cameras: CameraDistribution,
    pub seed: u64,
    pub frames_per_clip: usize,
    pub clips: usize,
    pub skipped: Vec<String>,
    pub dropped: usize,
    /// (name, where it came from).
    pub adjustors: Vec<(String, String)>,
    pub rows: Vec<RealRow>,
    /// Per adjustor: clips whose frame-0 import full shot ends above 120 px (full-shot only).
    pub frame0_above_120: Vec<(String, usize, usize)>,
    /// The exact adjusters' guarantees.
    pub guarantees: Vec<GuaranteeRow>,
    pub wall_s: f64,
}

impl RealReport {
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let cases: usize = self.rows.iter().filter(|r| !r.frame0_only && r.adjustor == self.rows[0].adjustor).map(|r| r.cases).sum();
        match &self.psi_set {
            Some(dir) => s += &format!("The test split of the ψ set {dir}: {cases} pairs, grouped by where their C0 came from, in {:.1} s.\n", self.wall_s),
            None => {
                s += &format!(
                    "{} clips, up to {} frames each (frame 0 and seeded random frames, seed {}), cameras `{}`: {} cases ({} dropped by the validity filter) in {:.1} s.\n",
                    self.clips,
                    self.frames_per_clip,
                    self.seed,
                    self.cameras.name(),
                    cases,
                    self.dropped,
                    self.wall_s
                )
            }
        }
        for (name, from) in &self.adjustors {
            s += &format!("{name}: {from}.\n");
        }
        if !self.skipped.is_empty() {
            s += &format!("\nSkipped {} files that did not import:\n", self.skipped.len());
            for k in &self.skipped {
                s += &format!("- {k}\n");
            }
        }
        s += "\nRoTSft in px (1920 × 1080; a camera showing no joint counts 1920 px), before = the rough C0, after = the adjusted C0*. \
              VisAcc: % of joints whose on-frame state is unchanged; AdjDis: camera movement (m). \
              Targets (issue 13): after median ≤ 15 px, p90 ≤ 60 px, VisAcc ≥ 98 %.\n\n";
        s += "| adjustor | cameras | frames | cases | before mean / median / p90 | after mean (Table I's) | after median | after p90 | ≤ 1 px | VisAcc (%) | AdjDis (m) | no joint on frame | refused | targets |\n";
        s += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for r in &self.rows {
            s += &format!(
                "| {} | {} | {} | {} | {:.1} / {:.1} / {:.1} | {:.1} ({:.1}) | {:.1} | {:.1} | {:.1} % | {:.2} | {:.3} | {} | {} | {} |\n",
                r.adjustor,
                r.group.label(),
                if r.frame0_only { "frame 0" } else { "all" },
                r.cases,
                r.before.mean,
                r.before.median,
                r.before.p90,
                r.after.mean,
                r.after_mean_on_frame,
                r.after.median,
                r.after.p90,
                100.0 * r.within_1px as f64 / r.cases.max(1) as f64,
                r.visacc_pct,
                r.adjdis_m,
                r.no_centre,
                r.errors,
                if r.meets_targets() { "met" } else { "**missed**" }
            );
        }
        for (name, above, of) in &self.frame0_above_120 {
            s += &format!("\n{name}: frame 0 from the import's full shot ends above 120 px on {above} of {of} clips.");
        }
        if !self.frame0_above_120.is_empty() {
            s += "\n";
        }
        s += &GuaranteeRow::to_markdown(&self.guarantees);
        s
    }
}

/// Clips whose frame-0 import full shot ends above 120 px, per adjustor.
pub fn frame0_above(cases: &[RealCase], names: &[String], results: &[Vec<CaseResult>], px: f32) -> Vec<(String, usize, usize)> {
    names
        .iter()
        .zip(results)
        .filter_map(|(name, res)| {
            let frame0: Vec<&CaseResult> =
                cases.iter().zip(res).filter(|(c, _)| c.group == CaseGroup::ImportFullShot && c.frame == 0).map(|(_, r)| r).collect();
            (!frame0.is_empty()).then(|| (name.clone(), frame0.iter().filter(|r| r.after_px > px).count(), frame0.len()))
        })
        .collect()
}

/// The test split of a ψ set (`cinecam dataset psi`) as cases, the first `limit` pairs, grouped by
/// their `camera_kind` (a round-2 set has none: every pair is a sphere-mesh camera).
pub fn psi_set_cases(dir: &std::path::Path, limit: usize) -> cinecam::error::Result<Vec<RealCase>> {
    use crate::dataset::{Split, open_shards};
    let d = open_shards(dir)?;
    let mut cases = Vec::new();
    for entry in d.shards(Split::Test) {
        let shard = d.read(entry)?;
        let (pose, camera, focal) = (shard.f32("pose")?, shard.f32("camera")?, shard.f32("focal_mm")?);
        let kind = shard.i32("camera_kind").ok();
        for k in 0..focal.len() {
            if cases.len() >= limit {
                return Ok(cases);
            }
            let group = match kind.as_ref().map_or(0, |v| v[k]) {
                1 => CaseGroup::ImportFullShot,
                2 => CaseGroup::FullShotAnyAzimuth,
                3 => CaseGroup::Editor,
                _ => CaseGroup::Sphere,
            };
            let p = cinecam::pose::POSE_FLOATS;
            cases.push(RealCase {
                clip: 0,
                frame: k,
                group,
                pose: cinecam::pose::Pose::from_flat(&pose[k * p..(k + 1) * p], "pose")?,
                camera: cinecam::placement::Placement::from_array(camera[k * 6..k * 6 + 6].try_into().expect("six floats")),
                intrinsics: cinecam::intrinsics::Intrinsics { focal_length_mm: focal[k], ..Default::default() },
            });
        }
    }
    Ok(cases)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::{ActionFamily, ClipParams, generate_clip};

    fn clips() -> Vec<RealClip> {
        [ActionFamily::Walk, ActionFamily::Wave, ActionFamily::SitDown]
            .iter()
            .enumerate()
            .map(|(i, &f)| RealClip { name: format!("clip{i}.bvh"), frames: generate_clip(&ClipParams::new(f, 3 + i as u64)).unwrap().frames })
            .collect()
    }

    #[test]
    fn summaries_use_the_middle_and_the_nearest_rank() {
        let s = summarise(&[5.0, 1.0, 3.0, 2.0, 4.0, 6.0, 7.0, 8.0, 9.0, 10.0]);
        assert_eq!((s.mean, s.median, s.p90), (5.5, 5.5, 9.0));
        let s = summarise(&[3.0, 1.0, 2.0]);
        assert_eq!((s.median, s.p90), (2.0, 3.0));
        assert!(summarise(&[]).mean.is_nan());
    }

    #[test]
    fn sampled_frames_start_at_zero_and_are_distinct() {
        let mut rng = cinecam::rng::Rng::new(1);
        let f = sample_frames(100, 10, &mut rng);
        assert_eq!(f.len(), 10);
        assert_eq!(f[0], 0);
        assert!(f.windows(2).all(|w| w[0] < w[1]) && f[9] < 100);
        assert_eq!(sample_frames(4, 10, &mut rng), vec![0, 1, 2, 3]);
        assert_eq!(sample_frames(50, 1, &mut rng), vec![0]);
    }

    #[test]
    fn full_shot_cases_hold_the_import_camera_and_are_reproducible() {
        let clips = clips();
        let (cases, dropped) = real_cases(&clips, CameraDistribution::FullShot, 4, 7);
        assert_eq!(dropped, 0);
        assert_eq!(cases.len(), 3 * 4 * 2);
        for c in cases.iter().filter(|c| c.group == CaseGroup::ImportFullShot) {
            let pose = clips[c.clip].frames[c.frame];
            assert_eq!(c.camera, cinecam::full_shot::full_shot_camera(&pose, &cinecam::intrinsics::Intrinsics::default(), 30.0));
        }
        // Frame 0 of each clip is the scene `Scene::from_motion` writes (`cinecam import`'s camera).
        for (k, clip) in clips.iter().enumerate() {
            let scene = cinecam::Scene::from_motion("x", clip.frames.clone(), 30.0, 1.0).unwrap();
            assert!(cases.iter().any(|c| c.clip == k && c.frame == 0 && c.group == CaseGroup::ImportFullShot && c.camera == scene.camera));
        }
        let (again, _) = real_cases(&clips, CameraDistribution::FullShot, 4, 7);
        assert!(cases.iter().zip(&again).all(|(a, b)| a.camera == b.camera && a.frame == b.frame));
        let (other, _) = real_cases(&clips, CameraDistribution::FullShot, 4, 8);
        assert!(cases.iter().zip(&other).any(|(a, b)| a.frame != b.frame || a.camera != b.camera));
    }

    #[test]
    fn the_exact_adjuster_scores_near_zero_and_keeps_visibility() {
        let clips = clips();
        for cameras in [CameraDistribution::FullShot, CameraDistribution::Editor, CameraDistribution::Sphere] {
            let (cases, _) = real_cases(&clips, cameras, 6, 3);
            assert!(!cases.is_empty());
            let exact = ExactAdjuster::default();
            let results = evaluate_real(&cases, &[Adjustor::Exact(&exact)], |_| {});
            let rows = real_rows(&cases, &["exact".into()], &results, true);
            for r in rows.iter().filter(|r| !r.frame0_only) {
                assert_eq!(r.visacc_pct, 100.0, "{r:?}");
                assert!(r.after.median <= 1.0 && r.before.median > 50.0, "{r:?}");
            }
        }
    }

    #[test]
    fn operator_cases_with_procedural_clips_keep_the_guarantees_with_and_without_zoom() {
        use crate::motion::ActionFamily;
        let clips = procedural_clips(&[ActionFamily::Bow, ActionFamily::Kneel, ActionFamily::StumbleFall], 5).unwrap();
        assert_eq!(clips.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(), ["procedural:bow", "procedural:kneel", "procedural:stumble_and_fall"]);
        assert_eq!(procedural_clips(&[ActionFamily::Bow], 5).unwrap()[0].frames, clips[0].frames, "seeded");
        let (cases, _) = real_cases(&clips, CameraDistribution::Operator, 40, 2);
        assert!(cases.len() >= 100 && cases.iter().all(|c| c.group == CaseGroup::Operator));
        let plain = ExactAdjuster::default();
        let zoom = ExactAdjuster::new(cinecam::AdjustOptions { focal_range_mm: Some([18.0, 135.0]), ..Default::default() }).unwrap();
        let names = ["exact".to_string(), "zoom".to_string()];
        let results = evaluate_real(&cases, &[Adjustor::Exact(&plain), Adjustor::Exact(&zoom)], |_| {});
        let rows = guarantee_rows(&cases, &names, &results);
        assert_eq!(rows.len(), 2);
        for r in &rows {
            assert_eq!(r.changed_visibility, 0, "{r:?}");
            assert!(r.min_moved_edge_px >= cinecam::adjust::EDGE_MARGIN_PX && r.min_moved_near_m >= cinecam::adjust::NEAR_MARGIN_M, "{r:?}");
            assert!(!r.min_partial_edge_px.is_finite() || r.min_partial_edge_px >= cinecam::adjust::EDGE_MARGIN_PX, "{r:?}");
            assert_eq!(r.methods.iter().sum::<usize>(), cases.len());
            assert!(r.unsolved_trailing_cut <= r.cases - r.solved);
        }
        assert_eq!(rows[0].methods[AdjustMethod::Zoom.index()], 0);
        assert!(rows[1].solved >= rows[0].solved);
        for (case, r) in cases.iter().zip(&results[1]) {
            if r.method == Some(AdjustMethod::Zoom) {
                assert!((18.0..=135.0).contains(&r.focal_mm) && r.camera.position == case.camera.position, "{r:?}");
            } else {
                assert_eq!(r.focal_mm, case.intrinsics.focal_length_mm);
            }
        }
        let md = GuaranteeRow::to_markdown(&rows);
        assert!(md.contains("| exact | ") && md.contains("| zoom | ") && md.contains("changes visibility"), "{md}");
    }

    #[test]
    fn a_trailing_cut_is_a_joint_beyond_the_edge_the_centre_leaves() {
        use cinecam::poses::{PoseKind, PoseParams, build_pose};
        let pose = build_pose(&PoseParams::neutral(PoseKind::Standing));
        let intrinsics = cinecam::intrinsics::Intrinsics { focal_length_mm: 85.0, ..Default::default() };
        let close_up = RealCase { clip: 0, frame: 0, group: CaseGroup::Operator, pose, camera: cinecam::Placement::from_array([-0.57, 1.71, -1.92, 8.0, 11.0, 0.0]), intrinsics };
        assert!(trailing_cut(&close_up));
        // A full shot aimed at the Spine cuts nothing.
        let full = RealCase { camera: cinecam::Placement::looking_at(glam::Vec3::new(0.3, 1.4, 6.0), pose.position(cinecam::skeleton::Joint::Spine)), intrinsics: Default::default(), ..close_up };
        assert!(!trailing_cut(&full));
    }

    #[test]
    fn a_refused_case_keeps_its_camera() {
        let clips = clips();
        let (cases, _) = real_cases(&clips, CameraDistribution::Editor, 2, 3);
        let r = measure_case(&cases[0], None);
        assert!(r.error);
        assert_eq!((r.before_px, r.adjdis_m, r.visacc_pct), (r.after_px, 0.0, 100.0));
    }
}
