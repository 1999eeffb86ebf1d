"""Path metrics: length and clearance from real obstacles.

Clearance is measured from cell centres on the path to the centre of the
nearest *real* obstacle cell (virtual cells are not obstacles here), in cells
and in metres.  A robot of radius ``r`` whose reference point follows the
path keeps its body off an obstacle cell's centre when the clearance exceeds
``r``; for the stricter square-cell collision test see :mod:`safenav.safety.robot`.
"""

from dataclasses import dataclass

import numpy as np

from .._shared.values import fields_equal, fields_hash
from ..errors import InvalidOptionError, InvalidQueryError
from ..maps.grid import require_grid
from ..maps.inflation import obstacle_distance

__all__ = ["Clearance", "as_path", "clearance", "path_length"]


def as_path(path, shape=None):
    """``path`` as an ``(n, 2)`` int64 array of in-bounds ``(row, col)`` cells.

    Accepts what the library returns where a path is meant: a
    :class:`~safenav.planning.plan.Plan` (or any result with a ``.path``, such as a
    paper result), an ``(n, 2)`` array, or a sequence of ``(row, col)``
    pairs.  A plan that found no path gives an empty ``(0, 2)`` array.

    Parameters
    ----------
    path : Plan, array_like of shape (n, 2), or sequence of (int, int)
    shape : (int, int), optional
        The grid's shape; every cell must lie inside it.

    Returns
    -------
    ndarray of int64, shape (n, 2)

    Raises
    ------
    TypeError
        For something that is not a sequence or array (a number, a string).
    InvalidQueryError
        For a wrong shape, non-integer cells, or a cell outside ``shape``.

    Examples
    --------
    >>> import safenav as sn
    >>> as_path([(0, 0), (1, 1)]).tolist()
    [[0, 0], [1, 1]]
    >>> plan = sn.astar(sn.Grid.from_codes([[-1, 0, -2]]))
    >>> as_path(plan).tolist()
    [[0, 0], [0, 1], [0, 2]]
    """
    if not isinstance(path, np.ndarray) and hasattr(path, "path"):
        path = path.path
    if isinstance(path, (str, bytes, int, float, bool)) or not hasattr(path, "__len__"):
        raise TypeError(f"a path must be a Plan, an (n, 2) array or a sequence of (row, col), "
                        f"got {type(path).__name__}")
    p = np.asarray(path)
    if p.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if p.ndim != 2 or p.shape[1] != 2:
        raise InvalidQueryError(f"a path must be an (n, 2) array of (row, col) cells, got shape {p.shape}")
    if p.dtype.kind not in "iu" and (
            p.dtype.kind != "f" or not np.all(np.isfinite(p)) or not np.all(p == np.round(p))):
        raise InvalidQueryError("a path must hold integer (row, col) cells")
    p = p.astype(np.int64)
    if shape is not None:
        bad = (p[:, 0] < 0) | (p[:, 0] >= shape[0]) | (p[:, 1] < 0) | (p[:, 1] >= shape[1])
        if bad.any():
            i = int(np.argmax(bad))
            cell = tuple(int(v) for v in p[i])
            raise InvalidQueryError(f"path cell {i} {cell} is outside the grid of shape {shape}")
    return p


def path_length(path):
    """Euclidean length of a cell path, in cells (straight 1, diagonal sqrt 2).

    Parameters
    ----------
    path : Plan, array_like of shape (n, 2), or sequence of (int, int)

    Returns
    -------
    float
        ``0.0`` for a path of fewer than two cells (or a plan without one).

    Examples
    --------
    >>> path_length([(0, 0), (1, 1), (1, 2)])
    2.414213562373095
    >>> import safenav as sn
    >>> path_length(sn.astar(sn.Grid.from_codes([[-1, 0], [0, -2]])))
    1.4142135623730951
    """
    p = as_path(path)
    if len(p) < 2:
        return 0.0
    d = np.diff(p, axis=0).astype(np.float64)
    return float(np.sum(np.hypot(d[:, 0], d[:, 1])))


@dataclass(frozen=True)
class Clearance:
    """Distances from each path cell to the nearest real obstacle.

    Attributes
    ----------
    values : ndarray of float64
        Per path cell, in cells (``inf`` on a map without obstacles).
    resolution : float
        Metres per cell.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0], [1, 1, 1]], resolution=0.1)
    >>> c = sn.clearance(g, [(0, 0), (0, 1), (0, 2)])
    >>> c.values.tolist(), c.min, round(c.min_m, 3)
    ([1.0, 1.0, 1.0], 1.0, 0.1)
    """

    values: np.ndarray
    resolution: float = 1.0

    # by value (np.array_equal on the values), hashed on the same content
    __eq__ = fields_equal
    __hash__ = fields_hash

    @property
    def min(self):
        """Smallest clearance along the path, in cells (NaN for an empty path)."""
        return float(self.values.min()) if len(self.values) else float("nan")

    @property
    def mean(self):
        """Mean clearance over the path cells, in cells (NaN for an empty path)."""
        return float(self.values.mean()) if len(self.values) else float("nan")

    @property
    def min_m(self):
        """Smallest clearance in metres."""
        return self.min * self.resolution

    @property
    def mean_m(self):
        """Mean clearance in metres."""
        return self.mean * self.resolution

    @property
    def argmin(self):
        """Index of the path cell closest to an obstacle (-1 for an empty path)."""
        return int(np.argmin(self.values)) if len(self.values) else -1


def clearance(grid, path, *, distance=None):
    """Clearance of a path from the real obstacles of ``grid``.

    Parameters
    ----------
    grid : Grid
    path : Plan, array_like of shape (n, 2), or sequence of (int, int)
        ``(row, col)`` cells: a :class:`~safenav.planning.plan.Plan`, its ``.path``,
        or a list of pairs.  A plan that found no path gives an empty
        :class:`Clearance` (its ``min`` is NaN).
    distance : ndarray, optional
        A precomputed :func:`safenav.obstacle_distance` field of ``grid``
        (Euclidean), to avoid recomputing it for many paths on one map.

    Returns
    -------
    Clearance

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0],
    ...                         [0, 0, 0],
    ...                         [0, 0, 1]])
    >>> c = sn.clearance(g, [(0, 0), (0, 1), (0, 2)])
    >>> c.min, round(c.mean, 3)
    (2.0, 2.355)

    A plan is a path too:

    >>> sn.clearance(g, sn.astar(g, (0, 0), (0, 2))).min
    2.0
    """
    require_grid(grid)
    p = as_path(path, grid.shape)
    if distance is None:
        distance = obstacle_distance(grid, metric="euclidean")
    elif distance.shape != grid.shape:
        raise InvalidOptionError(f"distance has shape {distance.shape}, the grid has {grid.shape}")
    vals = distance[p[:, 0], p[:, 1]].astype(np.float64) if len(p) else np.zeros(0)
    return Clearance(values=vals, resolution=grid.resolution)
