"""Differentiable camera projection f_p and the composition analysis, in PyTorch.

Mirrors `src/projection.rs`, `src/intrinsics.rs` and `src/composition.rs` (docs/CONVENTIONS.md):
left-handed, +Y up, metres, Euler angles in degrees with R = Ry(yaw)·Rx(pitch)·Rz(roll), pixels
with u right and v down from the top-left corner. Every function works on leading batch
dimensions, so the same code serves one sample (golden files) and batches of 1024 (training).
The hard versions (on-frame tests, Algorithm 1's branches) match Rust exactly; the soft ones
(`soft_on_frame`) are the smoothed surrogates the losses differentiate through.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Tuple

import torch
from torch import Tensor

HIPS, SPINE, NECK, HEAD = 0, 1, 3, 4
LEFT_UPPER_LEG, RIGHT_UPPER_LEG = 13, 17
JOINTS = 21
BODY_SIGMA_M = 0.35
LIE_THRESHOLD_M = 0.35
GATE_VERTICAL, GATE_HORIZONTAL, GATE_FILL, GATE_OVERSCAN = 0, 1, 2, 3


@dataclass
class Intrinsics:
    """Unity-style physical camera; `focal_mm` may be a per-sample tensor, the rest are shared.

    Stored in golden files as 7 floats `[focal_mm, sensor_w_mm, sensor_h_mm, width_px,
    height_px, gate_fit, near_clip_m]` (`to_vector`/`from_vector`).
    """

    focal_mm: Tensor
    sensor_w_mm: float = 36.0
    sensor_h_mm: float = 24.0
    width_px: int = 1920
    height_px: int = 1080
    gate_fit: int = GATE_HORIZONTAL
    near_clip_m: float = 0.1

    def gate_width_mm(self) -> float:
        """Width of the sensor region the image covers after the gate fit (`image_gate_mm().0`)."""
        aspect = self.width_px / self.height_px
        sensor_aspect = self.sensor_w_mm / self.sensor_h_mm
        fit_width = {
            GATE_HORIZONTAL: True,
            GATE_VERTICAL: False,
            GATE_FILL: aspect >= sensor_aspect,
            GATE_OVERSCAN: aspect < sensor_aspect,
        }[self.gate_fit]
        return self.sensor_w_mm if fit_width else self.sensor_h_mm * aspect

    def focal_px(self) -> Tensor:
        """Focal length in pixels (square pixels): `focal_mm · width_px / gate_width_mm`."""
        return self.focal_mm * (self.width_px / self.gate_width_mm())

    def to_vector(self) -> Tensor:
        f = self.focal_mm.reshape(-1)[0].item()
        return torch.tensor([f, self.sensor_w_mm, self.sensor_h_mm, self.width_px, self.height_px,
                             self.gate_fit, self.near_clip_m], dtype=torch.float32)

    @staticmethod
    def from_vector(v: Tensor) -> "Intrinsics":
        return Intrinsics(v[0].clone(), float(v[1]), float(v[2]), int(v[3]), int(v[4]), int(v[5]), float(v[6]))


def ry(angle_rad: Tensor) -> Tensor:
    """Rotation about +Y; positive turns +Z towards +X (left-handed yaw)."""
    c, s = torch.cos(angle_rad), torch.sin(angle_rad)
    o, z = torch.ones_like(c), torch.zeros_like(c)
    return torch.stack([torch.stack([c, z, s], -1), torch.stack([z, o, z], -1), torch.stack([-s, z, c], -1)], -2)


def euler_matrix(yaw_deg: Tensor, pitch_deg: Tensor, roll_deg: Tensor) -> Tensor:
    """`Ry(yaw)·Rx(pitch)·Rz(roll)` as a (..., 3, 3) matrix (glam's `EulerRot::YXZ`)."""
    y, p, r = (torch.deg2rad(a) for a in (yaw_deg, pitch_deg, roll_deg))
    cy, sy, cp, sp, cr, sr = torch.cos(y), torch.sin(y), torch.cos(p), torch.sin(p), torch.cos(r), torch.sin(r)
    rows = [
        [cy * cr + sy * sp * sr, -cy * sr + sy * sp * cr, sy * cp],
        [cp * sr, cp * cr, -sp],
        [-sy * cr + cy * sp * sr, sy * sr + cy * sp * cr, cy * cp],
    ]
    return torch.stack([torch.stack(row, -1) for row in rows], -2)


def placement_matrix(placement: Tensor) -> Tensor:
    """Rotation matrix of `[x, y, z, yaw, pitch, roll]` placements (..., 6) → (..., 3, 3)."""
    return euler_matrix(placement[..., 3], placement[..., 4], placement[..., 5])


def to_camera_space(points: Tensor, camera: Tensor) -> Tensor:
    """World points (..., J, 3) into the camera frame of `camera` (..., 6): `Rᵀ·(p − c)`."""
    r = placement_matrix(camera)
    return torch.einsum("...ji,...nj->...ni", r, points - camera[..., None, :3])


def project(points: Tensor, camera: Tensor, intr: Intrinsics) -> Tuple[Tensor, Tensor, Tensor]:
    """f_p: returns (uv (..., J, 2) pixels, camera-space points (..., J, 3), on_frame (..., J) bool).

    Like Rust, uv is 0 for points at or behind the camera plane (depth ≤ 0); the division uses a
    safe depth there so gradients stay finite.
    """
    c = to_camera_space(points, camera)
    f = intr.focal_px()
    if f.dim() > 0:
        f = f.reshape(f.shape + (1,) * (c.dim() - 1 - f.dim()))
    front = c[..., 2] > 0
    z = torch.where(front, c[..., 2], torch.ones_like(c[..., 2]))
    u = intr.width_px * 0.5 + f * c[..., 0] / z
    v = intr.height_px * 0.5 - f * c[..., 1] / z
    uv = torch.where(front[..., None], torch.stack([u, v], -1), torch.zeros_like(c[..., :2]))
    on = (c[..., 2] > intr.near_clip_m) & (uv[..., 0] >= 0) & (uv[..., 0] <= intr.width_px) \
        & (uv[..., 1] >= 0) & (uv[..., 1] <= intr.height_px)
    return uv, c, on


def soft_on_frame(uv: Tensor, cam_points: Tensor, intr: Intrinsics, sharpness: float = 40.0) -> Tensor:
    """Smooth M_b: the product of sigmoids of the margins to the four frame edges (in units of
    the frame width) and to the near clip (in metres ×10), so a joint crossing an edge changes
    it continuously. `sharpness` 40 makes the transition about 5 % of the width wide."""
    w, h = float(intr.width_px), float(intr.height_px)
    u, v = uv[..., 0] / w, uv[..., 1] / w
    margins = torch.stack([u, 1.0 - u, v, h / w - v], -1)
    depth = torch.sigmoid(sharpness * 10.0 * (cam_points[..., 2] - intr.near_clip_m))
    return torch.sigmoid(sharpness * margins).prod(-1) * depth


def facing(pose_pos: Tensor) -> Tensor:
    """`Pose::facing`: (RightUpperLeg − LeftUpperLeg) × +Y flattened and normalised; +Z if degenerate."""
    right = pose_pos[..., RIGHT_UPPER_LEG, :] - pose_pos[..., LEFT_UPPER_LEG, :]
    f = torch.stack([-right[..., 2], torch.zeros_like(right[..., 0]), right[..., 0]], -1)
    n2 = (f * f).sum(-1, keepdim=True)
    unit_z = torch.zeros_like(f)
    unit_z[..., 2] = 1.0
    return torch.where(n2 > 1e-10, f / n2.clamp_min(1e-20).sqrt(), unit_z)


def heading(direction: Tensor) -> Tensor:
    """Heading (radians) of a direction about +Y: `atan2(x, z)`."""
    return torch.atan2(direction[..., 0], direction[..., 2])


def canonical_frame(pose_pos: Tensor) -> Tuple[Tensor, Tensor]:
    """The canonical frame of a shot from its first pose (..., 21, 3): origin `(hips.x, 0, hips.z)`
    and heading `h` (radians) of the actor's facing."""
    hips = pose_pos[..., HIPS, :]
    origin = torch.stack([hips[..., 0], torch.zeros_like(hips[..., 0]), hips[..., 2]], -1)
    return origin, heading(facing(pose_pos))


def body_weights(pose_pos: Tensor) -> Tensor:
    """Body-centre weights `exp(−d²/2σ²)`, d the joint's distance to the Spine joint (pose only)."""
    d2 = ((pose_pos - pose_pos[..., SPINE:SPINE + 1, :]) ** 2).sum(-1)
    return torch.exp(-d2 / (2.0 * BODY_SIGMA_M ** 2))


def relative_angle_deg(pose_pos: Tensor, camera_pos: Tensor) -> Tensor:
    """`ra` in [0°, 360°): from the actor's facing to the direction hips → camera."""
    to_cam = camera_pos - pose_pos[..., HIPS, :]
    ra = torch.rad2deg(heading(to_cam) - heading(facing(pose_pos)))
    ra = torch.remainder(ra, 360.0)
    return torch.where(ra >= 360.0, torch.zeros_like(ra), ra)


def standing(pose_pos: Tensor) -> Tensor:
    """Stance: `hpd = head.y − hips.y ≥ 0.35 m` counts as standing."""
    return (pose_pos[..., HEAD, 1] - pose_pos[..., HIPS, 1]) >= LIE_THRESHOLD_M


def target_lines(is_standing: Tensor, ra_deg: Tensor, intr: Intrinsics) -> Tuple[Tensor, Tensor]:
    """Algorithm 1: returns (line values (..., 2) in pixels, line_is_u (...) bool).

    A single line is returned twice (the paper's A_l⁰ = A_l¹)."""
    w, h = float(intr.width_px), float(intr.height_px)
    right = (ra_deg >= 45.0) & (ra_deg <= 135.0)
    left = (ra_deg >= 225.0) & (ra_deg <= 315.0)
    side = right | left
    line_is_u = is_standing | ~side
    u1, u2 = torch.full_like(ra_deg, w / 3.0), torch.full_like(ra_deg, w * 2.0 / 3.0)
    v1, v2 = torch.full_like(ra_deg, h / 3.0), torch.full_like(ra_deg, h * 2.0 / 3.0)
    first = torch.where(line_is_u, torch.where(is_standing & left, u2, u1), v1)
    second = torch.where(line_is_u, torch.where(is_standing & right, u1, u2), v2)
    return torch.stack([first, second], -1), line_is_u


def signed_line_distances(centre: Tensor, lines: Tensor, line_is_u: Tensor) -> Tensor:
    """Signed distances (..., 2) of a centre (..., 2) to its two lines: `centre[axis] − value`."""
    coord = torch.where(line_is_u, centre[..., 0], centre[..., 1])
    return coord[..., None] - lines


@dataclass
class Composition:
    """What the composition terms need for a batch of (pose, camera) pairs (hard, like Rust)."""

    uv: Tensor
    cam_points: Tensor
    visible: Tensor
    weights: Tensor
    centre: Tensor
    has_centre: Tensor
    ra_deg: Tensor
    is_standing: Tensor
    lines: Tensor
    line_is_u: Tensor
    signed: Tensor

    def rotsft_px(self) -> Tensor:
        """RoTSft: distance of the body centre to the nearer line (NaN without a centre)."""
        d = self.signed.abs().min(-1).values
        return torch.where(self.has_centre, d, torch.full_like(d, float("nan")))


def evaluate(pose_pos: Tensor, camera: Tensor, intr: Intrinsics) -> Composition:
    """`composition::evaluate` for pose positions (..., 21, 3) and cameras (..., 6)."""
    uv, cam_points, visible = project(pose_pos, camera, intr)
    weights = body_weights(pose_pos)
    wv = weights * visible.to(weights.dtype)
    total = wv.sum(-1)
    has_centre = total > 0
    centre = (uv * wv[..., None]).sum(-2) / torch.where(has_centre, total, torch.ones_like(total))[..., None]
    ra = relative_angle_deg(pose_pos, camera[..., :3])
    st = standing(pose_pos)
    lines, line_is_u = target_lines(st, ra, intr)
    signed = signed_line_distances(centre, lines, line_is_u)
    return Composition(uv, cam_points, visible, weights, centre, has_centre, ra, st, lines, line_is_u, signed)


def wrap_degrees(a: Tensor) -> Tensor:
    """Wraps angles into [−180°, 180°) (the sign at exactly ±180° is irrelevant for losses)."""
    return torch.remainder(a + 180.0, 360.0) - 180.0


DEG = math.pi / 180.0
