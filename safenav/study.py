"""The random-map study: does inflation buy safety, and at what price?

:func:`sweep` draws random maps (:func:`safenav.random_map`), random queries
on each, and plans every query with every method:

``classical``
    A* on the bare map (``k = 0``).
``rings_<k>``
    The paper's virtual obstacles: ``k`` Chebyshev rings (``inflate(layers=k)``).
``radius_<r>``
    A Euclidean disc of radius ``r`` cells (``inflate(radius=r)``).
``soft_<c>``
    Nav2-style soft cost (:func:`safenav.soft_costmap`) with cost scaling
    factor ``c`` per cell, inscribed radius ``soft_inscribed`` cells (blocked,
    as Nav2 does) and weight ``1 + soft_alpha * cost / 252``.

Queries are *strict*: a method whose rings cover the start or goal has no
path (``reason="endpoint_in_zone"``), as ``Planner(on_virtual="raise")``
would say.  By default queries are drawn with both endpoints at least
``max(layers) + 1`` king moves from any obstacle (``endpoint_clearance``),
so no tested zone covers them and a failure always means a closed passage;
a map that admits no such query is redrawn (column ``redraws``), which
slightly favours maps with open areas.  (``on_virtual="escape"`` is not
used: it accepts a path made only of virtual cells, so for thick rings it
degenerates to the classical path.)

Every row is one map x query x method; see :data:`COLUMNS`.  The work is cut
into chunks of maps, each seeded from ``(seed, map_id)`` alone, so the result
does not depend on the executor or the chunking; chunks are cached on disk
so that an interrupted sweep resumes.

Examples
--------
>>> import safenav as sn
>>> df = sn.sweep(2, 2, layers=(0, 1), radii=(), soft=(), progress=False, executor="serial")
>>> sorted(df["method"].unique()), len(df)
(['classical', 'rings_1'], 8)
"""

import hashlib
import json
import math
import os
import time
from concurrent.futures import Executor, ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

from . import __version__
from .errors import InvalidGridError, InvalidQueryError

__all__ = ["sweep", "summarize", "run_default_study", "study_key", "DEFAULT_STUDY", "COLUMNS",
           "DEFAULT_STUDY_FILE"]

#: Parameters of the default study (:func:`run_default_study`).
DEFAULT_STUDY = dict(
    n_maps=1000, queries_per_map=5, shape=(50, 50), density=0.2, min_distance=25.0,
    endpoint_clearance=None, layers=(0, 1, 2, 3, 4, 5), radii=(1.0, 1.5, 2.0, 2.5),
    soft=(0.5, 1.0, 2.0), soft_alpha=10.0, soft_inscribed=0.5, robot_radii=(0.5, 1.0, 1.5),
    sigma=0.2, n_samples=64, planner_method="astar", seed=0,
)
#: The cached result of the default study, in ``safenav.paths.data_dir()``.
DEFAULT_STUDY_FILE = "study_default.csv.gz"
_CACHE_FORMAT = 1
_STRICT_EPS = 1e-9

#: Columns of a sweep, before the per-radius ``collision_r<r>`` and ``pcoll_r<r>``.
COLUMNS = ("map_id", "query_id", "method", "family", "k", "param", "start_r", "start_c",
           "goal_r", "goal_c", "found", "reason", "length", "length_ratio", "min_clearance",
           "mean_clearance", "body_clearance", "expanded", "time_s", "max_safe_k",
           "max_safe_radius", "redraws")


def _label(x):
    return f"{float(x):g}"


