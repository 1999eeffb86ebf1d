"""Feedback for Labs 3 and 4 (virtual obstacles, corner cutting and the robot's size).

The same conventions as :mod:`safenav.teaching.checks`: ``mode=`` (formative,
shape, summative with ``seed=``), a :class:`~safenav.teaching.feedback.FeedbackError`
with a stable code, delegation to the library refused.  Every reference is
computed here (the paper map, :func:`safenav.inflate`), never read from a
notebook cell.  Lab 5 (round robots) is in :mod:`safenav.teaching.checks_disc`.
"""

import math

import numpy as np

from .._shared.checks import check_number, check_numbers
from ..errors import InvalidQueryError
from ..maps.grid import Grid, require_grid
from ..maps.inflation import inflate
from .checks import lab_grid
from .feedback import (
    FeedbackError,
    _board,
    _call,
    _dict_with,
    _fmt,
    _number,
    _plural,
    _truth,
    _whole,
    _wrong,
    check_mode,
)

__all__ = ["check_corner_rule", "check_inflation", "check_max_layers", "check_robot_radius",
           "check_tradeoff", "tradeoff_table"]

_INFLATION_MAPS = (("........", "........", "...##...", "........", "........", "........", "........"),
                   ("#.......", "........", ".......#", "........", "###.....", "........"),
                   ("#######", "...#...", "...#...", "...#...", "......."))
_RING_LAYERS = (0, 1, 2, 3)


def _inflation_maps(mode, seed):
    if mode == "summative":
        rng = np.random.default_rng(seed)
        maps = []
        for _ in range(4):
            rows, cols = (int(v) for v in rng.integers(6, 14, 2))
            codes = (rng.random((rows, cols)) < 0.1).astype(np.int8)
            codes[int(rng.integers(rows)), 0] = 1          # obstacles on the edges catch a wrap-around
            codes[rows - 1, int(rng.integers(cols))] = 1
            maps.append(codes)
        return maps
    maps = [lab_grid(rows).codes().astype(np.int8) for rows in _INFLATION_MAPS]
    maps.append((np.random.default_rng(12).random((10, 12)) < 0.12).astype(np.int8))
    return maps


def _rings(codes, k, *, metric="chebyshev", wrap=False):
    """Free cells within distance k of an obstacle made 2: the variants the likely mistakes produce."""
    obstacle = codes == 1
    near = np.zeros_like(obstacle)
    for dr in range(-k, k + 1):
        for dc in range(-k, k + 1):
            if metric == "manhattan" and abs(dr) + abs(dc) > k:
                continue
            if wrap:
                near |= np.roll(obstacle, (dr, dc), axis=(0, 1))
            else:
                rows, cols = obstacle.shape
                near[max(dr, 0):rows + min(dr, 0), max(dc, 0):cols + min(dc, 0)] |= \
                    obstacle[max(-dr, 0):rows + min(-dr, 0), max(-dc, 0):cols + min(-dc, 0)]
    out = codes.copy()
    out[near & (codes == 0)] = 2
    return out


def _reference(codes, k):
    return inflate(Grid(codes == 1), layers=k).codes()


