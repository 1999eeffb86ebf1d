"""Optimal grid search: :func:`astar`, :func:`shortest_path` and :class:`Planner`.

The search is the paper's A*: 8-connected moves, a straight step costing 1
and a diagonal step sqrt(2) (the paper's 10 and 14.14 in its own units), the
Euclidean distance to the goal as heuristic, and the path read back from the
goal by following each cell's predecessor.  Virtual cells (code 2) are
blocked like real obstacles.

Two rules the paper leaves open are fixed here, and documented because they
change paths:

* **Diagonal steps.**  By default (``diagonal="if_both_free"``, the older
  ``corner_cutting=False``) a diagonal step needs both orthogonally adjacent
  cells free: a robot that is not a point cannot squeeze between two
  obstacles that touch at a corner.  The paper's literal rule checks only the
  target cell (``diagonal="always"``, ``corner_cutting=True``);
  ``"if_one_free"`` and ``"never"`` (4-connected) are the other policies of
  :mod:`safenav.planning.diagonal`.
* **Ties.**  Among open cells of equal ``F = G + H`` the one with the larger
  ``G`` (nearer the goal) is expanded first; cells equal in both are taken
  last-in first-out while they sit on the tie stack and otherwise in the
  heap's (deterministic) order, so a query always gives the same path.
  :mod:`safenav.teaching.stepwise` uses pure LIFO among such ties and can pick
  another path of the same cost exactly then.
  Unweighted searches compute ``F`` exactly (fixed-point integers), so cells
  whose ``F`` is mathematically equal are ties.

Three front doors, named for what they run:

* :func:`astar` always runs the paper's A* (``Plan.expanded`` counts the
  cells A* expands, the tie rule above picks among equally short paths).
* :func:`shortest_path` picks the fastest optimal method for the options
  (``method="auto"``): unweighted 8-connected searches on grids of more than
  128 x 128 cells, with the default diagonal rule or with corner cutting
  (``diagonal="always"``), run **jump point search**
  (:mod:`safenav.planning._jps`), the same optimal length as A* with far
  fewer cells touched, but among equally short paths it may return another
  one, and ``Plan.expanded`` counts jump points; smaller grids run A*.
* :class:`Planner` prepares a map once for many queries, with the same
  ``method`` choice.

``Plan.method`` always says which algorithm ran.

The kernels are compiled by numba on first use (cached on disk afterwards);
``import safenav`` and ``import safenav.planning.search`` import neither them nor
numba, and a call compiles only the kernel it runs.  A* on a small grid (at
most 128 x 128 cells) runs in plain Python (:mod:`safenav.planning._twin`,
the exact twin of the compiled kernel: the same path and expansions) until
the compiled kernels are loaded, so a first plan needs no compiler; without
numba installed every A* runs there (``method="jps"`` needs numba).  A :class:`Planner`
prepares a map once (legal-move masks, JPS bitsets, work arrays) and answers
many queries on it.  :func:`astar` and :func:`shortest_path` prepare a map
only on their first call with it: the legal-move masks and bitsets are kept
with the grid's (immutable) arrays, and the work arrays with them per set of
options, and are dropped when the grid is, so calling them in a loop on one
grid costs about what a reused :class:`Planner` does.
"""

import functools

import numpy as np

from .._shared.deprecation import REMOVAL, warn_moved
from ..errors import InvalidOptionError, InvalidQueryError, check_choice
from ..maps.grid import Grid, check_size, require_grid
from ._memo import MEMO
from ._prepared import PreparedSearch, is_small, numba_available, tables_of
from .diagonal import DIAGONALS, resolve_diagonal
from .plan import PAPER_COST_SCALE, Plan

__all__ = ["DIAGONALS", "HEURISTICS", "METHODS", "PAPER_COST_SCALE", "Plan", "Planner", "astar",
           "clear_caches", "shortest_path"]

#: Heuristics accepted by :class:`Planner`, :func:`astar` and the teaching step-through (one table).
HEURISTICS = ("euclidean", "octile", "manhattan", "zero")
#: Search methods accepted by :class:`Planner`.
METHODS = ("auto", "astar", "jps")

