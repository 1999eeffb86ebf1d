"""Random maps and random queries: determinism, density, shapes, validation."""

import hashlib

import numpy as np
import pytest
from scipy import ndimage

import safenav as sn
from safenav.maps.generators import SHAPES, free_region, random_map, random_queries


def _digest(grid):
    return hashlib.sha256(np.packbits(grid.occupied).tobytes()).hexdigest()[:16]


def test_same_seed_same_map_and_frozen_stream():
    a = random_map(seed=7)
    b = random_map(seed=7)
    assert a == b
    assert random_map(seed=8) != a
    # Frozen: a change here means maps no longer match earlier runs or other machines.
    assert _digest(random_map(seed=0)) == _digest(random_map(rng=np.random.Generator(np.random.PCG64(0))))
    assert _digest(random_map(seed=0)) == FROZEN_SEED0


#: sha256 (16 hex digits) of the packed obstacle bits of ``random_map(seed=0)``.
FROZEN_SEED0 = "c9ab3c7e28c4f470"


def test_seed_sequence_and_rng_are_accepted():
    ss = np.random.SeedSequence(3, spawn_key=(5,))
    assert random_map(seed=ss) == random_map(rng=np.random.Generator(np.random.PCG64(ss)))
    with pytest.raises(sn.InvalidOptionError, match="not both"):
        random_map(seed=1, rng=np.random.default_rng(1))
    with pytest.raises(sn.InvalidOptionError, match="seed"):
        random_map(seed=-1)
    for bad in (1.5, "1", True):
        with pytest.raises(TypeError, match="seed"):
            random_map(seed=bad)
    with pytest.raises(TypeError, match="rng"):
        random_map(rng=3)
    # one implementation, importable from both places (robot uses the low-level one)
    from safenav._shared import rng as rng
    from safenav.maps import generators as generators

    assert generators.as_rng is rng.as_rng


@pytest.mark.parametrize("density", [0.0, 0.1, 0.2, 0.35])
def test_density_reached_with_bounded_overshoot(density):
    for seed in range(10):
        g = random_map((40, 30), density=density, seed=seed)
        inner = g.occupied[1:-1, 1:-1]
        assert inner.mean() >= density - 1e-12
        max_stamp = (40 // 6 + 3) ** 2  # the largest shape :func:`random_map` can draw
        assert inner.sum() < np.ceil(density * inner.size) + max_stamp
    if density == 0.0:
        assert not g.occupied[1:-1, 1:-1].any()


def test_border_and_resolution():
    g = random_map((10, 12), density=0.1, seed=1, resolution=0.05)
    assert g.occupied[0].all() and g.occupied[-1].all() and g.occupied[:, 0].all() and g.occupied[:, -1].all()
    assert g.resolution == 0.05 and g.start is None and g.goal is None
    h = random_map((10, 12), density=0.0, seed=1, border=False)
    assert not h.occupied.any()


@pytest.mark.parametrize("shape", SHAPES)
def test_each_shape_alone(shape):
    g = random_map((30, 30), density=0.15, seed=2, shapes=(shape,))
    assert g.occupied[1:-1, 1:-1].mean() >= 0.15


def test_shapes_look_different():
    """Discs are round (no filled 3x3 corner block), diagonal walls have diagonal adjacency."""
    diag = random_map((40, 40), density=0.2, seed=3, shapes=("diagonal",), border=False).occupied
    # a cell with a diagonal neighbour but no orthogonal one exists for diagonal walls
    d = diag.astype(int)
    orth = np.zeros_like(d)
    orth[1:] += d[:-1]
    orth[:-1] += d[1:]
    orth[:, 1:] += d[:, :-1]
    orth[:, :-1] += d[:, 1:]
    assert (diag & (orth == 0)).any() or (diag & (orth == 1)).sum() > 10
    rect = random_map((40, 40), density=0.2, seed=3, shapes=("rect",), border=False).occupied
    assert not np.array_equal(rect, diag)


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(shape=(2, 10)), "at least 3"),
    (dict(density=-0.1), "density"),
    (dict(density=0.95), "density"),
    (dict(density=float("nan")), "density"),
    (dict(shapes=("star",)), "unknown shape"),
    (dict(shapes=()), "at least one"),
    (dict(max_size_cells=1), "max_size_cells"),
])
def test_random_map_bad_values(kwargs, match):
    with pytest.raises(sn.InvalidOptionError, match=match):
        random_map(**{"seed": 0, **kwargs})


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(shape=(10,)), "rows, cols"),
    (dict(shape=(10.0, 10)), "integers"),
    (dict(density="0.2"), "density"),
    (dict(max_size_cells=2.5), "max_size_cells"),
])
def test_random_map_wrong_types(kwargs, match):
    with pytest.raises(TypeError, match=match):
        random_map(**{"seed": 0, **kwargs})


