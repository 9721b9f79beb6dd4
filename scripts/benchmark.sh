#!/usr/bin/env bash
# Benchmarks for docs/BENCHMARKS.md: the full Stanford dragon (437,645 vertices) at 1920x1080.
# 1. bench_render (Google Benchmark): load, first frame, warm frames on EGL and OSMesa, run twice
#    in this invocation: with polyview's malloc tuning (the default) and without (the baseline).
# 2. The one-shot process: polyview render (load PLY.gz, render, write PNG), median of N runs.
# Usage: scripts/benchmark.sh [RUNS]   (needs a build: scripts/setup.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-5}"
export POLYVIEW_DATA="${POLYVIEW_DATA:-$HOME/.cache/polyview-data}"
scripts/fetch-data.sh "$POLYVIEW_DATA" >/dev/null
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
build/cli/polyview info | sed -n '2,4p'
echo "== bench_render, malloc tuning on"
build/tests/bench/bench_render --benchmark_out="$out/on.json" --benchmark_out_format=json
echo "== bench_render, malloc tuning off (baseline)"
POLYVIEW_NO_MALLOC_TUNING=1 build/tests/bench/bench_render --benchmark_filter=WarmFrame \
  --benchmark_out="$out/off.json" --benchmark_out_format=json
python3 - "$out/on.json" "$out/off.json" <<'PY'
import json, sys
on = {b["name"]: b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]}
off = {b["name"]: b["real_time"] for b in json.load(open(sys.argv[2]))["benchmarks"]}
for name in sorted(off):
    print(f"{name}: tuned {on[name]:.1f} ms, untuned {off[name]:.1f} ms, untuned/tuned = {off[name] / on[name]:.2f}")
PY

cat > "$out/dragon.json" <<JSON
{"output": {"width": 1920, "height": 1080, "samples": 4, "background": [1, 1, 1, 1]},
 "camera": {"eye": [-0.05, 0.2, 0.3], "center": [-0.01, 0.12, 0.0], "fov_y": 40, "near": 0.01, "far": 10},
 "meshes": [{"file": "$POLYVIEW_DATA/dragon/dragon_vrip.ply.gz", "color": [0.75, 0.7, 0.6]}],
 "lights": [{"type": "directional", "direction": [0.3, 1, 0.6]}, {"type": "headlight", "intensity": 0.4}]}
JSON
echo "== one-shot: polyview render dragon.json -o dragon.png (load PLY.gz, render 1920x1080, write PNG), $runs runs"
for backend in egl osmesa; do
  times=()
  for _ in $(seq "$runs"); do
    start=$EPOCHREALTIME
    build/cli/polyview render "$out/dragon.json" -o "$out/dragon.png" --backend "$backend" >/dev/null
    end=$EPOCHREALTIME
    times+=("$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  echo "one-shot $backend: median ${median}s of: ${times[*]}"
done
