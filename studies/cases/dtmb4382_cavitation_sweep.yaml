# DTMB 4382 (5 blades, 36 deg tip skew): K_T and K_Q against the cavitation number, the trend of
# the paper's Fig. 4 (docs/validation.md L5, "DTMB 4382").
# Purpose : steady sheet cavitation at J = 0.7 from sigma_n = 3 down to 0.8 with the detachment
#           search: partial back sheets that raise K_T a little (3.0-1.5), then supercavities closing
#           behind the TE (docs/theory.md 4.6) and the breakdown of thrust (1.2-0.8: K_T 0.302 wetted,
#           0.329 at 1.5, 0.228 at 1.0, 0.177 at 0.8). The other J of Fig. 4: set flow.advance_ratio
#           (0.889, the design point: K_T 0.206 wetted, 0.187 at 1.0, 0.139 at 0.8; 1.05: 0.124,
#           0.099 at 1.0, 0.068 at 0.8, sigma_n 1.5 not converged; docs/validation.md L5). The strips
#           above r/R ~ 0.9 have nearly parallel grid lines on this skewed blade and stay wetted
#           (docs/theory.md 4.3).
# Data    : studies/data/dtmb4382/geometry.csv (Boswell 1971 series, one secondary source; the
#           table's rake column X_R/R is zero); NACA 66 (TMB modified) thickness, NACA a = 0.8 mean
#           line (series particulars); D = 0.3048 m (model); the digitised open-water curve beside it
#           (open_water_digitized.csv) for an open_water run of the same blade.
# Mesh    : 40 x 20 with hub, half-cosine towards the tip, geometric-pitch wake re-panelled.
# Sample run:
#   hydroflex run studies/cases/dtmb4382_cavitation_sweep.yaml --out results/dtmb4382_cavitation_sweep
case:
  name: dtmb4382_cavitation_sweep
  analysis: cavitation
geometry:
  kind: propeller
  propeller:
    blades: 5
    diameter: 0.3048          # m
    hub_ratio: 0.2
    tip_cut: 0.995
    interpolation: cubic
    thickness_reference: chord
    section: {thickness: naca66_tmb, meanline: naca_a08, trailing_edge: closed}
    distributions:
      r_over_R:      [0.20,   0.25,   0.30,   0.40,   0.50,   0.60,   0.70,   0.80,   0.90,   0.95,   1.00]
      chord_over_D:  [0.1740, 0.2020, 0.2290, 0.2750, 0.3120, 0.3370, 0.3470, 0.3340, 0.2800, 0.2100, 0.0100]
      pitch_over_D:  [1.4550, 1.4440, 1.4330, 1.4120, 1.3610, 1.2850, 1.2000, 1.1120, 1.0270, 0.9850, 0.9420]
      skew_deg:      [0.0,    2.328,  4.655,  9.363,  13.948, 18.378, 22.747, 27.145, 31.575, 33.788, 36.0]
      rake_over_D:   [0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0,    0.0]
      camber_over_c: [0.0430, 0.0395, 0.0370, 0.0344, 0.0305, 0.0247, 0.0199, 0.0161, 0.0134, 0.0140, 0.0134]
      thickness:     [0.2494, 0.1960, 0.1562, 0.1068, 0.0768, 0.0566, 0.0421, 0.0314, 0.0239, 0.0229, 0.0160]  # t0/c
mesh:
  chordwise_panels: 40
  spanwise_panels: 20
  spanwise_spacing: half_cosine_tip
  wake: {enabled: true, pitch: geometric, revolutions: 3.0, panel_angle_deg: 6.0}
  hub: {enabled: true}
flow:
  advance_ratio: 0.7          # the design point is 0.889 (K_T 0.208, 10 K_Q 0.445 measured)
  density: 1000.0
cavitation:
  sigma_values: [3.0, 2.0, 1.5, 1.2, 1.0, 0.8]
  back: true
  face: false
  length_method: newton
  detachment: search
  supercavitation: true
bem:
  kutta: pressure
  friction_coefficient: 0.004
  repanel_wake: true
output:
  cp_radii: [0.7, 0.9]
