"""Feedback for the lab exercises: checks that say what is wrong, and where.

Each ``check_*`` function takes a student's answer (usually a function),
compares it with the library on maps chosen to catch the usual mistakes, and
returns None when it is right.  When it is wrong it raises
:class:`FeedbackError`, an :class:`AssertionError` whose message names the
cell, the value given and the value expected, for example::

    FeedbackError: your H overestimates at (3, 4): 52.0 > true remaining
    cost 41.2 — an inadmissible heuristic

A student function that raises :class:`NotImplementedError` (the stub of an
nbgrader student notebook) lets it through unchanged, so the autograder
reports the stub as unanswered; any other exception it raises becomes a
:class:`FeedbackError` naming the call.  No check passes a stub or a
constant answer: every map probes cells whose right answers differ.

Costs are in the paper's units (10 per straight step, ``10 sqrt 2`` per
diagonal), cells are ``(row, col)`` tuples.
"""

import itertools
import math

import numpy as np

from ..errors import InvalidOptionError, check_choice
from ..maps.grid import Grid
from ..maps.inflation import inflate
from .stepwise import PaperSearch

__all__ = [
    "HEURISTIC_QUERY",
    "LAB_COSTS_MAP",
    "LAB_HEURISTIC_MAP",
    "FeedbackError",
    "admissibility",
    "check_admissibility",
    "check_admissible",
    "check_corner_rule",
    "check_costs",
    "check_heuristic",
    "check_inflation",
    "check_max_layers",
    "check_path_cost",
    "check_step_cost",
    "check_tradeoff",
    "check_value",
    "compare_heuristics",
    "lab_grid",
    "reference_heuristic",
    "tradeoff_table",
    "true_remaining_cost",
]

_R2 = 10 * math.sqrt(2)
_TEXT = {"#": 1, ".": 0, "S": -1, "G": -2}
#: Lab 1's map: the first picks of the search have no ties, so they can be found by hand.
LAB_COSTS_MAP = (".....G",
                 ".###..",
                 "...#..",
                 "S.....")
#: Lab 2's map: A* with the Manhattan H returns a longer path from (2, 10) to (10, 5).
LAB_HEURISTIC_MAP = ("############", "#####......#", "#####......#", "#####.####.#",
                     "####..#....#", "#.....###..#", "#.....###..#", "#.....###..#",
                     "#..........#", "#..........#", "#..........#", "############")
#: The start and goal of Lab 2's query.
HEURISTIC_QUERY = ((2, 10), (10, 5))
_FORMULAS = {"zero": "0", "manhattan": "10 x (|d_row| + |d_col|)",
             "euclidean": "10 x sqrt(d_row^2 + d_col^2)",
             "octile": "10 x (max + (sqrt 2 - 1) x min of |d_row|, |d_col|)"}


class FeedbackError(AssertionError):
    """A lab answer is wrong; the message says what is wrong and where.

    Attributes
    ----------
    cell : tuple or None
        The cell (or pick, or key) where the first mistake was found.
    """

    def __init__(self, message, *, cell=None):
        super().__init__(message)
        self.cell = cell


def lab_grid(rows):
    """A :class:`Grid` from rows of text: ``#`` obstacle, ``.`` free, ``S`` start, ``G`` goal."""
    return Grid.from_codes(np.array([[_TEXT[ch] for ch in row] for row in rows]))


def _call(fn, *args, name=None):
    """``fn(*args)``; a stub's NotImplementedError passes, other errors become feedback."""
    name = name or getattr(fn, "__name__", "your function")
    shown = ", ".join(map(repr, args))
    try:
        return fn(*args)
    except NotImplementedError:
        raise
    except Exception as exc:
        raise FeedbackError(f"{name}({shown}) raised {type(exc).__name__}: {exc}") from exc


def _fmt(value):
    """A number as Python writes it (``10.0``, ``14.142135623730951``)."""
    return repr(float(value))


def _number(value, call):
    if value is None:
        raise FeedbackError(f"{call} returned None: did you forget the `return`?")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise FeedbackError(f"{call} returned {value!r}, not a number") from None
    if not math.isfinite(out):
        raise FeedbackError(f"{call} returned {out}, expected a finite number")
    return out


