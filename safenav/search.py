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
  ``G`` (nearer the goal) is expanded first; cells equal in both are taken
  last-in first-out while they sit on the tie stack and otherwise in the
  heap's (deterministic) order, so a query always gives the same path.
  :mod:`safenav.stepwise` uses pure LIFO among such ties and can pick
  another path of the same cost exactly then.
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
``import safenav`` and ``import safenav.search`` import neither them nor
numba, and a call compiles only the kernel it runs.  A :class:`Planner`
prepares a map once (legal-move masks, JPS bitsets, work arrays) and answers
many queries on it.  :func:`astar` and :func:`shortest_path` prepare a map
only on their first call with it: the legal-move masks and bitsets are kept
with the grid's (immutable) arrays, and the work arrays with them per set of
options, and are dropped when the grid is, so calling them in a loop on one
grid costs about what a reused :class:`Planner` does.
"""

import functools
import threading
import weakref
from dataclasses import dataclass, field

import numpy as np

from .errors import InvalidOptionError, InvalidQueryError, check_choice
from .grid import Grid, check_size, require_grid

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

    def __getattr__(self, name):
        # only for an attribute not yet set: what costs as much as a small search to work out
        # and most callers never read is written on first use -- the message of a found path,
        # and the cost of a path on a weighted grid (the weights are kept until then)
        d = self.__dict__
        if name == "message" and "found" in d:
            value = _found_message(self)
        elif name == "cost" and "_weights" in d:
            value = PAPER_COST_SCALE * _weighted_length(self.path, d["_weights"])
        else:
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        object.__setattr__(self, name, value)
        return value

    def __getstate__(self):
        # what pickles is the finished result: cost and message written, the weights dropped
        state = {f: getattr(self, f) for f in self.__dataclass_fields__}
        return state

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


# ------------------------------------------------------------ per-map memo
class _MapTables:
    """What a search needs of one map and is the same for every query: the
    legal-move masks per ``(connectivity, corner_cutting)``, the JPS bitsets,
    the escape search's classes and distances, and the one-call searches per
    set of options.  Holds no reference to the grid or its arrays (it is kept
    alive by them, see :func:`_tables_of`).
    """

    def __init__(self, occ, virt):
        self.occ = weakref.ref(occ)
        self.virt = weakref.ref(virt)
        rows, cols = occ.shape
        self.rows_p, self.cols_p = rows + 2, cols + 2
        self.masks = {}
        self.bits = None
        self.escape = None  # (cls, dist) for the escape search
        self.rings = None
        self.searches = {}  # option key -> _Search, for astar() and shortest_path()
        self.lock = threading.Lock()

    def mask(self, grid, connectivity, corner_cutting):
        key = (connectivity, corner_cutting)
        m = self.masks.get(key)
        if m is None:
            from . import _kernel

            m = self.masks.setdefault(key, _kernel.layer_masks(
                grid.occupied, grid.virtual, connectivity=connectivity,
                corner_cutting=corner_cutting))
        return m

    def jps_bits(self, grid):
        if self.bits is None:
            from . import _jps

            self.bits = _jps.jps_tables(self.mask(grid, 8, False), self.rows_p, self.cols_p)
        return self.bits


_MAPS = {}
_MAPS_LOCK = threading.RLock()


def _forget(key, tables):
    with _MAPS_LOCK:
        if _MAPS.get(key) is tables:
            del _MAPS[key]


def _tables_of(grid):
    """The :class:`_MapTables` of ``grid``, made on first use.

    Kept in a module dictionary keyed by the identity of the grid's two
    read-only layers (``occupied`` and ``virtual``; a :class:`Grid` never
    shares them with another grid, and cannot carry attributes or weak
    references itself), and dropped by a weakref finalizer when either layer
    is garbage-collected, so the memory goes with the grid.
    """
    occ, virt = grid.occupied, grid.virtual
    key = (id(occ), id(virt))
    t = _MAPS.get(key)
    if t is not None and t.occ() is occ and t.virt() is virt:
        return t
    with _MAPS_LOCK:
        t = _MAPS.get(key)
        if t is None or t.occ() is not occ or t.virt() is not virt:
            t = _MAPS[key] = _MapTables(occ, virt)
            for layer in (occ, virt):
                weakref.finalize(layer, _forget, key, t).atexit = False
    return t


# ------------------------------------------------------------------ search
class _Search:
    """A prepared search: options, map tables and work arrays, without the grid.

    :class:`Planner` wraps one; :func:`astar` and :func:`shortest_path`
    keep one per set of options with the map's tables.  Not for two threads
    at once (``lock`` guards the one-call searches).
    """

    def __init__(self, grid, tables, connectivity, corner_cutting, heuristic, weights,
                 on_virtual, method):
        self.tables = tables
        self.connectivity = connectivity
        self.corner_cutting = corner_cutting
        self.heuristic = heuristic
        self.on_virtual = on_virtual
        self.weights = weights
        self.method = method
        self.lock = threading.Lock()
        rows_p, cols_p = tables.rows_p, tables.cols_p
        self.rows_p, self.cols_p = rows_p, cols_p
        from . import _kernel

        self.kernel = _kernel
        hk = {"zero": _kernel.H_ZERO, "euclidean": _kernel.H_EUCLIDEAN,
              "octile": _kernel.H_OCTILE, "manhattan": _kernel.H_MANHATTAN}
        # JPS searches with the octile heuristic (the exact obstacle-free distance: the same
        # optimal length, far fewer expansions) unless asked for none at all
        if method == "jps":
            self.hkind = _kernel.H_ZERO if heuristic == "zero" else _kernel.H_OCTILE
        else:
            self.hkind = hk[heuristic]
        self.mask = tables.mask(grid, connectivity, corner_cutting)
        n = rows_p * cols_p
        if weights is None:
            self.w = _ONE
            self.unit, self.diag = _fixed_point_units(n, rows_p + cols_p)
            key = np.int64
        else:
            wp = np.ones((rows_p, cols_p))
            wp[1:-1, 1:-1] = weights
            self.w = wp.ravel()
            self.unit, self.diag = 1.0, _SQRT2
            key = np.float64
        margin = 16  # free entries the kernel keeps for one expansion's pushes
        self.bits = self.buf = None
        if method == "jps":
            from . import _jps

            self.jps = _jps
            self.bits = tables.jps_bits(grid)
            margin = _jps.jps_margin(rows_p, cols_p)
            self.buf = np.empty(3 * margin, np.int64)
        self.work = _take_work(n, key, rows_p + cols_p, margin)

    def __del__(self):
        work = getattr(self, "work", None)
        if work is not None and _give_back is not None:  # None: the interpreter is shutting down
            _give_back(work)

    def work_bytes(self):
        w = self.work
        arrays = [self.mask, w.g, w.parent, w.state, *w.heap, *w.stack]
        if self.bits is not None:
            arrays += [self.bits, self.buf]
        return int(sum(a.nbytes for a in arrays))

    def end(self, grid, cell, what):
        """``(cell, flat index, has a legal move)`` of a start or goal; raises for a bad one."""
        if type(cell) is tuple and len(cell) == 2:
            r, c = cell
            if (type(r) is int and type(c) is int and 0 <= r < self.rows_p - 2
                    and 0 <= c < self.cols_p - 2):
                flat = (r + 1) * self.cols_p + c + 1
                if self.mask[flat]:  # a legal move: free and not virtual
                    return cell, flat, True
        if cell is None:
            cell = grid.start if what == "start" else grid.goal
        cell = grid.check_endpoint(cell, what)
        if grid.virtual[cell] and self.on_virtual == "raise":
            ring = self.ring_of(grid, cell)
            plural = "s" if ring != 1 else ""
            where = f" (ring {ring}: {ring} cell{plural} from the nearest real obstacle)" if ring else ""
            lies = "the robot starts" if what == "start" else "the goal lies"
            raise InvalidQueryError(
                f"{what} {cell} is on a virtual obstacle{where}: {lies} inside the "
                "inflation zone. Use fewer layers, a smaller radius, or on_virtual='escape'."
            )
        flat = (cell[0] + 1) * self.cols_p + cell[1] + 1
        return cell, flat, bool(self.mask[flat])

    def ring_of(self, grid, cell):
        t = self.tables
        if t.rings is None:
            from .inflation import obstacle_distance

            t.rings = obstacle_distance(grid, metric="chebyshev")
        d = t.rings[cell]
        return int(d) if np.isfinite(d) else None

    def plan(self, grid, start, goal):
        start, s, s_moves = self.end(grid, start, "start")
        goal, t, t_moves = self.end(grid, goal, "goal")
        if s == t:
            path = np.array([start], dtype=np.int64)
            return self.result(grid, True, 0, path, 0, start, goal, self.method, "start_is_goal")
        mask = self.mask
        if not (s_moves and t_moves):
            if self.on_virtual == "escape" and (grid.virtual[start] or grid.virtual[goal]):
                return self.escape(grid, s, t, start, goal)
            # an end with no legal move
            return self.result(grid, False, 0, None, 0, start, goal, self.method)
        work = self.work
        work.stamp += 2
        if work.stamp >= 2**31 - 4:
            work.state[:] = 0
            work.stamp = 2
        resume = (-1, 0, 0)
        while True:
            hf, hg, hn = work.heap
            sf, sg, sn = work.stack
            if self.method == "jps":
                status, size, ssize, expanded, path, diagonals = self.jps.jps_kernel(
                    mask, self.bits, self.rows_p, self.cols_p, s, t, self.hkind, self.unit,
                    self.diag, work.g, work.parent, work.state, work.stamp,
                    hf, hg, hn, sf, sg, sn, self.buf, resume)
            else:
                status, size, ssize, expanded, path, diagonals = self.kernel.astar_kernel(
                    mask, self.w, self.weights is not None, self.cols_p, s, t, self.hkind,
                    self.unit, self.diag, work.g, work.parent, work.state, work.stamp,
                    hf, hg, hn, sf, sg, sn, resume)
            if status != 2:
                break
            # the open list is full: enlarge it, keep its entries, carry on
            work.heap = _grown(work.heap, size)
            work.stack = _grown(work.stack, ssize)
            resume = (size, ssize, expanded)
        return self.result(grid, status == 1, expanded, path, diagonals, start, goal, self.method)

    def escape(self, grid, s, t, start, goal):
        tables = self.tables
        if tables.escape is None:
            from .inflation import obstacle_distance

            rows_p, cols_p = self.rows_p, self.cols_p
            cls = np.zeros((rows_p, cols_p), np.uint8)
            cls[1:-1, 1:-1] = np.where(grid.occupied, 0, np.where(grid.virtual, 2, 1))
            dist = np.zeros((rows_p, cols_p))
            dist[1:-1, 1:-1] = obstacle_distance(grid, metric="euclidean")
            tables.escape = (cls.ravel(), dist.ravel())
        from ._escape import escape_kernel

        cls, dist = tables.escape
        found, expanded, flat = escape_kernel(
            cls, dist, self.w, self.weights is not None, self.cols_p, self.connectivity,
            self.corner_cutting, s, t, self.heuristic != "zero")
        path = diagonals = None
        if found:
            rr, cc = np.divmod(flat, self.cols_p)
            path = np.stack([rr - 1, cc - 1], axis=1).astype(np.int64)
            diagonals = int(((rr[1:] != rr[:-1]) & (cc[1:] != cc[:-1])).sum())
        return self.result(grid, found, expanded, path, diagonals, start, goal, "astar")

    def result(self, grid, found, expanded, path, diagonals, start, goal, method, reason="found"):
        if not found:
            what = "jump point" if method == "jps" else "cell"
            n = int(expanded)
            blockers = "real and virtual obstacles" if grid.virtual.any() else "obstacles"
            msg = (f"no path exists from {start} to {goal}: the search used up every cell "
                   f"reachable from the start ({n} {what}{'' if n == 1 else 's'} expanded) "
                   f"without reaching the goal; {blockers} close off every route")
            return Plan(False, _EMPTY_PATH, _INF, _INF, _INF, n, "no_path", msg, start, goal,
                        method, 0)
        res = grid.resolution
        length = (len(path) - 1 - diagonals) + diagonals * _SQRT2
        escaped = 0
        if self.on_virtual == "escape":
            escaped = int(grid.virtual[path[:, 0], path[:, 1]].sum())
        path.setflags(write=False)
        p = _plan(True, path, length, length * res, PAPER_COST_SCALE * length, int(expanded),
                  reason, start, goal, method, escaped)
        if self.weights is not None:  # the cost is worked out when first read
            del p.__dict__["cost"]
            p.__dict__["_weights"] = self.weights
        return p


@functools.lru_cache(maxsize=1024)
def _fixed_point_units(n_cells, span):
    """:func:`safenav._kernel.fixed_point_units`, remembered (a study prepares many maps of one size)."""
    from . import _kernel

    return _kernel.fixed_point_units(n_cells, span)


class _Work:
    """The arrays one search writes, and the generation ``stamp`` that says which of their
    entries are valid (see :mod:`safenav._kernel`): ``g``, ``parent``, ``state`` per padded
    cell and the open list's heap and tie stack, which grow when a query needs more.
    """

    __slots__ = ("n", "key", "g", "parent", "state", "stamp", "heap", "stack")

    def __init__(self, n, key, span, margin):
        self.n, self.key = n, key
        self.g = np.empty(n, key)
        self.parent = np.empty(n, np.int32 if n < 2**31 - 1 else np.int64)
        self.state = np.zeros(n, np.int32)
        self.stamp = 0
        cap = max(1024, 4 * span) + margin
        self.heap = [np.empty(cap, key), np.empty(cap, key), np.empty(cap, np.int64)]
        self.stack = [np.empty(256 + margin, key), np.empty(256 + margin, key),
                      np.empty(256 + margin, np.int64)]

    def fits(self, span, margin):
        return (self.heap[0].shape[0] >= max(1024, 4 * span) + margin
                and self.stack[0].shape[0] >= 256 + margin)

    def nbytes(self):
        return sum(a.nbytes for a in (self.g, self.parent, self.state, *self.heap, *self.stack))


#: Work arrays of searches that were dropped, kept for the next search of a map with as
#: many cells (a study or a loop over maps prepares one planner per map): ``state`` needs
#: no clearing, because the arrays keep their ``stamp``.  At most _POOL_SETS sets of at
#: most _POOL_SET_BYTES each.  No lock: :meth:`_Search.__del__` may run inside any
#: allocation (a garbage collection), so the pool only uses list operations that are
#: atomic (``append``, ``pop``, ``remove`` of an object without ``__eq__``).
_POOL = []
_POOL_SETS = 4
_POOL_SET_BYTES = 16 << 20


def _take_work(n, key, span, margin):
    """Work arrays for ``n`` padded cells and keys of type ``key``: pooled ones if any fit."""
    for w in reversed(_POOL[:]):
        if w.n == n and w.key is key and w.fits(span, margin):
            try:
                _POOL.remove(w)
            except ValueError:  # another thread took it first
                continue
            return w
    return _Work(n, key, span, margin)


def _give_back(work):
    """Keep ``work`` for a later search (the newest _POOL_SETS sets are kept)."""
    if work.nbytes() <= _POOL_SET_BYTES:
        _POOL.append(work)
        while len(_POOL) > _POOL_SETS:
            try:
                _POOL.pop(0)
            except IndexError:
                break


def _options(grid, connectivity, corner_cutting, heuristic, weights, on_virtual, method):
    """Validated options: ``(connectivity, corner_cutting, weights, method)``, the method resolved."""
    require_grid(grid)
    if connectivity not in (4, 8) or isinstance(connectivity, bool):
        raise InvalidOptionError(f"connectivity must be 4 or 8, got {connectivity!r}")
    check_choice(heuristic, HEURISTICS, "heuristic")
    if heuristic == "manhattan" and connectivity == 8:
        raise InvalidOptionError("the manhattan heuristic overestimates on an 8-connected grid; "
                                 "use connectivity=4 or the euclidean/octile heuristic")
    check_choice(on_virtual, _ON_VIRTUAL, "on_virtual")
    check_choice(method, METHODS, "method")
    weights = _check_weights(weights, grid.shape)
    why = []
    if connectivity != 8:
        why.append("connectivity=4 (JPS needs the 8-connected grid)")
    if corner_cutting:
        why.append("corner_cutting=True (this JPS's pruning rules assume a diagonal needs "
                   "both orthogonal neighbours free)")
    if weights is not None:
        why.append("weights (JPS needs uniform step costs; weighted grids need A*)")
    if method == "jps" and why:
        raise InvalidOptionError("method='jps' is not valid with " + "; ".join(why)
                                 + ". Use method='astar' or method='auto'.")
    resolved = "astar" if method == "astar" or why else "jps"
    rows, cols = grid.shape
    check_size((rows + 2, cols + 2), what=grid.name or "grid", bytes_per_cell=18)
    return int(connectivity), bool(corner_cutting), weights, resolved


def _new_search(grid, connectivity, corner_cutting, heuristic, weights, on_virtual, method):
    conn, cc, w, resolved = _options(grid, connectivity, corner_cutting, heuristic, weights,
                                     on_virtual, method)
    return _Search(grid, _tables_of(grid), conn, cc, heuristic, w, on_virtual, resolved)


def _one_call(grid, start, goal, connectivity, corner_cutting, heuristic, weights, on_virtual,
              method):
    """One query through the search kept with ``grid`` for these options (made on first use)."""
    if weights is not None or not isinstance(grid, Grid):
        return _new_search(grid, connectivity, corner_cutting, heuristic, weights, on_virtual,
                           method).plan(grid, start, goal)
    tables = _tables_of(grid)
    key = (connectivity, corner_cutting, heuristic, on_virtual, method)
    try:
        search = tables.searches.get(key)
    except TypeError:  # an unhashable option value: let the validation name it
        search = None
        key = None
    if search is None:
        search = _new_search(grid, connectivity, corner_cutting, heuristic, None, on_virtual,
                             method)
        if key is not None and type(connectivity) is int and type(corner_cutting) is bool:
            search = tables.searches.setdefault(key, search)
    if not search.lock.acquire(blocking=False):  # in use by another thread: a private one
        return _new_search(grid, connectivity, corner_cutting, heuristic, None, on_virtual,
                           method).plan(grid, start, goal)
    try:
        return search.plan(grid, start, goal)
    finally:
        search.lock.release()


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
    when a query needs more and is kept (:attr:`work_bytes`).  When a
    planner is dropped, its work arrays (up to 16 MB, the last four sets)
    serve the next planner of a map with as many cells, so a loop over
    maps allocates and clears them once.  The move
    masks and bitsets are computed once per grid and shared by every planner
    of that grid.  A planner answers one query at a time: give each thread
    its own.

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
        conn, cc, w, resolved = _options(grid, connectivity, corner_cutting, heuristic,
                                         weights, on_virtual, method)
        self.grid = grid
        self.connectivity = conn
        self.corner_cutting = cc
        self.heuristic = heuristic
        self.on_virtual = on_virtual
        self.weights = w
        self.method = resolved
        self._search = _Search(grid, _tables_of(grid), conn, cc, heuristic, w, on_virtual,
                               resolved)

    @property
    def work_bytes(self):
        """Bytes held by this planner's work arrays (mask, g, parent, state, open list, bitsets)."""
        return self._search.work_bytes()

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
        return self._search.plan(self.grid, start, goal)

    def plan_many(self, pairs):
        """Answer many ``(start, goal)`` queries on this map, reusing its work arrays."""
        search, grid = self._search, self.grid
        return [search.plan(grid, s, g) for s, g in pairs]


