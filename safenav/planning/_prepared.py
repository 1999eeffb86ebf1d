"""What a search keeps of a map between queries (private to :mod:`safenav.planning.search`).

* :class:`MapTables` -- per grid, the same for every query and cheap to keep:
  the legal-move masks per diagonal policy and the JPS
  bitsets; found with :func:`tables_of`, kept while the grid's arrays live.
  The larger things of a map (the one-call searches, the escape search's
  tables, the obstacle rings) are in the byte-bounded
  :data:`safenav.planning._memo.MEMO`, under the map's key.
* :class:`PreparedSearch` -- a map prepared for one set of options, with
  its kernel and work arrays; ``plan`` answers one query.
* :class:`WorkArrays` -- ``g``, ``parent``, ``state``, the open list and the
  generation ``stamp``, owned by one search.
"""

import functools
import importlib.util
import sys
import threading
import weakref

import numpy as np

from ..errors import InvalidQueryError
from ._memo import MEMO
from ._tables import H_EUCLIDEAN, H_MANHATTAN, H_OCTILE, H_ZERO, move_masks_numpy
from ._twin import astar_twin
from .plan import EMPTY_PATH, Plan, found_plan

__all__ = [
    "MAPS",
    "NUMPY_FIRST_CELLS",
    "SMALL_CELLS",
    "MapTables",
    "PreparedSearch",
    "WorkArrays",
    "clear",
    "fixed_point_units",
    "grown",
    "is_small",
    "kernels_loaded",
    "numba_available",
    "tables_of",
]

_INF = float("inf")
_SQRT2 = float(np.sqrt(2.0))
_ONE = np.ones(1)


#: Grids of at most this many cells are small: ``method="auto"`` runs A* on them (JPS
#: saves nothing there), and the pure-Python twin of the A* kernel serves them until the
#: compiled kernels are loaded (importing numba takes longer than the whole search).
SMALL_CELLS = 128 * 128


#: Maps of at most this many padded cells get their masks and JPS bitsets from NumPy
#: (10-30 ms at 512 x 512) while the compiled builders are not loaded yet (loading one
#: costs about 0.3 s from the cache, a second or more to compile); larger ones always
#: from the compiled builders.
NUMPY_FIRST_CELLS = 1 << 21


def _numpy_tables(cells, loaded):
    """Whether to build a map's tables with NumPy: ``loaded`` says if the compiled builder is."""
    return not numba_available() or (cells <= NUMPY_FIRST_CELLS and not loaded())


def _masks_loaded():
    kernel = sys.modules.get("safenav.planning._kernel")
    return kernel is not None and kernel.masks_compiled()


def _bits_loaded():
    jps = sys.modules.get("safenav.planning._jps")
    return jps is not None and jps.tables_compiled()


def is_small(shape):
    """Whether a grid of ``shape`` is small (see :data:`SMALL_CELLS`)."""
    return shape[0] * shape[1] <= SMALL_CELLS


@functools.lru_cache(maxsize=1)
def numba_available():
    """Whether numba can be imported (found without importing it)."""
    return importlib.util.find_spec("numba") is not None


def kernels_loaded():
    """Whether this process has loaded a compiled A* kernel already."""
    kernel = sys.modules.get("safenav.planning._kernel")
    return kernel is not None and bool(kernel.astar_kernel.signatures)


# ------------------------------------------------------------ per-map memo
class MapTables:
    """What a search needs of one map, is the same for every query and is cheap to
    keep: the legal-move masks per diagonal policy and the JPS bitsets.  ``key`` names
    the map's entries in :data:`safenav.planning._memo.MEMO`.  Holds no reference to the
    grid or its arrays (it is kept alive by them, see :func:`tables_of`).
    """

    def __init__(self, occ, virt, key):
        self.occ = weakref.ref(occ)
        self.virt = weakref.ref(virt)
        self.key = key
        rows, cols = occ.shape
        self.rows_p, self.cols_p = rows + 2, cols + 2
        self.masks = {}
        self.bits = {}  # diagonal policy -> JPS stop bitsets
        self.lock = threading.Lock()

    def memo(self, item, make):
        """``make()``'s ``(value, nbytes)`` for this map, kept in the bounded memo; returns the value."""
        value = MEMO.get((self.key, item))
        if value is None:
            value, nbytes = make()
            MEMO.put((self.key, item), value, nbytes)
        return value

    def mask(self, grid, diagonal):
        m = self.masks.get(diagonal)
        if m is None:
            if is_small(grid.shape) or _numpy_tables(self.rows_p * self.cols_p, _masks_loaded):
                m = move_masks_numpy(~(grid.occupied | grid.virtual), diagonal=diagonal)
            else:
                from . import _kernel

                m = _kernel.layer_masks(grid.occupied, grid.virtual, diagonal=diagonal)
            m = self.masks.setdefault(diagonal, m)
        return m

    def jps_bits(self, grid, diagonal="if_both_free"):
        """The JPS stop bitsets of the move mask of ``diagonal`` ("if_both_free" or "always")."""
        bits = self.bits.get(diagonal)
        if bits is None:
            from . import _jps

            cells = self.rows_p * self.cols_p
            compiled = cells > _jps.NUMPY_TABLE_CELLS and not _numpy_tables(cells, _bits_loaded)
            bits = _jps.jps_tables(self.mask(grid, diagonal), self.rows_p, self.cols_p,
                                   compiled=compiled, corner_cutting=diagonal == "always")
            bits = self.bits.setdefault(diagonal, bits)
        return bits


