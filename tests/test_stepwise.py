"""The paper's step-by-step A* (safenav.teaching.stepwise) against hand-made grids and sn.astar."""

import itertools
import math

import numpy as np
import pytest

import safenav as sn
from safenav.errors import InvalidOptionError, InvalidQueryError
from safenav.teaching.stepwise import (
    NEIGHBOURS,
    PaperSearch,
    backtrack,
    check_against_astar,
    paper_astar,
    paper_steps,
)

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
    assert all(b >= a - 1e-9 for a, b in itertools.pairwise(fs))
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
    for (r0, c0), (r1, c1) in itertools.pairwise(path):
        dr, dc = r1 - r0, c1 - c0
        assert max(abs(dr), abs(dc)) == 1
        assert not grid.blocked[r1, c1]
        if dr and dc and not corner_cutting:
            assert not grid.blocked[r0 + dr, c0] and not grid.blocked[r0, c0 + dc]


def _random_query(rng, i):
    shape = tuple(int(v) for v in rng.integers(4, 15, size=2))
    grid = sn.Grid(rng.random(shape) < rng.uniform(0.0, 0.4))
    if i % 4 == 3:
        grid = sn.inflate(grid, layers=1)
    free = np.argwhere(grid.free)
    if len(free) < 2:
        return None
    s, g = (tuple(int(v) for v in free[j]) for j in rng.choice(len(free), 2, replace=False))
    return grid, s, g


def test_twin_of_the_compiled_kernel_on_1000_random_grids():
    """Same cost always; the same path and expansions wherever no pick met an F-and-G tie."""
    rng = np.random.default_rng(20240)
    checked = found = no_tie = tie = tie_same = 0
    while checked < 1000:
        q = _random_query(rng, checked)
        if q is None:
            continue
        grid, s, g = q
        cc = bool(checked % 2)
        slow = paper_astar(grid, s, g, corner_cutting=cc, record=False)
        fast = sn.astar(grid, s, g, corner_cutting=cc)
        where = (checked, grid.codes().tolist(), s, g, cc)
        assert slow.found == fast.found, where
        checked += 1
        if not slow.found:
            continue
        found += 1
        assert slow.cost == pytest.approx(fast.cost, abs=1e-9), where
        assert slow.path[0].tolist() == list(s) and slow.path[-1].tolist() == list(g)
        _valid(slow.path, grid, cc)
        assert 10 * sn.path_length(slow.path) == pytest.approx(slow.cost, abs=1e-9)
        if slow.ties == 0:      # the tie rules are defined alike: the very same search
            no_tie += 1
            assert slow.path.tolist() == fast.path.tolist(), where
            assert slow.expanded == fast.expanded, where
        else:
            tie += 1
            tie_same += slow.path.tolist() == fast.path.tolist()
    # the comparison is not vacuous: most searches are tie-free, and ties do occur
    assert found >= 600 and no_tie >= 500 and tie >= 20, (found, no_tie, tie)


@pytest.mark.parametrize("corner_cutting", [False, True])
def test_same_cost_as_shortest_path_auto(corner_cutting):
    rng = np.random.default_rng(7 + corner_cutting)
    for i in range(150):
        q = _random_query(rng, i)
        if q is None:
            continue
        grid, s, g = q
        slow = paper_astar(grid, s, g, corner_cutting=corner_cutting, record=False)
        fast = sn.shortest_path(grid, s, g, corner_cutting=corner_cutting)
        assert slow.found == fast.found
        if slow.found:
            assert slow.cost == pytest.approx(fast.cost, abs=1e-9)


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


# ------------------------------------------------------------------ the step-through
#: The paper's Fig. 2 (a wall with one ring of virtual obstacles, written as codes 2) with one
#: more free row under it, so that a way round exists; start left of the wall, goal right.
FIG2_STYLE = [[1, 1, 1, 1, 1, 1, 1],
              [2, 2, 2, 1, 2, 2, 2],
              [0, 0, 2, 1, 2, 0, 0],
              [0, -1, 2, 1, 2, -2, 0],
              [0, 0, 2, 2, 2, 0, 0],
              [0, 0, 0, 0, 0, 0, 0]]
