$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the jamshock workflow (reduced units, see docs/workflow.md).
type: object
additionalProperties: false
required: [model, packing, shock, fronts, hugoniot, convergence, finite_size, scaling, figures, chain, ordered, curved, resources]
properties:
  model:
    description: The contact law, Eq. 1 of the paper.
    type: object
    additionalProperties: false
    required: [alpha, prefactor_form]
    properties:
      alpha:
        description: >-
          Contact exponent alpha of V = eps/alpha delta^alpha (Hertz 2.5), each in [2, 4]. A
          number runs the reproduction in results/; a list runs the alpha study, each alpha in
          results/alpha_<alpha>/ and the report across them in results/alpha/.
        anyOf:
          - type: number
            minimum: 2
            maximum: 4
          - type: array
            minItems: 1
            uniqueItems: true
            items:
              type: number
              minimum: 2
              maximum: 4
      prefactor_form:
        description: Stiffness prefactor eps_ij, "paper" (4/3 R_iR_j/(R_i+R_j)) or "textbook" (its square root).
        type: string
        enum: [paper, textbook]
  packing:
    description: Jammed packings, one per (delta0, seed).
    type: object
    additionalProperties: false
    required: [n, aspect, delta0, seeds, tolerance]
    properties:
      dimension:
        description: 2 for disks in a W x L box (the paper's), 3 for spheres in a W x W x L box.
        type: integer
        enum: [2, 3]
        default: 2
      n:
        description: Number of grains per packing.
        type: integer
        minimum: 2
      aspect:
        description: Box length over width L/W (L along the piston's motion; 3D boxes have a square W x W cross-section).
        type: number
        exclusiveMinimum: 0
      delta0:
        description: Target mean contact overlaps delta0 (diameters), each in (0, 0.2).
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          exclusiveMinimum: 0
          exclusiveMaximum: 0.2
      seeds:
        description: Random seeds, one packing per seed and delta0.
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: integer
          minimum: 0
      tolerance:
        description: Residual force (max over non-rattlers) relative to the mean contact force.
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
  shock:
    description: Piston runs, one job per (delta0, seed) running that delta0's u_P ratios.
    type: object
    additionalProperties: false
    required: [up_ratios, strain_max, dt_factor, frames, bin_width, stop_fraction, energy_tolerance]
    properties:
      up_ratios:
        description: Piston speeds as ratios to u_P*_est = 2.25 c_M delta0 / (2R - delta0), each > 0.
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          exclusiveMinimum: 0
      strain_max:
        description: >-
          A delta0 runs the ratios of up_ratios whose model strain u_P / v_S = (x - 1) delta0 / (2R - delta0) (Eqs. 2
          and 5) is at most this; scaling.strain_max, on the measured strain, is what the fits keep.
        type: number
        exclusiveMinimum: 0
      dt_factor:
        description: Time step f in dt = f sqrt(m_min / k_max).
        type: number
        exclusiveMinimum: 0
        maximum: 0.2
      frames:
        description: Frames of y-averaged fields recorded per run.
        type: integer
        minimum: 10
      bin_width:
        description: Width of the bins along x (diameters).
        type: number
        exclusiveMinimum: 0
      stop_fraction:
        description: The run stops when the front passes this fraction of the box length.
        type: number
        exclusiveMinimum: 0
        maximum: 1
      energy_tolerance:
        description: Largest allowed relative energy-budget error before a run is stopped.
        type: number
        exclusiveMinimum: 0
  fronts:
    description: Front measurements from the profiles.
    type: object
    additionalProperties: false
    required: [window, margin]
    properties:
      window:
        description: Steady window as fractions of the box length [start, end] the front lies in.
        type: array
        minItems: 2
        maxItems: 2
        items:
          type: number
          minimum: 0
          maximum: 1
      margin:
        description: Front widths (of the fitted front shape) kept between the averaged material and the front's centre when averaging behind it.
        type: number
        minimum: 0
  hugoniot:
    description: >-
      Each packing's quasi-static uniaxial path (results/hugoniot.nc) and the shock speeds it predicts through the
      Rayleigh line, with no parameter fitted to any shock.
    type: object
    additionalProperties: false
    required: [per_decade, strain_margin]
    properties:
      protocol:
        description: >-
          How each state of the path is made: "jump" applies its strain to the initial packing in one affine step and
          relaxes that (a front's material, too, goes from rest to its strain at once, though hot); "incremental" compresses the last relaxed state to the next strain and relaxes
          it, so that each state carries the history of the steps before it. The default is jump, from the structure
          study of the default run (results/structure.nc): the two predict the runs alike, and only the incremental path
          rearranged on the way, so that its predictions moved with its step.
        enum: [jump, incremental]
        default: jump
      per_decade:
        description: >-
          Strains per decade of the path (the points 10^(k / per_decade)), from 0.1 delta0 up past the largest strain
          of that delta0's runs.
        type: integer
        minimum: 1
        maximum: 24
      strain_margin:
        description: >-
          The path reaches at least this times the model strain u_P / v_S of the delta0's strongest run (measured
          strains came out up to 8 % above the model's in the default run).
        type: number
        minimum: 1
        maximum: 3
      heating:
        description: >-
          Relaxed states of the path heated at fixed strain between the walls (NVE, no damping): the thermal stress
          Gamma heat / area that closes the shock Hugoniot (results/hugoniot.nc, the prediction "shock").
        type: object
        additionalProperties: false
        default: {}
        properties:
          seeds:
            description: >-
              The packings (by seed, at every delta0) whose states are heated; the shock Hugoniot of every packing
              of a delta0 uses their mean Gamma. Each must be one of packing.seeds.
            type: array
            items: {type: integer}
            minItems: 1
            default: [1, 2]
          fractions:
            description: >-
              Heat per grain as fractions of (1/2) m u_P^2, u_P that of the path's own Rayleigh line at the strain
              (the fronts leave 0.1-0.3 of it as fluctuation energy).
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 1}
            minItems: 1
            default: [0.15, 0.3]
          crossings:
            description: >-
              How long each heated state runs, in crossings of the box at the larger of c_M and the path's front
              speed there; the second half is averaged.
            type: number
            exclusiveMinimum: 0
            maximum: 20
            default: 1.0
          dt_factor:
            description: Time step of the heated runs, as shock.dt_factor, at twice the state's largest overlap.
            type: number
            exclusiveMinimum: 0
            maximum: 0.2
            default: 0.05
  structure:
    description: >-
      The structure a front leaves (results/structure.nc): more quasi-static paths of a few packings per delta0, and the
      shocked material of every strong run quenched behind its front.
    type: object
    additionalProperties: false
    default: {}
    properties:
      seeds:
        description: The packings (by seed, at every delta0) that get the study's paths. Each must be one of packing.seeds.
        type: array
        items: {type: integer}
        minItems: 1
        default: [1]
      paths:
        description: >-
          The study's paths: strains per decade for each protocol (as hugoniot.protocol). The default's own path
          (hugoniot.protocol at hugoniot.per_decade) joins them without being run again.
        type: object
        additionalProperties: false
        minProperties: 1
        properties:
          jump: {type: array, items: {type: integer, minimum: 1, maximum: 24}, uniqueItems: true}
          incremental: {type: array, items: {type: integer, minimum: 1, maximum: 24}, uniqueItems: true}
        default: {incremental: [3]}
      margin:
        description: >-
          The quenched shocked material ends this far (diameters) behind the front; the grains beyond are held in place.
        type: number
        minimum: 1
        maximum: 30
        default: 5.0
  convergence:
    description: Repeats of a few runs with a shorter time step and a tighter packing (results/convergence.nc).
    type: object
    additionalProperties: false
    required: [seed, up_ratios, dt_divisor, tolerance_divisor]
    properties:
      seed:
        description: Packing seed of the repeated runs (one of packing.seeds); the smallest and largest packing.delta0 are used.
        type: integer
      up_ratios:
        description: u_P ratios of the repeated runs (values of shock.up_ratios).
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
      dt_divisor:
        description: The repeated runs' time step is the workflow's divided by this.
        type: number
        exclusiveMinimum: 1
      tolerance_divisor:
        description: The repeated runs' packings are relaxed to the packing tolerance divided by this.
        type: number
        exclusiveMinimum: 1
  finite_size:
    description: The default's box at other widths, at its length (results/finite_size.nc).
    type: object
    additionalProperties: false
    required: [delta0, width_factors, seeds, up_ratios]
    properties:
      delta0:
        description: Target mean overlaps of the study's packings.
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.2}
      width_factors:
        description: Box widths as multiples of the default box's (packing.n grains at packing.aspect), at its length, so a box holds factor x packing.n grains; at least two, the largest the reference the others are compared with. Factor 1 is the default's own box; where delta0 and seed are the default's, the study runs on the default's own packings, and its runs there equal the default's to the bit.
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      seeds:
        description: Packing seeds of each (delta0, width); at least two, for standard errors.
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: integer, minimum: 0}
      up_ratios:
        description: u_P over u_P*_est of each case's runs; values at most scaling.weak_max give v_S(0), and the crossover fit uses those within scaling.strain_max.
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
  friction:
    description: >-
      Coulomb friction between grains (results/friction/): packings driven with friction, each run set against the run
      at mu = 0 of the same delta0, seed and u_P. With this section the workflow runs the friction study alone.
    type: object
    additionalProperties: false
    required: [coefficients, protocols, poisson_ratio, packing, path, delta0, seeds, up_ratios]
    properties:
      coefficients:
        description: Coulomb's mu between grains, each >= 0; mu = 0 (the default's engine, the reference) is always run.
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
      protocols:
        description: >-
          How a frictional packing is made. switched_on: the default's frictionless packing, friction switched on for the
          runs. made_with_friction: decompressed toward jamming with friction at mu on, from the default's dense start of
          the same seed (results/friction/made_with_friction/packings/).
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [switched_on, made_with_friction]}
      packing:
        description: >-
          The packings made with friction (protocol made_with_friction). Each stored packing must reach tolerance on the
          forces and the torques, or its job stops and says so.
        type: object
        additionalProperties: false
        required: [tolerance, target_accuracy]
        properties:
          tolerance:
            description: Largest max |F_i| and max |tau_i| / R_i of non-rattlers over the mean contact force.
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 0.01
          target_accuracy:
            description: Largest relative distance of the packing's mean overlap from its target delta0.
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 0.2
      path:
        description: >-
          Each case's quasi-static path with friction at mu, the relaxed Hugoniot its weak fronts are set against: each
          strain applied to the packing in one affine step (the jump protocol) that also loads its contacts' springs, then
          relaxed with friction to friction.packing.tolerance.
        type: object
        additionalProperties: false
        required: [strains]
        properties:
          strains:
            description: The path's strains over the case's delta0, increasing.
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0, maximum: 20}
      poisson_ratio:
        description: The grains' Poisson ratio nu; Mindlin's k_t / k_n = 2 (1 - nu) / (2 - nu).
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 0.5
      delta0:
        description: >-
          Target mean overlaps of the study's packings, each one of packing.delta0; at least two, since each case set's
          scaling analysis fits across delta0.
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      seeds:
        description: Packing seeds, each one of packing.seeds; at least two, for standard errors.
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: integer, minimum: 0}
      up_ratios:
        description: >-
          u_P over u_P*_est of each case's runs, ascending; those at most scaling.weak_max are the weak regime. At each
          delta0 only those within shock.strain_max are run, as in the default.
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      coasting:
        description: >-
          Fronts after the piston stops (results/friction/coasting.nc), at mu = 0 and each coefficient: the piston drives
          at u_P until the front is expected at drive_fraction of the box, then stands still, and the front is followed as
          a pulse until its height falls below pulse_floor u_P or it passes shock.stop_fraction. Without this section none
          is run.
        type: object
        additionalProperties: false
        required: [drive_fraction, pulse_floor, delta0, seeds, up_ratios]
        properties:
          drive_fraction:
            description: Fraction of the box length the front is expected to have reached when the piston stops (below shock.stop_fraction).
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
          pulse_floor:
            description: The pulse counts as dead once no bin's mean u_x exceeds pulse_floor u_P; the run ends there.
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
          delta0:
            description: Target mean overlaps of the coasting runs' packings, each one of packing.delta0.
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          seeds:
            description: Packing seeds, each one of packing.seeds; at least two, for standard errors.
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: integer, minimum: 0}
          up_ratios:
            description: u_P over u_P*_est of each case's coasting runs, ascending.
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
  scaling:
    description: Scaling analysis of the collected front speeds.
    type: object
    additionalProperties: false
    required: [weak_max, strong_min, strain_max, coverage_replicas]
    properties:
      weak_max:
        description: Runs with u_P ratio at most this form the weak branch that v_S(0) is extrapolated from.
        type: number
        exclusiveMinimum: 0
      strong_min:
        description: Runs with u_P ratio at least this are the strong shocks (1/5 law, energies).
        type: number
        exclusiveMinimum: 0
      strain_max:
        description: >-
          Largest strain u_P / v_S behind the front for Hertz's small-strain contact law; runs above it are kept in the
          data and left out of every fit (0.05: a disk packing near jamming at phi = 0.84 strained by 0.07 would pass
          the densest packing of disks, 0.907).
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
      coverage_replicas:
        description: >-
          Replicas of model data at the run's own design and measured noise on which the coverage of the 95 %
          intervals is measured and reported (0: not measured; needs 3 seeds or more).
        type: integer
        minimum: 0
  figures:
    description: Which runs Figs. 1 and 2a show (values must appear in packing.delta0, packing.seeds, shock.up_ratios).
    type: object
    additionalProperties: false
    required: [delta0, seed, snapshot_up_ratio, animation_frames, profile_up_ratio]
    properties:
      delta0:
        description: delta0 of the runs shown.
        type: number
        exclusiveMinimum: 0
      seed:
        description: Seed of the runs shown.
        type: integer
        minimum: 0
      animation_frames:
        description: Full snapshots of the Fig. 1 run (one of the shock runs) for its animation and GSD trajectory, evenly spaced in front position.
        type: integer
        minimum: 2
        maximum: 200
      snapshot_up_ratio:
        description: u_P ratio of the strong-shock snapshot (Fig. 1).
        type: number
        exclusiveMinimum: 0
      profile_up_ratio:
        description: u_P ratio of the velocity profiles (Fig. 2a).
        type: number
        exclusiveMinimum: 0
  chain:
    description: The 1D chain with dashpots (Fig. 4).
    type: object
    additionalProperties: false
    required: [n, delta0, up_ratios, dampings, scan_dampings, scan_up_ratio, margin, overshoot_threshold]
    properties:
      n: {description: Grains in the chain., type: integer, minimum: 50}
      delta0: {description: Precompression overlap of the chain., type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.2}
      up_ratios:
        description: Piston speeds as ratios to the chain's u* = c delta0 / (2R - delta0).
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
      dampings:
        description: Dashpot coefficients gamma of the Rankine-Hugoniot runs (smallest and largest make Fig. 4).
        type: array
        minItems: 2
        items: {type: number, exclusiveMinimum: 0}
      scan_dampings:
        description: Ascending gamma values scanned for the onset of a monotonic front.
        type: array
        minItems: 2
        items: {type: number, exclusiveMinimum: 0}
      scan_up_ratio: {description: u_P / u* of the damping scan., type: number, exclusiveMinimum: 0}
      margin: {description: Diameters kept from piston and front when averaging delta_S., type: number, minimum: 0}
      overshoot_threshold: {description: Peak u/u_P - 1 below which a front counts as monotonic., type: number, exclusiveMinimum: 0}
  ordered:
    description: The triangular lattice at zero overlap (Fig. 2b) against the disordered packing of the smallest delta0.
    type: object
    additionalProperties: false
    required: [planes, rows, u_p, frames]
    properties:
      planes: {description: Crystal planes along x (spacing sqrt(3)/2)., type: integer, minimum: 10}
      rows: {description: Grains per plane along y (even)., type: integer, minimum: 4, multipleOf: 2}
      u_p: {description: Piston speed of both runs (v_g)., type: number, exclusiveMinimum: 0}
      frames: {description: Frames recorded per run., type: integer, minimum: 10}
  curved:
    description: Sinusoidal pistons into disordered packings of a wide box (Fig. 2c), one packing per delta0.
    type: object
    additionalProperties: false
    required: [n, aspect, delta0, seed, tolerance, up_ratio, control_up_ratio, amplitudes, modes, slab_width, frames, isochrone_fronts]
    properties:
      n: {description: Grains per packing., type: integer, minimum: 100}
      aspect: {description: Box aspect ratio L/W (a wide box holds several wavelengths)., type: number, exclusiveMinimum: 0}
      delta0:
        description: Target mean contact overlaps (diameters), one packing each.
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.2}
      seed: {description: Random seed of the packings., type: integer, minimum: 0}
      tolerance: {description: Residual force over the mean contact force the packings reach., type: number, exclusiveMinimum: 0}
      up_ratio: {description: Piston speed over u_P*_est of each packing., type: number, exclusiveMinimum: 0}
      control_up_ratio:
        description: u_P ratio of the weak-drive control, the same faces driving a nearly linear wave.
        type: number
        exclusiveMinimum: 0
      amplitudes:
        description: Piston amplitudes A (diameters); the face is u_P t + A (sin(2 pi y / lambda) - 1).
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
      modes:
        description: Wavelengths across the box width (lambda = W / mode).
        type: array
        minItems: 1
        items: {type: integer, minimum: 1}
      slab_width: {description: Width along x of the slabs of grains the front's shape is fitted in (diameters)., type: number, exclusiveMinimum: 0}
      frames: {description: Frames recorded per run (arrival times are interpolated between them)., type: integer, minimum: 10}
      isochrone_fronts:
        description: Mean front positions (fractions of L) of the isochrones (the front at those times) drawn in Fig. 2c.
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  resources:
    description: Threads and sizing of the jobs (also what a SLURM profile asks for).
    type: object
    additionalProperties: false
    required: [threads]
    properties:
      threads:
        description: Threads per simulation job (sets NUMBA_NUM_THREADS).
        type: integer
        minimum: 1
