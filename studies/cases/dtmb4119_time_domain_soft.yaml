# DTMB 4119 time-domain hydroelastic response: a very soft blade (E 0.83 GPa, chosen so that the first wet mode lies about 6 % above the 4th shaft harmonic at 1050 rpm: f ~ sqrt(E) from 706 Hz at 75 GPa) in the representative single-screw wake: the 4th harmonic of the tip displacement and of the force is amplified and the tip oscillates 4 times a revolution (docs/validation.md C4; the issue's 15 GPa puts the mode at 18 shaft orders, where this wake has no content).
# Method  : steady hydroelastic analysis (as dtmb4119_hydroelastic.yaml), then the unsteady rigid-blade
#           BEM in the wake (6 deg steps) gives F(t); (M + M^Lh) u'' + D^Lh u' + K_eff u = F(t) + F_c
#           by HHT-alpha from the periodic harmonic start (Young (2007) eqs. 45-47).
# Outputs : time_domain.csv/png (tip displacement, stress history, K_T rigid vs elastic),
#           time_domain_harmonics.csv, summary.json "time_domain".
# Sample run:
#   hydroflex run studies/cases/dtmb4119_time_domain_soft.yaml --out results/dtmb4119_time_domain_soft
case:
  name: dtmb4119_time_domain_soft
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
  chordwise_panels: 40
  spanwise_panels: 20
  spanwise_spacing: half_cosine_tip
  wake: {enabled: true, pitch: geometric, revolutions: 3.0, panel_angle_deg: 6.0}
  hub: {enabled: true}
  fe: {element: hex20r, layers: 1}
material:
  youngs_modulus: 0.83e9       # Pa
  poisson_ratio: 0.33
  density: 2800.0             # kg/m^3
flow:
  rpm: 1050
  advance_ratio: 0.833
  density: 1000.0
  wake_file: wakes/single_screw.csv
bem:
  kutta: pressure
  friction_coefficient: 0.004
fem:
  modes: 6
coupling:
  consistent_basis: 0
  time_domain: true
unsteady:
  step_deg: 6.0
  harmonics: 12
