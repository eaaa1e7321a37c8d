# hydroflex 0.1.0: optimised design of case studies/min_stress.yaml ({"objective":"ks_stress","objective_ratio":0.8329657074883976,"x":[1.0887228855931925,1.1100528847717257,0.96930163196512,0.05,-0.08630302226350886,0.0032555371600306985,6.521609749054579]})
# Runnable: hydroflex run best_design.yaml (analysis hydroelastic); set case.analysis: optimize to optimise further.
case:
  name: min_stress_optimised
  analysis: hydroelastic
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
      chord_over_D: [0.32, 0.3625, 0.4048, 0.4392, 0.461, 0.4622, 0.4347, 0.3613, 0.2775, 0]
      pitch_over_D: [1.1602000000000001, 1.1464121222170613, 1.1316242444341227, 1.1158363666511844, 1.1000484888682456, 1.085260611085307, 1.0714727333023684, 1.05868485551943, 1.0512909166279605, 1.0438969777364913]
      skew_deg: [0, 0.8152012186318222, 1.630402437263645, 2.4456036558954666, 3.260804874527289, 4.076006093159111, 4.891207311790935, 5.706408530422756, 6.114009139738667, 6.52160974905458]
      rake_over_D: [0, 0.0004069421450038372, 0.0008138842900076747, 0.0012208264350115118, 0.001627768580015349, 0.002034710725019186, 0.002441652870023024, 0.002848595015026861, 0.0030520660875287798, 0.003255537160030699]
      camber_over_c: [0.01429, 0.02318, 0.02303, 0.02182, 0.02072, 0.02003, 0.01967, 0.01817, 0.01631, 0.01175]
      thickness: [0.2047389217427693, 0.17649235521758228, 0.1208040623918129, 0.09230659441203837, 0.07125336296575598, 0.05547313239736382, 0.04305637849189063, 0.03400310124933641, 0.03304349263369094, 0.032355288474995705]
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
  youngs_modulus: 3.4e+09
  poisson_ratio: 0.38
  density: 1250.0
flow:
  rpm: 1050
  advance_ratios: [0.5, 0.6, 0.7, 0.833, 0.9, 1, 1.1]
  advance_ratio: 0.833
  density: 1000.0
loads:
  face_pressure: 0
fem:
  modes: 6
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
  step_deg: 6
  min_revolutions: 2
  max_revolutions: 10
  periodic_tolerance: 1e-05
  harmonics: 12
  vtu_every: 10
optimize:
  driver: nlopt:LD_SLSQP
  objective: ks_stress
  stress: von_mises
  ks_rho: 50
  max_evaluations: 60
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
    max_ratio: 0
  mass:
    max_ratio: 1.0
  force_harmonic:
    enabled: false
    order: 3
    component: K_Fx
    bearing: true
    max_ratio: 0
  frequencies:
    enabled: true
    modes: [1, 2, 3]
    margin: 0.10
    shaft_orders: [1, 2]
    blade_orders: [1, 2, 3, 4]
    rpm_min: 1030
    rpm_max: 1070
  variables:
    - {name: thickness_root, quantity: thickness, index: 0, mode: scale, lower: 0.8, upper: 1.5}
    - {name: thickness_r03, quantity: thickness, index: 1, mode: scale, lower: 0.8, upper: 1.5}
    - {name: thickness, quantity: thickness, index: -1, mode: scale, lower: 0.8, upper: 1.2}
    - {name: pitch, quantity: pitch, index: -1, mode: offset, lower: -0.05, upper: 0.05}
    - {name: pitch_twist, quantity: pitch, index: -1, mode: linear, lower: -0.1, upper: 0.1}
    - {name: rake, quantity: rake, index: -1, mode: linear, lower: -0.05, upper: 0.05}
    - {name: skew, quantity: skew, index: -1, mode: linear, lower: -15, upper: 15}
output:
  vtu: true
  cp_radii: [0.3, 0.7, 0.9]