# ----------------------------------------------------------------- lab 1: costs
def check_step_cost(fn):
    """Check ``fn(a, b)``: the paper's cost of one step between neighbouring cells.

    Examples
    --------
    >>> check_step_cost(lambda a, b: 10 * math.dist(a, b))
    >>> check_step_cost(lambda a, b: 10.0)
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: step_cost((2, 2), (1, 3)) returned 10.0, but a diagonal step costs 10 x sqrt 2 = 14.142 (Eq. 3: ten times the Euclidean length of the step)
    """
    for a in ((2, 2), (0, 5)):
        for dr, dc in ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1)):
            b = (a[0] + dr, a[1] + dc)
            call = f"step_cost({a}, {b})"
            got = _number(_call(fn, a, b, name="step_cost"), call)
            want, kind = (_R2, "a diagonal step costs 10 x sqrt 2 = 14.142") if dr and dc else \
                (10.0, "a straight step costs 10")
            if abs(got - want) > 1e-6:
                hint = " (the paper's costs are ten times the distance in cells)" \
                    if abs(got * 10 - want) < 1e-6 else " (Eq. 3: ten times the Euclidean length of the step)"
                raise FeedbackError(f"{call} returned {_fmt(got)}, but {kind}{hint}", cell=b)


def check_path_cost(fn):
    """Check ``fn(path)``: ``G`` at the end of a path, the sum of its step costs (Eq. 2).

    Examples
    --------
    >>> check_path_cost(lambda p: sum(10 * math.dist(a, b) for a, b in zip(p, p[1:])))
    >>> check_path_cost(len)
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: path_cost([(0, 0)]) returned 1.0, but G = 0.000 (a path of 0 straight and 0 diagonal steps)
    """
    paths = ([(0, 0)], [(0, 0), (0, 1)], [(0, 0), (1, 1), (1, 2)],
             [(3, 3), (2, 2), (1, 1), (0, 1), (0, 2)], [(4, 0), (3, 0), (2, 0), (1, 1)])
    for p in paths:
        d = [max(abs(a[0] - b[0]), abs(a[1] - b[1])) + (a[0] != b[0] and a[1] != b[1])
             for a, b in itertools.pairwise(p)]
        diag, straight = d.count(2), d.count(1)
        want = 10 * straight + _R2 * diag
        got = _number(_call(fn, list(p), name="path_cost"), f"path_cost({p})")
        if abs(got - want) > 1e-6:
            raise FeedbackError(f"path_cost({p}) returned {_fmt(got)}, but G = {want:.3f} (a path of "
                                f"{straight} straight and {diag} diagonal steps)", cell=p[-1])


def check_costs(picks, grid=None, start=None, goal=None, *, n=4, tol=0.05):
    """Check hand-computed Step-7 picks ``[(node, G, H, F), ...]`` against the step-through.

    ``grid`` defaults to :data:`LAB_COSTS_MAP`; the first ``n`` picks are
    compared, each value within ``tol`` (rounded by hand).

    Examples
    --------
    >>> check_costs([((3, 0), 0, 58.31, 58.31), ((2, 1), 14.14, 44.72, 58.86),
    ...              ((3, 1), 10, 50, 60), ((2, 2), 24.14, 36.06, 60.20)])
    >>> check_costs([((3, 0), 0, 58.31, 58.31), ((3, 1), 10, 50, 60)], n=2)
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: pick 2: you picked (3, 1), but Step 7 picks (2, 1): its F = 58.86 is the smallest on the open list (yours has F = 60.00)
    """
    grid = lab_grid(LAB_COSTS_MAP) if grid is None else grid
    search = PaperSearch(grid, start, goal)
    picks = list(picks)
    if len(picks) < n:
        raise FeedbackError(f"you gave {len(picks)} pick{'s' * (len(picks) != 1)}; "
                            f"give the first {n} Step-7 picks as (node, G, H, F)")
    seen = {}
    for k, row in enumerate(picks[:n], start=1):
        step = search.step()
        try:
            node, g, h, f = row
            node = (int(node[0]), int(node[1]))
        except (TypeError, ValueError, IndexError):
            raise FeedbackError(f"pick {k}: {row!r} is not (node, G, H, F) with node = (row, col)") from None
        g, h, f = (_number(v, f"pick {k}: {what}") for v, what in ((g, "G"), (h, "H"), (f, "F")))
        if node != step.node:
            mine = seen.get(node)
            why = f" (yours has F = {mine.F:.2f})" if mine is not None else \
                " (yours is not on the open list at this point)"
            raise FeedbackError(f"pick {k}: you picked {node}, but Step 7 picks {step.node}: its "
                                f"F = {step.F:.2f} is the smallest on the open list{why}", cell=k)
        for what, got, want in (("G", g, step.G), ("H", h, step.H)):
            if abs(got - want) > tol:
                dist = math.dist(node, search.goal)
                hint = (f"10 x the distance {dist:.3f} to the goal {search.goal}" if what == "H" else
                        f"G of prev {step.parent} + the step from it" if step.parent else "the start")
                raise FeedbackError(f"pick {k}, node {node}: your {what} = {_fmt(got)}, but {what} = "
                                    f"{want:.2f} ({hint})", cell=k)
        if abs(f - (g + h)) > tol:
            raise FeedbackError(f"pick {k}, node {node}: your F = {_fmt(f)} is not G + H = {g + h:.2f} (Eq. 1)",
                                cell=k)
        seen = {e.node: e for e in step.open}


