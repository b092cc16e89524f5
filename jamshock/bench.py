"""Benchmarks (not tests): `python -m jamshock.bench md --n N --threads T` and
`python -m jamshock.bench packing --n N --delta0 D`.  Each prints one JSON object.

md: ns per particle-step of the piston integrator (median of repeats, compilation excluded),
on a packing at delta0 (a 10 000-grain packing tiled along the periodic y for larger N).
packing: wall time, FIRE iterations, final delta0 and residual of `make_packing`.
"""

import argparse
import json
import os
import sys
import time


def _packing_for_md(n, delta0, seed):
    import numpy as np

    from .packing import Packing, make_packing, spatially_sorted

    tiles = max(1, n // 10_000)
    base, _ = make_packing(n // tiles, delta0=delta0, aspect=1.0 / tiles if tiles == 1 else 1.0,
                           seed=seed, tolerance=1e-3, target_accuracy=2e-2)
    positions = np.concatenate([base.positions + [0.0, k * base.width] for k in range(tiles)])
    return spatially_sorted(Packing(positions, np.tile(base.radii, tiles), base.width * tiles,
                                    base.length, base.alpha, base.prefactor_form))


def bench_md(n, threads, delta0=1e-2, up_ratio=1.0, steps=2000, repeats=3, seed=0):
    import numba
    import numpy as np

    numba.set_num_threads(threads)
    from .forces import compute_forces, force_buffer
    from .neighbors import VerletList
    from .piston import expected_max_overlap, time_step, verlet_steps
    from .theory import chain_sound_speed, crossover_speed

    packing = _packing_for_md(n, delta0, seed)
    u_p = up_ratio * crossover_speed(chain_sound_speed(delta0, 1 / 3, np.pi / 4), delta0)
    dt = time_step(packing, expected_max_overlap(packing, delta0, u_p, 0.0), 0.05)
    timings = []
    for repeat in range(repeats + 1):  # the first run compiles
        positions = packing.positions.copy()
        velocities = np.zeros_like(positions)
        forces = np.zeros_like(positions)
        nl = VerletList(packing.radii, packing.width, -1.0, packing.length + 1.0)
        nl.build(positions)
        buffer = force_buffer(packing.n)
        compute_forces(positions, velocities, packing.radii, nl.neighbors, nl.counts,
                       packing.width, packing.alpha, packing.form, 0.0, 0.0, 1.0, packing.length,
                       0.0, forces, buffer)
        start = time.perf_counter()
        verlet_steps(positions, velocities, forces, 1.0 / packing.masses, nl.radii,
                     packing.width, packing.alpha, packing.form, nl.reference, nl.skin, nl.x_lo,
                     nl.x_hi, nl.cell_size, nl.neighbors, nl.counts, buffer, 0.0, dt,
                     steps if repeat else 10, u_p, 0.0, 1.0, packing.length, 0.0, 0.0, 0.0)
        if repeat:
            timings.append(time.perf_counter() - start)
    median = float(np.median(timings))
    return {"benchmark": "md", "n": packing.n, "threads": threads, "steps": steps,
            "delta0": delta0, "u_p": u_p, "dt": dt,
            "ns_per_particle_step": 1e9 * median / (steps * packing.n),
            "repeats_s": timings}


def bench_packing(n, delta0, aspect=1.0, seed=0, tolerance=1e-6):
    from .packing import make_packing

    make_packing(40, delta0=1e-2, seed=1)  # compile outside the timing
    start = time.perf_counter()
    packing, report = make_packing(n, delta0=delta0, aspect=aspect, seed=seed, tolerance=tolerance)
    return {"benchmark": "packing", "n": n, "delta0_target": delta0, "tolerance": tolerance,
            "wall_time_s": time.perf_counter() - start, "iterations": report.iterations,
            "fire_iterations_per_s": report.iterations / report.wall_time,
            "rescalings": report.rescalings, "delta0": report.state.mean_overlap,
            "residual": report.state.residual, "contact_number": report.state.contact_number,
            "converged": report.converged}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m jamshock.bench", description=__doc__)
    sub = parser.add_subparsers(dest="which", required=True)
    md = sub.add_parser("md", help="piston MD: ns per particle-step")
    md.add_argument("--n", type=int, default=10_000)
    md.add_argument("--threads", type=int, default=1)
    md.add_argument("--delta0", type=float, default=1e-2)
    md.add_argument("--steps", type=int, default=2000)
    md.add_argument("--repeats", type=int, default=3)
    pk = sub.add_parser("packing", help="FIRE packing: wall time and iterations")
    pk.add_argument("--n", type=int, default=4000)
    pk.add_argument("--delta0", type=float, default=1e-3)
    pk.add_argument("--tolerance", type=float, default=1e-6)
    args = parser.parse_args(argv)
    if args.which == "md":
        os.environ.setdefault("NUMBA_NUM_THREADS", str(args.threads))
        result = bench_md(args.n, args.threads, args.delta0, steps=args.steps, repeats=args.repeats)
    else:
        result = bench_packing(args.n, args.delta0, tolerance=args.tolerance)
    json.dump(result, sys.stdout)
    print()


if __name__ == "__main__":
    main()