def _params(n_maps, queries_per_map, **kw):
    p = dict(DEFAULT_STUDY)
    p.update(kw, n_maps=n_maps, queries_per_map=queries_per_map)
    p["shape"] = tuple(int(v) for v in p["shape"])
    p["layers"] = tuple(sorted({int(k) for k in p["layers"]} | {0}))
    for name in ("radii", "soft", "robot_radii"):
        p[name] = tuple(float(v) for v in p[name])
    if p["endpoint_clearance"] is None:  # endpoints outside every zone tested
        p["endpoint_clearance"] = int(max(max(p["layers"]), math.ceil(max(p["radii"], default=0.0)),
                                          math.ceil(p["soft_inscribed"]))) + 1
    for name in ("n_maps", "queries_per_map", "endpoint_clearance", "n_samples", "seed"):
        v = p[name]
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 0:
            raise InvalidGridError(f"{name} must be a non-negative int, got {v!r}")
        p[name] = int(v)
    if any(k < 0 for k in p["layers"]) or any(not (v > 0 and math.isfinite(v))
                                               for v in p["radii"] + p["soft"] + p["robot_radii"]):
        raise InvalidGridError("layers must be >= 0 and radii, soft and robot_radii positive and finite")
    for name in ("density", "min_distance", "soft_alpha", "soft_inscribed", "sigma"):
        p[name] = float(p[name])
    from .search import METHODS

    if p["planner_method"] not in METHODS:
        raise InvalidGridError(f"planner_method must be one of {METHODS}, got {p['planner_method']!r}")
    return p


def _methods(p):
    out = [("classical", "classical", 0.0, 0.0)]
    out += [(f"rings_{k}", "rings", float(k), float(k)) for k in p["layers"] if k > 0]
    out += [(f"radius_{_label(r)}", "radius", math.nan, r) for r in p["radii"]]
    out += [(f"soft_{_label(c)}", "soft", math.nan, c) for c in p["soft"]]
    return out


def study_key(params):
    """Hash of everything that determines a sweep's rows except ``n_maps``."""
    keyed = {k: v for k, v in params.items() if k != "n_maps"}
    blob = json.dumps([keyed, __version__, _CACHE_FORMAT], sort_keys=True, default=list)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