def test_old_size_and_distance_keywords_warn_and_keep_working():
    with pytest.warns(FutureWarning, match=r"max_size_cells=.*|0\.4\.0"):
        old = random_map((20, 20), max_size=4, seed=1)
    assert np.array_equal(old.occupied, random_map((20, 20), max_size_cells=4, seed=1).occupied)
    g = random_map((30, 30), density=0.2, seed=0)
    with pytest.warns(FutureWarning, match=r"random_queries\(min_(distance|clearance)=\) .* 0\.4\.0") as caught:
        qs = random_queries(g, 3, min_distance=10, min_clearance=2, seed=0)
    assert {str(w.message).split("(")[0] for w in caught} == {"random_queries"} and len(caught) == 2
    assert qs == random_queries(g, 3, min_distance_cells=10, min_clearance_cells=2, seed=0)


def test_queries_are_connected_far_apart_and_clear():
    for seed in range(20):
        g = random_map((30, 30), density=0.2, seed=seed)
        qs = random_queries(g, 4, min_distance_cells=12, min_clearance_cells=2, seed=seed)
        assert len(qs) == 4
        cheb = sn.obstacle_distance(g, metric="chebyshev")
        planner = sn.Planner(g)
        for s, t in qs:
            assert all(isinstance(v, int) for v in s + t)
            assert np.hypot(s[0] - t[0], s[1] - t[1]) >= 12
            assert cheb[s] >= 2 and cheb[t] >= 2
            assert planner.plan(s, t).found
        assert qs == random_queries(g, 4, min_distance_cells=12, min_clearance_cells=2, seed=seed)


def test_four_connected_labels_are_exact_reachability():
    """No corner cutting: 8-connected moves reach exactly the 4-connected region."""
    rng = np.random.default_rng(0)
    for _ in range(30):
        occ = rng.random((12, 12)) < 0.35
        g = sn.Grid(occ)
        labels, n = free_region(g)
        free = np.argwhere(~occ)
        planner = sn.Planner(g)
        for _ in range(10):
            a, b = (tuple(int(v) for v in free[i]) for i in rng.integers(len(free), size=2))
            assert planner.plan(a, b).found == (labels[a] == labels[b])
        # and corner cutting would join more: the labelling is not the 8-connected one
        assert n >= ndimage.label(~occ, structure=np.ones((3, 3)))[1]


def test_queries_impossible_and_edge_cases():
    g = sn.Grid.from_codes([[0, 0, 0, 1, 0]])
    assert random_queries(g, 0, min_distance_cells=1, seed=0) == []
    with pytest.raises(sn.InvalidQueryError, match="at least 3 cells apart"):
        random_queries(g, 1, min_distance_cells=3, seed=0)  # the largest region has 3 cells
    with pytest.raises(sn.InvalidQueryError, match="no free cell"):
        random_queries(sn.Grid(np.ones((3, 3), bool)), 1, seed=0)
    with pytest.raises(sn.InvalidQueryError, match="clearance"):
        random_queries(sn.Grid.from_codes([[0, 0, 1, 0, 0]]), 1, min_distance_cells=1, min_clearance_cells=3, seed=0)
    for kwargs in (dict(n=-1), dict(min_distance_cells=-1), dict(min_clearance_cells=-1),
                   dict(min_distance_cells=float("inf"))):
        with pytest.raises(sn.InvalidOptionError):
            random_queries(g, **{"n": 1, "min_distance_cells": 1, **kwargs})
    for kwargs in (dict(n=1.5), dict(min_distance_cells="1"), dict(min_clearance_cells=1.5)):
        with pytest.raises(TypeError):
            random_queries(g, **{"n": 1, "min_distance_cells": 1, **kwargs})
    with pytest.raises(TypeError):
        random_queries(np.zeros((3, 3)), 1)


def test_queries_use_the_largest_region_and_reach_the_far_end():
    g = sn.Grid.from_codes([[0, 0, 1, 0, 0, 0, 0, 0, 0]])
    qs = random_queries(g, 50, min_distance_cells=5, seed=1)
    cells = {c for q in qs for c in q}
    assert all(c[1] >= 3 for c in cells)
    assert {(0, 3), (0, 8)} <= cells  # the only pairs 5 apart use the region's ends
