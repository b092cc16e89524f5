"""Neighbour search: cell lists feeding Verlet lists with a skin.

Geometry shared by FIRE and the piston runs: walls bound x (the cells cover [x_lo, x_hi]; a
particle pushed slightly beyond is put in the edge cell), y is periodic with width W and, in 3D,
z with depth D.  Two grains are neighbours when their centre distance is below R_i + R_j + skin
(polydisperse cut-off), so a list stays complete until some particle has moved more than
skin / 2 since it was built.

The dimension is the kernels' `depth` argument: None for disks in 2D (positions (N, 2)), the
periodic depth D for spheres in 3D (positions (N, 3)).  Numba compiles each kernel once per
type of `depth` and prunes the branches `if depth is not None` from the 2D version, so 2D runs
the same machine code as a 2D-only engine would, and 3D adds z where 2D has nothing.

The list is a flat half list of pairs (i, j), i < j, in order of i, so each pair is evaluated
once; the force kernels compute every pair's force in one vectorised pass and then let each
thread add up a share of the pairs over its own band of grains (`forces.pair_forces`).
Minimum-image distances in y (and z) are exact for W (and D) >= 2 (2 R_max + skin).
"""

from typing import NamedTuple

import numba as nb
import numpy as np

from .friction import carry_history


@nb.njit(cache=True, inline="always")
def minimum_image(dy, width):
    """Periodic separation in y, folded into [-W/2, W/2] (for |dy| < 3 W / 2)."""
    if dy > 0.5 * width:
        return dy - width
    if dy < -0.5 * width:
        return dy + width
    return dy


@nb.njit(cache=True, inline="always")
def wrapped(y, width):
    """y folded back into [0, W) (for -W <= y < 2 W): what y % W gives there, without the
    division."""
    if y >= width:
        return y - width
    if y < 0.0:
        return y + width
    return y


@nb.njit(cache=True, inline="always")
def _periodic_cells(extent, cell_size):
    # Fewer than 3 cells across a periodic direction would visit a cell twice, so a narrow box
    # uses a single cell row there and the minimum image picks the nearest copy.
    cells = int(extent / cell_size)
    return cells if cells >= 3 else 1


@nb.njit(cache=True)
def cell_grid(x_lo, x_hi, width, depth, cell_size):
    """Number of cells (n_x, n_y, n_z) of side at least cell_size; n_z = 1 in 2D."""
    n_x = max(1, int((x_hi - x_lo) / cell_size))
    n_z = 1
    if depth is not None:
        n_z = _periodic_cells(depth, cell_size)
    return n_x, _periodic_cells(width, cell_size), n_z


@nb.njit(cache=True, inline="always")
def _cell_index(extent, coordinate, count):
    return min(max(int(coordinate / (extent / count)), 0), count - 1)


@nb.njit(cache=True)
def sort_into_cells(positions, x_lo, x_hi, width, depth, n_x, n_y, n_z):
    """Counting sort of particles into cells.

    Returns (cell_start, members): the particles of cell c are members[cell_start[c]:cell_start[c+1]],
    cells numbered c = (i_x n_y + i_y) n_z + i_z (i_z = 0 in 2D).
    """
    n = positions.shape[0]
    cell_of = np.empty(n, dtype=np.int64)
    counts = np.zeros(n_x * n_y * n_z + 1, dtype=np.int64)
    for i in range(n):
        ix = _cell_index(x_hi - x_lo, positions[i, 0] - x_lo, n_x)
        iy = _cell_index(width, positions[i, 1], n_y)
        iz = 0
        if depth is not None:
            iz = _cell_index(depth, positions[i, 2], n_z)
        c = (ix * n_y + iy) * n_z + iz
        cell_of[i] = c
        counts[c + 1] += 1
    cell_start = np.cumsum(counts)
    fill = cell_start[:-1].copy()
    members = np.empty(n, dtype=np.int64)
    for i in range(n):
        c = cell_of[i]
        members[fill[c]] = i
        fill[c] += 1
    return cell_start, members


