"""Optimal grid search: :func:`astar`, :func:`shortest_path` and :class:`Planner`.

The search is the paper's A*: 8-connected moves, a straight step costing 1
and a diagonal step sqrt(2) (the paper's 10 and 14.14 in its own units), the
Euclidean distance to the goal as heuristic, and the path read back from the
goal by following each cell's predecessor.  Virtual cells (code 2) are
blocked like real obstacles.

Two rules the paper leaves open are fixed here, and documented because they
change paths:

* **Corner cutting.**  By default (``corner_cutting=False``) a diagonal step
  needs both orthogonally adjacent cells free: a robot that is not a point
  cannot squeeze between two obstacles that touch at a corner.  The paper's
  literal rule checks only the target cell (``corner_cutting=True``).
* **Ties.**  Among open cells of equal ``F = G + H`` the one with the larger
  ``G`` (nearer the goal) is expanded first; cells equal in both come off a
  last-in first-out tie stack, so a query always gives the same path.
  Unweighted searches compute ``F`` exactly (fixed-point integers), so cells
  whose ``F`` is mathematically equal are ties.

Three front doors, named for what they run:

* :func:`astar` always runs the paper's A* (``Plan.expanded`` counts the
  cells A* expands, the tie rule above picks among equally short paths).
* :func:`shortest_path` picks the fastest optimal method for the options
  (``method="auto"``): unweighted 8-connected searches without corner
  cutting run **jump point search** (:mod:`safenav._jps`), the same optimal
  length as A* with far fewer cells touched, but among equally short paths
  it may return another one, and ``Plan.expanded`` counts jump points.
* :class:`Planner` prepares a map once for many queries, with the same
  ``method`` choice.

``Plan.method`` always says which algorithm ran.

The kernels are compiled by numba on first use (cached on disk afterwards);
``import safenav`` imports neither them nor numba.  A :class:`Planner`
prepares a map once (legal-move masks, JPS bitsets, work arrays) and answers
many queries on it; :func:`astar` is the one-query shortcut.
"""

from dataclasses import dataclass, field

import numpy as np

from .errors import InvalidOptionError, InvalidQueryError, check_choice
from .grid import check_size, require_grid

__all__ = ["Plan", "Planner", "astar", "shortest_path", "HEURISTICS", "METHODS", "PAPER_COST_SCALE"]

#: Heuristics accepted by :class:`Planner`.
HEURISTICS = ("euclidean", "octile", "manhattan", "zero")
#: Search methods accepted by :class:`Planner`.
METHODS = ("auto", "astar", "jps")
#: The paper's cost of a straight step (its G and H are ten times the length).
PAPER_COST_SCALE = 10.0

_ON_VIRTUAL = ("raise", "escape")
_EMPTY_PATH = np.zeros((0, 2), dtype=np.int64)
_EMPTY_PATH.setflags(write=False)


@dataclass(frozen=True)
class Plan:
    """The result of one search.

    Attributes
    ----------
    found : bool
        Whether a path exists.
    path : ndarray of int, shape (n, 2)
        ``(row, col)`` cells from start to goal inclusive; ``(0, 2)`` when no
        path exists (never a fake one-cell path).
    length : float
        Geometric length in cells (straight 1, diagonal sqrt 2); ``inf`` when
        not found.
    length_m : float
        Length in metres (``length * resolution``).
    cost : float
        The paper's cost ``G(goal)``: ten times the sum of the steps, each
        multiplied by the weight of the cell it enters; ``inf`` when not found.
    expanded : int
        Cells taken off the open list and expanded (for JPS: jump points,
        each standing for a scan over many cells, so not comparable
        one-to-one with A*'s count).
    reason : str
        ``"found"``, ``"start_is_goal"`` or ``"no_path"``.
    message : str
        A sentence saying what happened, fit to show a user.
    method : str
        The algorithm that ran (``"astar"`` or ``"jps"``).  For JPS,
        ``expanded`` counts jump points, each standing for a scan over many
        cells: not comparable one-to-one with A*'s count.
    escaped : int
        Virtual cells the path crosses at its ends under
        ``on_virtual="escape"`` (0 otherwise).
    """

    found: bool
    path: np.ndarray = field(repr=False)
    length: float
    length_m: float
    cost: float
    expanded: int
    reason: str
    message: str = field(repr=False)
    start: tuple
    goal: tuple
    method: str = "astar"
    escaped: int = 0

    def __bool__(self):
        return self.found

    def __len__(self):
        return len(self.path)