def check_inflation(fn, *, layers=_RING_LAYERS, mode="formative", seed=None):
    """Check ``fn(codes, k)``: k rings of virtual obstacles (code 2) around the obstacles (1).

    ``codes`` is an integer array (0 free, 1 obstacle); the answer must be a
    new array of the same shape in which every free cell at Chebyshev
    distance ``<= k`` from an obstacle cell is 2, as ``sn.inflate(grid,
    layers=k)``; ``fn`` must not change its argument, nor call the library.

    Examples
    --------
    >>> check_inflation(lambda codes, k: codes + 2 * (codes == 0) * (k > 5), layers=(1,))
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: with k = 1 on this map (# obstacle, X the cell):
        . . . . . . . .
        . . X . . . . .
        . . . # # . . .
        . . . . . . . .
        . . . . . . . .
        . . . . . . . .
        . . . . . . . .
    cell (1, 2) should be virtual (2): it is 1 cell (Chebyshev) from the obstacle at (2, 3), but your result has 0. Likely cause: 0 rings drawn for 1 ring. [off-by-one-rings]
    """
    check_mode(mode, seed)
    layers = tuple(int(k) for k in check_numbers(layers, "layers", low=0, integer=True))
    maps = _inflation_maps(mode, seed)
    for k in (layers[-1:] if mode == "shape" else layers):
        for codes in (maps[:1] if mode == "shape" else maps):
            given = codes.copy()
            out = _call(fn, given, k, name="inflate_rings")
            if not np.array_equal(given, codes):
                r, c = (int(v) for v in np.argwhere(given != codes)[0])
                raise FeedbackError(f"inflate_rings changed the array it was given (cell ({r}, {c}) became "
                                    f"{given[r, c]}); work on a copy: codes.copy()", code="mutates-input",
                                    cell=(r, c))
            if out is None:
                raise FeedbackError("inflate_rings returned None: did you forget the `return`?",
                                    code="no-return")
            out = np.asarray(out)
            if out.shape != codes.shape or not np.issubdtype(out.dtype, np.number):
                raise FeedbackError(f"for a map of shape {codes.shape} inflate_rings returned an array of "
                                    f"shape {out.shape} and type {out.dtype}: give codes of the same shape",
                                    code="wrong-type")
            if mode == "shape":
                continue
            want = _reference(codes, k)
            bad = np.argwhere(out != want)
            if len(bad):
                _explain(mode, k, codes, out, want, tuple(int(v) for v in bad[0]))


def _diagnose(k, codes, out):
    if np.any((codes == 1) & (out != 1)):
        return "obstacle-overwritten", "Real obstacles stay 1."
    if k and np.array_equal(out, _rings(codes, k, wrap=True)):
        return "wrap-around", "Likely cause: np.roll wraps around the edges: an obstacle at one edge marks the other."
    if k and np.array_equal(out, _rings(codes, k, metric="manhattan")):
        return "diamond", ("Likely cause: a diamond (|d_row| + |d_col| <= k, only 4 neighbours for k = 1); rings "
                           "are squares (Chebyshev), diagonal neighbours included.")
    for other in (k - 1, k + 1):
        if other >= 0 and np.array_equal(out, _reference(codes, other)):
            return "off-by-one-rings", f"Likely cause: {_plural(other, 'ring')} drawn for {_plural(k, 'ring')}."
    return "chebyshev", ""


def _explain(mode, k, codes, out, want, cell):
    code, hint = _diagnose(k, codes, out)
    got, right = int(out[cell]), int(want[cell])
    obstacles = np.argwhere(codes == 1)
    d = np.max(np.abs(obstacles - np.array(cell)), axis=1)
    near = tuple(int(v) for v in obstacles[int(np.argmin(d))])
    dist = int(d.min())
    board = f"with k = {k} on this map (# obstacle, X the cell):{_board(codes, cell)}\n"
    if right == 1:
        rule = f"cell {cell} is a real obstacle (1) but your result has {got}: real obstacles stay 1"
        short = f"with k = {k} your result changes a real obstacle (1) into {got}"
    elif right == 2:
        rule = (f"cell {cell} should be virtual (2): it is {_plural(dist, 'cell')} (Chebyshev) from the "
                f"obstacle at {near}, but your result has {got}")
        short = f"with k = {k} your result leaves free a cell within {_plural(k, 'cell')} (Chebyshev) of an obstacle"
    else:
        rule = (f"cell {cell} should stay free (0): its nearest obstacle, at {near}, is "
                f"{_plural(dist, 'cell')} away (Chebyshev: the larger of the row and column distances), "
                f"more than k = {k}, but your result has {got}")
        short = f"with k = {k} your result marks a cell farther than {_plural(k, 'cell')} (Chebyshev) from every obstacle"
    hint = f". {hint}" if hint else ""
    raise _wrong(mode, code, f"{board}{rule}{hint}", f"{short}{hint or '.'}", cell=cell)