_ON_VIRTUAL = ("raise", "escape")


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


def _options(grid, diagonal, connectivity, corner_cutting, heuristic, weights, on_virtual,
             method):
    """Validated options: ``(diagonal policy, weights, method)``, the method resolved."""
    require_grid(grid)
    policy = resolve_diagonal(diagonal, connectivity=connectivity, corner_cutting=corner_cutting)
    check_choice(heuristic, HEURISTICS, "heuristic")
    if heuristic == "manhattan" and policy != "never":
        raise InvalidOptionError("the manhattan heuristic overestimates when diagonal steps are "
                                 "allowed; use diagonal='never' (connectivity=4) or the "
                                 "euclidean/octile heuristic")
    check_choice(on_virtual, _ON_VIRTUAL, "on_virtual")
    if on_virtual == "escape" and policy == "if_one_free":
        raise InvalidOptionError("on_virtual='escape' supports diagonal='always', 'if_both_free' "
                                 "or 'never', not 'if_one_free'")
    check_choice(method, METHODS, "method")
    weights = _check_weights(weights, grid.shape)
    why = []
    if policy not in ("if_both_free", "always"):
        named = (f"connectivity={connectivity}" if diagonal is None and connectivity == 4 else
                 f"corner_cutting={corner_cutting}" if diagonal is None else "")
        named = f"diagonal={policy!r}" + (f" ({named})" if named else "")
        why.append(f"{named}: JPS has pruning rules for diagonal='if_both_free' (the default) "
                   "and diagonal='always' (corner_cutting=True) only")
    if weights is not None:
        why.append("weights (JPS needs uniform step costs; weighted grids need A*)")
    if method == "jps" and why:
        raise InvalidOptionError("method='jps' is not valid with " + "; ".join(why)
                                 + ". Use method='astar' or method='auto'.")
    if method == "jps" and not numba_available():
        raise ImportError("method='jps' needs numba (pip install numba); "
                          "method='astar' and method='auto' run without it")
    # auto: JPS where it is valid and pays (a grid above SMALL_CELLS cells, numba present)
    resolved = "jps" if method == "jps" or not (
        method == "astar" or why or is_small(grid.shape) or not numba_available()) else "astar"
    rows, cols = grid.shape
    check_size((rows + 2, cols + 2), what=grid.name or "grid", bytes_per_cell=18)
    return policy, weights, resolved


def _new_search(grid, policy, heuristic, weights, on_virtual, method):
    policy, w, resolved = _options(grid, policy, None, None, heuristic, weights, on_virtual,
                                   method)
    return PreparedSearch(grid, tables_of(grid), policy, heuristic, w, on_virtual, resolved)


def _in_metres(grid, start, goal, start_m, goal_m):
    """``start``/``goal`` as cells, from ``start_m``/``goal_m`` (world metres) when those are given."""
    out = []
    for name, cell, metres in (("start", start, start_m), ("goal", goal, goal_m)):
        if metres is not None:
            if cell is not None:
                raise InvalidQueryError(f"give {name}= (row, col) or {name}_m= (x, y in metres), not both")
            if not isinstance(grid, Grid):
                raise TypeError(f"grid must be a safenav.Grid, got {type(grid).__name__}")
            try:
                x, y = metres
            except (TypeError, ValueError):
                raise InvalidQueryError(f"{name}_m must be an (x, y) pair of metres, got {metres!r}") from None
            try:
                cell = grid.to_cell(x, y)
            except InvalidQueryError as exc:
                raise InvalidQueryError(f"{name}_m: {exc}") from None
        out.append(cell)
    return out


def _framed(plan, grid):
    """``plan`` knowing its grid, for :attr:`Plan.xy`."""
    plan.__dict__["_grid"] = grid
    return plan


def _one_call(grid, start, goal, diagonal, connectivity, corner_cutting, heuristic, weights,
              on_virtual, method, start_m=None, goal_m=None):
    """One query through the search kept with ``grid`` for these options (made on first use)."""
    if start_m is not None or goal_m is not None:
        start, goal = _in_metres(grid, start, goal, start_m, goal_m)
    policy = resolve_diagonal(diagonal, connectivity=connectivity, corner_cutting=corner_cutting)
    return _framed(_one_query(grid, start, goal, policy, heuristic, weights, on_virtual, method),
                   grid)


