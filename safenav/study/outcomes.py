"""Mission-level outcomes of the study, with intervals that can be wrong, and the verdict's tables.

A *cell* is one family x regime x setting x robot radius r x noise model x
sigma (``noise = "geometry"`` for sigma = 0: the robot follows the path
exactly, so a collision is decided by geometry, not by chance).  Per query,
``safe = found * (1 - p)`` where ``p`` is the share of the noisy runs that
collide; *safe arrival* is its mean over the cell's queries (a closed query
counts as a failed mission, not as safety).

Intervals
    The queries of one map are not independent.  For a cell with both safe and
    unsafe queries the interval is Wilson's with the effective size ``N /
    deff``, ``deff = max(1, V_map / V_binomial)`` (``V_map`` the map-clustered
    variance of the mean, ``V_binomial = theta (1 - theta) / N``).  A cell with
    no unsafe (or no safe) query has no variance to measure: its bound is the
    exact Clopper-Pearson bound on ``N / deff_pool`` trials, ``deff_pool`` the
    largest design effect measured in its family and regime (the queries per map
    when there is none).  ``lo``/``hi`` are per-cell 95% intervals;
    ``lo_sim``/``hi_sim`` are Bonferroni-simultaneous 95% intervals over every
    cell of the table (``n_cells`` of them).
Comparisons (:func:`compare_table`)
    Paired on the same queries: the difference in safe arrival against a
    baseline, with a map-clustered (cluster-robust) standard error and
    Holm-adjusted p-values over all comparisons of the table; and the
    reduction of mission failure ``1 - fail / fail_baseline`` with a
    map-clustered bootstrap interval (given only when at least 99% of the
    resamples have a baseline failure; when the setting has no failure at all,
    the percentile interval would be [1, 1], so the exact bound ``1 - U / f_b``
    is given instead, ``U = 1 - 0.025 ** (1 / maps)`` counting each map as one
    trial and ``f_b`` the baseline's failure rate).  A comparison whose baseline fails on fewer
    than :data:`MIN_BASELINE_FAILURES` queries reads "too few failures to judge".

Examples
--------
>>> import numpy as np
>>> wilson(0.5, 100), round(clopper_pearson_lower(0, 50, 0.05), 4)
((0.4038, 0.5962), 0.9418)
"""

import math

import numpy as np
import pandas as pd
from scipy import stats as sps

from ..errors import InvalidOptionError, check_choice
from ._checks import check_frame, check_names

__all__ = [
    "MIN_BASELINE_FAILURES",
    "best_table",
    "clopper_pearson_lower",
    "compare_table",
    "design_effect",
    "long_outcomes",
    "outcome_table",
    "pareto_table",
    "selection_table",
    "wilson",
]

#: A comparison needs at least this many queries on which the baseline fails (closed or collided).
MIN_BASELINE_FAILURES = 10
_KEYS = ["family", "regime", "setting", "method", "param", "param2", "radius_cells", "noise", "sigma_cells"]
#: The columns of the study's rows that the outcomes read (besides the ``p_...`` collision columns).
_ROW_COLUMNS = ("family", "regime", "map_id", "query_id", "setting", "method", "param", "param2",
                "robot_cells", "found", "length_ratio", "body_clearance")
_BOOT = 500


def wilson(theta, n, *, z=1.959963984540054):
    """Wilson interval of a proportion ``theta`` from ``n`` (effective) trials, rounded to 4 places."""
    if n <= 0:
        return (0.0, 1.0)
    d = 1 + z * z / n
    c = (theta + z * z / (2 * n)) / d
    h = z * math.sqrt(theta * (1 - theta) / n + z * z / (4 * n * n)) / d
    return (round(max(0.0, c - h), 4), round(min(1.0, c + h), 4))


