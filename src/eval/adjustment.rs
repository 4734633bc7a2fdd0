//! The exact adjuster on a seeded benchmark set: share of pairs brought to
//! RoTSft ≤ 1 px, VisAcc, AdjDis, and the solve time.

use std::time::Instant;

use crate::adjust::{AdjustMethod, ExactAdjuster};
use crate::composition;
use crate::poses::PoseKind;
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
    pub methods: [usize; 5],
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
    let mut r = ExactReport { pairs: set.len(), ..Default::default() };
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
        r.methods[a.method as usize] += 1;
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
        let names: Vec<String> = (0..5)
            .map(|m| {
                let method = [AdjustMethod::Unchanged, AdjustMethod::Rotation, AdjustMethod::RotationAndRoll, AdjustMethod::Translation, AdjustMethod::Partial][m];
                format!("{} {:.2} %", method.name(), pct(self.methods[m]))
            })
            .collect();
        s += &names.join(", ");
        s += ".\n\nUnsolved by posture: ";
        let kinds: Vec<String> = PoseKind::ALL.iter().enumerate().map(|(i, k)| format!("{k:?} {}", self.unsolved_by_kind[i])).collect();
        s += &kinds.join(", ");
        s += &format!(". Errors: {}.\n", self.errors);
        s += &format!(
            "\nWhy the unsolved pairs are unsolved — what a pan/tilt straight onto the line would do to the shot: \
             bring a cut-off joint into frame {}, push a visible joint out {}, both {}, other {}. No roll (≤ 15°) \
             or translation (≤ 2 m along the camera axes and their diagonals) found keeps every joint's visibility.\n",
            self.unsolved_reveals, self.unsolved_cuts, self.unsolved_both, self.unsolved_other
        );
        s
    }
}

/// The default benchmark set, so the CLI and tests draw the same pairs.
pub fn benchmark_set(pairs: usize, seed: u64) -> Vec<Situation> {
    situations(pairs, seed)
}