# ------------------------------------------------------------ lab 2: heuristics
def reference_heuristic(name):
    """The library's heuristic ``name`` as a function ``h(cell, goal)`` in paper units."""
    check_choice(name, tuple(_FORMULAS), "heuristic")

    def h(cell, goal):
        dr, dc = abs(cell[0] - goal[0]), abs(cell[1] - goal[1])
        if name == "manhattan":
            return 10.0 * (dr + dc)
        if name == "euclidean":
            return 10.0 * math.hypot(dr, dc)
        if name == "octile":
            return 10.0 * max(dr, dc) + (_R2 - 10.0) * min(dr, dc)
        return 0.0

    h.__name__ = f"{name}_h"
    return h


def true_remaining_cost(grid, goal, *, corner_cutting=False):
    """The exact cost from every cell to ``goal`` (paper units; ``inf`` where unreachable)."""
    from ..planning.search import astar

    out = np.full(grid.shape, np.inf)
    for cell in map(tuple, np.argwhere(~grid.blocked)):
        p = astar(grid, cell, goal, corner_cutting=corner_cutting)
        if p.found:
            out[cell] = p.cost
    return out


def admissibility(h, grid=None, goal=None):
    """Where ``h`` overestimates the true remaining cost the most.

    Returns
    -------
    dict
        ``admissible`` (bool), ``cell`` (the worst cell), ``h`` and
        ``true`` there.  ``grid`` defaults to an open 6 x 6 map with the
        goal at (0, 0).
    """
    grid = Grid(np.zeros((6, 6), bool)) if grid is None else grid
    goal = (0, 0) if goal is None else goal
    true = _open_true(grid.shape, goal) if not grid.blocked.any() else true_remaining_cost(grid, goal)
    worst = {"admissible": True, "cell": None, "h": None, "true": None, "excess": 0.0}
    for cell in map(tuple, np.argwhere(np.isfinite(true))):
        cell = (int(cell[0]), int(cell[1]))
        value = _number(_call(h, cell, goal), f"{getattr(h, '__name__', 'h')}({cell}, {goal})")
        if value - true[cell] > max(worst["excess"], 1e-9):
            worst = {"admissible": False, "cell": cell, "h": value, "true": float(true[cell]),
                     "excess": value - true[cell]}
    return worst


def _open_true(shape, goal):
    rr, cc = np.indices(shape)
    dr, dc = np.abs(rr - goal[0]), np.abs(cc - goal[1])
    return 10.0 * np.maximum(dr, dc) + (_R2 - 10.0) * np.minimum(dr, dc)


def _overestimates(worst):
    return (f"your H overestimates at {worst['cell']}: {worst['h']:.1f} > true remaining cost "
            f"{worst['true']:.1f} — an inadmissible heuristic")


def check_admissible(h, grid=None, goal=None):
    """Raise unless ``h`` never overestimates the true remaining cost on ``grid``.

    Examples
    --------
    >>> check_admissible(reference_heuristic("octile"))
    >>> check_admissible(reference_heuristic("manhattan"))
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: your H overestimates at (5, 5): 100.0 > true remaining cost 70.7 — an inadmissible heuristic
    """
    worst = admissibility(h, grid, goal)
    if not worst["admissible"]:
        raise FeedbackError(_overestimates(worst), cell=worst["cell"])


