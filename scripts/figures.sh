#!/usr/bin/env bash
# Regenerates the figures in docs/img from a fresh clone (release build).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
B=${CARGO_TARGET_DIR:-target}/release/cinecam
mkdir -p docs/img
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Director vs the paper's baselines on the walking example (Director issue's example sheet).
$B direct examples/walking_past.json --emotion 1.5 --out "$tmp/director.json"
$B direct examples/walking_past.json --emotion 1.5 --baseline yu --out "$tmp/yu.json"
$B direct examples/walking_past.json --emotion 1.5 --baseline burelli --out "$tmp/burelli.json"
$B preview examples/walking_past.json --trajectory "$tmp/director.json" --trajectory "$tmp/yu.json" --trajectory "$tmp/burelli.json" --out "$tmp/prev"
cp "$tmp/prev/side_by_side.png" docs/img/walking_past_side_by_side.png
cp "$tmp/prev/topdown.png" docs/img/walking_past_topdown.png
$B direct examples/standing_talk.json --style handheld --emotion 2 --out "$tmp/talk.json"
$B preview examples/standing_talk.json --trajectory "$tmp/talk.json" --out "$tmp/talk"
cp "$tmp/talk/sheet.png" docs/img/standing_talk_handheld_sheet.png
$B eval director --plot docs/img/director_amplitude_vs_emotion.png > /dev/null
echo "figures written to docs/img"
