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
  polyline collides when its *body gap* (body clearance minus ``r``) is at
  most :data:`CONTACT_TOL` (``1e-9`` cells): **contact is a collision**.  So
  a robot of radius 0.5 cells moving along a wall through the centres of the
  cells next to it (body clearance 0.5, gap 0) collides; one of radius
  ``0.5 - 2e-9`` does not.  The tolerance only absorbs rounding in the
  geometry; it is far below any physical margin.
* **Tracking noise.**  :func:`collision_probability` moves every interior
  vertex of the polyline sideways (perpendicular to the local direction of
  travel, the direction from the previous to the next vertex) by an
  independent normal offset of standard deviation ``sigma``; start and goal
  stay exact (the robot is at rest there).  The probability is the fraction
  of seeded Monte Carlo samples that collide, with a Wilson score interval.

Examples
--------
>>> import safenav as sn
>>> from safenav.safety.robot import body_clearance
>>> g = sn.Grid.from_codes([[0, 0, 0],
...                         [1, 1, 1]])
>>> path = [(0, 0), (0, 1), (0, 2)]          # along the wall
>>> body_clearance(g, path)
0.5
>>> sn.collides(g, path, radius_cells=0.4), sn.collides(g, path, radius_cells=0.5)   # contact collides
(False, True)
"""

import math
import numbers
from dataclasses import dataclass

import numpy as np

from .._shared.contact import CONTACT_TOL
from .._shared.deprecation import REMOVAL, deprecate_parameter, warn_moved
from .._shared.rng import as_rng
from ..errors import InvalidOptionError, InvalidQueryError
from ..maps.grid import require_grid
from . import _geometry
from ._geometry import polyline_clearance
from .metrics import as_path

__all__ = [
    "CONTACT_TOL",
    "TURTLEBOT3_BURGER",
    "TURTLEBOT3_WAFFLE",
    "CollisionEstimate",
    "DiscRobot",
    "body_clearance",
    "collides",
    "collision_probability",
    "noisy_clearances",
    "wilson_interval",
]

#: Unvalidated inner-loop helpers 0.2 exported from this module (now in the private ``_geometry``).
_PRIVATE_NOW = ("noisy_polyline_clearances", "polyline_body_clearance")


def __getattr__(name):
    if name in _PRIVATE_NOW:
        warn_moved(f"{__name__}.{name} (an unvalidated internal)",
                   f"{__name__}.{name.replace('polyline_', '')} (validated)", removal=REMOVAL)
        return getattr(_geometry, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

# CONTACT_TOL (1e-9 cells; a body gap <= CONTACT_TOL is a collision) lives in safenav._shared.contact,
# shared with the maps wing's configuration-space inflation; it stays public here.


def _real(value, name, *, positive=False):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v) or v < 0 or (positive and v == 0):
        raise InvalidOptionError(f"{name} must be a finite number {'>' if positive else '>='} 0, got {value!r}")
    return v


@dataclass(frozen=True)
class DiscRobot:
    """A round robot, its radius given in metres or in cells (exactly one).

    Parameters
    ----------
    radius_m : float, optional
        Radius in metres (converted with the grid's ``resolution``).
    radius_cells : float, optional
        Radius in cells.
    name : str
        A label for tables and plots.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 1]], resolution=0.05)
    >>> sn.DiscRobot(radius_m=0.1).in_cells(g)
    2.0
    >>> TURTLEBOT3_WAFFLE.radius_m
    0.22
    """

    radius_m: float = None
    radius_cells: float = None
    name: str = ""

    def __post_init__(self):
        if (self.radius_m is None) == (self.radius_cells is None):
            raise InvalidOptionError("give exactly one of radius_m= and radius_cells=")
        field = "radius_m" if self.radius_m is not None else "radius_cells"
        object.__setattr__(self, field, _real(getattr(self, field), field))

    def in_cells(self, grid):
        """The radius in cells of ``grid``."""
        if self.radius_cells is not None:
            return self.radius_cells
        return self.radius_m / grid.resolution


#: TurtleBot3 Burger, radius 0.105 m (the ``robot_radius`` of its Nav2 configuration).
TURTLEBOT3_BURGER = DiscRobot(radius_m=0.105, name="TurtleBot3 Burger")
#: TurtleBot3 Waffle, radius 0.22 m (the ``robot_radius`` of its Nav2 configuration).
TURTLEBOT3_WAFFLE = DiscRobot(radius_m=0.22, name="TurtleBot3 Waffle")


def _radius_cells(grid, robot, radius_m, radius_cells, func):
    """The robot's radius in cells of ``grid``: exactly one of a DiscRobot, ``radius_m``, ``radius_cells``."""
    if robot is not None and not isinstance(robot, DiscRobot):
        if isinstance(robot, (bool, np.bool_)) or not isinstance(robot, numbers.Real):
            raise TypeError(f"{func}(): robot must be a DiscRobot, got {type(robot).__name__}")
        if radius_m is not None or radius_cells is not None:
            raise InvalidOptionError(f"{func}(): give exactly one of robot, radius_m= and radius_cells=")
        warn_moved(f"{func}(grid, path, <number>) (a radius in cells given by position)",
                   f"{func}(grid, path, radius_cells=...) or radius_m=", removal=REMOVAL, stacklevel=4)
        robot, radius_cells = None, robot
    given = [robot is not None, radius_m is not None, radius_cells is not None]
    if sum(given) != 1:
        raise InvalidOptionError(f"{func}(): give exactly one of robot (a DiscRobot), radius_m= and radius_cells=")
    if robot is not None:
        return robot.in_cells(grid)
    if radius_m is not None:
        return _real(radius_m, "radius_m") / grid.resolution
    return _real(radius_cells, "radius_cells")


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
        from ..maps.inflation import obstacle_distance

        distance = obstacle_distance(grid, metric="euclidean")
    # point-to-square <= centre-to-centre - 0.5: an exact cap for the window
    return _geometry.polyline_body_clearance(occ, p, distance[p[:, 0], p[:, 1]])