MAPS = {}
_MAPS_LOCK = threading.RLock()


def _forget(key, tables):
    with _MAPS_LOCK:
        if MAPS.get(key) is tables:
            del MAPS[key]
            MEMO.drop_map(key)


def clear():
    """Forget every map's tables and everything in the memo (live planners keep theirs)."""
    with _MAPS_LOCK:
        MAPS.clear()
        MEMO.clear()
    fixed_point_units.cache_clear()


def tables_of(grid):
    """The :class:`MapTables` of ``grid``, made on first use.

    Kept in a module dictionary keyed by the identity of the grid's two
    read-only layers (``occupied`` and ``virtual``; a :class:`Grid` never
    shares them with another grid, and cannot carry attributes or weak
    references itself), and dropped by a weakref finalizer when either layer
    is garbage-collected, so the memory goes with the grid.
    """
    occ, virt = grid.occupied, grid.virtual
    key = (id(occ), id(virt))
    t = MAPS.get(key)
    if t is not None and t.occ() is occ and t.virt() is virt:
        return t
    with _MAPS_LOCK:
        t = MAPS.get(key)
        if t is None or t.occ() is not occ or t.virt() is not virt:
            MEMO.drop_map(key)  # entries of a dead map whose arrays had these ids
            t = MAPS[key] = MapTables(occ, virt, key)
            for layer in (occ, virt):
                weakref.finalize(layer, _forget, key, t).atexit = False
    return t


