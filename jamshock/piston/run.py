"""Piston compression: velocity Verlet with a moving left wall, fields averaged over the
cross-section (y, and z in 3D) on the fly.

The packing starts at rest.  The piston face x_w(y, t) = u_P t + A (sin(2 pi y / lambda) - 1)
moves at constant u_P (its motion is prescribed: an infinitely massive piston), the right wall
is fixed, y (and z) periodic; in 3D the face is flat (A = 0).  Every frame the run records profiles along x (`recorder`), the
piston and wall forces, and the energy budget  W_piston = (K - K0) + (U - U0) + D  (D: dashpot
dissipation).  Frictional grains (`params.friction` > 0, `md.friction`) add their spins'
energy to K, their tangential springs' to U, and the sliding loss less the stiffness work to D.

With `drive_fraction` the piston stops at t_drive (x_w = u_P min(t, t_drive) + ...) and the
front coasts on: the fronts after the driving stops.

It stops by itself when the front (the u_P / 2 crossing of u(x)) passes `stop_fraction` of the
box length; once the piston has stopped, when no bin moves faster than `pulse_floor` u_P or
the pulse's edge (`online_front.pulse_edge`) passes `stop_fraction`; or at `t_max`.  NaNs, an
overlap beyond the radius of the smaller grain of its contact, or an energy budget error above
`energy_tolerance` stop it with a `SimulationError` saying what to change (`checks`).
"""

import math
import time
from dataclasses import asdict

import numba as nb
import numpy as np

from ..md.contact import check_alpha
from ..md.forces import FRICTIONAL_LAW, compute_forces, force_buffers
from ..md.friction import (
    SLIDING,
    STIFFNESS_WORK,
    frictional_state,
    mindlin_ratio,
    rotational_energies,
    spin_components,
    spring_energy,
)
from ..md.integrator import Grains, Walls, verlet_steps
from ..md.observables import contact_observables, kinetic_energies
from .checks import (
    SimulationError,
    budget_error,
    check_energy,
    check_finite,
    check_overlaps,
    largest_overlaps,
)
from .parameters import expected_front, expected_max_overlap, time_step
from .recorder import Recorder, grain_snapshot, snapshot_dataset


