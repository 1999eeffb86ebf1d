"""Statistics of the random-map study: summaries, paired comparisons, the verdict.

Every collision rate here is **given a path was found**: a setting that
closes a passage has no path there, hence no collision, and a rate over all
queries would count that as safety.  So comparisons are *paired*: they use
only the queries that every compared setting solves, and the share of
queries each setting closes is reported beside them.

A reduction is the ratio ``1 - mean(p_setting) / mean(p_baseline)`` over
the paired queries, with a 95% percentile bootstrap interval that resamples
whole *maps* (the five queries of a map are not independent), never a ratio
of two interval bounds.  The baseline is the classical path; because which
of several equally short paths A* returns is a tie-breaking accident, the
classical baseline is also given as the range between the clearance-seeking
(``classical_far``, best case) and clearance-avoiding (``classical_near``,
worst case) tie-breaks, and the verdict uses the **best case** (the hardest
baseline to beat).

Examples
--------
>>> import safenav as sn
>>> from safenav.study import stats as study_stats
>>> import warnings
>>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
...     warnings.simplefilter("ignore", FutureWarning)
...     df = sn.study.sweep(4, 2, layers=(0, 1), cc_layers=(), radii_cells=(), soft=(), n_samples=8,
...               robot_radii_cells=(0.5,), sigmas_cells=(0.0, 0.2), progress=False, executor="serial")
>>> t = study_stats.sensitivity_table(df, n_boot=50)
>>> set(t["verdict"]) <= {"fails", "holds", "no collisions to reduce", "undecided"}, len(t)
(True, 2)
"""

import math

import numpy as np
import pandas as pd

from ..errors import InvalidOptionError, check_choice
from ..safety.robot import wilson_interval
from ._checks import check_frame, check_int, check_names, check_number, check_numbers
from .maps import pcoll_column

__all__ = [
    "PAIRED_METHODS",
    "RULES",
    "TARGET",
    "paired_table",
    "reduction",
    "robot_table",
    "sensitivity_table",
    "summarize",
    "verdict_sentence",
]

#: The paper's claim: collisions reduced by 98%.
TARGET = 0.98
#: Settings compared on common queries by :func:`paired_table` (those present in the sweep).
PAIRED_METHODS = ("classical", "classical_far", "classical_near", "classical_cc", "rings_1",
                  "rings_1_cc", "radius_1", "radius_1.5", "soft_0.5", "soft_1", "soft_2")
#: The move rules of :func:`sensitivity_table` (its ``rule`` column).
RULES = ("no corner cutting", "corner cutting")
_EPS = 1e-9
#: What the tables below read of a sweep (besides its ``pcoll_s<sigma>_r<r>`` columns).
_PAIRED = ("method", "family", "found", "reason", "map_id", "query_id")
_SUMMARY = ("method", "family", "k", "param", "corner_cutting", "found", "reason", "length_ratio",
            "min_clearance", "body_clearance", "expanded", "max_safe_k", "max_safe_k_cc", "max_safe_radius")
_SWEEP = "a sweep (safenav.study.sweep)"


def _sweep(df, columns):
    check_frame(df, "df", columns, what=_SWEEP)
    _axes(df)
    return df


def _target(target):
    return check_number(target, "target", strict=True, hi=1.0)


def _probabilities(values, name):
    a = np.asarray(values)
    if a.dtype.kind not in "biuf":
        raise TypeError(f"{name} must be an array of probabilities, got {type(values).__name__} of dtype {a.dtype}")
    a = a.astype(float)
    if a.ndim not in (1, 2):
        raise InvalidOptionError(f"{name} must have shape (n,) or (n, m), got {a.shape}")
    bad = a[~((a >= 0) & (a <= 1))]  # also nan
    if bad.size:
        raise InvalidOptionError(f"{name} must hold probabilities in [0, 1], got {float(bad.flat[0])!r}")
    return a


def _params(df):
    return df.attrs.get("params", {})


def _axes(df):
    """(sigmas, radii) of the pcoll columns, as floats, in column order."""
    sig, rad = [], []
    for c in df.columns:
        if isinstance(c, str) and c.startswith("pcoll_s"):
            try:
                s, r = c[len("pcoll_s"):].split("_r")
                sig.append(float(s))
                rad.append(float(r))
            except ValueError:
                raise InvalidOptionError(f"column {c!r} is not a collision column pcoll_s<sigma>_r<r> "
                                         "of a sweep") from None
    return sorted(set(sig)), sorted(set(rad))


