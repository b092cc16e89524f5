"""Benchmarks (not tests): `python -m jamshock.bench md --n N --threads T [--dimension 3]` and
`python -m jamshock.bench packing --n N --delta0 D --seed S`,
`python -m jamshock.bench series --n N --delta0 D1,D2 --seeds 1,2,...`; `python -m jamshock.bench lammps --n N`
runs the same packing in LAMMPS (Debian's `lammps`) for comparison.  Each prints one JSON object.

md: ns per particle-step of the piston integrator (median of repeats, compilation excluded),
on a packing of disks (or, with --dimension 3, spheres) at delta0 (a 10 000-grain packing tiled
along the periodic y for larger N);
`--threads 1,2` times both counts in turns in one process and prints the speed-up;
`--friction [mu]` times frictional grains (`md.friction`) in turns with frictionless ones and
prints the cost ratio.
packing: wall time, FIRE iterations, final delta0 and residual of `make_packing` (`--seed`).
series: one decompression series per seed against independent packings (Z, phi, c_M).
"""

import argparse
import json
import os
import sys
import time


def _packing_for_md(n, delta0, seed, dimension=2):
    import numpy as np

    from .systems.packing import make_packing, spatially_sorted

    tiles = max(1, n // 10_000)
    base, _ = make_packing(n // tiles, delta0=delta0, aspect=1.0 / tiles if tiles == 1 else 1.0,
                           seed=seed, tolerance=1e-3, target_accuracy=2e-2, dimension=dimension)
    shift = np.zeros(dimension)
    shift[1] = base.width
    positions = np.concatenate([base.positions + k * shift for k in range(tiles)])
    return spatially_sorted(base.replaced(positions, radii=np.tile(base.radii, tiles),
                                          width=base.width * tiles))


def bench_md(n, threads=(1,), delta0=1e-2, up_ratio=1.0, steps=2000, repeats=3, seed=0,
             dimension=2, friction=None):
    """ns per particle-step on each thread count in `threads`.  With several counts the repeats
    take turns (1, 2, 1, 2, ...), so that every count sees the machine in the same state, and
    `speedup` is the median over rounds of the first count's time over each count's.

    friction: Coulomb's mu (`md.friction`, Mindlin's ratio at nu = 0.25): each repeat then runs
    the frictionless and the frictional engine in turns, on the first thread count, and
    `friction_cost` is the median over rounds of the frictional time over the frictionless."""
    import numba
    import numpy as np

    from .md.contact import mean_pair_prefactor
    from .md.forces import compute_forces, force_buffers
    from .md.friction import frictional_state, mindlin_ratio, spin_components
    from .md.integrator import Grains, Walls, verlet_steps
    from .model.theory import chain_sound_speed, crossover_speed
    from .piston.parameters import expected_max_overlap, time_step
    from .units import mean_grain_mass

    packing = _packing_for_md(n, delta0, seed, dimension)
    eps = mean_pair_prefactor(packing.form)
    u_p = up_ratio * crossover_speed(chain_sound_speed(delta0, eps, mean_grain_mass(dimension)),
                                     delta0)
    grains = (packing.alpha, packing.form, dimension)
    dt = time_step(packing.radii, expected_max_overlap(delta0, u_p, 0.0, *grains), 0.05, *grains)
    threads = [int(t) for t in np.atleast_1d(threads)]

    def run(count, n_steps, mu=0.0):
        numba.set_num_threads(count)
        positions = packing.positions.copy()
        velocities = np.zeros_like(positions)
        forces = np.zeros_like(positions)
        nl = packing.neighbor_list(-1.0, packing.length + 1.0,
                                   history_rows=dimension + 1 if mu > 0.0 else 0)
        state = None
        if mu > 0.0:
            state = frictional_state(mu, mindlin_ratio(0.25), packing.masses, packing.radii,
                                     dimension, nl.pairs.shape[1])._replace(history=nl.history)
        compute_forces(positions, velocities, packing.radii, nl.pairs, nl.n_pairs,
                       packing.width, packing.depth, packing.alpha, packing.form, 0.0, 0.0, 1.0,
                       packing.length, 0.0, forces,
                       force_buffers(packing.n, packing.dimension, nl.pairs.shape[1], count,
                                     0 if state is None else spin_components(dimension)),
                       state, dt)
        start = time.perf_counter()
        rebuilds = verlet_steps(
            Grains(positions, velocities, forces, nl.radii, 1.0 / packing.masses), packing.width,
            packing.depth, packing.contact_law(), Walls(float(u_p), 0.0, 1.0, packing.length), nl.table(),
            nl.n_pairs, count, 0.0, dt, n_steps, 0.0, 0.0, state,
        )[-1]
        return time.perf_counter() - start, rebuilds, nl.n_pairs / packing.n

    previous = numba.get_num_threads()
    run(max(threads), 10)  # compiles
    if friction is not None:
        run(threads[0], 10, friction)
    timings = {count: [] for count in threads}
    frictional = []
    for _ in range(repeats):
        for count in threads:
            seconds, rebuilds, pairs_per_grain = run(count, steps)
            timings[count].append(seconds)
        if friction is not None:
            frictional.append(run(threads[0], steps, friction)[0])
    numba.set_num_threads(previous)
    ns = [1e9 * float(np.median(timings[count])) / (steps * packing.n) for count in threads]
    result = {"benchmark": "md", "dimension": dimension, "n": packing.n, "threads": threads,
              "steps": steps,
              "delta0": delta0, "u_p": u_p, "dt": dt, "ns_per_particle_step": ns,
              "repeats_s": [timings[count] for count in threads],
              "verlet_rebuilds": rebuilds, "pairs_per_grain": pairs_per_grain}
    if friction is not None:
        result.update(friction=friction, frictional_ns_per_particle_step=1e9 * float(
            np.median(frictional)) / (steps * packing.n), frictional_repeats_s=frictional,
            friction_cost=float(np.median(np.array(frictional) / np.array(timings[threads[0]]))))
    if len(threads) == 1:
        result.update(threads=threads[0], ns_per_particle_step=ns[0], repeats_s=timings[threads[0]])
        return result
    first = np.array(timings[threads[0]])
    result["speedup"] = [float(np.median(first / np.array(timings[count]))) for count in threads]
    return result


LAMMPS_INPUT = """\
dimension {dimension}
units lj
atom_style sphere
boundary p p p
comm_modify vel yes
read_data {data}
pair_style gran/hertz/history {kn} 0.0 0.0 0.0 0.0 0
pair_coeff * *
neighbor {skin} bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve/sphere
{enforce2d}
timestep {dt}
velocity all create 1e-6 1 loop geom
run 10
run {steps}
"""


def bench_lammps(n, delta0=1e-2, steps=2000, seed=0, executable="lmp", dimension=2):
    """The same packing in LAMMPS (pair gran/hertz/history, no damping or friction, nve/sphere,
    one process; enforce2d for disks), periodic in every direction; ns per atom-step from its
    loop time."""
    import re
    import subprocess
    import tempfile

    import numpy as np

    packing = _packing_for_md(n, delta0, seed, dimension)
    z_range = "-0.5 0.5" if dimension == 2 else f"0 {packing.depth}"
    # density 1 (mass 4/3 pi R^3) for spheres; for disks the density that gives a sphere of
    # diameter 2R the disk's mass pi R^2: rho = 3 / (4 R)
    densities = 0.75 / packing.radii if dimension == 2 else np.ones(packing.n)
    positions = packing.positions if dimension == 3 else np.column_stack([packing.positions, np.zeros(packing.n)])
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "packing.data")
        with open(data, "w") as f:
            f.write(f"jamshock packing\n\n{packing.n} atoms\n1 atom types\n\n"
                    f"0 {packing.length} xlo xhi\n0 {packing.width} ylo yhi\n{z_range} zlo zhi\n\n"
                    "Atoms # sphere\n\n")
            for i, ((x, y, z), r, rho) in enumerate(zip(positions, packing.radii, densities)):
                f.write(f"{i + 1} 1 {2 * r:.10f} {rho:.10f} {x:.10f} {y:.10f} {z:.10f}\n")
        inp = os.path.join(tmp, "in.bench")
        with open(inp, "w") as f:
            f.write(LAMMPS_INPUT.format(data=data, kn=1.0, skin=0.2, dt=0.05, steps=steps, dimension=dimension,
                                        enforce2d="fix 2 all enforce2d" if dimension == 2 else ""))
        out = subprocess.run([executable, "-in", inp, "-log", "none"], capture_output=True,
                             text=True, check=True, env={**os.environ, "OMP_NUM_THREADS": "1"}).stdout
    loop = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", out)
    seconds, done, atoms = float(loop[-1][0]), int(loop[-1][1]), int(loop[-1][2])
    return {"benchmark": "lammps", "dimension": dimension, "n": atoms, "steps": done, "delta0": delta0,
            "ns_per_atom_step": 1e9 * seconds / (done * atoms)}


