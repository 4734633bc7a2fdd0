"""Golden parity files (docs/MODELS.md, "Golden files"): ψ and G with seeded RANDOM weights
(`"trained": false`), small fixed synthetic inputs in world units, the features, every
intermediate layer output and the final cameras, so the Rust runtime can be checked layer by
layer to 1e-5. Everything is a function of fixed seeds: rerunning writes the same tensors.
"""
from __future__ import annotations

import dataclasses

import math
from pathlib import Path
from typing import Dict

import torch
from torch import Tensor

from . import export, features as ft, projection as pj
from .models import G, Psi

# A 1.75 m T-pose facing +Z (HumanBodyBones order), left arm along −X.
T_POSE = torch.tensor([
    [0.0, 1.0, 0.0], [0.0, 1.1, 0.0], [0.0, 1.3, 0.0], [0.0, 1.5, 0.0], [0.0, 1.62, 0.0],
    [-0.05, 1.45, 0.0], [-0.18, 1.45, 0.0], [-0.45, 1.45, 0.0], [-0.7, 1.45, 0.0],
    [0.05, 1.45, 0.0], [0.18, 1.45, 0.0], [0.45, 1.45, 0.0], [0.7, 1.45, 0.0],
    [-0.1, 0.95, 0.0], [-0.1, 0.52, 0.0], [-0.1, 0.08, 0.0], [-0.1, 0.02, 0.12],
    [0.1, 0.95, 0.0], [0.1, 0.52, 0.0], [0.1, 0.08, 0.0], [0.1, 0.02, 0.12],
])
CHEST, RIGHT_HAND = 2, 12
GOLDEN_FRAMES = 12
NOISE_STD = 0.1


def pose(position: tuple, heading_deg: float, gen: torch.Generator, lying: bool = False) -> Tensor:
    """A (126,) pose: the T-pose (tipped onto its back when `lying`), turned and placed, with
    random joint rotations of which some are offset by ±360° (the features must not notice)."""
    p = T_POSE.clone()
    if lying:  # rotate 90° about X around the feet: the body runs along +Z at hips height ≈ 0.1 m
        p = torch.stack([p[:, 0], 0.1 + 0.0 * p[:, 1], p[:, 1]], -1)
    p = p + 0.02 * torch.randn(p.shape, generator=gen)
    p = torch.einsum("ij,nj->ni", pj.ry(torch.tensor(math.radians(heading_deg))), p) + torch.tensor(position)
    angles = torch.empty(21, 3).uniform_(-60.0, 60.0, generator=gen)
    angles[:, 0] += heading_deg
    angles += 360.0 * torch.randint(-1, 2, (21, 3), generator=gen)
    return torch.cat([p, angles], -1).reshape(126)


def look_at(position: Tensor, target: Tensor, roll: float = 0.0) -> Tensor:
    """`Placement::looking_at` plus a roll: [x, y, z, yaw, pitch, roll]."""
    d = target - position
    yaw = math.degrees(math.atan2(d[0], d[2]))
    pitch = math.degrees(math.atan2(-d[1], math.hypot(d[0], d[2])))
    return torch.tensor([*position.tolist(), yaw, pitch, roll])


def randomise(model: torch.nn.Module, gen: torch.Generator) -> None:
    """Random values for LayerNorm affine and α (their defaults 1/0 would hide mistakes)."""
    with torch.no_grad():
        for name, p in model.named_parameters():
            if ".norm." in name or name.endswith("alpha") or "saliency" in name:
                p.copy_(torch.randn(p.shape, generator=gen) * 0.3 + (1.0 if name.endswith("norm.weight") else 0.0))


def psi_case() -> Dict[str, Tensor]:
    """Four shots: front (two thirds lines), right side (one line), lying seen from the side
    (horizontal lines), and a close-up with joints behind the camera and off frame."""
    gen = torch.Generator().manual_seed(1)
    standing = pose((1.0, 0.0, 2.0), 30.0, gen)
    lying = pose((-0.5, 0.0, 1.0), -100.0, gen, lying=True)
    s_pos = ft.positions(standing)
    facing = pj.facing(s_pos[None])[0]
    right = torch.tensor([facing[2], 0.0, -facing[0]])
    hips = s_pos[pj.HIPS]
    l_pos = ft.positions(lying)
    l_facing = pj.facing(l_pos[None])[0]
    l_right, l_spine = torch.tensor([l_facing[2], 0.0, -l_facing[0]]), l_pos[pj.SPINE]
    cams = [
        look_at(hips + 4.0 * facing + torch.tensor([0.3, 0.4, 0.0]), hips + torch.tensor([0.0, 0.2, 0.0]), 3.0),
        look_at(hips + 3.0 * right + torch.tensor([0.0, 0.5, 0.0]), hips + torch.tensor([0.2, 0.0, 0.0]), -2.0),
        look_at(l_spine + 3.0 * l_right + torch.tensor([0.0, 1.0, 0.0]), l_spine, 0.0),
        look_at(s_pos[CHEST] + 0.35 * facing, s_pos[RIGHT_HAND], 5.0),
    ]
    cams[0][3] += 360.0  # a wrapped yaw
    return {"in.pose": torch.stack([standing, standing, lying, standing]), "in.camera": torch.stack(cams)}


