"""The planners compared by the study: baselines and safety methods, each a :class:`Setting`.

Baselines
    ``classical`` -- the paper's A* on the bare grid (8 moves, no corner cutting);
    ``widest_shortest`` -- among all shortest paths of the bare grid, one whose least
    centre clearance (distance from a path cell's centre to the nearest obstacle
    cell's centre) is largest (:func:`widest_shortest_path`, exact);
    ``cspace`` -- A* on the robot's configuration space grown by a margin (per robot).
Safety methods
    ``rings`` / ``rings_cc`` -- the paper's k Chebyshev rings, safe corner rule / the
    paper's literal corner cutting; ``disc`` -- Euclidean discs (centre distance);
    ``nav2`` -- Nav2's inflation cost (lethal inside the inscribed radius = robot
    radius, ``floor(252 * exp(-csf * (d - r)))`` outside, :func:`safenav.soft_costmap`);
    ``inverse`` -- weight ``1 + alpha / d``; ``voronoi`` -- the Voronoi field of
    Dolgov, Thrun, Montemerlo and Diebel (2010), :func:`voronoi_field`.

Every blocking setting is built with :func:`safenav.inflate`; a disc that blocks
the same cells as a ring count (or an earlier disc) on every map is merged into
it (:func:`settings` says which; the test is exact, see :func:`_stencil`).

Examples
--------
>>> from safenav.study.config import StudyConfig
>>> names = [s.name for s in settings(StudyConfig(disc_radii_cells=(1.5, 2.0)))[0]]
>>> "disc_1.5" in names, "disc_2" in names   # a disc of 1.5 cells blocks what one ring blocks
(False, True)
"""

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from ..errors import InvalidOptionError
from ._checks import check_number

__all__ = ["METHODS", "Setting", "equivalences", "planning_inputs", "settings", "voronoi_field",
           "widest_shortest_path"]

#: The planners of the study (``Setting.method``): the baselines, then the safety methods.
METHODS = ("classical", "widest_shortest", "cspace", "rings", "rings_cc", "disc", "nav2", "inverse", "voronoi")
_TOL = 1e-9


def _field(values, grid, name):
    """A per-cell array of numbers of the grid's shape (TypeError / InvalidOptionError otherwise)."""
    a = np.asarray(values)
    if a.dtype.kind not in "biuf":
        raise TypeError(f"{name} must be an array of numbers, one per cell, got {type(values).__name__} "
                        f"of dtype {a.dtype}")
    if a.shape != grid.shape:
        raise InvalidOptionError(f"{name} has shape {a.shape}, the grid has {grid.shape}")
    return a


class Setting(NamedTuple):
    """One planner of the study: ``name``, ``method``, parameters, robot (NaN: any), move rule."""

    name: str
    method: str
    param: float
    param2: float
    robot_cells: float
    corner_cutting: bool


def _g(x):
    return f"{float(x):g}"


def _cspace_grid(grid, robot_cells, margin_cells):
    """The configuration space of a disc robot, from :func:`safenav.inflate` (one implementation)."""
    from ..maps.inflation import inflate

    return inflate(grid, robot_radius_cells=robot_cells, margin_cells=margin_cells)


def _has_cspace():
    import inspect

    from ..maps.inflation import inflate

    return "robot_radius_cells" in inspect.signature(inflate).parameters


def _blocking_grid(grid, s):
    """The grid a blocking setting plans on (virtual cells = its blocked zone)."""
    from ..maps.inflation import inflate

    if s.method in ("classical", "widest_shortest", "inverse", "voronoi"):
        return grid
    if s.method in ("rings", "rings_cc"):
        return inflate(grid, layers=int(s.param))
    if s.method == "disc":
        return inflate(grid, radius_m=s.param * grid.resolution)
    if s.method == "nav2":  # Nav2's lethal zone: centre distance <= inscribed radius
        return inflate(grid, radius_m=s.robot_cells * grid.resolution)
    if s.method == "cspace":
        return _cspace_grid(grid, s.robot_cells, s.param)
    raise ValueError(f"unknown method {s.method!r}")  # pragma: no cover


