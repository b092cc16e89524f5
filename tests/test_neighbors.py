"""Verlet lists against the brute-force O(N^2) search, for disks and for spheres (periodic y and
z)."""

import numpy as np

from jamshock.md.neighbors import VerletList, brute_force_pairs, listed_pairs
from tests.conftest import random_overlapping

WIDTH, LENGTH, SKIN = 9.0, 20.0, 0.2


def _contacts(positions, radii):
    return brute_force_pairs(positions, radii, WIDTH, 0.0)


def test_lists_match_brute_force_across_periodic_boundary():
    positions, radii = random_overlapping(400, WIDTH, LENGTH, seed=1)
    # put grains right at the periodic seam so that pairs straddle it
    positions[:40, 1] = np.linspace(0, 0.3, 40) % WIDTH
    positions[40:80, 1] = WIDTH - np.linspace(0.01, 0.3, 40)
    nl = VerletList(radii, WIDTH, 0.0, LENGTH, skin=SKIN)
    nl.build(positions)
    found = listed_pairs(nl.pairs, nl.n_pairs)
    reference = brute_force_pairs(positions, radii, WIDTH, SKIN)
    assert found == reference
    assert any(abs(positions[i, 1] - positions[j, 1]) > WIDTH / 2 for i, j in found)


def test_narrow_box_single_cell_row():
    positions, radii = random_overlapping(60, 2.8, LENGTH, seed=3)
    nl = VerletList(radii, 2.8, 0.0, LENGTH, skin=SKIN)
    nl.build(positions)
    assert listed_pairs(nl.pairs, nl.n_pairs) == brute_force_pairs(positions, radii, 2.8, SKIN)


def test_displacements_under_and_over_half_skin():
    rng = np.random.default_rng(5)
    positions, radii = random_overlapping(400, WIDTH, LENGTH, seed=2)
    nl = VerletList(radii, WIDTH, 0.0, LENGTH, skin=SKIN)
    nl.build(positions)
    # Just under half the skin: no rebuild, and every contact of the moved configuration is
    # still in the old list (two grains approach by at most the skin).
    direction = rng.normal(size=positions.shape)
    direction /= np.linalg.norm(direction, axis=1)[:, None]
    moved = positions + 0.499 * SKIN * direction
    moved[:, 1] %= WIDTH
    assert not nl.update(moved)
    assert _contacts(moved, radii) <= listed_pairs(nl.pairs, nl.n_pairs)
    # Just over half the skin for one grain: rebuild, and the new lists are exact again.
    moved[0] = positions[0] + np.array([0.501 * SKIN, 0.0])
    assert nl.update(moved)
    assert listed_pairs(nl.pairs, nl.n_pairs) == brute_force_pairs(moved, radii, WIDTH, SKIN)


def test_table_grows_when_full():
    positions, radii = random_overlapping(300, 4.0, 6.0, seed=9)  # very dense: many neighbours
    nl = VerletList(radii, 4.0, 0.0, 6.0, skin=SKIN, capacity=2)
    nl.build(positions)
    assert nl.pairs.shape[1] >= nl.n_pairs > 2
    assert listed_pairs(nl.pairs, nl.n_pairs) == brute_force_pairs(positions, radii, 4.0, SKIN)


DEPTH = 7.0


def test_sphere_lists_match_brute_force_across_both_periodic_seams():
    # spheres in a 9 x 7 cross-section, a tenth of them on each seam, so that pairs straddle y's
    # seam, z's seam and both at once
    positions, radii = random_overlapping(900, WIDTH, LENGTH, seed=4, depth=DEPTH)
    positions[:90, 1] = np.linspace(0.0, 0.3, 90)
    positions[90:180, 2] = DEPTH - np.linspace(0.01, 0.3, 90)
    positions[180:270, 1:] = np.linspace(0.0, 0.3, 90)[:, None] * [1.0, -1.0] % [WIDTH, DEPTH]
    nl = VerletList(radii, WIDTH, 0.0, LENGTH, skin=SKIN, depth=DEPTH)
    nl.build(positions)
    found = listed_pairs(nl.pairs, nl.n_pairs)
    assert found == brute_force_pairs(positions, radii, WIDTH, SKIN, depth=DEPTH)
    for k, period in ((1, WIDTH), (2, DEPTH)):
        assert any(abs(positions[i, k] - positions[j, k]) > period / 2 for i, j in found)


def test_sphere_lists_in_a_cross_section_too_narrow_for_three_cells():
    # 2.8 across z leaves a single cell row there; the minimum image must pick the nearest copy
    positions, radii = random_overlapping(200, WIDTH, LENGTH, seed=6, depth=2.8)
    nl = VerletList(radii, WIDTH, 0.0, LENGTH, skin=SKIN, depth=2.8)
    nl.build(positions)
    assert listed_pairs(nl.pairs, nl.n_pairs) == brute_force_pairs(positions, radii, WIDTH, SKIN,
                                                                   depth=2.8)


def test_sphere_displacement_over_half_skin_along_z_rebuilds():
    positions, radii = random_overlapping(400, WIDTH, LENGTH, seed=8, depth=DEPTH)
    nl = VerletList(radii, WIDTH, 0.0, LENGTH, skin=SKIN, depth=DEPTH)
    nl.build(positions)
    moved = positions.copy()
    moved[0, 2] = (moved[0, 2] + 0.499 * SKIN) % DEPTH
    assert not nl.update(moved)
    moved[0, 2] = (positions[0, 2] + 0.501 * SKIN) % DEPTH
    assert nl.update(moved)
    assert listed_pairs(nl.pairs, nl.n_pairs) == brute_force_pairs(moved, radii, WIDTH, SKIN,
                                                                   depth=DEPTH)
