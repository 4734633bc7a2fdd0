#!/usr/bin/env bash
# Assembles the Unity package com.cinecam.camera as users install it, from the in-tree package
# (unity-sample/Packages/com.cinecam.camera: its tracked and untracked-but-not-ignored files), the
# C# bindings, the example take and the native plugins of every platform that has been built:
#   Linux   x86_64  target/release/libcinecam.so                         (cargo build --release, here)
#   Windows x86_64  target/x86_64-pc-windows-gnu/release/cinecam.dll     (scripts/build-windows.sh)
#   macOS           target/universal2-apple-darwin/release/libcinecam.dylib  (scripts/build-macos.sh),
#                   else target/{aarch64,x86_64}-apple-darwin/release/libcinecam.dylib, joined with lipo
# Each plugin is stripped (scripts/split-debug.sh; one already split, as build-windows.sh and
# build-macos.sh leave theirs, is taken with its debug file) and, release, must be at most 3 MB
# (per architecture for a universal dylib); its debug information goes into a separate archive,
# never into the package. Writes
#   OUT/com.cinecam.camera-VERSION.tgz                     Package Manager ▸ Add package from tarball
#   OUT/com.cinecam.camera-VERSION-debug-symbols.tar.gz    Plugins/<platform>/<library>.debug
#   OUT/stage/package/                                     the package, as in the tarball
# and, with --branch NAME, commits the package (package.json at the root) on branch NAME, with
# the previous package commit as parent, so it can be installed from a git URL ending in #NAME
# once the branch is pushed (this script never pushes). Never on the checked-out branch.
#
# Usage: scripts/build-unity-package.sh [--debug] [--lib-dir DIR] [--out DIR] [--branch NAME] [--repo GIT_DIR]
#   --debug        the debug library (quick checks; no size limit) instead of cargo build --release
#   --lib-dir DIR  take the Linux library from DIR/libcinecam.so and build nothing
#   --out DIR      where the results go (default target/unity-package)
#   --branch NAME  also commit the package on branch NAME (e.g. upm)
#   --repo GIT_DIR the repository that gets the branch (default this one)
# CARGO_TARGET_DIR is honoured (default target/).
set -euo pipefail
cd "$(dirname "$0")/.."
repo_root=$(pwd)
. scripts/build-unity-common.sh

profile=release
lib_dir=
out=
branch=
git_dir=
while [ $# -gt 0 ]; do
  case "$1" in
    --debug) profile=debug ;;
    --lib-dir) lib_dir=$2; shift ;;
    --out) out=$2; shift ;;
    --branch) branch=$2; shift ;;
    --repo) git_dir=$2; shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "build-unity-package.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done
target_dir=${CARGO_TARGET_DIR:-target}
out=${out:-$target_dir/unity-package}
mkdir -p "$out"
out=$(cd "$out" && pwd)
src=$UNITY_PACKAGE_SRC
version=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["version"])' "$src/package.json")
max_bytes=3000000  # a stripped release plugin; the Linux one is about 1.7 MB

if [ -z "$lib_dir" ]; then
  echo "== cargo build -p cinecam --lib ($profile)"
  if [ $profile = release ]; then cargo build --locked --release -p cinecam --lib; else cargo build --locked -p cinecam --lib; fi
fi

