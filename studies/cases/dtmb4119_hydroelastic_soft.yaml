# DTMB 4119 hydroelastic (steady), soft blade E = 15 GPa: docs/validation.md C3/C4.
# Purpose : rigid vs deformed blade at the design point, lumped added mass and damping of the BEM
#           (Young (2007) eqs. 35-44), dry and wet modes of the rotating blade with their ratios
#           (the paper reports about 50 % frequency reduction in water for a similar three-bladed
#           propeller, DTMB 4148), max stresses with their location.
# Data    : geometry of studies/data/dtmb4119 (as dtmb4119_open_water.yaml); model-scale aluminium
#           E = 75 GPa, nu = 0.33, rho_s = 2800 kg/m^3 (Young 2007, sect. 5), D = 0.3048 m, 1050 rpm, J = 0.833
#           (V_A = 4.44 m/s). For the soft blade of case C4 set material.youngs_modulus: 15.0e9
#           (dtmb4119_hydroelastic_soft.yaml).
# Assumptions: all blades vibrate in phase (key-blade added mass), frozen elastic wake (apparent
#           mass), Coriolis neglected, linear elasticity with the deformed blade's loads on the
#           undeformed structural model, steady wake of geometric pitch.
# Sample run:
#   hydroflex run studies/cases/dtmb4119_hydroelastic_soft.yaml --out results/dtmb4119_hydroelastic_soft
case:
  name: dtmb4119_hydroelastic_soft
  analysis: hydroelastic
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
  chordwise_panels: 40        # NC (20 solid elements chordwise)
  spanwise_panels: 20         # MR
  spanwise_spacing: half_cosine_tip
  wake: {enabled: true, pitch: geometric, revolutions: 3.0, panel_angle_deg: 6.0}
  hub: {enabled: true}
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 15.0e9      # Pa (soft blade: case C4)
  poisson_ratio: 0.33
  density: 2800.0             # kg/m^3
flow:
  rpm: 1050
  advance_ratio: 0.833
  density: 1000.0             # kg/m^3
bem:
  kutta: pressure
  friction_coefficient: 0.004
fem:
  modes: 6
coupling:
  consistent_basis: 30
  deformed_iteration: true
  kt_tolerance: 1.0e-5
