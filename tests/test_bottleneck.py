"""The widest-path search agrees with trying every inflation with A*."""

import math

import numpy as np
import pytest

import safenav as sn
from safenav.planning.bottleneck import bottleneck_value, max_safe_inflation, max_safe_radius


def _has_path(grid, s, t, **options):
    if grid.virtual[s] or grid.virtual[t]:
        return False  # strict: the ends themselves are inside the zone
    return sn.astar(grid, s, t, **options).found


def _cases(n_maps, shape=(16, 16)):
    rng = np.random.default_rng(12)
    for m in range(n_maps):
        density = float(rng.choice([0.1, 0.2, 0.3]))
        g = sn.random_map(shape, density=density, seed=m, border=bool(m % 2))
        free = np.argwhere(g.free)
        for _ in range(2):
            s, t = (tuple(int(v) for v in free[i]) for i in rng.integers(len(free), size=2))
            yield g, s, t


def _k_star(g, s, t, **kw):
    lim = max_safe_inflation(g, s, t, **kw)
    assert (lim.closes_at is None) == (lim.layers == math.inf)
    if lim.layers is None:
        assert lim.closes_at == 0
        return -1
    if lim.closes_at is not None:
        assert lim.closes_at == lim.layers + 1
    return lim.layers


def _disc(g, r):
    """A Euclidean disc inflation of radius ``r`` cells (the package's one inflation rule)."""
    return sn.inflate(g, radius_m=r * g.resolution, metric="euclidean")


def test_rings_agree_with_astar_for_every_k_on_200_maps():
    checked = closed = 0
    for g, s, t in _cases(200):
        k_star = _k_star(g, s, t)
        for k in range(7):
            assert _has_path(sn.inflate(g, layers=k), s, t) == (k <= k_star), (g, s, t, k, k_star)
            checked += 1
        closed += k_star < 6
    assert checked == 2800 and closed > 100


def test_corner_cutting_variant_agrees_too():
    for g, s, t in _cases(60, shape=(12, 12)):
        k_star = _k_star(g, s, t, corner_cutting=True)
        for k in range(5):
            assert _has_path(sn.inflate(g, layers=k), s, t, corner_cutting=True) == (k <= k_star)


def test_euclidean_radius_is_the_critical_radius():
    for g, s, t in list(_cases(100))[::2]:
        lim = max_safe_radius(g, s, t)
        assert lim.radius_m == lim.radius_cells      # resolution 1
        w = 0.0 if lim.radius_cells is None else lim.radius_cells
        if w > 0:
            assert _has_path(_disc(g, w - 1e-6), s, t)
        assert not _has_path(_disc(g, w), s, t)
        # the Euclidean and Chebyshev fields give the same answer for k rings under their metric
        k = _k_star(g, s, t, metric="euclidean")
        assert k == (math.ceil(w - 1e-9) - 1)


