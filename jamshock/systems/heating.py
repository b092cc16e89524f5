"""A relaxed packing heated at fixed strain: the thermal stress of a vibrating packing.

The grains of a relaxed state get random velocities (Gaussian, zero total momentum, scaled to
a chosen energy per grain, the heat) and move by velocity Verlet between the fixed walls with
no damping (NVE).  After the first `settle` fraction of the run, the contact and kinetic
stress and the kinetic and potential energies are averaged over the rest; then the final
state is quenched by FIRE to the packing tolerance, to see whether the heat rearranged it.

Hertzian contacts are anharmonic: a vibrating packing pushes harder on its walls than the same
packing at rest, by Gamma times the heat per area (a Mie–Grüneisen thermal stress; `gruneisen`
below).  Reduced units (`jamshock.units`): stress in E*, energies in E* diameter^2 per grain.
"""

from dataclasses import dataclass

import numba
import numpy as np

from ..md.forces import compute_forces, force_buffers
from ..md.integrator import Grains, Walls, verlet_steps
from ..md.observables import contact_observables, kinetic_energies
from .compression import contact_set
from .packing import mechanical_state, relax


@dataclass
class HeatedState:
    """One relaxed state heated at its strain, freud-style (time averages over the sampled
    part of the run; per grain means divided by N).

    heat               energy per grain above the relaxed state's, K + U - U_cold: conserved
    kinetic            kinetic energy per grain
    potential          contact energy per grain above the relaxed state's
    stress_xx          sigma_xx: contact virial plus sum m v_x^2, over W L (E*)
    stress_xx_error    its standard error over 10 blocks of samples
    wall_stress        force of the grains on the fixed right wall per width (E*)
    cold_stress_xx     sigma_xx of the relaxed state (E*)
    thermal_stress     stress_xx - cold_stress_xx
    gruneisen          Gamma = thermal_stress (W L / N) / heat
    energy_drift       |E(end) - E(start)| / (N heat): the integrator's error
    quench_stress_xx   sigma_xx of the final state quenched by FIRE (E*)
    contacts_changed   grain-grain contacts of the quenched state not in the relaxed one, plus
                       the reverse: 0 where the heat left the structure as it was
    """

    heat: float
    kinetic: float
    potential: float
    stress_xx: float
    stress_xx_error: float
    wall_stress: float
    cold_stress_xx: float
    thermal_stress: float
    gruneisen: float
    energy_drift: float
    quench_stress_xx: float
    contacts_changed: int


def random_velocities(masses, energy, rng, directions=(0, 1), dimension=2):
    """Gaussian velocities (N, d) on the components `directions` (0: x, 1: y, 2: z), with zero
    total momentum and total kinetic energy `energy` (E* diameter^d)."""
    velocities = np.zeros((masses.size, dimension))
    for d in directions:
        velocities[:, d] = rng.normal(size=masses.size) / np.sqrt(masses)
        velocities[:, d] -= np.sum(masses * velocities[:, d]) / masses.sum()
    return velocities * np.sqrt(energy / kinetic_energies(masses, velocities).sum())


def heat(packing, heat_per_grain, dt, duration, tolerance, samples=200, settle=0.5, seed=0,
         directions=None, drift_tolerance=1e-2):
    """Heat the relaxed `packing` (left as it was) by `heat_per_grain` of random kinetic energy
    and run it for `duration` (diameter / v_g) at time step `dt`, sampled `samples` times;
    quench the final state to residual `tolerance`.  directions: the velocity components that
    get heat (default all; a chain along x: (0,)).  An energy drift above `drift_tolerance` of the heat
    raises RuntimeError naming the time step.  Returns HeatedState."""
    positions = packing.positions.copy()
    masses = packing.masses
    n, width, depth, length = packing.n, packing.width, packing.depth, packing.length
    directions = range(packing.dimension) if directions is None else directions
    velocities = random_velocities(masses, heat_per_grain * n, np.random.default_rng(seed), directions,
                                   packing.dimension)
    nl = packing.neighbor_list(-1.0, length + 1.0)
    forces = np.zeros_like(positions)
    grains = Grains(positions, velocities, forces, nl.radii, 1.0 / masses)
    law = packing.contact_law()
    walls = Walls(0.0, 0.0, 0.0, float(length))
    threads = numba.get_num_threads()
    piston_force, _, _ = compute_forces(positions, velocities, packing.radii, nl.pairs, nl.n_pairs, width,
                                        depth, packing.alpha, packing.form, 0.0, 0.0, 0.0, length, 0.0,
                                        forces, force_buffers(n, packing.dimension, nl.pairs.shape[1], threads),
                                        None, 0.0)

    def energies_and_virial():
        obs = contact_observables(positions, packing.radii, nl.pairs, nl.n_pairs, width, depth,
                                  packing.alpha, packing.form, 0.0, 0.0, 0.0, length, None)
        return float(kinetic_energies(masses, velocities).sum()), float(obs[0].sum()), float(obs[1][:, 0].sum())

    kinetic0, cold, _ = energies_and_virial()
    cold_state = mechanical_state(packing)
    steps = max(1, int(round(duration / samples / dt)))
    rows = []
    t = 0.0
    for _ in range(samples):
        count, piston_force, _, wall_force, _, _, _ = verlet_steps(
            grains, width, depth, law, walls, nl.table(), nl.n_pairs, threads, t, dt, steps, piston_force, 0.0, None)
        if count < 0:
            raise RuntimeError(f"the Verlet list overflowed while heating: lower the heat or the time step (dt={dt:.3g})")
        nl.n_pairs = count
        nl.ensure_room(positions)
        t += steps * dt
        kinetic, potential, virial_xx = energies_and_virial()
        rows.append((kinetic, potential, virial_xx + float(np.sum(masses * velocities[:, 0] ** 2)), wall_force))
    kinetic, potential, stress, wall = np.array(rows[int(settle * samples):]).T
    drift = abs(rows[-1][0] + rows[-1][1] - kinetic0 - cold) / (n * heat_per_grain)
    if drift > drift_tolerance:
        raise RuntimeError(f"the heated state's energy drifted by {drift:.2g} of the heat (tolerance "
                           f"{drift_tolerance:g}): lower the time step (dt={dt:.3g})")
    area = packing.volume
    blocks = np.array([b.mean() for b in np.array_split(stress / area, 10)])
    quenched = packing.replaced(positions.copy())
    state, _, _ = relax(quenched, tolerance, max(cold_state.mean_overlap, 1e-12))
    changed = contact_set(quenched, quenched.neighbor_list()) ^ contact_set(packing, packing.neighbor_list())
    cold_stress = float(cold_state.stress[0])
    thermal = float(stress.mean() / area - cold_stress)
    return HeatedState(
        heat=float(heat_per_grain), kinetic=float(kinetic.mean() / n), potential=float(potential.mean() - cold) / n,
        stress_xx=float(stress.mean() / area), stress_xx_error=float(blocks.std(ddof=1) / np.sqrt(blocks.size)),
        wall_stress=float(wall.mean() / packing.cross_section), cold_stress_xx=cold_stress, thermal_stress=thermal,
        gruneisen=thermal * (area / n) / heat_per_grain, energy_drift=float(drift),
        quench_stress_xx=float(state.stress[0]), contacts_changed=len(changed),
    )