# ------------------------------------------------------------- one map
def _one_map(p, map_id):
    """Columns (dict of lists) for every query x method of map ``map_id``."""
    from .bottleneck import max_safe_inflation, max_safe_radius
    from .costmap import soft_costmap
    from .generators import random_map, random_queries
    from .inflation import obstacle_distance
    from .robot import EPS, _body_fast, _noisy_fast
    from .search import Planner

    ss_map, ss_query, ss_mc = np.random.SeedSequence(p["seed"], spawn_key=(int(map_id),)).spawn(3)
    map_rng = np.random.Generator(np.random.PCG64(ss_map))
    q_rng = np.random.Generator(np.random.PCG64(ss_query))
    mc_rng = np.random.Generator(np.random.PCG64(ss_mc))
    for redraws in range(50):  # a map with no fitting query is redrawn (deterministically)
        grid = random_map(p["shape"], density=p["density"], rng=map_rng)
        try:
            queries = random_queries(grid, p["queries_per_map"], min_distance=p["min_distance"],
                                     min_clearance=p["endpoint_clearance"], rng=q_rng)
            break
        except InvalidQueryError:
            continue
    else:  # pragma: no cover
        raise InvalidQueryError(f"map {map_id}: no map in 50 draws admits the queries asked for")
    occ = grid.occupied
    d_euc = obstacle_distance(grid, metric="euclidean")
    d_cheb = obstacle_distance(grid, metric="chebyshev")
    safe_k = [max_safe_inflation(grid, s, t, distance=d_cheb) for s, t in queries]
    safe_r = [max_safe_radius(grid, s, t, distance=d_euc) for s, t in queries]
    radii = p["robot_radii"]
    reach = max(radii, default=0.0)
    stop = min(radii, default=0.0) - EPS
    cols = {c: [] for c in COLUMNS}
    cols.update({f"collision_r{_label(r)}": [] for r in radii})
    do_mc = bool(radii) and p["sigma"] > 0 and p["n_samples"] > 0
    if do_mc:
        cols.update({f"pcoll_r{_label(r)}": [] for r in radii})
    base_len = {}
    for name, family, k, param in _methods(p):
        weights = None
        if family in ("classical", "rings"):
            virtual = (d_cheb <= k) & ~occ
        elif family == "radius":
            virtual = (d_euc <= param + _STRICT_EPS) & ~occ
        else:
            virtual = (d_euc <= p["soft_inscribed"] + _STRICT_EPS) & ~occ
            weights = soft_costmap(grid, inscribed_radius=p["soft_inscribed"], cost_scaling_factor=param,
                                   alpha=p["soft_alpha"], distance=d_euc)
        g = grid.replace(virtual=virtual)
        planner = Planner(g, weights=weights, method=p["planner_method"])
        for qi, (s, t) in enumerate(queries):
            row = dict(map_id=map_id, query_id=qi, method=name, family=family, k=k, param=param,
                       start_r=s[0], start_c=s[1], goal_r=t[0], goal_c=t[1],
                       max_safe_k=safe_k[qi], max_safe_radius=safe_r[qi], redraws=redraws)
            t0 = time.perf_counter()
            plan = None if (virtual[s] or virtual[t]) else planner.plan(s, t)
            row["time_s"] = time.perf_counter() - t0
            found = plan is not None and plan.found
            row.update(found=found, reason="endpoint_in_zone" if plan is None else plan.reason,
                       expanded=0 if plan is None else plan.expanded)
            nan = math.nan
            if found:
                path = plan.path
                dv = d_euc[path[:, 0], path[:, 1]]  # = sn.clearance(grid, path).values
                body = _body_fast(occ, path, dv)
                if name == "classical":
                    base_len[qi] = plan.length
                row.update(length=plan.length, length_ratio=plan.length / base_len[qi] if base_len.get(qi) else nan,
                           min_clearance=float(dv.min()), mean_clearance=float(dv.mean()),
                           body_clearance=body)
                for r in radii:
                    row[f"collision_r{_label(r)}"] = float(body < r - EPS)
                if do_mc:
                    mc = _noisy_fast(occ, path, dv, p["sigma"], p["n_samples"], mc_rng, reach, stop)
                    for r in radii:
                        row[f"pcoll_r{_label(r)}"] = np.count_nonzero(mc < r - EPS) / len(mc)
            else:
                row.update(length=nan, length_ratio=nan, min_clearance=nan, mean_clearance=nan,
                           body_clearance=nan)
                for r in radii:
                    row[f"collision_r{_label(r)}"] = nan
                    if do_mc:
                        row[f"pcoll_r{_label(r)}"] = nan
            for key in cols:
                cols[key].append(row[key])
    return cols


def _run_chunk(p, lo, hi):
    """Rows of maps ``lo .. hi - 1`` as a dict of numpy arrays (cheap to pickle)."""
    parts = [_one_map(p, m) for m in range(lo, hi)]
    return {key: np.asarray([v for part in parts for v in part[key]]) for key in parts[0]}


# ------------------------------------------------------------- cache
def _chunk_path(directory, lo, hi):
    return directory / f"maps_{lo:06d}_{hi:06d}.npz"


def _save_chunk(path, data):
    tmp = path.with_name(path.name + f".tmp{os.getpid()}")
    with open(tmp, "wb") as fh:
        np.savez_compressed(fh, **data)
    os.replace(tmp, path)  # atomic: a chunk file is complete or absent


def _load_chunk(path):
    try:
        with np.load(path, allow_pickle=False) as z:
            return {k: z[k] for k in z.files}
    except (OSError, ValueError, EOFError):  # a damaged file is recomputed
        return None


