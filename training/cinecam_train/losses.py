"""Losses and metrics of ψ (paper eqs. 3–6) and G (eqs. 8–14), with the smoothing that makes
them differentiable (docs/TRAINING.md, "Loss smoothing").

ψ: L_cmp uses a soft visibility (sigmoid margins to the frame edges and the near clip) in the body
centre and a smooth absolute value for the line distance; Algorithm 1's branch (stance, shot side)
is a discrete choice made from the adjusted camera without a gradient, exactly like Rust; L_vis is
the L1 distance between the soft visibility after and the hard visibility before.
G: trajectories are compared in normalised canonical units (Δ / out_std), so the six axes weigh
the same; f_amp gets a soft peak/valley count.
"""
from __future__ import annotations

from typing import Dict, Optional

import numpy as np
import torch
from torch import Tensor, nn

from . import projection as pj
from .models import Discriminator, TrajectoryAE

PSI_LAMBDA = {"cmp": 1.0, "adj": 0.25, "vis": 0.01}
G_LAMBDA = {"mse": 10.0, "feat": 0.5, "shp": 1.0, "adv": 0.2}
TV_WEIGHT = 0.02
SHAKE_WINDOW = 15
SPEC_EPS = 1e-3  # normalised units: below it, amplitudes count as "still"
ABS_EPS_PX = 1.0


def smooth_abs(x: Tensor, eps: float) -> Tensor:
    """`sqrt(x² + ε²)`: |x| with a finite gradient at 0."""
    return torch.sqrt(x * x + eps * eps)


def psi_terms(pose_pos: Tensor, c0: Tensor, c0_star: Tensor, intr: pj.Intrinsics, visible0: Tensor) -> Dict[str, Tensor]:
    """Per-sample smoothed L_cmp (fraction of the width), L_adj and L_vis for adjusted cameras."""
    uv, cam_points, _ = pj.project(pose_pos, c0_star, intr)
    soft_vis = pj.soft_on_frame(uv, cam_points, intr)
    w = pj.body_weights(pose_pos) * soft_vis
    centre = (uv * w[..., None]).sum(-2) / (w.sum(-1, keepdim=True) + 1e-6)
    with torch.no_grad():
        ra = pj.relative_angle_deg(pose_pos, c0_star[..., :3])
        lines, line_is_u = pj.target_lines(pj.standing(pose_pos), ra, intr)
    dist = smooth_abs(pj.signed_line_distances(centre, lines, line_is_u), ABS_EPS_PX).min(-1).values
    d_pos = c0_star[..., :3] - c0[..., :3]
    d_ang = torch.deg2rad(pj.wrap_degrees(c0_star[..., 3:] - c0[..., 3:]))
    adj = torch.sqrt((d_pos ** 2).sum(-1) + (d_ang ** 2).sum(-1) + 1e-8)
    vis = (soft_vis - visible0.float()).abs().sum(-1)
    return {"cmp": dist / intr.width_px, "adj": adj, "vis": vis}


def psi_loss(terms: Dict[str, Tensor], use: Dict[str, bool], cmp_weight: Optional[Tensor] = None) -> Tensor:
    """L_aes = 1·L_cmp + 0.25·L_adj + 0.01·L_vis over the terms a variant keeps; `cmp_weight`
    weighs each pair's L_cmp (round 3's option for pairs the teacher left unsolved)."""
    weighted = dict(terms, cmp=terms["cmp"] * cmp_weight) if cmp_weight is not None else terms
    return sum(PSI_LAMBDA[k] * weighted[k].mean() for k in PSI_LAMBDA if use[k])