def _one_query(grid, start, goal, policy, heuristic, weights, on_virtual, method):
    if weights is not None or not isinstance(grid, Grid):
        return _new_search(grid, policy, heuristic, weights, on_virtual, method).plan(
            grid, start, goal)
    tables = tables_of(grid)
    key = (tables.key, ("search", policy, heuristic, on_virtual, method))
    try:
        search = MEMO.get(key)
    except TypeError:  # an unhashable option value: let the validation name it
        search = None
        key = None
    if search is None:
        search = _new_search(grid, policy, heuristic, None, on_virtual, method)
    if not search.lock.acquire(blocking=False):  # in use by another thread: a private one
        return _new_search(grid, policy, heuristic, None, on_virtual, method).plan(
            grid, start, goal)
    try:
        return search.plan(grid, start, goal)
    finally:
        search.lock.release()
        if key is not None:  # (again: its open list may have grown)
            MEMO.put(key, search, search.nbytes())


class Planner:
    """A prepared map that answers shortest-path queries.

    ``Planner(grid)`` is the prepared form of :func:`shortest_path`: by
    default (``method="auto"``) it runs jump point search where that is
    valid, so ``Planner(grid).plan()`` and ``sn.astar(grid)`` give the same
    optimal length but may return different paths of that length and count
    ``expanded`` differently.  ``Planner(grid, method="astar")`` is the
    prepared form of :func:`astar` (the same paths and counts).

    Parameters
    ----------
    grid : Grid
        The map; real and virtual obstacles are blocked.
    diagonal : {"if_both_free", "if_one_free", "always", "never"}, optional
        When a diagonal step is legal (:mod:`safenav.planning.diagonal`):
        both side cells free (the default, no corner cutting), at least one,
        always (the paper's literal rule), or never (4-connected).
    connectivity : {8, 4}, optional
        The older name of ``diagonal="never"`` (4); kept, and must agree
        with ``diagonal`` when both are given.
    corner_cutting : bool, optional
        The older name of ``diagonal="always"`` (True) or
        ``"if_both_free"`` (False); kept, and must agree with ``diagonal``.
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
        passage the rings closed stays closed; see :mod:`safenav.planning._escape`),
        but only in the stretch that leaves the start and the stretch that
        enters the goal (``Plan.escaped`` counts them).
    method : {"auto", "astar", "jps"}
        The algorithm.  ``"astar"`` is the paper's A* with exactly the
        options given (the ``expanded`` counts and the tie rule of the
        paper).  ``"jps"`` is jump point search (:mod:`safenav.planning._jps`): the
        same optimal lengths, much faster on open maps; only for unweighted
        grids with ``diagonal="if_both_free"`` (the default) or
        ``diagonal="always"`` (``corner_cutting=True``: the corner-cutting
        rules of Harabor & Grastien 2011).  ``"auto"`` (default) uses
        JPS when it is valid for the options and the grid has more than
        128 x 128 cells (and numba is installed), A* otherwise;
        ``Plan.method`` says which ran.  A query that has to escape from a virtual cell
        (``on_virtual="escape"``) always runs the escape A*.

    Notes
    -----
    Unweighted searches use exact fixed-point integer costs: a straight step
    costs ``q`` units and a diagonal ``p``, ``p / q`` a convergent of sqrt 2
    with ``q`` about ``2**40`` (:func:`safenav.planning._kernel.fixed_point_units`).
    Sums of steps are exact, two different path lengths compare as the real
    numbers do, and the octile and (on straight and diagonal lines)
    Euclidean heuristics are exact too, so ``F`` values that are
    mathematically equal are equal and the tie rule applies to real ties.
    Weighted searches use float64.  ``Plan.length`` is always the sum of the
    path's steps.

    Work arrays are allocated once per planner and reused by every query:
    17 bytes per padded cell (``g`` 8, ``parent`` 4, ``state`` 4, move mask
    1; JPS adds 0.5 for its stop bitsets), plus the open list, which grows
    when a query needs more and is kept (:attr:`work_bytes`); they go with
    the planner.  The move masks and bitsets are computed once per grid,
    shared by every planner of that grid and dropped with the grid.  A
    planner answers one query at a time: give each thread its own.

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[0, 0, 0, 0],
    ...                            [0, 1, 1, 0],
    ...                            [0, 0, 0, 0]])
    >>> planner = sn.Planner(grid)
    >>> [round(p.length, 3) for p in planner.plan_many([((0, 0), (2, 3)), ((2, 0), (0, 3))])]
    [5.0, 5.0]
    >>> planner.method  # a small grid: A*
    'astar'
    >>> sn.Planner(grid, method="jps").method
    'jps'
    >>> paper = sn.Planner(grid, method="astar").plan((0, 0), (2, 3))
    >>> a = sn.astar(grid, (0, 0), (2, 3))
    >>> paper.path.tolist() == a.path.tolist(), paper.expanded == a.expanded
    (True, True)
    """

    def __init__(self, grid, *, diagonal=None, connectivity=None, corner_cutting=None,
                 heuristic="euclidean", weights=None, on_virtual="raise", method="auto"):
        policy, w, resolved = _options(grid, diagonal, connectivity, corner_cutting, heuristic,
                                       weights, on_virtual, method)
        self.grid = grid
        self._search = PreparedSearch(grid, tables_of(grid), policy, heuristic, w, on_virtual,
                                      resolved)

    # the options, as validated, read from the prepared search (changing them would not
    # change the search, so they cannot be set)
    diagonal = property(lambda self: self._search.diagonal, doc="The diagonal policy.")
    connectivity = property(lambda self: self._search.connectivity,
                            doc='4 (diagonal="never") or 8.')
    corner_cutting = property(lambda self: self._search.corner_cutting,
                              doc='Whether a step may cut a corner ("always", "if_one_free").')
    heuristic = property(lambda self: self._search.heuristic, doc="The heuristic's name.")
    on_virtual = property(lambda self: self._search.on_virtual, doc='"raise" or "escape".')
    weights = property(lambda self: self._search.weights, doc="The cell weights (float64), or None.")
    method = property(lambda self: self._search.method, doc='The algorithm that runs: "astar" or "jps".')

    @property
    def work_bytes(self):
        """Bytes held by this planner's work arrays (mask, g, parent, state, open list, bitsets)."""
        return self._search.work_bytes()

    def plan(self, start=None, goal=None, *, start_m=None, goal_m=None):
        """Search one path.

        Parameters
        ----------
        start, goal : (int, int), optional
            ``(row, col)``; default the grid's own start and goal (codes -1
            and -2).
        start_m, goal_m : (float, float), optional
            The start or goal as world ``(x, y)`` in metres instead
            (:meth:`safenav.Grid.to_cell`, ROS frame).

        Returns
        -------
        Plan

        Raises
        ------
        InvalidQueryError
            For a start or goal that is missing, outside the grid, on a real
            obstacle, or on a virtual cell with ``on_virtual="raise"``.
        """
        if start_m is not None or goal_m is not None:
            start, goal = _in_metres(self.grid, start, goal, start_m, goal_m)
        return _framed(self._search.plan(self.grid, start, goal), self.grid)

    def plan_many(self, pairs):
        """Answer many ``(start, goal)`` queries (cells) on this map, reusing its work arrays."""
        search, grid = self._search, self.grid
        return [_framed(search.plan(grid, s, g), grid) for s, g in pairs]


