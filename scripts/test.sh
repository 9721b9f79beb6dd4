#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs the whole test suite: unit tests and golden image tests.
# Test data is fetched by the suite's first test into ~/.cache/polyview-data (scripts/fetch-data.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
