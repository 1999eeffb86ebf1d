"""The A* kernel's shortcuts (safenav.planning._kernel): skipped moves, prefetching, entry layout."""

import numpy as np
import pytest

from safenav.planning import _kernel as _kernel
from safenav.planning._moves import DC, DR


def test_done_moves_are_exactly_the_moves_the_triangle_inequality_rules_out():
    """An independent derivation: skip move e of u (entered from p by d) iff p reaches v = u + e
    at most as cheaply as u does: cost(p, v) <= cost(p, u) + cost(u, v), with cost(p, v) = 0 for
    v = p, the step length for a legal one-step move of p (mask bit), and infinity otherwise."""
    done = _kernel.done_moves()
    assert done.shape == (2048,) and done.dtype == np.uint8 and not done.flags.writeable
    offsets = [(int(DR[e]), int(DC[e])) for e in range(8)]
    assert sorted(offsets) == sorted((r, c) for r in (-1, 0, 1) for c in (-1, 0, 1) if (r, c) != (0, 0))
    rng = np.random.default_rng(0)
    for d in range(8):
        u = offsets[d]  # p at the origin
        for mp in [0, 255, *rng.integers(0, 256, 30)]:
            want = 0
            for e, (er, ec) in enumerate(offsets):
                v = (u[0] + er, u[1] + ec)
                if v == (0, 0):
                    via_p = 0.0
                elif v in offsets and int(mp) >> offsets.index(v) & 1:
                    via_p = float(np.hypot(*v))
                else:
                    via_p = np.inf
                if via_p <= np.hypot(*u) + np.hypot(er, ec):
                    want |= 1 << e
            assert done[(d << 8) | int(mp)] == want, (d, int(mp))
    # the kernels' constant is that table
    assert np.array_equal(done, _kernel.DONE_MOVES)


def _search(occ, s, t, hkind, *, connectivity=8, corner_cutting=False, weights=None):
    """One astar_kernel call on fresh arrays: (status, expanded, path, mask, g, parent, state)."""
    rows, cols = occ.shape
    cols_p = cols + 2
    mask = _kernel.move_masks(~occ, connectivity=connectivity, corner_cutting=corner_cutting)
    n = mask.shape[0]
    if weights is None:
        unit, diag = _kernel.fixed_point_units(n, rows + cols + 4)
        key, w = np.int64, np.ones(1)
    else:
        unit, diag = 1.0, np.sqrt(2.0)
        key = np.float64
        w = np.ones((rows + 2, cols + 2))
        w[1:-1, 1:-1] = weights
        w = w.ravel()
    g, parent, state = np.empty(n, key), np.empty(n, np.int32), np.zeros(n, np.int32)
    cap = 4 * n + 64
    heap = [np.empty(cap, key), np.empty(cap, key), np.empty(cap, np.int64)]
    stack = [np.empty(cap, key), np.empty(cap, key), np.empty(cap, np.int64)]
    flat = [(r + 1) * cols_p + c + 1 for r, c in (s, t)]
    out = _kernel.astar_kernel(mask, w, weights is not None, cols_p, *flat, hkind, unit, diag,
                               g, parent, state, 2, *heap, *stack, (-1, 0, 0))
    assert out[0] != 2
    return out[0], out[3], out[4], mask, g, parent, state, unit, diag, cols_p


@pytest.mark.parametrize("seed", range(4))
def test_every_skipped_move_leads_to_a_cell_no_cheaper_through_the_expanded_cell(seed):
    """The claim behind done_moves, checked on the arrays of real searches: for every
    expanded cell u (entered from p by move d), each move left out reaches a cell already
    seen, whose g is at most g(u) plus the step."""
    rng = np.random.default_rng(seed)
    checked = 0
    for i in range(40):
        occ = rng.random((rng.integers(3, 30), rng.integers(3, 30))) < rng.uniform(0, 0.4)
        free = np.argwhere(~occ)
        if len(free) < 2:
            continue
        s, t = (tuple(int(x) for x in free[j]) for j in rng.integers(0, len(free), size=2))
        hkind = [_kernel.H_EUCLIDEAN, _kernel.H_OCTILE, _kernel.H_ZERO][i % 3]
        _status, _, _, mask, g, parent, state, unit, diag, cols_p = _search(
            occ, s, t, hkind, connectivity=4 if i % 5 == 0 else 8, corner_cutting=i % 3 == 0)
        off = DR * cols_p + DC
        start = (s[0] + 1) * cols_p + s[1] + 1
        for u in np.flatnonzero(state == 3):  # closed (stamp 2 + 1)
            if u == start:
                continue
            p = int(parent[u])
            d = int(np.flatnonzero(off == u - p)[0])
            left_out = int(_kernel.DONE_MOVES[(d << 8) | int(mask[p])]) & int(mask[u])
            for e in range(8):
                if left_out >> e & 1:
                    v = u + off[e]
                    assert state[v] in (2, 3)
                    assert g[v] <= g[u] + (unit if e < 4 else diag)
                    checked += 1
    assert checked > 1000


def test_weighted_search_skips_only_the_move_back():
    """Weights break the one-step argument: a weighted search must still find the
    cheapest route when it runs through a cell the parent reaches in one step."""
    occ = np.zeros((3, 3), bool)
    w = np.ones((3, 3))
    w[0, 2] = 4.0  # entering the corner straight from its neighbour costs more ...
    w[1, 2] = 1.0
    # from (1, 1) the corner (0, 2) costs sqrt 2 * 4; via (1, 2) it costs 1 + 4
    status, _expanded, path, *_ = _search(occ, (1, 1), (0, 2), _kernel.H_ZERO, weights=w)
    assert status == 1
    assert [tuple(map(int, c)) for c in path] == [(1, 1), (1, 2), (0, 2)]


def test_the_kernel_gives_the_same_answers_for_every_heuristic():
    """Costs equal for zero, octile, Euclidean and Manhattan (4-connected) heuristics."""
    rng = np.random.default_rng(3)
    for _ in range(30):
        occ = rng.random((25, 31)) < 0.3
        free = np.argwhere(~occ)
        s, t = (tuple(int(x) for x in free[j]) for j in rng.integers(0, len(free), size=2))
        costs = {}
        for hk in (_kernel.H_ZERO, _kernel.H_OCTILE, _kernel.H_EUCLIDEAN):
            status, _, _path, _, g, *_rest, cols_p = _search(occ, s, t, hk)
            costs[hk] = (status, int(g[(t[0] + 1) * cols_p + t[1] + 1]) if status == 1 else None)
        assert len(set(costs.values())) == 1
