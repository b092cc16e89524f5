"""The quasi-static path, the Rayleigh line and the prediction built on them, each against a
reference whose answer is known: the chain (Eqs. 2 + 5 exactly), Hertz's law in closed form,
equilibrium (wall force = bulk stress, a minimum of the energy) and model data."""

import numpy as np
import pytest

from jamshock.analysis.prediction import prediction_dataset
from jamshock.analysis.scaling import master_curve, model_ratio
from jamshock.analysis.synthetic import hertz_stress, model_hugoniot, model_shocks, pure_law
from jamshock.md.contact import mean_pair_prefactor, prefactor_form_code
from jamshock.model.hugoniot import rayleigh_line, speed_at, strain_grid
from jamshock.model.theory import chain_sound_speed, crossover_factor, crossover_speed, front_speed_ratio
from jamshock.systems.chain import precompressed_chain
from jamshock.systems.compression import energy_per_grain, uniaxial_path
from jamshock.units import MEAN_GRAIN_MASS


def test_chain_quasistatic_path_gives_eq5_with_kappa_one():
    """A chain of equal grains compressed quasi-statically: the overlap rises by the full strain
    (kappa = 1, Eq. 2) and the Rayleigh line gives Eq. 5's v_S at the measured compression,
    within 1e-3.  The walls make kappa 1 + O(1/n): n = 2000 puts that at 5e-4."""
    delta0, n, alpha = 1e-3, 2000, 2.5
    chain = precompressed_chain(n, delta0, alpha)
    strains = np.array([1e-4, 1e-3, 1e-2])
    path = uniaxial_path(chain, strains, 1e-9)
    rise = (path.overlap - path.initial.mean_overlap) / (strains * (1.0 - delta0))
    np.testing.assert_allclose(rise, 1.0, atol=1e-3)
    density = chain.masses.sum() / (chain.width * chain.length)
    _, v_s = rayleigh_line(strains, path.stress_xx, path.initial.stress[0], density)
    c = chain_sound_speed(delta0, mean_pair_prefactor(prefactor_form_code("paper")), MEAN_GRAIN_MASS, alpha)
    eq5 = c * front_speed_ratio(path.overlap / path.initial.mean_overlap, alpha)
    np.testing.assert_allclose(v_s / eq5, 1.0, atol=1e-3)


def test_rayleigh_line_of_hertz_stress_is_the_master_curve():
    """Hertz's sigma(eps) with kappa = 1 through the Rayleigh line is Eqs. 2 + 5: v_S/c against
    u_P/u_P* lies on the model's master curve (interpolated there to 1e-3), with v_S -> c as
    u_P -> 0 from speed_at's linear continuation."""
    delta0, c, density, alpha = 1e-4, 0.05, 0.84, 2.5
    strains = np.geomspace(1e-7, 0.05, 400)
    u_p, v_s = rayleigh_line(strains, hertz_stress(strains, 3e-7, delta0, density, c), 3e-7, density)
    u_star_p = crossover_factor(alpha) * crossover_speed(c, delta0)
    np.testing.assert_allclose(v_s / c, model_ratio(u_p / u_star_p, alpha), rtol=1e-3)
    theory_u, theory_v = master_curve(alpha)
    inside = (theory_u * u_star_p > u_p[0]) & (theory_u * u_star_p < u_p[-1])
    np.testing.assert_allclose(speed_at(theory_u[inside] * u_star_p, strains, v_s, c) / c, theory_v[inside], rtol=1e-3)
    coarse = strains[::40]
    low = speed_at(np.array([1e-3, 1e-1]) * u_p[0], coarse, v_s[::40], c)
    np.testing.assert_allclose(low / c, 1.0, atol=2e-3)


def test_speed_at_refuses_what_it_cannot_give():
    strains = np.array([1e-3, 1e-2, 1e-1])
    assert np.isnan(speed_at(np.array([10.0]), strains, np.array([1.0, 1.1, 1.2]), 1.0)).all()
    # u_P = strain v_S falls between the last two points: the Hugoniot folds back
    assert np.isnan(speed_at(np.array([1e-3]), strains, np.array([1.0, 1.1, 0.01]), 1.0)).all()


