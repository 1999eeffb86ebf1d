"""The largest inflation that still leaves a path: one widest-path search.

The paper notes that thicker virtual obstacles "close the path" between
nearby obstacles (its Fig. 8).  For a query, the largest number of rings ``k``
that still leaves a path is the *bottleneck* (maximin) value of the
obstacle-distance field: the best path maximises the smallest distance of
any cell on it, and ``k`` rings block exactly the cells at distance ``<= k``.
One Dijkstra-like search with a max-heap finds that value for all ``k`` at
once, instead of one A* per ``k`` (:func:`bottleneck_value`); many queries on
one map are answered together by one pass over the cells, widest first, that
joins them into components (:func:`bottleneck_values`: the same values).

The moves are the planner's: 8-connected, and without corner cutting a
diagonal step also needs both orthogonal neighbours to pass the threshold (so
their distances enter the step's bottleneck).  Every cell of the path
counts, start and goal included: a query whose start lies inside the rings
has no path, as :class:`safenav.Planner` with ``on_virtual="raise"`` says.

Examples
--------
A corridor two cells wide between walls: one ring closes it.

>>> import safenav as sn
>>> g = sn.Grid.from_codes([[1, 1, 1, 1, 1, 1],
...                         [0, 0, 0, 0, 0, 0],
...                         [0, 0, 0, 0, 0, 0],
...                         [1, 1, 1, 1, 1, 1]])
>>> lim = max_safe_inflation(g, (1, 0), (2, 5))
>>> lim.layers, lim.closes_at
(0, 1)
>>> max_safe_radius(g, (1, 0), (2, 5)).radius_cells
1.0
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import InvalidOptionError, InvalidQueryError
from ..maps.grid import require_grid
from ..maps.inflation import (  # check_metric once the formats branch lands
    check_metric,
    obstacle_distance,
)
from ._moves import DC, DR

__all__ = [
    "InflationLimit",
    "RadiusLimit",
    "bottleneck_value",
    "bottleneck_values",
    "max_safe_inflation",
    "max_safe_radius",
]


@dataclass(frozen=True)
class InflationLimit:
    """How many rings a query survives (:func:`max_safe_inflation`).

    Attributes
    ----------
    layers : int or float or None
        The largest ``k`` whose rings still leave a path; ``None`` when even
        ``k = 0`` (the bare map) has none; ``math.inf`` on a map without
        obstacles.
    closes_at : int or None
        The smallest ``k`` whose rings leave no path (``layers + 1``, or
        ``0``); ``None`` when no number of rings ever closes the query.
    message : str
        One sentence saying the above.

    Examples
    --------
    >>> import safenav as sn
    >>> corridor = sn.Grid.from_codes([[1, 1, 1, 1, 1], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0],
    ...                                [0, 0, 0, 0, 0], [1, 1, 1, 1, 1]])
    >>> lim = sn.max_safe_inflation(corridor, (2, 0), (2, 4))
    >>> lim.layers, lim.closes_at
    (1, 2)
    """

    layers: object
    closes_at: object
    message: str


@dataclass(frozen=True)
class RadiusLimit:
    """The critical Euclidean inflation radius of a query (:func:`max_safe_radius`).

    A path exists for every inflation radius *below* the limit and for none
    at or above it.

    Attributes
    ----------
    radius_m : float or None
        The limit in metres; ``None`` when there is no path even without
        inflation; ``math.inf`` on a map without obstacles.
    radius_cells : float or None
        The same in cells.
    message : str
        One sentence saying the above.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0, 0, 1]], resolution=0.5)
    >>> lim = sn.max_safe_radius(g, (0, 1), (0, 3))
    >>> lim.radius_m, lim.radius_cells
    (0.5, 1.0)
    """

    radius_m: object
    radius_cells: object
    message: str


def bottleneck_value(grid, start, goal, *, metric="chebyshev", corner_cutting=False, distance=None):
    """The largest ``t`` such that some path has every cell at distance >= ``t``.

    Parameters
    ----------
    grid : Grid
        Real obstacles count; virtual cells are ignored (inflation is
        recomputed from the real obstacles).
    start, goal : (int, int)
    metric : {"chebyshev", "euclidean"}
        Metric of the obstacle distance (as in :func:`safenav.obstacle_distance`).
    corner_cutting : bool
        As for :class:`safenav.Planner`.
    distance : ndarray, optional
        A precomputed :func:`safenav.obstacle_distance` in ``metric``.

    Returns
    -------
    float
        In cells; ``0.0`` when start and goal are not connected through free
        cells (or one is on an obstacle), ``inf`` when the grid has no
        obstacle.

    Notes
    -----
    One query of :func:`bottleneck_values` (one implementation: the
    widest-first union-find pass).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0, 0, 0],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 0, 0, 0, 0]])
    >>> bottleneck_value(g, (1, 0), (1, 6))
    1.0
    """
    require_grid(grid)
    check_metric(metric)
    start = grid.cell(start, "start")
    goal = grid.cell(goal, "goal")
    if start is None or goal is None:
        raise InvalidQueryError("give both a start and a goal")
    return float(_values(grid, [(start, goal)], metric, corner_cutting, distance)[0])


def max_safe_inflation(grid, start, goal, *, metric="chebyshev", corner_cutting=False, distance=None):
    """The largest number of rings ``k`` for which a path still exists.

    ``k`` rings block every free cell at distance ``<= k`` (in ``metric``)
    from a real obstacle, exactly as ``sn.inflate(grid, layers=k, metric=metric)``.

    Parameters
    ----------
    grid, start, goal, metric, corner_cutting, distance
        As for :func:`bottleneck_value`.

    Returns
    -------
    InflationLimit
        ``.layers`` (largest ``k`` with a path, ``None`` when the bare map
        has none), ``.closes_at`` (smallest ``k`` without, ``None`` when
        never) and ``.message``.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0, 0, 0],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 0, 0, 0, 0]])
    >>> lim = max_safe_inflation(g, (1, 0), (1, 6))   # every way round passes next to the obstacle
    >>> lim.layers, lim.closes_at
    (0, 1)
    >>> lim.message
    'a path exists with up to 0 rings; 1 ring closes it'
    >>> max_safe_inflation(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 2)).layers is None
    True
    """
    w = bottleneck_value(grid, start, goal, metric=metric, corner_cutting=corner_cutting,
                         distance=distance)
    if math.isinf(w):
        return InflationLimit(math.inf, None, "the map has no obstacle: no number of rings closes the path")
    # path at k  <=>  every cell has distance > k  <=>  k < w
    k = math.ceil(w - 1e-9) - 1
    if k < 0:
        return InflationLimit(None, 0, "no path exists even without rings")
    c = k + 1
    return InflationLimit(k, c, f"a path exists with up to {k} ring{'s' if k != 1 else ''}; "
                                f"{c} ring{'s' if c != 1 else ''} close{'s' if c == 1 else ''} it")


def max_safe_radius(grid, start, goal, *, corner_cutting=False, distance=None):
    """The critical Euclidean inflation radius of a query.

    ``sn.inflate(grid, radius_m=r, metric="euclidean")`` blocks the cells
    whose centre is within ``r`` of an obstacle centre, so a path exists for
    every radius below the returned value and for none at or above it.

    Returns
    -------
    RadiusLimit
        ``.radius_m`` and ``.radius_cells`` (``None`` when there is no path
        even without inflation, ``inf`` on a grid without obstacles) and
        ``.message``.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0, 0, 1]], resolution=0.5)
    >>> lim = max_safe_radius(g, (0, 1), (0, 3))
    >>> lim.radius_m, lim.radius_cells
    (0.5, 1.0)
    """
    w = bottleneck_value(grid, start, goal, metric="euclidean", corner_cutting=corner_cutting,
                         distance=distance)
    if math.isinf(w):
        return RadiusLimit(math.inf, math.inf, "the map has no obstacle: no radius closes the path")
    if w <= 0:
        return RadiusLimit(None, None, "no path exists even without inflation")
    m = w * grid.resolution
    return RadiusLimit(m, w, f"a path exists for every inflation radius below {m:g} m ({w:g} cells)")


@njit(cache=True, nogil=True)
def _root(parent, x):
    """Representative of ``x``'s component (path halving)."""
    while parent[x] != x:
        parent[x] = parent[parent[x]]
        x = parent[x]
    return x


