"""Piston compression: velocity Verlet with a moving left wall, y-averaged fields on the fly.

The packing starts at rest.  The piston face x_w(y, t) = u_P t + A sin(2 pi y / lambda) moves at
constant u_P (its motion is prescribed: an infinitely massive piston), the right wall is fixed,
y is periodic.  Every `frame_interval` the run records profiles along x in bins of width
`bin_width` (means over y and over the grains whose centre lies in the bin), the piston and wall
forces, and the energy budget  W_piston = (K - K0) + (U - U0) + D  (D: dashpot dissipation).

It stops by itself when the front (the u_P / 2 crossing of u(x)) passes `stop_fraction` of the
box length, or at `t_max`.  NaNs, an overlap beyond the radius of the smaller grain of its
contact, or an energy budget error above `energy_tolerance` stop it with a `SimulationError`
saying what to change.
"""

import math
import time
from dataclasses import asdict, dataclass

import numba as nb
import numpy as np
import xarray as xr

from ..md.contact import PAPER, check_alpha, contact_stiffness, mean_pair_prefactor, wall_prefactor
from ..md.forces import (
    compute_forces,
    contact_observables,
    contact_pairs,
    force_buffers,
    grain_force,
    pair_forces,
    piston_contact,
)
from ..analysis.locate import front_position, past_startup
from ..md.neighbors import VerletList, rebuild_verlet_lists, squared_displacement
from ..units import MEAN_GRAIN_MASS
from ..model.theory import chain_sound_speed, compression_ratio, crossover_speed, front_speed_ratio


class SimulationError(RuntimeError):
    """A run went numerically wrong; the message says what happened and what to change."""


@dataclass
class PistonParameters:
    """Parameters of a piston run (reduced units: diameter 1, grain density 1, E* = 1).

    u_p               piston speed (units v_g)
    dt                time step; None: dt_factor sqrt(m_min / k_max) with k_max the stiffness of
                      the stiffest contact expected behind the front (`expected_max_overlap`)
    dt_factor         f in the rule above
    frame_interval    time between recorded frames; None: about `frames` over the expected run
    frames            frames aimed at when frame_interval is None
    bin_width         width of the bins along x (diameters)
    stop_fraction     stop when the front passes this fraction of the box length
    t_max             hard stop in time; None: 4 x the expected time to reach stop_fraction
    damping           dashpot coefficient gamma between touching grains (0: none)
    amplitude, wavelength   sinusoidal piston face (amplitude 0: flat)
    energy_tolerance  largest allowed |W - dK - dU - D| / W (`budget_error`, `past_startup`)
    snapshot_fronts   take full snapshots when the front passes these fractions of the length
    skin              Verlet skin (diameters)
    """

    u_p: float
    dt: float | None = None
    dt_factor: float = 0.05
    frame_interval: float | None = None
    frames: int = 200
    bin_width: float = 1.0
    stop_fraction: float = 0.8
    t_max: float | None = None
    damping: float = 0.0
    amplitude: float = 0.0
    wavelength: float = 1.0
    energy_tolerance: float = 1e-3
    snapshot_fronts: tuple = (0.5,)
    skin: float = 0.2
    progress_seconds: float = 10.0

    def __post_init__(self):
        checks = [
            ("u_p", self.u_p > 0.0, "> 0"),
            ("dt_factor", 0.0 < self.dt_factor <= 0.2, "in (0, 0.2]"),
            ("bin_width", self.bin_width > 0.0, "> 0"),
            ("stop_fraction", 0.0 < self.stop_fraction <= 1.0, "in (0, 1]"),
            ("damping", self.damping >= 0.0, ">= 0"),
            ("amplitude", self.amplitude >= 0.0, ">= 0"),
            ("wavelength", self.wavelength > 0.0, "> 0"),
            ("energy_tolerance", self.energy_tolerance > 0.0, "> 0"),
            ("frames", self.frames >= 2, ">= 2"),
            ("skin", self.skin > 0.0, "> 0"),
        ]
        if self.dt is not None:
            checks.append(("dt", self.dt > 0.0, "> 0 (or None for the automatic rule)"))
        for name, ok, allowed in checks:
            if not ok:
                raise ValueError(f"{name}={getattr(self, name)!r} is not allowed; it must be {allowed}")


