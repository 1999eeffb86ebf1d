#!/usr/bin/env python
"""Benchmark safenav's planners against pathfinding, networkx and pyastar2d.

Usage::

    python benchmarks/bench_planners.py [--quick] [--out benchmarks/RESULTS.md]
    python benchmarks/bench_planners.py --startup-only

``--quick`` runs a small subsample of everything (about a minute): use it
while changing code; the full run takes 10-15 minutes on two cores.
``--startup-only`` runs only part 4 and prints its table (about a minute).

Parts:

1. **Moving AI** -- every one of the 18,820 scenario rows in
   ``../shared/movingai`` (``$SAFENAV_SHARED_DIR/movingai``; skipped with a
   message when absent), and random 50x50 and 512x512 maps (25 % of the
   cells blocked, seeded, start and goal in the same component; 100 maps x
   50 queries at 50x50, the paper's size, so that its medians are steady,
   and 4 maps x 25 queries at 512x512).
   safenav runs in two modes on every query: a ``Planner`` built once per
   map and asked with ``plan`` ("reused planner"), and the plain calls
   ``sn.shortest_path(grid, start=..., goal=...)`` and ``sn.astar(grid,
   start=..., goal=...)`` once per query ("one call"), as a user calls
   pyastar2d, which also runs on every query; pathfinding (pure Python) and
   networkx run only on an evenly spread subsample of each map's rows, which
   the table says.  Compile time is excluded (every engine is warmed up on
   the map first).  Engines take turns on chunks of 50 queries, so a
   noisy machine slows all of them alike.  A path counts as optimal when it
   is valid under safenav's rules (8-connected, no blocked cell, no corner
   cut) and its length is the optimum to 1e-4 (the scenario's length, or an
   independent scipy Dijkstra on the random maps).
2. **Big maps** -- a 4096x4096 random-clutter map and a 4096x4096 building
   (rooms, walls with doors, corridors): a corner-to-corner query, planner
   build time, work-array bytes per cell and the peak memory of a fresh
   process that builds the planner and plans.
3. **Inflation** -- ``sn.inflate`` of the 4096x4096 clutter map.
4. **Start-up** -- fresh processes planning on the paper's map: ``import
   safenav``, then the first plan, with a warm numba cache and with an empty
   (cold) one, for each method.

Every number written to the results file comes from the run that wrote it.
"""

import argparse
import datetime as dt
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _maps
import _movingai

import safenav as sn

SQ2 = math.sqrt(2.0)
CHUNK = 50
JPS = "safenav JPS, reused planner"
A_EUC = "safenav A* (euclidean), reused planner"
A_OCT = "safenav A* (octile), reused planner"
ONE_SP = "safenav sn.shortest_path, one call"
ONE_A = "safenav sn.astar (euclidean), one call"
ONE_OCT = "safenav sn.astar (octile), one call"
EVERY = [JPS, ONE_SP, A_EUC, ONE_A, A_OCT, ONE_OCT, "pyastar2d"]
SAMPLED = ["pathfinding", "networkx"]
BASE = "pyastar2d"
#: (one-call engine, the reused planner it should match)
PAIRS = [(ONE_SP, JPS), (ONE_A, A_EUC), (ONE_OCT, A_OCT)]


# ------------------------------------------------------------------ helpers
def log(*args):
    print(*args, flush=True)


def length_under_our_rules(path, occ):
    """Length of a ``(n, 2)`` cell path if it is valid under safenav's rules, else None."""
    p = np.asarray(path, dtype=np.int64).reshape(-1, 2)
    if len(p) == 0:
        return None
    rows, cols = occ.shape
    if (p < 0).any() or (p[:, 0] >= rows).any() or (p[:, 1] >= cols).any():
        return None
    if occ[p[:, 0], p[:, 1]].any():
        return None
    d = np.diff(p, axis=0)
    if (len(d) and np.abs(d).max() > 1) or (len(d) and (np.abs(d).sum(axis=1) == 0).any()):
        return None
    diag = np.abs(d).sum(axis=1) == 2
    if diag.any():
        a = p[:-1][diag]
        dd = d[diag]
        if occ[a[:, 0] + dd[:, 0], a[:, 1]].any() or occ[a[:, 0], a[:, 1] + dd[:, 1]].any():
            return None  # a corner cut
    return float(np.where(diag, SQ2, 1.0).sum())


def spread(n, k):
    """``k`` indices spread evenly over ``range(n)`` (all of them if ``k >= n``)."""
    if k >= n:
        return list(range(n))
    return sorted(set(np.linspace(0, n - 1, k).round().astype(int).tolist()))


