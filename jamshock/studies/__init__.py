"""The studies beyond the main scan: the 1D chain (Fig. 4), the lattice (Fig. 2b), curved
pistons (Fig. 2c), finite size and convergence.
"""
