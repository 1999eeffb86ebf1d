"""A disc robot on the grid: exact body clearance, collisions, tracking noise.

The paper speaks of a "probability of collision" without defining it.  Here
the definitions are:

* **Geometry.**  Cell ``(i, j)`` is the closed unit square centred on the
  point ``(i, j)`` (row, column; one unit is one cell).  A path is followed as
  the polyline through its cell centres.
* **Body clearance** of a path is the least Euclidean distance from any point
  of that polyline to any *real* obstacle square (virtual cells are not
  obstacles; cells outside the grid are free).  It is computed exactly from
  segment-to-square distances, not from cell centres: a path through the
  centres of the cells next to a wall has body clearance 0.5, not 1.
* **Collision.**  A disc robot of radius ``r`` whose centre follows the
  polyline collides when the body clearance is *less* than ``r`` (by more
  than 1e-9 cells): touching is not a collision, so a robot of radius 0.5
  just fits along a wall, and on an 8-connected path without corner cutting
  it never collides.
* **Tracking noise.**  :func:`collision_probability` moves every interior
  vertex of the polyline sideways (perpendicular to the local direction of
  travel, the direction from the previous to the next vertex) by an
  independent normal offset of standard deviation ``sigma``; start and goal
  stay exact (the robot is at rest there).  The probability is the fraction
  of seeded Monte Carlo samples that collide, with a Wilson score interval.

Examples
--------
>>> import safenav as sn
>>> from safenav.robot import body_clearance
>>> g = sn.Grid.from_codes([[0, 0, 0],
...                         [1, 1, 1]])
>>> path = [(0, 0), (0, 1), (0, 2)]          # along the wall
>>> body_clearance(g, path)
0.5
>>> sn.collides(g, path, 0.5), sn.collides(g, path, 0.6)
(False, True)
"""

import math
import numbers
from dataclasses import dataclass

import numpy as np
from numba import njit

from .errors import InvalidGridError, InvalidQueryError
from .grid import require_grid
from .metrics import as_path

__all__ = ["DiscRobot", "body_clearance", "collides", "collision_probability",
           "wilson_interval", "EPS"]

#: Tolerance, in cells, below which a distance counts as touching, not colliding.
EPS = 1e-9
_UNITS = ("cells", "m")


@dataclass(frozen=True)
class DiscRobot:
    """A round robot of a given radius.

    Parameters
    ----------
    radius : float
        Radius, >= 0.
    units : {"cells", "m"}
        Unit of ``radius`` (and of ``sigma`` where a robot is given).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 1]], resolution=0.05)
    >>> sn.DiscRobot(0.1, units="m").radius_cells(g)
    2.0
    """

    radius: float
    units: str = "cells"

    def __post_init__(self):
        r = self.radius
        if isinstance(r, (bool, np.bool_)) or not isinstance(r, numbers.Real) or not math.isfinite(r) or r < 0:
            raise InvalidGridError(f"radius must be a finite number >= 0, got {r!r}")
        if self.units not in _UNITS:
            raise InvalidGridError(f"units must be one of {_UNITS}, got {self.units!r}")
        object.__setattr__(self, "radius", float(r))

    def to_cells(self, value, grid):
        """``value`` (in this robot's units) in cells of ``grid``."""
        return float(value) / grid.resolution if self.units == "m" else float(value)

    def radius_cells(self, grid):
        """The radius in cells of ``grid``."""
        return self.to_cells(self.radius, grid)


def _robot(robot_or_radius):
    if isinstance(robot_or_radius, DiscRobot):
        return robot_or_radius
    return DiscRobot(robot_or_radius)


