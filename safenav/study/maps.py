"""One map of the random-map study: its draw, its settings, and its rows.

:func:`map_rows` is the unit of work of :func:`safenav.study.sweep` (which
validates the parameters, runs chunks of maps through :func:`chunk_rows` on
an executor, caches them and assembles the DataFrame); the settings and the
columns are described in :mod:`safenav.study`.  Each map depends only on
``(seed, map_id)`` (:func:`draw_map`), so the rows do not depend on the
executor or the chunking.

Examples
--------
>>> from safenav import study
>>> import warnings
>>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
...     warnings.simplefilter("ignore", FutureWarning)
...     p = study.sweep(1, 1, layers=(0,), cc_layers=(), radii_cells=(), soft=(), tie_breaks=False,
...                 executor="serial", progress=False).attrs["params"]
>>> rows = map_rows(p, 0)
>>> rows["method"].tolist(), bool(rows["found"][0])
(['classical'], True)
"""

import math
import time

import numpy as np

from ..errors import InvalidOptionError, InvalidQueryError
from ._checks import check_int, check_number, check_params

__all__ = ["COLUMNS", "chunk_rows", "draw_map", "map_rows", "pcoll_column", "settings"]

_TIE_EPS = 1e-6

#: Columns of a sweep, before the ``pcoll_s<sigma>_r<r>`` columns.
COLUMNS = ("map_id", "query_id", "method", "family", "k", "param", "corner_cutting", "start_r",
           "start_c", "goal_r", "goal_c", "found", "reason", "length", "length_ratio",
           "min_clearance", "mean_clearance", "body_clearance", "expanded", "time_s",
           "max_safe_k", "max_safe_k_cc", "max_safe_radius", "redraws")
#: The sweep parameters each function reads (``df.attrs["params"]`` of a sweep has them all).
_SETTINGS_KEYS = ("tie_breaks", "layers", "cc_layers", "radii_cells", "soft")
_DRAW_KEYS = ("seed", "shape", "density", "queries_per_map", "min_distance", "endpoint_clearance")
_ROW_KEYS = (*_DRAW_KEYS, *_SETTINGS_KEYS, "robot_radii_cells", "sigmas_cells", "n_samples",
             "soft_inscribed_cells", "soft_alpha", "planner_method")


def _label(x):
    return f"{float(x):g}"


def pcoll_column(sigma_cells, radius_cells):
    """Name of the collision column for noise ``sigma_cells`` and robot radius ``radius_cells``.

    Parameters
    ----------
    sigma_cells : float
        Lateral noise, cells (>= 0; 0 is the deterministic column).
    radius_cells : float
        Robot radius, cells (> 0).

    Returns
    -------
    str

    Examples
    --------
    >>> pcoll_column(0.2, 1), pcoll_column(0, 0.5)
    ('pcoll_s0.2_r1', 'pcoll_s0_r0.5')
    >>> pcoll_column(-0.2, 1)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: sigma_cells must be a number >= 0, got -0.2
    """
    check_number(sigma_cells, "sigma_cells")
    check_number(radius_cells, "radius_cells", strict=True)
    return f"pcoll_s{_label(sigma_cells)}_r{_label(radius_cells)}"


def settings(p):
    """``(name, family, k, param, corner_cutting)`` of every setting, in row order.

    Parameters
    ----------
    p : dict
        Validated sweep parameters (``df.attrs["params"]`` of a sweep).

    Returns
    -------
    list of tuple

    Raises
    ------
    TypeError
        For parameters that are not a dict.
    InvalidOptionError
        For parameters without ``tie_breaks``, ``layers``, ``cc_layers``, ``radii_cells`` or ``soft``.

    Examples
    --------
    >>> p = dict(tie_breaks=False, layers=(0, 2), cc_layers=(0,), radii_cells=(1.5,), soft=())
    >>> [s[0] for s in settings(p)]
    ['classical', 'rings_2', 'classical_cc', 'radius_1.5']
    """
    check_params(p, _SETTINGS_KEYS)
    out = [("classical", "classical", 0.0, 0.0, False)]
    if p["tie_breaks"]:
        out += [("classical_far", "tie_break", 0.0, 0.0, False),
                ("classical_near", "tie_break", 0.0, 0.0, False)]
    out += [(f"rings_{k}", "rings", float(k), float(k), False) for k in p["layers"] if k > 0]
    out += [("classical_cc" if k == 0 else f"rings_{k}_cc", "corner_cutting", float(k), float(k), True)
            for k in p["cc_layers"]]
    out += [(f"radius_{_label(r)}", "radius", math.nan, r, False) for r in p["radii_cells"]]
    out += [(f"soft_{_label(c)}", "soft", math.nan, c, False) for c in p["soft"]]
    return out