def _closes(d, soft_inscribed):
    fam, k, param = d["family"].iloc[0], d["k"].iloc[0], d["param"].iloc[0]
    if fam in ("classical", "rings", "tie_break"):
        return d["max_safe_k"] < k
    if fam == "corner_cutting":
        return d["max_safe_k_cc"] < k
    if fam == "radius":
        return d["max_safe_radius"] <= param + _EPS
    return d["max_safe_radius"] <= soft_inscribed + _EPS


def summarize(df, *, sigma_cells=0.2):
    """Publication table of a sweep: one row per setting.

    Parameters
    ----------
    df : pandas.DataFrame
        A :func:`safenav.sweep` (or :func:`safenav.study.run_default_study`) result.
    sigma_cells : float
        The noise level of the ``pcoll_r<r>`` columns.

    Returns
    -------
    pandas.DataFrame
        Per setting, in sweep order: ``n`` queries; ``success``,
        ``endpoint_in_zone`` and ``no_path`` rates (they sum to 1);
        ``closes``, the share of queries whose bottleneck the setting exceeds;
        quartiles of ``length_ratio`` and ``min_clearance`` (cells, centre to
        centre) and the median ``body_clearance`` (cells, path polyline to
        obstacle square) over found paths; per robot radius ``r``:
        ``collision_r<r>``, the share of found paths on which the robot
        touches or hits an obstacle without noise, and ``pcoll_r<r>``, the
        mean collision probability under ``sigma_cells`` noise over found
        paths, each with a Wilson 95% interval (``_lo``, ``_hi``; for
        ``pcoll`` each path counts as one trial, which is conservative);
        median ``expanded``.  These rates are *given a path was found* and
        over each setting's own queries: compare settings with
        :func:`paired_table`.

    Examples
    --------
    >>> import safenav as sn
    >>> import warnings
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sn.study.sweep(3, 2, layers=(0, 1), cc_layers=(), radii_cells=(), soft=(), tie_breaks=False,
    ...               robot_radii_cells=(0.75,), sigmas_cells=(0, 0.2), n_samples=8,
    ...               progress=False, executor="serial")
    >>> t = summarize(df)
    >>> t["method"].tolist(), float(t.loc[0, "success"])
    (['classical', 'rings_1'], 1.0)
    """
    _sweep(df, _SUMMARY)
    check_number(sigma_cells, "sigma_cells")
    sigmas, radii = _axes(df)
    inscribed = _params(df).get("soft_inscribed_cells", 0.5)
    rows = []
    for name in dict.fromkeys(df["method"]):
        d = df[df["method"] == name]
        ok = d[d["found"].astype(bool)]
        row = dict(method=name, family=d["family"].iloc[0], k=d["k"].iloc[0], param=d["param"].iloc[0],
                   corner_cutting=bool(d["corner_cutting"].iloc[0]), n=len(d),
                   success=float(d["found"].astype(bool).mean()),
                   endpoint_in_zone=float((d["reason"] == "endpoint_in_zone").mean()),
                   no_path=float((d["reason"] == "no_path").mean()),
                   closes=float(_closes(d, inscribed).mean()))
        for col in ("length_ratio", "min_clearance"):
            q = ok[col].quantile([0.25, 0.5, 0.75]).to_numpy() if len(ok) else [math.nan] * 3
            row.update({f"{col}_q25": float(q[0]), f"{col}_median": float(q[1]), f"{col}_q75": float(q[2])})
        row["body_clearance_median"] = float(ok["body_clearance"].median()) if len(ok) else math.nan
        m = len(ok)
        for r in radii:
            lab = f"{r:g}"
            if 0.0 in sigmas:
                hits = float(ok[pcoll_column(0, r)].sum())
                lo, hi = wilson_interval(hits, m)
                row.update({f"collision_r{lab}": hits / m if m else math.nan,
                            f"collision_r{lab}_lo": lo, f"collision_r{lab}_hi": hi})
            if sigma_cells in sigmas and sigma_cells > 0:
                mean = float(ok[pcoll_column(sigma_cells, r)].mean()) if m else math.nan
                lo, hi = wilson_interval(mean * m, m) if m else (math.nan, math.nan)
                row.update({f"pcoll_r{lab}": mean, f"pcoll_r{lab}_lo": lo, f"pcoll_r{lab}_hi": hi})
        row["expanded_median"] = float(ok["expanded"].median()) if m else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


