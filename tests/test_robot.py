"""Disc robot: exact segment-square geometry, collisions, Monte Carlo, Wilson."""

import math

import numpy as np
import pytest

import safenav as sn
from safenav.safety._geometry import (
    noisy_polyline_clearances,
    polyline_body_clearance,
    polyline_clearance,
    segment_square_distance,
)
from safenav.safety.robot import CONTACT_TOL, body_clearance, noisy_clearances, wilson_interval


def _box_point_dist(px, py, cx, cy):
    ex = np.maximum(np.maximum(cx - 0.5 - px, 0.0), px - cx - 0.5)
    ey = np.maximum(np.maximum(cy - 0.5 - py, 0.0), py - cy - 0.5)
    return np.hypot(ex, ey)


def test_segment_square_distance_by_hand():
    # square centred (0, 0): [-0.5, 0.5]^2
    assert segment_square_distance(-3.0, 1.0, 3.0, 1.0, 0.0, 0.0) == pytest.approx(0.5)      # parallel, above
    assert segment_square_distance(1.0, 1.0, 2.0, 2.0, 0.0, 0.0) == pytest.approx(math.sqrt(0.5))  # from the corner
    assert segment_square_distance(-1.0, 1.0, 1.0, -1.0, 0.0, 0.0) == 0.0                    # crosses it
    assert segment_square_distance(0.0, 0.0, 0.0, 0.0, 0.0, 0.0) == 0.0                      # a point inside
    assert segment_square_distance(2.0, 0.0, 2.0, 0.0, 0.0, 0.0) == pytest.approx(1.5)       # a point outside
    # passes the corner (0.5, 0.5) at distance 1 along the line x + y = 1 + sqrt(2)
    d = 1.0 + math.sqrt(2.0)
    assert segment_square_distance(0.0, d, d, 0.0, 0.0, 0.0) == pytest.approx(1.0)


def test_segment_square_distance_against_dense_sampling():
    rng = np.random.default_rng(1)
    t = np.linspace(0.0, 1.0, 4001)
    for _ in range(300):
        ax, ay, bx, by = rng.uniform(-3, 3, size=4)
        cx, cy = rng.uniform(-1, 1, size=2)
        exact = segment_square_distance(ax, ay, bx, by, cx, cy)
        sampled = _box_point_dist(ax + t * (bx - ax), ay + t * (by - ay), cx, cy).min()
        assert exact <= sampled + 1e-12
        assert sampled - exact <= math.hypot(bx - ax, by - ay) / 4000 + 1e-9


def test_path_exactly_half_a_cell_from_a_wall():
    g = sn.Grid.from_codes([[0, 0, 0, 0],
                            [1, 1, 1, 1]])
    path = [(0, 0), (0, 1), (0, 2), (0, 3)]
    assert body_clearance(g, path) == pytest.approx(0.5)
    assert sn.collides(g, path, radius_cells=0.5)                # contact is a collision
    assert not sn.collides(g, path, radius_cells=0.5 - 1e-8)     # clear of the tolerance
    assert sn.collides(g, path, radius_cells=0.5 - 0.5 * CONTACT_TOL)
    assert not sn.collides(g.replace(resolution=0.05), path, sn.DiscRobot(radius_m=0.024)) and \
        sn.collides(g.replace(resolution=0.05), path, sn.DiscRobot(radius_m=0.025))


def test_diagonal_past_a_corner_and_corner_cut():
    g = sn.Grid.from_codes([[0, 0, 0],
                            [0, 0, 0],
                            [0, 0, 1]])
    assert body_clearance(g, [(0, 0), (1, 1)]) == pytest.approx(math.sqrt(0.5))
    assert not sn.collides(g, [(0, 0), (1, 1)], radius_cells=0.7071)
    assert sn.collides(g, [(0, 0), (1, 1)], radius_cells=0.7072)
    h = sn.Grid.from_codes([[0, 1], [1, 0]])        # a corner cut touches both squares
    assert body_clearance(h, [(0, 0), (1, 1)]) == 0.0
    assert sn.collides(h, [(0, 0), (1, 1)], radius_cells=0.0)    # even a point robot touches


def test_body_clearance_is_never_above_centre_clearance_minus_half():
    for seed in range(30):
        g = sn.random_map((20, 20), density=0.2, seed=seed)
        s, t = sn.random_queries(g, 1, min_distance_cells=8, seed=seed)[0]
        plan = sn.astar(g, s, t)
        body = body_clearance(g, plan.path)
        centre = sn.clearance(g, plan.path).min
        assert 0.5 - 1e-12 <= body <= centre - 0.5 + 1e-9
        # brute force over every obstacle square and every segment
        occ = np.argwhere(g.occupied)
        p = plan.path.astype(float)
        brute = min(segment_square_distance(p[i, 0], p[i, 1], p[min(i + 1, len(p) - 1), 0],
                                  p[min(i + 1, len(p) - 1), 1], float(r), float(c))
                    for i in range(max(len(p) - 1, 1)) for r, c in occ)
        assert body == pytest.approx(brute, abs=1e-12)


