"""Quasi-static uniaxial compression of a packing along x: the states a piston would leave
behind it if it moved infinitely slowly, the packing's own static response to the strain a
shock imposes.

Two protocols.  The incremental path compresses the last relaxed state affinely along x to the
next strain (x and the box length L scaled by (1 - eps_k) / (1 - eps_(k-1)), i.e. one wall
moved in by eps L with the grains following it uniformly), then FIRE relaxes it between the
fixed walls to the packing tolerance (`packing.relax`): each state carries the history of the
steps before it.  The jump path applies each strain to the initial packing in one affine step
and relaxes that: like a front's material it goes from rest to its strain at once (though
cold), and its states do not depend on the other strains.  The same strains applied to the initial packing with no
relaxation give the affine path, for reference: it is what a chain-like, non-rearranging
material would do.  Reduced units (`jamshock.units`); strain eps = 1 - L / L0.

With friction, each affine step also loads the contacts' springs with their tangential
displacement (`modulus.strained_along_x`), and the relaxation keeps Coulomb's law
(`packing.relax` with friction): the path then depends on the springs the packing starts with
(none for a frictionless packing with friction switched on, its own for one made with
friction) and, incremental, on every step before.  The energies are the normal contacts' only,
and the affine reference stays frictionless (no springs).
"""

import time
from dataclasses import dataclass

import numpy as np

from ..md.observables import contact_observables, contact_pairs
from .modulus import strained_along_x
from .packing import mechanical_state, relax


@dataclass
class UniaxialPath:
    """A packing's quasi-static path (arrays over strain, shape (S,)), freud-style.

    strain               eps = 1 - L / L0 of each state
    stress_xx            sigma_xx of the relaxed state: pair virial plus walls over W L (E*,
                         positive in compression)
    wall_stress          force of the grains on the left wall per width (E*): sigma_xx again,
                         from the boundary instead of the bulk, for the equilibrium check
    overlap              mean grain-grain contact overlap (diameter)
    contact_number       Z of the non-rattlers, wall contacts included
    energy               contact energy per grain (E* diameter^2)
    residual             max |F_i| of the non-rattlers over the mean contact force
    iterations           FIRE iterations of the step's relaxation
    contacts_made, contacts_broken  grain-grain contacts that exist in this relaxed state
                         and not in the last one, and the reverse (the first step counts
                         against the initial packing)
    relaxation_energy    energy per grain that the step's relaxation released: the
                         affinely compressed last state's minus this one's (E* diameter^2)
    stress_xx_affine, overlap_affine, energy_affine  the same strain applied affinely to the
                         initial packing, not relaxed
    initial              PackingState of the uncompressed packing
    initial_energy       its contact energy per grain
    """

    strain: np.ndarray
    stress_xx: np.ndarray
    wall_stress: np.ndarray
    overlap: np.ndarray
    contact_number: np.ndarray
    energy: np.ndarray
    residual: np.ndarray
    iterations: np.ndarray
    contacts_made: np.ndarray
    contacts_broken: np.ndarray
    relaxation_energy: np.ndarray
    stress_xx_affine: np.ndarray
    overlap_affine: np.ndarray
    energy_affine: np.ndarray
    initial: object
    initial_energy: float


def energy_per_grain(packing, nl):
    """Contact energy (grain-grain and walls) per grain of a packing, E* diameter^d."""
    energy = contact_observables(packing.positions, packing.radii, nl.pairs, nl.n_pairs,
                                 packing.width, packing.depth, packing.alpha, packing.form,
                                 0.0, 0.0, 0.0, packing.length, None)[0]
    return float(energy.sum() / packing.n)


def contact_set(packing, nl):
    """The grain-grain contacts of a packing as a set of keys i N + j, i < j."""
    first, second, _, _ = contact_pairs(packing.positions, packing.radii, nl.pairs, nl.n_pairs,
                                        packing.width, packing.depth, packing.alpha, packing.form)
    low, high = np.minimum(first, second), np.maximum(first, second)
    return set((low.astype(np.int64) * packing.n + high).tolist())


