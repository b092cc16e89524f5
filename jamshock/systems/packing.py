"""Jammed packings of polydisperse Hertzian disks (2D) or spheres (3D) at a target mean overlap
delta0 or pressure.

A packing lives in a W x L box (W x D x L in 3D, D = W): flat walls at x = 0 and x = L (the
piston starts at x = 0), periodic in y (and z).  Radii are uniform in [0.8, 1.2] R with mean
diameter 2R = 1 in either dimension; masses pi R_i**2 or 4/3 pi R_i**3.

Protocol (`decompression_series`): random positions at a packing fraction above jamming,
FIRE 2.0 to mechanical equilibrium, then affine decompressions of box and positions, each
re-minimised, that approach the target mean contact overlap (or pressure) from above in steps
of at most a factor DECOMPRESSION_STEP, by a secant over the packing fraction phi.  One series
gives all the targets of a seed.  The stored states are converged on max_i |F_i|
(non-rattlers) relative to the mean contact force.
"""

import time
from dataclasses import dataclass, field, replace

import numba
import numpy as np

from ..md.contact import (
    ContactLaw,
    check_alpha,
    contact_force,
    contact_stiffness,
    mean_pair_prefactor,
    prefactor_form_code,
    wall_prefactor,
)
from ..md.fire import FireParameters, minimise, minimise_frictional
from ..md.forces import compute_forces, force_buffers
from ..md.friction import carry_history
from ..md.neighbors import VerletList
from ..md.observables import contact_observables, contact_pairs, virial_trace
from ..units import DIMENSIONS, MEAN_RADIUS, RADIUS_SPREAD, box_size, grain_masses

MIN_GRAINS_ACROSS = 3.0
DELTA0_MAX = 0.2
#: packing fraction of the random start, per dimension: above jamming (about 0.84 for these
#: disks, 0.64 for these spheres) by a few percent of overlap
PHI_START = {2: 0.90, 3: 0.70}
#: a first guess of jamming and of d delta0 / d phi above it, per dimension: delta0 ~ (phi -
#: phi_J) / (d phi_J) for an affine compression; the secant replaces them after two states
PHI_JAMMING_GUESS = {2: 0.842, 3: 0.64}
OVERLAP_SLOPE_GUESS = {2: 0.55, 3: 0.5}
# Intermediate states of a decompression are relaxed to this residual only.  At 1e-3, states
# near jamming were still far from their minimum along the soft modes: the final relaxation
# then lost up to half the overlap and the secant had to start again (N = 10 000 at delta0 =
# 1e-6, seed 1: 0.37 to 1.1 million FIRE iterations, against 0.33 million at 1e-4).
FIRE_TOLERANCE = 1e-4
# Largest factor by which one rescaling aims to lower the mean overlap (same case: 2 and 10
# took 0.94 and 1.15 million iterations, 4 took 0.37 million)
DECOMPRESSION_STEP = 4.0


def check_packing_parameters(n, delta0=None, pressure=None, aspect=1.0, alpha=2.5, dimension=2):
    """Raise ValueError naming the first parameter outside its allowed range."""
    if dimension not in DIMENSIONS:
        raise ValueError(f"dimension={dimension!r} is not allowed; use 2 (disks) or 3 (spheres)")
    if int(n) != n or n < 2:
        raise ValueError(f"n={n!r} is not allowed; a packing needs an integer N >= 2 grains")
    if (delta0 is None) == (pressure is None):
        raise ValueError("give exactly one of delta0 (target mean overlap) or pressure")
    if delta0 is not None and not (0.0 < delta0 < DELTA0_MAX):
        raise ValueError(
            f"delta0={delta0!r} is not allowed; the target mean overlap must lie in (0, {DELTA0_MAX})"
        )
    if pressure is not None and not pressure > 0.0:
        raise ValueError(f"pressure={pressure!r} is not allowed; it must be > 0")
    if not aspect > 0.0:
        raise ValueError(f"aspect={aspect!r} is not allowed; L/W must be > 0")
    width = box_size(n, PHI_START[dimension], aspect, dimension=dimension)[0]
    if width < MIN_GRAINS_ACROSS:
        raise ValueError(
            f"aspect={aspect!r} with n={n} leaves a box {width:.2f} diameters wide; at least "
            f"{MIN_GRAINS_ACROSS:g} grains across are needed (lower L/W or raise N)"
        )
    check_alpha(alpha)


