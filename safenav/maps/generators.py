"""Random maps with differently shaped obstacles, and random queries on them.

The paper tests its planner on a 50 x 50 indoor map "with different shaped
obstacles".  :func:`random_map` draws such maps: rectangles, discs, L-shapes
and diagonal walls or triangles, dropped at random until a target fraction of
the interior is occupied.  :func:`random_queries` draws start/goal pairs that
are connected and far apart.

Reproducibility
---------------
Every random number comes from a :class:`numpy.random.Generator` on the
PCG64 bit generator and every shape is rasterised with integer arithmetic
only (no floating-point geometry), so a seed gives the same map on any
machine and any numpy version that keeps PCG64's stream.

Examples
--------
>>> import safenav as sn
>>> g = sn.random_map((20, 30), density=0.15, seed=1)
>>> g.shape, g == sn.random_map((20, 30), density=0.15, seed=1)
((20, 30), True)
>>> s, t = sn.random_queries(g, 1, min_distance_cells=10, seed=1)[0]
>>> bool(g.free[s] and g.free[t]), sn.astar(g, s, t).found
(True, True)
"""

import numbers

import numpy as np
from scipy import ndimage

from .._shared.deprecation import deprecate_parameter
from .._shared.rng import as_rng
from ..errors import InvalidOptionError, InvalidQueryError
from .grid import Grid, check_size, require_grid

__all__ = ["SHAPES", "as_rng", "free_region", "random_map", "random_queries"]

#: Obstacle shapes :func:`random_map` can draw.
SHAPES = ("rect", "disc", "L", "diagonal")