def test_units_edge_cases_and_values():
    g = sn.Grid.from_codes([[1, 0, 0, 0, 1]], resolution=0.5)
    lim = max_safe_radius(g, (0, 1), (0, 3))
    assert (lim.radius_m, lim.radius_cells) == (0.5, 1.0) and "0.5 m" in lim.message
    assert bottleneck_value(g, (0, 2), (0, 2)) == 2.0          # start == goal: its own clearance
    one = max_safe_inflation(g, (0, 2), (0, 2))
    assert (one.layers, one.closes_at, one.message) == (1, 2, "a path exists with up to 1 ring; 2 rings close it")
    none = max_safe_inflation(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 2))
    assert (none.layers, none.closes_at) == (None, 0) and "even without" in none.message
    r0 = max_safe_radius(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 2))
    assert (r0.radius_m, r0.radius_cells) == (None, None)
    free = max_safe_inflation(sn.Grid(np.zeros((3, 3), bool)), (0, 0), (2, 2))
    assert (free.layers, free.closes_at) == (math.inf, None)
    assert max_safe_radius(sn.Grid(np.zeros((3, 3), bool)), (0, 0), (2, 2)).radius_m == math.inf
    # virtual cells in the input are ignored: inflation comes from real obstacles only
    wall = sn.Grid.from_codes([[0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [1, 1, 1, 1, 1]])
    assert max_safe_inflation(sn.inflate(wall, layers=2), (0, 0), (0, 4)) == max_safe_inflation(wall, (0, 0), (0, 4))
    assert max_safe_inflation(wall, (0, 0), (0, 4)).layers == 2
    with pytest.raises(sn.InvalidQueryError):
        max_safe_inflation(wall, (0, 0), (9, 9))
    with pytest.raises(sn.InvalidOptionError, match="metric"):
        max_safe_inflation(wall, (0, 0), (0, 4), metric="manhattan")
    with pytest.raises(sn.InvalidOptionError):
        bottleneck_value(wall, (0, 0), (0, 4), distance=np.zeros((2, 2)))


def _brute_force_value(g, s, t, d, corner_cutting):
    """The bottleneck by search alone: the largest level ``v`` of ``d`` such that A* finds a path
    when every cell nearer than ``v`` is blocked (binary search: fewer blocked cells never lose a path)."""
    if s == t:
        return max(float(d[s]), 0.0)
    levels = np.unique(d[g.free])
    levels = levels[levels > 0]

    def has_path(v):
        blocked = (d < v) & g.free
        return not blocked[s] and not blocked[t] and \
            sn.astar(g.replace(virtual=blocked), s, t, corner_cutting=corner_cutting).found

    if g.occupied[s] or g.occupied[t] or not len(levels) or not has_path(levels[0]):
        return 0.0
    lo, hi = 0, len(levels) - 1  # has_path(levels[lo]) holds
    while lo < hi:
        mid = (lo + hi + 1) // 2
        lo, hi = (mid, hi) if has_path(levels[mid]) else (lo, mid - 1)
    return float(levels[lo])


@pytest.mark.parametrize("density", [0.1, 0.25, 0.4])
def test_many_pairs_agree_with_a_brute_force_search_on_random_maps(density):
    from safenav.planning.bottleneck import bottleneck_values

    rng = np.random.default_rng(int(density * 100))
    checked = 0
    for seed in range(25):
        g = sn.random_map((20, 20), seed=seed, density=density, border=bool(seed % 2))
        free = [tuple(int(x) for x in c) for c in np.argwhere(g.free)]
        blocked = [tuple(int(x) for x in c) for c in np.argwhere(g.occupied)]
        pairs = [(free[i], free[j]) for i, j in rng.integers(0, len(free), (5, 2))]
        pairs += [(free[0], free[0]), (blocked[0], free[1])]  # start == goal; a start on an obstacle
        for metric in ("chebyshev", "euclidean"):
            d = sn.obstacle_distance(g, metric=metric)
            for cc in (False, True):
                want = [_brute_force_value(g, s, t, d, cc) for s, t in pairs]
                got = bottleneck_values(g, pairs, metric=metric, corner_cutting=cc, distance=d)
                assert got.tolist() == want, (seed, metric, cc)
                one = [bottleneck_value(g, s, t, metric=metric, corner_cutting=cc, distance=d) for s, t in pairs]
                assert one == want
                checked += len(pairs)
    assert checked == 25 * 7 * 4


def test_many_pairs_edge_cases():
    from safenav.planning.bottleneck import bottleneck_values

    empty = sn.Grid(np.zeros((3, 4), bool))
    assert bottleneck_values(empty, [((0, 0), (2, 3))]).tolist() == [math.inf]
    assert bottleneck_values(empty, []).shape == (0,)
    wall = sn.Grid.from_codes([[0, 1, 0]])
    assert bottleneck_values(wall, [((0, 0), (0, 2))]).tolist() == [0.0]
    with pytest.raises(sn.InvalidQueryError, match=r"pairs\[0\] goal"):
        bottleneck_values(wall, [((0, 0), (0, 9))])
    with pytest.raises(sn.InvalidQueryError, match=r"pairs\[1\] must be a \(start, goal\) pair"):
        bottleneck_values(wall, [((0, 0), (0, 2)), 7])
    with pytest.raises(sn.InvalidQueryError, match=r"pairs\[1\] start must be a \(row, col\) pair"):
        bottleneck_values(wall, [((0, 0), (0, 2)), (0, 0)])
