#!/usr/bin/env bash
# Shot sizes as a user gets them, checked from the files: imports every Bandai walk, run, dash, bow
# and dance clip and every CMU clip with `cinecam import`, shoots each with
# `cinecam shoot --shot SIZE --json` at every size (ψ, the director, the guard), and recomputes the headroom and
# the joint-line cuts of every frame from the scene and trajectory files with
# scripts/check-framing.py (independent of cinecam), then prints, per size, the share of frames
# cut at a joint line and whether every recomputed figure agrees with the file.
# Usage: scripts/eval-framing-files.sh [WORK_DIR]   (needs ../shared/mocap, numpy; release build)
# shellcheck source=capture-common.sh
source "$(dirname "$0")/capture-common.sh"
clips=("$mocap"/bandai-1/data/dataset-1_{walk,run,dash,bow,dance}_*.bvh "$mocap"/cmu/*/*.bvh)
sizes=(long full medium-long medium medium-close close-up)
declare -A pairs refused
for k in "${!clips[@]}"; do
  capture_progress "$k" "${#clips[@]}"
  name=$(capture_scene "${clips[$k]}") || continue
  for size in "${sizes[@]}"; do
    if "$cli" shoot "$work/scenes/$name.json" --shot "$size" --json > "$work/shots/$name.$size.json" 2> /dev/null; then
      pairs[$size]+=" $work/scenes/$name.json $work/shots/$name.$size.json"
    else
      refused[$size]=$(( ${refused[$size]:-0} + 1 ))
    fi
  done
done
echo "| size | shots | refused | upright frames | cut at a joint line | figures that disagree with the file |"
echo "|---|---|---|---|---|---|"
status=0
for size in "${sizes[@]}"; do
  # shellcheck disable=SC2086
  out=$(python3 scripts/check-framing.py ${pairs[$size]}) || status=1
  echo "$out" | python3 -c '
import re, sys
size, refused = sys.argv[1], sys.argv[2]
shots = frames = cut = bad = 0
for line in sys.stdin:
    m = re.search(r": (\d+) upright frames; headroom differs by at most (\S+) .*; (\d+) joint-line verdicts differ .*; (\d+) frames cut", line)
    if m:
        shots += 1
        frames += int(m.group(1))
        cut += int(m.group(4))
        bad += int(m.group(3)) + (float(m.group(2)) > 1e-3)
print(f"| {size} | {shots} | {refused} | {frames} | {100 * cut / max(frames, 1):.1f} % | {bad} |")
' "$size" "${refused[$size]:-0}"
done
exit $status