@nb.njit(cache=True, inline="always")
def separation(first, i, second, j, width, depth):
    """(dx, dy, dz) = first[i] - second[j] with the periodic images in y (and z); dz = 0 in 2D.
    Two grains: separation(positions, i, positions, j, ...); a grain's displacement since the
    list was built: separation(positions, i, reference, i, ...)."""
    dx = first[i, 0] - second[j, 0]
    dy = minimum_image(first[i, 1] - second[j, 1], width)
    dz = 0.0
    if depth is not None:
        dz = minimum_image(first[i, 2] - second[j, 2], depth)
    return dx, dy, dz


@nb.njit(cache=True, inline="always")
def squared_distance(dx, dy, dz, depth):
    """|r|^2 of a `separation`: dx^2 + dy^2 (+ dz^2 in 3D), summed in that order."""
    r2 = dx * dx + dy * dy
    if depth is not None:
        r2 += dz * dz
    return r2


@nb.njit(cache=True, inline="always")
def _cell_pairs(i, c, positions, radii, width, depth, skin, cell_start, members, pairs, at, write):
    """Neighbours j > i of grain i in cell c, written to pairs[:, at:] if `write`; returns how
    many there are."""
    k = 0
    for m in range(cell_start[c], cell_start[c + 1]):
        j = members[m]
        if j <= i:
            continue
        dx, dy, dz = separation(positions, i, positions, j, width, depth)
        cut = radii[i] + radii[j] + skin
        if squared_distance(dx, dy, dz, depth) < cut * cut:
            if write:
                pairs[0, at + k] = i
                pairs[1, at + k] = j
            k += 1
    return k


@nb.njit(cache=True, inline="always")
def _row_pairs(i, positions, radii, width, depth, skin, x_lo, x_hi, n_x, n_y, n_z,
               cell_start, members, pairs, at, write):
    """Scan the cells around grain i (x, then y, then z) for neighbours j > i; write them to
    pairs[:, at:] if `write`, and return how many there are."""
    ix = _cell_index(x_hi - x_lo, positions[i, 0] - x_lo, n_x)
    iy = _cell_index(width, positions[i, 1], n_y)
    iz = 0
    if depth is not None:
        iz = _cell_index(depth, positions[i, 2], n_z)
    dy_range = 1 if n_y >= 3 else 0
    dz_range = 1 if n_z >= 3 else 0
    k = 0
    for ox in range(-1, 2):
        jx = ix + ox
        if jx < 0 or jx >= n_x:
            continue
        for oy in range(-dy_range, dy_range + 1):
            row = jx * n_y + (iy + oy) % n_y
            if depth is None:
                k += _cell_pairs(i, row, positions, radii, width, depth, skin, cell_start,
                                 members, pairs, at + k, write)
            else:
                for oz in range(-dz_range, dz_range + 1):
                    k += _cell_pairs(i, row * n_z + (iz + oz) % n_z, positions, radii, width,
                                     depth, skin, cell_start, members, pairs, at + k, write)
    return k


@nb.njit(cache=True, parallel=True)
def fill_pairs(positions, radii, width, depth, skin, x_lo, x_hi, cell_size, pairs):
    """Fill the half Verlet list `pairs` (2, capacity) from a cell list: column p holds a pair
    i < j closer than R_i + R_j + skin, in order of i.

    Two passes over the cells (count, then write at each row's offset) keep the parallel fill
    free of races.  Returns the number of pairs; if it exceeds the capacity nothing is written
    and the caller must enlarge the table.
    """
    n = positions.shape[0]
    n_x, n_y, n_z = cell_grid(x_lo, x_hi, width, depth, cell_size)
    cell_start, members = sort_into_cells(positions, x_lo, x_hi, width, depth, n_x, n_y, n_z)
    found = np.zeros(n + 1, dtype=np.int64)
    for i in nb.prange(n):
        found[i + 1] = _row_pairs(i, positions, radii, width, depth, skin, x_lo, x_hi, n_x, n_y,
                                  n_z, cell_start, members, pairs, 0, False)
    offset = np.cumsum(found)
    if offset[n] > pairs.shape[1]:
        return offset[n]
    for i in nb.prange(n):
        _row_pairs(i, positions, radii, width, depth, skin, x_lo, x_hi, n_x, n_y, n_z,
                   cell_start, members, pairs, offset[i], True)
    return offset[n]


