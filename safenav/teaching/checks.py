"""Feedback for Labs 1 and 2 (costs, heuristics): checks that say what is wrong, where, and why.

Each ``check_*`` function takes a student's answer (a function or a value),
compares it with the library on maps chosen to catch the usual mistakes, and
returns None when it is right.  When it is wrong it raises
:class:`~safenav.teaching.feedback.FeedbackError`, an :class:`AssertionError`
whose message names the call, the value given and the likely cause, and ends
with a stable code, for example::

    FeedbackError: your H overestimates at (5, 5): 100.0 > true remaining cost
    70.7 — an inadmissible heuristic [inadmissible]

``mode=`` chooses formative feedback (the default), the shape-only visible
test of a summative lab (``"shape"``) or its hidden test (``"summative"``,
maps drawn from ``seed=``, no expected value printed): see
:mod:`safenav.teaching.feedback`.  A student function that raises
:class:`NotImplementedError` (the stub of an nbgrader student notebook) lets it
through unchanged; a function that calls safenav's own answer is refused.
Labs 3 to 5 are in :mod:`safenav.teaching.checks_maps`.

Costs are in the paper's units (10 per straight step, ``10 sqrt 2`` per
diagonal), cells are ``(row, col)`` tuples.
"""

import itertools
import math
from collections.abc import Mapping

import numpy as np

from .._shared.checks import check_number
from .._shared.deprecation import warn_moved
from ..errors import InvalidGridError, InvalidOptionError, check_choice
from ..maps.grid import Grid, require_grid
from .feedback import FeedbackError, _call, _dict_with, _fmt, _number, _plural, _truth, _wrong, check_mode
from .stepwise import HEURISTICS, PaperSearch