# ------------------------------------------------------------- bootstrap
def _boot(map_ids, n_boot, seed):
    """Map index of every row and the (n_boot, n_maps) multinomial resampling counts."""
    maps, index = np.unique(np.asarray(map_ids), return_inverse=True)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(int(seed))))
    counts = rng.multinomial(len(maps), np.full(len(maps), 1.0 / len(maps)), size=int(n_boot))
    return index, len(maps), counts.astype(float)


def _per_map(values, index, n_maps):
    """Sum of each column of ``values`` (rows x cols) per map."""
    values = np.asarray(values, dtype=float).reshape(len(index), -1)
    out = np.zeros((n_maps, values.shape[1]))
    np.add.at(out, index, values)
    return out


def reduction(p_setting, p_base, map_ids, *, n_boot=2000, seed=0):
    """``1 - mean(p_setting) / mean(p_base)`` on paired queries, with a map-clustered bootstrap CI.

    Parameters
    ----------
    p_setting, p_base : array_like, shape (n,) or (n, m)
        Collision probabilities of the same ``n`` queries (columns: several
        (sigma, r) cells at once).
    map_ids : array_like, shape (n,)
        The map of each query: the bootstrap resamples maps with replacement.
    n_boot, seed : int

    Returns
    -------
    (estimate, lo, hi) : ndarrays of shape (m,)
        ``nan`` where the baseline never collides.

    Raises
    ------
    TypeError
        For probabilities or map ids that are not numbers, or n_boot or seed not an int.
    InvalidOptionError
        For probabilities outside [0, 1], shapes that differ, no query at all, or n_boot < 1.

    Examples
    --------
    >>> est, lo, hi = reduction([0.0, 0.1, 0.0, 0.1], [1.0, 0.9, 0.8, 1.0], [0, 0, 1, 1], n_boot=200)
    >>> round(float(est[0]), 4), bool(lo[0] <= est[0] <= hi[0])
    (0.9459, True)
    """
    a = _probabilities(p_setting, "p_setting")
    b = _probabilities(p_base, "p_base")
    if a.shape != b.shape:
        raise InvalidOptionError(f"p_setting and p_base must have the same shape, got {a.shape} and {b.shape}")
    ids = np.asarray(map_ids)
    if ids.dtype.kind not in "biufU":
        raise TypeError(f"map_ids must be a sequence of map ids, got {type(map_ids).__name__} of dtype {ids.dtype}")
    if ids.ndim != 1 or len(ids) != len(a):
        raise InvalidOptionError(f"map_ids must name the map of each of the {len(a)} queries, got {len(ids)} ids")
    if not len(a):
        raise InvalidOptionError("no queries: p_setting and p_base are empty")
    check_int(n_boot, "n_boot", 1)
    check_int(seed, "seed")
    if a.ndim == 1:
        a, b = a[:, None], b[:, None]
    index, n_maps, counts = _boot(map_ids, n_boot, seed)
    sa, sb = _per_map(a, index, n_maps), _per_map(b, index, n_maps)
    with np.errstate(invalid="ignore", divide="ignore"):
        est = np.where(sb.sum(0) > 0, 1.0 - sa.sum(0) / sb.sum(0), np.nan)
        ba, bb = counts @ sa, counts @ sb
        boot = np.where(bb > 0, 1.0 - ba / np.where(bb > 0, bb, 1.0), np.nan)
    lo = np.full(est.shape, np.nan)
    hi = np.full(est.shape, np.nan)
    for j in range(est.shape[0]):
        col = boot[:, j][np.isfinite(boot[:, j])]
        if np.isfinite(est[j]) and len(col):
            lo[j], hi[j] = np.percentile(col, [2.5, 97.5])
    return est, lo, hi


def _wide(df, methods):
    """Per query (map_id, query_id) the found flag and pcoll block of each method."""
    key = ["map_id", "query_id"]
    out = {}
    for m in methods:
        d = df[df["method"] == m].sort_values(key, kind="stable")
        out[m] = d.reset_index(drop=True)
    return out


