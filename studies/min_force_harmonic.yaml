# Minimum blade-rate bearing thrust in the 3-cycle wake.
# Purpose : minimise the first blade-rate harmonic (order 3 = Z) of the bearing thrust coefficient
#           K_Fx of the unsteady BEM of the rigid DTMB 4119 in the representative 3-cycle wake
#           (cases/wakes/dtmb4119_3cycle.csv; not measured, see its header), at steady K_T equal to
#           the start's and a KS von Mises stress at most 30 % above the start's. Skew is the
#           classical remedy: the sections of a skewed blade meet the wake peaks at different
#           times, so their blade-rate forces partly cancel.
# Variables: linear skew (deg at the tip, skewed back positive), linear rake (x_m/D at the tip) and a
#           pitch offset (P/D) that holds K_T.
# Blade   : aluminium DTMB 4119 (E 75 GPa, nu 0.33, rho_s 2800 kg/m^3), 1050 rpm, J = 0.833, 40 x 20
#           panels with hub; unsteady steps of 6 deg (wake panels of one step), periodic to 1e-5.
#           The wet modes (40 shaft orders up) are reported, not constrained (frequencies disabled).
# Model   : unsteady key-blade BEM in the wake for the harmonic, steady BEM for K_T, both on the
#           rigid blade; stress under the steady centrifugal + hydrodynamic load.
# Sample run:
#   hydroflex run studies/min_force_harmonic.yaml --out results/min_force_harmonic
case:
  name: min_force_harmonic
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
  youngs_modulus: 75.0e9
  poisson_ratio: 0.33
  density: 2800.0
flow:
  rpm: 1050
  advance_ratio: 0.833
  density: 1000.0
  wake_file: cases/wakes/dtmb4119_3cycle.csv
unsteady:
  step_deg: 6.0
  min_revolutions: 2
  max_revolutions: 10
  periodic_tolerance: 1.0e-5
fem:
  modes: 4
optimize:
  driver: nlopt:LD_SLSQP
  objective: force_harmonic
  max_evaluations: 40
  kt: {mode: equal}
  ks_stress: {max_ratio: 1.3}
  force_harmonic: {enabled: true, order: 3, component: K_Fx, bearing: true}
  variables:
    - {name: skew, quantity: skew, mode: linear, lower: -10, upper: 40}
    - {name: rake, quantity: rake, mode: linear, lower: -0.05, upper: 0.05}
    - {name: pitch, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}
