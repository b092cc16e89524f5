# The friction study (issue 36): Coulomb friction mu = 0.1, 0.3 and 1 between grains, switched
# on for the default's own frictionless packings (the default's box, 4400 disks) and in packings
# made with it, against mu = 0 on the default's packings at the same u_P.  Three delta0 over two
# decades, the default's 8 seeds, u_P ratios from two weak ones (at most scaling.weak_max) to
# four strong ones (at least scaling.strong_min: the strong slope and K ~ U need two or more per
# packing within scaling.strain_max).  Each protocol's and mu's runs get the default's scaling
# analysis (results/friction/<protocol>/mu_*/scaling.nc).  Read after config/config.yaml:
# snakemake --cores 2 --configfile config/friction.yaml
friction:
  coefficients: [0.1, 0.3, 1.0]
  # switched_on: the default's packings, friction on in the runs; made_with_friction: packings
  # decompressed with friction on, one series per mu and seed through the three delta0
  protocols: [switched_on, made_with_friction]
  # glass: nu = 0.2 to 0.25; Mindlin's k_t / k_n = 2 (1 - nu) / (2 - nu) = 6/7 at 0.25
  poisson_ratio: 0.25
  # the packings made with friction: forces and torques relaxed to 1e-5 of the mean contact
  # force, the mean overlap within 2 % of delta0 (a decompression with friction ends where its
  # sliding lets it, less precisely than the frictionless one's 0.5 %)
  packing:
    tolerance: 1.0e-5
    target_accuracy: 0.02
  # each case's quasi-static path with friction (jump protocol): strains over delta0 from below the
  # weakest fronts' (0.024 delta0 at u_P ratio 0.01) to above those at ratio 0.3 (0.8 delta0)
  path:
    strains: [0.0125, 0.05, 0.2, 0.8, 3.2]
  delta0: [0.00001, 0.0001, 0.001]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  up_ratios: [0.01, 0.03, 0.3, 3.0, 30.0, 100.0, 300.0, 1000.0]
  # fronts after the piston stops: it drives until the front is expected at 0.3 of the box, then
  # stands still; the front is followed until its height falls below 0.1 u_P or it passes
  # shock.stop_fraction.  A weak, a crossover and a strong front at the middle delta0.
  coasting:
    drive_fraction: 0.3
    pulse_floor: 0.1
    delta0: [0.0001]
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    up_ratios: [0.03, 3.0, 300.0]