@torch.no_grad()
def psi_metrics(pose_pos: Tensor, c0: Tensor, c0_star: Tensor, intr: pj.Intrinsics) -> Dict[str, float]:
    """Table I's metrics, hard like Rust: RoTSft (px, samples with a body centre), AdjDis (m), VisAcc (%)."""
    before = pj.evaluate(pose_pos, c0, intr)
    after = pj.evaluate(pose_pos, c0_star, intr)
    rot = after.rotsft_px()
    return {
        "rotsft_px": float(torch.nanmean(rot)),
        "rotsft_before_px": float(torch.nanmean(before.rotsft_px())),
        "rotsft_median_px": float(torch.nanmedian(rot)),
        "no_centre_pct": float(100.0 * (~after.has_centre).float().mean()),
        "adjdis_m": float((c0_star[..., :3] - c0[..., :3]).norm(dim=-1).mean()),
        "visacc_pct": float(100.0 * (after.visible == before.visible).float().mean()),
    }


def mse(y_hat: Tensor, y: Tensor) -> Tensor:
    return ((y_hat - y) ** 2).mean()


def total_variation(y_hat: Tensor) -> Tensor:
    """The paper's TV term (each frame difference counted twice), averaged over frames."""
    return 2.0 * (y_hat[:, 1:] - y_hat[:, :-1]).norm(dim=-1).mean()


def point_loss(y_hat: Tensor, y: Tensor) -> Tensor:
    """L_mse = MSE + TV_WEIGHT · TV (the TV weight is ours; the paper adds it unweighted, which at
    our normalisation would flatten the director's shake)."""
    return mse(y_hat, y) + TV_WEIGHT * total_variation(y_hat)


def soft_amplitude(y: Tensor, tau: float = 0.005, eps: float = 1e-4) -> Tensor:
    """Differentiable f_amp per axis (B, 6).

    Between two consecutive extrema a trajectory is monotonic, so each term of f_amp is the mean
    speed over that segment; with equal segments f_amp = (N_extrema − 1) · mean speed. The
    extrema are counted softly: `e_t = relu(−tanh(d_t/τ)·tanh(d_{t+1}/τ))` is ≈1 where the
    derivative changes sign and 0 where it keeps its sign or is flat."""
    d = y[:, 1:] - y[:, :-1]
    s = torch.tanh(d / tau)
    extrema = torch.relu(-s[:, 1:] * s[:, :-1]).sum(1)
    speed = smooth_abs(d, eps).mean(1)
    return torch.relu(extrema - 1.0) * speed


def hard_amplitude(y: np.ndarray) -> np.ndarray:
    """f_amp exactly as the paper's eq. (shk), per axis: (N, T, 6) → (N, 6)."""
    n, _, q = y.shape
    out = np.zeros((n, q))
    d = np.diff(y, axis=1)
    for i in range(n):
        for a in range(q):
            sign = np.sign(d[i, :, a])
            nz = np.nonzero(sign)[0]
            if nz.size < 2:
                continue
            s = sign[nz]
            # A sign change between d[k'] and d[k] (k the next non-zero difference): extremum at frame k.
            pv = nz[1:][s[1:] != s[:-1]]
            if pv.size < 2:
                continue
            c = y[i, pv, a]
            out[i, a] = np.sum(np.abs(np.diff(c)) / np.diff(pv))
    return out


def _rms_bands(y: Tensor) -> Tensor:
    """(B, 4, 6): per axis, the RMS of the shake (residual after a centred 15-frame moving
    average, as `cinecam eval shots` measures it) and of the first three frame differences."""
    kernel = torch.full((6, 1, SHAKE_WINDOW), 1.0 / SHAKE_WINDOW, dtype=y.dtype)
    smooth = nn.functional.conv1d(y.transpose(1, 2), kernel, groups=6).transpose(1, 2)
    half = SHAKE_WINDOW // 2
    bands = [y[:, half:y.shape[1] - half] - smooth, y.diff(1, 1), y.diff(2, 1), y.diff(3, 1)]
    return torch.stack([torch.sqrt((b ** 2).mean(1) + 1e-10) for b in bands], 1)