@njit(cache=True, nogil=True)
def _widest_many(dist, starts, goals, corner_cutting):
    """Maximin value of every query ``(starts[i], goals[i])`` (flat indices) on ``dist``.

    The cells are added widest first and joined to their added neighbours (union-find);
    a query's value is the distance of the cell whose addition connects its two ends.
    Without corner cutting only the four straight moves join cells: a diagonal step is
    legal only when both orthogonal neighbours pass the threshold too, and then the
    straight moves through them already connect its ends at the same value.
    """
    rows, cols = dist.shape
    flat = dist.ravel()
    n = rows * cols
    nq = starts.shape[0]
    out = np.zeros(nq)
    order = np.argsort(-flat)
    parent = np.full(n, -1, np.int64)  # -1: not added yet
    dr, dc = DR, DC
    moves = 8 if corner_cutting else 4
    left = 0
    for q in range(nq):
        if starts[q] == goals[q]:
            out[q] = max(flat[starts[q]], 0.0)
        elif flat[starts[q]] > 0.0 and flat[goals[q]] > 0.0:
            left += 1
    for i in range(n):
        u = order[i]
        du = flat[u]
        if left == 0 or du <= 0.0:
            break
        parent[u] = u
        r = u // cols
        c = u - r * cols
        joined = False
        for d in range(moves):
            rr = r + dr[d]
            cc = c + dc[d]
            if rr < 0 or rr >= rows or cc < 0 or cc >= cols:
                continue
            v = rr * cols + cc
            if parent[v] < 0:
                continue
            a = _root(parent, u)
            b = _root(parent, v)
            if a != b:
                parent[b] = a
                joined = True
        if joined:
            for q in range(nq):
                s = starts[q]
                t = goals[q]
                if out[q] == 0.0 and s != t and parent[s] >= 0 and parent[t] >= 0:
                    if _root(parent, s) == _root(parent, t):
                        out[q] = du
                        left -= 1
    return out


