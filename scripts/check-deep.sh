#!/usr/bin/env bash
# Deep checks, too slow for every `scripts/test.sh` run (docs/ERRORS.md, "Deep checks";
# latest output summarised in docs/RESULTS.md, "Hardening"):
#   1. tests/c/test_abi.c under AddressSanitizer + UndefinedBehaviorSanitizer + LeakSanitizer (gcc)
#   2. the same C test under valgrind memcheck (no errors, no definite leaks)
#   3. Miri (`cargo +nightly miri test`) on the FFI layer and the scalar core: the ffi/error/
#      placement/pose/intrinsics/composition/kernels unit tests and the contract rows of
#      tests/errors.rs (C ABI called from Rust)
#   4. optional: each fuzz target for FUZZ_SECONDS (default 0 = skip; the smoke is scripts/fuzz-smoke.sh)
# Usage: scripts/check-deep.sh [asan|valgrind|miri|fuzz ...]   (default: asan valgrind miri)
# Needs gcc, valgrind, a nightly toolchain; installs the miri component if missing.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$ROOT/target}
OUT=${CHECK_DEEP_OUT:-$(mktemp -d /tmp/cinecam-deep.XXXXXX)}
mkdir -p "$OUT"
STEPS=("$@"); [ ${#STEPS[@]} -eq 0 ] && STEPS=(asan valgrind miri)
declare -A RESULT
fail=0

build_lib() {
  cargo build --locked --lib --quiet || { echo "cargo build failed"; exit 1; }
  LIB_DIR=$CARGO_TARGET_DIR/debug
  ln -sf libcinecam.so "$LIB_DIR/libcinecam.so.0"  # the SONAME linked programs look for
}

step_asan() {
  build_lib
  local exe=$OUT/test_abi_asan
  gcc -std=c11 -Wall -Wextra -Werror -pedantic -O1 -g -fno-omit-frame-pointer \
      -fsanitize=address,undefined -fno-sanitize-recover=undefined \
      tests/c/test_abi.c -I include -L "$LIB_DIR" -lcinecam -lpthread -lm -o "$exe" || return 1
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LD_LIBRARY_PATH=$LIB_DIR "$exe" examples/standing_talk.json models/g.safetensors models/psi.safetensors
}

step_valgrind() {
  build_lib
  local exe=$OUT/test_abi_plain
  gcc -std=c11 -O1 -g tests/c/test_abi.c -I include -L "$LIB_DIR" -lcinecam -lpthread -lm -o "$exe" || return 1
  LD_LIBRARY_PATH=$LIB_DIR valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
      --errors-for-leak-kinds=definite --show-leak-kinds=definite --track-origins=yes -q \
      "$exe" examples/standing_talk.json models/g.safetensors models/psi.safetensors
}

step_miri() {
  rustup +nightly component list --installed 2>/dev/null | grep -q '^miri' \
    || rustup component add miri rust-src --toolchain nightly || { echo "miri unavailable"; return 1; }
  # Miri runs ~1000x slower than native: the unit tests of the FFI and scalar modules, then
  # the contract rows (the fuzz replays, the 108,000-frame limit, the allocator measurement
  # and the ABI-wide forced-panic sweep are native-only). Kernel tests see only the
  # scalar/portable paths under Miri (no AVX target features).
  export MIRIFLAGS=${MIRIFLAGS:-"-Zmiri-disable-isolation"}
  local miri_dir=$CARGO_TARGET_DIR/miri-deep
  CARGO_TARGET_DIR=$miri_dir cargo +nightly miri test --locked -p cinecam --lib -- \
      ffi:: error:: placement:: pose:: intrinsics:: composition:: kernels::softmax kernels::norm kernels::activation || return 1
  # Cheap rows only: rows that run the adjuster's solver or parse big JSON take tens of minutes
  # under Miri. row_buffer_too_small is left out because Miri deliberately perturbs float
  # rounding (atan2, exp, ...), so the size query and the fill format different JSON
  # (698 vs 701 bytes, observed); natively the two calls are bit-identical (tools/tests/determinism.rs).
  CARGO_TARGET_DIR=$miri_dir cargo +nightly miri test --locked -p cinecam --features test-hooks --test errors -- \
      row_misaligned_pointers row_wrong_abi_version row_zero_frames row_emotion_out_of_range \
      row_adjust_options_out_of_range the_message_is_per_thread
}

step_fuzz() {
  local secs=${FUZZ_SECONDS:-0}
  [ "$secs" -gt 0 ] || { echo "FUZZ_SECONDS=0: skipped (set e.g. FUZZ_SECONDS=600)"; return 0; }
  (cd fuzz && for t in scene_json bvh_import ffi_calls weights; do
     mkdir -p "$OUT/corpus/$t"
     nice -n 10 cargo +nightly fuzz run "$t" "$OUT/corpus/$t" "corpus/$t" -- -max_total_time="$secs" -max_len=16384 -print_final_stats=1 || exit 1
   done)
}

for s in "${STEPS[@]}"; do
  echo "=== check-deep: $s ($(date -u +%H:%M:%S))"
  start=$SECONDS
  if "step_$s" > "$OUT/$s.log" 2>&1; then RESULT[$s]="PASS"; else RESULT[$s]="FAIL"; fail=1; fi
  tail -n 25 "$OUT/$s.log"
  RESULT[$s]+=" ($((SECONDS - start)) s, log $OUT/$s.log)"
done
echo "=== check-deep summary"
for s in "${STEPS[@]}"; do echo "$s: ${RESULT[$s]}"; done
exit $fail