S17, S26, S29, S20, S13 = (10 * math.sqrt(v) for v in (17, 26, 29, 20, 13))


def test_first_picks_on_the_fig2_grid_by_hand():
    """Values worked out by hand: G = 10 per straight step, 10 sqrt 2 per diagonal,
    H = 10 x the Euclidean distance to the goal (3, 5)."""
    search = PaperSearch(_g(FIG2_STYLE))
    assert search.closed_at_start == 23            # 8 obstacles + 15 virtual cells (Step 4)
    s1 = search.step()
    # S_1 = the start: G 0, H = 10 x 4 cells
    assert (s1.k, s1.node, s1.G, s1.H, s1.F, s1.parent) == (1, (3, 1), 0.0, 40.0, 40.0, None)
    # Q = 1 N (2,1); 2 NE, 3 E, 4 SE virtual; 5 S (4,1); 6 SW (4,0); 7 W (3,0); 8 NW (2,0)
    assert s1.added == ((2, 1), (4, 1), (4, 0), (3, 0), (2, 0)) and s1.updated == ()
    assert s1.closed == ((3, 1),)
    want = [((4, 1), 10 + S17, 10.0, S17),   # ties with (2, 1) on F and G: opened later, first
            ((2, 1), 10 + S17, 10.0, S17),
            ((3, 0), 60.0, 10.0, 50.0),
            ((2, 0), R2 + S26, R2, S26),      # ties with (4, 0): opened later, first
            ((4, 0), R2 + S26, R2, S26)]
    got = [(e.node, e.F, e.G, e.H) for e in s1.open]
    assert [w[0] for w in want] == [g[0] for g in got]
    for w, g in zip(want, got, strict=False):
        assert g[1:] == pytest.approx(w[1:], abs=1e-9), g
    assert all(e.parent == (3, 1) for e in s1.open)
    table = s1.open_table()
    assert list(table.columns) == ["node", "F", "G", "H", "prev"] and len(table) == 5

    s2 = search.step()
    assert s2.node == (4, 1) and s2.ties == 1 and s2.parent == (3, 1)
    assert (s2.G, s2.F) == pytest.approx((10.0, 10 + S17))
    # SE (5,2) grazes the virtual cell (4,2): refused; W (4,0) and NW (3,0) are open already and
    # not improved (20 > 10 sqrt 2 and 10 + 10 sqrt 2 > 10): only S (5,1) and SW (5,0) are new
    assert s2.added == ((5, 1), (5, 0)) and s2.updated == ()
    by_node = {e.node: e for e in s2.open}
    assert (by_node[(5, 1)].G, by_node[(5, 1)].H) == pytest.approx((20.0, S20))
    assert (by_node[(5, 0)].G, by_node[(5, 0)].H) == pytest.approx((10 + R2, S29))
    assert s2.closed == ((3, 1), (4, 1))

    s3, s4, s5 = search.step(), search.step(), search.step()
    assert (s3.node, s3.ties, s3.added, s3.updated) == ((2, 1), 0, (), ())
    assert (s4.node, s4.F, s4.G, s4.H, s4.added) == ((3, 0), 60.0, 10.0, 50.0, ())
    assert s5.node == (5, 1) and (s5.G, s5.H) == pytest.approx((20.0, S20))
    assert s5.added == ((5, 2),)
    assert [(e.node, round(e.F, 4)) for e in s5.open] == [
        ((2, 0), round(R2 + S26, 4)), ((4, 0), round(R2 + S26, 4)),
        ((5, 2), round(30 + S13, 4)), ((5, 0), round(10 + R2 + S29, 4))]
    r = search.result()
    # round under the ring: (5,1) -> (5,2) is straight, (4,1) -> (5,2) would graze (4,2)
    assert r.found and r.cost == 80.0 and r.path.tolist() == [
        [3, 1], [4, 1], [5, 1], [5, 2], [5, 3], [5, 4], [5, 5], [4, 5], [3, 5]]
    assert r.path.tolist() == sn.astar(_g(FIG2_STYLE)).path.tolist()