def bottleneck_values(grid, pairs, *, metric="chebyshev", corner_cutting=False, distance=None):
    """:func:`bottleneck_value` of many ``(start, goal)`` pairs on one map, in one pass.

    The same values, pair by pair, as calling :func:`bottleneck_value` for
    each; cheaper when there are several pairs (the random-map study asks
    five per map), because one pass over the cells, widest first, answers
    them all.

    Parameters
    ----------
    grid : Grid
    pairs : sequence of ((int, int), (int, int))
        ``(start, goal)`` cells.
    metric, corner_cutting, distance
        As for :func:`bottleneck_value`.

    Returns
    -------
    ndarray of float
        One value per pair, in cells.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0, 0, 0],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 0, 0, 0, 0]])
    >>> bottleneck_values(g, [((1, 0), (1, 6)), ((0, 0), (2, 2)), ((1, 1), (1, 1))]).tolist()
    [1.0, 1.0, 2.0]
    """
    require_grid(grid)
    check_metric(metric)
    cells = []
    for i, pair in enumerate(pairs):
        try:
            start, goal = pair
        except (TypeError, ValueError):
            raise InvalidQueryError(f"pairs[{i}] must be a (start, goal) pair, got {pair!r}") from None
        start = grid.cell(start, f"pairs[{i}] start")
        goal = grid.cell(goal, f"pairs[{i}] goal")
        if start is None or goal is None:
            raise InvalidQueryError(f"pairs[{i}]: give both a start and a goal")
        cells.append((start, goal))
    return _values(grid, cells, metric, corner_cutting, distance)


def _values(grid, cells, metric, corner_cutting, distance):
    """The widest-first union-find pass over validated ``(start, goal)`` cells."""
    if distance is None:
        distance = obstacle_distance(grid, metric=metric)
    elif np.shape(distance) != grid.shape:
        raise InvalidOptionError(f"distance has shape {np.shape(distance)}, the grid has {grid.shape}")
    if not grid.occupied.any():
        return np.full(len(cells), math.inf)
    cols = grid.shape[1]
    flat = np.array([[s[0] * cols + s[1], t[0] * cols + t[1]] for s, t in cells], np.int64).reshape(-1, 2)
    d = np.ascontiguousarray(distance, dtype=np.float64)
    return _widest_many(d, flat[:, 0].copy(), flat[:, 1].copy(), bool(corner_cutting))