def _paper():
    from ..paper.environment import paper_grid

    return paper_grid()


def _found(grid, start, goal, k):
    from ..planning.search import astar

    return astar(inflate(grid, layers=k), start, goal).found


def check_max_layers(k, grid=None, start=None, goal=None, *, mode="formative", seed=None):
    """Check the largest number of rings ``k`` that still leaves a path (default: the paper map).

    The reference is computed here (a test cell should not pass the
    notebook's ``grid``); ``3.0`` counts as ``3``.

    Examples
    --------
    >>> check_max_layers(3.0)
    >>> check_max_layers(4)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: with k = 4 rings there is no path from (40, 5) to (36, 44): the virtual obstacles close every gap; the largest k is smaller [max-layers-high]
    """
    check_mode(mode, seed)
    if grid is not None:
        require_grid(grid)
    k = _whole(k, "largest_k")
    if k < 0:
        raise FeedbackError(f"largest_k = {k}: a number of rings is >= 0", code="not-a-number")
    if mode == "shape":
        return
    grid = _paper() if grid is None else grid
    start = grid.start if start is None else start
    goal = grid.goal if goal is None else goal
    if not _found(grid, start, goal, 0):
        raise InvalidQueryError(f"there is no path from {start} to {goal} even without rings: no largest k "
                                "to check")
    if not _found(grid, start, goal, k):
        raise _wrong(mode, "max-layers-high", f"with k = {_plural(k, 'ring')} there is no path from {start} to "
                     f"{goal}: the virtual obstacles close every gap; the largest k is smaller",
                     f"with k = {_plural(k, 'ring')} the start and goal are cut apart: too many rings", cell=k)
    if _found(grid, start, goal, k + 1):
        raise _wrong(mode, "max-layers-low", f"with {_plural(k + 1, 'ring')} there is still a path from {start} "
                     f"to {goal}: try more rings",
                     f"k = {k} is not the largest: one more ring still leaves a path", cell=k)


# ------------------------------------------------ lab 4: corner cutting and size
def _pattern(blocked, cell, move):
    r0, c0 = cell
    rows = []
    for r in range(r0 - 1, r0 + 2):
        line = []
        for c in range(c0 - 1, c0 + 2):
            inside = 0 <= r < blocked.shape[0] and 0 <= c < blocked.shape[1]
            line.append("S" if (r, c) == cell else "*" if (r - r0, c - c0) == move and not
                        (inside and blocked[r, c]) else "#" if inside and blocked[r, c] else "." if inside else " ")
        rows.append(" ".join(line))
    return "\n    ".join(rows)


def _may(blocked, cell, move):
    r, c = cell[0] + move[0], cell[1] + move[1]
    rows, cols = blocked.shape
    if not (0 <= r < rows and 0 <= c < cols) or blocked[r, c]:
        return False
    return not (move[0] and move[1] and (blocked[r, cell[1]] or blocked[cell[0], c]))


def _corner_cases(mode, seed):
    moves = [(-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1)]
    if mode == "summative":
        rng = np.random.default_rng(seed)
        for _ in range(6):
            blocked = rng.random(tuple(int(v) for v in rng.integers(4, 9, 2))) < 0.4
            for cell in map(tuple, np.argwhere(~blocked)):
                for move in moves:
                    yield blocked, (int(cell[0]), int(cell[1])), move
        return
    ring = [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2), (2, 1), (2, 0), (1, 0)]
    for bits in range(256):
        blocked = np.zeros((3, 3), bool)
        for i, (r, c) in enumerate(ring):
            blocked[r, c] = bool(bits >> i & 1)
        for move in moves:
            yield blocked, (1, 1), move
    edge = np.zeros((2, 2), bool)
    for cell, move in (((0, 0), (-1, 0)), ((0, 0), (0, -1)), ((1, 1), (1, 1)), ((0, 1), (-1, 1))):
        yield edge, cell, move


