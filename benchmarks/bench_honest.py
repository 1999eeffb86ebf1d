#!/usr/bin/env python
"""Round three: time what the user waits for (issue 22), and write ``benchmarks/RESULTS.md``.

Usage::

    python benchmarks/bench_honest.py [--quick] [--out benchmarks/RESULTS.md] [--parts ...]

Parts (``--parts startup,options,maps,memory``, default all):

* **startup** -- fresh processes, timed from the moment the parent starts the
  child to the moment the child has its first plan (``import safenav``,
  ``sn.load_map`` and the plan all counted), for ``sn.astar`` and
  ``sn.shortest_path``, on the paper's 50x50 map and on a 512x512 Moving AI
  map (where the compiled kernels are needed), with an empty numba cache
  (``NUMBA_CACHE_DIR`` a fresh temporary folder: cold) and with a cache
  filled by an earlier run (warm); the CLI (``python -m safenav plan``, to
  the end of the process); and the floor, ``python -c "import numpy"``.
* **options** -- the first call of each option combination in a fresh
  process with a warm cache, alone and after a default ``sn.shortest_path``
  call (what switching ``corner_cutting``, ``heuristic`` or ``connectivity``
  costs).
* **maps** -- 40 queries per Moving AI map (evenly spread over its rows), one
  call per query on a freshly loaded grid per map and engine, so each map's
  preparation is counted (compile time is not: every kernel is loaded on
  another map first; parsing the map file is not, for any engine: every
  engine gets its grid from ``sn.load_map`` before the clock starts).  Peers are timed the same way, their per-map
  preparation counted on their first query: pyastar2d (a different problem:
  it cuts corners and prices diagonals as 1, so "optimal N of M" says on
  how many rows its path is optimal under safenav's rules), scikit-image's
  ``route_through_array(fully_connected=True, geometric=True)`` (the
  ``MCP_Geometric`` users call) against ``sn.shortest_path(...,
  corner_cutting=True)`` with equal costs asserted, and scipy's csgraph
  Dijkstra against the default rule with equal lengths asserted (these two
  on 10 of the 40 queries).  Three rounds; the median round is reported.
* **memory** -- fresh processes reading ``/proc/self/status``: the peak RSS
  of one 4096x4096 query beyond the grid, RSS held by five one-call option
  sets on a 2048x2048 grid, and RSS after dropping every grid.

Every number in the results file comes from the run that wrote it.
"""

import argparse
import datetime as dt
import json
import os
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import _movingai
from bench_planners import cpu_model, length_under_our_rules, spread, versions

import safenav as sn

PAPER = ROOT / "safenav" / "paper" / "data" / "paper_env.txt"
BIG = "random/random512-10-0.map"


def log(*args):
    print(*args, file=sys.stderr, flush=True)


# ------------------------------------------------------------------ start-up
def child_seconds(code, env):
    """Seconds from starting ``python -c code`` to the ``time.time()`` it prints last."""
    t0 = time.time()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         cwd=ROOT, check=False, timeout=600)
    if out.returncode:
        raise RuntimeError(out.stderr)
    return float(out.stdout.split()[-1]) - t0


