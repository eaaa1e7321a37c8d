# Test fixture: a typo in a key ('bladess'); hydroflex must stop with exit code 2, name
# line 7 and suggest 'blades', and write nothing.
geometry:
  kind: propeller
  propeller:
    diameter: 0.3048
    bladess: 3
    distributions:
      r_over_R:     [0.2, 0.4, 0.6, 0.8, 1.0]
      chord_over_D: [0.30, 0.40, 0.45, 0.40, 0.20]
      pitch_over_D: [1.0, 1.0, 1.0, 1.0, 1.0]
      thickness:    [0.20, 0.12, 0.08, 0.05, 0.04]
