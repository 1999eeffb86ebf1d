import numpy as np
import pytest

import safenav as sn

FIG2_IN = [[1, 1, 1, 1, 1, 1, 1],
           [0, 0, 0, 1, 0, 0, 0],
           [0, 0, 0, 1, 0, 0, 0],
           [0, 0, 0, 1, 0, 0, 0],
           [0, 0, 0, 0, 0, 0, 0]]
# The paper's Fig. 2, cell for cell.
FIG2_OUT = [[1, 1, 1, 1, 1, 1, 1],
            [2, 2, 2, 1, 2, 2, 2],
            [0, 0, 2, 1, 2, 0, 0],
            [0, 0, 2, 1, 2, 0, 0],
            [0, 0, 2, 2, 2, 0, 0]]


def test_paper_fig2_exactly():
    out = sn.inflate(sn.Grid.from_codes(FIG2_IN), layers=1)
    assert out.codes().tolist() == FIG2_OUT
    # virtual cells stay distinct from real ones
    assert out.occupied.sum() == 10 and out.virtual.sum() == 13


def test_layers_zero_is_classical_and_inflation_replaces_virtual():
    g = sn.Grid.from_codes(FIG2_IN)
    assert not sn.inflate(g, layers=0).virtual.any()
    assert sn.inflate(sn.inflate(g, layers=3), layers=1) == sn.inflate(g, layers=1)


def test_two_rings_single_obstacle():
    g = sn.Grid.from_codes(np.pad([[1]], 3))
    v = sn.inflate(g, layers=2).virtual
    expected = np.zeros((7, 7), bool)
    expected[1:6, 1:6] = True
    expected[3, 3] = False
    assert (v == expected).all()


def test_euclidean_radius_is_a_disc_in_metres():
    g = sn.Grid.from_codes(np.pad([[1]], 3), resolution=0.1)
    v = sn.inflate(g, radius_m=0.2).virtual  # 2 cells, euclidean
    rr, cc = np.mgrid[:7, :7]
    d2 = (rr - 3) ** 2 + (cc - 3) ** 2
    assert (v == ((d2 <= 4) & (d2 > 0))).all()
    # radius exactly reaching a diagonal neighbour (sqrt 2 cells) includes it
    v2 = sn.inflate(g, radius_m=np.sqrt(2) * 0.1).virtual
    assert v2[2, 2] and not v2[1, 3]


def test_euclidean_layers_and_chebyshev_radius():
    g = sn.Grid.from_codes(np.pad([[1]], 3))
    assert sn.inflate(g, layers=1, metric="euclidean").virtual.sum() == 4
    assert sn.inflate(g, radius_m=1.5, metric="chebyshev").virtual.sum() == 8


def test_rings_match_brute_force_on_random_maps():
    rng = np.random.default_rng(3)
    for _ in range(30):
        occ = rng.random((rng.integers(1, 15), rng.integers(1, 15))) < 0.15
        g = sn.Grid(occ)
        pts = np.argwhere(occ)
        for k in (1, 2, 3):
            v = sn.inflate(g, layers=k).virtual
            ve = sn.inflate(g, layers=k, metric="euclidean").virtual
            for (r, c) in np.ndindex(occ.shape):
                if occ[r, c] or len(pts) == 0:
                    assert not v[r, c]
                    continue
                cheb = np.max(np.abs(pts - (r, c)), axis=1).min()
                eucl = np.sqrt(((pts - (r, c)) ** 2).sum(axis=1)).min()
                assert v[r, c] == (cheb <= k)
                assert ve[r, c] == (eucl <= k)


def test_no_obstacles():
    g = sn.Grid(np.zeros((3, 3), bool))
    assert not sn.inflate(g, layers=2).virtual.any()
    assert np.isinf(sn.obstacle_distance(g)).all()


@pytest.mark.parametrize(("kwargs", "fragment"), [
    (dict(layers=-1), ">= 0"),
    (dict(layers=-10**400), ">= 0"),
    (dict(layers=1.5), "whole number"),
    (dict(layers=float("nan")), "finite"),
    (dict(radius_m=-0.1), ">= 0"),
    (dict(radius_m=float("inf")), "finite"),
    (dict(), "exactly one"),
    (dict(layers=1, radius_m=1.0), "exactly one"),
    (dict(layers=1, metric="manhattan"), "metric"),
])
def test_bad_inflation_arguments(kwargs, fragment):
    g = sn.Grid.from_codes(FIG2_IN)
    with pytest.raises(sn.InvalidOptionError) as err:
        sn.inflate(g, **kwargs)
    assert fragment in str(err.value)


