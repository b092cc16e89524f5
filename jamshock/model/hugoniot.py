"""A material's shock speed from its static stress-strain response: the Rayleigh line.

Across a steady front moving at v_S into material at rest (density rho0, stress sigma_0), mass
and momentum are conserved exactly, whatever the material:

    u_P = eps v_S                                    (mass; eps the strain behind the front)
    rho0 v_S u_P = sigma_S - sigma_0                 (momentum)

so v_S = sqrt((sigma_S - sigma_0) / (rho0 eps)).  Given sigma_S(eps), the stress of the
compressed state, this is the material's Hugoniot v_S(u_P).  For the chain, sigma_S(eps) of
Hertzian contacts at overlap delta0 + eps (2R - delta0) makes it Eqs. 2 + 5
(`model.theory`); for a packing, its quasi-static path (`systems.compression`) gives its own.
Stress in E*, density in mass / diameter^2 (2D), speeds in v_g.

Energy is conserved too: per grain of area v0 at rest, the internal energy rises by
(1/2)(sigma_S + sigma_0) eps v0, the work of the mean stress along the Rayleigh line.  A
quasi-static path stores only part of it as elastic energy; the rest is heat.  With a
Mie–Grüneisen law sigma(eps, heat) = sigma_c(eps) + Gamma(eps) heat / v, v = v0 (1 - eps), the
three conservation laws close on sigma_S(eps) with no further input (`mie_gruneisen_stress`).
"""

import numpy as np


def strain_grid(delta0, largest, per_decade=3):
    """The strains of a path: the points 10^(k / per_decade) from the largest at or below
    0.1 delta0 to the smallest at or above `largest`, shape (S,).  Every delta0 shares the grid,
    so paths at different delta0 line up on one strain coordinate."""
    low = np.floor(per_decade * np.log10(0.1 * delta0) + 1e-9)
    high = np.ceil(per_decade * np.log10(largest) - 1e-9)
    if high < low:
        raise ValueError(f"largest={largest!r} lies below 0.1 delta0 = {0.1 * delta0!r}: no strain to cover")
    return 10.0 ** (np.arange(low, high + 1) / per_decade)


def rayleigh_line(strain, stress, stress0, density):
    """(u_P, v_S) of steady fronts to the states (strain, stress) (arrays, same shape) from
    the state at rest at stress0 with density rho0.  NaN where the stress has not risen."""
    strain, jump = np.asarray(strain, dtype=float), np.asarray(stress, dtype=float) - stress0
    with np.errstate(invalid="ignore", divide="ignore"):
        v_s = np.where(jump > 0, np.sqrt(np.abs(jump) / (density * strain)), np.nan)
    return strain * v_s, v_s


def linear_extension(strain, v_s, c, points=12, decades=4.0):
    """The path below its first strain: sigma - sigma_0 = M eps + b eps^2 with M = rho0 c^2 (the
    linear modulus) and b from the first point, i.e. v_S^2 = c^2 + (v_1^2 - c^2) eps / eps_1.
    Returns (strain, v_S) of `points` strains from eps_1 10^-decades up to (not including)
    eps_1, then the path itself."""
    low = strain[0] * np.logspace(-decades, 0.0, points, endpoint=False)
    extended = np.sqrt(c * c + (v_s[0] ** 2 - c * c) * low / strain[0])
    return np.concatenate([low, strain]), np.concatenate([extended, v_s])


def _extended_path(strain, v_s, c):
    """The finite points of one Hugoniot (strain, v_S (S,)) with `linear_extension` below them,
    or alone where c is not finite (a material with no linear sound speed: nothing is known
    below the path); None with fewer than two."""
    keep = np.isfinite(v_s)
    if keep.sum() < 2:
        return None
    strain, v_s = np.asarray(strain)[keep], np.asarray(v_s)[keep]
    return linear_extension(strain, v_s, c) if np.isfinite(c) else (strain, v_s)


