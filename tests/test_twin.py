"""The pure-Python twin of the A* kernel (safenav.planning._twin) against the kernel.

Same path, same expansion count, same length, for every option, on thousands of
random grids (many with ties: empty or nearly empty grids, symmetric grids) and on
every grid of the notebooks and labs; and the front doors run without numba.
"""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import safenav as sn
from safenav.planning import _kernel as _kernel
from safenav.planning import _prepared as _prepared
from safenav.planning._twin import astar_twin

ROOT = Path(__file__).resolve().parents[1]
HEURISTICS = (_kernel.H_ZERO, _kernel.H_EUCLIDEAN, _kernel.H_OCTILE, _kernel.H_MANHATTAN)


def _both(occ, s, t, hkind, connectivity, corner_cutting, weights):
    """(kernel, twin) results ``(found, expanded, path)`` of one query on fresh arrays."""
    rows, cols = occ.shape
    cols_p = cols + 2
    mask = _kernel.move_masks(~occ, connectivity=connectivity, corner_cutting=corner_cutting)
    n = mask.shape[0]
    if weights is None:
        unit, diag = _kernel.fixed_point_units(n, rows + cols + 4)
        key, w, wl = np.int64, np.ones(1), None
    else:
        unit, diag, key = 1.0, float(np.sqrt(2.0)), np.float64
        w = np.ones((rows + 2, cols + 2))
        w[1:-1, 1:-1] = weights
        w = w.ravel()
        wl = w.tolist()
    g, parent, state = np.empty(n, key), np.empty(n, np.int32), np.zeros(n, np.int32)
    cap = 4 * n + 64
    heap = [np.empty(cap, key), np.empty(cap, key), np.empty(cap, np.int64)]
    stack = [np.empty(cap, key), np.empty(cap, key), np.empty(cap, np.int64)]
    fs, ft = ((r + 1) * cols_p + c + 1 for r, c in (s, t))
    status, _, _, expanded, path, _ = _kernel.astar_kernel(
        mask, w, weights is not None, cols_p, fs, ft, hkind, unit, diag, g, parent, state, 2,
        *heap, *stack, (-1, 0, 0))
    assert status != 2
    found, t_expanded, t_path, _ = astar_twin(mask.tolist(), wl, cols_p, fs, ft, hkind, unit, diag)
    kernel = (status == 1, int(expanded), path.tolist() if status == 1 else None)
    twin = (found, t_expanded, t_path.tolist() if found else None)
    return kernel, twin


