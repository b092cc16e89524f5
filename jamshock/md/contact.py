"""Contact law, Eq. 1 of the paper: V_ij = eps_ij / alpha * delta_ij**alpha for delta_ij > 0.

Reduced units: lengths in mean grain diameter 2R = 1, mass in grain density 1 (m_i = pi R_i**2),
pressure in the effective Young modulus E* = 1, so the sound speed inside a grain is v_g = 1.

Two forms of the stiffness prefactor eps_ij (physics notes):
  PAPER    eps_ij = 4/3 E* R_i R_j / (R_i + R_j)           (as the paper writes it; default)
  TEXTBOOK eps_ij = 4/3 E* sqrt(R_i R_j / (R_i + R_j))     (Hertz's own result)
A flat wall is the R_j -> infinity limit: eps = 4/3 E* R_i (textbook: 4/3 E* sqrt(R_i)).
Only prefactors differ between the forms, never exponents.

All functions are scalar Numba kernels, inlined into the loops that call them.
"""

import math
from typing import NamedTuple

import numba as nb

PAPER = 0
TEXTBOOK = 1
PREFACTOR_FORMS = {"paper": PAPER, "textbook": TEXTBOOK}

ALPHA_MIN = 2.0
ALPHA_MAX = 4.0


class ContactLaw(NamedTuple):
    """The contact law as the compiled loops take it.  `prefactor_form` is a form's name
    everywhere (config, files, `Packing`); `form` is always its integer code, PAPER or
    TEXTBOOK (`prefactor_form_code`), and only kernels see it."""

    alpha: float       # exponent of Eq. 1 (Hertz: 5/2)
    form: int          # PAPER or TEXTBOOK
    damping: float     # dashpot coefficient gamma between touching grains (0: none)

    @classmethod
    def of(cls, alpha, prefactor_form, damping=0.0):
        """From the exponent and the form's name; the types fixed, so that one compiled
        version of a loop serves every call."""
        return cls(float(alpha), prefactor_form_code(prefactor_form), float(damping))


def prefactor_form_code(name):
    """Integer code of a prefactor form name ('paper' or 'textbook')."""
    try:
        return PREFACTOR_FORMS[name]
    except KeyError:
        raise ValueError(
            f"prefactor_form={name!r} is not allowed; use one of {sorted(PREFACTOR_FORMS)}"
        ) from None


@nb.njit(cache=True, inline="always")
def _power(delta, exponent):
    # Hertz is the common case: delta**1.5 and delta**0.5 by sqrt are several times cheaper than pow.
    if exponent == 1.5:
        return delta * math.sqrt(delta)
    if exponent == 0.5:
        return math.sqrt(delta)
    if exponent == 1.0:
        return delta
    if exponent == 0.0:
        return 1.0
    return delta**exponent


@nb.njit(cache=True, inline="always")
def pair_prefactor(radius_i, radius_j, form):
    """eps_ij of Eq. 1 for two disks of radii R_i, R_j (units E* x length)."""
    reduced = radius_i * radius_j / (radius_i + radius_j)
    if form == TEXTBOOK:
        reduced = math.sqrt(reduced)
    return 4.0 / 3.0 * reduced


def mean_pair_prefactor(form):
    """eps of two grains of the mean radius R = 1/2."""
    return pair_prefactor(0.5, 0.5, form)


@nb.njit(cache=True, inline="always")
def wall_prefactor(radius_i, form):
    """eps of a disk of radius R_i against a flat wall (R_j -> infinity in eps_ij)."""
    if form == TEXTBOOK:
        return 4.0 / 3.0 * math.sqrt(radius_i)
    return 4.0 / 3.0 * radius_i


@nb.njit(cache=True, inline="always")
def contact_energy(eps, delta, alpha):
    """V = eps / alpha * delta**alpha for delta > 0, else 0 (Eq. 1)."""
    if delta <= 0.0:
        return 0.0
    return eps / alpha * delta * _power(delta, alpha - 1.0)


@nb.njit(cache=True, inline="always")
def contact_force(eps, delta, alpha):
    """Repulsive normal force magnitude F = dV/d delta = eps * delta**(alpha - 1)."""
    if delta <= 0.0:
        return 0.0
    return eps * _power(delta, alpha - 1.0)


@nb.njit(cache=True, inline="always")
def contact_stiffness(eps, delta, alpha):
    """Normal stiffness k = dF/d delta = (alpha - 1) * eps * delta**(alpha - 2)."""
    if delta <= 0.0:
        return 0.0
    return (alpha - 1.0) * eps * _power(delta, alpha - 2.0)


def check_alpha(alpha):
    """Raise ValueError unless ALPHA_MIN <= alpha <= ALPHA_MAX."""
    if not (ALPHA_MIN <= float(alpha) <= ALPHA_MAX):
        raise ValueError(
            f"alpha={alpha!r} is not allowed; the contact exponent must lie in "
            f"[{ALPHA_MIN}, {ALPHA_MAX}] (Hertz: 2.5)"
        )
    return float(alpha)
