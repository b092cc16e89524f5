"""Fig. 2b: a front in a triangular lattice at zero overlap (the sonic vacuum) against one in a
disordered packing, driven by the same piston.

Measured for each: the last frame's u/u_P profile, the front, and the overshoot of u/u_P
behind the front (`analysis.fronts.velocity_overshoot`), which the paper's Fig. 2b contrasts between
the lattice and the disordered packing; for the lattice also the velocities of its crystal
planes.
"""

import xarray as xr

from ..analysis.fronts import velocity_overshoot
from ..piston.parameters import PistonParameters
from ..piston.run import run_piston
from ..systems.lattice import PLANE_SPACING, plane_velocities, triangular_lattice
from ..systems.packing_file import packing_from_dataset


def lattice_study(planes, rows, disordered, u_p, frames, log=None):
    """The same piston at u_p into a triangular lattice of `planes` x `rows` grains at zero
    overlap (`systems.lattice`) and into the packing Dataset `disordered`; returns the Dataset
    of Fig. 2b: each run's last u/u_P profile, front and overshoot, the lattice planes'
    velocities, and the lattice's full snapshot (front at 0.6 L) for its GSD file."""
    lattice = triangular_lattice(planes, rows)
    piston = dict(u_p=u_p, frames=frames, snapshot_fronts=(0.6,))
    run_lattice = run_piston(lattice, PistonParameters(bin_width=PLANE_SPACING, **piston),
                             delta0=0.0, log=log)
    run_disordered = run_piston(packing_from_dataset(disordered), PistonParameters(**piston),
                                delta0=float(disordered.mean_overlap), log=log)
    overshoot = {name: velocity_overshoot(run)
                 for name, run in (("lattice", run_lattice), ("disordered", run_disordered))}
    if log:
        log(f"overshoot of u/u_P behind the front: lattice {overshoot['lattice']:.3f}, "
            f"disordered {overshoot['disordered']:.3f}")
    out = xr.Dataset()
    for name, run in (("lattice", run_lattice), ("disordered", run_disordered)):
        k = run.sizes["time"] - 1
        out[f"{name}_x"] = (f"{name}_bin", run.x.values, {"long_name": f"bin centre ({name})", "units": "diameter"})
        out[f"{name}_velocity"] = (f"{name}_bin", run.velocity_x.values[k] / u_p,
                                   {"long_name": f"u/u_P at the last frame ({name})", "units": "1"})
        out[f"{name}_front"] = ((), float(run.front_position_online.values[k]),
                                {"long_name": f"front position at the last frame ({name})", "units": "diameter"})
        out[f"{name}_overshoot"] = ((), overshoot[name], {"long_name": f"peak u/u_P - 1 behind the front ({name})", "units": "1"})
    # inset: x velocity of a few crystal planes against time, from the lattice snapshots' frames
    out["plane_velocity"] = (("plane",), plane_velocities(lattice.positions[:, 0],
                                                          run_lattice.snapshot_velocity.values[-1][:, 0]) / u_p,
                             {"long_name": "mean x velocity of each crystal plane over u_P (snapshot)", "units": "1"})
    # the lattice's full snapshot (front at 0.6 L), for its GSD file (`trajectories`)
    snapshot = run_lattice[["radius", "snapshot_position", "snapshot_velocity", "snapshot_pressure"]]
    out = out.merge(snapshot.rename({name: f"lattice_{name}" for name in snapshot.data_vars})
                    .rename_dims(grain="lattice_grain"))
    out.attrs.update({"u_p": u_p, "disordered_delta0": float(disordered.mean_overlap),
                      "lattice_box_length": run_lattice.attrs["box_length"],
                      "lattice_box_width": run_lattice.attrs["box_width"]})
    return out