class Engines:
    """The engines of one map: name -> callable ``(start, goal) -> path or None``."""

    def __init__(self, grid, want):
        occ = grid.occupied
        self.build = {}
        self.fns = {}
        for name in want:
            t = time.perf_counter()
            self.fns[name] = self._make(name, grid, occ)
            self.build[name] = time.perf_counter() - t

    @staticmethod
    def _make(name, grid, occ):
        if name == JPS:
            planner = sn.Planner(grid)  # method="auto": JPS for these options
            assert planner.method == "jps"
            return planner.plan
        if name == A_EUC:
            return sn.Planner(grid, method="astar").plan
        if name == A_OCT:
            return sn.Planner(grid, method="astar", heuristic="octile").plan
        if name == ONE_SP:
            return lambda s, t: sn.shortest_path(grid, start=s, goal=t)
        if name == ONE_A:
            return lambda s, t: sn.astar(grid, start=s, goal=t)
        if name == ONE_OCT:
            return lambda s, t: sn.astar(grid, start=s, goal=t, heuristic="octile")
        if name == "pyastar2d":
            import pyastar2d

            w = np.where(occ, np.inf, 1.0).astype(np.float32)

            def run(s, t):
                p = pyastar2d.astar_path(w, s, t, allow_diagonal=True)
                return None if p is None else p
            return run
        if name == "pathfinding":
            from pathfinding.core.diagonal_movement import DiagonalMovement
            from pathfinding.core.grid import Grid as PGrid
            from pathfinding.finder.a_star import AStarFinder

            pg = PGrid(matrix=(~occ).astype(np.int8))
            finder = AStarFinder(diagonal_movement=DiagonalMovement.only_when_no_obstacle)

            def run(s, t):
                pg.cleanup()  # needed before every search; part of its per-query cost
                path, _ = finder.find_path(pg.node(s[1], s[0]), pg.node(t[1], t[0]), pg)
                return [(n.y, n.x) for n in path] if path else None
            return run
        if name == "networkx":
            import networkx as nx

            G = nx.Graph()
            rows, cols = occ.shape
            free = ~occ
            edges = []
            for dr, dc in [(0, 1), (1, 0), (1, 1), (1, -1)]:
                for r, c in np.argwhere(free):
                    rr, cc = r + dr, c + dc
                    if 0 <= rr < rows and 0 <= cc < cols and free[rr, cc]:
                        if dr and dc and not (free[r + dr, c] and free[r, c + dc]):
                            continue
                        edges.append(((int(r), int(c)), (int(rr), int(cc)), SQ2 if dr and dc else 1.0))
            G.add_weighted_edges_from(edges)

            def octile(a, b):
                dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
                return max(dr, dc) + (SQ2 - 1) * min(dr, dc)

            def run(s, t):
                if s == t:
                    return [s]
                try:
                    return nx.astar_path(G, s, t, heuristic=octile, weight="weight")
                except (nx.NetworkXNoPath, nx.NodeNotFound):
                    return None
            return run
        raise KeyError(name)


def run_map(kind, grid, queries, optima, plan_sets):
    """Time every engine on its queries of one map, in turns of CHUNK queries.

    ``plan_sets`` maps engine name -> list of query indices.  Returns
    ``{engine: [(index, seconds, optimal, expanded), ...]}`` (expanded is -1 for the
    other libraries) and the engines' build times.
    """
    occ = grid.occupied
    names = [n for n in EVERY + SAMPLED if plan_sets.get(n)]
    eng = Engines(grid, names)
    # warm up (compiles or loads the numba kernels; excluded from the timings)
    s0, t0 = queries[plan_sets[names[0]][0]]
    for n in names:
        eng.fns[n](s0, t0)
    out = {n: [] for n in names}
    members = {n: set(plan_sets[n]) for n in names}
    for ci, c0 in enumerate(range(0, len(queries), CHUNK)):
        chunk = range(c0, min(c0 + CHUNK, len(queries)))
        order = names[ci % len(names):] + names[:ci % len(names)]
        for n in order:
            fn = eng.fns[n]
            for i in chunk:
                if i not in members[n]:
                    continue
                s, t = queries[i]
                t1 = time.perf_counter()
                path = fn(s, t)
                dt_ = time.perf_counter() - t1
                expanded = -1
                if isinstance(path, sn.Plan):
                    expanded = path.expanded
                    path = path.path
                if math.isfinite(optima[i]):
                    length = None if path is None else length_under_our_rules(path, occ)
                    ok = length is not None and abs(length - optima[i]) <= 1e-4
                else:
                    ok = path is None or len(path) == 0
                out[n].append((i, dt_, ok, expanded))
    return out, eng.build


