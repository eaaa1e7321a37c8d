# Test fixture: distributions_file names a CSV with a bad number (bad_distributions.csv line 5).
geometry:
  kind: propeller
  propeller:
    diameter: 0.3
    distributions_file: bad_distributions.csv
