"""The paper's A*, step by step, in plain Python (for teaching).

:func:`paper_astar` follows the numbered steps of the paper's *modified A*
algorithm for safe navigation* literally, with an open list, a closed list
that starts out holding every real and virtual obstacle, the loop over the
neighbours ``Q = 1..8`` of the current node ``S_k``, the costs of
Eqs. (1)-(4) (``F = G + H``, ten times the Euclidean distances) and the
backtracking subroutine from the goal.  :class:`PaperSearch` runs the same
search one Step-7 pick at a time (``.step()`` or a ``for`` loop), and each
:class:`Step` says which node ``S_k`` was picked, its ``F``, ``G`` and ``H``,
the open list with every entry's ``F``, ``G`` and ``H``, the closed list, and
the neighbours placed on the open list (Step 16) or improved (Step 15).

It is slow (a linear scan of the open list in Step 7) and meant for small
grids and for watching the search; :func:`safenav.astar` is the fast planner.
Both always return paths of the same optimal cost.

The neighbours are numbered clockwise from north::

    8 1 2        Q: 1 N, 2 NE, 3 E, 4 SE, 5 S, 6 SW, 7 W, 8 NW
    7 S 3
    6 5 4

Points the paper leaves open are settled like this:

* ``corner_cutting=False`` (default, as in :mod:`safenav.planning.search`): a
  diagonal neighbour counts as inaccessible in Step 10 unless both cells
  beside the diagonal step are free; ``True`` is the paper's literal rule
  (only the neighbour is checked).
* **Exact costs.**  ``F``, ``G`` and ``H`` are compared in the same exact
  fixed-point units as the compiled kernel (a straight step :data:`UNIT`, a
  diagonal :data:`DIAG`, ``DIAG / UNIT`` a convergent of sqrt 2; ``H``
  rounded to a unit), so values that are mathematically equal compare equal.
  The numbers reported (``Step.F`` ...) are the paper's floats, ten times the
  lengths.
* **Ties.**  Among open nodes of equal ``F`` Step 7 picks the larger ``G``
  (the node nearer the goal), as :mod:`safenav.planning.search` does.  Among nodes
  equal in both, it picks the one placed on the open list (Step 16) or last
  improved (Step 15) **most recently**: last in, first out.  The compiled
  kernel agrees on ``F`` then ``G``, but its choice among nodes equal in both
  depends on where they sit in its heap and tie stack (LIFO only for the
  stack), so the two can return different paths of the same cost exactly
  when such a tie comes up.  :attr:`Step.ties` counts them at each pick,
  and when no pick of a search had one both expand the same nodes in the
  same order and return the same path (tests/test_stepwise.py checks this
  on 1,000 random grids).
"""

import math
from dataclasses import dataclass, field, replace

import numpy as np

from .._shared.values import fields_equal, fields_hash
from ..errors import InvalidOptionError, InvalidQueryError
from ..maps.grid import require_grid
from ..planning.search import HEURISTICS

__all__ = [
    "DIAG",
    "HEURISTICS",
    "NEIGHBOURS",
    "UNIT",
    "OpenEntry",
    "PaperResult",
    "PaperSearch",
    "Step",
    "backtrack",
    "check_against_astar",
    "paper_astar",
    "paper_steps",
]

#: ``(d_row, d_col)`` of the neighbours Q = 1..8 (clockwise from north).
NEIGHBOURS = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))
#: Exact integer cost of a straight step (``q`` of the convergent ``p / q`` of sqrt 2).
UNIT = 627013566048
#: Exact integer cost of a diagonal step (``p``: ``|p - q sqrt 2| < 1 / (2 sqrt 2 q)``).
DIAG = 886731088897
# HEURISTICS (the names PaperSearch accepts; a callable is accepted too) is the planner's one table.
_SCALE = 10.0  # the paper's costs are ten times the distances, Eqs. (3) and (4)
_R2 = _SCALE * math.sqrt(2.0)


