#!/usr/bin/env bash
# The full test suite, as README.md documents it and CI runs it (.ci/run).
# Installs what it needs itself (Debian: mono, cmake; PyPI: numpy, pytest) on a machine with
# Rust, gcc and Python 3.11.
set -euo pipefail
cd "$(dirname "$0")/.."

command -v cc >/dev/null || { echo "installing gcc"; apt-get update -qq && apt-get install -y -qq gcc; }

echo "== cargo test (unit, integration, C ABI, header freshness, CLI)"
cargo test --all-targets --locked

echo "== bindings: C#, Unity (compile + Mono), Python, C++"
bash scripts/test-bindings.sh
echo "all tests passed"
