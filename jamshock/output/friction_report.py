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
from .report import _environment, embedded  # noqa: E402


def _save(fig, path):
    write_atomically(path, lambda tmp: fig.savefig(tmp, format="png", dpi=150, bbox_inches="tight"))
    plt.close(fig)


def friction_figures(study, folder):
    """speed_ratio.png (v_S / v_S(mu = 0) against u_P ratio, a panel per delta0) and
    shares.png (the piston's work dissipated by sliding and held by spins) into `folder`;
    returns {stem: path}."""
    folder = Path(folder)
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
    axes[0, 0].set_ylabel("v_S / v_S(μ = 0), same packing and u_P")
    axes[0, -1].legend(fontsize=8, title="seed means ± standard errors", title_fontsize=8,
                       loc="center left", bbox_to_anchor=(1.02, 0.5))
    paths["speed_ratio"] = folder / "speed_ratio.png"
    _save(fig, paths["speed_ratio"])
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
    paths["shares"] = folder / "shares.png"
    _save(fig, paths["shares"])
    return paths


def friction_summary(study):
    """Per mu > 0: how many (delta0, u_P) cells differ from mu = 0, the largest |v_S / v_S(0) - 1|,
    the median sliding share, the shares at the strongest u_P, v_S(0)/c_M, u_P*/u*, the front
    width and the weak trend, each against mu = 0's."""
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
            crossover=[float(v) for v in sel.crossover_level_mean.values],
            width=float(np.nanmedian(sel.front_width_mean_mean)),
            weak_trend=[float(v) for v in sel.weak_trend_mean.values],
            weak_trend_err=[float(v) for v in sel.weak_trend_err.values],
            weak_falls=bool(np.all(sel.weak_trend_mean + 2 * sel.weak_trend_err < 1.0)),
        ))
    return dict(rows=rows, reference=dict(
        steady=int((reference.plateau == 1).sum()), runs=int(np.isfinite(reference.v_s).sum()),
        v_s0_over_c=[float(v) for v in reference.v_s0_over_c_mean.values],
        crossover=[float(v) for v in reference.crossover_level_mean.values],
        width=float(np.nanmedian(reference.front_width_mean_mean)),
        weak_trend=[float(v) for v in reference.weak_trend_mean.values],
        weak_trend_err=[float(v) for v in reference.weak_trend_err.values]))


def render_friction(study, figures, config, output, template_dir, data_file):
    """Write the friction study's page to `output`."""
    def rel(p):
        return os.path.relpath(p, Path(output).parent)

    summary = friction_summary(study)
    context = dict(
        summary=summary, study=dict(
            mu=[float(m) for m in study.mu.values], delta0=[float(d) for d in study.delta0.values],
            seeds=int(study.seed.size), ratios=[float(r) for r in study.up_ratio.values],
            runs=int(np.isfinite(study.v_s.values).sum()), cells=int(study.delta0.size * study.up_ratio.size),
            sigmas=float(study.attrs["sigmas"]), weak_max=float(study.attrs["weak_max"])),
        figures={k: embedded(v) for k, v in figures.items()},
        data_file=dict(name=str(data_file), path=rel(data_file)),
        config_yaml=yaml.safe_dump(config, sort_keys=False), provenance=provenance(),
        n_grains=config["packing"]["n"], poisson=config["friction"]["poisson_ratio"],
    )
    html = _environment(template_dir).get_template("friction.html.j2").render(**context)
    write_atomically(output, lambda tmp: Path(tmp).write_text(html))
    return output
