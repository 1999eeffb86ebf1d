"""The random-map study: does inflation buy safety, and at what price.

:func:`sweep` draws random maps (:func:`safenav.random_map`), random queries
on each, and plans every query with every *setting*:

``classical``
    A* on the bare map (``k = 0``), the kernel's own tie rule.
``classical_far`` / ``classical_near``
    The same shortest length, but among equally short paths the one a
    clearance-seeking (``far``) or clearance-avoiding (``near``) tie-break
    picks: per-cell weights ``1 + 1e-6 * f(d)`` with ``f = 1 / d**2`` or
    ``d / (d + 1)`` (``d`` the centre distance to the nearest obstacle); the
    perturbation is far below the smallest difference between two path
    lengths on these maps, and every such path is checked to have the
    classical length.  They bracket the classical baseline, so that no
    conclusion hinges on which of several shortest paths A* returns.
``rings_<k>``
    The paper's virtual obstacles: ``k`` Chebyshev rings.
``classical_cc`` / ``rings_<k>_cc``
    The same with the paper's literal move rule: diagonal steps may cut an
    obstacle corner (``corner_cutting=True``); their ``length_ratio`` is
    against ``classical_cc`` (when planned).
``radius_<r>``
    A Euclidean disc of radius ``r`` cells around every obstacle cell.
``soft_<c>``
    Nav2-style soft cost (:func:`safenav.soft_costmap`) with cost scaling
    factor ``c`` per cell, inscribed radius ``soft_inscribed_cells`` (blocked,
    as Nav2 does) and weight ``1 + soft_alpha * cost / 252``.

Every found path is followed by disc robots of each radius in
``robot_radii_cells`` under lateral tracking noise of each ``sigmas_cells``
(:mod:`safenav.safety.robot`; **contact is a collision**: body gap ``<= 1e-9``
cells).  Column ``pcoll_s<sigma>_r<r>`` is the fraction of ``n_samples``
noisy runs that collide; for ``sigma = 0`` it is the deterministic 0/1.  All
sigmas of one path share one block of standard normal draws (common random
numbers), so the sweep over sigma is smooth.

Queries are *strict*: both endpoints are drawn at least
``max(layers, radii) + 1`` king moves from any obstacle
(``endpoint_clearance``), so no tested zone covers them and a failure always
means a closed passage; a map that admits no such query is redrawn (column
``redraws``).  Each map is seeded from ``(seed, map_id)`` alone, so the rows
do not depend on the executor or the chunking.

The rows of one map come from :func:`safenav.study.maps.map_rows` (one
planner per setting, and one compiled call of
:func:`safenav.safety.montecarlo.path_statistics` for the clearances and the whole
sigma x radius Monte Carlo of every path of the map); :func:`sweep` runs
chunks of maps on an executor, caches them and assembles the table.
The statistics (paired comparisons, bootstrap intervals, the sensitivity
table and the verdict) are in :mod:`safenav.study.stats`;
:func:`reproduce_tables` recomputes every committed study table.

Examples
--------
>>> import safenav as sn
>>> import warnings
>>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
...     warnings.simplefilter("ignore", FutureWarning)
...     df = sn.study.sweep(2, 2, layers=(0, 1), radii_cells=(), soft=(), cc_layers=(), tie_breaks=False,
...               progress=False, executor="serial")
>>> sorted(df["method"].unique()), len(df)
(['classical', 'rings_1'], 8)
"""

import hashlib
import json
import math
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

from .. import __version__
from ..errors import InvalidOptionError
from ._checks import (
    check_executor,
    check_flag,
    check_int,
    check_number,
    check_numbers,
    check_params,
    check_shape,
)
from .execute import default_workers
from .maps import COLUMNS, chunk_rows, pcoll_column

__all__ = [
    "COLUMNS",
    "DEFAULT_STUDY",
    "DEFAULT_STUDY_FILE",
    "ROBOT_STUDY",
    "TABLES",
    "default_workers",
    "pcoll_column",
    "reproduce_tables",
    "robot_study",
    "run_default_study",
    "study_key",
    "summarize",
    "sweep",
]

