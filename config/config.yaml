# The default reproduction: 5 delta0 over 2 decades down to 1e-5, 8 seeds (enough for t
# intervals whose coverage was measured, tests/test_scaling.py), u_P ratios over up to 6 decades
# (each delta0 runs those inside Hertz's range, shock.strain_max), boxes 40 diameters wide: the
# finite-size study found 10 too narrow at 1e-4 and 1e-3, and at 1e-5 Delta z of the 20-wide
# box 18 % below that of W = 40 and 80 (W / l* = 0.18), where 40 and 80 agree.
model:
  alpha: 2.5
  prefactor_form: paper
packing:
  n: 4400
  aspect: 2.5
  delta0: [0.00001, 0.00003, 0.0001, 0.0003, 0.001]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  tolerance: 1.0e-6
shock:
  # 13 ratios at 1e-5, 12 at 3e-5, 10 at 1e-4, 9 at 3e-4, 8 at 1e-3 (model strain <= 0.05)
  up_ratios: [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0]
  strain_max: 0.05
  dt_factor: 0.05
  frames: 200
  bin_width: 1.0
  stop_fraction: 0.8
  energy_tolerance: 1.0e-3
fronts:
  window: [0.3, 0.75]
  margin: 2.0
hugoniot:
  # each state made from the initial packing in one step (results/structure.nc compares it
  # with the incremental path at 3, 6 and 12 strains per decade)
  protocol: jump
  per_decade: 3
  strain_margin: 1.1
  # the relaxed states of two packings per delta0, heated at fixed strain (their thermal
  # stress closes the shock Hugoniot) to heats that span the fronts' (0.2 to 0.36 of
  # 1/2 m u_P^2): about 3 minutes of the default's job time
  heating:
    seeds: [1, 2]
    fractions: [0.15, 0.3, 0.45]
    crossings: 1.0
    dt_factor: 0.05
structure:
  # seed 5: at 1e-5 its incremental path rearranged and predicted sub-sonic fronts.  Every
  # packing's strong runs are quenched.  About 5 minutes of the default's wall time.
  seeds: [5]
  paths:
    incremental: [3, 6, 12]
  margin: 5.0
convergence:
  seed: 1
  up_ratios: [0.01, 1.0, 30.0]
  dt_divisor: 2
  tolerance_divisor: 10
finite_size:
  # The default's box (W ~ 41, L ~ 102) at half, once and twice its width; factor 1 is the
  # default's own packings.  Only the smallest delta0: l* = 1/Delta z is largest there, so a box
  # wide enough at 1e-5 is wide enough at every larger delta0.  To fit the quasi-static paths
  # into 30 minutes, 1e-4, W = 10 (W / l* = 0.05) and a fourth seed were dropped: earlier runs
  # found W = 20 free at 1e-4 and Delta z a third low at W / l* = 0.27.
  delta0: [0.00001]
  width_factors: [0.5, 1.0, 2.0]
  seeds: [1, 2, 3]
  up_ratios: [0.03, 0.3, 1.0, 3.0, 30.0]
scaling:
  weak_max: 0.1
  strong_min: 10.0
  strain_max: 0.05
  coverage_replicas: 200
figures:
  delta0: 0.001
  seed: 1
  snapshot_up_ratio: 30.0
  animation_frames: 16
  profile_up_ratio: 1.0
chain:
  n: 800
  delta0: 0.001
  up_ratios: [0.5, 2.0, 5.0]
  dampings: [0.02, 0.3]
  scan_dampings: [0.005, 0.01, 0.015, 0.02, 0.03, 0.04, 0.05, 0.07, 0.1]
  scan_up_ratio: 5.0
  margin: 30.0
  overshoot_threshold: 0.01
ordered:
  planes: 300
  rows: 10
  u_p: 0.002
  frames: 150
curved:
  n: 3000
  aspect: 2.0
  delta0: [0.001, 0.003]
  seed: 1
  tolerance: 1.0e-6
  up_ratio: 30.0
  control_up_ratio: 0.1
  amplitudes: [0.5, 1.0]
  modes: [1, 2]
  slab_width: 4.0
  frames: 300
  isochrone_fronts: [0.05, 0.15, 0.35]
resources:
  threads: 1
