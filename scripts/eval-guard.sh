#!/usr/bin/env bash
# The keep-in-frame guard on real capture: imports the moving Bandai clips (walk, walk-back/left/
# right, run, dash) and every CMU clip with `cinecam import`, shoots each with G and with the
# director, with and without the guard (`cinecam shoot --json` / `--no-guard`), and with the two
# baselines (`cinecam direct --baseline … [--keep-in-frame]`), and recomputes
# from the trajectory files how often the head leaves the frame and the safe area, what the guard
# turned, and whether it adds any pop (the largest frame-to-frame turn of the camera).
# Usage: scripts/eval-guard.sh [WORK_DIR]   (needs ../shared/mocap; release build of the CLI)
# shellcheck source=capture-common.sh
source "$(dirname "$0")/capture-common.sh"
clips=("$mocap"/bandai-1/data/dataset-1_{walk,walk-back,walk-left,walk-right,run,dash}_*.bvh "$mocap"/cmu/*/*.bvh)
for k in "${!clips[@]}"; do
  capture_progress "$k" "${#clips[@]}"
  name=$(capture_scene "${clips[$k]}") || continue
  for mover in generator director; do
    "$cli" shoot "$work/scenes/$name.json" --$mover --json > "$work/shots/$name.$mover.guard.json"
    "$cli" shoot "$work/scenes/$name.json" --$mover --no-guard --json > "$work/shots/$name.$mover.raw.json"
  done
  for baseline in burelli yu; do
    "$cli" direct "$work/scenes/$name.json" --baseline $baseline --keep-in-frame --json > "$work/shots/$name.$baseline.guard.json"
    "$cli" direct "$work/scenes/$name.json" --baseline $baseline --json > "$work/shots/$name.$baseline.raw.json"
  done
done
python3 - "$work" <<'PY'
import json, math, sys
from pathlib import Path
work = Path(sys.argv[1])

def forward(c):
    yaw, pitch = math.radians(c[3]), math.radians(c[4])
    return (math.cos(pitch) * math.sin(yaw), -math.sin(pitch), math.cos(pitch) * math.cos(yaw))

def turn_deg(a, b):
    fa, fb = forward(a), forward(b)
    return math.degrees(math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(fa, fb))))))

rows = {}
for shot in sorted((work / "shots").glob("*.json")):
    name, mover, mode, _ = shot.name.rsplit(".", 3)
    t = json.loads(shot.read_text())
    scene = json.loads((work / "scenes" / f"{name}.json").read_text())
    w, h = scene.get("intrinsics", {}).get("resolution_px", [1920, 1080])
    r = rows.setdefault((mover, mode), {"clips": 0, "frames": 0, "head_off": 0, "head_unsafe": 0, "clips_losing_head": 0,
                                        "corrected": 0, "largest": 0.0, "max_turn": 0.0, "turns": []})
    r["clips"] += 1
    lost_here = 0
    for m in t["metrics"]:
        r["frames"] += 1
        head = m.get("head_px")
        off = head is None or not (0 <= head[0] <= w and 0 <= head[1] <= h)
        unsafe = head is None or not (0.05 * w - 0.5 <= head[0] <= 0.95 * w + 0.5 and 0.05 * h - 0.5 <= head[1] <= 0.95 * h + 0.5)
        r["head_off"] += off
        r["head_unsafe"] += unsafe
        lost_here += off
    r["clips_losing_head"] += lost_here > 0
    g = t["summary"].get("guard")
    if g:
        r["corrected"] += g["corrected_frames"]
        r["largest"] = max(r["largest"], g["largest_correction_deg"])
    cams = t["cameras"]
    turns = [turn_deg(a, b) for a, b in zip(cams, cams[1:])]
    r["turns"] += turns
    r["max_turn"] = max([r["max_turn"]] + turns)

print("| mover | guard | clips | frames | head off frame | head outside the safe area (inner 90 %) | clips that lose the head | frames turned by the guard | largest guard turn | camera turn per frame p99 / max |")
print("|---|---|---|---|---|---|---|---|---|---|")
for (mover, mode), r in sorted(rows.items()):
    turns = sorted(r["turns"])
    p99 = turns[int(0.99 * (len(turns) - 1))] if turns else float("nan")
    pct = lambda k: 100.0 * r[k] / r["frames"]
    guarded = mode == "guard"
    corrected = f"{pct('corrected'):.2f} %" if guarded else "-"
    largest = f"{r['largest']:.2f}°" if guarded else "-"
    print(f"| {mover} | {'on' if guarded else 'off'} | {r['clips']} | {r['frames']} | {pct('head_off'):.2f} % | {pct('head_unsafe'):.2f} % | "
          f"{r['clips_losing_head']} | {corrected} | {largest} | {p99:.2f}° / {r['max_turn']:.2f}° |")
PY
