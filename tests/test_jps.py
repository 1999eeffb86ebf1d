"""Jump point search (safenav.planning._jps) against A* and the Moving AI optima.

JPS must give the optimal length of A* (8-connected, sqrt 2 diagonals, no
corner cutting) on every query, and a path with the same semantics: every
cell, connected, on free cells, never cutting a corner, its length the sum of
its steps.  Equally short paths may differ from A*'s.

Benchmark data: N. Sturtevant, "Benchmarks for Grid-Based Pathfinding",
IEEE TCIAIG 4(2):144-148, 2012 (Open Data Commons Attribution License).
"""

import math
import os

import numpy as np
import pytest

import safenav as sn
from conftest import assert_valid_path, movingai_location, movingai_or_skip
from safenav.planning import _jps as _jps
from safenav.planning import _kernel as _kernel

SQ2 = math.sqrt(2.0)
MOVINGAI = movingai_location()
MAPS = ["dao/arena2.map", "maze/maze512-1-0.map", "random/random512-10-0.map",
        "room/8room_000.map", "street/Berlin_0_512.map"]
ROWS = {"dao/arena2.map": 910, "maze/maze512-1-0.map": 12120, "random/random512-10-0.map": 1780,
        "room/8room_000.map": 2140, "street/Berlin_0_512.map": 1870}


# ------------------------------------------------------------------ helpers
def _load_map(path):
    return sn.load_map(path)


def _load_rows(path):
    return [(tuple(s.start), tuple(s.goal), s.optimal_length) for s in sn.load_scenarios(path)]


@pytest.fixture(scope="module")
def suite():
    movingai_or_skip()
    out = {}
    for name in MAPS:
        out[name] = (_load_map(MOVINGAI / name), _load_rows(MOVINGAI / (name + ".scen")))
    return out


# ------------------------------------------------------------ Moving AI rows
def test_all_18820_rows_are_there(suite):
    assert {name: len(rows) for name, (_, rows) in suite.items()} == ROWS
    assert sum(len(rows) for _, rows in suite.values()) == 18820


#: A* (the reference) runs on every k-th row; SAFENAV_JPS_ASTAR_EVERY=1 for every row (slower).
ASTAR_EVERY = int(os.environ.get("SAFENAV_JPS_ASTAR_EVERY", "8"))


def _check_rows(task):
    """Worker: JPS on every row of one slice, A* on every ASTAR_EVERY-th row."""
    name, lo, hi, every = task
    grid = _load_map(MOVINGAI / name)
    rows = _load_rows(MOVINGAI / (name + ".scen"))[lo:hi]
    jps = sn.Planner(grid, method="jps")
    astar = sn.Planner(grid, method="astar", heuristic="octile")
    bad, compared = [], 0
    for i, (start, goal, best) in enumerate(rows, start=lo):
        p = jps.plan(start, goal)
        if not (p.found and p.method == "jps" and abs(p.length - best) <= 1e-4):
            bad.append(("jps vs optimum", name, i, best, p.length))
        if i % every == 0:
            q = astar.plan(start, goal)
            compared += 1
            if not (q.found and abs(q.length - best) <= 1e-4 and abs(p.length - q.length) <= 1e-6):
                bad.append(("jps vs astar", name, i, best, p.length, q.length))
    return name, hi - lo, compared, bad


def test_jps_is_optimal_on_every_row(suite):
    """JPS on all 18,820 rows: the scenario's optimum to 1e-4; A* on every 8th row (set
    SAFENAV_JPS_ASTAR_EVERY=1 for all): the same length to 1e-6 and the optimum to 1e-4.

    A* uses the octile heuristic (any consistent heuristic gives the same optimal
    length; this one is the fastest); tests/test_movingai.py checks the paper's A* on
    every row.  The rows run in slices, in this process.
    """
    tasks = []
    for name in MAPS:
        n = ROWS[name]
        step = 3100
        tasks += [(name, lo, min(n, lo + step), ASTAR_EVERY) for lo in range(0, n, step)]
    results = [_check_rows(task) for task in tasks]
    done = {}
    bad = []
    for name, n, _compared, b in results:
        done[name] = done.get(name, 0) + n
        bad += b
    assert done == ROWS
    assert sum(r[2] for r in results) >= 18820 // ASTAR_EVERY
    assert not bad, f"{len(bad)} rows wrong, first: {bad[:3]}"


