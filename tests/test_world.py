"""World coordinates: Grid.to_world / to_cell (ROS frame), start_m= / goal_m=, Plan.xy."""

import math
import pickle

import numpy as np
import pytest

import safenav as sn


def _ros_map():
    """4 x 2.5 m at 0.25 m per cell, lower-left corner at (-2, -1.25) (the issue's example)."""
    occ = np.zeros((10, 16), bool)
    occ[2:8, 8] = True                      # a wall in the middle, open above and below
    return sn.Grid(occ, resolution=0.25, origin=(-2.0, -1.25, 0.0))


def test_ros_convention_corners_and_round_trip():
    g = _ros_map()
    rows, cols = g.shape
    assert g.to_world(rows - 1, 0) == (-1.875, -1.125)   # lower-left cell: origin + half a cell
    assert g.to_world(0, cols - 1) == (1.875, 1.125)     # upper-right cell
    rr, cc = np.mgrid[:rows, :cols]
    x, y = g.to_world(rr, cc)
    r2, c2 = g.to_cell(x, y)
    assert np.array_equal(r2, rr) and np.array_equal(c2, cc)
    # any point inside a cell maps to it; the lower/left edges belong to the cell
    assert g.to_cell(-2.0, -1.25) == (rows - 1, 0)
    assert g.to_cell(-1.75, -1.25) == (rows - 1, 1)
    assert g.to_cell(1.999, 1.249) == (0, cols - 1)


@pytest.mark.parametrize("point", [(2.0, 0.0), (-2.01, 0.0), (0.0, 1.25), (0.0, -1.3)])
def test_points_outside_are_refused_naming_the_extent(point):
    with pytest.raises(sn.InvalidQueryError, match=r"outside the map, which spans x -2 \.\. 2 m, y -1.25 \.\. 1.25 m"):
        _ros_map().to_cell(*point)


def test_bad_coordinates():
    g = _ros_map()
    with pytest.raises(sn.InvalidQueryError, match="finite"):
        g.to_cell(float("nan"), 0.0)
    with pytest.raises(TypeError):
        g.to_cell("1", 0.0)


def test_yaw_turns_the_map_about_its_corner():
    g = sn.Grid(np.zeros((2, 4), bool), resolution=1.0, origin=(1.0, 2.0, math.pi / 2))
    x, y = g.to_world(1, 0)                  # lower-left cell: (0.5, 0.5) turned by 90 degrees
    assert (x, y) == pytest.approx((0.5, 2.5))
    assert g.to_cell(x, y) == (1, 0)
    assert g.to_cell(*g.to_world(0, 3)) == (0, 3)


def test_plan_in_metres_and_back():
    g = _ros_map()
    start_m, goal_m = (-1.6, 0.1), (1.6, -0.1)
    plan = sn.astar(g, start_m=start_m, goal_m=goal_m)
    assert plan.found
    assert plan.start == g.to_cell(*start_m) and plan.goal == g.to_cell(*goal_m)
    assert plan == sn.astar(g, g.to_cell(*start_m), g.to_cell(*goal_m))
    xy = plan.xy
    assert xy.shape == (len(plan.path), 2) and not xy.flags.writeable
    # every point is the centre of its cell, inside the map's world extent
    assert np.array_equal(np.column_stack(g.to_cell(xy[:, 0], xy[:, 1])), plan.path)
    assert (xy[:, 0] > -2).all() and (xy[:, 0] < 2).all() and (xy[:, 1] > -1.25).all() and (xy[:, 1] < 1.25).all()
    assert np.hypot(*np.diff(xy, axis=0).T).sum() == pytest.approx(plan.length_m)
    assert abs(xy[0] - start_m).max() <= g.resolution / 2 and abs(xy[-1] - goal_m).max() <= g.resolution / 2
    assert np.array_equal(pickle.loads(pickle.dumps(plan)).xy, xy)
    for other in (sn.shortest_path(g, start_m=start_m, goal_m=goal_m),
                  sn.Planner(g).plan(start_m=start_m, goal_m=goal_m)):
        assert other.found and other.length == pytest.approx(plan.length)
        assert np.array_equal(np.column_stack(g.to_cell(*other.xy.T)), other.path)


def test_no_path_has_an_empty_xy_and_mixed_endpoints_are_refused():
    g = sn.Grid.from_codes([[-1, 1, -2]], origin=(5.0, 5.0, 0.0))
    assert sn.astar(g).xy.shape == (0, 2)
    with pytest.raises(sn.InvalidQueryError, match="not both"):
        sn.astar(g, (0, 0), start_m=(5.5, 5.5))
    with pytest.raises(sn.InvalidQueryError, match="goal_m: point"):
        sn.astar(g, goal_m=(0.0, 0.0))
    with pytest.raises(sn.InvalidQueryError, match="pair"):
        sn.shortest_path(g, start_m=5.5)
