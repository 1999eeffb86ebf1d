"""Run a :class:`~safenav.study.config.StudyConfig` on an executor and write its tables.

:func:`run_study` splits the maps into chunks, runs
:func:`safenav.study.compute.chunk_rows` on them (in this process, a process
pool, or any ``concurrent.futures.Executor`` such as a dask
``client.get_executor()``) and assembles the rows in family, map order, so
the result does not depend on where the chunks ran.  :func:`write_study`
writes the rows and every derived table byte-reproducibly (full-precision
floats, gzip without a timestamp).

Examples
--------
>>> from safenav.study.config import StudyConfig, MapFamily
>>> c = StudyConfig(families=(MapFamily("random", 24, 0.2),), maps_per_family=2, queries_per_map=1,
...                 regimes=("open",), n_samples=4)
>>> df = run_study(c, executor="serial")
>>> df["map_id"].nunique(), df.attrs["key"] == c.key(df.attrs["version"])
(2, True)
"""

import io
import json
import os
from concurrent.futures import ProcessPoolExecutor, as_completed

import pandas as pd

from ..errors import InvalidOptionError
from ._checks import check_executor, check_flag, check_frame, check_int, check_path

__all__ = ["STUDY_TABLES", "default_workers", "read_study", "read_table", "run_study", "write_study"]

#: Files written by :func:`write_study` (the rows, the metadata, then the derived tables).
STUDY_TABLES = ("study_rows.csv.gz", "study_meta.json", "study_selection.csv", "study_outcomes.csv",
                "study_compare.csv", "study_pareto.csv", "study_best.csv")


def default_workers():
    """Worker processes a sweep uses by default: several when more than one core is free.

    Free cores are ``len(os.sched_getaffinity(0))`` minus the 1-minute load
    average.  More than one free: that many processes rounded (at least 2,
    at most the cores); otherwise 1 (the sweep runs in this process).

    Examples
    --------
    >>> n = default_workers()
    >>> isinstance(n, int) and 1 <= n <= (os.cpu_count() or 1)
    True
    """
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        n = os.cpu_count() or 1
    try:
        busy = os.getloadavg()[0]
    except OSError:  # pragma: no cover
        busy = 0.0
    free = n - busy
    return min(n, max(2, round(free))) if free > 1 and n > 1 else 1


def run_study(config, *, executor=None, workers=None, chunk_size=5, progress=False):
    """All rows of ``config``: one per map x regime x setting x query.

    Parameters
    ----------
    config : StudyConfig
    executor : concurrent.futures.Executor or "serial" or None
        None: a process pool of ``workers`` processes when there are more than
        two chunks and more than one worker, else this process.
    workers : int, optional
        Default :func:`default_workers`.
    chunk_size : int
        Maps per task.
    progress : bool
        A tqdm bar over chunks.

    Returns
    -------
    pandas.DataFrame
        ``attrs``: ``config`` (its dict), ``key``, ``version``, ``merged`` (settings
        merged because they block identical cells).

    Raises
    ------
    TypeError
        For a config that is not a StudyConfig, or workers, chunk_size or progress of the wrong type.
    InvalidOptionError
        For an unknown executor, or workers or chunk_size below 1 (before any map is drawn).

    Examples
    --------
    >>> from safenav.study.config import StudyConfig, MapFamily
    >>> c = StudyConfig(families=(MapFamily("random", 24, 0.2),), maps_per_family=2, queries_per_map=1,
    ...                 regimes=("open",), n_samples=4)
    >>> df = run_study(c, executor="serial")
    >>> df["map_id"].tolist()[:1], df["setting"].iloc[0], df.attrs["key"] == c.key(df.attrs["version"])
    ([0], 'classical', True)
    >>> run_study(c, chunk_size=0)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: chunk_size must be a whole number >= 1, got 0
    """
    from .. import __version__
    from .compute import chunk_rows
    from .config import StudyConfig
    from .methods import equivalences, settings

    if not isinstance(config, StudyConfig):
        raise TypeError(f"run_study needs a StudyConfig, got {type(config).__name__}")
    executor = check_executor(executor)
    workers = default_workers() if workers is None else check_int(workers, "workers", 1)
    chunk_size = check_int(chunk_size, "chunk_size", 1)
    progress = check_flag(progress, "progress")
    tasks = [(f, m) for f in range(len(config.families)) for m in range(config.maps_per_family)]
    chunks = [tuple(tasks[i:i + chunk_size]) for i in range(0, len(tasks), max(1, int(chunk_size)))]
    from tqdm.auto import tqdm

    results = {}
    own = None
    with tqdm(total=len(chunks), disable=not progress, unit="chunk", desc=f"study {len(tasks)} maps") as bar:
        try:
            if executor is None and len(chunks) > 2 and workers > 1:
                executor = own = ProcessPoolExecutor(max_workers=workers)
            if executor is None or isinstance(executor, str):
                for c in chunks:
                    results[c] = chunk_rows(config, c)
                    bar.update(1)
            else:
                futures = {executor.submit(chunk_rows, config, c): c for c in chunks}
                try:
                    for f in as_completed(futures):
                        results[futures[f]] = f.result()
                        bar.update(1)
                except BaseException:
                    for f in futures:
                        f.cancel()
                    raise
        finally:
            if own is not None:
                own.shutdown(cancel_futures=True)
    df = pd.concat([pd.DataFrame(results[c]) for c in chunks], ignore_index=True)
    for col in ("found", "corner_cutting"):
        df[col] = df[col].astype(bool)
    df.attrs.update(config=config.to_dict(), key=config.key(__version__), version=__version__,
                    merged=settings(config)[1], equivalent=equivalences(config))
    return df


