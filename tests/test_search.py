import inspect

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

import safenav as sn
from conftest import assert_valid_path, grid_from_text

SQ2 = np.sqrt(2.0)


# ---------------------------------------------------------------- tiny grids
def test_straight_line():
    g = grid_from_text("S...G")
    p = sn.astar(g)
    assert p.found and p.reason == "found"
    assert p.path.tolist() == [[0, 0], [0, 1], [0, 2], [0, 3], [0, 4]]
    assert p.length == 4.0 and p.cost == 40.0 and p.length_m == 4.0


def test_diagonal_costs_sqrt2_and_paper_units():
    g = grid_from_text("""
        S..
        ...
        ..G""")
    p = sn.astar(g)
    assert p.path.tolist() == [[0, 0], [1, 1], [2, 2]]
    assert p.length == pytest.approx(2 * SQ2)
    assert p.cost == pytest.approx(20 * SQ2)  # the paper's 10 x Euclidean per step


def test_detour_around_wall_exact_path():
    g = grid_from_text("""
        S.#..
        ..#..
        ....G""")
    p = sn.astar(g)
    # (1, 1) -> (2, 2) would cut the wall's corner at (1, 2)
    assert p.path.tolist() == [[0, 0], [1, 1], [2, 1], [2, 2], [2, 3], [2, 4]]
    assert p.length == pytest.approx(SQ2 + 4)
    literal = sn.astar(g, corner_cutting=True)
    assert literal.path.tolist() == [[0, 0], [1, 1], [2, 2], [2, 3], [2, 4]]


def test_corner_cutting_difference():
    # two obstacles touching at a corner: the diagonal between them
    g = grid_from_text("""
        S#
        #G""")
    safe = sn.astar(g)
    assert not safe.found and safe.reason == "no_path" and safe.path.shape == (0, 2)
    literal = sn.astar(g, corner_cutting=True)
    assert literal.found and literal.path.tolist() == [[0, 0], [1, 1]]
    # one blocked orthogonal neighbour is enough to forbid the diagonal
    g2 = grid_from_text("""
        S#.
        ..G""")
    assert sn.astar(g2).path.tolist() == [[0, 0], [1, 0], [1, 1], [1, 2]]
    assert sn.astar(g2, corner_cutting=True).path.tolist() == [[0, 0], [1, 1], [1, 2]]
    g3 = grid_from_text("""
        S#.
        .#G
        ...""")
    assert sn.astar(g3).path.tolist() == [[0, 0], [1, 0], [2, 0], [2, 1], [2, 2], [1, 2]]
    assert sn.astar(g3, corner_cutting=True).path.tolist() == [[0, 0], [1, 0], [2, 1], [1, 2]]


def test_four_connectivity():
    g = grid_from_text("""
        S..
        ...
        ..G""")
    p = sn.astar(g, connectivity=4)
    assert p.length == 4.0 and len(p.path) == 5
    steps = np.abs(np.diff(p.path, axis=0)).sum(axis=1)
    assert (steps == 1).all()
    assert sn.astar(g, connectivity=4, heuristic="manhattan").length == 4.0


def test_no_path_is_explicit():
    g = grid_from_text("""
        S.#..
        ..#.G""")
    p = sn.astar(g)
    assert not p.found and not p
    assert p.path.shape == (0, 2) and p.path.dtype.kind == "i"
    assert np.isinf(p.length) and np.isinf(p.cost)
    assert p.reason == "no_path" and "no path" in p.message
    assert sn.astar(g).expanded == 4


def test_start_equals_goal():
    g = grid_from_text("...")
    p = sn.astar(g, start=(0, 1), goal=(0, 1))
    assert p.found and p.reason == "start_is_goal"
    assert p.path.tolist() == [[0, 1]] and p.length == 0.0


def test_virtual_cells_block_the_search():
    g = grid_from_text("""
        S.v.G
        ..v..
        .....""")
    p = sn.astar(g)
    assert not g.virtual[p.path[:, 0], p.path[:, 1]].any()
    assert p.path.tolist() == [[0, 0], [1, 1], [2, 1], [2, 2], [2, 3], [1, 4], [0, 4]]
    assert p.length == pytest.approx(4 + 2 * SQ2)