def random_radii(n, rng):
    """Radii uniform in [0.8, 1.2] x R, R = 1/2 (mean diameter 1)."""
    return MEAN_RADIUS * rng.uniform(*RADIUS_SPREAD, size=n)


@dataclass
class Packing:
    """A grain configuration in its box: positions (N, d), radii (N,), W, L, contact law, for
    spheres the periodic depth D (None: disks in 2D), and for a packing relaxed with friction
    its contacts' tangential history: (pairs (2, K) uint32, i < j sorted by i, history (d + 1,
    K) as `friction.Friction.history` holds it), None without."""

    positions: np.ndarray
    radii: np.ndarray
    width: float
    length: float
    alpha: float = 2.5
    prefactor_form: str = "paper"
    history: dict = field(default_factory=dict)
    depth: float | None = None
    tangential: tuple | None = None

    @property
    def n(self):
        return self.radii.size

    @property
    def dimension(self):
        return 2 if self.depth is None else 3

    @property
    def cross_section(self):
        """The area (3D) or width (2D) across the piston's motion: forces per cross-section
        are stresses."""
        return self.width if self.depth is None else self.width * self.depth

    @property
    def volume(self):
        return self.cross_section * self.length

    @property
    def masses(self):
        return grain_masses(self.radii, self.dimension)

    @property
    def form(self):
        return prefactor_form_code(self.prefactor_form)

    def contact_law(self, damping=0.0):
        """The grains' `ContactLaw`, with dashpots of coefficient `damping` between them."""
        return ContactLaw.of(self.alpha, self.prefactor_form, damping)

    @property
    def packing_fraction(self):
        return float(self.masses.sum() / self.volume)

    def rescaled(self, factor_x, factor_y):
        """Affine copy: x coordinates and L scaled by factor_x, y and W (and z and D) by
        factor_y."""
        positions = self.positions * np.array([factor_x] + [factor_y] * (self.dimension - 1))
        return self.replaced(positions, width=self.width * factor_y, length=self.length * factor_x,
                             depth=None if self.depth is None else self.depth * factor_y)

    def replaced(self, positions, **changes):
        """A copy with these positions (N, d) and the radii, box's or law's fields in `changes`
        changed (the rest, and the history, copied)."""
        fields = dict(radii=self.radii.copy(), width=self.width, length=self.length,
                      alpha=self.alpha, prefactor_form=self.prefactor_form, depth=self.depth,
                      tangential=self.tangential)
        fields.update(changes)
        return Packing(positions, history=dict(self.history), **fields)

    def neighbor_list(self, x_lo=0.0, x_hi=None, skin=0.2, history_rows=0):
        """A built `VerletList` of the grains, its cells over [x_lo, x_hi] (default the box),
        with `history_rows` rows of per-pair history (`md.friction`; 0: none), which starts
        from the packing's tangential history where it has one."""
        nl = VerletList(self.radii, self.width, x_lo, self.length if x_hi is None else x_hi,
                        skin=skin, depth=self.depth, history_rows=history_rows)
        nl.build(self.positions)
        if history_rows and self.tangential is not None:
            pairs, history = self.tangential
            carry_history(pairs, history, pairs.shape[1], nl.pairs, nl.history, nl.n_pairs,
                          self.n)
        return nl

    def with_tangential(self, nl):
        """Keep the tangential history of the list nl's touching pairs (zero history: none)."""
        history = nl.history[:, :nl.n_pairs]
        held = np.flatnonzero(np.any(history != 0.0, axis=0))
        self.tangential = (np.ascontiguousarray(nl.pairs[:, held]),
                           np.ascontiguousarray(history[:, held]))