def check_heuristic(h, name):
    """Check that ``h(cell, goal)`` is the heuristic ``name`` (paper units).

    ``name`` is one of ``"zero"``, ``"manhattan"``, ``"euclidean"``,
    ``"octile"``.  An admissible heuristic that overestimates somewhere is
    reported as such.

    Examples
    --------
    >>> check_heuristic(lambda c, g: 10 * math.dist(c, g), "euclidean")
    >>> check_heuristic(lambda c, g: 10 * (abs(c[0] - g[0]) + abs(c[1] - g[1])), "euclidean")
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: your H overestimates at (5, 5): 100.0 > true remaining cost 70.7 — an inadmissible heuristic; the euclidean H is 10 x sqrt(d_row^2 + d_col^2)
    """
    ref = reference_heuristic(name)
    if name != "manhattan":
        worst = admissibility(h)
        if not worst["admissible"]:
            raise FeedbackError(f"{_overestimates(worst)}; the {name} H is {_FORMULAS[name]}",
                                cell=worst["cell"])
    probes = [((3, 4), (0, 0)), ((0, 0), (3, 4)), ((2, 7), (5, 1)), ((4, 4), (4, 4)), ((6, 1), (0, 1)),
              ((1, 1), (9, 8)), ((7, 3), (2, 2))]
    for cell, goal in probes:
        got = _number(_call(h, cell, goal), f"h({cell}, {goal})")
        want = ref(cell, goal)
        if abs(got - want) > 1e-6:
            hint = " (the paper's units are ten times the cells)" if abs(10 * got - want) < 1e-6 else ""
            raise FeedbackError(f"your {name} H at {cell} with the goal at {goal} is {_fmt(got)}, expected "
                                f"{want:.3f} = {_FORMULAS[name]}{hint}", cell=cell)


def check_admissibility(answers):
    """Check ``{heuristic name: admissible?}`` for the four heuristics on an 8-connected grid.

    Examples
    --------
    >>> check_admissibility({"zero": True, "manhattan": False, "euclidean": True, "octile": True})
    >>> check_admissibility({"zero": True, "manhattan": True, "euclidean": True, "octile": True})
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: you marked 'manhattan' admissible, but on an 8-connected grid it overestimates at (5, 5): 100.0 > true remaining cost 70.7 (the goal at (0, 0)) — an inadmissible heuristic
    """
    if not isinstance(answers, dict):
        raise FeedbackError(f"give a dict {{name: True or False}}, not {type(answers).__name__}")
    missing = [n for n in _FORMULAS if n not in answers]
    if missing:
        raise FeedbackError(f"no answer for {', '.join(map(repr, missing))}", cell=missing[0])
    for name in _FORMULAS:
        said = answers[name]
        if not isinstance(said, (bool, np.bool_)):
            raise FeedbackError(f"answer for {name!r} is {said!r}; give True or False", cell=name)
        worst = admissibility(reference_heuristic(name))
        if said and not worst["admissible"]:
            raise FeedbackError(f"you marked {name!r} admissible, but on an 8-connected grid it "
                                f"overestimates at {worst['cell']}: {worst['h']:.1f} > true remaining "
                                f"cost {worst['true']:.1f} (the goal at (0, 0)) — an inadmissible "
                                "heuristic", cell=name)
        if not said and worst["admissible"]:
            why = {"zero": "0 never exceeds a cost",
                   "euclidean": "no path is shorter than the straight line",
                   "octile": "it is the exact cost when there are no obstacles, and obstacles "
                             "only make paths longer"}[name]
            raise FeedbackError(f"you marked {name!r} inadmissible, but it never overestimates: {why}",
                                cell=name)


