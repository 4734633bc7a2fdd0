"""Network inputs exactly as docs/MODELS.md defines them (the Rust runtime computes the same).

Everything is expressed in the canonical frame of the shot (origin under the first hips, heading
of the first pose's facing), and every rotation enters as `rot6` (two matrix columns) or as
sin/cos, so adding 360° to any input angle changes no feature (tested in
`tests/test_features.py`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, Tuple

import torch
from torch import Tensor

from . import projection as pj

FPS = 30.0
PSI_POS_SCALE = 5.0
PSI_DELTA_SCALE = (0.5, 0.5, 0.5, 10.0, 10.0, 10.0)
STD_FLOOR = 1e-3
# Encoder body parts: joint index ranges of d_t (9 features per joint, contiguous).
PARTS: Dict[str, Tuple[int, int]] = {"head": (3, 5), "arms": (5, 13), "torso": (0, 3), "legs": (13, 21)}
PART_ORDER = ("head", "arms", "torso", "legs")
# ωτ at which a critically damped step response falls to 1 % (src/director/spring.rs).
OMEGA_TAU_1PCT = 6.638352


@dataclass(frozen=True)
class OutputFrame:
    """What G's Δ is relative to (docs/MODELS.md, "Output"): "start" keeps C0*'s placement fixed;
    "follow" carries it along a critically damped spring that tracks the hips on the ground
    (settling in `damping_s`, led by their velocity smoothed at `velocity_omega` rad/s so it does
    not trail a steady walk), so a travelling actor is followed by construction and the hips'
    step-by-step sway never reaches the camera."""

    kind: str = "follow"
    damping_s: float = 1.0
    velocity_omega: float = 3.0

    def __post_init__(self) -> None:
        if self.kind not in ("start", "follow"):
            raise ValueError(f"output_frame {self.kind!r}: expected 'start' or 'follow'")
        if not (self.damping_s > 0 and self.velocity_omega > 0):
            raise ValueError(f"follow spring: damping_s {self.damping_s} and velocity_omega {self.velocity_omega} must be > 0")

    def metadata(self) -> dict:
        out: dict = {"output_frame": self.kind}
        if self.kind == "follow":
            out["follow"] = {"damping_s": self.damping_s, "velocity_omega": self.velocity_omega}
        return out

    @staticmethod
    def from_metadata(meta: dict) -> "OutputFrame":
        kind = meta.get("output_frame", "start")
        return OutputFrame(kind, **meta.get("follow", {})) if kind == "follow" else OutputFrame("start")


START_FRAME = OutputFrame("start")


def positions(pose: Tensor) -> Tensor:
    """Joint positions (..., 21, 3) of flat or (…, 21, 6) poses."""
    return pose.reshape(pose.shape[:-1] + (21, 6))[..., :3] if pose.shape[-1] == 126 else pose[..., :3]


def as_joints(pose: Tensor) -> Tensor:
    """(…, 126) or (…, 21, 6) → (…, 21, 6)."""
    return pose.reshape(pose.shape[:-1] + (21, 6)) if pose.shape[-1] == 126 else pose


def rot6(r: Tensor) -> Tensor:
    """The first two columns of R: `[R00, R10, R20, R01, R11, R21]`."""
    return torch.cat([r[..., :, 0], r[..., :, 1]], -1)


def to_canonical_points(p: Tensor, origin: Tensor, h: Tensor) -> Tensor:
    """`p' = Ry(−h)·(p − o)` for points (..., 3) with origin/heading broadcast from the left."""
    rot = pj.ry(-h)
    return torch.einsum("...ij,...j->...i", rot, p - origin)


def placement_features(placement: Tensor, origin: Tensor, h: Tensor) -> Tensor:
    """A placement as `[p' (3), rot6(Ry(−h)·R) (6)]` (used for joints and for C0*)."""
    p = to_canonical_points(placement[..., :3], origin, h)
    r = torch.einsum("...ij,...jk->...ik", pj.ry(-h), pj.placement_matrix(placement))
    return torch.cat([p, rot6(r)], -1)


def to_canonical_placement(placement: Tensor, origin: Tensor, h: Tensor) -> Tensor:
    """World `[x, y, z, yaw, pitch, roll]` → canonical (position rotated, yaw − h in degrees)."""
    p = to_canonical_points(placement[..., :3], origin, h)
    yaw = placement[..., 3:4] - torch.rad2deg(h)[..., None]
    return torch.cat([p, yaw, placement[..., 4:6]], -1)


def to_world_placement(placement: Tensor, origin: Tensor, h: Tensor) -> Tensor:
    """Inverse of `to_canonical_placement`: position `Ry(h)·p' + o`, yaw `+ h`."""
    p = torch.einsum("...ij,...j->...i", pj.ry(h), placement[..., :3]) + origin
    yaw = placement[..., 3:4] + torch.rad2deg(h)[..., None]
    return torch.cat([p, yaw, placement[..., 4:6]], -1)


@dataclass
class GRaw:
    """G's un-normalised inputs for a batch of shots (B, T, ...)."""

    m: Tensor        # (B, T, 189) joints in the canonical frame
    v: Tensor        # (B, T, 189) (M_t − M_{t−1})·fps, V_0 = 0
    cf: Tensor       # (B, 9) C0* as [p', rot6]
    cf_place: Tensor  # (B, 6) C0* in canonical placement form
    origin: Tensor   # (B, 3)
    heading: Tensor  # (B,) radians