def clopper_pearson_lower(failures, n, alpha):
    """Exact one-sided lower bound of a success probability: ``n - failures`` successes in ``n`` trials.

    >>> round(clopper_pearson_lower(0, 100, 0.05), 4)   # (0.05) ** (1 / 100)
    0.9705
    """
    if n <= 0:
        return 0.0
    k = n - failures
    return 0.0 if k <= 0 else float(sps.beta.ppf(alpha, k, failures + 1))


def design_effect(y, clusters):
    """Map-clustered variance of the mean of ``y`` over its binomial variance (at least 1).

    Examples
    --------
    Perfectly clustered 0/1 data (every map all 0 or all 1) has the cluster size as design effect:

    >>> y = np.repeat([0.0, 1.0] * 10, 5)
    >>> round(design_effect(y, np.repeat(np.arange(20), 5)), 2)   # 5 * 20 / 19
    5.26
    """
    y = np.asarray(y, float)
    _, inv = np.unique(clusters, return_inverse=True)
    theta = y.mean()
    n = y.size
    if theta <= 0 or theta >= 1:
        return math.nan
    tot = np.bincount(inv, weights=y)
    cnt = np.bincount(inv).astype(float)
    m = tot.size
    v_map = m / max(m - 1, 1) * float(((tot - theta * cnt) ** 2).sum()) / n ** 2
    return float(max(1.0, v_map / (theta * (1 - theta) / n)))


def _p_columns(df):
    out = []
    for c in df.columns:
        if not (isinstance(c, str) and c.startswith("p_")):
            continue
        parts = c.split("_")
        try:
            if parts[1] == "s0" and len(parts) == 3 and parts[2][:1] == "r":
                out.append((c, "geometry", 0.0, float(parts[2][1:])))
            elif len(parts) == 4 and parts[2][:1] == "s" and parts[3][:1] == "r":
                out.append((c, parts[1], float(parts[2][1:]), float(parts[3][1:])))
            else:
                raise ValueError(c)
        except (IndexError, ValueError):
            raise InvalidOptionError(f"column {c!r} is not a collision column p_s0_r<r> or "
                                     "p_<noise>_s<sigma>_r<r> of the study's rows") from None
    return out


def _rows(df):
    """The study's rows (:func:`safenav.study.run_study`), checked: the columns read, one p column."""
    check_frame(df, "df", _ROW_COLUMNS, what="study rows (run_study)")
    if not _p_columns(df):
        raise InvalidOptionError("df has no collision column p_s0_r<r> or p_<noise>_s<sigma>_r<r>: "
                                 "it is not a table of study rows (run_study)")
    return df


def long_outcomes(df):
    """One row per query x robot x noise x sigma: ``found``, ``p``, ``safe`` and the query's keys.

    Robot-specific settings (``cspace``, ``nav2``) appear only with their own robot.
    """
    base = list(_ROW_COLUMNS)
    _rows(df)
    parts = []
    for col, noise, sigma, r in _p_columns(df):
        sub = df[base].copy()
        keep = sub["robot_cells"].isna() | np.isclose(sub["robot_cells"], r)
        sub = sub[keep]
        sub["radius_cells"] = r
        sub["noise"] = noise
        sub["sigma_cells"] = sigma
        p = df.loc[keep, col].to_numpy(float)
        sub["p"] = np.where(sub["found"].to_numpy(), p, 0.0)
        sub["safe"] = np.where(sub["found"].to_numpy(), 1.0 - p, 0.0)
        parts.append(sub)
    out = pd.concat(parts, ignore_index=True)
    out["param2"] = out["param2"].fillna(-1.0)
    return out


def _clustered(long, keys, value):
    """Per group of ``keys``: mean of ``value`` and its map-clustered variance sum (sum over maps of
    (total - mean * count) ** 2), vectorised.
    """
    pm = long.groupby([*keys, "map_id"], sort=False)[value].agg(["sum", "count"]).reset_index()
    g = pm.groupby(keys, sort=False).agg(tot=("sum", "sum"), n=("count", "sum"), maps=("map_id", "size"))
    pm = pm.merge((g["tot"] / g["n"]).rename("mean").reset_index(), on=keys)
    pm["sq"] = (pm["sum"] - pm["mean"] * pm["count"]) ** 2
    g["sq"] = pm.groupby(keys, sort=False)["sq"].sum()
    return g


