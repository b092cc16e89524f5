"""What a job needs, from the config alone: MD steps, FIRE iterations, minutes and memory.

The workflow asks a scheduler for `runtime` (minutes) and `mem_mb` before the packing exists, so
these estimates use only N, the box's aspect ratio, delta0, the u_P ratio and the time-step
factor, through the same front and time-step estimates the piston run uses
(`piston.parameters`).  They are sized to be generous, not tight: a job killed by its time
limit costs more than a job that asked for too much.

Measured on the 2-core development machine when these sizes were set (docs/performance.md has
the current benchmarks): 51 ns per particle-step of MD at N = 10 000 on one thread, 70 ns per
particle-iteration of FIRE; peak memory of a job is ~250 MB, nearly all of it the interpreter,
Numba and xarray.
"""

import math

import numpy as np

from ..md.contact import mean_pair_prefactor, prefactor_form_code
from ..model.theory import chain_sound_speed, crossover_estimate, crossover_speed
from ..piston.parameters import PistonParameters, expected_front, expected_max_overlap, time_step
from ..units import MEAN_RADIUS, RADIUS_SPREAD, box_size, mean_grain_mass

#: jammed packing fraction of the polydisperse disks (2) and spheres (3), for the box length
PHI_JAMMED = {2: 0.84, 3: 0.64}
#: c_M / c_chain: the packings' linear sound speed over a chain's at the same delta0 (0.61-0.67
#: measured for delta0 = 1e-3 .. 4e-3), to turn u_P ratios into speeds before c_M is known
SOUND_SPEED_RATIO = 0.65
#: seconds per particle-step and per particle-iteration on one thread: twice the measured
#: figures, for slower cluster cores and the denser contact network behind a front
MD_SECONDS = 1.0e-7
FIRE_SECONDS = 1.5e-7
#: seconds of fixed cost per MD step (thread launches, the wall pass, on-the-fly fields: 50 us
#: measured at N = 150) and per job (imports, Numba compiling into an empty cache, netCDF)
STEP_SECONDS = 5.0e-5
JOB_SECONDS = 300.0
#: requested time over estimated time
SAFETY = 3.0
#: bytes per grain (positions, velocities, forces, pair list, per-pair forces, spill buffers) and per
#: recorded field value (fields over time x bins), and the interpreter's own footprint in MB
GRAIN_BYTES = 2000
FIELD_BYTES = 8 * 12
BASE_MB = 600


#: smallest and largest radius of the polydisperse packings
EXTREME_RADII = MEAN_RADIUS * np.asarray(RADIUS_SPREAD)


def box_length(n, aspect, dimension=2):
    """L along the piston's motion (diameters) of a box of n grains near jamming."""
    return float(box_size(n, PHI_JAMMED[dimension], aspect, dimension=dimension)[1])


def piston_steps(length, delta0, u_p, radii, dt_factor=PistonParameters.dt_factor,
                 stop_fraction=PistonParameters.stop_fraction, alpha=2.5, prefactor_form="paper",
                 speed_ratio=1.0, dimension=2):
    """Expected MD steps of a piston run: the front's travel stop_fraction * length at
    speed_ratio times the chain's v_S (Eqs. 2, 5) over the time step the run will choose.
    prefactor_form: the config's name ('paper' or 'textbook'), as everywhere in this module."""
    form = prefactor_form_code(prefactor_form)
    v_front = speed_ratio * expected_front(delta0, u_p, alpha, form, dimension)[0]
    overlap = expected_max_overlap(delta0, u_p, 0.0, alpha, form, dimension)
    dt = time_step(radii, overlap, dt_factor, alpha, form, dimension)
    return int(math.ceil(stop_fraction * length / v_front / dt))


def shock_steps(n, aspect, delta0, up_ratio, dt_factor=PistonParameters.dt_factor,
                stop_fraction=PistonParameters.stop_fraction, alpha=2.5, prefactor_form="paper",
                dimension=2):
    """Expected MD steps of a run of the `shock` rule; u_P is up_ratio times u_P*_est, with
    c_M estimated as SOUND_SPEED_RATIO times the chain's sound speed."""
    eps = mean_pair_prefactor(prefactor_form_code(prefactor_form))
    c_m = SOUND_SPEED_RATIO * chain_sound_speed(delta0, eps, mean_grain_mass(dimension), alpha)
    u_p = up_ratio * crossover_estimate(c_m, delta0, alpha)
    return piston_steps(box_length(n, aspect, dimension), delta0, u_p, EXTREME_RADII, dt_factor,
                        stop_fraction, alpha, prefactor_form, SOUND_SPEED_RATIO, dimension)


def chain_steps(n, delta0, up_ratio, alpha=2.5, prefactor_form="paper"):
    """Expected MD steps of a chain run (`studies.chain_shocks.chain_run`: u_P = up_ratio u*)."""
    eps = mean_pair_prefactor(prefactor_form_code(prefactor_form))
    c = chain_sound_speed(delta0, eps, mean_grain_mass(), alpha)
    return piston_steps(n * (1.0 - delta0), delta0, up_ratio * crossover_speed(c, delta0),
                        [MEAN_RADIUS], alpha=alpha, prefactor_form=prefactor_form)


def fire_iterations(n, delta0):
    """FIRE iterations to make and relax a packing (`systems.packing.decompression_series`):
    7.5e4 (N / 4000)^0.64 (delta0 / 1e-4)^-0.3.  The delta0 exponent and the prefactor bound
    the slowest of 5 seeds measured at N = 4000 (delta0 = 1e-3, 1e-4, 1e-5: at most 18 000,
    75 000, 125 000); the N exponent is the earlier protocol's (N = 150 .. 4000), which
    overestimates N = 10 000 at 1e-6 (at most 401 000 measured, 0.54 million estimated)."""
    return int(7.5e4 * (n / 4000.0) ** 0.64 * (delta0 / 1e-4) ** -0.3)


def minutes(seconds):
    """Minutes to ask for a job estimated at `seconds` of computing (0 + JOB_SECONDS for a
    job that only reads, fits and plots)."""
    return int(math.ceil((JOB_SECONDS + SAFETY * seconds) / 60.0))


def md_seconds(steps, n, threads):
    """Seconds of computing for `steps` MD steps of n grains."""
    return steps * (STEP_SECONDS + MD_SECONDS * n / threads)


def packing_seconds(n, delta0, threads):
    """Seconds of computing to make a packing of n grains at delta0."""
    return fire_iterations(n, delta0) * FIRE_SECONDS * n / threads


#: FIRE iterations per state of a quasi-static path (`systems.compression`): 5000 to 12 400
#: measured at N = 4400, delta0 = 1e-4, strains 1e-5 to 0.04, to residual 1e-6
PATH_ITERATIONS = 12_000


def path_seconds(n, strains, threads):
    """Seconds of computing for a quasi-static path of n grains through `strains` states."""
    return strains * PATH_ITERATIONS * FIRE_SECONDS * n / threads


def memory_mb(n, frames=0, bins=0):
    """MB for a job holding n grains and frames x bins recorded field values, twice over."""
    return int(BASE_MB + 2 * (GRAIN_BYTES * n + FIELD_BYTES * frames * bins) / 1e6)
