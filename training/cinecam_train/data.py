"""Reading the datasets `tools/src/dataset/` writes (docs/DATA.md): safetensors shards + manifest.json.

The ψ set gives (pose, rough camera, focal) triples; the G set gives 150-frame windows with E,
C0* and the reference director's trajectory, split by source clip. G windows are converted once
into canonical features (features.g_raw) and cached as a torch file keyed by the manifest hash,
so the variants and reruns do not pay the conversion again.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Dict, List, Optional

import torch
from safetensors.numpy import load_file
from torch import Tensor
from tqdm import tqdm

from . import features as ft

TRAINABLE_SOURCES = {"procedural", "cmu"}


def manifest(dataset: Path) -> dict:
    return json.loads((Path(dataset) / "manifest.json").read_text())


def manifest_hash(dataset: Path) -> str:
    """sha256 of manifest.json (it lists every shard with its size): the data's provenance."""
    return hashlib.sha256((Path(dataset) / "manifest.json").read_bytes()).hexdigest()


def check_trainable(man: dict, dataset: Path) -> None:
    """Refuses evaluation-only sets and any source other than procedural motion and CMU."""
    bad = [s["name"] for s in man["sources"] if not s["training_allowed"] or s["name"] not in TRAINABLE_SOURCES]
    if man.get("evaluation_only") or bad:
        raise ValueError(f"{dataset}: not trainable (evaluation-only or sources {bad}); only procedural and CMU may train")


def _shards(dataset: Path, split: str) -> List[dict]:
    return [s for s in manifest(dataset)["shards"] if s["split"] == split]


def _read(dataset: Path, split: str, names: List[str], limit: Optional[int]) -> Dict[str, Tensor]:
    out: Dict[str, List[Tensor]] = {n: [] for n in names}
    count = 0
    for shard in _shards(dataset, split):
        if limit is not None and count >= limit:
            break
        arrays = load_file(str(Path(dataset) / shard["file"]))
        take = shard["samples"] if limit is None else min(shard["samples"], limit - count)
        for n in names:
            out[n].append(torch.from_numpy(arrays[n][:take].copy()))
        count += take
    if count == 0:
        raise ValueError(f"{dataset}: no '{split}' samples")
    return {n: torch.cat(v) for n, v in out.items()}


def load_psi(dataset: Path, split: str, limit: Optional[int] = None) -> Dict[str, Tensor]:
    """ψ samples: pose (N, 126), camera (N, 6), focal_mm (N,), world frame; plus the stored
    distillation target c0_star (N, 6), whether it is solved (N,) and the camera's source
    camera_kind (N,) when the set has them (round 3, docs/DATA.md)."""
    man = manifest(dataset)
    if man["set"] != "psi":
        raise ValueError(f"{dataset}: a '{man['set']}' set, expected 'psi'")
    if split == "train":
        check_trainable(man, dataset)
    stored = {t["name"] for t in man.get("tensors", [])}  # the smoke set lists none
    return _read(dataset, split, ["pose", "camera", "focal_mm"] + [n for n in ("c0_star", "solved", "camera_kind") if n in stored], limit)


def load_g(dataset: Path, split: str, limit: Optional[int], cache: Optional[Path]) -> Dict[str, Tensor]:
    """G windows as canonical features: m (N, T, 189), cf (N, 9), cf_place, origin, heading,
    delta (N, T, 6) targets, emotion (N,), focal_mm (N,), plus the world c0_star and camera."""
    man = manifest(dataset)
    if man["set"] != "g":
        raise ValueError(f"{dataset}: a '{man['set']}' set, expected 'g'")
    if split == "train":
        check_trainable(man, dataset)
    key = f"g-{manifest_hash(dataset)[:16]}-{split}-{limit}.pt"
    if cache is not None and (Path(cache) / key).exists():
        return torch.load(Path(cache) / key, weights_only=True)
    raw = _read(dataset, split, ["motion", "camera", "c0_star", "emotion", "focal_mm"], limit)
    n = raw["motion"].shape[0]
    parts: Dict[str, List[Tensor]] = {}
    for lo in tqdm(range(0, n, 256), desc=f"G {split} features", unit="chunk", leave=False):
        sl = slice(lo, lo + 256)
        g = ft.g_raw(raw["motion"][sl], raw["c0_star"][sl])
        item = {"m": g.m, "cf": g.cf, "cf_place": g.cf_place, "origin": g.origin, "heading": g.heading,
                "delta": ft.g_targets(raw["camera"][sl], g)}
        for k, v in item.items():
            parts.setdefault(k, []).append(v)
    data = {k: torch.cat(v) for k, v in parts.items()}
    data.update(emotion=raw["emotion"], focal_mm=raw["focal_mm"], c0_star=raw["c0_star"], camera=raw["camera"])
    if cache is not None:
        Path(cache).mkdir(parents=True, exist_ok=True)
        torch.save(data, Path(cache) / key)
    return data


def g_batch_raw(data: Dict[str, Tensor], idx: Tensor) -> ft.GRaw:
    """A GRaw for the windows `idx`, V recomputed from M (not stored, to halve the memory)."""
    m = data["m"][idx]
    v = torch.zeros_like(m)
    v[:, 1:] = (m[:, 1:] - m[:, :-1]) * ft.FPS
    return ft.GRaw(m, v, data["cf"][idx], data["cf_place"][idx], data["origin"][idx], data["heading"][idx])
