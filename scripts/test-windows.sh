#!/usr/bin/env bash
# Tests the Windows x86_64 cinecam.dll on Linux: builds it (scripts/build-windows.sh), compiles
# the C ABI test (tests/c/test_abi.c) and the C++ wrapper tests (bindings/cpp/tests/*.cpp) with
# mingw-w64, links a program against cinecam.dll.lib with an MSVC-style linker (rust-lld's
# link flavour), and runs them all under Wine, headless, in a throwaway Wine prefix.
# Installs what it needs if missing (apt: g++-mingw-w64-x86-64-posix, wine64).
# Usage: scripts/test-windows.sh [--rust]
#   --rust  also runs the runtime's Rust unit and integration tests built for Windows under Wine
#           (all but tests/c_abi.rs, which links a Linux C program; feature test-hooks on).
# CINECAM_TEST_WEIGHTS may name a folder holding g.safetensors and psi.safetensors; otherwise
# untrained ones are written (cargo run --example write_test_weights). Exits non-zero on any
# failure; prints how long each part took.
set -euo pipefail
cd "$(dirname "$0")/.."

rust_tests=0
for arg in "$@"; do
  case "$arg" in
    --rust) rust_tests=1 ;;
    *) echo "usage: scripts/test-windows.sh [--rust]" >&2; exit 2 ;;
  esac
done

triple=x86_64-pc-windows-gnu
prefix=x86_64-w64-mingw32
release=${CARGO_TARGET_DIR:-target}/$triple/release
work=$(mktemp -d)
export WINEPREFIX=$work/wineprefix WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="

