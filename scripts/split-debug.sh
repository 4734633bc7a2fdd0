#!/usr/bin/env bash
# Strips a shipped library in place and keeps its debug information beside it: LIBRARY.debug,
# linked back by a .gnu_debuglink section so gdb, perf and crash tools find it again.
# Everything that packages the library (Unity plugins, wheels, the C/C++ install) calls this.
# Usage: scripts/split-debug.sh LIBRARY [OBJCOPY]   (OBJCOPY: e.g. x86_64-w64-mingw32-objcopy for a DLL)
set -euo pipefail
lib=${1:?usage: split-debug.sh LIBRARY [OBJCOPY]}
objcopy=${2:-objcopy}
[ -f "$lib" ] || { echo "split-debug.sh: no file $lib" >&2; exit 1; }
command -v "$objcopy" >/dev/null || { echo "split-debug.sh: $objcopy not found (Debian: binutils, or binutils-mingw-w64 for DLLs)" >&2; exit 1; }
# A library split before (a rerun over an output cargo did not relink) keeps the debug file it has:
# splitting it again would replace LIBRARY.debug with an empty one.
if "${objcopy%objcopy}objdump" -h "$lib" | grep -q '\.gnu_debuglink'; then
  [ -f "$lib.debug" ] || { echo "split-debug.sh: $lib is already stripped and $lib.debug is missing; rebuild it" >&2; exit 1; }
  echo "split-debug.sh: $lib already split, debug info in $lib.debug"
  exit 0
fi
"$objcopy" --only-keep-debug "$lib" "$lib.debug"
# --strip-unneeded also drops the local symbols a stripped library has no use for; exports stay.
"$objcopy" --strip-unneeded --remove-section=.comment "$lib"
(cd "$(dirname "$lib")" && "$objcopy" --add-gnu-debuglink="$(basename "$lib").debug" "$(basename "$lib")")
echo "split-debug.sh: $lib $(( $(stat -c %s "$lib") / 1024 )) KiB, debug info in $lib.debug"
