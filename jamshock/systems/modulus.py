"""The uniaxial (P-wave) modulus M of a packing in the piston geometry, and its linear sound
speed c_M = sqrt(M / rho0): the speed a weak front has, and the scale of every u_P ratio."""

import numpy as np

from ..md.contact import pair_prefactor
from .packing import relax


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
    RuntimeError if no strain gives a linear response.
    """
    strain = overlap_scale / 20.0 if strain is None else strain

    def central_difference(step):
        sigma = []
        for sign in (1.0, -1.0):
            strained = strained_along_x(packing, sign * step, friction)
            state, _, _ = relax(strained, tolerance, overlap_scale, friction=friction)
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
    raise RuntimeError(
        f"the packing at delta0={overlap_scale:.3g} responds non-linearly down to a strain of "
        f"{strain:.2g}: its modulus is not defined there; relax it to a tighter tolerance"
    )


def strained_along_x(packing, strain, friction=None):
    """The packing compressed affinely along x by `strain` (x and L scaled by 1 - strain).

    With friction (a `friction.GrainFriction`), each touching pair's tangential spring also
    takes the tangential part of its contact's affine displacement, (u_i - u_j)_t with
    u_i - u_j = -strain (x_i - x_j) e_x, capped by Coulomb (|k_t xi| <= mu F_n, `md.friction`'s
    law), as a slow strain would load a stuck contact: an affine jump of the positions alone
    moves no spring, the dynamics grow xi only with the contacts' relative velocities.  (An
    isotropic rescaling, as the decompressions make, moves the contacts along their normals
    only.)
    """
    strained = packing.rescaled(1.0 - strain, 1.0)
    if friction is None:
        return strained
    d = packing.dimension
    nl = strained.neighbor_list(history_rows=d + 1)
    count = nl.n_pairs
    i, j = nl.pairs[:, :count].astype(np.int64)
    separation = strained.positions[i] - strained.positions[j]
    for axis, period in enumerate([strained.width] + ([] if strained.depth is None else [strained.depth]), 1):
        separation[:, axis] -= period * np.round(separation[:, axis] / period)
    distance = np.sqrt((separation**2).sum(axis=1))
    overlap = np.maximum(strained.radii[i] + strained.radii[j] - distance, 0.0)
    normal = separation / distance[:, None]
    moved = np.zeros_like(separation)
    moved[:, 0] = -strain / (1.0 - strain) * separation[:, 0]  # the old separation's -strain x
    history = nl.history[:, :count]
    xi = history[:d].T + moved - (moved * normal).sum(axis=1, keepdims=True) * normal
    eps = np.array([pair_prefactor(a, b, packing.form)
                    for a, b in zip(strained.radii[i], strained.radii[j])])
    normal_force = eps * overlap ** (packing.alpha - 1.0)
    k_t = friction.stiffness_ratio * (packing.alpha - 1.0) * eps * overlap ** (packing.alpha - 2.0)
    length = np.sqrt((xi**2).sum(axis=1))
    held = np.minimum(1.0, friction.coefficient * normal_force / np.maximum(k_t * length, 1e-300))
    touching = overlap > 0.0
    history[:d] = np.where(touching, (xi * held[:, None]).T, 0.0)
    history[d] = np.where(touching, k_t, 0.0)
    strained.with_tangential(nl)
    return strained
