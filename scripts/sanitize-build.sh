#!/usr/bin/env bash
# Configures and builds the sanitizer build (build-sanitize/, or AVCOSIM_SANITIZE_BUILD_DIR):
# Clang with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage
# (AVCOSIM_SANITIZE, cmake/Sanitizers.cmake), so that it runs the tests under the sanitizers and
# links the fuzz targets. The robust designs are copied from the normal build (build/, or
# AVCOSIM_BUILD_DIR; its designs are made first when missing) instead of being designed again.
#   scripts/sanitize-build.sh [target...]      (default: every target)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${AVCOSIM_BUILD_DIR:-$root/build}
sanitize=${AVCOSIM_SANITIZE_BUILD_DIR:-$root/build-sanitize}
designs=$build/fmu_controllers/robust_controllers/designs
"$root/scripts/install-deps.sh"
if [ ! -f "$designs/designs.json" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j"$(nproc)" --target robust_designs
fi
cmake -S "$root" -B "$sanitize" -DCMAKE_BUILD_TYPE=Sanitize -DAVCOSIM_SANITIZE=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DAVCOSIM_ROBUST_DESIGNS_FROM="$designs"
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$sanitize" -j"$(nproc)" "${targets[@]}"
