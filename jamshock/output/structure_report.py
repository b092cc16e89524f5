"""The report's account of the structure study (`studies.structure`, results/structure.nc): the
paths by protocol and step, and the quenched shocked material."""

import numpy as np

from ..analysis.scaling import RANGES


def _median(values):
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    return float(np.median(values)) if values.size else np.nan


def structure_summary(structure):
    """The paths' predictions per range and their rearrangements, the step's effect against
    its stated error, the stated error checked on left-out states, and the quenched structure's
    share of the strong fronts' excess stress, per delta0 and over all."""
    ranges = list(RANGES)
    paths = [dict(label=str(label), default=str(label) == structure.attrs["default_path"],
                  medians=[float(structure.data_over_path_median.sel(path=label, u_p_range=r)) for r in ranges],
                  misses=[float(structure.path_miss_median.sel(path=label, u_p_range=r)) for r in ranges],
                  runs=[int(structure.data_over_path_runs.sel(path=label, u_p_range=r)) for r in ranges],
                  subsonic_runs=int(structure.path_runs_subsonic.sel(path=label)),
                  stress_drops=int(structure.stress_drops.sel(path=label).sum()),
                  subsonic_states=int(structure.subsonic_states.sel(path=label).sum()))
             for label in structure.path.values]
    steps = [dict(pair=str(pair), runs=int(structure.step_shift_runs.sel(step_pair=pair)),
                  beyond=int(structure.step_shift_runs_beyond_error.sel(step_pair=pair)),
                  median=float(structure.step_shift_median.sel(step_pair=pair)),
                  largest=float(structure.step_shift_max.sel(step_pair=pair)))
             for pair in structure.step_pair.values]
    actual, stated = structure.left_out_error.values, structure.left_out_stated_error.values
    keep = np.isfinite(actual) & np.isfinite(stated)
    left_out = dict(states=int(keep.sum()), within=int((actual[keep] <= stated[keep]).sum()),
                    within_twice=int((actual[keep] <= 2.0 * stated[keep]).sum()),
                    median_actual=_median(actual[keep]), median_stated=_median(stated[keep]))
    parts = ("run_excess", "structural_excess", "thermal_excess", "control_excess", "quench_over_relaxed")
    shares = ("structural_share", "thermal_share")
    quench = [dict(delta0=float(d), runs=int(np.isfinite(structure.structural_excess.sel(delta0=d).values).sum()),
                   **{name: (float(structure[f"{name}_mean_per_delta0"].sel(delta0=d)),
                             float(structure[f"{name}_error_per_delta0"].sel(delta0=d))) for name in parts},
                   **{name: (float(structure[f"{name}_per_delta0"].sel(delta0=d)),
                             float(structure[f"{name}_error_per_delta0"].sel(delta0=d))) for name in shares})
              for d in structure.delta0.values]
    overall = {name: (float(structure[f"{name}_mean"]), float(structure[f"{name}_error"])) for name in parts}
    overall |= {name: (float(structure[name]), float(structure[f"{name}_error"])) for name in shares}
    strong = np.isfinite(structure.structural_excess.values)
    differing = structure.quench_contacts_differing.values[strong] / structure.quench_contacts.values[strong]
    return dict(paths=paths, ranges=ranges, steps=steps, left_out=left_out, quench=quench, overall=overall,
                default=structure.attrs["default_path"], seeds=[int(s) for s in structure.path_seed.values],
                quenched=int(structure.quenched_runs), contacts_differing=_median(differing),
                heat_kinetic_share=_median(structure.heat_kinetic_share.values),
                **{name: (float(structure[f"{name}_mean"]), float(structure[f"{name}_error"]),
                          float(structure[f"{name}_median"])) for name in ("quench_heat_over_fields",
                                                                           "quench_gruneisen_ratio")},
                heated_kinetic_share=float(structure.heated_kinetic_share),
                residual_max=float(np.nanmax(structure.quenched_residual.values[strong])) if strong.any() else np.nan,
                grains=_median(structure.quenched_grains.values[strong]),
                strain_over_run=_median(structure.quenched_strain.values[strong] / structure.run_strain.values[strong]),
                other_paths_at_quench={str(label): _median(structure.path_excess_at_quench.sel(path=label).values)
                                       for label in structure.path.values if str(label) != structure.attrs["default_path"]})
