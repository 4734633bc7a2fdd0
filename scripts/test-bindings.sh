#!/usr/bin/env bash
# Tests the C#, Unity (compile against stand-ins + Mono unit tests), Python and C++ bindings
# against the real library. Installs what it needs (Debian: mono-mcs mono-runtime cmake;
# PyPI: numpy pytest mypy), skipping what is present. Prints a summary; exits non-zero on any failure.
# CINECAM_TARGET_DIR: where `cargo build` put the library and CLI (default target/debug;
# with CARGO_TARGET_DIR set, $CARGO_TARGET_DIR/debug).
set -uo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
target=${CINECAM_TARGET_DIR:-${CARGO_TARGET_DIR:-target}/debug}
target=$(cd "$(dirname "$target")" && pwd)/$(basename "$target")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=()
failed=0

step() {  # step NAME COMMAND...: runs a suite, records its outcome
  local name=$1; shift
  echo "== $name"
  if "$@"; then results+=("ok    $name"); else results+=("FAIL  $name"); failed=1; fi
}

# ---- dependencies ---------------------------------------------------------------------------
need_apt=()
command -v mcs >/dev/null || need_apt+=(mono-mcs)
command -v mono >/dev/null || need_apt+=(mono-runtime)
command -v cmake >/dev/null || need_apt+=(cmake)
command -v g++ >/dev/null || need_apt+=(g++)
command -v pkg-config >/dev/null || need_apt+=(pkg-config)
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "== installing ${need_apt[*]}"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need_apt[@]}" >/dev/null || exit 1
fi
python3 -c "import numpy, pytest" 2>/dev/null || { echo "== installing numpy pytest"; python3 -m pip install -q numpy pytest || exit 1; }
python3 -c "import mypy" 2>/dev/null || { echo "== installing mypy"; python3 -m pip install -q mypy || exit 1; }

echo "== cargo build (library and CLI into $target)"
if [ -z "${CINECAM_TARGET_DIR:-}" ]; then cargo build --locked || exit 1; fi
[ -f "$target/libcinecam.so" ] || { echo "no $target/libcinecam.so; run cargo build or set CINECAM_TARGET_DIR" >&2; exit 1; }
# Programs linked with -lcinecam record its SONAME, libcinecam.so.0, which cargo does not create.
ln -sf libcinecam.so "$target/libcinecam.so.0"
export LD_LIBRARY_PATH="$target${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export CINECAM_REPO=$repo CINECAM_TARGET_DIR=$target

# ---- networks: weight files for the tests ----------------------------------------------------
# Untrained ψ and G files (tests/common/mod.rs) unless CINECAM_TEST_WEIGHTS already names a folder
# holding g.safetensors and psi.safetensors. The quick-starts find G through CINECAM_G_WEIGHTS.
if [ -z "${CINECAM_TEST_WEIGHTS:-}" ]; then
  echo "== cargo run --example write_test_weights (untrained network weights)"
  cargo run --locked -q --example write_test_weights -- "$work/weights" >/dev/null || exit 1
  export CINECAM_TEST_WEIGHTS="$work/weights"
fi
export CINECAM_G_WEIGHTS="$CINECAM_TEST_WEIGHTS/g.safetensors"

