"""Shared test set-up: two threads, the project's Python bindings importable."""
import sys
from pathlib import Path

import torch

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "bindings" / "python"))
torch.set_num_threads(2)