#: Parameters of the default study (:func:`run_default_study`).
DEFAULT_STUDY = dict(
    n_maps=1000, queries_per_map=5, shape=(50, 50), density=0.2, min_distance=25.0,
    endpoint_clearance=None, layers=(0, 1, 2, 3, 4, 5), cc_layers=(0, 1, 2),
    radii_cells=(1.0, 1.5, 2.0, 2.5), soft=(0.5, 1.0, 2.0), soft_alpha=10.0,
    soft_inscribed_cells=0.5, robot_radii_cells=(0.3, 0.5, 1.0, 1.5, 2.0),
    sigmas_cells=(0.0, 0.05, 0.1, 0.2, 0.3, 0.5), n_samples=32, tie_breaks=True,
    planner_method="astar", seed=0,
)
#: The file name :func:`run_default_study` suggests for its cached result.
DEFAULT_STUDY_FILE = "study_default.csv.gz"
#: Every committed study table, as written by :func:`reproduce_tables`
#: (:data:`safenav.study.execute.STUDY_TABLES`).
TABLES = ("study_rows.csv.gz", "study_meta.json", "study_selection.csv", "study_outcomes.csv",
          "study_compare.csv", "study_pareto.csv", "study_best.csv")
_CACHE_FORMAT = 2
_OLD = {"radii": "radii_cells", "robot_radii": "robot_radii_cells", "sigma": "sigmas_cells",
        "soft_inscribed": "soft_inscribed_cells"}
#: What :func:`study_key` hashes: every parameter of :data:`DEFAULT_STUDY` but ``n_maps``.
_KEYED = tuple(k for k in DEFAULT_STUDY if k != "n_maps")


def _ints(values, name):
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"{name} must be a sequence of ints, got {type(values).__name__} {values!r}")
    return [check_int(k, name) for k in values]


def _params(n_maps, queries_per_map, **kw):
    p = dict(DEFAULT_STUDY)
    p.update(kw, n_maps=n_maps, queries_per_map=queries_per_map)
    p["shape"] = check_shape(p["shape"])
    for name in ("layers", "cc_layers"):
        ks = _ints(p[name], name)
        p[name] = tuple(sorted(set(ks) | ({0} if name == "layers" else set())))
    for name in ("radii_cells", "soft", "robot_radii_cells"):
        p[name] = check_numbers(p[name], name)
    p["sigmas_cells"] = check_numbers(p["sigmas_cells"], "sigmas_cells", zero=True)
    p["soft_inscribed_cells"] = check_number(p["soft_inscribed_cells"], "soft_inscribed_cells")
    if p["endpoint_clearance"] is None:  # endpoints outside every zone tested
        p["endpoint_clearance"] = int(max(max(p["layers"] + p["cc_layers"]),
                                          math.ceil(max(p["radii_cells"], default=0.0)),
                                          math.ceil(p["soft_inscribed_cells"]))) + 1
    for name in ("n_maps", "queries_per_map", "endpoint_clearance", "n_samples", "seed"):
        p[name] = check_int(p[name], name)
    p["density"] = check_number(p["density"], "density", hi=0.9)  # the range of safenav.random_map
    for name in ("min_distance", "soft_alpha"):
        p[name] = check_number(p[name], name)
    p["tie_breaks"] = check_flag(p["tie_breaks"], "tie_breaks")
    from ..errors import check_choice
    from ..planning.search import METHODS

    check_choice(p["planner_method"], METHODS, "planner_method")
    return p


