#!/usr/bin/env bash
# Known-answer sequence test: frame i of an animated scene must draw the picture of the still
# scene STILL_PREFIX$i.json (e.g. an orbit against cameras placed by hand at each angle).
# Usage: run_sequence_agrees.sh POLYVIEW SEQUENCE_SCENE STILL_PREFIX FRAMES OUT_DIR COMPARE_OPTIONS...
set -euo pipefail
polyview="$1" sequence="$2" still_prefix="$3" frames="$4" out_dir="$5"
shift 5
rm -rf "$out_dir"
mkdir -p "$out_dir"
"$polyview" render "$sequence" -o "$out_dir/frame_####.png" --frames "0-$((frames - 1))" --log quiet >/dev/null
for ((i = 0; i < frames; i++)); do
  "$polyview" render "$still_prefix$i.json" -o "$out_dir/still_$i.png" >/dev/null 2>&1
  status=0
  "$polyview" compare "$out_dir/frame_$(printf %04d "$i").png" "$out_dir/still_$i.png" "$@" -o "$out_dir/diff_$i.png" --scale 8 || status=$?
  [ "$status" -lt 2 ] || { echo "frame $i of $sequence differs from $still_prefix$i.json; see $out_dir"; exit 1; }
done
