#!/usr/bin/env bash
# The unit and golden tests built with AddressSanitizer + UndefinedBehaviorSanitizer (issue 9), in
# build-asan/ (-O1 -g1, no benchmarks). Any sanitizer report fails its test. Leak checking is
# off: Mesa's llvmpipe and OpenImageIO keep allocations until exit by design.
# Usage: scripts/test-sanitized.sh [ctest options]   (after scripts/setup.sh has installed the packages)
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 (what the ASan documentation advises for speed with usable stacks) and line tables only
# (-g1): the reports name file and line, and the objects stay small.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DPOLYVIEW_SANITIZE=ON -DPOLYVIEW_BUILD_BENCHMARKS=OFF
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export POLYVIEW_REQUIRE_DATA=1  # as scripts/test.sh: missing data or tools fail, never skip
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" "$@"
