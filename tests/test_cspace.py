"""The configuration space of a disc robot: ``sn.inflate(grid, robot_radius_m=r)``."""

import math
import warnings

import numpy as np
import pytest

import safenav as sn
from safenav.safety.robot import CONTACT_TOL


def _square_distance_brute(occ):
    """Point-to-square distance from every cell centre to the nearest obstacle square, by loops."""
    out = np.full(occ.shape, np.inf)
    obstacles = np.argwhere(occ)
    for r, c in np.ndindex(occ.shape):
        for a, b in obstacles:
            dx = max(abs(r - a) - 0.5, 0.0)
            dy = max(abs(c - b) - 0.5, 0.0)
            out[r, c] = min(out[r, c], math.hypot(dx, dy))
    return out


def test_square_distance_is_exact_on_random_maps():
    rng = np.random.default_rng(11)
    for _ in range(40):
        occ = rng.random((rng.integers(1, 12), rng.integers(1, 12))) < rng.uniform(0.02, 0.4)
        got = sn.obstacle_square_distance(sn.Grid(occ))
        want = _square_distance_brute(occ)
        assert np.array_equal(np.isinf(got), np.isinf(want))
        fin = np.isfinite(want)
        assert np.allclose(got[fin], want[fin], rtol=0, atol=1e-12)


def test_square_distance_is_not_the_centre_distance():
    # an obstacle two cells down and two across is nearer (as a square) than one three cells down
    occ = np.zeros((4, 4), bool)
    occ[3, 0] = occ[2, 2] = True
    d = sn.obstacle_square_distance(sn.Grid(occ))
    assert d[0, 0] == pytest.approx(math.hypot(1.5, 1.5))
    assert sn.obstacle_distance(sn.Grid(occ))[0, 0] == pytest.approx(math.hypot(2, 2))


def test_marked_cells_are_exactly_those_where_the_disc_touches():
    """The oracle is sn.collides on a one-point path: a disc at that cell centre."""
    rng = np.random.default_rng(5)
    for _ in range(25):
        g = sn.random_map((int(rng.integers(6, 14)), int(rng.integers(6, 14))),
                          density=float(rng.uniform(0.05, 0.3)), rng=rng, border=False)
        for r in (0.0, 0.5, 0.5 + 1e-6, math.sqrt(0.5), 1.0, float(rng.uniform(0, 3))):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                v = sn.inflate(g, robot_radius_cells=r).virtual
            for cell in map(tuple, np.argwhere(g.free)):
                assert v[cell] == sn.collides(g, [cell], r), (cell, r)


def test_contact_is_a_collision():
    g = sn.Grid.from_codes([[0, 0, 0], [1, 1, 1]])
    assert sn.inflate(g, robot_radius_cells=0.5).virtual[0].all()                 # touching
    with pytest.warns(UserWarning, match="marks no cell"):
        assert not sn.inflate(g, robot_radius_cells=0.5 - 2 * CONTACT_TOL).virtual.any()
    # metres: 0.05 m per cell, 0.025 m is half a cell
    gm = sn.Grid.from_codes([[0, 0, 0], [1, 1, 1]], resolution=0.05)
    assert gm.replace(virtual=None) == gm
    assert sn.inflate(gm, robot_radius_m=0.025) == sn.inflate(g, robot_radius_cells=0.5).replace(
        resolution=0.05)


@pytest.mark.parametrize("corner_cutting", [False])
def test_a_plan_on_the_configuration_space_never_collides(corner_cutting):
    """>= 200 random maps x radii: every plan on the C-space keeps the disc off every obstacle."""
    rng = np.random.default_rng(2026)
    checked = found = 0
    for trial in range(240):
        shape = (int(rng.integers(8, 30)), int(rng.integers(8, 30)))
        g = sn.random_map(shape, density=float(rng.uniform(0.05, 0.35)), rng=rng,
                          border=bool(trial % 2))
        r = float(rng.choice([rng.uniform(0.5, 3.0), rng.choice([0.5, math.sqrt(0.5), 1.0, 1.5])]))
        c = sn.inflate(g, robot_radius_cells=r)
        if not c.free.any():
            continue
        try:
            queries = sn.random_queries(c, 2, min_distance=3.0, rng=rng)
        except sn.InvalidQueryError:  # the free region is a few cells: nothing to plan
            continue
        for start, goal in queries:
            for plan in (sn.astar(c, start, goal, corner_cutting=corner_cutting),
                         sn.shortest_path(c, start, goal)):
                checked += 1
                if plan.found:
                    found += 1
                    assert not sn.collides(g, plan.path, r), (trial, r, start, goal)
                    assert sn.body_clearance(g, plan.path) > r + CONTACT_TOL
    assert checked >= 400 and found >= 300, (checked, found)