def _along(x, grid, v_s, c):
    """v_S at x (any shape) by log-log interpolation over increasing `grid`: c below it, NaN
    above it and where x is not positive."""
    x = np.asarray(x, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        log_x = np.log(x)
        v = np.exp(np.interp(log_x, np.log(grid), np.log(v_s), left=np.log(c), right=np.nan))
    return np.where(np.isfinite(log_x), v, np.nan)


def _along_error(x, grid, v_s):
    """The step's error of `_along` at x, relative: twice the largest |log| difference between
    the log-log line through the two grid points around x and the parabolas through them and one
    neighbour on either side (what a smoother path through the same states would give).  On
    Hertz's Hugoniot the spread alone is about the error, and twice it bounds nine errors in ten
    (tests/test_structure.py); the structure study checks it again on the packings' own paths
    (`studies.structure.left_out_check`).  NaN where x is off the grid or it has fewer than
    three points."""
    x, lg, lv = np.asarray(x, dtype=float), np.log(grid), np.log(v_s)
    out = np.full(x.shape, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        lx = np.log(x)
    inside = np.isfinite(lx) & (lx >= lg[0]) & (lx <= lg[-1])
    if lg.size < 3 or not inside.any():
        return out
    k = np.clip(np.searchsorted(lg, lx[inside], side="right") - 1, 0, lg.size - 2)
    line = np.interp(lx[inside], lg, lv)
    error = np.zeros(k.shape)
    for third in (k - 1, k + 2):
        ok = (third >= 0) & (third < lg.size)
        t = np.clip(third, 0, lg.size - 1)
        points = np.stack([k, k + 1, t])
        with np.errstate(invalid="ignore", divide="ignore"):  # the clipped third point, where not ok
            parabola = sum(lv[points[a]] * np.prod([(lx[inside] - lg[points[b]]) / (lg[points[a]] - lg[points[b]])
                                                    for b in range(3) if b != a], axis=0) for a in range(3))
        error = np.where(ok, np.maximum(error, np.abs(parabola - line)), error)
    out[inside] = 2.0 * error
    return out


def speed_at_strain(strains, strain, v_s, c):
    """v_S of the Rayleigh line at `strains` (any shape) along one Hugoniot given at increasing
    strains (strain, v_S (S,)), interpolated in log-log and continued below its first strain by
    `linear_extension`; NaN beyond its last strain."""
    path = _extended_path(strain, v_s, c)
    if path is None:
        return np.full(np.shape(strains), np.nan)
    return _along(strains, *path, c)


def speed_at(u_p, strain, v_s, c):
    """v_S at piston speeds u_p (any shape) along one Hugoniot given at increasing strains
    (strain, v_S (S,)), continued below its first strain by `linear_extension` to the linear
    sound speed c (v_S -> c as u_P -> 0); c = NaN, for a material with no linear response,
    leaves NaN below the path's first u_P.  NaN above the path's largest u_P, where it has no
    data, and everywhere if u_P = eps v_S does not increase along the path (a Hugoniot that
    folds back has no single v_S(u_P))."""
    path = _extended_path(strain, v_s, c)
    if path is None:
        return np.full(np.shape(u_p), np.nan)
    path_u = path[0] * path[1]
    if np.any(np.diff(path_u) <= 0):
        return np.full(np.shape(u_p), np.nan)
    return _along(u_p, path_u, path[1], c)


def speed_error_at(u_p, strain, v_s, c):
    """The relative error that the path's step leaves in `speed_at` (same arguments): the
    spread of smoother interpolants through the same states (`_along_error`).  Below the
    path's first strain, where `linear_extension` stands in for the path, the whole departure
    from the sound speed, |ln(v_S / c)|: the extension lies between c and the path's first
    state.  NaN where speed_at is."""
    path = _extended_path(strain, v_s, c)
    speed = speed_at(u_p, strain, v_s, c)
    if path is None or not np.isfinite(speed).any():
        return np.full(np.shape(u_p), np.nan)
    keep = path[0] >= np.asarray(strain)[np.isfinite(v_s)][0]
    error = _along_error(u_p, (path[0] * path[1])[keep], path[1][keep])
    with np.errstate(invalid="ignore", divide="ignore"):
        below = np.abs(np.log(speed / c))
    return np.where(np.isfinite(speed), np.where(np.isfinite(error), error, below), np.nan)


def mie_gruneisen_stress(strain, cold_stress, cold_energy, gamma, stress0, energy0, area0):
    """(sigma_S, heat) of the shocked state at each strain of a Mie–Grüneisen material (arrays,
    one shape): the cold curve sigma_c(eps) and e_c(eps) (contact energy per grain), the
    Grüneisen parameter Gamma(eps), and the state at rest (sigma_0, e_0, area per grain v0).

    Energy, e_c + heat - e_0 = (1/2)(sigma_S + sigma_0) eps v0, and the thermal stress,
    sigma_S = sigma_c + Gamma heat / (v0 (1 - eps)), are linear in (sigma_S, heat):

        sigma_S = [sigma_c + g (e_0 - e_c + sigma_0 eps v0 / 2)] / (1 - g eps v0 / 2),
        g = Gamma / (v0 (1 - eps)),

    and heat follows from the energy.  NaN where 1 - g eps v0 / 2 <= 0 (no shocked state: the
    thermal stress would outgrow the work that makes it)."""
    strain, cold_stress, cold_energy, gamma = (np.asarray(a, dtype=float) for a in (strain, cold_stress, cold_energy, gamma))
    g = gamma / (area0 * (1.0 - strain))
    denominator = 1.0 - 0.5 * g * strain * area0
    with np.errstate(invalid="ignore", divide="ignore"):
        stress = np.where(denominator > 0, (cold_stress + g * (energy0 - cold_energy + 0.5 * stress0 * strain * area0))
                          / denominator, np.nan)
    heat = energy0 + 0.5 * (stress + stress0) * strain * area0 - cold_energy
    return stress, heat


def gruneisen_at(gamma, fractions, fraction):
    """Gamma at a heat `fraction` (of 1/2 m u_P^2; any shape) from its values `gamma` (F, ...)
    at the measured `fractions` (F,), linear in the heat between them and held beyond them:
    sigma(eps, heat) through the heated states, not a Gamma(eps) of one heat."""
    fractions = np.asarray(fractions, dtype=float)
    gamma = np.broadcast_to(np.asarray(gamma, dtype=float), (fractions.size,) + np.broadcast_shapes(
        np.shape(gamma)[1:], np.shape(fraction)))
    if fractions.size == 1:
        return gamma[0].copy()
    f = np.broadcast_to(np.clip(fraction, fractions[0], fractions[-1]), gamma.shape[1:])
    k = np.clip(np.searchsorted(fractions, f, side="right") - 1, 0, fractions.size - 2)
    weight = (f - fractions[k]) / (fractions[k + 1] - fractions[k])
    low = np.take_along_axis(gamma, k[None], axis=0)[0]
    high = np.take_along_axis(gamma, (k + 1)[None], axis=0)[0]
    return low + weight * (high - low)