def _write_csv(frame, path):
    tmp = path.with_name(path.name + ".tmp")
    comp = {"method": "gzip", "mtime": 0} if path.suffix == ".gz" else None
    frame.to_csv(tmp, index=False, compression=comp, lineterminator="\n")
    os.replace(tmp, path)
    return path


def _read_bytes(name, directory):
    if not isinstance(name, str):
        raise TypeError(f"name must be the file name (str) of a study table, one of {STUDY_TABLES}, "
                        f"got {type(name).__name__}")
    if name not in STUDY_TABLES:
        raise InvalidOptionError(f"no study table {name!r}; the tables are {', '.join(STUDY_TABLES)}")
    if directory is None:
        from .._shared.resources import read_data_bytes

        return read_data_bytes("safenav.study", name)
    path = check_path(directory, "directory") / name
    if not path.is_file():
        raise InvalidOptionError(f"directory {directory}: no study table {name} there (write_study writes them)")
    return path.read_bytes()


def read_table(name, directory=None):
    """One study table (a name of :data:`STUDY_TABLES` other than the metadata) as a DataFrame.

    Without ``directory`` it is the table shipped in the package
    (``safenav/study/data/``, written by :func:`safenav.study.reproduce_tables`
    in a checkout), so this works from an installed wheel in any folder.

    Examples
    --------
    >>> read_table("study_outcomes.csv").shape[0] > 0
    True
    >>> read_table("study_summary.csv")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: no study table 'study_summary.csv'; the tables are study_rows.csv.gz, ...
    """
    if name == STUDY_TABLES[1]:
        raise InvalidOptionError(f"{name} is the metadata, not a table: read_study() puts it in attrs")
    raw = _read_bytes(name, directory)
    return pd.read_csv(io.BytesIO(raw), compression="gzip" if name.endswith(".gz") else None)


def read_study(directory=None):
    """The rows (``study_rows.csv.gz``) with their metadata in ``attrs``.

    Without ``directory``: the committed rows shipped in the package;
    with it, the files :func:`write_study` wrote there.

    Examples
    --------
    >>> df = read_study()
    >>> len(df) > 0, sorted(df.attrs)[:2]
    (True, ['config', 'equivalent'])
    """
    if directory is not None:
        check_path(directory, "directory")
    df = read_table(STUDY_TABLES[0], directory)
    df.attrs.update(json.loads(_read_bytes(STUDY_TABLES[1], directory).decode("utf-8")))
    return df


_META = ("config", "key", "version", "merged", "equivalent")


def write_study(df, directory):
    """Write the rows of :func:`run_study` and every derived table into ``directory``; return the paths.

    Parameters
    ----------
    df : pandas.DataFrame
        The rows of :func:`run_study` (with their ``attrs``).
    directory : str or os.PathLike
        The folder to write into (created when only its last part is missing).

    Returns
    -------
    list of pathlib.Path
        The files of :data:`STUDY_TABLES`, in that order.

    Raises
    ------
    TypeError
        For rows that are not a DataFrame, or a directory that is not a path.
    InvalidOptionError
        For rows that are not those of :func:`run_study` (columns or metadata missing), or a
        directory that cannot be written (checked before anything is written).

    Examples
    --------
    >>> import tempfile
    >>> from safenav.study.config import StudyConfig, MapFamily
    >>> c = StudyConfig(families=(MapFamily("random", 24, 0.2),), maps_per_family=1, queries_per_map=1,
    ...                 regimes=("open",), sigmas_cells=(0.0, 0.2), n_samples=4)
    >>> rows = run_study(c, executor="serial")
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     paths = write_study(rows, tmp)
    ...     [p.name for p in paths] == list(STUDY_TABLES), read_study(tmp).attrs["key"] == rows.attrs["key"]
    (True, True)
    """
    from .._shared.output import check_output_path
    from . import outcomes
    from .compute import base_columns

    check_frame(df, "df", base_columns(), what="study rows (run_study)")
    missing = [k for k in _META if k not in df.attrs]
    if missing:
        raise InvalidOptionError(f"df lacks the metadata {missing} in attrs: write the rows run_study returns")
    d = check_output_path(directory, folder=True, what="directory")
    d.mkdir(parents=True, exist_ok=True)
    out = [_write_csv(df, d / STUDY_TABLES[0])]
    meta = {k: df.attrs[k] for k in _META}
    tmp = d / (STUDY_TABLES[1] + ".tmp")
    tmp.write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, d / STUDY_TABLES[1])
    out.append(d / STUDY_TABLES[1])
    rows = pd.read_csv(out[0])  # derived tables from the rows as read back: fresh and committed agree
    rows.attrs.update(meta)
    cells = outcomes.outcome_table(rows)
    tables = (outcomes.selection_table(rows), cells, outcomes.compare_table(rows),
              outcomes.pareto_table(cells), outcomes.best_table(cells))
    for name, table in zip(STUDY_TABLES[2:], tables, strict=True):
        out.append(_write_csv(table, d / name))
    return out
