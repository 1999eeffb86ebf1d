"""One map of the safety-method study: plan every query with every setting, follow every path.

:func:`map_rows` is the unit of work of :func:`safenav.study.run.run_study`;
it depends only on the configuration and ``(family, map)``, so the rows do not
depend on the executor or the chunking.  One row per regime x query x
setting; the robot columns are ``p_s0_r<r>`` (0/1: the robot of radius r
touches or hits an obstacle following the path exactly; contact is a
collision) and ``p_<noise>_s<sigma>_r<r>`` (the share of ``n_samples`` noisy
runs that collide, full precision).  ``length_ratio`` is against the
classical (bare-grid, shortest) length of the same query.  The noisy runs are
*common random numbers* per query: every path of a query reads the same
standard normals (its first ``n - 2`` columns), so settings that return the
same path have the same runs, and the noise models share them too.

Examples
--------
>>> from safenav.study.config import StudyConfig, MapFamily
>>> c = StudyConfig(families=(MapFamily("random", 24, 0.2),), maps_per_family=1, queries_per_map=1,
...                 regimes=("open",), n_samples=4)
>>> rows = map_rows(c, 0, 0)
>>> rows["setting"][:2].tolist(), bool(rows["found"][0]), float(rows["length_ratio"][0])
(['classical', 'widest_shortest'], True, 1.0)
"""

import math

import numpy as np

__all__ = ["base_columns", "chunk_rows", "map_rows", "p_column"]

_BASE = ("family", "family_index", "map_id", "regime", "query_id", "setting", "method", "param", "param2",
         "robot_cells", "corner_cutting", "start_r", "start_c", "goal_r", "goal_c", "found", "reason",
         "length", "length_ratio", "min_clearance", "body_clearance", "redraws", "duplicates")


def base_columns():
    """The columns of a study table before the robot columns (:func:`p_column`)."""
    return _BASE


def p_column(sigma_cells, radius_cells, noise=None):
    """Name of a collision column: ``p_s0_r<r>`` for sigma 0, else ``p_<noise>_s<sigma>_r<r>``.

    >>> p_column(0, 0.5), p_column(0.2, 1, "ar1")
    ('p_s0_r0.5', 'p_ar1_s0.2_r1')
    """
    r = f"{float(radius_cells):g}"
    if float(sigma_cells) == 0:
        return f"p_s0_r{r}"
    return f"p_{noise}_s{float(sigma_cells):g}_r{r}"


def _p_columns(config):
    cols = [p_column(0, r) for r in config.robot_radii_cells]
    for noise in config.noise_models:
        cols += [p_column(s, r, noise) for s in config.sigmas_cells if s > 0 for r in config.robot_radii_cells]
    return cols


def _common_normals(ss_mc, paths, owner, n_queries, n_samples):
    """Standard normals for the paths, common to every path of one query: query ``q`` has one
    ``(n_samples, longest - 2)`` draw from child ``q`` of ``ss_mc``, and each of its paths uses the
    first ``n - 2`` columns (so settings that return the same path get the same noisy runs).
    """
    longest = np.zeros(n_queries, np.int64)
    for p, q in zip(paths, owner, strict=True):
        longest[q] = max(longest[q], len(p))
    draws = [np.random.Generator(np.random.PCG64(c)).standard_normal((n_samples, max(int(n) - 2, 0)))
             for c, n in zip(ss_mc.spawn(n_queries), longest, strict=True)]
    blocks = [draws[q][:, :max(len(p) - 2, 0)].ravel() for p, q in zip(paths, owner, strict=True)]
    return np.concatenate(blocks) if blocks else np.zeros(0)