def spatially_sorted(packing, strip=1.5):
    """The same packing with grains numbered strip by strip along x, then by y.

    Neighbours then sit close in memory, which keeps the force loops in cache and the threads
    of a parallel loop on separate parts of the box.
    """
    strips = np.floor(packing.positions[:, 0] / strip)
    keys = (packing.positions[:, 1], strips) if packing.depth is None else (
        packing.positions[:, 2], np.floor(packing.positions[:, 1] / strip), strips)
    order = np.lexsort(keys)
    return packing.replaced(packing.positions[order], radii=packing.radii[order],
                            tangential=renumbered_tangential(packing.tangential, order))


def renumbered_tangential(tangential, order):
    """A tangential history (`Packing.tangential`) for the grains renumbered so that new grain
    k is old grain order[k]: each pair (i, j) in the new numbers, i < j (swapping a pair turns
    its xi, the displacement of i's surface against j's, over), sorted by i then j."""
    if tangential is None:
        return None
    pairs, history = tangential
    new = np.empty(len(order), dtype=np.int64)
    new[order] = np.arange(len(order))
    i, j = new[pairs[0].astype(np.int64)], new[pairs[1].astype(np.int64)]
    swapped = i > j
    history = history.copy()
    history[:-1, swapped] *= -1.0
    first, second = np.where(swapped, j, i), np.where(swapped, i, j)
    by_pair = np.lexsort((second, first))
    return (np.ascontiguousarray(np.vstack((first, second))[:, by_pair].astype(np.uint32)),
            np.ascontiguousarray(history[:, by_pair]))


#: FIRE's longest step over its first, for frictional grains (`fire.minimise_frictional`).
#: A bound on the spins' and tangential springs' fastest modes puts omega dt at 2.3 to 3.3
#: there, beyond Verlet's 2, but the bound is loose and an overstepped mode turns P uphill,
#: which halves the step.  N = 4400 through delta0 = 1e-3, 1e-4, 1e-5: mu = 1, seed 2 took 1.51
#: million velocity-Verlet steps with 3, 0.44 million with 5 and 0.41 million with 8, whose
#: dense first states took 10 to 20 times 5's; mu = 0.1, seed 1: 81 000 with 3, 41 000 with 5
FRICTIONAL_DT_MAX_FACTOR = 5.0
#: the most velocity-Verlet steps of one round of a frictional relaxation: in
#: config/friction.yaml (N = 4400) the slowest took 1.76 million, at mu = 1 near delta0 = 1e-5
FRICTIONAL_MAX_STEPS = 2_000_000
#: the most velocity-Verlet steps of a frictional relaxation of an intermediate state of a
#: decompression, which only has to tell the secant where the series is: near jamming at mu = 1
#: such a state could creep for millions (N = 4400, seed 1: 1.36 million, its residual still
#: 2.5 times the tolerance, when stopped; capped, the seed's whole series took 0.81 million)
FRICTIONAL_INTERMEDIATE_STEPS = 100_000
#: how long a frictional relaxation takes is chaotic: the same strained state with its strain's
#: last bit changed (mu = 0.3, delta0 = 1e-5, seed 4, 3.2 delta0) took 2.1 million
#: velocity-Verlet steps in one run, 0.16 and 0.19 million in two others.  So one that has not
#: converged within FRICTIONAL_RESTART_STEPS starts again from the same state along another
#: trajectory, FIRE's first step FRICTIONAL_RESTART_DT times the last try's and its longest the
#: same (shorter steps throughout would slow a creep's pace), up to FRICTIONAL_RESTARTS times;
#: the last try runs to the round's limit.  In config/friction.yaml 10 of the 21 relaxations cut
#: converged on the second or third try; the other 11 took 0.81 to 1.76 million steps in all
FRICTIONAL_RESTART_STEPS = 200_000
FRICTIONAL_RESTARTS = 3
FRICTIONAL_RESTART_DT = 0.9