def check_corner_rule(fn, *, mode="formative", seed=None):
    """Check ``fn(blocked, cell, move)``, which says whether the robot may step from ``cell`` by ``move``.

    ``blocked`` is a boolean array, ``cell`` ``(row, col)``, ``move``
    ``(d_row, d_col)`` with entries -1, 0, 1.  The rule of
    ``corner_cutting=False``: the target must be inside the map and free,
    and a diagonal step needs both cells beside it free.  Formative: every
    3 x 3 pattern of obstacles around the cell with every move, and the map's
    edges; summative: every free cell and move of random maps.  ``1``/``0``
    count as True/False.

    Examples
    --------
    >>> check_corner_rule(lambda b, c, m: True)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: from (1, 1) the step (-1, -1) to (0, 0) ends on an obstacle, but your function allowed it (S the robot, # obstacles, * the target):
        # . .
        . S .
        . . . [on-obstacle]
    """
    check_mode(mode, seed)
    if mode == "shape":
        _truth(_call(fn, np.zeros((3, 3), bool), (1, 1), (0, 1), name="may_step"), "may_step")
        return
    for blocked, cell, move in _corner_cases(mode, seed):
        got = _truth(_call(fn, blocked.copy(), cell, move, name="may_step"), f"may_step for the step {move}")
        want = _may(blocked, cell, move)
        if got == want:
            continue
        target = (cell[0] + move[0], cell[1] + move[1])
        inside = 0 <= target[0] < blocked.shape[0] and 0 <= target[1] < blocked.shape[1]
        if not inside:
            code, why = "off-map", "leaves the map (check 0 <= row < rows and 0 <= col < cols; a negative index wraps around)"
        elif blocked[target]:
            code, why = "on-obstacle", "ends on an obstacle"
        elif not want:
            side = (target[0], cell[1]) if blocked[target[0], cell[1]] else (cell[0], target[1])
            code, why = "corner-literal", (f"passes the corner of the obstacle at {side}: with corner_cutting=False "
                                           "it is refused (allowing it is the paper's literal rule)")
        else:
            code, why = "corner-too-strict", "is free (the target and, for a diagonal, both cells beside it)"
        verdict = "allowed it" if got else "refused it"
        raise _wrong(mode, code, f"from {cell} the step {move} to {target} {why}, but your function {verdict} "
                     f"(S the robot, # obstacles, * the target):\n    {_pattern(blocked, cell, move)}",
                     f"from {cell} the step {move} {why}, but your function {verdict}", cell=target)