def map_rows(config, family_index, map_index, *, setting_list=None):
    """The rows of one map: a dict of equal-length arrays (regime, then setting, then query).

    Parameters
    ----------
    config : StudyConfig
    family_index, map_index : int
    setting_list : list of Setting, optional
        Default :func:`safenav.study.methods.settings` of ``config``.

    Returns
    -------
    dict of ndarray
    """
    from ..maps.inflation import obstacle_distance
    from ..planning.search import Planner
    from ..safety.montecarlo import path_statistics
    from ..safety.robot import CONTACT_TOL
    from .families import draw_map
    from .methods import _graph, planning_inputs, settings, widest_shortest_path
    from .noise import ar1_normals

    sets = settings(config)[0] if setting_list is None else setting_list
    fam = config.families[family_index]
    grid, queries, record, ss_mc = draw_map(config, family_index, map_index)
    d_euc = obstacle_distance(grid, metric="euclidean")
    graph = _graph(~grid.occupied)
    planners = []
    for s in sets:
        if s.method == "widest_shortest":
            planners.append(None)
            continue
        g, w = planning_inputs(grid, s, config, d_euc)
        planners.append((Planner(g, weights=w, corner_cutting=s.corner_cutting, method="astar"), g.virtual))
    rows = {c: [] for c in _BASE}
    paths, at, owner = [], [], []
    row = 0
    for ri, regime in enumerate(config.regimes):
        qs = queries[regime]
        base = {}
        for s, pl in zip(sets, planners, strict=True):
            for qi, (a, b) in enumerate(qs):
                found, reason, length, path = False, "no_path", math.nan, None
                if pl is None:
                    res = widest_shortest_path(grid, a, b, clearance=d_euc, graph=graph)
                    if res is not None:
                        path, length = res[0], res[1]
                else:
                    planner, virtual = pl
                    if virtual[a] or virtual[b]:
                        reason = "endpoint_in_zone"
                    else:
                        plan = planner.plan(a, b)
                        reason = plan.reason
                        if plan.found:
                            path, length = np.asarray(plan.path), float(plan.length)
                if path is not None:
                    found, reason = True, "found"
                    paths.append(path)
                    at.append(row)
                    owner.append(ri * config.queries_per_map + qi)
                if s.method == "classical":
                    base[qi] = length
                vals = (fam.name, family_index, map_index, regime, qi, s.name, s.method, s.param, s.param2,
                        s.robot_cells, s.corner_cutting, a[0], a[1], b[0], b[1], found, reason, length,
                        length / base[qi] if found else math.nan, math.nan, math.nan, record["redraws"],
                        record[f"duplicates_{regime}"])
                for c, v in zip(_BASE, vals, strict=True):
                    rows[c].append(v)
                row += 1
    n_rows = row
    sig = config.sigmas_cells
    radii = np.asarray(config.robot_radii_cells)
    limits = radii + CONTACT_TOL
    z = _common_normals(ss_mc, paths, owner, len(config.regimes) * config.queries_per_map, config.n_samples)
    if not any(s > 0 for s in sig):  # path_statistics reads no normals then
        z = z[:0]
    out = {c: np.asarray(v) for c, v in rows.items()}
    at = np.asarray(at, dtype=np.int64)
    pcols = {}
    for noise in config.noise_models:
        # no noisy sigma: path_statistics reads no normals, so there are none to correlate
        zz = z if noise == "independent" or not len(z) else ar1_normals(z, paths, n_samples=config.n_samples,
                                                                        length_cells=config.ar1_length_cells)
        st = path_statistics(grid.occupied, d_euc, paths, zz, sigmas_cells=sig, limits=limits,
                             n_samples=config.n_samples, contact_tol=CONTACT_TOL)
        if "min_clearance" not in pcols:
            for col, vals in (("min_clearance", st.min_clearance), ("body_clearance", st.body)):
                full = np.full(n_rows, math.nan)
                full[at] = vals
                out[col] = full
            pcols["min_clearance"] = True
        for i, s in enumerate(sig):
            for j, r in enumerate(radii):
                name = p_column(s, r, noise)
                if name in out:
                    continue
                full = np.full(n_rows, math.nan)
                full[at] = st.collided[:, i * len(radii) + j]
                out[name] = full
    return {c: out[c] for c in (*_BASE, *_p_columns(config))}


def chunk_rows(config, tasks):
    """Rows of several ``(family_index, map_index)`` maps, concatenated (cheap to pickle)."""
    parts = [map_rows(config, f, m) for f, m in tasks]
    return {key: np.concatenate([part[key] for part in parts]) for key in parts[0]}
