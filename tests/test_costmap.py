"""Nav2-style soft costs and their weights."""

import math

import numpy as np
import pytest

import safenav as sn
from safenav.maps.costmap import (
    INSCRIBED,
    LETHAL,
    MAX_NON_OBSTACLE,
    nav2_costs,
    soft_costmap,
)


def test_nav2_cost_formula_by_hand():
    g = sn.Grid.from_codes([[1, 0, 0, 0, 0, 0]])
    c = nav2_costs(g, inscribed_radius_cells=1.0, cost_scaling_factor=0.5, inflation_radius_cells=4.0)
    expected = [LETHAL, INSCRIBED] + [math.floor(252 * math.exp(-0.5 * (d - 1))) for d in (2, 3, 4)] + [0]
    assert c.tolist() == [expected]
    assert c.dtype == np.uint8


def test_costs_decrease_with_distance_and_default_radius_ends_at_zero():
    g = sn.random_map((30, 30), density=0.15, seed=4)
    d = sn.obstacle_distance(g)
    c = nav2_costs(g, inscribed_radius_cells=0.5, cost_scaling_factor=1.0).astype(int)
    order = np.argsort(d.ravel(), kind="stable")
    assert np.all(np.diff(c.ravel()[order]) <= 0)
    assert (c[g.occupied] == LETHAL).all() and (c[~g.occupied] <= MAX_NON_OBSTACLE).all()
    # default inflation radius: exactly where floor(252 exp(-x)) would reach 0
    far = d > 0.5 + math.log(252) / 1.0
    assert (c[far] == 0).all()


def test_units_metres_equal_cells():
    g = sn.random_map((20, 20), density=0.2, seed=1, resolution=0.05)
    a = nav2_costs(g, inscribed_radius_cells=1.0, cost_scaling_factor=2.0, inflation_radius_cells=3.0)
    b = nav2_costs(g, inscribed_radius_m=0.05, cost_scaling_factor=40.0, inflation_radius_m=0.15)
    assert np.array_equal(a, b) and (a == INSCRIBED).any() and (a == 0).any()


def test_old_radius_keywords_warn_and_keep_working():
    g = sn.random_map((20, 20), density=0.2, seed=1, resolution=0.05)
    new = nav2_costs(g, inscribed_radius_m=0.05, cost_scaling_factor=40.0, inflation_radius_m=0.15)
    with pytest.warns(FutureWarning, match=r"inscribed_radius_m=.*0\.4\.0|0\.4\.0.*inscribed_radius_m="):
        old = nav2_costs(g, inscribed_radius=0.05, cost_scaling_factor=40.0, inflation_radius=0.15, units="m")
    assert np.array_equal(old, new)
    with pytest.warns(FutureWarning, match="inscribed_radius_cells"):
        w = soft_costmap(g, inscribed_radius=1.0, cost_scaling_factor=2.0)
    assert np.array_equal(w, soft_costmap(g, inscribed_radius_cells=1.0, cost_scaling_factor=2.0))
    with pytest.raises(TypeError, match="both"):
        nav2_costs(g, inscribed_radius=1.0, inscribed_radius_cells=1.0)


def test_weights_mapping_and_planner_accepts_them():
    g = sn.random_map((25, 25), density=0.2, seed=2)
    w = soft_costmap(g, inscribed_radius_cells=0.5, cost_scaling_factor=1.0, alpha=10.0)
    c = nav2_costs(g, inscribed_radius_cells=0.5, cost_scaling_factor=1.0)
    assert np.allclose(w, 1 + 10.0 * c / 252.0) and np.isfinite(w).all() and (w >= 1).all()
    assert np.array_equal(soft_costmap(g, cost_scaling_factor=1.0, alpha=0.0), np.ones(g.shape))
    s, t = sn.random_queries(g, 1, min_distance_cells=10, seed=2)[0]
    base, soft = sn.astar(g, s, t), sn.astar(g, s, t, weights=w)
    assert soft.found and soft.length >= base.length - 1e-9
    assert sn.clearance(g, soft.path).mean >= sn.clearance(g, base.path).mean - 1e-9


def test_soft_keeps_a_gap_open_that_one_ring_closes():
    g = sn.Grid.from_codes([[1, 1, 1, 1, 1, 1, 1],
                            [0, 0, 0, 1, 0, 0, 0],
                            [0, 0, 0, 0, 0, 0, 0],
                            [0, 0, 0, 1, 0, 0, 0],
                            [1, 1, 1, 1, 1, 1, 1]])
    w = soft_costmap(g, inscribed_radius_cells=0.5, cost_scaling_factor=2.0)
    assert sn.astar(g, (2, 0), (2, 6), weights=w).found
    assert not sn.astar(sn.inflate(g, layers=1), (2, 0), (2, 6), on_virtual="escape").found


@pytest.mark.parametrize("kwargs", [dict(inscribed_radius_cells=-1), dict(cost_scaling_factor=float("nan")),
                                    dict(alpha=-1), dict(inflation_radius_m=-0.5),
                                    dict(inscribed_radius_m=0.1, inscribed_radius_cells=1),
                                    dict(inscribed_radius_m=0.1, inflation_radius_cells=4),
                                    dict(distance=np.zeros((2, 2)))])
def test_validation(kwargs):
    with pytest.raises(sn.InvalidOptionError):
        soft_costmap(sn.Grid.from_codes([[1, 0, 0]]), **kwargs)
    with pytest.raises(TypeError):
        soft_costmap(sn.Grid.from_codes([[1, 0, 0]]), inscribed_radius_cells="1")
    with pytest.raises(TypeError):
        soft_costmap(np.zeros((3, 3)))
