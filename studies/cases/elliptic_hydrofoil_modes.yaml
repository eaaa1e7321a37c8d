# Cantilever hydrofoil in air and in water: docs/validation.md cases S3 (dry) and C1 (wet).
# Purpose : dry bending frequencies of a clamped rectangular foil with an elliptic section, against
#           the Timoshenko-beam values of the Young (2007) (eq. 51): 17.73 Hz and 111.06 Hz for bending
#           modes 1 and 2 (within 3 %). In water it becomes case C1 (wet/dry ratio 0.350).
# Data    : Young (2007) sect. 4.2 (docs/validation.md S3): span 0.5 m, chord 0.125 m, maximum thickness 0.00625 m
#           (t/c = 0.05), elliptic section, no camber, no twist; rho_s = 2800 kg/m^3, E = 72 GPa,
#           nu = 0.3. Water rho = 1000 kg/m^3: paper eq. 52 with the 2-D added mass pi rho a^2 gives
#           6.21 Hz and 38.92 Hz, wet/dry 0.350 (C1: within 5 %, ratio within 0.03).
# Model   : still water (no inflow, no wake), the root plane y = 0 a rigid wall (method of images:
#           the foil is clamped to a wall and sees no flow around its root), lumped added mass on the
#           panel nodes (paper eq. 43) and, for comparison, the consistent added mass in a basis of
#           30 dry modes.
# Sample run:
#   hydroflex run studies/cases/elliptic_hydrofoil_modes.yaml --out results/elliptic_hydrofoil_modes
case:
  name: elliptic_hydrofoil_modes
  analysis: modal
geometry:
  kind: foil
  foil:
    span: 0.5                 # m
    chord: 0.125              # m
    planform: rectangular
    thickness: 0.00625        # m (t/c = 0.05)
    camber_over_chord: 0.0
    twist_deg: 0.0
    section: {thickness: elliptic, meanline: none, trailing_edge: closed}
mesh:
  chordwise_panels: 40        # 20 solid elements chordwise
  spanwise_panels: 20
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 72.0e9      # Pa
  poisson_ratio: 0.3
  density: 2800.0             # kg/m^3
flow:
  density: 1000.0             # kg/m^3
fem:
  modes: 6
coupling:
  wet_modes: true
  root_wall: true
  consistent_basis: 30