def test_weights_change_the_route_not_the_length_units():
    g = grid_from_text("""
        S...G
        .....""")
    w = np.ones(g.shape)
    w[0, 1:4] = 5.0
    p = sn.astar(g, weights=w)
    assert p.path.tolist() == [[0, 0], [1, 1], [1, 2], [1, 3], [0, 4]]
    assert p.length == pytest.approx(2 + 2 * SQ2)
    assert p.cost == pytest.approx(10 * (2 + 2 * SQ2))
    # weights multiply the step that enters a cell
    w2 = np.ones(g.shape)
    w2[0, 4] = 3.0
    p2 = sn.astar(g, weights=w2)
    assert p2.cost == pytest.approx(10 * (3 + 3))


@pytest.mark.parametrize(("weights", "fragment"), [
    (np.full((2, 5), 0.5), ">= 1"),
    (np.full((2, 5), np.nan), "finite"),
    (np.ones((3, 3)), "shape"),
])
def test_bad_weights(weights, fragment):
    g = grid_from_text("""
        S...G
        .....""")
    with pytest.raises(sn.InvalidOptionError, match=fragment):
        sn.astar(g, weights=weights)


def test_tie_breaking_is_deterministic_and_prefers_larger_g():
    g = sn.Grid(np.zeros((9, 9), bool))
    paths = {tuple(map(tuple, sn.astar(g, start=(0, 0), goal=(4, 8)).path)) for _ in range(5)}
    assert len(paths) == 1
    # with larger-G-first ties A* runs straight to the goal: only path cells are expanded
    p = sn.astar(g, start=(0, 0), goal=(0, 8))
    assert p.expanded == 9


# ---------------------------------------------------------------- bad queries
@pytest.mark.parametrize(("start", "goal", "fragment"), [
    ((0, 9), (0, 0), "outside the grid"),
    ((-1, 0), (0, 0), "outside the grid"),
    ((0, 2), (0, 0), "real obstacle"),
    ((0, 0), (0, 2), "real obstacle"),
    ((0, 0.5), (0, 0), "integer"),
    ("a", (0, 0), "(row, col)"),
])
def test_invalid_queries(start, goal, fragment):
    g = grid_from_text("..#..")
    with pytest.raises(sn.InvalidQueryError) as err:
        sn.astar(g, start=start, goal=goal)
    assert fragment in str(err.value)


def test_missing_start_or_goal():
    g = grid_from_text("...")
    with pytest.raises(sn.InvalidQueryError, match="no start"):
        sn.astar(g, goal=(0, 1))


@pytest.mark.parametrize(("kwargs", "fragment"), [
    (dict(connectivity=6), "connectivity"),
    (dict(heuristic="chebyshev"), "heuristic"),
    (dict(heuristic="manhattan"), "overestimates"),
    (dict(on_virtual="ignore"), "on_virtual"),
    (dict(method="dstar"), "method"),
])
def test_invalid_options(kwargs, fragment):
    with pytest.raises(sn.InvalidOptionError, match=fragment):
        sn.shortest_path(grid_from_text("S.G"), **kwargs)


def test_astar_always_runs_astar_and_refuses_another_method():
    g = grid_from_text("S...G")
    assert sn.astar(g).method == "astar"
    assert sn.shortest_path(g).method == "astar"  # a small grid: auto runs A*
    assert sn.shortest_path(sn.Grid(np.zeros((130, 130), bool)), (0, 0), (9, 9)).method == "jps"
    with pytest.raises(sn.InvalidOptionError, match="shortest_path"):
        sn.astar(g, method="jps")
    with pytest.raises(sn.InvalidOptionError, match="shortest_path"):
        sn.astar(g, method="auto")
    with pytest.warns(FutureWarning, match=r"method= option of safenav\.astar .*0\.4\.0"):
        assert sn.astar(g, method="astar").method == "astar"
    assert "method" not in inspect.signature(sn.astar).parameters


def test_planner_with_method_astar_is_the_prepared_astar():
    g = sn.random_map((30, 30), density=0.2, seed=3)
    for s, t in sn.random_queries(g, 5, min_distance_cells=10, seed=3):
        a, p = sn.astar(g, s, t), sn.Planner(g, method="astar").plan(s, t)
        assert (a.path.tolist(), a.expanded, a.method) == (p.path.tolist(), p.expanded, p.method)


