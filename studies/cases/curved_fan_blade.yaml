# Cylindrically curved cantilever plate ("fan blade"): docs/validation.md case S4, Olson & Lindberg (1968).
# Purpose : dry modes of a curved plate clamped along one curved edge, against the measured
#           frequencies 86.6, 135.5, 258.9, 350.6, 395.2, 531.1, 743.2 Hz (each within 5 %, in the
#           measured order).
# Data    : studies/data/plate_vibration/olson_lindberg_1968_curved_fan_blade.yaml (from Elmer's
#           Shell_Eigenanalysis_Cylinder test): radius of curvature R = 0.6096 m, curved-side arc
#           length 0.3048 m (opening angle 0.5 rad), straight generators 0.3048 m long, thickness
#           0.003048 m; steel E = 206.84 GPa, nu = 0.3, rho = 7747.73 kg/m^3.
# Geometry: the straight generators run along the span (y), the clamped root section (y = 0) is the
#           curved edge. Each section is the circular arc of radius R:
#             chord  = 2 R sin(0.25)              = 2 * 0.6096 * 0.247404 = 0.301635 m
#             camber = R (1 - cos 0.25) / chord   = 0.6096 * 0.0310876 / 0.301635 = 0.062828
#           (the circular_arc mean line is the exact arc through LE, TE and the mid-chord height, so
#           this reproduces R = 0.6096 m).
# Sample run:
#   hydroflex run studies/cases/curved_fan_blade.yaml --out results/curved_fan_blade
case:
  name: curved_fan_blade
  analysis: modal
geometry:
  kind: foil
  foil:
    span: 0.3048              # m, straight generators
    chord: 0.301635           # m, 2 R sin(0.25)
    planform: rectangular
    thickness: 0.003048       # m
    camber_over_chord: 0.062828  # R (1 - cos 0.25) / chord
    twist_deg: 0.0
    section: {thickness: rectangular, meanline: circular_arc, trailing_edge: blunt}
mesh:
  chordwise_panels: 20
  spanwise_panels: 10
  chordwise_spacing: uniform
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 206.84e9    # Pa
  poisson_ratio: 0.3
  density: 7747.73            # kg/m^3