def _distance(a, b):
    """Eq. (3)/(4): ``10 * sqrt((x_a - x_b)^2 + (y_a - y_b)^2)``."""
    return _SCALE * math.hypot(a[0] - b[0], a[1] - b[1])


def _h_exact(kind, dr, dc):
    """The heuristic in :data:`UNIT` (exactly rounded) and in paper units."""
    if kind == "euclidean":
        m = dr * dr + dc * dc
        return (math.isqrt(4 * UNIT * UNIT * m) + 1) // 2, _SCALE * math.sqrt(m)
    lo, hi = min(dr, dc), max(dr, dc)
    if kind == "octile":
        return UNIT * hi + (DIAG - UNIT) * lo, _SCALE * hi + (_R2 - _SCALE) * lo
    if kind == "manhattan":
        return UNIT * (dr + dc), _SCALE * (dr + dc)
    return 0, 0.0


@dataclass(frozen=True)
class OpenEntry:
    """One node on the open list: its costs (paper units) and its ``prev``."""

    node: tuple
    F: float
    G: float
    H: float
    parent: tuple


@dataclass(frozen=True)
class Step:
    """One Step-7 pick of :class:`PaperSearch`.

    Attributes
    ----------
    k : int
        The pick's number (1 for the start).
    node : (int, int)
        ``S_k``, the open node of smallest ``F`` (ties: see the module).
    F, G, H : float
        Its costs in the paper's units (10 per straight step).
    parent : (int, int) or None
        ``prev(S_k)`` (None for the start).
    goal : bool
        ``S_k`` is the goal (Step 8: the search ends with Step 17).
    added : tuple of (int, int)
        Neighbours placed on the open list in Step 16, in the order Q = 1..8.
    updated : tuple of (int, int)
        Open neighbours whose ``F`` Step 15 lowered (a shorter way via ``S_k``).
    ties : int
        Other open nodes that had exactly the same ``F`` and ``G`` as ``S_k``
        when it was picked (0: the pick was forced).
    open : tuple of OpenEntry or None
        The open list after the step, in the order Step 7 would pick them
        (None with ``detail=False``).
    closed : tuple of (int, int) or None
        ``S_1 .. S_k``: the nodes closed by Step 7 so far.  The obstacles and
        virtual obstacles put on the closed list in Step 4 are not repeated
        (:attr:`PaperSearch.closed_at_start` counts them).
    """

    k: int
    node: tuple
    F: float
    G: float
    H: float
    parent: tuple
    goal: bool
    added: tuple
    updated: tuple
    ties: int
    open: tuple = field(repr=False, default=None)
    closed: tuple = field(repr=False, default=None)

    def open_table(self):
        """The open list after this step as a :class:`pandas.DataFrame` (pick order)."""
        import pandas as pd

        rows = [{"node": e.node, "F": e.F, "G": e.G, "H": e.H, "prev": e.parent}
                for e in (self.open or ())]
        return pd.DataFrame(rows, columns=["node", "F", "G", "H", "prev"])


