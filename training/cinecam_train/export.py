"""Weight files the Rust runtime loads (docs/MODELS.md, "Weight files"): safetensors, f32,
`__metadata__["cinecam"]` a JSON string with the sizes, conventions and provenance."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any, Dict, Optional

import torch
from safetensors.torch import load_file, save_file
from safetensors import safe_open
from torch import nn

from .features import OutputFrame
from .models import G, Psi

EMOTION_RANGE = [0.05, 3.0]


def git_commit(repo: Optional[Path] = None) -> str:
    """The checkout's commit, with `-dirty` when the tree has changes (training runs before the
    lead commits, so the marker says the weights came from uncommitted code)."""
    cwd = str(repo or Path(__file__).resolve().parents[2])
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=cwd, capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain"], cwd=cwd, capture_output=True, text=True).stdout.strip()
        return head + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def tensors(model: nn.Module) -> Dict[str, torch.Tensor]:
    """The state dict under the spec's names (`psi.*`, `g.*`), f32 and contiguous."""
    prefix = "psi" if isinstance(model, Psi) else "g"
    return {f"{prefix}.{k}": v.detach().float().contiguous().clone() for k, v in model.state_dict().items()}


def metadata(model: nn.Module, trained: bool, noise_std: float, provenance: Dict[str, Any]) -> Dict[str, str]:
    meta = {
        "format": "cinecam-weights", "version": 1, "model": "psi" if isinstance(model, Psi) else "g",
        "sizes": model.sizes, "skeleton": "unity-humanoid-21", "conventions": 1, "fps": 30,
        "emotion_range": EMOTION_RANGE, "noise_std": noise_std, "trained": trained, "provenance": provenance,
    }
    if isinstance(model, G):
        meta.update(model.output_frame.metadata())
    return {"cinecam": json.dumps(meta, sort_keys=True)}


def save(model: nn.Module, path: Path, trained: bool, noise_std: float, provenance: Dict[str, Any],
         extra: Optional[Dict[str, torch.Tensor]] = None) -> None:
    """Writes a weight file; `extra` adds tensors (golden files carry inputs and outputs)."""
    t = tensors(model)
    if extra:
        t.update({k: v.detach().float().contiguous() for k, v in extra.items()})
    path.parent.mkdir(parents=True, exist_ok=True)
    save_file(t, str(path), metadata=metadata(model, trained, noise_std, provenance))


def read_metadata(path: Path) -> Dict[str, Any]:
    with safe_open(str(path), framework="pt") as f:
        return json.loads(f.metadata()["cinecam"])


def load(path: Path) -> nn.Module:
    """Loads a weight file into a fresh ψ or G, refusing missing or extra model tensors."""
    meta = read_metadata(path)
    model: nn.Module = Psi(**{k.lower(): v for k, v in meta["sizes"].items()}) if meta["model"] == "psi" \
        else G(**{k.lower(): v for k, v in meta["sizes"].items()}, output_frame=OutputFrame.from_metadata(meta))
    prefix = meta["model"] + "."
    state = {k[len(prefix):]: v for k, v in load_file(str(path)).items() if k.startswith(prefix)}
    model.load_state_dict(state, strict=True)
    return model