def dijkstra_optima(occ, queries):
    """Optimal lengths by scipy's Dijkstra on the grid graph (independent of safenav)."""
    from scipy.sparse.csgraph import dijkstra

    cols = occ.shape[1]
    csr = _maps.grid_csr(occ)
    sources = sorted({s for s, _ in queries})
    index = {s: i for i, s in enumerate(sources)}
    dist = dijkstra(csr, indices=[r * cols + c for r, c in sources])
    return [float(dist[index[s], t[0] * cols + t[1]]) for s, t in queries]


# ---------------------------------------------------------------- part 1
def part_queries(args):
    """All map types: {kind: {engine: [(i, s, ok), ...]}} plus notes."""
    results, notes, builds = {}, [], {}
    mdir = _movingai.movingai_dir()
    if mdir is None:
        msg = (f"Moving AI maps not found under {_movingai.shared_dir() / 'movingai'} "
               "(set SAFENAV_SHARED_DIR); that part is skipped.")
        log(msg)
        notes.append(msg)
    else:
        for cat, name, grid, scens in _movingai.load_suite(mdir):
            queries = [(s.start, s.goal) for s in scens]
            optima = [float(s.optimal_length) for s in scens]
            n = len(queries)
            if args.quick:
                every = spread(n, 20)
                sets = {e: every for e in EVERY}
                sets["pathfinding"] = spread(n, 2)
                sets["networkx"] = spread(n, 1) if cat == "dao" else []
            else:
                sets = {e: list(range(n)) for e in EVERY}
                sets["pathfinding"] = spread(n, 40)
                sets["networkx"] = spread(n, 20)
            t = time.perf_counter()
            res, build = run_map(cat, grid, queries, optima, sets)
            results[f"movingai {cat}"] = res
            builds[f"movingai {cat}"] = build
            log(f"  movingai {cat:7s} {name:22s} {n:6d} rows  {time.perf_counter() - t:6.1f} s")
    # random maps
    for label, size, nmaps, nq, seed0 in (("random 50x50", 50, 100, 50, 100),
                                          ("random 512x512", 512, 4, 25, 200)):
        if args.quick:
            nmaps, nq = (4, 10) if size == 50 else (1, 6)
        merged = {}
        t = time.perf_counter()
        for m in range(nmaps):
            occ = _maps.random_noise((size, size), 0.25, seed0 + m)
            queries = _maps.random_queries(occ, nq, seed0 + 1000 + m)
            optima = dijkstra_optima(occ, queries)
            idx = list(range(len(queries)))
            sets = {e: idx for e in EVERY}
            if size == 50:
                sets["pathfinding"] = idx[:5]
                sets["networkx"] = idx[:2]
            else:
                sets["pathfinding"] = idx[:2] if args.quick else idx[:5]
                sets["networkx"] = [] if args.quick else idx[:2]
            res, _ = run_map(label, sn.Grid(occ), queries, optima, sets)
            for e, rows in res.items():
                merged.setdefault(e, []).extend((m * 10000 + i, *rest) for i, *rest in rows)
        results[label] = merged
        log(f"  {label:24s} {nmaps} maps x {nq} queries  {time.perf_counter() - t:6.1f} s")
    return results, notes, builds


def table(results):
    """Markdown rows: engine x map type, with ratios to pyastar2d on the same queries."""
    lines = ["| map type | engine | queries | median ms/query | total s | total / pyastar2d's "
             "(same queries) | optimal / run |",
             "|---|---|---:|---:|---:|---:|---:|"]
    summary = {}
    for kind, res in results.items():
        base = {i: s for i, s, *_ in res.get(BASE, [])}
        for e in EVERY + SAMPLED:
            rows = res.get(e)
            if not rows:
                continue
            times = [s for _, s, *_ in rows]
            tot = sum(times)
            btot = sum(base[i] for i, *_ in rows if i in base)
            ok = sum(r[2] for r in rows)
            ratio = tot / btot if btot > 0 else float("nan")
            summary[(kind, e)] = (len(rows), statistics.median(times) * 1e3, tot, ratio, ok)
            lines.append(f"| {kind} | {e} | {len(rows)} | {statistics.median(times) * 1e3:.3f} | "
                         f"{tot:.3f} | {ratio:.2f} | {ok} / {len(rows)} |")
    return lines, summary


