"""What a piston run records: fields averaged over the cross-section (y, and z in 3D) along x in
bins, the series over time (forces,
energies, the on-line front), each grain's arrival time, and full snapshots, with their CF
names and units.

A bin's field is a mean over the grains whose centre lies in the bin (the overlap: over their
contact ends; the stress: the bin's virial over its volume, bin width times cross-section; the kinetic stress and the
fluctuation energy: about the bin's mass-weighted mean velocity, so that the bin's momentum
flux is contact stress plus kinetic stress plus the mean flow's).  Reduced units as in the netCDF
files (`jamshock.units`).
"""

import numpy as np
import xarray as xr

from ..md.observables import COMPONENTS, kinetic_energies, virial_trace
from .online_front import front_position, pulse_edge


FIELD_ATTRS = {
    "velocity_x": ("cross-section-averaged longitudinal grain velocity u(x, t)", "v_g"),
    "overlap": ("mean grain-grain contact overlap delta(x, t)", "diameter"),
    "stress_xx": ("contact (virial) stress sigma_xx, positive in compression", "E*"),
    "kinetic_energy": ("kinetic energy per grain", "E* diameter^2"),
    "kinetic_stress_xx": ("kinetic stress of the velocity fluctuations, sum m (v_x - <v_x>)^2 over the bin's "
                          "area (<v_x>: the bin's mass-weighted mean)", "E*"),
    "fluctuation_kinetic_energy": ("kinetic energy per grain of the velocity fluctuations about the bin's "
                                   "mass-weighted mean velocity", "E* diameter^2"),
    "potential_energy": ("contact potential energy per grain", "E* diameter^2"),
    "grains": ("number of grains with centre in the bin", "1"),
    "contacts": ("number of grain-grain contact ends in the bin", "1"),
}
SERIES_ATTRS = {
    "piston_position": ("piston position u_P min(t, t_drive) (t_drive: when it stops, if it does)", "diameter"),
    "piston_force": ("x force of the piston on the grains", "E* diameter"),
    "wall_force": ("x force of the grains on the fixed right wall", "E* diameter"),
    "kinetic_total": ("total kinetic energy K", "E* diameter^2"),
    "potential_total": ("total contact potential energy U", "E* diameter^2"),
    "work": ("work done by the piston W", "E* diameter^2"),
    "dissipated": ("energy dissipated by dashpots D", "E* diameter^2"),
    "energy_error": ("(K - K0) + (U - U0) + D - W, relative to max(W, |K - K0| + |U - U0|)", "1"),
    "front_position_online": ("u_P/2 crossing of u(x) found during the run", "diameter"),
    "max_overlap": ("largest grain-grain or wall overlap", "diameter"),
}
#: the series a frictional run adds (`md.friction`): its K holds the spins' energy and its U the
#: tangential springs'
FRICTION_SERIES_ATTRS = {
    "rotational_total": ("total rotational kinetic energy K_rot (part of K)", "E* diameter^2"),
    "spring_total": ("energy of the tangential springs U_t (part of U)", "E* diameter^2"),
    "sliding_dissipated": ("energy dissipated by Coulomb sliding D_slide", "E* diameter^2"),
    "stiffness_work": ("energy the tangential springs gained as their stiffness followed the "
                       "normal overlap at fixed displacement, S", "E* diameter^2"),
}


