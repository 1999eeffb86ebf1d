"""The widest-path search agrees with trying every inflation with A*."""

import math

import numpy as np
import pytest

import safenav as sn
from safenav.bottleneck import bottleneck_value, max_safe_inflation, max_safe_radius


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


def test_rings_agree_with_astar_for_every_k_on_200_maps():
    checked = closed = 0
    for g, s, t in _cases(200):
        k_star = max_safe_inflation(g, s, t)
        for k in range(0, 7):
            assert _has_path(sn.inflate(g, layers=k), s, t) == (k <= k_star), (g, s, t, k, k_star)
            checked += 1
        closed += k_star < 6
    assert checked == 2800 and closed > 100


def test_corner_cutting_variant_agrees_too():
    for g, s, t in _cases(60, shape=(12, 12)):
        k_star = max_safe_inflation(g, s, t, corner_cutting=True)
        for k in range(0, 5):
            assert _has_path(sn.inflate(g, layers=k), s, t, corner_cutting=True) == (k <= k_star)


def test_euclidean_radius_is_the_critical_radius():
    for g, s, t in list(_cases(100))[::2]:
        w = max_safe_radius(g, s, t)
        if w > 0:
            assert _has_path(sn.inflate(g, radius=w - 1e-6), s, t)
        assert not _has_path(sn.inflate(g, radius=w), s, t)
        # the Euclidean and Chebyshev fields give the same answer for k rings under their metric
        k = max_safe_inflation(g, s, t, metric="euclidean")
        assert k == (int(math.ceil(w - 1e-9)) - 1)


def test_units_edge_cases_and_values():
    g = sn.Grid.from_codes([[1, 0, 0, 0, 1]], resolution=0.5)
    assert max_safe_radius(g, (0, 1), (0, 3)) == 0.5
    assert bottleneck_value(g, (0, 2), (0, 2)) == 2.0          # start == goal: its own clearance
    assert max_safe_inflation(g, (0, 2), (0, 2)) == 1
    assert max_safe_inflation(sn.Grid.from_codes([[0, 1, 0]]), (0, 0), (0, 2)) == -1
    assert max_safe_inflation(sn.Grid(np.zeros((3, 3), bool)), (0, 0), (2, 2)) == math.inf
    # virtual cells in the input are ignored: inflation comes from real obstacles only
    wall = sn.Grid.from_codes([[0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [1, 1, 1, 1, 1]])
    assert max_safe_inflation(sn.inflate(wall, layers=2), (0, 0), (0, 4)) == max_safe_inflation(wall, (0, 0), (0, 4)) == 2
    with pytest.raises(sn.InvalidQueryError):
        max_safe_inflation(wall, (0, 0), (9, 9))
    with pytest.raises(sn.InvalidGridError):
        max_safe_inflation(wall, (0, 0), (0, 4), metric="manhattan")
    with pytest.raises(sn.InvalidGridError):
        bottleneck_value(wall, (0, 0), (0, 4), distance=np.zeros((2, 2)))