def process_seconds(args, env):
    """Seconds from starting ``python args`` to its end."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, *args], capture_output=True, env=env, cwd=ROOT, check=True,
                   timeout=600)
    return time.perf_counter() - t0


def _env(cache):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), MPLBACKEND="Agg")
    env.pop("PYTHONPATH", None)
    return env


def part_startup(args):
    big = _movingai.movingai_dir() / BIG
    n_cold, n_warm = (1, 2) if args.quick else (3, 5)
    rows = []
    cases = [("sn.astar", PAPER), ("sn.shortest_path", PAPER),
             ("sn.astar", big), ("sn.shortest_path", big)]
    scen = sn.load_scenarios(str(big) + ".scen")
    row = scen[len(scen) // 2]  # a query of middling length
    for door, path in cases:
        ends = "" if path == PAPER else f", {tuple(row.start)}, {tuple(row.goal)}"
        code = (f"import safenav as sn\ng = sn.load_map({str(path)!r})\np = {door}(g{ends})\n"
                "import time\nprint(p.method, p.length, time.time())")
        cold = []
        for _ in range(n_cold):
            with tempfile.TemporaryDirectory() as tmp:
                cold.append(child_seconds(code, _env(tmp)))
        with tempfile.TemporaryDirectory() as tmp:
            child_seconds(code, _env(tmp))  # fills the cache
            warm = [child_seconds(code, _env(tmp)) for _ in range(n_warm)]
        label = "paper 50x50" if path == PAPER else "Moving AI random512-10-0 (512x512)"
        rows.append((f"`import safenav; sn.load_map(...); {door}(g)`", label, cold, warm))
        log("startup", door, label, [f"{x:.2f}" for x in cold], [f"{x:.2f}" for x in warm])
    cli = ["-m", "safenav", "plan", str(PAPER), "--no-figure"]
    cold = []
    for _ in range(n_cold):
        with tempfile.TemporaryDirectory() as tmp:
            cold.append(process_seconds(cli, _env(tmp)))
    with tempfile.TemporaryDirectory() as tmp:
        process_seconds(cli, _env(tmp))
        warm = [process_seconds(cli, _env(tmp)) for _ in range(n_warm)]
    rows.append(("`python -m safenav plan safenav/paper/data/paper_env.txt --no-figure` (to its end)",
                 "paper 50x50", cold, warm))
    with tempfile.TemporaryDirectory() as tmp:
        floor = [child_seconds("import numpy, time; print(time.time())", _env(tmp))
                 for _ in range(n_warm)]
        numba = [child_seconds("import numba, time; print(time.time())", _env(tmp))
                 for _ in range(n_warm)]
    rows.append(("floor: `python -c 'import numpy'`", "-", [], floor))
    rows.append(("`python -c 'import numba'` (what the twin saves)", "-", [], numba))
    return rows


# ------------------------------------------------------------------ options
OPTIONS = [
    ("sn.shortest_path(g)", "sn.shortest_path(g, s, t)"),
    ("sn.astar(g)", "sn.astar(g, s, t)"),
    ("sn.astar(g, heuristic='octile')", "sn.astar(g, s, t, heuristic='octile')"),
    ("sn.shortest_path(g, corner_cutting=True)", "sn.shortest_path(g, s, t, corner_cutting=True)"),
    ("sn.shortest_path(g, connectivity=4)", "sn.shortest_path(g, s, t, connectivity=4)"),
    ("sn.astar(g, heuristic='zero')", "sn.astar(g, s, t, heuristic='zero')"),
    ("sn.astar(g, weights=w)", "sn.astar(g, s, t, weights=w)"),
]


def _option_code(call, first):
    return "\n".join([
        "import time",
        "import numpy as np, safenav as sn",
        f"g = sn.load_map({str(_movingai.movingai_dir() / BIG)!r})",
        "free = np.argwhere(g.free)",
        "s, t = tuple(int(x) for x in free[0]), tuple(int(x) for x in free[-1])",
        "w = np.where(g.free, 1.5, 1.0)",
        "sn.shortest_path(g, s, t)" if first else "",
        "t0 = time.perf_counter()",
        call,
        "print(time.perf_counter() - t0)"])


def part_options(args):
    n = 1 if args.quick else 3
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        env = _env(tmp)
        for _, call in OPTIONS:  # fill the cache with every kernel
            child_seconds(_option_code(call, False), env)
        for label, call in OPTIONS:
            alone, after = [], []
            for _ in range(n):
                for first, out in ((False, alone), (True, after)):
                    res = subprocess.run([sys.executable, "-c", _option_code(call, first)],
                                         capture_output=True, text=True, env=env, cwd=ROOT,
                                         check=True, timeout=600)
                    out.append(float(res.stdout.split()[-1]))
            rows.append((label, alone, after))
            log("options", label, statistics.median(alone), statistics.median(after))
    return rows


# ------------------------------------------------------------------ maps
def _engines(occ_of, path):
    """Name -> ``make(path)`` returning ``run(s, t) -> (length or None, path or None)``."""
    import pyastar2d
    from scipy.sparse.csgraph import dijkstra
    from skimage.graph import route_through_array

    def safenav(call, **kw):
        grid = sn.load_map(path)  # a grid of its own, loaded like the peers' (not timed)

        def make():  # its preparation (move masks, bitsets, work arrays) is in the first query

            def run(s, t):
                p = call(grid, start=s, goal=t, **kw)
                return (p.length if p.found else None), p.path
            return run, None
        return make

    def pyastar():
        grid = sn.load_map(path)

        def make():
            w = np.where(grid.occupied | grid.virtual, np.inf, 1.0).astype(np.float32)

            def run(s, t):
                p = pyastar2d.astar_path(w, s, t, allow_diagonal=True)
                return None, p
            return run, grid
        return make

    def mcp():
        grid = sn.load_map(path)

        def make():
            cost = np.where(grid.occupied | grid.virtual, np.inf, 1.0)

            def run(s, t):
                p, c = route_through_array(cost, s, t, fully_connected=True, geometric=True)
                return c, p
            return run, grid
        return make

    def csgraph():
        grid = sn.load_map(path)

        def make():
            graph = _grid_graph(grid.occupied | grid.virtual)
            cols = grid.shape[1]

            def run(s, t):
                d = dijkstra(graph, indices=s[0] * cols + s[1])
                return d[t[0] * cols + t[1]], None
            return run, grid
        return make

    return {
        "sn.astar": safenav(sn.astar),
        "sn.astar octile": safenav(sn.astar, heuristic="octile"),
        "sn.shortest_path": safenav(sn.shortest_path),
        "pyastar2d": pyastar(),
        "sn.shortest_path corner_cutting": safenav(sn.shortest_path, corner_cutting=True),
        "skimage route_through_array": mcp(),
        "scipy csgraph dijkstra": csgraph(),
    }


def _grid_graph(occ):
    """The default rule (8-connected, sqrt 2 diagonals, no corner cutting) as a csgraph."""
    from scipy.sparse import coo_matrix

    rows, cols = occ.shape
    free = ~occ
    idx = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    for dr, dc in [(0, 1), (1, 0), (1, 1), (1, -1)]:
        a = free[max(0, -dr):rows - max(0, dr), max(0, -dc):cols - max(0, dc)]
        b = free[max(0, dr):rows - max(0, -dr) or None, max(0, dc):cols - max(0, -dc) or None]
        ok = a & b
        r0, c0 = max(0, -dr), max(0, -dc)
        if dr and dc:  # both orthogonal neighbours free
            ok &= free[r0 + dr:r0 + dr + ok.shape[0], c0:c0 + ok.shape[1]]
            ok &= free[r0:r0 + ok.shape[0], c0 + dc:c0 + dc + ok.shape[1]]
        rr, cc = np.nonzero(ok)
        rr, cc = rr + r0, cc + c0
        src.append(idx[rr, cc])
        dst.append(idx[rr + dr, cc + dc])
        w.append(np.full(len(rr), np.sqrt(2.0) if dr and dc else 1.0))
    src, dst, w = (np.concatenate(x) for x in (src, dst, w))
    n = rows * cols
    return coo_matrix((np.r_[w, w], (np.r_[src, dst], np.r_[dst, src])), shape=(n, n)).tocsr()


GROUPS = {  # engine -> the queries it runs: all 40, or the 10 the slow peers run
    "sn.astar": "all", "sn.astar octile": "all", "sn.shortest_path": "all", "pyastar2d": "all",
    "sn.shortest_path corner_cutting": "few", "skimage route_through_array": "few",
    "scipy csgraph dijkstra": "few",
}


def run_map(path, queries, few):
    """Per engine: per-query seconds (the first includes the map's preparation) and answers."""
    engines = _engines(None, path)
    times = {name: [] for name in engines}
    answers = {name: [] for name in engines}
    runs = {}
    for name, make in engines.items():  # preparation is timed as part of the first query
        t0 = time.perf_counter()
        runs[name] = make()
        prep = time.perf_counter() - t0
        times[name].append(prep)
    for i, (s, t) in enumerate(queries):
        order = list(engines)
        order = order[i % len(order):] + order[:i % len(order)]  # take turns
        for name in order:
            if GROUPS[name] == "few" and i not in few:
                continue
            run, _ = runs[name]
            t0 = time.perf_counter()
            out = run(s, t)
            times[name].append(time.perf_counter() - t0)
            answers[name].append((i, out))
    # the preparation counts with the first query
    for name in times:
        prep = times[name].pop(0)
        times[name][0] += prep
    return times, answers, {name: r[1] for name, r in runs.items()}


def _warm_kernels():
    rng = np.random.default_rng(0)
    g = sn.Grid(rng.random((200, 200)) < 0.2)
    free = [tuple(int(x) for x in c) for c in np.argwhere(g.free)[[0, -1]]]
    for kw in ({}, {"heuristic": "octile"}, {"corner_cutting": True}):
        sn.astar(g, *free, **kw)
        sn.shortest_path(g, *free, **kw)


def part_maps(args):
    d = _movingai.movingai_dir()
    suite = _movingai.load_suite(d)
    _warm_kernels()
    n_q, n_few, rounds = (8, 3, 1) if args.quick else (40, 10, 3)
    per_round = []
    for rnd in range(rounds):
        res = {}
        for cat, name, grid, scens in suite:
            picked = [scens[i] for i in spread(len(scens), n_q)]
            queries = [(sc.start, sc.goal) for sc in picked]
            few = set(spread(n_q, n_few))
            times, answers, _ = run_map(d / cat / name, queries, few)
            occ = grid.occupied | grid.virtual
            check = _check_answers(picked, answers, occ)
            res[cat] = {"times": times, "few": sorted(few), **check}
            log("maps round", rnd, cat, {k: f"{sum(v):.3f}" for k, v in times.items()})
        per_round.append(res)
    return per_round


def _check_answers(picked, answers, occ):
    """Optimal counts of every engine; equal costs of the peers asserted."""
    opt = {}
    for name in ("sn.astar", "sn.astar octile", "sn.shortest_path"):
        opt[name] = sum(abs(length - picked[i].optimal_length) <= 1e-4
                        for i, (length, _) in answers[name])
    ok = 0
    for i, (_, path) in answers["pyastar2d"]:
        length = None if path is None else length_under_our_rules(np.asarray(path), occ)
        ok += length is not None and abs(length - picked[i].optimal_length) <= 1e-4
    opt["pyastar2d"] = ok
    cc = dict(answers["sn.shortest_path corner_cutting"])
    for i, (cost, _) in answers["skimage route_through_array"]:
        assert abs(cost - cc[i][0]) <= 1e-6 * max(1.0, cost), (i, cost, cc[i][0])
    for i, (dist, _) in answers["scipy csgraph dijkstra"]:
        assert abs(dist - picked[i].optimal_length) <= 1e-4, (i, dist)
    return {"optimal": opt, "n": len(picked)}


# ------------------------------------------------------------------ memory
_RSS = textwrap.dedent("""\
    import gc, json, numpy as np, safenav as sn

    def status(key):
        for line in open('/proc/self/status'):
            if line.startswith(key):
                return int(line.split()[1]) * 1024

    def reset_peak():
        with open('/proc/self/clear_refs', 'w') as f:
            f.write('5')

    w = sn.Grid(np.zeros((200, 200), bool))  # load every kernel first: no compiler in the peak
    for call, kw in ((sn.shortest_path, {}), (sn.astar, {}), (sn.astar, {'heuristic': 'octile'}),
                     (sn.shortest_path, {'corner_cutting': True}),
                     (sn.shortest_path, {'connectivity': 4})):
        call(w, (0, 0), (199, 199), **kw)
    del w
    gc.collect()
    """)


def part_memory(args):
    big = 1024 if args.quick else 4096
    mid = 512 if args.quick else 2048
    code1 = _RSS + textwrap.dedent(f"""\
        rng = np.random.default_rng(1)
        g = sn.Grid(rng.random(({big}, {big})) < 0.2)
        occ = g.occupied.copy(); occ[0, 0] = occ[-1, -1] = False; g = sn.Grid(occ); del occ
        gc.collect()
        grid_bytes = g.occupied.nbytes + g.virtual.nbytes
        before = status('VmRSS'); reset_peak()
        p = sn.shortest_path(g, (0, 0), ({big - 1}, {big - 1}))
        peak = status('VmHWM')
        reset_peak()
        q = sn.astar(g, (0, 0), ({big - 1}, {big - 1}), heuristic='octile')
        peak_a = status('VmHWM')
        print(json.dumps([grid_bytes, before, peak, peak_a, p.method, p.found, q.found]))""")
    code2 = _RSS + textwrap.dedent(f"""\
        from safenav.planning._memo import MEMO
        base = status('VmRSS')
        rng = np.random.default_rng(2)
        occ = rng.random(({mid}, {mid})) < 0.2; occ[0, 0] = occ[-1, -1] = False
        g = sn.Grid(occ); del occ
        gc.collect()
        with_grid = status('VmRSS')
        e = ({mid - 1}, {mid - 1})
        for call, kw in ((sn.shortest_path, {{}}), (sn.astar, {{}}),
                         (sn.astar, {{'heuristic': 'octile'}}),
                         (sn.shortest_path, {{'corner_cutting': True}}),
                         (sn.shortest_path, {{'connectivity': 4}})):
            call(g, (0, 0), e, **kw)
        gc.collect()
        held = status('VmRSS'); memo = MEMO.nbytes
        del g
        gc.collect()
        dropped = status('VmRSS')
        print(json.dumps([base, with_grid, held, memo, dropped, MEMO.nbytes]))""")
    out = []
    for code in (code1, code2):
        res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             cwd=ROOT, env=_env(tempfile.gettempdir() + "/safenav-bench-cache"),
                             check=False, timeout=900)
        if res.returncode:
            raise RuntimeError(res.stderr)
        out.append(json.loads(res.stdout.split("\n")[-2]))
    log("memory", out)
    return {"big": big, "mid": mid, "query": out[0], "five": out[1]}