def by_map_type(results):
    """Per engine: total / pyastar2d's total on every map type, all Moving AI rows, optimal rows."""
    kinds = list(results)
    head = "| engine | " + " | ".join(kinds) + " | all Moving AI rows | optimal (Moving AI) |"
    lines = [head, "|---|" + "---:|" * (len(kinds) + 2)]
    values = {}
    for e in EVERY:
        cells, tot, ptot, n, ok = [], 0.0, 0.0, 0, 0
        per = {}
        for k in kinds:
            rows = results[k].get(e, [])
            py = {i: s for i, s, *_ in results[k].get(BASE, [])}
            et = sum(r[1] for r in rows)
            pt = sum(py[r[0]] for r in rows if r[0] in py)
            per[k] = et / pt if pt else float("nan")
            cells.append(f"{per[k]:.2f}")
            if k.startswith("movingai"):
                tot += et
                ptot += pt
                n += len(rows)
                ok += sum(r[2] for r in rows)
        allr = tot / ptot if ptot else float("nan")
        values[e] = {"per": per, "all": allr, "n": n, "ok": ok, "total": tot}
        lines.append(f"| {e} | " + " | ".join(cells) + f" | {allr:.3f} | {ok} / {n} |")
    return lines, values


def one_call_vs_planner(results):
    """Per map type: one-call total / reused-planner total on the same queries."""
    kinds = list(results)
    lines = ["| one call / reused planner | " + " | ".join(kinds) + " |",
             "|---|" + "---:|" * len(kinds)]
    worst = {}
    for one, reused in PAIRS:
        cells = []
        for k in kinds:
            a = {i: s for i, s, *_ in results[k].get(one, [])}
            b = {i: s for i, s, *_ in results[k].get(reused, [])}
            common = a.keys() & b.keys()
            r = sum(a[i] for i in common) / sum(b[i] for i in common) if common else float("nan")
            cells.append(f"{r:.2f}")
            worst[one] = max(worst.get(one, 0.0), r)
        lines.append(f"| {one} / {reused.split(',')[0]} | " + " | ".join(cells) + " |")
    return lines, worst


# ---------------------------------------------------------------- part 2
BIG_CHILD = textwrap.dedent("""
    import json, sys, time
    import numpy as np
    import safenav as sn
    def hwm():
        for line in open('/proc/self/status'):
            if line.startswith('VmHWM:'):
                return int(line.split()[1]) * 1024
    occ = np.load(sys.argv[1])
    s = tuple(json.loads(sys.argv[2])); t = tuple(json.loads(sys.argv[3]))
    kw = json.loads(sys.argv[4])
    grid = sn.Grid(occ)
    sn.Planner(sn.Grid(np.zeros((4, 4), bool)), **kw).plan((0, 0), (3, 3))  # load the kernels
    h0 = hwm()
    planner = sn.Planner(grid, **kw)
    plan = planner.plan(s, t)
    h1 = hwm()
    print(json.dumps({"peak": h1 - h0, "work": planner.work_bytes, "found": plan.found}))
""")


def part_big(args):
    size = 1024 if args.quick else 4096
    out = []
    maps = {"random clutter": _maps.random_clutter(size, 0.25, seed=1),
            "building": _maps.building(size, seed=2)}
    tmp = Path(tempfile.mkdtemp(prefix="safenav-bench-"))
    import pyastar2d

    for label, occ in maps.items():
        grid = sn.Grid(occ)
        s, t = _maps.corner_query(occ)
        cells = (size + 2) * (size + 2)
        rows = []
        for name, kw in (("safenav JPS", {}), ("safenav A* (euclidean)", {"method": "astar"}),
                         ("safenav A* (octile)", {"method": "astar", "heuristic": "octile"})):
            grid = sn.Grid(occ)  # a fresh grid: the build includes the per-map tables
            t1 = time.perf_counter()
            planner = sn.Planner(grid, **kw)
            build = time.perf_counter() - t1
            times = []
            for _ in range(3 if name == "safenav JPS" else 2):
                t1 = time.perf_counter()
                plan = planner.plan(s, t)
                times.append(time.perf_counter() - t1)
            np.save(tmp / "occ.npy", occ)
            import json

            child = subprocess.run([sys.executable, "-c", BIG_CHILD, str(tmp / "occ.npy"),
                                    json.dumps(list(s)), json.dumps(list(t)), json.dumps(kw)],
                                   capture_output=True, text=True, check=True)
            mem = json.loads(child.stdout.strip().splitlines()[-1])
            rows.append((name, build, statistics.median(times), plan.length, plan.expanded,
                         planner.work_bytes / cells, mem["peak"] / cells))
            del planner
        w = np.where(occ, np.inf, 1.0).astype(np.float32)
        times = []
        for _ in range(2):
            t1 = time.perf_counter()
            p = pyastar2d.astar_path(w, s, t, allow_diagonal=True)
            times.append(time.perf_counter() - t1)
        plen = length_under_our_rules(p, occ)
        rows.append(("pyastar2d", float("nan"), statistics.median(times),
                     float("nan") if plen is None else plen, -1, float("nan"), float("nan")))
        out.append((label, occ, s, t, rows))
        log(f"  big map {label}: done")
    return out, size


