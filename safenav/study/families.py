"""Map families of the study and their queries: random obstacles and building-like floor plans.

:func:`building_map` draws a floor plan by recursive division: the map is
split by one-cell walls into rooms no smaller than ``min_room_cells`` on a
side, and every wall gets one door of 1-4 cells; the first split is a
corridor 3 cells wide.  :func:`draw_map` draws map ``i`` of a family from the
study's seed alone and its queries for each endpoint regime, recording every
selection rule that removed something (maps redrawn, duplicate queries).

Examples
--------
>>> import numpy as np
>>> from safenav.study.families import building_map
>>> g = building_map(40, rng=np.random.default_rng(0))
>>> g.shape, 0.1 < float(g.occupied.mean()) < 0.4
((40, 40), True)
"""

import numpy as np

from ..errors import InvalidQueryError
from ._checks import check_int

__all__ = ["building_map", "draw_map", "map_seed"]

_DOORS = (1, 4)


def _divide(occ, r0, r1, c0, c1, rng, min_room):
    """Split the room rows r0..r1-1, cols c0..c1-1 (interior, exclusive ends) by a wall with a door."""
    h, w = r1 - r0, c1 - c0
    can_h, can_w = h >= 2 * min_room + 1, w >= 2 * min_room + 1
    if not (can_h or can_w):
        return
    horizontal = can_h and (not can_w or h > w or (h == w and rng.random() < 0.5))
    lo, hi = (r0, r1) if horizontal else (c0, c1)
    at = int(rng.integers(lo + min_room, hi - min_room))  # the wall's row (or column)
    span = (c0, c1) if horizontal else (r0, r1)
    door = int(rng.integers(_DOORS[0], min(_DOORS[1], span[1] - span[0]) + 1))
    d0 = int(rng.integers(span[0], span[1] - door + 1))
    if horizontal:
        occ[at, c0:c1] = True
        occ[at, d0:d0 + door] = False
        _divide(occ, r0, at, c0, c1, rng, min_room)
        _divide(occ, at + 1, r1, c0, c1, rng, min_room)
    else:
        occ[r0:r1, at] = True
        occ[d0:d0 + door, at] = False
        _divide(occ, r0, r1, c0, at, rng, min_room)
        _divide(occ, r0, r1, at + 1, c1, rng, min_room)


def building_map(size_cells, *, rng, min_room_cells=7):
    """A square building-like floor plan: outer wall, a 3-cell corridor, rooms with 1-4 cell doors.

    Parameters
    ----------
    size_cells : int
        Side of the map (>= 20).
    rng : numpy.random.Generator
    min_room_cells : int
        Least side of a room.

    Returns
    -------
    Grid

    Raises
    ------
    TypeError
        For a size or room size that is not an int, or an rng that is not a Generator.
    InvalidOptionError
        For a size below 20 or a room size below 1.

    Examples
    --------
    >>> import numpy as np
    >>> g = building_map(30, rng=np.random.default_rng(1))
    >>> g.shape, bool(g.occupied[0].all()), g == building_map(30, rng=np.random.default_rng(1))
    ((30, 30), True, True)
    >>> building_map(30, rng=1)
    Traceback (most recent call last):
    ...
    TypeError: rng must be a numpy.random.Generator, got int
    """
    from ..maps.grid import Grid

    n = check_int(size_cells, "size_cells", 20)
    min_room_cells = check_int(min_room_cells, "min_room_cells", 1)
    if not isinstance(rng, np.random.Generator):  # required: the map must come from the caller's stream
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    occ = np.zeros((n, n), bool)
    occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True
    # a corridor three cells wide across the middle third, walls on both sides with doors
    mid = int(rng.integers(n // 3, 2 * n // 3 - 3))
    for wall in (mid - 1, mid + 3):
        occ[wall, 1:-1] = True
    for wall, (r0, r1) in ((mid - 1, (1, mid - 1)), (mid + 3, (mid + 4, n - 1))):
        # each side of the corridor is divided into rooms; every room touching the corridor gets a door
        _divide(occ, r0, r1, 1, n - 1, rng, min_room_cells)
        cols = np.flatnonzero(~occ[r0 if wall == mid - 1 else r1 - 1, 1:-1]) + 1
        # one door per run of room columns along the corridor wall
        runs = np.split(cols, np.flatnonzero(np.diff(cols) > 1) + 1)
        for run in runs:
            if len(run) == 0:
                continue
            door = int(rng.integers(_DOORS[0], min(_DOORS[1], len(run)) + 1))
            d0 = int(rng.integers(run[0], run[-1] - door + 2))
            occ[wall, d0:d0 + door] = False
    return Grid(occ)


def map_seed(config, family_index, map_index):
    """The :class:`numpy.random.SeedSequence` of one map: ``(seed, family, map)`` alone."""
    return np.random.SeedSequence(config.seed, spawn_key=(int(family_index), int(map_index)))


def _queries(grid, n, *, min_distance, min_clearance, rng, attempts=20):
    """``n`` distinct unordered start/goal pairs; returns ``(queries, duplicates_dropped)``."""
    from ..maps.generators import random_queries

    seen, out, dropped = set(), [], 0
    for _ in range(attempts):
        for s, t in random_queries(grid, n, min_distance_cells=min_distance,
                                   min_clearance_cells=min_clearance, rng=rng):
            key = (min(s, t), max(s, t))
            if key in seen:
                dropped += 1
                continue
            seen.add(key)
            out.append((s, t))
            if len(out) == n:
                return out, dropped
    raise InvalidQueryError(f"no {n} distinct queries in {attempts} rounds")


def draw_map(config, family_index, map_index):
    """Map ``map_index`` of family ``family_index``: ``(grid, {regime: queries}, record, mc_seed)``.

    The map, the queries of each regime and the Monte Carlo stream are children
    of :func:`map_seed`.  A map on which some regime admits no
    ``queries_per_map`` distinct queries (start-goal distance at least
    ``min_distance_fraction * size``; ``"open"``: endpoints at least
    ``open_clearance_cells`` king moves from any obstacle) is redrawn;
    ``record`` counts the redraws and the duplicate queries dropped.
    """
    from ..maps.generators import random_map

    fam = config.families[family_index]
    ss_map, ss_q, ss_mc = map_seed(config, family_index, map_index).spawn(3)
    map_rng = np.random.Generator(np.random.PCG64(ss_map))
    q_rng = np.random.Generator(np.random.PCG64(ss_q))
    min_distance = config.min_distance_fraction * fam.size_cells
    clearance = {"open": config.open_clearance_cells, "anywhere": 0}
    for redraws in range(50):
        if fam.kind == "random":
            grid = random_map((fam.size_cells, fam.size_cells), density=fam.density, rng=map_rng)
        else:
            grid = building_map(fam.size_cells, rng=map_rng)
        queries, dups = {}, {}
        try:
            for regime in config.regimes:
                queries[regime], dups[regime] = _queries(grid, config.queries_per_map, min_distance=min_distance,
                                                         min_clearance=clearance[regime], rng=q_rng)
        except InvalidQueryError:
            continue
        record = {"redraws": redraws, **{f"duplicates_{r}": dups[r] for r in config.regimes}}
        return grid, queries, record, ss_mc
    raise InvalidQueryError(f"family {fam.name} map {map_index}: no map in 50 draws admits the queries")