def test_no_obstacles_and_validation():
    g = sn.Grid(np.zeros((3, 3), bool))
    assert body_clearance(g, [(0, 0), (2, 2)]) == math.inf
    assert not sn.collides(g, [(0, 0), (2, 2)], radius_cells=5.0)
    with pytest.raises(sn.InvalidQueryError, match="empty"):
        sn.collides(g, np.zeros((0, 2), int), radius_cells=0.5)
    with pytest.raises(sn.InvalidQueryError):
        sn.collides(g, [(0, 0), (5, 5)], radius_cells=0.5)
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(sn.InvalidOptionError, match="radius_m"):
            sn.DiscRobot(radius_m=bad)
        with pytest.raises(sn.InvalidOptionError, match="radius_cells"):
            sn.collides(g, [(0, 0)], radius_cells=bad)
        with pytest.raises(sn.InvalidOptionError, match="radius_m"):
            sn.collides(g, [(0, 0)], radius_m=bad)
    with pytest.raises(TypeError, match="DiscRobot"):
        sn.collides(g, [(0, 0)], "0.5")
    with pytest.raises(sn.InvalidOptionError, match="exactly one"):
        sn.collides(g, [(0, 0)], radius_m=0.1, radius_cells=1.0)
    with pytest.raises(sn.InvalidOptionError, match="exactly one"):
        sn.collides(g, [(0, 0)])
    wall = sn.Grid.from_codes([[0, 0, 0], [1, 1, 1]])
    with pytest.warns(FutureWarning, match=r"radius_cells=.*0\.4\.0|0\.4\.0.*radius_cells="):
        assert sn.collides(wall, [(0, 0), (0, 2)], 0.5)       # 0.2's positional radius in cells
    for bad in ("1", True):
        with pytest.raises(TypeError):
            sn.DiscRobot(radius_cells=bad)
    with pytest.raises(sn.InvalidOptionError, match="exactly one"):
        sn.DiscRobot()
    with pytest.raises(sn.InvalidOptionError, match="exactly one"):
        sn.DiscRobot(radius_m=0.1, radius_cells=2)
    from safenav.safety.robot import TURTLEBOT3_BURGER, TURTLEBOT3_WAFFLE

    g5 = g.replace(resolution=0.05)
    assert TURTLEBOT3_BURGER.in_cells(g5) == pytest.approx(2.1)
    assert TURTLEBOT3_WAFFLE.in_cells(g5) == pytest.approx(4.4)


def test_wilson_interval_known_values():
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.27754), abs=1e-5)
    assert wilson_interval(5, 10) == pytest.approx((0.23659, 0.76341), abs=1e-5)
    assert wilson_interval(10, 10) == pytest.approx((0.72246, 1.0), abs=1e-5)
    lo, hi = wilson_interval(np.array([1, 2]), np.array([4, 4]))
    assert lo.shape == (2,) and np.all(lo < hi)
    assert all(math.isnan(v) for v in wilson_interval(0, 0))


