#!/usr/bin/env bash
# Installs the dependencies, configures and builds avcosim (all units packed into build/fmus/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${AVCOSIM_BUILD_DIR:-$root/build}
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