# ------------------------------------------------------------------ report
def _med(xs):
    return statistics.median(xs) if xs else float("nan")


def _verdict(ok):
    return "met" if ok else "**not met**"


def startup_md(rows):
    out = ["## Start-up: process start to the first plan, map load included", "",
           "| what | map | cold cache (median, runs) | warm cache (median, runs) |",
           "|---|---|---:|---:|"]
    for what, label, cold, warm in rows:
        c = f"{_med(cold):.2f} s ({', '.join(f'{x:.2f}' for x in cold)})" if cold else "-"
        w = f"{_med(warm):.2f} s ({', '.join(f'{x:.2f}' for x in warm)})"
        out.append(f"| {what} | {label} | {c} | {w} |")
    paper = [r for r in rows[:2]]
    bigs = [r for r in rows[2:4]]
    floor = _med(rows[-2][3])
    warm_ok = max(_med(r[3]) for r in paper)
    cold_ok = max(_med(r[2]) for r in paper)
    big_cold = max(_med(r[2]) for r in bigs)
    out += ["", f"* 50x50, both front doors: warm {warm_ok:.2f} s (goal <= 0.35 s: "
            f"{_verdict(warm_ok <= 0.35)}), cold {cold_ok:.2f} s (goal <= 0.6 s: "
            f"{_verdict(cold_ok <= 0.6)}); the floor `import numpy` took {floor:.2f} s in the "
            f"same run, so safenav's own share is {warm_ok - floor:.2f} s warm.",
            f"* 512x512 (compiled kernels needed), cold: {big_cold:.2f} s (goal <= 2.5 s: "
            f"{_verdict(big_cold <= 2.5)}).", ""]
    return out


