"""The friction study's figures and page (`report/templates/friction.html.j2`): whether the
paper's "not [relying] on the presence of friction" holds, quantity by quantity, from
results/friction/friction.nc (`studies.friction`)."""

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

from ..output.io import provenance, write_atomically  # noqa: E402
from .report import ACROSS, _environment, embedded, judged_cells  # noqa: E402


def _save(fig, path):
    write_atomically(path, lambda tmp: fig.savefig(tmp, format="png", dpi=150, bbox_inches="tight"))
    plt.close(fig)


#: how each protocol's packings were made, as the page says it
PROTOCOL_NAMES = {"switched_on": "the default's packings, friction switched on",
                  "made_with_friction": "packings made with friction"}


def friction_figures(study, folder, coasting=None):
    """Per protocol p: speed_ratio_p.png (v_S / v_S(mu = 0) against u_P ratio, a panel per
    delta0) and shares_p.png (the piston's work dissipated by sliding and held by spins);
    packings.png (phi, Z and c_M with friction against mu); and, given the coasting study's
    Dataset, coasting.png (the pulses after the piston stops), into `folder`; returns {stem:
    path}."""
    folder = Path(folder)
    paths = {}
    for protocol in study.protocol.values:
        paths.update(_protocol_figures(study.sel(protocol=protocol), folder, str(protocol)))
    paths["packings"] = folder / "packings.png"
    _packings_figure(study, paths["packings"])
    if coasting is not None:
        paths["coasting"] = folder / "coasting.png"
        _coasting_figure(coasting, paths["coasting"])
    return paths


