#!/usr/bin/env bash
# The training pipeline's tests (docs/TRAINING.md): builds the cdylib for the projection parity
# test, makes or reuses a venv at ${CINECAM_VENV:-.venv-train} with torch 2.5.1 (CPU), numpy,
# safetensors, tqdm and pytest, then runs training/tests (wrap invariance, parity with Rust,
# golden files reproducible, D/AE shapes, a smoke training whose export loads).
set -euo pipefail
cd "$(dirname "$0")/.."
VENV="${CINECAM_VENV:-.venv-train}"
VENV_ABS="$(cd "$(dirname "$VENV")" && pwd)/$(basename "$VENV")"
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
if ! "$VENV/bin/python" -c "import torch, numpy, safetensors, tqdm, pytest" 2>/dev/null; then
  "$VENV/bin/pip" install --quiet torch==2.5.1 numpy safetensors tqdm pytest
fi
echo "== cargo build (libcinecam.so for the parity test; reuses the test build)"
cargo build -p cinecam --lib --locked
export CINECAM_LIBRARY="${CINECAM_LIBRARY:-$PWD/${CARGO_TARGET_DIR:-target}/debug/libcinecam.so}"
echo "== training/tests"
cd training
PYTHONPATH="$PWD:$PWD/../bindings/python${PYTHONPATH:+:$PYTHONPATH}" "$VENV_ABS/bin/python" -m pytest -q tests