def test_collision_probability_along_a_wall():
    g = sn.Grid.from_codes([[0] * 6, [1] * 6])
    path = [(0, c) for c in range(6)]
    est = sn.collision_probability(g, path, radius_cells=0.4999, sigma_cells=0.3, n_samples=4000, seed=0)
    # 4 interior vertices, each towards the wall with probability 1/2 (1e-4 is 0.0003 sigma)
    assert est.lo <= 1 - 0.5 ** 4 <= est.hi and est.lo < est.p < est.hi
    assert (est.n, est.hits, est.radius_cells, est.sigma_cells) == (4000, round(est.p * 4000), 0.4999, 0.3)
    assert "4000 noisy runs" in est.message
    prob = sn.collision_probability
    assert prob(g, path, radius_cells=0.5, sigma_cells=0.3, n_samples=500, seed=3) == \
        prob(g, path, radius_cells=0.5, sigma_cells=0.3, n_samples=500, rng=np.random.default_rng(3))
    assert prob(g, path, radius_cells=0.45, sigma_cells=0.0, n_samples=10, seed=0).p == 0.0
    assert prob(g, path, radius_cells=0.5, sigma_cells=0.0, n_samples=10, seed=0).p == 1.0  # contact
    # far from the wall with small noise: safe; metres and cells agree
    far = sn.Grid.from_codes([[0] * 6] * 4 + [[1] * 6])
    assert sn.collision_probability(far, path, radius_cells=0.5, sigma_cells=0.1, n_samples=200, seed=0).p == 0.0
    gm = g.replace(resolution=0.1)
    a = sn.collision_probability(gm, path, sn.DiscRobot(radius_m=0.04), sigma_m=0.03, n_samples=300, seed=1)
    b = sn.collision_probability(g, path, radius_cells=0.4, sigma_cells=0.3, n_samples=300, seed=1)
    assert (a.p, a.hits) == (b.p, b.hits) and a.radius_cells == pytest.approx(0.4)
    for kwargs in (dict(sigma_cells=-1), dict(sigma_cells=float("inf")), dict(sigma_cells=0.1, n_samples=0)):
        with pytest.raises(sn.InvalidOptionError):
            sn.collision_probability(g, path, radius_cells=0.5, **{"n_samples": 10, **kwargs})
    with pytest.warns(FutureWarning, match=r"sigma_cells=.*|0\.4\.0"):
        old = sn.collision_probability(g, path, radius=0.5, sigma=0.2, n_samples=50, seed=0)  # 0.2's keywords
    assert old == sn.collision_probability(g, path, radius_cells=0.5, sigma_cells=0.2, n_samples=50, seed=0)
    with pytest.raises(sn.InvalidOptionError, match="exactly one"):
        sn.collision_probability(g, path, radius_cells=0.5)
    with pytest.raises(sn.InvalidOptionError, match="exactly one"):
        sn.collision_probability(g, path, radius_cells=0.5, radius_m=0.1, sigma_cells=0.1)
    with pytest.raises(TypeError):
        sn.collision_probability(g, path, radius_cells=0.5, sigma_cells=0.1, n_samples=1.5)


def test_noisy_clearances_skip_is_exact():
    """The lower-bound skip in the Monte Carlo kernel changes no value."""
    for seed in range(15):
        g = sn.random_map((25, 25), density=0.2, seed=seed)
        s, t = sn.random_queries(g, 1, min_distance_cells=10, seed=seed)[0]
        for k in (0, 1, 2):
            plan = sn.astar(sn.inflate(g, layers=k), s, t, on_virtual="escape")
            if not plan.found or len(plan.path) < 3:
                continue
            fast = noisy_clearances(g, plan.path, 0.8, 60, np.random.default_rng(seed), reach=3.0)
            offsets = np.random.default_rng(seed).standard_normal((60, len(plan.path) - 2)) * 0.8
            p = plan.path.astype(float)
            xs, ys = p[:, 0].copy(), p[:, 1].copy()
            cen = p[2:] - p[:-2]
            nrm = np.hypot(cen[:, 0], cen[:, 1])
            nx, ny = -cen[:, 1] / nrm, cen[:, 0] / nrm
            for j in range(60):
                qx, qy = xs.copy(), ys.copy()
                qx[1:-1] += offsets[j] * nx
                qy[1:-1] += offsets[j] * ny
                slow = polyline_clearance(qx, qy, g.occupied, 3.0, 0.0)
                assert fast[j] == pytest.approx(slow, abs=1e-12)
    # paths with no interior vertex to move: every copy is the path itself, capped at reach
    out = noisy_polyline_clearances(np.zeros((3, 3), bool), np.array([[0, 0], [0, 1]]), np.zeros((3, 0)), 1.0)
    assert out.tolist() == [1.0, 1.0, 1.0] and CONTACT_TOL < 1e-6
    one = np.zeros((3, 3), bool)
    one[2, 2] = True
    out = noisy_polyline_clearances(one, np.array([[0, 0]]), np.zeros((2, 0)), 5.0)
    assert out.tolist() == pytest.approx([np.hypot(1.5, 1.5)] * 2)
    # the public no-validation helpers agree with the validated functions
    g = sn.random_map((20, 20), density=0.2, seed=2)
    s, t = sn.random_queries(g, 1, min_distance_cells=8, seed=2)[0]
    plan = sn.astar(g, s, t)
    dv = sn.obstacle_distance(g, metric="euclidean")[plan.path[:, 0], plan.path[:, 1]]
    assert polyline_body_clearance(g.occupied, plan.path, dv) == body_clearance(g, plan.path)


def test_internals_of_0_2_warn_from_their_old_modules():
    from safenav.safety import _geometry, montecarlo, robot

    with pytest.warns(FutureWarning, match=r"robot\.polyline_body_clearance .*0\.4\.0"):
        assert robot.polyline_body_clearance is _geometry.polyline_body_clearance
    with pytest.warns(FutureWarning, match=r"montecarlo\.stable_argsort .*0\.4\.0"):
        assert montecarlo.stable_argsort is _geometry.stable_argsort
    with pytest.raises(AttributeError):
        montecarlo.no_such_kernel  # noqa: B018
