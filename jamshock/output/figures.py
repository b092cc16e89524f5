"""The paper's figures from the workflow's datasets (matplotlib, Agg).  Each function draws one
figure and saves it as PNG (for the page) and SVG (for print) from the same Figure object."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import ticker  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from scipy.interpolate import griddata  # noqa: E402
from scipy.ndimage import gaussian_filter  # noqa: E402

from ..analysis.locate import fitted_front, front_shape  # noqa: E402
from ..analysis.scaling import mean_and_error  # noqa: E402
from ..model.claims import exponents, fraction  # noqa: E402
from ..model.stability import chain_log_slope, dyakov_parameter  # noqa: E402
from ..model.theory import crossover_factor, front_speed_ratio  # noqa: E402
from .io import write_atomically  # noqa: E402

plt.rcParams.update({"figure.dpi": 110, "savefig.dpi": 150, "font.size": 10})


def save(fig, stem):
    """Write stem.png and stem.svg; returns the PNG path."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(stem.with_suffix(".png"), bbox_inches="tight")
    fig.savefig(stem.with_suffix(".svg"), bbox_inches="tight")
    plt.close(fig)
    return stem.with_suffix(".png")


class PlainLogLabels(ticker.LogFormatterSciNotation):
    """Log-axis tick labels as plain numbers from 0.001 to 1000 (2, 3, 0.2, not 2 x 10^0 or
    2 x 10^-1), in powers of ten outside; which ticks get a label is matplotlib's choice."""

    def __call__(self, x, pos=None):
        label = super().__call__(x, pos)
        return f"{x:g}" if label and 1e-3 <= x < 1e4 else label


def _plain_log_ticks(ax, axis="both"):
    """PlainLogLabels on the major and minor ticks of the log axes `axis` ('x', 'y', 'both')."""
    for name in ("x", "y") if axis == "both" else (axis,):
        target = getattr(ax, f"{name}axis")
        target.set_major_formatter(PlainLogLabels())
        target.set_minor_formatter(PlainLogLabels(labelOnlyBase=False, minor_thresholds=(2, 0.5)))


def _log_axes(ax, xlabel, ylabel, legend_size=8, handles=()):
    """Log-log axes with their labels and legend; `handles`: legend entries added to the
    plotted ones (what a marker style means)."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    _plain_log_ticks(ax)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    plotted, labels = ax.get_legend_handles_labels()
    ax.legend(handles=plotted + list(handles), labels=labels + [h.get_label() for h in handles],
              fontsize=legend_size)


def _key(marker="o", label="", line="none", filled=True, colour="0.4", ms=5, mec=None):
    """A legend entry for a symbol style, drawn in grey: what the style means whatever its colour."""
    return Line2D([], [], marker=marker, ls=line, color=colour, mfc=colour if filled else "none",
                  mec=mec or colour, ms=ms, label=label)


def _hertz_key(strain_max):
    """Legend entries of `_hertz_markers`: filled inside Hertz's range, open outside."""
    return (_key(label=f"strain $u_P/v_S \\leq$ {strain_max:g} (fitted)"),
            _key(filled=False, label=f"strain above {strain_max:g} (not fitted)"))


def _colors(n):
    return plt.cm.viridis(np.linspace(0.0, 0.85, n))