def collides(grid, path, robot=None, *, radius_m=None, radius_cells=None):
    """Whether a disc robot following ``path`` touches or hits a real obstacle.

    Parameters
    ----------
    grid : Grid
    path : array_like, shape (n, 2)
    robot : DiscRobot, optional
        The robot; or give its radius by keyword instead.
    radius_m, radius_cells : float, optional
        The robot's radius in metres (with the grid's ``resolution``) or in
        cells.  Give exactly one of ``robot``, ``radius_m`` and
        ``radius_cells``.  (A bare number in place of ``robot`` is the
        deprecated 0.2 call, read as cells; removed in 0.4.0.)

    Returns
    -------
    bool
        ``body_clearance - radius <= CONTACT_TOL``: contact is a collision.

    Raises
    ------
    InvalidOptionError
        Not exactly one of ``robot``, ``radius_m``, ``radius_cells``, or a
        negative radius.
    InvalidQueryError
        An empty path, or a cell outside the grid.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0], [0, 0, 0], [0, 0, 1]], resolution=0.1)
    >>> collides(g, [(0, 0), (1, 1)], radius_cells=0.70), collides(g, [(0, 0), (1, 1)], radius_cells=0.71)
    (False, True)
    >>> collides(g, [(0, 0), (1, 1)], radius_m=0.075)
    True
    >>> collides(g, [(0, 0), (1, 1)], sn.DiscRobot(radius_cells=2 ** -0.5))   # exact contact
    True
    """
    r = _radius_cells(grid, robot, radius_m, radius_cells, "collides")
    p = _check(grid, path)
    if not grid.occupied.any():
        return False
    xs = p[:, 0].astype(np.float64)
    ys = p[:, 1].astype(np.float64)
    limit = r + CONTACT_TOL
    return bool(polyline_clearance(xs, ys, grid.occupied, limit + CONTACT_TOL, limit) <= limit)


def wilson_interval(successes, n, *, z=1.959963984540054):
    """Wilson score interval for a binomial proportion (95% by default).

    Returns ``(lo, hi)``; ``(nan, nan)`` for ``n == 0``.  Works elementwise
    on arrays.

    Examples
    --------
    >>> [round(v, 4) for v in wilson_interval(0, 10)]
    [0.0, 0.2775]
    """
    for value, name in ((successes, "successes"), (n, "n")):
        kind = np.asarray(value).dtype.kind
        if kind not in "iuf":
            raise TypeError(f"{name} must be a count (int or float array), got {value!r}")
    k = np.asarray(successes, dtype=np.float64)
    n = np.asarray(n, dtype=np.float64)
    if np.any(k < 0) or np.any(n < 0) or np.any(k > n):
        raise InvalidOptionError(f"need 0 <= successes <= n, got successes={successes!r}, n={n!r}")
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


def noisy_clearances(grid, path, sigma_cells, n_samples, rng, reach, stop=0.0):
    """Body clearances of ``n_samples`` noisy copies of ``path``.

    The building block of :func:`collision_probability`, exposed so that a
    study can evaluate several radii on one set of samples.  ``sigma_cells``
    is the lateral noise in cells.  Offsets are drawn as one
    ``(n_samples, len(path) - 2)`` block of ``rng.standard_normal``.  A value
    is exact when it lies in ``[stop, reach)``; values at or above ``reach``
    read ``reach``, values below ``stop`` are some value below ``stop``.
    """
    p = _check(grid, path)
    z = rng.standard_normal((int(n_samples), max(len(p) - 2, 0)))
    if not grid.occupied.any():
        return np.full(int(n_samples), float(reach))
    return _geometry.noisy_polyline_clearances(grid.occupied, p, z * float(sigma_cells), reach, stop)