def draw_map(p, map_id):
    """Map ``map_id`` of a sweep: ``(grid, queries, redraws, mc_rng)``, from ``(seed, map_id)`` alone.

    The map, its queries and its Monte Carlo generator come from the three
    children of ``SeedSequence(p["seed"], spawn_key=(map_id,))``; a map that
    admits no query fitting ``min_distance`` and ``endpoint_clearance`` is
    redrawn from the same map generator (``redraws`` counts them).

    Raises
    ------
    TypeError
        For parameters that are not a dict, or a map id that is not an int.
    InvalidOptionError
        For parameters missing a key, or a negative map id.

    Examples
    --------
    >>> import warnings
    >>> from safenav import study
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     p = study.sweep(1, 1, shape=(20, 20), min_distance=8.0, layers=(0,), cc_layers=(), radii_cells=(),
    ...                     soft=(), executor="serial", progress=False).attrs["params"]
    >>> grid, queries, redraws, mc_rng = draw_map(p, 3)
    >>> grid.shape, len(queries), grid == draw_map(p, 3)[0]
    ((20, 20), 1, True)
    """
    from ..maps.generators import random_map, random_queries

    check_params(p, _DRAW_KEYS)
    map_id = check_int(map_id, "map_id")

    ss_map, ss_query, ss_mc = np.random.SeedSequence(p["seed"], spawn_key=(int(map_id),)).spawn(3)
    map_rng = np.random.Generator(np.random.PCG64(ss_map))
    q_rng = np.random.Generator(np.random.PCG64(ss_query))
    for redraws in range(50):  # a map with no fitting query is redrawn (deterministically)
        grid = random_map(p["shape"], density=p["density"], rng=map_rng)
        try:
            queries = random_queries(grid, p["queries_per_map"], min_distance_cells=p["min_distance"],
                                     min_clearance_cells=p["endpoint_clearance"], rng=q_rng)
            return grid, queries, redraws, np.random.Generator(np.random.PCG64(ss_mc))
        except InvalidQueryError:
            continue
    raise InvalidQueryError(f"map {map_id}: no map in 50 draws admits the queries asked for")  # pragma: no cover