def test_step_through_runs_to_the_same_result_as_paper_astar():
    g = _g(FIG2_STYLE)
    search = PaperSearch(g)
    steps = list(search)
    assert search.done and search.step() is None
    r, ref = search.result(), paper_astar(g)
    assert r.path.tolist() == ref.path.tolist() and r.expanded == len(steps) == ref.expanded
    assert [s.node for s in steps] == [row["node"] for row in ref.trace]
    assert steps[-1].goal and not any(s.goal for s in steps[:-1])
    assert [s.node for s in paper_steps(g)] == [s.node for s in steps]
    # closed grows by one node per pick, open = what was added and not yet picked
    for s in steps:
        assert len(s.closed) == s.k and s.closed[-1] == s.node
        assert s.F == pytest.approx(s.G + s.H)


def test_step15_updates_lower_g_and_reparent():
    rng = np.random.default_rng(3)
    seen = 0
    for i in range(300):
        q = _random_query(rng, i)
        if q is None:
            continue
        grid, s, g = q
        before = {}
        for step in PaperSearch(grid, s, g, corner_cutting=True):
            for node in step.updated:
                entry = {e.node: e for e in step.open}[node]
                assert entry.parent == step.node
                dr, dc = node[0] - step.node[0], node[1] - step.node[1]
                assert entry.G == pytest.approx(step.G + 10 * math.hypot(dr, dc))
                assert entry.G < before[node] - 1e-9
                seen += 1
            before = {e.node: e.G for e in step.open}
    assert seen >= 5


def test_ties_prefer_larger_g_then_last_in():
    # an open row: from the start every straight neighbour has G 10; the goal straight ahead
    steps = list(paper_steps(_g([[0, 0, 0, 0, 0], [-1, 0, 0, 0, -2], [0, 0, 0, 0, 0]])))
    assert [s.node for s in steps] == [(1, 0), (1, 1), (1, 2), (1, 3), (1, 4)]
    for s in steps:
        keys = [(round(e.F, 9), -round(e.G, 9)) for e in s.open]
        assert keys == sorted(keys)


def test_other_heuristics_and_callables():
    g = _g(FIG2_STYLE)
    ref = paper_astar(g)
    for name in ("octile", "zero"):
        r = paper_astar(g, heuristic=name)
        assert r.cost == pytest.approx(ref.cost)
    assert paper_astar(g, heuristic="zero").expanded > ref.expanded
    r = paper_astar(g, heuristic=lambda cell, goal: 10 * math.dist(cell, goal))
    assert r.path.tolist() == ref.path.tolist()
    with pytest.raises(InvalidOptionError, match="heuristic"):
        PaperSearch(g, heuristic="chebyshev")
    with pytest.raises(TypeError, match="must return a number"):
        paper_astar(g, heuristic=lambda cell, goal: "far")


def test_detail_off_and_start_is_goal():
    g = _g(FIG2_STYLE)
    s = PaperSearch(g, detail=False).step()
    assert s.open is None and s.closed is None and s.added
    search = PaperSearch(g, (3, 1), (3, 1))
    assert search.done and search.step() is None and search.result().reason == "start_is_goal"


# ------------------------------------------------------------ the step-through drawn, and reprs
def _texts(fig):
    """The text artists of the step-through's axes, by gid (``"F (r, c)"`` ...)."""
    return {t.get_gid(): t.get_text() for t in fig.axes[0].texts if t.get_gid()}