def fire_parameters(packing, delta0, friction=None):
    """FIRE time step from the stiffest wall contact at overlap delta0: for unit masses, or
    with friction for the grains' own masses (`fire.minimise_frictional`), whose spins and
    tangential springs stiffen the fastest modes, hence a lower longest step."""
    k = contact_stiffness(wall_prefactor(packing.radii.max(), packing.form), delta0, packing.alpha)
    if friction is None:
        return FireParameters(dt_start=0.1 / np.sqrt(k))
    return FireParameters(dt_start=0.1 * np.sqrt(packing.masses.min() / k),
                          dt_max_factor=FRICTIONAL_DT_MAX_FACTOR)


def rattlers(first, second, wall_contacts, n, min_contacts=3):
    """Boolean mask of rattlers: grains with fewer than min_contacts contacts (d + 1 holds a
    frictionless grain in d dimensions; 2 a frictional one, whose two forces can balance
    inside both friction cones, where one force alone cannot), removed iteratively."""
    rattler = np.zeros(n, dtype=bool)
    while True:
        keep = ~rattler[first] & ~rattler[second]
        z = np.bincount(first[keep], minlength=n) + np.bincount(second[keep], minlength=n)
        new = ~rattler & (z + wall_contacts < min_contacts)
        if not new.any():
            return rattler
        rattler |= new


@dataclass
class PackingState:
    """Mechanical state of a packing (freud-style: named, documented quantities).

    mean_overlap   delta0, mean grain-grain contact overlap (diameters)
    stress         (xx, yy, xy) of the total stress (and zz in 3D): pair virial plus wall
                   contacts, over the box's volume (units E*, positive in compression)
    pressure       the trace of the stress over d
    packing_fraction, contact_number (Z over non-rattlers, wall contacts included),
    isostatic_contact_number  Z_iso = 2 d - N_w / N', the Z of this box at jamming (N'
                   non-rattlers, N_w of their wall contacts): Maxwell's count with d N' degrees
                   of freedom, d - 1 zero modes (translations along the periodic directions)
                   and the one state of self-stress that carries the pressure gives N_c + N_w =
                   d N' - (d - 2) contacts, about d N', and Z = (2 N_c + N_w) / N'.
                   tests/test_packing.py finds N_c + N_w - 2 N' = 0 at delta0 = 1e-6 in 2D.
    rattler_fraction, residual (max |F_i| over non-rattlers / mean contact force),
    torque_residual  max |tau_i| / R_i over non-rattlers / mean contact force (None without
                   friction)
    mean_contact_force, left_wall_force, right_wall_force (per box, units E* x length),
    load_bearing_density   mass of the non-rattlers over the volume: what a weak wave sets moving
    load_bearing_overlap   mean overlap of the contacts between non-rattlers (diameters)
    dimension      2 (disks) or 3 (spheres)
    """

    mean_overlap: float
    stress: np.ndarray
    pressure: float
    packing_fraction: float
    contact_number: float
    isostatic_contact_number: float
    rattler_fraction: float
    residual: float
    mean_contact_force: float
    left_wall_force: float
    right_wall_force: float
    load_bearing_density: float
    load_bearing_overlap: float
    dimension: int
    torque_residual: float | None = None