def map_rows(p, map_id):
    """The rows of map ``map_id``: a dict of equal-length arrays, setting-major, then query.

    Every setting plans all queries (one :class:`~safenav.Planner` per
    setting, one grid per distinct zone of blocked cells, so settings that
    block the same cells share its tables); then one compiled call,
    :func:`safenav.safety.montecarlo.path_statistics`, measures every found path on
    one draw of standard normals, which gives the numbers one
    ``(n_samples, n - 2)`` draw per path in row order would.

    Parameters
    ----------
    p : dict
        Validated sweep parameters (``df.attrs["params"]`` of a sweep).
    map_id : int

    Returns
    -------
    dict of ndarray
        Keys :data:`COLUMNS` then the ``pcoll_s<sigma>_r<r>`` columns.

    Raises
    ------
    TypeError
        For parameters that are not a dict, or a map id that is not an int.
    InvalidOptionError
        For parameters missing a key, or a negative map id.

    Examples
    --------
    >>> import warnings
    >>> from safenav import study
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     p = study.sweep(1, 2, shape=(20, 20), min_distance=8.0, layers=(0, 1), cc_layers=(), radii_cells=(),
    ...                     soft=(), tie_breaks=False, robot_radii_cells=(0.5,), sigmas_cells=(0.0,),
    ...                     executor="serial", progress=False).attrs["params"]
    >>> rows = map_rows(p, 0)
    >>> rows["method"].tolist(), list(rows)[-1]
    (['classical', 'classical', 'rings_1', 'rings_1'], 'pcoll_s0_r0.5')
    """
    from ..maps.costmap import soft_costmap
    from ..maps.inflation import inflate, obstacle_distance
    from ..planning.bottleneck import bottleneck_values
    from ..planning.search import Planner
    from ..safety.montecarlo import normals_needed, path_statistics
    from ..safety.robot import CONTACT_TOL

    check_params(p, _ROW_KEYS)
    map_id = check_int(map_id, "map_id")
    grid, queries, redraws, mc_rng = draw_map(p, map_id)
    occ = grid.occupied
    d_euc = obstacle_distance(grid, metric="euclidean")
    d_cheb = obstacle_distance(grid, metric="chebyshev")

    def k_of(w):
        return math.ceil(w - 1e-9) - 1 if math.isfinite(w) else math.inf

    safe_k = [k_of(w) for w in bottleneck_values(grid, queries, distance=d_cheb)]
    safe_kc = [k_of(w) for w in bottleneck_values(grid, queries, distance=d_cheb, corner_cutting=True)]
    safe_r = [float(w) for w in bottleneck_values(grid, queries, metric="euclidean", distance=d_euc)]
    radii = np.asarray(p["robot_radii_cells"])
    limits = radii + CONTACT_TOL
    sigmas = p["sigmas_cells"]
    methods = settings(p)
    nq = len(queries)
    n_rows = len(methods) * nq
    n_pc = len(sigmas) * len(radii)
    free = ~occ
    with np.errstate(divide="ignore"):
        tie = {"classical_far": 1.0 + _TIE_EPS / np.maximum(d_euc, 1.0) ** 2,
               "classical_near": 1.0 + _TIE_EPS * d_euc / (d_euc + 1.0)}
    nan = math.nan
    zones = {}  # the grid of each distinct zone, shared by the settings that block the same cells
    found = np.zeros(n_rows, bool)
    reason = []
    length = np.full(n_rows, nan)
    ratio = np.full(n_rows, nan)
    expanded = np.zeros(n_rows, np.int64)
    time_s = np.empty(n_rows)
    paths, rows_found = [], []
    base_len = {}
    row = 0
    for name, family, k, param, cc in methods:
        weights = None
        # the zones are sn.inflate's own (one implementation of the rings and discs)
        if family in ("classical", "rings", "corner_cutting", "tie_break"):
            virtual = inflate(grid, layers=int(k)).virtual & free
            weights = tie.get(name)
        elif family == "radius":
            virtual = inflate(grid, radius_m=param * grid.resolution).virtual & free
        else:
            virtual = inflate(grid, radius_m=p["soft_inscribed_cells"] * grid.resolution).virtual & free
            weights = soft_costmap(grid, inscribed_radius_cells=p["soft_inscribed_cells"],
                                   cost_scaling_factor=param, alpha=p["soft_alpha"], distance=d_euc)
        zone = virtual.tobytes()
        if zone not in zones:
            zones[zone] = (grid.replace(virtual=virtual), virtual)
        zone_grid, virtual = zones[zone]
        planner = Planner(zone_grid, weights=weights, corner_cutting=cc,
                          method=p["planner_method"] if weights is None and not cc else "astar")
        for qi, (s, t) in enumerate(queries):
            t0 = time.perf_counter()
            plan = None if (virtual[s] or virtual[t]) else planner.plan(s, t)
            time_s[row] = time.perf_counter() - t0
            if plan is None:
                reason.append("endpoint_in_zone")
            else:
                reason.append(plan.reason)
                expanded[row] = plan.expanded
                if plan.found:
                    found[row] = True
                    length[row] = plan.length
                    if name in ("classical", "classical_cc"):  # each move rule against its own baseline
                        base_len[(cc, qi)] = plan.length
                    elif family == "tie_break" and abs(plan.length - base_len[(False, qi)]) > 1e-9:
                        raise AssertionError(  # pragma: no cover
                            f"map {map_id} query {qi}: the {name} tie-break changed the length "
                            f"({plan.length} vs {base_len[(False, qi)]})")
                    ref = base_len.get((cc, qi), base_len.get((False, qi)))
                    ratio[row] = plan.length / ref if ref else nan
                    paths.append(plan.path)
                    rows_found.append(row)
            row += 1
    need = normals_needed([len(q) for q in paths], sigmas_cells=sigmas, n_radii=len(radii),
                          n_samples=p["n_samples"])
    # one draw for the map = the per-path (n_samples, n - 2) blocks in row order
    z = mc_rng.standard_normal(need)
    st = path_statistics(occ, d_euc, paths, z, sigmas_cells=sigmas, limits=limits,
                         n_samples=p["n_samples"], contact_tol=CONTACT_TOL)
    at = np.asarray(rows_found, dtype=np.int64)
    metric = {}
    for col, values in (("min_clearance", st.min_clearance), ("mean_clearance", st.mean_clearance),
                        ("body_clearance", st.body)):
        metric[col] = np.full(n_rows, nan)
        metric[col][at] = values
    block = np.full((n_rows, n_pc), nan)
    if n_pc:
        block[at] = st.collided
    names = [m[0] for m in methods]
    cols = {
        "map_id": np.full(n_rows, map_id, dtype=np.int64),
        "query_id": np.tile(np.arange(nq, dtype=np.int64), len(methods)),
        "method": np.asarray(np.repeat(names, nq)),
        "family": np.asarray(np.repeat([m[1] for m in methods], nq)),
        "k": np.repeat(np.asarray([m[2] for m in methods], dtype=np.float64), nq),
        "param": np.repeat(np.asarray([m[3] for m in methods], dtype=np.float64), nq),
        "corner_cutting": np.repeat(np.asarray([m[4] for m in methods], dtype=bool), nq),
    }
    ends = np.asarray([[s[0], s[1], t[0], t[1]] for s, t in queries], dtype=np.int64).reshape(nq, 4)
    for j, col in enumerate(("start_r", "start_c", "goal_r", "goal_c")):
        cols[col] = np.tile(ends[:, j], len(methods))
    cols.update(found=found, reason=np.asarray(reason), length=length, length_ratio=ratio, **metric,
                expanded=expanded, time_s=time_s)
    # as np.asarray of the Python values (int64, or float64 when some value is inf)
    for col, values in (("max_safe_k", safe_k), ("max_safe_k_cc", safe_kc), ("max_safe_radius", safe_r)):
        cols[col] = np.tile(np.asarray(values), len(methods))
    cols["redraws"] = np.full(n_rows, redraws, dtype=np.int64)
    for j, c in enumerate(pcoll_column(s, r) for s in sigmas for r in radii):
        cols[c] = block[:, j]
    return {c: cols[c] for c in (*COLUMNS, *(pcoll_column(s, r) for s in sigmas for r in radii))}