def _stencil(s, reach):
    """Blocked cells around one obstacle cell in an empty square: equal stencils block equal cells on
    every map (a zone is the union of one stencil per obstacle cell, for centre distances and for
    distances to obstacle squares alike).
    """
    from ..maps.grid import Grid

    n = 2 * reach + 3
    occ = np.zeros((n, n), bool)
    occ[n // 2, n // 2] = True
    return _blocking_grid(Grid(occ), s).virtual.tobytes()


def settings(config):
    """Every setting of ``config`` in row order, and the merged ones: ``(list of Setting, {merged: kept})``.

    C-space settings are included only when :func:`safenav.inflate` takes
    ``robot_radius_cells=`` (the configuration-space inflation).
    """
    out = [Setting("classical", "classical", 0.0, math.nan, math.nan, False),
           Setting("widest_shortest", "widest_shortest", 0.0, math.nan, math.nan, False)]
    if _has_cspace():
        out += [Setting(f"cspace_r{_g(r)}_m{_g(m)}", "cspace", m, math.nan, r, False)
                for r in config.robot_radii_cells for m in config.cspace_margins_cells]
    out += [Setting(f"rings_{k}", "rings", float(k), math.nan, math.nan, False) for k in config.rings_layers]
    out += [Setting(f"rings_cc_{k}", "rings_cc", float(k), math.nan, math.nan, True)
            for k in config.rings_cc_layers]
    reach = math.ceil(max((*config.disc_radii_cells, *config.rings_layers), default=1)) + 1
    seen = {_stencil(s, reach): s.name for s in out if s.method == "rings"}
    merged = {}
    for r in config.disc_radii_cells:
        s = Setting(f"disc_{_g(r)}", "disc", r, math.nan, math.nan, False)
        st = _stencil(s, reach)
        if st in seen:
            merged[s.name] = seen[st]
            continue
        seen[st] = s.name
        out.append(s)
    out += [Setting(f"nav2_r{_g(r)}_c{_g(c)}", "nav2", c, math.nan, r, False)
            for r in config.robot_radii_cells for c in config.nav2_scaling]
    out += [Setting(f"inverse_{_g(a)}", "inverse", a, math.nan, math.nan, False) for a in config.inverse_alpha]
    out += [Setting(f"voronoi_a{_g(a)}_d{_g(d)}", "voronoi", a, d, math.nan, False)
            for a in config.voronoi_alpha for d in config.voronoi_dmax_cells]
    return out, merged


def equivalences(config):
    """``{setting: [earlier settings blocking identical cells]}`` among the purely blocking settings
    with the same move rule (for example the C-space of a robot of radius 1 cell and one ring).
    """
    sets = [s for s in settings(config)[0] if s.method in ("cspace", "rings", "rings_cc", "disc")]
    reach = math.ceil(max([s.param + (0 if math.isnan(s.robot_cells) else s.robot_cells)
                                for s in sets], default=1)) + 1
    seen, out = {}, {}
    for s in sets:
        st = (_stencil(s, reach), s.corner_cutting)
        if st in seen:
            out[s.name] = list(seen[st])
        seen.setdefault(st, []).append(s.name)
    return out


def voronoi_field(grid, *, alpha, dmax_cells, distance=None):
    """The Voronoi field rho_V of Dolgov et al. (2010) on the free cells of ``grid``, in [0, 1].

    ``rho_V = alpha / (alpha + d_O) * d_V / (d_O + d_V) * ((d_O - dmax) / dmax) ** 2`` for
    ``d_O < dmax``, else 0, with ``d_O`` the Euclidean centre distance to the nearest
    obstacle cell and ``d_V`` the distance to the nearest cell of the generalised
    Voronoi diagram.  The diagram is computed by a brushfire (an exact Euclidean
    distance transform that labels each free cell with its nearest obstacle
    *component*, 8-connected): its cells are the free cells with a 4-neighbour of
    another label.  Obstacle cells get 1.

    Parameters
    ----------
    grid : Grid
    alpha, dmax_cells : float
        Fall-off rate and the distance beyond which the field is 0 (cells).
    distance : ndarray, optional
        A precomputed Euclidean :func:`safenav.obstacle_distance` of ``grid``.

    Returns
    -------
    ndarray of float64

    Examples
    --------
    The field is 0 on the Voronoi cells between two walls (here columns 3 and 4, where the nearest
    wall changes) and largest next to a wall:

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0, 0, 0, 0, 1]] * 3)
    >>> [round(float(v), 3) for v in voronoi_field(g, alpha=1.0, dmax_cells=4.0)[1]]
    [1.0, 0.188, 0.028, 0.0, 0.0, 0.141, 1.0]
    >>> voronoi_field(g, alpha=1.0, dmax_cells=0)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: dmax_cells must be a number > 0, got 0
    """
    from scipy import ndimage

    from ..maps.grid import require_grid

    require_grid(grid)
    check_number(alpha, "alpha", strict=True)
    check_number(dmax_cells, "dmax_cells", strict=True)
    if distance is not None:
        _field(distance, grid, "distance")
    occ = grid.occupied
    d_o = (np.asarray(distance, float) if distance is not None
           else ndimage.distance_transform_edt(~occ))
    labels, _ = ndimage.label(occ, structure=np.ones((3, 3), bool))
    if not occ.any():
        return np.zeros(occ.shape)
    _, (ir, ic) = ndimage.distance_transform_edt(~occ, return_indices=True)
    near = labels[ir, ic]
    edge = np.zeros(occ.shape, bool)
    for axis in (0, 1):
        diff = np.diff(near, axis=axis) != 0
        lo = [slice(None)] * 2
        hi = [slice(None)] * 2
        lo[axis], hi[axis] = slice(None, -1), slice(1, None)
        edge[tuple(lo)] |= diff
        edge[tuple(hi)] |= diff
    edge &= ~occ
    d_v = ndimage.distance_transform_edt(~edge) if edge.any() else np.full(occ.shape, np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        rho = (alpha / (alpha + d_o)) * np.where(np.isinf(d_v), 1.0, d_v / (d_o + d_v)) \
            * ((d_o - dmax_cells) / dmax_cells) ** 2
    rho = np.where(d_o < dmax_cells, rho, 0.0)
    rho[occ] = 1.0
    return np.nan_to_num(rho, nan=0.0)


def _weights(grid, s, config, d_euc):
    from ..maps.costmap import soft_costmap

    if s.method == "nav2":
        return soft_costmap(grid, inscribed_radius_cells=s.robot_cells, cost_scaling_factor=s.param,
                            alpha=config.nav2_alpha, distance=d_euc)
    if s.method == "inverse":
        with np.errstate(divide="ignore"):
            return np.where(grid.occupied, 1.0, 1.0 + s.param / np.maximum(d_euc, 1.0))
    if s.method == "voronoi":
        return 1.0 + config.voronoi_weight * voronoi_field(grid, alpha=s.param, dmax_cells=s.param2,
                                                           distance=d_euc)
    return None


def planning_inputs(grid, s, config, d_euc):
    """``(grid to plan on, weights or None)`` of setting ``s`` on ``grid``."""
    return _blocking_grid(grid, s), _weights(grid, s, config, d_euc)


# ------------------------------------------------------------- the widest of the shortest paths
def _graph(free):
    """Sparse 8-connected graph of the free cells, no diagonal past an obstacle corner."""
    from scipy import sparse

    rows, cols = free.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        r0, r1 = max(0, -dr), rows - max(0, dr)
        c0, c1 = max(0, -dc), cols - max(0, dc)
        a = free[r0:r1, c0:c1] & free[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
        if dr and dc:  # both orthogonal neighbours free
            a &= free[r0 + dr:r1 + dr, c0:c1] & free[r0:r1, c0 + dc:c1 + dc]
        u = idx[r0:r1, c0:c1][a]
        v = idx[r0 + dr:r1 + dr, c0 + dc:c1 + dc][a]
        cost = math.sqrt(2.0) if dr and dc else 1.0
        src += [u, v]
        dst += [v, u]
        w += [np.full(u.size, cost)] * 2
    n = rows * cols
    return sparse.csr_matrix((np.concatenate(w), (np.concatenate(src), np.concatenate(dst))), shape=(n, n))


@njit(cache=True, nogil=True)
def _widest_dp(indptr, indices, data, ds, order, onset, clr, s):
    """Predecessors of the max-bottleneck shortest paths from ``s`` (cells in order of ``ds``)."""
    best = np.full(ds.shape[0], -np.inf)
    pred = np.full(ds.shape[0], -1, np.int64)
    best[s] = clr[s]
    for q in range(order.shape[0]):
        v = order[q]
        if v == s:
            continue
        top = -np.inf
        for e in range(indptr[v], indptr[v + 1]):
            u = indices[e]
            if onset[u] and abs(ds[u] + data[e] - ds[v]) <= _TOL and best[u] > top:
                top = best[u]
                pred[v] = u
        best[v] = min(top, clr[v])
    return pred


def widest_shortest_path(grid, start, goal, *, clearance, graph=None):
    """Among the shortest paths from ``start`` to ``goal``, one with the largest least ``clearance``.

    Exact: both Dijkstra distance fields give the cells and moves that lie on
    some shortest path (``d_s(u) + w(u, v) + d_t(v) = L`` within 1e-9); a
    dynamic programme over them in order of ``d_s`` keeps, per cell, the
    largest bottleneck of ``clearance`` reachable along shortest moves (ties:
    the first neighbour in a fixed order), and the path is traced back from
    the goal.

    Parameters
    ----------
    grid : Grid
        Bare map (8 moves, no corner cutting; virtual cells ignored).
    start, goal : (int, int)
        Free cells of the map (:class:`~safenav.InvalidQueryError` otherwise).
    clearance : ndarray of float
        Per-cell clearance, e.g. the Euclidean :func:`safenav.obstacle_distance`.
    graph : scipy.sparse matrix, optional
        The map's move graph, reused across queries.

    Returns
    -------
    (ndarray of int, shape (n, 2), float, float) or None
        The path, its length and its least clearance; None when no path exists.

    Examples
    --------
    >>> import numpy as np, safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]])
    >>> d = sn.obstacle_distance(g)
    >>> path, length, worst = widest_shortest_path(g, (0, 0), (3, 3), clearance=d)
    >>> round(length, 3), round(float(worst), 3)
    (5.414, 1.0)
    >>> widest_shortest_path(g, (0, 0), (1, 1), clearance=d)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidQueryError: goal (1, 1) is on a real obstacle
    """
    from scipy.sparse.csgraph import dijkstra

    from ..maps.grid import require_grid

    require_grid(grid)
    start = grid.check_endpoint(start, "start")
    goal = grid.check_endpoint(goal, "goal")
    _field(clearance, grid, "clearance")
    n = grid.shape[0] * grid.shape[1]
    if graph is not None:
        if getattr(graph, "format", None) != "csr":
            raise TypeError(f"graph must be a scipy.sparse CSR matrix (the map's move graph), "
                            f"got {type(graph).__name__}")
        if graph.shape != (n, n):
            raise InvalidOptionError(f"graph has shape {graph.shape}, the grid's move graph is {(n, n)}")
    free = ~grid.occupied
    rows, cols = free.shape
    graph = _graph(free) if graph is None else graph
    s = start[0] * cols + start[1]
    t = goal[0] * cols + goal[1]
    dist = dijkstra(graph, indices=[s, t])
    ds, dt = dist[0], dist[1]
    total = ds[t]
    if not np.isfinite(total):
        return None
    on = np.flatnonzero(ds + dt <= total + _TOL)
    order = on[np.argsort(ds[on], kind="stable")]
    clr = np.ascontiguousarray(clearance, dtype=np.float64).reshape(-1)
    onset = np.zeros(rows * cols, np.bool_)
    onset[on] = True
    pred = _widest_dp(graph.indptr, graph.indices, graph.data, ds, order, onset, clr, s)
    path = [t]
    while path[-1] != s:
        path.append(int(pred[path[-1]]))
    cells = np.asarray(path[::-1], dtype=np.int64)
    worst = float(clr[cells].min())
    return np.stack([cells // cols, cells % cols], axis=1), float(total), worst
