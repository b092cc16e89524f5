"""The shocked material of a run, quenched at its own strain: what structure a front leaves.

A snapshot of a piston run (positions, velocities) is taken mid-box.  The grains between the
piston and `margin` diameters behind the front are the shocked material; the piston and every
grain beyond that cut are held in place (the cut's grains act as a rough wall at the shocked
density), and FIRE takes the heat out of the shocked grains (`md.fire`, frozen grains).  Their
volume does not change, so the quenched state is the shocked structure at its own strain with
no heat: its stress, set against the relaxed path's at that strain, is the structural part of
the front's excess stress, and the run's stress less it the thermal part.

The quenched material's strain is its own, measured from the grains' initial positions: the
material now between the piston and the cut filled, at rest, the length from the piston's start
to the initial position of the grains at the cut.  It comes out a few per cent below the
front's u_P / v_S, as the material just behind the cut is still rising through the front.  Reduced
units (`jamshock.units`).
"""

from dataclasses import dataclass

import numba
import numpy as np

from ..md.fire import minimise
from ..md.forces import compute_forces, force_buffers
from ..md.observables import contact_pairs
from .compression import energy_per_grain
from .packing import fire_parameters


@dataclass
class QuenchedState:
    """The quenched shocked material of one snapshot and its control (scalars).

    front             front position in the snapshot: the far edge of the last bin whose mean
                      v_x is at least u_P / 2 (diameters from the piston)
    grains            shocked grains quenched (between the piston and front - margin)
    strain            the quenched material's strain, 1 - (its length) / (its length at rest)
    stress_xx         force of the quenched grains on the piston per width (E*): sigma_xx of the
                      quenched structure, uniform across it at equilibrium
    control_stress    the same for the control: the same grains taken from rest, compressed
                      affinely to `strain` in one step between the same piston and frozen
                      grains, and relaxed (the jump protocol's state of this very material)
    snapshot_stress   the piston's force per width in the snapshot, before the quench (E*)
    residual          the larger of the two relaxations' max |F_i| over their mean contact force
    iterations        FIRE iterations of the quench
    contacts_differing  contacts between quenched grains in one of the two relaxed structures,
                      quenched and control, and not in the other
    contacts          contacts between quenched grains in the quenched structure
    fluctuation_energy  kinetic energy per quenched grain in the snapshot about their mean
                      velocity (E* diameter^2)
    released_energy   contact energy per quenched grain that the quench released (E* diameter^2):
                      with fluctuation_energy, the heat the quench took out of the material
    area              area per quenched grain, W (cut - piston) / grains (diameter^2)
    """

    front: float
    grains: int
    strain: float
    stress_xx: float
    control_stress: float
    snapshot_stress: float
    residual: float
    iterations: int
    contacts_differing: int
    contacts: int
    fluctuation_energy: float
    released_energy: float
    area: float


def front_position(x, v_x, u_p, bin_width=1.0):
    """The front of a snapshot: x (N,) from the piston, v_x (N,); the far edge of the last bin
    of `bin_width` whose mean v_x reaches u_P / 2 (diameters)."""
    bins = np.floor(x / bin_width).astype(np.int64)
    bins = np.clip(bins, 0, None)
    count = np.bincount(bins)
    speed = np.bincount(bins, weights=v_x) / np.maximum(count, 1)
    moving = np.flatnonzero((count > 0) & (speed >= 0.5 * u_p))
    if not moving.size:
        raise ValueError("no bin of the snapshot moves at u_P / 2: the front has not formed")
    return float((moving.max() + 1) * bin_width)


def _piston_force(packing, nl):
    forces = np.zeros_like(packing.positions)
    left, _, _ = compute_forces(packing.positions, None, packing.radii, nl.pairs, nl.n_pairs, packing.width,
                                packing.depth, packing.alpha, packing.form, 0.0, 0.0, 0.0, packing.length,
                                0.0, forces, force_buffers(packing.n, packing.dimension, nl.pairs.shape[1],
                                                           numba.get_num_threads()),
                                None, 0.0)
    return float(left), forces


def _contacts(packing, nl, mobile):
    """The contacts between `mobile` grains (keys i N + j, i < j), their mean force and overlap."""
    first, second, overlap, force = contact_pairs(packing.positions, packing.radii, nl.pairs, nl.n_pairs,
                                            packing.width, packing.depth, packing.alpha, packing.form)
    inside = mobile[first] & mobile[second]
    low, high = np.minimum(first, second)[inside], np.maximum(first, second)[inside]
    return (set((low.astype(np.int64) * packing.n + high).tolist()), float(force[inside].mean()),
            float(overlap[inside].mean()))