def dimension_collapse(scalings, stem):
    """The collapse in 2D and 3D on one figure ({dimension: scaling dataset}): v_S/V0 against
    u_P/u_P* (each packing's own fit) of every run in Hertz's range, disks as circles and spheres
    as triangles, with the model's master curve (Eqs. 2 and 5), which has no dimension in it."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    markers = {2: "o", 3: "^"}
    keys = []
    for dimension, scaling in sorted(scalings.items()):
        used = scaling.in_hertz_range.values.astype(bool)
        for i, colour in enumerate(_colors(scaling.sizes["delta0"])):
            ax.plot(scaling.data_u_p_ratio.values[i][used[i]], scaling.data_v_s_ratio.values[i][used[i]],
                    markers[dimension], ms=4, color=colour, mfc="none" if dimension == 3 else colour, alpha=0.8)
        keys.append(_key(marker=markers[dimension], label=f"{'disks, 2D' if dimension == 2 else 'spheres, 3D'}: "
                         f"$\\delta_0$ from {float(scaling.delta0[0]):.0e} to {float(scaling.delta0[-1]):.0e} "
                         "(colour: smallest $\\delta_0$ dark, largest light)", filled=dimension == 2))
    first = scalings[min(scalings)]
    ax.plot(first.theory_u_p_ratio, first.theory_v_s_ratio, "k-", lw=1.5)
    keys.append(_key(marker="", line="-", colour="k", label="model, Eqs. 2 + 5 (no dimension)"))
    _log_axes(ax, "$u_P / u_P^*$", "$v_S / v_S(0)$", legend_size=7, handles=keys)
    return save(fig, stem)


def _disks(ax, positions, diameters, values, cmap, norm=None):
    """Disks of these diameters at positions (N, 2), coloured by values (NaN: no colour)."""
    coll = EllipseCollection(diameters, diameters, np.zeros_like(diameters), units="xy",
                             offsets=positions, offset_transform=ax.transData, cmap=cmap,
                             norm=norm)
    coll.set_array(values)
    ax.add_collection(coll)
    return coll


def _pressure_norm(pressure):
    """Log colour scale from the 5th percentile of the positive pressures to their largest."""
    positive = pressure[pressure > 0]
    return matplotlib.colors.LogNorm(vmin=max(np.percentile(positive, 5), 1e-12), vmax=positive.max())


def _grains(ax, positions, diameters, pressure, norm=None):
    """Disks coloured by pressure on a log scale (no colour: no contact)."""
    norm = norm or _pressure_norm(pressure)
    return _disks(ax, positions, diameters, np.where(pressure > 0, pressure, np.nan), "inferno", norm)


def _snapshot_fronts(run):
    """Front position (the on-line u_P/2 crossing) at each full snapshot of a run."""
    return np.interp(run.snapshot_time.values, run.time.values, run.front_position_online.values)


def _mid_slab(positions, radii, values, depth, thickness=1.0):
    """Spheres whose centres lie within thickness / 2 of mid-depth, as disks: (x, y) positions,
    the diameters of their cross-sections with the mid plane, and their values."""
    offset = positions[:, 2] - 0.5 * depth
    inside = np.abs(offset) < 0.5 * thickness
    chords = 2.0 * np.sqrt(np.maximum(radii[inside] ** 2 - offset[inside] ** 2, 0.0))
    return positions[inside, :2], chords, values[inside]


def _draw_snapshot(ax, run, k, norm):
    """Grains of snapshot k coloured by pressure (colour scale `norm`), piston and front; for
    spheres the slab about mid-depth (`_mid_slab`)."""
    pos, diameters, pressure = (run.snapshot_position.values[k], 2 * run.radius.values,
                                run.snapshot_pressure.values[k])
    if "box_depth" in run.attrs:
        pos, diameters, pressure = _mid_slab(pos, run.radius.values, pressure, float(run.attrs["box_depth"]))
        ax.text(0.01, 1.02, "spheres with |z - D/2| < 1/2, cut at z = D/2", transform=ax.transAxes, fontsize=8)
    t = float(run.snapshot_time.values[k])
    u_p = float(run.attrs["u_p"])
    coll = _grains(ax, pos, diameters, pressure, norm=norm)
    piston = u_p * t
    profile_t = int(np.argmin(np.abs(run.time.values - t)))
    front = fitted_front(run.x.values, run.velocity_x.values[profile_t], piston, u_p)[0]
    ax.axvline(piston, color="tab:blue", lw=3, label=f"piston, $u_P$ = {u_p:.2e}")
    ax.axvline(front, color="tab:green", ls="--", lw=1.5, label="front (fitted centre)")
    ax.set_xlim(-1, run.attrs["box_length"] + 1)
    ax.set_ylim(0, run.attrs["box_width"])
    ax.set_aspect("equal")
    ax.set_xlabel("$x$ (diameters)")
    ax.set_ylabel("$y$")
    ax.set_title(f"t = {t:.1f}, $\\delta_0$ = {run.attrs['delta0']:.1e}")
    ax.legend(loc="upper right", fontsize=8)
    return coll


def snapshot(run, stem):
    """Fig. 1: grains coloured by their pressure, the piston and the front marked, at the
    snapshot whose front is nearest mid-box."""
    k = int(np.argmin(np.abs(_snapshot_fronts(run) - 0.5 * run.attrs["box_length"])))
    ratio = run.attrs["box_length"] / run.attrs["box_width"]
    fig, ax = plt.subplots(figsize=(10, max(10 / ratio + 1.0, 2.0)))
    coll = _draw_snapshot(ax, run, k, _pressure_norm(run.snapshot_pressure.values[k]))
    fig.colorbar(coll, ax=ax, label="grain pressure ($E^*$)", shrink=0.8)
    return save(fig, stem)


def animation(run, path, fps=6):
    """Fig. 1 in motion: every full snapshot of the run (the front sweeping the box), grains
    coloured by pressure on one colour scale, as a VP9 WebM video (ffmpeg of imageio-ffmpeg),
    written atomically.  Returns path."""
    import imageio_ffmpeg
    from matplotlib.animation import FFMpegWriter, FuncAnimation

    plt.rcParams["animation.ffmpeg_path"] = imageio_ffmpeg.get_ffmpeg_exe()
    ratio = run.attrs["box_length"] / run.attrs["box_width"]
    fig, ax = plt.subplots(figsize=(10, max(10 / ratio + 1.0, 2.0)))
    norm = _pressure_norm(run.snapshot_pressure.values)
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="inferno"), ax=ax,
                 label="grain pressure ($E^*$)", shrink=0.8)

    def draw(k):
        ax.clear()
        _draw_snapshot(ax, run, k, norm)

    movie = FuncAnimation(fig, draw, frames=run.sizes["snapshot"])
    # yuv420p (even sides) is what browsers decode; the container is named outright, as the
    # temporary file's suffix does not say it
    writer = FFMpegWriter(fps=fps, codec="libvpx-vp9", extra_args=[
        "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
        "-b:v", "0", "-crf", "36", "-f", "webm"])
    write_atomically(path, lambda tmp: movie.save(tmp, writer=writer, dpi=100))
    plt.close(fig)
    return path


def profiles(run, stem, count=6):
    """Fig. 2a: y-averaged velocity profiles at several times, each with the fitted front shape
    u = u_b/2 [1 - tanh((x - x_f)/w)] (`analysis.locate.fitted_front`, the shape the locator
    fits)."""
    u_p = float(run.attrs["u_p"])
    x = run.x.values
    fits = [fitted_front(x, u, xp, u_p) for u, xp in zip(run.velocity_x.values, run.piston_position.values)]
    centres = np.array([f[0] for f in fits])
    ok = np.flatnonzero(np.isfinite(centres) & (centres > 0.1 * run.attrs["box_length"]))
    frames = ok[np.linspace(0, ok.size - 1, min(count, ok.size)).astype(int)]
    fig, ax = plt.subplots(figsize=(7, 4))
    widths = []
    for colour, k in zip(_colors(frames.size), frames):
        u = run.velocity_x.values[k]
        good = np.isfinite(u) & (x > run.piston_position.values[k] + 1)
        ax.plot(x[good], u[good] / u_p, "o", ms=2.5, color=colour, label=f"t = {run.time.values[k]:.0f}")
        centre, width, plateau = fits[k]
        widths.append(width)
        ax.plot(x[good], front_shape(x[good], centre, width, plateau) / u_p, "-", color="tab:red", lw=1)
    ax.set_xlabel("$x$ (diameters)")
    ax.set_ylabel("$u / u_P$")
    ax.set_title(f"$\\delta_0$ = {run.attrs['delta0']:.1e}, $u_P$ = {u_p:.2e}")
    ax.plot([], [], "-", color="tab:red", lw=1, label="fitted tanh front")
    ax.legend(fontsize=7, ncol=2)
    return save(fig, stem), widths


def _hertz_markers(ax, x, y, in_range, colour, label=None, ms=4):
    """Filled markers for runs inside Hertz's range (the ones the fits use), open outside it."""
    x, y, in_range = (np.ravel(a) for a in (x, y, in_range))
    ax.plot(x[in_range], y[in_range], "o", ms=ms, color=colour, label=label)
    ax.plot(x[~in_range], y[~in_range], "o", ms=ms, mfc="none", color=colour)