# ------------------------------------------------------------- kernels
@njit(cache=True, nogil=True)
def _seg_box_dist(ax, ay, bx, by, cx, cy):
    """Distance from segment a-b to the unit square centred on (cx, cy)."""
    x0 = cx - 0.5
    x1 = cx + 0.5
    y0 = cy - 0.5
    y1 = cy + 0.5
    dx = bx - ax
    dy = by - ay
    # Liang-Barsky: does the segment meet the square?
    t0 = 0.0
    t1 = 1.0
    hit = True
    for k in range(4):
        if k == 0:
            p, q = -dx, ax - x0
        elif k == 1:
            p, q = dx, x1 - ax
        elif k == 2:
            p, q = -dy, ay - y0
        else:
            p, q = dy, y1 - ay
        if p == 0.0:
            if q < 0.0:
                hit = False
                break
        else:
            t = q / p
            if p < 0.0:
                if t > t1:
                    hit = False
                    break
                if t > t0:
                    t0 = t
            else:
                if t < t0:
                    hit = False
                    break
                if t < t1:
                    t1 = t
    if hit:
        return 0.0
    # Disjoint convex sets: the nearest pair has a vertex of one of them.
    best = np.inf
    for k in range(2):
        px = ax if k == 0 else bx
        py = ay if k == 0 else by
        ex = max(x0 - px, 0.0, px - x1)
        ey = max(y0 - py, 0.0, py - y1)
        best = min(best, ex * ex + ey * ey)
    ll = dx * dx + dy * dy
    for k in range(4):
        qx = x0 if k < 2 else x1
        qy = y0 if k % 2 == 0 else y1
        t = 0.0
        if ll > 0.0:
            t = ((qx - ax) * dx + (qy - ay) * dy) / ll
            t = min(1.0, max(0.0, t))
        ex = ax + t * dx - qx
        ey = ay + t * dy - qy
        best = min(best, ex * ex + ey * ey)
    return np.sqrt(best)


@njit(cache=True, nogil=True)
def _polyline_clearance(xs, ys, occ, reach, stop):
    """Least distance from the polyline to an occupied square, capped at ``reach``.

    Returns as soon as the distance is below ``stop`` (the exact minimum is
    then not needed).
    """
    rows, cols = occ.shape
    best = reach
    n = xs.shape[0]
    for s in range(max(n - 1, 1)):
        ax = xs[s]
        ay = ys[s]
        bx = xs[min(s + 1, n - 1)]
        by = ys[min(s + 1, n - 1)]
        r0 = max(int(math.floor(min(ax, bx) - best - 0.5)), 0)
        r1 = min(int(math.ceil(max(ax, bx) + best + 0.5)), rows - 1)
        c0 = max(int(math.floor(min(ay, by) - best - 0.5)), 0)
        c1 = min(int(math.ceil(max(ay, by) + best + 0.5)), cols - 1)
        for i in range(r0, r1 + 1):
            for j in range(c0, c1 + 1):
                if occ[i, j]:
                    d = _seg_box_dist(ax, ay, bx, by, float(i), float(j))
                    if d < best:
                        best = d
        if best < stop:
            break
    return best


@njit(cache=True, nogil=True)
def _noisy_clearances(xs, ys, dv, offsets, occ, reach, stop):
    """Body clearance (capped at ``reach``) of each noisy copy of the polyline.

    ``dv`` is the centre-to-centre obstacle distance of each base vertex.  A
    point ``q`` of a noisy segment lies within ``|o| + L / 2`` of one of its
    two base vertices ``v`` (``o`` that vertex's offset, ``L`` the noisy
    segment's length), and a square centred on ``c`` is at least
    ``|q - c| - sqrt(2) / 2`` from ``q``; so every square is at least
    ``min_v(dv - |o|) - L / 2 - sqrt(2) / 2`` from the segment, and a segment
    whose bound is not below the best distance so far is skipped without
    losing exactness.
    """
    m = offsets.shape[0]
    n = xs.shape[0]
    out = np.empty(m)
    nx = np.zeros(n)
    ny = np.zeros(n)
    for i in range(1, n - 1):  # unit normal of the central direction
        ex = xs[i + 1] - xs[i - 1]
        ey = ys[i + 1] - ys[i - 1]
        norm = math.hypot(ex, ey)
        if norm > 0.0:
            nx[i] = -ey / norm
            ny[i] = ex / norm
    px = xs.copy()
    py = ys.copy()
    half_diag = 0.7071067811865476
    sx = np.empty(2)
    sy = np.empty(2)
    for k in range(m):
        for i in range(1, n - 1):
            px[i] = xs[i] + offsets[k, i - 1] * nx[i]
            py[i] = ys[i] + offsets[k, i - 1] * ny[i]
        best = reach
        for s in range(max(n - 1, 1)):
            t = min(s + 1, n - 1)
            oa = abs(offsets[k, s - 1]) if 0 < s < n - 1 else 0.0
            ob = abs(offsets[k, t - 1]) if 0 < t < n - 1 else 0.0
            half = 0.5 * math.hypot(px[t] - px[s], py[t] - py[s])
            lb = min(dv[s] - oa, dv[t] - ob) - half - half_diag
            if lb >= best:
                continue
            sx[0] = px[s]
            sx[1] = px[t]
            sy[0] = py[s]
            sy[1] = py[t]
            d = _polyline_clearance(sx, sy, occ, best, stop)
            if d < best:
                best = d
            if best < stop:
                break
        out[k] = best
    return out