def g_raw(motion: Tensor, c0_star: Tensor, fps: float = FPS) -> GRaw:
    """Canonical M, V and C^f for motion (B, T, 126 | 21, 6) and C0* (B, 6), world frame."""
    joints = as_joints(motion)
    origin, h = pj.canonical_frame(joints[:, 0, :, :3])
    b, t = joints.shape[:2]
    m = placement_features(joints, origin[:, None, None, :], h[:, None, None]).reshape(b, t, 189)
    v = torch.zeros_like(m)
    v[:, 1:] = (m[:, 1:] - m[:, :-1]) * fps
    cf = placement_features(c0_star, origin, h)
    return GRaw(m, v, cf, to_canonical_placement(c0_star, origin, h), origin, h)


def g_normalise(raw: GRaw, emotion: Tensor, norm: Dict[str, Tensor], noise: Tensor) -> Dict[str, Tensor]:
    """The normalised network inputs: m, v, d = |v|, c (+ noise, (B, T, 9)) and e = ln E (B, T, 1).

    `emotion` is (B,) for a constant E or (B, T) for a per-frame curve."""
    b, t = raw.m.shape[:2]
    m = (raw.m - norm["g.norm.m_mean"]) / norm["g.norm.m_std"]
    v = raw.v / norm["g.norm.v_std"]
    c = ((raw.cf - norm["g.norm.c_mean"]) / norm["g.norm.c_std"])[:, None, :].expand(b, t, 9) + noise
    e = torch.log(emotion if emotion.dim() == 2 else emotion[:, None].expand(b, t))[..., None]
    return {"m": m, "v": v, "d": v.abs(), "c": c, "e": e}


def g_targets(camera: Tensor, raw: GRaw) -> Tensor:
    """Ground-truth Δ_t = C'_t − C^f_placement in the canonical frame (B, T, 6).

    The dataset's trajectory angles are unwrapped and C[0] ≈ C0*; whole turns between C[0] and C0*
    (the two are stored independently) are removed so Δ starts near zero."""
    canon = to_canonical_placement(camera, raw.origin[:, None, :], raw.heading[:, None])
    delta = canon - raw.cf_place[:, None, :]
    turns = torch.round(delta[:, :1, 3:] / 360.0) * 360.0
    delta[..., 3:] = delta[..., 3:] - turns
    return delta


def _spring(x: Tensor, v: Tensor, target: Tensor, omega: float, dt: float) -> Tuple[Tensor, Tensor]:
    """One exact step of x'' = −ω²(x − target) − 2ωx', as src/director/spring.rs::step."""
    e = math.exp(-omega * dt)
    d = x - target
    j = v + d * omega
    return target + (d + j * dt) * e, (v - j * (omega * dt)) * e


def follow(m: Tensor, frame: OutputFrame, fps: float = FPS) -> Tensor:
    """The output frame's displacement F_t (B, T, 6) in canonical placement form, from the
    canonical joint features `m` (B, T, 189; hips first): zero for "start"; for "follow" the
    spring's (x', z'): it starts on the first hips at rest, and each later frame t steps it
    towards `hips_t + v̂_t · 2/ω` (a critically damped spring trails a steady target by 2v/ω),
    where v̂ is a second spring (ω = velocity_omega) on the hips' ground velocity
    `(hips_t − hips_{t−1})·fps` from 0. Causal, so G's streaming form equals its batch form."""
    f = torch.zeros(m.shape[:-1] + (6,), dtype=m.dtype)
    if frame.kind == "start":
        return f
    hips = m[..., [0, 2]]
    dt, omega = 1.0 / fps, OMEGA_TAU_1PCT / frame.damping_s
    x, xv = hips[:, 0], torch.zeros_like(hips[:, 0])
    vs, vv = torch.zeros_like(x), torch.zeros_like(x)
    out = [x]
    for t in range(1, hips.shape[1]):
        vs, vv = _spring(vs, vv, (hips[:, t] - hips[:, t - 1]) * fps, frame.velocity_omega, dt)
        x, xv = _spring(x, xv, hips[:, t] + vs * (2.0 / omega), omega, dt)
        out.append(x)
    f[..., [0, 2]] = torch.stack(out, 1)
    return f