def study_key(params):
    """Hash of everything that determines a sweep's rows except ``n_maps``.

    Parameters
    ----------
    params : dict
        A sweep's parameters (``df.attrs["params"]``): every key of :data:`DEFAULT_STUDY`.

    Returns
    -------
    str
        16 hex digits; the sweep's ``df.attrs["key"]`` and the name of its chunk cache.

    Raises
    ------
    TypeError
        For parameters that are not a dict.
    InvalidOptionError
        For parameters missing a key of :data:`DEFAULT_STUDY` (other than ``n_maps``).

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(1, 1, layers=(0,), cc_layers=(), radii_cells=(), soft=(), tie_breaks=False,
    ...                executor="serial", progress=False)
    >>> p = df.attrs["params"]
    >>> study_key(p) == df.attrs["key"], study_key({**p, "n_maps": 5}) == df.attrs["key"]
    (True, True)
    >>> study_key({**p, "seed": 1}) == df.attrs["key"]
    False
    """
    check_params(params, _KEYED, "params")
    keyed = {k: v for k, v in params.items() if k != "n_maps"}
    blob = json.dumps([keyed, __version__, _CACHE_FORMAT], sort_keys=True, default=list)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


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
def sweep(n_maps=1000, queries_per_map=5, *, shape=(50, 50), density=0.2, layers=range(6),
          cc_layers=DEFAULT_STUDY["cc_layers"], radii_cells=DEFAULT_STUDY["radii_cells"],
          soft=DEFAULT_STUDY["soft"], robot_radii_cells=DEFAULT_STUDY["robot_radii_cells"],
          sigmas_cells=DEFAULT_STUDY["sigmas_cells"], n_samples=DEFAULT_STUDY["n_samples"],
          min_distance=DEFAULT_STUDY["min_distance"], endpoint_clearance=None,
          soft_alpha=DEFAULT_STUDY["soft_alpha"], soft_inscribed_cells=DEFAULT_STUDY["soft_inscribed_cells"],
          tie_breaks=True, planner_method="astar", seed=0, executor=None, workers=None,
          progress=True, cache_dir=None, resume=True, chunk_size=25, **old):
    """Plan random queries on random maps with every setting; one row per map x query x setting.

    Parameters
    ----------
    n_maps, queries_per_map : int
    shape, density
        Passed to :func:`safenav.random_map` (with a border).
    layers : iterable of int
        Ring counts (``0``, the classical planner, is always included).
    cc_layers : iterable of int
        Ring counts also planned with corner cutting (``0``: ``classical_cc``).
    radii_cells : iterable of float
        Euclidean inflation radii in cells.
    soft : iterable of float
        Cost scaling factors (per cell) of the soft-cost settings.
    robot_radii_cells, sigmas_cells : iterable of float
        Robot radii and lateral noise levels, in cells, of the
        ``pcoll_s<sigma>_r<r>`` columns (``sigma = 0``: deterministic).
    n_samples : int
        Noisy runs per path and sigma.
    min_distance, endpoint_clearance
        Passed to :func:`safenav.random_queries` (``min_clearance``); the
        default clearance keeps the endpoints outside every tested zone.
    soft_alpha, soft_inscribed_cells
        Weight scale and inscribed radius (cells) of the soft settings.
    tie_breaks : bool
        Add ``classical_far`` and ``classical_near``.
    planner_method : str
        ``Planner(method=...)`` for unweighted settings without corner
        cutting.  ``"astar"`` (default) keeps the paths, and so the
        clearances, those of the paper's A*.
    seed : int
        Map ``m`` is drawn from ``SeedSequence(seed, spawn_key=(m,))``.
    executor : concurrent.futures.Executor or "serial" or None
        Where chunks run.  Any Executor works, e.g. a dask
        ``client.get_executor()``.  None: a ``ProcessPoolExecutor`` of
        ``workers`` processes when there are more than two chunks, else this
        process.
    workers : int, optional
        Processes for ``executor=None``; default :func:`default_workers`.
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
        Columns :data:`COLUMNS` plus ``pcoll_s<sigma>_r<r>``; ``df.attrs``
        holds ``params``, ``key``, ``computed_chunks`` and ``cached_chunks``.
        Rows are in map, setting, query order, whatever the executor; only
        ``time_s`` varies between runs.

    Raises
    ------
    TypeError
        For a parameter of the wrong type, or a keyword of before 0.3 (its message names the new one).
    InvalidOptionError
        For a parameter out of range (all are checked before any map is drawn).

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(2, 2, layers=(0, 1), cc_layers=(), radii_cells=(), soft=(), tie_breaks=False,
    ...                robot_radii_cells=(0.5,), sigmas_cells=(0.0,), executor="serial", progress=False)
    >>> sorted(df["method"].unique()), len(df), df.columns[-1]
    (['classical', 'rings_1'], 8, 'pcoll_s0_r0.5')
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     sweep(2, 2, layers=(-1,))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: layers must be a whole number >= 0, got -1
    """
    from .._shared.deprecation import warn_moved

    warn_moved("safenav.sweep (and run_default_study, robot_study, which call it)",
               "safenav.study.run_study(safenav.study.StudyConfig(...))", removal="0.4.0")
    if old:
        name = next(iter(old))
        hint = _OLD.get(name)
        raise TypeError(f"sweep() got an unexpected keyword argument {name!r}"
                        + (f"; use {hint}= (in cells)" if hint else ""))
    p = _params(n_maps, queries_per_map, shape=shape, density=density, layers=layers,
                cc_layers=cc_layers, radii_cells=radii_cells, soft=soft,
                robot_radii_cells=robot_radii_cells, sigmas_cells=sigmas_cells, n_samples=n_samples,
                min_distance=min_distance, endpoint_clearance=endpoint_clearance,
                soft_alpha=soft_alpha, soft_inscribed_cells=soft_inscribed_cells,
                tie_breaks=tie_breaks, planner_method=planner_method, seed=seed)
    chunk_size = check_int(chunk_size, "chunk_size", 1)
    executor = check_executor(executor)
    workers = default_workers() if workers is None else check_int(workers, "workers", 1)
    progress = check_flag(progress, "progress")
    resume = check_flag(resume, "resume")
    if cache_dir is not None:
        from .._shared.output import check_output_path

        cache_dir = check_output_path(cache_dir, folder=True, what="cache_dir")
    key = study_key(p)
    chunks = [(lo, min(lo + chunk_size, p["n_maps"])) for lo in range(0, p["n_maps"], chunk_size)]
    directory = None
    if cache_dir is not None:
        directory = Path(cache_dir) / f"sweep-{key}"
        directory.mkdir(parents=True, exist_ok=True)
    results, todo = {}, []
    for c in chunks:
        data = None
        if resume and directory is not None and _chunk_path(directory, *c).is_file():
            data = _load_chunk(_chunk_path(directory, *c))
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

    own = None
    try:
        if executor is None and len(todo) > 2 and workers > 1:
            executor = own = ProcessPoolExecutor(max_workers=workers)
        if executor is None or isinstance(executor, str) or not todo:
            for c in todo:
                done(c, chunk_rows(p, *c))
        else:
            futures = {executor.submit(chunk_rows, p, *c): c for c in todo}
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
    for col in ("found", "corner_cutting"):
        df[col] = df[col].astype(bool)
    df.attrs.update(params=p, key=key, computed_chunks=len(todo), cached_chunks=len(chunks) - len(todo))
    return df


