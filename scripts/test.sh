#!/usr/bin/env bash
# Set up, build, and run every test (unit, conformance of every FMU, master end to end).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${AVCOSIM_BUILD_DIR:-$root/build}
"$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
