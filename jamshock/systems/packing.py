"""Jammed packings of polydisperse Hertzian disks at a target mean overlap delta0 or pressure.

A packing lives in a W x L box: flat walls at x = 0 and x = L (the piston starts at x = 0),
periodic in y.  Radii are uniform in [0.8, 1.2] R with mean diameter 2R = 1; masses pi R_i**2.

Protocol (`decompression_series`): random positions at a packing fraction above jamming,
FIRE 2.0 to mechanical equilibrium, then affine decompressions of box and positions, each
re-minimised, that approach the target mean contact overlap (or pressure) from above in steps
of at most a factor DECOMPRESSION_STEP, by a secant over the packing fraction phi.  One series
gives all the targets of a seed.  The stored states are converged on max_i |F_i|
(non-rattlers) relative to the mean contact force.
"""

import time
from dataclasses import dataclass, field

import numba
import numpy as np
import xarray as xr

from ..md.contact import (
    ContactLaw,
    check_alpha,
    contact_force,
    contact_stiffness,
    mean_pair_prefactor,
    prefactor_form_code,
    wall_prefactor,
)
from ..md.fire import FireParameters, minimise
from ..md.forces import compute_forces, force_buffers
from ..md.neighbors import VerletList
from ..md.observables import contact_observables, contact_pairs
from ..units import MEAN_RADIUS, RADIUS_SPREAD, box_size

MIN_GRAINS_ACROSS = 3.0
DELTA0_MAX = 0.2
PHI_START = 0.90
# Intermediate states of a decompression are relaxed to this residual only.  At 1e-3, states
# near jamming were still far from their minimum along the soft modes: the final relaxation
# then lost up to half the overlap and the secant had to start again (N = 10 000 at delta0 =
# 1e-6, seed 1: 0.37 to 1.1 million FIRE iterations, against 0.33 million at 1e-4).
FIRE_TOLERANCE = 1e-4
# Largest factor by which one rescaling aims to lower the mean overlap (same case: 2 and 10
# took 0.94 and 1.15 million iterations, 4 took 0.37 million)
DECOMPRESSION_STEP = 4.0


def check_packing_parameters(n, delta0=None, pressure=None, aspect=1.0, alpha=2.5):
    """Raise ValueError naming the first parameter outside its allowed range."""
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
    width = box_size(n, PHI_START, aspect)[0]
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
    """A disk configuration in its box: positions (N, 2), radii (N,), W, L, contact law."""

    positions: np.ndarray
    radii: np.ndarray
    width: float
    length: float
    alpha: float = 2.5
    prefactor_form: str = "paper"
    history: dict = field(default_factory=dict)

    @property
    def n(self):
        return self.radii.size

    @property
    def masses(self):
        return np.pi * self.radii**2

    @property
    def form(self):
        return prefactor_form_code(self.prefactor_form)

    def contact_law(self, damping=0.0):
        """The grains' `ContactLaw`, with dashpots of coefficient `damping` between them."""
        return ContactLaw.of(self.alpha, self.prefactor_form, damping)

    @property
    def packing_fraction(self):
        return float(self.masses.sum() / (self.width * self.length))

    def rescaled(self, factor_x, factor_y):
        """Affine copy: x coordinates and L scaled by factor_x, y and W by factor_y."""
        positions = self.positions * np.array([factor_x, factor_y])
        return Packing(positions, self.radii.copy(), self.width * factor_y,
                       self.length * factor_x, self.alpha, self.prefactor_form, dict(self.history))

    def neighbor_list(self):
        nl = VerletList(self.radii, self.width, 0.0, self.length)
        nl.build(self.positions)
        return nl


def spatially_sorted(packing, strip=1.5):
    """The same packing with grains numbered strip by strip along x, then by y.

    Neighbours then sit close in memory, which keeps the force loops in cache and the threads
    of a parallel loop on separate parts of the box.
    """
    order = np.lexsort((packing.positions[:, 1], np.floor(packing.positions[:, 0] / strip)))
    return Packing(packing.positions[order], packing.radii[order], packing.width,
                   packing.length, packing.alpha, packing.prefactor_form, dict(packing.history))


def fire_parameters(packing, delta0):
    """FIRE time step from the stiffest wall contact at overlap delta0 (unit masses)."""
    k = contact_stiffness(wall_prefactor(packing.radii.max(), packing.form), delta0, packing.alpha)
    return FireParameters(dt_start=0.1 / np.sqrt(k))


