"""Timings of the safety-method study (issue 18: the default study in <= 3 minutes on 2 cores).

Measures, each as the median of ``--repeats`` runs (wall clock, the machine as it is: say how
loaded it was when quoting), with the CPU seconds used (this process plus its finished workers):

* the default study (``safenav.study.DEFAULT_CONFIG``) with :func:`safenav.study.run_study`, in this
  process (``--serial``) and with a process pool of ``--workers``; and the derived tables
  (:func:`safenav.study.write_study` into a temporary folder);
* with ``--dask``: a configuration with ``--dask-maps`` maps per family through a dask
  ``LocalCluster`` (``executor=client.get_executor()``), checking that its rows equal the
  in-process rows of the same configuration;
* with ``--big``: ``--big-maps`` maps per family on the dask cluster (the larger configuration).

Run::

    python benchmarks/bench_study.py --repeats 1 --workers 2 [--serial] [--dask] [--big] [--out FILE]

``--out`` also writes the table as markdown (``bench_planners.py --out`` includes
``benchmarks/RESULTS-study.md`` in ``RESULTS.md`` when it exists).
"""

import argparse
import os
import resource
import statistics
import tempfile
import time
from pathlib import Path

from safenav import study


def _cpu():
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)  # pool workers, once shut down
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def timed(config, repeats, **kw):
    times, cpus = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), _cpu()
        df = study.run_study(config, **kw)
        times.append(time.perf_counter() - t0)
        cpus.append(_cpu() - c0)
    return statistics.median(times), times, statistics.median(cpus), df


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--serial", action="store_true", help="also the default study in this process")
    ap.add_argument("--dask", action="store_true", help="dask LocalCluster rows against in-process rows")
    ap.add_argument("--dask-maps", type=int, default=4)
    ap.add_argument("--big", action="store_true", help="the larger configuration on dask")
    ap.add_argument("--big-maps", type=int, default=90)
    ap.add_argument("--out", type=Path, default=None, help="also write the table to this markdown file")
    a = ap.parse_args()
    t_start = time.perf_counter()
    load0 = os.getloadavg()[0]
    cfg = study.DEFAULT_CONFIG
    print(f"cores {len(os.sched_getaffinity(0))}, load average {os.getloadavg()}")
    study.run_study(cfg.replace(maps_per_family=1), executor="serial")  # compile / load the numba cache
    rows = []
    if a.serial:
        med, times, cpu, df = timed(cfg, a.repeats, executor="serial")
        rows.append(("default study, rows", "1 process", cfg.n_maps, len(df), med, times, cpu))
    med, times, cpu, df = timed(cfg, a.repeats, executor=None, workers=a.workers)
    rows.append(("default study, rows", f"{a.workers} workers", cfg.n_maps, len(df), med, times, cpu))
    with tempfile.TemporaryDirectory() as tmp:
        t0, c0 = time.perf_counter(), _cpu()
        study.write_study(df, tmp)
        rows.append(("default study, tables", "1 process", cfg.n_maps, len(df), time.perf_counter() - t0,
                     [time.perf_counter() - t0], _cpu() - c0))
    if a.dask or a.big:
        import distributed

        small = cfg.replace(maps_per_family=a.dask_maps)
        with distributed.LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                                      dashboard_address=None) as cluster, distributed.Client(cluster) as client:
            if a.dask:
                ref = study.run_study(small, executor="serial")
                med, times, _, got = timed(small, a.repeats, executor=client.get_executor(), chunk_size=2)
                rows.append((f"dask, {a.dask_maps} maps per family",
                             f"{a.workers} workers (rows equal: {got.equals(ref)})", small.n_maps, len(got), med,
                             times, float("nan")))
            if a.big:
                big = cfg.replace(maps_per_family=a.big_maps)
                med, times, _, got = timed(big, 1, executor=client.get_executor(), chunk_size=5)
                rows.append((f"larger study, {a.big_maps} maps per family", f"dask, {a.workers} workers",
                             big.n_maps, len(got), med, times, float("nan")))
    print(f"load average after: {os.getloadavg()}")
    flags = " ".join(f for f, on in (("--serial", a.serial), ("--dask", a.dask), ("--big", a.big)) if on)
    cmd = f"python benchmarks/bench_study.py --repeats {a.repeats} --workers {a.workers} {flags}"
    lines = ["## The safety-method study\n",
             f"Command: `{cmd.strip()}`; {len(os.sched_getaffinity(0))} cores, load average "
             f"{load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end; "
             f"{time.perf_counter() - t_start:.0f} s.  Wall times depend on the free cores; CPU seconds "
             "(this process and its finished workers; not dask's) do not.  Target: the default study "
             "(rows + tables) in <= 180 s on 2 cores.\n",
             "| study | how | maps | rows | median s | runs (s) | CPU s (median) |",
             "|---|---|---|---|---|---|---|"]
    for label, how, n, nrows, med, times, cpu in rows:
        lines.append(f"| {label} | {how} | {n} | {nrows} | {med:.1f} | {', '.join(f'{t:.1f}' for t in times)} "
                     f"| {cpu:.1f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out is not None:
        a.out.write_text(text)


if __name__ == "__main__":
    main()
