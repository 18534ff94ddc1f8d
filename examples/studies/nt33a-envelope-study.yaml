# The NT-33A's envelope, 100 altitudes x 100 airspeeds: where does it trim, what are its modes,
# and where does the bank-angle loop (0.5 phi/aileron) lose its margins?
#   galata study run --study examples/studies/nt33a-envelope-study.yaml --output nt33a-envelope
# Points below the stall speed do not trim: they are records with their status and reason.
description: NT-33A envelope, 10,000 points, Newton trim, autodiff linearisation, bank loop
model: ../../models/nt33a/nt33a-fc1.yaml
sweep:
  design: grid
  variables:
    altitude_m: {from: 0, to: 6000, count: 100}
    airspeed_m_s: {from: 40, to: 160, count: 100}
trim:
  solver: newton
  start: continuation   # each point of a line starts from the previous point's trim (ADR 0015)
analyses:
  linearization: autodiff
  per_loop: [margins, disk_margins]
  loops:
    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}
