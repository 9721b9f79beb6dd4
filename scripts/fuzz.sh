#!/usr/bin/env bash
# Runs one libFuzzer harness on its corpus for SECONDS (docs/FUZZING.md), with a 2 GiB RSS limit
# and 10 s per input; crashes, hangs and OOMs are saved to tests/fuzz/crashers/TARGET/.
# Usage: scripts/fuzz.sh TARGET SECONDS [more libFuzzer flags]
#   TARGET: fuzz_scene fuzz_scene_source fuzz_override fuzz_mesh fuzz_object_movie fuzz_image fuzz_frame_list
#   POLYVIEW_FUZZ_BUILD: the -DPOLYVIEW_FUZZ=ON build folder (default build-fuzz)
#   POLYVIEW_FUZZ_CORPUS: the corpora from scripts/fuzz-corpus.sh (default ~/.cache/polyview-fuzz)
set -euo pipefail
if [ $# -lt 2 ]; then sed -n '2,7p' "$0" | sed 's/^# //'; exit 2; fi
target=$1 seconds=$2; shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
build=${POLYVIEW_FUZZ_BUILD:-$src/build-fuzz}
corpus=${POLYVIEW_FUZZ_CORPUS:-$HOME/.cache/polyview-fuzz}/$target
binary=$build/tests/fuzz/$target
crashers=$src/tests/fuzz/crashers/$target
[ -x "$binary" ] || { echo "fuzz.sh: no $binary; build it with -DPOLYVIEW_FUZZ=ON (docs/FUZZING.md)" >&2; exit 2; }
[ -d "$corpus" ] || { echo "fuzz.sh: no corpus $corpus; run scripts/fuzz-corpus.sh" >&2; exit 2; }
mkdir -p "$crashers"
# The OIIO module links its own copy of pv_core: the same globals twice are by design there.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_odr_violation=0:detect_leaks=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
# Limits under which everything they allow fits -rss_limit_mb=2048 (docs/LIMITS.md): 32M pixels
# (512 MB of float RGBA), 4M vertices and triangles (a glTF can instance a mesh many times).
export POLYVIEW_LIMITS=${POLYVIEW_LIMITS:-image_pixels=33554432,mesh_vertices=4194304,mesh_triangles=4194304}
exec "$binary" -rss_limit_mb=2048 -timeout=10 -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$crashers/" "$@" "$corpus"
