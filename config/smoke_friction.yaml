# The friction study at toy size, for the tests: the smoke config's packings (config/smoke.yaml
# is read first: snakemake --configfile config/smoke.yaml config/smoke_friction.yaml).
friction:
  coefficients: [0.3]
  protocols: [switched_on, made_with_friction]
  poisson_ratio: 0.25
  # the packings made with friction: forces and torques relaxed to 1e-5 of the mean contact
  # force, the mean overlap within 2 % of delta0 (a decompression with friction ends where its
  # sliding lets it, less precisely than the frictionless one's 0.5 %)
  packing:
    tolerance: 1.0e-5
    target_accuracy: 0.02
  # each case's quasi-static path with friction, strains over delta0
  path:
    strains: [0.0125, 0.05, 0.2]
  delta0: [0.001, 0.004]
  seeds: [1, 2]
  up_ratios: [0.03, 0.06, 20.0]
  coasting:
    drive_fraction: 0.3
    pulse_floor: 0.1
    delta0: [0.004]
    seeds: [1, 2]
    up_ratios: [1.0]
