"""A two-sphere oblique collision in LAMMPS's `pair_style granular` (hertz, tangential mindlin,
no damping: the model of `jamshock.md.friction`) and in the engine, on the same parameters.

`python tests/lammps_collision.py` runs LAMMPS (Debian's `lmp`) on each case of CASES and writes
tests/data/lammps_collision.json, the reference that test_friction compares against when LAMMPS
is not installed.

Units map one to one (diameter 1, density 1, E* = 1): the paper-form Hertz force
eps delta^(3/2), eps = 4/3 R_eff, is LAMMPS's k_n a delta with a = sqrt(R_eff delta), so
k_n = 4/3 sqrt(R_eff); the tangential stiffness r k_n(delta) = r 2 R_eff delta^(1/2) is LAMMPS's
k_t a with k_t = 2 r sqrt(R_eff).
"""

import json
import math
import pathlib
import shutil
import subprocess
import tempfile

import numpy as np

REFERENCE = pathlib.Path(__file__).parent / "data" / "lammps_collision.json"
RADIUS = 0.5
MU = 0.5
POISSON = 0.25
STEPS = 4000
#: impact speed, impact parameter (fraction of a diameter), spin of the first grain about z
CASES = [(0.02, 0.5, 0.0), (0.02, 0.3, 0.05), (0.002, 0.5, 0.0)]

LAMMPS_INPUT = """\
units lj
atom_style sphere
atom_modify map array
dimension 3
boundary p p p
comm_modify vel yes
region box block -5 15 -5 5 -5 5
create_box 1 box
create_atoms 1 single 4.0 0.0 0.0
create_atoms 1 single {x2} {y2} 0.0
set atom * diameter 1.0
set atom * density 1.0
set atom 1 vx {v} vy 0.0 vz 0.0
set atom 2 vx {mv} vy 0.0 vz 0.0
set atom 1 omega 0.0 0.0 {spin}
pair_style granular
pair_coeff * * hertz {kn} 0.0 tangential mindlin {kt} 0.0 {mu} damping viscoelastic
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve/sphere
timestep {dt}
dump 1 all custom {steps} {dump} id x y z vx vy vz omegax omegay omegaz
dump_modify 1 sort id format float %.17g
run {steps}
"""


def setup(speed, impact, spin):
    """Positions (2, 3), velocities (2, 3), spins (2, 3) and the time step of a case: grain 2
    one diameter and a gap of 0.02 ahead along x, offset by `impact` diameters in y; both move
    towards each other at `speed`/2."""
    positions = np.array([[4.0, 0.0, 0.0], [4.0 + math.sqrt(1.02**2 - impact**2), impact, 0.0]])
    velocities = np.array([[0.5 * speed, 0.0, 0.0], [-0.5 * speed, 0.0, 0.0]])
    spins = np.array([[0.0, 0.0, spin], [0.0, 0.0, 0.0]])
    # a tenth of the shortest contact period's resolution at the largest overlap expected
    return positions, velocities, spins, 2e-3 / speed**0.2


def lammps_case(speed, impact, spin, executable="lmp"):
    from jamshock.md.friction import mindlin_ratio

    positions, _, _, dt = setup(speed, impact, spin)
    reduced = RADIUS / 2
    with tempfile.TemporaryDirectory() as work:
        dump = pathlib.Path(work) / "out.dump"
        script = pathlib.Path(work) / "in.collision"
        script.write_text(LAMMPS_INPUT.format(
            x2=repr(float(positions[1, 0])), y2=repr(float(positions[1, 1])), v=0.5 * speed, mv=-0.5 * speed,
            spin=spin, kn=repr(4 / 3 * math.sqrt(reduced)),
            kt=repr(2 * mindlin_ratio(POISSON) * math.sqrt(reduced)), mu=MU, dt=repr(dt),
            steps=STEPS, dump=dump))
        subprocess.run([executable, "-in", str(script), "-log", "none", "-screen", "none"],
                       cwd=work, check=True)
        lines = dump.read_text().splitlines()
    last = lines[lines.index("ITEM: ATOMS id x y z vx vy vz omegax omegay omegaz", 10) + 1:]
    rows = np.array([[float(v) for v in line.split()[1:]] for line in last])
    return {"positions": rows[:, :3].tolist(), "velocities": rows[:, 3:6].tolist(),
            "spins": rows[:, 6:9].tolist()}


def engine_case(speed, impact, spin, lever_shift=0.0):
    """The case in the engine; lever_shift 0 takes LAMMPS's lever for the surfaces' velocity
    (`friction.Friction.lever_shift`), 1/2 the engine's own."""
    import numba

    from jamshock.md.contact import ContactLaw
    from jamshock.md.forces import compute_forces, force_buffers
    from jamshock.md.friction import frictional_state, mindlin_ratio
    from jamshock.md.integrator import Grains, Walls, verlet_steps
    from jamshock.md.neighbors import VerletList

    positions, velocities, spins, dt = setup(speed, impact, spin)
    positions[:, 1:] += 5.0  # the engine's periodic y and z run from 0
    radii = np.full(2, RADIUS)
    masses = np.full(2, math.pi / 6)
    nl = VerletList(radii, 10.0, -1.0, 21.0, skin=0.3, depth=10.0, history_rows=4)
    nl.build(positions)
    friction = frictional_state(MU, mindlin_ratio(POISSON), masses, radii, 3, nl.pairs.shape[1],
                                lever_shift)
    friction = friction._replace(history=nl.history)
    friction.spins[:] = spins
    forces = np.zeros_like(positions)
    law = ContactLaw.of(2.5, "paper")
    compute_forces(positions, velocities, radii, nl.pairs, nl.n_pairs, 10.0, 10.0, 2.5, law.form,
                   0.0, 0.0, 1.0, 20.0, 0.0, forces,
                   force_buffers(2, 3, nl.pairs.shape[1], numba.get_num_threads(), 3), friction,
                   0.0)
    verlet_steps(Grains(positions, velocities, forces, radii, 1.0 / masses), 10.0, 10.0, law,
                 Walls(0.0, 0.0, 1.0, 20.0), nl.table(), nl.n_pairs, numba.get_num_threads(),
                 0.0, dt, STEPS, 0.0, 0.0, friction)
    positions[:, 1:] -= 5.0
    return {"positions": positions.tolist(), "velocities": velocities.tolist(),
            "spins": friction.spins.tolist()}


def lammps_available(executable="lmp"):
    return shutil.which(executable) is not None


if __name__ == "__main__":
    REFERENCE.parent.mkdir(exist_ok=True)
    cases = [{"speed": s, "impact": b, "spin": w, **lammps_case(s, b, w)} for s, b, w in CASES]
    REFERENCE.write_text(json.dumps({"lammps": "LAMMPS (29 Sep 2021 - Update 2), Debian 12",
                                     "cases": cases}, indent=1) + "\n")
