# DTMB 4119 in air: dry natural frequencies of one blade clamped at the root.
# Purpose : modal analysis of the benchmark propeller (dry modes; later issues add the wet modes with
#           the BEM added mass and the Campbell diagram).
# Data    : geometry as studies/cases/dtmb4119.yaml (studies/data/dtmb4119/geometry_10stations.csv);
#           the model material is not published with the geometry: aluminium is assumed,
#           E = 75 GPa, nu = 0.33, rho = 2800 kg/m^3.
# Mesh    : NC x MR = 40 x 15 panels, i.e. NC/2 x MR = 20 x 15 Hex20R/Wedge15 elements, one layer.
# Sample run:
#   hydroflex run studies/cases/dtmb4119_modes.yaml --out results/dtmb4119_modes
case:
  name: dtmb4119_modes
  analysis: modal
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
  spanwise_panels: 15
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 75.0e9      # Pa
  poisson_ratio: 0.33
  density: 2800.0             # kg/m^3