__all__ = [
    "HEURISTIC_QUERY",
    "LAB_COSTS_MAP",
    "LAB_HEURISTIC_MAP",
    "FeedbackError",
    "admissibility",
    "check_admissibility",
    "check_admissible",
    "check_costs",
    "check_extra_cost",
    "check_heuristic",
    "check_path_cost",
    "check_step_cost",
    "check_value",
    "compare_heuristics",
    "lab_grid",
    "reference_heuristic",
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
_MOVES = ((-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1))


def lab_grid(rows):
    """A :class:`Grid` from rows of text: ``#`` obstacle, ``.`` free, ``S`` start, ``G`` goal.

    Examples
    --------
    >>> lab_grid(LAB_COSTS_MAP).start, lab_grid(LAB_COSTS_MAP).goal
    ((3, 0), (0, 5))
    >>> lab_grid(["S.x"])
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidGridError: rows: row 0, column 2 is 'x'; a lab map has only '#', '.', 'S' and 'G'
    """
    if isinstance(rows, (str, bytes)) or not isinstance(rows, (list, tuple)):
        raise TypeError(f"rows must be a list or tuple of str (one per row), got {type(rows).__name__}")
    for r, row in enumerate(rows):
        if not isinstance(row, str):
            raise TypeError(f"rows: row {r} must be a str, got {type(row).__name__}")
        for c, ch in enumerate(row):
            if ch not in _TEXT:
                raise InvalidGridError(f"rows: row {r}, column {c} is {ch!r}; a lab map has only "
                                       "'#', '.', 'S' and 'G'")
    if not rows or len({len(row) for row in rows}) != 1 or not rows[0]:
        raise InvalidGridError(f"rows must be one or more rows of the same, non-zero length, got lengths "
                               f"{[len(row) for row in rows]}")
    return Grid.from_codes(np.array([[_TEXT[ch] for ch in row] for row in rows]))


def _units_hint(got, want, tol=1e-6):
    if want and abs(got * 10 - want) <= tol:
        return "units-x10", " Likely cause: units: the paper's costs are ten times the distance in cells."
    if want and abs(got - want * 10) <= tol:
        return "units-x10", " Likely cause: units: multiplied by 10 once too often."
    return None, ""


# ----------------------------------------------------------------- lab 1: costs
def check_step_cost(fn, *, mode="formative", seed=None):
    """Check ``fn(a, b)``: the paper's cost of one step between neighbouring cells (Eq. 3).

    Examples
    --------
    >>> check_step_cost(lambda a, b: 10 * math.dist(a, b))
    >>> check_step_cost(lambda a, b: 10.0)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: step_cost((2, 2), (1, 3)) returned 10.0, but a diagonal step costs 10 x sqrt 2 = 14.142 (Eq. 3: ten times the Euclidean length of the step). Likely cause: the diagonal priced as a straight step. [diagonal-cost]
    >>> check_step_cost(lambda a, b: 10.0, mode="summative", seed=1)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: step_cost is wrong for a diagonal step (it returned 10.0 for one). Likely cause: the diagonal priced as a straight step. [diagonal-cost]
    """
    check_mode(mode, seed)
    if mode == "shape":
        _number(_call(fn, (2, 2), (2, 3), name="step_cost"), "step_cost((2, 2), (2, 3))")
        return
    if mode == "summative":
        rng = np.random.default_rng(seed)
        cells = [tuple(int(v) for v in rng.integers(1, 400, 2)) for _ in range(4)]
    else:
        cells = [(2, 2), (0, 5)]
    for a in cells:
        for dr, dc in _MOVES:
            b = (a[0] + dr, a[1] + dc)
            call = f"step_cost({a}, {b})"
            got = _number(_call(fn, a, b, name="step_cost"), call)
            diagonal = bool(dr and dc)
            want = _R2 if diagonal else 10.0
            if abs(got - want) <= 1e-6:
                continue
            code, hint = _units_hint(got, want)
            if code is None and diagonal and abs(got - 10) < 1e-6:
                code, hint = "diagonal-cost", " Likely cause: the diagonal priced as a straight step."
            elif code is None and diagonal and abs(got - 20) < 1e-6:
                code, hint = "diagonal-cost", (" Likely cause: the diagonal counted as two straight steps "
                                               "(Manhattan).")
            code = code or "step-cost"
            kind = "a diagonal step costs 10 x sqrt 2 = 14.142" if diagonal else "a straight step costs 10"
            raise _wrong(mode, code,
                         f"{call} returned {_fmt(got)}, but {kind} (Eq. 3: ten times the Euclidean "
                         f"length of the step).{hint}",
                         f"step_cost is wrong for a {'diagonal' if diagonal else 'straight'} step (it "
                         f"returned {_fmt(got)} for one).{hint}", cell=b)


def _steps(path):
    d = [abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in itertools.pairwise(path)]
    return d.count(1), d.count(2)


def check_path_cost(fn, *, step_cost=None, mode="formative", seed=None):
    """Check ``fn(path)``: ``G`` at the end of a path, the sum of its step costs (Eq. 2).

    Pass the student's ``step_cost``: a ``path_cost`` that adds up a wrong
    ``step_cost`` correctly is not charged again (the mistake is Exercise 1's).

    Examples
    --------
    >>> check_path_cost(lambda p: sum(10 * math.dist(a, b) for a, b in zip(p, p[1:])))
    >>> check_path_cost(lambda p: 10 * len(p))
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: path_cost([(0, 0)]) returned 10.0, but G = 0.000 (a path of 0 straight and 0 diagonal steps costs the sum of its step costs). Likely cause: you counted cells, not steps (a one-cell path has no step). [path-cost]
    """
    check_mode(mode, seed)
    if mode == "shape":
        _number(_call(fn, [(0, 0), (0, 1)], name="path_cost"), "path_cost([(0, 0), (0, 1)])")
        return
    if mode == "summative":
        rng = np.random.default_rng(seed)
        paths = [[(7, 3)]]
        for n in (3, 6, 9):
            p = [tuple(int(v) for v in rng.integers(20, 300, 2))]
            for m in rng.integers(0, 8, n):
                p.append((p[-1][0] + _MOVES[m][0], p[-1][1] + _MOVES[m][1]))
            paths.append(p)
    else:
        paths = [[(0, 0)], [(0, 0), (0, 1)], [(0, 0), (1, 1), (1, 2)],
                 [(3, 3), (2, 2), (1, 1), (0, 1), (0, 2)], [(4, 0), (3, 0), (2, 0), (1, 1)]]
    for p in paths:
        straight, diag = _steps(p)
        want = 10 * straight + _R2 * diag
        got = _number(_call(fn, list(p), name="path_cost"), f"path_cost({p})")
        if abs(got - want) <= 1e-6:
            continue
        if step_cost is not None and abs(got - sum(_number(_call(step_cost, a, b, name="step_cost"),
                                                           "step_cost") for a, b in itertools.pairwise(p))) < 1e-6:
            continue          # right given the student's own step_cost: Exercise 1 counts that mistake
        code, hint = _units_hint(got, want)
        if code is None:
            code = "path-cost"
            if abs(got - 10 * len(p)) < 1e-6 or abs(got - want - 10) < 1e-6:
                hint = " Likely cause: you counted cells, not steps (a one-cell path has no step)."
            elif diag and abs(got - 10 * (straight + diag)) < 1e-6:
                code, hint = "diagonal-cost", " Likely cause: every step priced 10, diagonals too."
            elif step_cost is not None:
                hint = " Likely cause: a step left out or counted twice; add step_cost over each pair."
        raise _wrong(mode, code,
                     f"path_cost({p}) returned {_fmt(got)}, but G = {want:.3f} (a path of {straight} "
                     f"straight and {diag} diagonal steps costs the sum of its step costs).{hint}",
                     f"path_cost({p}) returned {_fmt(got)}, not the sum of the step costs along the "
                     f"path ({_plural(straight, 'straight step')}, {_plural(diag, 'diagonal step')})."
                     f"{hint}", cell=p[-1])


def _pick_row(row, k):
    try:
        node, g, h, f = row
        node = (int(node[0]), int(node[1]))
    except (TypeError, ValueError, IndexError):
        raise FeedbackError(f"pick {k}: {row!r} is not (node, G, H, F) with node = (row, col)",
                            code="wrong-type", cell=k) from None
    g, h, f = (_number(v, f"pick {k}: {what}") for v, what in ((g, "G"), (h, "H"), (f, "F")))
    return node, g, h, f


def check_costs(picks, grid=None, start=None, goal=None, *, n=4, tol=0.05, mode="formative", seed=None):
    """Check hand-computed Step-7 picks ``[(node, G, H, F), ...]`` against the step-through.

    ``grid`` defaults to :data:`LAB_COSTS_MAP` (a test cell should not pass the
    notebook's ``grid``: a rebinding would change the reference); the first
    ``n`` picks are compared, each value within ``tol`` (rounded by hand; ``F``
    may be rounded from its exact value or be the sum of the rounded G and H).

    Examples
    --------
    >>> check_costs([((3, 0), 0, 58.31, 58.31), ((2, 1), 14.14, 44.72, 58.86),
    ...              ((3, 1), 10, 50, 60), ((2, 2), 24.14, 36.06, 60.20)])
    >>> check_costs([((3, 0), 0, 58.31, 58.31), ((3, 1), 10, 50, 60)], n=2)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: pick 2: you picked (3, 1), but Step 7 picks (2, 1): its F = 58.86 is the smallest on the open list (yours has F = 60.00). [pick-order]
    >>> check_costs([((0, 3), 0, 58.31, 58.31)], n=1, mode="summative")
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: pick 1: (0, 3) is not the node Step 7 picks. Likely cause: (x, y) = (col, row) written for (row, col); rows count from the top. [xy-for-rowcol]
    """
    check_mode(mode, seed)
    if grid is not None:
        require_grid(grid)
    n = check_number(n, "n", low=1, integer=True)
    check_number(tol, "tol", low=0)
    if not isinstance(picks, (list, tuple)):
        raise FeedbackError(f"give a list of picks (node, G, H, F), not {type(picks).__name__}", code="wrong-type")
    picks = list(picks)
    if len(picks) < n:
        raise FeedbackError(f"you gave {_plural(len(picks), 'pick')}; give the first {n} Step-7 picks as "
                            "(node, G, H, F)", code="incomplete")
    rows = [_pick_row(row, k) for k, row in enumerate(picks[:n], start=1)]
    if mode == "shape":
        return
    grid = lab_grid(LAB_COSTS_MAP) if grid is None else grid
    search = PaperSearch(grid, start, goal)
    seen = {}
    for k, (node, g, h, f) in enumerate(rows, start=1):
        step = search.step()
        if node != step.node:
            mine = seen.get(node)
            if node[::-1] == step.node:
                code, hint = "xy-for-rowcol", (" Likely cause: (x, y) = (col, row) written for (row, col); "
                                               "rows count from the top.")
            else:
                code, hint = "pick-order", " Step 7 picks the open node of smallest F (ties: the larger G)."
            why = f" (yours has F = {mine.F:.2f})" if mine is not None else \
                " (yours is not on the open list at this point)"
            raise _wrong(mode, code, f"pick {k}: you picked {node}, but Step 7 picks {step.node}: its "
                         f"F = {step.F:.2f} is the smallest on the open list{why}."
                         + (hint if code == "xy-for-rowcol" else ""),
                         f"pick {k}: {node} is not the node Step 7 picks.{hint}", cell=k)
        for what, got, want in (("G", g, step.G), ("H", h, step.H)):
            if abs(got - want) <= tol:
                continue
            code, hint = _units_hint(got, want, tol)
            if what == "H":
                dist = math.dist(node, search.goal)
                rule = f"10 x the straight-line distance {dist:.3f} to the goal {search.goal}"
                d = (abs(node[0] - search.goal[0]), abs(node[1] - search.goal[1]))
                if code is None and abs(got - 10 * sum(d)) <= tol:
                    hint = " Likely cause: the Manhattan distance; Eq. 4 is the Euclidean one."
                code = code or "h-value"
                hidden = f"pick {k}, node {node}: your H = {_fmt(got)} is not ten times the straight-line " \
                         f"distance to the goal (Eq. 4).{hint}"
            else:
                rule = f"G of its parent {step.parent} + the step from it" if step.parent else "the start"
                code = code or "g-value"
                hidden = f"pick {k}, node {node}: your G = {_fmt(got)} is not G of its parent plus the " \
                         f"step cost (Eq. 2).{hint}"
            raise _wrong(mode, code, f"pick {k}, node {node}: your {what} = {_fmt(got)}, but {what} = "
                         f"{want:.2f} ({rule}).{hint}", hidden, cell=k)
        if abs(f - step.F) > tol and abs(f - (g + h)) > tol:
            raise _wrong(mode, "f-value", f"pick {k}, node {node}: your F = {_fmt(f)} is not G + H = "
                         f"{step.F:.2f} (Eq. 1).", f"pick {k}, node {node}: your F = {_fmt(f)} is not "
                         "G + H (Eq. 1).", cell=k)
        seen = {e.node: e for e in step.open}


# ------------------------------------------------------------ lab 2: heuristics
def reference_heuristic(name):
    """The library's heuristic ``name`` as a function ``h(cell, goal)`` in paper units.

    Examples
    --------
    >>> round(reference_heuristic("octile")((3, 4), (0, 0)), 3)
    52.426
    """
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
    """The exact cost from every cell to ``goal`` (paper units; ``inf`` where unreachable).

    Examples
    --------
    >>> true_remaining_cost(lab_grid(["S.#", "..G"]), (1, 2)).round(2).tolist()
    [[24.14, 20.0, inf], [20.0, 10.0, 0.0]]
    """
    from ..planning.search import astar

    require_grid(grid)
    goal = grid.check_endpoint(goal, "goal")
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
        ``true`` there (and ``excess``, ``h`` minus ``true``).  ``grid``
        defaults to an open 6 x 6 map with the goal at (0, 0).

    Examples
    --------
    >>> admissibility(reference_heuristic("octile"))["admissible"]
    True
    >>> worst = admissibility(reference_heuristic("manhattan"))
    >>> worst["admissible"], worst["cell"], round(worst["h"], 1), round(worst["true"], 1)
    (False, (5, 5), 100.0, 70.7)
    """
    grid = Grid(np.zeros((6, 6), bool)) if grid is None else require_grid(grid)
    goal = grid.check_endpoint((0, 0) if goal is None else goal, "goal")
    true = _open_true(grid.shape, goal) if not grid.blocked.any() else true_remaining_cost(grid, goal)
    worst = {"admissible": True, "cell": None, "h": None, "true": None, "excess": 0.0}
    for cell in map(tuple, np.argwhere(np.isfinite(true))):
        cell = (int(cell[0]), int(cell[1]))
        value = _number(_call(h, cell, goal, name=getattr(h, "__name__", "h"), guard=False),
                        f"{getattr(h, '__name__', 'h')}({cell}, {goal})")
        if value - true[cell] > max(worst["excess"], 1e-9):
            worst = {"admissible": False, "cell": cell, "h": value, "true": float(true[cell]),
                     "excess": float(value - true[cell])}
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
    >>> check_admissible(lambda c, g: 10 * (abs(c[0] - g[0]) + abs(c[1] - g[1])))
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: your H overestimates at (5, 5): 100.0 > true remaining cost 70.7 — an inadmissible heuristic [inadmissible]
    """
    worst = admissibility(h, grid, goal)
    if not worst["admissible"]:
        raise FeedbackError(_overestimates(worst), code="inadmissible", cell=worst["cell"])


def check_heuristic(h, name, *, mode="formative", seed=None):
    """Check that ``h(cell, goal)`` is the heuristic ``name`` (paper units).

    ``name`` is one of ``"zero"``, ``"manhattan"``, ``"euclidean"``,
    ``"octile"``.  A heuristic that should be admissible but overestimates
    somewhere is reported as such.

    Examples
    --------
    >>> check_heuristic(lambda c, g: 10 * math.dist(c, g), "euclidean")
    >>> check_heuristic(lambda c, g: 10 * (abs(c[0] - g[0]) + abs(c[1] - g[1])), "euclidean")
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: your H overestimates at (5, 5): 100.0 > true remaining cost 70.7 — an inadmissible heuristic; the euclidean H is 10 x sqrt(d_row^2 + d_col^2) [inadmissible]
    """
    check_mode(mode, seed)
    check_choice(name, tuple(_FORMULAS), "heuristic")
    if mode == "shape":
        _number(_call(h, (3, 4), (0, 0), name=f"h_{name}"), f"h_{name}((3, 4), (0, 0))")
        return
    ref = reference_heuristic(name)
    if mode == "summative":
        rng = np.random.default_rng(seed)
        probes = [(tuple(int(v) for v in rng.integers(0, 60, 2)), tuple(int(v) for v in rng.integers(0, 60, 2)))
                  for _ in range(12)]
        probes.append(((9, 9), (9, 9)))
    else:
        if name != "manhattan":
            worst = admissibility(h)
            if not worst["admissible"]:
                raise FeedbackError(f"{_overestimates(worst)}; the {name} H is {_FORMULAS[name]}",
                                    code="inadmissible", cell=worst["cell"])
        probes = [((3, 4), (0, 0)), ((0, 0), (3, 4)), ((2, 7), (5, 1)), ((4, 4), (4, 4)), ((6, 1), (0, 1)),
                  ((1, 1), (9, 8)), ((7, 3), (2, 2))]
    for cell, goal in probes:
        got = _number(_call(h, cell, goal, name=f"h_{name}"), f"h_{name}({cell}, {goal})")
        want = ref(cell, goal)
        if abs(got - want) <= 1e-6:
            continue
        code, hint = _units_hint(got, want)
        dr, dc = abs(cell[0] - goal[0]), abs(cell[1] - goal[1])
        if code is None:
            code = "heuristic-formula"
            if name == "octile" and abs(got - (10 * max(dr, dc) + _R2 * min(dr, dc))) < 1e-6:
                hint = " Likely cause: octile without the -1: the diagonal part is (sqrt 2 - 1) x min."
            elif name == "euclidean" and abs(got - 10 * (dr + dc)) < 1e-6:
                hint = " Likely cause: Manhattan written for Euclidean."
            elif got > want and name != "manhattan":
                code, hint = "inadmissible", " It overestimates: this H is no longer admissible."
        raise _wrong(mode, code, f"your {name} H at {cell} with the goal at {goal} is {_fmt(got)}, expected "
                     f"{want:.3f} = {_FORMULAS[name]}.{hint}",
                     f"your {name} H at {cell} with the goal at {goal} is {_fmt(got)}: not "
                     f"{_FORMULAS[name]}.{hint}", cell=cell)


def check_admissibility(answers, *, mode="formative", seed=None):
    """Check ``{heuristic name: admissible?}`` for the four heuristics on an 8-connected grid.

    ``True``/``False`` may also be given as ``1``/``0``.

    Examples
    --------
    >>> check_admissibility({"zero": True, "manhattan": False, "euclidean": True, "octile": 1})
    >>> check_admissibility({"zero": True, "manhattan": True, "euclidean": True, "octile": True})
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: you marked 'manhattan' admissible, but on an 8-connected grid it overestimates at (5, 5): 100.0 > true remaining cost 70.7 (the goal at (0, 0)) — an inadmissible heuristic [admissibility]
    """
    check_mode(mode, seed)
    _dict_with(answers, _FORMULAS, form="{name: True or False}",
               missing=lambda m: (f"no answer for {', '.join(map(repr, m))}: give one for each of "
                                  f"{', '.join(map(repr, _FORMULAS))}"))
    said = {name: _truth(answers[name], f"the answer for {name!r}") for name in _FORMULAS}
    if mode == "shape":
        return
    for name in _FORMULAS:
        worst = admissibility(reference_heuristic(name))
        if said[name] == worst["admissible"]:
            continue
        hidden = f"{name!r} is marked the wrong way round. Compare H with the true cost of the best " \
                 "8-connected path on a map without obstacles."
        if said[name]:
            raise _wrong(mode, "admissibility", f"you marked {name!r} admissible, but on an 8-connected grid "
                         f"it overestimates at {worst['cell']}: {worst['h']:.1f} > true remaining cost "
                         f"{worst['true']:.1f} (the goal at (0, 0)) — an inadmissible heuristic",
                         hidden, cell=name)
        why = {"zero": "0 never exceeds a cost",
               "euclidean": "no path is shorter than the straight line",
               "octile": "it is the exact cost when there are no obstacles, and obstacles "
                         "only make paths longer"}[name]
        raise _wrong(mode, "admissibility", f"you marked {name!r} inadmissible, but it never overestimates: "
                     f"{why}", hidden, cell=name)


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

    if not isinstance(heuristics, Mapping):
        raise TypeError(f"heuristics must be a dict {{label: name or h(cell, goal)}}, got "
                        f"{type(heuristics).__name__}")
    if not heuristics:
        raise InvalidOptionError("heuristics is empty: give at least one {label: name or h(cell, goal)}")
    for label, h in heuristics.items():
        if not callable(h):
            check_choice(h, HEURISTICS, f"heuristics[{label!r}]")
    if grid is None:
        grid = lab_grid(LAB_HEURISTIC_MAP)
        start, goal = HEURISTIC_QUERY if start is None and goal is None else (start, goal)
    require_grid(grid)
    best = astar(grid, start, goal).cost
    rows = []
    for label, h in heuristics.items():
        r = paper_astar(grid, start, goal, heuristic=h, record=False)
        rows.append({"heuristic": label, "expanded": r.expanded, "cost": r.cost,
                     "optimal": bool(abs(r.cost - best) <= 1e-9)})
    return pd.DataFrame(rows).set_index("heuristic")


def check_extra_cost(value, *, h_manhattan=None, h_euclidean=None, tol=0.05, mode="formative", seed=None):
    """Check Lab 2's Exercise 3: how much more the Manhattan H's path costs than the optimum.

    The reference is computed here, on :data:`LAB_HEURISTIC_MAP` with
    :data:`HEURISTIC_QUERY` (paper units).  Pass the student's heuristics:
    an answer that follows from a wrong ``h_manhattan`` or ``h_euclidean``
    is pointed at that function (the root cause).

    Examples
    --------
    >>> check_extra_cost(17.57)
    >>> check_extra_cost(1.757)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: the extra cost of the Manhattan path is 1.757, but the paper's search measures 17.57 (paper units). Likely cause: units: the paper's costs are ten times the distance in cells. [units-x10]
    """
    from ..planning.search import astar
    from .stepwise import paper_astar

    check_mode(mode, seed)
    check_number(tol, "tol", low=0)
    got = _number(value, "extra_cost")
    if mode == "shape":
        return
    grid = lab_grid(LAB_HEURISTIC_MAP)
    start, goal = HEURISTIC_QUERY
    best = astar(grid, start, goal).cost
    manhattan = paper_astar(grid, start, goal, heuristic="manhattan", record=False).cost
    want = manhattan - best
    if abs(got - want) <= tol:
        return
    for mine, name in ((h_manhattan, "manhattan"), (h_euclidean, "euclidean")):
        if mine is None:
            continue
        try:
            check_heuristic(mine, name)
        except (FeedbackError, NotImplementedError):
            raise _wrong(mode, "inherited", f"your extra cost {_fmt(got)} comes from your h_{name}, which is "
                         f"wrong (Exercise 1): fix h_{name} first and run the cells again.") from None
    code, hint = _units_hint(got, want, tol)
    if code is None:
        code = "extra-cost"
        if abs(got + want) <= tol:
            hint = " Likely cause: the difference taken the wrong way round (Manhattan minus optimal)."
        elif abs(got - manhattan) <= tol or abs(got - best) <= tol:
            hint = " Likely cause: a cost given where the difference of two costs is asked."
    raise _wrong(mode, code, f"the extra cost of the Manhattan path is {_fmt(got)}, but the paper's search "
                 f"measures {want:.2f} (paper units).{hint}",
                 f"the extra cost of the Manhattan path, {_fmt(got)}, is not the difference of the two "
                 f"paths' costs (paper units).{hint}")


def check_value(name, got, expected, *, tol=0.05, unit=""):
    """Compare a measured number with the library's (within ``tol``), with a named message.

    For formative use: the message prints the expected value.

    Examples
    --------
    >>> check_value("the path length with k = 1", 44.8, 44.799, unit=" cells")
    >>> check_value("the path length with k = 1", 46, 44.799, unit=" cells")
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: the path length with k = 1: you have 46.0 cells, the library measures 44.80 cells [wrong]
    """
    for option, text in (("name", name), ("unit", unit)):
        if not isinstance(text, str):
            raise TypeError(f"{option} must be a str, got {type(text).__name__}")
    check_number(tol, "tol", low=0)
    e = check_number(expected, "expected", finite=False)
    g = _number(got, name)
    e = float(e)
    ok = g == e if math.isinf(e) else abs(g - e) <= tol
    if not ok:
        raise FeedbackError(f"{name}: you have {_fmt(g)}{unit}, the library measures {e:.2f}{unit}")


_MOVED = {name: "checks_maps" for name in
          ("check_corner_rule", "check_inflation", "check_max_layers", "check_tradeoff", "tradeoff_table")}


def __getattr__(name):
    """The Lab 3-4 checks moved to :mod:`safenav.teaching.checks_maps` (0.3.0)."""
    if name in _MOVED:
        import importlib

        warn_moved(f"safenav.teaching.checks.{name}", f"safenav.teaching.{name}", removal="0.4.0")
        return getattr(importlib.import_module(f"safenav.teaching.{_MOVED[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
