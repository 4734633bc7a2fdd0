#!/usr/bin/env bash
# Cross-builds the Windows x86_64 library on Linux: target/x86_64-pc-windows-gnu/release/cinecam.dll
# (stripped, debug info in cinecam.dll.debug beside it) and its MinGW import library
# libcinecam.dll.a, with Debian's mingw-w64 as the linker. Installs what it needs if missing
# (apt: gcc-mingw-w64-x86-64-posix, binutils-mingw-w64-x86-64; rustup: x86_64-pc-windows-gnu).
# Then checks that the DLL exports every function include/cinecam.h declares and imports only
# DLLs every Windows 10/11 machine has. The linker is set here through the environment, so no
# other build sees it. scripts/test-windows.sh runs the C and C++ tests against it under Wine.
# Usage: scripts/build-windows.sh      (CARGO_TARGET_DIR is honoured; default target/)
set -euo pipefail
cd "$(dirname "$0")/.."

triple=x86_64-pc-windows-gnu
prefix=x86_64-w64-mingw32
out=${CARGO_TARGET_DIR:-target}/$triple/release
dll=$out/cinecam.dll
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

need=()
command -v $prefix-gcc >/dev/null || need+=(gcc-mingw-w64-x86-64-posix)
command -v $prefix-objdump >/dev/null || need+=(binutils-mingw-w64-x86-64)
if [ ${#need[@]} -gt 0 ]; then
  echo "== apt-get install ${need[*]}"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
if ! rustup target list --installed | grep -qx $triple; then
  echo "== rustup target add $triple"
  rustup target add $triple
fi

echo "== cargo build --release -p cinecam --lib --target $triple"
CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=${CINECAM_MINGW_CC:-$prefix-gcc} \
  cargo build --locked --release -p cinecam --lib --target $triple
# A DLL cargo did not relink is still split from the last run; split-debug.sh leaves it so.
scripts/split-debug.sh "$dll" $prefix-objcopy

# Exports: every cinecam_ function the header declares, and nothing else named cinecam_.
"$prefix-objdump" -p "$dll" > "$tmp/objdump.txt"
sed -n '/^\[Ordinal\/Name Pointer\] Table/,/^$/p' "$tmp/objdump.txt" |
  sed -nE 's/^[[:space:]]*\[ *[0-9]+\] ([A-Za-z0-9_@?$]+)$/\1/p' | sort -u > "$out/cinecam.dll.exports.txt"
grep '^cinecam_' "$out/cinecam.dll.exports.txt" > "$tmp/exported.txt" || true
grep -oE '\bcinecam_[A-Za-z0-9_]+[[:space:]]*\(' include/cinecam.h | tr -d ' \t(' | sort -u > "$tmp/header.txt"
if ! diff "$tmp/header.txt" "$tmp/exported.txt" > "$tmp/diff.txt"; then
  echo "build-windows.sh: the DLL's exports differ from the header's functions (< header only, > DLL only):" >&2
  cat "$tmp/diff.txt" >&2
  exit 1
fi
echo "exports: all $(wc -l < "$tmp/header.txt") functions of include/cinecam.h; $(wc -l < "$out/cinecam.dll.exports.txt") names in all"

# For MSVC: a module-definition file and an import library made from it by MinGW's dlltool,
# named as cargo names the MSVC target's (cinecam.dll.lib). On Windows, `lib /def:cinecam.def
# /machine:x64 /out:cinecam.dll.lib` makes the same from the .def.
{ echo "LIBRARY cinecam.dll"; echo "EXPORTS"; sed 's/^/    /' "$out/cinecam.dll.exports.txt"; } > "$out/cinecam.def"
"$prefix-dlltool" --machine i386:x86-64 --input-def "$out/cinecam.def" --dllname cinecam.dll --output-lib "$out/cinecam.dll.lib"

# Imports: system DLLs only (no libgcc_s_seh-1.dll, libwinpthread-1.dll, libstdc++-6.dll).
imports=$(grep -oE 'DLL Name: .*' "$tmp/objdump.txt" | cut -d' ' -f3 | sort -fu | tr '\n' ' ')
echo "imports: $imports"
for name in $imports; do
  case "${name,,}" in
    kernel32.dll | ntdll.dll | msvcrt.dll | ucrtbase.dll | api-ms-win-*.dll | bcrypt.dll | bcryptprimitives.dll | \
      userenv.dll | ws2_32.dll | advapi32.dll | secur32.dll | shell32.dll | ole32.dll | user32.dll) ;;
    *) echo "build-windows.sh: cinecam.dll needs $name, which a Windows machine may lack" >&2; exit 1 ;;
  esac
done
echo "built $dll ($(( $(stat -c %s "$dll") / 1024 )) KiB stripped, debug info in cinecam.dll.debug)"
echo "import libraries: $out/libcinecam.dll.a (MinGW, from cargo), $out/cinecam.dll.lib (from cinecam.def)"