def chunk_rows(p, lo, hi):
    """Rows of maps ``lo .. hi - 1`` (:func:`map_rows`, concatenated): a dict of arrays, cheap to pickle.

    Raises
    ------
    TypeError
        For parameters that are not a dict, or bounds that are not ints.
    InvalidOptionError
        For parameters missing a key, or bounds that are not ``0 <= lo < hi``.

    Examples
    --------
    >>> import warnings
    >>> from safenav import study
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     p = study.sweep(1, 1, shape=(20, 20), min_distance=8.0, layers=(0,), cc_layers=(), radii_cells=(),
    ...                     soft=(), tie_breaks=False, robot_radii_cells=(0.5,), sigmas_cells=(0.0,),
    ...                     executor="serial", progress=False).attrs["params"]
    >>> rows = chunk_rows(p, 0, 3)
    >>> rows["map_id"].tolist()
    [0, 1, 2]
    >>> chunk_rows(p, 3, 3)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: chunk_rows needs 0 <= lo < hi, got lo=3, hi=3
    """
    check_params(p, _ROW_KEYS)
    lo, hi = check_int(lo, "lo"), check_int(hi, "hi")
    if lo >= hi:
        raise InvalidOptionError(f"chunk_rows needs 0 <= lo < hi, got lo={lo}, hi={hi}")
    parts = [map_rows(p, m) for m in range(lo, hi)]
    return {key: np.concatenate([np.asarray(part[key]) for part in parts]) for key in parts[0]}