def part_inflate(args, occ):
    from scipy import ndimage

    grid = sn.Grid(occ)
    rows = []
    key = "radius_m"
    for label, kw in (("layers=3 (Chebyshev rings)", {"layers": 3}),
                      (f"{key}=3 (Euclidean disc, 3 cells)", {key: 3.0}),
                      (f"{key}=10 (Euclidean disc, 10 cells)", {key: 10.0})):
        times = []
        for _ in range(3):
            t1 = time.perf_counter()
            sn.inflate(grid, **kw)
            times.append(time.perf_counter() - t1)
        rows.append((f"sn.inflate({label})", statistics.median(times)))
    # what the previous implementation did, for comparison
    for label, fn in (("scipy maximum_filter 7x7 (previous layers=3 path)",
                       lambda: ndimage.maximum_filter(occ, size=7, mode="constant", cval=False)),
                      ("scipy distance_transform_edt (previous radius path)",
                       lambda: ndimage.distance_transform_edt(~occ))):
        times = []
        for _ in range(3):  # the same count as sn.inflate's, median too
            t1 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t1)
        rows.append((label, statistics.median(times)))
    return rows


# ---------------------------------------------------------------- part 4
STARTUP = textwrap.dedent("""
    import sys, time
    t0 = time.perf_counter()
    import safenav as sn
    t1 = time.perf_counter()
    numba_loaded = "numba" in sys.modules
    grid = sn.paper.paper_grid()
    t2 = time.perf_counter()
    if sys.argv[1] == "astar":
        p = sn.astar(grid)
    else:
        p = sn.shortest_path(grid)
    t3 = time.perf_counter()
    assert p.found
    print(t1 - t0, t2 - t1, t3 - t2, (t1 - t0) + (t3 - t2), int(numba_loaded), p.method)
""")

#: Fresh processes per start-up case (the median is reported); every cold run has its own
#: empty numba cache.
STARTUP_RUNS = 3


def part_startup(args):
    """Fresh processes on the paper's map: warm numba cache, then an empty one, per method.

    Returns ``(rows, numba_alone)``: per case the medians of ``STARTUP_RUNS`` fresh
    processes (times, numba imported, method, and the individual totals), and the time
    of ``import numba`` alone in a fresh process.
    """
    def run(method, env=None):
        out = subprocess.run([sys.executable, "-c", STARTUP, method], capture_output=True,
                             text=True, check=True, env=env).stdout.split()
        return (*(float(x) for x in out[:4]), int(out[4]), out[5])

    def row(label, res):
        return (label, *(statistics.median(r[i] for r in res) for i in range(4)), res[0][4],
                res[0][5], [r[3] for r in res])

    rows = []
    n = STARTUP_RUNS
    for method in ("auto", "astar"):
        run(method)  # make sure the cache is warm
        rows.append(row(f"warm cache, `sn.{'astar' if method == 'astar' else 'shortest_path'}(grid)`",
                        [run(method) for _ in range(n)]))
    for method in ("auto", "astar"):
        res = []
        for _ in range(n):
            with tempfile.TemporaryDirectory(prefix="numba-cold-") as d:
                res.append(run(method, dict(os.environ, NUMBA_CACHE_DIR=d)))
        rows.append(row(f"cold cache (empty NUMBA_CACHE_DIR), "
                        f"`sn.{'astar' if method == 'astar' else 'shortest_path'}(grid)`", res))
    numba_alone = statistics.median(float(subprocess.run(
        [sys.executable, "-c", "import time; t = time.perf_counter(); import numba; "
         "print(time.perf_counter() - t)"], capture_output=True, text=True, check=True).stdout)
        for _ in range(n))
    return rows, numba_alone


