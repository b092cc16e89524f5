"""The paper's analytic model of a steady front (Eqs. 2 and 5) and its limits.

With x = delta_S / delta0 the compression ratio across the front, c the linear sound speed and
u* = c delta0 / (2R - delta0):

  Eq. 5        v_S / c = sqrt((x**(alpha-1) - 1) / ((alpha - 1) (x - 1)))
  Eqs. 2 + 5   u_P / u* = (v_S / c) (x - 1)

These are the Rankine-Hugoniot conditions (mass and momentum) of a precompressed chain with
force eps delta**(alpha-1), exact for any steady front with small dissipation.
"""

import numpy as np
from scipy.optimize import brentq


def front_speed_ratio(x, alpha=2.5):
    """v_S / c at compression ratio x = delta_S / delta0 (Eq. 5); the limit x -> 1 gives 1."""
    x = np.asarray(x, dtype=float)
    near = np.abs(x - 1.0) < 1e-8
    safe = np.where(near, 2.0, x)
    ratio = np.sqrt((safe ** (alpha - 1.0) - 1.0) / ((alpha - 1.0) * (safe - 1.0)))
    # Taylor expansion around x = 1: 1 + (alpha - 2)(x - 1)/4.
    return np.where(near, 1.0 + (alpha - 2.0) * (x - 1.0) / 4.0, ratio)


def mass_balance(delta0, *, u_p=None, v_s=None, delta_s=None, diameter=1.0):
    """Eq. 2, mass conservation across a steady front, v_S (delta_S - delta0) = u_P (2R -
    delta0), solved for the one of u_p, v_s and delta_s left out.  Arrays broadcast; lengths in
    diameters (2R = `diameter`)."""
    missing = [name for name, value in (("u_p", u_p), ("v_s", v_s), ("delta_s", delta_s))
               if value is None]
    if len(missing) != 1:
        raise ValueError(f"mass_balance needs exactly two of u_p, v_s and delta_s; "
                         f"{' and '.join(missing) or 'none'} missing")
    if v_s is None:
        return u_p * (diameter - delta0) / (delta_s - delta0)
    if delta_s is None:
        return delta0 + u_p * (diameter - delta0) / v_s
    return v_s * (delta_s - delta0) / (diameter - delta0)


def piston_speed_ratio(x, alpha=2.5):
    """u_P / u* at compression ratio x (Eqs. 2 and 5)."""
    x = np.asarray(x, dtype=float)
    return front_speed_ratio(x, alpha) * (x - 1.0)


def compression_ratio(up_ratio, alpha=2.5):
    """x = delta_S / delta0 that a piston at u_P / u* = up_ratio produces (inverts Eqs. 2 + 5)."""
    up_ratio = float(up_ratio)
    if up_ratio <= 0.0:
        raise ValueError(f"up_ratio={up_ratio!r} must be > 0")
    hi = 2.0
    while piston_speed_ratio(hi, alpha) < up_ratio:
        hi *= 2.0
    return brentq(lambda x: piston_speed_ratio(x, alpha) - up_ratio, 1.0, hi, xtol=1e-14, rtol=1e-14)


def chain_sound_speed(delta0, eps, mass, alpha=2.5, diameter=1.0):
    """Linear sound speed of a chain of grains precompressed to delta0: c = a sqrt(k / m),
    a = diameter - delta0 the spacing, k = (alpha - 1) eps delta0**(alpha - 2)."""
    k = (alpha - 1.0) * eps * delta0 ** (alpha - 2.0)
    return (diameter - delta0) * np.sqrt(k / mass)


def crossover_factor(alpha=2.5):
    """u_P* / u* = (alpha - 1)^(1/(alpha - 2)) from matching the weak and strong asymptotes
    (2.25 for Hertz); 1 for the linear contact, which has no strong regime."""
    return (alpha - 1.0) ** (1.0 / (alpha - 2.0)) if alpha > 2.0 else 1.0


def crossover_estimate(c_modulus, delta0, alpha=2.5):
    """u_P*_est = (alpha-1)^(1/(alpha-2)) c_M delta0 / (2R - delta0), 2.25 c_M delta0/(1 - delta0)
    for Hertz: the piston speed scale every u_P ratio of the config refers to."""
    return crossover_factor(alpha) * crossover_speed(c_modulus, delta0)


