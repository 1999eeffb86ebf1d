"""The paper's A*, step by step, in plain Python (for teaching).

:func:`paper_astar` follows the numbered steps of the paper's *modified A*
algorithm for safe navigation* literally, with an open list, a closed list
that starts out holding every real and virtual obstacle, the loop over the
neighbours ``Q = 1..8`` of the current node ``S_k``, the costs of
Eqs. (1)-(4) (``F = G + H``, ten times the Euclidean distances) and the
backtracking subroutine from the goal.  It records one row per expanded
node, so a notebook can show the search as a table.

It is slow (a linear scan of the open list in Step 7) and meant for small
grids; :func:`safenav.astar` is the fast planner.  Both return paths of the
same optimal cost.

The neighbours are numbered clockwise from north::

    8 1 2        Q: 1 N, 2 NE, 3 E, 4 SE, 5 S, 6 SW, 7 W, 8 NW
    7 S 3
    6 5 4

Two points the paper leaves open are settled as in :mod:`safenav.search`:

* ``corner_cutting=False`` (default): a diagonal neighbour counts as
  inaccessible in Step 10 unless both cells beside the diagonal step are
  free; ``True`` is the paper's literal rule (only the neighbour is checked).
* Among open nodes of equal ``F`` Step 7 picks the larger ``G``, then the
  node opened first.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from .errors import InvalidQueryError
from .grid import Grid, require_grid

__all__ = ["NEIGHBOURS", "PaperResult", "paper_astar", "backtrack", "check_against_astar"]

#: ``(d_row, d_col)`` of the neighbours Q = 1..8 (clockwise from north).
NEIGHBOURS = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))
_SCALE = 10.0  # the paper's costs are ten times the distances, Eqs. (3) and (4)


def _distance(a, b):
    """Eq. (3)/(4): ``10 * sqrt((x_a - x_b)^2 + (y_a - y_b)^2)``."""
    return _SCALE * math.hypot(a[0] - b[0], a[1] - b[1])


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
    """

    found: bool
    path: np.ndarray = field(repr=False)
    cost: float
    length: float
    expanded: int
    reason: str
    trace: list = field(repr=False)
    closed_at_start: int = 0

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


def paper_astar(grid, start=None, goal=None, *, corner_cutting=False, record=True):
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
    require_grid(grid)
    start = grid.check_endpoint(grid.start if start is None else start, "start")
    goal = grid.check_endpoint(grid.goal if goal is None else goal, "goal")
    for cell, what in ((start, "start"), (goal, "goal")):
        if grid.virtual[cell]:
            raise InvalidQueryError(f"{what} {cell} is on a virtual obstacle; Step 4 puts it on "
                                    "the closed list. Use fewer layers.")
    rows, cols = grid.shape
    # Steps 1-2: the map with walkable nodes, obstacles '1' and virtual obstacles '2'.
    blocked = grid.blocked
    # Step 3: empty open and closed lists.  open: node -> [F, G, H, order]
    open_list, closed, prev = {}, set(), {}
    # Step 4: non-walkable and virtual nodes on the closed list; the start on the open list.
    closed.update(map(tuple, np.argwhere(blocked).tolist()))
    closed_at_start = len(closed)
    h0 = _distance(start, goal)
    open_list[start] = [h0, 0.0, h0, 0]
    opened = 1
    trace = []
    # Step 5: is the goal on the open list?  (only when start == goal)
    if goal in open_list:
        path = np.array([start], dtype=np.int64)
        return PaperResult(True, path, 0.0, 0.0, 0, "start_is_goal", trace, closed_at_start)
    expanded = 0
    while open_list:
        # Steps 6-7: the open node of smallest F = G + H becomes S_k; onto the closed list.
        sk = min(open_list, key=lambda n: (open_list[n][0], -open_list[n][1], open_list[n][3]))
        f, g, h, _ = open_list.pop(sk)
        closed.add(sk)
        expanded += 1
        added, updated = [], []
        # Step 8: S_k is the goal?  Then backtrack (Step 17).
        if sk != goal:
            # Steps 9-12: Q = 1..8
            for dr, dc in NEIGHBOURS:
                q = (sk[0] + dr, sk[1] + dc)
                # Step 10: Q in close list, obstacle list or virtual list?  Then Step 11.
                if not (0 <= q[0] < rows and 0 <= q[1] < cols) or q in closed:
                    continue
                if dr and dc and not corner_cutting and (blocked[sk[0] + dr, sk[1]]
                                                         or blocked[sk[0], sk[1] + dc]):
                    continue
                g_new = g + _distance(sk, q)                    # Eqs. (2), (3)
                if q in open_list:                              # Step 14
                    if g_new < open_list[q][1]:                 # Step 15: update F(n)
                        entry = open_list[q]
                        entry[0], entry[1] = g_new + entry[2], g_new
                        prev[q] = sk
                        updated.append(q)
                else:                                           # Step 16: onto the open list
                    hq = _distance(q, goal)                     # Eq. (4)
                    open_list[q] = [g_new + hq, g_new, hq, opened]
                    opened += 1
                    prev[q] = sk
                    added.append(q)
            # Step 13: Close = Close U {S_k}, Open = Open - {S_k} (done in Step 7); go to Step 7.
        if record:
            trace.append({"step": expanded, "node": sk, "G": g, "H": h, "F": f,
                          "open": len(open_list), "added": tuple(added),
                          "updated": tuple(updated)})
        if sk == goal:
            # Step 17: backtracking from the goal.  Step 18: stop.
            path = np.array(backtrack(prev, start, goal), dtype=np.int64)
            return PaperResult(True, path, g, g / _SCALE, expanded, "found", trace,
                               closed_at_start)
    return PaperResult(False, np.zeros((0, 2), dtype=np.int64), math.inf, math.inf, expanded,
                       "no_path", trace, closed_at_start)


def check_against_astar(rng, n=50, shape=(12, 12), density=0.25, *, layers=0,
                        corner_cutting=False, method="astar"):
    """Run :func:`paper_astar` and :func:`safenav.astar` on ``n`` random maps.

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
        The method of :func:`safenav.astar` to compare with (default plain
        A*, the paper's algorithm).

    Returns
    -------
    pandas.DataFrame
        One row per map: ``found``, ``cost_stepwise``, ``cost_astar``,
        ``agree`` (same ``found`` and costs within 1e-9).

    Examples
    --------
    >>> import numpy as np
    >>> t = check_against_astar(np.random.default_rng(0), n=5)
    >>> bool(t["agree"].all())
    True
    """
    import pandas as pd

    from .inflation import inflate
    from .search import shortest_path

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
                     "cost_astar": fast.cost, "agree": bool(agree)})
    return pd.DataFrame(rows)
