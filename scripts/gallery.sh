#!/usr/bin/env bash
# Draws the plot gallery (docs/gallery/, README) into a folder: the NT-33A's bank-angle loop
# (aileron to bank angle through a gain of 0.5, its system file written beside the plots), its
# Bode, Nyquist (with the disk margin's exclusion disk), Nichols and singular-value plots, the pole
# map of its modes, a simulated elevator doublet, and a design study's report. The test suite runs this script into a
# temporary folder and compares the result with docs/gallery/ byte for byte.
# Usage: scripts/gallery.sh OUTPUT_DIR [GALATA_EXECUTABLE]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/gallery.sh OUTPUT_DIR [GALATA_EXECUTABLE]}
galata=${2:-build/release/cli/galata}
model=models/nt33a/nt33a-fc1.yaml
mkdir -p "$out"
loop="$out/nt33a_bank_loop.yaml"
"$galata" modes --model "$model" --write-system "$loop" --axis lateral --inputs aileron_rad --outputs phi_rad --gain 0.5 \
  --plot "$out/nt33a_poles.svg" > /dev/null
for kind in bode nyquist nichols; do
  "$galata" margins --system "$loop" --plot-kind "$kind" --plot "$out/nt33a_bank_loop_$kind.svg" > /dev/null
done
"$galata" sigma --system "$loop" --plot "$out/nt33a_bank_loop_sigma.svg" > /dev/null
"$galata" diskmargin --system "$loop" --plot "$out/nt33a_bank_loop_disk_margin.svg" > /dev/null
"$galata" simulate --scenario examples/scenarios/nt33a_elevator_doublet.yaml --plot "$out/nt33a_elevator_doublet.svg" \
  --plot-variables alpha_deg,euler_deg_pitch,body_rate_wrt_earth_deg_s_q,true_airspeed_m_s,altitude_msl_m > /dev/null 2>&1
# The shipped centre-of-mass study (81 points: gain sets, the multiloop disk margin and a doublet
# per point) and its report; its disk-margin map also as an SVG of its own for the README.
study="$out/nt33a-centre-of-mass-study"
rm -rf "$study"
"$galata" --omit-timing study run --study examples/studies/nt33a-centre-of-mass-study.yaml --output "$study" > /dev/null
"$galata" study report "$study" --output "$out/nt33a_centre_of_mass_report.html" > /dev/null
sed -n '/<section class="map" id="map-disk-margin">/,/<\/section>/p' "$out/nt33a_centre_of_mass_report.html" | sed '1d;$d' \
  > "$out/nt33a_centre_of_mass_disk_margin.svg"
rm -rf "$study"