def options_md(rows):
    out = ["## First call of each option combination (fresh process, warm cache, 512x512 map)",
           "", "Timed inside the process around the call only (the map is loaded before).  "
           "*Alone*: the first planning call of the process (numba imported and the kernels "
           "loaded inside it).  *After a default call*: the process called "
           "`sn.shortest_path(g, s, t)` first, so the row is what switching options costs.", "",
           "| call | alone (median) | after a default call (median) |", "|---|---:|---:|"]
    for label, alone, after in rows:
        out.append(f"| `{label}` | {_med(alone):.3f} s | {_med(after):.3f} s |")
    worst = max(_med(a) for _, _, a in rows)
    out += ["", f"* Worst switch: {worst:.3f} s (goal <= 0.3 s with a warm cache: "
            f"{_verdict(worst <= 0.3)}).", ""]
    return out


def _ratio_rows(per_round):
    """Per map type and in total: the median round's ratios."""
    cats = list(per_round[0])
    pairs = [("sn.astar", "pyastar2d", "all"), ("sn.astar octile", "pyastar2d", "all"),
             ("sn.shortest_path", "pyastar2d", "all"),
             ("skimage route_through_array", "sn.shortest_path corner_cutting", "few"),
             ("scipy csgraph dijkstra", "sn.shortest_path", "few")]
    table = {}
    for a, b, group in pairs:
        per_cat, totals = {}, []
        for res in per_round:
            ta = tb = 0.0
            for cat in cats:
                r = res[cat]
                few = r["few"]
                xa = r["times"][a]
                xb = r["times"][b]
                if group == "few" and len(xb) > len(xa):  # b ran all queries: the same few
                    xb = [xb[i] for i in few]
                per_cat.setdefault(cat, []).append(sum(xa) / sum(xb))
                ta += sum(xa)
                tb += sum(xb)
            totals.append(ta / tb)
        table[(a, b)] = ({c: _med(v) for c, v in per_cat.items()}, _med(totals))
    return cats, table