def expected_front(delta0, u_p, alpha=2.5, form=PAPER):
    """1D-chain estimates (speed, overlap behind) of the front a piston at u_p drives into a
    packing of mean overlap delta0 (Eqs. 2 and 5 with the chain's sound speed)."""
    # Zero precompression (the lattice of Fig. 2b) is the sonic vacuum: the strong limit, which
    # a vanishing but positive delta0 reproduces.
    delta0 = max(delta0, 1e-9)
    c = chain_sound_speed(delta0, mean_pair_prefactor(form), MEAN_GRAIN_MASS, alpha)
    x = compression_ratio(u_p / crossover_speed(c, delta0), alpha)
    return c * float(front_speed_ratio(x, alpha)), x * delta0


def expected_max_overlap(delta0, u_p, initial_max, alpha=2.5, form=PAPER):
    """Largest overlap to size the time step for: three times the chain's delta_S (contact
    forces are broadly distributed), and never less than the packing's own largest overlap."""
    return max(3.0 * expected_front(delta0, u_p, alpha, form)[1], initial_max)


def time_step(radii, overlap, dt_factor, alpha=2.5, form=PAPER):
    """dt = f sqrt(m_min / k_max) for grains of these radii: k_max is the wall stiffness of the
    largest grain at `overlap`, the stiffest contact there is (a wall's eps = 4/3 R_i exceeds
    any pair's)."""
    k_max = contact_stiffness(wall_prefactor(np.max(radii), form), overlap, alpha)
    return dt_factor * math.sqrt(np.pi * np.min(radii) ** 2 / k_max)


@nb.njit(cache=True, inline="always")
def _kick_drift_grain(i, positions, velocities, fx, fy, inv_masses, h, dt, width, reference):
    """v_i += h F_i / m_i, then x_i += dt v_i (y wrapped); returns |x_i - reference_i|^2."""
    velocities[i, 0] += h * fx * inv_masses[i]
    velocities[i, 1] += h * fy * inv_masses[i]
    positions[i, 0] += dt * velocities[i, 0]
    y = positions[i, 1] + dt * velocities[i, 1]
    if y >= width:
        y -= width
    elif y < 0.0:
        y += width
    positions[i, 1] = y
    return squared_displacement(positions, reference, i, width)


@nb.njit(cache=True, parallel=True, fastmath=True)
def _kick_drift(positions, velocities, forces, inv_masses, h, dt, width, reference):
    """The opening half kick and drift of a step, for all grains; returns the largest
    displacement from `reference`."""
    largest = 0.0
    for i in nb.prange(positions.shape[0]):
        moved = _kick_drift_grain(i, positions, velocities, forces[i, 0], forces[i, 1],
                                  inv_masses, h, dt, width, reference)
        largest = max(largest, moved)
    return math.sqrt(largest)


@nb.njit(cache=True, parallel=True, fastmath=True)
def _close_step(
    positions, velocities, forces, inv_masses, radii, pair_total, alpha, form,
    piston_x, amplitude, wavenumber, wall_x, h, dt, width, reference, go_on,
):
    """End a step and, if go_on, open the next one, in one pass over the grains: forces =
    F(t + dt) from the pairs' forces (`forces.pair_forces`) and the walls, the closing half
    kick, and then the next step's half kick and drift (velocity Verlet as leapfrog: one pass
    instead of three).  Returns (piston_force, wall_force, largest displacement from
    `reference`)."""
    pushed = 0.0
    resisted = 0.0
    largest = 0.0
    for i in nb.prange(positions.shape[0]):
        fx, fy, on_piston, on_wall = grain_force(
            i, pair_total, positions, radii, alpha, form, piston_x, amplitude, wavenumber, wall_x,
            forces,
        )
        pushed += on_piston
        resisted += on_wall
        velocities[i, 0] += h * fx * inv_masses[i]
        velocities[i, 1] += h * fy * inv_masses[i]
        if go_on:
            moved = _kick_drift_grain(i, positions, velocities, fx, fy, inv_masses, h, dt,
                                      width, reference)
            largest = max(largest, moved)
    return pushed, resisted, math.sqrt(largest)


