//! The paper's immersion statistics: velocity features and their Hausdorff
//! distance (spatial), and correlation coefficients against E (emotional).

use cinecam::placement::{Placement, wrap_degrees};
use cinecam::pose::Pose;

/// One velocity row: `[dx, dy, dz]` in metres per frame, `[dyaw, dpitch, droll]` in degrees per frame.
pub type Velocity = [f32; 6];

fn rate(a: &[f32; 6], b: &[f32; 6]) -> Velocity {
    std::array::from_fn(|q| if q < 3 { b[q] - a[q] } else { wrap_degrees(b[q] - a[q]) })
}

/// Z_s^a: per frame t = 1..T, the mean over the 21 joints of the joint's
/// velocity (position difference, and wrap-safe difference of its world yaw,
/// pitch and roll). (T − 1) × 6.
pub fn actor_velocity(motion: &[Pose]) -> Vec<Velocity> {
    motion
        .windows(2)
        .map(|w| {
            let mut v = [0.0f32; 6];
            for (a, b) in w[0].joints.iter().zip(&w[1].joints) {
                let r = rate(&a.to_array(), &b.to_array());
                for q in 0..6 {
                    v[q] += r[q];
                }
            }
            v.map(|x| x / w[0].joints.len() as f32)
        })
        .collect()
}

/// Z_s^c: per frame t = 1..T, the camera's velocity on its six axes (angles wrap-safe). (T − 1) × 6.
pub fn camera_velocity(cameras: &[Placement]) -> Vec<Velocity> {
    cameras.windows(2).map(|w| rate(&w[0].to_array(), &w[1].to_array())).collect()
}

/// Min–max normalisation of each of the six columns over the rows of one
/// trajectory: `(x − min) / (max − min)`, so every column spans [0, 1]. A
/// column whose range is below 1e-6 (a camera that never turns, say) becomes 0.
pub fn normalise_columns(rows: &[Velocity]) -> Vec<Velocity> {
    let mut lo = [f32::INFINITY; 6];
    let mut hi = [f32::NEG_INFINITY; 6];
    for r in rows {
        for q in 0..6 {
            lo[q] = lo[q].min(r[q]);
            hi[q] = hi[q].max(r[q]);
        }
    }
    rows.iter()
        .map(|r| std::array::from_fn(|q| if hi[q] - lo[q] > 1e-6 { (r[q] - lo[q]) / (hi[q] - lo[q]) } else { 0.0 }))
        .collect()
}

fn distance(a: &Velocity, b: &Velocity) -> f32 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f32>().sqrt()
}

fn directed(a: &[Velocity], b: &[Velocity]) -> f32 {
    a.iter().map(|p| b.iter().map(|q| distance(p, q)).fold(f32::INFINITY, f32::min)).fold(0.0, f32::max)
}

/// The symmetric Hausdorff distance between two sets of points in R^6
/// (Euclidean): max(sup_a inf_b |a − b|, sup_b inf_a |a − b|). NaN if either is empty.
pub fn hausdorff(a: &[Velocity], b: &[Velocity]) -> f32 {
    if a.is_empty() || b.is_empty() {
        return f32::NAN;
    }
    directed(a, b).max(directed(b, a))
}

/// The spatial-immersion HD of one shot: both velocity features normalised, then compared.
pub fn spatial_hd(motion: &[Pose], cameras: &[Placement]) -> f32 {
    hausdorff(&normalise_columns(&actor_velocity(motion)), &normalise_columns(&camera_velocity(cameras)))
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// Pearson's r; 0 when either side is constant (no linear relation can be shown).
pub fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let (mx, my) = (mean(x), mean(y));
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    if sxx <= 1e-300 || syy <= 1e-300 { 0.0 } else { sxy / (sxx * syy).sqrt() }
}

/// Ranks from 1, ties sharing their average rank.
pub fn ranks(x: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..x.len()).collect();
    order.sort_by(|&a, &b| x[a].total_cmp(&x[b]));
    let mut r = vec![0.0; x.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && x[order[j + 1]] == x[order[i]] {
            j += 1;
        }
        let avg = (i + j) as f64 / 2.0 + 1.0;
        for k in i..=j {
            r[order[k]] = avg;
        }
        i = j + 1;
    }
    r
}

/// Spearman's ρ: Pearson's r of the (tie-averaged) ranks.
pub fn spearman(x: &[f64], y: &[f64]) -> f64 {
    pearson(&ranks(x), &ranks(y))
}

/// Kendall's τ-b (ties in either variable handled); 0 when either side is constant.
pub fn kendall(x: &[f64], y: &[f64]) -> f64 {
    let (mut concordant, mut discordant, mut ties_x, mut ties_y) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..x.len() {
        for j in i + 1..x.len() {
            let (dx, dy) = (x[i] - x[j], y[i] - y[j]);
            if dx == 0.0 && dy == 0.0 {
                continue;
            } else if dx == 0.0 {
                ties_x += 1.0;
            } else if dy == 0.0 {
                ties_y += 1.0;
            } else if (dx > 0.0) == (dy > 0.0) {
                concordant += 1.0;
            } else {
                discordant += 1.0;
            }
        }
    }
    let denom = ((concordant + discordant + ties_x) * (concordant + discordant + ties_y)).sqrt();
    if denom == 0.0 { 0.0 } else { (concordant - discordant) / denom }
}

/// PCC, SRCC and KRCC of one screenplay's amplitude curve against E.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Correlations {
    pub pcc: f64,
    pub srcc: f64,
    pub krcc: f64,
}

impl Correlations {
    pub fn of(e: &[f32], amplitude: &[f32]) -> Correlations {
        let x: Vec<f64> = e.iter().map(|v| f64::from(*v)).collect();
        let y: Vec<f64> = amplitude.iter().map(|v| f64::from(*v)).collect();
        Correlations { pcc: pearson(&x, &y), srcc: spearman(&x, &y), krcc: kendall(&x, &y) }
    }

    /// The mean over screenplays, as the paper averages them.
    pub fn mean(all: &[Correlations]) -> Correlations {
        let n = all.len().max(1) as f64;
        Correlations {
            pcc: all.iter().map(|c| c.pcc).sum::<f64>() / n,
            srcc: all.iter().map(|c| c.srcc).sum::<f64>() / n,
            krcc: all.iter().map(|c| c.krcc).sum::<f64>() / n,
        }
    }
}