def rattlers(first, second, wall_contacts, n, min_contacts=3):
    """Boolean mask of rattlers: grains with fewer than min_contacts contacts, removed iteratively."""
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
    stress         (xx, yy, xy) of the total stress: pair virial plus wall contacts, over W L
                   (units E*, positive in compression)
    pressure       (sigma_xx + sigma_yy) / 2
    packing_fraction, contact_number (Z over non-rattlers, wall contacts included),
    isostatic_contact_number  Z_iso = 4 - N_w / N', the Z of this box at jamming (N' non-rattlers,
                   N_w of their wall contacts): Maxwell's count with 2 N' degrees of freedom, one
                   zero mode (translation along the periodic y) and the one state of self-stress
                   that carries the pressure gives N_c + N_w = 2 N' contacts, and Z = (2 N_c +
                   N_w) / N'.  tests/test_packing.py finds N_c + N_w - 2 N' = 0 at delta0 = 1e-6.
    rattler_fraction, residual (max |F_i| over non-rattlers / mean contact force),
    mean_contact_force, left_wall_force, right_wall_force (per box, units E* x length),
    load_bearing_density   mass of the non-rattlers over W L: what a weak wave sets moving
    load_bearing_overlap   mean overlap of the contacts between non-rattlers (diameters)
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


def mechanical_state(packing, nl=None):
    """Measure a packing's PackingState."""
    nl = nl or packing.neighbor_list()
    args = (packing.positions, packing.radii, nl.pairs, nl.n_pairs, packing.width,
            packing.alpha, packing.form)
    forces = np.zeros_like(packing.positions)
    left, right, _ = compute_forces(
        packing.positions, None, *args[1:],
        0.0, 0.0, 0.0, packing.length, 0.0, forces,
        force_buffers(packing.n, nl.pairs.shape[1], numba.get_num_threads()),
    )
    _, virial, _, wall_contacts, _ = contact_observables(
        *args, 0.0, 0.0, 0.0, packing.length
    )
    first, second, overlap, pair_force = contact_pairs(*args)
    rattler = rattlers(first, second, wall_contacts, packing.n)
    stable = ~rattler
    keep = stable[first] & stable[second]
    stress = virial.sum(axis=0) / (packing.width * packing.length)
    mean_force = float(pair_force.mean()) if pair_force.size else 0.0
    n_stable = int(stable.sum())
    n_wall = wall_contacts[stable].sum()
    z = (2 * keep.sum() + n_wall) / n_stable if n_stable else 0.0
    fmax = np.sqrt((forces[stable] ** 2).sum(axis=1)).max() if n_stable else 0.0
    return PackingState(
        mean_overlap=float(overlap.mean()) if overlap.size else 0.0,
        stress=stress,
        pressure=float(0.5 * (stress[0] + stress[1])),
        packing_fraction=packing.packing_fraction,
        contact_number=float(z),
        isostatic_contact_number=float(4.0 - n_wall / n_stable) if n_stable else 4.0,
        rattler_fraction=float(rattler.mean()),
        residual=float(fmax / mean_force) if mean_force > 0 else np.inf,
        mean_contact_force=mean_force,
        left_wall_force=float(left),
        right_wall_force=float(right),
        load_bearing_density=float(packing.masses[stable].sum() / (packing.width * packing.length)),
        load_bearing_overlap=float(overlap[keep].mean()) if keep.any() else 0.0,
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
                                     packing.width, packing.alpha, packing.form)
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


def relax(packing, tolerance, overlap_scale, max_rounds=6, max_iterations=None, step_overlap=None):
    """Minimise until the residual (max |F_i| of non-rattlers over the mean contact force) is
    below `tolerance`.  overlap_scale, the overlap the packing is expected to have, sets FIRE's
    time step (unless step_overlap is given) and, until a first round has measured the mean
    contact force, its force scale.

    The first round's stopping force is fixed in advance from overlap_scale, never from a
    measured mean force: a state below jamming has a mean force that falls without end, and
    chasing it took millions of iterations.  max_iterations: a round that does not converge
    within it ends the relaxation, unconverged (default: FIRE's own limit, and further rounds).

    Returns (PackingState, iterations, converged).
    """
    params = fire_parameters(packing, overlap_scale if step_overlap is None else step_overlap)
    nl = packing.neighbor_list()
    reference_force = _estimated_contact_force(packing, overlap_scale)
    limit = {} if max_iterations is None else {"max_iterations": max_iterations}
    iterations = 0
    for _ in range(max_rounds):
        result = minimise(packing.positions, packing.radii, packing.width, packing.length,
                          packing.contact_law(), tolerance * reference_force, params,
                          neighbor_list=nl, **limit)
        iterations += result.iterations
        state = mechanical_state(packing, nl)
        if max_iterations is not None and not result.converged:
            return state, iterations, False
        if state.residual <= tolerance or not is_jammed(state, overlap_scale):
            return state, iterations, result.converged
        # Rattlers are excluded from the residual but not from FIRE's max |F_i|: aim a little
        # below the measured mean force so the next round ends inside the tolerance.
        reference_force = 0.5 * state.mean_contact_force
    return state, iterations, False


