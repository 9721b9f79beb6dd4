#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs the whole test suite: unit tests and golden image tests.
# Test data is fetched by the suite's first test into ~/.cache/polyview-data (scripts/fetch-data.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# The whole suite: a test whose data or tool (installed by setup.sh) is missing fails, never skips.
export POLYVIEW_REQUIRE_DATA=1
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
