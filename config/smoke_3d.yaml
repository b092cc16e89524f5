# The smoke config for spheres (packing.dimension 3): the 3D chain of rules at toy size, for the tests.
model:
  alpha: 2.5
  prefactor_form: paper
packing:
  n: 300
  aspect: 6.0
  delta0:
  - 0.001
  - 0.004
  seeds:
  - 1
  - 2
  tolerance: 1.0e-05
  dimension: 3
shock:
  up_ratios:
  - 0.03
  - 1.0
  - 20.0
  strain_max: 0.2
  dt_factor: 0.05
  frames: 60
  bin_width: 1.0
  stop_fraction: 0.8
  energy_tolerance: 0.001
fronts:
  window:
  - 0.3
  - 0.75
  margin: 2.0
hugoniot:
  protocol: jump
  per_decade: 3
  strain_margin: 1.1
  heating:
    seeds:
    - 1
    - 2
    fractions:
    - 0.15
    - 0.3
    crossings: 1.0
    dt_factor: 0.05
structure:
  seeds:
  - 1
  paths:
    incremental:
    - 3
  margin: 5.0
convergence:
  seed: 1
  up_ratios:
  - 0.03
  - 1.0
  - 20.0
  dt_divisor: 2
  tolerance_divisor: 10
finite_size:
  delta0:
  - 0.004
  width_factors:
  - 1.0
  - 1.5
  seeds:
  - 2
  - 3
  up_ratios:
  - 0.03
  - 1.0
scaling:
  weak_max: 0.1
  strong_min: 10.0
  strain_max: 0.05
  coverage_replicas: 20
figures:
  delta0: 0.004
  seed: 1
  snapshot_up_ratio: 20.0
  animation_frames: 16
  profile_up_ratio: 1.0
chain:
  n: 200
  delta0: 0.001
  up_ratios:
  - 0.5
  - 5.0
  dampings:
  - 0.02
  - 0.3
  scan_dampings:
  - 0.01
  - 0.03
  - 0.1
  scan_up_ratio: 5.0
  margin: 20.0
  overshoot_threshold: 0.01
ordered:
  planes: 120
  rows: 6
  u_p: 0.002
  frames: 60
curved:
  n: 800
  aspect: 2.0
  delta0:
  - 0.002
  seed: 1
  tolerance: 1.0e-05
  up_ratio: 30.0
  control_up_ratio: 0.1
  amplitudes:
  - 1.0
  modes:
  - 1
  - 2
  slab_width: 3.0
  frames: 150
  isochrone_fronts:
  - 0.05
  - 0.15
  - 0.35
resources:
  threads: 1