class Recorder:
    """Accumulates frames of binned fields and global series."""

    def __init__(self, packing, bin_width, frictional=False):
        self.edges = np.arange(0.0, packing.length + bin_width, bin_width)
        self.centres = 0.5 * (self.edges[1:] + self.edges[:-1])
        self.area = bin_width * packing.cross_section  # the bin's volume (its area in 2D)
        self.components = COMPONENTS[packing.dimension]
        self.fields = {name: [] for name in FIELD_ATTRS}
        self.series_attrs = {**SERIES_ATTRS, **(FRICTION_SERIES_ATTRS if frictional else {})}
        self.series = {name: [] for name in self.series_attrs}
        self.times = []
        self.initial_positions = packing.positions.copy()
        self.arrival = np.full(packing.n, np.nan)
        self.previous = None  # (t, x velocities) of the last frame

    def record(self, t, positions, velocities, masses, observables, totals, u_p):
        energy, virial, contacts, _, overlap_sum = observables
        nbins = self.centres.size
        which = np.clip((positions[:, 0] // (self.edges[1] - self.edges[0])).astype(np.int64), 0, nbins - 1)
        grains = np.bincount(which, minlength=nbins).astype(float)
        with np.errstate(invalid="ignore", divide="ignore"):
            per_grain = lambda w: np.bincount(which, weights=w, minlength=nbins) / grains  # noqa: E731
            ends = np.bincount(which, weights=contacts, minlength=nbins)
            velocity = per_grain(velocities[:, 0])
            summed = lambda w: np.bincount(which, weights=w, minlength=nbins)  # noqa: E731
            mass = summed(masses)
            momentum = [summed(masses * velocities[:, k]) for k in range(velocities.shape[1])]
            flux = [summed(masses * velocities[:, k] ** 2) for k in range(velocities.shape[1])]
            kinetic_stress = (flux[0] - momentum[0] ** 2 / mass) / self.area
            fluctuation = 0.5 * (sum(flux) - sum(p**2 for p in momentum) / mass) / grains
            values = {
                "velocity_x": velocity,
                "overlap": np.bincount(which, weights=overlap_sum, minlength=nbins) / ends,
                "stress_xx": np.bincount(which, weights=virial[:, 0], minlength=nbins) / self.area,
                "kinetic_energy": per_grain(kinetic_energies(masses, velocities)),
                "kinetic_stress_xx": kinetic_stress,
                "fluctuation_kinetic_energy": fluctuation,
                "potential_energy": per_grain(energy),
                "grains": grains,
                "contacts": ends,
            }
        for name, value in values.items():
            self.fields[name].append(value)
        self._arrivals(t, velocities[:, 0], 0.5 * u_p)
        front = front_position(self.centres, velocity, u_p)
        totals = dict(totals, front_position_online=front)
        for name in self.series_attrs:
            self.series[name].append(totals[name])
        self.times.append(t)
        return front

    def pulse(self):
        """(u_peak, x_peak, x_edge) of the last frame's u_x profile (`online_front.pulse_edge`):
        the front as a pulse, once the piston has stopped."""
        return pulse_edge(self.centres, self.fields["velocity_x"][-1])

    def _arrivals(self, t, vx, level):
        """Each grain's first crossing of u_x = level, interpolated linearly between frames."""
        if self.previous is not None:
            t0, vx0 = self.previous
            new = np.isnan(self.arrival) & (vx >= level)
            rise = np.where(vx[new] > vx0[new], vx[new] - vx0[new], np.inf)
            self.arrival[new] = t - (t - t0) * np.clip((vx[new] - level) / rise, 0.0, 1.0)
        self.previous = (t, vx.copy())

    def dataset(self):
        coords = {
            "time": ("time", np.array(self.times), {"long_name": "time since the piston started", "units": "diameter / v_g"}),
            "x": ("x", self.centres, {"long_name": "bin centre along the piston's motion", "units": "diameter"}),
        }
        data = {}
        for name, (long_name, units) in FIELD_ATTRS.items():
            data[name] = (("time", "x"), np.array(self.fields[name]), {"long_name": long_name, "units": units})
        for name, (long_name, units) in self.series_attrs.items():
            data[name] = ("time", np.array(self.series[name], dtype=float), {"long_name": long_name, "units": units})
        data["initial_position"] = (("grain", "component"), self.initial_positions,
                                    {"long_name": f"grain centre ({', '.join(self.components)}) at t = 0",
                                     "units": "diameter"})
        data["arrival_time"] = ("grain", self.arrival, {
            "long_name": "time the grain's x velocity first reached u_P / 2 (NaN: never)",
            "units": "diameter / v_g"})
        return xr.Dataset(data, coords=coords)


def grain_snapshot(t, positions, velocities, packing, obs):
    """(t, positions, velocities, each grain's pressure: the trace of its virial over d times
    its volume (area in 2D))."""
    pressure = virial_trace(obs[1]) / packing.dimension / packing.masses
    return t, positions.copy(), velocities.copy(), pressure


def snapshot_dataset(snapshots):
    times = np.array([s[0] for s in snapshots])
    components = ", ".join(COMPONENTS[snapshots[0][1].shape[1]])
    return xr.Dataset({
        "snapshot_position": (("snapshot", "grain", "component"), np.array([s[1] for s in snapshots]),
                              {"long_name": f"grain centre ({components})", "units": "diameter"}),
        "snapshot_velocity": (("snapshot", "grain", "component"), np.array([s[2] for s in snapshots]),
                              {"long_name": f"grain velocity ({components})", "units": "v_g"}),
        "snapshot_pressure": (("snapshot", "grain"), np.array([s[3] for s in snapshots]),
                              {"long_name": "grain pressure: trace of its virial / (d V_i), V_i its area "
                               "(2D) or volume (3D)", "units": "E*"}),
    }, coords={"snapshot_time": ("snapshot", times, {"long_name": "time of the snapshot", "units": "diameter / v_g"})})
