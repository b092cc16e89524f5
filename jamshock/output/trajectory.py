"""Snapshots of the figure runs as GSD files (HOOMD's format), which OVITO, freud and HOOMD
read directly.

A HOOMD box is centred on the origin: x runs over [-L/2, L/2) along the piston's motion and y
over [-W/2, W/2), so a position is the run's (x, y) minus (L/2, W/2); 2D, Lz = 0.  A run of
spheres has z over [-D/2, D/2) and Lz = D.  Per frame: positions, diameters 2 R_i, masses
(pi R_i^2, or 4/3 pi R_i^3), velocities, and per-grain quantities as
`log/particles/<name>` (OVITO reads them as particle properties): the grain pressure (units
E*) of a piston run's snapshots, or the time each grain was reached (units diameter / v_g)
for the curved-piston figure.  Reduced units as in the netCDF files.
"""

import gsd.hoomd
import numpy as np

from ..units import grain_masses
from .io import write_atomically


def gsd_frame(step, positions, radii, box, velocities=None, per_grain=None):
    """A gsd.hoomd.Frame of grains at `positions` (N, d) in a box (L, W), or (L, W, D) for
    spheres, whose corner is at the origin; per_grain: {name: (N,) values} written to
    log/particles/<name>."""
    dimension = len(box)
    frame = gsd.hoomd.Frame()
    frame.configuration.step = int(step)
    frame.configuration.dimensions = dimension
    frame.configuration.box = [*box, 0.0][:3] + [0.0, 0.0, 0.0]  # Lz = 0 in 2D; no tilt
    n = len(radii)
    frame.particles.N = n
    frame.particles.types = ["grain"]
    frame.particles.typeid = np.zeros(n, dtype=np.uint32)
    centred = np.zeros((n, 3), dtype=np.float32)
    centred[:, :dimension] = positions - 0.5 * np.asarray(box)
    frame.particles.position = centred
    frame.particles.diameter = (2.0 * np.asarray(radii)).astype(np.float32)
    frame.particles.mass = grain_masses(np.asarray(radii), dimension).astype(np.float32)
    if velocities is not None:
        moving = np.zeros((n, 3), dtype=np.float32)
        moving[:, :dimension] = velocities
        frame.particles.velocity = moving
    for name, values in (per_grain or {}).items():
        frame.log[f"particles/{name}"] = np.asarray(values, dtype=np.float32)
    return frame


def piston_frames(run, prefix=""):
    """One frame per full snapshot of a piston run (`piston.run.run_piston`), the step being the
    snapshot's index; prefix: that of the run's variables and box attributes in a dataset that
    holds more than one run (results/ordered.nc: 'lattice_')."""
    box = tuple(float(run.attrs[prefix + name]) for name in ("box_length", "box_width", "box_depth")
                if prefix + name in run.attrs)
    radii = run[prefix + "radius"].values
    positions, velocities, pressures = (run[prefix + name].values for name in (
        "snapshot_position", "snapshot_velocity", "snapshot_pressure"))
    return [gsd_frame(k, positions[k], radii, box, velocities[k], {"pressure": pressures[k]})
            for k in range(len(positions))]


def curved_frames(curved):
    """The curved-piston figure's case (Fig. 2c): the grains at t = 0 with the time each was
    reached (NaN: never)."""
    box = (float(curved.attrs["figure_box_length"]), float(curved.attrs["figure_box_width"]))
    return [gsd_frame(0, curved.figure_position.values, curved.figure_radius.values, box,
                      per_grain={"arrival_time": curved.figure_arrival_time.values})]


def write_gsd(frames, path):
    """Write frames to a GSD file at `path` atomically.  Returns path."""
    def write(tmp):
        with gsd.hoomd.open(tmp, mode="w") as trajectory:
            for frame in frames:
                trajectory.append(frame)
    return write_atomically(path, write)
