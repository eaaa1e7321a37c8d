# DTMB 4119 open water: K_T, K_Q and efficiency by the steady BEM (docs/validation.md H6).
# Purpose : the steady key-blade Morino panel method (iterative pressure Kutta, constant C_f friction
#           correction) at the seven advance ratios of the PROPAN comparison; writes the open-water
#           table and plot (the PROPAN numerical curve overlaid), the radial circulation, chordwise
#           C_p at r/R = 0.3, 0.7, 0.9, and panels.vtu with C_p at J = 0.833 (design). The blades sit
#           on a paneled hub (key sectors sharing the blade root nodes), as in PROPAN; the forces
#           are the blades' (compare with PROPAN's blade KTP/KQP columns).
# Data    : geometry as studies/cases/dtmb4119.yaml (10-station table of
#           studies/data/dtmb4119/geometry_10stations.csv); reference: PROPAN2020 inviscid panel
#           results studies/data/dtmb4119/open_water_propan_inviscid_panel.csv (numerical, not
#           experiment; its J = 1.0 point did not meet PROPAN's Kutta tolerance).
# Mesh    : NC x MR = 40 x 20 (cosine chordwise, half-cosine towards the tip), geometric-pitch
#           helical wake of 3 revolutions, re-panelled by the solver (bem.repanel_wake).
# Sample run:
#   hydroflex run studies/cases/dtmb4119_open_water.yaml --out results/dtmb4119_open_water
case:
  name: dtmb4119_open_water
  analysis: open_water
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
  hub: {enabled: true}        # cylinder with elliptic ends; without it the root unloads (K_T 1-4 % low at J <= 0.7)
flow:
  advance_ratios: [0.5, 0.6, 0.7, 0.833, 0.9, 1.0, 1.1]
  density: 1000.0             # kg/m^3
  rpm: 600                    # 10 rev/s: scales the dimensional Delta phi of circulation.csv only
bem:
  kutta: pressure
  friction_coefficient: 0.004
  kutta_tolerance: 1.0e-3
  kutta_max_iterations: 20
  repanel_wake: true
output:
  cp_radii: [0.3, 0.7, 0.9]
  reference_csv: ../data/dtmb4119/open_water_propan_inviscid_panel.csv
