"""Timings of the random-map study (issue 9, target 5).

Measures, each as the median of ``--repeats`` runs (wall clock, the machine
as it is; say how loaded it was when quoting), with the CPU seconds the run
used (this process plus its finished worker processes; on a shared machine
the wall time of a pool run is about CPU / free cores):

* the default study (``safenav.study.DEFAULT_STUDY``: 1,000 maps x 5
  queries x 18 settings x 6 noise levels x 5 robot radii), in this process
  and with a process pool of ``--workers``;
* the study of the old default size (13 settings, 3 robot radii, one noise
  level with 64 samples: what the 23.8 s of issue 9 measured), same two ways;
* optionally (``--big``) the 10x study (10,000 maps, default settings) with
  the process pool;
* optionally (``--dask``) the default settings on 100 maps through a dask
  ``LocalCluster`` (``executor=client.get_executor()``), checking that the
  rows equal the in-process rows.

Run::

    python benchmarks/bench_study.py --repeats 3 --workers 2 [--big] [--dask] [--out FILE]

``--out`` also writes the table as markdown (``bench_planners.py --out`` includes
``benchmarks/RESULTS-study.md`` in ``RESULTS.md`` when it exists).
"""

import argparse
import os
import resource
import statistics
import time
from pathlib import Path

from safenav import study

OLD_SIZE = dict(layers=(0, 1, 2, 3, 4, 5), cc_layers=(), radii_cells=(1.0, 1.5, 2.0, 2.5),
                soft=(0.5, 1.0, 2.0), robot_radii_cells=(0.5, 1.0, 1.5), sigmas_cells=(0.0, 0.2),
                n_samples=64, tie_breaks=False)


def _kw(extra=None):
    p = dict(study.DEFAULT_STUDY)
    p.pop("n_maps")
    p.pop("queries_per_map")
    p.update(extra or {})
    return p


def _cpu():
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)  # pool workers, once shut down
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def timed(n_maps, repeats, **kw):
    times, cpus = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), _cpu()
        df = study.sweep(n_maps, 5, progress=False, **kw)
        times.append(time.perf_counter() - t0)
        cpus.append(_cpu() - c0)
    return statistics.median(times), times, statistics.median(cpus), df


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--maps", type=int, default=1000)
    ap.add_argument("--big", action="store_true", help="also the 10,000-map study (once)")
    ap.add_argument("--dask", action="store_true", help="also a dask LocalCluster run")
    ap.add_argument("--skip-serial", action="store_true")
    ap.add_argument("--out", type=Path, default=None, help="also write the table to this markdown file")
    a = ap.parse_args()
    t_start = time.perf_counter()
    load0 = os.getloadavg()[0]
    print(f"cores {len(os.sched_getaffinity(0))}, load average {os.getloadavg()}, "
          f"default_workers() = {study.default_workers()}")
    study.sweep(2, 5, progress=False, executor="serial", **_kw())  # compile / load the numba cache
    rows = []
    for label, extra in (("default study", None), ("old-size study", OLD_SIZE)):
        if not a.skip_serial:
            med, times, cpu, df = timed(a.maps, a.repeats, executor="serial", **_kw(extra))
            rows.append((label, "1 process", a.maps, len(df), med, times, cpu))
        med, times, cpu, df = timed(a.maps, a.repeats, executor=None, workers=a.workers, **_kw(extra))
        rows.append((label, f"{a.workers} workers", a.maps, len(df), med, times, cpu))
    if a.big:
        med, times, cpu, df = timed(10 * a.maps, 1, executor=None, workers=a.workers, **_kw())
        rows.append(("10x study", f"{a.workers} workers", 10 * a.maps, len(df), med, times, cpu))
    if a.dask:
        import distributed

        ref = study.sweep(100, 5, progress=False, executor="serial", **_kw()).drop(columns="time_s")
        with distributed.LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                                      dashboard_address=None) as cluster, distributed.Client(cluster) as client:
            med, times, _, df = timed(100, a.repeats, executor=client.get_executor(), chunk_size=10, **_kw())
        same = df.drop(columns="time_s").equals(ref)
        rows.append(("dask LocalCluster, 100 maps", f"{a.workers} workers (rows equal: {same})", 100,
                     len(df), med, times, float("nan")))
    print(f"load average after: {os.getloadavg()}")
    flags = " ".join(f for f, on in (("--big", a.big), ("--dask", a.dask), ("--skip-serial", a.skip_serial)) if on)
    cmd = f"python benchmarks/bench_study.py --repeats {a.repeats} --workers {a.workers} --maps {a.maps} {flags}"
    lines = ["## The random-map study\n",
             f"Command: `{cmd.strip()}`; {len(os.sched_getaffinity(0))} cores, load average "
             f"{load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end; "
             f"{time.perf_counter() - t_start:.0f} s.  Wall times depend on the free cores; CPU seconds "
             "(this process and its finished workers) do not.  Issue 9 measured 23.8 s for the old-size "
             "study.\n",
             "| study | how | maps | rows | median s | runs (s) | CPU s (median) | CPU ms per map | target |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label, how, n, nrows, med, times, cpu in rows:
        target = {("default study", 1000): "<= 10 s on 2 cores", ("10x study", 10000): "about 60 s"}.get((label, n), "")
        lines.append(f"| {label} | {how} | {n} | {nrows} | {med:.1f} | {', '.join(f'{t:.1f}' for t in times)} "
                     f"| {cpu:.1f} | {1000 * cpu / n:.1f} | {target} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out is not None:
        a.out.write_text(text)

if __name__ == "__main__":
    main()
