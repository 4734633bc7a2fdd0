"""Smoke training: a few hundred steps of ψ and G on a tiny set, then export and reload, so the
test suite notices when any part of the pipeline rots. Without dataset directories it writes a
tiny synthetic set in the dataset format (docs/DATA.md) first, so it also runs on a fresh clone.
"""
from __future__ import annotations

import json
import math
import shutil
from pathlib import Path
from typing import Dict, Optional

import torch
from safetensors.torch import save_file

from . import export, golden, train_g, train_psi

FOCALS = (24.0, 35.0, 50.0, 85.0)


def _write_set(out: Path, name: str, splits: Dict[str, Dict[str, torch.Tensor]]) -> Path:
    """Shards + a manifest with the fields `data.py` reads."""
    out.mkdir(parents=True, exist_ok=True)
    shards = []
    for split, tensors in splits.items():
        file = f"{split}-00000.safetensors"
        save_file({k: v.contiguous() for k, v in tensors.items()}, str(out / file), metadata={"cinecam": f"{name} {split}"})
        shards.append({"file": file, "split": split, "samples": int(next(iter(tensors.values())).shape[0])})
    manifest = {"format": "cinecam-dataset/1", "set": name, "evaluation_only": False, "seed": 0,
                "sources": [{"name": "procedural", "licence": "MIT OR Apache-2.0", "training_allowed": True}],
                "shards": shards}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")
    return out


def synthetic_psi(out: Path, n: int, seed: int) -> Path:
    """Golden-style poses anywhere on the floor, cameras 2–6 m away aimed near the body."""
    gen = torch.Generator().manual_seed(seed)

    def split(count: int) -> Dict[str, torch.Tensor]:
        poses, cams = [], []
        for _ in range(count):
            place = torch.empty(2).uniform_(-2, 2, generator=gen)
            p = golden.pose((float(place[0]), 0.0, float(place[1])), float(torch.empty(1).uniform_(-180, 180, generator=gen)), gen)
            centre = p.reshape(21, 6)[1, :3]
            az, el = torch.empty(1).uniform_(0, 2 * math.pi, generator=gen).item(), torch.empty(1).uniform_(-0.1, 0.6, generator=gen).item()
            r = torch.empty(1).uniform_(2, 6, generator=gen).item()
            pos = centre + r * torch.tensor([math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)])
            cam = golden.look_at(pos, centre + 0.3 * torch.randn(3, generator=gen))
            poses.append(p)
            cams.append(cam)
        return {"pose": torch.stack(poses), "camera": torch.stack(cams),
                "focal_mm": torch.tensor(FOCALS)[torch.randint(0, 4, (count,), generator=gen)]}

    return _write_set(out, "psi", {"train": split(n), "test": split(n // 4)})


def synthetic_g(out: Path, n: int, seed: int, frames: int = 150) -> Path:
    """Walking actors with a following camera whose sway grows with E (a stand-in director)."""
    gen = torch.Generator().manual_seed(seed)
    t = torch.arange(frames) / 30.0

    def split(count: int) -> Dict[str, torch.Tensor]:
        motions, cams, starts, emotions = [], [], [], []
        for _ in range(count):
            heading = float(torch.empty(1).uniform_(-180, 180, generator=gen))
            p0 = golden.pose((0.0, 0.0, 0.0), heading, gen).reshape(21, 6)
            fwd = torch.tensor([math.sin(math.radians(heading)), 0.0, math.cos(math.radians(heading))])
            walk = p0[None].repeat(frames, 1, 1)
            walk[..., :3] += (1.0 * t)[:, None, None] * fwd
            walk[..., 3:] += 20.0 * torch.sin(2 * math.pi * 1.5 * t)[:, None, None] * torch.linspace(-1, 1, 21)[None, :, None]
            e = float(torch.tensor([0.5, 1.0, 1.5, 2.0])[torch.randint(0, 4, (1,), generator=gen)])
            c0 = golden.look_at(p0[0, :3] + torch.tensor([2.0, 0.8, 3.0]), p0[1, :3])
            cam = c0[None].repeat(frames, 1)
            cam[:, :3] += (1.0 * t)[:, None] * fwd
            cam[:, 3] += 2.0 * e * torch.sin(2 * math.pi * 0.8 * e * t)
            cam[:, 4] += 1.0 * e * torch.sin(2 * math.pi * 1.1 * e * t)
            motions.append(walk.reshape(frames, 126))
            cams.append(cam)
            starts.append(c0)
            emotions.append(e)
        return {"motion": torch.stack(motions), "camera": torch.stack(cams), "c0_star": torch.stack(starts),
                "emotion": torch.tensor(emotions), "focal_mm": torch.full((count,), 35.0)}

    return _write_set(out, "g", {"train": split(n), "test": split(n // 4)})


def run(out: Path, data_psi: Optional[str], data_g: Optional[str]) -> Dict[str, Dict]:
    """Trains ψ (120 steps of batch 128) and G (30 pretraining + 15 adversarial steps, batch 4, 24
    windows of 60 frames), exports `psi.safetensors` and `g.safetensors` into `out`, reloads them
    and checks their metadata. One thread (on a shared, loaded 2-core machine two threads fight
    the other jobs and run several times slower); sized to finish well under 2 minutes there."""
    torch.set_num_threads(1)
    if out.exists():
        shutil.rmtree(out)
    psi_dir = Path(data_psi) if data_psi else synthetic_psi(out / "data" / "psi", 1024, 1)
    g_dir = Path(data_g) if data_g else synthetic_g(out / "data" / "g", 24, 2, frames=60)
    tr, te = train_psi.load_sets(psi_dir, 1024, 256, distill=False, cache=None)
    cfg = train_psi.PsiConfig(variant="psi", steps=120, batch=128, train_limit=1024, test_limit=256,
                              milestones=(0.6, 0.85))
    _, psi_metrics = train_psi.train(cfg, psi_dir, out / "psi", tr, te)
    g_cfg = train_g.GConfig(pretrain_steps=30, ae_steps=15, adv_steps=15, batch=4, train_limit=24, test_limit=6,
                            pretrain_milestones=(0.6, 0.85))
    g_metrics = train_g.train_all(g_cfg, g_dir, out / "g", None, ("pretrain", "g"))
    shutil.copy(out / "psi" / "psi.safetensors", out / "psi.safetensors")
    shutil.copy(out / "g" / "g.safetensors", out / "g.safetensors")
    for name in ("psi", "g"):
        meta = export.read_metadata(out / f"{name}.safetensors")
        assert meta["format"] == "cinecam-weights" and meta["model"] == name and meta["trained"] is True, meta
        export.load(out / f"{name}.safetensors")
    summary = {"psi": psi_metrics, "g": g_metrics}
    print(json.dumps(summary, indent=2))
    return summary
