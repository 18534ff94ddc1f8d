#!/usr/bin/env bash
# The main job: install what is missing, build (release preset), trim the NT-33A with Ceres,
# run the point pipeline (trim, linearisation, modes, the bank-angle loop's robustness) and
# print the validation summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target galata galata-trim
model=models/nt33a/nt33a-fc1.yaml
echo "== trim (galata-trim --solver ceres)"
build/release/cli/galata-trim --model "$model" --solver ceres
echo
echo "== the point pipeline: trim, linearisation, modes and the bank-angle loop"
echo "   (aileron to phi through a gain of 0.5, negative feedback: every crossover and the disk margin)"
build/release/cli/galata analyse --model "$model" --solver ceres --cross-check \
  --loop bank:lateral:aileron_rad:phi_rad:0.5
echo
echo "== validation summary (docs/VERIFICATION.md has the figures)"
build/release/cli/galata verification