@pytest.mark.parametrize("name", MAPS)
def test_jps_paths_on_movingai_are_valid(suite, name):
    grid, rows = suite[name]
    planner = sn.Planner(grid)
    assert planner.method == "jps"
    for start, goal, best in rows[:: max(1, len(rows) // 60)]:
        plan = planner.plan(start, goal)
        assert plan.method == "jps"
        assert_valid_path(grid, plan)
        assert abs(plan.length - best) <= 1e-4


# --------------------------------------------------------------- random grids
def _random_cases():
    """(occupied, start, goal) on >= 500 seeded grids: densities 0..0.45, sizes 1xN .. 64x64."""
    rng = np.random.default_rng(20260807)
    shapes = [(1, 1), (1, 2), (2, 1), (2, 2), (1, 17), (17, 1), (1, 64), (64, 1), (3, 3), (2, 40),
              (40, 2)]
    cases = []
    for i in range(620):
        if i < 3 * len(shapes):
            shape = shapes[i % len(shapes)]
        else:
            shape = tuple(int(x) for x in rng.integers(1, 65, size=2))
        density = [0.0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.45][i % 7]
        occ = rng.random(shape) < density
        free = np.argwhere(~occ)
        if len(free) == 0:
            occ[0, 0] = False
            free = np.argwhere(~occ)
        s = tuple(int(x) for x in free[rng.integers(len(free))])
        t = s if i % 25 == 0 else tuple(int(x) for x in free[rng.integers(len(free))])
        cases.append((occ, s, t))
    return cases


CASES = _random_cases()


def test_random_cases_cover_the_corners():
    shapes = {occ.shape for occ, _, _ in CASES}
    assert {(1, 1), (2, 2), (1, 17), (17, 1)} <= shapes and len(CASES) >= 500
    assert sum(s == t for _, s, t in CASES) >= 20


def test_jps_equals_astar_on_random_grids():
    found = unreachable = 0
    for occ, s, t in CASES:
        g = sn.Grid(occ)
        p = sn.shortest_path(g, s, t, method="jps")
        q = sn.astar(g, s, t)
        assert p.found == q.found, (occ.shape, s, t)
        assert p.method == "jps"
        assert_valid_path(g, p)
        if q.found:
            assert abs(p.length - q.length) <= 1e-6, (occ.shape, s, t, p.length, q.length)
            assert p.reason == q.reason
            found += 1
        else:
            assert p.reason == "no_path" and math.isinf(p.length)
            unreachable += 1
    assert found > 300 and unreachable > 20


def test_jps_with_each_heuristic_and_reused_planner():
    rng = np.random.default_rng(3)
    occ = rng.random((48, 61)) < 0.3
    g = sn.Grid(occ)
    free = [tuple(int(x) for x in f) for f in np.argwhere(~occ)]
    pairs = [(free[i], free[j]) for i, j in rng.integers(0, len(free), size=(60, 2))]
    ref = [sn.astar(g, s, t).length for s, t in pairs]
    for h in ("euclidean", "octile", "zero"):
        planner = sn.Planner(g, method="jps", heuristic=h)
        for (_s, _t), want, plan in zip(pairs, ref, planner.plan_many(pairs), strict=False):
            assert plan.length == pytest.approx(want, abs=1e-6) if math.isfinite(want) else not plan.found
            assert_valid_path(g, plan)


def test_jps_is_deterministic():
    rng = np.random.default_rng(9)
    g = sn.Grid(rng.random((60, 60)) < 0.2)
    free = np.argwhere(g.free)
    s, t = tuple(int(x) for x in free[0]), tuple(int(x) for x in free[-1])
    paths = {tuple(map(tuple, sn.shortest_path(g, s, t).path.tolist())) for _ in range(3)}
    planner = sn.Planner(g)
    paths |= {tuple(map(tuple, planner.plan(s, t).path.tolist())) for _ in range(3)}
    assert len(paths) == 1


def test_open_grid_needs_few_jump_points():
    g = sn.Grid(np.zeros((300, 400), bool))
    p = sn.shortest_path(g, (0, 0), (299, 399))
    assert p.method == "jps" and p.length == pytest.approx(299 * SQ2 + 100)
    assert p.expanded <= 3 and len(p.path) == 400
    q = sn.shortest_path(g, (150, 0), (150, 399))
    assert q.expanded <= 2 and q.path[:, 0].tolist() == [150] * 400


def test_forced_neighbours_without_corner_cutting():
    # a wall with a gap: the path must turn at the cell beside the opening, never cut it
    occ = np.zeros((7, 9), bool)
    occ[3, :] = True
    occ[3, 6] = False
    g = sn.Grid(occ)
    p = sn.shortest_path(g, (0, 0), (6, 0), method="jps")
    q = sn.astar(g, (0, 0), (6, 0))
    assert p.length == pytest.approx(q.length) and p.found
    assert_valid_path(g, p)
    assert [3, 6] in p.path.tolist()


# ------------------------------------------------------------------ methods
def test_auto_picks_jps_only_when_valid_and_the_grid_is_not_small():
    g = sn.Grid(np.zeros((130, 130), bool))
    assert sn.Planner(g).method == "jps"
    assert sn.shortest_path(g, (0, 0), (4, 4)).method == "jps"
    assert sn.Planner(g, corner_cutting=True).method == "jps"  # the corner-cutting rules
    assert sn.Planner(g, diagonal="if_one_free").method == "astar"
    assert sn.Planner(g, connectivity=4).method == "astar"
    assert sn.Planner(g, weights=np.ones((130, 130))).method == "astar"
    assert sn.Planner(g, method="astar").method == "astar"
    assert sn.shortest_path(g, (0, 0), (4, 4), corner_cutting=True).method == "jps"
    assert sn.astar(g, (0, 0), (4, 4), corner_cutting=True).method == "astar"
    # at most 128 x 128 cells: A* (served without a compiler until the kernels are loaded)
    assert sn.Planner(sn.Grid(np.zeros((128, 128), bool))).method == "astar"
    assert sn.Planner(sn.Grid(np.zeros((5, 5), bool))).method == "astar"
    assert sn.Planner(sn.Grid(np.zeros((5, 5), bool)), method="jps").method == "jps"


@pytest.mark.parametrize(("kwargs", "fragment"), [
    (dict(diagonal="if_one_free"), "if_one_free"),
    (dict(connectivity=4), "connectivity"),
    (dict(weights=np.ones((3, 3))), "weights"),
])
def test_jps_refuses_invalid_options(kwargs, fragment):
    g = sn.Grid(np.zeros((3, 3), bool))
    with pytest.raises(sn.InvalidOptionError, match=fragment) as err:
        sn.Planner(g, method="jps", **kwargs)
    assert "method='astar'" in str(err.value)


def test_jps_start_is_goal_and_blocked_ends():
    g = sn.Grid.from_codes([[0, 0, 1], [0, 1, 0], [1, 0, 0]])
    p = sn.shortest_path(g, (1, 0), (1, 0), method="jps")
    assert p.found and p.reason == "start_is_goal" and p.path.tolist() == [[1, 0]] and p.length == 0
    q = sn.shortest_path(g, (0, 0), (2, 2), method="jps")  # the diagonal would cut two corners
    assert not q.found and q.reason == "no_path" and q.path.shape == (0, 2)
    iso = sn.Grid.from_codes([[0, 1, 0]])
    assert not sn.shortest_path(iso, (0, 0), (0, 2), method="jps").found


def test_jps_respects_virtual_cells_and_escape_falls_back_to_astar():
    base = sn.Grid.from_codes([[0] * 9, [0, 1] + [0] * 7] + [[0] * 9] * 3)
    g = sn.inflate(base, layers=1)
    p = sn.shortest_path(g, (4, 0), (0, 8), method="jps")
    assert p.method == "jps" and p.found
    assert not g.virtual[p.path[:, 0], p.path[:, 1]].any()
    assert_valid_path(g, p)
    with pytest.raises(sn.InvalidQueryError):
        sn.shortest_path(g, (1, 2), (4, 8))
    e = sn.shortest_path(g, (1, 2), (4, 8), on_virtual="escape", method="jps")
    assert e.found and e.method == "astar" and e.escaped >= 1
    # escape allowed but not needed: JPS still runs
    assert sn.shortest_path(g, (4, 0), (0, 8), on_virtual="escape", method="jps").method == "jps"


def test_expanded_counts_jump_points_and_message_says_so():
    g = sn.Grid(np.zeros((50, 50), bool))
    p = sn.shortest_path(g, (0, 0), (49, 20), method="jps")
    q = sn.astar(g, (0, 0), (49, 20))
    assert p.expanded < q.expanded and "jump points" in p.message


# -------------------------------------------------------- tables and growth
@pytest.mark.parametrize(("compiled", "cc"), [(False, False), (True, False), (False, True), (True, True)])
def test_stop_bitsets_match_a_cell_by_cell_scan(compiled, cc):
    """Both ways of building the bitsets (numpy for small maps, compiled for large ones),
    and the corner-cutting bitsets both ways."""
    rng = np.random.default_rng(5)
    jump = _jps.JUMP_POINT_CC if cc else _jps.JUMP_POINT
    for shape in [(1, 1), (1, 70), (70, 1), (13, 130), (131, 7), (62, 64), (64, 63)]:
        occ = rng.random(shape) < 0.25
        mask = _kernel.move_masks(~occ, diagonal="always" if cc else None)
        rows_p, cols_p = shape[0] + 2, shape[1] + 2
        bits = _jps.jps_tables(mask, rows_p, cols_p, compiled=compiled, corner_cutting=cc)
        we, ws = (cols_p + 63) // 64, (rows_p + 63) // 64
        m = mask.reshape(rows_p, cols_p)

        def bit(base, line, words, pos):
            return (int(bits[base + line * words + pos // 64]) >> (pos % 64)) & 1  # noqa: B023

        for r in range(rows_p):
            for c in range(cols_p):
                v = int(m[r, c])
                want = [not (v >> 1) & 1 or jump[1, v],
                        not (v >> 3) & 1 or jump[3, v],
                        not (v >> 2) & 1 or jump[2, v],
                        not v & 1 or jump[0, v]]
                got = [bit(0, r, we, c), bit(rows_p * we, r, we, cols_p - 1 - c),
                       bit(2 * rows_p * we, c, ws, r),
                       bit(2 * rows_p * we + cols_p * ws, c, ws, rows_p - 1 - r)]
                assert [bool(x) for x in got] == [bool(x) for x in want], (shape, r, c)


def test_table_implementation_follows_the_map_size():
    """Small maps use the numpy bitsets (nothing to compile), large ones the compiled kernel
    (both match the cell-by-cell rule: test above)."""
    small = _jps.NUMPY_TABLE_CELLS
    rng = np.random.default_rng(11)
    for shape in [(40, 60), (190, 190)]:
        occ = rng.random(shape) < 0.3
        mask = _kernel.move_masks(~occ)
        rows_p, cols_p = shape[0] + 2, shape[1] + 2
        auto = _jps.jps_tables(mask, rows_p, cols_p)
        forced = _jps.jps_tables(mask, rows_p, cols_p, compiled=rows_p * cols_p > small)
        assert np.array_equal(auto, forced)


def test_forced_neighbour_tables():
    # moving east (d=1): north (0) free and north-west (7) illegal -> turn north / north-east
    m = (1 << 0) | (1 << 1) | (1 << 3)  # N, E, W legal; NW not
    assert _jps.JUMP_POINT[1, m] == 1
    assert _jps.SUCC[1, m] & m == (1 << 1) | (1 << 0)
    m2 = m | (1 << 7)  # NW legal: (r-1, c-1) is free, nothing forced
    assert _jps.JUMP_POINT[1, m2] == 0 and _jps.SUCC[1, m2] == 1 << 1
    # diagonals have no forced neighbours: their two components and themselves
    assert all(_jps.SUCC[4, v] == (1 << 4) | 1 | 2 for v in range(256))


def test_forced_neighbour_tables_with_corner_cutting():
    # moving east (d=1): north (0) blocked and north-east (4) free -> north-east is forced
    m = (1 << 1) | (1 << 4)
    assert _jps.JUMP_POINT_CC[1, m] == 1 and _jps.SUCC_CC[1, m] & m == (1 << 1) | (1 << 4)
    # north free: north-east is reached without this cell (via the diagonal to north)
    m2 = m | 1
    assert _jps.JUMP_POINT_CC[1, m2] == 0 and _jps.SUCC_CC[1, m2] & m2 == 1 << 1
    # the no-corner-cutting rule would not stop there (it looks behind, not ahead)
    assert _jps.JUMP_POINT[1, m] == 0
    # north-east (4) arriving with west (3) blocked and north-west (7) free: north-west forced
    m3 = (1 << 0) | (1 << 1) | (1 << 4) | (1 << 7)
    assert _jps.DIAG_JUMP_CC[4, m3] == 1
    assert _jps.SUCC_CC[4, m3] & m3 == (1 << 4) | 1 | 2 | (1 << 7)
    # south (2) blocked and south-east (5) free: south-east forced
    m4 = (1 << 0) | (1 << 1) | (1 << 3) | (1 << 4) | (1 << 5)
    assert _jps.DIAG_JUMP_CC[4, m4] == 1 and _jps.SUCC_CC[4, m4] & (1 << 5)
    assert _jps.DIAG_JUMP_CC[4, m4 | (1 << 2)] == 0  # south free: nothing forced
    assert not _jps.DIAG_JUMP_CC[:4].any()


def test_corner_cutting_jps_squeezes_between_touching_corners():
    # two obstacles touching at a corner: the only way through is the diagonal between them
    occ = np.zeros((6, 6), bool)
    occ[:3, 3] = True
    occ[3, :3] = True
    occ[3, 4:] = True
    occ[4:, 3] = True
    occ[3, 3] = True
    occ[2, 3] = occ[3, 2] = True
    occ[3, 3] = False  # the centre is free; its four straight neighbours are blocked
    g = sn.Grid(occ)
    p = sn.shortest_path(g, (0, 0), (5, 5), corner_cutting=True, method="jps")
    q = sn.astar(g, (0, 0), (5, 5), corner_cutting=True)
    assert p.found and q.found and p.length == pytest.approx(q.length)
    assert_valid_path(g, p, corner_cutting=True)
    assert [3, 3] in p.path.tolist()
    assert not sn.shortest_path(g, (0, 0), (5, 5), method="jps").found  # without corner cutting


def test_corner_cutting_jps_equals_astar_on_random_grids():
    found = unreachable = 0
    for occ, s, t in CASES:
        g = sn.Grid(occ)
        p = sn.shortest_path(g, s, t, corner_cutting=True, method="jps")
        q = sn.astar(g, s, t, corner_cutting=True)
        assert p.found == q.found, (occ.shape, s, t)
        assert p.method == "jps"
        assert_valid_path(g, p, corner_cutting=True)
        if q.found:
            assert abs(p.length - q.length) <= 1e-6, (occ.shape, s, t, p.length, q.length)
            found += 1
        else:
            unreachable += 1
    assert found > 300 and unreachable > 10


def test_corner_cutting_jps_on_dense_random_grids():
    """Dense clutter, where the corner-cutting rules differ most from the default ones."""
    rng = np.random.default_rng(77)
    for i in range(400):
        shape = tuple(int(x) for x in rng.integers(2, 40, size=2))
        occ = rng.random(shape) < (0.3, 0.4, 0.5, 0.6)[i % 4]
        free = np.argwhere(~occ)
        if len(free) < 2:
            continue
        s, t = (tuple(int(x) for x in free[j]) for j in rng.choice(len(free), 2, replace=False))
        g = sn.Grid(occ)
        p = sn.shortest_path(g, s, t, corner_cutting=True, method="jps")
        q = sn.astar(g, s, t, corner_cutting=True, heuristic="octile")
        assert p.found == q.found and (not q.found or abs(p.length - q.length) <= 1e-6), (i, s, t)
        assert_valid_path(g, p, corner_cutting=True)


@pytest.mark.parametrize("name", MAPS)
def test_corner_cutting_jps_on_movingai(suite, name):
    """Corner cutting (``diagonal="always"``): JPS against A* on 120 rows of each map (the
    scenario optima are for the default rule, so A* is the reference)."""
    grid, rows = suite[name]
    jps = sn.Planner(grid, corner_cutting=True)
    astar = sn.Planner(grid, corner_cutting=True, method="astar", heuristic="octile")
    assert jps.method == "jps"
    for start, goal, best in rows[:: max(1, len(rows) // 120)]:
        p, q = jps.plan(start, goal), astar.plan(start, goal)
        assert p.found and abs(p.length - q.length) <= 1e-6, (name, start, goal)
        assert p.length <= best + 1e-4  # cutting corners never makes a path longer
        assert_valid_path(grid, p, corner_cutting=True)


def test_move_masks_match_the_numpy_reference():
    rng = np.random.default_rng(8)
    for shape in [(1, 1), (1, 9), (9, 1), (23, 31)]:
        passable = rng.random(shape) < 0.7
        for conn in (4, 8):
            for cc in (False, True):
                assert np.array_equal(
                    _kernel.move_masks(passable, connectivity=conn, corner_cutting=cc),
                    _kernel.move_masks_numpy(passable, connectivity=conn, corner_cutting=cc))


@pytest.mark.parametrize("method", ["jps", "astar"])
def test_open_list_growth_resumes_the_search(method):
    """A full heap or stack is enlarged and the search carries on, with the same result."""
    rng = np.random.default_rng(4)
    g = sn.Grid(rng.random((120, 150)) < 0.25)
    free = np.argwhere(g.free)
    s, t = tuple(int(x) for x in free[0]), tuple(int(x) for x in free[-1])
    want = sn.shortest_path(g, s, t, method=method)
    planner = sn.Planner(g, method=method)
    work = planner._search.work
    margin = len(work.stack[0]) - 256
    work.heap = [a[: margin + 20].copy() for a in work.heap]
    work.stack = [a[: margin + 2].copy() for a in work.stack]
    got = planner.plan(s, t)
    assert len(work.heap[0]) > margin + 20
    assert got.found == want.found and got.length == want.length
    assert np.array_equal(got.path, want.path) and got.expanded == want.expanded


def test_work_arrays_are_about_17_bytes_per_cell():
    g = sn.Grid(np.zeros((400, 500), bool))
    cells = 402 * 502
    jps = sn.Planner(g)
    astar = sn.Planner(g, method="astar")
    assert jps._search.work.parent.dtype == np.int32
    # g 8 + parent 4 + state 4 + mask 1 (+ 0.5 bitsets), plus the open list
    assert astar.work_bytes / cells < 17.5
    assert jps.work_bytes / cells < 20