# ------------------------------------------------------------- sweep
def sweep(n_maps=1000, queries_per_map=5, *, shape=(50, 50), density=0.2, layers=range(0, 6),
          radii=DEFAULT_STUDY["radii"], soft=DEFAULT_STUDY["soft"],
          robot_radii=DEFAULT_STUDY["robot_radii"], sigma=DEFAULT_STUDY["sigma"],
          n_samples=DEFAULT_STUDY["n_samples"], min_distance=DEFAULT_STUDY["min_distance"],
          endpoint_clearance=None, soft_alpha=DEFAULT_STUDY["soft_alpha"],
          soft_inscribed=DEFAULT_STUDY["soft_inscribed"], planner_method="astar", seed=0,
          executor=None, progress=True, cache_dir=None, resume=True, chunk_size=25):
    """Plan random queries on random maps with every method; one row per map x query x method.

    Parameters
    ----------
    n_maps, queries_per_map : int
    shape, density
        Passed to :func:`safenav.random_map` (with a border).
    layers : iterable of int
        Ring counts (``0``, the classical planner, is always included).
    radii : iterable of float
        Euclidean inflation radii in cells.
    soft : iterable of float
        Cost scaling factors (per cell) of the soft-cost methods.
    robot_radii : iterable of float
        Radii in cells for the ``collision_r<r>`` (deterministic) and
        ``pcoll_r<r>`` (Monte Carlo) columns.
    sigma, n_samples
        Lateral tracking noise (cells) and samples per path for ``pcoll_r<r>``
        (:func:`safenav.collision_probability`); ``0`` omits those columns.
    min_distance, endpoint_clearance
        Passed to :func:`safenav.random_queries` (``min_clearance``); the
        default clearance keeps the endpoints outside every tested zone.
    soft_alpha, soft_inscribed
        Weight scale and inscribed radius (cells) of the soft methods.
    planner_method : str
        ``Planner(method=...)``.  ``"astar"`` (default) keeps the paths, and so
        the clearances, independent of other search engines' tie-breaking.
    seed : int
        Map ``m`` is drawn from ``SeedSequence(seed, spawn_key=(m,))``.
    executor : concurrent.futures.Executor or "serial" or None
        Where chunks run.  None: in-process for one or two chunks, else a
        ``ProcessPoolExecutor`` on all cores.  Any Executor works, e.g. a
        dask ``client.get_executor()``.
    progress : bool
        Show a tqdm bar over chunks.
    cache_dir : path-like, optional
        Keep each finished chunk there (``<cache_dir>/sweep-<key>/``), and
        reuse those already there.
    resume : bool
        Reuse cached chunks (default); False recomputes and overwrites them.
    chunk_size : int
        Maps per task.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`COLUMNS` plus ``collision_r<r>`` and ``pcoll_r<r>``;
        ``df.attrs`` holds ``params``, ``key``, ``computed_chunks`` and
        ``cached_chunks``.  Rows are in map, method, query order, whatever the
        executor; only ``time_s`` varies between runs.
    """
    p = _params(n_maps, queries_per_map, shape=shape, density=density, layers=layers, radii=radii,
                soft=soft, robot_radii=robot_radii, sigma=sigma, n_samples=n_samples,
                min_distance=min_distance, endpoint_clearance=endpoint_clearance,
                soft_alpha=soft_alpha, soft_inscribed=soft_inscribed, planner_method=planner_method,
                seed=seed)
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)) or chunk_size < 1:
        raise InvalidGridError(f"chunk_size must be an int >= 1, got {chunk_size!r}")
    if not (executor is None or executor == "serial" or isinstance(executor, Executor)
            or hasattr(executor, "submit")):
        raise InvalidGridError(f"executor must be None, 'serial' or a concurrent.futures.Executor, got {executor!r}")
    key = study_key(p)
    chunks = [(lo, min(lo + int(chunk_size), p["n_maps"])) for lo in range(0, p["n_maps"], int(chunk_size))]
    directory = None
    if cache_dir is not None:
        directory = Path(cache_dir) / f"sweep-{key}"
        directory.mkdir(parents=True, exist_ok=True)
    results, todo = {}, []
    for c in chunks:
        data = _load_chunk(_chunk_path(directory, *c)) if resume and directory is not None and \
            _chunk_path(directory, *c).is_file() else None
        if data is None:
            todo.append(c)
        else:
            results[c] = data
    from tqdm.auto import tqdm

    bar = tqdm(total=len(chunks), initial=len(results), disable=not progress, unit="chunk",
               desc=f"sweep {p['n_maps']} maps")

    def done(c, data):
        if directory is not None:
            _save_chunk(_chunk_path(directory, *c), data)
        results[c] = data
        bar.update(1)

    try:
        own = None
        if executor is None and len(todo) > 2:
            executor = own = ProcessPoolExecutor(max_workers=os.cpu_count() or 1)
        if executor is None or executor == "serial" or not todo:
            for c in todo:
                done(c, _run_chunk(p, *c))
        else:
            futures = {executor.submit(_run_chunk, p, *c): c for c in todo}
            try:
                for f in as_completed(futures):
                    done(futures[f], f.result())
            except BaseException:
                for f in futures:
                    f.cancel()
                raise
    finally:
        bar.close()
        if own is not None:
            own.shutdown(cancel_futures=True)
    frames = [pd.DataFrame(results[c]) for c in chunks if c in results]
    df = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=list(COLUMNS))
    for col in ("method", "family", "reason"):
        df[col] = df[col].astype(str)
    df["found"] = df["found"].astype(bool)
    df.attrs.update(params=p, key=key, computed_chunks=len(todo), cached_chunks=len(chunks) - len(todo))
    return df


