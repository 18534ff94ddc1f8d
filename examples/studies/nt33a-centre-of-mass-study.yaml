# The NT-33A's centre of mass against its airspeed at 3000 m: how do the bank and lateral (bank + yaw damper) loops' margins,
# singly and together, change as the centre of mass moves aft, under a soft and a firm set of
# gains, and how far does an elevator doublet flown from each point's trim pitch the aircraft?
#   galata study run --study examples/studies/nt33a-centre-of-mass-study.yaml --output nt33a-cm
#   galata study report nt33a-cm
description: NT-33A centre of mass x airspeed, two gain sets, the multiloop disk margin, a doublet per point
model: ../../models/nt33a/nt33a-fc1.yaml
sweep:
  design: grid
  variables:
    altitude_m: {from: 3000, to: 3000, count: 1}              # high enough for the doublet's dive
    center_of_mass_aft_mac: {from: -0.1, to: 0.3, count: 9}   # fractions of the chord, aft of the reference point
    airspeed_m_s: {from: 70, to: 150, count: 9}
trim:
  solver: newton
  start: continuation
analyses:
  linearization: autodiff
  per_loop: [margins, disk_margins, multiloop_disk_margin]
  loops:
    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}
    # bank angle to aileron, and a yaw damper (yaw rate to rudder, the sign that damps: -1)
    - {name: lateral, axis: lateral, inputs: [aileron_rad, rudder_rad], outputs: [phi_rad, r_rad_s], channel_gains: [0.5, -1.0]}
  gain_sets:
    - {name: soft, gains: {bank: 0.25, lateral: [0.25, -0.5]}}
    - {name: firm, gains: {bank: 1.0, lateral: [1.0, -2.0]}}
simulation:
  scenario: ../scenarios/nt33a_elevator_doublet.yaml
  metrics: {alpha_deg: [max, min], euler_deg_pitch: [max_abs], altitude_msl_m: [min, final]}
