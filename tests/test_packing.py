"""Packings: target overlap, residual, isostaticity, stress against wall forces, reproducibility."""

import numba
import numpy as np
import pytest

from jamshock.systems.modulus import uniaxial_modulus
from jamshock.systems.packing import decompression_series, make_packing, mechanical_state


def test_meets_target_and_is_mechanically_stable(small_packing):
    packing, report = small_packing
    state = report.state
    assert report.converged
    assert state.mean_overlap == pytest.approx(1e-2, rel=0.01)
    assert state.residual < 1e-6
    assert state.contact_number > 4.0  # isostatic value in 2D, rattlers removed
    assert 0.0 <= state.rattler_fraction < 0.2
    assert 0.84 < state.packing_fraction < 0.92
    # the stored state is the state of the returned positions
    again = mechanical_state(packing)
    assert again.mean_overlap == pytest.approx(state.mean_overlap, rel=1e-12)


def test_total_stress_equals_wall_force_per_length(small_packing):
    # In equilibrium the virial of pairs plus wall contacts over W L is exactly F_wall / W; the
    # residual forces (1e-6 of the mean contact force) bound the mismatch.
    packing, report = small_packing
    state = report.state
    assert state.left_wall_force == pytest.approx(state.right_wall_force, rel=1e-4)
    assert state.stress[0] == pytest.approx(state.left_wall_force / packing.width, rel=1e-4)
    assert abs(state.stress[2]) < 1e-2 * state.pressure


def test_same_seed_same_packing():
    a, _ = make_packing(80, delta0=2e-2, aspect=1.0, seed=3)
    b, _ = make_packing(80, delta0=2e-2, aspect=1.0, seed=3)
    c, _ = make_packing(80, delta0=2e-2, aspect=1.0, seed=4)
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.radii, b.radii)
    assert not np.array_equal(a.radii, c.radii)


def test_decompression_series_meets_every_target_in_the_order_given():
    targets = [1e-3, 1e-2, 3e-3]
    series = decompression_series(200, delta0=targets, aspect=1.0, seed=5)
    assert len(series) == 3
    for target, (packing, report) in zip(targets, series):
        assert report.state.mean_overlap == pytest.approx(target, rel=5e-3)
        assert report.state.residual <= 1e-6
        assert mechanical_state(packing).mean_overlap == pytest.approx(report.state.mean_overlap)
    # decompression only: denser at larger delta0, wall times counted along the series
    phi = [report.state.packing_fraction for _, report in series]
    assert phi[1] > phi[2] > phi[0]
    assert series[1][1].wall_time < series[2][1].wall_time < series[0][1].wall_time
    # the largest target is reached before the series goes on, exactly as alone
    alone, _ = make_packing(200, delta0=1e-2, aspect=1.0, seed=5)
    np.testing.assert_array_equal(series[1][0].positions, alone.positions)


def test_target_pressure():
    packing, report = make_packing(120, pressure=1e-3, aspect=1.0, seed=2)
    assert report.state.pressure == pytest.approx(1e-3, rel=0.01)


def test_uniaxial_modulus_matches_sound_speed_scale(small_packing):
    packing, report = small_packing
    modulus, c = uniaxial_modulus(packing, report.state.mean_overlap)
    # The modulus exceeds the affine-free lower bound P and sits below the affine estimate
    # (bulk ~ Z <k> / (2 pi) for 2D disks, here an order-of-magnitude bracket).
    assert report.state.pressure < modulus < 10.0
    assert c == pytest.approx(np.sqrt(modulus / packing.packing_fraction))


@pytest.mark.slow
def test_modulus_stays_in_the_linear_range_near_jamming():
    # On one thread (the force sums' order, and so the packing, depend on the thread count) this
    # packing rearranged under +-delta0/20 along x on the development machine: one difference
    # gave c_M 30 % high (0.0668 against 0.0512 at delta0/100).  Whatever the packing, the
    # modulus returned is the linear one.
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        _, (packing, report) = decompression_series(2000, delta0=[1e-3, 1e-4], seed=1)
        delta0 = report.state.mean_overlap
        c_small = uniaxial_modulus(packing, delta0, strain=delta0 / 320, max_halvings=0)[1]
        assert uniaxial_modulus(packing, delta0)[1] == pytest.approx(c_small, rel=0.02)
    finally:
        numba.set_num_threads(threads)


def test_modulus_of_a_larger_packing_needs_smaller_strains():
    # The first contact change comes at smaller strain in a larger box: this packing (one
    # thread) changed contacts down to a strain of 3e-6 and was linear only from 7.8e-7 on,
    # four quarterings of delta0/20 (three were allowed before, and it raised).
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        packing, report = make_packing(4400, delta0=1e-3, aspect=2.5, seed=5, tolerance=1e-6)
        delta0 = report.state.mean_overlap
        # at 2e-7, four quarterings; smaller strains are noisy (2.6 % off at 5e-8, where the
        # stress difference is 1e-10 of E*)
        linear = uniaxial_modulus(packing, delta0, strain=delta0 / 20 / 4**4, max_halvings=0)[0]
        assert uniaxial_modulus(packing, delta0)[0] == pytest.approx(linear, rel=0.02)
        with pytest.raises(RuntimeError, match="non-linearly"):
            uniaxial_modulus(packing, delta0, max_halvings=3)
    finally:
        numba.set_num_threads(threads)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(n=1, delta0=1e-2), "n"),
        (dict(n=50, delta0=0.0), "delta0"),
        (dict(n=50, delta0=-1e-3), "delta0"),
        (dict(n=50, delta0=0.2), "delta0"),
        (dict(n=50, delta0=1e-2, alpha=1.5), "alpha"),
        (dict(n=50, delta0=1e-2, alpha=4.5), "alpha"),
        (dict(n=50, delta0=1e-2, aspect=20.0), "aspect"),
        (dict(n=50, delta0=1e-2, prefactor_form="hooke"), "prefactor_form"),
        (dict(n=50), "delta0"),
    ],
)
def test_bad_parameters_raise(kwargs, name):
    with pytest.raises(ValueError, match=name):
        make_packing(**kwargs)


