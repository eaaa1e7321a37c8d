# DTMB 4119: three-bladed model propeller, the standard benchmark of propeller panel codes.
# Purpose : the default shipped case; builds the BEM panel mesh (blade + helical wake) and the
#           one-layer Hex20R/Wedge15 solid mesh and reports counts, blade volume (panels vs solid),
#           expanded area ratio (about 0.60) and the worst element Jacobian.
# Data    : the 10-station table of studies/data/dtmb4119/geometry_10stations.csv (OpenProp
#           Prop4119 example, Zhu et al. arXiv:2104.13363 Table 2 and PROPAN P4119.DAT agree digit
#           for digit), copied inline below. D = 0.3048 m (1 ft), Z = 3, r_h/R = 0.2, no skew, no
#           rake, NACA 66 (TMB modified) thickness with the NACA a = 0.8 mean line. The tip chord is
#           zero, so the blade is cut at r/R = 0.995.
# Sample run:
#   hydroflex run studies/cases/dtmb4119.yaml --out results/dtmb4119
case:
  name: dtmb4119
  analysis: mesh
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
  chordwise_panels: 40        # NC (20 per side; 20 solid elements chordwise)
  spanwise_panels: 20         # MR
  fe: {element: hex20r, layers: 1}