def speed_vs_piston(shocks, scaling, stem):
    """Fig. 3a: v_S against u_P for every delta0 (mean over the seeds' measured runs), v_S(0)
    and u_P* marked; open symbols: a ratio outside Hertz's range in some seed."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    measured = np.isfinite(scaling.strain.values)
    for i, colour in enumerate(_colors(shocks.sizes["delta0"])):
        u = np.nanmean(shocks.u_p.values[i], axis=0)
        v, err = mean_and_error(shocks.v_s.values[i], axis=0)
        ax.errorbar(u, v, yerr=err, fmt="-", color=colour, lw=1)
        inside = np.where(measured[i], scaling.in_hertz_range.values[i] == 1, True).all(axis=0)
        _hertz_markers(ax, u, v, inside, colour, f"$\\delta_0$ = {float(shocks.delta0[i]):.1e}")
        ax.axhline(float(scaling.v_s0[i]), color=colour, ls=":", lw=0.8)
        ax.plot(float(scaling.u_p_star[i]), float(scaling.v_s0[i]), "v", color=colour, ms=9, mec="k")
    strain_max = scaling.attrs["strain_max"]
    keys = (_key(line=":", marker="", label="$v_S(0)$, each $\\delta_0$"),
            _key(marker="v", ms=8, mec="k", label="$u_P^*$ at $v_S(0)$"), *_hertz_key(strain_max))
    _log_axes(ax, "$u_P$ ($v_g$)", "$v_S$ ($v_g$)", legend_size=7, handles=keys)
    return save(fig, stem)


def collapse(scaling, stem):
    """Fig. 3b: v_S/V0 against u_P/u_P*, the strong law (1/5 for Hertz) and the model (Eqs. 2 and
    5); open symbols: runs outside Hertz's range."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    _collapse_on(ax, scaling)
    return save(fig, stem)


def collapse_prediction(shocks, scaling, stem):
    """The README's figure, kept small, with nothing fitted: every run's v_S/c_M against u_P/u*
    (u* = c_M delta0/(2R - delta0), each packing's own c_M and delta0), the 1D model (Eqs. 2 +
    5) and, at each run's own u_P, the Rayleigh-line speed of its packing's relaxed quasi-static
    path (crosses, the runs in Hertz's range that have one); the model's u_P*/u* marked."""
    fig, ax = plt.subplots(figsize=(5.2, 3.6))
    c = shocks.c_modulus.values[:, :, None]
    d0 = shocks.delta0_measured.values[:, :, None]
    x = shocks.u_p.values / (c * d0 / (1.0 - d0))
    used = scaling.in_hertz_range.values.astype(bool)
    predicted = scaling.v_s_quasistatic_run.values / c
    for i, colour in enumerate(_colors(shocks.sizes["delta0"])):
        _hertz_markers(ax, x[i], shocks.v_s.values[i] / c[i], used[i], colour,
                       f"$\\delta_0$ = {float(shocks.delta0[i]):.0e}", ms=3)
        keep = used[i] & np.isfinite(predicted[i])
        ax.plot(x[i][keep], predicted[i][keep], "x", ms=3.5, mew=0.7, color=colour)
    factor = float(scaling.crossover_ratio_mean.attrs["paper"])
    ax.plot(factor * scaling.theory_u_p_ratio, scaling.theory_v_s_ratio, "k-", lw=1.5, label="1D model, Eqs. 2 + 5")
    ax.axvline(factor, color="k", ls=":", lw=1)
    keys = (*_hertz_key(scaling.attrs["strain_max"]),
            _key(marker="x", ms=4, label="packing's relaxed Hugoniot at the run's $u_P$"),
            _key(marker="", line=":", colour="k", label=f"model's $u_P^*/u^*$ = {factor:.3g}"))
    ax.set_xlim(np.nanmin(x) / 2, np.nanmax(x) * 2)
    _log_axes(ax, "$u_P / u^*$,  $u^* = c_M \\delta_0 / (2R - \\delta_0)$", "$v_S / c_M$", legend_size=6,
              handles=keys)
    return save(fig, stem)


def _collapse_on(ax, scaling, legend_size=8):
    """The collapse of one scaling dataset on `ax`: v_S/V0 against u_P/u_P* per delta0, the
    model's master curve and the strong law at the dataset's alpha."""
    for i, colour in enumerate(_colors(scaling.sizes["delta0"])):
        _hertz_markers(ax, scaling.data_u_p_ratio.values[i], scaling.data_v_s_ratio.values[i],
                       scaling.in_hertz_range.values[i].astype(bool), colour,
                       f"$\\delta_0$ = {float(scaling.delta0[i]):.1e}")
    ax.plot(scaling.theory_u_p_ratio, scaling.theory_v_s_ratio, "k-", lw=1.5, label="model, Eqs. 2 + 5")
    grid = np.logspace(0, 3, 50)
    strong = float(scaling.exponent_strong.attrs["paper"])
    ax.plot(grid, grid**strong, "k--", lw=1, label=f"$(u_P/u_P^*)^{{{fraction(strong)}}}$")
    u, v = scaling.data_u_p_ratio.values, scaling.data_v_s_ratio.values
    if np.isfinite(u).any() and np.isfinite(v).any():
        ax.set_xlim(np.nanmin(u) / 2, np.nanmax(u) * 2)
        ax.set_ylim(np.nanmin(v) / 1.2, np.nanmax(v) * 1.2)
    _log_axes(ax, "$u_P / u_P^*$", "$v_S / v_S(0)$", legend_size=legend_size,
              handles=_hertz_key(scaling.attrs["strain_max"]))


def alpha_collapses(scalings, stem):
    """The collapse at each contact exponent: one panel per alpha ({alpha: scaling dataset}).
    Where the model has no crossover (alpha = 2) u_P is over the design's u_P*_est."""
    alphas = sorted(scalings)
    fig, axes = plt.subplots(1, len(alphas), figsize=(4.6 * len(alphas), 4.2), squeeze=False)
    for ax, alpha in zip(axes[0], alphas):
        _collapse_on(ax, scalings[alpha], legend_size=6)
        ax.get_legend().set_title(f"$\\alpha$ = {alpha:g}", prop={"size": 8})
    return save(fig, stem)