def compare_heuristics(heuristics, grid=None, start=None, goal=None):
    """Run the paper's search with each heuristic; one row each: expanded, cost, optimal.

    ``heuristics`` maps a label to a name of :data:`safenav.teaching.stepwise.HEURISTICS`
    or a function ``h(cell, goal)``; ``grid`` defaults to
    :data:`LAB_HEURISTIC_MAP` with :data:`HEURISTIC_QUERY`.

    Returns
    -------
    pandas.DataFrame
        Indexed by label: ``expanded``, ``cost``, ``optimal`` (the cost of
        :func:`safenav.astar`, within 1e-9).

    Examples
    --------
    >>> t = compare_heuristics({"zero": "zero", "manhattan": "manhattan"})
    >>> t["optimal"].to_dict()
    {'zero': True, 'manhattan': False}
    """
    import pandas as pd

    from ..planning.search import astar
    from .stepwise import paper_astar

    if grid is None:
        grid = lab_grid(LAB_HEURISTIC_MAP)
        start, goal = HEURISTIC_QUERY if start is None and goal is None else (start, goal)
    best = astar(grid, start, goal).cost
    rows = []
    for label, h in heuristics.items():
        r = paper_astar(grid, start, goal, heuristic=h, record=False)
        rows.append({"heuristic": label, "expanded": r.expanded, "cost": r.cost,
                     "optimal": bool(abs(r.cost - best) <= 1e-9)})
    return pd.DataFrame(rows).set_index("heuristic")


# ------------------------------------------------------- lab 3: virtual obstacles
_INFLATION_MAPS = {
    "one block": ("........", "........", "...##...", "........", "........", "........", "........"),
    "walls at the border": ("#.......", "........", ".......#", "........", "###.....", "........"),
    "Fig. 2": ("#######", "...#...", "...#...", "...#...", "......."),
}


def _inflation_maps():
    rng = np.random.default_rng(12)
    maps = {name: lab_grid(rows).codes() for name, rows in _INFLATION_MAPS.items()}
    maps["random 10 x 12"] = (rng.random((10, 12)) < 0.12).astype(np.int8)
    return maps


def check_inflation(fn, *, layers=(0, 1, 2, 3)):
    """Check ``fn(codes, k)``: k rings of virtual obstacles (code 2) around the obstacles (1).

    ``codes`` is an integer array (0 free, 1 obstacle); the answer must be a
    new array of the same shape in which every free cell at Chebyshev
    distance ``<= k`` from an obstacle cell is 2, as ``sn.inflate(grid,
    layers=k)``; ``fn`` must not change its argument.

    Examples
    --------
    >>> import safenav as sn
    >>> check_inflation(lambda codes, k: sn.inflate(sn.Grid(codes == 1), layers=k).codes())
    >>> check_inflation(lambda codes, k: codes.copy())
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: with k = 1 on the map 'one block', cell (1, 2) should be virtual (2): it is 1 cell (Chebyshev) from the obstacle at (2, 3), but your result has 0
    """
    if any(isinstance(k, bool) or not isinstance(k, int) or k < 0 for k in layers):
        raise InvalidOptionError(f"layers must be whole numbers >= 0, got {layers!r}")
    for k in layers:
        for name, codes in _inflation_maps().items():
            given = codes.copy()
            out = _call(fn, given, k, name="your inflation")
            if not np.array_equal(given, codes):
                r, c = np.argwhere(given != codes)[0]
                raise FeedbackError(f"your function changed the array it was given (cell ({r}, {c}) "
                                    f"became {given[r, c]}); work on a copy: codes.copy()", cell=(r, c))
            if out is None:
                raise FeedbackError("your inflation returned None: did you forget the `return`?")
            out = np.asarray(out)
            if out.shape != codes.shape:
                raise FeedbackError(f"on the map {name!r} (shape {codes.shape}) your result has shape "
                                    f"{out.shape}")
            want = inflate(Grid(codes == 1), layers=k).codes()
            bad = np.argwhere(out != want)
            if len(bad):
                _explain(name, k, codes, tuple(int(v) for v in bad[0]), int(out[tuple(bad[0])]),
                         int(want[tuple(bad[0])]))


def _explain(name, k, codes, cell, got, want):
    obstacles = np.argwhere(codes == 1)
    d = np.max(np.abs(obstacles - np.array(cell)), axis=1)
    near = tuple(int(v) for v in obstacles[int(np.argmin(d))])
    dist = int(d.min())
    where = f"with k = {k} on the map {name!r}, cell {cell}"
    if want == 1:
        raise FeedbackError(f"{where} is a real obstacle (1) but your result has {got}: real obstacles "
                            "stay 1", cell=cell)
    if want == 2:
        raise FeedbackError(f"{where} should be virtual (2): it is {dist} cell{'s' * (dist != 1)} "
                            f"(Chebyshev) from the obstacle at {near}, but your result has {got}",
                            cell=cell)
    raise FeedbackError(f"{where} should stay free (0): its nearest obstacle, at {near}, is {dist} "
                        f"cells away (Chebyshev: the larger of the row and column distances), more "
                        f"than k = {k}, but your result has {got}", cell=cell)