def _verdict(base, lo, hi, target):
    if not (base > 0):
        return "no collisions to reduce"
    if lo >= target:
        return "holds"
    if hi < target:
        return "fails"
    return "undecided"


def paired_table(df, *, methods=PAIRED_METHODS, sigma_cells=0.2, n_boot=2000, seed=0):
    """Every setting of ``methods`` on the queries all of them solve, against the classical range.

    Returns
    -------
    pandas.DataFrame
        One row per setting and robot radius: ``n_paired`` (queries every
        compared setting solves) and ``paired_share``; the setting's own
        ``success`` and ``closed`` (no path: passage closed) over all
        queries; on the paired queries, ``p`` (mean collision probability
        given a path was found, noise ``sigma_cells``), the classical
        baseline ``p_classical`` with its tie-break range ``p_classical_best``
        / ``p_classical_worst``, and ``reduction`` (against the returned
        classical path) and ``reduction_vs_best`` with map-clustered
        bootstrap 95% intervals.

    Raises
    ------
    TypeError
        For a table that is not a DataFrame, methods that are not a sequence of str, or a
        number of the wrong type.
    InvalidOptionError
        For a table that is not a sweep, no method of ``methods`` in it, a noise level it does
        not have, or n_boot < 1.

    Examples
    --------
    >>> import warnings
    >>> from safenav.study.run import sweep
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(3, 2, layers=(0, 1), cc_layers=(), radii_cells=(1.5,), soft=(), robot_radii_cells=(0.5,),
    ...                sigmas_cells=(0.0, 0.2), n_samples=8, executor="serial", progress=False)
    >>> t = paired_table(df, n_boot=50)
    >>> t["method"].tolist()
    ['classical', 'classical_far', 'classical_near', 'rings_1', 'radius_1.5']
    >>> bool((t["n_paired"] <= t["n_queries"]).all()), float(t["paired_share"].max()) <= 1.0
    (True, True)
    >>> paired_table(df, sigma_cells=0.3)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: no noise sigma_cells=0.3 in the sweep: it has [0.0, 0.2]
    """
    _sweep(df, _PAIRED)
    names = check_names(methods, "methods")
    methods = [m for m in names if m in set(df["method"])]
    if not methods:
        raise InvalidOptionError(f"none of methods {names} is in the sweep; it has {sorted(set(df['method']))}")
    sigmas, radii = _axes(df)
    if check_number(sigma_cells, "sigma_cells") not in sigmas:
        raise InvalidOptionError(f"no noise sigma_cells={sigma_cells!r} in the sweep: it has {sigmas}")
    check_int(n_boot, "n_boot", 1)
    check_int(seed, "seed")
    w = _wide(df, methods)
    first = w[methods[0]]
    solved = np.logical_and.reduce([w[m]["found"].to_numpy(bool) for m in methods])
    maps = first["map_id"].to_numpy()[solved]
    cols = [pcoll_column(sigma_cells, r) for r in radii]
    base = {b: w[b][cols].to_numpy(float)[solved] if b in w else None
            for b in ("classical", "classical_far", "classical_near")}
    rows = []
    for m in methods:
        d = w[m]
        p = d[cols].to_numpy(float)[solved]
        est, lo, hi = reduction(p, base["classical"], maps, n_boot=n_boot, seed=seed)
        best = base["classical_far"] if base["classical_far"] is not None else base["classical"]
        est_b, lo_b, hi_b = reduction(p, best, maps, n_boot=n_boot, seed=seed)
        for j, r in enumerate(radii):
            rows.append(dict(
                method=m, family=d["family"].iloc[0], sigma_cells=sigma_cells, radius_cells=r,
                n_queries=len(d), n_paired=int(solved.sum()), paired_share=float(solved.mean()),
                success=float(d["found"].mean()), closed=float((d["reason"] == "no_path").mean()),
                p=float(p[:, j].mean()), p_classical=float(base["classical"][:, j].mean()),
                p_classical_best=float(best[:, j].mean()),
                p_classical_worst=float((base["classical_near"] if base["classical_near"] is not None
                                         else base["classical"])[:, j].mean()),
                reduction=est[j], reduction_lo=lo[j], reduction_hi=hi[j],
                reduction_vs_best=est_b[j], reduction_vs_best_lo=lo_b[j], reduction_vs_best_hi=hi_b[j]))
    return pd.DataFrame(rows)