# ---- the package's own files ---------------------------------------------------------------------
stage=$out/stage
symbols=$out/symbols
rm -rf "$stage" "$symbols"
mkdir -p "$stage/package" "$symbols"
pkg=$stage/package
git ls-files -z --cached --others --exclude-standard -- "$src" | while IFS= read -r -d '' f; do
  [ -f "$f" ] || continue  # deleted in the working tree
  rel=${f#"$src"/}
  mkdir -p "$pkg/$(dirname "$rel")"
  cp "$f" "$pkg/$rel"
done
unity_copy_bindings "$pkg"
unity_copy_sample_take "$pkg"

# ---- native plugins --------------------------------------------------------------------------------
add_plugin() {  # add_plugin SOURCE DEST_IN_PACKAGE OBJCOPY: copy, strip, debug info aside
  local from=$1 rel=$2 objcopy=$3
  mkdir -p "$pkg/$(dirname "$rel")" "$symbols/$(dirname "$rel")"
  cp "$from" "$pkg/$rel"
  # A library split already (build-windows.sh leaves its DLL so) brings its debug file, and
  # split-debug.sh then leaves both as they are.
  if [ -f "$from.debug" ]; then cp "$from.debug" "$pkg/$rel.debug"; fi
  scripts/split-debug.sh "$pkg/$rel" "$objcopy" >/dev/null
  mv "$pkg/$rel.debug" "$symbols/$rel.debug"
}

built=()
linux=${lib_dir:+$lib_dir/libcinecam.so}
linux=${linux:-$target_dir/$profile/libcinecam.so}
if [ -f "$linux" ]; then add_plugin "$linux" Plugins/Linux/x86_64/libcinecam.so objcopy; built+=(Linux); fi

windows=$target_dir/x86_64-pc-windows-gnu/$profile/cinecam.dll
if [ -z "$lib_dir" ] && [ -f "$windows" ]; then
  command -v x86_64-w64-mingw32-objcopy >/dev/null || { echo "build-unity-package.sh: $windows needs x86_64-w64-mingw32-objcopy (Debian: binutils-mingw-w64-x86-64)" >&2; exit 1; }
  add_plugin "$windows" Plugins/Windows/x86_64/cinecam.dll x86_64-w64-mingw32-objcopy
  built+=(Windows)
fi

# macOS: scripts/build-macos.sh's universal2 dylib (stripped, signed, dSYM beside it), else one
# made here from the two architectures, else the one there is.
lipo=$(command -v lipo || command -v llvm-lipo || ls /usr/lib/llvm-*/bin/llvm-lipo 2>/dev/null | tail -1 || true)
macs=()
if [ -z "$lib_dir" ]; then
  for triple in universal2-apple-darwin universal-apple-darwin; do
    f=$target_dir/$triple/$profile/libcinecam.dylib
    if [ -f "$f" ] && [ ${#macs[@]} = 0 ]; then macs=("$f"); fi
  done
  if [ ${#macs[@]} = 0 ]; then
    for triple in aarch64-apple-darwin x86_64-apple-darwin; do
      f=$target_dir/$triple/$profile/libcinecam.dylib
      if [ -f "$f" ]; then macs+=("$f"); fi
    done
  fi
fi
if [ ${#macs[@]} -gt 0 ]; then
  dest=$pkg/Plugins/macOS/libcinecam.dylib
  mkdir -p "$(dirname "$dest")" "$symbols/Plugins/macOS"
  if [ ${#macs[@]} = 2 ] && [ -n "$lipo" ]; then
    "$lipo" -create "${macs[@]}" -output "$dest"  # lipo keeps each slice (and its signature) as it is
  else
    [ ${#macs[@]} = 1 ] || echo "build-unity-package.sh: two macOS architectures but no lipo/llvm-lipo to join them; shipping ${macs[0]} only" >&2
    macs=("${macs[0]}")
    cp "${macs[0]}" "$dest"
  fi
  # Mach-O keeps its DWARF in a .dSYM (dsymutil), not in the dylib. build-macos.sh strips the
  # dylib and writes the .dSYM beside it; stripping again would break the arm64 slice's code
  # signature, so a dylib that comes with a .dSYM ships as it is, and its .dSYM goes with the
  # other debug information.
  stripped=1
  for m in "${macs[@]}"; do
    triple=$(basename "$(dirname "$(dirname "$m")")")  # target/<triple>/<profile>/libcinecam.dylib
    if [ -d "$m.dSYM" ]; then mkdir -p "$symbols/Plugins/macOS/$triple" && cp -r "$m.dSYM" "$symbols/Plugins/macOS/$triple/"; else stripped=0; fi
  done
  if [ $stripped = 0 ]; then
    if file "$dest" | grep -q arm64; then
      echo "build-unity-package.sh: $dest has an arm64 slice and no .dSYM beside its source: shipped as built (stripping here would invalidate its signature; use scripts/build-macos.sh)" >&2
    else
      strip_macho=$(command -v llvm-strip || { [ "$(uname -s)" = Darwin ] && command -v strip; } || true)
      [ -n "$strip_macho" ] || { echo "build-unity-package.sh: a macOS plugin needs llvm-strip (or strip on macOS) to be stripped" >&2; exit 1; }
      "$strip_macho" -x "$dest"
    fi
  fi
  built+=(macOS)
fi
[ ${#built[@]} -gt 0 ] || { echo "build-unity-package.sh: no library built (looked for $linux, $windows, target/*-apple-darwin/)" >&2; exit 1; }

# A plugin .meta without its library would make Unity warn on every import: drop the platforms not built.
for rel in Plugins/Linux/x86_64/libcinecam.so Plugins/Windows/x86_64/cinecam.dll Plugins/macOS/libcinecam.dylib; do
  [ -f "$pkg/$rel" ] || rm -f "$pkg/$rel.meta"
done
for dir in Plugins/Linux/x86_64 Plugins/Linux Plugins/Windows/x86_64 Plugins/Windows Plugins/macOS; do
  if [ -d "$pkg/$dir" ] && [ -z "$(ls -A "$pkg/$dir")" ]; then rmdir "$pkg/$dir"; fi
  [ -d "$pkg/$dir" ] || rm -f "$pkg/$dir.meta"
done

# The limit holds per architecture: a universal dylib is two libraries in one file.
too_big=0
check_size() {  # check_size FILE LABEL
  local size
  size=$(stat -c %s "$1")
  echo "plugin $2: $size bytes stripped ($profile)"
  if [ $profile = release ] && [ "$size" -gt $max_bytes ]; then echo "build-unity-package.sh: $2 is over $max_bytes bytes" >&2; too_big=1; fi
}
for rel in Plugins/Linux/x86_64/libcinecam.so Plugins/Windows/x86_64/cinecam.dll; do
  [ -f "$pkg/$rel" ] && check_size "$pkg/$rel" "$rel"
done
if [ -f "$pkg/Plugins/macOS/libcinecam.dylib" ]; then
  archs=$([ -n "$lipo" ] && "$lipo" -archs "$pkg/Plugins/macOS/libcinecam.dylib" 2>/dev/null || true)
  if [ "$(wc -w <<< "$archs")" -gt 1 ]; then
    echo "plugin Plugins/macOS/libcinecam.dylib: $(stat -c %s "$pkg/Plugins/macOS/libcinecam.dylib") bytes, universal ($archs)"
    for arch in $archs; do
      "$lipo" -thin "$arch" "$pkg/Plugins/macOS/libcinecam.dylib" -output "$out/slice-$arch"
      check_size "$out/slice-$arch" "Plugins/macOS/libcinecam.dylib [$arch]"
      rm -f "$out/slice-$arch"
    done
  else
    check_size "$pkg/Plugins/macOS/libcinecam.dylib" Plugins/macOS/libcinecam.dylib
  fi
fi
[ $too_big = 0 ] || exit 1

python3 tests/unity_stub/check_meta.py --built "$pkg"

# ---- archives (reproducible: sorted, no owners, the commit's time) ---------------------------------
mtime=@$(git log -1 --format=%ct 2>/dev/null || echo 0)
tar_flags=(--sort=name --owner=0 --group=0 --numeric-owner --mtime="$mtime" --format=gnu)
tarball=$out/$UNITY_PACKAGE_NAME-$version.tgz
tar "${tar_flags[@]}" -C "$stage" -cf - package | gzip -n -9 > "$tarball"
debug_archive=$out/$UNITY_PACKAGE_NAME-$version-debug-symbols.tar.gz
tar "${tar_flags[@]}" -C "$symbols" -cf - . | gzip -n -9 > "$debug_archive"
echo "tarball $tarball: $(stat -c %s "$tarball") bytes, $(tar -tzf "$tarball" | grep -vc '/$') files (plugins: ${built[*]}, $profile)"
echo "debug symbols $debug_archive: $(stat -c %s "$debug_archive") bytes"

# ---- the upm branch -------------------------------------------------------------------------------
if [ -n "$branch" ]; then
  git_dir=${git_dir:-$(git rev-parse --absolute-git-dir)}
  git_dir=$(cd "$git_dir" && pwd)
  case "$branch" in main | master | HEAD | "") echo "build-unity-package.sh: refusing to write branch '$branch'" >&2; exit 1 ;; esac
  current=$(git --git-dir="$git_dir" symbolic-ref -q --short HEAD || true)
  [ "$current" != "$branch" ] || { echo "build-unity-package.sh: $branch is checked out in $git_dir; choose another branch" >&2; exit 1; }
  index=$(mktemp)
  rm -f "$index"
  # A private index and the staged package as work tree: the repository's own index and files are untouched.
  GIT_INDEX_FILE=$index git --git-dir="$git_dir" --work-tree="$pkg" add --force -- .
  tree=$(GIT_INDEX_FILE=$index git --git-dir="$git_dir" write-tree)
  rm -f "$index"
  parent=$(git --git-dir="$git_dir" rev-parse -q --verify "refs/heads/$branch^{commit}" || true)
  if [ -n "$parent" ] && [ "$(git --git-dir="$git_dir" rev-parse "$parent^{tree}")" = "$tree" ]; then
    echo "branch $branch: unchanged ($(git --git-dir="$git_dir" rev-parse --short "$parent"))"
  else
    source_rev=$(git -C "$repo_root" rev-parse --short HEAD 2>/dev/null || echo unknown)
    # What the package is made of: its own files, the bindings and the library's sources.
    [ -z "$(git -C "$repo_root" status --porcelain -- "$src" bindings/csharp/src src include models build.rs Cargo.toml Cargo.lock 2>/dev/null)" ] ||
      source_rev="$source_rev + uncommitted changes"
    message="$UNITY_PACKAGE_NAME $version: the Unity package built from $source_rev (plugins: ${built[*]}, $profile)"
    commit=$(git --git-dir="$git_dir" commit-tree "$tree" ${parent:+-p "$parent"} -m "$message")
    git --git-dir="$git_dir" update-ref -m "build-unity-package.sh" "refs/heads/$branch" "$commit" ${parent:+"$parent"}
    echo "branch $branch: $(git --git-dir="$git_dir" rev-parse --short "$commit") $message"
  fi
  echo "install from a git URL: https://<host>/<owner>/cinecam.git#$branch (after git push <remote> $branch)"
fi