def alpha_exponents(study, stem):
    """Each exponent against alpha: the measured value with its 95 % interval and the claim
    the paper's arguments give at that alpha, (alpha-2)/2 for v_S(0), alpha/2 for u_P* and
    (alpha-2)/alpha for the strong slope (beside it the model's slope at the runs' own
    u_P/u_P*)."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    alpha = study.alpha.values
    grid = np.linspace(2.0, max(4.0, alpha.max()), 100)
    claimed = [exponents(a) for a in grid]
    panels = (("exponent_v_s0", "v_s0", "exponent of $v_S(0)$ in $\\delta_0$", "$(\\alpha-2)/2$"),
              ("exponent_u_p_star", "u_p_star", "exponent of $u_P^*$ in $\\delta_0$", "$\\alpha/2$"),
              ("exponent_strong", "strong", "strong slope of $v_S$ on $u_P$", "$(\\alpha-2)/\\alpha$"))
    for ax, (name, key, ylabel, text) in zip(axes, panels):
        ax.plot(grid, [c[key] for c in claimed], "k-", lw=1, label=f"claim {text}")
        value = study[name].values
        ok = np.isfinite(value)
        _bounded_points(ax, alpha[ok], value[ok], study[name + "_low"].values[ok], study[name + "_high"].values[ok],
                        fmt="o", color="tab:blue", capsize=3, label="measured, 95 % interval")
        if name == "exponent_strong":
            ax.plot(alpha, study.model_slope_strong.values, "x", color="k", ms=8,
                    label="model at the runs' $u_P/u_P^*$")
        ax.set_xlabel("contact exponent $\\alpha$")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
    return save(fig, stem)


def alpha_crossover(study, stem):
    """u_P*/u* against alpha: the master-curve fit and the level crossing (means over packings,
    95 % intervals), the relaxed Hugoniot's level crossing where it was run, and the model's
    (alpha-1)^(1/(alpha-2))."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    alpha = study.alpha.values
    grid = np.linspace(2.01, max(4.0, alpha.max()), 200)
    ax.plot(grid, [crossover_factor(a) for a in grid], "k-", lw=1, label="model $(\\alpha-1)^{1/(\\alpha-2)}$")
    for name, marker, colour, text, shift in (
            ("crossover_ratio_mean", "o", "tab:blue", "runs, master-curve fit", -0.02),
            ("crossover_level_mean", "s", "tab:green", "runs, level crossing", 0.0),
            ("quasistatic_u_p_star_level_over_u_star", "^", "tab:red", "relaxed Hugoniot, level crossing", 0.02)):
        value = study[name].values
        ok = np.isfinite(value)
        _bounded_points(ax, alpha[ok] + shift, value[ok], study[name + "_low"].values[ok],
                        study[name + "_high"].values[ok], fmt=marker, color=colour, capsize=3, label=text)
    ax.set_xlabel("contact exponent $\\alpha$")
    ax.set_ylabel("$u_P^* / u^*$")
    ax.legend(fontsize=7)
    return save(fig, stem)


