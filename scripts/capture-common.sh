# Sourced by the scripts that shoot real capture (eval-guard.sh, eval-framing-files.sh): checks
# ../shared/mocap (or $CINECAM_MOCAP), makes the work folder ($1 or a temporary one) with scenes/
# and shots/, builds the release CLI, and gives `capture_progress K TOTAL` (a line with an ETA
# every 20 clips) and `capture_scene CLIP` (imports a clip into scenes/, printing its name; fails
# for a clip under 30 frames).
set -euo pipefail
cd "$(dirname "$0")/.."
script=$(basename "$0")
mocap=${CINECAM_MOCAP:-../shared/mocap}
[ -d "$mocap/bandai-1" ] || { echo "$script: no $mocap/bandai-1 (set CINECAM_MOCAP)" >&2; exit 1; }
work=${1:-$(mktemp -d)}
mkdir -p "$work/scenes" "$work/shots"
cargo build --release --locked -q -p cinecam-tools
cli=${CARGO_TARGET_DIR:-target}/release/cinecam
started=$SECONDS

capture_progress() {
  local k=$1 total=$2 elapsed=$((SECONDS - started))
  if [ "$k" -gt 0 ] && [ $((k % 20)) = 0 ]; then
    echo "$script: $k/$total clips, ${elapsed} s, about $((elapsed * (total - k) / k)) s left" >&2
  fi
}

capture_scene() {
  local clip=$1 name
  name=$(basename "$(dirname "$clip")")_$(basename "$clip" .bvh)
  "$cli" import "$clip" --out "$work/scenes/$name.json" --min-frames 30 > /dev/null 2>&1 || return 1
  echo "$name"
}
