"""The shared open list (safenav.planning._openlist) against Python's heapq, and the kernels that use it."""

import heapq

import numpy as np
import pytest

import safenav as sn
from safenav.planning import _openlist as _openlist


def _run(ops, dtype):
    """Apply ``ops`` (("push", f, g, node) or ("pop",)) to the open list; the popped entries."""
    n = 4 * len(ops) + 16
    hf, hg, hn = np.empty(n, dtype), np.empty(n, dtype), np.empty(n, np.int64)
    sf, sg, sn_ = np.empty(n, dtype), np.empty(n, dtype), np.empty(n, np.int64)
    big = np.iinfo(np.int64).max if dtype == np.int64 else np.inf
    size = _openlist.open_init(hf, 0, dtype(big))
    ssize = 0
    out = []
    for op in ops:
        if op[0] == "push":
            size, ssize = _openlist.open_push(hf, hg, hn, sf, sg, sn_, size, ssize,
                                              dtype(op[1]), dtype(op[2]), op[3])
        elif size + ssize:
            node, g, size, ssize = _openlist.open_pop(hf, hg, hn, sf, sg, sn_, size, ssize)
            out.append((float(hf_key(node, ops)), float(g), int(node)))
    return out


def hf_key(node, ops):
    return next(op[1] for op in ops if op[0] == "push" and op[3] == node)


def _reference(ops):
    heap, out = [], []
    for op in ops:
        if op[0] == "push":
            heapq.heappush(heap, (op[1], -op[2], op[3]))
        elif heap:
            f, mg, node = heapq.heappop(heap)
            out.append((float(f), float(-mg), node))
    return out


def _ops(rng, n, keys):
    ops = []
    for node in range(n):
        if rng.random() < 0.6 or not ops:
            ops.append(("push", int(rng.integers(keys)), int(rng.integers(keys)), node))
        else:
            ops.append(("pop",))
    return ops + [("pop",)] * n


@pytest.mark.parametrize("dtype", [np.int64, np.float64])
@pytest.mark.parametrize("keys", [3, 50, 10**6])
def test_pop_order_matches_heapq(dtype, keys):
    """Smallest f, then largest g, whatever mix of pushes and pops; many ties with 3 keys."""
    rng = np.random.default_rng(keys)
    for _trial in range(20):
        ops = _ops(rng, 400, keys)
        got, want = _run(ops, dtype), _reference(ops)
        assert [(f, g) for f, g, _ in got] == [(f, g) for f, g, _ in want]
        assert sorted(n for *_, n in got) == sorted(n for *_, n in want)


def test_equal_entries_on_the_tie_stack_come_off_last_in_first_out():
    # each push is at least as good as everything open: all go onto the tie stack
    ops = [("push", 5, 0, 9), ("push", 2, 0, 1), ("push", 2, 0, 2), ("push", 2, 0, 3),
           ("pop",), ("pop",), ("pop",), ("pop",)]
    assert [n for *_, n in _run(ops, np.int64)] == [3, 2, 1, 9]


def test_fixed_and_float_kernels_agree():
    """The one A* kernel, compiled for int64 keys (unweighted) and float64 (weights of 1)."""
    rng = np.random.default_rng(11)
    for _ in range(30):
        occ = rng.random((30, 40)) < 0.3
        g = sn.Grid(occ)
        free = np.argwhere(~occ)
        s, t = (tuple(int(x) for x in free[i]) for i in rng.integers(len(free), size=2))
        a = sn.astar(g, s, t)
        b = sn.astar(g, s, t, weights=np.ones(occ.shape))
        assert a.found == b.found
        if a.found:
            assert a.length == pytest.approx(b.length, abs=1e-9)
