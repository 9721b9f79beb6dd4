#!/usr/bin/env bash
# Re-renders the reference image of golden cases after a reviewed change. Usage:
#   scripts/update-golden.sh CASE [CASE...]    (folders under tests/golden/)
#   scripts/update-golden.sh --all
# Look at every updated image (and git diff --stat) before committing it.
set -euo pipefail
cd "$(dirname "$0")/.."
export POLYVIEW_DATA="${POLYVIEW_DATA:-${XDG_CACHE_HOME:-$HOME/.cache}/polyview-data}"
scripts/fetch-data.sh "$POLYVIEW_DATA" >/dev/null
cases=("$@")
[ "${1:-}" = "--all" ] && cases=($(ls -d tests/golden/*/ | xargs -n1 basename))
[ ${#cases[@]} -gt 0 ] || { echo "usage: $0 CASE [CASE...] | --all" >&2; exit 2; }
for c in "${cases[@]}"; do
  dir="tests/golden/$c"
  # A case's scene: scene.json, or the file its `scene` file names (relative to the case folder).
  scene="$dir/scene.json"
  [ -f "$scene" ] || { [ -f "$dir/scene" ] && scene="$dir/$(tr -d '\n' < "$dir/scene")"; }
  [ -f "$scene" ] || { echo "no such case, or its scene is missing: $dir" >&2; exit 2; }
  ref=""
  for candidate in "$dir"/reference.png "$dir"/reference.exr; do
    [ -f "$candidate" ] && ref="$candidate" && break
  done
  # A new case: EXR when its scene asks for EXR output, else PNG.
  [ -n "$ref" ] || ref="$dir/reference.$(grep -q '\.exr"' "$scene" && echo exr || echo png)"
  frame=()
  [ -f "$dir/frame" ] && frame=(--frames "$(tr -d ' \n' < "$dir/frame")")
  case "$c" in augmented_*) scripts/augmented-data.sh build/cli/polyview "$POLYVIEW_DATA" >/dev/null ;; esac
  build/cli/polyview render "$scene" -o "$ref" "${frame[@]}"
  rm -f "$ref.record.json"  # render's per-frame record: a reference has none (the case folder is committed)
done
