"""The ordered lattice of Fig. 2b: touching without overlap, plane oscillations behind a front."""

import numpy as np

from jamshock.analysis.fronts import velocity_overshoot
from jamshock.piston.parameters import PistonParameters
from jamshock.piston.run import run_piston
from jamshock.systems.lattice import PLANE_SPACING, plane_velocities, triangular_lattice
from jamshock.systems.packing import mechanical_state


def test_lattice_touches_without_overlap_and_oscillates():
    lattice = triangular_lattice(150, 6)
    state = mechanical_state(lattice)
    assert state.mean_overlap < 1e-12
    run = run_piston(lattice, PistonParameters(u_p=2e-3, frames=60, bin_width=PLANE_SPACING,
                                               snapshot_fronts=()), delta0=0.0)
    # coherent plane oscillations: the co-moving mean velocity behind the front rises well above
    # the piston's (measured ~0.6; bound 0.3)
    assert velocity_overshoot(run) > 0.3


def test_plane_velocities_group_grains_by_plane():
    lattice = triangular_lattice(12, 4)
    plane = np.repeat(np.arange(12), 4).astype(float)
    np.testing.assert_allclose(plane_velocities(lattice.positions[:, 0], plane), np.arange(12.0))
