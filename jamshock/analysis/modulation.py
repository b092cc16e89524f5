"""The shape of a front driven by a curved piston (Fig. 2c): its modulation along y and its decay.

The piston face x_w(y, t) = u_P t + A (sin(k y) - 1), k = 2 pi / lambda, imprints a modulation
on the front.  The front's shape is read from when each grain is reached: a grain at (x, y) is
reached at t_a(x, y) = (x - a(x) sin(k y) - b(x) cos(k y) - x_0) / v_S, so in a slab of grains
around x a least-squares fit  t_a = t_slab + s sin(k y) + c cos(k y)  gives the front's
modulation as it passed x:  a = -v_S s (in phase with the piston: a > 0 leads where the piston
leads), b = -v_S c (out of phase, zero up to noise; its scatter measures the noise).  Using every
grain of a slab, rather than a front position per y strip, averages the grain-scale roughness
of a disordered front down by the square root of the slab's grain count.

A stable front flattens: |a| decays as the front moves on, down to the roughness of a
disordered front (the scatter of b).  The decay is summarised by the rate Gamma of a fit
a(t) = a_0 exp(-Gamma t) over the slabs before |a| reaches that floor, and by the flattening
time t_flat at which it does.
"""

import numpy as np
import xarray as xr

from ..units import cf_attrs
from .locate import fit_speed

MIN_GRAINS = 20


def front_modulation(initial_positions, arrival_time, width, length, wavelength, slab_width,
                     window=(0.3, 0.75)):
    """Per slab of grains along x: the front's modulation in and out of phase with the piston.

    initial_positions (N, 2) [diameter], arrival_time (N,) [diameter / v_g] (NaN: not reached),
    box width and length [diameter].  Slabs of width slab_width [diameter] from x = 0; slabs with
    fewer than MIN_GRAINS reached grains are dropped.  v_S is fitted to the slabs' mean arrival
    times over the steady window (window x length).  Returns a Dataset over `slab`: x (slab
    centre), time (mean arrival), modulations a = -v_S s and b = -v_S c [diameter] with their
    standard errors, grains per slab, and v_S.
    """
    if not 0.0 < wavelength <= width or abs(width / wavelength - round(width / wavelength)) > 1e-9:
        raise ValueError(f"wavelength={wavelength!r} is not allowed; it must divide the box width "
                         f"{width!r} (the piston face must be periodic in y)")
    x, y = initial_positions[:, 0], initial_positions[:, 1]
    k = 2.0 * np.pi / wavelength
    edges = np.arange(0.0, length + 1e-12, slab_width)
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (x >= lo) & (x < hi) & np.isfinite(arrival_time)
        if inside.sum() < MIN_GRAINS:
            continue
        design = np.column_stack([np.ones(inside.sum()), np.sin(k * y[inside]), np.cos(k * y[inside])])
        coef, residual, *_ = np.linalg.lstsq(design, arrival_time[inside], rcond=None)
        dof = inside.sum() - 3
        sigma2 = float(residual[0]) / dof if residual.size else 0.0
        errors = np.sqrt(np.diag(sigma2 * np.linalg.inv(design.T @ design)))
        rows.append((0.5 * (lo + hi), *coef, *errors[1:], inside.sum()))
    if len(rows) < 3:
        raise ValueError(f"only {len(rows)} slabs of {slab_width!r} diameters hold "
                         f"{MIN_GRAINS}+ reached grains; the front must cross more of the box")
    centre, t_slab, s, c, s_err, c_err, grains = (np.array(col) for col in zip(*rows))
    steady = (centre >= window[0] * length) & (centre <= window[1] * length)
    v_s = fit_speed(t_slab[steady], centre[steady])[0]
    return xr.Dataset(
        {
            "time": ("slab", t_slab, cf_attrs("mean time the front reached the slab", "diameter / v_g")),
            "modulation": ("slab", -v_s * s, cf_attrs(
                "front modulation in phase with the piston, a (front x = ... + a sin(ky))", "diameter")),
            "modulation_err": ("slab", v_s * s_err, cf_attrs("standard error of a", "diameter")),
            "modulation_quadrature": ("slab", -v_s * c, cf_attrs(
                "front modulation out of phase with the piston, b (noise)", "diameter")),
            "modulation_quadrature_err": ("slab", v_s * c_err, cf_attrs("standard error of b", "diameter")),
            "slab_grains": ("slab", grains, cf_attrs("grains reached in the slab", "1")),
            "v_s": ((), v_s, cf_attrs("front speed from the slabs' mean arrival times", "v_g")),
        },
        coords={"x": ("slab", centre, cf_attrs("slab centre (initial grain positions)", "diameter"))},
    )


def decay(time, modulation, modulation_err, floor):
    """How the modulation dies out, from the slabs before |a| first falls below `floor`
    (the roughness of the front, below which a is no longer the piston's imprint).

    Returns dict: rate Gamma and its standard error from a weighted fit of log|a| against time
    (a = a_0 exp(-Gamma t)), the slabs it used, and the flattening time t_flat (from the first
    slab to the first below the floor; NaN if the modulation never got there).
    """
    below = np.flatnonzero(np.abs(modulation) < floor)
    end = below[0] if below.size else modulation.size
    t_flat = time[end] - time[0] if below.size else np.nan
    t, a, err = time[:end], np.abs(modulation[:end]), modulation_err[:end]
    if t.size < 3:
        return dict(rate=np.nan, rate_err=np.nan, slabs=int(t.size), t_flat=float(t_flat))
    weights = (a / err) ** 2  # 1 / var(log a)
    design = np.column_stack([np.ones(t.size), t])
    normal = design.T @ (weights[:, None] * design)
    coef = np.linalg.solve(normal, design.T @ (weights * np.log(a)))
    chi2 = float(np.sum(weights * (np.log(a) - design @ coef) ** 2)) / max(t.size - 2, 1)
    rate_err = float(np.sqrt(np.linalg.inv(normal)[1, 1] * max(chi2, 1.0)))
    return dict(rate=float(-coef[1]), rate_err=rate_err, slabs=int(t.size), t_flat=float(t_flat))
