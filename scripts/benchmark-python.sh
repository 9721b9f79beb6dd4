#!/usr/bin/env bash
# Python module benchmark for docs/BENCHMARKS.md (issue 23): 20 renders of a 320x240 bunny scene
# with 20 camera eyes through one polyview.Renderer against 20 CLI processes of the same scenes,
# in this invocation, each frame written as a float EXR by both (and compared); then a dragon
# orbit at 1920x1080 through one Renderer against the CLI's in-process sequence of the same
# frames (EXR half), each timed as a whole: process or Renderer set-up, mesh load and writes included.
# Usage: scripts/benchmark-python.sh [--quick] [RENDERS] [DRAGON_FRAMES]   (needs a build: scripts/setup.sh)
#   --quick (or POLYVIEW_BENCH_QUICK=1): proves that it runs, in seconds: 4 bunny renders, 4 frames
#   of the dragon at res4, 320x180; its numbers mean nothing. POLYVIEW_BUILD: the build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/bench-options.sh  # quick, args, build
renders="${args[0]:-$([ "$quick" = 1 ] && echo 4 || echo 20)}"
dragon_frames="${args[1]:-$([ "$quick" = 1 ] && echo 4 || echo 20)}"
mesh=dragon_vrip.ply.gz width=1920 height=1080
[ "$quick" = 1 ] && mesh=dragon_vrip_res4.ply.gz width=320 height=180
export POLYVIEW_DATA="${POLYVIEW_DATA:-${XDG_CACHE_HOME:-$HOME/.cache}/polyview-data}"
scripts/fetch-data.sh "$POLYVIEW_DATA" >/dev/null
build="$(cd "$build" && pwd)"
if ! compgen -G "$build/python/polyview/_polyview*.so" >/dev/null; then
  # A build configured without the module on purpose has nothing to measure; otherwise it is missing.
  grep -q '^POLYVIEW_BUILD_PYTHON:BOOL=OFF' "$build/CMakeCache.txt" 2>/dev/null &&
    { echo "benchmark-python: $build was configured with -DPOLYVIEW_BUILD_PYTHON=OFF; nothing to measure"; exit 0; }
  echo "benchmark-python: no Python module in $build/python (pybind11-dev missing at configure time?)"
  exit 1
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(date -u +%F), load $(cut -d' ' -f1-3 /proc/loadavg)"
PYTHONPATH="$build/python" /usr/bin/python3 scripts/benchmark_python.py "$build/cli/polyview" "$out" "$renders" \
  "$dragon_frames" "$mesh" "$width" "$height"