@nb.njit(cache=True, inline="always")
def squared_displacement(positions, reference, i, width, depth):
    """|x_i - x_i(reference)|^2 with the periodic images in y (and z)."""
    dx, dy, dz = separation(positions, i, reference, i, width, depth)
    return squared_distance(dx, dy, dz, depth)


@nb.njit(cache=True)
def max_displacement(positions, reference, width, depth):
    """Largest displacement of any particle from its position at the last list build."""
    largest = 0.0
    for i in range(positions.shape[0]):
        largest = max(largest, squared_displacement(positions, reference, i, width, depth))
    return np.sqrt(largest)


@nb.njit(cache=True, inline="always")
def wrap_transverse(positions, i, width, depth):
    """Fold grain i's y (and z) back into the periodic box after a move."""
    positions[i, 1] = wrapped(positions[i, 1], width)
    if depth is not None:
        positions[i, 2] = wrapped(positions[i, 2], depth)


class VerletTable(NamedTuple):
    """A `VerletList`'s arrays and geometry, as the compiled loops take them
    (`VerletList.table`): lengths in diameters."""

    skin: float
    x_lo: float              # the cells cover [x_lo, x_hi]
    x_hi: float
    cell_size: float
    reference: np.ndarray    # (N, d) positions at the last build
    pairs: np.ndarray        # (2, capacity) uint32; the first `count` columns are the pairs
    history: np.ndarray      # (rows, capacity) per-pair contact history (`friction`), carried
                             # across rebuilds by pair identity; rows = 0: none kept
    old_pairs: np.ndarray    # (2, capacity) and (rows, capacity): room for the table as it
    old_history: np.ndarray  # was before a rebuild, while its history is carried over


@nb.njit(cache=True)
def rebuild_verlet_lists(positions, radii, width, depth, table, count):
    """Rebuild the list of `count` pairs at `positions` inside a compiled loop and make them
    the reference; a contact history in the table goes with its pairs (`friction.carry_history`).

    Returns the number of pairs, or -1 if they overflow the table: the caller must then leave
    the loop and enlarge it (`VerletList.build`)."""
    keep = table.history.shape[0] > 0
    if keep:
        table.old_pairs[:, :count] = table.pairs[:, :count]
        table.old_history[:, :count] = table.history[:, :count]
    new_count = fill_pairs(positions, radii, width, depth, table.skin, table.x_lo, table.x_hi,
                           table.cell_size, table.pairs)
    if new_count > table.pairs.shape[1]:
        return -1
    if keep:
        carry_history(table.old_pairs, table.old_history, count, table.pairs, table.history,
                      new_count, positions.shape[0])
    table.reference[:] = positions
    return new_count