@dataclass(frozen=True)
class PaperResult:
    """What :func:`paper_astar` found, and how.

    Attributes
    ----------
    found : bool
    path : ndarray of int, shape (n, 2)
        ``(row, col)`` from start to goal; ``(0, 2)`` when no path exists.
    cost : float
        ``G(goal)`` in the paper's units (10 per straight step); ``inf``
        when not found.
    length : float
        ``cost / 10``: the length in cells.
    expanded : int
        Nodes picked in Step 7 (the goal included).
    reason : str
        ``"found"``, ``"start_is_goal"`` or ``"no_path"``.
    trace : list of dict
        One row per Step 7 pick (empty unless ``record=True``): ``step``
        (k), ``node`` (S_k), ``G``, ``H``, ``F``, ``open`` (size of the open
        list after the step), ``added`` and ``updated`` (neighbours placed on
        the open list in Step 16 or improved in Step 15).
    closed_at_start : int
        Obstacle and virtual cells put on the closed list in Step 4.
    ties : int
        Step-7 picks at which another open node had the same ``F`` and ``G``
        (where :func:`safenav.astar` may choose differently).
    """

    found: bool
    path: np.ndarray = field(repr=False)
    cost: float
    length: float
    expanded: int
    reason: str
    trace: list = field(repr=False)
    closed_at_start: int = 0
    ties: int = 0

    # by value (np.array_equal on the path); hash() raises TypeError naming the trace (a list)
    __eq__ = fields_equal
    __hash__ = fields_hash

    def table(self):
        """The trace as a :class:`pandas.DataFrame` indexed by step."""
        import pandas as pd

        cols = ["step", "node", "G", "H", "F", "open", "added", "updated"]
        return pd.DataFrame(self.trace, columns=cols).set_index("step")


def backtrack(prev, start, goal):
    """The paper's backtracking subroutine (Steps 1-5 of section B).

    ``P_0 = G``; while ``P_n`` is not the source, ``P_{n+1} = prev(P_n)``.
    Returns the cells from start to goal.

    Examples
    --------
    >>> backtrack({(0, 1): (0, 0), (0, 2): (0, 1)}, (0, 0), (0, 2))
    [(0, 0), (0, 1), (0, 2)]
    """
    p = [goal]                       # Step 1: P_0 = G, n = 0
    while p[-1] != start:            # Step 2: P_n = S ? go to Step 5
        p.append(prev[p[-1]])        # Step 3: P_{n+1} = prev(P_n); Step 4: n = n + 1
    return p[::-1]                   # Step 5: stop


