"""The command line in world metres and for a disc robot: --start-m/--goal-m, x_m/y_m, --robot-radius-m."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

import safenav as sn
from safenav.cli import main
from safenav.paper import paper_grid


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(autouse=True)
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)


@pytest.fixture
def paper_file(tmp_path):
    return sn.save_map(paper_grid(), tmp_path / "paper.txt") or tmp_path / "paper.txt"


@pytest.fixture
def ros_map(tmp_path):
    """A ROS map of 4 x 2.5 m at 0.05 m per cell whose lower-left corner is at (-2, -1.25)."""
    occ = np.zeros((50, 80), bool)
    occ[10:40, 40] = True
    g = sn.Grid(occ, resolution=0.05, origin=(-2.0, -1.25, 0.0))
    path = tmp_path / "office.yaml"
    sn.save_map(g, path)
    return path


def test_start_and_goal_in_metres_and_path_back_in_metres(capsys, ros_map):
    code, _, err = run(capsys, "plan", ros_map, "--layers", 0, "--start-m", "-1.5,0.3",
                       "--goal-m", "1.7,-0.4", "--no-figure", "--path-out", "p.csv")
    assert code == 0, err
    g = sn.load_map(ros_map)
    assert g.origin == (-2.0, -1.25, 0.0)
    plan = sn.shortest_path(g, start_m=(-1.5, 0.3), goal_m=(1.7, -0.4))
    with open("p.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["row", "col", "x_m", "y_m", "s_m"]
    xy = np.array([[float(r["x_m"]), float(r["y_m"])] for r in rows])
    assert np.allclose(xy, plan.xy, atol=1e-6)
    assert abs(xy[0] - (-1.5, 0.3)).max() <= 0.025 + 1e-9 and abs(xy[-1] - (1.7, -0.4)).max() <= 0.025 + 1e-9
    code, _, err = run(capsys, "plan", ros_map, "--layers", 0, "--start-m", "-1.5,0.3",
                       "--goal-m", "1.7,-0.4", "--no-figure", "--path-out", "p.json")
    assert code == 0, err
    doc = json.loads(Path("p.json").read_text())
    assert doc["origin"] == [-2.0, -1.25, 0.0] and np.allclose(doc["xy_m"], plan.xy, atol=1e-6)


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--start-m", "5,0"], "--start-m 5,0: point (5, 0) m is outside the map, which spans x -2 .. 2 m"),
    (["--start-m", "1"], "expected X,Y"),
    (["--start", "1,1", "--start-m", "0,0"], "give --start ROW,COL or --start-m X,Y, not both"),
])
def test_bad_world_points(capsys, ros_map, argv, fragment):
    code, _, err = run(capsys, "plan", ros_map, "--goal-m", "1,0", "--no-figure", *argv)
    assert code == 2 and fragment in err


def test_robot_radius_alone_plans_on_its_configuration_space(capsys, paper_file):
    """Each radius its own path: it never collides, and the body clearance grows with the radius."""
    grid = paper_grid()
    bodies = []
    for r_m in (0.0, 0.1, 0.2):
        code, out, err = run(capsys, "plan", paper_file, "--robot-radius-m", r_m, "--no-figure",
                             "--path-out", "p.json")
        assert code == 0, err
        assert f"configuration space of a robot of radius {r_m:g} m" in out
        plan = sn.shortest_path(sn.inflate(grid, robot_radius_m=r_m))
        assert json.loads(Path("p.json").read_text())["cells"] == plan.path.tolist()
        assert not sn.collides(grid, plan.path, radius_m=r_m)
        body = sn.body_clearance(grid, plan.path) * grid.resolution
        assert f"no collision (body clearance {body:.4g} m, a gap of {body - r_m:.4g} m" in out
        bodies.append(body)
    assert bodies[0] < bodies[1] < bodies[2]


def test_collision_message_names_inflations_that_are_safe(capsys, paper_file):
    grid = paper_grid()
    code, out, _ = run(capsys, "plan", paper_file, "--radius-m", 0.15, "--robot-radius-m", 0.15,
                       "--no-figure")
    assert code == 1 and "COLLIDES" in out
    line = out.strip().splitlines()[-1]
    radius = float(line.split("--radius-m ")[1].split()[0])
    layers = int(line.split("--layers ")[1].split()[0])
    for inflated in (sn.inflate(grid, radius_m=radius), sn.inflate(grid, layers=layers),
                     sn.inflate(grid, robot_radius_m=0.15)):
        assert inflated.virtual[sn.inflate(grid, robot_radius_m=0.15).virtual].all()  # a superset
        plan = sn.astar(inflated, on_virtual="escape")
        assert not plan.found or not sn.collides(grid, plan.path, radius_cells=1.5)
    code, out, _ = run(capsys, "plan", paper_file, "--radius-m", radius, "--robot-radius-m", 0.15,
                       "--no-figure")
    assert code == 0 and "no collision" in out


def test_a_robot_too_wide_for_every_way_is_told_which_fit(capsys, paper_file):
    code, out, _ = run(capsys, "plan", paper_file, "--robot-radius-m", 0.4, "--no-figure")
    assert code == 1 and "robots of radius below 0.35 m can" in out
    code, out, _ = run(capsys, "plan", paper_file, "--robot-radius-m", 0.349, "--no-figure")
    assert code == 0


def test_a_robot_smaller_than_the_grid_says_so(capsys, paper_file):
    code, out, _ = run(capsys, "plan", paper_file, "--robot-radius-m", 0.03, "--no-figure")
    assert code == 0 and "note: inflate(--robot-radius-m 0.03) marks no cell" in out
