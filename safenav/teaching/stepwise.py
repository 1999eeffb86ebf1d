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

* ``diagonal="if_both_free"`` (default, as in :mod:`safenav.planning.search`):
  a diagonal neighbour counts as inaccessible in Step 10 unless both cells
  beside the diagonal step are free; ``"always"`` is the paper's literal rule
  (only the neighbour is checked), ``"if_one_free"`` and ``"never"`` the
  other policies of :mod:`safenav.planning.diagonal` (one rule, shared with
  the compiled planner).
* **Other algorithms.**  ``algorithm=`` changes what Step 7 minimises
  (:data:`ALGORITHMS`: Dijkstra, weighted A*, greedy best-first), and
  :class:`safenav.teaching.bidirectional.BidirectionalSearch` runs A* from
  both ends; :meth:`PaperSearch.plot` draws any step on the grid.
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
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from .._shared.checks import check_number
from .._shared.values import fields_equal, fields_hash
from ..errors import InvalidOptionError, InvalidQueryError, check_choice
from ..maps.grid import require_grid
from ..planning.diagonal import diagonal_allowed, resolve_diagonal
from ..planning.search import HEURISTICS

__all__ = [
    "ALGORITHMS",
    "DIAG",
    "HEURISTICS",
    "NEIGHBOURS",
    "UNIT",
    "ClosedList",
    "OpenEntry",
    "PaperResult",
    "PaperSearch",
    "Step",
    "algorithm_label",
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
#: The teaching algorithms: name -> (label, whether it always returns a shortest path).
#: Step 7 picks the open node of smallest priority ``F``: ``G + H`` (A*), ``G``
#: (Dijkstra), ``G + w H`` (weighted A*, ``weight=w``), ``H`` (greedy best-first);
#: bidirectional A* (:class:`safenav.teaching.bidirectional.BidirectionalSearch`) runs
#: an A* from each end and stops when no shorter meeting is possible.
ALGORITHMS = {
    "astar": ("A*", True),
    "dijkstra": ("Dijkstra", True),
    "weighted_astar": ("weighted A*", False),
    "greedy": ("greedy best-first", False),
    "bidirectional": ("bidirectional A*", True),
}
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


def _r(x):
    """A cost as printed by the reprs: two decimals (the values themselves stay exact)."""
    return "None" if x is None else repr(round(float(x), 2))


@dataclass(frozen=True, repr=False)
class OpenEntry:
    """One node on the open list: its costs (paper units) and its ``prev``.

    Its repr rounds the costs to two decimals; the attributes are exact.

    Examples
    --------
    >>> OpenEntry((0, 1), 32.3606797749979, 10.0, 22.360679774997898, (0, 0))
    OpenEntry(node=(0, 1), F=32.36, G=10.0, H=22.36, parent=(0, 0))
    """

    node: tuple
    F: float
    G: float
    H: float
    parent: tuple

    def __repr__(self):
        return (f"OpenEntry(node={self.node}, F={_r(self.F)}, G={_r(self.G)}, H={_r(self.H)}, "
                f"parent={self.parent})")


class ClosedList(tuple):
    """``S_1 .. S_k``, the nodes Step 7 closed, in pick order (a tuple of ``(row, col)``).

    Examples
    --------
    >>> ClosedList([(0, 0), (0, 1)])
    ClosedList(2 nodes: S_1=(0, 0), S_2=(0, 1))
    """

    __slots__ = ()

    def __repr__(self):
        shown = ", ".join(f"S_{i}={n}" for i, n in enumerate(self[:8], 1))
        more = f", ... {len(self) - 8} more" if len(self) > 8 else ""
        return f"ClosedList({len(self)} node{'s' * (len(self) != 1)}: {shown}{more})"


@dataclass(frozen=True, repr=False)
class Step:
    """One Step-7 pick of :class:`PaperSearch`.

    Its repr rounds the costs to two decimals; the attributes are exact.

    Attributes
    ----------
    k : int
        The pick's number (1 for the start).
    node : (int, int)
        ``S_k``, the open node of smallest ``F`` (ties: see the module).
    F, G, H : float
        Its costs in the paper's units (10 per straight step); ``F`` is the
        priority Step 7 compares (``G + H`` for A*, see :data:`ALGORITHMS`).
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
    closed : ClosedList or None
        ``S_1 .. S_k``: the nodes closed by Step 7 so far.  The obstacles and
        virtual obstacles put on the closed list in Step 4 are not repeated
        (:attr:`PaperSearch.closed_at_start` counts them).
    side : str
        ``"forward"`` (from the start), or ``"backward"`` for the search from
        the goal of bidirectional A*.

    Examples
    --------
    >>> import safenav as sn
    >>> s = next(paper_steps(sn.Grid.from_codes([[-1, 0, -2]])))
    >>> s.k, s.node, s.F, s.added
    (1, (0, 0), 20.0, ((0, 1),))
    >>> s.open_table()["node"].tolist()
    [(0, 1)]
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
    side: str = "forward"

    def __repr__(self):
        side = "" if self.side == "forward" else f", side={self.side!r}"
        return (f"Step(k={self.k}, node={self.node}, F={_r(self.F)}, G={_r(self.G)}, "
                f"H={_r(self.H)}, parent={self.parent}, goal={self.goal}, added={self.added}, "
                f"updated={self.updated}, ties={self.ties}{side})")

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

    Examples
    --------
    >>> import safenav as sn
    >>> r = paper_astar(sn.Grid.from_codes([[-1, 0, -2]]))
    >>> r.found, r.cost, r.length, r.expanded, r.reason
    (True, 20.0, 2.0, 3, 'found')
    >>> r.table()["F"].tolist()
    [20.0, 20.0, 20.0]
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

    Raises
    ------
    TypeError
        For a ``prev`` that is not a mapping ``{node: prev(node)}``.
    InvalidQueryError
        When the chain from ``goal`` breaks off or runs in a circle before it
        reaches ``start``.

    Examples
    --------
    >>> backtrack({(0, 1): (0, 0), (0, 2): (0, 1)}, (0, 0), (0, 2))
    [(0, 0), (0, 1), (0, 2)]
    >>> backtrack({(0, 2): (0, 1)}, (0, 0), (0, 2))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidQueryError: backtracking from the goal (0, 2) to the start (0, 0): (0, 1) has no prev
    """
    if not isinstance(prev, Mapping):
        raise TypeError(f"prev must be a mapping {{node: prev(node)}}, got {type(prev).__name__}")
    p = [goal]                       # Step 1: P_0 = G, n = 0
    seen = {goal}
    while p[-1] != start:            # Step 2: P_n = S ? go to Step 5
        if p[-1] not in prev:
            raise InvalidQueryError(f"backtracking from the goal {goal} to the start {start}: {p[-1]} has no prev")
        p.append(prev[p[-1]])        # Step 3: P_{n+1} = prev(P_n); Step 4: n = n + 1
        if p[-1] in seen:
            raise InvalidQueryError(f"backtracking from the goal {goal} to the start {start}: {p[-1]} comes "
                                    "round again (the prev links run in a circle)")
        seen.add(p[-1])
    return p[::-1]                   # Step 5: stop


def _check_algorithm(algorithm, weight):
    """``(algorithm, weight)`` validated: ``weight`` only with ``"weighted_astar"`` (default 2)."""
    check_choice(algorithm, tuple(ALGORITHMS), "algorithm")
    if algorithm != "weighted_astar":
        if weight is not None:
            raise InvalidOptionError(f"weight= is the option of algorithm='weighted_astar', "
                                     f"not of {algorithm!r}")
        return algorithm, 1.0
    weight = check_number(2.0 if weight is None else weight, "weight", low=1)
    return algorithm, float(weight)


def algorithm_label(algorithm, weight=None):
    """The honest label of a teaching algorithm: its name, and whether it is optimal.

    Examples
    --------
    >>> algorithm_label("weighted_astar", 1.5)
    'weighted A* (w = 1.5, not always shortest)'
    >>> algorithm_label("dijkstra")
    'Dijkstra (shortest)'
    """
    algorithm, weight = _check_algorithm(algorithm, weight)
    name, optimal = ALGORITHMS[algorithm]
    if algorithm == "weighted_astar":
        name = f"{name} (w = {weight:g}"
        return f"{name}, not always shortest)"
    return f"{name} ({'shortest' if optimal else 'not always shortest'})"


class PaperSearch:
    """The paper's modified A* (Steps 1-18), one Step-7 pick at a time.

    Parameters
    ----------
    grid : Grid
        The map of Steps 1-2: real obstacles and the virtual cells already
        placed (``safenav.inflate(grid, layers=k)``).
    start, goal : (int, int), optional
        Default the grid's own (codes -1 and -2).
    diagonal : {"if_both_free", "if_one_free", "always", "never"}, optional
        When Step 10 lets a diagonal neighbour in, as for
        :func:`safenav.astar` (:mod:`safenav.planning.diagonal`; default
        ``"if_both_free"``, ``"always"`` is the paper's literal rule).
    corner_cutting : bool, optional
        The older name: True is ``diagonal="always"``, False ``"if_both_free"``.
    heuristic : {"euclidean", "octile", "manhattan", "zero"} or callable
        ``H`` of Eq. (4): the paper's ``"euclidean"`` (default), or a
        function ``h(cell, goal)`` returning paper units (10 per cell), for
        experiments with other, possibly inadmissible, heuristics.  A
        callable's ``F`` is compared in floating point.
    algorithm : {"astar", "dijkstra", "weighted_astar", "greedy"}
        What Step 7 minimises (:data:`ALGORITHMS`): ``G + H`` (default),
        ``G`` (Dijkstra: ``H`` is shown but not used), ``G + weight * H``,
        or ``H`` (greedy best-first).  Weighted A* and greedy best-first are
        teaching algorithms that may return a longer path.  Bidirectional A*
        is :class:`safenav.teaching.bidirectional.BidirectionalSearch`.
    weight : float, optional
        ``w >= 1`` of weighted A* (default 2).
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
    diagonal, algorithm, weight, label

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
    >>> search
    PaperSearch(A* (shortest), 3 x 3 grid, start (0, 0), goal (2, 0), diagonal='if_both_free': 0 picks, 1 open)
    >>> s = search.step()
    >>> s
    Step(k=1, node=(0, 0), F=20.0, G=0.0, H=20.0, parent=None, goal=False, added=((0, 1),), updated=(), ties=0)
    >>> s.open
    (OpenEntry(node=(0, 1), F=32.36, G=10.0, H=22.36, parent=(0, 0)),)
    >>> [s.node for s in search][-1]      # the remaining picks
    (2, 0)
    >>> r = search.result()
    >>> r.path.tolist(), r.cost
    ([[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 1], [2, 0]], 60.0)
    >>> round(PaperSearch(g, diagonal="always").result().cost, 2)   # the literal rule cuts corners
    48.28
    """

    def __init__(self, grid, start=None, goal=None, *, diagonal=None, corner_cutting=None,
                 heuristic="euclidean", algorithm="astar", weight=None, detail=True):
        require_grid(grid)
        if not callable(heuristic):
            check_choice(heuristic, HEURISTICS, "heuristic (a name, or a function h(cell, goal))")
        if algorithm == "bidirectional":
            raise InvalidOptionError("PaperSearch runs one search; use teaching_search(..., "
                                     "algorithm='bidirectional') or BidirectionalSearch")
        self.algorithm, self.weight = _check_algorithm(algorithm, weight)
        self.diagonal = resolve_diagonal(diagonal, corner_cutting=corner_cutting)
        start = grid.check_endpoint(grid.start if start is None else start, "start")
        goal = grid.check_endpoint(grid.goal if goal is None else goal, "goal")
        for cell, what in ((start, "start"), (goal, "goal")):
            if grid.virtual[cell]:
                raise InvalidQueryError(f"{what} {cell} is on a virtual obstacle; Step 4 puts it "
                                        "on the closed list. Use fewer layers.")
        self.grid, self.start, self.goal = grid, start, goal
        self.heuristic, self.detail = heuristic, detail
        # Steps 1-2: the map with walkable nodes, obstacles '1' and virtual obstacles '2'.
        self._blocked = grid.blocked
        # Step 3: empty open and closed lists.
        # open: node -> [priority key, G key, order, straight steps, diagonal steps, H, H key]
        self._open, self._prev, self._picked = {}, {}, []
        self._gof = {start: (0, 0, 0)}  # node -> (G key, straight, diagonal), open or closed
        # Step 4: non-walkable and virtual nodes on the closed list; the start on the open list.
        self._closed = set(map(tuple, np.argwhere(self._blocked).tolist()))
        self.closed_at_start = len(self._closed)
        hk, hv = self._h(start)
        self._open[start] = [self._priority(0, 0, 0, hk), 0, 0, 0, 0, hv, hk]
        self._order = 1
        self._ties = 0
        self._end = None
        self._history = None  # the Steps with detail, made by plot() on first use
        #: The open list before the first pick (the start alone).
        self.initial_open = self.open_list()
        # Step 5: is the goal on the open list?  (only when start == goal)
        if goal in self._open:
            self._end = "start_is_goal"

    @property
    def corner_cutting(self):
        """Whether a diagonal step may cut a corner (``"always"`` or ``"if_one_free"``)."""
        return self.diagonal in ("always", "if_one_free")

    @property
    def label(self):
        """The algorithm's honest label (:func:`algorithm_label`)."""
        return algorithm_label(self.algorithm, None if self.algorithm != "weighted_astar"
                               else self.weight)

    def __repr__(self):
        g = self.grid
        state = f"{len(self._picked)} pick{'s' * (len(self._picked) != 1)}, {len(self._open)} open"
        if self._end is not None:
            state += f", {self._end}"
        return (f"PaperSearch({self.label}, {g.shape[0]} x {g.shape[1]} grid, start {self.start}, "
                f"goal {self.goal}, diagonal={self.diagonal!r}: {state})")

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

    def _priority(self, g_key, straight, diagonal, h_key):
        """Step 7's key of a node (exact units for named heuristics, floats for a callable)."""
        if callable(self.heuristic):
            g_key = self._g(straight, diagonal)
        if self.algorithm == "dijkstra":
            return g_key
        if self.algorithm == "greedy":
            return h_key
        if self.algorithm == "weighted_astar" and self.weight != 1.0:
            return g_key + self.weight * h_key
        return g_key + h_key

    def _shown_f(self, g, h):
        """The priority in paper units (what :attr:`Step.F` reports)."""
        if self.algorithm == "dijkstra":
            return g
        if self.algorithm == "greedy":
            return h
        return g + self.weight * h

    def _g(self, straight, diagonal):
        return _SCALE * straight + _R2 * diagonal

    def _entry(self, node, e):
        g = self._g(e[3], e[4])
        return OpenEntry(node, self._shown_f(g, e[5]), g, e[5], self._prev.get(node))

    def _key(self, e):
        # smallest F, then largest G, then the most recently opened or improved
        return (e[0], -e[1], -e[2])

    def open_list(self):
        """The open list now, as :class:`OpenEntry` in the order Step 7 would pick them."""
        items = sorted(self._open.items(), key=lambda item: self._key(item[1]))
        return tuple(self._entry(n, e) for n, e in items)

    def closed_list(self):
        """``S_1 .. S_k``: the nodes closed by Step 7 so far (obstacles excluded)."""
        return ClosedList(self._picked)

    def min_key(self):
        """The smallest priority key on the open list (exact units), None when it is empty."""
        return min((e[0] for e in self._open.values()), default=None)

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
        step = Step(len(self._picked), sk, self._shown_f(g, e[5]), g, e[5], self._prev.get(sk),
                    sk == self.goal, tuple(added), tuple(updated), ties)
        if self.detail:
            step = replace(step, open=self.open_list(), closed=self.closed_list())
        if self._end is None and not self._open:
            self._end = "no_path"
        return step

    def _expand(self, sk, e, added, updated):
        rows, cols = self._blocked.shape
        blocked, closed, open_list = self._blocked, self._closed, self._open
        policy = self.diagonal
        # Steps 9-12: Q = 1..8
        for dr, dc in NEIGHBOURS:
            q = (sk[0] + dr, sk[1] + dc)
            # Step 10: Q in close list, obstacle list or virtual list?  Then Step 11.
            if not (0 <= q[0] < rows and 0 <= q[1] < cols) or q in closed:
                continue
            diag = bool(dr and dc)
            if diag and not diagonal_allowed(policy, not blocked[sk[0] + dr, sk[1]],
                                             not blocked[sk[0], sk[1] + dc]):
                continue
            straight, diagonal = e[3] + (not diag), e[4] + diag      # Eqs. (2), (3)
            g_new = UNIT * straight + DIAG * diagonal
            if q in open_list:                                       # Step 14
                entry = open_list[q]
                if g_new < entry[1]:                                 # Step 15: update F(n)
                    entry[0] = self._priority(g_new, straight, diagonal, entry[6])
                    entry[1:5] = [g_new, self._order, straight, diagonal]
                    self._order += 1
                    self._prev[q] = sk
                    self._gof[q] = (g_new, straight, diagonal)
                    updated.append(q)
            else:                                                    # Step 16: onto the open list
                hk, hv = self._h(q)                                  # Eq. (4)
                open_list[q] = [self._priority(g_new, straight, diagonal, hk), g_new, self._order,
                                straight, diagonal, hv, hk]
                self._order += 1
                self._prev[q] = sk
                self._gof[q] = (g_new, straight, diagonal)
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

    @property
    def picks(self):
        """Step-7 picks made so far."""
        return len(self._picked)

    def options(self):
        """The keyword options that make the same search again (start and goal included)."""
        return {"start": self.start, "goal": self.goal, "diagonal": self.diagonal,
                "heuristic": self.heuristic, "algorithm": self.algorithm,
                "weight": self.weight if self.algorithm == "weighted_astar" else None}

    def history(self):
        """Every :class:`Step` of the whole search, with detail (made once, by a fresh search)."""
        if self._history is None:
            opts = self.options()
            start, goal = opts.pop("start"), opts.pop("goal")
            self._history = PaperSearch(self.grid, start, goal, detail=True, **opts).run()
        return self._history

    def plot(self, step=None, *, ax=None, numbers=True, arrows=True):
        """Draw the search after ``step`` picks: open and closed sets, G/H/F, parent arrows.

        Parameters
        ----------
        step : int, optional
            Picks made (0: only the start on the open list); default the
            picks this search has made so far.  Past the end: the last.
        ax : matplotlib.axes.Axes, optional
        numbers : bool
            Write G (top left), H (top right) and F (bottom) on each open and
            closed cell, rounded to whole paper units.
        arrows : bool
            An arrow from each open and closed cell to its parent.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import safenav as sn
        >>> s = PaperSearch(sn.Grid.from_codes([[-1, 0, -2]]))
        >>> fig = s.plot(step=1)
        >>> sorted(t.get_text() for t in fig.axes[0].texts if t.get_text().startswith("F"))
        ['F 20', 'F 20']
        """
        from .stepview import plot_search

        return plot_search(self, step=self.picks if step is None else step, ax=ax,
                           numbers=numbers, arrows=arrows)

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
            return _found_result(backtrack(self._prev, self.start, self.goal), n, trace,
                                 self.closed_at_start, self._ties)
        return PaperResult(False, np.zeros((0, 2), dtype=np.int64), math.inf, math.inf, n,
                           "no_path", trace, self.closed_at_start, self._ties)


def _found_result(cells, expanded, trace, closed_at_start, ties):
    """A found :class:`PaperResult` for the cells of a path (its cost from its steps)."""
    path = np.array(cells, dtype=np.int64)
    d = np.abs(np.diff(path, axis=0))
    diagonal = int(np.count_nonzero(d[:, 0] & d[:, 1]))
    cost = _SCALE * (len(path) - 1 - diagonal) + _R2 * diagonal
    return PaperResult(True, path, cost, cost / _SCALE, expanded, "found", trace, closed_at_start,
                       ties)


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
    search = PaperSearch(grid, start, goal, **options)     # checks the arguments now, not at the first step
    return (step for step in search)


def paper_astar(grid, start=None, goal=None, *, diagonal=None, corner_cutting=None, record=True,
                heuristic="euclidean"):
    """Run the paper's modified A* (Steps 1-18) literally on ``grid``.

    Parameters
    ----------
    grid : Grid
        The map of Steps 1-2: real obstacles and the virtual cells already
        placed (``safenav.inflate(grid, layers=k)``).
    start, goal : (int, int), optional
        Default the grid's own (codes -1 and -2).
    diagonal, corner_cutting
        As for :class:`PaperSearch` (default ``"if_both_free"``; ``"always"``,
        the older ``corner_cutting=True``, is the literal rule).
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
    search = PaperSearch(grid, start, goal, diagonal=diagonal, corner_cutting=corner_cutting,
                         heuristic=heuristic, detail=False)
    if not record:
        return search.result()
    trace = [{"step": s.k, "node": s.node, "G": s.G, "H": s.H, "F": s.F,
              "open": search.open_size, "added": s.added, "updated": s.updated} for s in search]
    return search.result(trace)


def check_against_astar(rng, n=50, shape=(12, 12), density=0.25, *, layers=0,
                        diagonal=None, corner_cutting=None, method="astar"):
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
    diagonal, corner_cutting
        As for :class:`PaperSearch`, passed to both searches.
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

    from .._shared.rng import as_rng
    from ..maps.grid import Grid, check_size
    from ..maps.inflation import inflate
    from ..planning.search import METHODS, shortest_path

    if rng is None:
        raise TypeError("rng must be a numpy.random.Generator (np.random.default_rng(seed)), got None")
    rng = as_rng(rng=rng)
    n = check_number(n, "n", low=0, integer=True)
    if isinstance(shape, (str, bytes)) or not isinstance(shape, (tuple, list)) or len(shape) != 2:
        raise TypeError(f"shape must be a pair (rows, cols), got {shape!r}")
    shape = tuple(check_number(v, "each of shape", low=1, integer=True) for v in shape)
    if shape[0] * shape[1] < 2:
        raise InvalidOptionError(f"shape {shape} has fewer than two cells: no start and goal to draw")
    check_size(shape, what="each map")
    density = check_number(density, "density", low=0)
    if density >= 1:
        raise InvalidOptionError(f"density must be a probability below 1 (some cells free), got {density!r}")
    check_number(layers, "layers", low=0, integer=True)
    resolve_diagonal(diagonal, corner_cutting=corner_cutting)
    check_choice(method, METHODS, "method")
    rows, redrawn = [], 0
    while len(rows) < n:
        grid = inflate(Grid(rng.random(shape) < density), layers=layers)
        free = np.argwhere(grid.free)
        if len(free) < 2:
            redrawn += 1
            if redrawn > 1000:
                raise InvalidOptionError(f"1000 maps in a row of shape {shape}, density {density!r} and "
                                         f"layers={layers!r} had fewer than two free cells: fewer rings "
                                         "or a lower density")
            continue
        redrawn = 0
        s, g = (tuple(int(v) for v in free[i]) for i in rng.choice(len(free), 2, replace=False))
        slow = paper_astar(grid, s, g, diagonal=diagonal, corner_cutting=corner_cutting,
                           record=False)
        fast = shortest_path(grid, s, g, diagonal=diagonal, corner_cutting=corner_cutting,
                             method=method)
        agree = slow.found == fast.found and (not slow.found or abs(slow.cost - fast.cost) <= 1e-9)
        rows.append({"start": s, "goal": g, "found": slow.found, "cost_stepwise": slow.cost,
                     "cost_astar": fast.cost, "agree": bool(agree), "ties": slow.ties,
                     "same_path": bool(np.array_equal(slow.path, fast.path))})
    return pd.DataFrame(rows)