def is_jammed(state, overlap_scale):
    """Whether a relaxed state carries load: an isostatic-or-better network (Z >= 3 counts the
    walls' contacts) with overlaps above 1 % of the scale it was expected to have."""
    return state.contact_number >= 3.0 and state.mean_overlap > 1e-2 * overlap_scale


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
                 max_rescalings=60, log=None):
    """A mechanically stable packing of n disks at a target mean overlap delta0 or pressure.

    aspect is L/W (L along the piston's motion).  Returns (Packing, PackingReport).  The
    packing is the last of a one-target `decompression_series`.
    """
    targets = None if delta0 is None else [delta0]
    pressures = None if pressure is None else [pressure]
    return decompression_series(n, targets, pressures, aspect, seed, alpha, prefactor_form,
                                tolerance, target_accuracy, max_rescalings, log)[-1]


def decompression_series(n, delta0=None, pressure=None, aspect=1.0, seed=0, alpha=2.5,
                         prefactor_form="paper", tolerance=1e-6, target_accuracy=5e-3,
                         max_rescalings=60, log=None):
    """Packings of one seed at several targets (a list of delta0 or of pressures), made by one
    decompression from a dense random state.  Returns [(Packing, PackingReport)] in the order
    of the targets given.

    Protocol: random positions at phi = PHI_START, relaxed, then affine rescalings of box and
    positions, each followed by a relaxation.  Each rescaling aims at most a factor
    DECOMPRESSION_STEP below the current value, by a secant over phi through the last two
    jammed states, so that the series approaches jamming from above and never has to relax a
    state below it.  Intermediate states are relaxed to FIRE_TOLERANCE only; a state within
    5 target_accuracy of a target is relaxed to `tolerance`, and stored when within
    target_accuracy.  The next target starts from the stored packing.
    """
    kinds = [(name, values) for name, values in (("delta0", delta0), ("pressure", pressure))
             if values is not None]
    if len(kinds) != 1 or not len(kinds[0][1]):
        raise ValueError("give exactly one of delta0 (target mean overlaps) or pressure")
    target_kind, values = kinds[0]
    for value in values:
        check_packing_parameters(n, **{target_kind: value}, aspect=aspect, alpha=alpha)
    prefactor_form_code(prefactor_form)
    # P ~ delta**(3/2) near jamming: the secant works on P**(2/3), an overlap scale
    targets = [v if target_kind == "delta0" else v ** (2.0 / 3.0) for v in values]
    rng = np.random.default_rng(seed)
    radii = random_radii(n, rng)
    grain_area = float(np.sum(np.pi * radii**2))
    width, length = box_size(n, PHI_START, aspect, grain_area)
    positions = np.column_stack([
        rng.uniform(radii, length - radii), rng.uniform(0.0, width, size=n)
    ])
    packing = Packing(positions, radii, width, length, float(alpha), prefactor_form)
    start = time.perf_counter()
    iterations = 0
    phi = PHI_START
    # Before the first jammed state, the overlap at phi ~ 0.9 is a few percent.
    aim = 0.55 * (phi - 0.842)
    history = []  # (phi, value) of jammed states, newest last
    unjammed_phi = None
    results = {}
    pending = sorted(range(len(targets)), key=lambda k: -targets[k])
    for rescaling in range(max_rescalings):
        target = targets[pending[0]]
        close = history and abs(history[-1][1] - target) < 5 * target_accuracy * target
        tol = tolerance if close else max(tolerance, FIRE_TOLERANCE)
        state, its, converged = relax(packing, tol, aim) if rescaling else _relax_random_start(packing, tol, aim)
        iterations += its
        value = _target_value(state, target_kind)
        if log:
            log(f"packing: phi={phi:.6f} {target_kind}={value:.4e} (aim {aim:.4e}, target "
                f"{target:.4e}) residual={state.residual:.1e} iterations={its}")
        if not is_jammed(state, aim):
            unjammed_phi = phi
            phi_next = phi + 0.01 if not history else 0.5 * (phi + history[-1][0])
        else:
            history.append((phi, value))
            if abs(value - target) <= target_accuracy * target and tol == tolerance:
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
                # delta0 ~ 0.55 (phi - phi_J) for these polydisperse disks: a first guess only.
                phi_next = phi + (aim - value) / 0.55
            else:
                (p0, v0), (p1, v1) = history[-2], history[-1]
                slope = (v1 - v0) / (p1 - p0) if p1 != p0 and v1 != v0 else 0.55
                phi_next = p1 + (aim - v1) / slope
            if unjammed_phi is not None and phi_next <= unjammed_phi:
                phi_next = 0.5 * (unjammed_phi + phi)
        scale = np.sqrt(phi / phi_next)
        packing = packing.rescaled(scale, scale)
        phi = phi_next
    raise RuntimeError(
        f"packing did not reach {target_kind}={values[pending[0]]:.3e} within {max_rescalings} "
        f"rescalings (last {value:.3e}); raise max_rescalings or loosen target_accuracy"
    )