def outcome_table(df):
    """One row per cell: the mission-level outcomes and their intervals (see the module docstring).

    Parameters
    ----------
    df : pandas.DataFrame
        The study's rows (:func:`safenav.study.run_study` or :func:`safenav.study.read_study`).

    Returns
    -------
    pandas.DataFrame
        Per family x regime x setting x robot radius x noise x sigma: ``safe_arrival``, ``closed``,
        ``collision_given_found``, length and gap statistics, ``deff``, ``lo``/``hi`` and
        ``lo_sim``/``hi_sim``.

    Raises
    ------
    TypeError
        For rows that are not a DataFrame.
    InvalidOptionError
        For a table that is not the study's rows (a column read here is missing).

    Examples
    --------
    >>> from safenav.study.config import StudyConfig, MapFamily
    >>> from safenav.study.execute import run_study
    >>> c = StudyConfig(families=(MapFamily("random", 24, 0.2),), maps_per_family=2, queries_per_map=1,
    ...                 regimes=("open",), sigmas_cells=(0.0,), robot_radii_cells=(0.5,), n_samples=4)
    >>> cells = outcome_table(run_study(c, executor="serial"))
    >>> row = cells[cells["setting"] == "classical"].iloc[0]
    >>> row["noise"], int(row["n_queries"]), bool(row["lo"] <= row["safe_arrival"] <= row["hi"])
    ('geometry', 2, True)
    """
    long = long_outcomes(df)
    long["unsafe"] = long["safe"] < 1
    long["collided"] = long["p"] > 0
    long["gap"] = long["body_clearance"] - long["radius_cells"]
    grp = long.groupby(_KEYS, sort=False)
    cells = grp.agg(n_queries=("safe", "size"), n_maps=("map_id", "nunique"), safe_arrival=("safe", "mean"),
                    unsafe_queries=("unsafe", "sum"), found=("found", "mean"), p_sum=("p", "sum"),
                    found_n=("found", "sum"), collided_queries=("collided", "sum"),
                    length_ratio_mean=("length_ratio", "mean"), length_ratio_median=("length_ratio", "median"),
                    length_ratio_max=("length_ratio", "max"), body_gap_median=("gap", "median"),
                    body_gap_min=("gap", "min"))
    cells["length_ratio_p90"] = grp["length_ratio"].quantile(0.9)
    cells["length_ratio_p99"] = grp["length_ratio"].quantile(0.99)
    cells["closed"] = 1.0 - cells.pop("found")
    cells["collision_given_found"] = cells.pop("p_sum") / cells.pop("found_n").replace(0, np.nan)
    cl = _clustered(long, _KEYS, "safe")
    th, n, m = cells["safe_arrival"], cells["n_queries"], cl["maps"]
    v_map = m / np.maximum(m - 1, 1) * cl["sq"] / n ** 2
    v_bin = th * (1 - th) / n
    inner = (th > 0) & (th < 1)
    cells["deff"] = np.where(inner, np.maximum(1.0, v_map / v_bin.where(inner, 1.0)), np.nan)
    cells = cells.reset_index()
    k = len(cells)
    pool = cells.groupby(["family", "regime"])["deff"].max()
    z1 = sps.norm.ppf(0.975)
    zs = sps.norm.ppf(1 - 0.025 / k)
    lo, hi, lo_s, hi_s, method = [], [], [], [], []
    per_map = (cells["n_queries"] / cells["n_maps"]).to_numpy()
    fams, regs = cells["family"].to_numpy(), cells["regime"].to_numpy()
    for i, (th, n, de) in enumerate(zip(cells["safe_arrival"], cells["n_queries"], cells["deff"], strict=True)):
        if math.isfinite(de):
            a, b = wilson(th, n / de, z=z1)
            a2, b2 = wilson(th, n / de, z=zs)
            method.append("wilson/deff")
        else:
            dp = pool.get((fams[i], regs[i]), math.nan)
            dp = per_map[i] if not math.isfinite(dp) else dp
            ne = max(1, math.floor(n / dp))
            c1, c2 = round(clopper_pearson_lower(0, ne, 0.025), 4), round(clopper_pearson_lower(0, ne, 0.025 / k), 4)
            (a, b), (a2, b2) = ((c1, 1.0), (c2, 1.0)) if th >= 1 else ((0.0, round(1 - c1, 4)), (0.0, round(1 - c2, 4)))
            method.append("clopper-pearson/pooled deff")
        lo.append(a)
        hi.append(b)
        lo_s.append(a2)
        hi_s.append(b2)
    cells["lo"], cells["hi"], cells["lo_sim"], cells["hi_sim"] = lo, hi, lo_s, hi_s
    cells["interval"] = method
    cells["n_cells"] = k
    cells["kind"] = np.where(cells["sigma_cells"] == 0, "geometry", "noisy")
    return cells