def test_the_same_radius_inflated_less_can_collide():
    """The old rule (a disc around obstacle centres, radius + half a cell) is not safe; this is."""
    g = sn.Grid(np.pad([[True]], 4))
    r = 2.2   # the square two down and two across is 2.12 away, its centre 2.83 > 2.2 + 0.5
    old = sn.inflate(g, radius_m=r + 0.5)
    new = sn.inflate(g, robot_radius_cells=r)
    assert (new.virtual & ~old.virtual).any()          # the squares reach further than the centres
    bad = [tuple(cell) for cell in np.argwhere(old.free) if sn.collides(g, [tuple(cell)], r)]
    assert bad and all(new.virtual[cell] for cell in bad)


def test_margin_adds_to_the_radius():
    g = sn.random_map((20, 20), density=0.2, seed=1)
    assert sn.inflate(g, robot_radius_cells=0.7, margin_cells=0.5) == sn.inflate(
        g, robot_radius_cells=1.2)
    gm = g.replace(resolution=0.05)
    assert sn.inflate(gm, robot_radius_m=0.035, margin_m=0.025) == sn.inflate(
        gm, robot_radius_cells=0.7 + 0.5)


def test_a_radius_that_marks_nothing_warns():
    g = sn.Grid.from_codes([[0, 0, 0], [1, 1, 1]])           # 1 m per cell
    with pytest.warns(UserWarning, match=r"robot_radius_m=0.3\) marks no cell"):
        out = sn.inflate(g, robot_radius_m=0.3)
    assert not out.virtual.any()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert not sn.inflate(g, robot_radius_m=0).virtual.any()     # zero: a point, said so
        assert not sn.inflate(sn.Grid(np.zeros((3, 3), bool)), robot_radius_m=0.3).virtual.any()


def test_huge_radius_is_clamped_and_border_is_free():
    g = sn.Grid.from_codes([[1, 0, 0, 0]])
    assert (sn.inflate(g, robot_radius_m=1e300).virtual == g.free).all()
    # the border is no wall: a robot of radius 0.4 fits on a one-row map
    assert not sn.inflate(sn.Grid(np.zeros((1, 5), bool)), robot_radius_cells=0.4).virtual.any()


@pytest.mark.parametrize(("kwargs", "error", "fragment"), [
    (dict(robot_radius_m=0.2, layers=1), sn.InvalidOptionError, "exactly one"),
    (dict(robot_radius_m=0.2, robot_radius_cells=1), sn.InvalidOptionError, "exactly one"),
    (dict(robot_radius_m=0.2, metric="euclidean"), sn.InvalidOptionError, "metric"),
    (dict(layers=1, margin_m=0.1), sn.InvalidOptionError, "margin"),
    (dict(robot_radius_cells=1, margin_m=0.1, margin_cells=1), sn.InvalidOptionError, "at most one"),
    (dict(robot_radius_m=-0.1), sn.InvalidOptionError, ">= 0"),
    (dict(robot_radius_cells=float("nan")), sn.InvalidOptionError, "finite"),
    (dict(robot_radius_m="0.2"), TypeError, "number"),
    (dict(robot_radius_cells=1, margin_cells=True), TypeError, "number"),
])
def test_bad_robot_radius(kwargs, error, fragment):
    g = sn.Grid.from_codes([[1, 0, 0], [0, 0, 0]])
    with pytest.raises(error, match=fragment):
        sn.inflate(g, **kwargs)