def summarize(df, **kw):
    """Publication table of a sweep, one row per setting: see :func:`safenav.study.stats.summarize`.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(2, 2, layers=(0, 1), cc_layers=(), radii_cells=(), soft=(), tie_breaks=False,
    ...                robot_radii_cells=(0.5,), sigmas_cells=(0.0, 0.2), n_samples=4,
    ...                executor="serial", progress=False)
    >>> t = summarize(df)
    >>> t["method"].tolist(), float(t.loc[0, "success"]), "pcoll_r0.5" in t.columns
    (['classical', 'rings_1'], 1.0, True)
    >>> summarize(df, sigma_cells="0.2")
    Traceback (most recent call last):
    ...
    TypeError: sigma_cells must be a number, got str '0.2'
    """
    from .stats import summarize as _summarize

    return _summarize(df, **kw)


# ------------------------------------------------------------- tables
def _write_rows(df, path):
    """Write a sweep as CSV (floats to 4 decimals, no timings) byte-reproducibly; return it re-read."""
    out = df.drop(columns=[c for c in ("time_s",) if c in df.columns])
    floats = out.select_dtypes("float").columns
    out[floats] = out[floats].round(4)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    out.to_csv(tmp, index=False, compression={"method": "gzip", "mtime": 0} if path.suffix == ".gz" else None)
    os.replace(tmp, path)
    return pd.read_csv(path)


