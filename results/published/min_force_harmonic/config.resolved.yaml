# hydroflex 0.1.0: resolved configuration of studies/min_force_harmonic.yaml
# Every key of the schema that applies to this case, with its default filled in
# (hydroflex schema lists them). Runnable as it stands: hydroflex run config.resolved.yaml
case:
  name: min_force_harmonic
  analysis: optimize
geometry:
  kind: propeller
  propeller:
    blades: 3
    diameter: 0.3048
    hub_ratio: 0.2
    tip_cut: 0.995
    interpolation: cubic
    thickness_reference: chord
    section:
      thickness: naca66_tmb
      meanline: naca_a08
      trailing_edge: closed
    distributions:
      r_over_R: [0.20, 0.30, 0.40, 0.50, 0.60, 0.70, 0.80, 0.90, 0.95, 1.00]
      chord_over_D: [0.3200, 0.3625, 0.4048, 0.4392, 0.4610, 0.4622, 0.4347, 0.3613, 0.2775, 0.0000]
      pitch_over_D: [1.105, 1.102, 1.098, 1.093, 1.088, 1.084, 1.081, 1.079, 1.077, 1.075]
      skew_deg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      rake_over_D: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      camber_over_c: [0.01429, 0.02318, 0.02303, 0.02182, 0.02072, 0.02003, 0.01967, 0.01817, 0.01631, 0.01175]
      thickness: [0.20550, 0.15530, 0.11800, 0.09016, 0.06960, 0.05418, 0.04206, 0.03321, 0.03228, 0.03160]
mesh:
  chordwise_panels: 40
  spanwise_panels: 20
  chordwise_spacing: cosine
  spanwise_spacing: half_cosine_tip
  root_cap: true
  wake:
    enabled: true
    revolutions: 3.0
    panel_angle_deg: 6.0
    pitch: geometric
    pitch_over_D: 1
  hub:
    enabled: true
    upstream_over_D: 0.3
    downstream_over_D: 0.3
    nose_over_D: 0.1
    circumferential_panels: 8
    upstream_panels: 8
    downstream_panels: 8
  fe:
    element: hex20r
    layers: 1
material:
  youngs_modulus: 75.0e9
  poisson_ratio: 0.33
  density: 2800.0
flow:
  rpm: 1050
  advance_ratios: [0.5, 0.6, 0.7, 0.833, 0.9, 1, 1.1]
  advance_ratio: 0.833
  wake_file: ../../../studies/cases/wakes/dtmb4119_3cycle.csv
  density: 1000.0
loads:
  face_pressure: 0
fem:
  modes: 4
  spin_softening: true
  stress_stiffening: true
campbell:
  rpm_max: 1200
  points: 7
  orders: 12
  margin: 0.1
bem:
  kutta: pressure
  friction_coefficient: 0.004
  kutta_tolerance: 0.001
  kutta_max_iterations: 20
  repanel_wake: true
coupling:
  wet_modes: false
  consistent_basis: 30
  root_wall: true
  elastic_wake: frozen
  damping: true
  damping_velocity: total
  deformed_iteration: true
  kt_tolerance: 1e-05
  relaxation: 1
  max_iterations: 30
  load_transfer: consistent
  time_domain: false
  hht_alpha: -0.05
  time_max_revolutions: 8
  time_periodic_tolerance: 0.001
unsteady:
  step_deg: 6.0
  min_revolutions: 2
  max_revolutions: 10
  periodic_tolerance: 1.0e-5
  harmonics: 12
  vtu_every: 10
optimize:
  driver: nlopt:LD_SLSQP
  objective: force_harmonic
  stress: von_mises
  ks_rho: 50
  max_evaluations: 40
  ftol_rel: 1e-06
  ipopt_tol: 1e-04
  xtol_rel: 1e-06
  constraint_tolerance: 1e-06
  gradient:
    scheme: central
    step: 0.001
    analytic_frequencies: true
    threads: 0
  kt:
    mode: equal
    tolerance: 0.01
    target: 0
  ks_stress:
    max_ratio: 1.3
  mass:
    max_ratio: 0
  force_harmonic:
    enabled: true
    order: 3
    component: K_Fx
    bearing: true
    max_ratio: 0
  frequencies:
    enabled: false
    modes: [1]
    margin: 0.1
    shaft_orders: [1, 2]
    blade_orders: [1, 2, 3, 4]
    rpm_min: 0
    rpm_max: 0
  variables:
    - {name: skew, quantity: skew, index: -1, mode: linear, lower: -10, upper: 40}
    - {name: rake, quantity: rake, index: -1, mode: linear, lower: -0.05, upper: 0.05}
    - {name: pitch, quantity: pitch, index: -1, mode: offset, lower: -0.05, upper: 0.05}
output:
  vtu: true
  cp_radii: [0.3, 0.7, 0.9]
