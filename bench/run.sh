#!/usr/bin/env bash
# cinecam against PyTorch eager and ONNX Runtime, one thread each, same weights and inputs, in one
# run: each runtime in its own process, one after the other. Prints the table of docs/PERFORMANCE.md.
# Needs a Python with torch, onnxruntime, onnx, safetensors, numpy (e.g. scripts/test-training.sh's venv).
# Usage: bench/run.sh [G_WEIGHTS] [PSI_WEIGHTS]   (defaults: models/*.safetensors, else the golden files)
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${CINECAM_PYTHON:-${CINECAM_VENV:-.venv-train}/bin/python}
g=${1:-models/g.safetensors}; [ -f "$g" ] || g=tests/fixtures/golden_g.safetensors
p=${2:-models/psi.safetensors}; [ -f "$p" ] || p=tests/fixtures/golden_psi.safetensors
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$PY" -c "import onnxruntime, onnx" 2>/dev/null || "$PY" -m pip install -q onnxruntime onnx
"$PY" bench/peers.py --weights "$g" --psi "$p" --out "$out" > "$out/peers.log"
cargo run --release --quiet --example nn_bench -- "$out"
