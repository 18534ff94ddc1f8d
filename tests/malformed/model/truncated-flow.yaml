# NT-33A (Lockheed T-33 variable-stability aircraft), flight condition 1: sea level,
# M = 0.204, power approach (tip tanks, 25% fuel, full flaps, gear down, 1.4 Vs).
# Every number is converted to SI from the report's units by exact factors (1 ft = 0.3048 m,
# 1 lb = 0.45359237 kg, g0 = 9.80665 m/s^2) and printed to round-trip in double precision.
# PROVENANCE.md gives the source of each value and says which choices are ours.
name: NT-33A flight condition 1 (power approach)
source: "Heffley & Jewell, Aircraft Handling Qualities Data, NASA CR-2144 (1972), Tables II-1 and II-2, pp. 21-22"

geometry: {wing_area_m2: 21.813633792000005, wing_span_m: 11.4