# Frequency avoidance of a DTMB 4119-based polymer blade (issue 7).
case:
  name: frequency_avoidance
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
      pitch_over_D:  [1.105,   1.102,   1.098,   1.093,   1.088,   1.084,   1.081,   1.079,   1.077,   1.075]
      skew_deg:      [0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0]
      rake_over_D:   [0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0,     0.0]
      camber_over_c: [0.01429, 0.02318, 0.02303, 0.02182, 0.02072, 0.02003, 0.01967, 0.01817, 0.01631, 0.01175]
      thickness:     [0.20550, 0.15530, 0.11800, 0.09016, 0.06960, 0.05418, 0.04206, 0.03321, 0.03228, 0.03160]  # t0/c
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
  compare_driver: ipopt
  objective: mass
  max_evaluations: 40
  kt: {mode: band, tolerance: 0.01}
  ks_stress: {max_ratio: 1.05}
  frequencies:
    enabled: true
    modes: [1, 2, 3]
    margin: 0.10
    shaft_orders: [1, 2]
    blade_orders: [1, 2, 3, 4]
    rpm_min: 1030
    rpm_max: 1070
  variables:
    - {name: thickness, quantity: thickness, mode: scale, lower: 0.8, upper: 1.5}
    - {name: thickness_root, quantity: thickness, index: 0, mode: scale, lower: 0.7, upper: 1.6}
    - {name: pitch, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}