def sensitivity_table(df, *, n_boot=1000, seed=0, target=TARGET):
    """The sigma x r x k sweep: where a >= 98% reduction holds and where it fails.

    For each move rule (without and with corner cutting), ring count ``k``,
    noise ``sigma`` and robot radius ``r``: the queries ``k`` rings still
    solve (``n_paired``; ``closed`` is the share they close), the mean
    collision probability given a path of the ring path (``p_rings``) and of
    the classical path on the same queries (``p_classical``, with the
    tie-break range ``p_classical_best`` .. ``p_classical_worst`` when the
    sweep has it), the reductions against the returned and the best-case
    classical path with map-clustered bootstrap 95% intervals, and
    ``verdict``: ``"holds"`` when the best-case reduction's lower bound is
    at least ``target``, ``"fails"`` when its upper bound is below,
    ``"undecided"`` in between, ``"no collisions to reduce"`` when even the
    classical path never collides.

    Raises
    ------
    TypeError
        For a table that is not a DataFrame, or a number of the wrong type.
    InvalidOptionError
        For a table that is not a sweep, n_boot < 1, or a target outside (0, 1].

    Examples
    --------
    >>> import warnings
    >>> from safenav.study.run import sweep
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(3, 2, layers=(0, 1, 2), cc_layers=(), radii_cells=(), soft=(), robot_radii_cells=(0.5,),
    ...                sigmas_cells=(0.0, 0.2), n_samples=8, executor="serial", progress=False)
    >>> t = sensitivity_table(df, n_boot=50)
    >>> t[["k", "sigma_cells"]].values.tolist()
    [[1.0, 0.0], [1.0, 0.2], [2.0, 0.0], [2.0, 0.2]]
    >>> set(t["verdict"]) <= {"holds", "fails", "undecided", "no collisions to reduce"}
    True
    """
    _sweep(df, (*_PAIRED, "k"))
    check_int(n_boot, "n_boot", 1)
    check_int(seed, "seed")
    _target(target)
    sigmas, radii = _axes(df)
    cols = [pcoll_column(s, r) for s in sigmas for r in radii]
    have = set(df["method"])
    rows = []
    for rule, suffix, base_name in (("no corner cutting", "", "classical"),
                                    ("corner cutting", "_cc", "classical_cc")):
        if base_name not in have:
            continue
        ks = sorted(int(k) for k in df.loc[df["family"] == ("rings" if not suffix else "corner_cutting"), "k"]
                    .unique() if k > 0)
        names = [base_name] + ([] if suffix else [b for b in ("classical_far", "classical_near") if b in have])
        for k in ks:
            m = f"rings_{k}{suffix}"
            w = _wide(df, [*names, m])
            solved = w[m]["found"].to_numpy(bool) & w[base_name]["found"].to_numpy(bool)
            maps = w[m]["map_id"].to_numpy()[solved]
            pk = w[m][cols].to_numpy(float)[solved]
            pb = w[base_name][cols].to_numpy(float)[solved]
            pbest = w["classical_far"][cols].to_numpy(float)[solved] if "classical_far" in w else pb
            pworst = w["classical_near"][cols].to_numpy(float)[solved] if "classical_near" in w else pb
            est, lo, hi = reduction(pk, pb, maps, n_boot=n_boot, seed=seed)
            eb, lb, hb = reduction(pk, pbest, maps, n_boot=n_boot, seed=seed)
            for j, (s, r) in enumerate((s, r) for s in sigmas for r in radii):
                rows.append(dict(
                    rule=rule, k=k, sigma_cells=s, radius_cells=r, n_queries=len(w[m]),
                    n_paired=int(solved.sum()), closed=float((w[m]["reason"] == "no_path").mean()),
                    p_rings=float(pk[:, j].mean()), p_classical=float(pb[:, j].mean()),
                    p_classical_best=float(pbest[:, j].mean()), p_classical_worst=float(pworst[:, j].mean()),
                    reduction=est[j], reduction_lo=lo[j], reduction_hi=hi[j],
                    reduction_vs_best=eb[j], reduction_vs_best_lo=lb[j], reduction_vs_best_hi=hb[j],
                    verdict=_verdict(float(pbest[:, j].mean()), lb[j], hb[j], target)))
    return pd.DataFrame(rows)


