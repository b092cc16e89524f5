# The alpha study (issue 25): the scaling theory at contact exponents alpha = 2 (linear, the
# control: no sonic vacuum in the model), 2.5 (Hertz), 3 and 3.5, each judged against the claims
# the paper's own arguments give at that alpha (jamshock.model.claims).  Run with
#     snakemake --cores all --configfile config/alpha.yaml
# Each alpha's packings, runs, quasi-static paths and scaling go to results/alpha_<alpha>/, the
# report across alpha to results/alpha/index.html.  Sections not given here (the studies that
# are Hertz's alone: chain, lattice, curved piston, finite size, convergence) come from
# config/config.yaml and are not run.
#
# Boxes 20 diameters wide (N = 1100, L/W = 2.5): at delta0 >= 1e-4 the finite-size study found
# only W = 10 too narrow (Delta z ~ delta0^(1/2) whatever alpha is, so l* = 1/Delta z <= 30 here,
# W / l* >= 0.7).  delta0 over 2 decades (3 values, to fit 90 minutes on 2 cores), 8 seeds; each
# delta0 and alpha runs the u_P ratios whose model strain at that alpha is at most
# shock.strain_max (Hertz's small-strain range).
model:
  alpha: [2.0, 2.5, 3.0, 3.5]
  prefactor_form: paper
packing:
  n: 1100
  aspect: 2.5
  delta0: [0.0001, 0.001, 0.01]
  seeds: [1, 2, 3, 4, 5, 6, 7, 8]
  tolerance: 1.0e-6
shock:
  up_ratios: [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
  strain_max: 0.05
  # 0.05 (the default's) stopped the strongest run at alpha = 3, delta0 = 3e-4 (ratio 300) on its
  # energy budget in the start-up (error 1.15e-3 against energy_tolerance 1e-3): a smaller step
  dt_factor: 0.03
  frames: 200
  bin_width: 1.0
  stop_fraction: 0.8
  energy_tolerance: 1.0e-3
fronts:
  window: [0.3, 0.75]
  margin: 2.0
hugoniot:
  per_decade: 3
  strain_margin: 1.1
scaling:
  weak_max: 0.1
  strong_min: 10.0
  strain_max: 0.05
  coverage_replicas: 100
resources:
  threads: 1