def _write_table(table, path):
    table = table.copy()
    floats = table.select_dtypes("float").columns
    table[floats] = table[floats].round(4)
    tmp = path.with_name(path.name + ".tmp")
    table.to_csv(tmp, index=False)
    os.replace(tmp, path)
    return path


def run_default_study(*, force=False, executor=None, workers=None, progress=True, path=None,
                      cache_dir=None):
    """Load, or compute and write, the default study (:data:`DEFAULT_STUDY`).

    Without ``path`` the study is computed and nothing is written.  With it,
    the result is kept there (floats rounded to 4
    decimals, no timing column, so that regenerating the file gives
    identical bytes) with its parameters and key beside it in
    ``<stem>_meta.csv``; a file whose key no longer matches the
    code's parameters is recomputed.  The DataFrame returned is always the
    one read back from the file, so a fresh and a cached call agree exactly.

    Parameters
    ----------
    force : bool
        Recompute (ignoring any chunk cache) even when the file is current.
        :func:`reproduce_tables` always does.
    executor, workers, progress
        As for :func:`sweep`.
    path : path-like, optional
        Where to keep the CSV (``study_default.csv.gz``, say); none by default.
    cache_dir : path-like, optional
        Chunk cache for an interrupted computation (none by default).

    Returns
    -------
    pandas.DataFrame

    Raises
    ------
    TypeError, InvalidOptionError
        For an argument of the wrong type or value (checked before anything is computed or written).

    Examples
    --------
    The default study takes minutes; here a tiny stand-in for :data:`DEFAULT_STUDY`:

    >>> import tempfile, warnings
    >>> from pathlib import Path
    >>> from unittest import mock
    >>> from safenav.study import run
    >>> tiny = {**DEFAULT_STUDY, "n_maps": 2, "queries_per_map": 1, "shape": (20, 20), "min_distance": 8.0,
    ...         "layers": (0, 1), "cc_layers": (), "radii_cells": (), "soft": (), "tie_breaks": False,
    ...         "robot_radii_cells": (0.5,), "sigmas_cells": (0.0,)}
    >>> with tempfile.TemporaryDirectory() as tmp, mock.patch.object(run, "DEFAULT_STUDY", tiny):
    ...     with warnings.catch_warnings():  # it runs the deprecated sweep (removal in 0.4.0)
    ...         warnings.simplefilter("ignore", FutureWarning)
    ...         df = run_default_study(path=Path(tmp) / DEFAULT_STUDY_FILE, executor="serial", progress=False)
    ...     again = run_default_study(path=Path(tmp) / DEFAULT_STUDY_FILE)   # read back: no sweep runs
    >>> len(df), df.equals(again), df.attrs["key"] == again.attrs["key"]
    (4, True, True)
    """
    force = check_flag(force, "force")
    executor = check_executor(executor)
    if workers is not None:
        check_int(workers, "workers", 1)
    progress = check_flag(progress, "progress")
    if cache_dir is not None:
        from .._shared.output import check_output_path

        check_output_path(cache_dir, folder=True, what="cache_dir")
    if path is None:        # nothing is written unless the caller names a file
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:
            return run_default_study(force=True, executor=executor, workers=workers, progress=progress,
                                     path=Path(tmp) / DEFAULT_STUDY_FILE, cache_dir=cache_dir)
    from .._shared.output import check_output_path

    path = check_output_path(path, what="path")
    meta_path = path.with_name(path.name.split(".")[0] + "_meta.csv")
    params = _params(**dict(DEFAULT_STUDY))
    key = study_key(params)
    current = False
    if path.is_file() and meta_path.is_file() and not force:
        meta = pd.read_csv(meta_path, dtype=str, keep_default_na=False)
        current = dict(zip(meta["name"], meta["value"], strict=False)).get("key") == key
    if current:
        df = pd.read_csv(path)
    else:
        kw = {k: v for k, v in params.items() if k not in ("n_maps", "queries_per_map")}
        df = sweep(params["n_maps"], params["queries_per_map"], executor=executor, workers=workers,
                   progress=progress, resume=not force, cache_dir=cache_dir, **kw)
        df = _write_rows(df, path)
        rows = [("key", key), ("safenav", __version__)] + [(k, json.dumps(v)) for k, v in params.items()]
        pd.DataFrame(rows, columns=["name", "value"]).to_csv(meta_path, index=False)
    df.attrs.update(params=params, key=key)
    return df