def pressure_scaling(scaling, stem):
    """Fig. 3c: v_S(0) and u_P* against delta0 with the paper's laws (1/4 and 5/4 for Hertz) and
    the fits."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    d = scaling.delta0.values
    for name, colour, marker in (("v_s0", "tab:red", "o"), ("u_p_star", "tab:blue", "s")):
        paper = float(scaling["exponent_" + name].attrs["paper"])
        y = scaling[name].values
        ax.errorbar(d, y, yerr=scaling[name + "_err"].values, fmt=marker, color=colour, ms=6,
                    label={"v_s0": "$v_S(0)$", "u_p_star": "$u_P^*$"}[name])
        anchor = np.exp(np.nanmean(np.log(y) - paper * np.log(d)))
        ax.plot(d, anchor * d**paper, "-", color=colour, lw=1, label=f"$\\delta_0^{{{fraction(paper)}}}$ (paper)")
        key = "exponent_" + name
        fit = float(scaling[key])
        anchor_fit = np.exp(np.nanmean(np.log(y) - fit * np.log(d)))
        ax.plot(d, anchor_fit * d**fit, "--", color=colour, lw=1,
                label=f"fit {fit:.3f} [{float(scaling[key + '_low']):.3f}, {float(scaling[key + '_high']):.3f}]")
    ax.plot(d, scaling.c_modulus_mean.values, "x", color="tab:red", ms=8, label="$c_M$ (modulus)")
    _log_axes(ax, "$\\delta_0$ (diameters)", "speed ($v_g$)", legend_size=7)
    return save(fig, stem)


def _delta0_panels(n):
    """One panel per delta0 in rows of three, shared axes; the unused panels hidden."""
    rows = -(-n // 3)
    fig, axes = plt.subplots(rows, 3, figsize=(11, 3.4 * rows), sharex=True, sharey=True, squeeze=False)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    return fig, axes.ravel()


def crossover_prediction(shocks, scaling, hugoniot, stem):
    """Why the crossover is late: per delta0, v_S/c_M against u_P/u* (u* = c_M delta0/(2R -
    delta0), both scales each packing's own c_M, nothing fitted) for the runs, the 1D model
    (Eqs. 2 + 5) and each packing's Hugoniot from its quasi-static path, relaxed and affine, and
    its shock Hugoniot (relaxed cold curve with the measured thermal stress and the energy jump);
    ticks on the top axis mark u_P*/u* of the data's master-curve fit and of the model."""
    fig, axes = _delta0_panels(shocks.sizes["delta0"])
    factor = float(scaling.crossover_ratio_mean.attrs["paper"])  # the model's u_P*/u*
    theory_x = factor * scaling.theory_u_p_ratio.values
    for i, ax in enumerate(axes[: shocks.sizes["delta0"]]):
        d = float(shocks.delta0[i])
        c = shocks.c_modulus.values[i][:, None]
        u_star = c * shocks.delta0_measured.values[i][:, None] / (1.0 - shocks.delta0_measured.values[i][:, None])
        _hertz_markers(ax, shocks.u_p.values[i] / u_star, shocks.v_s.values[i] / c,
                       scaling.in_hertz_range.values[i].astype(bool), "tab:blue", "runs", ms=3)
        path = hugoniot.sel(delta0=d)
        for j in range(path.sizes["seed"]):
            one = path.isel(seed=j)
            cj, uj = float(one.c_modulus), float(u_star[j, 0])
            for kind, style, colour in (("quasistatic", "-", "tab:red"), ("shock", "-", "tab:green"),
                                        ("affine", "--", "tab:orange")):
                ax.plot(one[f"u_p_{kind}"] / uj, one[f"v_s_{kind}"] / cj, style, color=colour, lw=0.8, alpha=0.6)
        ax.plot(theory_x, scaling.theory_v_s_ratio, "k-", lw=1.5)
        runs = shocks.u_p.values[i] / u_star
        paths = path.u_p_quasistatic.values / u_star
        ax.set_xlim(np.nanmin(runs) / 3, max(np.nanmax(runs), np.nanmax(paths)) * 3)
        ax.axvline(float(scaling.u_p_star_over_u_star[i]), color="tab:blue", ls=":", lw=1)
        ax.axvline(factor, color="k", ls=":", lw=1)
        ax.text(0.04, 0.92, f"$\\delta_0$ = {d:.0e}", transform=ax.transAxes)
        ax.set_xscale("log")
        ax.set_yscale("log")
        _plain_log_ticks(ax)
    handles = (_key(colour="tab:blue", ms=3, label="runs (open: strain above the fits' limit)"),
               _key(marker="", line="-", colour="tab:red", label="relaxed quasi-static path, Rayleigh line (one per seed)"),
               _key(marker="", line="-", colour="tab:green", label="shock Hugoniot: relaxed cold curve, measured Γ, energy jump"),
               _key(marker="", line="--", colour="tab:orange", label="affine path, Rayleigh line"),
               _key(marker="", line="-", colour="k", label="1D model, Eqs. 2 + 5"),
               _key(marker="", line=":", colour="tab:blue", label="$u_P^*/u^*$, master-curve fit to the runs"),
               _key(marker="", line=":", colour="k", label=f"$u_P^*/u^*$ = {factor:.3g}, 1D model"))
    for ax in axes[-3:]:
        if ax.get_visible():
            ax.set_xlabel("$u_P / u^*$,  $u^* = c_M \\delta_0 / (2R - \\delta_0)$")
    for ax in axes[::3]:
        ax.set_ylabel("$v_S / c_M$")
    fig.legend(handles=handles, loc="lower right", fontsize=8, bbox_to_anchor=(0.98, 0.05))
    return save(fig, stem)


def overlap_rise(scaling, hugoniot, stem):
    """Eq. 2 tested on its own: the rise of the mean overlap over a chain's, kappa = (delta -
    delta0)/(strain (2R - delta0)), against strain, behind the shock fronts (points, runs the
    fits use) and along each delta0's quasi-static paths (mean over seeds: relaxed solid,
    affine dashed)."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    used = scaling.in_hertz_range.values.astype(bool) & np.isfinite(scaling.overlap_rise_ratio.values)
    for i, colour in enumerate(_colors(scaling.sizes["delta0"])):
        d = float(scaling.delta0[i])
        ax.plot(scaling.strain.values[i][used[i]], scaling.overlap_rise_ratio.values[i][used[i]], "o", ms=3,
                color=colour, label=f"$\\delta_0$ = {d:.0e}")
        path = hugoniot.sel(delta0=d)
        d0 = path.delta0_measured.values[:, None]
        affine = (path.overlap_affine.values - d0) / (path.strain.values * (1.0 - d0))
        ax.plot(path.strain, np.nanmean(path.overlap_rise_quasistatic.values, axis=0), "-", color=colour, lw=1.2)
        ax.plot(path.strain, np.nanmean(affine, axis=0), "--", color=colour, lw=1)
    ax.axhline(1.0, color="k", lw=1)
    ax.set_xscale("log")
    _plain_log_ticks(ax, "x")
    ax.set_ylim(0, 1.1)
    ax.set_xlabel("strain $u_P / v_S$ (shocks), $1 - L/L_0$ (paths)")
    ax.set_ylabel("$\\kappa = (\\delta - \\delta_0) / (\\epsilon\\, (2R - \\delta_0))$")
    keys = (_key(ms=3, label="behind the shock fronts"),
            _key(marker="", line="-", label="relaxed quasi-static path, mean over seeds"),
            _key(marker="", line="--", label="affine path"),
            _key(marker="", line="-", colour="k", label="chain and 1D model, Eq. 2"))
    plotted, labels = ax.get_legend_handles_labels()
    ax.legend(handles=plotted + list(keys), labels=labels + [k.get_label() for k in keys], fontsize=7, ncol=2)
    return save(fig, stem)


def shocked_state(scaling, stem):
    """The state behind each front taken apart, against u_P/u_P* (each packing's own u_P*) per
    delta0, the runs the fits use: the contact stress rise over the relaxed path's at the same
    strain; the kinetic stress's share of the stress rise; the momentum balance of contact
    plus kinetic stress; the fluctuation kinetic energy over the mean flow's; the heat behind
    the front over the shock Hugoniot's; and the thermal stress of that heat over the stress
    excess above the relaxed path (the part of the excess heat carries)."""
    fig, axes = plt.subplots(3, 2, figsize=(10, 10), sharex=True)
    used = scaling.in_hertz_range.values.astype(bool) & np.isfinite(scaling.model_deviation.values)
    panels = (("contact_over_quasistatic", "contact stress rise / relaxed path's", False, 1.0),
              ("kinetic_stress_share", "kinetic stress / stress rise", True, None),
              ("stress_balance", "(contact + kinetic $- \\sigma_0$) / ($\\rho_0 v_S u_P$)", False, 1.0),
              ("fluctuation_share", "fluctuation KE / ($\\frac{1}{2} m u_P^2$)", True, None),
              ("heat_over_shock", "heat measured / shock Hugoniot's", True, 1.0),
              ("thermal_over_excess", "thermal stress of the heat / excess", False, 1.0))
    x = scaling.data_u_p_ratio.values
    for ax, (name, label, log_y, line) in zip(axes.ravel(), panels):
        values = scaling[name].values
        for i, colour in enumerate(_colors(scaling.sizes["delta0"])):
            keep = used[i] & np.isfinite(values[i]) & ((values[i] > 0) if log_y else True)
            ax.plot(x[i][keep], values[i][keep], "o", ms=3, color=colour,
                    label=f"$\\delta_0$ = {float(scaling.delta0[i]):.0e}")
        if line is not None:
            ax.axhline(line, color="k", lw=1)
        ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        _plain_log_ticks(ax, "both" if log_y else "x")
        ax.set_ylabel(label)
    for ax in axes[-1]:
        ax.set_xlabel("$u_P / u_P^*$")
    axes[-1, 1].set_ylim(-0.5, 1.5)
    axes[0, 0].legend(fontsize=7)
    return save(fig, stem)


def shock_stability(scaling, stem):
    """D'yakov-Kontorovich h of every run against u_P/u_P* (each packing's own u_P*): on the
    packing's own shocked states (points with the error of the slope: step and v_S noise) and on
    its relaxed quasi-static path (crosses), the 1D model's h and its h_c (weak-strain limit),
    and the edge h = -1 below which a front is unstable (the neutral band's upper edge
    1 + 2 M_2 > 1 lies above the axes)."""
    fig, ax = plt.subplots(figsize=(6, 4.2))
    used = scaling.in_hertz_range.values.astype(bool)
    x = scaling.data_u_p_ratio.values
    for i, colour in enumerate(_colors(scaling.sizes["delta0"])):
        h, err = scaling.dyakov_runs.values[i], scaling.dyakov_runs_error.values[i]
        keep = used[i] & np.isfinite(h)
        ax.errorbar(x[i][keep], h[keep], yerr=err[keep], fmt="o", ms=3, lw=0.6, color=colour,
                    label=f"$\\delta_0$ = {float(scaling.delta0[i]):.0e}")
        q = scaling.dyakov_quasistatic.values[i]
        keep = used[i] & np.isfinite(q)
        ax.plot(x[i][keep], q[keep], "x", ms=3.5, mew=0.7, color=colour)
    alpha = float(scaling.attrs.get("alpha", 2.5))
    compression = np.geomspace(1.0 + 1e-4, 1e4, 400)
    position = front_speed_ratio(compression, alpha) * (compression - 1.0) / crossover_factor(alpha)
    n = chain_log_slope(compression, alpha)
    ax.plot(position, dyakov_parameter(n), "k-", lw=1.2)
    ax.plot(position, 1.0 - 2.0 / n, "k:", lw=1)
    ax.axhline(-1.0, color="tab:red", ls="--", lw=1)
    ax.set_xscale("log")
    _plain_log_ticks(ax, "x")
    ax.set_xlim(np.nanmin(x[used]) / 2, np.nanmax(x[used]) * 2)
    ax.set_xlabel("$u_P / u_P^*$")
    ax.set_ylabel("$h = -\\rho_0 v_S^2 / (d\\sigma/d\\epsilon)_H$")
    keys = (_key(ms=3, label="the packing's own shocked states (runs)"),
            _key(marker="x", ms=4, label="the packing's relaxed quasi-static path"),
            _key(marker="", line="-", colour="k", label="1D model, Eqs. 2 + 5"),
            _key(marker="", line=":", colour="k", label="$h_c$ of the 1D model (small strain): neutral above"),
            _key(marker="", line="--", colour="tab:red", label="$h = -1$: unstable below"))
    plotted, labels = ax.get_legend_handles_labels()
    ax.legend(handles=plotted + list(keys), labels=labels + [k.get_label() for k in keys], fontsize=7, ncol=2,
              loc="lower right")
    return save(fig, stem)


def shocked_structure(scaling, structure, stem):
    """(a) v_S over each path's prediction for the structure study's packings, against
    u_P/u_P*; (b) for every quenched strong run, the stress rise the front carries over the
    relaxed path's at the same strain (less 1: the excess), the quenched structure's over its
    control's, and that plus the thermal stress of the measured heat (heated relaxed states'
    Gamma) over the relaxed stress rise."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    x = scaling.data_u_p_ratio.values
    used = scaling.in_hertz_range.values.astype(bool)
    seeds = np.isin(scaling.seed.values, structure.path_seed.values)
    markers = "osD^v<>"
    for k, label in enumerate(structure.path.values):
        ratio = structure.data_over_path.sel(path=label).values
        keep = used[:, seeds] & np.isfinite(ratio)
        default = str(label) == structure.attrs["default_path"]
        left.plot(x[:, seeds][keep], ratio[keep], markers[k % len(markers)], ms=4 if default else 3.5,
                  mfc=_colors(structure.sizes["path"])[k] if default else "none", mec=_colors(structure.sizes["path"])[k],
                  label=f"{label.replace('_', ', ')} per decade" + (" (the default)" if default else ""))
    left.axhline(1.0, color="k", lw=0.8)
    left.set_xscale("log")
    _plain_log_ticks(left, "x")
    left.set_xlabel("$u_P / u_P^*$")
    left.set_ylabel("$v_S$ / the path's prediction")
    left.legend(fontsize=7, loc="upper left")
    run, structural = structure.run_excess.values, structure.structural_excess.values
    combined = structural + structure.thermal_excess.values
    for i, colour in enumerate(_colors(structure.sizes["delta0"])):
        keep = np.isfinite(structural[i])
        right.plot(x[i][keep], run[i][keep], "o", ms=4, color=colour, label=f"$\\delta_0$ = {float(structure.delta0[i]):.0e}")
        right.plot(x[i][keep], structural[i][keep], "o", ms=4, mfc="none", mec=colour)
        right.plot(x[i][keep], combined[i][keep], "x", ms=4, color=colour)
    right.axhline(0.0, color="k", lw=0.8)
    right.set_xscale("log")
    _plain_log_ticks(right, "x")
    right.set_xlabel("$u_P / u_P^*$")
    right.set_ylabel("excess over the relaxed stress rise")
    keys = (_key(ms=4, label="behind the front, $\\rho_0 v_S u_P$"),
            _key(ms=4, filled=False, label="quenched structure / its control"),
            _key(marker="x", ms=4, label="structure + $\\Gamma$ heat / $v$"))
    plotted, labels = right.get_legend_handles_labels()
    right.legend(handles=plotted + list(keys), labels=labels + [k.get_label() for k in keys], fontsize=7, ncol=2,
                 loc="upper left")
    left.text(0.02, 0.02, "(a)", transform=left.transAxes)
    right.text(0.98, 0.02, "(b)", transform=right.transAxes, ha="right")
    return save(fig, stem)


