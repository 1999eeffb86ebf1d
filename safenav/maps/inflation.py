"""Virtual obstacles: the paper's rings around every real obstacle.

The paper marks the cells next to an obstacle with the code ``2`` so that the
search keeps its distance ("virtual obstacles"), and grows these rings to buy
more clearance.  Here the rings come from a distance transform of the real
obstacles (:mod:`scipy.ndimage`), never from a loop over cells and obstacles:

* ``layers=k`` with the default Chebyshev metric marks every free cell within
  ``k`` king moves of an obstacle: ``k`` square rings, exactly the paper's
  Fig. 2 for ``k = 1``; ``layers=0`` is the classical planner.
* ``radius_m=r`` (metres, via ``grid.resolution``) with the Euclidean metric
  marks a disc of radius ``r`` around every obstacle cell centre, the
  footprint of a round robot.

Any amount larger than the map is the same as the map's own size (every cell
is then within reach of every obstacle), so it is clamped before any work:
``layers=10**9`` or ``radius_m=1e300`` answer as fast as ``layers=max(shape)``.

Inflation is always recomputed from the real obstacles: virtual cells already
in the grid are replaced, so ``inflate(inflate(g, layers=3), layers=1)`` equals
``inflate(g, layers=1)``.
"""

import math
import numbers

import numpy as np

from .._shared.deprecation import deprecate_parameter
from ..errors import InvalidOptionError
from .grid import require_grid

__all__ = ["METRICS", "check_metric", "inflate", "obstacle_distance", "radius_to_cells"]

#: Metrics accepted by :func:`inflate` and :func:`obstacle_distance`.
METRICS = ("chebyshev", "euclidean")


def check_metric(metric):
    """Return ``metric`` if it is one of :data:`METRICS`.

    Raises
    ------
    TypeError
        For a metric that is not a string.
    InvalidOptionError
        For an unknown metric name.

    Examples
    --------
    >>> check_metric("euclidean")
    'euclidean'
    >>> check_metric("manhattan")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: metric must be one of ('chebyshev', 'euclidean'), got 'manhattan'
    """
    if not isinstance(metric, str):
        raise TypeError(f"metric must be a string, one of {METRICS}, got {type(metric).__name__}")
    if metric not in METRICS:
        shown = repr(metric) if len(metric) <= 40 else repr(metric[:40]) + "..."
        raise InvalidOptionError(f"metric must be one of {METRICS}, got {shown}")
    return metric