def spectral_loss(y_hat: Tensor, y: Tensor) -> Tensor:
    """Log-ratio of shake and derivative RMS, generated vs director, per window and axis.

    A regression loss averages the director's seeded shake away (its phase is unpredictable);
    this term matches its amplitude, which E sets, and its smoothness (the derivative bands
    punish one-frame pops and white-noise jitter), so G may draw shake from its noise input."""
    return ((torch.log(_rms_bands(y_hat) + SPEC_EPS) - torch.log(_rms_bands(y) + SPEC_EPS)) ** 2).mean()


def shape_loss(y_hat: Tensor, y: Tensor) -> Tensor:
    """L_shp = ||C'_amp − C_amp||₂ with the soft f_amp."""
    return (soft_amplitude(y_hat) - soft_amplitude(y)).norm(dim=-1).mean()


def feature_loss(ae: TrajectoryAE, y_hat: Tensor, y: Tensor) -> Tensor:
    """L_feat = ||φ(C') − φ(C)||² with φ the frozen trajectory encoder (VGG's stand-in)."""
    return ((ae.encode(y_hat) - ae.encode(y)) ** 2).mean()


def adversarial_g(d: Discriminator, y_hat: Tensor, y: Tensor) -> Tensor:
    """L_adv^g = E[−log D(C', C)]."""
    logit = d(y_hat, y)
    return nn.functional.binary_cross_entropy_with_logits(logit, torch.ones_like(logit))


def adversarial_d(d: Discriminator, y_hat: Tensor, y: Tensor) -> Tensor:
    """−L_adv^d: D learns D(C, C) → 1 and D(C', C) → 0."""
    real, fake = d(y, y), d(y_hat.detach(), y)
    bce = nn.functional.binary_cross_entropy_with_logits
    return bce(real, torch.ones_like(real)) + bce(fake, torch.zeros_like(fake))


def _unit(x: Tensor) -> Tensor:
    return x / (x.norm(dim=-1, keepdim=True) + 1e-8)


@torch.no_grad()
def g_metrics(ae: TrajectoryAE, y_hat: Tensor, y: Tensor) -> Dict[str, float]:
    """Table II on normalised trajectories: MSE, CosD_A (cosine distance of the hard f_amp),
    LPIPS-like (unit-normalised encoder activations, squared distance averaged over layers) and
    FID-like (Fréchet distance of Gaussian fits to the encoder latents)."""
    amp_hat, amp = hard_amplitude(y_hat.numpy()), hard_amplitude(y.numpy())
    cos = (amp_hat * amp).sum(-1) / (np.linalg.norm(amp_hat, axis=-1) * np.linalg.norm(amp, axis=-1) + 1e-12)
    layers_hat, layers = ae.encode_layers(y_hat), ae.encode_layers(y)
    lpips = float(np.mean([((_unit(a) - _unit(b)) ** 2).sum(-1).mean().item() for a, b in zip(layers_hat, layers)]))
    return {"mse": float(mse(y_hat, y)), "cosd_a": float(np.mean(1.0 - cos)), "lpips_like": lpips,
            "fid_like": frechet(layers_hat[-1].double().numpy(), layers[-1].double().numpy())}


def frechet(a: np.ndarray, b: np.ndarray) -> float:
    """‖μa − μb‖² + tr(Σa + Σb − 2(ΣaΣb)^½), the square root through an eigen-decomposition."""
    mu_a, mu_b = a.mean(0), b.mean(0)
    sa, sb = np.cov(a, rowvar=False), np.cov(b, rowvar=False)
    w, v = np.linalg.eigh(sa)
    root_a = (v * np.sqrt(np.clip(w, 0, None))) @ v.T
    m = root_a @ sb @ root_a
    tr_sqrt = np.sqrt(np.clip(np.linalg.eigvalsh((m + m.T) / 2), 0, None)).sum()
    return float(((mu_a - mu_b) ** 2).sum() + np.trace(sa) + np.trace(sb) - 2 * tr_sqrt)