def maps_md(per_round):
    cats, table = _ratio_rows(per_round)
    res = per_round[0]
    out = ["## Moving AI: one call per query, each map's preparation counted", "",
           f"40 queries per map (evenly spread over its rows; skimage and csgraph 10 of them), "
           f"every map type weighted equally; {len(per_round)} rounds, median round.  Ratios "
           "are total times (below 1: the first engine is faster).", "",
           "| ratio | " + " | ".join(cats) + " | all maps |", "|---|" + "---:|" * (len(cats) + 1)]
    for (a, b), (per_cat, total) in table.items():
        out.append(f"| {a} / {b} | " + " | ".join(f"{per_cat[c]:.2f}" for c in cats)
                   + f" | {total:.3f} |")
    opt = ["| optimal | " + " | ".join(
        ", ".join(f"{k} {v}/{res[c]['n']}" for k, v in res[c]["optimal"].items()) for c in cats)
        + " | |"]
    out += opt
    a_tot = table[("sn.astar", "pyastar2d")][1]
    a_max = max(table[("sn.astar", "pyastar2d")][0].values())
    o_tot = table[("sn.astar octile", "pyastar2d")][1]
    mcp = table[("skimage route_through_array", "sn.shortest_path corner_cutting")][0]
    out += ["", "pyastar2d solves a different problem (corners cut, diagonals priced 1): the "
            "optimal row counts how often its path is optimal under safenav's rules.  "
            "skimage's costs equal `sn.shortest_path(corner_cutting=True)`'s on every query "
            "compared and csgraph's distances equal the scenario optima (asserted).", "",
            f"* `sn.astar` / pyastar2d: {a_tot:.3f} in total (goal <= 0.75: "
            f"{_verdict(a_tot <= 0.75)}), worst map type {a_max:.2f} (goal <= 1.0: "
            f"{_verdict(a_max <= 1.0)}); octile {o_tot:.3f} (goal <= 0.5: "
            f"{_verdict(o_tot <= 0.5)}).",
            f"* skimage / `sn.shortest_path(corner_cutting=True)`: at least "
            f"{min(mcp.values()):.1f}x on every map type (goal >= 10x: "
            f"{_verdict(min(mcp.values()) >= 10)}).", ""]
    return out