def startup_markdown(start, numba_alone):
    """The start-up section of the results (markdown lines)."""
    md = ["\n## Start-up (fresh processes, the paper's 50 x 50 map)\n",
          f"Median of {STARTUP_RUNS} fresh processes per case (every cold run with its own empty "
          "numba cache); the last column lists each run's total.\n",
          "| case | `import safenav` s | load the map s (not counted) | first plan s | "
          "`import safenav` + first plan s | numba imported by `import safenav` | method | runs s |",
          "|---|---:|---:|---:|---:|---|---|---|"]
    for label, imp, load, first, total, nb, meth, runs in start:
        md.append(f"| {label} | {imp:.3f} | {load:.3f} | {first:.3f} | {total:.3f} | "
                  f"{'yes' if nb else 'no'} | {meth} | {' '.join(f'{x:.2f}' for x in runs)} |")
    md.append("\nLoading the map (`sn.paper.paper_grid()`) is timed separately and not counted: "
              "`safenav.paper` imports `safenav.safety.robot`, which imports numba (and numba imports "
              "scipy), none of which the planning path needs.")
    warm = max(r[4] for r in start if r[0].startswith("warm"))
    cold = max(r[4] for r in start if r[0].startswith("cold"))
    md.append(f"\n* Warm numba cache: at most {warm:.3f} s from `import safenav` to the first "
              f"plan (goal <= 0.5 s: {_verdict(warm <= 0.5)}); `import numba` alone takes "
              f"{numba_alone:.3f} s in a fresh process, and `import safenav` does not import it.  "
              "Most of the first plan is numba setting up its compiler on the first call of any "
              "kernel (its implementation registries, and `scipy.linalg`, which numba imports to "
              "look for BLAS), even when every kernel comes from the cache.")
    md.append(f"* Empty cache (a fresh environment): at most {cold:.3f} s to the first plan "
              f"(goal <= 3 s: {_verdict(cold <= 3)}); the call compiles only the kernels it runs "
              "(JPS on a small map: the move masks, the open list and `jps_kernel`; its stop "
              "bitsets come from numpy) and writes them to the cache.")
    return md