def _check_weights(weights, shape):
    if weights is None:
        return None
    w = np.asarray(weights, dtype=np.float64)
    if w.shape != shape:
        raise InvalidOptionError(f"weights has shape {w.shape}, the grid has {shape}")
    bad = ~np.isfinite(w) | (w < 1.0)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise InvalidOptionError(
            f"weights must be finite and >= 1 (they multiply the step cost); cell ({r}, {c}) is {w[r, c]!r}"
        )
    return w


class Planner:
    """A prepared map that answers shortest-path queries.

    Parameters
    ----------
    grid : Grid
        The map; real and virtual obstacles are blocked.
    connectivity : {8, 4}
        Moves allowed: the eight king moves (default) or the four straight.
    corner_cutting : bool
        Allow a diagonal step past an obstacle corner (the paper's literal
        rule).  Default False: both orthogonal neighbours must be free.
    heuristic : {"euclidean", "octile", "manhattan", "zero"}
        ``"euclidean"`` is the paper's ``H``; ``"octile"`` is the exact
        obstacle-free distance on an 8-connected grid and expands fewer
        cells; ``"manhattan"`` only with ``connectivity=4``; ``"zero"`` turns
        A* into Dijkstra's algorithm.  All give optimal lengths.  JPS
        always uses the octile heuristic (``"zero"`` excepted): every
        consistent heuristic gives the same optimal length, only the choice
        among equally short paths and the number of expansions change.
    weights : array_like of float, optional
        Per-cell factors >= 1: entering cell ``v`` costs the step length
        times ``weights[v]`` (soft, costmap-style inflation).
    on_virtual : {"raise", "escape"}
        What to do when the start or goal lies on a virtual cell.
        ``"raise"`` (default) raises :class:`InvalidQueryError` naming the
        cell and its ring; ``"escape"`` lets the path cross virtual cells,
        moving strictly away from the nearest real obstacle after the start
        and strictly towards it before the goal (never along a zone, so a
        passage the rings closed stays closed; see :mod:`safenav._escape`),
        but only in the stretch that leaves the start and the stretch that
        enters the goal (``Plan.escaped`` counts them).
    method : {"auto", "astar", "jps"}
        The algorithm.  ``"astar"`` is the paper's A* with exactly the
        options given (the ``expanded`` counts and the tie rule of the
        paper).  ``"jps"`` is jump point search (:mod:`safenav._jps`): the
        same optimal lengths, much faster on open maps; only for unweighted
        8-connected grids without corner cutting.  ``"auto"`` (default) uses
        JPS when it is valid for the options and A* otherwise; ``Plan.method``
        says which ran.  A query that has to escape from a virtual cell
        (``on_virtual="escape"``) always runs the escape A*.

    Notes
    -----
    Unweighted searches use exact fixed-point integer costs: a straight step
    costs ``q`` units and a diagonal ``p``, ``p / q`` a convergent of sqrt 2
    with ``q`` about ``2**40`` (:func:`safenav._kernel.fixed_point_units`).
    Sums of steps are exact, two different path lengths compare as the real
    numbers do, and the octile and (on straight and diagonal lines)
    Euclidean heuristics are exact too, so ``F`` values that are
    mathematically equal are equal and the tie rule applies to real ties.
    Weighted searches use float64.  ``Plan.length`` is always the sum of the
    path's steps.

    Work arrays are allocated once per planner and reused by every query:
    17 bytes per padded cell (``g`` 8, ``parent`` 4, ``state`` 4, move mask
    1; JPS adds 0.5 for its stop bitsets), plus the open list, which grows
    when a query needs more and is kept (:attr:`work_bytes`).

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[0, 0, 0, 0],
    ...                            [0, 1, 1, 0],
    ...                            [0, 0, 0, 0]])
    >>> planner = sn.Planner(grid)
    >>> [round(p.length, 3) for p in planner.plan_many([((0, 0), (2, 3)), ((2, 0), (0, 3))])]
    [5.0, 5.0]
    >>> planner.method
    'jps'
    >>> sn.Planner(grid, corner_cutting=True).method
    'astar'
    """

    def __init__(self, grid, *, connectivity=8, corner_cutting=False, heuristic="euclidean",
                 weights=None, on_virtual="raise", method="auto"):
        require_grid(grid)
        if connectivity not in (4, 8) or isinstance(connectivity, bool):
            raise InvalidOptionError(f"connectivity must be 4 or 8, got {connectivity!r}")
        check_choice(heuristic, HEURISTICS, "heuristic")
        if heuristic == "manhattan" and connectivity == 8:
            raise InvalidOptionError("the manhattan heuristic overestimates on an 8-connected grid; "
                                   "use connectivity=4 or the euclidean/octile heuristic")
        check_choice(on_virtual, _ON_VIRTUAL, "on_virtual")
        check_choice(method, METHODS, "method")
        self.grid = grid
        self.connectivity = int(connectivity)
        self.corner_cutting = bool(corner_cutting)
        self.heuristic = heuristic
        self.on_virtual = on_virtual
        self.weights = _check_weights(weights, grid.shape)
        self.method = self._resolve_method(method)
        rows, cols = grid.shape
        rows_p, cols_p = rows + 2, cols + 2
        check_size((rows_p, cols_p), what=grid.name or "grid", bytes_per_cell=18)
        self._rows_p = rows_p
        self._cols_p = cols_p
        from . import _kernel

        self._kernel = _kernel
        hk = {"zero": _kernel.H_ZERO, "euclidean": _kernel.H_EUCLIDEAN,
              "octile": _kernel.H_OCTILE, "manhattan": _kernel.H_MANHATTAN}
        self._hkind = hk[heuristic]
        # JPS searches with the octile heuristic (the exact obstacle-free distance: the same
        # optimal length, far fewer expansions) unless asked for none at all
        self._hkind_jps = _kernel.H_ZERO if heuristic == "zero" else _kernel.H_OCTILE
        self._virtual = grid.virtual
        self._mask = _kernel.move_masks(~grid.blocked, connectivity=self.connectivity,
                                        corner_cutting=self.corner_cutting)
        n = self._mask.shape[0]
        if self.weights is None:
            self._w = None
        else:
            wp = np.ones((rows_p, cols_p))
            wp[1:-1, 1:-1] = self.weights
            self._w = wp.ravel()
        self._fixed = self.weights is None  # exact fixed-point costs (float64 with weights)
        if self._fixed:
            self._unit, self._diag = _kernel.fixed_point_units(n, rows_p + cols_p)
            key = np.int64
        else:
            key = np.float64
        self._g = np.empty(n, key)
        self._parent = np.empty(n, np.int32 if n < 2**31 - 1 else np.int64)
        self._state = np.zeros(n, np.int32)
        self._stamp = 0
        margin = 16  # free entries the kernel keeps for one expansion's pushes
        self._bits = self._buf = None
        if self.method == "jps":
            from . import _jps

            self._jps = _jps
            self._bits = _jps.jps_tables(self._mask, rows_p, cols_p)
            margin = _jps.jps_margin(rows_p, cols_p)
            self._buf = np.empty(3 * margin, np.int64)
        cap = max(1024, 4 * (rows_p + cols_p)) + margin
        self._heap = [np.empty(cap, key), np.empty(cap, key), np.empty(cap, np.int64)]
        self._stack = [np.empty(256 + margin, key), np.empty(256 + margin, key),
                       np.empty(256 + margin, np.int64)]
        self._cls = None
        self._rings = None

    def _resolve_method(self, method):
        why = []
        if self.connectivity != 8:
            why.append("connectivity=4 (JPS needs the 8-connected grid)")
        if self.corner_cutting:
            why.append("corner_cutting=True (this JPS's pruning rules assume a diagonal needs "
                       "both orthogonal neighbours free)")
        if self.weights is not None:
            why.append("weights (JPS needs uniform step costs; weighted grids need A*)")
        if method == "jps" and why:
            raise InvalidOptionError("method='jps' is not valid with " + "; ".join(why)
                                   + ". Use method='astar' or method='auto'.")
        if method == "astar" or why:
            return "astar"
        return "jps"

    @property
    def work_bytes(self):
        """Bytes held by this planner's work arrays (mask, g, parent, state, open list, bitsets)."""
        arrays = [self._mask, self._g, self._parent, self._state, *self._heap, *self._stack]
        if self._bits is not None:
            arrays += [self._bits, self._buf]
        return int(sum(a.nbytes for a in arrays))

    # ----------------------------------------------------------- queries
    def _flat(self, cell):
        return (cell[0] + 1) * self._cols_p + cell[1] + 1

    def _ring_of(self, cell):
        if self._rings is None:
            from .inflation import obstacle_distance

            self._rings = obstacle_distance(self.grid, metric="chebyshev")
        d = self._rings[cell]
        return int(d) if np.isfinite(d) else None

    def _check_end(self, cell, what):
        cell = self.grid.check_endpoint(cell, what)
        if self._virtual[cell] and self.on_virtual == "raise":
            ring = self._ring_of(cell)
            where = f" (ring {ring}: {ring} cell{'s' if ring != 1 else ''} from the nearest real obstacle)" if ring else ""
            lies = "the robot starts" if what == "start" else "the goal lies"
            raise InvalidQueryError(
                f"{what} {cell} is on a virtual obstacle{where}: {lies} inside the "
                "inflation zone. Use fewer layers, a smaller radius, or on_virtual='escape'."
            )
        return cell

    def plan(self, start=None, goal=None):
        """Search one path.

        Parameters
        ----------
        start, goal : (int, int), optional
            ``(row, col)``; default the grid's own start and goal (codes -1
            and -2).

        Returns
        -------
        Plan

        Raises
        ------
        InvalidQueryError
            For a start or goal that is missing, outside the grid, on a real
            obstacle, or on a virtual cell with ``on_virtual="raise"``.
        """
        grid = self.grid
        start = self._check_end(grid.start if start is None else start, "start")
        goal = self._check_end(grid.goal if goal is None else goal, "goal")
        cols_p = self._cols_p
        s = (start[0] + 1) * cols_p + start[1] + 1
        t = (goal[0] + 1) * cols_p + goal[1] + 1
        if start == goal:
            return self._result(True, 0, np.array([s]), start, goal, self.method,
                                reason="start_is_goal")
        if self.on_virtual == "escape" and (self._virtual[start] or self._virtual[goal]):
            return self._escape(s, t, start, goal)
        mask = self._mask
        if not (mask[s] and mask[t]):  # an end with no legal move
            return self._result(False, 0, None, start, goal, self.method)
        self._stamp += 2
        if self._stamp >= 2**31 - 4:
            self._state[:] = 0
            self._stamp = 2
        k = self._kernel
        resume = (-1, 0, 0)
        while True:
            hf, hg, hn = self._heap
            sf, sg, sn = self._stack
            if self.method == "jps":
                status, size, ssize, expanded, flat = self._jps.jps_kernel(
                    mask, self._bits, self._rows_p, cols_p, s, t, self._hkind_jps, self._unit,
                    self._diag, self._g, self._parent, self._state, self._stamp,
                    hf, hg, hn, sf, sg, sn, self._buf, resume)
            elif self._fixed:
                status, size, ssize, expanded, flat = k.astar_fixed_kernel(
                    mask, cols_p, s, t, self._hkind, self._unit, self._diag,
                    self._g, self._parent, self._state, self._stamp,
                    hf, hg, hn, sf, sg, sn, resume)
            else:
                status, size, ssize, expanded, flat = k.astar_kernel(
                    mask, self._w, True, cols_p, s, t, self._hkind,
                    self._g, self._parent, self._state, self._stamp,
                    hf, hg, hn, sf, sg, sn, resume)
            if status != 2:
                break
            # the open list is full: enlarge it, keep its entries, carry on
            self._heap = _grown(self._heap, size)
            self._stack = _grown(self._stack, ssize)
            resume = (size, ssize, expanded)
        return self._result(status == 1, expanded, flat, start, goal, self.method)

    def _escape(self, s, t, start, goal):
        grid = self.grid
        if self._cls is None:
            from .inflation import obstacle_distance

            cls = np.zeros((self._rows_p, self._cols_p), np.uint8)
            cls[1:-1, 1:-1] = np.where(grid.occupied, 0, np.where(grid.virtual, 2, 1))
            self._cls = cls.ravel()
            dist = np.zeros((self._rows_p, self._cols_p))
            dist[1:-1, 1:-1] = obstacle_distance(grid, metric="euclidean")
            self._dist = dist.ravel()
        from ._escape import escape_kernel

        found, expanded, flat = escape_kernel(
            self._cls, self._dist, self._w if self._w is not None else _ONE, self._w is not None,
            self._cols_p, self.connectivity, self.corner_cutting, s, t, self.heuristic != "zero")
        return self._result(found, expanded, flat if found else None, start, goal, "astar")

    def plan_many(self, pairs):
        """Answer many ``(start, goal)`` queries on this map, reusing its work arrays."""
        return [self.plan(s, g) for s, g in pairs]

    def _result(self, found, expanded, flat, start, goal, method, reason=None):
        if not found:
            what = "jump point" if method == "jps" else "cell"
            n = int(expanded)
            blockers = ("real and virtual obstacles" if self._virtual.any() else "obstacles")
            msg = (f"no path exists from {start} to {goal}: the search used up every cell "
                   f"reachable from the start ({n} {what}{'' if n == 1 else 's'} expanded) "
                   f"without reaching the goal; {blockers} close off every route")
            return Plan(False, _EMPTY_PATH, _INF, _INF, _INF, int(expanded),
                        "no_path", msg, start, goal, method, 0)
        res = self.grid.resolution
        rr, cc = np.divmod(flat, self._cols_p)
        path = np.empty((len(flat), 2), np.int64)
        path[:, 0] = rr
        path[:, 1] = cc
        path -= 1
        d = np.abs(np.diff(path, axis=0))
        steps = np.where(d[:, 0] & d[:, 1], _SQRT2, 1.0)
        length = float(steps.sum())
        if self.weights is None:
            cost = length
        else:
            cost = float(np.sum(steps * self.weights[path[1:, 0], path[1:, 1]]))
        escaped = 0
        if self.on_virtual == "escape":
            escaped = int(self._virtual[path[:, 0], path[:, 1]].sum())
        reason = reason or "found"
        unit = "jump points" if method == "jps" else "cells"
        if expanded == 1:
            unit = unit[:-1]
        msg = (f"path of {len(path)} cell{'' if len(path) == 1 else 's'}, length {length:.4g} cells "
               f"({length * res:.4g} m), {expanded} {unit} expanded")
        if escaped:
            msg += f"; {escaped} virtual cells crossed at the ends (on_virtual='escape')"
        path.setflags(write=False)
        return Plan(True, path, length, length * res, PAPER_COST_SCALE * cost, int(expanded),
                    reason, msg, start, goal, method, escaped)