def _protocol_figures(study, folder, protocol):
    """One protocol's speed_ratio and shares figures (see `friction_figures`)."""
    mus = study.mu.values
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, len(mus)))
    paths = {}
    fig, axes = plt.subplots(1, study.delta0.size, figsize=(4.2 * study.delta0.size, 3.6),
                             squeeze=False, sharey=True)
    for ax, delta0 in zip(axes[0], study.delta0.values):
        for mu, colour in zip(mus, colours):
            sel = study.sel(mu=mu, delta0=delta0)
            ax.errorbar(study.up_ratio, sel.speed_ratio_mean, yerr=sel.speed_ratio_err, marker="o",
                        ms=4, capsize=2, color=colour, label=f"μ = {mu:g}")
        ax.axhline(1.0, color="0.5", lw=0.8)
        ax.set_xscale("log")
        ax.set_xlabel("u_P / u_P*_est")
        ax.set_title(f"δ0 = {delta0:g}", fontsize=10)
    axes[0, 0].set_ylabel("v_S / v_S(μ = 0), same δ0, seed and u_P")
    axes[0, -1].legend(fontsize=8, title="seed means ± standard errors", title_fontsize=8,
                       loc="center left", bbox_to_anchor=(1.02, 0.5))
    paths[f"speed_ratio_{protocol}"] = folder / f"speed_ratio_{protocol}.png"
    _save(fig, paths[f"speed_ratio_{protocol}"])
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for mu, colour in zip(mus[1:], colours[1:]):
        for k, delta0 in enumerate(study.delta0.values):
            sel = study.sel(mu=mu, delta0=delta0)
            kwargs = dict(color=colour, marker="os^vD"[k % 5], ms=4, capsize=2,
                          label=f"μ = {mu:g}, δ0 = {delta0:g}")
            axes[0].errorbar(study.up_ratio, sel.sliding_share_mean, yerr=sel.sliding_share_err, **kwargs)
            axes[1].errorbar(study.up_ratio, sel.rotational_share_mean, yerr=sel.rotational_share_err, **kwargs)
    for ax, label in zip(axes, ("D_slide / W (dissipated by sliding)", "K_rot / W (held by the spins)")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("u_P / u_P*_est")
        ax.set_ylabel(label)
    axes[1].legend(fontsize=7, ncol=2, title="colour: μ; marker: δ0", title_fontsize=7)
    paths[f"shares_{protocol}"] = folder / f"shares_{protocol}.png"
    _save(fig, paths[f"shares_{protocol}"])
    return paths


def _packings_figure(study, path):
    """phi, Z and c_M with friction at mu of each protocol's packings against mu: seed means
    with standard errors, a line per (protocol, delta0)."""
    fig, axes = plt.subplots(1, 3, figsize=(12.5, 3.6))
    styles = {"switched_on": ("-", "o"), "made_with_friction": ("--", "s")}
    colours = plt.cm.plasma(np.linspace(0.0, 0.8, study.delta0.size))
    # mu = 0 sits at the left edge of a log axis: its value is drawn at a tenth of the least mu
    mus = study.mu.values
    shown = np.where(mus > 0, mus, 0.1 * mus[mus > 0].min())
    for protocol in study.protocol.values:
        line, marker = styles.get(str(protocol), ("-.", "^"))
        for delta0, colour in zip(study.delta0.values, colours):
            sel = study.sel(protocol=protocol, delta0=delta0)
            for ax, name in zip(axes, ("phi", "z", "c_modulus_friction")):
                ax.errorbar(shown, sel[f"{name}_mean"], yerr=sel[f"{name}_err"], ls=line,
                            marker=marker, ms=4, capsize=2, color=colour,
                            label=f"{PROTOCOL_NAMES.get(str(protocol), protocol)}, δ0 = {delta0:g}")
    for ax, label in zip(axes, ("packing fraction φ", "contact number Z of non-rattlers",
                                "c_M with friction at μ (v_g)")):
        ax.set_xscale("log")
        ax.set_xlabel(f"μ (μ = 0 drawn at {shown[0]:g})")
        ax.set_ylabel(label)
    axes[2].set_yscale("log")
    axes[2].legend(fontsize=7, title="seed means ± standard errors", title_fontsize=7,
                   loc="center left", bbox_to_anchor=(1.02, 0.5))
    _save(fig, path)


def _coasting_figure(coasting, path):
    """The pulses' heights against the distance travelled since the stop: a panel per u_P
    ratio, a colour per mu, a line style per delta0 (seed means, the band their errors)."""
    mus = coasting.mu.values
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, len(mus)))
    ratios = coasting.up_ratio.values
    fig, axes = plt.subplots(1, ratios.size, figsize=(4.2 * ratios.size, 3.6), squeeze=False, sharey=True)
    for ax, ratio in zip(axes[0], ratios):
        for mu, colour in zip(mus, colours):
            for delta0, style in zip(coasting.delta0.values, ("-", "--", ":", "-.")):
                sel = coasting.sel(mu=mu, delta0=delta0, up_ratio=ratio)
                mean, err = sel.height_mean.values, sel.height_err.values
                ax.plot(coasting.travelled, mean, style, color=colour, label=f"μ = {mu:g}, δ0 = {delta0:g}")
                ax.fill_between(coasting.travelled, mean - err, mean + err, color=colour, alpha=0.25, lw=0)
        ax.set_yscale("log")
        ax.set_xlabel("distance travelled since the piston stopped (diameters)")
        ax.text(0.97, 0.95, f"u_P / u_P*_est = {ratio:g}", transform=ax.transAxes, ha="right", va="top", fontsize=9)
    axes[0, 0].set_ylabel("pulse height u_peak / u_P")
    axes[0, -1].legend(fontsize=7, title="seed means ± standard errors", title_fontsize=7,
                       loc="center left", bbox_to_anchor=(1.02, 0.5))
    _save(fig, path)


def coasting_summary(coasting):
    """Per (mu, u_P ratio, delta0): where the piston stopped the front, how far the pulse went
    (seed mean and error), how many of its runs died, reached the end of the box first, or
    neither (the run ended), the speed it kept and its decay length."""
    rows = []
    for mu in coasting.mu.values:
        for ratio in coasting.up_ratio.values:
            for delta0 in coasting.delta0.values:
                sel = coasting.sel(mu=mu, up_ratio=ratio, delta0=delta0)
                runs = int(np.isfinite(sel.distance.values).sum())
                died, reached = int(np.nansum(sel.died.values)), int(np.nansum(sel.reached_end.values))
                rows.append(dict(
                    mu=float(mu), ratio=float(ratio), delta0=float(delta0), runs=runs,
                    x_stop=float(np.nanmean(sel.x_stop)), distance=float(sel.distance_mean),
                    distance_err=float(sel.distance_err), died=died, reached=reached,
                    censored=runs - died - reached,
                    speed_kept=float(sel.speed_kept_mean), speed_kept_err=float(sel.speed_kept_err),
                    rate=float(sel.decay_rate_mean) if np.isfinite(sel.decay_rate_mean) else None,
                    rate_err=float(sel.decay_rate_err), decay=float(sel.decay_length),
                    decays=bool(np.isfinite(sel.decay_length)), peak_end=float(np.nanmean(sel.peak_end))))
    return rows