def _random_case(rng, i):
    kind = i % 5
    rows, cols = int(rng.integers(2, 18)), int(rng.integers(2, 18))
    if kind == 0:  # empty: every shortest path ties
        occ = np.zeros((rows, cols), bool)
    elif kind == 1:  # symmetric: mirrored obstacles, ties between mirror paths
        half = rng.random((rows, (cols + 1) // 2)) < 0.2
        occ = np.concatenate([half, half[:, ::-1]], axis=1)[:, :cols]
    elif kind == 2:  # sparse
        occ = rng.random((rows, cols)) < 0.08
    else:
        occ = rng.random((rows, cols)) < rng.uniform(0.1, 0.45)
    connectivity = 4 if i % 7 == 0 else 8
    hkind = HEURISTICS[int(rng.integers(0, 4 if connectivity == 4 else 3))]
    weights = None
    if i % 6 == 5:
        weights = 1.0 + rng.integers(0, 3, (rows, cols)) * 0.5  # few values: ties stay
    return occ, connectivity, bool(i % 3 == 1), hkind, weights


@pytest.mark.parametrize("block", range(10))
def test_twin_equals_the_kernel_on_random_grids(block):
    """5,000 random grids in all: same found, expansions and path as the compiled kernel."""
    rng = np.random.default_rng(1000 + block)
    compared = 0
    for i in range(500):
        occ, connectivity, cc, hkind, weights = _random_case(rng, i)
        free = np.argwhere(~occ)
        if len(free) == 0:
            continue
        s, t = (tuple(int(x) for x in free[j]) for j in rng.integers(0, len(free), 2))
        kernel, twin = _both(occ, s, t, hkind, connectivity, cc, weights)
        assert twin == kernel, (block, i, s, t, connectivity, cc, hkind)
        compared += 1
    assert compared >= 480


def _notebook_grids():
    """The paper map and every grid the notebooks and labs plan on (inflated as they are)."""
    from safenav.paper import environment

    base = environment.paper_grid()
    grids = [("paper", base)]
    grids += [(f"paper k={k}", sn.inflate(base, layers=k)) for k in (1, 2, 3)]
    grids += [(f"paper r={r}", sn.inflate(base, radius_m=r)) for r in (0.5, 1.0, 1.5)]
    grids.append(("lab 04 tiny", sn.Grid.from_codes([[-1, 1, 0], [0, 0, 0], [1, 0, -2]])))
    rng = np.random.default_rng(3)
    for i in range(40):  # 03_safe_astar's 12 x 12 random maps
        grids.append((f"12x12 #{i}", sn.random_map(rng=rng, shape=(12, 12), density=0.06)))
    return grids


@pytest.mark.parametrize("option", [
    {}, {"heuristic": "octile"}, {"heuristic": "zero"}, {"corner_cutting": True},
    {"connectivity": 4, "heuristic": "manhattan"}])
def test_twin_equals_the_kernel_on_the_notebook_grids(monkeypatch, option):
    """Through sn.astar: the twin's Plan equals the compiled one, field by field."""
    for name, grid in _notebook_grids():
        free = np.argwhere(~(grid.occupied | grid.virtual))
        if len(free) < 2:
            continue
        pairs = [(grid.start, grid.goal)] if grid.start is not None and grid.goal is not None else []
        rng = np.random.default_rng(len(name))
        pairs += [tuple(tuple(int(x) for x in free[j]) for j in rng.integers(0, len(free), 2))
                  for _ in range(5)]
        for s, t in pairs:
            if grid.virtual[s] or grid.virtual[t]:
                continue
            monkeypatch.setattr(_prepared, "kernels_loaded", lambda: True)
            compiled = sn.Planner(grid, method="astar", **option).plan(s, t)
            monkeypatch.setattr(_prepared, "kernels_loaded", lambda: False)
            twin = sn.Planner(grid, method="astar", **option).plan(s, t)
            assert (twin.found, twin.expanded, twin.length, twin.path.tolist()) == (
                compiled.found, compiled.expanded, compiled.length, compiled.path.tolist()), name


def _fresh(code):
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=ROOT, check=False, timeout=120)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_first_plan_on_a_small_grid_imports_no_compiler():
    res = _fresh(
        "import json, sys, safenav as sn\n"
        "g = sn.load_map('safenav/paper/data/paper_env.txt')\n"
        "loaded = sorted(m for m in ('numba', 'scipy', 'llvmlite') if m in sys.modules)\n"
        "a, b = sn.astar(g), sn.shortest_path(g)\n"
        "after = sorted(m for m in ('numba', 'scipy', 'llvmlite') if m in sys.modules)\n"
        "print(json.dumps([loaded, after, a.expanded, a.length, b.method, b.length]))")
    loaded, after, expanded, length, method, length_b = res
    assert loaded == [] and after == []
    ref = sn.astar(sn.load_map(ROOT / "safenav" / "paper" / "data" / "paper_env.txt"))
    assert (expanded, length, method, length_b) == (ref.expanded, ref.length, "astar", ref.length)


def test_load_map_of_every_format_imports_neither_numba_nor_scipy(tmp_path):
    grid = sn.load_map(ROOT / "safenav" / "paper" / "data" / "paper_env.txt")
    names = ["g.txt", "g.png", "g.npy", "g.map"]
    written = []
    for name in names:
        try:
            sn.save_map(grid, tmp_path / name)
        except Exception:  # a format this version cannot write
            continue
        written.append(str(tmp_path / name))
    assert len(written) >= 2
    res = _fresh(
        "import json, sys, safenav as sn\n"
        f"for p in {written!r}: sn.load_map(p)\n"
        "print(json.dumps(sorted(m for m in ('numba', 'scipy') if m in sys.modules)))")
    assert res == []


def test_front_doors_run_without_numba():
    """numba blocked from import: A* and auto still plan (JPS says what it needs)."""
    res = _fresh(
        "import json, sys\n"
        "sys.modules['numba'] = None\n"
        "import numpy as np, safenav as sn\n"
        "rng = np.random.default_rng(5)\n"
        "g = sn.Grid(rng.random((150, 160)) < 0.2)\n"
        "free = np.argwhere(~g.occupied)\n"
        "s, t = tuple(int(x) for x in free[0]), tuple(int(x) for x in free[-1])\n"
        "a = sn.astar(g, s, t); b = sn.shortest_path(g, s, t)\n"
        "w = sn.astar(g, s, t, weights=np.ones(g.shape) * 2)\n"
        "v = sn.inflate(sn.Grid.from_codes([[0] * 6, [0, 1, 0, 0, 0, 0], [0] * 6]), layers=1)\n"
        "e = sn.astar(v, (0, 1), (2, 5), on_virtual='escape')\n"
        "try:\n"
        "    sn.shortest_path(g, s, t, method='jps'); err = ''\n"
        "except ImportError as ex:\n"
        "    err = str(ex)\n"
        "print(json.dumps([a.found, a.expanded, a.length, b.method, w.length, err, e.escaped,\n"
        "                  a.path.tolist()]))")
    found, expanded, length, method, w_length, err, escaped, path = res
    rng = np.random.default_rng(5)
    g = sn.Grid(rng.random((150, 160)) < 0.2)
    free = np.argwhere(~g.occupied)
    s, t = tuple(int(x) for x in free[0]), tuple(int(x) for x in free[-1])
    ref = sn.astar(g, s, t)
    assert (found, expanded, length, path) == (ref.found, ref.expanded, ref.length,
                                               ref.path.tolist())
    assert found and method == "astar"
    assert w_length == pytest.approx(ref.length, rel=1e-12)  # uniform weights: an equally long path
    assert "numba" in err
    v = sn.inflate(sn.Grid.from_codes([[0] * 6, [0, 1, 0, 0, 0, 0], [0] * 6]), layers=1)
    assert escaped == sn.astar(v, (0, 1), (2, 5), on_virtual="escape").escaped >= 1
