"""Virtual obstacles: the paper's rings around every real obstacle.

The paper marks the cells next to an obstacle with the code ``2`` so that the
search keeps its distance ("virtual obstacles"), and grows these rings to buy
more clearance.  Here the rings come from a distance transform of the real
obstacles (:mod:`scipy.ndimage`), never from a loop over cells and obstacles:

* ``layers=k`` with the default Chebyshev metric marks every free cell within
  ``k`` king moves of an obstacle: ``k`` square rings, exactly the paper's
  Fig. 2 for ``k = 1``; ``layers=0`` is the classical planner.
* ``radius_m=r`` (metres, via ``grid.resolution``) with the Euclidean metric
  marks a disc of radius ``r`` around every obstacle cell *centre*.
* ``robot_radius_m=r`` (or ``robot_radius_cells=``) is the **configuration
  space of a disc robot**: it marks exactly the free cells whose centre a disc
  of radius ``r`` cannot occupy without touching an obstacle *square* (cell
  ``(i, j)`` is the closed unit square centred on ``(i, j)``, as in
  :mod:`safenav.safety.robot`; contact counts as a collision, up to
  ``CONTACT_TOL = 1e-9`` cells).  A plan on it never collides
  (``sn.collides(grid, plan.path, r)`` is False) under the default corner rule
  (``corner_cutting=False``): a straight step between two allowed centres
  keeps at least their clearance, and a diagonal step at least the least
  clearance of the four cells of its 2 x 2 block, which that rule requires to
  be free.  The distances behind it are :func:`obstacle_square_distance`.

**The map border** is not an obstacle (cells outside the grid are free, as
for :func:`safenav.collides`): a robot's body may stick out of the map.  To
treat the border as a wall, pad the grid with obstacles first
(``Grid(np.pad(grid.occupied, 1, constant_values=True))``) or draw maps with
``random_map(border=True)``.

Any amount larger than the map is the same as the map's own size (every cell
is then within reach of every obstacle), so it is clamped before any work:
``layers=10**9`` or ``radius_m=1e300`` answer as fast as ``layers=max(shape)``.

Inflation is always recomputed from the real obstacles: virtual cells already
in the grid are replaced, so ``inflate(inflate(g, layers=3), layers=1)`` equals
``inflate(g, layers=1)``.
"""

import math
import numbers
import warnings

import numpy as np

from .._shared.contact import CONTACT_TOL
from ..errors import InvalidOptionError
from .grid import require_grid

__all__ = ["METRICS", "check_metric", "inflate", "obstacle_distance", "obstacle_square_distance",
           "radius_to_cells"]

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



def obstacle_square_distance(grid):
    """Exact distance in cells from every cell centre to the nearest real obstacle *square*.

    Cell ``(i, j)`` is the closed unit square centred on ``(i, j)``, so the
    centre of a cell next to a wall is ``0.5`` from it and a diagonal
    neighbour of an obstacle ``sqrt(2) / 2``.  A disc of radius ``r`` cells
    centred on cell ``c`` touches an obstacle exactly when ``d[c] <= r``
    (``sn.collides(grid, [c], r)``, up to ``CONTACT_TOL``): threshold this
    field for as many radii as needed, it is what
    ``inflate(grid, robot_radius_cells=r)`` does for one.

    Parameters
    ----------
    grid : Grid

    Returns
    -------
    ndarray of float64, shape ``grid.shape``
        ``0`` on obstacle cells, ``inf`` everywhere when the grid has no
        obstacle.  Virtual cells are not obstacles; cells outside the grid
        are free (the border is not a wall).

    Notes
    -----
    The point of an obstacle square nearest to a cell centre always has
    coordinates that are multiples of one half (a corner, or the foot of a
    perpendicular on an edge), so the field is the exact Euclidean distance
    transform of the squares sampled on a half-cell lattice
    (:func:`scipy.ndimage.distance_transform_edt`, four times the cells of
    the grid), read at the centres.  Every value is ``sqrt(n) / 2`` for an
    integer ``n``.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 0, 0],
    ...                         [0, 0, 0]])
    >>> sn.obstacle_square_distance(g).round(4).tolist()
    [[0.0, 0.5, 1.5], [0.5, 0.7071, 1.5811]]
    """
    require_grid(grid)
    occ = grid.occupied
    if not occ.any():
        return np.full(grid.shape, np.inf)
    from scipy import ndimage

    rows, cols = occ.shape
    # lattice point (a, b) is the point (a / 2 - 0.5, b / 2 - 0.5); square (i, j) covers a in 2i..2i+2
    fine = np.zeros((2 * rows + 1, 2 * cols + 1), dtype=bool)
    for da in range(3):
        for db in range(3):
            fine[da:da + 2 * rows:2, db:db + 2 * cols:2] |= occ
    d = ndimage.distance_transform_edt(~fine)
    return d[1::2, 1::2] / 2.0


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


