#!/usr/bin/env bash
# Cross-builds the macOS library on Linux, for x86_64 and arm64, and a universal one of both:
#   target/x86_64-apple-darwin/release/libcinecam.dylib       (macOS 10.12 on)
#   target/aarch64-apple-darwin/release/libcinecam.dylib      (macOS 11 on; ad-hoc signed)
#   target/universal2-apple-darwin/release/libcinecam.dylib   (both, lipo)
# each stripped of local symbols, with its debug info in libcinecam.dylib.dSYM beside it.
# The linker is rust-lld (shipped with the Rust toolchain) in its ld64 flavour; the symbols of
# macOS's libSystem come from the stub (libSystem.tbd) that zig ships (PyPI ziglang); no Apple SDK
# is needed. Installs what it needs if missing (pip: ziglang; rustup: the two targets; apt: llvm
# for dsymutil, llvm-lipo and llvm-objdump). Then checks each library: the exports are exactly
# include/cinecam.h's functions, it loads only /usr/lib/libSystem.B.dylib, its install name is
# @rpath/libcinecam.dylib, and the arm64 one's signature matches its contents. Nothing here can
# run a macOS program: the libraries are built and inspected, not tested.
# Usage: scripts/build-macos.sh      (CARGO_TARGET_DIR is honoured; default target/)
set -euo pipefail
cd "$(dirname "$0")/.."

target_dir=${CARGO_TARGET_DIR:-target}
mkdir -p "$target_dir/macos-cross"
tools=$(cd "$target_dir/macos-cross" && pwd)
sysroot=$(rustc --print sysroot)
host=$(rustc -vV | sed -n 's/^host: //p')
lld=$sysroot/lib/rustlib/$host/bin/rust-lld
objcopy=$sysroot/lib/rustlib/$host/bin/rust-objcopy
[ -x "$lld" ] || { echo "build-macos.sh: no rust-lld at $lld" >&2; exit 1; }

# tool NAME: NAME or its newest versioned Debian name (llvm-lipo-14).
tool() { command -v "$1" || compgen -c "$1-" | grep -E "^$1-[0-9]+$" | sort -t- -k3 -n | tail -1; }

python3 -c "import ziglang" 2>/dev/null || { echo "== pip install ziglang"; python3 -m pip install -q ziglang; }
for t in x86_64-apple-darwin aarch64-apple-darwin; do
  rustup target list --installed | grep -qx $t || { echo "== rustup target add $t"; rustup target add $t; }
done
if [ -z "$(tool dsymutil)" ] || [ -z "$(tool llvm-lipo)" ] || [ -z "$(tool llvm-objdump)" ]; then
  echo "== apt-get install llvm"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends llvm >/dev/null
fi
dsymutil=$(tool dsymutil) lipo=$(tool llvm-lipo) objdump=$(tool llvm-objdump)

