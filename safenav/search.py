"""Optimal grid search: :class:`Planner` and :func:`astar`.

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
  ``G`` (nearer the goal) is expanded first; remaining ties are broken by the
  deterministic order of the heap, so a query always gives the same path.

The kernel is compiled by numba on first use (cached on disk afterwards).
A :class:`Planner` prepares a map once (legal-move masks and work arrays) and
answers many queries on it; :func:`astar` is the one-query shortcut.
"""

from dataclasses import dataclass, field

import numpy as np

from .errors import InvalidGridError, InvalidQueryError
from .grid import Grid, check_size

__all__ = ["Plan", "Planner", "astar", "HEURISTICS", "METHODS", "PAPER_COST_SCALE"]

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
        Cells taken off the open list and expanded.
    reason : str
        ``"found"``, ``"start_is_goal"`` or ``"no_path"``.
    message : str
        A sentence saying what happened, fit to show a user.
    method : str
        The algorithm that ran (``"astar"`` or ``"jps"``).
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


def _check_choice(value, options, name):
    if value not in options:
        raise InvalidGridError(f"{name} must be one of {options}, got {value!r}")
    return value


def _check_weights(weights, shape):
    if weights is None:
        return None
    w = np.asarray(weights, dtype=np.float64)
    if w.shape != shape:
        raise InvalidGridError(f"weights has shape {w.shape}, the grid has {shape}")
    bad = ~np.isfinite(w) | (w < 1.0)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise InvalidGridError(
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
        A* into Dijkstra's algorithm.  All give optimal lengths.
    weights : array_like of float, optional
        Per-cell factors >= 1: entering cell ``v`` costs the step length
        times ``weights[v]`` (soft, costmap-style inflation).
    on_virtual : {"raise", "escape"}
        What to do when the start or goal lies on a virtual cell.
        ``"raise"`` (default) raises :class:`InvalidQueryError` naming the
        cell and its ring; ``"escape"`` lets the path cross virtual cells,
        but only in the stretch that leaves the start and the stretch that
        enters the goal (``Plan.escaped`` counts them).
    method : {"auto", "astar", "jps"}
        The algorithm.  ``"auto"`` picks the fastest one valid for the
        options.

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[0, 0, 0, 0],
    ...                            [0, 1, 1, 0],
    ...                            [0, 0, 0, 0]])
    >>> planner = sn.Planner(grid)
    >>> [round(p.length, 3) for p in planner.plan_many([((0, 0), (2, 3)), ((2, 0), (0, 3))])]
    [5.0, 5.0]
    """

    def __init__(self, grid, *, connectivity=8, corner_cutting=False, heuristic="euclidean",
                 weights=None, on_virtual="raise", method="auto"):
        if not isinstance(grid, Grid):
            raise InvalidGridError(f"expected a safenav.Grid, got {type(grid).__name__}")
        if connectivity not in (4, 8) or isinstance(connectivity, bool):
            raise InvalidGridError(f"connectivity must be 4 or 8, got {connectivity!r}")
        _check_choice(heuristic, HEURISTICS, "heuristic")
        if heuristic == "manhattan" and connectivity == 8:
            raise InvalidGridError("the manhattan heuristic overestimates on an 8-connected grid; "
                                   "use connectivity=4 or the euclidean/octile heuristic")
        _check_choice(on_virtual, _ON_VIRTUAL, "on_virtual")
        _check_choice(method, METHODS, "method")
        self.grid = grid
        self.connectivity = int(connectivity)
        self.corner_cutting = bool(corner_cutting)
        self.heuristic = heuristic
        self.on_virtual = on_virtual
        self.weights = _check_weights(weights, grid.shape)
        self.method = self._resolve_method(method)
        rows, cols = grid.shape
        check_size((rows + 2, cols + 2), what=grid.name or "grid", bytes_per_cell=24)
        self._cols_p = cols + 2
        from . import _kernel

        self._kernel = _kernel
        self._mask = _kernel.move_masks(~grid.blocked, connectivity=self.connectivity,
                                        corner_cutting=self.corner_cutting)
        n = self._mask.shape[0]
        if self.weights is None:
            self._w = np.ones(1)
        else:
            wp = np.ones((rows + 2, cols + 2))
            wp[1:-1, 1:-1] = self.weights
            self._w = wp.ravel()
        self._g = np.empty(n, np.float64)
        self._parent = np.empty(n, np.int64)
        self._state = np.zeros(n, np.int32)
        self._stamp = 0
        self._hkind = {"zero": _kernel.H_ZERO, "euclidean": _kernel.H_EUCLIDEAN,
                       "octile": _kernel.H_OCTILE, "manhattan": _kernel.H_MANHATTAN}[heuristic]
        self._cls = None
        self._rings = None

    def _resolve_method(self, method):
        if method == "jps":
            raise InvalidGridError("method='jps' is not available yet; use method='astar'")
        return "astar"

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
        grid = self.grid
        cell = grid.check_endpoint(cell, what)
        if grid.virtual[cell] and self.on_virtual == "raise":
            ring = self._ring_of(cell)
            where = f" (ring {ring}: {ring} cell{'s' if ring != 1 else ''} from the nearest real obstacle)" if ring else ""
            raise InvalidQueryError(
                f"{what} {cell} is on a virtual obstacle{where}; the robot starts inside the "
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
        k = self._kernel
        s, t = self._flat(start), self._flat(goal)
        use_w = self.weights is not None
        escape = self.on_virtual == "escape" and (grid.virtual[start] or grid.virtual[goal])
        if start == goal:
            return self._result(True, 0, np.array([s]), start, goal, reason="start_is_goal")
        if escape:
            if self._cls is None:
                cls = np.zeros((grid.shape[0] + 2, grid.shape[1] + 2), np.uint8)
                cls[1:-1, 1:-1] = np.where(grid.occupied, 0, np.where(grid.virtual, 2, 1))
                self._cls = cls.ravel()
            found, expanded, flat = k.escape_kernel(
                self._cls, self._w, use_w, self._cols_p, self.connectivity, self.corner_cutting,
                s, t, self._hkind)
        else:
            if not (self._mask[s] and self._mask[t]):  # an end with no legal move
                return self._result(False, 0, None, start, goal)
            self._stamp += 2
            if self._stamp >= 2**31 - 4:
                self._state[:] = 0
                self._stamp = 2
            found, expanded, flat = k.astar_kernel(
                self._mask, self._w, use_w, self._cols_p, s, t, self._hkind,
                self._g, self._parent, self._state, self._stamp)
        return self._result(found, expanded, flat if found else None, start, goal)

    def plan_many(self, pairs):
        """Answer many ``(start, goal)`` queries on this map, reusing its work arrays."""
        return [self.plan(s, g) for s, g in pairs]

    def _result(self, found, expanded, flat, start, goal, reason=None):
        res = self.grid.resolution
        if not found:
            msg = (f"no path exists from {start} to {goal}"
                   f" ({expanded} cells explored; real and virtual obstacles block every route)")
            return Plan(False, _EMPTY_PATH, float("inf"), float("inf"), float("inf"), int(expanded),
                        "no_path", msg, start, goal, self.method, 0)
        path = self._kernel.unflatten(flat, self.grid.shape[1])
        d = np.abs(np.diff(path, axis=0))
        steps = np.where(d.sum(axis=1) == 2, np.sqrt(2.0), 1.0)
        length = float(steps.sum())
        if self.weights is None:
            cost = length
        else:
            cost = float(np.sum(steps * self.weights[path[1:, 0], path[1:, 1]]))
        escaped = 0
        if self.on_virtual == "escape":
            escaped = int(self.grid.virtual[path[:, 0], path[:, 1]].sum())
        reason = reason or "found"
        msg = f"path of {len(path)} cells, length {length:.4g} cells ({length * res:.4g} m), {expanded} cells expanded"
        if escaped:
            msg += f"; {escaped} virtual cells crossed at the ends (on_virtual='escape')"
        path.setflags(write=False)
        return Plan(True, path, length, length * res, PAPER_COST_SCALE * cost, int(expanded),
                    reason, msg, start, goal, self.method, escaped)


def astar(grid, start=None, goal=None, **options):
    """Shortest path on ``grid`` with A* (the paper's planner).

    Parameters
    ----------
    grid : Grid
        Real and virtual obstacles are blocked.
    start, goal : (int, int), optional
        ``(row, col)``; default ``grid.start`` and ``grid.goal``.
    **options
        Keyword-only options of :class:`Planner`: ``connectivity``,
        ``corner_cutting``, ``heuristic``, ``weights``, ``on_virtual``,
        ``method``.

    Returns
    -------
    Plan

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[-1, 0, 0],
    ...                            [ 1, 1, 0],
    ...                            [-2, 0, 0]])
    >>> plan = sn.astar(grid)
    >>> plan.path.tolist()
    [[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 1], [2, 0]]
    >>> plan.length, plan.cost, plan.reason
    (6.0, 60.0, 'found')

    With the paper's literal rule the path squeezes past the corners:

    >>> round(sn.astar(grid, corner_cutting=True).length, 4)
    4.8284
    >>> grid2 = sn.Grid.from_codes([[-1, 1, -2]])
    >>> p = sn.astar(grid2)
    >>> p.found, p.reason, p.path.shape
    (False, 'no_path', (0, 2))
    """
    return Planner(grid, **options).plan(start, goal)
