"""Compile the engine's kernels for one dimension into Numba's cache (tests/conftest.py runs
this for 2D and 3D side by side before the test workers start): a tiny packing by FIRE, and a
piston run on it with frictionless and with frictional grains.  python tests/warm_kernels.py D"""

import sys

from jamshock.piston.parameters import PistonParameters
from jamshock.piston.run import run_piston
from jamshock.systems.packing import make_packing

dimension = int(sys.argv[1])
packing, report = make_packing(60 if dimension == 2 else 120, delta0=1e-2, aspect=3.0, seed=1,
                               tolerance=1e-5, dimension=dimension)
for friction in (0.0, 0.3):
    run_piston(packing, PistonParameters(u_p=2e-3, frames=4, t_max=2.0, friction=friction),
               delta0=report.state.mean_overlap)