def energies(shocks, scaling, stem):
    """Fig. 3d: kinetic against potential energy per grain behind the front; filled: the runs of
    the K-U fit (strong and inside Hertz's range)."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    strong_min = scaling.attrs["strong_min"]
    fitted = (shocks.up_ratio.values >= strong_min) & scaling.in_hertz_range.values.astype(bool)
    for i, colour in enumerate(_colors(shocks.sizes["delta0"])):
        _hertz_markers(ax, shocks.potential_energy.values[i], shocks.kinetic_energy.values[i], fitted[i], colour,
                       f"$\\delta_0$ = {float(shocks.delta0[i]):.1e}")
    pe_all = shocks.potential_energy.values
    good = pe_all[np.isfinite(pe_all) & (pe_all > 0)]
    if good.size:
        grid = np.logspace(np.log10(good.min()), np.log10(good.max()), 20)
        ratio = np.nanmedian((shocks.kinetic_energy.values / pe_all)[fitted])
        ax.plot(grid, ratio * grid, "k--", lw=1, label=f"K = {ratio:.2f} U")
    keys = (_key(label=f"fitted: $u_P/u_{{P,est}}^* \\geq$ {strong_min:g}, strain $\\leq$ "
                       f"{scaling.attrs['strain_max']:g}; slope {float(scaling.slope_energy):.3f}"),
            _key(filled=False, label="not fitted"))
    _log_axes(ax, "potential energy per grain behind the front ($E^*$ diameter$^2$)",
              "kinetic energy per grain", legend_size=7, handles=keys)
    return save(fig, stem)


def _bounded_points(ax, x, value, low, high, **style):
    """Points with error bars from interval bounds (not symmetric errors)."""
    ax.errorbar(x, value, yerr=[value - low, high - value], **style)


def _exponent_axes(ax, delta0, ylabel):
    """Log delta0 axis with fixed limits (a smoke run may have no finite point to scale it on),
    legend below the axes."""
    ax.set_xscale("log")
    ax.set_xlim(delta0.min() / 2, delta0.max() * 2)
    ax.set_xlabel("$\\delta_0$ (diameters)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)


def local_exponents(scaling, stem):
    """Corrections to scaling: (a) the local exponent of v_S(0) between neighbouring delta0 with
    the free, asymptotic and paper values; (b) the strong slope per delta0 against the model's
    slope over the same u_P/u_P* and the asymptotic one (1/5 for Hertz); (c) Delta z against
    delta0."""
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.8))
    ax = axes[0]
    mid = scaling.delta0_mid.values
    local = scaling.local_exponent_v_s0.values
    _bounded_points(ax, mid, local, scaling.local_exponent_v_s0_low.values, scaling.local_exponent_v_s0_high.values,
                    fmt="o", color="tab:red", label="local exponent of $v_S(0)$")
    for name, style, text in (("exponent_v_s0", "--", "free fit"), ("exponent_v_s0_asymptotic", "-.", "asymptotic (corrections fit)")):
        low, high = float(scaling[name + "_low"]), float(scaling[name + "_high"])
        ax.axhline(float(scaling[name]), color="tab:gray", ls=style, lw=1,
                   label=f"{text} {float(scaling[name]):.3f}")
        if np.isfinite(low) and np.isfinite(high):
            ax.axhspan(low, high, color="tab:gray", alpha=0.12)
    paper = float(scaling.exponent_v_s0.attrs["paper"])
    ax.axhline(paper, color="k", lw=1, label=f"paper {fraction(paper)}")
    _exponent_axes(ax, scaling.delta0.values, "exponent")
    ax = axes[1]
    d = scaling.delta0.values
    per = scaling.exponent_strong_per_delta0.values
    _bounded_points(ax, d, per, scaling.exponent_strong_per_delta0_low.values,
                    scaling.exponent_strong_per_delta0_high.values, fmt="s", color="tab:blue",
                    label="strong slope per $\\delta_0$")
    ax.plot(d, scaling.model_slope_strong_per_delta0.values, "x", color="k", ms=8,
            label="model per $\\delta_0$, same $u_P/u_P^*$")
    ax.axhline(float(scaling.exponent_strong), color="tab:blue", ls="--", lw=1,
               label=f"common slope {float(scaling.exponent_strong):.3f}")
    ax.axhspan(float(scaling.exponent_strong_low), float(scaling.exponent_strong_high), color="tab:blue", alpha=0.12)
    ax.axhline(float(scaling.model_slope_strong), color="k", ls="-.", lw=1,
               label=f"model, same $u_P/u_P^*$: {float(scaling.model_slope_strong):.3f}")
    strong = float(scaling.exponent_strong.attrs["paper"])
    ax.axhline(strong, color="k", lw=1, label=f"asymptotic {fraction(strong)}")
    _exponent_axes(ax, d, "slope of log $v_S$ on log $u_P$")
    ax = axes[2]
    dz, err = scaling.delta_z.values, scaling.delta_z_err.values
    ax.errorbar(d, dz, yerr=err, fmt="o", color="tab:green", label="$\\Delta z = Z - Z_{iso}$")
    ok = np.isfinite(dz) & (dz > 0)
    if ok.any():
        anchor = np.exp(np.mean(np.log(dz[ok]) - 0.5 * np.log(d[ok])))
        ax.plot(d, anchor * d**0.5, "k-", lw=1, label="$\\delta_0^{1/2}$ (jamming)")
    ax.plot([], [], " ", label=f"fit: exponent {float(scaling.exponent_delta_z):.3f} "
            f"[{float(scaling.exponent_delta_z_low):.3f}, {float(scaling.exponent_delta_z_high):.3f}]")
    _log_axes(ax, "$\\delta_0$ (diameters)", "$\\Delta z$", legend_size=7)
    fig.tight_layout()
    return save(fig, stem)


def ordered_profile(ordered, stem):
    """Fig. 2b: the lattice's oscillatory velocity profile against a disordered packing's, same
    u_P; inset: the x velocity of successive crystal planes (in-phase motion)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, colour in (("lattice", "tab:red"), ("disordered", "tab:gray")):
        x = ordered[f"{name}_x"].values - float(ordered[f"{name}_front"])
        ax.plot(x, ordered[f"{name}_velocity"].values, "-", color=colour, lw=1,
                label=f"{name}: overshoot {float(ordered[name + '_overshoot']):.2f}")
    ax.set_xlim(-60, 10)
    ax.set_xlabel("$x - x_{front}$ (diameters)")
    ax.set_ylabel("$u / u_P$")
    ax.legend(fontsize=8, loc="lower left")
    inset = ax.inset_axes([0.62, 0.55, 0.35, 0.4])
    plane = ordered.plane_velocity.values
    inset.plot(np.arange(plane.size), plane, ".-", ms=3, color="tab:red", lw=0.6)
    inset.set_xlabel("plane", fontsize=7)
    inset.set_ylabel("$u/u_P$", fontsize=7)
    inset.tick_params(labelsize=6)
    return save(fig, stem)