def test_not_a_grid_is_a_type_error():
    with pytest.raises(TypeError, match=r"safenav\.Grid"):
        sn.astar([[0, 0]])


def test_start_on_virtual_cell_raises_naming_cell_and_ring():
    g = sn.inflate(grid_from_text("""
        #......
        .......
        ......."""), layers=2)
    with pytest.raises(sn.InvalidQueryError) as err:
        sn.astar(g, start=(1, 1), goal=(2, 6))
    msg = str(err.value)
    assert "start (1, 1)" in msg and "virtual" in msg and "ring 1" in msg and "escape" in msg


def test_escape_leaves_the_virtual_zone_only_at_the_ends():
    g = sn.inflate(grid_from_text("""
        .........
        .#.......
        .........
        .........
        ........."""), layers=1)
    p = sn.astar(g, start=(1, 2), goal=(4, 8), on_virtual="escape")
    assert p.found and p.escaped == 1
    assert g.virtual[tuple(p.path[0])] and not g.virtual[p.path[1:, 0], p.path[1:, 1]].any()
    assert "escape" in p.message
    # goal on a virtual cell: the path enters the zone only at the end
    q = sn.astar(g, start=(4, 8), goal=(0, 0), on_virtual="escape")
    assert q.found
    inside = g.virtual[q.path[:, 0], q.path[:, 1]]
    first = int(np.argmax(inside))
    assert inside[first:].all() and not inside[:first].any()


def test_escape_does_not_reopen_a_closed_passage():
    # the only corridor is virtual in its middle: escaping at the ends must not cross it
    g = sn.inflate(grid_from_text("""
        ...#...
        .......
        ...#..."""), layers=1)
    assert not sn.astar(g, start=(1, 0), goal=(1, 6), on_virtual="escape").found


def test_planner_reuses_work_arrays_across_queries():
    rng = np.random.default_rng(0)
    occ = rng.random((40, 40)) < 0.25
    occ[0, 0] = occ[-1, -1] = occ[0, -1] = False
    g = sn.Grid(occ)
    planner = sn.Planner(g, method="astar")
    pairs = [((0, 0), (39, 39)), ((0, 39), (39, 39)), ((0, 0), (0, 39))] * 3
    batch = planner.plan_many(pairs)
    for (s, t), p in zip(pairs, batch, strict=False):
        q = sn.astar(g, start=s, goal=t)
        assert q.found == p.found and q.length == p.length
        assert np.array_equal(q.path, p.path)


# ---------------------------------------------------------------- oracle
def oracle_lengths(occ, source, *, connectivity=8, corner_cutting=False, weights=None):
    """Independent Dijkstra (scipy.sparse.csgraph) on a graph built here cell by cell."""
    rows, cols = occ.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    moves = [(-1, 0), (1, 0), (0, -1), (0, 1)]
    if connectivity == 8:
        moves += [(-1, -1), (-1, 1), (1, -1), (1, 1)]
    src, dst, cost = [], [], []
    for r in range(rows):
        for c in range(cols):
            if occ[r, c]:
                continue
            for dr, dc in moves:
                rr, cc = r + dr, c + dc
                if not (0 <= rr < rows and 0 <= cc < cols) or occ[rr, cc]:
                    continue
                if dr and dc and not corner_cutting and (occ[r + dr, c] or occ[r, c + dc]):
                    continue
                step = SQ2 if dr and dc else 1.0
                src.append(idx[r, c])
                dst.append(idx[rr, cc])
                cost.append(step * (1.0 if weights is None else weights[rr, cc]))
    m = coo_matrix((cost, (src, dst)), shape=(rows * cols,) * 2).tocsr()
    return dijkstra(m, indices=idx[source]).reshape(rows, cols)


