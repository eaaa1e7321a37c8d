# Minimum stress at fixed thrust with the frequency windows held.
# Purpose : start from the optimum of studies/frequency_avoidance.yaml (its best_design.yaml, rounded
#           to 5 digits: thickness +5.6 %, root -11 %, P/D +0.0052) and minimise the KS von Mises
#           stress (rho_KS = 50 over the solid nodes) at K_T equal to the start's, the blade mass at
#           most the start's, and the wet modes 1-3 kept in their windows (10 % from 1n, 2n and the
#           blade-rate orders 3n-12n over 1030-1070 rpm). summary.json "variable_changes" says which
#           variables did it (change over the range, first-order share of the objective change).
# Variables: thickness distribution (root station, r/R 0.3 station, all), pitch offset and linear
#           pitch twist (P/D offset growing from 0 at the root to x at the tip: radial load
#           redistribution), linear rake (x_m/D at the tip: the centrifugal moment of a raked blade
#           opposes the thrust bending) and linear skew (deg at the tip).
# Model   : as frequency_avoidance.yaml (rigid-blade loads, lumped added mass, prestress, Coriolis
#           neglected); material the same polymer blade (E 3.4 GPa, nu 0.38, rho_s 1250 kg/m^3).
# Sample run:
#   hydroflex run studies/min_stress.yaml --out results/min_stress
case:
  name: min_stress
  analysis: optimize
geometry:
  kind: propeller
  propeller:
    blades: 3
    diameter: 0.3048          # m
    hub_ratio: 0.2
    tip_cut: 0.995
    interpolation: cubic
    thickness_reference: chord
    section: {thickness: naca66_tmb, meanline: naca_a08, trailing_edge: closed}
    distributions:
      r_over_R:      [0.20,    0.30,    0.40,    0.50,    0.60,    0.70,    0.80,    0.90,    0.95,    1.00]
      chord_over_D:  [0.3200,  0.3625,  0.4048,  0.4392,  0.4610,  0.4622,  0.4347,  0.3613,  0.2775,  0.0000]
      pitch_over_D:  [1.1102,  1.1072,  1.1032,  1.0982,  1.0932,  1.0892,  1.0862,  1.0842,  1.0822,  1.0802]
      skew_deg:      [0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0]
      rake_over_D:   [0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0]
      camber_over_c: [0.01429, 0.02318, 0.02303, 0.02182, 0.02072, 0.02003, 0.01967, 0.01817, 0.01631, 0.01175]
      thickness:     [0.19401, 0.16403, 0.12463, 0.09523, 0.07351, 0.05723, 0.04442, 0.03508, 0.03409, 0.03338]  # t0/c
mesh:
  chordwise_panels: 40
  spanwise_panels: 20
  spanwise_spacing: half_cosine_tip
  wake: {enabled: true, pitch: geometric, revolutions: 3.0, panel_angle_deg: 6.0}
  hub: {enabled: true}
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 3.4e9
  poisson_ratio: 0.38
  density: 1250.0
flow:
  rpm: 1050
  advance_ratio: 0.833
  density: 1000.0
fem:
  modes: 6
optimize:
  driver: nlopt:LD_SLSQP
  objective: ks_stress
  max_evaluations: 60
  kt: {mode: equal}
  mass: {max_ratio: 1.0}
  frequencies:
    enabled: true
    modes: [1, 2, 3]
    margin: 0.10
    shaft_orders: [1, 2]
    blade_orders: [1, 2, 3, 4]
    rpm_min: 1030
    rpm_max: 1070
  variables:
    - {name: thickness_root, quantity: thickness, index: 0, mode: scale, lower: 0.8, upper: 1.5}
    - {name: thickness_r03, quantity: thickness, index: 1, mode: scale, lower: 0.8, upper: 1.5}
    - {name: thickness, quantity: thickness, mode: scale, lower: 0.8, upper: 1.2}
    - {name: pitch, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}
    - {name: pitch_twist, quantity: pitch, mode: linear, lower: -0.1, upper: 0.1}
    - {name: rake, quantity: rake, mode: linear, lower: -0.05, upper: 0.05}
    - {name: skew, quantity: skew, mode: linear, lower: -15, upper: 15}