def _check_amount(value, name, *, integer):
    """``value`` as a finite number >= 0 (an int for ``integer``), never overflowing."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a {'whole ' if integer else ''}number, got "
                        f"{type(value).__name__}")
    if integer and isinstance(value, numbers.Integral):
        v = int(value)
        if v < 0:
            shown = v if v.bit_length() < 64 else "a huge negative int"
            raise InvalidOptionError(f"{name} must be >= 0, got {shown}")
        return v
    try:
        v = float(value)
    except OverflowError:  # a huge Fraction or similar: larger than any map
        return math.inf
    if math.isnan(v) or math.isinf(v):
        raise InvalidOptionError(f"{name} must be finite, got {value!r}")
    if v < 0:
        raise InvalidOptionError(f"{name} must be >= 0, got {value!r}")
    if integer:
        if not v.is_integer():
            raise InvalidOptionError(f"{name} must be a whole number of rings, got {value!r}")
        return int(v)
    return v


def radius_to_cells(radius_m, resolution, limit):
    """``radius_m / resolution`` (cells), clamped to ``limit`` without ever overflowing.

    A radius of more than ``limit`` cells (the map's own extent) inflates
    exactly as ``limit`` does, so it is returned as ``limit``; the division
    is never done when it could overflow (a resolution of 1e-300, a radius of
    1e300).

    Examples
    --------
    >>> radius_to_cells(0.25, 0.05, 100)
    5.0
    >>> radius_to_cells(1e300, 1e-9, 100)
    100.0
    """
    r, res, limit = float(radius_m), float(resolution), float(limit)
    if not (res > 0 and math.isfinite(res)):
        raise InvalidOptionError(f"resolution must be positive and finite, got {resolution!r}")
    if r >= limit * res:  # limit * res cannot overflow: limit is a map extent, res <= 1e9
        return limit
    return r / res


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
    require_grid(grid)
    check_metric(metric)
    occ = grid.occupied
    if not occ.any():
        return np.full(grid.shape, np.inf)
    if metric == "euclidean":
        from scipy import ndimage  # imported on first use: `import safenav.maps.inflation` stays cheap

        return ndimage.distance_transform_edt(~occ)
    from scipy import ndimage

    return ndimage.distance_transform_cdt(~occ, metric="chessboard").astype(np.float64)


def _pack_rows(occ):
    """Rows of a boolean array as little-endian bits in uint64 words.

    Bit ``i`` of word ``j`` of row ``r`` is ``occ[r, 64 * j + i]``.
    """
    rows, cols = occ.shape
    words = (cols + 63) // 64
    packed = np.zeros((rows, words * 8), dtype=np.uint8)
    packed[:, : (cols + 7) // 8] = np.packbits(occ, axis=1, bitorder="little")
    return packed.view(np.uint64)


def _unpack_rows(bits, cols):
    return np.unpackbits(bits.view(np.uint8), axis=1, count=cols, bitorder="little").view(bool)


def _shift_cols(bits, t, towards_higher):
    """Bit rows shifted by ``0 < t < 64`` columns, zeros shifted in."""
    t = np.uint64(t)
    back = np.uint64(64) - t
    out = np.empty_like(bits)
    if towards_higher:  # column c moves to c + t
        np.left_shift(bits, t, out=out)
        out[:, 1:] |= bits[:, :-1] >> back
    else:
        np.right_shift(bits, t, out=out)
        out[:, :-1] |= bits[:, 1:] << back
    return out


def _dilate_cols(bits, n):
    """OR of the bit rows shifted by every offset in ``[-n, n]`` columns."""
    for towards_higher in (True, False):
        done = 0  # ``acc`` is the OR over offsets 0..done in this direction
        acc = bits
        while done < n:
            t = min(done + 1, n - done, 63)
            acc = acc | _shift_cols(acc, t, towards_higher)
            done += t
        if towards_higher:
            up = acc
        else:
            bits = up | acc
    return bits


def _dilate_rows(bits, n):
    """OR of the rows shifted by every offset in ``[-n, n]`` rows."""
    n = min(n, bits.shape[0] - 1)
    for sign in (1, -1):
        done = 0  # ``acc`` is the OR over offsets 0..done in this direction
        acc = bits.copy()
        while done < n:
            t = min(done + 1, n - done)
            if sign > 0:
                acc[t:] |= acc[:-t].copy()
            else:
                acc[:-t] |= acc[t:].copy()
            done += t
        if sign > 0:
            up = acc
        else:
            bits = up | acc
    return bits


def _ring_mask(occ, k, metric):
    """Cells within distance ``k`` (cells) of an obstacle, obstacles included.

    The balls are dilated on rows packed 64 cells to a word (a Chebyshev ball
    is a square; a Euclidean disc the union of one centred run of cells per
    row offset), which is exact and an order of magnitude faster than a
    distance transform or ``maximum_filter`` on large maps; very large discs
    fall back to the Euclidean distance transform.
    """
    if metric == "chebyshev":
        n = math.floor(k)
        if n == 0:
            return occ.copy()
        bits = _pack_rows(occ)
        return _unpack_rows(_dilate_rows(_dilate_cols(bits, n), n), occ.shape[1])
    # Euclidean: the same test as on the distance transform, sqrt(dx^2 + dy^2) <= k + 1e-9
    n = math.floor(k + 1e-9)
    if n > 64:
        from scipy import ndimage

        d = ndimage.distance_transform_edt(~occ)
        return d <= k + 1e-9
    half = [max(x for x in range(n + 1) if math.sqrt(x * x + dy * dy) <= k + 1e-9)
            for dy in range(n + 1)]  # half-width of the disc's run at row offset dy
    bits = _pack_rows(occ)
    runs = {}
    width, acc = 0, bits
    for w in sorted(set(half)):
        acc = _dilate_cols(acc, w - width) if w > width else acc
        width = w
        runs[w] = acc
    out = runs[half[0]].copy()
    rows = occ.shape[0]
    for dy in range(1, min(n, rows - 1) + 1):
        run = runs[half[dy]]
        out[dy:] |= run[:-dy]
        out[:-dy] |= run[dy:]
    return _unpack_rows(out, occ.shape[1])


@deprecate_parameter("radius", "radius_m")
def inflate(grid, layers=None, *, radius_m=None, metric=None):
    """Mark virtual obstacles (code 2) around every real obstacle.

    Give exactly one of ``layers`` (a whole number of rings, in cells) or
    ``radius_m`` (metres, converted with ``grid.resolution``).

    Parameters
    ----------
    grid : Grid
        The map; its real obstacles define the rings, its virtual cells are
        replaced.
    layers : int, optional
        Number of rings.  A free cell becomes virtual when its distance to the
        nearest obstacle cell is at most ``layers``.  ``0`` gives no virtual
        cells (the classical planner).  Any number beyond the map's size is
        clamped to it (same result, no extra work).
    radius_m : float, optional
        Inflation radius in metres (``radius_m / grid.resolution`` cells,
        clamped to the map's diagonal).  (``radius=``, also metres, is its
        deprecated old name, removed in 0.4.0.)
    metric : {"chebyshev", "euclidean"}, optional
        Distance between cell centres.  Default: ``"chebyshev"`` with
        ``layers`` (the paper's square rings), ``"euclidean"`` with
        ``radius_m`` (a disc).

    Returns
    -------
    Grid
        A copy of ``grid`` with the new virtual layer; start, goal and
        resolution are kept (a start or goal may now lie on a virtual cell:
        :func:`safenav.astar` says so).

    Raises
    ------
    InvalidOptionError
        For a negative, non-finite or (for ``layers``) fractional amount, for
        both or neither of ``layers`` and ``radius_m``, or an unknown metric.
    TypeError
        For a non-Grid or a non-numeric amount.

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

    A huge amount is clamped to the map: every free cell becomes virtual.

    >>> int(sn.inflate(g, layers=10**9).virtual.sum()), int(g.free.sum())
    (25, 25)
    """
    require_grid(grid)
    if (layers is None) == (radius_m is None):
        raise InvalidOptionError("give exactly one of layers= (rings of cells) or radius_m= (metres)")
    rows, cols = grid.shape
    if layers is not None:
        k = _check_amount(layers, "layers", integer=True)
        metric = check_metric("chebyshev" if metric is None else metric)
        k = min(k, math.ceil(math.hypot(rows, cols)))  # a ball this big covers the map
    else:
        r = _check_amount(radius_m, "radius_m", integer=False)
        metric = check_metric("euclidean" if metric is None else metric)
        k = radius_to_cells(r, grid.resolution, float(math.hypot(rows, cols)))
    occ = grid.occupied
    if k == 0 or not occ.any():
        virtual = np.zeros(grid.shape, dtype=bool)
    else:
        virtual = _ring_mask(occ, k, metric) & ~occ
    return grid.replace(virtual=virtual)