# ------------------------------------------------------------- summary
def _radii_of(df, prefix):
    return [c[len(prefix):] for c in df.columns if c.startswith(prefix)]


def summarize(df, *, n_samples=None):
    """Publication table of a sweep: one row per method.

    Parameters
    ----------
    df : pandas.DataFrame
        A :func:`sweep` (or :func:`run_default_study`) result.
    n_samples : int, optional
        Not needed; kept for callers of older versions.

    Returns
    -------
    pandas.DataFrame
        Per method, in sweep order: ``n`` queries; ``success``,
        ``endpoint_in_zone`` and ``no_path`` rates (they sum to 1);
        ``closes``, the fraction of queries whose bottleneck
        (``max_safe_k`` for rings, ``max_safe_radius`` otherwise) the method
        exceeds; median and quartiles of ``length_ratio`` and
        ``min_clearance`` (cells, centre to centre) over found paths; median
        ``body_clearance``; per robot radius ``r`` the deterministic collision
        rate ``collision_r<r>`` of found paths with its Wilson 95% interval
        (``_lo``, ``_hi``), and the mean Monte Carlo collision probability
        ``pcoll_r<r>`` over found paths with a Wilson 95% interval that
        counts each path as one trial (conservative: averaging per-path
        probabilities only lowers the variance, and it never collapses to
        zero width when no sample collides); median ``expanded``.

    Examples
    --------
    >>> import safenav as sn
    >>> df = sn.sweep(3, 2, layers=(0, 1), radii=(), soft=(), robot_radii=(0.75,), n_samples=8,
    ...               progress=False, executor="serial")
    >>> t = sn.summarize(df)
    >>> t["method"].tolist(), float(t.loc[0, "success"])
    (['classical', 'rings_1'], 1.0)
    """
    from .robot import wilson_interval

    order = list(dict.fromkeys(df["method"]))
    rows = []
    for name in order:
        d = df[df["method"] == name]
        ok = d[d["found"].astype(bool)]
        fam = d["family"].iloc[0]
        k, param = d["k"].iloc[0], d["param"].iloc[0]
        n = len(d)
        if fam in ("classical", "rings"):
            closes = float(np.mean(d["max_safe_k"] < k))
        elif fam == "radius":
            closes = float(np.mean(d["max_safe_radius"] <= param + _STRICT_EPS))
        else:
            closes = float(np.mean(d["max_safe_radius"] <= df.attrs.get("params", {}).get("soft_inscribed", 0.5)
                                   + _STRICT_EPS))
        row = dict(method=name, family=fam, k=k, param=param, n=n,
                   success=float(np.mean(d["found"].astype(bool))),
                   endpoint_in_zone=float(np.mean(d["reason"] == "endpoint_in_zone")),
                   no_path=float(np.mean(d["reason"] == "no_path")), closes=closes)
        for col in ("length_ratio", "min_clearance"):
            q = ok[col].quantile([0.25, 0.5, 0.75]) if len(ok) else pd.Series([math.nan] * 3)
            row.update({f"{col}_q25": float(q.iloc[0]), f"{col}_median": float(q.iloc[1]),
                        f"{col}_q75": float(q.iloc[2])})
        row["body_clearance_median"] = float(ok["body_clearance"].median()) if len(ok) else math.nan
        for r in _radii_of(df, "collision_r"):
            c = ok[f"collision_r{r}"]
            hits, m = int(c.sum()), len(c)
            lo, hi = wilson_interval(hits, m)
            row.update({f"collision_r{r}": hits / m if m else math.nan, f"collision_r{r}_lo": lo,
                        f"collision_r{r}_hi": hi})
        for r in _radii_of(df, "pcoll_r"):
            c = ok[f"pcoll_r{r}"].to_numpy(dtype=float)
            m = len(c)
            mean = float(c.mean()) if m else math.nan
            lo, hi = wilson_interval(mean * m, m) if m else (math.nan, math.nan)
            row.update({f"pcoll_r{r}": mean, f"pcoll_r{r}_lo": lo, f"pcoll_r{r}_hi": hi})
        row["expanded_median"] = float(ok["expanded"].median()) if len(ok) else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def run_default_study(*, force=False, executor=None, progress=True, path=None, cache_dir=None):
    """Load, or compute and cache, the default study (:data:`DEFAULT_STUDY`).

    The result is kept as ``data/study_default.csv.gz`` (floats rounded to 4
    decimals; the ``time_s`` column is left out so that regenerating the file
    gives identical bytes) with its parameters and key beside it in
    ``data/study_default_meta.csv``; a file whose key no longer matches the
    code's parameters is recomputed.  The DataFrame returned is always the
    one read back from the file, so a fresh and a cached call agree exactly.

    Parameters
    ----------
    force : bool
        Recompute everything (the chunk cache too) even when the file is current.
    executor, progress
        As for :func:`sweep`.
    path : path-like, optional
        Where to keep the CSV; default ``safenav.paths.data_dir() / DEFAULT_STUDY_FILE``.
    cache_dir : path-like, optional
        Chunk cache; default ``data_dir() / "study_cache"``.

    Returns
    -------
    pandas.DataFrame
    """
    from .paths import data_dir

    path = Path(path) if path is not None else data_dir() / DEFAULT_STUDY_FILE
    meta_path = path.with_name(path.name.split(".")[0] + "_meta.csv")
    params = _params(**{k: v for k, v in DEFAULT_STUDY.items()})
    key = study_key(params)
    current = False
    if path.is_file() and meta_path.is_file() and not force:
        meta = pd.read_csv(meta_path, dtype=str, keep_default_na=False)
        current = dict(zip(meta["name"], meta["value"])).get("key") == key
    if not current:
        kw = {k: v for k, v in params.items() if k not in ("n_maps", "queries_per_map")}
        df = sweep(params["n_maps"], params["queries_per_map"], executor=executor, progress=progress,
                   resume=not force,
                   cache_dir=cache_dir if cache_dir is not None else data_dir() / "study_cache", **kw)
        out = df.drop(columns="time_s")
        floats = out.select_dtypes("float").columns
        out[floats] = out[floats].round(4)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        out.to_csv(tmp, index=False, compression={"method": "gzip", "mtime": 0})
        os.replace(tmp, path)
        rows = [("key", key), ("safenav", __version__)] + [(k, json.dumps(v)) for k, v in params.items()]
        pd.DataFrame(rows, columns=["name", "value"]).to_csv(meta_path, index=False)
    df = pd.read_csv(path)
    df.attrs.update(params=params, key=key)
    return df