def mechanical_state(packing, nl=None, friction=None):
    """Measure a packing's PackingState; friction: the grains' `friction.GrainFriction` (None:
    frictionless), whose tangential springs (nl's history, by default the packing's) add to the
    forces and stress, and whose rattlers have fewer than 2 contacts."""
    d = packing.dimension
    nl = nl or packing.neighbor_list(history_rows=0 if friction is None else d + 1)
    args = (packing.positions, packing.radii, nl.pairs, nl.n_pairs, packing.width,
            packing.depth, packing.alpha, packing.form)
    forces = np.zeros_like(packing.positions)
    state = None
    if friction is not None:  # a step of zero length: the springs turn, nothing moves
        state = friction.state(packing.masses, packing.radii, d, nl.history.copy())
    left, right, _ = compute_forces(
        packing.positions, None if state is None else np.zeros_like(forces), *args[1:],
        0.0, 0.0, 0.0, packing.length, 0.0, forces,
        force_buffers(packing.n, d, nl.pairs.shape[1], numba.get_num_threads(),
                      0 if state is None else state.spins.shape[1]),
        state, 0.0,
    )
    _, virial, _, wall_contacts, _ = contact_observables(
        *args, 0.0, 0.0, 0.0, packing.length, None if state is None else state.history
    )
    first, second, overlap, pair_force = contact_pairs(*args)
    rattler = rattlers(first, second, wall_contacts, packing.n,
                       min_contacts=d + 1 if friction is None else 2)
    stable = ~rattler
    keep = stable[first] & stable[second]
    stress = virial.sum(axis=0) / packing.volume
    mean_force = float(pair_force.mean()) if pair_force.size else 0.0
    n_stable = int(stable.sum())
    n_wall = wall_contacts[stable].sum()
    z = (2 * keep.sum() + n_wall) / n_stable if n_stable else 0.0
    fmax = np.sqrt((forces[stable] ** 2).sum(axis=1)).max() if n_stable else 0.0
    torque_residual = None
    if state is not None:
        tmax = (np.sqrt((state.torques[stable] ** 2).sum(axis=1)) / packing.radii[stable]).max() \
            if n_stable else 0.0
        torque_residual = float(tmax / mean_force) if mean_force > 0 else np.inf
    return PackingState(
        mean_overlap=float(overlap.mean()) if overlap.size else 0.0,
        stress=stress,
        pressure=float(virial_trace(stress) / d),
        packing_fraction=packing.packing_fraction,
        contact_number=float(z),
        isostatic_contact_number=float(2 * d - n_wall / n_stable) if n_stable else 2.0 * d,
        rattler_fraction=float(rattler.mean()),
        residual=float(fmax / mean_force) if mean_force > 0 else np.inf,
        mean_contact_force=mean_force,
        left_wall_force=float(left),
        right_wall_force=float(right),
        load_bearing_density=float(packing.masses[stable].sum() / packing.volume),
        load_bearing_overlap=float(overlap[keep].mean()) if keep.any() else 0.0,
        dimension=d,
        torque_residual=torque_residual,
    )


def _estimated_contact_force(packing, overlap):
    return contact_force(mean_pair_prefactor(packing.form), overlap, packing.alpha)


#: iterations the first relaxation of the random start may take at FIRE's step for the expected
#: overlap: Hertz packings took at most 6446 (up to 8300 grains) in the default run
FIRST_RELAXATION_ITERATIONS = 30_000


def largest_overlap(packing):
    """The largest grain-grain overlap of the packing (diameters)."""
    nl = packing.neighbor_list()
    _, _, overlap, _ = contact_pairs(packing.positions, packing.radii, nl.pairs, nl.n_pairs,
                                     packing.width, packing.depth, packing.alpha, packing.form)
    return float(overlap.max()) if overlap.size else 0.0


def _relax_random_start(packing, tolerance, overlap_scale):
    """The first relaxation, of random positions whose overlaps reach a diameter.  FIRE's step
    is set for overlap_scale; contacts far deeper are stiffer by (overlap/overlap_scale)^(alpha-2),
    which FIRE's adaptive step absorbs for Hertz but not always beyond (alpha = 3.5, N = 1100,
    seed 4: 200 000 iterations without converging).  If it has not converged within
    FIRST_RELAXATION_ITERATIONS it starts again from the same positions with the step of the
    largest overlap there, stable at every contact (51 745 iterations in that case)."""
    start = packing.positions.copy()
    state, iterations, converged = relax(packing, tolerance, overlap_scale,
                                         max_iterations=FIRST_RELAXATION_ITERATIONS)
    if converged:
        return state, iterations, converged
    packing.positions[:] = start
    state, more, converged = relax(packing, tolerance, overlap_scale, step_overlap=largest_overlap(packing))
    return state, iterations + more, converged