def _refuse_method(func):
    """A ``method="astar"`` given to astar warns (refused from 0.4.0); another method names shortest_path."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        if "method" in kwargs:
            method = kwargs.pop("method")
            if method != "astar":
                raise InvalidOptionError(
                    f"sn.astar always runs A* and takes no method (got method={method!r}); "
                    "call sn.shortest_path or sn.Planner with that method to choose the algorithm")
            warn_moved("the method= option of safenav.astar", "safenav.astar without it (it always runs A*)",
                       removal=REMOVAL)
        return func(*args, **kwargs)

    return wrapper


@_refuse_method
def astar(grid, start=None, goal=None, *, diagonal=None, connectivity=None, corner_cutting=None,
          heuristic="euclidean", weights=None, on_virtual="raise", start_m=None, goal_m=None):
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
    diagonal, connectivity, corner_cutting, heuristic, weights, on_virtual
        As for :class:`Planner`.  There is no ``method``: a call with
        ``method="jps"`` or ``"auto"`` raises :class:`InvalidOptionError`
        naming :func:`shortest_path`, and ``method="astar"`` warns
        (``FutureWarning``; refused from 0.4.0).
    start_m, goal_m : (float, float), optional
        The start or goal as world ``(x, y)`` in metres instead of a cell
        (:meth:`safenav.Grid.to_cell`, ROS frame); read the path back in
        metres from :attr:`Plan.xy`.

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

    >>> round(sn.astar(grid, diagonal="always").length, 4)
    4.8284

    Between two obstacles that touch at a corner only ``"always"`` steps:

    >>> gap = sn.Grid.from_codes([[-1, 1], [1, -2]])
    >>> [sn.astar(gap, diagonal=d).found for d in sn.planning.DIAGONALS]
    [True, False, False, False]
    >>> grid2 = sn.Grid.from_codes([[-1, 1, -2]])
    >>> p = sn.astar(grid2)
    >>> p.found, p.reason, p.path.shape
    (False, 'no_path', (0, 2))
    """
    return _one_call(grid, start, goal, diagonal, connectivity, corner_cutting, heuristic, weights,
                     on_virtual, "astar", start_m, goal_m)