timings=()
failed=()
# part NAME COMMAND...: runs COMMAND, records how long it took and whether it failed.
part() {
  local name=$1 start=$SECONDS rc=0
  shift
  echo "== $name"
  "$@" || rc=$?
  timings+=("$(printf '%4d s  %s%s' $((SECONDS - start)) "$name" "$([ $rc -eq 0 ] || echo "  FAILED (exit $rc)")")")
  [ $rc -eq 0 ] || failed+=("$name")
  return 0
}
summary() {
  echo "== timings"
  printf '%s\n' "${timings[@]}"
  if [ -n "${WINE:-}" ] && [ -d "$WINEPREFIX" ]; then "$WINESERVER" -k 2>/dev/null || true; fi
  rm -rf "$work"
}
trap summary EXIT
# A setup part that fails ends the run: nothing after it can pass.
must() { part "$@"; [ ${#failed[@]} -eq 0 ] || { echo "test-windows.sh: $1 failed" >&2; exit 1; }; }

install_tools() {
  local need=()
  command -v $prefix-g++-posix >/dev/null || need+=(g++-mingw-w64-x86-64-posix)
  command -v wine64 >/dev/null || [ -x /usr/lib/wine/wine64 ] || need+=(wine64)
  if [ ${#need[@]} -gt 0 ]; then
    echo "apt-get install ${need[*]}"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
  fi
}
must "install mingw-w64 g++ and Wine (if missing)" install_tools
must "build cinecam.dll (scripts/build-windows.sh)" scripts/build-windows.sh

# Debian's wine64 package puts the loader in /usr/lib/wine; the wine package adds /usr/bin/wine.
WINE=$(command -v wine64 || { [ -x /usr/lib/wine/wine64 ] && echo /usr/lib/wine/wine64; } || command -v wine)
WINESERVER=$(command -v wineserver || echo /usr/lib/wine/wineserver)

weights() {
  if [ -n "${CINECAM_TEST_WEIGHTS:-}" ]; then
    cp "$CINECAM_TEST_WEIGHTS/g.safetensors" "$CINECAM_TEST_WEIGHTS/psi.safetensors" "$work/"
  else
    cargo run --locked -q --example write_test_weights -- "$work" >/dev/null
  fi
}
must "weight files (untrained unless CINECAM_TEST_WEIGHTS)" weights

# Rust's standard library (1.78 on) draws random numbers through bcryptprimitives.dll's
# ProcessPrng, which Windows 10/11 have and Wine before 9 lacks. Only for such a Wine, a stand-in
# that draws from bcrypt.dll goes beside the test programs; the shipped DLL is the same either way.
wine_dlls=$(dirname "$(readlink -f "$WINE")")/../x86_64-linux-gnu/wine/x86_64-windows
shim() {
  cat > "$work/bcryptprimitives.c" <<'EOF'
#include <windows.h>
#include <bcrypt.h>
__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (BCryptGenRandom(NULL, data, n, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
EOF
  $prefix-gcc -O1 -Wall -shared "$work/bcryptprimitives.c" -lbcrypt -o "$work/bcryptprimitives.dll"
}

# The test programs link libgcc, libstdc++ and winpthreads statically, so they need no MinGW DLL.
imports_ok() {
  local exe=$1 bad
  bad=$($prefix-objdump -p "$exe" | grep -oE 'DLL Name: .*' | cut -d' ' -f3 | grep -viE '^(kernel32|msvcrt|cinecam)\.dll$' || true)
  [ -z "$bad" ] || { echo "$(basename "$exe") needs $bad"; return 1; }
}
compile() {
  cp "$release/cinecam.dll" "$work/"
  local cflags=(-std=c11 -Wall -Wextra -Werror -pedantic -O1 -Iinclude)
  local cxx=("$prefix-g++-posix" -std=c++17 -Wall -Wextra -Werror -Wpedantic -O1 -Iinclude -Ibindings/cpp)
  $prefix-gcc "${cflags[@]}" tests/c/test_abi.c "$release/libcinecam.dll.a" -static -o "$work/test_abi.exe" &&
    "${cxx[@]}" bindings/cpp/tests/test_cinecam.cpp "$release/libcinecam.dll.a" -static -o "$work/test_cpp.exe" &&
    "${cxx[@]}" bindings/cpp/tests/test_networks.cpp "$release/libcinecam.dll.a" -static -o "$work/test_networks.exe" &&
    for exe in test_abi test_cpp test_networks; do imports_ok "$work/$exe.exe" || return 1; done &&
    if [ ! -f "$wine_dlls/bcryptprimitives.dll" ]; then echo "Wine lacks bcryptprimitives.dll: building the test stand-in" && shim; fi
}
must "compile the C and C++ tests (mingw-w64 gcc/g++, static runtime)" compile

# An MSVC-style link: lld's link.exe flavour reads cinecam.dll.lib (no CRT: the entry point
# exits with 0 when the ABI version matches the header's).
msvc_link() {
  local lld
  lld=$(rustc --print sysroot)/lib/rustlib/x86_64-unknown-linux-gnu/bin/rust-lld
  [ -x "$lld" ] || { echo "no rust-lld at $lld"; return 1; }
  cat > "$work/msvc_link.c" <<'EOF'
#include "cinecam.h"
__declspec(dllimport) void __stdcall ExitProcess(unsigned int code);
void mainCRTStartup(void) { ExitProcess(cinecam_abi_version() == CINECAM_ABI_VERSION ? 0u : 1u); }
EOF
  $prefix-gcc -O1 -c -Iinclude -fno-stack-protector -fno-asynchronous-unwind-tables "$work/msvc_link.c" -o "$work/msvc_link.obj" &&
    "$lld" -flavor link /nologo /nodefaultlib /subsystem:console /entry:mainCRTStartup /out:"$work/msvc_link.exe" \
      "$work/msvc_link.obj" "$release/cinecam.dll.lib" "/usr/$prefix/lib/libkernel32.a"
}
must "link against cinecam.dll.lib with rust-lld -flavor link" msvc_link

# A fresh prefix: wineboot says it made one, and a 64-bit-only Wine that it has no syswow64.
prefix_init() { "$WINE" wineboot --init > "$work/wineboot.log" 2>&1 || { cat "$work/wineboot.log"; return 1; }; }
must "Wine prefix ($("$WINE" --version))" prefix_init
scene=examples/standing_talk.json
run() { timeout 300 "$WINE" "$@"; }
# Relative Unix paths, then absolute Windows ones (Wine maps / to Z:).
winpath() { echo "Z:$(readlink -f "$1" | tr / '\\')"; }
part "C ABI test under Wine (relative paths)" run "$work/test_abi.exe" "$scene" "$(realpath --relative-to=. "$work/g.safetensors")" "$work/psi.safetensors"
part "C ABI test under Wine (Z:\\ paths)" run "$work/test_abi.exe" "$(winpath "$scene")" "$(winpath "$work/g.safetensors")" "$(winpath "$work/psi.safetensors")"
part "C++ wrapper test under Wine" run "$work/test_cpp.exe" "$scene"
# A full shot, as in test-bindings.sh: an untrained ψ turns standing_talk's close shot off the actor.
part "C++ networks test under Wine" run "$work/test_networks.exe" examples/walking_past.json "$work/g.safetensors" "$work/psi.safetensors"
part "MSVC-linked program under Wine" run "$work/msvc_link.exe"

if [ $rust_tests -eq 1 ]; then
  rust() {
    local args=(--lib)
    for f in tests/*.rs; do
      [ "$(basename "$f" .rs)" = c_abi ] || args+=(--test "$(basename "$f" .rs)")
    done
    if [ -f "$work/bcryptprimitives.dll" ]; then WINEPATH=$(winpath "$work"); export WINEPATH; fi
    CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=${CINECAM_MINGW_CC:-$prefix-gcc} CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER=$WINE \
      cargo test --locked -p cinecam --features test-hooks --target $triple "${args[@]}"
  }
  part "Rust unit and integration tests for Windows under Wine (--rust)" rust
fi

if [ ${#failed[@]} -gt 0 ]; then
  echo "test-windows.sh: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "test-windows.sh: all Windows tests passed under $("$WINE" --version)"
