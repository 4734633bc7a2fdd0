#!/usr/bin/env bash
# The sample workflow: builds the cinecam library for this machine and makes the in-tree package
# (unity-sample/Packages/com.cinecam.camera, referenced by the sample project as a file: package)
# complete: the library in Plugins/<platform>/ (not stripped), the C# bindings in Runtime/Bindings,
# the example take in Samples~/SampleScene/Takes, and the sample itself copied into the project's
# Assets/CinecamSample (what Package Manager's Import button does). None of the copies is
# committed. To ship the package, use scripts/build-unity-package.sh instead.
# Usage: scripts/build-unity-plugin.sh [--release]
# CARGO_TARGET_DIR is honoured (default target/).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/build-unity-common.sh

profile=debug
cargo_flags=()
if [ "${1:-}" = "--release" ]; then profile=release; cargo_flags=(--release); fi
target_dir=${CARGO_TARGET_DIR:-target}
cargo build -p cinecam --lib "${cargo_flags[@]}"

pkg=$UNITY_PACKAGE_SRC
case "$(uname -s)" in
  Linux) src=libcinecam.so; dest=$pkg/Plugins/Linux/x86_64 ;;
  Darwin) src=libcinecam.dylib; dest=$pkg/Plugins/macOS ;;
  MINGW* | MSYS* | CYGWIN*) src=cinecam.dll; dest=$pkg/Plugins/Windows/x86_64 ;;
  *) echo "build-unity-plugin.sh: unsupported host $(uname -s)" >&2; exit 1 ;;
esac
[ "$(uname -m)" = x86_64 ] || [ "$(uname -s)" = Darwin ] || { echo "build-unity-plugin.sh: the package's .meta files cover x86_64 only" >&2; exit 1; }
cp "$target_dir/$profile/$src" "$dest/$src"

unity_copy_bindings "$pkg"
unity_copy_sample_take "$pkg"
rm -rf unity-sample/Assets/CinecamSample unity-sample/Assets/CinecamSample.meta
mkdir -p unity-sample/Assets
cp -r "$pkg/Samples~/SampleScene" unity-sample/Assets/CinecamSample
echo "copied $src ($profile) to $dest, the C# bindings to $pkg/Runtime/Bindings, the sample (with the example take) to unity-sample/Assets/CinecamSample"