def uniaxial_modulus(packing, overlap_scale, strain=None, tolerance=1e-6, linearity=0.02,
                     max_halvings=6):
    """P-wave modulus M = d sigma_xx / d epsilon_xx of a packing in the piston geometry.

    Compresses and stretches along x by +-strain (default delta0 / 20), re-minimises each and
    takes the central difference; then again at a quarter of that strain.  Near jamming a
    strain of delta0 / 20 can already rearrange the contacts (N = 2000 at delta0 = 1e-4: one
    packing in 8 gave c_M 30 % high), so the strain is quartered, up to max_halvings times,
    until the two differences agree within `linearity`.  The strain of the first contact change
    falls as 1/N: N = 4400 at delta0 = 1e-3 (seed 5, one thread) gave M = 7.23, 6.70, 4.66,
    7.37, 7.32 e-3 at delta0/20 and four quarterings of it, with Z changing between compression
    and extension down to 3e-6 (the same at FIRE residual 1e-8, so contact changes, not noise); the larger strain's, the less noisy,
    is returned (max_halvings = 0: one difference, unchecked).  Returns (M, c_M) with c_M = sqrt(M / rho0), rho0 = phi (grain density 1):
    the linear sound speed along x.  Raises RuntimeError if no strain gives a linear response.
    """
    strain = overlap_scale / 20.0 if strain is None else strain

    def central_difference(step):
        sigma = []
        for sign in (1.0, -1.0):
            strained = packing.rescaled(1.0 - sign * step, 1.0)
            state, _, _ = relax(strained, tolerance, overlap_scale)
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


def packing_dataset(packing, state=None, extra=None):
    """A Packing (and optionally its measured PackingState and extra scalars) as a Dataset."""
    ds = xr.Dataset(
        {
            "position": (("grain", "component"), packing.positions,
                         {"long_name": "grain centre (x, y)", "units": "diameter"}),
            "radius": ("grain", packing.radii, {"long_name": "grain radius", "units": "diameter"}),
        },
        coords={"component": ("component", np.array(["x", "y"]),
                              {"long_name": "Cartesian component", "units": "1"})},
    )
    ds.attrs.update({"box_width": packing.width, "box_length": packing.length,
                     "alpha": packing.alpha, "prefactor_form": packing.prefactor_form})
    if state is not None:
        ds["stress"] = ("stress_component", np.asarray(state.stress),
                        {"long_name": "total stress (virial plus walls), positive in compression",
                         "units": "E*"})
        ds = ds.assign_coords(stress_component=("stress_component", np.array(["xx", "yy", "xy"]),
                                                {"long_name": "stress tensor component", "units": "1"}))
        for name, long_name, units in (
            ("mean_overlap", "mean grain-grain contact overlap delta0", "diameter"),
            ("pressure", "pressure (sigma_xx + sigma_yy) / 2", "E*"),
            ("packing_fraction", "packing fraction phi", "1"),
            ("contact_number", "contact number Z of non-rattlers", "1"),
            ("isostatic_contact_number", "isostatic Z_iso = 4 - N_w / N' of the box (N_w wall contacts "
             "of the N' non-rattlers)", "1"),
            ("rattler_fraction", "fraction of rattlers", "1"),
            ("residual", "max |F_i| of non-rattlers over the mean contact force", "1"),
            ("mean_contact_force", "mean grain-grain contact force", "E* diameter"),
            ("load_bearing_density", "mass of the non-rattlers per area", "mass / diameter^2"),
            ("load_bearing_overlap", "mean overlap of the contacts between non-rattlers",
             "diameter"),
        ):
            ds[name] = ((), getattr(state, name), {"long_name": long_name, "units": units})
    for name, (value, long_name, units) in (extra or {}).items():
        ds[name] = ((), value, {"long_name": long_name, "units": units})
    return ds


def packing_from_dataset(ds):
    """The Packing stored by `packing_dataset`."""
    return Packing(
        positions=np.array(ds["position"].values, dtype=float),
        radii=np.array(ds["radius"].values, dtype=float),
        width=float(ds.attrs["box_width"]),
        length=float(ds.attrs["box_length"]),
        alpha=float(ds.attrs["alpha"]),
        prefactor_form=str(ds.attrs["prefactor_form"]),
    )