def memory_md(m):
    grid_bytes, before, peak, peak_a, method, *_ = m["query"]
    base, with_grid, held, memo, dropped, memo_after = m["five"]
    mb = 1 << 20
    beyond = (max(peak, peak_a) - before) / grid_bytes
    return ["## Memory", "",
            f"* One {m['big']}x{m['big']} query (20 % random clutter, corner to corner; kernels "
            f"loaded first): grid {grid_bytes / mb:.0f} MB (two bool layers); peak RSS beyond "
            f"the RSS with the grid: `sn.shortest_path` ({method}) {(peak - before) / mb:.0f} MB, "
            f"`sn.astar(heuristic='octile')` {(peak_a - before) / mb:.0f} MB: {beyond:.2f}x the "
            f"grid's bytes (goal <= 3x: {_verdict(beyond <= 3)}).",
            f"* A {m['mid']}x{m['mid']} grid, five one-call option sets (JPS, A*, A* octile, "
            f"corner cutting, 4-connected): RSS {(with_grid - base) / mb:.0f} MB for the grid, "
            f"{(held - with_grid) / mb:.0f} MB more held after the calls (memo "
            f"{memo / mb:.0f} MB: searches over its 64 MB bound are not kept; masks and "
            f"bitsets stay with the grid); after dropping the grid RSS is "
            f"{(dropped - base) / mb:+.0f} MB from before it, memo {memo_after} bytes.", ""]


