"""Shared paths: CINECAM_TARGET_DIR (default target/debug) holds the cdylib and the CLI."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
TARGET = Path(os.environ.get("CINECAM_TARGET_DIR", REPO / "target" / "debug"))
os.environ.setdefault("CINECAM_LIBRARY", str(TARGET / "libcinecam.so"))
EXAMPLES = ["standing_talk", "sitting", "lying", "walking_past"]


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def target() -> Path:
    return TARGET
