#!/usr/bin/env bash
# Install what is missing, then three stages:
#  1. the release build (GCC, warnings as errors) and every test: labels unit, property,
#     validation, determinism, integration;
#  2. the Clang build with the address and undefined-behaviour sanitizers, running the unit,
#     property, integration and determinism tests, and the tier-2 determinism check against the
#     GCC build of stage 1 (DeterminismTier2.*);
#  3. each loader's libFuzzer target for 60 s, seeded with the malformed-input corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
stage() { echo "== run-all-tests: $* ($(date -u +%H:%M:%S))"; }

stage "release build and every test"
cmake --preset release
cmake --build --preset release
ctest --preset release

stage "sanitizer build (clang-14, ASan + UBSan) and its tests"
cmake --preset asan
cmake --build --preset asan
GALATA_TIER2_OTHER_BUILD="$PWD/build/release/cli" ctest --preset asan

stage "fuzzing the loaders"
bash scripts/run-fuzz.sh "${GALATA_FUZZ_SECONDS:-60}"
stage "done"
