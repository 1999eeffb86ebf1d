#!/usr/bin/env python
"""Where the time of the paper's A* and of a cold first plan goes (issue 22's gaps).

Usage::

    python benchmarks/profile_kernels.py [--parts astar,compile] [--out FILE]

Parts:

* **astar** -- per Moving AI map type, 10 queries (evenly spread over the 40 of
  ``bench_honest.py``), with the Euclidean heuristic (the paper's) and the octile one:
  cells expanded, nanoseconds per expansion of the compiled kernel (a reused
  ``sn.Planner``, kernels loaded), and heap pushes and pops per expansion.  The heap
  operations are counted on the pure-Python twin of the kernel
  (``safenav.planning._twin``, which expands the same cells in the same order through the
  same open list), by wrapping its ``_push`` and ``_pop``: pops beyond one per expansion
  are stale entries (lazy deletion), each a full sift-down.
* **compile** -- a fresh process with an empty numba cache (``NUMBA_CACHE_DIR`` a new
  temporary folder) loads ``random512-10-0`` and plans one query with ``sn.astar`` or
  ``sn.shortest_path``: the seconds of ``import numba``, of the first planning call, and
  of every function numba compiles inside it (numba's ``numba:compile`` events; nested
  compilations are inside their caller's time); and numba's floor: the first call of a
  three-line ``@njit(cache=True)`` function in a fresh process, with an empty and with a
  filled cache (what any first compiled call pays besides its own compilation).

Prints markdown; ``--out`` writes it to a file too.  Needs the Moving AI data
(``../shared/movingai``, see ``benchmarks/_movingai.py``).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import _movingai  # noqa: E402
from bench_planners import spread  # noqa: E402

import safenav as sn  # noqa: E402

MAPS = ["dao/arena2", "maze/maze512-1-0", "random/random512-10-0", "room/8room_000",
        "street/Berlin_0_512"]


def _queries(path):
    scen = sn.load_scenarios(str(path) + ".scen")
    picked = [scen[i] for i in spread(len(scen), 40)]
    return [(p.start, p.goal) for p in picked][::4]


def part_astar(d):
    from safenav.planning import _twin

    counts = {"push": 0, "pop": 0}
    push, pop = _twin._push, _twin._pop

    def counted_push(*a):
        counts["push"] += 1
        return push(*a)

    def counted_pop(*a):
        counts["pop"] += 1
        return pop(*a)

    rows = []
    _twin._push, _twin._pop = counted_push, counted_pop
    try:
        for name in MAPS:
            path = d / (name + ".map")
            grid = sn.load_map(path)
            queries = _queries(path)
            for heuristic in ("euclidean", "octile"):
                planner = sn.Planner(grid, method="astar", heuristic=heuristic)
                planner.plan(*queries[0])  # kernels loaded, work arrays made
                best = float("inf")
                for _ in range(3):
                    t0 = time.perf_counter()
                    plans = [planner.plan(s, t) for s, t in queries]
                    best = min(best, time.perf_counter() - t0)
                expanded = sum(p.expanded for p in plans)
                search = planner._search
                mask = search.mask.tolist()
                counts.update(push=0, pop=0)
                twin_expanded = 0
                for s, t in queries:
                    fs = (s[0] + 1) * search.cols_p + s[1] + 1
                    ft = (t[0] + 1) * search.cols_p + t[1] + 1
                    twin_expanded += _twin.astar_twin(mask, None, search.cols_p, fs, ft,
                                                      search.hkind, search.unit, search.diag)[1]
                assert twin_expanded == expanded, (name, heuristic, twin_expanded, expanded)
                rows.append((name.split("/")[0], heuristic, expanded, best / expanded * 1e9,
                             counts["push"] / expanded, counts["pop"] / expanded))
                print(*rows[-1], file=sys.stderr, flush=True)
    finally:
        _twin._push, _twin._pop = push, pop
    out = ["## The paper's A*: work per expansion", "",
           "10 queries per map type (every 4th of `bench_honest.py`'s 40); time of the compiled "
           "kernel through a reused `sn.Planner` (best of 3); heap operations counted on the "
           "twin, which expands the same cells (asserted).", "",
           "| map | heuristic | cells expanded | ns per expansion | heap pushes per expansion "
           "| heap pops per expansion |", "|---|---|---:|---:|---:|---:|"]
    out += [f"| {m} | {h} | {e:,} | {ns:.0f} | {pu:.2f} | {po:.2f} |"
            for m, h, e, ns, pu, po in rows]
    return [*out, ""]


_COLD = """
import json, sys, time
t0 = time.perf_counter()
import numba
from numba.core import event
t_numba = time.perf_counter() - t0
import safenav as sn
grid = sn.load_map(sys.argv[2])
scen = sn.load_scenarios(sys.argv[2] + ".scen")
row = scen[len(scen) // 2]
done = []

class Listener(event.Listener):
    stack = []
    def on_start(self, ev):
        self.stack.append(time.perf_counter())
    def on_end(self, ev):
        t = time.perf_counter() - self.stack.pop()
        disp = (ev.data or {}).get("dispatcher")
        name = getattr(getattr(disp, "py_func", None), "__qualname__", None) or str(disp)[:60]
        done.append((len(self.stack), name, t))

event.register("numba:compile", Listener())
t1 = time.perf_counter()
plan = getattr(sn, sys.argv[1])(grid, tuple(row.start), tuple(row.goal))
t_plan = time.perf_counter() - t1
print(json.dumps({"numba": t_numba, "plan": t_plan, "method": plan.method, "compiled": done}))
"""


_FLOOR = """
import time
t0 = time.perf_counter()
import numpy as np, numba
t1 = time.perf_counter()

@numba.njit(cache=True)
def total(a):
    s = 0
    for i in range(a.shape[0]):
        s += a[i]
    return s

total(np.ones(3, np.int64))
print(t1 - t0, time.perf_counter() - t1)
"""


def _floor():
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, NUMBA_CACHE_DIR=tmp)
        script = Path(tmp) / "floor.py"  # numba caches functions of files, not of -c code
        script.write_text(_FLOOR)
        runs = [subprocess.run([sys.executable, str(script)], env=env, capture_output=True,
                               text=True, check=True, timeout=300).stdout.split()
                for _ in range(2)]
    (imp, cold), (_, warm) = ([float(x) for x in r] for r in runs)
    return (f"numba's floor: `import numpy, numba` {imp:.2f} s; the first call of a three-line "
            f"`@njit(cache=True)` function {cold:.2f} s with an empty cache, {warm:.2f} s from the "
            "cache.")


def part_compile(d):
    path = d / "random" / "random512-10-0.map"
    out = ["## A cold first plan: what numba compiles", "",
           "A fresh process, empty numba cache, `random512-10-0`, one query of middling length. "
           "Compilations nested inside another are indented; their time is part of the caller's.",
           "", _floor(), ""]
    for door in ("astar", "shortest_path"):
        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache, MPLBACKEND="Agg")
            res = subprocess.run([sys.executable, "-c", _COLD, door, str(path)], env=env,
                                 capture_output=True, text=True, check=True, timeout=600)
        r = json.loads(res.stdout.strip().splitlines()[-1])
        out += [f"`sn.{door}` ({r['method']}): `import numba` {r['numba']:.2f} s, the first plan "
                f"{r['plan']:.2f} s, of which compiling:", ""]
        out += [f"{'  ' * depth}- `{name}` {t:.2f} s" for depth, name, t in reversed(r["compiled"])]
        out.append("")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--parts", default="astar,compile")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    d = _movingai.movingai_dir()
    parts = args.parts.split(",")
    unknown = set(parts) - {"astar", "compile"}
    if unknown:
        ap.error(f"unknown part(s) {sorted(unknown)}: choose from astar, compile")
    text = [f"# Kernel profile ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
            f"load {os.getloadavg()[0]:.2f})", "",
            f"Command: `python benchmarks/profile_kernels.py --parts {args.parts}`", ""]
    if "astar" in parts:
        text += part_astar(d)
    if "compile" in parts:
        text += part_compile(d)
    text = "\n".join(text)
    if args.out:
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
