# Frequency avoidance of a DTMB 4119-based polymer blade (docs/theory.md 9-10).
# Purpose : the first wet mode of the start lies 2.9 % above the third blade-rate harmonic 3Z n = 9n
#           over the operating range (4.9 % at the design rpm), inside the 10 % margin. Minimise the
#           blade mass while every tracked wet mode (1-3, followed by MAC) stays in its window
#           between neighbouring excitation orders with a 10 % margin over 1030-1070 rpm, K_T within
#           1 % of the start and the KS von Mises stress at most 5 % above the start. Run with SLSQP
#           and again with Ipopt from the same start (compare_driver); the two must agree.
# Blade   : DTMB 4119 geometry (studies/data/dtmb4119), D = 0.3048 m, 3 blades, hub, 1050 rpm,
#           J = 0.833. How the coincidence was made: the material. An aluminium 4119 (E 75 GPa) has
#           its first wet mode at 40 shaft orders, far above any excitation; an isotropic polymer
#           blade (E = 3.4 GPa, nu = 0.38, rho_s = 1250 kg/m^3: the class of a glass-filled
#           polyamide model propeller) brings it to 165 Hz = 9.44 n, 4.9 % above 9n.
# Orders  : shaft orders 1, 2 (what one blade sees of the wake's lowest harmonics) and blade-rate
#           orders 1-4 (3n, 6n, 9n, 12n). Above 12n (1 + m) no order is listed: modes 2 and 3 only
#           have a lower bound. With every shaft order listed, windows exist only below ~4.5 n.
# Variables: thickness scale (all stations), root thickness scale (station r/R 0.2), pitch offset
#           (P/D at every station; it keeps K_T while the sections thicken).
# Model   : rigid-blade steady BEM loads (no deformed-blade iteration), mesher's wake panels, lumped
#           added mass (key blade, all blades in phase, frozen wake), prestress of the centrifugal +
#           mean hydrodynamic load, Coriolis neglected; wet frequencies at the design rpm define the
#           windows (the Campbell plot shows them over rpm). Gradients: central differences over 6
#           design points evaluated in parallel, semi-analytic wet-frequency sensitivities.
# Sample run (README main command; about 1 min on 2 cores):
#   hydroflex run studies/frequency_avoidance.yaml --out results/frequency_avoidance
#   (Ctrl-C stops cleanly; add --resume to continue from results/frequency_avoidance/evaluations.jsonl)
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