@pytest.mark.parametrize("seed", range(5))
def test_optimal_against_independent_dijkstra(seed):
    """600 random grids (120 per seed): every option, lengths equal to 1e-9."""
    rng = np.random.default_rng(seed)
    checked = 0
    for i in range(120):
        rows, cols = rng.integers(1, 25, size=2)
        occ = rng.random((rows, cols)) < rng.uniform(0.0, 0.45)
        free = np.argwhere(~occ)
        if len(free) < 1:
            continue
        s, t = (tuple(int(x) for x in free[j]) for j in rng.integers(0, len(free), size=2))
        connectivity = 4 if i % 5 == 0 else 8
        corner_cutting = bool(i % 3 == 0)
        weights = rng.uniform(1, 4, size=occ.shape) if i % 4 == 0 else None
        heuristic = ["euclidean", "octile", "zero"][i % 3]
        method = "astar" if weights is not None or i % 2 else "auto"
        g = sn.Grid(occ)
        plan = sn.shortest_path(g, s, t, connectivity=connectivity, corner_cutting=corner_cutting,
                                weights=weights, heuristic=heuristic,
                                method=method if (connectivity == 8 and not corner_cutting) else "astar")
        want = oracle_lengths(occ, s, connectivity=connectivity, corner_cutting=corner_cutting,
                              weights=weights)[t]
        if np.isinf(want):
            assert not plan.found and plan.path.shape == (0, 2)
            continue
        assert plan.found
        assert plan.cost == pytest.approx(10 * want, abs=1e-9)
        if weights is None:
            assert plan.length == pytest.approx(want, abs=1e-9)
        assert_valid_path(g, plan, connectivity=connectivity, corner_cutting=corner_cutting, weights=weights)
        checked += 1
    assert checked > 60


def test_networkx_agrees_on_a_sample():
    nx = pytest.importorskip("networkx")
    rng = np.random.default_rng(11)
    for _ in range(40):
        occ = rng.random((15, 15)) < 0.3
        free = [tuple(map(int, x)) for x in np.argwhere(~occ)]
        s, t = free[0], free[-1]
        G = nx.Graph()
        for r, c in free:
            for dr, dc in [(0, 1), (1, 0), (1, 1), (1, -1)]:
                rr, cc = r + dr, c + dc
                if 0 <= rr < 15 and 0 <= cc < 15 and not occ[rr, cc]:
                    if dr and dc and (occ[r + dr, c] or occ[r, c + dc]):
                        continue
                    G.add_edge((r, c), (rr, cc), weight=SQ2 if dr and dc else 1.0)
        G.add_nodes_from(free)
        try:
            want = nx.shortest_path_length(G, s, t, weight="weight")
        except nx.NetworkXNoPath:
            want = np.inf
        assert sn.astar(sn.Grid(occ), s, t).length == pytest.approx(want, abs=1e-9)


# ------------------------------------------------- the one-call memo on a grid
def _random_pairs(grid, n, seed):
    rng = np.random.default_rng(seed)
    free = np.argwhere(grid.free)
    return [tuple(tuple(int(x) for x in free[i]) for i in rng.integers(len(free), size=2))
            for _ in range(n)]


def test_one_call_reuses_the_preparation_and_matches_a_planner():
    from safenav.planning import _prepared as _prepared

    rng = np.random.default_rng(21)
    g = sn.Grid(rng.random((40, 50)) < 0.25)
    pairs = _random_pairs(g, 30, 1)
    for kw, planner in (({}, sn.Planner(g, method="astar")),
                        ({"heuristic": "octile"}, sn.Planner(g, method="astar", heuristic="octile"))):
        for s, t in pairs:
            a = sn.astar(g, start=s, goal=t, **kw)
            b = planner.plan(s, t)
            assert (a.found, a.length, a.expanded, a.message) == (b.found, b.length, b.expanded,
                                                                  b.message)
            assert np.array_equal(a.path, b.path)
    for s, t in pairs:
        a, b = sn.shortest_path(g, start=s, goal=t), sn.Planner(g).plan(s, t)
        assert a.method == b.method == "astar" and np.array_equal(a.path, b.path)
    from safenav.planning._memo import MEMO

    tables = _prepared.tables_of(g)
    kept = {k: v[0] for k, v in MEMO.items.items() if k[0] == tables.key}
    assert len(kept) == 3  # one per set of options: euclidean A*, octile A*, auto
    sn.astar(g, start=pairs[0][0], goal=pairs[0][1])
    assert {k: v[0] for k, v in MEMO.items.items() if k[0] == tables.key} == kept  # not new ones
    # the masks are shared by every search of the map with the same moves
    assert len(tables.masks) == 1


