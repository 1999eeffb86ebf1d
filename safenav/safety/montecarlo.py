"""The lateral-noise Monte Carlo of many paths of one map in one compiled call.

The compiled geometry kernels behind :mod:`safenav.safety.robot` live in the
private :mod:`safenav.safety._geometry` (0.2 exported them here; those names
warn until 0.4.0).  One batched call, :func:`path_statistics`, that evaluates every path of one map
of the study at once: centre clearances, exact body clearance, and the
collision fraction of every noise level x robot radius on one block of
standard normal draws per path.  It gives, bit for bit, what the per-path
functions of :mod:`safenav.safety.robot` gave one path at a time, without the
Python around each path: every distance is computed by the same operations,
the order the segments are visited in is the same, and the squares it skips
are farther than the best distance so far by a margin (``1e-9`` cells) far
above any rounding, so they cannot change a minimum.

All functions take arrays already validated (``occupied`` a boolean grid,
paths valid on it); use :mod:`safenav.safety.robot` for checked inputs.

Examples
--------
>>> import numpy as np
>>> from safenav.safety.montecarlo import path_statistics
>>> occ = np.zeros((3, 5), bool)
>>> occ[2] = True                                            # a wall along the bottom row
>>> dist = np.where(occ, 0.0, 2.0 - np.arange(3)[:, None] * 1.0)
>>> paths = [np.array([(0, c) for c in range(5)]), np.array([(1, c) for c in range(5)])]
>>> st = path_statistics(occ, dist, paths, np.zeros(0), sigmas_cells=[0.0], limits=[0.5, 1.6],
...                      n_samples=4)
>>> st.body.tolist(), st.collided.tolist()     # 1.5 and 0.5 cells from the wall; contact collides
([1.5, 0.5], [[0.0, 1.0], [1.0, 1.0]])
"""

from typing import NamedTuple

import numpy as np

from .._shared.deprecation import REMOVAL, warn_moved
from ..errors import InvalidOptionError
from . import _geometry
from ._geometry import statistics_kernel

__all__ = ["PathStatistics", "normals_needed", "path_statistics"]

#: The compiled kernels 0.2 exported from this module (now private, in ``_geometry``).
_PRIVATE_NOW = ("noisy_sorted_clearances", "pairwise_sum", "polyline_clearance", "segment_clearances",
                "segment_square_distance", "stable_argsort", "unit_normals")


def __getattr__(name):
    if name in _PRIVATE_NOW:
        warn_moved(f"{__name__}.{name} (an internal kernel)",
                   "safenav.safety.collision_probability, body_clearance or collides", removal=REMOVAL)
        return getattr(_geometry, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class PathStatistics(NamedTuple):
    """What :func:`path_statistics` returns, one entry (or row) per path.

    Attributes
    ----------
    min_clearance, mean_clearance : ndarray
        Least and mean centre distance (``distance``) over the path's cells.
    body : ndarray
        Exact body clearance (:func:`safenav.safety.robot.body_clearance`).
    collided : ndarray, shape (n_paths, len(sigmas_cells) * len(limits))
        Fraction of noisy runs with clearance ``<= limits[j]`` for noise
        ``sigmas_cells[i]`` at column ``i * len(limits) + j`` (for
        ``sigma = 0`` the deterministic 0/1 of the body clearance).
    """

    min_clearance: np.ndarray
    mean_clearance: np.ndarray
    body: np.ndarray
    collided: np.ndarray


def normals_needed(path_lengths, *, sigmas_cells, n_radii, n_samples):
    """How many standard normals :func:`path_statistics` reads for paths of these lengths (cells).

    ``n_samples * (n - 2)`` per path of ``n >= 2`` cells when some sigma is
    positive and there is a radius; else none.

    >>> normals_needed([5, 1, 2], sigmas_cells=[0.0, 0.2], n_radii=3, n_samples=4)
    12
    """
    if not n_radii or not any(s > 0 for s in sigmas_cells):
        return 0
    return int(n_samples) * int(sum(max(int(n) - 2, 0) for n in path_lengths))


def path_statistics(occupied, distance, paths, normals, *, sigmas_cells, limits, n_samples,
                    contact_tol=1e-9):
    """Clearances and Monte Carlo collision fractions of many paths on one map, in one compiled call.

    For each path, in order, exactly what these compute one path at a time:
    ``dv.min()`` and ``dv.mean()`` of its centre distances ``dv``,
    :func:`safenav.safety.robot.polyline_body_clearance`, and for every positive
    sigma :func:`safenav.safety.robot.noisy_polyline_clearances` on offsets
    ``sigma * z`` with ``reach = max(limits) + contact_tol`` and ``stop =
    min(limits)``, ``z`` the path's ``(n_samples, n - 2)`` block of normals
    (all sigmas share it: common random numbers).

    Parameters
    ----------
    occupied : ndarray of bool, shape (rows, cols)
        Real obstacles.
    distance : ndarray of float, shape (rows, cols)
        Euclidean centre distance to the nearest obstacle cell
        (``obstacle_distance(grid, metric="euclidean")``).
    paths : sequence of ndarray of int, shape (n, 2)
        Valid paths on that grid (not checked).
    normals : ndarray of float
        Standard normal draws: the paths' blocks one after the other
        (:func:`normals_needed` of them), e.g. one
        ``rng.standard_normal(total)``, which gives the same numbers as one
        ``rng.standard_normal((n_samples, n - 2))`` call per path in order.
    sigmas_cells : sequence of float
        Lateral noise levels (``0``: deterministic).
    limits : sequence of float
        Collision thresholds on the clearance (robot radius plus
        :data:`safenav.safety.robot.CONTACT_TOL`).
    n_samples : int
        Noisy runs per path and sigma.
    contact_tol : float
        Added to the largest limit for the clearance cap (the study passes
        :data:`safenav.safety.robot.CONTACT_TOL`, the default).

    Returns
    -------
    PathStatistics
    """
    sig = np.asarray(sigmas_cells, dtype=np.float64).reshape(-1)
    lim = np.asarray(limits, dtype=np.float64).reshape(-1)
    lengths = np.fromiter((len(p) for p in paths), dtype=np.int64, count=len(paths))
    bounds = np.zeros(len(paths) + 1, np.int64)
    np.cumsum(lengths, out=bounds[1:])
    cells = np.concatenate(paths).astype(np.int64, copy=False) if len(paths) else np.zeros((0, 2), np.int64)
    need = normals_needed(lengths, sigmas_cells=sig, n_radii=len(lim), n_samples=n_samples)
    z = np.ascontiguousarray(normals, dtype=np.float64).reshape(-1)
    if z.shape[0] != need:
        raise InvalidOptionError(f"path_statistics needs {need} normals for these paths, got {z.shape[0]}")
    reach = float(lim.max()) + float(contact_tol) if len(lim) else 0.0
    stop = float(lim.min()) if len(lim) else 0.0
    out = statistics_kernel(np.ascontiguousarray(occupied, dtype=np.bool_),
                      np.ascontiguousarray(distance, dtype=np.float64), np.ascontiguousarray(cells),
                      bounds, z, sig, lim, int(n_samples), reach, stop)
    return PathStatistics(*out)