def inflate(grid, layers=None, *, radius_m=None, metric=None, robot_radius_m=None,
            robot_radius_cells=None, margin_m=None, margin_cells=None, **removed):
    """Mark virtual obstacles (code 2) around every real obstacle.

    Give exactly one of ``layers`` (a whole number of rings, in cells),
    ``radius_m`` (a disc around every obstacle cell centre, in metres), or
    ``robot_radius_m`` / ``robot_radius_cells`` (the configuration space of a
    disc robot).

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
        clamped to the map's diagonal), measured between cell centres.
    metric : {"chebyshev", "euclidean"}, optional
        Distance between cell centres, for ``layers`` and ``radius_m``.
        Default: ``"chebyshev"`` with ``layers`` (the paper's square rings),
        ``"euclidean"`` with ``radius_m`` (a disc).
    robot_radius_m, robot_radius_cells : float, optional
        Radius of a disc robot, in metres or in cells (give at most one).  A
        free cell becomes virtual exactly when a disc of this radius centred
        on it touches or overlaps a real obstacle square
        (:func:`obstacle_square_distance` ``<= radius + CONTACT_TOL``), so a
        plan on the result never collides (:func:`safenav.collides` with the
        same radius) under the default ``corner_cutting=False``.  The map
        border is not a wall (see the module notes).  A positive radius that
        marks no cell (below half a cell, say) warns.
    margin_m, margin_cells : float, optional
        Extra clearance added to the robot radius, in metres or in cells (at
        most one; only with a robot radius).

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
        not exactly one amount, a metric or margin that does not apply, or an
        unknown metric.
    TypeError
        For a non-Grid, a non-numeric amount, or the old ``radius=`` keyword
        (renamed ``radius_m=``).

    Warns
    -----
    UserWarning
        When a positive robot radius marks no cell although the grid has
        obstacles and free cells: the grid is too coarse to tell that robot
        from a point (every free centre is at least 0.5 cells from an
        obstacle square).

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

    A disc robot of radius 0.6 cells: the cells whose centre is 0.5 from a
    wall square are out of its reach, a diagonal neighbour of a corner
    (0.707 away) is not.

    >>> print(sn.inflate(g, robot_radius_cells=0.6).codes())
    [[1 1 1 1 1 1 1]
     [2 2 2 1 2 2 2]
     [0 0 2 1 2 0 0]
     [0 0 2 1 2 0 0]
     [0 0 0 2 0 0 0]]

    A huge amount is clamped to the map: every free cell becomes virtual.

    >>> int(sn.inflate(g, layers=10**9).virtual.sum()), int(g.free.sum())
    (25, 25)
    """
    if removed:
        if "radius" in removed:
            raise TypeError("inflate() no longer takes radius=; the radius is in metres: "
                            "use radius_m= (e.g. inflate(grid, radius_m=0.3))")
        raise TypeError(f"inflate() got unexpected keyword arguments {sorted(removed)}")
    require_grid(grid)
    given = [name for name, v in (("layers", layers), ("radius_m", radius_m),
                                  ("robot_radius_m", robot_radius_m),
                                  ("robot_radius_cells", robot_radius_cells)) if v is not None]
    if len(given) != 1:
        raise InvalidOptionError("give exactly one of layers= (rings of cells), radius_m= (metres), "
                                 "robot_radius_m= or robot_radius_cells= (a disc robot), got "
                                 + (", ".join(f"{g}=" for g in given) if given else "none"))
    rows, cols = grid.shape
    diagonal = float(math.hypot(rows, cols))
    if robot_radius_m is not None or robot_radius_cells is not None:
        if metric is not None:
            raise InvalidOptionError("metric= applies to layers= and radius_m=; a robot radius is "
                                     "measured exactly to the obstacle squares")
        return _robot_cspace(grid, robot_radius_m, robot_radius_cells, margin_m, margin_cells,
                             diagonal)
    if margin_m is not None or margin_cells is not None:
        raise InvalidOptionError("margin_m= / margin_cells= apply only with robot_radius_m= or "
                                 "robot_radius_cells=")
    if layers is not None:
        k = _check_amount(layers, "layers", integer=True)
        metric = check_metric("chebyshev" if metric is None else metric)
        k = min(k, math.ceil(diagonal))  # a ball this big covers the map
    else:
        r = _check_amount(radius_m, "radius_m", integer=False)
        metric = check_metric("euclidean" if metric is None else metric)
        k = radius_to_cells(r, grid.resolution, diagonal)
    occ = grid.occupied
    if k == 0 or not occ.any():
        virtual = np.zeros(grid.shape, dtype=bool)
    else:
        virtual = _ring_mask(occ, k, metric) & ~occ
    return grid.replace(virtual=virtual)


def _in_cells(value_m, value_cells, name, grid, limit):
    """One of a length in metres or in cells, validated, in cells (0 when neither is given)."""
    if value_m is not None and value_cells is not None:
        raise InvalidOptionError(f"give at most one of {name}_m= and {name}_cells=")
    if value_m is not None:
        return radius_to_cells(_check_amount(value_m, f"{name}_m", integer=False),
                               grid.resolution, limit)
    if value_cells is not None:
        return min(_check_amount(value_cells, f"{name}_cells", integer=False), limit)
    return 0.0


def _robot_cspace(grid, radius_m, radius_cells, margin_m, margin_cells, limit):
    """The configuration space of a disc robot (see :func:`inflate`)."""
    r = _in_cells(radius_m, radius_cells, "robot_radius", grid, limit)
    m = _in_cells(margin_m, margin_cells, "margin", grid, limit)
    occ = grid.occupied
    reach = min(r + m, limit)
    if not occ.any() or (reach == 0 and radius_m is None and radius_cells is None):
        return grid.replace(virtual=np.zeros(grid.shape, dtype=bool))
    virtual = (obstacle_square_distance(grid) <= reach + CONTACT_TOL) & ~occ
    if reach > 0 and not virtual.any() and not occ.all():
        given = (f"robot_radius_m={radius_m:g}" if radius_m is not None
                 else f"robot_radius_cells={radius_cells:g}")
        if margin_m is not None or margin_cells is not None:
            given += " with its margin"
        warnings.warn(
            f"inflate({given}) marks no cell: a disc of {reach:.4g} cells "
            f"({reach * grid.resolution:.4g} m at {grid.resolution:g} m per cell) fits at every free "
            "cell centre (the nearest is 0.5 cells from an obstacle square), so the grid cannot tell "
            "this robot from a point; use a finer grid to see its size", UserWarning, stacklevel=3)
    return grid.replace(virtual=virtual)
