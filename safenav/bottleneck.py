"""The largest inflation that still leaves a path: one widest-path search.

The paper notes that thicker virtual obstacles "close the path" between
nearby obstacles (its Fig. 8).  For a query, the largest number of rings ``k``
that still leaves a path is the *bottleneck* (maximin) value of the
obstacle-distance field: the best path maximises the smallest distance of
any cell on it, and ``k`` rings block exactly the cells at distance ``<= k``.
One Dijkstra-like search with a max-heap finds that value for all ``k`` at
once, instead of one A* per ``k``.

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
>>> max_safe_inflation(g, (1, 0), (2, 5))
0
>>> max_safe_radius(g, (1, 0), (2, 5))
1.0
"""

import math

import numpy as np
from heapq import heappop, heappush
from numba import njit

from .errors import InvalidGridError
from .grid import require_grid
from .inflation import _check_metric, obstacle_distance

__all__ = ["bottleneck_value", "max_safe_inflation", "max_safe_radius"]


@njit(cache=True, nogil=True)
def _widest(dist, cols_p, start, goal, corner_cutting):
    """Maximin value from ``start`` to ``goal`` on the padded flat ``dist`` (border 0)."""
    n = dist.shape[0]
    best = np.full(n, -1.0)
    done = np.zeros(n, np.bool_)
    dr = np.array([-1, 0, 1, 0, -1, 1, 1, -1])
    dc = np.array([0, 1, 0, -1, 1, 1, -1, -1])
    best[start] = dist[start]
    heap = [(-dist[start], start)]
    while len(heap) > 0:
        item = heappop(heap)
        u = item[1]
        if done[u]:
            continue
        done[u] = True
        bu = best[u]
        if u == goal or bu <= 0.0:
            break
        for d in range(8):
            v = u + dr[d] * cols_p + dc[d]
            if done[v]:
                continue
            b = min(bu, dist[v])
            if d >= 4 and not corner_cutting:
                a1 = u + dr[d] * cols_p
                a2 = u + dc[d]
                b = min(b, min(dist[a1], dist[a2]))
            if b > best[v]:
                best[v] = b
                heappush(heap, (-b, v))
    return max(best[goal], 0.0)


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
    """
    require_grid(grid)
    _check_metric(metric)
    start = grid.cell(start, "start")
    goal = grid.cell(goal, "goal")
    if start is None or goal is None:
        raise InvalidGridError("give both a start and a goal")
    if distance is None:
        distance = obstacle_distance(grid, metric=metric)
    elif np.shape(distance) != grid.shape:
        raise InvalidGridError(f"distance has shape {np.shape(distance)}, the grid has {grid.shape}")
    if not grid.occupied.any():
        return math.inf  # everything is free: no inflation ever blocks
    rows, cols = grid.shape
    dp = np.zeros((rows + 2, cols + 2))
    dp[1:-1, 1:-1] = distance
    cols_p = cols + 2
    s = (start[0] + 1) * cols_p + start[1] + 1
    t = (goal[0] + 1) * cols_p + goal[1] + 1
    return float(_widest(dp.ravel(), cols_p, s, t, bool(corner_cutting)))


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
    int or float
        ``k >= 0`` when ``sn.astar(sn.inflate(grid, layers=k), start, goal)``
        finds a path and ``k + 1`` rings do not; ``-1`` when there is no path
        even without rings; ``math.inf`` on a grid without obstacles.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0, 0, 0],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 0, 0, 0, 0]])
    >>> max_safe_inflation(g, (1, 0), (1, 6))   # every way round passes next to the obstacle
    0
    >>> max_safe_inflation(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 2))
    -1
    """
    w = bottleneck_value(grid, start, goal, metric=metric, corner_cutting=corner_cutting,
                         distance=distance)
    if math.isinf(w):
        return math.inf
    # path at k  <=>  every cell has distance > k  <=>  k < w
    return int(math.ceil(w - 1e-9)) - 1


def max_safe_radius(grid, start, goal, *, corner_cutting=False, distance=None):
    """The critical Euclidean inflation radius of a query, in metres.

    ``sn.inflate(grid, radius=r)`` blocks the cells whose centre is within
    ``r`` of an obstacle centre, so a path exists for every radius below the
    returned value and for none at or above it.

    Returns
    -------
    float
        Metres (cells times ``grid.resolution``); ``0.0`` when there is no path
        even without inflation, ``inf`` on a grid without obstacles.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0, 0, 1]], resolution=0.5)
    >>> max_safe_radius(g, (0, 1), (0, 3))
    0.5
    """
    w = bottleneck_value(grid, start, goal, metric="euclidean", corner_cutting=corner_cutting,
                         distance=distance)
    return w * grid.resolution