def _holm(p):
    p = np.asarray(p, float)
    out = np.full(p.shape, np.nan)
    ok = np.flatnonzero(np.isfinite(p))
    order = ok[np.argsort(p[ok], kind="stable")]
    m = order.size
    running = 0.0
    for i, j in enumerate(order):
        running = max(running, min(1.0, (m - i) * p[j]))
        out[j] = running
    return out


def compare_table(df, *, baselines=("classical", "cspace")):
    """Paired comparisons of every setting against each baseline, cell by cell (module docstring).

    The ``cspace`` baseline of a robot is its C-space without margin (``param`` 0).

    Parameters
    ----------
    df : pandas.DataFrame
        The study's rows (:func:`safenav.study.run_study` or :func:`safenav.study.read_study`).
    baselines : sequence of str
        Methods of :data:`safenav.study.methods.METHODS` to compare against (those absent from
        the rows are skipped).

    Returns
    -------
    pandas.DataFrame
        One row per setting, baseline and cell: ``diff`` with its interval, ``p_value`` and
        ``p_holm``, ``failure_reduction`` with its interval, ``verdict``.

    Raises
    ------
    TypeError
        For rows that are not a DataFrame, or baselines that are not a sequence of str.
    InvalidOptionError
        For a table that is not the study's rows, or an unknown baseline method.

    Examples
    --------
    >>> from safenav.study.config import StudyConfig, MapFamily
    >>> from safenav.study.execute import run_study
    >>> c = StudyConfig(families=(MapFamily("random", 24, 0.2),), maps_per_family=2, queries_per_map=1,
    ...                 regimes=("open",), sigmas_cells=(0.0,), robot_radii_cells=(0.5,), n_samples=4)
    >>> rows = run_study(c, executor="serial")
    >>> t = compare_table(rows, baselines=("classical",))
    >>> sorted(set(t["baseline"])), set(t["verdict"])
    (['classical'], {'too few failures to judge'})
    >>> compare_table(rows, baselines=("clasical",))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: baselines must be one of ('classical', ...), got 'clasical'
    """
    from .methods import METHODS

    for base in check_names(baselines, "baselines"):
        check_choice(base, METHODS, "baselines")
    long = long_outcomes(df)
    key = ["family", "regime", "radius_cells", "noise", "sigma_cells"]
    gk = [*key, "setting", "method", "param", "param2"]
    q = ["map_id", "query_id"]
    z = 1.959963984540054
    parts = []
    rng = np.random.default_rng(20101)
    for base in baselines:
        sel = long["method"] == base
        if base == "cspace":
            sel &= long["param"] == 0
        if not sel.any():
            continue
        b = long.loc[sel, key + q + ["safe"]].rename(columns={"safe": "safe_base"})
        m = long[~sel].merge(b, on=key + q, how="inner")
        m["d"] = m["safe"] - m["safe_base"]
        m["fail_b"] = 1 - m["safe_base"]
        m["fail_m"] = 1 - m["safe"]
        m["bad_b"] = m["fail_b"] > 0
        pm = m.groupby([*gk, "map_id"], sort=False).agg(d=("d", "sum"), n=("d", "size"), fb=("fail_b", "sum"),
                                                         fm=("fail_m", "sum"), bad=("bad_b", "sum"),
                                                         sa=("safe", "sum"), sb=("safe_base", "sum"))
        g = pm.groupby(level=list(range(len(gk))), sort=False).agg(
            d=("d", "sum"), n=("n", "sum"), fb=("fb", "sum"), fm=("fm", "sum"), bad=("bad", "sum"),
            sa=("sa", "sum"), sb=("sb", "sum"), maps=("n", "size"))
        mean = g["d"] / g["n"]
        pm = pm.join(mean.rename("mean"))
        sq = ((pm["d"] - pm["mean"] * pm["n"]) ** 2).groupby(level=list(range(len(gk))), sort=False).sum()
        se = np.sqrt(g["maps"] / np.maximum(g["maps"] - 1, 1) * sq) / g["n"]
        t = pd.DataFrame(index=g.index)
        t["baseline"] = base
        t["n_queries"], t["n_maps"] = g["n"], g["maps"]
        t["safe_arrival"], t["safe_arrival_base"] = g["sa"] / g["n"], g["sb"] / g["n"]
        t["diff"], t["diff_lo"], t["diff_hi"] = mean, mean - z * se, mean + z * se
        with np.errstate(divide="ignore", invalid="ignore"):
            pv = 2 * sps.norm.sf(np.abs(mean) / se)
        t["p_value"] = np.where(se > 0, pv, np.where(mean == 0, 1.0, 0.0))
        t["baseline_failures"] = g["bad"].astype(int)
        t["failure_reduction"] = np.where(g["fb"] > 0, 1 - g["fm"] / g["fb"].where(g["fb"] > 0, 1), np.nan)
        # map-clustered bootstrap of the failure reduction: one weight matrix per set of maps
        fb = pm["fb"].unstack("map_id", fill_value=0.0).reindex(g.index)
        fm = pm["fm"].unstack("map_id", fill_value=0.0).reindex(g.index)
        nm = fb.shape[1]
        w = rng.multinomial(nm, np.full(nm, 1 / nm), size=_BOOT).astype(float)
        present = pm["n"].unstack("map_id", fill_value=0).reindex(g.index).to_numpy() > 0
        lo_r, hi_r = np.full(len(g), np.nan), np.full(len(g), np.nan)
        for fam_maps in np.unique(present, axis=0):  # groups on the same maps share their resamples
            rows = np.flatnonzero((present == fam_maps).all(axis=1))
            cols = np.flatnonzero(fam_maps)
            k = cols.size
            wk = rng.multinomial(k, np.full(k, 1 / k), size=_BOOT).astype(float) if k != nm else w
            bb = wk @ fb.to_numpy()[np.ix_(rows, cols)].T
            bm = wk @ fm.to_numpy()[np.ix_(rows, cols)].T
            ok = bb > 0
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.where(ok, 1 - bm / np.where(ok, bb, 1), np.nan)
            valid = ok.mean(axis=0) >= 0.99  # resamples without a baseline failure are not dropped silently
            qs = np.full((2, rows.size), np.nan)
            fine = np.isfinite(r).any(axis=0)
            if k > 1 and fine.any():
                qs[:, fine] = np.nanquantile(r[:, fine], [0.025, 0.975], axis=0)
            lo_r[rows] = np.where(valid, qs[0], np.nan)
            hi_r[rows] = np.where(valid, qs[1], np.nan)
        # a setting with no failure in the cell: the percentile bootstrap degenerates to [1, 1]; use the
        # exact bound instead, each map one trial (the worst design effect), against the baseline's rate
        none = (g["fm"] == 0).to_numpy() & (g["fb"] > 0).to_numpy()
        upper = 1 - 0.025 ** (1 / g["maps"].to_numpy(float))
        rate_b = (g["fb"] / g["n"]).to_numpy()
        with np.errstate(divide="ignore", invalid="ignore"):
            lo_r = np.where(none, 1 - upper / rate_b, lo_r)
        hi_r = np.where(none, 1.0, hi_r)
        t["reduction_lo"], t["reduction_hi"] = lo_r, hi_r
        t["reduction_interval"] = np.where(none, "exact: no failure, each map one trial",
                                           np.where(np.isnan(lo_r), "none", "map bootstrap"))
        parts.append(t.reset_index())
    if not parts:
        return pd.DataFrame()
    t = pd.concat(parts, ignore_index=True)
    t["p_holm"] = _holm(t["p_value"])
    verdict = np.where(t["p_holm"] < 0.05, np.where(t["diff"] > 0, "safer", "less safe"), "no difference shown")
    verdict = np.where(t["baseline_failures"] < MIN_BASELINE_FAILURES, "too few failures to judge", verdict)
    t["verdict"] = verdict
    t["kind"] = np.where(t["sigma_cells"] == 0, "geometry", "noisy")
    return t