_INF = float("inf")
_SQRT2 = float(np.sqrt(2.0))
_ONE = np.ones(1)


def _grown(arrays, keep):
    """The open-list arrays ``arrays`` at twice their size, first ``keep`` entries kept."""
    out = []
    for a in arrays:
        b = np.empty(2 * a.shape[0], a.dtype)
        b[:keep] = a[:keep]
        out.append(b)
    return out


def astar(grid, start=None, goal=None, *, connectivity=8, corner_cutting=False,
          heuristic="euclidean", weights=None, on_virtual="raise", method=None):
    """Shortest path on ``grid`` with A*, the paper's planner.

    Always A* (``Plan.method == "astar"``), whatever faster method
    :func:`shortest_path` would pick, so ``Plan.expanded`` counts the cells
    the paper's search expands.

    Parameters
    ----------
    grid : Grid
        Real and virtual obstacles are blocked.
    start, goal : (int, int), optional
        ``(row, col)``; default ``grid.start`` and ``grid.goal``.
    connectivity, corner_cutting, heuristic, weights, on_virtual
        As for :class:`Planner`.
    method : None
        Not an option of this function (it always runs A*); kept only so
        that old calls such as ``astar(grid, method="jps")`` fail with a
        message naming :func:`shortest_path` instead of silently running A*.

    Returns
    -------
    Plan

    Raises
    ------
    TypeError
        ``grid`` is not a :class:`Grid`.
    InvalidOptionError
        An option value is not accepted (``method="jps"`` among them).
    InvalidQueryError
        A start or goal is missing, outside, on a real obstacle, or on a
        virtual cell with ``on_virtual="raise"``.

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[-1, 0, 0],
    ...                            [ 1, 1, 0],
    ...                            [-2, 0, 0]])
    >>> plan = sn.astar(grid)
    >>> plan.path.tolist()
    [[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 1], [2, 0]]
    >>> plan.length, plan.cost, plan.reason, plan.method
    (6.0, 60.0, 'found', 'astar')

    With the paper's literal rule the path squeezes past the corners:

    >>> round(sn.astar(grid, corner_cutting=True).length, 4)
    4.8284
    >>> grid2 = sn.Grid.from_codes([[-1, 1, -2]])
    >>> p = sn.astar(grid2)
    >>> p.found, p.reason, p.path.shape
    (False, 'no_path', (0, 2))
    """
    if method not in (None, "astar"):
        raise InvalidOptionError(
            f"sn.astar always runs A* and takes no method (got method={method!r}); "
            f"call sn.shortest_path(grid, method={method!r}) to choose the algorithm")
    return Planner(grid, connectivity=connectivity, corner_cutting=corner_cutting,
                   heuristic=heuristic, weights=weights, on_virtual=on_virtual,
                   method="astar").plan(start, goal)