def relax(packing, tolerance, overlap_scale, max_rounds=6, max_iterations=None, step_overlap=None,
          friction=None, neighbor_list=None):
    """Minimise until the residual (max |F_i| of non-rattlers over the mean contact force) is
    below `tolerance`; with friction (a `friction.GrainFriction`), until the torques' residual
    (max |tau_i| / R_i) is too, by `fire.minimise_frictional` from the packing's tangential
    history, which it then holds.  overlap_scale, the overlap the packing is expected to have, sets FIRE's
    time step (unless step_overlap is given) and, until a first round has measured the mean
    contact force, its force scale.

    The first round's stopping force is fixed in advance from overlap_scale, never from a
    measured mean force: a state below jamming has a mean force that falls without end, and
    chasing it took millions of iterations.  max_iterations: a round that does not converge
    within it ends the relaxation, unconverged (default: FIRE's own limit, and further rounds).

    neighbor_list: a built list of the packing's positions to start from (with friction,
    holding its springs: `modulus.strained_along_x`'s); default, one built here.

    Returns (PackingState, iterations, converged).
    """
    params = fire_parameters(packing, overlap_scale if step_overlap is None else step_overlap,
                             friction)
    nl = neighbor_list if neighbor_list is not None else packing.neighbor_list(
        history_rows=0 if friction is None else packing.dimension + 1)
    reference_force = _estimated_contact_force(packing, overlap_scale)
    iterations = 0
    for _ in range(max_rounds):
        if friction is None:
            limit = {} if max_iterations is None else {"max_iterations": max_iterations}
            result = minimise(packing.positions, packing.radii, packing.width, packing.length,
                              packing.contact_law(), tolerance * reference_force, params,
                              neighbor_list=nl, depth=packing.depth, **limit)
        else:
            result, nl = _frictional_round(
                packing, nl, tolerance * reference_force, params, friction,
                FRICTIONAL_MAX_STEPS if max_iterations is None else max_iterations)
        iterations += result.iterations
        state = mechanical_state(packing, nl, friction)
        if max_iterations is not None and not result.converged:
            return state, iterations, False
        residual = max(state.residual, state.torque_residual or 0.0)
        if residual <= tolerance or not is_jammed(state, overlap_scale, friction):
            return state, iterations, result.converged
        # Rattlers are excluded from the residual but not from FIRE's max |F_i|: aim a little
        # below the measured mean force so the next round ends inside the tolerance.
        reference_force = 0.5 * state.mean_contact_force
    return state, iterations, False


def _frictional_round(packing, nl, force_tolerance, params, friction, max_steps):
    """One round of `relax` with friction: `fire.minimise_frictional` of the packing from the
    springs of nl, in place, restarted from the same state (positions and springs) with
    another first step where a try has not converged within FRICTIONAL_RESTART_STEPS.  Leaves the
    packing holding its new tangential history; returns (MinimisationResult over every try,
    the list of the last)."""
    packing.with_tangential(nl)
    start, springs = packing.positions.copy(), packing.tangential
    steps = 0
    for attempt in range(FRICTIONAL_RESTARTS + 1):
        last = attempt == FRICTIONAL_RESTARTS or max_steps - steps <= FRICTIONAL_RESTART_STEPS
        if attempt:
            packing.positions[:] = start
            packing.tangential = springs
            nl = packing.neighbor_list(history_rows=packing.dimension + 1)
        shortened = FRICTIONAL_RESTART_DT**attempt
        result = minimise_frictional(
            packing.positions, packing.masses, packing.width, packing.length,
            packing.contact_law(), force_tolerance,
            replace(params, dt_start=params.dt_start * shortened,
                    dt_max_factor=params.dt_max_factor / shortened),
            friction.state(packing.masses, packing.radii, packing.dimension, nl.history), nl,
            max_steps - steps if last else FRICTIONAL_RESTART_STEPS, depth=packing.depth)
        steps += result.iterations
        if result.converged or last:
            break
    packing.with_tangential(nl)
    result.iterations = steps
    return result, nl


