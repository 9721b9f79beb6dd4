#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then renders the built-in demo scene into out/ and prints the files.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/cli/polyview render scenes/demo.json -o out/demo.png
