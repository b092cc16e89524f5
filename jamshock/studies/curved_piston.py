"""Fig. 2c: fronts driven by sinusoidal pistons into disordered packings, and their flattening.

For each packing (one per delta0) and each (amplitude A, mode m) the piston face
u_P t + A (sin(2 pi y / lambda) - 1), lambda = W / m, drives a front; `analysis.modulation`
reads the front's modulation a(t) from the grains' arrival times and summarises its decay.  The face
starts behind the packing (a flat-walled packing); its leading parts touch first, so the front
starts with a modulation of order A v_S / u_P (the delay 2 A / u_P of the trailing parts times
v_S), reduced by lateral spreading.
"""

import numpy as np
import xarray as xr

from ..units import cf_attrs

from ..analysis.modulation import decay, front_modulation
from ..piston.parameters import PistonParameters, expected_front
from ..piston.run import run_piston

#: a front counts as stable when the modulation left at the end is below this fraction of its
#: initial value
STABLE_FRACTION = 0.25


#: the drives: the shock of the figure, and a weak-drive control with the same faces
DRIVES = ("shock", "weak")


def curved_study(packings, up_ratio, control_up_ratio, amplitudes, modes, slab_width, frames,
                 isochrone_fronts, window=(0.3, 0.75), log=None):
    """packings: list of (delta0, Packing, u_P*_est).  Returns one Dataset over (drive, delta0,
    amplitude, mode, slab): drive "shock" at u_P = up_ratio u_P*_est, and the control "weak" at
    control_up_ratio, a nearly linear wave from the same face (its front flattens by lateral
    spreading alone, Huygens).  The Dataset also holds the grains and their arrival times of
    the shock at the first delta0, the largest amplitude and the first mode (the figure's
    case): its isochrones, the fronts at the times the mean front reaches isochrone_fronts x L,
    are the snapshots of Fig. 2c."""
    delta0s = [d for d, _, _ in packings]
    shape = (len(DRIVES), len(delta0s), len(amplitudes), len(modes))
    n_slabs = max(int(np.ceil(p.length / slab_width)) for _, p, _ in packings)
    slab_vars = ("modulation", "modulation_err", "modulation_quadrature", "time", "slab_grains")
    per_slab = {k: np.full(shape + (n_slabs,), np.nan) for k in slab_vars}
    scalars = {k: np.full(shape, np.nan) for k in (
        "u_p", "v_s", "wavelength", "face_amplitude", "initial_modulation", "final_modulation", "roughness",
        "decay_rate", "decay_rate_err", "flattening_time", "flattening_distance")}
    figure = None
    cases = [(d, i, j, k) for d in range(len(DRIVES)) for i in range(len(packings))
             for j in range(len(amplitudes)) for k in range(len(modes))]
    for d, i, j, k in cases:
        delta0, packing, u_p_star = packings[i]
        amplitude, mode = amplitudes[j], modes[k]
        wavelength = packing.width / mode
        u_p = (up_ratio, control_up_ratio)[d] * u_p_star
        figure_case = d == 0 and i == 0 and j == len(amplitudes) - 1 and k == 0
        face = amplitude
        if d == 1:
            # The same face would touch only at its crests for the whole run (its trailing
            # parts lag by 2 A / u_P, far longer than L / c at weak u_P): no front forms.  The
            # like-for-like control imprints the shock's initial modulation A v_S / u_P.
            v_weak = expected_front(delta0, u_p, packing.alpha, packing.form)[0]
            face = amplitude * (u_p / scalars["u_p"][0, i, j, k]) * (scalars["v_s"][0, i, j, k] / v_weak)
        run = run_piston(packing, PistonParameters(
            u_p=u_p, amplitude=face, wavelength=wavelength, frames=frames,
            snapshot_fronts=()), delta0=delta0)
        m = front_modulation(run.initial_position.values, run.arrival_time.values,
                             packing.width, packing.length, wavelength, slab_width, window)
        index = np.rint(m.x.values / slab_width - 0.5).astype(int)
        for name in slab_vars:
            per_slab[name][d, i, j, k, index] = m[name].values
        a, err = m.modulation.values, m.modulation_err.values
        roughness = float(np.sqrt(np.mean(m.modulation_quadrature.values ** 2)))
        late = m.x.values >= window[1] * packing.length
        summary = decay(m.time.values, a, err, 2.0 * roughness)
        values = dict(u_p=u_p, v_s=float(m.v_s), wavelength=wavelength, face_amplitude=face,
                      initial_modulation=a[0], roughness=roughness,
                      final_modulation=float(np.sqrt(np.mean(a[late] ** 2))),
                      decay_rate=summary["rate"], decay_rate_err=summary["rate_err"],
                      flattening_time=summary["t_flat"],
                      flattening_distance=float(m.v_s) * summary["t_flat"])
        for name, value in values.items():
            scalars[name][d, i, j, k] = value
        if figure_case:
            figure = xr.Dataset({
                "figure_position": (("figure_grain", "component"), run.initial_position.values,
                                    cf_attrs("grain centre at t = 0 (the figure's case)", "diameter")),
                "figure_arrival_time": ("figure_grain", run.arrival_time.values, cf_attrs(
                    "time the grain's x velocity first reached u_P / 2", "diameter / v_g")),
                "figure_radius": ("figure_grain", run.radius.values, cf_attrs("grain radius", "diameter")),
                "figure_isochrone_time": ("isochrone", np.interp(
                    np.asarray(isochrone_fronts) * packing.length, m.x.values, m.time.values),
                    cf_attrs("times the mean front reaches the isochrones' positions", "diameter / v_g")),
            }, attrs=dict(figure_delta0=delta0, figure_amplitude=amplitude,
                          figure_wavelength=wavelength, figure_u_p=u_p,
                          figure_box_width=packing.width, figure_box_length=packing.length))
        if log:
            log(f"curved {DRIVES[d]} delta0={delta0:.3g} A={amplitude:g} lambda={wavelength:.3g}: "
                f"a from {a[0]:.2f} to {values['final_modulation']:.2f} (roughness "
                f"{roughness:.2f}), Gamma={summary['rate']:.3g} +- {summary['rate_err']:.2g}, "
                f"flat after {values['flattening_distance']:.3g} diameters")
    dims = ("drive", "delta0", "amplitude", "mode")
    described = {
        "modulation": ("front modulation a in phase with the piston, per slab", "diameter"),
        "modulation_err": ("standard error of a", "diameter"),
        "modulation_quadrature": ("front modulation b out of phase with the piston (noise)", "diameter"),
        "time": ("mean time the front reached the slab", "diameter / v_g"),
        "slab_grains": ("grains reached in the slab", "1"),
        "u_p": ("piston speed", "v_g"),
        "v_s": ("front speed (slabs' mean arrival times, steady window)", "v_g"),
        "wavelength": ("piston wavelength lambda = W / mode", "diameter"),
        "face_amplitude": ("amplitude of the face driven (the weak control's imprints the shock's "
                           "initial modulation)", "diameter"),
        "initial_modulation": ("a in the first slab", "diameter"),
        "final_modulation": ("rms of a over the slabs past the steady window", "diameter"),
        "roughness": ("rms of b over all slabs: the front's own roughness at this wavelength", "diameter"),
        "decay_rate": ("Gamma of a = a_0 exp(-Gamma t) before a reaches twice the roughness", "v_g / diameter"),
        "decay_rate_err": ("standard error of Gamma", "v_g / diameter"),
        "flattening_time": ("time for a to fall below twice the roughness (NaN: never)", "diameter / v_g"),
        "flattening_distance": ("v_S times the flattening time", "diameter"),
    }
    data = {name: (dims + ("slab",), per_slab[name], cf_attrs(*described[name])) for name in slab_vars}
    data.update({name: (dims, scalars[name], cf_attrs(*described[name])) for name in scalars})
    stable = scalars["final_modulation"] < STABLE_FRACTION * np.abs(scalars["initial_modulation"])
    data["stable"] = (dims, stable.astype(np.int8), cf_attrs(
        f"1 if the final modulation is below {STABLE_FRACTION} of the initial one", "1"))
    ds = xr.Dataset(data, coords={
        "drive": ("drive", np.array(DRIVES), cf_attrs("the shock, or the weak-drive control", "1")),
        "up_ratio": ("drive", np.array([up_ratio, control_up_ratio], dtype=float),
                     cf_attrs("u_P over u_P*_est of the drive", "1")),
        "delta0": ("delta0", np.array(delta0s, dtype=float), cf_attrs("target mean overlap", "diameter")),
        "amplitude": ("amplitude", np.array(amplitudes, dtype=float), cf_attrs("piston amplitude A", "diameter")),
        "mode": ("mode", np.array(modes, dtype=int), cf_attrs("wavelengths across the box width", "1")),
        "x": ("slab", slab_width * (np.arange(n_slabs) + 0.5), cf_attrs("slab centre", "diameter")),
    })
    if figure is not None:
        ds = ds.merge(figure, combine_attrs="no_conflicts")
        ds.attrs.update(figure.attrs)
    ds.attrs.update(up_ratio=up_ratio, control_up_ratio=control_up_ratio, slab_width=slab_width,
                    stable_fraction=STABLE_FRACTION)
    return ds