def chain_profiles(chain, stem):
    """Fig. 4a: the chain's overlap profile behind the front, small and large viscosity."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, colour in (("small", "black"), ("large", "tab:green")):
        x = chain[f"profile_x_{label}"].values
        ax.plot(x, chain[f"profile_overlap_{label}"].values / chain.attrs["delta0"], "-", color=colour,
                lw=1, label=chain[f"profile_overlap_{label}"].attrs["long_name"])
    ax.set_xlim(-80, 10)
    ax.set_xlabel("$x - x_{front}$ (diameters)")
    ax.set_ylabel("$\\delta / \\delta_0$")
    ax.legend(fontsize=8)
    return save(fig, stem)


def effective_particle(chain, stem):
    """Fig. 4b: W(delta) of Eq. 4 and the effective particle's path for both viscosities."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    d0 = chain.attrs["delta0"]
    left.plot(chain.w_delta / d0, chain.w, "r-", lw=1.5, label="W(δ), Eq. 4")
    w_of = lambda d: np.interp(d, chain.w_delta.values, chain.w.values)  # noqa: E731
    for label, colour in (("small", "black"), ("large", "tab:green")):
        d = chain[f"trajectory_delta_{label}"].values
        left.plot(d / d0, w_of(d), ".", ms=1.5, color=colour)
        right.plot(chain[f"trajectory_s_{label}"], d / d0, "-", color=colour, lw=1,
                   label=chain[f"trajectory_delta_{label}"].attrs["long_name"])
    left.axvline(chain.attrs["delta_s_model"] / d0, color="gray", ls=":", lw=1)
    left.set_xlabel("$\\delta / \\delta_0$")
    left.set_ylabel("W")
    left.legend(fontsize=8)
    right.set_xlim(0, 400)
    right.set_xlabel("$s = v_S t - x$ (diameters)")
    right.set_ylabel("$\\delta / \\delta_0$")
    right.legend(fontsize=7)
    return save(fig, stem)


