#!/usr/bin/env bash
# Builds the cinecam library for this machine and copies it, the C# bindings and the example
# take into the Unity package and sample (none of the copies is committed).
# Usage: scripts/build-unity-plugin.sh [--release]
# CARGO_TARGET_DIR is honoured (default target/).
set -euo pipefail
cd "$(dirname "$0")/.."

profile=debug
cargo_flags=()
if [ "${1:-}" = "--release" ]; then profile=release; cargo_flags=(--release); fi
target_dir=${CARGO_TARGET_DIR:-target}
cargo build -p cinecam --lib "${cargo_flags[@]}"

pkg=unity-sample/Packages/com.cinecam.camera
case "$(uname -s)" in
  Linux) src=libcinecam.so; dest=$pkg/Plugins/Linux/x86_64 ;;
  Darwin) src=libcinecam.dylib; dest=$pkg/Plugins/macOS ;;
  MINGW* | MSYS* | CYGWIN*) src=cinecam.dll; dest=$pkg/Plugins/Windows/x86_64 ;;
  *) echo "build-unity-plugin.sh: unsupported host $(uname -s)" >&2; exit 1 ;;
esac
[ "$(uname -m)" = x86_64 ] || [ "$(uname -s)" = Darwin ] || { echo "build-unity-plugin.sh: the package's .meta files cover x86_64 only" >&2; exit 1; }
cp "$target_dir/$profile/$src" "$dest/$src"

mkdir -p "$pkg/Runtime/Bindings" unity-sample/Assets/CinecamSample/Takes
cp bindings/csharp/src/*.cs "$pkg/Runtime/Bindings/"
cp examples/standing_talk.json unity-sample/Assets/CinecamSample/Takes/
echo "copied $src ($profile) to $dest, the C# bindings to $pkg/Runtime/Bindings, the example take to Assets/CinecamSample/Takes"