@pytest.mark.parametrize(("kwargs", "fragment"), [
    (dict(layers="2"), "number"),
    (dict(layers=True), "number"),
    (dict(radius_m="0.3"), "number"),
    (dict(layers=1, metric=2), "metric"),
    (dict(colour=1), "colour"),
])
def test_inflation_argument_types(kwargs, fragment):
    g = sn.Grid.from_codes(FIG2_IN)
    with pytest.raises(TypeError) as err:
        sn.inflate(g, **kwargs)
    assert fragment in str(err.value)


def test_check_metric_is_public():
    from safenav.maps.inflation import METRICS, check_metric

    assert all(check_metric(m) == m for m in METRICS)
    with pytest.raises(sn.InvalidOptionError):
        check_metric("l1")


@pytest.mark.timeout(20)
@pytest.mark.parametrize("shape", [(5, 6), (3, 3), (1, 1), (1, 200), (70, 2)])
@pytest.mark.parametrize("kwargs", [dict(layers=10**9), dict(layers=10**400),
                                    dict(radius_m=1e9, metric="chebyshev"), dict(radius_m=1e300),
                                    dict(layers=10**9, metric="euclidean")])
def test_inflation_beyond_the_map_is_clamped_and_fast(shape, kwargs):
    import time

    occ = np.zeros(shape, bool)
    occ[0, 0] = True
    g = sn.Grid(occ, resolution=0.05)
    t0 = time.perf_counter()
    out = sn.inflate(g, **kwargs)
    assert time.perf_counter() - t0 < 2.0
    # every free cell is within reach: the same as inflating by the map's own size
    assert (out.virtual == ~occ).all()
    full = max(shape) if "layers" in kwargs and kwargs.get("metric") != "euclidean" else None
    if full is not None:
        assert out == sn.inflate(g, layers=full, metric=kwargs.get("metric"))


@pytest.mark.timeout(20)
def test_radius_conversion_never_overflows():
    from safenav.maps.grid import RESOLUTION_RANGE
    from safenav.maps.inflation import radius_to_cells

    lo, hi = RESOLUTION_RANGE
    g = sn.Grid.from_codes(FIG2_IN, resolution=lo)
    assert (sn.inflate(g, radius_m=0.2).virtual == g.free).all()   # 2e8 cells: the whole map
    assert not sn.inflate(g, radius_m=1e-10).virtual.any()          # 0.1 cell: nothing
    h = sn.Grid.from_codes(FIG2_IN, resolution=hi)
    assert not sn.inflate(h, radius_m=1e300 / 1e300).virtual.any()
    assert radius_to_cells(1.7976931348623157e308, lo, 10.0) == 10.0
    for tiny in (1e-320, 1e-300, 0.0, -1.0):
        with pytest.raises(sn.InvalidGridError, match="resolution"):
            sn.Grid.from_codes(FIG2_IN, resolution=tiny)


def test_inflate_needs_a_grid():
    with pytest.raises(TypeError, match="Grid"):
        sn.inflate(np.zeros((3, 3)), layers=1)


def test_obstacle_distance_metrics():
    g = sn.Grid.from_codes([[1, 0, 0], [0, 0, 0], [0, 0, 0]])
    assert sn.obstacle_distance(g, metric="chebyshev")[2, 2] == 2
    assert sn.obstacle_distance(g)[2, 2] == pytest.approx(np.sqrt(8))


def test_old_radius_keyword_warns_and_is_metres():
    g = sn.Grid.from_codes([[0] * 7 for _ in range(3)] + [[0, 0, 0, 1, 0, 0, 0]], resolution=0.1)
    with pytest.warns(FutureWarning, match=r"inflate\(radius=\).*0\.4\.0.*radius_m="):
        old = sn.inflate(g, radius=0.2)
    assert np.array_equal(old.virtual, sn.inflate(g, radius_m=0.2).virtual) and old.virtual.sum() > 1
    with pytest.raises(TypeError, match="both"):
        sn.inflate(g, radius=0.2, radius_m=0.2)