def test_plot_shows_the_hand_computed_numbers_of_lab_1():
    from matplotlib.figure import Figure

    from safenav.teaching.checks import LAB_COSTS_MAP, lab_grid

    search = PaperSearch(lab_grid(LAB_COSTS_MAP))       # start (3, 0), goal (0, 5)
    assert (search.start, search.goal) == ((3, 0), (0, 5))
    # by hand: G = 10 per straight step, 14.1 per diagonal; H = 10 * sqrt(d_row^2 + d_col^2)
    # pick 1 closes the start (G 0, H 10 sqrt 34 = 58.3) and opens (2, 0), (2, 1), (3, 1)
    fig = search.plot(step=1)
    t = _texts(fig)
    assert (t["G (3, 0)"], t["H (3, 0)"], t["F (3, 0)"]) == ("0", "58.3", "F 58.3")
    assert (t["G (2, 0)"], t["H (2, 0)"], t["F (2, 0)"]) == ("10", "53.9", "F 63.9")   # sqrt 29
    assert (t["G (2, 1)"], t["H (2, 1)"], t["F (2, 1)"]) == ("14.1", "44.7", "F 58.9")  # sqrt 20
    assert (t["G (3, 1)"], t["H (3, 1)"], t["F (3, 1)"]) == ("10", "50", "F 60")        # sqrt 25
    assert len(t) == 4 * 3                              # one closed and three open cells
    # pick 3 (after (2, 1) and (3, 1)): (2, 2) has G 10 + 14.1 = 24.1, H 10 sqrt 13 = 36.1
    fig = Figure()
    search.plot(step=3, ax=fig.add_subplot())
    t = _texts(fig)
    assert (t["G (2, 2)"], t["H (2, 2)"], t["F (2, 2)"]) == ("24.1", "36.1", "F 60.2")
    assert (t["G (3, 2)"], t["H (3, 2)"], t["F (3, 2)"]) == ("20", "42.4", "F 62.4")
    # the current pick S_3 = (3, 1) is outlined, and every open or closed cell but the start
    # has an arrow to its parent
    [box] = [p for p in fig.axes[0].patches if p.get_gid() == "current forward"]
    assert box.get_xy() == (0.5, 2.5)
    [arrows] = fig.axes[0].collections[-1:]
    assert len(arrows.get_offsets()) == len(t) // 3 - 1


def test_plot_at_step_zero_and_past_the_end():
    g = _g([[-1, 0, 0, -2]])
    search = PaperSearch(g)
    assert set(_texts(search.plot(step=0))) == {"G (0, 0)", "H (0, 0)", "F (0, 0)"}
    assert search.picks == 0                             # plotting does not advance the search
    end = _texts(search.plot(step=99))
    assert end["F (0, 3)"] == "F 30" and len(end) == 4 * 3
    with pytest.raises(InvalidOptionError):
        search.plot(step=-1)
    with pytest.raises(TypeError):
        search.plot(step=1.5)


def test_reprs_round_and_the_closed_list_is_readable():
    from safenav.teaching.stepwise import ClosedList

    search = PaperSearch(_g([[-1, 0, 0], [1, 1, 0], [-2, 0, 0]]))
    assert repr(search).startswith("PaperSearch(A* (shortest), 3 x 3 grid, start (0, 0)")
    s = search.step()
    s2 = search.step()
    assert "F=32.36" in repr(s2) and "32.3606" not in repr(s2)
    assert repr(s.open[0]) == "OpenEntry(node=(0, 1), F=32.36, G=10.0, H=22.36, parent=(0, 0))"
    assert s2.F == pytest.approx(10 + 10 * math.sqrt(5))     # the attributes stay exact
    assert isinstance(s2.closed, ClosedList) and s2.closed == ((0, 0), (0, 1))
    assert repr(s2.closed) == "ClosedList(2 nodes: S_1=(0, 0), S_2=(0, 1))"
    assert sn.teaching.Step is type(s)


# ------------------------------------------------------------ the teaching algorithms
def test_algorithm_options_are_checked():
    from safenav.teaching.searches import teaching_search

    g = _g([[-1, 0, -2]])
    with pytest.raises(InvalidOptionError, match="algorithm"):
        PaperSearch(g, algorithm="bfs")
    with pytest.raises(InvalidOptionError, match="BidirectionalSearch"):
        PaperSearch(g, algorithm="bidirectional")
    with pytest.raises(InvalidOptionError, match="weighted_astar"):
        PaperSearch(g, weight=2.0)
    with pytest.raises(InvalidOptionError):
        PaperSearch(g, algorithm="weighted_astar", weight=0.5)
    with pytest.raises(TypeError):
        PaperSearch(g, algorithm="weighted_astar", weight="2")
    with pytest.raises(InvalidOptionError, match="consistent"):
        teaching_search(g, algorithm="bidirectional", heuristic="manhattan")
    assert teaching_search(g, algorithm="bidirectional").label == "bidirectional A* (shortest)"
    assert PaperSearch(g, algorithm="greedy").label == "greedy best-first (not always shortest)"