# The link-time view of libSystem: zig's libSystem.tbd holds it and the libraries it re-exports
# as one file of several documents; ld64.lld looks each re-exported library up under the
# sysroot, so each document becomes its own file. LLVM does not know the arm64e.x1 architecture
# (dropped), and zig lists arm64e only where Apple's SDK lists arm64 too (restored).
zig_tbd=$(python3 -c "import ziglang, os; print(os.path.join(os.path.dirname(ziglang.__file__), 'lib', 'libc', 'darwin', 'libSystem.tbd'))")
python3 - "$zig_tbd" "$tools/MacOSX.sdk" <<'EOF'
import os, re, shutil, sys
source, sdk = sys.argv[1], sys.argv[2]
shutil.rmtree(sdk, ignore_errors=True)
for doc in re.split(r'(?m)^(?=--- !tapi-tbd)', open(source).read()):
    if not doc.strip():
        continue
    name = re.search(r"(?m)^install-name:\s*'([^']+)'", doc).group(1)
    doc = re.sub(r',\s*arm64e\.x1-[a-z]+', '', doc)
    doc = re.sub(r'arm64e\.x1-[a-z]+\s*,\s*', '', doc)
    doc = doc.replace('arm64e-macos', 'arm64-macos, arm64e-macos').rstrip()
    path = sdk + re.sub(r'(\.[A-Z])?\.dylib$', '.tbd', name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(doc + ('' if doc.endswith('...') else '\n...') + '\n')
EOF

# rustc calls its linker as a C compiler (cc -arch ... -dynamiclib -Wl,...): this turns that into
# ld64's arguments and gives the library the install name @rpath/<file name>.
cat > "$tools/ld64.sh" <<'EOF'
#!/usr/bin/env bash
set -euo pipefail
args=() version= out= dylib=0 install_name=0
while [ $# -gt 0 ]; do
  a=$1; shift
  case "$a" in
    -Wl,*) IFS=, read -ra parts <<<"${a#-Wl,}"; args+=("${parts[@]}")
           case "$a" in *-install_name*) install_name=1 ;; esac ;;
    -mmacosx-version-min=*) version=${a#-mmacosx-version-min=} ;;
    -dynamiclib) args+=(-dylib); dylib=1 ;;
    -nodefaultlibs | -lc | -lm) ;;   # libc and libm are libSystem
    -arch) args+=(-arch "$1"); shift ;;
    -isysroot) shift ;;              # SDKROOT, which -syslibroot below names
    -o) out=$1; args+=(-o "$1"); shift ;;
    *) args+=("$a") ;;
  esac
done
[ $dylib -eq 0 ] || [ $install_name -eq 1 ] || args+=(-install_name "@rpath/$(basename "$out")")
exec "$CINECAM_LLD" -flavor darwin -syslibroot "$CINECAM_MACOS_SDK" \
  -platform_version macos "${version:?no -mmacosx-version-min}" "$version" "${args[@]}"
EOF
chmod +x "$tools/ld64.sh"
# SDKROOT names the stub for rustc too (else it asks xcrun for an SDK and warns).
export CINECAM_LLD=$lld CINECAM_MACOS_SDK=$tools/MacOSX.sdk SDKROOT=$tools/MacOSX.sdk

grep -oE '\bcinecam_[A-Za-z0-9_]+[[:space:]]*\(' include/cinecam.h | tr -d ' \t(' | sort -u > "$tools/header.txt"
check() {  # check DYLIB: exports, dependencies, install name
  local lib=$1 deps
  "$objdump" --macho --exports-trie "$lib" | sed -nE 's/^0x[0-9A-Fa-f]+ +_([A-Za-z0-9_]+).*/\1/p' | sort -u > "$tools/exports.txt"
  diff "$tools/header.txt" "$tools/exports.txt" > "$tools/exports.diff" ||
    { echo "build-macos.sh: $lib exports differ from the header's functions:" >&2; cat "$tools/exports.diff" >&2; return 1; }
  [ "$("$objdump" --macho --dylib-id "$lib" | tail -1)" = "@rpath/libcinecam.dylib" ] ||
    { echo "build-macos.sh: $lib install name is not @rpath/libcinecam.dylib" >&2; return 1; }
  deps=$("$objdump" --macho --dylibs-used "$lib" | tail -n +2 | awk '{print $1}' | grep -vx '@rpath/libcinecam.dylib' | sort -u | xargs)
  [ "$deps" = "/usr/lib/libSystem.B.dylib" ] || { echo "build-macos.sh: $lib loads $deps" >&2; return 1; }
  echo "  $(file -b "$lib" | sed 's/[,:].*//'): $(wc -l < "$tools/exports.txt") exports = the header's functions; loads $deps; install name @rpath/libcinecam.dylib"
}

