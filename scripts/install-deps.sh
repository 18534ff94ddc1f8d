#!/usr/bin/env bash
# Installs every Debian 12 package galata needs to build, test, benchmark and fuzz.
# This list is the only place the project's dependencies are named. Idempotent: only
# packages that are missing are passed to apt-get, so a second run does nothing. It then pins
# the LAPACK and BLAS provider to ATLAS (ADR 0007) if the alternatives point elsewhere.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  # util-linux's script: the pseudo-terminal of the progress test (galata simulate)
  bsdutils
  libeigen3-dev libceres-dev coinor-libipopt-dev libnlopt-cxx-dev libsuitesparse-dev
  libgtest-dev libgmock-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libbenchmark-dev liblapacke-dev
  # the XML parser of the DAVE-ML import (AIAA S-119 model files, models/daveml)
  libpugixml-dev
  # rsvg-convert: the plot tests render every SVG the writers produce to PNG (analyses/reporting)
  librsvg2-bin
  # ATLAS: the LAPACK and BLAS provider, pinned below (ADR 0007); libceres links its libf77blas
  libatlas3-base
  # the reference LAPACK and BLAS: the second provider of the tier-2 determinism check
  liblapack3 libblas3
  # clang and libFuzzer: the sanitizer build, the tier-2 compiler check and the fuzz targets
  clang-14 libfuzzer-14-dev
  # OpenMPI: galata-study-mpi and its test under mpirun (design studies, ADR 0015)
  libopenmpi-dev openmpi-bin
  # headless Chromium: the test of `galata study report` loads the page and checks the rendered
  # DOM and a screenshot (design studies, ADR 0015)
  chromium
  # zlib: the same test decodes Chromium's PNG screenshot (libopenmpi-dev pulls it in as well)
  zlib1g-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The provider is pinned, not left to the alternatives' priorities: installing another one
# (OpenBLAS has priority 100, ATLAS 35) would otherwise take over liblapack.so.3 and libblas.so.3.
lib=/usr/lib/x86_64-linux-gnu
for name in libblas.so.3 liblapack.so.3; do
  link="$name-x86_64-linux-gnu"
  target="$lib/atlas/$name"
  if [ "$(update-alternatives --query "$link" | sed -n 's/^Value: //p')" != "$target" ] ||
     update-alternatives --query "$link" | grep -q '^Status: auto'; then
    echo "install-deps: pinning $link to $target"
    $SUDO update-alternatives --set "$link" "$target"
  fi
done
