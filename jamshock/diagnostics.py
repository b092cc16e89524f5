"""Diagnostics run by hand on the workflow's files, outside the workflow (below its layer: they
drive runs as the rules' jobs do).

Is a weak front's wandering speed the medium's or the path's?  One packing driven from either
end.

A linear front in a disordered packing does not keep one speed across the steady window: its
v_S(t), over six sub-windows, moves by up to 10 % in some packings and the plateau test
(`analysis.locate.steady_speed`) rejects it.  If the local sound speed of the medium set the
wander, the packing mirrored in x (x -> L - x, driven from its other end) would show the same
slab speeds at the same places; if the front's path through the disorder set it, the two
profiles are unrelated while the mean speeds over the window agree.

    python -m jamshock.diagnostics results/packings/delta0_0.0001/seed_6.nc [--up-ratio 0.01]

prints both runs' plateau test, drift, mean v_S and the slab speeds over the same stretch of
the packing, and their correlation.
"""

import argparse
from pathlib import Path

import numpy as np

#: slab edges, fractions of the box length: the steady window in six slabs
EDGES = np.linspace(0.3, 0.75, 7)


def mirrored(packing):
    """The packing Dataset (results/packings/*.nc) mirrored in x: x -> L - x."""
    out = packing.copy(deep=True)
    out["position"].values[:, 0] = float(packing.attrs["box_length"]) - packing.position.values[:, 0]
    return out


def slab_speeds(time, front, edges):
    """Mean front speed over each slab [edges[k], edges[k+1]] (diameters): slab length over
    the time between the front's first arrivals at its ends.  time, front (T,); returns (S,)."""
    ok = np.isfinite(front)
    reach = np.maximum.accumulate(np.asarray(front)[ok])
    arrival = np.interp(edges, reach, np.asarray(time)[ok])
    return np.diff(edges) / np.diff(arrival)


def compare(packing, shock, up_ratio=0.01, window=(0.3, 0.75)):
    """The run at `up_ratio` on `packing` and on its mirror image (shock: the config's
    `shock` section): {name: value} with both runs' plateau, drift, v_S, v_S error, the slab
    speeds over the same stretch of the packing (original x) and their correlation."""
    from .analysis.fronts import measure_front
    from .workflow.jobs import shock_run

    length = float(packing.attrs["box_length"])
    edges = EDGES * length
    out = {}
    for name, pk, slabs in (("original", packing, edges), ("mirrored", mirrored(packing), np.sort(length - edges))):
        front = measure_front(shock_run(pk, dict(shock, up_ratio=up_ratio)), window=window)
        speeds = slab_speeds(front.time.values, front.front_position.values, slabs)
        out[name] = dict(plateau=int(front.plateau), drift=float(front.v_s_drift), v_s=float(front.v_s),
                         v_s_err=float(front.v_s_err),
                         # the mirrored run's slabs in the original's order along x
                         slabs=speeds if name == "original" else speeds[::-1])
    out["correlation"] = float(np.corrcoef(out["original"]["slabs"], out["mirrored"]["slabs"])[0, 1])
    out["v_s_difference_over_error"] = abs(out["original"]["v_s"] - out["mirrored"]["v_s"]) / float(
        np.hypot(out["original"]["v_s_err"], out["mirrored"]["v_s_err"]))
    return out


def main(argv=None):
    import yaml

    from .output.io import read_dataset

    parser = argparse.ArgumentParser(prog="python -m jamshock.diagnostics")
    parser.add_argument("packing", help="a packing file, results/packings/delta0_*/seed_*.nc")
    parser.add_argument("--up-ratio", type=float, default=0.01)
    parser.add_argument("--config", default="config/config.yaml", help="its `shock` section drives the runs")
    args = parser.parse_args(argv)
    shock = yaml.safe_load(Path(args.config).read_text())["shock"]
    result = compare(read_dataset(args.packing), shock, args.up_ratio)
    for name in ("original", "mirrored"):
        r = result[name]
        print(f"{name}: plateau {r['plateau']} drift {r['drift']:+.3f} v_S {r['v_s']:.5f} +- {r['v_s_err']:.5f} "
              f"slab speeds / mean {np.round(r['slabs'] / r['slabs'].mean(), 3)}")
    print(f"correlation of the slab speeds along x: {result['correlation']:.3f}; "
          f"|difference of v_S| / error: {result['v_s_difference_over_error']:.2f}")


if __name__ == "__main__":
    main()
