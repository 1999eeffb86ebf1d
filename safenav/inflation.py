"""Virtual obstacles: the paper's rings around every real obstacle.

The paper marks the cells next to an obstacle with the code ``2`` so that the
search keeps its distance ("virtual obstacles"), and grows these rings to buy
more clearance.  Here the rings come from a distance transform of the real
obstacles (:mod:`scipy.ndimage`), never from a loop over cells and obstacles:

* ``layers=k`` with the default Chebyshev metric marks every free cell within
  ``k`` king moves of an obstacle: ``k`` square rings, exactly the paper's
  Fig. 2 for ``k = 1``; ``layers=0`` is the classical planner.
* ``radius=r`` (metres, via ``grid.resolution``) with the Euclidean metric
  marks a disc of radius ``r`` around every obstacle cell centre, the
  footprint of a round robot.

Inflation is always recomputed from the real obstacles: virtual cells already
in the grid are replaced, so ``inflate(inflate(g, layers=3), layers=1)`` equals
``inflate(g, layers=1)``.
"""

import math
import numbers

import numpy as np
from scipy import ndimage

from .errors import InvalidGridError
from .grid import Grid

__all__ = ["inflate", "obstacle_distance", "METRICS"]

#: Metrics accepted by :func:`inflate` and :func:`obstacle_distance`.
METRICS = ("chebyshev", "euclidean")


def _check_metric(metric):
    if metric not in METRICS:
        raise InvalidGridError(f"metric must be one of {METRICS}, got {metric!r}")
    return metric


def _check_amount(value, name, *, integer):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InvalidGridError(f"{name} must be a {'whole ' if integer else ''}number, got {value!r}")
    v = float(value)
    if math.isnan(v) or math.isinf(v):
        raise InvalidGridError(f"{name} must be finite, got {value!r}")
    if v < 0:
        raise InvalidGridError(f"{name} must be >= 0, got {value!r}")
    if integer:
        if not v.is_integer():
            raise InvalidGridError(f"{name} must be a whole number of rings, got {value!r}")
        return int(v)
    return v


def obstacle_distance(grid, *, metric="euclidean"):
    """Distance in cells from every cell centre to the nearest real obstacle.

    Parameters
    ----------
    grid : Grid
    metric : {"euclidean", "chebyshev"}
        Euclidean distance between cell centres, or the number of king moves.

    Returns
    -------
    ndarray of float64, shape ``grid.shape``
        ``0`` on obstacle cells, ``inf`` everywhere when the grid has no
        obstacle.  Virtual cells are not obstacles here.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0, 0]])
    >>> sn.obstacle_distance(g).tolist()
    [[0.0, 1.0, 2.0, 3.0]]
    """
    if not isinstance(grid, Grid):
        raise InvalidGridError(f"expected a safenav.Grid, got {type(grid).__name__}")
    _check_metric(metric)
    occ = grid.occupied
    if not occ.any():
        return np.full(grid.shape, np.inf)
    if metric == "euclidean":
        return ndimage.distance_transform_edt(~occ)
    return ndimage.distance_transform_cdt(~occ, metric="chessboard").astype(np.float64)


def _ring_mask(occ, k, metric):
    """Cells within distance ``k`` (cells) of an obstacle, obstacles included."""
    if metric == "chebyshev":
        n = int(math.floor(k))
        if n == 0:
            return occ.copy()
        # A Chebyshev ball is a square: a separable running maximum.
        return ndimage.maximum_filter(occ, size=2 * n + 1, mode="constant", cval=False)
    # Euclidean: compare squared distances exactly (EDT returns sqrt of ints).
    d = ndimage.distance_transform_edt(~occ)
    return d <= k + 1e-9


def inflate(grid, layers=None, *, radius=None, metric=None):
    """Mark virtual obstacles (code 2) around every real obstacle.

    Give exactly one of ``layers`` (a whole number of rings, in cells) or
    ``radius`` (metres, converted with ``grid.resolution``).

    Parameters
    ----------
    grid : Grid
        The map; its real obstacles define the rings, its virtual cells are
        replaced.
    layers : int, optional
        Number of rings.  A free cell becomes virtual when its distance to the
        nearest obstacle cell is at most ``layers``.  ``0`` gives no virtual
        cells (the classical planner).
    radius : float, optional
        Inflation radius in metres.
    metric : {"chebyshev", "euclidean"}, optional
        Distance between cell centres.  Default: ``"chebyshev"`` with
        ``layers`` (the paper's square rings), ``"euclidean"`` with ``radius``
        (a disc).

    Returns
    -------
    Grid
        A copy of ``grid`` with the new virtual layer; start, goal and
        resolution are kept (a start or goal may now lie on a virtual cell:
        :func:`safenav.astar` says so).

    Raises
    ------
    InvalidGridError
        For a negative, non-finite or (for ``layers``) fractional amount, for
        both or neither of ``layers`` and ``radius``, or an unknown metric.

    Examples
    --------
    The paper's Fig. 2: one ring around a wall.

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 1, 1, 1, 1, 1, 1],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 1, 0, 0, 0],
    ...                         [0, 0, 0, 0, 0, 0, 0]])
    >>> print(sn.inflate(g, layers=1).codes())
    [[1 1 1 1 1 1 1]
     [2 2 2 1 2 2 2]
     [0 0 2 1 2 0 0]
     [0 0 2 1 2 0 0]
     [0 0 2 2 2 0 0]]
    """
    if not isinstance(grid, Grid):
        raise InvalidGridError(f"expected a safenav.Grid, got {type(grid).__name__}")
    if (layers is None) == (radius is None):
        raise InvalidGridError("give exactly one of layers= (rings of cells) or radius= (metres)")
    if layers is not None:
        k = _check_amount(layers, "layers", integer=True)
        metric = _check_metric(metric or "chebyshev")
    else:
        r = _check_amount(radius, "radius", integer=False)
        metric = _check_metric(metric or "euclidean")
        k = r / grid.resolution
    occ = grid.occupied
    if k == 0 or not occ.any():
        virtual = np.zeros(grid.shape, dtype=bool)
    else:
        virtual = _ring_mask(occ, k, metric) & ~occ
    return grid.replace(virtual=virtual)