def shortest_path(grid, start=None, goal=None, *, method="auto", diagonal=None, connectivity=None,
                  corner_cutting=None, heuristic="euclidean", weights=None, on_virtual="raise",
                  start_m=None, goal_m=None):
    """Shortest path on ``grid`` by the fastest optimal method for the options.

    The front door for planning: ``method="auto"`` runs jump point search
    on unweighted 8-connected grids larger than 128 x 128 (with the default
    diagonal rule or with corner cutting) and A* otherwise; both give the optimal length, ``Plan.method`` says which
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
    diagonal, connectivity, corner_cutting, heuristic, weights, on_virtual
        As for :class:`Planner`.
    start_m, goal_m : (float, float), optional
        The start or goal as world ``(x, y)`` in metres (as for :func:`astar`).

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
    >>> plan.method, round(plan.length, 4)  # a small grid: A*
    ('astar', 5.0)
    >>> big = sn.Grid.from_codes([[0] * 200] * 200)
    >>> sn.shortest_path(big, (0, 0), (199, 150)).method
    'jps'
    >>> sn.shortest_path(big, (0, 0), (199, 150), corner_cutting=True).method
    'jps'
    >>> sn.shortest_path(big, (0, 0), (199, 150), diagonal="if_one_free").method
    'astar'
    >>> sn.shortest_path(grid, diagonal="never").length
    5.0
    """
    return _one_call(grid, start, goal, diagonal, connectivity, corner_cutting, heuristic, weights,
                     on_virtual, method, start_m, goal_m)


def clear_caches():
    """Forget everything safenav's planning keeps between calls.

    :func:`astar` and :func:`shortest_path` keep, per grid, the legal-move
    masks and JPS bitsets (1.5 bytes per cell, dropped with the grid) and,
    in one least-recently-used store bounded at 64 MB over all grids, the
    prepared searches of each set of options with their work arrays (about
    16 bytes per cell; a search larger than the bound is not kept).  This
    empties both; the next call prepares again.  A :class:`Planner` keeps
    its own arrays until it is dropped.

    Examples
    --------
    >>> import safenav as sn
    >>> grid = sn.Grid.from_codes([[-1, 0, 0], [0, 0, -2]])
    >>> before = sn.astar(grid)
    >>> sn.clear_caches()
    >>> sn.astar(grid).path.tolist() == before.path.tolist()
    True
    """
    from . import _prepared

    _prepared.clear()
