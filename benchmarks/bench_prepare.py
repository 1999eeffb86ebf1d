"""Cost of preparing a map for search (issue 9, target 1): this checkout against a baseline commit.

``sn.Planner(grid)`` on a grid seen for the first time computes the legal-move
masks, JPS's stop bitsets (for ``method="jps"``) and the work arrays; the
one-call functions do the same on their first call with a grid.  This script
times that preparation here and in a baseline commit (default ``b79a2a8``,
the code issue 9 measured), each in its own fresh process, the two taking
turns ``--rounds`` times so that both see the same machine load; it prints
the median of each and their ratio (goal: the preparation >= 3x cheaper).

Maps: 512 x 512 with 10 % random obstacles (a new ``Grid`` per timing, so no
memo helps), and the paper's size, 50 x 50.  Every planner is kept alive until
the size is done, as a user's planners would be (none hands its arrays to the
next).  Each timing is the median over
``--maps`` grids after one warm-up (numba compile and cache load excluded).

Run::

    python benchmarks/bench_prepare.py [--baseline REV] [--rounds 3] [--maps 60] [--out FILE]

``--out`` also writes the table to a markdown file (``bench_planners.py --out``
includes ``benchmarks/RESULTS-prepare.md`` in ``RESULTS.md`` when it exists).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

WORKER = r"""
import json, statistics, sys, time
import numpy as np
import safenav as sn

n_maps = int(sys.argv[1])
out = {}
for size in (512, 50):
    rng = np.random.default_rng(size)
    occs = [rng.random((size, size)) < 0.1 for _ in range(n_maps + 1)]
    for method in ("jps", "astar"):
        sn.Planner(sn.Grid(occs[0]), method=method)  # compile / load the kernels
        times = []
        kept = []  # planners stay alive, as a user's would: no dropped planner's arrays serve
        for occ in occs[1:]:
            grid = sn.Grid(occ)  # a grid never seen: nothing memoised
            t0 = time.perf_counter()
            kept.append(sn.Planner(grid, method=method))
            times.append(time.perf_counter() - t0)
        del kept
        out[f"{size}x{size} {method}"] = statistics.median(times)
print(json.dumps({"file": sn.__file__, "times": out}))
"""


def export(rev, into):
    """The ``safenav`` package of commit ``rev`` extracted into directory ``into``."""
    Path(into).mkdir(parents=True, exist_ok=True)
    archive = Path(into) / "src.tar"
    with open(archive, "wb") as fh:
        subprocess.run(["git", "-C", str(REPO), "archive", rev, "safenav"], stdout=fh, check=True)
    with tarfile.open(archive) as tar:
        tar.extractall(into, filter="data")
    return Path(into)


def run(path, n_maps, cache):
    env = dict(os.environ, PYTHONPATH=str(path), NUMBA_CACHE_DIR=cache)
    res = subprocess.run([sys.executable, "-c", WORKER, str(n_maps)], env=env, cwd=path,
                         capture_output=True, text=True, check=True)
    return json.loads(res.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default="b79a2a8", help="commit to compare with (default b79a2a8)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--maps", type=int, default=60)
    ap.add_argument("--out", type=Path, default=None, help="also write the table to this markdown file")
    a = ap.parse_args()
    t_start = time.perf_counter()
    load0 = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        base = export(a.baseline, Path(tmp) / "base")
        runs = {"baseline": [], "this checkout": []}
        for _ in range(a.rounds):
            runs["baseline"].append(run(base, a.maps, str(Path(tmp) / "cache-base")))
            runs["this checkout"].append(run(REPO, a.maps, str(Path(tmp) / "cache-here")))
    for who, rs in runs.items():
        assert all(Path(r["file"]).is_relative_to({"baseline": base, "this checkout": REPO}[who])
                   for r in rs), f"{who}: imported safenav from the wrong place"
    keys = list(runs["baseline"][0]["times"])
    med = {who: {k: statistics.median(r["times"][k] for r in rs) for k in keys}
           for who, rs in runs.items()}
    lines = [f"## Map preparation (`sn.Planner(grid)` on a new grid): baseline {a.baseline} vs this checkout\n",
             f"Command: `python benchmarks/bench_prepare.py --rounds {a.rounds} --maps {a.maps}`; "
             f"{a.rounds} rounds of fresh processes taking turns, median over {a.maps} grids each; "
             f"load average {load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end; "
             f"{time.perf_counter() - t_start:.0f} s.\n",
             "| map, method | baseline ms | this checkout ms | cheaper by |",
             "|---|---:|---:|---:|"]
    for k in keys:
        b, h = med["baseline"][k] * 1e3, med["this checkout"][k] * 1e3
        lines.append(f"| {k} | {b:.3f} | {h:.3f} | {b / h:.2f}x |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out is not None:
        a.out.write_text(text)

if __name__ == "__main__":
    main()
