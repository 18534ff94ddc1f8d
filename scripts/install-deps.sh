#!/usr/bin/env bash
# Installs every Debian 12 package galata needs to build, test, benchmark and fuzz.
# This list is the only place the project's dependencies are named. Idempotent: only
# packages that are missing are passed to apt-get, so a second run does nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libeigen3-dev libceres-dev coinor-libipopt-dev libnlopt-cxx-dev libsuitesparse-dev
  libgtest-dev libgmock-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libbenchmark-dev liblapacke-dev
  # the reference LAPACK and BLAS: the second provider of the tier-2 determinism check
  liblapack3 libblas3
  # clang and libFuzzer: the sanitizer build, the tier-2 compiler check and the fuzz targets
  clang-14 libfuzzer-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