#: Parameters of the metric robot study (:func:`robot_study`): TurtleBot3 on 0.05 m cells.
ROBOT_STUDY = dict(n_maps=200, queries_per_map=5, shape=(100, 100), density=0.1, resolution_m=0.05,
                   margin_m=0.05, sigmas_m=(0.0, 0.02, 0.05), n_samples=32, seed=1)


def robot_study(robots=None, *, n_maps=ROBOT_STUDY["n_maps"], queries_per_map=ROBOT_STUDY["queries_per_map"],
                shape=ROBOT_STUDY["shape"], density=ROBOT_STUDY["density"],
                resolution_m=ROBOT_STUDY["resolution_m"], margin_m=ROBOT_STUDY["margin_m"],
                sigmas_m=ROBOT_STUDY["sigmas_m"], n_samples=ROBOT_STUDY["n_samples"],
                seed=ROBOT_STUDY["seed"], executor=None, workers=None, progress=True):
    """Real robot sizes in metres: Euclidean inflation by radius plus margin against the paper's rings.

    One sweep on maps of ``resolution_m`` metres per cell plans, for every
    robot, the classical path, ``k`` rings for ``k = 1 ..
    ceil((r + margin) / resolution)`` and Euclidean inflation by the radius
    alone and by the radius plus ``margin_m`` (what a Nav2 costmap's
    inscribed/inflation radius does), and follows each path with that
    robot under lateral noise ``sigmas_m``.

    Parameters
    ----------
    robots : sequence of DiscRobot, optional
        Default TurtleBot3 Burger (0.105 m) and Waffle (0.22 m).
    n_maps, queries_per_map, shape, density, n_samples, seed, executor, workers, progress
        As for :func:`sweep` (``shape`` in cells).
    resolution_m, margin_m : float
        Metres per cell; safety margin added to the radius.
    sigmas_m : sequence of float
        Lateral tracking noise in metres.

    Returns
    -------
    (pandas.DataFrame, pandas.DataFrame)
        The sweep rows, and the table of :func:`safenav.study.stats.robot_table`.

    Raises
    ------
    TypeError
        For robots that are not DiscRobots, or another argument of the wrong type.
    InvalidOptionError
        For a value out of range (checked before any map is drawn).

    Examples
    --------
    >>> import warnings
    >>> import safenav as sn
    >>> with warnings.catch_warnings():  # it runs the deprecated sweep (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df, table = robot_study([sn.DiscRobot(radius_m=0.1, name="small")], n_maps=2, queries_per_map=1,
    ...                             shape=(24, 24), resolution_m=0.1, sigmas_m=(0.0,), n_samples=4,
    ...                             executor="serial", progress=False)
    >>> table["setting"].tolist()
    ['classical', 'rings_1', 'rings_2', 'euclid_r', 'euclid_r+margin']
    >>> robot_study(["TurtleBot3"])
    Traceback (most recent call last):
    ...
    TypeError: robots must hold safenav.DiscRobot objects, got str
    """
    from ..safety.robot import TURTLEBOT3_BURGER, TURTLEBOT3_WAFFLE, DiscRobot
    from .stats import robot_table

    if robots is None:
        robots = (TURTLEBOT3_BURGER, TURTLEBOT3_WAFFLE)
    else:
        if isinstance(robots, DiscRobot) or not hasattr(robots, "__iter__"):
            raise TypeError(f"robots must be a sequence of safenav.DiscRobot, got {type(robots).__name__}")
        robots = tuple(robots)
        bad = [rb for rb in robots if not isinstance(rb, DiscRobot)]
        if bad:
            raise TypeError(f"robots must hold safenav.DiscRobot objects, got {type(bad[0]).__name__}")
        if not robots:
            raise InvalidOptionError("robots must hold at least one DiscRobot")
    res = check_number(resolution_m, "resolution_m", strict=True)
    margin = check_number(margin_m, "margin_m")
    sig = check_numbers(sigmas_m, "sigmas_m", zero=True)
    shape = check_shape(shape)
    r_cells = [round(rb.radius_m / res, 9) if rb.radius_m is not None else rb.radius_cells for rb in robots]
    infl = sorted({round(r + margin / res, 9) for r in r_cells} | set(r_cells))
    top = math.ceil(max(infl) - 1e-9)
    df = sweep(n_maps, queries_per_map, shape=shape, density=density, layers=range(top + 1),
               cc_layers=(), radii_cells=infl, soft=(), robot_radii_cells=r_cells,
               sigmas_cells=[round(s / res, 9) for s in sig], n_samples=n_samples,
               min_distance=min(shape) / 2, tie_breaks=True, seed=seed, executor=executor,
               workers=workers, progress=progress)
    return df, robot_table(df, robots=robots, resolution_m=res, margin_m=margin, sigmas_m=sig)


