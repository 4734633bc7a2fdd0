#!/usr/bin/env bash
# The full test suite, as README.md documents it and CI runs it (.ci/run).
# Installs what it needs itself on a machine with Rust, gcc and Python 3.11 (Debian: mono, cmake,
# nunit, mingw-w64, wine; PyPI: numpy, pytest, PyTorch 2.5.1, build, auditwheel, ziglang;
# crates.io: cargo-fuzz, cargo-zigbuild; rustup: the windows-gnu target; the nightly toolchain is
# on the base image).
set -euo pipefail
cd "$(dirname "$0")/.."

command -v cc >/dev/null || { echo "installing gcc"; apt-get update -qq && apt-get install -y -qq gcc; }

echo "== cargo test (unit, integration, C ABI, header freshness, CLI)"
cargo test --workspace --all-targets --locked

echo "== bad-input contract incl. a panic forced through every export (feature test-hooks)"
cargo test --locked -p cinecam --features test-hooks --test errors

echo "== bindings: C#, Unity (compile + Mono), Python, C++"
bash scripts/test-bindings.sh

echo "== Windows: cinecam.dll cross-built with mingw-w64, the C and C++ tests under Wine"
bash scripts/test-windows.sh

echo "== training pipeline: PyTorch parity, golden files, smoke training"
bash scripts/test-training.sh

echo "== fuzz smoke (cargo-fuzz, <= 60 s of fuzzing)"
bash scripts/fuzz-smoke.sh
echo "all tests passed"
