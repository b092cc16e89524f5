# Spheres (packing.dimension 3): the paper's scaling laws tested in three dimensions, with the
# 2D default's contact law, size distribution and analysis.  Results go to results/3d/ and
# the report to results/3d/report/index.html, which compares with the 2D default's results/
# where they exist in the same project.  Sections this file leaves out (the 2D-only studies:
# chain, lattice, curved piston, structure, convergence) come from config/config.yaml and are
# not run in 3D.
model:
  alpha: 2.5
  prefactor_form: paper
packing:
  dimension: 3
  # a 11.9 x 11.9 x 35.8 box: wider than l* = 1 / Delta z (about 9 diameters at delta0 = 1e-4)
  n: 6000
  aspect: 3.0
  delta0: [0.0001, 0.0003, 0.001, 0.003, 0.01]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  tolerance: 1.0e-6
shock:
  up_ratios: [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
  strain_max: 0.05
  # c_M is half the chain's sound speed in 3D (0.65 of it in 2D), so the chain's estimate of
  # the deepest overlap, which sets dt, is low for strong fronts: dt_factor 0.05 failed the
  # energy check at u_P = 100 u_P* at delta0 = 1e-4 (N = 6000, seed 1), 0.025 passes
  dt_factor: 0.025
  frames: 200
  bin_width: 1.0
  stop_fraction: 0.8
  energy_tolerance: 1.0e-3
fronts:
  window: [0.3, 0.75]
  margin: 2.0
hugoniot:
  protocol: jump
  per_decade: 3
  strain_margin: 1.1
  heating:
    seeds: [1, 2]
    fractions: [0.15, 0.3, 0.45]
    crossings: 1.0
    dt_factor: 0.025
finite_size:
  # the cross-section 1.5 and 2 times as wide (13 500 and 24 000 spheres) at the smallest delta0
  delta0: [0.0001]
  width_factors: [1.0, 1.5, 2.0]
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
resources:
  threads: 1