def bench_packing(n, delta0, aspect=1.0, seed=0, tolerance=1e-6):
    from .systems.packing import make_packing

    make_packing(40, delta0=1e-2, seed=1)  # compile outside the timing
    start = time.perf_counter()
    packing, report = make_packing(n, delta0=delta0, aspect=aspect, seed=seed, tolerance=tolerance)
    return {"benchmark": "packing", "n": n, "delta0_target": delta0, "tolerance": tolerance,
            "wall_time_s": time.perf_counter() - start, "iterations": report.iterations,
            "fire_iterations_per_s": report.iterations / report.wall_time,
            "rescalings": report.rescalings, "delta0": report.state.mean_overlap,
            "residual": report.state.residual, "contact_number": report.state.contact_number,
            "converged": report.converged, "seed": seed}


def bench_series(n, delta0s, seeds, aspect=1.0, tolerance=1e-6):
    """Whether one decompression series per seed gives the packings that independent ones do:
    mean and standard deviation over seeds of Z, phi, delta0 and c_M at each delta0, for the
    series and for independent packings (one series per target), and the wall times."""
    import numpy as np

    from .systems.modulus import uniaxial_modulus
    from .systems.packing import decompression_series, make_packing

    def measured(packing, report):
        state = report.state
        return {"contact_number": state.contact_number, "packing_fraction": state.packing_fraction,
                "delta0": state.mean_overlap,
                "c_m": uniaxial_modulus(packing, state.mean_overlap, tolerance=tolerance)[1]}

    rows = {"series": [], "independent": []}
    seconds = {"series": 0.0, "independent": 0.0}
    for seed in seeds:
        start = time.perf_counter()
        series = decompression_series(n, delta0=delta0s, aspect=aspect, seed=seed,
                                      tolerance=tolerance)
        seconds["series"] += time.perf_counter() - start
        start = time.perf_counter()
        independent = [make_packing(n, delta0=d, aspect=aspect, seed=seed, tolerance=tolerance)
                       for d in delta0s]
        seconds["independent"] += time.perf_counter() - start
        rows["series"].append([measured(*made) for made in series])
        rows["independent"].append([measured(*made) for made in independent])
    result = {"benchmark": "series", "n": n, "delta0_targets": list(delta0s), "seeds": list(seeds),
              "tolerance": tolerance, "wall_time_s": seconds}
    for protocol, per_seed in rows.items():
        for name in per_seed[0][0]:
            values = np.array([[row[k][name] for k in range(len(delta0s))] for row in per_seed])
            result[f"{protocol}_{name}_mean"] = values.mean(axis=0).tolist()
            result[f"{protocol}_{name}_std"] = values.std(axis=0, ddof=1).tolist()
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m jamshock.bench", description=__doc__)
    sub = parser.add_subparsers(dest="which", required=True)
    md = sub.add_parser("md", help="piston MD: ns per particle-step")
    md.add_argument("--n", type=int, default=10_000)
    md.add_argument("--threads", default="1",
                    help="thread count, or several (1,2) to time in turns and print the speed-up")
    md.add_argument("--delta0", type=float, default=1e-2)
    md.add_argument("--steps", type=int, default=2000)
    md.add_argument("--repeats", type=int, default=3)
    md.add_argument("--dimension", type=int, choices=(2, 3), default=2,
                    help="2: disks (the default), 3: spheres")
    md.add_argument("--friction", type=float, nargs="?", const=0.3, default=None,
                    help="also time frictional grains of this mu (0.3 if none given) in turns")
    lm = sub.add_parser("lammps", help="the same packing in LAMMPS, for comparison")
    lm.add_argument("--n", type=int, default=10_000)
    lm.add_argument("--delta0", type=float, default=1e-2)
    lm.add_argument("--steps", type=int, default=2000)
    lm.add_argument("--dimension", type=int, choices=(2, 3), default=2)
    pk = sub.add_parser("packing", help="FIRE packing: wall time and iterations")
    pk.add_argument("--n", type=int, default=4000)
    pk.add_argument("--delta0", type=float, default=1e-3)
    pk.add_argument("--tolerance", type=float, default=1e-6)
    pk.add_argument("--seed", type=int, default=0)
    sr = sub.add_parser("series", help="decompression series against independent packings")
    sr.add_argument("--n", type=int, default=2000)
    sr.add_argument("--delta0", default="1e-3,1e-4", help="comma-separated targets")
    sr.add_argument("--seeds", default="1,2,3,4,5,6,7,8", help="comma-separated seeds")
    sr.add_argument("--tolerance", type=float, default=1e-6)
    args = parser.parse_args(argv)
    if args.which == "md":
        threads = [int(t) for t in args.threads.split(",")]
        os.environ.setdefault("NUMBA_NUM_THREADS", str(max(threads)))
        result = bench_md(args.n, threads, args.delta0, steps=args.steps, repeats=args.repeats,
                          dimension=args.dimension, friction=args.friction)
    elif args.which == "lammps":
        result = bench_lammps(args.n, args.delta0, steps=args.steps, dimension=args.dimension)
    elif args.which == "series":
        result = bench_series(args.n, [float(d) for d in args.delta0.split(",")],
                              [int(s) for s in args.seeds.split(",")], tolerance=args.tolerance)
    else:
        result = bench_packing(args.n, args.delta0, seed=args.seed, tolerance=args.tolerance)
    json.dump(result, sys.stdout)
    print()


if __name__ == "__main__":
    main()