@nb.njit(cache=True)
def verlet_steps(
    positions, velocities, forces, inv_masses, radii, width, alpha, form,
    reference, skin, x_lo, x_hi, cell_size, pairs, count, threads,
    t0, dt, steps, u_p, amplitude, wavenumber, wall_x, damping, piston_force, dissipation,
):
    """Advance `steps` velocity-Verlet steps from time t0; forces must hold F(t0) on entry,
    and hold F(t0 + steps dt) on return, with the velocities at that time.

    The piston face sits at u_p t.  Returns (count, piston_force, dissipation, wall_force,
    work, dissipated, rebuilds): the number of listed pairs after the last rebuild, or -1 if
    they overflowed the table (the state is then mid-step and the run cannot go on);
    piston_force, dissipation and wall_force at the last step (the first two carry the
    trapezoid rule into the next call); the work done by the piston and the energy dissipated
    over these steps (trapezoid rule).  `threads`: see `forces.force_buffers`.
    """
    buffers = force_buffers(positions.shape[0], pairs.shape[1], threads)
    h = 0.5 * dt
    wall_force = 0.0
    work = 0.0
    dissipated = 0.0
    rebuilds = 0
    moved = _kick_drift(positions, velocities, forces, inv_masses, h, dt, width, reference)
    for s in range(steps):
        if moved > 0.5 * skin:
            count = rebuild_verlet_lists(
                positions, reference, radii, width, skin, x_lo, x_hi, cell_size, pairs
            )
            if count < 0:
                return -1, piston_force, dissipation, wall_force, work, dissipated, rebuilds
            rebuilds += 1
        if damping > 0.0:
            pair_total, new_dissipation = pair_forces(
                positions, velocities, radii, pairs, count, width, alpha, form, damping, buffers
            )
        else:
            pair_total, new_dissipation = pair_forces(
                positions, None, radii, pairs, count, width, alpha, form, 0.0, buffers
            )
        new_force, wall_force, moved = _close_step(
            positions, velocities, forces, inv_masses, radii, pair_total, alpha, form,
            u_p * (t0 + (s + 1) * dt), amplitude, wavenumber, wall_x, h, dt, width, reference,
            s + 1 < steps,
        )
        work += 0.5 * (piston_force + new_force) * u_p * dt
        dissipated += 0.5 * (dissipation + new_dissipation) * dt
        piston_force = new_force
        dissipation = new_dissipation
    return count, piston_force, dissipation, wall_force, work, dissipated, rebuilds