def g_to_world(delta: Tensor, raw: GRaw, frame: OutputFrame = START_FRAME) -> Tensor:
    """Cameras in the world (B, T, 6) from Δ (B, T, 6): `C' = C^f_placement + F_t + Δ`, then back."""
    place = raw.cf_place[:, None, :] + follow(raw.m, frame) + delta
    return to_world_placement(place, raw.origin[:, None, :], raw.heading[:, None])


@dataclass
class PsiInputs:
    """ψ's inputs for a batch: actor tokens (B, 21, 8), camera tokens (B, 6, 8), globals (B, 10)."""

    actor: Tensor
    camera: Tensor
    globals: Tensor
    heading: Tensor  # (B,) radians: the pose's canonical heading, used to apply Δ


def psi_inputs(pose: Tensor, camera: Tensor, intr: pj.Intrinsics) -> PsiInputs:
    """Features of one pose M0 (B, 126 | 21, 6) and camera C0 (B, 6), per docs/MODELS.md."""
    pos = positions(pose)
    comp = pj.evaluate(pos, camera, intr)
    w, hgt = float(intr.width_px), float(intr.height_px)
    u_hat = (2.0 * comp.uv[..., 0] / w - 1.0).clamp(-2.0, 2.0)
    v_hat = (2.0 * comp.uv[..., 1] / hgt - 1.0).clamp(-2.0, 2.0)
    actor = torch.stack([
        comp.cam_points[..., 0] / PSI_POS_SCALE, comp.cam_points[..., 1] / PSI_POS_SCALE,
        comp.cam_points[..., 2] / PSI_POS_SCALE, u_hat, v_hat, comp.visible.float(), comp.weights,
        (comp.cam_points[..., 2] > 0).float()], -1)

    origin, h = pj.canonical_frame(pos)
    canon = to_canonical_placement(camera, origin, h)
    ang = torch.deg2rad(canon[..., 3:6])
    a = torch.cat([canon[..., :3] / PSI_POS_SCALE, torch.sin(ang)], -1)
    bq = torch.cat([torch.zeros_like(canon[..., :3]), torch.cos(ang)], -1)
    onehot = torch.eye(6, dtype=camera.dtype).expand(camera.shape[:-1] + (6, 6))
    cam_tokens = torch.cat([a[..., None], bq[..., None], onehot], -1)

    dist = (camera[..., :3] - pos[..., pj.HIPS, :]).norm(dim=-1)
    ra = torch.deg2rad(comp.ra_deg)
    hc = comp.has_centre.float()
    s = comp.signed / w * hc[..., None]
    centre_u = (2.0 * comp.centre[..., 0] / w - 1.0) * hc
    centre_v = (2.0 * comp.centre[..., 1] / hgt - 1.0) * hc
    f_rel = (intr.focal_px() / w).expand(dist.shape) if intr.focal_px().dim() == 0 else intr.focal_px() / w
    globals_ = torch.stack([f_rel, torch.log(dist), torch.sin(ra), torch.cos(ra), comp.is_standing.float(),
                            s[..., 0], s[..., 1], comp.line_is_u.float(), centre_u, centre_v], -1)
    return PsiInputs(actor, cam_tokens, globals_, h)


def psi_apply(y: Tensor, camera: Tensor, h: Tensor) -> Tensor:
    """C0* from ψ's raw output y (B, 6): Δ = y ⊙ [0.5³, 10³]; position `C0.p + Ry(h)·Δ_p`, angles `C0 + Δ`."""
    delta = y * torch.tensor(PSI_DELTA_SCALE, dtype=y.dtype)
    dp = torch.einsum("...ij,...j->...i", pj.ry(h), delta[..., :3])
    return torch.cat([camera[..., :3] + dp, camera[..., 3:] + delta[..., 3:]], -1)


def stats(x: Tensor, dims: Tuple[int, ...]) -> Tuple[Tensor, Tensor]:
    """Mean and population std over `dims`, the std clamped below at 1e-3 (docs/MODELS.md)."""
    x = x.double()
    mean = x.mean(dims)
    std = x.var(dims, unbiased=False).sqrt().clamp_min(STD_FLOOR)
    return mean.float(), std.float()