def steady_fronts(fronts, stem):
    """The running front speed v_S(t) over v_S against the front's position, for a few runs
    (each a `fronts` Dataset), the steady window shaded: a plateau there is what v_S needs."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for front, colour in zip(fronts, _colors(len(fronts))):
        length = float(front.attrs["box_length"])
        x = front.front_position.values / length
        ax.plot(x, front.front_speed.values / float(front.v_s), "-", lw=1, color=colour,
                label=(f"$\\delta_0$={front.attrs['delta0']:.0e}, $u_P/u^*_{{P,est}}$={front.attrs['up_ratio']:g}: "
                       f"drift {100 * float(front.v_s_drift):+.0f} ± {100 * float(front.v_s_drift_err):.0f} %"))
    window = fronts[0].attrs["window"]
    ax.axvspan(window[0], window[1], color="0.9", zorder=0, label="steady window")
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("front position / L")
    ax.set_ylabel("$v_S(t) / v_S$ (slope over 15 frames)")
    ax.set_xlim(0, 1)
    ax.set_ylim(0.5, 1.5)
    ax.legend(fontsize=6)
    return save(fig, stem)


def finite_size(study, stem):
    """The finite-size study: v_S(0)/c_M, v_S/c_M beyond the weak branch and u_P*/u* against
    W / l*, seed means with their standard errors, one colour per delta0."""
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    weak_max = study.attrs["weak_max"]
    markers = "os^vD<>"
    for d, colour in zip(study.delta0.values, _colors(study.delta0.size)):
        case = study.sel(delta0=d)
        x = case.width_over_rigidity_mean.values
        axes[0].errorbar(x, case.v_s0_over_c_mean, case.v_s0_over_c_err, fmt="o-", color=colour,
                         ms=4, capsize=2, label=f"$\\delta_0$={d:.0e}")
        for ratio, marker in zip([r for r in study.up_ratio.values if r > weak_max], markers):
            axes[1].errorbar(x, case.v_s_over_c_mean.sel(up_ratio=ratio),
                             case.v_s_over_c_err.sel(up_ratio=ratio), fmt=marker + "-",
                             color=colour, ms=4, capsize=2,
                             label=f"$\\delta_0$={d:.0e}, $u_P/u^*_{{P,est}}$={ratio:g}")
        axes[2].errorbar(x, case.crossover_ratio_mean, case.crossover_ratio_err, fmt="o-",
                         color=colour, ms=4, capsize=2, label=f"$\\delta_0$={d:.0e}")
    axes[2].axhline(2.25, color="k", lw=0.8, ls="--", label="model 2.25")
    for ax, ylabel in zip(axes, ("$v_S(0) / c_M$", "$v_S / c_M$", "$u_P^* / u^*$")):
        ax.set_xscale("log")
        _plain_log_ticks(ax, "x")
        ax.set_xlabel("$W / \\ell^*$,  $\\ell^* = 1/\\Delta z$")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=6)
    fig.tight_layout()
    return save(fig, stem)


def curved_fronts(curved, stem):
    """Fig. 2c: the front of a sinusoidal piston as it flattens, drawn as isochrones (the grains
    reached by time t) over the grains coloured by the time they were reached, with the piston
    face; and the modulation a of every case against the front's position, the weak-drive
    controls dashed."""
    width, length = curved.attrs["figure_box_width"], curved.attrs["figure_box_length"]
    amplitude, wavelength = curved.attrs["figure_amplitude"], curved.attrs["figure_wavelength"]
    position, arrival = curved.figure_position.values, curved.figure_arrival_time.values
    fig, (ax, right) = plt.subplots(1, 2, figsize=(12, 5), width_ratios=[1.3, 1], layout="constrained")
    coll = _disks(ax, position, 2 * curved.figure_radius.values, arrival, "viridis")
    reached = np.isfinite(arrival)
    times = curved.figure_isochrone_time.values
    # isochrones of the arrival-time field on a one-diameter grid, smoothed over ~2 grains so
    # that they show the front's shape rather than single grains
    gx, gy = np.meshgrid(np.arange(0.0, length, 1.0), np.arange(0.0, width, 1.0))
    field = griddata(position[reached], arrival[reached], (gx, gy), method="nearest")
    lines = ax.contour(gx, gy, gaussian_filter(field, 2.0, mode=("wrap", "nearest")),
                       levels=np.sort(times), colors="w", linewidths=1.5)
    ax.clabel(lines, fmt=lambda t: f"t={t:.0f}", fontsize=7)
    y = np.linspace(0.0, width, 200)
    ax.plot(amplitude * (np.sin(2 * np.pi * y / wavelength) - 1), y, color="tab:red", lw=2,
            label="piston face at t = 0")
    ax.set_xlim(-2 * amplitude - 1, length + 1)
    ax.set_ylim(0, width)
    ax.set_aspect("equal")
    ax.set_xlabel("$x$ (diameters)")
    ax.set_ylabel("$y$")
    ax.set_title(f"$\\delta_0$ = {curved.attrs['figure_delta0']:.0e}, A = {amplitude:g}, "
                 f"$\\lambda$ = {wavelength:.1f}: fronts at the times shown", fontsize=9)
    ax.legend(loc="lower right", fontsize=7)
    fig.colorbar(coll, ax=ax, label="time the grain is reached", shrink=0.6)
    cases = [(d0, a, m) for d0 in curved.delta0.values for a in curved.amplitude.values
             for m in curved["mode"].values]
    for (d0, a, m), colour in zip(cases, _colors(len(cases))):
        case = curved.sel(drive="shock", delta0=d0, amplitude=a, mode=m)
        right.errorbar(case.x.values, case.modulation.values, case.modulation_err.values, fmt=".-",
                       ms=3, lw=0.8, color=colour,
                       label=f"$\\delta_0$={d0:.0e}, A={a:g}, $\\lambda$={float(case.wavelength):.1f}")
        control = curved.sel(drive="weak", delta0=d0, amplitude=a, mode=m)
        right.plot(control.x.values, control.modulation.values, "--", lw=0.8, color=colour)
    right.axhline(0.0, color="k", lw=0.5)
    right.set_xlabel("front position $x$ (diameters)")
    right.set_ylabel("front modulation $a$ (diameters)")
    right.legend(fontsize=6)
    return save(fig, stem)

