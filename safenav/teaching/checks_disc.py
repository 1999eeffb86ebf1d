"""Feedback for Lab 5 (round robots): square rings, the Euclidean disc and the exact disc C-space.

A disc robot of radius ``r`` centred on a cell collides when the disc touches
an obstacle *square* (contact counts).  Three ways to keep it safe are
compared: ``k`` square rings (``sn.inflate(grid, layers=k)``), the Euclidean
disc measured between cell *centres* (``sn.inflate(grid, radius_m=r)``), and
the exact disc configuration space (``sn.inflate(grid, robot_radius_m=r)``).
A number of rings ``k`` keeps the robot safe when its rings block every cell
the exact configuration space blocks.  Same conventions as
:mod:`safenav.teaching.checks` (``mode=``, ``seed=``, stable codes).
"""

import math
import warnings

import numpy as np

from .._shared.checks import check_number, check_numbers
from ..maps.grid import Grid, require_grid
from ..maps.inflation import inflate
from .checks import lab_grid
from .feedback import FeedbackError, _board, _call, _dict_with, _fmt, _number, _plural, _whole, _wrong, check_mode

__all__ = ["LAB_RADII_M", "check_disc_cspace", "check_disc_lengths", "check_safe_k", "check_wasted_cells",
           "ring_disc_table"]

#: The robot radii (metres) of Lab 5, on the paper map (0.1 m per cell).
LAB_RADII_M = (0.05, 0.1, 0.15, 0.2, 0.25)
_MAPS = (("........", "........", "...##...", "........", "........", "........", "........"),
         ("#.........", "..........", ".......#..", "..........", "###.......", ".........."))
_RADII_CELLS = (1.0, 2.3, 1.5, 0.5)      # the order tells centre distances (1.0) from touching (1.5)


def _exact(codes, r):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)      # a radius that marks nothing is a valid case here
        return inflate(Grid(codes == 1), robot_radius_cells=r).codes()


def _centre_disc(codes, r):
    return inflate(Grid(codes == 1), radius_m=r, metric="euclidean").codes()


def check_disc_cspace(fn, *, radii_cells=_RADII_CELLS, mode="formative", seed=None):
    """Check ``fn(codes, radius_cells)``: the exact configuration space of a disc robot.

    The answer is a new array like ``codes`` (0 free, 1 obstacle) in which
    every free cell whose centre lies within ``radius_cells`` of an obstacle
    *square* (touching counts) is 2.

    Examples
    --------
    >>> check_disc_cspace(lambda codes, r: codes.copy(), radii_cells=(1.0,))
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: with radius 1.0 cells on this map (# obstacle, X the cell):
        . . . . . . . .
        . . X . . . . .
        . . . # # . . .
        . . . . . . . .
        . . . . . . . .
        . . . . . . . .
        . . . . . . . .
    cell (1, 2) should be virtual (2): a disc of radius 1.0 centred there reaches the obstacle square at (2, 3), 0.707 cells away, but your result has 0 [disc]
    """
    check_mode(mode, seed)
    radii_cells = check_numbers(radii_cells, "radii_cells", low=0)
    if mode == "summative":
        rng = np.random.default_rng(seed)
        maps = []
        for _ in range(3):
            shape = tuple(int(v) for v in rng.integers(7, 14, 2))
            codes = (rng.random(shape) < 0.08).astype(np.int8)
            codes[int(rng.integers(shape[0])), 0] = 1
            maps.append(codes)
        radii = (1.0, float(rng.choice([0.8, 1.8, 2.3, 2.5])), 1.5)
    else:
        maps = [lab_grid(rows).codes().astype(np.int8) for rows in _MAPS]
        radii = radii_cells
    for r in (radii[:1] if mode == "shape" else radii):
        for codes in (maps[:1] if mode == "shape" else maps):
            given = codes.copy()
            out = _call(fn, given, r, name="disc_cspace")
            if not np.array_equal(given, codes):
                raise FeedbackError("disc_cspace changed the array it was given; work on a copy: codes.copy()",
                                    code="mutates-input")
            if out is None:
                raise FeedbackError("disc_cspace returned None: did you forget the `return`?", code="no-return")
            out = np.asarray(out)
            if out.shape != codes.shape or not np.issubdtype(out.dtype, np.number):
                raise FeedbackError(f"for a map of shape {codes.shape} disc_cspace returned shape {out.shape}, "
                                    f"type {out.dtype}: give codes of the same shape", code="wrong-type")
            if mode == "shape":
                continue
            want = _exact(codes, r)
            bad = np.argwhere(out != want)
            if len(bad):
                _explain(mode, r, codes, out, want, tuple(int(v) for v in bad[0]))


