import numpy as np
import pytest

import safenav as sn


def test_clearance_in_cells_and_metres():
    g = sn.Grid.from_codes([[0, 0, 0, 0],
                            [0, 0, 0, 1]], resolution=0.05)
    c = sn.clearance(g, [(0, 0), (0, 1), (0, 2)])
    assert c.values.tolist() == pytest.approx([np.sqrt(10), np.sqrt(5), np.sqrt(2)])
    assert c.min == pytest.approx(np.sqrt(2)) and c.argmin == 2
    assert c.min_m == pytest.approx(0.05 * np.sqrt(2))
    assert c.mean_m == pytest.approx(0.05 * c.mean)


def test_virtual_cells_are_not_obstacles_for_clearance():
    g = sn.inflate(sn.Grid.from_codes([[1, 0, 0, 0]]), layers=1)
    assert sn.clearance(g, [(0, 3)]).min == 3.0


def test_empty_path_and_no_obstacles():
    g = sn.Grid.from_codes([[0, 0]])
    assert np.isnan(sn.clearance(g, np.zeros((0, 2), int)).min)
    assert np.isinf(sn.clearance(g, [(0, 0)]).min)


def test_bad_paths():
    g = sn.Grid.from_codes([[0, 0]])
    with pytest.raises(sn.InvalidQueryError, match="outside"):
        sn.clearance(g, [(0, 5)])
    with pytest.raises(sn.InvalidQueryError, match=r"\(n, 2\)"):
        sn.clearance(g, [0, 1, 2])
    with pytest.raises(sn.InvalidQueryError, match="integer"):
        sn.clearance(g, [(0.5, 0)])


def test_path_length():
    assert sn.path_length([(0, 0), (1, 1), (1, 2)]) == pytest.approx(1 + np.sqrt(2))
    assert sn.path_length(np.zeros((0, 2))) == 0.0


def test_every_metric_accepts_what_the_library_returns():
    g = sn.Grid.from_codes([[-1, 0, 0, 0],
                            [0, 1, 1, 0],
                            [0, 0, 0, -2]], resolution=0.5)
    plan = sn.astar(g)
    as_list = [tuple(int(v) for v in cell) for cell in plan.path]
    forms = [plan, plan.path, as_list, np.array(as_list, dtype=float)]
    values = [sn.clearance(g, f).values.tolist() for f in forms]
    assert all(v == values[0] for v in values) and len(values[0]) == len(plan.path)
    assert [sn.path_length(f) for f in forms] == pytest.approx([plan.length] * len(forms))
    assert sn.safety.metrics.as_path(plan).dtype == np.int64
    # and through metrics.as_path, the robot functions too
    assert sn.body_clearance(g, plan) == sn.body_clearance(g, plan.path)


def test_a_plan_without_path_is_an_empty_path_not_an_error():
    g = sn.Grid.from_codes([[-1, 1, -2]])
    plan = sn.astar(g)
    assert not plan.found
    assert np.isnan(sn.clearance(g, plan).min)
    assert sn.path_length(plan) == 0.0
    with pytest.raises(sn.InvalidQueryError, match="empty"):
        sn.body_clearance(g, plan)


def test_a_path_outside_the_grid_is_named_even_inside_a_plan():
    big = sn.Grid.from_codes([[-1, 0, 0, 0, -2]])
    small = sn.Grid.from_codes([[0, 0]])
    with pytest.raises(sn.InvalidQueryError, match=r"path cell 2 \(0, 2\) is outside"):
        sn.clearance(small, sn.astar(big))