PROTOCOLS = ("incremental", "jump")


def uniaxial_path(packing, strains, tolerance, log=None, at_state=None, protocol="incremental",
                  friction=None):
    """The quasi-static path of `packing` through increasing `strains` (S,), each state
    relaxed to residual `tolerance`, by `protocol` (one of PROTOCOLS; contacts made and broken
    and the relaxation energy count from the last state for "incremental", from the initial
    packing for "jump"), with Coulomb friction if `friction` (a `friction.GrainFriction`) is
    given.  The packing itself is left as it was.  at_state(k,
    relaxed Packing, its PackingState), if given, is called at every state, which it must leave
    as it is (the next step starts from it).  Returns UniaxialPath."""
    strains = np.asarray(strains, dtype=float)
    if strains.ndim != 1 or not strains.size or np.any(np.diff(strains) <= 0) or strains[0] <= 0 or strains[-1] >= 1:
        raise ValueError("strains must increase strictly within (0, 1)")
    if protocol not in PROTOCOLS:
        raise ValueError(f"protocol={protocol!r} is not one of {PROTOCOLS}")
    nl = packing.neighbor_list(history_rows=0 if friction is None else packing.dimension + 1)
    initial = mechanical_state(packing, nl, friction)
    initial_energy = energy_per_grain(packing, nl)
    contacts = contact_set(packing, nl)
    rows = []
    state, previous = packing, 0.0
    start = time.perf_counter()
    for k, strain in enumerate(strains):
        affine = packing.rescaled(1.0 - strain, 1.0)
        affine_nl = affine.neighbor_list()
        affine_state = mechanical_state(affine, affine_nl)
        factor = (1.0 - strain) / (1.0 - previous)
        # the frictionless step scales by the factor itself: 1 - (1 - factor) can differ from
        # it in the last bit, and the default's paths keep their numbers
        state, springs = (state.rescaled(factor, 1.0), None) if friction is None else \
            strained_along_x(state, 1.0 - factor, friction)
        before = energy_per_grain(state, state.neighbor_list())
        relaxed, iterations, _ = relax(state, tolerance, max(initial.mean_overlap, affine_state.mean_overlap),
                                       friction=friction, neighbor_list=springs)
        nl = state.neighbor_list()
        now = contact_set(state, nl)
        energy = energy_per_grain(state, nl)
        rows.append(dict(
            strain=strain, stress_xx=relaxed.stress[0], wall_stress=relaxed.left_wall_force / state.cross_section,
            overlap=relaxed.mean_overlap, contact_number=relaxed.contact_number, energy=energy,
            residual=relaxed.residual, iterations=iterations, contacts_made=len(now - contacts),
            contacts_broken=len(contacts - now), relaxation_energy=before - energy,
            stress_xx_affine=affine_state.stress[0], overlap_affine=affine_state.mean_overlap,
            energy_affine=energy_per_grain(affine, affine_nl),
        ))
        if log:
            spent = time.perf_counter() - start
            log(f"step {k + 1} of {strains.size} ({spent:.0f} s, about {spent / (k + 1) * (strains.size - k - 1):.0f} s "
                f"left), strain {strain:.3e}: sigma_xx={relaxed.stress[0]:.4e} (affine {affine_state.stress[0]:.4e}) "
                f"Z={relaxed.contact_number:.3f} residual={relaxed.residual:.1e} iterations={iterations} "
                f"contacts +{len(now - contacts)} -{len(contacts - now)}")
        if at_state:
            at_state(k, state, relaxed)
        if protocol == "incremental":
            contacts, previous = now, strain
        else:
            state = packing
    columns = {name: np.array([row[name] for row in rows]) for name in rows[0]}
    return UniaxialPath(**columns, initial=initial, initial_energy=initial_energy)
