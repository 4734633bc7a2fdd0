#!/usr/bin/env bash
# Builds the Python sdist and, from it, a manylinux_2_28 x86_64 wheel of bindings/python:
# `python -m build` packs the runtime crate into the sdist (rust/) and builds the wheel from that
# sdist, with zig (PyPI ziglang, through crates.io's cargo-zigbuild) linking the library against
# glibc 2.28; auditwheel then checks the wheel and tags it manylinux_2_28. The stripped library
# goes into the wheel, its debug info to OUT/debug/. Installs what it lacks (PyPI: build,
# auditwheel, patchelf, ziglang; crates.io: cargo-zigbuild).
# Usage: scripts/build-wheel.sh [OUT]   (default dist/python)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-dist/python}
mkdir -p "$out" && out=$(cd "$out" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
started=$SECONDS
say() { echo "build-wheel.sh [$((SECONDS - started)) s]: $*"; }

python3 -c "import build, auditwheel, ziglang" 2>/dev/null || { say "installing build auditwheel patchelf ziglang (PyPI)"; python3 -m pip install -q build auditwheel patchelf ziglang; }
command -v cargo-zigbuild >/dev/null || { say "installing cargo-zigbuild (crates.io, about a minute)"; cargo install -q --locked cargo-zigbuild; }
# pip builds in an isolated environment whose python3 lacks ziglang: give cargo-zigbuild a zig
# that runs this interpreter's.
mkdir -p "$work/bin"
printf '#!/bin/sh\nexec %q -m ziglang "$@"\n' "$(python3 -c 'import sys; print(sys.executable)')" > "$work/bin/zig"
chmod +x "$work/bin/zig"

say "python -m build (sdist, then the wheel from it; cargo zigbuild --target x86_64-unknown-linux-gnu.2.28)"
PATH="$work/bin:$PATH" CINECAM_CARGO_BUILD="cargo zigbuild" CINECAM_CARGO_TARGET=x86_64-unknown-linux-gnu.2.28 \
  CINECAM_DEBUG_DIR="$out/debug" python3 -m build -o "$work/built" bindings/python > "$work/build.log" 2>&1 ||
  { tail -40 "$work/build.log"; say "python -m build failed (log above)"; exit 1; }
say "auditwheel repair --plat manylinux_2_28_x86_64"
python3 -m auditwheel repair --plat manylinux_2_28_x86_64 -w "$work/repaired" "$work"/built/*.whl > "$work/audit.log" 2>&1 ||
  { cat "$work/audit.log"; exit 1; }
rm -f "$out"/cinecam-*.whl "$out"/cinecam-*.tar.gz
cp "$work"/repaired/*.whl "$work"/built/*.tar.gz "$out/"
python3 -m auditwheel show "$out"/*.whl | tr '\n' ' ' | grep -q 'consistent with the following platform tag: "manylinux_2_28_x86_64"' ||
  { python3 -m auditwheel show "$out"/*.whl; say "the wheel is not manylinux_2_28"; exit 1; }
for f in "$out"/*.whl "$out"/*.tar.gz; do say "$(basename "$f") $(( $(stat -c %s "$f") / 1024 )) KiB"; done
say "done: $out"