def _brute_force_contacts(packing):
    """All-pairs search: pair overlaps (N, N) (diagonal -1) and each grain's wall contacts (N,)."""
    pos, r, width = packing.positions, packing.radii, packing.width
    dx = pos[:, None, 0] - pos[None, :, 0]
    dy = pos[:, None, 1] - pos[None, :, 1]
    dy -= width * np.round(dy / width)
    overlap = r[:, None] + r[None, :] - np.hypot(dx, dy)
    np.fill_diagonal(overlap, -1.0)
    walls = ((pos[:, 0] - r) < 0.0).astype(int) + ((pos[:, 0] + r) > packing.length).astype(int)
    return overlap, walls


def _brute_force_load_bearing(packing):
    """Rattlers by an all-pairs contact search and iterative pruning (grains with < 3 contacts,
    walls counted), then the non-rattlers' mass per area and mean contact overlap."""
    overlap, walls = _brute_force_contacts(packing)
    touching = overlap > 0.0
    rattler = np.zeros(packing.n, dtype=bool)
    while True:
        alive = touching & ~rattler[:, None] & ~rattler[None, :]
        new = ~rattler & (alive.sum(axis=1) + walls < 3)
        if not new.any():
            break
        rattler |= new
    keep = np.triu(touching & ~rattler[:, None] & ~rattler[None, :], 1)
    density = packing.masses[~rattler].sum() / (packing.width * packing.length)
    return rattler, density, overlap[keep].mean()


def test_rattlers_and_the_load_bearing_grains(small_packing):
    """Five grains shrunk to 60 % of their radius lose their contacts: known rattlers.  The
    rattler fraction, the non-rattlers' density and mean overlap match an all-pairs search."""
    packing, _ = small_packing
    shrunk = packing.rescaled(1.0, 1.0)
    chosen = np.array([20, 80, 140, 200, 260])
    shrunk.radii[chosen] *= 0.6
    state = mechanical_state(shrunk)
    rattler, density, overlap = _brute_force_load_bearing(shrunk)
    assert rattler[chosen].all()
    assert state.rattler_fraction == pytest.approx(rattler.mean(), abs=1e-12)
    assert state.load_bearing_density == pytest.approx(density, rel=1e-12)
    assert state.load_bearing_overlap == pytest.approx(overlap, rel=1e-12)
    assert state.load_bearing_density < shrunk.packing_fraction


def test_isostatic_count_of_a_box_with_walls():
    """At jamming, N' non-rattlers with N_c contacts between them and N_w with the walls have
    N_c + N_w = 2 N' (Maxwell: 2 N' degrees of freedom, the y translation, one state of
    self-stress), so Z - Z_iso = 2 (N_c + N_w - 2 N') / N' >= 0 with Z_iso = 4 - N_w / N'.
    Counted by an all-pairs search on 64-grain packings at delta0 = 1e-6: the excess was 0 for
    8 seeds of 8 (and 0 or 1 at N = 200), where Z - 4 is negative."""
    for seed in (1, 2, 3):
        packing, report = make_packing(64, delta0=1e-6, aspect=4.0, seed=seed, tolerance=1e-6)
        rattler, _, _ = _brute_force_load_bearing(packing)
        overlap, walls = _brute_force_contacts(packing)
        alive = ~rattler
        n_contacts = int(np.triu((overlap > 0.0) & alive[:, None] & alive[None, :], 1).sum())
        n_wall = int(walls[alive].sum())
        n_alive = int(alive.sum())
        assert n_contacts + n_wall - 2 * n_alive == 0, seed
        state = report.state
        assert state.isostatic_contact_number == pytest.approx(4.0 - n_wall / n_alive, rel=1e-12)
        assert state.contact_number - state.isostatic_contact_number == pytest.approx(0.0, abs=1e-12)
        assert state.contact_number < 4.0


def test_random_start_too_stiff_for_the_first_step_starts_again_with_a_stable_one(monkeypatch):
    """The first relaxation gives up after FIRST_RELAXATION_ITERATIONS (forced here to 20) and
    starts again from the same random positions with the step of their largest overlap: the
    packing is still made, meets its target and is in equilibrium.  Without the fallback (a cap
    it never reaches) the packing is the one the protocol always made, to the bit."""
    from jamshock.systems import packing as packing_module

    kwargs = dict(delta0=3e-3, aspect=3.0, seed=3, alpha=3.5, tolerance=1e-6)
    plain, _ = make_packing(200, **kwargs)
    monkeypatch.setattr(packing_module, "FIRST_RELAXATION_ITERATIONS", 20)
    fallback, report = make_packing(200, **kwargs)
    assert report.converged and report.state.residual <= 1e-6
    assert abs(report.state.mean_overlap / 3e-3 - 1) < 5e-3
    assert not np.array_equal(fallback.positions, plain.positions)
    monkeypatch.setattr(packing_module, "FIRST_RELAXATION_ITERATIONS", 10**9)
    again, _ = make_packing(200, **kwargs)
    np.testing.assert_array_equal(again.positions, plain.positions)