def psi_golden() -> tuple[Psi, Dict[str, Tensor]]:
    torch.manual_seed(10)
    model = Psi()
    randomise(model, torch.Generator().manual_seed(11))
    t = psi_case()
    intr = pj.Intrinsics(torch.tensor(50.0), gate_fit=pj.GATE_HORIZONTAL)
    t["in.intrinsics"] = intr.to_vector()
    x = ft.psi_inputs(t["in.pose"], t["in.camera"], intr)
    trace: Dict[str, Tensor] = {}
    with torch.no_grad():
        y = model(x.actor, x.camera, x.globals, trace)
        star = ft.psi_apply(y, t["in.camera"], x.heading)
    t.update({"out.psi.features.actor": x.actor, "out.psi.features.camera": x.camera,
              "out.psi.features.globals": x.globals, "out.psi.features.heading": x.heading})
    t.update(trace)
    t["out.psi.camera_star"] = star
    return model, t


def g_case() -> Dict[str, Tensor]:
    """One 12-frame shot: an actor walking along its heading (angles crossing ±180° and offset by
    whole turns), a tense per-frame emotion curve, and C0* behind its right shoulder."""
    gen = torch.Generator().manual_seed(2)
    start = pose((0.5, 0.0, -1.0), 170.0, gen)
    frames = []
    for t in range(GOLDEN_FRAMES):
        p = start.reshape(21, 6).clone()
        step = t / ft.FPS
        p[:, 0] += 1.2 * step * math.sin(math.radians(170.0))
        p[:, 2] += 1.2 * step * math.cos(math.radians(170.0))
        p[:, 1] += 0.03 * math.sin(2 * math.pi * 2.0 * step)
        p[:, 3:] += 25.0 * math.sin(2 * math.pi * 1.5 * step) * torch.linspace(-1, 1, 21)[:, None]
        frames.append(p.reshape(126))
    motion = torch.stack(frames)[None]
    hips = ft.positions(start)[pj.HIPS]
    c0_star = look_at(hips + torch.tensor([-2.0, 0.6, 3.0]), hips + torch.tensor([0.0, 0.3, 0.0]), 2.0)
    emotion = torch.linspace(1.5, 2.0, GOLDEN_FRAMES)[None]
    noise = torch.randn(1, GOLDEN_FRAMES, 9, generator=gen) * NOISE_STD
    return {"in.motion": motion, "in.c0_star": c0_star[None], "in.emotion": emotion, "in.noise": noise}


def g_golden() -> tuple[G, Dict[str, Tensor]]:
    torch.manual_seed(20)
    model = G()
    gen = torch.Generator().manual_seed(21)
    randomise(model, gen)
    with torch.no_grad():  # non-trivial normalisation statistics
        for name, buf in model.norm.named_buffers():
            if name.endswith("mean"):
                buf.copy_(torch.randn(buf.shape, generator=gen) * 0.5)
            else:
                buf.copy_(torch.empty(buf.shape).uniform_(0.5, 2.0, generator=gen))
    t = g_case()
    # Features in float64, rounded once to float32, as the Rust runtime computes them: V differences
    # consecutive frames and scales by the frame rate, which would amplify float32 rounding past the
    # 1e-5 parity budget of the golden comparison.
    raw64 = ft.g_raw(t["in.motion"].double(), t["in.c0_star"].double())
    raw = dataclasses.replace(raw64, **{f.name: getattr(raw64, f.name).float() for f in dataclasses.fields(raw64)})
    x = ft.g_normalise(raw, t["in.emotion"], model.norm_dict(), t["in.noise"])
    trace: Dict[str, Tensor] = {}
    with torch.no_grad():
        delta = model.delta(x, trace)
        cameras = ft.g_to_world(delta, raw, model.output_frame)
    t.update({"out.g.features.m_raw": raw.m, "out.g.features.v_raw": raw.v, "out.g.features.cf_raw": raw.cf,
              "out.g.features.cf_placement": raw.cf_place, "out.g.features.origin": raw.origin,
              "out.g.features.heading": raw.heading})
    t.update({f"out.g.features.{k}": v for k, v in x.items()})
    t.update(trace)
    t["out.g.cameras"] = cameras
    return model, t


def write_all(out: Path) -> None:
    """Writes `golden_psi.safetensors` and `golden_g.safetensors` into `out`."""
    provenance = {"data": "synthetic golden inputs (cinecam_train.golden)", "commit": "n/a", "seed": 0,
                  "steps": 0, "metrics": {}}
    psi, tp = psi_golden()
    export.save(psi, out / "golden_psi.safetensors", trained=False, noise_std=0.0, provenance=provenance, extra=tp)
    g, tg = g_golden()
    export.save(g, out / "golden_g.safetensors", trained=False, noise_std=NOISE_STD, provenance=provenance, extra=tg)
    for name in ("golden_psi.safetensors", "golden_g.safetensors"):
        print(f"{out / name}: {(out / name).stat().st_size} bytes")