def test_speed_at_on_paths_of_known_response_with_and_without_c():
    # a path of a linear material, sigma - sigma0 = M eps: every Rayleigh line has v_S =
    # sqrt(M / rho0), at every u_P the path reaches; one that softens, sigma - sigma0 =
    # M eps (1 - eps / eps_s), has v_S^2 = (M / rho0)(1 - eps / eps_s) at eps = u_P / v_S
    density, modulus = 0.84, 2e-3
    strain = 1e-4 * np.array([0.0125, 0.05, 0.2, 0.8, 3.2])
    _, linear = rayleigh_line(strain, 1e-6 + modulus * strain, 1e-6, density)
    c = np.sqrt(modulus / density)
    u_p = c * strain[[1, 2, 3]] * np.array([1.5, 1.0, 2.0])
    np.testing.assert_allclose(speed_at(u_p, strain, linear, c), c, rtol=1e-12)
    # without a linear c the path is not continued below its first u_P, and never above its last
    below, above = c * strain[0] / 2, c * strain[-1] * 2
    out = speed_at(np.array([below, u_p[0], above]), strain, linear, np.nan)
    assert np.isnan(out[0]) and np.isnan(out[2]) and out[1] == pytest.approx(c, rel=1e-12)
    # with one it continues to c
    assert speed_at(np.array([below]), strain, linear, c)[0] == pytest.approx(c, rel=1e-12)
    # a path that softens 10 %, sigma - sigma0 = M eps (1 - eps / eps_s): at the u_P of its own
    # states, v_S is their exact Rayleigh speed c sqrt(1 - eps / eps_s), to rounding; between
    # states it is interpolated, and falls with u_P between its neighbours' speeds
    softening = 1e-3
    u_states, soft = rayleigh_line(strain, modulus * strain * (1 - strain / softening), 0.0, density)
    np.testing.assert_allclose(speed_at(u_states[1:], strain, soft, np.nan),
                               c * np.sqrt(1 - strain[1:] / softening), rtol=1e-12)
    between = np.sqrt(u_states[:-1] * u_states[1:])
    speed = speed_at(between, strain, soft, np.nan)
    assert np.all(speed < soft[:-1]) and np.all(speed > soft[1:])
    assert np.all(np.diff(speed) < 0)


def test_strain_grid_is_shared_and_covers_the_range():
    grid = strain_grid(1e-4, 0.03)
    assert grid[0] <= 1e-5 and grid[-1] >= 0.03 and grid.size == 12
    np.testing.assert_allclose(np.diff(np.log10(grid)), 1 / 3)
    assert set(np.round(np.log10(strain_grid(1e-3, 0.03)) * 3).astype(int)) <= set(np.round(np.log10(grid) * 3).astype(int))
    with pytest.raises(ValueError, match="below 0.1 delta0"):
        strain_grid(1e-2, 1e-4)


@pytest.fixture(scope="module")
def packing_path(small_packing):
    packing, report = small_packing
    strains = strain_grid(report.state.mean_overlap, 0.01, per_decade=2)
    return packing, uniaxial_path(packing, strains, 1e-6)