# ------------------------------------------------------------------- report
def versions():
    import importlib.metadata as md

    out = {"python": platform.python_version()}
    for pkg in ("safenav", "numpy", "numba", "scipy", "networkx", "pathfinding", "pyastar2d"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _verdict(ok):
    return "met" if ok else "**not met**"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="small subsample (about a minute), for trying changes and for CI")
    ap.add_argument("--out", type=Path, default=None,
                    help="write the results (markdown) here, e.g. benchmarks/RESULTS.md")
    ap.add_argument("--startup-only", action="store_true",
                    help="run only the start-up part (fresh processes, warm and cold numba "
                         "cache; about a minute) and print its table")
    args = ap.parse_args(argv)
    if args.startup_only:
        if args.out:
            ap.error("--startup-only prints its table; it does not write --out")
        load0 = os.getloadavg()
        start, numba_alone = part_startup(args)
        load1 = os.getloadavg()
        log(f"load average {load0[0]:.2f} at the start, {load1[0]:.2f} at the end")
        log("\n".join(startup_markdown(start, numba_alone)))
        return
    started = dt.datetime.now().astimezone()
    load0 = os.getloadavg()
    t_all = time.perf_counter()
    log(f"safenav benchmark ({'quick' if args.quick else 'full'}), {os.cpu_count()} CPUs, "
        f"load {load0[0]:.2f}")
    log("part 1: queries")
    results, notes, _builds = part_queries(args)
    lines, summary = table(results)
    mlines, mvals = by_map_type(results)
    olines, oworst = one_call_vs_planner(results)
    log("\n".join(lines))
    log("\n".join(mlines))
    log("\n".join(olines))
    log("part 2: big maps")
    big, size = part_big(args)
    log("part 3: inflation")
    infl = part_inflate(args, big[0][1])
    log("part 4: start-up")
    start, numba_alone = part_startup(args)
    load1 = os.getloadavg()
    elapsed = time.perf_counter() - t_all

    md = []
    cmd = "python benchmarks/bench_planners.py" + (" --quick" if args.quick else "") + (
        f" --out {args.out.as_posix()}" if args.out else "")
    md.append("# safenav planner benchmark\n")
    md.append(f"Command: `{cmd}`  \nDate: {started:%Y-%m-%d %H:%M %Z}  \n"
              f"Machine: {os.cpu_count()} CPUs (nproc), {cpu_model()}, {platform.system()} "
              f"{platform.release()}; load average {load0[0]:.2f} at the start, {load1[0]:.2f} at "
              f"the end (a shared machine: compare ratios measured in the same run, not absolute "
              f"times across runs)  \nVersions: " + ", ".join(f"{k} {v}" for k, v in versions().items())
              + f"  \nRun time: {elapsed / 60:.1f} min" + (" (quick mode: a subsample)" if args.quick else "")
              + "\n")
    md.append("Run `python benchmarks/bench_planners.py --quick` for a one-minute version of the "
              "same tables while trying a change; `benchmarks/bench_openlist.py` measures what the "
              "shared open list costs against the same A* written inline.  The sections after the "
              "start-up table come from the other scripts, each run first with `--out "
              "benchmarks/RESULTS-<name>.md`: `RESULTS-gaps.md` (written by hand: the targets not "
              "met and why), `bench_prepare.py` (map preparation against a baseline commit), "
              "`bench_study.py` (the random-map study) and `bench_explorer.py` (the explorer's "
              "redraw).\n")
    md.append(textwrap.dedent("""
        ## How it was measured

        * Every engine is warmed up on each map before timing: numba compile time is **excluded**
          (start-up and compile costs are measured separately below).
        * safenav runs in two modes.  **Reused planner**: one `sn.Planner(grid, ...)` per map,
          `planner.plan(start, goal)` per query.  **One call**: `sn.shortest_path(grid, start=s,
          goal=t)` or `sn.astar(grid, start=s, goal=t)` per query, the way pyastar2d is called.
          The one-call functions prepare a map on their first call with a grid (move masks, JPS
          bitsets, work arrays) and keep that with the grid, so later calls on the same grid
          skip it; the first call per map is the warm-up.  `sn.shortest_path` runs jump point
          search (JPS) here; `sn.astar` always runs A*, the paper's planner (Euclidean heuristic
          by default; the octile rows pass `heuristic="octile"`).
        * Engines take turns on chunks of 50 queries; times are wall-clock per call
          (`time.perf_counter`), Python wrapper and result object included for every engine.
        * **pyastar2d solves an easier problem**: diagonal steps cost 1 (not sqrt 2) and it cuts
          corners.  Its paths are scored under safenav's rules, and "optimal" counts the rows where
          its path happens to be valid and optimal under them.
        * pathfinding (pure Python, `DiagonalMovement.only_when_no_obstacle`, `AStarFinder`, its
          `grid.cleanup()` counted per query) and networkx (`astar_path` on a grid graph with sqrt 2
          diagonals and no corner cutting, octile heuristic; graph built once per map, not timed)
          run only on an evenly spread subsample of each map's rows (the "queries" column).
        * Ratios are an engine's total time over pyastar2d's total time *on the same queries*
          (below 1: faster than pyastar2d).
        """))
    for n in notes:
        md.append(f"\n**Note:** {n}\n")
    md.append("\n## Summary: total time against pyastar2d, per map type\n")
    md += mlines
    md.append("")
    if mvals.get(ONE_SP, {}).get("n"):
        sp, ae, ao = mvals[ONE_SP], mvals[ONE_A], mvals[ONE_OCT]
        worst_sp = max(v for v in sp["per"].values())
        md.append(f"* `sn.shortest_path`, one call per query: {sp['all']:.3f} of pyastar2d's total "
                  f"time on the Moving AI rows (goal <= 0.35: {_verdict(sp['all'] <= 0.35)}), "
                  f"at most {worst_sp:.2f} on a map type (goal <= 0.8: "
                  f"{_verdict(worst_sp <= 0.8)}); optimal on {sp['ok']} of {sp['n']} rows.")
        md.append(f"* `sn.astar`, the paper's A*, one call per query: {ae['all']:.3f} of "
                  f"pyastar2d's total (goal <= 0.75: {_verdict(ae['all'] <= 0.75)}); with "
                  f"`heuristic=\"octile\"` {ao['all']:.3f} (goal <= 0.5: "
                  f"{_verdict(ao['all'] <= 0.5)}); optimal on {ae['ok']} / {ae['n']} and "
                  f"{ao['ok']} / {ao['n']} rows.")
    if ("random 50x50", ONE_SP) in summary:
        py50 = summary[("random 50x50", BASE)][1]
        a50 = summary[("random 50x50", ONE_A)][1]
        s50 = summary[("random 50x50", ONE_SP)][1]
        md.append(f"* 50 x 50 maps (the paper's size), median per query: `sn.shortest_path` "
                  f"{s50:.4f} ms, `sn.astar` {a50:.4f} ms, pyastar2d {py50:.4f} ms: "
                  f"{s50 / py50:.2f}x and {a50 / py50:.2f}x (goal <= 1.0: "
                  f"{_verdict(max(s50, a50) <= py50)}).")
    md.append("\n## One call against a reused planner (same queries)\n")
    md += olines
    md.append("")
    if oworst:
        w = max(oworst.values())
        md.append(f"* The slowest one-call mode costs at most {w:.2f}x its reused planner on any "
                  f"map type (goal <= 1.10: {_verdict(w <= 1.10)}).")
    md.append("\n## Every engine, every map type\n")
    md += lines
    md.append(f"\n## Big maps ({size} x {size}, corner to corner)\n")
    md.append("| map | engine | planner build s | query s (median) | length | expanded | "
              "work arrays B/cell | peak RSS of a fresh process B/cell |")
    md.append("|---|---|---:|---:|---:|---:|---:|---:|")
    for label, occ, s, t, rows in big:
        for name, build, q, length, exp, wb, peak in rows:
            md.append(f"| {label} ({100 * occ.mean():.0f} % blocked), {s} -> {t} | {name} | "
                      + ("-" if math.isnan(build) else f"{build:.3f}") + f" | {q:.3f} | "
                      + ("invalid under our rules" if math.isnan(length) else f"{length:.2f}")
                      + f" | {exp if exp >= 0 else '-'} | "
                      + ("-" if math.isnan(wb) else f"{wb:.2f}") + " | "
                      + ("-" if math.isnan(peak) else f"{peak:.2f}") + " |")
    md.append("\n\"planner build\" is `sn.Planner(grid)` on a grid seen for the first time (move "
              "masks, JPS bitsets, work arrays); \"work arrays\" is `Planner.work_bytes` (move "
              "mask 1, g 8, parent 4 (int32), state 4 bytes per cell, the open list as grown by the "
              "query, JPS's stop bitsets 0.5) per padded cell; the peak is the growth of VmHWM in a "
              "fresh process while it builds the planner and answers the query (temporaries "
              "included), per padded cell; it can be below the work arrays because pages a query "
              "never touches are never resident.  expanded counts cells for A*, jump points for "
              "JPS.\n")
    for label, _occ, _s, _t, rows in big:
        q = {r[0]: r[2] for r in rows}
        wb = max(r[5] for r in rows if not math.isnan(r[5]))
        worst_a = max(q["safenav A* (octile)"], q["safenav A* (euclidean)"])
        md.append(f"* {label}: JPS {q['safenav JPS']:.3f} s (goal <= 0.05 s: "
                  f"{_verdict(q['safenav JPS'] <= 0.05)}); A* {q['safenav A* (octile)']:.3f} s "
                  f"(octile) / {q['safenav A* (euclidean)']:.3f} s (Euclidean, the paper's) "
                  f"(goal under 1 s: {_verdict(worst_a < 1)}); work arrays at most {wb:.2f} "
                  f"B/cell (goal < 20: {_verdict(wb < 20)}).")
    md.append(f"\n## Inflation ({size} x {size} random-clutter map)\n")
    md.append("| operation | s (median of 3) |")
    md.append("|---|---:|")
    for label, s in infl:
        md.append(f"| {label} | {s:.3f} |")
    worst = max(v for k, v in infl if k.startswith("sn.inflate"))
    md.append(f"\n* slowest `sn.inflate` {worst:.3f} s (goal < 0.5 s: {_verdict(worst < 0.5)}).  "
              "Rings and discs are dilations of the obstacles on rows packed 64 cells to a uint64 "
              "word (a disc is one centred run of cells per row offset); discs wider than 64 cells "
              "fall back to the distance transform.")
    md += startup_markdown(start, numba_alone)
    text = "\n".join(md) + "\n"
    log(text)
    if args.out:
        text += _other_results(args.out.parent)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
        log(f"wrote {args.out}")


#: Results of the other benchmark scripts, each written by its own ``--out`` and included
#: at the end of RESULTS.md (run them before this script).
OTHER_RESULTS = (("RESULTS-gaps.md", "hand"),
                 ("RESULTS-prepare.md", "bench_prepare.py"), ("RESULTS-study.md", "bench_study.py"),
                 ("RESULTS-explorer.md", "bench_explorer.py"))


def _other_results(folder):
    """The markdown of the other benchmarks found in ``folder``, each under its own heading."""
    parts = []
    for name, script in OTHER_RESULTS:
        f = folder / name
        if f.is_file():
            how = (script if not script.endswith(".py")
                   else f"`python benchmarks/{script} --out benchmarks/{name}`")
            parts.append(f"\n<!-- included from {name}, written by {how} -->\n\n" + f.read_text())
        elif script.endswith(".py"):
            parts.append(f"\n## {script}\n\nNot run: `python benchmarks/{script} --out benchmarks/{name}` "
                         "writes its results here.\n")
    return "".join(parts)


if __name__ == "__main__":
    main()