class PaperSearch:
    """The paper's modified A* (Steps 1-18), one Step-7 pick at a time.

    Parameters
    ----------
    grid : Grid
        The map of Steps 1-2: real obstacles and the virtual cells already
        placed (``safenav.inflate(grid, layers=k)``).
    start, goal : (int, int), optional
        Default the grid's own (codes -1 and -2).
    corner_cutting : bool
        As in :func:`safenav.astar` (default False; True is the literal rule).
    heuristic : {"euclidean", "octile", "manhattan", "zero"} or callable
        ``H`` of Eq. (4): the paper's ``"euclidean"`` (default), or a
        function ``h(cell, goal)`` returning paper units (10 per cell), for
        experiments with other, possibly inadmissible, heuristics.  A
        callable's ``F`` is compared in floating point.
    detail : bool
        Put the open and closed lists into every :class:`Step` (default
        True; False is faster on large maps).

    Attributes
    ----------
    start, goal : (int, int)
    done : bool
        The search has ended (goal picked, or the open list is empty).
    closed_at_start : int
        Obstacle and virtual cells put on the closed list in Step 4.

    Raises
    ------
    InvalidQueryError
        For a missing start or goal, or one on a real or virtual obstacle
        (Step 4 would have put it on the closed list).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0],
    ...                         [ 1, 1, 0],
    ...                         [-2, 0, 0]])
    >>> search = PaperSearch(g)
    >>> s = search.step()
    >>> s.k, s.node, s.F, s.G, s.H, s.added
    (1, (0, 0), 20.0, 0.0, 20.0, ((0, 1),))
    >>> [(e.node, e.F, e.G, e.H) for e in s.open]
    [((0, 1), 32.3606797749979, 10.0, 22.360679774997898)]
    >>> [s.node for s in search][-1]      # the remaining picks
    (2, 0)
    >>> r = search.result()
    >>> r.path.tolist(), r.cost
    ([[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 1], [2, 0]], 60.0)
    """

    def __init__(self, grid, start=None, goal=None, *, corner_cutting=False,
                 heuristic="euclidean", detail=True):
        require_grid(grid)
        if not callable(heuristic) and heuristic not in HEURISTICS:
            raise InvalidOptionError(f"heuristic must be one of {', '.join(map(repr, HEURISTICS))} "
                                     f"or a function h(cell, goal), got {heuristic!r}")
        start = grid.check_endpoint(grid.start if start is None else start, "start")
        goal = grid.check_endpoint(grid.goal if goal is None else goal, "goal")
        for cell, what in ((start, "start"), (goal, "goal")):
            if grid.virtual[cell]:
                raise InvalidQueryError(f"{what} {cell} is on a virtual obstacle; Step 4 puts it "
                                        "on the closed list. Use fewer layers.")
        self.grid, self.start, self.goal = grid, start, goal
        self.corner_cutting, self.heuristic, self.detail = bool(corner_cutting), heuristic, detail
        # Steps 1-2: the map with walkable nodes, obstacles '1' and virtual obstacles '2'.
        self._blocked = grid.blocked
        # Step 3: empty open and closed lists.
        # open: node -> [F key, G key, order, straight steps, diagonal steps, H]
        self._open, self._prev, self._picked = {}, {}, []
        # Step 4: non-walkable and virtual nodes on the closed list; the start on the open list.
        self._closed = set(map(tuple, np.argwhere(self._blocked).tolist()))
        self.closed_at_start = len(self._closed)
        hk, hv = self._h(start)
        self._open[start] = [hk, 0, 0, 0, 0, hv]
        self._order = 1
        self._ties = 0
        self._end = None
        # Step 5: is the goal on the open list?  (only when start == goal)
        if goal in self._open:
            self._end = "start_is_goal"

    @property
    def done(self):
        """Whether the search has ended (goal picked or open list empty)."""
        return self._end is not None

    def _h(self, cell):
        dr, dc = abs(cell[0] - self.goal[0]), abs(cell[1] - self.goal[1])
        if callable(self.heuristic):
            value = self.heuristic(cell, self.goal)
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise TypeError(f"the heuristic returned {value!r} for {cell}; it must return "
                                "a number (paper units, 10 per cell)") from None
            return value, value
        return _h_exact(self.heuristic, dr, dc)

    def _g(self, straight, diagonal):
        return _SCALE * straight + _R2 * diagonal

    def _entry(self, node, e):
        g = self._g(e[3], e[4])
        return OpenEntry(node, g + e[5], g, e[5], self._prev.get(node))

    def _key(self, e):
        # smallest F, then largest G, then the most recently opened or improved
        return (e[0], -e[1], -e[2])

    def open_list(self):
        """The open list now, as :class:`OpenEntry` in the order Step 7 would pick them."""
        items = sorted(self._open.items(), key=lambda item: self._key(item[1]))
        return tuple(self._entry(n, e) for n, e in items)

    def closed_list(self):
        """``S_1 .. S_k``: the nodes closed by Step 7 so far (obstacles excluded)."""
        return tuple(self._picked)

    def step(self):
        """Carry out one Step-7 pick and the Steps 8-16 that follow it.

        Returns
        -------
        Step or None
            The pick; None once the search has ended (:attr:`done`).
        """
        if self._end is not None:
            return None
        if not self._open:
            self._end = "no_path"
            return None
        # Steps 6-7: the open node of smallest F = G + H becomes S_k; onto the closed list.
        sk = min(self._open, key=lambda n: self._key(self._open[n]))
        e = self._open.pop(sk)
        ties = sum(1 for o in self._open.values() if o[0] == e[0] and o[1] == e[1])
        self._ties += ties > 0
        self._closed.add(sk)
        self._picked.append(sk)
        added, updated = [], []
        # Step 8: S_k is the goal?  Then backtrack (Step 17).
        if sk != self.goal:
            self._expand(sk, e, added, updated)
            # Step 13: Close = Close U {S_k}, Open = Open - {S_k} (done in Step 7); go to Step 7.
        else:
            self._end = "found"
        g = self._g(e[3], e[4])
        step = Step(len(self._picked), sk, g + e[5], g, e[5], self._prev.get(sk), sk == self.goal,
                    tuple(added), tuple(updated), ties)
        if self.detail:
            step = replace(step, open=self.open_list(), closed=self.closed_list())
        if self._end is None and not self._open:
            self._end = "no_path"
        return step

    def _expand(self, sk, e, added, updated):
        rows, cols = self._blocked.shape
        blocked, closed, open_list = self._blocked, self._closed, self._open
        # Steps 9-12: Q = 1..8
        for dr, dc in NEIGHBOURS:
            q = (sk[0] + dr, sk[1] + dc)
            # Step 10: Q in close list, obstacle list or virtual list?  Then Step 11.
            if not (0 <= q[0] < rows and 0 <= q[1] < cols) or q in closed:
                continue
            if dr and dc and not self.corner_cutting and (blocked[sk[0] + dr, sk[1]]
                                                          or blocked[sk[0], sk[1] + dc]):
                continue
            diag = bool(dr and dc)
            straight, diagonal = e[3] + (not diag), e[4] + diag      # Eqs. (2), (3)
            g_new = UNIT * straight + DIAG * diagonal
            if q in open_list:                                       # Step 14
                entry = open_list[q]
                if g_new < entry[1]:                                 # Step 15: update F(n)
                    if callable(self.heuristic):
                        entry[0] = self._g(straight, diagonal) + entry[5]
                    else:
                        entry[0] = g_new + (entry[0] - entry[1])
                    entry[1:5] = [g_new, self._order, straight, diagonal]
                    self._order += 1
                    self._prev[q] = sk
                    updated.append(q)
            else:                                                    # Step 16: onto the open list
                hk, hv = self._h(q)                                  # Eq. (4)
                fk = self._g(straight, diagonal) + hk if callable(self.heuristic) else g_new + hk
                open_list[q] = [fk, g_new, self._order, straight, diagonal, hv]
                self._order += 1
                self._prev[q] = sk
                added.append(q)

    def __iter__(self):
        return self

    def __next__(self):
        step = self.step()
        if step is None:
            raise StopIteration
        return step

    def run(self):
        """Carry out every remaining pick; return them as a list of :class:`Step`."""
        return list(self)

    @property
    def open_size(self):
        """Nodes on the open list now."""
        return len(self._open)

    def result(self, trace=None):
        """The :class:`PaperResult` (runs the search to its end first).

        ``trace`` is the list of trace rows to attach (see :func:`paper_astar`).
        """
        for _ in self:
            pass
        trace = [] if trace is None else trace
        if self._end == "start_is_goal":
            return PaperResult(True, np.array([self.start], dtype=np.int64), 0.0, 0.0, 0,
                               "start_is_goal", trace, self.closed_at_start, 0)
        n = len(self._picked)
        if self._end == "found":
            path = np.array(backtrack(self._prev, self.start, self.goal), dtype=np.int64)
            d = np.abs(np.diff(path, axis=0))
            diagonal = int(np.count_nonzero(d[:, 0] & d[:, 1]))
            cost = self._g(len(path) - 1 - diagonal, diagonal)
            return PaperResult(True, path, cost, cost / _SCALE, n, "found", trace,
                               self.closed_at_start, self._ties)
        return PaperResult(False, np.zeros((0, 2), dtype=np.int64), math.inf, math.inf, n,
                           "no_path", trace, self.closed_at_start, self._ties)


