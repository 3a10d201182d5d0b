#!/usr/bin/env bash
# Installs the Debian packages avcosim needs to build, test and plot (Clang and its sanitizer and
# libFuzzer runtimes for the sanitizer build and the fuzz targets: scripts/sanitize-build.sh).
set -euo pipefail
packages=(
  build-essential cmake pkg-config gfortran
  libeigen3-dev libsundials-dev liburdfdom-dev libtinyxml2-dev libzip-dev
  libslicot-dev libdsdp-dev liblapack-dev libblas-dev
  nlohmann-json3-dev libcli11-dev libfftw3-dev
  openmpi-bin libopenmpi-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox libxml2-utils zip unzip
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