def verdict_sentence(table, *, rule="no corner cutting", target=TARGET):
    """One sentence summarising :func:`sensitivity_table`: where the reduction holds and fails.

    Examples
    --------
    >>> t = pd.DataFrame(dict(rule="no corner cutting", k=[1, 1], sigma_cells=[0.1, 0.5],
    ...                       radius_cells=[0.5, 0.5], verdict=["holds", "fails"], closed=0.06))
    >>> verdict_sentence(t)  # doctest: +NORMALIZE_WHITESPACE
    'A >= 98% reduction holds in 1 of 2 (sigma, r, k) cells that have collisions to reduce
    and fails in 1; it holds for k = 1 up to sigma = 0.1 cells at r = 0.5 cells.'
    >>> verdict_sentence(t, rule="cutting corners")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: rule must be one of ('no corner cutting', ...), got 'cutting corners'
    """
    check_frame(table, "table", ("rule", "verdict", "k", "radius_cells", "sigma_cells"),
                what="a sensitivity table (sensitivity_table)")
    check_choice(rule, RULES, "rule")
    _target(target)
    t = table[table["rule"] == rule]
    live = t[t["verdict"] != "no collisions to reduce"]
    holds = live[live["verdict"] == "holds"]
    fails = live[live["verdict"] == "fails"]
    parts = []
    for (k, r), g in holds.groupby(["k", "radius_cells"]):
        parts.append(f"k = {k:g} up to sigma = {g['sigma_cells'].max():g} cells at r = {r:g} cells")
    text = (f"A >= {100 * target:.0f}% reduction holds in {len(holds)} of {len(live)} (sigma, r, k) cells "
            f"that have collisions to reduce and fails in {len(fails)}")
    if parts:
        text += "; it holds for " + "; ".join(parts[:6]) + ("; ..." if len(parts) > 6 else "")
    return text + "."