def _quasistatic_cells(sel):
    """One mu's v_S over the quasi-static path's speed at the same u_P, [delta0][up_ratio] of
    (seed mean, error, seeds measured)."""
    return [[(float(sel.quasistatic_ratio_mean.sel(delta0=d, up_ratio=r)),
              float(sel.quasistatic_ratio_err.sel(delta0=d, up_ratio=r)),
              int(np.isfinite(sel.quasistatic_ratio.sel(delta0=d, up_ratio=r)).sum()))
             for r in sel.up_ratio.values] for d in sel.delta0.values]


def _path_trend(sel):
    """One mu's path trend at the path's last strain, [delta0] of (seed mean, error)."""
    last = sel.path_point.values[-1]
    return [(float(sel.path_trend_mean.sel(delta0=d, path_point=last)),
             float(sel.path_trend_err.sel(delta0=d, path_point=last))) for d in sel.delta0.values]


def _quasistatic_rows(study):
    """The (delta0, u_P ratio) rows of the fronts-against-the-path table where the path reaches
    some run's u_P: {delta0, ratio, cells: [(mean, error, seeds) at each mu]}."""
    per_mu = [_quasistatic_cells(study.sel(mu=mu)) for mu in study.mu.values]
    rows = []
    for k, delta0 in enumerate(study.delta0.values):
        for j, ratio in enumerate(study.up_ratio.values):
            cells = [cells[k][j] for cells in per_mu]
            if any(c[2] for c in cells):
                rows.append(dict(delta0=float(delta0), ratio=float(ratio), cells=cells))
    return rows


def friction_summary(study):
    """Per mu > 0: how many (delta0, u_P) cells differ from mu = 0, the largest |v_S / v_S(0) - 1|,
    the median sliding share, the shares at the strongest u_P, v_S(0)/c_M, u_P*/u*, the front
    width, the weak trend and the quasi-static path's trend (`_path_trend`), each against
    mu = 0's."""
    reference = study.sel(mu=0.0)
    rows = []
    for mu in study.mu.values[1:]:
        sel = study.sel(mu=mu)
        deviation = np.abs(sel.speed_ratio_mean.values - 1.0)
        rows.append(dict(
            mu=float(mu),
            differs=int(sel.speed_differs.sum()), compared=int(sel.speed_compared.sum()),
            steady=int((sel.plateau == 1).sum()), runs=int(np.isfinite(sel.v_s).sum()),
            largest_deviation=float(np.nanmax(deviation)),
            weak_ratio=float(np.nanmean(sel.speed_ratio_mean.isel(up_ratio=0))),
            strong_ratio=float(np.nanmean(sel.speed_ratio_mean.isel(up_ratio=-1))),
            sliding_median=float(np.nanmedian(sel.sliding_share_mean)),
            sliding_strong=float(np.nanmean(sel.sliding_share_mean.isel(up_ratio=-1))),
            rotational_median=float(np.nanmedian(sel.rotational_share_mean)),
            v_s0_over_c=[float(v) for v in sel.v_s0_over_c_mean.values],
            crossover=[float(v) for v in sel.level_crossover_mean.values],
            width=float(np.nanmedian(sel.front_width_mean_mean)),
            weak_trend=[float(v) for v in sel.weak_trend_mean.values],
            weak_trend_err=[float(v) for v in sel.weak_trend_err.values],
            weak_falls=bool(np.all(sel.weak_trend_mean + 2 * sel.weak_trend_err < 1.0)),
            path_trend=_path_trend(sel),
        ))
    return dict(rows=rows, reference=dict(
        steady=int((reference.plateau == 1).sum()), runs=int(np.isfinite(reference.v_s).sum()),
        v_s0_over_c=[float(v) for v in reference.v_s0_over_c_mean.values],
        crossover=[float(v) for v in reference.level_crossover_mean.values],
        width=float(np.nanmedian(reference.front_width_mean_mean)),
        weak_trend=[float(v) for v in reference.weak_trend_mean.values],
        weak_trend_err=[float(v) for v in reference.weak_trend_err.values],
        path_trend=_path_trend(reference)))