def reproduce_tables(*, progress=True, directory=None, executor=None, workers=None):
    """Recompute every committed study table in ``data/`` from scratch, deterministically.

    Runs :data:`safenav.study.config.DEFAULT_CONFIG` with
    :func:`safenav.study.execute.run_study` and writes the rows and the derived
    tables with :func:`safenav.study.execute.write_study` (see :data:`TABLES`).
    Two runs write identical bytes, whatever the executor.

    Parameters
    ----------
    progress : bool
        Show a progress bar.
    directory : path-like
        The folder to write into (required; ``safenav reproduce`` passes
        the checkout's ``safenav/study/data/``).
    executor, workers
        As for :func:`safenav.study.execute.run_study`.

    Returns
    -------
    list of pathlib.Path
        The files written, in the order of :data:`TABLES`.

    Raises
    ------
    TypeError, InvalidOptionError
        For a missing or unwritable directory, or another argument of the wrong type or value:
        all checked before the study runs.

    Examples
    --------
    The default study takes minutes; here a tiny stand-in for
    :data:`~safenav.study.config.DEFAULT_CONFIG`:

    >>> import tempfile
    >>> from unittest import mock
    >>> from safenav.study import config
    >>> tiny = config.StudyConfig(families=(config.MapFamily("random", 24, 0.2),), maps_per_family=1,
    ...                           queries_per_map=1, regimes=("open",), robot_radii_cells=(0.5,),
    ...                           sigmas_cells=(0.0, 0.2), n_samples=4)
    >>> with tempfile.TemporaryDirectory() as tmp, mock.patch.object(config, "DEFAULT_CONFIG", tiny):
    ...     paths = reproduce_tables(directory=tmp, executor="serial", progress=False)
    ...     [p.name for p in paths] == list(TABLES)
    True
    >>> reproduce_tables()
    Traceback (most recent call last):
    ...
    TypeError: reproduce_tables() needs directory= (it writes nothing by default; ...)
    """
    from .._shared.output import check_output_path
    from . import config
    from .execute import run_study, write_study

    if directory is None:
        raise TypeError("reproduce_tables() needs directory= (it writes nothing by default; "
                        "safenav reproduce passes the checkout's safenav/study/data/)")
    directory = check_output_path(directory, folder=True, what="directory")
    progress = check_flag(progress, "progress")
    check_executor(executor)
    if workers is not None:
        check_int(workers, "workers", 1)
    df = run_study(config.DEFAULT_CONFIG, executor=executor, workers=workers, progress=progress)
    return write_study(df, Path(directory))