def tradeoff_table(grid=None, layers=_RING_LAYERS):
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

    Examples
    --------
    >>> tradeoff_table(layers=(1,)).round(2).to_dict("records")
    [{'found': True, 'length': 44.8, 'clearance': 2.0, 'body_gap': 1.5}]
    """
    import pandas as pd

    from ..planning.search import astar
    from ..safety.metrics import clearance
    from ..safety.robot import body_clearance

    grid = _paper() if grid is None else require_grid(grid)
    layers = check_numbers(layers, "layers", low=0, integer=True)
    rows = []
    for k in layers:
        p = astar(inflate(grid, layers=k))
        rows.append({"k": k, "found": p.found, "length": p.length,
                     "clearance": clearance(grid, p.path).min if p.found else math.nan,
                     "body_gap": body_clearance(grid, p.path) if p.found else math.nan})
    return pd.DataFrame(rows).set_index("k")


_WHAT = ("length", "clearance", "body_gap")


def check_tradeoff(numbers, *, layers=_RING_LAYERS, tol=0.01, mode="formative", seed=None):
    """Check ``{k: (length, clearance, body_gap)}`` (cells) for every k of ``layers`` on the paper map.

    Every k must be there (an answer for k = 3 alone is incomplete).

    Examples
    --------
    >>> check_tradeoff({k: (42.31, 1.0, 0.5) for k in (0, 1)}, layers=(0, 1))
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: k = 1: your length is 42.31 cells, but the A* path with 1 ring has length 44.80 cells. [length]
    >>> check_tradeoff({3: (81.18, 4.0, 3.5)})
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: no numbers for k = 0, 1, 2: give (length, clearance, body_gap) for every k of 0, 1, 2, 3 [incomplete]
    """
    check_mode(mode, seed)
    layers = check_numbers(layers, "layers", low=0, integer=True)
    check_number(tol, "tol", low=0)
    _dict_with(numbers, layers, form="{k: (length, clearance, body_gap)}",
               missing=lambda m: (f"no numbers for k = {', '.join(map(str, m))}: give (length, clearance, "
                                  f"body_gap) for every k of {', '.join(map(str, layers))}"))
    given = {}
    for k in layers:
        row = numbers[k]
        if not isinstance(row, (tuple, list)) or len(row) != 3:
            raise FeedbackError(f"k = {k}: give (length, clearance, body_gap), not {row!r}", code="wrong-type",
                                cell=k)
        given[k] = [_number(v, f"k = {k}: {what}") for what, v in zip(_WHAT, row, strict=True)]
    if mode == "shape":
        return
    table = tradeoff_table(layers=tuple(layers))
    for k in layers:
        for what, g in zip(_WHAT, given[k], strict=True):
            want = float(table.loc[k, what])
            if abs(g - want) <= tol:
                continue
            code, hint = what, ""
            other = {"clearance": "body_gap", "body_gap": "clearance"}.get(what)
            if other and abs(g - float(table.loc[k, other])) <= tol:
                code, hint = "clearance-for-gap", (" Likely cause: clearance and body gap swapped (centre to "
                                                   "centre vs path line to the obstacle's square).")
            elif abs(g - want * 0.1) <= tol / 10 or abs(g * 0.1 - want) <= tol:
                code, hint = "metres-for-cells", " Likely cause: metres for cells (0.1 m per cell)."
            rings = _plural(k, "ring")
            where = {"length": f"the A* path with {rings} has length",
                     "clearance": f"the A* path with {rings} comes closest to a real obstacle at (centre to centre)",
                     "body_gap": f"a disc robot following the path with {rings} has a gap of"}[what]
            raise _wrong(mode, code, f"k = {k}: your {what} is {_fmt(g)} cells, but {where} {want:.2f} cells.{hint}",
                         f"k = {k}: your {what} ({_fmt(g)} cells) is not the one measured on the A* path with "
                         f"{rings} (real obstacles only){'.' + hint if hint else ''}", cell=k)


def check_robot_radius(radius_m, *, k=1, tol=0.005, mode="formative", seed=None):
    """Check the largest radius (metres) of a disc robot that follows the paper map's path with ``k`` rings.

    Examples
    --------
    >>> check_robot_radius(0.15)
    >>> check_robot_radius(0.3)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: your radius is 0.3 m, but the body gap of the path with 1 ring is 0.15 m. Likely cause: the diameter given for the radius. [diameter-for-radius]
    """
    check_mode(mode, seed)
    check_number(k, "k", low=0, integer=True)
    check_number(tol, "tol", low=0)
    got = _number(radius_m, "radius_k1_m")
    if mode == "shape":
        return
    grid = _paper()
    row = tradeoff_table(grid, layers=(k,)).loc[k]
    want = float(row["body_gap"]) * grid.resolution
    if abs(got - want) <= tol:
        return
    code, hint = "radius", ""
    if abs(got - 2 * want) <= tol:
        code, hint = "diameter-for-radius", " Likely cause: the diameter given for the radius."
    elif abs(got - float(row["body_gap"])) <= tol * 10:
        code, hint = "metres-for-cells", f" Likely cause: cells given for metres ({grid.resolution} m per cell)."
    elif abs(got - float(row["clearance"]) * grid.resolution) <= tol:
        code, hint = "clearance-for-gap", " Likely cause: the clearance (centre to centre) for the body gap."
    raise _wrong(mode, code, f"your radius is {_fmt(got)} m, but the body gap of the path with {_plural(k, 'ring')} "
                 f"is {want:.2f} m.{hint}", f"your radius ({_fmt(got)} m) is not the body gap of the path with "
                 f"{_plural(k, 'ring')}, in metres.{hint}")