def check_max_layers(k, grid=None, start=None, goal=None):
    """Check the largest number of rings ``k`` that still leaves a path (default: the paper map).

    Examples
    --------
    >>> check_max_layers(3)
    >>> check_max_layers(4)
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: with k = 4 rings there is no path from (40, 5) to (36, 44): the virtual obstacles close every gap; the largest k is smaller
    """
    from ..planning.bottleneck import max_safe_inflation
    from ..planning.search import astar

    if grid is None:
        from ..paper.environment import paper_grid

        grid = paper_grid()
    start = grid.start if start is None else start
    goal = grid.goal if goal is None else goal
    if isinstance(k, (bool, np.bool_)) or not isinstance(k, (int, np.integer)):
        raise FeedbackError(f"give k as a whole number of rings, not {k!r}")
    best = max_safe_inflation(grid, start, goal).layers
    if best is None:
        raise FeedbackError(f"there is no path from {start} to {goal} even without rings", cell=k)
    if k == best:
        return
    if k > best:
        raise FeedbackError(f"with k = {k} rings there is no path from {start} to {goal}: the "
                            "virtual obstacles close every gap; the largest k is smaller", cell=k)
    plan = astar(inflate(grid, layers=k), start, goal, on_virtual="escape")
    raise FeedbackError(f"with k = {k} rings there is still a path (length {plan.length:.1f} cells); "
                        "try more rings", cell=k)


# ------------------------------------------------ lab 4: corner cutting and size
def _pattern(blocked, move):
    rows = []
    for r in range(3):
        rows.append(" ".join("S" if (r, c) == (1, 1) else ("#" if blocked[r, c] else
                    ("*" if (r - 1, c - 1) == move else ".")) for c in range(3)))
    return "\n    ".join(rows)


def check_corner_rule(fn):
    """Check ``fn(blocked, cell, move)``, which says whether the robot may step from ``cell`` by ``move``.

    ``blocked`` is a boolean array, ``cell`` ``(row, col)``, ``move``
    ``(d_row, d_col)`` with entries -1, 0, 1.  The rule of
    ``corner_cutting=False``: the target must be inside the map and free,
    and a diagonal step needs both cells beside it free.  Every 3 x 3
    pattern of obstacles around the cell is tried, with every move.

    Examples
    --------
    >>> check_corner_rule(lambda b, c, m: True)
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: from (1, 1) the step (-1, -1) to (0, 0) ends on an obstacle, but your function allowed it (S the robot, # obstacles, * the target):
        # . .
        . S .
        . . .
    """
    moves = [(-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1)]
    ring = [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2), (2, 1), (2, 0), (1, 0)]
    for bits in range(256):
        blocked = np.zeros((3, 3), bool)
        for i, (r, c) in enumerate(ring):
            blocked[r, c] = bool(bits >> i & 1)
        for dr, dc in moves:
            target = (1 + dr, 1 + dc)
            want = not blocked[target] and not (dr and dc and (blocked[1 + dr, 1] or blocked[1, 1 + dc]))
            got = _call(fn, blocked.copy(), (1, 1), (dr, dc), name="your rule")
            if not isinstance(got, (bool, np.bool_)):
                raise FeedbackError(f"your rule returned {got!r} for the step {(dr, dc)}; return True "
                                    "or False")
            if bool(got) == want:
                continue
            step = f"from (1, 1) the step {(dr, dc)} to {target}"
            if blocked[target]:
                why = "ends on an obstacle"
            elif not want:
                side = (1 + dr, 1) if blocked[1 + dr, 1] else (1, 1 + dc)
                why = f"passes the corner of the obstacle at {side}: with corner_cutting=False it is refused"
            else:
                why = "is free (the target and, for a diagonal, both cells beside it)"
            verdict = "allowed it" if got else "refused it"
            raise FeedbackError(f"{step} {why}, but your function {verdict} (S the robot, # obstacles, "
                                f"* the target):\n    {_pattern(blocked, (dr, dc))}", cell=target)
    edge = np.zeros((2, 2), bool)
    for cell, move in (((0, 0), (-1, 0)), ((0, 0), (0, -1)), ((1, 1), (1, 1)), ((0, 1), (-1, 1))):
        got = _call(fn, edge.copy(), cell, move, name="your rule")
        if got:
            raise FeedbackError(f"on an empty 2 x 2 map the step {move} from {cell} leaves the map, but "
                                "your function allowed it", cell=cell)