def _versions():
    import importlib.metadata as md

    v = versions()
    v["scikit-image"] = md.version("scikit-image")
    return ", ".join(f"{k} {x}" for k, x in v.items())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=Path)
    ap.add_argument("--parts", default="startup,options,maps,memory")
    args = ap.parse_args(argv)
    parts = args.parts.split(",")
    t0 = time.time()
    load0 = os.getloadavg()[0]
    md = []
    if "startup" in parts:
        md += startup_md(part_startup(args))
    if "options" in parts:
        md += options_md(part_options(args))
    if "maps" in parts:
        md += maps_md(part_maps(args))
    if "memory" in parts:
        md += memory_md(part_memory(args))
    head = ["# safenav benchmarks, round three: what the user waits for", "",
            f"Command: `python benchmarks/bench_honest.py{' --quick' if args.quick else ''}"
            f"{' --parts ' + args.parts if args.parts != ap.get_default('parts') else ''}`  ",
            f"Date: {dt.datetime.now(dt.UTC):%Y-%m-%d %H:%M} UTC  ",
            f"Machine: {os.cpu_count()} CPUs, {cpu_model()}; load average {load0:.2f} at the "
            f"start, {os.getloadavg()[0]:.2f} at the end (shared by other jobs: compare ratios "
            "measured in the same run)  ",
            f"Versions: {_versions()}  ",
            f"Run time: {(time.time() - t0) / 60:.1f} min", ""]
    text = "\n".join(head + md)
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