def pareto_table(cells):
    """Per family x regime x r x noise x sigma, every setting with its length price and whether it is on
    the Pareto front of safe arrival (higher is better) against price (``length_ratio_mean - 1``,
    lower is better); baselines included.
    """
    t = cells[[*_KEYS, "safe_arrival", "lo", "hi", "closed", "length_ratio_mean", "length_ratio_p90"]].copy()
    t["price"] = t["length_ratio_mean"] - 1
    t["safe_per_length"] = t["safe_arrival"] / t["length_ratio_mean"]
    front = np.zeros(len(t), bool)
    key = ["family", "regime", "radius_cells", "noise", "sigma_cells"]
    for _, g in t.groupby(key, sort=False):
        sa, pr = g["safe_arrival"].to_numpy(), g["price"].fillna(np.inf).to_numpy()
        for i, idx in enumerate(g.index):
            dom = ((sa >= sa[i]) & (pr <= pr[i]) & ((sa > sa[i]) | (pr < pr[i]))).any()
            front[t.index.get_loc(idx)] = not dom
    t["pareto"] = front
    return t


def best_table(cells):
    """Per method and family x regime x r x noise x sigma: the parameter with the highest safe arrival
    (ties: the lower length price), its outcomes and interval.
    """
    t = cells.copy()
    t = t.sort_values(["safe_arrival", "length_ratio_mean"], ascending=[False, True], kind="stable")
    key = ["family", "regime", "radius_cells", "noise", "sigma_cells", "method"]
    best = t.groupby(key, sort=False).head(1)
    cols = [*key, "setting", "param", "param2", "safe_arrival", "lo", "hi", "closed", "collision_given_found",
            "length_ratio_mean", "length_ratio_p90", "body_gap_median"]
    return best[cols].sort_values(key, kind="stable").reset_index(drop=True)


def selection_table(df):
    """Every selection rule and what it removed, per family (maps redrawn, duplicate queries dropped)."""
    per_map = df.groupby(["family", "map_id"], sort=False).first()
    rows = []
    for fam, g in per_map.groupby(level=0, sort=False):
        rows.append(dict(family=fam, maps=len(g), maps_redrawn=int(g["redraws"].sum()),
                         maps_with_a_redraw=int((g["redraws"] > 0).sum())))
    t = pd.DataFrame(rows)
    d = df.groupby(["family", "regime", "map_id"], sort=False)["duplicates"].first()
    dup = d.groupby(level=[0, 1]).sum().unstack()
    for regime in dup.columns:
        t[f"duplicates_dropped_{regime}"] = t["family"].map(dup[regime]).astype(int)
    q = df[df["setting"] == "classical"].groupby(["family", "regime"]).size().unstack()
    for regime in q.columns:
        t[f"queries_{regime}"] = t["family"].map(q[regime]).astype(int)
    return t