def test_relaxed_states_are_minima_in_equilibrium_with_the_walls(packing_path):
    """Every relaxed state reached the tolerance; its bulk stress (virial over W L) equals the
    force on the wall per width, which holds only in mechanical equilibrium (to 1e-5: the
    residual forces are 1e-6 of a contact's); random displacements of 1e-4 of the mean overlap
    raise the energy of the last state (a minimum, not a saddle)."""
    packing, path = packing_path
    assert (path.residual <= 1e-6).all()
    np.testing.assert_allclose(path.wall_stress, path.stress_xx, rtol=1e-5)
    assert path.initial.residual <= 1e-6
    assert (np.diff(path.stress_xx) > 0).all() and (path.stress_xx > path.initial.stress[0]).all()
    # rebuild the last relaxed state: the same steps, from the packing
    state, previous = packing, 0.0
    from jamshock.systems.packing import relax

    for strain in path.strain:
        state = state.rescaled((1.0 - strain) / (1.0 - previous), 1.0)
        relax(state, 1e-6, max(path.initial.mean_overlap, path.overlap_affine[0]))
        previous = strain
    energy = energy_per_grain(state, state.neighbor_list())
    assert energy == pytest.approx(path.energy[-1], rel=1e-9)
    rng = np.random.default_rng(3)
    for _ in range(10):
        moved = state.rescaled(1.0, 1.0)
        moved.positions += 1e-4 * path.initial.mean_overlap * rng.normal(size=moved.positions.shape)
        assert energy_per_grain(moved, moved.neighbor_list()) > energy


def test_relaxation_lowers_the_stress_below_the_affine_path(packing_path):
    """Non-affine relaxation only releases energy: the relaxed state at each strain has less
    energy and less stress than the affine one, and kappa below 1 (the overlap rises by less
    than a chain's)."""
    _, path = packing_path
    assert (path.energy < path.energy_affine).all()
    assert (path.stress_xx < path.stress_xx_affine).all()
    rise = (path.overlap - path.initial.mean_overlap) / path.strain
    assert (rise < 1.0).all() and (rise > 0.0).all()
    assert (path.relaxation_energy >= 0).all()


def test_prediction_of_model_data_is_the_data():
    """Model data (Eqs. 2 + 5 exactly, no noise) against their own Hugoniot: data over the
    prediction is 1 to the interpolation's 1e-3, the data's estimators give the same u_P*/u*
    and strong slope on the prediction (their difference 0 to 1e-3)."""
    shocks = model_shocks(pure_law, seed_scatter=0.0, run_noise=0.0, shared_scatter=0.0, z_scatter=0.0)
    ds = prediction_dataset(shocks, model_hugoniot(shocks))
    inside = (shocks.u_p / shocks.v_s <= 0.05).values
    np.testing.assert_allclose(ds.data_over_quasistatic.values[inside], 1.0, atol=1e-3)
    assert float(ds.data_minus_quasistatic_u_p_star_over_u_star) == pytest.approx(0.0, abs=2e-3)
    assert float(ds.data_minus_quasistatic_exponent_strong) == pytest.approx(0.0, abs=1e-3)
    assert float(ds.quasistatic_u_p_star_over_u_star) == pytest.approx(crossover_factor(), rel=0.02)
    assert ds.data_over_quasistatic_runs.sum() == inside.sum()
    # the chain's shocked state: stress all in the contacts, as on the path (to 2e-3: below the
    # path's first strain its continuation is quadratic in strain, the chain's is not), and
    # the momentum balance exact
    np.testing.assert_allclose(ds.contact_over_quasistatic.values[inside], 1.0, rtol=2e-3)
    np.testing.assert_allclose(ds.stress_balance.values[inside], 1.0, rtol=1e-12)
    assert (ds.kinetic_stress_share.values[inside] == 0).all()
    np.testing.assert_allclose(ds.data_over_quasistatic_median_per_delta0.values, 1.0, atol=1e-3)


def test_prediction_intervals_see_a_different_curve():
    """Noisy model data against a Hugoniot whose strong branch is steeper (the relaxed path of
    a material stiffening faster than Hertz's, alpha = 2.7): the interval of data minus
    prediction on the strong slope excludes 0, and that on u_P*/u* is finite."""
    shocks = model_shocks(pure_law, rng_seed=4)
    ds = prediction_dataset(shocks, model_hugoniot(shocks, alpha=2.7))
    assert float(ds.data_minus_quasistatic_exponent_strong_high) < 0.0
    assert np.isfinite(float(ds.data_minus_quasistatic_u_p_star_over_u_star_low))


