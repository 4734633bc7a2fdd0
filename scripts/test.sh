#!/usr/bin/env bash
# The full test suite, as README.md documents it and CI runs it (.ci/run).
# Installs what it needs itself; on a fresh machine it needs only Rust and a C compiler.
set -euo pipefail
cd "$(dirname "$0")/.."

command -v cc >/dev/null || { echo "installing gcc"; apt-get update -qq && apt-get install -y -qq gcc; }

echo "== cargo test (unit, integration, C ABI, header freshness, CLI)"
cargo test --all-targets --locked
echo "all tests passed"
