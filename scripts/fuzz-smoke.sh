#!/usr/bin/env bash
# Fuzz smoke for the test command: each cargo-fuzz target (fuzz/fuzz_targets) for
# FUZZ_SMOKE_SECONDS (default 15 s; 4 targets = 60 s of fuzzing) starting from the
# committed seeds in fuzz/corpus/<target>/. New inputs go to a temporary directory, so the
# committed corpus stays small; a crash leaves its input in fuzz/artifacts/<target>/ (git-
# ignored) and fails the script: add it as a regression test in tests/errors.rs.
# Installs cargo-fuzz if missing (measured: 1 min 28 s on 2 cores). Building the 4 targets
# from scratch took 3 min 59 s with ASan and 2 min 16 s with FUZZ_SANITIZER=none on 2 shared
# cores (docs/RESULTS.md, "Hardening"); 50-100 s when only cinecam changed.
# The same entry points also run, without libFuzzer, over the seeds plus a few thousand seeded
# mutations in plain `cargo test` (tests/errors.rs, fuzz_replay_*).
set -euo pipefail
cd "$(dirname "$0")/.."
SECS=${FUZZ_SMOKE_SECONDS:-15}
TARGETS=(scene_json bvh_import ffi_calls weights)
# FUZZ_SANITIZER=none skips AddressSanitizer (cargo fuzz build -s none): a cheaper first build,
# at the cost of not catching out-of-bounds accesses in unsafe code (the long campaign in
# scripts/check-deep.sh keeps ASan). All targets build in the one `cargo fuzz build` below.
SAN=${FUZZ_SANITIZER:-address}
# FUZZ_TARGET_DIR: where cargo-fuzz builds (default fuzz/target). Builds with different
# sanitizers share nothing, so give each its own directory to keep both warm.
TDIR=()
[ -n "${FUZZ_TARGET_DIR:-}" ] && TDIR=(--target-dir "$FUZZ_TARGET_DIR")

rustup toolchain list | grep -q "^nightly" || { echo "fuzz-smoke: SKIPPED: no nightly toolchain on this machine (cargo-fuzz needs one; the same entry points ran in cargo test, tests/errors.rs fuzz_replay_*)"; exit 0; }
if ! command -v cargo-fuzz >/dev/null; then
  echo "fuzz-smoke: installing cargo-fuzz"
  start=$SECONDS
  cargo install cargo-fuzz --locked
  echo "fuzz-smoke: cargo-fuzz installed in $((SECONDS - start)) s"
fi

WORK=$(mktemp -d /tmp/cinecam-fuzz-smoke.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd fuzz
start=$SECONDS
cargo +nightly fuzz build -s "$SAN" "${TDIR[@]}" >/dev/null 2>"$WORK/build.log" || { cat "$WORK/build.log"; exit 1; }
echo "fuzz-smoke: targets built in $((SECONDS - start)) s"
for t in "${TARGETS[@]}"; do
  mkdir -p "$WORK/$t"
  if ! cargo +nightly fuzz run -s "$SAN" "${TDIR[@]}" "$t" "$WORK/$t" "corpus/$t" -- \
      -max_total_time="$SECS" -max_len=16384 -timeout=10 -print_final_stats=1 >"$WORK/$t.log" 2>&1; then
    tail -n 60 "$WORK/$t.log"
    echo "fuzz-smoke: $t FAILED (input saved under fuzz/artifacts/$t/)"
    exit 1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$WORK/$t.log" | grep -o '[0-9]*$' || true)
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$WORK/$t.log" | tail -n 1 || true)
  echo "fuzz-smoke: $t ok (${SECS} s, ${execs:-?} execs, ${cov:-?})"
done