# ------------------------------------------------------------- public
def _check(grid, path):
    require_grid(grid)
    p = as_path(path, grid.shape)
    if len(p) == 0:
        raise InvalidQueryError("the path is empty (no path was found?)")
    return p


def body_clearance(grid, path, *, distance=None):
    """Least distance, in cells, from the path polyline to a real obstacle square.

    Parameters
    ----------
    grid : Grid
    path : array_like, shape (n, 2)
        ``(row, col)`` cells (``plan.path``); one cell is a single point.
    distance : ndarray, optional
        The Euclidean :func:`safenav.obstacle_distance` of ``grid``, if
        already computed; it bounds the search window.

    Returns
    -------
    float
        ``inf`` on a grid without obstacles, ``0.0`` when the polyline
        touches or crosses an obstacle square.

    Examples
    --------
    A diagonal step past a corner keeps sqrt(2)/2 from it:

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0], [1, 0]])
    >>> round(body_clearance(g, [(0, 0), (0, 1)]), 6), round(body_clearance(g, [(0, 0), (1, 1)]), 6)
    (0.5, 0.0)
    """
    p = _check(grid, path)
    occ = grid.occupied
    if not occ.any():
        return math.inf
    if distance is None:
        from .inflation import obstacle_distance

        distance = obstacle_distance(grid, metric="euclidean")
    # point-to-square <= centre-to-centre - 0.5: an exact cap for the window
    return _body_fast(occ, p, distance[p[:, 0], p[:, 1]])


def collides(grid, path, robot_or_radius):
    """Whether a disc robot following ``path`` hits a real obstacle.

    Parameters
    ----------
    grid : Grid
    path : array_like, shape (n, 2)
    robot_or_radius : DiscRobot or float
        A robot, or a radius in cells.

    Returns
    -------
    bool
        ``body_clearance < radius - EPS``: touching is not a collision.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0], [0, 0, 0], [0, 0, 1]])
    >>> collides(g, [(0, 0), (1, 1)], 0.70), collides(g, [(0, 0), (1, 1)], 0.71)
    (False, True)
    """
    robot = _robot(robot_or_radius)
    p = _check(grid, path)
    r = robot.radius_cells(grid)
    if r <= EPS or not grid.occupied.any():
        return False
    xs = p[:, 0].astype(np.float64)
    ys = p[:, 1].astype(np.float64)
    return bool(_polyline_clearance(xs, ys, grid.occupied, r, r - EPS) < r - EPS)