def model_strain(up_ratio, delta0, alpha=2.5, diameter=1.0):
    """Strain u_P / v_S behind the model's front at u_P = up_ratio u_P*_est (the workflow's
    ratios): mass conservation with Eqs. 2 + 5 gives u_P / v_S = (x - 1) u* / c, that is
    (x - 1) delta0 / (2R - delta0).  It depends on delta0 and the ratio only, not on c, so the
    workflow can choose each delta0's runs before any packing exists."""
    x = compression_ratio(crossover_factor(alpha) * up_ratio, alpha)
    return mass_balance(delta0, v_s=1.0, delta_s=x * delta0, diameter=diameter)


def ratios_within_strain(up_ratios, delta0, strain_max, alpha=2.5):
    """The u_P ratios of `up_ratios` whose `model_strain` at delta0 is at most strain_max, in
    their order: the runs that stay inside Hertz's small-strain range."""
    return [r for r in up_ratios if model_strain(r, delta0, alpha) <= strain_max]


def crossover_speed(c, delta0, diameter=1.0):
    """u* = c delta0 / (2R - delta0), the piston speed scale of Eqs. 2 and 5."""
    return c * delta0 / (diameter - delta0)


def effective_potential(delta, delta0, v_s, eps, mass, alpha=2.5, radius=0.5):
    """W(delta) of Eq. 4, as the paper writes it:

    W = 24 eps/(m alpha v_S^2) (delta^alpha - delta0^alpha) - 3/R^2 (delta^2 - delta0^2)
        - 24 delta0 (eps delta0^(alpha-2)/(m v_S^2) - 1/(4 R^2)) (delta - delta0)

    Integrating Eq. 3 twice for delta(x - v_S t) gives delta'' = -W'(delta)/2, i.e. the
    conservation law delta'^2 + W = 0: Eq. 4 is twice the potential of the paper's
    "1/2 delta'^2 + W = 0".  The stationary points, and so Eq. 5, do not depend on the factor.
    """
    delta = np.asarray(delta, dtype=float)
    k = eps / (mass * v_s**2)
    return (24.0 * k / alpha * (delta**alpha - delta0**alpha)
            - 3.0 / radius**2 * (delta**2 - delta0**2)
            - 24.0 * delta0 * (k * delta0 ** (alpha - 2.0) - 1.0 / (4.0 * radius**2)) * (delta - delta0))


def effective_force(delta, delta0, v_s, eps, mass, alpha=2.5, radius=0.5):
    """-dW/d delta / 2: the force on the effective particle (delta'' = -W'/2)."""
    delta = np.asarray(delta, dtype=float)
    k = eps / (mass * v_s**2)
    return -(12.0 * k * (delta ** (alpha - 1.0) - delta0 ** (alpha - 1.0))
             - 3.0 / radius**2 * (delta - delta0))


def viscous_rate(damping, mass, v_s, radius=0.5):
    """nu in delta'' = -W'/2 - nu delta' for a chain with dashpots gamma between neighbours:
    nu = 12 gamma / (m v_S) (Eq. 3 with the viscous term gamma (2R)^2/m delta_txx)."""
    return 12.0 * damping / (mass * v_s)


def critical_damping(delta_s, delta0, v_s, eps, mass, alpha=2.5, radius=0.5):
    """gamma at which the linearised effective particle is critically damped at delta_S:
    nu_c = 2 sqrt(W''(delta_S)/2), gamma_c = nu_c m v_S / 12."""
    k = eps / (mass * v_s**2)
    curvature = 12.0 * k * (alpha - 1.0) * delta_s ** (alpha - 2.0) - 3.0 / radius**2
    return 2.0 * np.sqrt(max(curvature, 0.0)) * mass * v_s / 12.0


def model_energies(compression, alpha=2.5):
    """(K, U) per grain of the 1D chain behind a steady front at x = delta_S/delta0, in units of
    eps delta0^alpha: K = m u_P^2 / 2 with u_P from Eqs. 2 + 5, U = eps (delta_S^alpha -
    delta0^alpha) / alpha (the rise of one contact's energy)."""
    x = np.asarray(compression, dtype=float)
    return 0.5 * (x ** (alpha - 1.0) - 1.0) * (x - 1.0), (x**alpha - 1.0) / alpha
