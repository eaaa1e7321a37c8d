# Test fixture: DTMB 4119 with its radial distributions read from the shipped CSV table
# (studies/data/dtmb4119/geometry_10stations.csv)
# (geometry.propeller.distributions_file, relative to this file) instead of inline lists.
# Loads to the same blade as studies/cases/dtmb4119.yaml (load_test.cpp checks it).
geometry:
  kind: propeller
  propeller:
    blades: 3
    diameter: 0.3048
    hub_ratio: 0.2
    tip_cut: 0.995
    distributions_file: ../../studies/data/dtmb4119/geometry_10stations.csv
mesh:
  chordwise_panels: 40
  spanwise_panels: 20