def material_strain(x, initial_x, piston, cut, reach=1.0):
    """Strain of the material between the piston and `cut` (x positions now (N,), initial_x at
    rest (N,)): its length now over its length at rest, the initial position of the grains within
    `reach` of the cut (their mean displacement subtracted from the cut)."""
    near = np.abs(x - cut) < reach
    return float(1.0 - (cut - piston) / (cut - np.mean(x[near] - initial_x[near])))


def _relax_mobile(sample, frozen, mobile, tolerance, max_rounds):
    """FIRE on `sample` (in place) with the grains `frozen` held, until the residual of the
    `mobile` grains (max |F_i| over their mean contact force) is below tolerance.  Returns
    (piston stress, residual, iterations, contact set)."""
    nl = sample.neighbor_list()
    _, mean_force, overlap = _contacts(sample, nl, mobile)
    params = fire_parameters(sample, overlap)
    iterations = 0
    for _ in range(max_rounds):
        result = minimise(sample.positions, sample.radii, sample.width, sample.length, sample.contact_law(),
                          0.5 * tolerance * mean_force, params, neighbor_list=nl, frozen=frozen,
                          depth=sample.depth)
        iterations += result.iterations
        contacts, mean_force, _ = _contacts(sample, nl, mobile)
        residual = result.max_force / mean_force
        if residual <= tolerance:
            break
    return _piston_force(sample, nl)[0] / sample.cross_section, residual, iterations, contacts


def quench_behind_front(packing, positions, velocities, initial, piston, u_p, margin, tolerance, masses,
                        max_rounds=4):
    """Quench the shocked material of one snapshot, and its control.

    packing: the run's `Packing` at rest (radii, box, contact law); positions, velocities
    (N, 2) of the snapshot, initial (N, 2) the grains' positions at rest (the piston then at
    x = 0); piston: the piston's x at the snapshot; u_p: the piston speed; margin: the cut's
    distance behind the front (diameters); tolerance: the residual to reach (max |F_i| of the
    quenched grains over their mean contact force); masses (N,).  FIRE's step is set by the
    grains' mean overlap.  The control differs from the quench in the material's history
    only: the same grains, walls, frozen grains and volume, but reached from rest in one
    affine step, so the sample's own fluctuations and the rough wall of frozen grains cancel
    in their ratio.  Returns a QuenchedState."""
    shifted = positions.copy()
    shifted[:, 0] -= piston
    front = front_position(shifted[:, 0], velocities[:, 0], u_p)
    cut = front - margin
    mobile = shifted[:, 0] < cut
    if mobile.sum() < 10 * packing.cross_section:
        raise ValueError(f"only {int(mobile.sum())} grains lie between the piston and {margin} diameters behind the "
                         f"front at {front:.1f}: take the snapshot later or the margin smaller")
    frozen = np.flatnonzero(~mobile)
    strain = material_strain(positions[:, 0], initial[:, 0], piston, piston + cut)
    sample = packing.replaced(shifted, length=packing.length - piston)
    snapshot = sample.neighbor_list()
    snapshot_stress = _piston_force(sample, snapshot)[0] / sample.cross_section
    hot = energy_per_grain(sample, snapshot) * sample.n
    stress, residual, iterations, quenched = _relax_mobile(sample, frozen, mobile, tolerance, max_rounds)
    released = (hot - energy_per_grain(sample, sample.neighbor_list()) * sample.n) / mobile.sum()
    control = packing.replaced(shifted.copy(), length=packing.length - piston)
    control.positions[mobile] = initial[mobile]
    control.positions[mobile, 0] *= 1.0 - strain
    control_stress, control_residual, _, jumped = _relax_mobile(control, frozen, mobile, tolerance, max_rounds)
    moving = velocities[mobile] - velocities[mobile].mean(axis=0)
    return QuenchedState(
        front=front, grains=int(mobile.sum()), strain=strain, stress_xx=stress, control_stress=control_stress,
        snapshot_stress=snapshot_stress, residual=float(max(residual, control_residual)), iterations=int(iterations),
        contacts_differing=len(quenched ^ jumped), contacts=len(quenched),
        fluctuation_energy=float(0.5 * (masses[mobile] * (moving**2).sum(axis=1)).sum() / mobile.sum()),
        released_energy=float(released), area=float(packing.cross_section * cut / mobile.sum()),
    )