def test_one_call_memory_goes_with_the_grid():
    import gc
    import weakref

    from safenav.planning import _prepared as _prepared

    g = sn.Grid(np.zeros((30, 30), bool))
    sn.astar(g, start=(0, 0), goal=(29, 29))
    sn.shortest_path(g, start=(0, 0), goal=(29, 29))
    tables = weakref.ref(_prepared.tables_of(g))
    gc.collect()  # grids left in cycles by earlier tests go now, not below
    before = len(_prepared.MAPS)
    del g
    gc.collect()
    assert tables() is None
    assert len(_prepared.MAPS) == before - 1


def test_one_call_from_many_threads_gives_the_serial_answers():
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(5)
    g = sn.Grid(rng.random((60, 60)) < 0.3)
    pairs = _random_pairs(g, 200, 2)
    want = [sn.Planner(g, method="astar").plan(s, t) for s, t in pairs]
    with ThreadPoolExecutor(4) as pool:
        got = list(pool.map(lambda st: sn.astar(g, start=st[0], goal=st[1]), pairs))
    assert [(p.found, p.length, p.expanded) for p in got] == \
        [(p.found, p.length, p.expanded) for p in want]
    assert all(np.array_equal(a.path, b.path) for a, b in zip(got, want, strict=False))


def test_one_call_validates_options_every_time():
    g = sn.Grid(np.zeros((5, 5), bool))
    sn.astar(g, start=(0, 0), goal=(4, 4))
    for _ in range(2):
        with pytest.raises(sn.InvalidOptionError, match="heuristic"):
            sn.astar(g, start=(0, 0), goal=(4, 4), heuristic="bogus")
        with pytest.raises(sn.InvalidOptionError, match="connectivity"):
            sn.astar(g, start=(0, 0), goal=(4, 4), connectivity=6)
        with pytest.raises(sn.InvalidQueryError, match="outside"):
            sn.astar(g, start=(0, 0), goal=(5, 4))
        with pytest.raises(TypeError):
            sn.astar(np.zeros((5, 5)), start=(0, 0), goal=(4, 4))
    # numpy integers and lists are accepted and reported as Python ints
    p = sn.astar(g, start=np.array([0, 0]), goal=[np.int64(4), 4])
    assert p.found and p.start == (0, 0) and p.goal == (4, 4) and type(p.start[0]) is int


def test_plan_fields_are_frozen_like_a_dataclass():
    p = sn.astar(sn.Grid(np.zeros((3, 3), bool)), start=(0, 0), goal=(2, 2))
    with pytest.raises(AttributeError):
        p.found = False
    assert p == sn.Plan(**{f: getattr(p, f) for f in p.__dataclass_fields__})
    assert not p.path.flags.writeable


def test_the_memo_is_bounded_in_bytes_and_cleared_by_clear_caches(monkeypatch):
    """One-call searches live in one LRU store bounded in bytes over all grids: the oldest
    go first, one larger than the bound is not kept, the answers stay the same, and
    sn.clear_caches() empties it (and the per-grid tables)."""
    from safenav.planning import _memo as _memo
    from safenav.planning import _prepared as _prepared

    lru = _memo.ByteLRU(1 << 30)
    monkeypatch.setattr(_memo, "MEMO", lru)
    monkeypatch.setattr(_prepared, "MEMO", lru)
    from safenav.planning import search as search

    monkeypatch.setattr(search, "MEMO", lru)
    rng = np.random.default_rng(8)
    grids = []
    for _ in range(5):
        occ = rng.random((298, 298)) < 0.2
        occ[0, 0] = occ[-1, -1] = False
        grids.append(sn.Grid(occ))
    empty = sn.Grid(np.zeros((298, 298), bool))
    sn.astar(empty, (0, 0), (297, 297))
    lru.max_bytes = int(3.5 * lru.nbytes)  # room for three searches of such a grid
    lru.clear()
    first = [sn.astar(g, (0, 0), (297, 297)) for g in grids]
    assert len(lru) == 3 and lru.nbytes <= lru.max_bytes  # the two oldest went
    kept = {k[0] for k in lru.items}
    assert kept == {_prepared.tables_of(g).key for g in grids[2:]}
    again = [sn.astar(g, (0, 0), (297, 297)) for g in grids]
    for a, b in zip(first, again, strict=True):
        assert a.expanded == b.expanded and np.array_equal(a.path, b.path)
    big = sn.Grid(np.zeros((700, 700), bool))  # 16 bytes x 490,000 cells: over the bound
    assert 16 * 702 * 702 > lru.max_bytes
    sn.astar(big, (0, 0), (699, 699))
    assert _prepared.tables_of(big).key not in {k[0] for k in lru.items}
    sn.clear_caches()
    assert len(lru) == 0 and lru.nbytes == 0 and len(_prepared.MAPS) == 0
    assert sn.astar(grids[4], (0, 0), (297, 297)).expanded == first[4].expanded