def robot_table(df, *, robots, resolution_m, margin_m, sigmas_m, n_boot=1000, seed=0):
    """The metric robot study (:func:`safenav.study.robot_study`), one row per robot x setting x noise.

    Columns: ``robot``, ``radius_m``, ``setting`` (``classical``, ``rings_<k>``
    with its clearance ``k * resolution`` in metres, ``euclid_r`` = inflation
    by the radius, ``euclid_r+margin``), ``inflation_m``, ``sigma_m``,
    ``success``, ``closed``, ``length_ratio_median``, ``body_gap_median_m``
    (body clearance minus the radius, over found paths), ``p`` (collision
    probability given a path was found), and on the same queries the
    classical path's ``p_classical`` and best-case ``p_classical_best``, the
    reduction against the latter with a map-clustered bootstrap interval,
    and the verdict against 98%.

    Raises
    ------
    TypeError
        For a table that is not a DataFrame, robots that are not DiscRobots, or a number of the
        wrong type.
    InvalidOptionError
        For a table without the settings or noise columns the robots need (not the sweep of
        :func:`safenav.study.robot_study` for them), or a value out of range.

    Examples
    --------
    >>> import warnings
    >>> import safenav as sn
    >>> from safenav.study.run import robot_study
    >>> robot = sn.DiscRobot(radius_m=0.1, name="small")
    >>> with warnings.catch_warnings():  # robot_study runs the deprecated sweep (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df, _ = robot_study([robot], n_maps=2, queries_per_map=1, shape=(24, 24), resolution_m=0.1,
    ...                         sigmas_m=(0.0,), n_samples=4, executor="serial", progress=False)
    >>> t = robot_table(df, robots=[robot], resolution_m=0.1, margin_m=0.05, sigmas_m=(0.0,), n_boot=50)
    >>> t["setting"].tolist(), t["inflation_m"].round(3).tolist()
    (['classical', 'rings_1', 'rings_2', 'euclid_r', 'euclid_r+margin'], [0.0, 0.1, 0.2, 0.1, 0.15])
    >>> robot_table(df, robots=[robot], resolution_m=0.05, margin_m=0.05, sigmas_m=(0.0,))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: df lacks the settings ['rings_3', 'radius_2', 'radius_3'] that ...
    """
    from ..safety.robot import DiscRobot

    check_frame(df, "df", (*_PAIRED, "length_ratio", "body_clearance"), what=_SWEEP)
    if isinstance(robots, DiscRobot) or isinstance(robots, str) or not hasattr(robots, "__iter__"):
        raise TypeError(f"robots must be a sequence of safenav.DiscRobot, got {type(robots).__name__}")
    robots = tuple(robots)
    if not all(isinstance(rb, DiscRobot) for rb in robots):
        raise TypeError(f"robots must hold safenav.DiscRobot objects, got {[type(rb).__name__ for rb in robots]}")
    check_number(resolution_m, "resolution_m", strict=True)
    check_number(margin_m, "margin_m")
    check_numbers(sigmas_m, "sigmas_m", zero=True)
    check_int(n_boot, "n_boot", 1)
    check_int(seed, "seed")
    need_methods, need_cols = {"classical", "classical_far"}, set()
    for rb in robots:  # the settings and columns the loop below reads, named before it runs
        r = round(rb.radius_m / resolution_m, 9) if rb.radius_m is not None else rb.radius_cells
        top = math.ceil(r + margin_m / resolution_m - 1e-9)
        need_methods |= {f"rings_{k}" for k in range(1, top + 1)}
        need_methods |= {f"radius_{r:g}", f"radius_{round(r + margin_m / resolution_m, 9):g}"}
        need_cols |= {pcoll_column(round(sig_m / resolution_m, 9), r) for sig_m in sigmas_m}
    have = set(df["method"])
    missing = sorted(need_methods - have, key=lambda m: (len(m), m))
    if missing:
        raise InvalidOptionError(f"df lacks the settings {missing} that these robots need: pass the sweep of "
                                 "robot_study for the same robots, resolution_m and margin_m")
    missing = sorted(need_cols - set(df.columns))
    if missing:
        raise InvalidOptionError(f"df lacks the columns {missing}: it has no such noise or robot radius")
    rows = []
    for rb in robots:
        r = round(rb.radius_m / resolution_m, 9) if rb.radius_m is not None else rb.radius_cells
        settings = [("classical", "classical", 0.0)]
        top = math.ceil(r + margin_m / resolution_m - 1e-9)
        settings += [(f"rings_{k}", f"rings_{k}", k * resolution_m) for k in range(1, top + 1)]
        settings += [("euclid_r", f"radius_{r:g}", r * resolution_m),
                     ("euclid_r+margin", f"radius_{round(r + margin_m / resolution_m, 9):g}",
                      r * resolution_m + margin_m)]
        for sig_m in sigmas_m:
            col = pcoll_column(round(sig_m / resolution_m, 9), r)
            w = _wide(df, ["classical", "classical_far"] + [m for _, m, _ in settings])
            for label, m, infl in settings:
                d = w[m]
                solved = d["found"].to_numpy(bool)
                maps = d["map_id"].to_numpy()[solved]
                p = d[col].to_numpy(float)[solved]
                pc = w["classical"][col].to_numpy(float)[solved]
                pb = w["classical_far"][col].to_numpy(float)[solved]
                est, lo, hi = reduction(p, pb, maps, n_boot=n_boot, seed=seed)
                ok = d[solved]
                rows.append(dict(
                    robot=rb.name or f"r = {rb.radius_m:g} m", radius_m=rb.radius_m, setting=label,
                    inflation_m=infl, sigma_m=sig_m, n_queries=len(d), success=float(solved.mean()),
                    closed=float((d["reason"] == "no_path").mean()),
                    length_ratio_median=float(ok["length_ratio"].median()) if len(ok) else math.nan,
                    body_gap_median_m=float((ok["body_clearance"].median() - r) * resolution_m)
                    if len(ok) else math.nan,
                    p=float(p.mean()) if len(p) else math.nan,
                    p_classical=float(pc.mean()) if len(pc) else math.nan,
                    p_classical_best=float(pb.mean()) if len(pb) else math.nan,
                    reduction_vs_best=est[0], reduction_vs_best_lo=lo[0], reduction_vs_best_hi=hi[0],
                    verdict=_verdict(float(pb.mean()) if len(pb) else 0.0, lo[0], hi[0], TARGET)
                    if label != "classical" else ""))
    return pd.DataFrame(rows)