# ---- C# ---------------------------------------------------------------------------------------
# The tests and other compiles may skip XML docs (-nowarn:1591); the bindings may not: build.sh
# makes Cinecam.dll and Cinecam.xml with every warning an error, CS1591 (no doc comment) included,
# and DocsTests checks Cinecam.xml has a summary for every visible member.
MCS=(mcs -langversion:7.2 -nowarn:1591 -warnaserror)
csharp() {
  bindings/csharp/build.sh "$work" &&
  "${MCS[@]}" -unsafe -r:"$work/Cinecam.dll" -r:System.Core.dll -out:"$work/CinecamTests.exe" bindings/csharp/tests/*.cs &&
  mono "$work/CinecamTests.exe" 2>"$work/csharp.log" || { cat "$work/csharp.log"; return 1; }
}
step "C# bindings (XML docs, drift + API, mono)" csharp
# No .NET SDK here to build Cinecam.csproj: check it asks for what build.sh builds.
step "C# Cinecam.csproj matches build.sh" python3 bindings/csharp/tests/check_csproj.py

# The drift tests must fail on a header that disagrees with the bindings.
drift_catches() {
  mkdir -p "$work/mutant/include" &&
  sed -e 's/uint32_t gate_fit;/float gate_fit;/' \
      -e 's/^void cinecam_scene_free(struct cinecam_scene \*scene);/&\nenum cinecam_status cinecam_new_function(float *out, size_t out_len);/' \
      include/cinecam.h > "$work/mutant/include/cinecam.h" &&
  cp -r bindings "$work/mutant/" || return 1
  local ok=0
  if CINECAM_REPO="$work/mutant" mono "$work/CinecamTests.exe" Drift >"$work/mutant.log" 2>&1; then
    echo "C# drift test passed on a mutated header"; ok=1
  fi
  grep -q "cinecam_new_function: not declared" "$work/mutant.log" && grep -q "gate_fit" "$work/mutant.log" || { echo "C# drift test missed a mutation"; ok=1; }
  if (cd bindings/python && CINECAM_HEADER="$work/mutant/include/cinecam.h" python3 -m pytest -q -p no:cacheprovider tests/test_drift.py >"$work/mutant-py.log" 2>&1); then
    echo "Python drift test passed on a mutated header"; ok=1
  fi
  grep -q "cinecam_new_function" "$work/mutant-py.log" && grep -q "gate_fit" "$work/mutant-py.log" || { echo "Python drift test missed a mutation"; ok=1; }
  [ $ok = 0 ] && echo "both drift tests reject a mutated header"
}
step "drift tests reject a mutated header" drift_catches

# ---- Unity ------------------------------------------------------------------------------------
# No Unity here. The package's assemblies (as its asmdefs split them) compile against
# tests/unity_stub (UnityEngine, UnityEditor, Timeline and Cinemachine 3 stand-ins), with and
# without CINECAM_CINEMACHINE; its NUnit tests (Tests/Runtime) run under nunit-console against the
# real library; and the package as users get it (scripts/build-unity-package.sh with the debug
# library: tarball and upm branch) is checked, compiled and its tests run against its own plugin.
pkg=unity-sample/Packages/com.cinecam.camera
if ! command -v nunit-console >/dev/null || ! ls /usr/lib/cli/nunit.framework-2.*/nunit.framework.dll >/dev/null 2>&1; then
  echo "== installing nunit-console libnunit-cil-dev"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nunit-console libnunit-cil-dev >/dev/null || exit 1
fi
NUNIT=$(ls /usr/lib/cli/nunit.framework-2.*/nunit.framework.dll | tail -1)  # NUnit 2.6; the tests use only API NUnit 3 (Unity's) has too
unity_stubs() {
  local s=tests/unity_stub u=$work/unity
  mkdir -p "$u" &&
  "${MCS[@]}" -target:library -out:"$u/UnityEngine.dll" $s/UnityEngine.cs &&
  "${MCS[@]}" -target:library -r:"$u/UnityEngine.dll" -out:"$u/UnityEditor.dll" $s/UnityEditor.cs &&
  "${MCS[@]}" -target:library -r:"$u/UnityEngine.dll" -out:"$u/Unity.Timeline.dll" $s/UnityTimeline.cs &&
  "${MCS[@]}" -target:library -r:"$u/UnityEngine.dll" -r:"$u/UnityEditor.dll" -r:"$u/Unity.Timeline.dll" -out:"$u/Unity.Timeline.Editor.dll" $s/UnityTimelineEditor.cs &&
  "${MCS[@]}" -target:library -r:"$u/UnityEngine.dll" -out:"$u/Unity.Cinemachine.dll" $s/Cinemachine.cs
}
unity_package_compile() {  # unity_package_compile PACKAGE_DIR OUT_DIR [cinemachine]: Runtime, Editor, both test assemblies, the sample
  local p=$1 o=$2 u=$work/unity cm=() bindings
  [ "${3:-}" = cinemachine ] && cm=(-define:CINECAM_CINEMACHINE -r:"$u/Unity.Cinemachine.dll")
  bindings=("$p"/Runtime/Bindings/*.cs)
  [ -f "${bindings[0]}" ] || bindings=(bindings/csharp/src/*.cs)  # the source tree before build-unity-plugin.sh
  local engine=(-r:"$u/UnityEngine.dll" -r:"$u/Unity.Timeline.dll" -r:System.Core.dll)
  local editor=("${engine[@]}" -r:"$u/UnityEditor.dll" -r:"$u/Unity.Timeline.Editor.dll")
  mkdir -p "$o" &&
  "${MCS[@]}" -unsafe -target:library "${cm[@]}" "${engine[@]}" -out:"$o/Cinecam.Runtime.dll" \
    "${bindings[@]}" $(find "$p/Runtime" -name '*.cs' -not -path '*/Bindings/*') &&
  "${MCS[@]}" -target:library "${cm[@]}" "${editor[@]}" -r:"$o/Cinecam.Runtime.dll" -out:"$o/Cinecam.Editor.dll" "$p"/Editor/*.cs &&
  "${MCS[@]}" -target:library "${engine[@]}" -r:"$o/Cinecam.Runtime.dll" -r:"$NUNIT" -out:"$o/Cinecam.Runtime.Tests.dll" "$p"/Tests/Runtime/*.cs &&
  "${MCS[@]}" -target:library "${cm[@]}" "${editor[@]}" -r:"$o/Cinecam.Runtime.dll" -r:"$o/Cinecam.Editor.dll" -r:"$o/Cinecam.Runtime.Tests.dll" \
    -r:"$NUNIT" -out:"$o/Cinecam.Editor.Tests.dll" "$p"/Tests/Editor/*.cs &&
  "${MCS[@]}" -target:library "${editor[@]}" -r:"$o/Cinecam.Runtime.dll" -out:"$o/Cinecam.Samples.Editor.dll" $(find "$p/Samples~" -name '*.cs')
}
unity_compile() {
  if [ -d "$pkg/Runtime/Bindings" ]; then  # copied by build-unity-plugin.sh: must be current
    for f in bindings/csharp/src/*.cs; do
      cmp -s "$f" "$pkg/Runtime/Bindings/$(basename "$f")" || { echo "$pkg/Runtime/Bindings is stale; rerun scripts/build-unity-plugin.sh"; return 1; }
    done
  fi
  unity_stubs &&
  unity_package_compile "$pkg" "$work/unity/plain" &&
  unity_package_compile "$pkg" "$work/unity/cinemachine" cinemachine &&
  echo "Runtime, Editor, test and sample assemblies compile against tests/unity_stub, with and without Cinemachine 3"
}
step "Unity scripts compile (mcs + tests/unity_stub, with and without CINECAM_CINEMACHINE)" unity_compile
unity_nunit() {  # unity_nunit DIR LOG [ENV...]: runs DIR/Cinecam.Runtime.Tests.dll under nunit-console
  local dir=$1 log=$2; shift 2
  cp "$NUNIT" "$dir/" &&
  (cd "$dir" && env "$@" nunit-console -nologo -noresult Cinecam.Runtime.Tests.dll) > "$log" 2>&1
  local rc=$?
  grep -E '^Tests run:|^  Not run:' "$log"
  [ $rc = 0 ] && grep -q 'Failures: 0' "$log" || { cat "$log"; return 1; }
}
unity_tests() {
  # The Runtime tests need Runtime/Core only (no UnityEngine), so they run here as in Unity's Test Runner.
  mkdir -p "$work/unity/tests" &&
  "${MCS[@]}" -unsafe -target:library -r:System.Core.dll -r:"$NUNIT" -out:"$work/unity/tests/Cinecam.Runtime.Tests.dll" \
    bindings/csharp/src/*.cs "$pkg"/Runtime/Core/*.cs "$pkg"/Tests/Runtime/*.cs &&
  unity_nunit "$work/unity/tests" "$work/unity/tests.log" || return 1
  grep -q 'Ignored: 0' "$work/unity/tests.log" || { echo "a test was ignored: in the repository every input is there"; return 1; }
}
step "Unity Tests/Runtime (NUnit, nunit-console)" unity_tests
step "Unity .meta files" python3 tests/unity_stub/check_meta.py
unity_built_package() {
  local u=$work/upm tarball list
  mkdir -p "$u" && git init -q --bare "$u/repo.git" &&
  GIT_AUTHOR_NAME=test GIT_AUTHOR_EMAIL=test@invalid GIT_COMMITTER_NAME=test GIT_COMMITTER_EMAIL=test@invalid \
    scripts/build-unity-package.sh --debug --lib-dir "$target" --out "$u/out" --branch upm --repo "$u/repo.git" > "$u/build.log" 2>&1 ||
    { cat "$u/build.log"; return 1; }
  grep -E '^(plugin|tarball|debug symbols|branch)' "$u/build.log"
  tarball=$(ls "$u"/out/com.cinecam.camera-*.tgz | grep -v debug-symbols) && list=$(tar -tzf "$tarball") &&
  # npm's layout: everything under package/, package.json at its top; no debug info; the plugin is there.
  { ! grep -v '^package/' <<< "$list" || { echo "entries outside package/"; return 1; }; } &&
  grep -qx 'package/package.json' <<< "$list" && grep -qx 'package/Plugins/Linux/x86_64/libcinecam.so' <<< "$list" &&
  { ! grep '\.debug$' <<< "$list" || { echo "debug info in the tarball"; return 1; }; } &&
  tar -tzf "$u"/out/com.cinecam.camera-*-debug-symbols.tar.gz | grep -qx './Plugins/Linux/x86_64/libcinecam.so.debug' &&
  mkdir -p "$u/x" && tar -xzf "$tarball" -C "$u/x" &&
  { ! objdump -h "$u/x/package/Plugins/Linux/x86_64/libcinecam.so" | grep -q '\.debug_info' || { echo "the plugin is not stripped"; return 1; }; } &&
  python3 tests/unity_stub/check_meta.py --built "$u/x/package" &&
  python3 - "$u/x/package" <<'PY' &&
import json, pathlib, sys
p = pathlib.Path(sys.argv[1])
m = json.loads((p / "package.json").read_text())
assert m["name"] == "com.cinecam.camera" and "com.unity.timeline" in m["dependencies"], m
for sample in m["samples"]:
    assert (p / sample["path"]).is_dir(), sample
licence = (p / "LICENSE.md").read_text()
for f in ("LICENSE-MIT", "LICENSE-APACHE"):
    assert open(f).read().strip() in licence, f + " is not in LICENSE.md"
for f in ("README.md", "CHANGELOG.md", "Documentation~/index.md"):
    assert (p / f).is_file(), f
print("package.json (samples, Timeline dependency), LICENSE.md (both licences), README, CHANGELOG, Documentation~")
PY
  unity_package_compile "$u/x/package" "$u/bin" &&
  # As Unity's Test Runner would in a project holding only the package: the sample's take, the
  # networks embedded in the shipped plugin, no repository and no test weights.
  mkdir -p "$u/project/Packages" && ln -s "$u/x/package" "$u/project/Packages/com.cinecam.camera" &&
  "${MCS[@]}" -unsafe -target:library -r:System.Core.dll -r:"$NUNIT" -out:"$u/project/Cinecam.Runtime.Tests.dll" \
    "$u"/x/package/Runtime/Bindings/*.cs "$u"/x/package/Runtime/Core/*.cs "$u"/x/package/Tests/Runtime/*.cs &&
  unity_nunit "$u/project" "$u/project.log" -u CINECAM_REPO -u CINECAM_TEST_WEIGHTS LD_LIBRARY_PATH="$u/x/package/Plugins/Linux/x86_64" &&
  # The git URL: the upm branch holds the same package at its root; a rebuild of the same tree adds no commit.
  git clone -q --branch upm "file://$u/repo.git" "$u/clone" && diff -r --exclude=.git "$u/clone" "$u/x/package" &&
  GIT_AUTHOR_NAME=test GIT_AUTHOR_EMAIL=test@invalid GIT_COMMITTER_NAME=test GIT_COMMITTER_EMAIL=test@invalid \
    scripts/build-unity-package.sh --debug --lib-dir "$target" --out "$u/out" --branch upm --repo "$u/repo.git" > "$u/again.log" 2>&1 &&
  grep -q '^branch upm: unchanged' "$u/again.log" &&
  echo "tarball and upm branch: the same package, metas complete, compiles, its tests pass on its own plugin"
}
step "Unity package as shipped (build-unity-package.sh --debug: tarball, upm branch)" unity_built_package

# ---- Python -----------------------------------------------------------------------------------
step "Python (pytest)" bash -c 'cd bindings/python && python3 -m pytest -q -p no:cacheprovider'
# The package is marked py.typed: its annotations must hold under the strictest settings.
step "Python types (mypy --strict)" bash -c 'cd bindings/python && python3 -m mypy --strict --cache-dir=/dev/null -p cinecam'

# ---- docs/BINDINGS.md quick-starts (the blocks marked <!-- tested LANG -->) ---------------------
quickstart() {  # quickstart LANG FILE [NAME]: writes the block marked `tested LANG` (or `tested LANG NAME`) to FILE
  python3 - "$1" "$2" "${3:-}" <<'PY'
import re, sys
lang, out, name = sys.argv[1], sys.argv[2], sys.argv[3]
marker = lang + (" " + name if name else "")
m = re.search(r"<!-- tested " + marker + r" -->\n```" + lang + r"\n(.*?)```", open("docs/BINDINGS.md").read(), re.S)
if not m:
    sys.exit(f"docs/BINDINGS.md has no tested {marker} block")
open(out, "w").write(m.group(1))
PY
}
quickstarts() {
  quickstart csharp "$work/QuickStart.cs" && quickstart python "$work/quickstart.py" && quickstart cpp "$work/quickstart.cpp" &&
  "${MCS[@]}" -r:"$work/Cinecam.dll" -r:System.Core.dll -out:"$work/QuickStart.exe" "$work/QuickStart.cs" &&
  mono "$work/QuickStart.exe" &&
  # Without the library on the search path, C# says where it looks and how to fix it.
  ! (cd "$work" && env -u LD_LIBRARY_PATH mono QuickStart.exe > /dev/null 2> "$work/nolib.txt") &&
  grep -q "cinecam: the native library 'cinecam' was not found" "$work/nolib.txt" &&
  CINECAM_LIBRARY="$target/libcinecam.so" PYTHONPATH=bindings/python python3 "$work/quickstart.py" &&
  g++ -std=c++17 -Wall -Wextra -Werror -Iinclude -Ibindings/cpp "$work/quickstart.cpp" -L"$target" -lcinecam -o "$work/quickstart" &&
  "$work/quickstart" &&
  # Outside the repository the C++ quick-start says which file it could not open, and fails.
  ! (cd "$work" && ./quickstart 2> "$work/quickstart.err") && grep -q "cannot open examples/standing_talk.json" "$work/quickstart.err"
}
step "docs/BINDINGS.md quick-starts (C#, Python, C++)" quickstarts
# --- networks (ψ, G, streams): the `tested LANG networks` blocks ---
network_quickstarts() {
  quickstart csharp "$work/NetworksQuickStart.cs" networks && quickstart python "$work/networks_quickstart.py" networks &&
  quickstart cpp "$work/networks_quickstart.cpp" networks &&
  "${MCS[@]}" -r:"$work/Cinecam.dll" -r:System.Core.dll -out:"$work/NetworksQuickStart.exe" "$work/NetworksQuickStart.cs" &&
  mono "$work/NetworksQuickStart.exe" &&
  CINECAM_LIBRARY="$target/libcinecam.so" PYTHONPATH=bindings/python python3 "$work/networks_quickstart.py" &&
  g++ -std=c++17 -Wall -Wextra -Werror -Iinclude -Ibindings/cpp "$work/networks_quickstart.cpp" -L"$target" -lcinecam -o "$work/networks_quickstart" &&
  "$work/networks_quickstart"
}
step "docs/BINDINGS.md network quick-starts (C#, Python, C++)" network_quickstarts

# ---- Python packages: sdist -> manylinux wheel, installed where there is no Rust ----------------
python_packages() {
  bash scripts/build-wheel.sh "$work/dist" &&
  python3 -m venv "$work/venv" && "$work/venv/bin/pip" install -q "$work"/dist/cinecam-*-manylinux_2_28_x86_64.whl &&
  quickstart python "$work/quickstart.py" || return 1
  # No cargo on the PATH, no CINECAM_* or LD_LIBRARY_PATH: the wheel's own library runs the quick-start.
  local clean=(env -i HOME="$work" PATH="$work/venv/bin:/usr/bin:/bin")
  (cd "$repo" && "${clean[@]}" python -c "import cinecam._native as n; assert n.find_library().startswith('$work/venv'), n.find_library()" &&
   "${clean[@]}" python "$work/quickstart.py" > "$work/wheel-quickstart.txt") || return 1
  # pip install -e: the package imports from bindings/python with the library built beside it.
  CINECAM_LIBRARY="$target/libcinecam.so" "$work/venv/bin/pip" install -q --force-reinstall --no-deps -e bindings/python &&
  (cd "$work" && "${clean[@]}" python -c "import cinecam, sys; assert cinecam.__file__.startswith('$repo/bindings/python'), cinecam.__file__; print('editable install loads', cinecam._native.find_library())")
  local ok=$?
  rm -rf bindings/python/cinecam/libcinecam.so bindings/python/build bindings/python/*.egg-info
  return $ok
}
step "Python sdist -> manylinux_2_28 wheel (auditwheel), installed in a venv without Rust; pip install -e" python_packages

# ---- C++ --------------------------------------------------------------------------------------
CXX=(g++ -std=c++17 -Wall -Wextra -Werror -Wpedantic)
cpp_tests() {
  local missing=0
  for f in $(grep -o '^[a-z].* \**\(cinecam_[a-z_]*\)(' include/cinecam.h | grep -o 'cinecam_[a-z_]*(' | tr -d '('); do
    grep -q "\b$f(" bindings/cpp/cinecam.hpp || { echo "cinecam.hpp does not wrap $f"; missing=1; }
  done
  [ $missing = 0 ] &&
  # An older standard gets the header's own message, not an error deep inside <string_view> use.
  ! g++ -std=c++14 -fsyntax-only -Iinclude -Ibindings/cpp bindings/cpp/tests/test_cinecam.cpp 2> "$work/cxx14.txt" &&
  grep -q "cinecam.hpp needs C++17" "$work/cxx14.txt" &&
  "${CXX[@]}" -Iinclude -Ibindings/cpp bindings/cpp/tests/test_cinecam.cpp -L"$target" -lcinecam -o "$work/test_cpp" &&
  "$work/test_cpp" examples/standing_talk.json &&
  "${CXX[@]}" -Iinclude -Ibindings/cpp examples/cpp/shoot.cpp -L"$target" -lcinecam -o "$work/shoot" &&
  "$work/shoot" examples/walking_past.json "$work/walking_past.trajectory.json" &&
  python3 -c "import json,sys; t=json.load(open(sys.argv[1])); assert t['format']=='cinecam-trajectory' and len(t['cameras'])==150" "$work/walking_past.trajectory.json" &&
  ! "$work/shoot" /dev/null "$work/x.json" 2>/dev/null
}
step "C++ wrapper and shoot (g++)" cpp_tests
# --- networks (ψ, G, streams) ---
cpp_networks() {
  "${CXX[@]}" -pthread -Iinclude -Ibindings/cpp bindings/cpp/tests/test_networks.cpp -L"$target" -lcinecam -o "$work/test_networks" &&
  # A full shot: an untrained ψ turns a close shot (standing_talk is medium-close) off the actor.
  "$work/test_networks" examples/walking_past.json "$CINECAM_TEST_WEIGHTS/g.safetensors" "$CINECAM_TEST_WEIGHTS/psi.safetensors"
}
step "C++ networks: adjustor, generator, stream (g++)" cpp_networks
cpp_packages() {  # the top-level CMakeLists.txt, on the library already built (cargo sees nothing to do)
  local cm=(-DCINECAM_CARGO_PROFILE=dev -DCINECAM_CARGO_TARGET_DIR="$(dirname "$target")")
  { cmake -S . -B "$work/cmake-sdk" "${cm[@]}" && cmake --build "$work/cmake-sdk" && cmake --install "$work/cmake-sdk" --prefix "$work/prefix"; } >"$work/cmake.log" 2>&1 || { cat "$work/cmake.log"; return 1; }
  # The installed library: real file stripped with its debug info in lib/.debug, and the SONAME links.
  [ "$(readlink "$work/prefix/lib/libcinecam.so")" = libcinecam.so.0 ] && [ -L "$work/prefix/lib/libcinecam.so.0" ] &&
  readelf -d "$work/prefix/lib/libcinecam.so.0" | grep -q 'Library soname: \[libcinecam.so.0\]' &&
  ! readelf -S "$work/prefix/lib/libcinecam.so.0" | grep -q '\.debug_info' &&
  readelf -S "$work/prefix/lib/.debug/$(readlink "$work/prefix/lib/libcinecam.so.0").debug" | grep -q '\.debug_info' || { echo "installed library: wrong links, SONAME or debug split"; ls -la "$work/prefix/lib" "$work/prefix/lib/.debug"; return 1; }
  # pkg-config: a program records the SONAME and runs with the prefix's lib on its rpath.
  local pc; pc=$(PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --cflags --libs cinecam) &&
  "${CXX[@]}" examples/cpp/shoot.cpp $pc -Wl,-rpath,"$work/prefix/lib" -o "$work/shoot-pc" &&
  readelf -d "$work/shoot-pc" | grep -q 'NEEDED.*\[libcinecam.so.0\]' &&
  (cd "$work" && env -u LD_LIBRARY_PATH ./shoot-pc "$repo/examples/sitting.json" sitting.json) || return 1
  # find_package, add_subdirectory and FetchContent (pointed at this checkout) from examples/cpp.
  local how
  for how in package subdirectory fetch; do
    { cmake -S examples/cpp -B "$work/consumer-$how" -DCINECAM_FROM=$how -DCMAKE_PREFIX_PATH="$work/prefix" \
        -DFETCHCONTENT_SOURCE_DIR_CINECAM="$repo" "${cm[@]}" && cmake --build "$work/consumer-$how"; } >"$work/consumer.log" 2>&1 &&
    (cd "$work" && env -u LD_LIBRARY_PATH "$work/consumer-$how/shoot" "$repo/examples/lying.json" "lying-$how.json") ||
      { cat "$work/consumer.log"; echo "examples/cpp with CINECAM_FROM=$how failed"; return 1; }
  done
  echo "cmake --install, pkg-config, find_package, add_subdirectory and FetchContent all link and run"
}
step "C++ packages: cmake --install, pkg-config, find_package, add_subdirectory, FetchContent" cpp_packages

echo
echo "== bindings summary"
printf '%s\n' "${results[@]}"
n_fail=$(printf '%s\n' "${results[@]}" | grep -c '^FAIL' || true)
echo "$(( ${#results[@]} - n_fail )) passed, $n_fail failed"
exit $failed