def is_jammed(state, overlap_scale, friction=None):
    """Whether a relaxed state carries load: a network of non-rattlers (Z >= d + 1, which in 2D
    is 3, counting the walls' contacts; with friction Z >= 2, its rattlers' bound: once the
    rattlers are removed either holds wherever grains are left) with overlaps above 1 % of the
    scale it was expected to have, which is what tells a jammed state from a collapsing one."""
    least = state.dimension + 1.0 if friction is None else 2.0
    return state.contact_number >= least and state.mean_overlap > 1e-2 * overlap_scale


def _target_value(state, target_kind):
    # delta0 and P**(2/3) are both close to linear in phi above jamming, which the secant needs.
    if target_kind == "delta0":
        return state.mean_overlap
    return max(state.pressure, 0.0) ** (2.0 / 3.0)


@dataclass
class PackingReport:
    """How a packing was made: its final PackingState, FIRE iterations, rescalings,
   , wall time (both counted from the start of its series)."""

    state: PackingState
    iterations: int
    rescalings: int
    wall_time: float
    converged: bool


def make_packing(n, delta0=None, pressure=None, aspect=1.0, seed=0, alpha=2.5,
                 prefactor_form="paper", tolerance=1e-6, target_accuracy=5e-3,
                 max_rescalings=60, log=None, dimension=2, friction=None):
    """A mechanically stable packing of n disks (dimension 2) or spheres (3) at a target mean
    overlap delta0 or pressure.

    aspect is L/W (L along the piston's motion).  Returns (Packing, PackingReport).  The
    packing is the last of a one-target `decompression_series`.
    """
    targets = None if delta0 is None else [delta0]
    pressures = None if pressure is None else [pressure]
    return decompression_series(n, targets, pressures, aspect, seed, alpha, prefactor_form,
                                tolerance, target_accuracy, max_rescalings, log, dimension,
                                friction)[-1]