for triple in x86_64-apple-darwin aarch64-apple-darwin; do
  env=$(echo "$triple" | tr a-z- A-Z_)
  echo "== cargo build --release -p cinecam --lib --target $triple"
  env "CARGO_TARGET_${env}_LINKER=$tools/ld64.sh" cargo build --locked --release -p cinecam --lib --target "$triple"
  out=$target_dir/$triple/release
  # deps/ keeps the unstripped library (cargo relinks only when something changed).
  cp -f "$out/deps/libcinecam.dylib" "$out/libcinecam.dylib.tmp" && mv -f "$out/libcinecam.dylib.tmp" "$out/libcinecam.dylib"
  rm -rf "$out/libcinecam.dylib.dSYM"
  "$dsymutil" "$out/libcinecam.dylib" -o "$out/libcinecam.dylib.dSYM"
  # -x: drop local symbols, keep the exported ones; LLVM's objcopy re-signs an ad-hoc signed library.
  LD_LIBRARY_PATH=$sysroot/lib "$objcopy" -x "$out/libcinecam.dylib"
  check "$out/libcinecam.dylib"
done

signed() {  # signed DYLIB (thin arm64)
  python3 - "$1" <<'EOF'
# The ad-hoc signature arm64 macOS requires: each page's SHA-256 in the code directory must match.
import hashlib, struct, sys
path = sys.argv[1]
data = open(path, 'rb').read()
ncmds = struct.unpack_from('<I', data, 16)[0]
off, sig = 32, None
for _ in range(ncmds):
    cmd, size = struct.unpack_from('<II', data, off)
    if cmd == 0x1d:  # LC_CODE_SIGNATURE
        sig = struct.unpack_from('<II', data, off + 8)
    off += size
assert sig, f'{path} is not signed'
start, _ = sig
magic, _, count = struct.unpack_from('>III', data, start)
assert magic == 0xfade0cc0, 'no embedded signature'
for i in range(count):
    cd = start + struct.unpack_from('>II', data, start + 12 + 8 * i)[1]
    if struct.unpack_from('>I', data, cd)[0] != 0xfade0c02:
        continue
    fields = struct.unpack_from('>IIIIIIIIIBBBB', data, cd)
    hash_off, slots, limit, hash_size, hash_type, page = fields[4], fields[7], fields[8], fields[9], fields[10], 1 << fields[12]
    assert (hash_type, hash_size) == (2, 32) and limit == start, 'unexpected code directory'
    for k in range(slots):
        want = data[cd + hash_off + 32 * k: cd + hash_off + 32 * k + 32]
        assert hashlib.sha256(data[k * page: min((k + 1) * page, limit)]).digest() == want, f'page {k} does not match'
    print(f'  arm64 ad-hoc signature matches all {slots} pages')
    break
else:
    raise SystemExit('no code directory')
EOF
}
signed "$target_dir"/aarch64-apple-darwin/release/libcinecam.dylib

echo "== universal (x86_64 + arm64)"
uni=$target_dir/universal2-apple-darwin/release
mkdir -p "$uni"
"$lipo" -create "$target_dir"/x86_64-apple-darwin/release/libcinecam.dylib "$target_dir"/aarch64-apple-darwin/release/libcinecam.dylib -output "$uni/libcinecam.dylib"
rm -rf "$uni/libcinecam.dylib.dSYM"
cp -r "$target_dir"/aarch64-apple-darwin/release/libcinecam.dylib.dSYM "$uni/"
"$lipo" -create "$target_dir"/x86_64-apple-darwin/release/libcinecam.dylib.dSYM/Contents/Resources/DWARF/libcinecam.dylib \
  "$target_dir"/aarch64-apple-darwin/release/libcinecam.dylib.dSYM/Contents/Resources/DWARF/libcinecam.dylib \
  -output "$uni/libcinecam.dylib.dSYM/Contents/Resources/DWARF/libcinecam.dylib"
"$lipo" "$uni/libcinecam.dylib" -thin arm64 -output "$tools/arm64-slice.dylib" && signed "$tools/arm64-slice.dylib"
check "$uni/libcinecam.dylib"
echo "  $("$lipo" -info "$uni/libcinecam.dylib" | sed 's/.*: //')"
for triple in x86_64-apple-darwin aarch64-apple-darwin universal2-apple-darwin; do
  lib=$target_dir/$triple/release/libcinecam.dylib
  echo "built $lib ($(( $(stat -c %s "$lib") / 1024 )) KiB stripped; dSYM $(du -sk "$lib.dSYM" | cut -f1) KiB)"
done
