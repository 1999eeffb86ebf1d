"""The paper's step-by-step A* (safenav.stepwise) against hand-made grids and sn.astar."""

import math

import numpy as np
import pytest

import safenav as sn
from safenav.errors import InvalidQueryError
from safenav.stepwise import NEIGHBOURS, backtrack, check_against_astar, paper_astar

R2 = 10 * math.sqrt(2)


def _g(rows):
    return sn.Grid.from_codes(rows)


def test_straight_corridor():
    r = paper_astar(_g([[-1, 0, 0, 0, -2]]))
    assert r.found and r.reason == "found"
    assert r.path.tolist() == [[0, 0], [0, 1], [0, 2], [0, 3], [0, 4]]
    assert r.cost == 40.0 and r.length == 4.0
    assert r.expanded == 5


def test_diagonal_costs_ten_root_two():
    r = paper_astar(_g([[-1, 0, 0], [0, 0, 0], [0, 0, -2]]))
    assert r.path.tolist() == [[0, 0], [1, 1], [2, 2]]
    assert r.cost == pytest.approx(2 * R2, abs=1e-12)


def test_round_a_wall():
    g = _g([[-1, 0, 0],
            [1, 1, 0],
            [-2, 0, 0]])
    r = paper_astar(g)
    assert r.path.tolist() == [[0, 0], [0, 1], [0, 2], [1, 2], [2, 2], [2, 1], [2, 0]]
    assert r.cost == 60.0


def test_corner_cutting_rule():
    # two obstacles touching at a corner: only the literal rule squeezes through
    g = _g([[-1, 1, 0],
            [0, 0, 0],
            [1, 0, -2]])
    strict = paper_astar(g)
    literal = paper_astar(g, corner_cutting=True)
    assert literal.path.tolist() == [[0, 0], [1, 1], [2, 2]]
    assert literal.cost == pytest.approx(2 * R2, abs=1e-12)
    # without corner cutting the step (0, 0) -> (1, 1) is refused: (0, 1) is an obstacle
    assert strict.path.tolist() == [[0, 0], [1, 0], [1, 1], [2, 2]]
    assert strict.cost == pytest.approx(20 + R2, abs=1e-12)
    assert strict.cost == pytest.approx(sn.astar(g).cost, abs=1e-9)
    assert literal.cost == pytest.approx(sn.astar(g, corner_cutting=True).cost, abs=1e-9)


def test_no_path_and_start_is_goal():
    r = paper_astar(_g([[-1, 1, -2]]))
    assert not r.found and r.reason == "no_path"
    assert r.path.shape == (0, 2) and math.isinf(r.cost)
    g = _g([[0, 0], [0, 0]])
    r = paper_astar(g, (1, 1), (1, 1))
    assert r.found and r.reason == "start_is_goal" and r.path.tolist() == [[1, 1]]
    assert r.cost == 0.0


def test_virtual_cells_are_closed_from_the_start():
    # the paper's Fig. 2 with start and goal on either side: one ring closes the way
    g = _g([[1, 1, 1, 1, 1, 1, 1],
            [0, 0, 0, 1, 0, 0, 0],
            [0, 0, 0, 1, 0, 0, 0],
            [0, -1, 0, 1, 0, -2, 0],
            [0, 0, 0, 0, 0, 0, 0]])
    plain = paper_astar(g)
    assert plain.path.tolist() == [[3, 1], [4, 2], [4, 3], [4, 4], [3, 5]]
    ring = sn.inflate(g, layers=1)
    r = paper_astar(ring)
    assert not r.found
    assert r.closed_at_start == int(ring.blocked.sum()) == 23
    # the search never picks a virtual or obstacle cell
    assert all(not ring.blocked[row["node"]] for row in r.trace)


def test_start_on_virtual_or_obstacle_raises():
    g = sn.inflate(_g([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 0]]), layers=1)
    with pytest.raises(InvalidQueryError, match="virtual"):
        paper_astar(g, (0, 0), (2, 3))
    with pytest.raises(InvalidQueryError, match="obstacle"):
        paper_astar(g, (1, 1), (2, 3))
    with pytest.raises(InvalidQueryError):
        paper_astar(_g([[0, 0]]))  # no start or goal


