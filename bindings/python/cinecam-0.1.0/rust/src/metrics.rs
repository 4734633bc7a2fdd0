//! The paper's aesthetic losses (eqs. 3–6) and adjustment metrics (Table I).
//! Units: L_cmp is in pixels divided by the frame width so that λ = (1, 0.25,
//! 0.01) balances it against L_adj, whose angles are in radians.

use crate::composition::Composition;
use crate::placement::{Placement, wrap_degrees};
use crate::skeleton::JOINT_COUNT;

pub const LAMBDA_CMP: f32 = 1.0;
pub const LAMBDA_ADJ: f32 = 0.25;
pub const LAMBDA_VIS: f32 = 0.01;

/// L_adj: ‖C0 − C0*‖₂ over the six axes, metres and radians (angle differences wrapped).
pub fn adjustment_loss(before: &Placement, after: &Placement) -> f32 {
    let a = before.to_array();
    let b = after.to_array();
    let mut sum = 0.0;
    for i in 0..6 {
        let d = if i < 3 { a[i] - b[i] } else { wrap_degrees(a[i] - b[i]).to_radians() };
        sum += d * d;
    }
    sum.sqrt()
}

/// L_vis: the number of joints whose on/off-frame state changed.
pub fn visibility_loss(before: &[bool; JOINT_COUNT], after: &[bool; JOINT_COUNT]) -> usize {
    before.iter().zip(after).filter(|(a, b)| a != b).count()
}

/// AdjDis: how far the camera moved, metres.
pub fn adjustment_distance(before: &Placement, after: &Placement) -> f32 {
    (before.position - after.position).length()
}

/// VisAcc: share of joints whose visibility is unchanged, percent.
pub fn visibility_accuracy(before: &[bool; JOINT_COUNT], after: &[bool; JOINT_COUNT]) -> f32 {
    100.0 * (JOINT_COUNT - visibility_loss(before, after)) as f32 / JOINT_COUNT as f32
}

/// The terms of L_aes for one adjustment, and the Table I metrics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdjustmentMetrics {
    pub rotsft_before_px: Option<f32>,
    pub rotsft_after_px: Option<f32>,
    pub adjdis_m: f32,
    pub visacc_pct: f32,
    pub l_cmp: f32,
    pub l_adj: f32,
    pub l_vis: f32,
    pub l_aes: f32,
}

pub fn adjustment_metrics(
    before: &Placement,
    before_composition: &Composition,
    after: &Placement,
    after_composition: &Composition,
    width_px: u32,
) -> AdjustmentMetrics {
    // With nothing on frame the centre is undefined; count it as a full frame width away.
    let l_cmp = after_composition.rotsft_px.map_or(1.0, |d| d / width_px as f32);
    let l_adj = adjustment_loss(before, after);
    let l_vis = visibility_loss(&before_composition.visible, &after_composition.visible) as f32;
    AdjustmentMetrics {
        rotsft_before_px: before_composition.rotsft_px,
        rotsft_after_px: after_composition.rotsft_px,
        adjdis_m: adjustment_distance(before, after),
        visacc_pct: visibility_accuracy(&before_composition.visible, &after_composition.visible),
        l_cmp,
        l_adj,
        l_vis,
        l_aes: LAMBDA_CMP * l_cmp + LAMBDA_ADJ * l_adj + LAMBDA_VIS * l_vis,
    }
}

/// f_amp (paper eq. 12) of one axis: the sum over consecutive peaks and
/// valleys of |ΔC| / Δt (t in frames). Interior extrema only; a monotone or
/// flat curve has amplitude 0.
pub fn axis_amplitude(values: &[f32]) -> f32 {
    let mut extrema: Vec<usize> = Vec::new();
    let mut last_slope = 0.0f32;
    for t in 1..values.len() {
        let slope = values[t] - values[t - 1];
        if slope == 0.0 {
            continue;
        }
        if last_slope != 0.0 && slope.signum() != last_slope.signum() {
            extrema.push(t - 1);
        }
        last_slope = slope;
    }
    extrema
        .windows(2)
        .map(|w| (values[w[1]] - values[w[0]]).abs() / (w[1] - w[0]) as f32)
        .sum()
}

/// C_amp: f_amp of each of the six axes (metres and degrees).
pub fn trajectory_amplitude(cameras: &[Placement]) -> [f32; 6] {
    std::array::from_fn(|q| axis_amplitude(&cameras.iter().map(|c| c.to_array()[q]).collect::<Vec<_>>()))
}

/// The mean of C_amp over the axes: one number per trajectory, as the paper's emotion study uses.
pub fn mean_amplitude(cameras: &[Placement]) -> f32 {
    trajectory_amplitude(cameras).iter().sum::<f32>() / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn amplitude_of_a_zigzag() {
        // Extrema at frames 1 (2.0), 3 (0.0), 5 (2.0): |−2|/2 + |2|/2 = 2.
        let v = [0.0, 2.0, 1.0, 0.0, 1.0, 2.0, 1.5];
        assert!((axis_amplitude(&v) - 2.0).abs() < 1e-6);
        assert_eq!(axis_amplitude(&[0.0, 1.0, 2.0, 3.0]), 0.0);
        assert_eq!(axis_amplitude(&[]), 0.0);
        // A bigger oscillation has a bigger amplitude.
        let wave = |a: f32| (0..60).map(|t| a * (t as f32 * 0.5).sin()).collect::<Vec<_>>();
        assert!(axis_amplitude(&wave(2.0)) > axis_amplitude(&wave(1.0)));
    }

    #[test]
    fn losses_of_a_known_change() {
        let a = Placement::new(Vec3::ZERO, 170.0, 0.0, 0.0);
        let b = Placement::new(Vec3::new(0.3, 0.4, 0.0), -170.0, 0.0, 0.0);
        assert!((adjustment_distance(&a, &b) - 0.5).abs() < 1e-6);
        // 20° across the seam, not 340°.
        let expected = (0.25f32 + (20f32.to_radians()).powi(2)).sqrt();
        assert!((adjustment_loss(&a, &b) - expected).abs() < 1e-5);
        let mut vis = [true; JOINT_COUNT];
        let before = vis;
        vis[3] = false;
        assert_eq!(visibility_loss(&before, &vis), 1);
        assert!((visibility_accuracy(&before, &vis) - 100.0 * 20.0 / 21.0).abs() < 1e-4);
    }
}