def wilson_interval(successes, n, *, z=1.959963984540054):
    """Wilson score interval for a binomial proportion (95% by default).

    Returns ``(lo, hi)``; ``(nan, nan)`` for ``n == 0``.  Works elementwise
    on arrays.

    Examples
    --------
    >>> [round(v, 4) for v in wilson_interval(0, 10)]
    [0.0, 0.2775]
    """
    k = np.asarray(successes, dtype=np.float64)
    n = np.asarray(n, dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = k / n
        z2 = z * z
        den = 1.0 + z2 / n
        centre = (p + z2 / (2 * n)) / den
        half = z / den * np.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
        lo = np.clip(centre - half, 0.0, 1.0)
        hi = np.clip(centre + half, 0.0, 1.0)
    if lo.ndim == 0:
        return float(lo), float(hi)
    return lo, hi


def _body_fast(occ, path, dv):
    """:func:`body_clearance` without validation (``dv``: centre distances of the path cells)."""
    reach = float(dv.min()) - 0.5 + 1e-6
    if reach <= 0:
        return 0.0
    xs = path[:, 0].astype(np.float64)
    ys = path[:, 1].astype(np.float64)
    return float(min(_polyline_clearance(xs, ys, occ, reach, 0.0), reach))


def _noisy_fast(occ, path, dv, sigma, n_samples, rng, reach, stop):
    """:func:`noisy_clearances` without validation."""
    offsets = rng.standard_normal((int(n_samples), max(len(path) - 2, 0))) * float(sigma)
    xs = path[:, 0].astype(np.float64)
    ys = path[:, 1].astype(np.float64)
    return _noisy_clearances(xs, ys, np.ascontiguousarray(dv, dtype=np.float64), offsets, occ,
                             float(reach), float(stop))


def noisy_clearances(grid, path, sigma, n_samples, rng, reach, stop=0.0, *, distance=None):
    """Body clearances of ``n_samples`` noisy copies of ``path``.

    The building block of :func:`collision_probability`, exposed so that a
    study can evaluate several radii on one set of samples.  ``sigma`` is in
    cells.  Offsets are drawn as one ``(n_samples, len(path) - 2)`` block of
    ``rng.standard_normal``.  A value is exact when it lies in
    ``[stop, reach)``; values at or above ``reach`` read ``reach``, values
    below ``stop`` are some value below ``stop``.  ``distance`` is the
    Euclidean :func:`safenav.obstacle_distance` of ``grid``, if at hand.
    """
    p = _check(grid, path)
    if not grid.occupied.any():
        rng.standard_normal((int(n_samples), max(len(p) - 2, 0)))  # same stream either way
        return np.full(int(n_samples), float(reach))
    if distance is None:
        from .inflation import obstacle_distance

        distance = obstacle_distance(grid, metric="euclidean")
    return _noisy_fast(grid.occupied, p, distance[p[:, 0], p[:, 1]], sigma, n_samples, rng, reach, stop)


def collision_probability(grid, path, radius, *, sigma, n_samples=1000, seed=None, rng=None):
    """Monte Carlo probability that a robot tracking ``path`` with lateral noise collides.

    Parameters
    ----------
    grid : Grid
    path : array_like, shape (n, 2)
    radius : DiscRobot or float
        Robot, or radius in cells.
    sigma : float
        Standard deviation of the lateral offset of each interior vertex, in
        the robot's units (cells for a bare radius); ``0`` gives the
        deterministic :func:`collides`.
    n_samples : int
        Number of noisy copies (>= 1).
    seed, rng
        Seed (int or SeedSequence) or Generator, as for :func:`safenav.random_map`.

    Returns
    -------
    p : float
        Fraction of samples with body clearance below the radius.
    (lo, hi) : (float, float)
        Wilson 95% interval of ``p``.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]])
    >>> path = [(0, c) for c in range(5)]
    >>> p, (lo, hi) = collision_probability(g, path, 0.5, sigma=0.2, n_samples=2000, seed=0)
    >>> 0.8 < p < 0.9, lo < p < hi                   # 1 - 0.5**3 = 0.875
    (True, True)
    """
    from .generators import as_rng

    robot = _robot(radius)
    p = _check(grid, path)
    if isinstance(sigma, (bool, np.bool_)) or not isinstance(sigma, numbers.Real) \
            or not math.isfinite(sigma) or sigma < 0:
        raise InvalidGridError(f"sigma must be a finite number >= 0, got {sigma!r}")
    if isinstance(n_samples, (bool, np.bool_)) or not isinstance(n_samples, numbers.Integral) or n_samples < 1:
        raise InvalidGridError(f"n_samples must be an int >= 1, got {n_samples!r}")
    gen = as_rng(seed, rng)
    r = robot.radius_cells(grid)
    s = robot.to_cells(sigma, grid)
    clear = noisy_clearances(grid, p, s, n_samples, gen, reach=r, stop=r - EPS)
    hits = int(np.count_nonzero(clear < r - EPS)) if r > EPS else 0
    return hits / int(n_samples), wilson_interval(hits, int(n_samples))