def tradeoff_table(grid=None, layers=(0, 1, 2, 3)):
    """Length, clearance and body gap of the A* path with ``k`` rings, for each ``k``.

    ``grid`` defaults to the paper map.  ``clearance`` is the least
    centre-to-centre distance (cells) from a path cell to a real obstacle,
    ``body_gap`` the least distance from the path polyline to an obstacle
    square (:func:`safenav.body_clearance`): the largest radius, in cells, of
    a disc robot that follows the path without touching.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``k``: ``found``, ``length``, ``clearance``, ``body_gap``.
    """
    import pandas as pd

    from ..planning.search import astar
    from ..safety.metrics import clearance
    from ..safety.robot import body_clearance

    if grid is None:
        from ..paper.environment import paper_grid

        grid = paper_grid()
    rows = []
    for k in layers:
        p = astar(inflate(grid, layers=k))
        rows.append({"k": k, "found": p.found, "length": p.length,
                     "clearance": clearance(grid, p.path).min if p.found else math.nan,
                     "body_gap": body_clearance(grid, p.path) if p.found else math.nan})
    return pd.DataFrame(rows).set_index("k")


def check_tradeoff(numbers, grid=None, *, tol=0.01):
    """Check ``{k: (length, clearance, body_gap)}`` (cells) against :func:`tradeoff_table`.

    Examples
    --------
    >>> t = tradeoff_table(layers=(0, 1))
    >>> check_tradeoff({k: tuple(t.loc[k, ["length", "clearance", "body_gap"]]) for k in (0, 1)})
    >>> check_tradeoff({0: (1, 1, 1), 1: (1, 1, 1)})
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: k = 0: your length is 1.0 cells, but the A* path with 0 rings has length 42.31 cells
    """
    if not isinstance(numbers, dict) or not numbers:
        raise FeedbackError("give a dict {k: (length, clearance, body_gap)} with at least one k")
    ks = sorted(numbers)
    if any(isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 0 for k in ks):
        raise FeedbackError(f"the keys must be numbers of rings k >= 0, got {ks!r}")
    table = tradeoff_table(grid, layers=tuple(int(k) for k in ks))
    for k in ks:
        row = numbers[k]
        if not isinstance(row, (tuple, list)) or len(row) != 3:
            raise FeedbackError(f"k = {k}: give (length, clearance, body_gap), not {row!r}", cell=k)
        for what, got in zip(("length", "clearance", "body_gap"), row, strict=False):
            want = float(table.loc[k, what])
            g = _number(got, f"k = {k}: {what}")
            if abs(g - want) > tol:
                where = {"length": f"the A* path with {k} rings has length",
                         "clearance": f"the A* path with {k} rings comes closest to a real obstacle at "
                                      "(centre to centre)",
                         "body_gap": f"a disc robot following the path with {k} rings has a gap of"}[what]
                raise FeedbackError(f"k = {k}: your {what} is {_fmt(g)} cells, but {where} "
                                    f"{want:.2f} cells", cell=k)


def check_value(name, got, expected, *, tol=0.05, unit=""):
    """Compare a measured number with the library's (within ``tol``), with a named message.

    Examples
    --------
    >>> check_value("the path length with k = 1", 58.3, 58.284, unit=" cells")
    >>> check_value("the path length with k = 1", 60, 58.284, unit=" cells")
    Traceback (most recent call last):
    ...
    safenav.teaching.checks.FeedbackError: the path length with k = 1: you have 60.0 cells, the library measures 58.28 cells
    """
    if got is None or isinstance(got, (str, bool)):
        raise FeedbackError(f"{name}: give a number, not {got!r}")
    g = _number(got, name)
    e = float(expected)
    if math.isinf(e) or math.isinf(g):
        ok = g == e
    else:
        ok = abs(g - e) <= tol
    if not ok:
        raise FeedbackError(f"{name}: you have {_fmt(got)}{unit}, the library measures {e:.2f}{unit}")