def shortest_path(grid, start=None, goal=None, *, method="auto", connectivity=8,
                  corner_cutting=False, heuristic="euclidean", weights=None, on_virtual="raise"):
    """Shortest path on ``grid`` by the fastest optimal method for the options.

    The front door for planning: ``method="auto"`` runs jump point search
    on unweighted 8-connected grids without corner cutting and A*
    otherwise; both give the optimal length, ``Plan.method`` says which
    ran.  Use :func:`astar` for the paper's algorithm (its expansion counts
    and tie rule) and :class:`Planner` for many queries on one map.

    Parameters
    ----------
    grid : Grid
        Real and virtual obstacles are blocked.
    start, goal : (int, int), optional
        ``(row, col)``; default ``grid.start`` and ``grid.goal``.
    method : {"auto", "astar", "jps"}
        As for :class:`Planner`.
    connectivity, corner_cutting, heuristic, weights, on_virtual
        As for :class:`Planner`.

    Returns
    -------
    Plan

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[-1, 0, 0, 0],
    ...                            [ 0, 1, 1, 0],
    ...                            [ 0, 0, 0, -2]])
    >>> plan = sn.shortest_path(grid)
    >>> plan.method, round(plan.length, 4)
    ('jps', 5.0)
    >>> sn.shortest_path(grid, corner_cutting=True).method
    'astar'
    """
    return Planner(grid, connectivity=connectivity, corner_cutting=corner_cutting,
                   heuristic=heuristic, weights=weights, on_virtual=on_virtual,
                   method=method).plan(start, goal)
