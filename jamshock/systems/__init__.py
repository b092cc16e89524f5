"""The systems driven: jammed disk packings (made with FIRE), the 1D chain and the triangular
lattice.
"""
