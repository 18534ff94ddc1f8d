# NT-33A (Lockheed T-33 variable-stability aircraft), flight condition 1: sea level,
# M = 0.204, power approach (tip tanks, 25% fuel, full flaps, gear down, 1.4 Vs).
# Every number is converted to SI from the report's units by exact factors (1 ft = 0.3048 m,
# 1 lb = 0.45359237 kg, g0 = 9.80665 m/s^2) and printed to round-trip in double precision.
# PROVENANCE.md gives the source of each value and says which choices are ours.
name: NT-33A flight condition 1 (power approach)
source: "Heffley & Jewell, Aircraft Handling Qualities Data, NASA CR-2144 (1972), Tables II-1 and II-2, pp. 21-22"

geometry:
  wing_area_m2: 21.813633792000005        # 234.8 ft^2
  wing_span_m: 11.442192                  # 37.54 ft
  mean_aerodynamic_chord_m: 2.048256      # 6.72 ft

mass:
  mass_kg: 5352.389966000001              # W = 11800 lbf
  inertia_axes: body
  ixx_kg_m2: 17218.887943808782           # 12700 slug ft^2
  iyy_kg_m2: 28065.43153045998            # 20700 slug ft^2
  izz_kg_m2: 43387.53016455314            # 32001 slug ft^2
  ixz_kg_m2: 650.7926151990721            # 480 slug ft^2

thrust:
  incidence_rad: 0.0                      # ours: thrust along body x, through the c.g.
  min_thrust_N: 0.0
  max_thrust_N: 20461.8194301983          # ours: 4600 lbf, J33 dry rating (not in CR-2144)

aerodynamics:
  reference:                              # the published trim point (Tables II-1, II-2)
    alpha_rad: 0.038397243543875255       # 2.2 deg
    elevator_rad: 0.0                     # ours: the report gives no trim elevator
    CL: 0.813
    CD: 0.135
    Cm: 0.0                               # ours: the report gives no trim pitching moment
  longitudinal:
    CL_alpha: 5.22
    CD_alpha: 0.54
    Cm_alpha: -0.401
    CL_q: 0.0                             # not printed (Z_q = 0 in Table II-3)
    Cm_q: -10.0
    CL_alpha_dot: 0.0                     # not printed (Z_w_dot = 0 in Table II-3)
    Cm_alpha_dot: -5.0
    CL_elevator: 0.34
    CD_elevator: 0.0                      # not printed
    Cm_elevator: -0.89
  lateral:
    axes: stability                       # Table II-1 lateral derivatives are stability-axis
    CY_beta: -0.72
    Cl_beta: -0.127
    Cn_beta: 0.049
    CY_p: 0.0                             # not printed
    Cl_p: -0.57
    Cn_p: -0.045
    CY_r: 0.0                             # not printed
    Cl_r: 0.20
    Cn_r: -.inf
    CY_aileron: 0.0                       # not printed
    Cl_aileron: 0.14
    Cn_aileron: -0.009
    CY_rudder: 0.17
    Cl_rudder: -0.002
    Cn_rudder: -0.073

limits:                                   # ours: typical travel, not in CR-2144
  elevator_min_rad: -0.4363323129985824   # -25 deg
  elevator_max_rad: 0.3490658503988659    # +20 deg
  aileron_min_rad: -0.3490658503988659    # -20 deg
  aileron_max_rad: 0.3490658503988659
  rudder_min_rad: -0.4363323129985824     # -25 deg
  rudder_max_rad: 0.4363323129985824

flight_condition:
  altitude_m: 0.0                         # sea level
  airspeed_m_s: 69.4944                   # 228 ft/s true airspeed
  flight_path_angle_rad: 0.0