def test_a_sub_sonic_path_predicts_nothing():
    """One packing's relaxed path made 10 % slower than its c_M at every strain up to 1e-4 (a
    softened path, as after a rearrangement) and its stress falling there: the runs it would
    predict sub-sonic get no prediction, are counted apart from those beyond the path, and are
    flagged; the runs past the fall are counted too.  The other packings are untouched."""
    shocks = model_shocks(pure_law, seed_scatter=0.0, run_noise=0.0, shared_scatter=0.0, z_scatter=0.0)
    hugoniot = model_hugoniot(shocks)
    clean = prediction_dataset(shocks, hugoniot)
    i, j = 1, 2
    soft = hugoniot.strain.values <= 1e-4
    path = hugoniot.isel(delta0=i, seed=j)
    c = float(path.c_modulus)
    hugoniot.v_s_quasistatic[i, j, soft] = 0.9 * c
    stress = hugoniot.stress_xx_quasistatic.values
    first = np.flatnonzero(soft)[-1]
    stress[i, j, first] = stress[i, j, first - 1] * 0.999
    ds = prediction_dataset(shocks, hugoniot)
    subsonic = ds.quasistatic_subsonic_run.values.astype(bool)
    assert subsonic[i, j].any() and not subsonic[np.arange(subsonic.shape[0]) != i].any()
    assert np.isnan(ds.v_s_quasistatic_run.values[subsonic]).all()
    assert int(ds.quasistatic_runs_subsonic) == int(subsonic.sum())
    assert int(ds.quasistatic_runs_without_prediction) == int(clean.quasistatic_runs_without_prediction)
    assert int(clean.quasistatic_runs_subsonic) == 0 and int(clean.quasistatic_runs_past_stress_drop) == 0
    past = ds.quasistatic_past_stress_drop_run.values.astype(bool)
    assert past[i, j].any() and past.sum() == past[i, j].sum()
    strain = (shocks.u_p / shocks.v_s).values[i, j]
    assert (strain[past[i, j]] >= hugoniot.strain.values[first]).all()


def _hertz_cold_curve(strains, delta0, c, density, stress0, area0):
    """Hertz's sigma(eps) with kappa = 1 at `strains`, and its cold energy per grain: the work
    along it from rest, by the trapezoid rule on 20 001 strains from 1e-9."""
    fine = np.geomspace(1e-9, 0.05, 20001)
    cold_fine = hertz_stress(fine, stress0, delta0, density, c)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (cold_fine[1:] + cold_fine[:-1]) * np.diff(fine))]) * area0
    return hertz_stress(strains, stress0, delta0, density, c), np.interp(strains, fine, work)


def test_mie_gruneisen_solve_is_the_energy_jump():
    """A Mie–Grüneisen material with Hertz's cold curve, its cold energy the work along it, and
    a constant Gamma: the closed form gives back, at every strain, the state that an independent
    root-finder finds on the energy balance e_c + heat - e_0 = (sigma + sigma_0) eps v0 / 2 with
    sigma = sigma_c + Gamma heat / v; Gamma = 0 gives the cold curve itself, and a positive
    Gamma a stiffer Hugoniot and a positive heat."""
    from scipy.optimize import brentq

    from jamshock.model.hugoniot import mie_gruneisen_stress

    delta0, c, density, stress0, area0 = 1e-4, 0.05, 0.84, 3e-7, 0.93
    strains = np.geomspace(1e-6, 0.05, 25)
    cold, cold_energy = _hertz_cold_curve(strains, delta0, c, density, stress0, area0)
    for gamma in (0.0, 0.5, 2.0):
        stress, heat = mie_gruneisen_stress(strains, cold, cold_energy, gamma, stress0, 0.0, area0)
        for k, eps in enumerate(strains):
            volume = area0 * (1.0 - eps)
            balance = lambda h: cold_energy[k] + h - 0.5 * (cold[k] + gamma * h / volume + stress0) * eps * area0  # noqa: E731
            found = brentq(balance, -1.0, 1.0, xtol=1e-18)
            assert heat[k] == pytest.approx(found, rel=1e-9, abs=1e-18)
            assert stress[k] == pytest.approx(cold[k] + gamma * found / volume, rel=1e-12)
        assert (heat > 0).all()
        if gamma == 0.0:
            np.testing.assert_allclose(stress, cold, rtol=1e-14)
        else:
            assert (stress > cold).all()