def verdicts_over_mu(study):
    """Per claim of `report.ACROSS`: its row across mu, {long name, cells: [per mu: value, low,
    high, claim, verdict]}; and per mu the verdicts' counts."""
    cells = judged_cells(study, "mu")
    rows = [dict(name=name, long_name=study[name].attrs["long_name"], cells=[c[name] for c in cells])
            for name in ACROSS]
    counts = []
    for mu, row in zip(study.mu.values, cells):
        verdicts = [c["verdict"] for c in row.values()]
        counts.append(dict(mu=float(mu), counts={v: verdicts.count(v) for v in dict.fromkeys(verdicts)}))
    return dict(rows=rows, counts=counts)


def packings_summary(study):
    """Per (protocol, mu, delta0): the packings' seed means and errors of phi, Z, the rattlers,
    c_M without and with friction, v_S(0) / c_M with friction, and their largest force and
    torque residuals."""
    rows = []
    for protocol in study.protocol.values:
        for mu in study.mu.values:
            for delta0 in study.delta0.values:
                sel = study.sel(protocol=protocol, mu=mu, delta0=delta0)
                row = dict(protocol=str(protocol), mu=float(mu), delta0=float(delta0),
                           residual=float(sel.residual.max()),
                           torque_residual=float(sel.torque_residual.max()))
                for name in ("phi", "z", "rattler_fraction", "delta0_measured", "c_modulus",
                             "c_modulus_friction", "v_s0_over_c"):
                    row[name] = float(sel[f"{name}_mean"])
                    row[f"{name}_err"] = float(sel[f"{name}_err"])
                rows.append(row)
    return rows


def render_friction(study, figures, config, output, template_dir, data_file, scaling_files,
                    coasting=None, coasting_file=None):
    """Write the friction study's page to `output`; scaling_files: each case set's
    scaling.nc; coasting, coasting_file: the fronts after the piston stops and their file
    (None: not run)."""
    def rel(p):
        return os.path.relpath(p, Path(output).parent)

    protocols = []
    for protocol in study.protocol.values:
        sel = study.sel(protocol=protocol)
        protocols.append(dict(
            name=str(protocol), title=PROTOCOL_NAMES.get(str(protocol), str(protocol)),
            summary=friction_summary(sel), verdicts=verdicts_over_mu(sel),
            runs=int(np.isfinite(sel.v_s.values).sum()), quasistatic=_quasistatic_rows(sel),
            figures={kind: embedded(figures[f"{kind}_{protocol}"]) for kind in ("speed_ratio", "shares")}))
    reference = study.isel(protocol=0)
    context = dict(
        protocols=protocols, packings=packings_summary(study), study=dict(
            mu=[float(m) for m in study.mu.values], delta0=[float(d) for d in study.delta0.values],
            seeds=int(study.seed.size), ratios=[float(r) for r in study.up_ratio.values],
            runs=int(np.isfinite(reference.v_s.sel(mu=0.0).values).sum())
            + sum(int(np.isfinite(study.v_s.sel(protocol=p).values[1:]).sum()) for p in study.protocol.values),
            reference_runs=int(np.isfinite(reference.v_s.sel(mu=0.0).values).sum()),
            cells=int(np.isfinite(reference.v_s.sel(mu=0.0).values).any(axis=1).sum()),
            sigmas=float(study.attrs["sigmas"]), weak_max=float(study.attrs["weak_max"]),
            strong_min=float(study.attrs["strong_min"]),
            path_strains=[float(e) for e in study.path_point.values]),
        figures={k: embedded(v) for k, v in figures.items()},
        data_file=dict(name=str(data_file), path=rel(data_file)),
        scaling_files=[dict(name=str(p), path=rel(p)) for p in scaling_files],
        coasting=None if coasting is None else dict(
            rows=coasting_summary(coasting), file=dict(name=str(coasting_file), path=rel(coasting_file)),
            drive_fraction=float(config["friction"]["coasting"]["drive_fraction"]),
            pulse_floor=float(config["friction"]["coasting"]["pulse_floor"]),
            stop_fraction=float(config["shock"]["stop_fraction"])),
        config_yaml=yaml.safe_dump(config, sort_keys=False), provenance=provenance(),
        n_grains=config["packing"]["n"], poisson=config["friction"]["poisson_ratio"],
    )
    html = _environment(template_dir).get_template("friction.html.j2").render(**context)
    write_atomically(output, lambda tmp: Path(tmp).write_text(html))
    return output
