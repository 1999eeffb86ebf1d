"""Deterministic benchmark maps and queries (not part of safenav's API).

* :func:`random_noise` -- every cell blocked with probability ``density``.
* :func:`random_clutter` -- random rectangles and discs until ``density``.
* :func:`building` -- a floor plan: rooms behind walls with doors, and
  corridors crossing the building.

All take a seed and return a boolean ``occupied`` array.  Under safenav's
moves (no corner cutting) two cells are connected exactly when they are
4-connected, so components come from ``scipy.ndimage.label``'s default
(cross-shaped) structure.
"""

import itertools
import math

import numpy as np
from scipy import ndimage
from scipy.sparse import csr_matrix

__all__ = [
    "SQ2",
    "building",
    "corner_query",
    "grid_csr",
    "largest_component",
    "random_clutter",
    "random_noise",
    "random_queries",
]

SQ2 = math.sqrt(2.0)


def random_noise(shape, density, seed):
    """Cells blocked independently with probability ``density``."""
    return np.random.default_rng(seed).random(shape) < density


def random_clutter(size, density=0.25, seed=0):
    """A ``size x size`` map of random rectangles (2..40 cells a side) and discs
    (radius 2..15) placed until ``density`` of the cells are blocked.
    """
    rng = np.random.default_rng(seed)
    occ = np.zeros((size, size), bool)
    target = density * size * size
    yy, xx = np.ogrid[-15:16, -15:16]
    discs = {r: (yy * yy + xx * xx <= r * r) for r in range(2, 16)}
    blocked = 0
    while blocked < target:
        batch = max(20, min(2000, int(target - blocked) // 300))
        kinds = rng.random(batch) < 0.6
        rows = rng.integers(0, size, batch)
        cols = rng.integers(0, size, batch)
        hs = rng.integers(2, 41, batch)
        ws = rng.integers(2, 41, batch)
        rads = rng.integers(2, 16, batch)
        for k, r, c, h, w, rad in zip(kinds, rows, cols, hs, ws, rads, strict=False):
            if k:
                occ[r:r + h, c:c + w] = True
            else:
                d = discs[int(rad)][15 - rad:16 + rad, 15 - rad:16 + rad]
                r0, c0 = r - rad, c - rad
                rs, cs = max(r0, 0), max(c0, 0)
                re_, ce = min(r0 + d.shape[0], size), min(c0 + d.shape[1], size)
                if rs < re_ and cs < ce:
                    occ[rs:re_, cs:ce] |= d[rs - r0:re_ - r0, cs - c0:ce - c0]
        blocked = int(occ.sum())
    return occ


def building(size, seed=0, *, wall=2, door=4, corridor=8):
    """A ``size x size`` floor plan.

    The floor is cut into rooms of 30..110 cells a side by walls ``wall``
    cells thick; every fourth wall line (in each direction) is replaced by a
    corridor ``corridor`` cells wide between two walls.  Each wall segment
    between two crossings gets a door ``door`` cells wide with probability
    0.8 (segments along corridors always get one), and rooms get a few
    pillars and furniture blocks.
    """
    rng = np.random.default_rng(seed)
    occ = np.zeros((size, size), bool)

    def lines():
        out, x = [], int(rng.integers(30, 110))
        while x < size - 30:
            out.append(x)
            x += int(rng.integers(30, 110))
        return out

    ys, xs = lines(), lines()
    corr_y = set(ys[3::4])
    corr_x = set(xs[3::4])

    def bands(positions, corridors):
        """(start, stop, is_corridor_wall) wall bands across one axis."""
        out = []
        for p in positions:
            if p in corridors:
                out.append((p - corridor // 2 - wall, p - corridor // 2, True))
                out.append((p + corridor // 2, p + corridor // 2 + wall, True))
            else:
                out.append((p, p + wall, False))
        return out

    ybands, xbands = bands(ys, corr_y), bands(xs, corr_x)
    for a, b, _ in ybands:
        occ[a:b, :] = True
    for a, b, _ in xbands:
        occ[:, a:b] = True
    # corridors are open along their length
    for p in corr_y:
        occ[p - corridor // 2:p + corridor // 2, :] = False
    for p in corr_x:
        occ[:, p - corridor // 2:p + corridor // 2] = False
    # doors in every wall segment between two crossings
    ycuts = [0] + [b for _, b, _ in ybands] + [size]
    xcuts = [0] + [b for _, b, _ in xbands] + [size]
    for a, b, is_corr in ybands:  # horizontal walls: doors along x
        for x0, x1 in itertools.pairwise(xcuts):
            if x1 - x0 > door + 4 and (is_corr or rng.random() < 0.8):
                d = int(rng.integers(x0 + 2, x1 - door - 1))
                occ[a:b, d:d + door] = False
    for a, b, is_corr in xbands:  # vertical walls: doors along y
        for y0, y1 in itertools.pairwise(ycuts):
            if y1 - y0 > door + 4 and (is_corr or rng.random() < 0.8):
                d = int(rng.integers(y0 + 2, y1 - door - 1))
                occ[d:d + door, a:b] = False
    # furniture: small blocks inside the rooms (1.5 % of the floor)
    n = int(0.015 * size * size / 12)
    rr = rng.integers(0, size - 4, n)
    cc = rng.integers(0, size - 4, n)
    hh = rng.integers(1, 5, n)
    ww = rng.integers(1, 5, n)
    for r, c, h, w in zip(rr, cc, hh, ww, strict=False):
        occ[r:r + h, c:c + w] = True
    # the outer wall
    occ[:wall, :] = occ[-wall:, :] = True
    occ[:, :wall] = occ[:, -wall:] = True
    return occ


def largest_component(occ):
    """Boolean mask of the largest connected free region (4-connected = no corner cutting)."""
    labels, n = ndimage.label(~occ)
    if n == 0:
        return np.zeros_like(occ)
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    return labels == int(np.argmax(sizes))


def random_queries(occ, n, seed):
    """``n`` (start, goal) pairs of distinct free cells in the same (largest) component."""
    rng = np.random.default_rng(seed)
    cells = np.argwhere(largest_component(occ))
    out = []
    for _ in range(n):
        i, j = rng.choice(len(cells), 2, replace=False)
        out.append((tuple(int(x) for x in cells[i]), tuple(int(x) for x in cells[j])))
    return out


def corner_query(occ):
    """Free cells of the largest component nearest the top-left and bottom-right corners."""
    comp = largest_component(occ)
    cells = np.argwhere(comp)
    rows, cols = occ.shape
    a = cells[np.argmin(cells[:, 0] + cells[:, 1])]
    b = cells[np.argmin((rows - 1 - cells[:, 0]) + (cols - 1 - cells[:, 1]))]
    return tuple(int(x) for x in a), tuple(int(x) for x in b)


def grid_csr(occ):
    """Sparse graph of the grid under safenav's rules (8-connected, sqrt 2 diagonals,
    no corner cutting), for ``scipy.sparse.csgraph``; node ``r * cols + c``.
    """
    rows, cols = occ.shape
    free = ~occ
    idx = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    for dr, dc in [(0, 1), (1, 0), (1, 1), (1, -1)]:
        r0, r1 = 0, rows - dr
        c0, c1 = max(0, -dc), cols - max(0, dc)
        a = free[r0:r1, c0:c1]
        b = free[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
        ok = a & b
        if dr and dc:  # both orthogonal neighbours free
            ok &= free[r0 + dr:r1 + dr, c0:c1] & free[r0:r1, c0 + dc:c1 + dc]
        s = idx[r0:r1, c0:c1][ok]
        t = idx[r0 + dr:r1 + dr, c0 + dc:c1 + dc][ok]
        cost = SQ2 if dr and dc else 1.0
        src += [s, t]
        dst += [t, s]
        w += [np.full(len(s), cost)] * 2
    src, dst, w = np.concatenate(src), np.concatenate(dst), np.concatenate(w)
    return csr_matrix((w, (src, dst)), shape=(rows * cols, rows * cols))
