"""The diagonal policies (safenav.planning.diagonal) in the masks, the planner and the step-through,
cross-checked against networkx shortest paths on small random maps."""

import itertools
import math

import networkx as nx
import numpy as np
import pytest

import safenav as sn
from safenav.errors import InvalidOptionError
from safenav.planning import _kernel
from safenav.planning.diagonal import DIAGONALS, diagonal_allowed, resolve_diagonal
from safenav.teaching.bidirectional import BidirectionalSearch
from safenav.teaching.stepwise import PaperSearch

# the rule written out independently of the library: (policy, side a free, side b free) -> legal
RULE = {("always", a, b): True for a in (0, 1) for b in (0, 1)}
RULE.update({("if_one_free", a, b): bool(a or b) for a in (0, 1) for b in (0, 1)})
RULE.update({("if_both_free", a, b): bool(a and b) for a in (0, 1) for b in (0, 1)})
RULE.update({("never", a, b): False for a in (0, 1) for b in (0, 1)})


def nx_graph(free, policy):
    """The grid as a networkx graph: straight edges 1, diagonal edges sqrt 2 where RULE allows."""
    rows, cols = free.shape
    g = nx.Graph()
    for r, c in zip(*np.nonzero(free), strict=True):
        g.add_node((int(r), int(c)))
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            q = (int(r) + dr, int(c) + dc)
            if not (0 <= q[0] < rows and 0 <= q[1] < cols and free[q]):
                continue
            if dr and dc:
                if not RULE[(policy, int(free[r + dr, c]), int(free[r, c + dc]))]:
                    continue
                g.add_edge((int(r), int(c)), q, weight=math.sqrt(2))
            else:
                g.add_edge((int(r), int(c)), q, weight=1.0)
    return g


def test_rule_table_matches_the_library():
    for (policy, a, b), legal in RULE.items():
        assert diagonal_allowed(policy, bool(a), bool(b)) is legal


def test_older_options_map_onto_diagonal():
    assert resolve_diagonal() == "if_both_free"
    assert resolve_diagonal(corner_cutting=True) == "always"
    assert resolve_diagonal(corner_cutting=False) == "if_both_free"
    assert resolve_diagonal(connectivity=4) == "never"
    assert resolve_diagonal("always", corner_cutting=True, connectivity=8) == "always"
    g = sn.Grid(np.zeros((3, 3), bool))
    assert sn.Planner(g, corner_cutting=True).diagonal == "always"
    assert sn.Planner(g, connectivity=4).diagonal == "never"
    p = sn.Planner(g, diagonal="never")
    assert (p.connectivity, p.corner_cutting) == (4, False)


@pytest.mark.parametrize("kwargs", [
    {"diagonal": "sometimes"},
    {"diagonal": "never", "connectivity": 8},
    {"diagonal": "always", "connectivity": 4},
    {"diagonal": "always", "corner_cutting": False},
    {"diagonal": "if_both_free", "corner_cutting": True},
    {"connectivity": 6},
])
def test_bad_or_contradicting_options_are_refused(kwargs):
    g = sn.Grid.from_codes([[-1, 0, -2]])
    with pytest.raises(InvalidOptionError):
        sn.astar(g, **kwargs)
    with pytest.raises(InvalidOptionError):
        sn.Planner(g, **kwargs)
    if "connectivity" not in kwargs:  # the step-through takes diagonal= and corner_cutting=
        with pytest.raises(InvalidOptionError):
            PaperSearch(g, **kwargs)


def test_jps_only_where_its_rules_hold():
    g = sn.Grid(np.zeros((4, 4), bool))
    big = sn.Grid(np.zeros((200, 200), bool))  # auto runs A* on small maps (SMALL_CELLS)
    for policy in DIAGONALS:
        expect = "jps" if policy in ("if_both_free", "always") else "astar"
        assert sn.Planner(g, diagonal=policy).method == "astar"
        assert sn.Planner(big, diagonal=policy).method == expect
        assert sn.shortest_path(big, (0, 0), (199, 199), diagonal=policy).method == expect
    with pytest.raises(InvalidOptionError, match="diagonal='if_one_free'"):
        sn.Planner(g, diagonal="if_one_free", method="jps")
    with pytest.raises(InvalidOptionError, match="escape"):
        sn.astar(g, (0, 0), (3, 3), diagonal="if_one_free", on_virtual="escape")


def test_known_small_cases():
    touching = sn.Grid.from_codes([[-1, 1], [1, -2]])     # two obstacles touching at a corner
    one_side = sn.Grid.from_codes([[-1, 1], [0, -2]])     # one obstacle beside the diagonal
    found = {p: sn.astar(touching, diagonal=p).found for p in DIAGONALS}
    assert found == {"always": True, "if_one_free": False, "if_both_free": False, "never": False}
    lengths = {p: sn.astar(one_side, diagonal=p).length for p in DIAGONALS}
    assert lengths["always"] == pytest.approx(math.sqrt(2))
    assert lengths["if_one_free"] == pytest.approx(math.sqrt(2))
    assert lengths["if_both_free"] == 2.0 and lengths["never"] == 2.0


@pytest.mark.parametrize("policy", DIAGONALS)
def test_compiled_masks_match_numpy_and_the_rule(policy):
    rng = np.random.default_rng(7)
    for _ in range(20):
        free = rng.random((7, 9)) > 0.35
        compiled = _kernel.move_masks(free, diagonal=policy)
        assert np.array_equal(compiled, _kernel.move_masks_numpy(free, diagonal=policy))
        # every diagonal bit agrees with the rule table
        m = compiled.reshape(9, 11)[1:-1, 1:-1]
        p = np.pad(free, 1)
        for (r, c), (bit, dr, dc) in itertools.product(
                np.ndindex(free.shape), ((4, -1, 1), (5, 1, 1), (6, 1, -1), (7, -1, -1))):
            legal = bool(free[r, c] and p[r + 1 + dr, c + 1 + dc]) and \
                RULE[(policy, int(p[r + 1 + dr, c + 1]), int(p[r + 1, c + 1 + dc]))]
            assert bool(m[r, c] >> bit & 1) is legal


@pytest.mark.parametrize("policy", DIAGONALS)
def test_every_method_agrees_with_networkx(policy):
    rng = np.random.default_rng(2024)
    checked = 0
    for _ in range(40):
        occ = rng.random((8, 8)) < 0.3
        free = ~occ
        cells = np.argwhere(free)
        if len(cells) < 2:
            continue
        s, t = (tuple(int(v) for v in cells[i]) for i in rng.choice(len(cells), 2, replace=False))
        grid = sn.Grid(occ)
        graph = nx_graph(free, policy)
        try:
            best = nx.dijkstra_path_length(graph, s, t)
        except nx.NetworkXNoPath:
            best = math.inf
        plans = [sn.astar(grid, s, t, diagonal=policy),
                 sn.shortest_path(grid, s, t, diagonal=policy),
                 sn.Planner(grid, diagonal=policy).plan(s, t)]
        slow = [PaperSearch(grid, s, t, diagonal=policy, algorithm=a).result()
                for a in ("astar", "dijkstra")]
        slow.append(BidirectionalSearch(grid, s, t, diagonal=policy).result())
        for plan in plans:
            assert plan.length == pytest.approx(best, abs=1e-9)
        for res in slow:
            assert res.length == pytest.approx(best, abs=1e-9)
            if res.found:  # every step of the path is an edge of the graph
                assert all(graph.has_edge(tuple(a), tuple(b))
                           for a, b in itertools.pairwise(res.path.tolist()))
        checked += math.isfinite(best)
    assert checked >= 20