@dataclass(frozen=True)
class CollisionEstimate:
    """A Monte Carlo collision probability (:func:`collision_probability`).

    Attributes
    ----------
    p : float
        Fraction of the ``n`` noisy runs that touch or hit an obstacle.
    lo, hi : float
        Wilson 95% interval of ``p``.
    n : int
        Samples drawn.
    hits : int
        Samples that collided.
    radius_cells, sigma_cells : float
        The robot radius and the lateral noise, in cells.
    message : str
        One sentence saying the above.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0], [1, 1, 1]])
    >>> est = sn.collision_probability(g, [(0, 0), (0, 1), (0, 2)], radius_cells=0.5, sigma_cells=0.0,
    ...                                n_samples=3, seed=0)
    >>> est.p, est.hits, est.n
    (1.0, 3, 3)
    """

    p: float
    lo: float
    hi: float
    n: int
    hits: int
    radius_cells: float
    sigma_cells: float
    message: str


@deprecate_parameter("sigma", "sigma_cells")
@deprecate_parameter("radius", "radius_cells")
def collision_probability(grid, path, robot=None, *, radius_m=None, radius_cells=None, sigma_cells=None,
                          sigma_m=None, n_samples=1000, seed=None, rng=None):
    """Monte Carlo probability that a robot tracking ``path`` with lateral noise collides.

    Parameters
    ----------
    grid : Grid
    path : array_like, shape (n, 2)
    robot : DiscRobot, optional
        The robot; or give its radius by keyword instead.
    radius_m, radius_cells : float, optional
        As for :func:`collides` (exactly one of ``robot``, ``radius_m``,
        ``radius_cells``; 0.2's ``radius=`` is the deprecated name of
        ``radius_cells=``).
    sigma_cells, sigma_m : float
        Standard deviation of the lateral offset of each interior vertex, in
        cells or in metres (give exactly one); ``0`` gives the deterministic
        :func:`collides`.  (0.2's ``sigma=`` is the deprecated name of
        ``sigma_cells=``, removed in 0.4.0.)
    n_samples : int
        Number of noisy copies (>= 1).
    seed, rng
        Seed (int or SeedSequence) or Generator, as for :func:`safenav.random_map`.

    Returns
    -------
    CollisionEstimate
        ``.p`` with its Wilson 95% interval ``.lo``, ``.hi``.  Contact is a
        collision (see the module notes).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]])
    >>> path = [(0, c) for c in range(5)]
    >>> est = collision_probability(g, path, radius_cells=0.4, sigma_cells=0.2, n_samples=4000, seed=0)
    >>> q = 1 - (1 - 0.3085) ** 3     # 3 vertices, each >= 0.1 cells towards the wall w.p. P(z > 0.5)
    >>> est.lo < q < est.hi, est.n
    (True, 4000)
    >>> collision_probability(g, path, radius_cells=0.5, sigma_cells=0.0, n_samples=5, seed=0).p   # contact
    1.0
    """
    r = _radius_cells(grid, robot, radius_m, radius_cells, "collision_probability")
    p = _check(grid, path)
    if (sigma_cells is None) == (sigma_m is None):
        raise InvalidOptionError("give exactly one of sigma_cells= and sigma_m=")
    s = _real(sigma_cells, "sigma_cells") if sigma_m is None else _real(sigma_m, "sigma_m") / grid.resolution
    if isinstance(n_samples, (bool, np.bool_)) or not isinstance(n_samples, numbers.Integral):
        raise TypeError(f"n_samples must be an int >= 1, got {n_samples!r}")
    if n_samples < 1:
        raise InvalidOptionError(f"n_samples must be an int >= 1, got {n_samples!r}")
    gen = as_rng(seed, rng)
    limit = r + CONTACT_TOL
    clear = noisy_clearances(grid, p, s, n_samples, gen, reach=limit + CONTACT_TOL, stop=limit)
    n = int(n_samples)
    hits = int(np.count_nonzero(clear <= limit))
    lo, hi = wilson_interval(hits, n)
    msg = (f"{hits} of {n} noisy runs ({100 * hits / n:.1f}%, 95% CI {100 * lo:.1f}-{100 * hi:.1f}%) "
           f"of a robot of radius {r:g} cells with lateral noise sigma = {s:g} cells touch or hit "
           "an obstacle")
    return CollisionEstimate(hits / n, lo, hi, n, hits, r, s, msg)