def _square_distance(codes, cell):
    obstacles = np.argwhere(codes == 1)
    gap = np.maximum(np.abs(obstacles - np.array(cell)) - 0.5, 0.0)
    d = np.hypot(gap[:, 0], gap[:, 1])
    i = int(np.argmin(d))
    return float(d[i]), tuple(int(v) for v in obstacles[i])


def _explain(mode, r, codes, out, want, cell):
    code, hint = "disc", ""
    if np.any((codes == 1) & (out != 1)):
        code, hint = "obstacle-overwritten", "Real obstacles stay 1."
    elif np.array_equal(out, _exact(codes, max(r - 1e-6, 0.0))):
        code, hint = "disc-contact", "Likely cause: `<` where touching counts as a collision: use `<=`."
    elif np.array_equal(out, _centre_disc(codes, r)):
        code, hint = "disc-centre-distance", ("Likely cause: distances to obstacle centres; the disc touches "
                                              "the obstacle's square, up to half a cell (or 0.707 at a corner) nearer.")
    d, near = _square_distance(codes, cell)
    got, right = int(out[cell]), int(want[cell])
    board = f"with radius {r} cells on this map (# obstacle, X the cell):{_board(codes, cell)}\n"
    if right == 1:
        told = f"cell {cell} is a real obstacle (1) but your result has {got}"
        short = f"with radius {r} cells your result changes a real obstacle (1) into {got}"
    elif right == 2:
        told = (f"cell {cell} should be virtual (2): a disc of radius {r} centred there reaches the obstacle square "
                f"at {near}, {d:.3g} cells away, but your result has {got}")
        short = f"with radius {r} cells your result leaves free a cell from which the disc touches an obstacle"
    else:
        told = (f"cell {cell} should stay free (0): the nearest obstacle square, at {near}, is {d:.3g} cells away, "
                f"more than the radius {r}, but your result has {got}")
        short = f"with radius {r} cells your result blocks a cell from which the disc touches no obstacle"
    hint = f". {hint}" if hint else ""
    raise _wrong(mode, code, f"{board}{told}{hint}", f"{short}{hint or '.'}", cell=cell)


def _paper():
    from ..paper.environment import paper_grid

    return paper_grid()


def _safe_k(grid, radius_m):
    blocked = inflate(grid, robot_radius_m=radius_m).blocked
    for k in range(max(grid.shape) + 1):
        if not (blocked & ~inflate(grid, layers=k).blocked).any():
            return k
    return None        # pragma: no cover - k = the map's size blocks everything


def ring_disc_table(grid=None, radii_m=LAB_RADII_M, start=None, goal=None):
    """Square rings, the Euclidean centre-to-centre disc and the exact disc C-space, per robot radius.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``radius_m``: ``safe_k`` (the fewest rings that block every
        cell the exact C-space blocks), the A* path length (cells, NaN without
        a path) on each map (``rings``, ``euclidean``, ``disc``),
        ``euclidean_collides`` (the Euclidean disc's path touches an obstacle)
        and ``wasted`` (cells the safe rings block that the disc could occupy).

    Examples
    --------
    >>> ring_disc_table(radii_m=(0.25,)).loc[0.25, ["safe_k", "wasted"]].tolist()
    [3, 113]
    """
    import pandas as pd

    from ..planning.search import astar
    from ..safety.robot import collides

    grid = _paper() if grid is None else require_grid(grid)
    radii_m = check_numbers(radii_m, "radii_m", low=0)
    rows = []
    for r in radii_m:
        k = _safe_k(grid, r)
        rings, disc = inflate(grid, layers=k), inflate(grid, robot_radius_m=r)
        plans = {name: astar(g, start, goal) for name, g in
                 (("rings", rings), ("euclidean", inflate(grid, radius_m=r)), ("disc", disc))}
        e = plans["euclidean"]
        rows.append({"radius_m": r, "safe_k": k,
                     **{name: p.length if p.found else math.nan for name, p in plans.items()},
                     "euclidean_collides": bool(e.found and collides(grid, e.path, radius_m=r)),
                     "wasted": int((rings.virtual & ~disc.blocked).sum())})
    return pd.DataFrame(rows).set_index("radius_m")


