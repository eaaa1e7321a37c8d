# DTMB 4119, rigid blades, in the representative single-screw wake (studies/cases/wakes/single_screw.csv): docs/validation.md H7.
# Purpose : unsteady key-blade BEM (6 deg steps, wake panels of one step, pressure Kutta at every
#           step, second-order dphi/dt), run until K_T repeats to 1e-5; per-blade and bearing force
#           coefficients vs blade angle and their harmonics (a single blade sees every shaft order of
#           the wake, the propeller only multiples of Z = 3).
# Data    : geometry of studies/data/dtmb4119; the wake is representative, not measured (see its
#           file header); J = 0.833 on the wake's reference speed (J n D), 1000 kg/m^3.
# Sample run:
#   hydroflex run studies/cases/dtmb4119_single_screw.yaml --out results/dtmb4119_single_screw
case:
  name: dtmb4119_single_screw
  analysis: unsteady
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
  chordwise_panels: 40        # NC
  spanwise_panels: 20         # MR
  spanwise_spacing: half_cosine_tip
  wake: {enabled: true, pitch: geometric, revolutions: 3.0, panel_angle_deg: 6.0}
  hub: {enabled: true}
flow:
  advance_ratio: 0.833
  density: 1000.0
  wake_file: wakes/single_screw.csv
bem:
  kutta: pressure
  friction_coefficient: 0.004
unsteady:
  step_deg: 6.0
  periodic_tolerance: 1.0e-5
  harmonics: 12
  vtu_every: 10
