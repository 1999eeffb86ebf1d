#!/usr/bin/env python
"""What the shared open list costs: safenav's A* kernel against the same kernel written inline.

Usage::

    python benchmarks/bench_openlist.py [--quick]

The A* kernel calls the open list of ``safenav.planning._openlist`` (a 4-ary heap and
a tie stack, compiled with ``_nrt=False``); ``_inlined_astar.py`` is the
kernel as it was with that code written out in place.  Both run on the same
Moving AI rows with the same work arrays (fixed-point keys, each heuristic),
taking turns on chunks of ten queries (the fastest of three turns
counts, which filters out most of a shared machine's noise); the script checks that they return the
same path and expansion count on every row and prints total time of the
shared version over the inlined one (the goal: at most 1.02).
``--quick`` uses every 20th row.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import _inlined_astar
import _movingai

import safenav as sn
from safenav.planning import _kernel as _kernel


def run(search, kernel, s, t):
    w = search.work  # the planner's work arrays (g, parent, state, open list) and stamp
    w.stamp += 2
    hf, hg, hn = w.heap
    sf, sg, sn_ = w.stack
    while True:
        if kernel is _kernel.astar_kernel:
            out = kernel(search.mask, search.w, False, search.cols_p, s, t, search.hkind,
                         search.unit, search.diag, w.g, w.parent, w.state,
                         w.stamp, hf, hg, hn, sf, sg, sn_, (-1, 0, 0))
        else:
            out = kernel(search.mask, search.cols_p, s, t, search.hkind, search.unit,
                         search.diag, w.g, w.parent, w.state, w.stamp,
                         hf, hg, hn, sf, sg, sn_, (-1, 0, 0))
        if out[0] != 2:
            return out[0], out[3], out[4]
        w.heap = [np.empty(2 * len(a), a.dtype) for a in w.heap]
        w.stack = [np.empty(2 * len(a), a.dtype) for a in w.stack]
        w.stamp += 2  # start again on the larger arrays
        hf, hg, hn = w.heap
        sf, sg, sn_ = w.stack


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="every 20th row")
    args = ap.parse_args(argv)
    suite = _movingai.load_suite()
    if not suite:
        print(f"Moving AI maps not found under {_movingai.shared_dir() / 'movingai'} "
              "(set SAFENAV_SHARED_DIR)")
        return 1
    kernels = {"shared open list": _kernel.astar_kernel, "inlined": _inlined_astar.astar_inlined}
    print("| map type | heuristic | rows | shared open list s | inlined s | ratio | same paths |")
    print("|---|---|---:|---:|---:|---:|---|")
    grand = {k: 0.0 for k in kernels}
    for cat, _name, grid, scens in suite:
        rows = scens[::20] if args.quick else scens
        for heuristic in ("euclidean", "octile"):
            search = sn.Planner(grid, method="astar", heuristic=heuristic)._search
            cols_p = search.cols_p
            flat = [((a[0] + 1) * cols_p + a[1] + 1, (b[0] + 1) * cols_p + b[1] + 1)
                    for a, b in ((r.start, r.goal) for r in rows)]
            for k in kernels.values():
                run(search, k, *flat[0])  # compile or load from the cache
            total = {k: 0.0 for k in kernels}
            same = True
            for c0 in range(0, len(flat), 10):
                chunk = flat[c0:c0 + 10]
                best = {k: float("inf") for k in kernels}
                results = {}
                for rep in range(3):  # the fastest of three turns per chunk: less noise
                    for label in (list(kernels) if rep % 2 == 0 else list(kernels)[::-1]):
                        t0 = time.perf_counter()
                        results[label] = [run(search, kernels[label], s, t) for s, t in chunk]
                        best[label] = min(best[label], time.perf_counter() - t0)
                for k in kernels:
                    total[k] += best[k]
                a, b = results.values()
                same &= all(x[0] == y[0] and x[1] == y[1] and np.array_equal(x[2], y[2])
                            for x, y in zip(a, b, strict=False))
            for k in kernels:
                grand[k] += total[k]
            ratio = total["shared open list"] / total["inlined"]
            print(f"| {cat} | {heuristic} | {len(rows)} | {total['shared open list']:.3f} | "
                  f"{total['inlined']:.3f} | {ratio:.3f} | {'yes' if same else 'NO'} |",
                  flush=True)
    print(f"\nAll rows: shared open list {grand['shared open list']:.2f} s, inlined "
          f"{grand['inlined']:.2f} s, ratio {grand['shared open list'] / grand['inlined']:.3f} "
          "(goal: at most 1.02)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
