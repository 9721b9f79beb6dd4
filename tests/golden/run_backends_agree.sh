#!/usr/bin/env bash
# Renders CASE_DIR/scene.json with EGL and with OSMesa and compares the two images with the
# case's tolerance. Usage: run_backends_agree.sh POLYVIEW CASE_DIR OUT_DIR
set -euo pipefail
polyview="$1" case_dir="$2" out_dir="$3"
mkdir -p "$out_dir"
"$polyview" render "$case_dir/scene.json" -o "$out_dir/egl.png" --backend egl
"$polyview" render "$case_dir/scene.json" -o "$out_dir/osmesa.png" --backend osmesa
tolerance=$(grep -v '^#' "$case_dir/tolerance" | tr '\n' ' ')
status=0
# shellcheck disable=SC2086
"$polyview" compare "$out_dir/egl.png" "$out_dir/osmesa.png" $tolerance -o "$out_dir/diff.png" --scale 8 || status=$?
[ "$status" -lt 2 ] || { echo "EGL and OSMesa images differ beyond the tolerance; see $out_dir"; exit 1; }