def check_safe_k(answers, *, radii_m=LAB_RADII_M, mode="formative", seed=None):
    """Check ``{radius_m: k}``: the fewest square rings that keep a disc robot safe on the paper map.

    Every radius of ``radii_m`` must be there; ``3.0`` counts as ``3``.

    Examples
    --------
    >>> check_safe_k({0.05: 1, 0.1: 1, 0.15: 2, 0.2: 2, 0.25: 3})
    >>> check_safe_k({0.05: 1, 0.1: 1, 0.15: 2, 0.2: 2, 0.25: 2})
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: radius 0.25 m: with 2 rings a disc of radius 2.5 cells still touches an obstacle from a free cell; the fewest safe rings are 3. Likely cause: the radius in cells rounded, forgetting the half cell between an obstacle's centre and its edge. [safe-k]
    """
    check_mode(mode, seed)
    radii_m = check_numbers(radii_m, "radii_m", low=0)
    _dict_with(answers, radii_m, form="{radius_m: k}",
               missing=lambda m: (f"no k for the radii {', '.join(map(str, m))} m: give one for each of "
                                  f"{', '.join(map(str, radii_m))}"))
    given = {r: _whole(answers[r], f"k for radius {r} m") for r in radii_m}
    if mode == "shape":
        return
    grid = _paper()
    for r in radii_m:
        want, k = _safe_k(grid, r), given[r]
        if k == want:
            continue
        cells = r / grid.resolution
        hint = ""
        if k < want and k in {math.floor(cells + 1e-9), math.ceil(cells - 1e-9), round(cells)}:
            hint = (" Likely cause: the radius in cells rounded, forgetting the half cell between an obstacle's "
                    "centre and its edge.")
        if k < want:
            told = (f"radius {r} m: with {_plural(k, 'ring')} a disc of radius {cells:g} cells still touches an "
                    f"obstacle from a free cell; the fewest safe rings are {want}.{hint}")
            hidden = f"radius {r} m: {_plural(k, 'ring')} leave the disc touching an obstacle from a free cell.{hint}"
        else:
            told = f"radius {r} m: {_plural(k, 'ring')} are safe, but fewer suffice: {want}"
            hidden = f"radius {r} m: {_plural(k, 'ring')} are safe, but not the fewest that are."
        raise _wrong(mode, "safe-k", told, hidden, cell=r)


def check_disc_lengths(lengths, *, radius_m=0.25, tol=0.01, mode="formative", seed=None):
    """Check ``{"rings": length, "disc": length}`` (cells): the A* paths for a disc robot on the paper map.

    ``"rings"`` plans on the fewest safe rings, ``"disc"`` on the exact C-space.

    Examples
    --------
    >>> check_disc_lengths({"rings": 81.18, "disc": 78.25})
    >>> check_disc_lengths({"rings": 81.18, "disc": 52.01})
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: the disc length is 52.01 cells, but the A* path on the exact disc C-space for 0.25 m is 78.25 cells. Likely cause: the Euclidean disc between cell centres (radius_m=), which lets the robot touch obstacles. [cost-of-rings]
    """
    check_mode(mode, seed)
    check_number(radius_m, "radius_m", low=0)
    check_number(tol, "tol", low=0)
    _dict_with(lengths, ("rings", "disc"), form="{'rings': length, 'disc': length}",
               missing=lambda m: f"no length for {', '.join(map(repr, m))}")
    given = {key: _number(lengths[key], f"the {key} length") for key in ("rings", "disc")}
    if mode == "shape":
        return
    row = ring_disc_table(radii_m=(radius_m,)).loc[radius_m]
    for key, what in (("rings", f"the fewest safe rings ({int(row['safe_k'])})"),
                      ("disc", f"the exact disc C-space for {radius_m} m")):
        got, want = given[key], float(row[key])
        if abs(got - want) <= tol:
            continue
        hint = ""
        if abs(got - float(row["euclidean"])) <= tol:
            hint = (" Likely cause: the Euclidean disc between cell centres (radius_m=), which lets the robot "
                    "touch obstacles.")
        elif abs(got - want * 0.1) <= tol:
            hint = " Likely cause: metres for cells."
        raise _wrong(mode, "cost-of-rings", f"the {key} length is {_fmt(got)} cells, but the A* path on {what} is "
                     f"{want:.2f} cells.{hint}", f"the {key} length ({_fmt(got)} cells) is not that of the A* "
                     f"path on {what}.{hint}", cell=key)


def check_wasted_cells(n, *, radius_m=0.25, mode="formative", seed=None):
    """Check the number of cells the fewest safe rings block although the disc robot could stand there.

    Examples
    --------
    >>> check_wasted_cells(113)
    >>> check_wasted_cells(100)
    Traceback (most recent call last):
    ...
    safenav.teaching.feedback.FeedbackError: 100 cells, but the safe rings for 0.25 m block 113 free cells the exact disc C-space leaves free [wasteful-cells]
    """
    check_mode(mode, seed)
    check_number(radius_m, "radius_m", low=0)
    got = _whole(n, "wasted_cells")
    if mode == "shape":
        return
    want = int(ring_disc_table(radii_m=(radius_m,)).loc[radius_m, "wasted"])
    if got != want:
        raise _wrong(mode, "wasteful-cells", f"{_plural(got, 'cell')}, but the safe rings for {radius_m} m block "
                     f"{want} free cells the exact disc C-space leaves free",
                     f"{_plural(got, 'cell')} is not the number of cells the safe rings block but the disc "
                     "could occupy (count cells virtual on the rings and free on the C-space)")