def test_dropping_every_grid_empties_the_memo():
    import gc

    from safenav.planning import _memo as _memo
    from safenav.planning import _prepared as _prepared

    sn.clear_caches()
    g = sn.Grid(np.zeros((200, 200), bool))
    for kw in ({}, {"heuristic": "octile"}, {"corner_cutting": True}):
        sn.astar(g, (0, 0), (199, 150), **kw)
    sn.shortest_path(g, (0, 0), (199, 150))
    assert len(_memo.MEMO) == 4 and _memo.MEMO.nbytes > 4 * 200 * 200 * 16 * 0.9
    del g
    gc.collect()
    assert len(_memo.MEMO) == 0 and _memo.MEMO.nbytes == 0 and len(_prepared.MAPS) == 0


def test_found_message_is_written_on_first_read_and_survives_pickle():
    import pickle

    g = sn.Grid.from_codes([[-1, 0, 0], [1, 1, 0], [-2, 0, 0]])
    p = sn.astar(g)
    assert "message" not in p.__dict__
    assert p.message == "path of 7 cells, length 6 cells (6 m), 7 cells expanded"
    q = pickle.loads(pickle.dumps(sn.astar(g)))
    assert q.message == p.message and q.length == p.length
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        p.nope  # noqa: B018


def test_weighted_cost_is_written_on_first_read_and_pickles_without_the_weights():
    import pickle

    rng = np.random.default_rng(3)
    g = sn.Grid(rng.random((20, 20)) < 0.2)
    w = 1.0 + rng.random((20, 20)) * 3
    free = np.argwhere(g.free)
    s, t = tuple(int(x) for x in free[0]), tuple(int(x) for x in free[-1])
    p = sn.astar(g, start=s, goal=t, weights=w)
    assert p.found and "cost" not in p.__dict__
    d = np.abs(np.diff(p.path, axis=0))
    steps = np.where(d[:, 0] & d[:, 1], np.sqrt(2.0), 1.0)
    want = 10.0 * float(np.sum(steps * w[p.path[1:, 0], p.path[1:, 1]]))
    q = pickle.loads(pickle.dumps(p))  # pickling works out the cost first
    assert "_weights" not in q.__dict__ and q.cost == want
    assert p.cost == want and p.cost >= 10.0 * p.length
    one = sn.astar(g, start=s, goal=s, weights=w)
    assert one.cost == 0.0 and one.reason == "start_is_goal"


def test_planner_options_are_read_only():
    g = sn.Grid(np.zeros((4, 4), bool))
    planner = sn.Planner(g, heuristic="octile", method="astar")
    assert (planner.method, planner.heuristic, planner.connectivity) == ("astar", "octile", 8)
    with pytest.raises(AttributeError):
        planner.heuristic = "zero"  # would not change the prepared search
    assert planner.plan((0, 0), (3, 3)).expanded == sn.astar(g, start=(0, 0), goal=(3, 3),
                                                              heuristic="octile").expanded


def test_a_finaliser_that_drops_a_map_while_the_memo_frees_does_not_deadlock():
    """Freeing a memo value can drop the last reference to a grid whose finaliser calls drop_map."""
    import threading

    from safenav.planning._memo import ByteLRU

    lru = ByteLRU(100)

    class CallsBack:
        def __del__(self):
            lru.drop_map("other")

    def work():
        lru.put(("other", 1), "x", 10)
        lru.put(("map", 1), CallsBack(), 10)
        lru.drop_map("map")                      # frees CallsBack -> drop_map("other")
        lru.put(("map", 2), CallsBack(), 10)
        lru.put(("big", 1), "y", 95)             # evicts it -> drop_map again
        lru.put(("map", 3), CallsBack(), 10)
        lru.clear()

    t = threading.Thread(target=work, daemon=True)
    t.start()
    t.join(timeout=10)
    assert not t.is_alive(), "ByteLRU deadlocked in a finaliser's drop_map"
    assert len(lru) == 0 and lru.nbytes == 0