def paper_steps(grid, start=None, goal=None, **options):
    """The picks of the paper's search as a generator of :class:`Step`.

    ``options`` are those of :class:`PaperSearch`.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, -2]])
    >>> [(s.node, s.F) for s in paper_steps(g)]
    [((0, 0), 20.0), ((0, 1), 20.0), ((0, 2), 20.0)]
    """
    yield from PaperSearch(grid, start, goal, **options)


def paper_astar(grid, start=None, goal=None, *, corner_cutting=False, record=True,
                heuristic="euclidean"):
    """Run the paper's modified A* (Steps 1-18) literally on ``grid``.

    Parameters
    ----------
    grid : Grid
        The map of Steps 1-2: real obstacles and the virtual cells already
        placed (``safenav.inflate(grid, layers=k)``).
    start, goal : (int, int), optional
        Default the grid's own (codes -1 and -2).
    corner_cutting : bool
        As in :func:`safenav.astar` (default False; True is the literal rule).
    record : bool
        Keep the step-by-step trace.
    heuristic : str or callable
        As for :class:`PaperSearch`.

    Returns
    -------
    PaperResult

    Raises
    ------
    InvalidQueryError
        For a missing start or goal, or one on a real or virtual obstacle
        (Step 4 would have put it on the closed list).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0],
    ...                         [ 1, 1, 0],
    ...                         [-2, 0, 0]])
    >>> r = paper_astar(g)
    >>> r.path.tolist(), r.cost
    ([[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 1], [2, 0]], 60.0)
    >>> first = r.trace[0]
    >>> first["node"], first["G"], first["H"], first["F"], first["added"]
    ((0, 0), 0.0, 20.0, 20.0, ((0, 1),))
    """
    search = PaperSearch(grid, start, goal, corner_cutting=corner_cutting, heuristic=heuristic,
                         detail=False)
    if not record:
        return search.result()
    trace = [{"step": s.k, "node": s.node, "G": s.G, "H": s.H, "F": s.F,
              "open": search.open_size, "added": s.added, "updated": s.updated} for s in search]
    return search.result(trace)