class VerletList:
    """Verlet list with a skin over a box with walls in x, periodic y and, in 3D (depth not
    None), periodic z.

    Properties after `build`: `pairs` (2, capacity) uint32 table whose first `n_pairs` columns
    are the pairs (i, j), i < j; `reference` (N, d) positions at the build.  `update` rebuilds
    only when some particle has moved more than skin / 2 since the last build, and returns
    whether it did.  Unsigned indices let Numba drop its negative-index check from the force
    loops, which otherwise costs about half of their scattered writes.
    """

    def __init__(self, radii, width, x_lo, x_hi, skin=0.2, capacity=None, depth=None,
                 history_rows=0):
        self.radii = np.ascontiguousarray(radii, dtype=np.float64)
        self.width = float(width)
        self.depth = None if depth is None else float(depth)
        self.x_lo = float(x_lo)
        self.x_hi = float(x_hi)
        self.skin = float(skin)
        self.cell_size = 2.0 * float(self.radii.max()) + self.skin
        n = self.radii.size
        # a sphere has about 6 Verlet neighbours j > i where a disk has 3 (4 n: room for 2D)
        self.pairs = np.zeros((2, capacity or (4 if depth is None else 8) * n), dtype=np.uint32)
        self.n_pairs = 0
        self.reference = np.zeros((n, 2 if depth is None else 3))
        self.history = np.zeros((history_rows, self.pairs.shape[1]))
        self.builds = 0
        self._room()

    def _room(self):
        # the spare tables of a rebuild, sized with the table (empty without a history)
        rows = self.history.shape[0]
        self.old_pairs = np.zeros((2, self.pairs.shape[1] if rows else 0), dtype=np.uint32)
        self.old_history = np.zeros((rows, self.pairs.shape[1] if rows else 0))

    def build(self, positions):
        """(Re)build the list at `positions`, enlarging the table if the pairs overflow it;
        a history (history_rows > 0) follows its pairs."""
        old_pairs = self.pairs[:, :self.n_pairs].copy()
        old_history = self.history[:, :self.n_pairs].copy()
        while True:
            count = fill_pairs(positions, self.radii, self.width, self.depth, self.skin,
                               self.x_lo, self.x_hi, self.cell_size, self.pairs)
            if count <= self.pairs.shape[1]:
                break
            self.pairs = np.zeros((2, count + count // 2), dtype=np.uint32)
        if self.history.shape[1] != self.pairs.shape[1]:
            self.history = np.zeros((self.history.shape[0], self.pairs.shape[1]))
            self._room()
        if self.history.shape[0]:
            carry_history(old_pairs, old_history, old_pairs.shape[1], self.pairs, self.history,
                          count, self.radii.size)
        self.n_pairs = int(count)
        self.reference[:] = positions
        self.builds += 1

    def table(self):
        """The list as a `VerletTable`, valid until the next `build` (which may enlarge it)."""
        return VerletTable(self.skin, self.x_lo, self.x_hi, self.cell_size, self.reference,
                           self.pairs, self.history, self.old_pairs, self.old_history)

    def update(self, positions):
        if max_displacement(positions, self.reference, self.width, self.depth) > 0.5 * self.skin:
            self.build(positions)
            return True
        return False

    def ensure_room(self, positions, fraction=0.75):
        """Enlarge the table (and rebuild) when the pairs fill more than `fraction` of it, so
        that compiled loops which rebuild on their own do not overflow it."""
        if self.n_pairs > fraction * self.pairs.shape[1]:
            old_pairs, old_history = self.pairs, self.history
            self.pairs = np.zeros((2, 2 * self.pairs.shape[1]), dtype=np.uint32)
            self.history = np.zeros((old_history.shape[0], self.pairs.shape[1]))
            self._room()
            # the history still sits with the old table: carry it from there
            self.pairs[:, :self.n_pairs] = old_pairs[:, :self.n_pairs]
            self.history[:, :self.n_pairs] = old_history[:, :self.n_pairs]
            self.build(positions)


def brute_force_pairs(positions, radii, width, skin, depth=None):
    """All pairs i < j closer than R_i + R_j + skin, by the O(N^2) search (reference for tests)."""
    separation = positions[:, None, :] - positions[None, :, :]
    periods = [width] if depth is None else [width, depth]
    for k, period in enumerate(periods, start=1):
        separation[..., k] -= period * np.floor(separation[..., k] / period + 0.5)
    cut = radii[:, None] + radii[None, :] + skin
    close = (separation**2).sum(axis=-1) < cut**2
    i, j = np.nonzero(np.triu(close, k=1))
    return set(zip(i.tolist(), j.tolist()))


def listed_pairs(pairs, count):
    """The first `count` pairs of a Verlet table, as a set of tuples (i, j), i < j."""
    return {(min(int(i), int(j)), max(int(i), int(j))) for i, j in pairs[:, :count].T}