# ------------------------------------------------------------------ shapes
def _stamp(kind, rng, size):
    """A boolean stamp of one obstacle; ``size`` bounds its extent in cells."""
    if kind == "rect":
        h, w = (int(v) for v in rng.integers(2, size + 1, size=2))
        return np.ones((h, w), dtype=bool)
    if kind == "disc":
        r = int(rng.integers(1, max(2, size // 2) + 1))
        i = np.arange(-r, r + 1)
        # r*r + r rounds the disc the way a midpoint circle does (integers only)
        return i[:, None] ** 2 + i[None, :] ** 2 <= r * r + r
    if kind == "L":
        a, b = (int(v) for v in rng.integers(3, size + 2, size=2))
        t = int(rng.integers(1, max(2, min(a, b) // 2) + 1))
        s = np.zeros((a, b), dtype=bool)
        s[:, :t] = True
        s[-t:, :] = True
        return np.rot90(s, int(rng.integers(4))).copy()
    if kind == "diagonal":
        n = int(rng.integers(3, size + 3))
        i = np.arange(n)
        if rng.integers(2):  # a wall of thickness t along the diagonal
            t = int(rng.integers(1, 3))
            d = i[None, :] - i[:, None]
            s = (d >= 0) & (d < t)
        else:  # a right triangle
            s = i[None, :] <= i[:, None]
        return np.fliplr(s).copy() if rng.integers(2) else s
    raise InvalidOptionError(f"unknown shape {kind!r}; choose from {SHAPES}")


def _check_shape(shape):
    try:
        rows, cols = shape
    except (TypeError, ValueError):
        raise TypeError(f"shape must be (rows, cols), got {shape!r}") from None
    for v in (rows, cols):
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Integral):
            raise TypeError(f"shape must hold integers, got {shape!r}")
    rows, cols = int(rows), int(cols)
    if rows < 3 or cols < 3:
        raise InvalidOptionError(f"shape must be at least 3 x 3, got {rows} x {cols}")
    check_size((rows, cols), what="random map")
    return rows, cols


@deprecate_parameter("max_size", "max_size_cells")
def random_map(shape=(50, 50), *, density=0.2, seed=None, rng=None, shapes=SHAPES,
               border=True, max_size_cells=None, resolution=1.0):
    """A random occupancy grid with differently shaped obstacles.

    Obstacles are drawn one at a time: a shape chosen uniformly from
    ``shapes``, a random size and orientation, and a random position (it may
    stick out of the map and is clipped).  Drawing stops as soon as at least
    ``density`` of the interior cells (the cells inside the border) are
    occupied, so the density overshoots by at most one obstacle.

    Parameters
    ----------
    shape : (int, int)
        Rows and columns, each at least 3.
    density : float
        Target fraction of occupied interior cells, in ``[0, 0.9]``.
    seed : int or SeedSequence, optional
    rng : numpy.random.Generator, optional
        Give at most one of ``seed`` and ``rng``.
    shapes : sequence of str
        A non-empty subset of ``("rect", "disc", "L", "diagonal")``.
        ``"diagonal"`` draws a one- or two-cell-thick diagonal wall or a
        right triangle.
    border : bool
        Surround the map with a one-cell wall (the paper's "fixed boundary").
    max_size_cells : int, optional
        Largest extent of one obstacle in cells; default ``max(3, min(shape) // 6)``.
        (``max_size=`` is its deprecated old name, removed in 0.4.0.)
    resolution : float
        Metres per cell of the returned grid.

    Returns
    -------
    Grid
        Without start or goal.

    Raises
    ------
    InvalidOptionError
        For a bad shape, density, shape name, size or seed value.
    TypeError
        For an option of the wrong type.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.random_map((12, 12), density=0.25, seed=3)
    >>> g.shape, bool(g.occupied[0].all()), bool(g.occupied[1:-1, 1:-1].mean() >= 0.25)
    ((12, 12), True, True)
    """
    rows, cols = _check_shape(shape)
    if isinstance(density, (bool, np.bool_)) or not isinstance(density, numbers.Real):
        raise TypeError(f"density must be a number in [0, 0.9], got {density!r}")
    if not 0.0 <= float(density) <= 0.9:
        raise InvalidOptionError(f"density must be a number in [0, 0.9], got {density!r}")
    kinds = tuple(shapes) if not isinstance(shapes, str) else (shapes,)
    if not kinds:
        raise InvalidOptionError(f"shapes must name at least one of {SHAPES}")
    for k in kinds:
        if k not in SHAPES:
            raise InvalidOptionError(f"unknown shape {k!r}; choose from {SHAPES}")
    max_size = max_size_cells
    if max_size is None:
        max_size = max(3, min(rows, cols) // 6)
    if isinstance(max_size, (bool, np.bool_)) or not isinstance(max_size, numbers.Integral):
        raise TypeError(f"max_size_cells must be an int >= 2, got {max_size!r}")
    if max_size < 2:
        raise InvalidOptionError(f"max_size_cells must be an int >= 2, got {max_size!r}")
    max_size = int(max_size)
    gen = as_rng(seed, rng)

    occ = np.zeros((rows, cols), dtype=bool)
    b = 1 if border else 0
    if border:
        occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    inner = occ[b:rows - b, b:cols - b]  # a view
    n_inner = inner.size
    # integer target: ceil(density * n) without float surprises at the boundary
    target = int(np.ceil(float(density) * n_inner - 1e-9)) if n_inner else 0
    filled = 0
    ir, ic = inner.shape
    while filled < target:
        s = _stamp(kinds[int(gen.integers(len(kinds)))], gen, max_size)
        h, w = s.shape
        r0 = int(gen.integers(-(h // 2), ir - h // 2))
        c0 = int(gen.integers(-(w // 2), ic - w // 2))
        ra, rb = max(r0, 0), min(r0 + h, ir)
        ca, cb = max(c0, 0), min(c0 + w, ic)
        if ra >= rb or ca >= cb:
            continue
        inner[ra:rb, ca:cb] |= s[ra - r0:rb - r0, ca - c0:cb - c0]
        filled = int(inner.sum())
    return Grid(occ, resolution=resolution)


# ----------------------------------------------------------------- queries
def free_region(grid):
    """Labels of the free regions of ``grid`` under the planner's moves.

    With 8-connected moves and no corner cutting (safenav's default) a
    diagonal step needs both orthogonal neighbours free, so two cells are
    connected exactly when they are 4-connected: 4-connectivity labelling is
    exact, not merely conservative.  Virtual cells count as blocked.

    Returns
    -------
    labels : ndarray of int32
        ``0`` on blocked cells, ``1..n`` on free regions.
    n : int

    Examples
    --------
    >>> import safenav as sn
    >>> labels, n = free_region(sn.Grid.from_codes([[0, 1, 0], [0, 1, 0]]))
    >>> n, labels.tolist()
    (2, [[1, 0, 2], [1, 0, 2]])
    """
    require_grid(grid)
    labels, n = ndimage.label(grid.free)
    return labels.astype(np.int32), int(n)


@deprecate_parameter("min_distance", "min_distance_cells")
@deprecate_parameter("min_clearance", "min_clearance_cells")
def random_queries(grid, n, *, min_distance_cells=None, min_clearance_cells=0, seed=None, rng=None):
    """Random start/goal pairs in the largest connected free region.

    Each start is drawn uniformly from the region's cells that have at least
    one partner far enough away; its goal uniformly from those partners.

    Parameters
    ----------
    grid : Grid
    n : int
        Number of queries (>= 0).
    min_distance_cells : float, optional
        Least Euclidean distance in cells between start and goal centres;
        default ``min(grid.shape) / 2``.
    min_clearance_cells : int
        Least Chebyshev distance (king moves) from each endpoint to the
        nearest real obstacle; ``k + 1`` keeps the endpoints off the virtual
        cells of ``k`` rings.  Default 0 (any free cell).
        (``min_distance=`` and ``min_clearance=`` are the deprecated old
        names, removed in 0.4.0.)
    seed, rng
        As for :func:`random_map`.

    Returns
    -------
    list of ((int, int), (int, int))
        ``(start, goal)`` pairs of ``(row, col)`` Python ints; the same pair
        may repeat.

    Raises
    ------
    InvalidQueryError
        When the grid has no free region or no two cells of its largest
        region are ``min_distance_cells`` apart with the clearance asked.
    InvalidOptionError
        A negative ``n``, distance or clearance, or an infinite distance.
    TypeError
        ``grid`` is not a :class:`Grid`, or an option of the wrong type.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0]])
    >>> sn.random_queries(g, 2, min_distance_cells=4, seed=0)
    [((0, 4), (0, 0)), ((0, 4), (0, 0))]
    >>> sn.random_queries(g, 1, min_distance_cells=5, seed=0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidQueryError: no two cells of the largest free region (5 cells) are at least 5 cells apart...
    """
    require_grid(grid)
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, numbers.Integral):
        raise TypeError(f"n must be a non-negative int, got {n!r}")
    if n < 0:
        raise InvalidOptionError(f"n must be a non-negative int, got {n!r}")
    min_distance, min_clearance = min_distance_cells, min_clearance_cells
    if min_distance is None:
        min_distance = min(grid.shape) / 2
    if isinstance(min_distance, (bool, np.bool_)) or not isinstance(min_distance, numbers.Real):
        raise TypeError(f"min_distance_cells must be a number, got {min_distance!r}")
    if not np.isfinite(min_distance) or min_distance < 0:
        raise InvalidOptionError(f"min_distance_cells must be a finite number >= 0, got {min_distance!r}")
    if isinstance(min_clearance, (bool, np.bool_)) or not isinstance(min_clearance, numbers.Integral):
        raise TypeError(f"min_clearance_cells must be an int >= 0, got {min_clearance!r}")
    if min_clearance < 0:
        raise InvalidOptionError(f"min_clearance_cells must be an int >= 0, got {min_clearance!r}")
    gen = as_rng(seed, rng)
    labels, count = free_region(grid)
    if count == 0:
        raise InvalidQueryError("the grid has no free cell to place a query on")
    sizes = np.bincount(labels.ravel())[1:]
    region = labels == (int(np.argmax(sizes)) + 1)  # ties: the lowest label
    ok = region
    if min_clearance > 0 and grid.occupied.any():
        cheb = ndimage.distance_transform_cdt(~grid.occupied, metric="chessboard")
        ok = region & (cheb >= min_clearance)
    cells = np.argwhere(ok).astype(np.int64)  # row-major, deterministic
    need = float(min_distance) ** 2
    has = np.zeros(len(cells), dtype=bool)
    if len(cells):
        # The farthest cell from any point lies at an end of some row of the
        # set (in a row, (c - pc)**2 peaks at the extreme columns), so these
        # few candidates decide exactly who has a partner far enough away.
        rows = cells[:, 0]
        first = np.r_[True, rows[1:] != rows[:-1]]
        last = np.r_[rows[1:] != rows[:-1], True]
        ends = cells[first | last]
        d2 = ((cells[:, None, :] - ends[None, :, :]) ** 2).sum(axis=2)  # integers: exact
        has = (d2 >= need).any(axis=1)
    if not has.any():
        raise InvalidQueryError(
            f"no two cells of the largest free region ({int(region.sum())} cells) are at least "
            f"{min_distance:g} cells apart" + (f" with clearance >= {min_clearance}" if min_clearance else "")
            + "; lower min_distance_cells or min_clearance_cells, or use a sparser map")
    starts = np.flatnonzero(has)
    out = []
    for _ in range(n):
        i = int(starts[gen.integers(len(starts))])
        partners = np.flatnonzero(((cells - cells[i]) ** 2).sum(axis=1) >= need)
        j = int(partners[gen.integers(len(partners))])
        out.append(((int(cells[i, 0]), int(cells[i, 1])), (int(cells[j, 0]), int(cells[j, 1]))))
    return out
