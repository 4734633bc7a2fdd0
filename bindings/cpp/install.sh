#!/usr/bin/env bash
# Installs the C/C++ SDK into PREFIX: include/cinecam.h, include/cinecam.hpp, lib/libcinecam.*,
# lib/pkgconfig/cinecam.pc and lib/cmake/cinecam/ (find_package(cinecam)).
# Usage: bindings/cpp/install.sh PREFIX [LIBRARY_DIR]   (LIBRARY_DIR defaults to target/release)
set -euo pipefail
cd "$(dirname "$0")/../.."
prefix=${1:?usage: install.sh PREFIX [LIBRARY_DIR]}
libdir=${2:-target/release}
mkdir -p "$prefix/include" "$prefix/lib/pkgconfig" "$prefix/lib/cmake/cinecam"
prefix=$(cd "$prefix" && pwd)

# The version comes from the header, so the package files cannot drift from the library.
major=$(sed -n 's/^#define CINECAM_VERSION_MAJOR \([0-9]*\)$/\1/p' include/cinecam.h)
minor=$(sed -n 's/^#define CINECAM_VERSION_MINOR \([0-9]*\)$/\1/p' include/cinecam.h)
patch=$(sed -n 's/^#define CINECAM_VERSION_PATCH \([0-9]*\)$/\1/p' include/cinecam.h)
version="$major.$minor.$patch"

cp include/cinecam.h bindings/cpp/cinecam.hpp "$prefix/include/"
found=0
for lib in libcinecam.so libcinecam.dylib cinecam.dll cinecam.dll.lib; do
  if [ -f "$libdir/$lib" ]; then cp "$libdir/$lib" "$prefix/lib/"; found=1; fi
done
[ "$found" = 1 ] || { echo "install.sh: no cinecam library in $libdir (run cargo build --release)" >&2; exit 1; }

subst() { sed -e "s|@PREFIX@|$prefix|g" -e "s|@VERSION@|$version|g" -e "s|@VERSION_MAJOR@|$major|g" -e "s|@VERSION_MINOR@|$minor|g" "$1"; }
subst bindings/cpp/cinecam.pc.in > "$prefix/lib/pkgconfig/cinecam.pc"
subst bindings/cpp/cmake/cinecamConfig.cmake.in > "$prefix/lib/cmake/cinecam/cinecamConfig.cmake"
subst bindings/cpp/cmake/cinecamConfigVersion.cmake.in > "$prefix/lib/cmake/cinecam/cinecamConfigVersion.cmake"
echo "installed cinecam $version into $prefix"
