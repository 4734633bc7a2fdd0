"""Run directories: every training run writes its config, a log and its metrics outside git."""
from __future__ import annotations

import json
import logging
import random
import time
from pathlib import Path
from typing import Any, Dict

import numpy as np
import torch


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


class Run:
    """`<out>/config.json`, `<out>/train.log`, `<out>/metrics.json` for one training run."""

    def __init__(self, out: Path, config: Dict[str, Any]) -> None:
        self.out = Path(out)
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out / "config.json").write_text(json.dumps(config, indent=2, sort_keys=True, default=str) + "\n")
        self.log = logging.getLogger(f"cinecam_train.{self.out}")
        self.log.setLevel(logging.INFO)
        self.log.handlers.clear()
        handler = logging.FileHandler(self.out / "train.log", mode="w")
        handler.setFormatter(logging.Formatter("%(asctime)s %(message)s"))
        self.log.addHandler(handler)
        self.started = time.time()

    def info(self, message: str) -> None:
        self.log.info(message)

    def finish(self, metrics: Dict[str, Any]) -> Dict[str, Any]:
        metrics = dict(metrics, wall_s=round(time.time() - self.started, 1))
        (self.out / "metrics.json").write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
        self.info(f"done: {json.dumps(metrics, sort_keys=True)}")
        return metrics