def _heated_hugoniot(gammas, fractions=(0.1, 0.4)):
    """A one-packing hugoniot.nc of Hertz's cold curve (its energy the work along it) whose
    heated states have Gamma = gammas at the heat fractions, at every strain."""
    import xarray as xr

    delta0, c, density, stress0, area0 = 1e-4, 0.05, 0.84, 3e-7, 0.93
    strains = np.geomspace(1e-5, 0.05, 12)
    one = lambda a: a[None, None]  # noqa: E731
    gamma = np.broadcast_to(np.asarray(gammas, dtype=float), (strains.size, len(fractions)))
    cold, cold_energy = _hertz_cold_curve(strains, delta0, c, density, stress0, area0)
    return xr.Dataset(
        {"stress_xx_quasistatic": (("delta0", "seed", "strain"), one(cold)),
         "u_p_quasistatic": (("delta0", "seed", "strain"), one(rayleigh_line(strains, cold, stress0, density)[0])),
         "overlap_quasistatic": (("delta0", "seed", "strain"), one(delta0 + strains * (1.0 - delta0))),
         "energy_quasistatic": (("delta0", "seed", "strain"), one(cold_energy)),
         "gruneisen": (("delta0", "seed", "strain", "heat_fraction"), one(gamma)),
         **{name: (("delta0", "seed"), [[value]]) for name, value in (
             ("stress_xx_initial", stress0), ("energy_initial", 0.0), ("area_per_grain", area0), ("density", density))}},
        coords={"delta0": [delta0], "seed": [1], "strain": strains, "heat_fraction": list(fractions)},
        attrs={"dimension": 2})


def test_shock_hugoniot_takes_gamma_at_its_own_heat():
    """Gamma that depends on the heat: the shock Hugoniot's Gamma is the heated states' at the
    shocked state's own heat fraction (a fixed point, to 1e-10), between the two measured
    Gammas, and its stress the Mie–Grüneisen solve at that Gamma; the same Gamma at both heats
    gives the one-Gamma solve to the bit."""
    from jamshock.model.hugoniot import gruneisen_at, mie_gruneisen_stress
    from jamshock.studies.hugoniot import shock_hugoniot

    out = shock_hugoniot(_heated_hugoniot([1.0, 3.0]))
    gamma, fraction = out.gruneisen_path.values, out.heat_fraction_shock.values
    np.testing.assert_allclose(gamma, gruneisen_at(np.array([1.0, 3.0])[:, None, None, None], [0.1, 0.4], fraction),
                               rtol=1e-10)
    assert ((gamma >= 1.0) & (gamma <= 3.0)).all() and np.ptp(gamma) > 0.1
    h = out.isel(delta0=0, seed=0)
    stress, _ = mie_gruneisen_stress(h.strain.values, h.stress_xx_quasistatic.values, h.energy_quasistatic.values,
                                     gamma[0, 0], float(h.stress_xx_initial), 0.0, float(h.area_per_grain))
    np.testing.assert_allclose(h.stress_xx_shock.values, stress, rtol=1e-9)
    flat = shock_hugoniot(_heated_hugoniot([2.0, 2.0])).isel(delta0=0, seed=0)
    stress, _ = mie_gruneisen_stress(flat.strain.values, flat.stress_xx_quasistatic.values, flat.energy_quasistatic.values,
                                     2.0, float(flat.stress_xx_initial), 0.0, float(flat.area_per_grain))
    assert flat.stress_xx_shock.values.tolist() == stress.tolist()
