"""The structure study's parts against references whose answer is known: the jump protocol's
states against the same states made alone, FIRE with frozen grains against the unfrozen
minimum, the quench of a relaxed state against its own stress, the material strain of an
affine compression, and the stated step error against a finer path of a known Hugoniot."""

import numpy as np
import pytest

from jamshock.analysis.synthetic import hertz_stress
from jamshock.md.fire import minimise
from jamshock.model.hugoniot import rayleigh_line, speed_at, speed_error_at
from jamshock.systems.compression import uniaxial_path
from jamshock.systems.packing import fire_parameters, mechanical_state, relax
from jamshock.systems.quench import front_position, material_strain, quench_behind_front


def test_jump_states_do_not_depend_on_the_other_strains(small_packing):
    """A jump state is the packing at rest compressed to its strain and relaxed, whatever other
    strains the path holds: the same state to the bit with or without the strain between.  The
    incremental path's last state depends on the steps before it; both protocols' first state
    is one step from rest, the same state."""
    packing, report = small_packing
    d = report.state.mean_overlap
    full, sparse = np.array([0.3, 1.0, 3.0]) * d, np.array([0.3, 3.0]) * d
    jump_full = uniaxial_path(packing, full, 1e-6, protocol="jump")
    jump_sparse = uniaxial_path(packing, sparse, 1e-6, protocol="jump")
    assert jump_full.stress_xx[[0, 2]].tolist() == jump_sparse.stress_xx.tolist()
    assert jump_full.energy[[0, 2]].tolist() == jump_sparse.energy.tolist()
    incremental = uniaxial_path(packing, full, 1e-6)
    assert incremental.stress_xx[0] == jump_full.stress_xx[0]
    assert incremental.stress_xx[2] != jump_full.stress_xx[2]
    # jump counts contacts from rest: the last state's changes are at least the first's
    assert jump_full.contacts_made[2] + jump_full.contacts_broken[2] >= jump_full.contacts_made[0]
    with pytest.raises(ValueError, match="protocol"):
        uniaxial_path(packing, full, 1e-6, protocol="sudden")


def test_frozen_grains_stay_and_the_others_relax(small_packing):
    """FIRE with half the grains frozen: those do not move at all, the others reach the force
    tolerance against them, and the energy falls; with none frozen the result is the plain
    minimisation's to the bit."""
    packing, report = small_packing
    compressed = packing.rescaled(0.99, 1.0)
    frozen = np.flatnonzero(compressed.positions[:, 0] > 0.5 * compressed.length)
    start = compressed.positions.copy()
    params = fire_parameters(compressed, report.state.mean_overlap)
    tolerance = 1e-6 * mechanical_state(compressed).mean_contact_force
    result = minimise(compressed.positions, compressed.radii, compressed.width, compressed.length,
                      compressed.contact_law(), tolerance, params, frozen=frozen)
    assert result.converged
    assert (compressed.positions[frozen] == start[frozen]).all()
    assert np.abs(compressed.positions - start).max() > 1e-3 * report.state.mean_overlap
    plain, empty = packing.rescaled(0.99, 1.0), packing.rescaled(0.99, 1.0)
    minimise(plain.positions, plain.radii, plain.width, plain.length, plain.contact_law(), tolerance, params)
    minimise(empty.positions, empty.radii, empty.width, empty.length, empty.contact_law(), tolerance, params,
             frozen=np.zeros(0, dtype=np.int64))
    assert (plain.positions == empty.positions).all()


def test_quench_of_a_relaxed_state_gives_its_stress_back(small_packing):
    """A relaxed state at strain eps set in a run's box (the piston at eps L0, the far wall at
    L0), moving at u_P behind a 'front' at 70 % of the box, its moving grains shaken by 2 % of
    the mean overlap: the quench returns them to the relaxed state's stress (to 1e-3; the
    residual is 1e-6 of a contact force, the shaking too small to rearrange); its control, the
    same grains from rest in one step in the same volume, is this state's own making (a jump
    state), so it comes back to the same stress to 1e-3 with at most 2 % of the contacts
    different; and the material
    strain, from the grains' positions at rest, is eps to 10 %: the relaxed state is non-affine,
    and the 20 grains at the cut of this 9-wide box move about 0.02 diameters off the affine
    displacement, over a material 17 long (in the default's runs 80 grains over 45)."""
    packing, report = small_packing
    strain = 2.0 * report.state.mean_overlap
    state = packing.rescaled(1.0 - strain, 1.0)
    relaxed, _, _ = relax(state, 1e-7, report.state.mean_overlap)
    piston = strain * packing.length
    positions = state.positions + np.array([piston, 0.0])
    u_p = 1e-3
    velocities = np.zeros_like(positions)
    moving = positions[:, 0] < piston + 0.7 * state.length
    velocities[moving, 0] = u_p
    shaken = positions.copy()
    rng = np.random.default_rng(1)
    shaken[moving] += 0.02 * report.state.mean_overlap * rng.normal(size=(moving.sum(), 2))
    one = quench_behind_front(packing, shaken, velocities, packing.positions, piston, u_p, 2.0, 1e-6, packing.masses)
    assert one.residual <= 1e-6
    assert one.front == pytest.approx(np.ceil(0.7 * state.length), abs=1.0)
    assert one.stress_xx == pytest.approx(relaxed.left_wall_force / state.width, rel=1e-3)
    assert one.strain == pytest.approx(strain, rel=0.1)
    assert one.control_stress == pytest.approx(one.stress_xx, rel=1e-3)
    assert one.contacts_differing <= 0.02 * one.contacts