FIELD_ATTRS = {
    "velocity_x": ("y-averaged longitudinal grain velocity u(x, t)", "v_g"),
    "overlap": ("mean grain-grain contact overlap delta(x, t)", "diameter"),
    "stress_xx": ("contact (virial) stress sigma_xx, positive in compression", "E*"),
    "kinetic_energy": ("kinetic energy per grain", "E* diameter^2"),
    "potential_energy": ("contact potential energy per grain", "E* diameter^2"),
    "grains": ("number of grains with centre in the bin", "1"),
    "contacts": ("number of grain-grain contact ends in the bin", "1"),
}
SERIES_ATTRS = {
    "piston_position": ("piston position u_P t", "diameter"),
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


class _Recorder:
    """Accumulates frames of binned fields and global series."""

    def __init__(self, packing, bin_width):
        self.edges = np.arange(0.0, packing.length + bin_width, bin_width)
        self.centres = 0.5 * (self.edges[1:] + self.edges[:-1])
        self.area = bin_width * packing.width
        self.fields = {name: [] for name in FIELD_ATTRS}
        self.series = {name: [] for name in SERIES_ATTRS}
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
            values = {
                "velocity_x": velocity,
                "overlap": np.bincount(which, weights=overlap_sum, minlength=nbins) / ends,
                "stress_xx": np.bincount(which, weights=virial[:, 0], minlength=nbins) / self.area,
                "kinetic_energy": per_grain(0.5 * masses * (velocities**2).sum(axis=1)),
                "potential_energy": per_grain(energy),
                "grains": grains,
                "contacts": ends,
            }
        for name, value in values.items():
            self.fields[name].append(value)
        self._arrivals(t, velocities[:, 0], 0.5 * u_p)
        front = front_position(self.centres, velocity, u_p)
        totals = dict(totals, front_position_online=front)
        for name in SERIES_ATTRS:
            self.series[name].append(totals[name])
        self.times.append(t)
        return front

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
        for name, (long_name, units) in SERIES_ATTRS.items():
            data[name] = ("time", np.array(self.series[name], dtype=float), {"long_name": long_name, "units": units})
        data["initial_position"] = (("grain", "component"), self.initial_positions,
                                    {"long_name": "grain centre (x, y) at t = 0", "units": "diameter"})
        data["arrival_time"] = ("grain", self.arrival, {
            "long_name": "time the grain's x velocity first reached u_P / 2 (NaN: never)",
            "units": "diameter / v_g"})
        return xr.Dataset(data, coords=coords)


def _overlaps(positions, radii, contacts, piston, wall_x):
    """Largest overlap of any contact, grain-grain (`contacts` = (i, j, overlap) of
    `forces.contact_pairs`) or with either wall, and the largest overlap relative to the radius
    of the smaller body in its contact (a wall counts as infinitely large): above 1 a grain's
    centre has passed into the other body.  piston = (x, amplitude, wavenumber)."""
    first, second, overlap = contacts
    gap = positions[:, 0] - piston[0]
    for i in np.flatnonzero(gap < radii):  # only these can touch the face
        gap[i] = piston_contact(positions[i, 0], positions[i, 1], *piston)[0]
    wall = np.maximum(radii - gap, radii - (wall_x - positions[:, 0]))
    largest = max(overlap.max(initial=0.0), wall.max())
    relative = max((overlap / np.minimum(radii[first], radii[second])).max(initial=0.0),
                   (wall / radii).max())
    return largest, relative


def _contacts(positions, packing, nl):
    return contact_pairs(positions, packing.radii, nl.pairs, nl.n_pairs, packing.width,
                         packing.alpha, packing.form)[:3]


def run_piston(packing, params, delta0=None, log=None):
    """Drive a piston into `packing` (at rest) and return an xarray Dataset of the run.

    delta0 is the packing's mean overlap (measured if None).  The dataset holds the binned
    fields over (time, x), the series over time, full snapshots over (snapshot, grain), and the
    parameters as attributes.
    """
    check_alpha(packing.alpha)
    if packing.width < 2.0 * packing.radii.max() + params.skin:
        raise ValueError(
            f"width={packing.width!r} is not allowed; a grain would touch its own periodic image "
            f"(need W >= {2.0 * packing.radii.max() + params.skin:.3f})"
        )
    positions = packing.positions.copy()
    velocities = np.zeros_like(positions)
    masses = packing.masses
    inv_masses = 1.0 / masses
    n = packing.n
    amplitude = params.amplitude
    wavenumber = 2.0 * np.pi / params.wavelength
    wall_x = packing.length
    nl = VerletList(packing.radii, packing.width, -amplitude - 1.0, wall_x + 1.0, skin=params.skin)
    nl.build(positions)
    forces = np.zeros_like(positions)

    def observables(t):
        return contact_observables(
            positions, packing.radii, nl.pairs, nl.n_pairs, packing.width, packing.alpha,
            packing.form, params.u_p * t, amplitude, wavenumber, wall_x,
        )

    obs0 = observables(0.0)
    if delta0 is None:
        delta0 = float(obs0[4].sum() / max(obs0[2].sum(), 1))
    initial_max = _overlaps(positions, packing.radii, _contacts(positions, packing, nl),
                            (0.0, amplitude, wavenumber), wall_x)[0]
    grains = (packing.alpha, packing.form)
    v_front, delta_s = expected_front(delta0, params.u_p, *grains)
    dt = params.dt or time_step(
        packing.radii, expected_max_overlap(delta0, params.u_p, initial_max, *grains),
        params.dt_factor, *grains,
    )
    t_expected = params.stop_fraction * packing.length / v_front
    frame_interval = params.frame_interval or t_expected / params.frames
    steps_per_frame = max(1, int(round(frame_interval / dt)))
    t_max = params.t_max or 4.0 * t_expected
    piston_force, _, dissipation = compute_forces(
        positions, velocities, packing.radii, nl.pairs, nl.n_pairs, packing.width,
        packing.alpha, packing.form, 0.0, amplitude, wavenumber, wall_x, params.damping, forces,
        force_buffers(packing.n, nl.pairs.shape[1], nb.get_num_threads()),
    )
    K0 = 0.0
    U0 = float(obs0[0].sum())
    recorder = _Recorder(packing, params.bin_width)
    totals = dict(piston_position=0.0, piston_force=piston_force, wall_force=0.0,
                  kinetic_total=K0, potential_total=U0, work=0.0, dissipated=0.0,
                  energy_error=0.0, max_overlap=initial_max)
    recorder.record(0.0, positions, velocities, masses, obs0, totals, params.u_p)
    snapshots = []
    pending = sorted(params.snapshot_fronts)
    t = 0.0
    step = 0
    work = 0.0
    dissipated = 0.0
    rebuilds = 0
    wall_start = time.perf_counter()
    last_log = wall_start
    stop_reason = "t_max"
    while t < t_max:
        count, piston_force, dissipation, wall_force, dw, dd, nb_ = verlet_steps(
            positions, velocities, forces, inv_masses, nl.radii, packing.width, packing.alpha,
            packing.form, nl.reference, nl.skin, nl.x_lo, nl.x_hi, nl.cell_size, nl.pairs,
            nl.n_pairs, nb.get_num_threads(), t, dt, steps_per_frame, params.u_p, amplitude, wavenumber,
            wall_x, params.damping, piston_force, dissipation,
        )
        if count < 0:
            raise SimulationError(
                f"the Verlet list overflowed at step {step}: grains are packed far denser than "
                f"expected; lower u_p or the time step (dt={dt:.3g})"
            )
        nl.n_pairs = count
        step += steps_per_frame
        t = step * dt
        work += dw
        dissipated += dd
        rebuilds += nb_
        nl.ensure_room(positions)
        obs = observables(t)
        if not np.all(np.isfinite(positions)) or not np.all(np.isfinite(velocities)):
            raise SimulationError(
                f"NaN or infinite positions at step {step} (t={t:.4g}); the integration blew "
                f"up: lower dt_factor (now {params.dt_factor}) or set a smaller dt (now {dt:.3g})"
            )
        max_overlap, relative = _overlaps(positions, packing.radii, _contacts(positions, packing, nl),
                                          (params.u_p * t, amplitude, wavenumber), wall_x)
        if relative > 1.0:
            raise SimulationError(
                f"an overlap reached {relative:.3g} times the radius of the smaller grain of its "
                f"contact at step {step} (t={t:.4g}; largest overlap {max_overlap:.3g}): a grain's "
                f"centre passed into its neighbour; the piston is too fast for the contact law or "
                f"the time step too long: lower u_p, or dt (now {dt:.3g})"
            )
        K = float(0.5 * np.sum(masses * (velocities**2).sum(axis=1)))
        U = float(obs[0].sum())
        error = budget_error(K - K0, U - U0, dissipated, work)
        scale = max(work, abs(K - K0) + abs(U - U0))
        totals = dict(piston_position=params.u_p * t, piston_force=piston_force,
                      wall_force=wall_force, kinetic_total=K,
                      potential_total=U, work=work, dissipated=dissipated,
                      energy_error=error, max_overlap=max_overlap)
        front = recorder.record(t, positions, velocities, masses, obs, totals, params.u_p)
        judged = error if past_startup(front, packing.length) else error * scale / (work + U0)
        if abs(judged) > params.energy_tolerance:
            raise SimulationError(
                f"energy budget error {error:.3g} exceeds energy_tolerance="
                f"{params.energy_tolerance:g} at step {step} (t={t:.4g}); lower dt_factor "
                f"(now {params.dt_factor}) or dt (now {dt:.3g})"
            )
        while pending and np.isfinite(front) and front >= pending[0] * packing.length:
            snapshots.append(_snapshot(t, positions, velocities, packing, obs))
            pending.pop(0)
        now = time.perf_counter()
        if log and now - last_log > params.progress_seconds:
            last_log = now
            progress = (front if np.isfinite(front) else 0.0) / (params.stop_fraction * packing.length)
            elapsed = now - wall_start
            left = f"about {elapsed * (1 / progress - 1):.0f} s left" if progress > 0.02 else "time left unknown yet"
            log(f"step {step} t={t:.4g} front={front:.2f} of {packing.length:.1f} "
                f"({100 * progress:.0f} %), energy error {error:.1e}, {left}")
        if np.isfinite(front) and front >= params.stop_fraction * packing.length:
            stop_reason = "front reached stop_fraction"
            break
    wall_time = time.perf_counter() - wall_start
    ds = recorder.dataset()
    if snapshots:
        ds = ds.merge(_snapshot_dataset(snapshots))
    ds["radius"] = ("grain", packing.radii, {"long_name": "grain radius", "units": "diameter"})
    ds.attrs.update({
        **{f"param_{k}": _attr(v) for k, v in asdict(params).items()},
        "u_p": params.u_p, "dt": dt, "steps": step, "steps_per_frame": steps_per_frame,
        "delta0": delta0, "n_grains": n, "box_width": packing.width, "box_length": packing.length,
        "alpha": packing.alpha, "prefactor_form": packing.prefactor_form,
        "expected_front_speed": v_front, "expected_delta_s": delta_s,
        "stop_reason": stop_reason, "verlet_rebuilds": rebuilds, "wall_time_s": wall_time,
        "ns_per_particle_step": 1e9 * wall_time / max(step * n, 1),
    })
    if log:
        log(f"done: {step} steps in {wall_time:.1f} s ({ds.attrs['ns_per_particle_step']:.1f} ns "
            f"per particle-step), stop: {stop_reason}")
    return ds


def budget_error(kinetic_change, potential_change, dissipated, work):
    """Energy budget error dK + dU + D - W, relative to the energy that changed hands: the
    larger of W and |dK| + |dU| (0 when nothing has moved).

    Not relative to W + U0: a weak wave's W is a few percent of the packing's stored energy U0,
    and an error measured against U0 would hide a budget that is wrong by as much as the wave's
    own energy.  |dK| + |dU| takes over where grains move before the piston does work (a curved
    face starts recessed, releasing the grains that touched the flat wall)."""
    error = kinetic_change + potential_change + dissipated - work
    scale = max(work, abs(kinetic_change) + abs(potential_change))
    return error / scale if scale > 0.0 else 0.0


def _attr(value):
    if value is None:
        return "none"
    if isinstance(value, tuple | list):
        return np.asarray(value, dtype=float)
    return value


def _snapshot(t, positions, velocities, packing, obs):
    virial = obs[1]
    pressure = 0.5 * (virial[:, 0] + virial[:, 1]) / (np.pi * packing.radii**2)
    return t, positions.copy(), velocities.copy(), pressure


def _snapshot_dataset(snapshots):
    times = np.array([s[0] for s in snapshots])
    return xr.Dataset({
        "snapshot_position": (("snapshot", "grain", "component"), np.array([s[1] for s in snapshots]),
                              {"long_name": "grain centre (x, y)", "units": "diameter"}),
        "snapshot_velocity": (("snapshot", "grain", "component"), np.array([s[2] for s in snapshots]),
                              {"long_name": "grain velocity (x, y)", "units": "v_g"}),
        "snapshot_pressure": (("snapshot", "grain"), np.array([s[3] for s in snapshots]),
                              {"long_name": "grain pressure: trace of its virial / (2 pi R_i^2)", "units": "E*"}),
    }, coords={"snapshot_time": ("snapshot", times, {"long_name": "time of the snapshot", "units": "diameter / v_g"})})
