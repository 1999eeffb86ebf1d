"""Every scenario row of the Moving AI subset in ../shared/movingai.

Benchmark data: N. Sturtevant, "Benchmarks for Grid-Based Pathfinding",
IEEE TCIAIG 4(2):144-148, 2012 (Open Data Commons Attribution License).
The optimal lengths assume 8-connected moves, sqrt 2 diagonals and no
corner cutting, which is safenav's default.
"""

import numpy as np
import pytest

import safenav as sn

MAPS = ["dao/arena2.map", "maze/maze512-1-0.map", "random/random512-10-0.map",
        "room/8room_000.map", "street/Berlin_0_512.map"]
ROWS = {"dao/arena2.map": 910, "maze/maze512-1-0.map": 12120, "random/random512-10-0.map": 1780,
        "room/8room_000.map": 2140, "street/Berlin_0_512.map": 1870}


@pytest.mark.slow
@pytest.mark.parametrize("heuristic", ["euclidean", "octile"])
@pytest.mark.parametrize("name", MAPS)
def test_every_scenario_row_is_optimal(movingai_dir, name, heuristic):
    grid = sn.load_map(movingai_dir / name)
    rows = sn.load_scenarios(movingai_dir / (name + ".scen"))
    assert len(rows) == ROWS[name]
    planner = sn.Planner(grid, method="astar", heuristic=heuristic)
    bad = []
    for row in rows:
        plan = planner.plan(row.start, row.goal)
        if not plan.found or abs(plan.length - row.optimal_length) > 1e-4:
            bad.append((row.bucket, row.start, row.goal, row.optimal_length, plan.length))
    assert not bad, f"{len(bad)} rows not optimal, first: {bad[:3]}"


def test_all_18820_rows_are_loaded(movingai_dir):
    """Every scenario file loads with the number of rows the suite is known to have."""
    counts = {name: len(sn.load_scenarios(movingai_dir / (name + ".scen"))) for name in MAPS}
    assert counts == ROWS
    assert sum(counts.values()) == 18820


@pytest.mark.parametrize("name", MAPS)
def test_one_call_astar_matches_the_planner_and_the_optimum(movingai_dir, name):
    """``sn.astar(grid, start=, goal=)`` (the memoized one-call path) on every 25th row:
    the optimum, and exactly the path and expansion count of a fresh ``Planner``."""
    grid = sn.load_map(movingai_dir / name)
    rows = sn.load_scenarios(movingai_dir / (name + ".scen"))[::25]
    planner = sn.Planner(grid, method="astar")
    for row in rows:
        plan = sn.astar(grid, start=row.start, goal=row.goal)
        ref = planner.plan(row.start, row.goal)
        assert plan.found and abs(plan.length - row.optimal_length) <= 1e-4
        assert np.array_equal(plan.path, ref.path) and plan.expanded == ref.expanded


@pytest.mark.parametrize("name", ["dao/arena2.map", "room/8room_000.map"])
def test_corner_cutting_gives_shorter_paths_on_benchmarks(movingai_dir, name):
    """The benchmark tells the two conventions apart, so the default matters."""
    grid = sn.load_map(movingai_dir / name)
    rows = sn.load_scenarios(movingai_dir / (name + ".scen"))[::10]
    literal = sn.Planner(grid, corner_cutting=True, method="astar")
    shorter = sum(literal.plan(r.start, r.goal).length < r.optimal_length - 1e-4 for r in rows)
    assert shorter > 0