# ------------------------------------------------------------------ search
class PreparedSearch:
    """A prepared search: options, map tables and work arrays, without the grid.

    :class:`Planner` wraps one; :func:`astar` and :func:`shortest_path`
    keep one per set of options with the map's tables.  Not for two threads
    at once (``lock`` guards the one-call searches).
    """

    def __init__(self, grid, tables, diagonal, heuristic, weights, on_virtual, method):
        self.tables = tables
        self.diagonal = diagonal
        # the older names of the policy (the escape search reads them)
        self.connectivity = 4 if diagonal == "never" else 8
        self.corner_cutting = diagonal in ("always", "if_one_free")
        self.heuristic = heuristic
        self.on_virtual = on_virtual
        self.weights = weights
        self.method = method
        self.lock = threading.Lock()
        rows_p, cols_p = tables.rows_p, tables.cols_p
        self.rows_p, self.cols_p = rows_p, cols_p
        self.small = is_small(grid.shape)
        hk = {"zero": H_ZERO, "euclidean": H_EUCLIDEAN, "octile": H_OCTILE,
              "manhattan": H_MANHATTAN}
        # JPS searches with the octile heuristic (the exact obstacle-free distance: the same
        # optimal length, far fewer expansions) unless asked for none at all
        if method == "jps":
            self.hkind = H_ZERO if heuristic == "zero" else H_OCTILE
        else:
            self.hkind = hk[heuristic]
        self.mask = tables.mask(grid, diagonal)
        n = rows_p * cols_p
        if weights is None:
            self.w = _ONE
            self.unit, self.diag = fixed_point_units(n, rows_p + cols_p)
            key = np.int64
        else:
            wp = np.ones((rows_p, cols_p))
            wp[1:-1, 1:-1] = weights
            self.w = wp.ravel()
            self.unit, self.diag = 1.0, _SQRT2
            key = np.float64
        self.margin = 16  # free entries the kernel keeps for one expansion's pushes
        self.key = key
        self.bits = self.buf = None
        self.cc = diagonal == "always"  # JPS: the corner-cutting rules
        self.work = None  # on grids the twin may serve: made on the first compiled search
        self.twin_args = None  # (mask, weights) as lists, for the twin
        if method == "jps":
            from . import _jps

            self.jps = _jps
            self.bits = tables.jps_bits(grid, diagonal)
            self.margin = _jps.jps_margin(rows_p, cols_p)
            self.buf = np.empty(3 * self.margin, np.int64)
        if method == "jps" or not (self.small or not numba_available()):
            self.work = WorkArrays(n, key, rows_p + cols_p, self.margin)

    def nbytes(self):
        """Bytes this search holds beyond its map's tables (what the memo counts)."""
        n = 0 if self.work is None else self.work.nbytes()
        if self.buf is not None:
            n += self.buf.nbytes
        if self.twin_args is not None:
            n += 8 * sum(len(a) for a in self.twin_args if a is not None)
        return n

    def work_bytes(self):
        w = self.work
        arrays = [self.mask]
        if w is not None:
            arrays += [w.g, w.parent, w.state, *w.heap, *w.stack]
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
        def make():
            from ..maps.inflation import obstacle_distance

            rings = obstacle_distance(grid, metric="chebyshev")
            return rings, rings.nbytes

        d = self.tables.memo("rings", make)[cell]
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
        if self.method == "astar" and (not numba_available()
                                       or (self.small and not kernels_loaded())):
            return self.twin_plan(grid, s, t, start, goal)
        from . import _kernel

        if self.work is None:
            n = self.rows_p * self.cols_p
            self.work = WorkArrays(n, self.key, self.rows_p + self.cols_p, self.margin)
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
                    hf, hg, hn, sf, sg, sn, self.buf, resume, self.cc)
            else:
                status, size, ssize, expanded, path, diagonals = _kernel.astar_kernel(
                    mask, self.w, self.weights is not None, self.cols_p, s, t, self.hkind,
                    self.unit, self.diag, work.g, work.parent, work.state, work.stamp,
                    hf, hg, hn, sf, sg, sn, resume)
            if status != 2:
                break
            # the open list is full: enlarge it, keep its entries, carry on
            work.heap = grown(work.heap, size)
            work.stack = grown(work.stack, ssize)
            resume = (size, ssize, expanded)
        return self.result(grid, status == 1, expanded, path, diagonals, start, goal, self.method)

    def twin_plan(self, grid, s, t, start, goal):
        """:meth:`plan` by :func:`safenav.planning._twin.astar_twin` (no compiler)."""
        args = self.twin_args
        if args is None:
            args = (self.mask.tolist(), None if self.weights is None else self.w.tolist())
            if self.small:  # a few list entries per cell: kept for small grids only
                self.twin_args = args
        found, expanded, path, diagonals = astar_twin(
            args[0], args[1], self.cols_p, s, t, self.hkind, self.unit, self.diag)
        return self.result(grid, found, expanded, path, diagonals, start, goal, "astar")

    def escape(self, grid, s, t, start, goal):
        def make():
            from ..maps.inflation import obstacle_distance

            rows_p, cols_p = self.rows_p, self.cols_p
            cls = np.zeros((rows_p, cols_p), np.uint8)
            cls[1:-1, 1:-1] = np.where(grid.occupied, 0, np.where(grid.virtual, 2, 1))
            dist = np.zeros((rows_p, cols_p))
            dist[1:-1, 1:-1] = obstacle_distance(grid, metric="euclidean")
            return (cls.ravel(), dist.ravel()), cls.nbytes + dist.nbytes

        from ._escape import escape_kernel

        cls, dist = self.tables.memo("escape", make)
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
            return Plan(False, EMPTY_PATH, _INF, _INF, _INF, n, "no_path", msg, start, goal,
                        method, 0)
        res = grid.resolution
        length = (len(path) - 1 - diagonals) + diagonals * _SQRT2
        escaped = 0
        if self.on_virtual == "escape":
            escaped = int(grid.virtual[path[:, 0], path[:, 1]].sum())
        path.setflags(write=False)
        return found_plan(path, length, length * res, int(expanded), reason, start, goal, method,
                          escaped, self.weights)


@functools.lru_cache(maxsize=1024)
def fixed_point_units(n_cells, span):
    """:func:`safenav.planning._tables.fixed_point_units`, remembered (a study prepares many maps of one size)."""
    from . import _tables

    return _tables.fixed_point_units(n_cells, span)


class WorkArrays:
    """The arrays one search writes, and the generation ``stamp`` that says which of their
    entries are valid (see :mod:`safenav.planning._kernel`): ``g``, ``parent``, ``state`` per padded
    cell and the open list's heap and tie stack, which grow when a query needs more.
    """

    __slots__ = ("g", "heap", "key", "n", "parent", "stack", "stamp", "state")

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


def grown(arrays, keep):
    """The open-list arrays ``arrays`` at twice their size, first ``keep`` entries kept."""
    out = []
    for a in arrays:
        b = np.empty(2 * a.shape[0], a.dtype)
        b[:keep] = a[:keep]
        out.append(b)
    return out
