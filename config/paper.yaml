# Paper scale and closer to jamming, meant for a cluster: 7 delta0 over 3 decades down to 1e-6,
# 8 seeds, 54 000 grains in boxes 160 x 320 diameters.  The finite-size study of the default
# found boxes free of finite-size effects from W = 20 at 1e-4 (W / l* = 0.45, l* = 1 / Delta z);
# at 1e-6 l* is about 320 diameters, so W = 160 keeps W / l* near 0.5.  The study here goes to
# W = 320 at 1e-6 to check that (width factors 1/8 to 2 of the 160 x 320 box).
model:
  alpha: 2.5
  prefactor_form: paper
packing:
  n: 54000
  aspect: 2.0
  delta0: [0.000001, 0.000003, 0.00001, 0.00003, 0.0001, 0.0003, 0.001]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  tolerance: 1.0e-6
shock:
  # 15 ratios at 1e-6 down to 8 at 1e-3 (model strain <= 0.05)
  up_ratios: [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0,
              30000.0, 100000.0]
  strain_max: 0.05
  dt_factor: 0.05
  frames: 300
  bin_width: 1.0
  stop_fraction: 0.8
  energy_tolerance: 1.0e-3
fronts:
  window: [0.3, 0.75]
  margin: 2.0
hugoniot:
  per_decade: 3
  strain_margin: 1.1
convergence:
  seed: 1
  up_ratios: [0.01, 1.0, 30.0]
  dt_divisor: 2
  tolerance_divisor: 10
finite_size:
  delta0: [0.000001, 0.00001, 0.0001]
  width_factors: [0.125, 0.25, 0.5, 1.0, 2.0]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  up_ratios: [0.01, 0.03, 0.3, 1.0, 3.0, 30.0]
scaling:
  weak_max: 0.1
  strong_min: 10.0
  strain_max: 0.05
  coverage_replicas: 400
figures:
  delta0: 0.0001
  seed: 1
  snapshot_up_ratio: 100.0
  animation_frames: 16
  profile_up_ratio: 1.0
chain:
  n: 800
  delta0: 0.001
  up_ratios: [0.5, 1.0, 2.0, 5.0, 10.0]
  dampings: [0.02, 0.3]
  scan_dampings: [0.005, 0.01, 0.015, 0.02, 0.03, 0.04, 0.05, 0.07, 0.1]
  scan_up_ratio: 5.0
  margin: 30.0
  overshoot_threshold: 0.01
ordered:
  planes: 600
  rows: 20
  u_p: 0.002
  frames: 200
curved:
  n: 10000
  aspect: 2.0
  delta0: [0.0003, 0.001, 0.003]
  seed: 1
  tolerance: 1.0e-6
  up_ratio: 30.0
  control_up_ratio: 0.1
  amplitudes: [0.5, 1.0, 2.0]
  modes: [1, 2, 4]
  slab_width: 4.0
  frames: 400
  isochrone_fronts: [0.05, 0.15, 0.35]
resources:
  threads: 4
