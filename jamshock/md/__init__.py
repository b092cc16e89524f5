"""Molecular-dynamics kernels: the contact law, neighbour lists, forces and observables, the
FIRE minimiser and the velocity-Verlet integrator.
"""