def test_material_strain_and_front_of_a_uniform_compression():
    """Grains compressed uniformly by eps behind a piston at x_p (x = x_p + (1 - eps) X): the
    material strain of the part before any cut is eps (to 1e-3, the reach's asymmetry about
    the cut); the front is the last bin whose mean v_x reaches u_P / 2."""
    rng = np.random.default_rng(2)
    rest = rng.uniform(0, 100, 20000)
    x_p, eps = 3.0, 0.03
    x = x_p + (1 - eps) * rest
    assert material_strain(x, rest, x_p, 50.0) == pytest.approx(eps, rel=1e-3)
    v = np.where(x - x_p < 37.0, 1.0, 0.0)
    assert front_position(x - x_p, v, 1.0) == 37.0
    with pytest.raises(ValueError, match="front has not formed"):
        front_position(x - x_p, 0.0 * v, 1.0)


def test_stated_step_error_bounds_a_finer_path():
    """Hertz's Hugoniot (kappa = 1) on 3 strains per decade, read between its states: the
    error stated for each prediction bounds its actual error against the same Hugoniot at 48 per
    decade in at least 90 % of the cases where that error is resolved above round-off, and is
    not a loose bound: its median is within a factor 1.5 to 4 of the error (twice the interpolants'
    spread, which is about the error itself); below the path's first strain it is the whole
    departure from the sound speed, which bounds the linear extension's."""
    delta0, c, density = 1e-4, 0.05, 0.84
    coarse = 10 ** (np.arange(-15, -3) / 3)
    fine = 10 ** (np.arange(-240, -47) / 48)
    _, v_coarse = rayleigh_line(coarse, hertz_stress(coarse, 3e-7, delta0, density, c), 3e-7, density)
    _, v_fine = rayleigh_line(fine, hertz_stress(fine, 3e-7, delta0, density, c), 3e-7, density)
    u_p = np.geomspace(2 * coarse[0] * v_coarse[0], 0.5 * coarse[-1] * v_coarse[-1], 50)
    actual = np.abs(np.log(speed_at(u_p, coarse, v_coarse, c) / speed_at(u_p, fine, v_fine, c)))
    stated = speed_error_at(u_p, coarse, v_coarse, c)
    resolved = actual > 1e-5
    assert resolved.sum() > 20
    ratio = stated[resolved] / actual[resolved]
    assert 1.5 < np.median(ratio) < 4.0
    assert (ratio >= 1.0).mean() >= 0.9
    low = np.array([1e-3 * u_p[0]])
    assert speed_error_at(low, coarse, v_coarse, c)[0] == pytest.approx(np.log(speed_at(low, coarse, v_coarse, c)[0] / c))
    assert abs(np.log(speed_at(low, coarse, v_coarse, c) / speed_at(low, fine, v_fine, c)))[0] <= np.log(
        speed_at(low, coarse, v_coarse, c)[0] / c)


def test_ratio_of_means_and_its_error():
    """The shares' estimator on data of known truth: a numerator exactly twice its denominator
    gives 2 with no error; on noisy pairs whose true ratio of means is 0.5 the 95 % interval of
    the delta method covers it in 93-97 % of 2000 replicas (binomial spread 0.5 %)."""
    from jamshock.studies.structure import ratio_of_means

    rng = np.random.default_rng(4)
    b = rng.uniform(0.05, 0.2, 50)
    assert ratio_of_means(2 * b, b) == pytest.approx((2.0, 0.0), abs=1e-12)
    hits = 0
    for _ in range(2000):
        b = rng.uniform(0.05, 0.2, 40)
        a = 0.5 * b + rng.normal(0, 0.03, 40)
        ratio, error = ratio_of_means(a, b)
        # the truth for this draw's denominators: E[a] / E[b] = 0.5
        hits += abs(ratio - 0.5) <= 1.96 * error
    assert 0.93 <= hits / 2000 <= 0.97