def test_trace_follows_the_steps():
    g = _g([[-1, 0, 0, 0],
            [0, 1, 1, 0],
            [0, 0, 0, -2]])
    r = paper_astar(g)
    t = r.trace
    assert [row["step"] for row in t] == list(range(1, r.expanded + 1))
    assert t[0]["node"] == (0, 0) and t[0]["G"] == 0.0 and t[0]["F"] == t[0]["H"]
    assert t[-1]["node"] == (2, 3) and t[-1]["G"] == pytest.approx(r.cost)
    for row in t:
        assert row["F"] == pytest.approx(row["G"] + row["H"])
        r_, c_ = row["node"]
        assert row["H"] == pytest.approx(10 * math.hypot(r_ - 2, c_ - 3))
    # F never decreases along the expansions (consistent heuristic)
    fs = [row["F"] for row in t]
    assert all(b >= a - 1e-9 for a, b in zip(fs, fs[1:]))
    table = r.table()
    assert list(table.columns) == ["node", "G", "H", "F", "open", "added", "updated"]
    assert len(table) == r.expanded
    assert paper_astar(g, record=False).trace == []


def test_neighbour_order_is_clockwise_from_north():
    assert NEIGHBOURS[0] == (-1, 0) and NEIGHBOURS[2] == (0, 1) and NEIGHBOURS[4] == (1, 0)
    assert len(set(NEIGHBOURS)) == 8
    r = paper_astar(_g([[0, 0, 0], [0, -1, 0], [0, 0, -2]]), record=True)
    assert r.trace[0]["added"] == ((0, 1), (0, 2), (1, 2), (2, 2), (2, 1), (2, 0), (1, 0), (0, 0))


def test_backtrack():
    prev = {(1, 1): (0, 0), (2, 1): (1, 1)}
    assert backtrack(prev, (0, 0), (2, 1)) == [(0, 0), (1, 1), (2, 1)]
    assert backtrack({}, (3, 3), (3, 3)) == [(3, 3)]


def _valid(path, grid, corner_cutting):
    for (r0, c0), (r1, c1) in zip(path[:-1], path[1:]):
        dr, dc = r1 - r0, c1 - c0
        assert max(abs(dr), abs(dc)) == 1
        assert not grid.blocked[r1, c1]
        if dr and dc and not corner_cutting:
            assert not grid.blocked[r0 + dr, c0] and not grid.blocked[r0, c0 + dc]


@pytest.mark.parametrize("corner_cutting", [False, True])
def test_random_grids_match_astar(corner_cutting):
    rng = np.random.default_rng(20240 + corner_cutting)
    checked = found = 0
    for i in range(120):
        shape = tuple(int(v) for v in rng.integers(4, 13, size=2))
        grid = sn.Grid(rng.random(shape) < rng.uniform(0.05, 0.4))
        if i % 4 == 3:
            grid = sn.inflate(grid, layers=1)
        free = np.argwhere(grid.free)
        if len(free) < 2:
            continue
        s, g = (tuple(int(v) for v in free[j]) for j in rng.choice(len(free), 2, replace=False))
        slow = paper_astar(grid, s, g, corner_cutting=corner_cutting, record=False)
        for method in ("astar", "auto"):
            fast = sn.shortest_path(grid, s, g, corner_cutting=corner_cutting, method=method)
            assert slow.found == fast.found, (i, s, g, method)
            if slow.found:
                assert slow.cost == pytest.approx(fast.cost, abs=1e-9), (i, s, g, method)
        checked += 1
        if slow.found:
            found += 1
            assert slow.path[0].tolist() == list(s) and slow.path[-1].tolist() == list(g)
            _valid(slow.path, grid, corner_cutting)
            assert 10 * sn.path_length(slow.path) == pytest.approx(slow.cost, abs=1e-9)
    assert checked >= 100 and found >= 50


def test_check_against_astar_is_seeded():
    a = check_against_astar(np.random.default_rng(5), n=10, layers=1)
    b = check_against_astar(np.random.default_rng(5), n=10, layers=1)
    assert a.equals(b) and bool(a["agree"].all()) and len(a) == 10


def test_paper_environment_same_as_astar():
    from safenav.figures import paper_grid

    grid = paper_grid()
    for k in range(5):
        g = sn.inflate(grid, layers=k)
        slow, fast = paper_astar(g, record=False), sn.astar(g)
        assert slow.found == fast.found
        if fast.found:
            assert slow.cost == pytest.approx(fast.cost, abs=1e-9)
