# Pre-twisted cantilever plate: docs/validation.md case S5 (Young (2007), Fig. 7).
# Purpose : element comparison on a thin twisted plate: Hex8 (C3D8) locks and is far too stiff,
#           C3D8I, C3D20 and C3D20R agree; report lambda = omega A^2 sqrt(rho H / D) for modes 1-5
#           (change mesh.fe.element to hex20, hex8 or hex8i for the other elements).
# Data    : Young (2007) sect. 4.1 (docs/validation.md S5): span 15.24 cm, chord 5.08 cm, thickness 0.254 cm, linear
#           pre-twist 30 deg at the tip, rectangular section; 7075-T6 aluminium rho = 2795.7 kg/m^3,
#           E = 71.3 GPa, nu = 0.3.
# Mesh    : 10 x 10 elements: chordwise_panels 20 (NC/2 = 10 elements chordwise), spanwise_panels 10.
# Sample run:
#   hydroflex run studies/cases/twisted_plate.yaml --out results/twisted_plate
case:
  name: twisted_plate
  analysis: modal
geometry:
  kind: foil
  foil:
    span: 0.1524              # m
    chord: 0.0508             # m
    planform: rectangular
    thickness: 0.00254        # m
    camber_over_chord: 0.0
    twist_deg: 30.0
    section: {thickness: rectangular, meanline: none, trailing_edge: blunt}
mesh:
  chordwise_panels: 20
  spanwise_panels: 10
  chordwise_spacing: uniform  # a plate: no leading-edge clustering needed
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 71.3e9      # Pa
  poisson_ratio: 0.3
  density: 2795.7             # kg/m^3
