# The friction study at toy size, for the tests: the smoke config's packings (config/smoke.yaml
# is read first: snakemake --configfile config/smoke.yaml config/smoke_friction.yaml).
friction:
  coefficients: [0.3]
  protocols: [switched_on]
  poisson_ratio: 0.25
  delta0: [0.001, 0.004]
  seeds: [1, 2]
  up_ratios: [0.03, 0.06, 20.0]
  coasting:
    drive_fraction: 0.3
    pulse_floor: 0.1
    delta0: [0.004]
    seeds: [1, 2]
    up_ratios: [1.0]
