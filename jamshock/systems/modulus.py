"""The uniaxial (P-wave) modulus M of a packing in the piston geometry, and its linear sound
speed c_M = sqrt(M / rho0): the speed a weak front has, and the scale of every u_P ratio."""

import math

import numba as nb
import numpy as np

from ..md.contact import contact_force, pair_prefactor
from ..md.friction import tangential_force
from ..md.neighbors import separation, squared_distance
from ..md.observables import pair_overlap
from .packing import relax


class NonlinearModulusError(RuntimeError):
    """No strain gave `uniaxial_modulus` a linear response: the packing's M is not defined."""


def uniaxial_modulus(packing, overlap_scale, strain=None, tolerance=1e-6, linearity=0.02,
                     max_halvings=6, friction=None):
    """P-wave modulus M = d sigma_xx / d epsilon_xx of a packing in the piston geometry.

    Compresses and stretches along x by +-strain (default delta0 / 20), re-minimises each and
    takes the central difference; then again at a quarter of that strain.  Near jamming a
    strain of delta0 / 20 can already rearrange the contacts (N = 2000 at delta0 = 1e-4: one
    packing in 8 gave c_M 30 % high), so the strain is quartered, up to max_halvings times,
    until the two differences agree within `linearity`.  The strain of the first contact change
    falls as 1/N: N = 4400 at delta0 = 1e-3 (seed 5, one thread) gave M = 7.23, 6.70, 4.66,
    7.37, 7.32 e-3 at delta0/20 and four quarterings of it, with Z changing between compression
    and extension down to 3e-6 (the same at FIRE residual 1e-8, so contact changes, not noise); the larger strain's, the less noisy,
    is returned (max_halvings = 0: one difference, unchecked).  friction: a
    `friction.GrainFriction` (None: frictionless): each strained state (`strained_along_x`)
    loads the contacts' springs with the strain's tangential displacement and is relaxed with
    friction, so stuck contacts carry the strain too.  Returns (M, c_M) with c_M =
    sqrt(M / rho0), rho0 = phi (grain density 1): the linear sound speed along x.  Raises
    NonlinearModulusError (a RuntimeError) if no strain gives a linear response.
    """
    strain = overlap_scale / 20.0 if strain is None else strain

    def central_difference(step):
        sigma = []
        for sign in (1.0, -1.0):
            strained, nl = strained_along_x(packing, sign * step, friction)
            state, _, _ = relax(strained, tolerance, overlap_scale, friction=friction,
                                neighbor_list=nl)
            sigma.append(state.stress[0])
        return (sigma[0] - sigma[1]) / (2.0 * step)

    modulus = central_difference(strain)
    if max_halvings == 0:
        return float(modulus), float(np.sqrt(max(modulus, 0.0) / packing.packing_fraction))
    for _ in range(max_halvings):
        smaller = central_difference(strain / 4.0)
        if abs(modulus - smaller) <= linearity * abs(smaller):
            return float(modulus), float(np.sqrt(max(modulus, 0.0) / packing.packing_fraction))
        strain, modulus = strain / 4.0, smaller
    raise NonlinearModulusError(
        f"the packing at delta0={overlap_scale:.3g} responds non-linearly down to a strain of "
        f"{strain:.2g}: its modulus is not defined there; relax it to a tighter tolerance "
        f"(without friction, noise; with friction, sliding contacts can soften it at every strain)"
    )


def strained_along_x(packing, strain, friction=None):
    """The packing compressed affinely along x by `strain` (x and L scaled by 1 - strain), and
    the built `VerletList` of its positions that holds its springs (None without friction).

    With friction (a `friction.GrainFriction`), each listed pair's tangential spring also takes
    its contact's affine displacement, u_i - u_j = -strain (x_i - x_j) e_x (`loaded_springs`),
    as a slow strain would load a stuck contact: an affine jump of the positions alone moves
    no spring, the dynamics grow xi only with the contacts' relative velocities.  (An
    isotropic rescaling, as the decompressions make, moves the contacts along their normals
    only.)
    """
    strained = packing.rescaled(1.0 - strain, 1.0)
    if friction is None:
        return strained, None
    nl = strained.neighbor_list(history_rows=packing.dimension + 1)
    displacements = np.zeros_like(strained.positions)
    displacements[:, 0] = -strain / (1.0 - strain) * strained.positions[:, 0]
    law = packing.contact_law()
    loaded_springs(strained.positions, strained.radii, nl.pairs, nl.n_pairs, nl.history,
                   displacements, friction.coefficient, friction.stiffness_ratio, law.alpha,
                   law.form, strained.width, strained.depth)
    strained.with_tangential(nl)
    return strained, nl


@nb.njit(cache=True)
def loaded_springs(positions, radii, pairs, count, history, displacements, coefficient,
                   stiffness_ratio, alpha, form, width, depth):
    """Load the springs of the `count` listed pairs (history (d + 1, capacity), changed in
    place) with their contacts' relative displacement when each grain i has moved by
    displacements[i] ((N, d), diameters; no spin), at the grains' current positions (N, d):
    one quasi-static step of the engine's own law, `friction.tangential_force` with the
    displacement as the step's v dt.  So xi is turned into the tangent plane, grows by the
    displacement's tangential part, k_t follows the overlap, Coulomb caps |k_t xi| at mu F_n,
    and a pair out of contact is zeroed."""
    spins = np.zeros((radii.shape[0], 1 if depth is None else 3))
    hertz = alpha == 2.5
    for p in range(count):
        i, j, delta = pair_overlap(positions, radii, pairs, p, width, depth)
        dx, dy, dz = separation(positions, i, positions, j, width, depth)
        distance = math.sqrt(squared_distance(dx, dy, dz, depth))
        eps = pair_prefactor(radii[i], radii[j], form)
        tangential_force(history, spins, coefficient, stiffness_ratio, 0.5, p, i, j,
                         dx / distance, dy / distance, dz / distance, delta, eps, alpha, hertz,
                         contact_force(eps, delta, alpha), displacements, radii, 1.0, depth)