def decompression_series(n, delta0=None, pressure=None, aspect=1.0, seed=0, alpha=2.5,
                         prefactor_form="paper", tolerance=1e-6, target_accuracy=5e-3,
                         max_rescalings=60, log=None, dimension=2, friction=None):
    """Packings of one seed at several targets (a list of delta0 or of pressures), made by one
    decompression from a dense random state.  Returns [(Packing, PackingReport)] in the order
    of the targets given.

    Protocol: random positions at phi = PHI_START[dimension], relaxed, then affine rescalings of box and
    positions, each followed by a relaxation.  Each rescaling aims at most a factor
    DECOMPRESSION_STEP below the current value, by a secant over phi through the last two
    jammed states, so that the series approaches jamming from above and never has to relax a
    state below it.  Intermediate states are relaxed to FIRE_TOLERANCE only; a state within
    5 target_accuracy of a target is relaxed to `tolerance`, and stored when within
    target_accuracy.  The next target starts from the stored packing.

    friction: a `friction.GrainFriction`, with which every state after the random start's is
    relaxed (None: frictionless): the packing is decompressed toward jamming with friction on,
    as Silbert's (Soft Matter 7, 2918, 2011), from the same dense start as without it.  A
    stored state then also meets `tolerance` on the torques, and holds its contacts'
    tangential history.
    """
    kinds = [(name, values) for name, values in (("delta0", delta0), ("pressure", pressure))
             if values is not None]
    if len(kinds) != 1 or not len(kinds[0][1]):
        raise ValueError("give exactly one of delta0 (target mean overlaps) or pressure")
    target_kind, values = kinds[0]
    for value in values:
        check_packing_parameters(n, **{target_kind: value}, aspect=aspect, alpha=alpha,
                                 dimension=dimension)
    prefactor_form_code(prefactor_form)
    # P ~ delta**(3/2) near jamming: the secant works on P**(2/3), an overlap scale
    targets = [v if target_kind == "delta0" else v ** (2.0 / 3.0) for v in values]
    rng = np.random.default_rng(seed)
    radii = random_radii(n, rng)
    phi = PHI_START[dimension]
    width, length = box_size(n, phi, aspect, float(np.sum(grain_masses(radii, dimension))),
                             dimension)
    columns = [rng.uniform(radii, length - radii), rng.uniform(0.0, width, size=n)]
    if dimension == 3:
        columns.append(rng.uniform(0.0, width, size=n))
    packing = Packing(np.column_stack(columns), radii, width, length, float(alpha), prefactor_form,
                      depth=None if dimension == 2 else width)
    start = time.perf_counter()
    iterations = 0
    slope_guess = OVERLAP_SLOPE_GUESS[dimension]
    # Before the first jammed state, the overlap at phi_start is a few percent.
    aim = slope_guess * (phi - PHI_JAMMING_GUESS[dimension])
    history = []  # (phi, value) of jammed states, newest last
    unjammed_phi = None
    results = {}
    pending = sorted(range(len(targets)), key=lambda k: -targets[k])
    for rescaling in range(max_rescalings):
        target = targets[pending[0]]
        close = history and abs(history[-1][1] - target) < 5 * target_accuracy * target
        tol = tolerance if close else max(tolerance, FIRE_TOLERANCE)
        if rescaling:
            limit = (FRICTIONAL_INTERMEDIATE_STEPS if friction is not None and tol != tolerance
                     else None)
            state, its, converged = relax(packing, tol, aim, friction=friction,
                                          max_iterations=limit)
        else:
            state, its, converged = _relax_random_start(packing, tol, aim)
        iterations += its
        value = _target_value(state, target_kind)
        if log:
            log(f"packing: phi={phi:.6f} {target_kind}={value:.4e} (aim {aim:.4e}, target "
                f"{target:.4e}) residual={state.residual:.1e} iterations={its}")
        if not is_jammed(state, aim, friction if rescaling else None):
            unjammed_phi = phi
            phi_next = phi + 0.01 if not history else 0.5 * (phi + history[-1][0])
        else:
            history.append((phi, value))
            if abs(value - target) <= target_accuracy * target and tol == tolerance:
                if friction is not None and not converged:
                    raise RuntimeError(
                        f"the frictional packing at {target_kind}={value:.4e} (mu="
                        f"{friction.coefficient:g}) did not reach its force and torque "
                        f"tolerance {tolerance:g}: residuals {state.residual:.2e} (forces) and "
                        f"{state.torque_residual:.2e} (torques); loosen the tolerance (friction.packing."
                        f"tolerance in the workflow's config)")
                done = spatially_sorted(packing)
                results[pending.pop(0)] = (done, PackingReport(
                    state, iterations, rescaling, time.perf_counter() - start, converged))
                if not pending:
                    return [results[k] for k in range(len(targets))]
                packing = done
                target = targets[pending[0]]
            # descending targets; above the current value only when the last one was overshot
            aim = max(target, value / DECOMPRESSION_STEP) if target < value else target
            if len(history) == 1:
                phi_next = phi + (aim - value) / slope_guess
            else:
                (p0, v0), (p1, v1) = history[-2], history[-1]
                slope = (v1 - v0) / (p1 - p0) if p1 != p0 and v1 != v0 else slope_guess
                phi_next = p1 + (aim - v1) / slope
            if unjammed_phi is not None and phi_next <= unjammed_phi:
                phi_next = 0.5 * (unjammed_phi + phi)
        scale = np.sqrt(phi / phi_next) if dimension == 2 else np.cbrt(phi / phi_next)
        packing = packing.rescaled(scale, scale)
        phi = phi_next
    raise RuntimeError(
        f"packing did not reach {target_kind}={values[pending[0]]:.3e} within {max_rescalings} "
        f"rescalings (last {value:.3e}); raise max_rescalings or loosen target_accuracy"
    )