def run_piston(packing, params, delta0=None, log=None):
    """Drive a piston into `packing` (at rest) and return an xarray Dataset of the run.

    params: `parameters.PistonParameters`.  delta0 is the packing's mean overlap (measured if
    None).  The dataset holds the binned fields over (time, x), the series over time, full
    snapshots over (snapshot, grain), and the parameters as attributes.
    """
    check_alpha(packing.alpha)
    for name, extent in (("width", packing.width), ("depth", packing.depth)):
        if extent is not None and extent < 2.0 * packing.radii.max() + params.skin:
            raise ValueError(
                f"{name}={extent!r} is not allowed; a grain would touch its own periodic image "
                f"(need at least {2.0 * packing.radii.max() + params.skin:.3f})"
            )
    if packing.depth is not None and params.amplitude != 0.0:
        raise ValueError(f"amplitude={params.amplitude!r} is not allowed in 3D: the curved piston "
                         f"is a 2D study (its face is a function of y only); use 0")
    positions = packing.positions.copy()
    velocities = np.zeros_like(positions)
    masses = packing.masses
    inv_masses = 1.0 / masses
    n = packing.n
    amplitude = params.amplitude
    wavenumber = 2.0 * np.pi / params.wavelength
    wall_x = packing.length
    frictional = params.friction > 0.0
    if frictional and packing.alpha != 2.5:
        raise ValueError(f"friction={params.friction!r} with a packing of alpha={packing.alpha!r}: "
                         + FRICTIONAL_LAW)
    nl = packing.neighbor_list(-amplitude - 1.0, wall_x + 1.0, skin=params.skin,
                               history_rows=packing.dimension + 1 if frictional else 0)
    friction = None
    if frictional:
        friction = frictional_state(params.friction, mindlin_ratio(params.poisson_ratio), masses,
                                    packing.radii, packing.dimension, nl.pairs.shape[1])
    depth = packing.depth
    forces = np.zeros_like(positions)
    grains = Grains(positions, velocities, forces, nl.radii, inv_masses)
    law = packing.contact_law(params.damping)

    def observables(t):
        return contact_observables(
            positions, packing.radii, nl.pairs, nl.n_pairs, packing.width, depth, packing.alpha,
            packing.form, piston_position(t), amplitude, wavenumber, wall_x,
            None if friction is None else nl.history,
        )

    def with_history():
        # the list's history array is replaced when the table grows
        return None if friction is None else friction._replace(history=nl.history)

    drive_time = math.inf  # set below, once the front's expected speed is known

    def piston_position(t):
        return params.u_p * min(t, drive_time)

    obs0 = observables(0.0)
    if delta0 is None:
        delta0 = float(obs0[4].sum() / max(obs0[2].sum(), 1))
    initial_max = largest_overlaps(positions, packing.radii, nl.pairs, nl.n_pairs, packing.width,
                                   depth, 0.0, amplitude, wavenumber, wall_x)[0]
    contact = (packing.alpha, packing.form, packing.dimension)
    v_front, delta_s = expected_front(delta0, params.u_p, *contact)
    dt = params.dt or time_step(
        packing.radii, expected_max_overlap(delta0, params.u_p, initial_max, *contact),
        params.dt_factor, *contact,
    )
    t_expected = params.stop_fraction * packing.length / v_front
    if params.drive_fraction is not None:  # it stops when the front is expected there
        drive_time = params.drive_fraction * packing.length / v_front
    walls = Walls(float(params.u_p), float(amplitude), float(wavenumber), float(wall_x),
                  drive_time)
    frame_interval = params.frame_interval or t_expected / params.frames
    steps_per_frame = max(1, int(round(frame_interval / dt)))
    t_max = params.t_max or 4.0 * t_expected
    piston_force, _, dissipation = compute_forces(
        positions, velocities, packing.radii, nl.pairs, nl.n_pairs, packing.width, depth,
        packing.alpha, packing.form, 0.0, amplitude, wavenumber, wall_x, params.damping, forces,
        force_buffers(packing.n, packing.dimension, nl.pairs.shape[1], nb.get_num_threads(),
                      0 if friction is None else spin_components(packing.dimension)),
        with_history(), dt,
    )
    K0 = 0.0
    U0 = float(obs0[0].sum())
    recorder = Recorder(packing, params.bin_width, frictional)
    totals = dict(piston_position=0.0, piston_force=piston_force, wall_force=0.0,
                  kinetic_total=K0, potential_total=U0, work=0.0, dissipated=0.0,
                  energy_error=0.0, max_overlap=initial_max, rotational_total=0.0,
                  spring_total=0.0 if friction is None else spring_energy(with_history(), nl.n_pairs),
                  sliding_dissipated=0.0, stiffness_work=0.0)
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
    furthest = -np.inf  # the furthest the front has been
    while t < t_max:
        count, piston_force, dissipation, wall_force, dw, dd, nb_ = verlet_steps(
            grains, packing.width, depth, law, walls, nl.table(), nl.n_pairs, nb.get_num_threads(),
            t, dt, steps_per_frame, piston_force, dissipation, with_history(),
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
        check_finite(positions, velocities, step, t, dt, params.dt_factor)
        max_overlap, relative = largest_overlaps(positions, packing.radii, nl.pairs, nl.n_pairs,
                                                 packing.width, depth, piston_position(t), amplitude,
                                                 wavenumber, wall_x)
        check_overlaps(max_overlap, relative, step, t, dt)
        K = float(np.sum(kinetic_energies(masses, velocities)))
        U = float(obs[0].sum())
        lost = dissipated
        if friction is not None:
            rotational = float(rotational_energies(friction).sum())
            springs = spring_energy(with_history(), nl.n_pairs)
            K += rotational
            lost += friction.ledger[SLIDING] - friction.ledger[STIFFNESS_WORK]
        error = budget_error(K - K0, U - U0, lost, work)
        scale = max(work, abs(K - K0) + abs(U - U0))
        totals = dict(piston_position=piston_position(t), piston_force=piston_force,
                      wall_force=wall_force, kinetic_total=K,
                      potential_total=U, work=work, dissipated=dissipated,
                      energy_error=error, max_overlap=max_overlap)
        if friction is not None:
            totals.update(rotational_total=rotational, spring_total=springs,
                          sliding_dissipated=float(friction.ledger[SLIDING]),
                          stiffness_work=float(friction.ledger[STIFFNESS_WORK]))
        front = recorder.record(t, positions, velocities, masses, obs, totals, params.u_p)
        if np.isfinite(front):
            furthest = max(furthest, front)
        # once the piston has stopped the pulse's u_P / 2 crossing can vanish: the start-up is
        # over all the same, and the budget is judged on the energy moved
        check_energy(error, scale, U0, work, front if t <= drive_time else furthest, packing.length,
                     params.energy_tolerance, step, t, dt, params.dt_factor)
        while pending and np.isfinite(front) and front >= pending[0] * packing.length:
            snapshots.append(grain_snapshot(t, positions, velocities, packing, obs))
            pending.pop(0)
        now = time.perf_counter()
        if log and now - last_log > params.progress_seconds:
            last_log = now
            progress = (front if np.isfinite(front) else 0.0) / (params.stop_fraction * packing.length)
            elapsed = now - wall_start
            left = f"about {elapsed * (1 / progress - 1):.0f} s left" if progress > 0.02 else "time left unknown yet"
            log(f"step {step} t={t:.4g} front={front:.2f} of {packing.length:.1f} "
                f"({100 * progress:.0f} %), energy error {error:.1e}, {left}")
        if t <= drive_time and np.isfinite(front) and front >= params.stop_fraction * packing.length:
            stop_reason = "front reached stop_fraction"
            break
        if t > drive_time:
            height, _, edge = recorder.pulse()
            if height < params.pulse_floor * params.u_p:
                stop_reason = "pulse died"
                break
            if edge >= params.stop_fraction * packing.length:
                stop_reason = "pulse reached stop_fraction"
                break
    wall_time = time.perf_counter() - wall_start
    ds = recorder.dataset()
    if snapshots:
        ds = ds.merge(snapshot_dataset(snapshots))
    ds["radius"] = ("grain", packing.radii, {"long_name": "grain radius", "units": "diameter"})
    ds.attrs.update({
        **{f"param_{k}": _attr(v) for k, v in asdict(params).items()},
        "u_p": params.u_p, "dt": dt, "steps": step, "steps_per_frame": steps_per_frame,
        "delta0": delta0, "n_grains": n, "box_width": packing.width, "box_length": packing.length,
        **({} if depth is None else {"box_depth": depth}),
        "alpha": packing.alpha, "prefactor_form": packing.prefactor_form,
        "expected_front_speed": v_front, "expected_delta_s": delta_s,
        **({} if math.isinf(drive_time) else {"drive_time": drive_time}),
        "stop_reason": stop_reason, "verlet_rebuilds": rebuilds, "wall_time_s": wall_time,
        "ns_per_particle_step": 1e9 * wall_time / max(step * n, 1),
    })
    if log:
        log(f"done: {step} steps in {wall_time:.1f} s ({ds.attrs['ns_per_particle_step']:.1f} ns "
            f"per particle-step), stop: {stop_reason}")
    return ds


def _attr(value):
    """A parameter as a netCDF attribute: None as "none", sequences as float arrays."""
    if value is None:
        return "none"
    if isinstance(value, tuple | list):
        return np.asarray(value, dtype=float)
    return value