def test_algorithms_on_random_maps_against_networkx():
    import networkx as nx

    from safenav.teaching.searches import teaching_search

    rng = np.random.default_rng(11)
    seen = {"weighted_longer": 0, "greedy_longer": 0, "astar_fewer": 0}
    for _ in range(60):
        occ = rng.random((9, 9)) < 0.3
        cells = np.argwhere(~occ)
        s, t = (tuple(int(v) for v in cells[i]) for i in rng.choice(len(cells), 2, replace=False))
        grid = sn.Grid(occ)
        graph = nx.grid_2d_graph(9, 9)   # straight steps only: the diagonal="never" graph
        graph.remove_nodes_from([tuple(map(int, c)) for c in np.argwhere(occ)])
        try:
            best = 10 * nx.shortest_path_length(graph, s, t)
        except nx.NetworkXNoPath:
            best = math.inf
        res = {a: teaching_search(grid, s, t, algorithm=a, diagonal="never", heuristic="zero"
                                  if a in ("dijkstra", "bidirectional") else "euclidean").result()
               for a in ("astar", "dijkstra", "weighted_astar", "greedy", "bidirectional")}
        for a in ("astar", "dijkstra", "bidirectional"):
            assert res[a].cost == pytest.approx(best, abs=1e-9), a
        if math.isinf(best):
            assert not any(r.found for r in res.values())
            continue
        assert best - 1e-9 <= res["weighted_astar"].cost <= 2 * best + 1e-9  # w = 2 bound
        assert res["greedy"].cost >= best - 1e-9
        for a in ("weighted_astar", "greedy"):
            steps = res[a].path.tolist()
            assert all(graph.has_edge(tuple(x), tuple(y)) for x, y in itertools.pairwise(steps))
        assert res["astar"].expanded <= res["dijkstra"].expanded
        seen["weighted_longer"] += res["weighted_astar"].cost > best + 1e-9
        seen["greedy_longer"] += res["greedy"].cost > best + 1e-9
        seen["astar_fewer"] += res["astar"].expanded < res["dijkstra"].expanded
    # the labels are honest: the non-optimal ones did return longer paths on some maps
    assert seen["greedy_longer"] > 0 and seen["astar_fewer"] > 20


def test_step_widget_steps_back_and_forth():
    from safenav.teaching.stepview import step_widget

    search = PaperSearch(_g([[-1, 0, 0, -2]]))
    box = step_widget(search)
    play, back, fwd, slider = box.children[0].children
    assert (slider.max, play.max) == (4, 4)
    fwd.click()
    fwd.click()
    back.click()
    assert slider.value == 1
    assert len(box.children[1].outputs) == 1


def test_bad_arguments_fail_at_the_call():
    g = _g([[-1, 0, -2]])
    with pytest.raises(InvalidQueryError):
        paper_steps(g, goal=(5, 5))                       # not at the first next()
    with pytest.raises(TypeError):
        backtrack([(0, 1)], (0, 0), (0, 1))
    with pytest.raises(InvalidQueryError, match="has no prev"):
        backtrack({(0, 2): (0, 1)}, (0, 0), (0, 2))
    with pytest.raises(InvalidQueryError, match="circle"):
        backtrack({(0, 2): (0, 1), (0, 1): (0, 2)}, (0, 0), (0, 2))
    with pytest.raises(TypeError):
        sn.teaching.algorithm_label(3)
    with pytest.raises(TypeError):
        PaperSearch(g, heuristic=3)
    with pytest.raises(TypeError):
        sn.teaching.BidirectionalSearch(g, heuristic=3)
    rng = np.random.default_rng(0)
    for bad in ({"rng": None}, {"n": "5"}, {"shape": 12}, {"density": "0.2"}):
        with pytest.raises(TypeError):
            check_against_astar(**{"rng": rng, **bad})
    for bad in ({"n": -1}, {"shape": (1, 1)}, {"density": 1.0}, {"layers": -1}, {"method": "dstar"}):
        with pytest.raises(InvalidOptionError):               # density 1 or a 1-cell map never ended
            check_against_astar(rng, **bad)
    with pytest.raises(InvalidOptionError, match="fewer than two free cells"):
        check_against_astar(rng, n=1, shape=(2, 2), density=0.999)