def check_against_astar(rng, n=50, shape=(12, 12), density=0.25, *, layers=0,
                        corner_cutting=False, method="astar"):
    """Run :func:`paper_astar` and :func:`safenav.shortest_path` on ``n`` random maps.

    Each map has obstacles with probability ``density`` per cell, ``layers``
    rings of virtual obstacles, and a start and goal drawn among its free
    cells (maps with fewer than two free cells are redrawn).

    Parameters
    ----------
    rng : numpy.random.Generator
        The only source of randomness.
    n : int
    shape : (int, int)
    density : float
    layers : int
    corner_cutting : bool
    method : str
        The method of :func:`safenav.shortest_path` to compare with (default
        plain A*, the paper's algorithm).

    Returns
    -------
    pandas.DataFrame
        One row per map: ``found``, ``cost_stepwise``, ``cost_astar``,
        ``agree`` (same ``found`` and costs within 1e-9), ``ties`` (picks
        with an ``F``-and-``G`` tie in the stepwise search) and
        ``same_path``.

    Examples
    --------
    >>> import numpy as np
    >>> t = check_against_astar(np.random.default_rng(0), n=5)
    >>> bool(t["agree"].all())
    True
    """
    import pandas as pd

    from ..maps.grid import Grid
    from ..maps.inflation import inflate
    from ..planning.search import shortest_path

    rows = []
    while len(rows) < n:
        grid = inflate(Grid(rng.random(shape) < density), layers=layers)
        free = np.argwhere(grid.free)
        if len(free) < 2:
            continue
        s, g = (tuple(int(v) for v in free[i]) for i in rng.choice(len(free), 2, replace=False))
        slow = paper_astar(grid, s, g, corner_cutting=corner_cutting, record=False)
        fast = shortest_path(grid, s, g, corner_cutting=corner_cutting, method=method)
        agree = slow.found == fast.found and (not slow.found or abs(slow.cost - fast.cost) <= 1e-9)
        rows.append({"start": s, "goal": g, "found": slow.found, "cost_stepwise": slow.cost,
                     "cost_astar": fast.cost, "agree": bool(agree), "ties": slow.ties,
                     "same_path": bool(np.array_equal(slow.path, fast.path))})
    return pd.DataFrame(rows)