_INF = float("inf")
_SQRT2 = float(np.sqrt(2.0))
_ONE = np.ones(1)
_new = object.__new__


def _weighted_length(path, weights):
    """Sum of the steps of ``path``, each times the weight of the cell it enters."""
    d = np.abs(np.diff(path, axis=0))
    steps = np.where(d[:, 0] & d[:, 1], _SQRT2, 1.0)
    return float(np.sum(steps * weights[path[1:, 0], path[1:, 1]]))


def _found_message(plan):
    """The :attr:`Plan.message` of a path that was found."""
    cells, length, expanded = len(plan.path), plan.length, plan.expanded
    unit = "jump points" if plan.method == "jps" else "cells"
    if expanded == 1:
        unit = unit[:-1]
    msg = (f"path of {cells} cell{'' if cells == 1 else 's'}, length {length:.4g} cells "
           f"({plan.length_m:.4g} m), {expanded} {unit} expanded")
    if plan.escaped:
        msg += f"; {plan.escaped} virtual cells crossed at the ends (on_virtual='escape')"
    return msg


def _plan(found, path, length, length_m, cost, expanded, reason, start, goal, method, escaped):
    """``Plan(...)`` of a found path, for values known to be right, at a third of the cost
    of the frozen ``__init__`` (which goes through ``object.__setattr__`` once per field);
    its ``message`` is written when first read (:meth:`Plan.__getattr__`): one query's
    result on a small map costs about as much as the search itself.
    """
    p = _new(Plan)
    p.__dict__.update(found=found, path=path, length=length, length_m=length_m, cost=cost,
                      expanded=expanded, reason=reason, start=start, goal=goal,
                      method=method, escaped=escaped)
    return p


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
    return _one_call(grid, start, goal, connectivity, corner_cutting, heuristic, weights,
                     on_virtual, "astar")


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
    return _one_call(grid, start, goal, connectivity, corner_cutting, heuristic, weights,
                     on_virtual, method)
