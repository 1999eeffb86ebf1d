"""The occupancy grid and the paper's cell codes.

The paper encodes a map as a matrix of small integers: ``0`` free, ``1``
obstacle, ``2`` virtual obstacle, ``-1`` start and ``-2`` goal.  A
:class:`Grid` keeps the same information as boolean layers, so that real and
virtual obstacles stay distinct everywhere.
"""

import functools
import os

import numpy as np

from .._shared.deprecation import REMOVAL, warn_moved
from ..errors import (
    InvalidGridError,
    InvalidOptionError,
    InvalidQueryError,
    MapTooLargeError,
)

__all__ = [
    "CODES",
    "FREE",
    "GOAL_CODE",
    "OBSTACLE",
    "RESOLUTION_RANGE",
    "START_CODE",
    "VIRTUAL",
    "Grid",
    "check_resolution",
    "check_size",
    "require_grid",
]

#: The paper's cell codes.  The start and goal *codes* are ``START_CODE`` and
#: ``GOAL_CODE``; ``safenav.paper.START`` and ``GOAL`` are the paper's start and
#: goal *cells*.
FREE = 0
OBSTACLE = 1
VIRTUAL = 2
START_CODE = -1
GOAL_CODE = -2
#: Every code a paper-encoded matrix may contain.
CODES = (GOAL_CODE, START_CODE, FREE, OBSTACLE, VIRTUAL)

#: Names of 0.2, renamed so that a code is not mistaken for the paper's start and goal cells.
_RENAMED = {"START": "START_CODE", "GOAL": "GOAL_CODE"}


def __getattr__(name):
    new = _RENAMED.get(name)
    if new is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    warn_moved(f"{__name__}.{name}", f"{__name__}.{new}", removal=REMOVAL)
    return globals()[new]

#: Bytes per cell that loading, inflating and searching a map may need at peak.
BYTES_PER_CELL = 64
#: The resolutions (metres per cell) a grid accepts: a nanometre to a million kilometres.
#: Anything outside is a typo or a hostile file, and would overflow a radius-to-cells conversion.
RESOLUTION_RANGE = (1e-9, 1e9)


def check_resolution(resolution, what="resolution"):
    """``resolution`` as a float in :data:`RESOLUTION_RANGE`, else :class:`InvalidGridError`.

    A bool or a non-numeric object (not a string) is a :class:`TypeError`.

    The loaders and the :class:`Grid` constructor apply the same rule.

    Examples
    --------
    >>> check_resolution("0.05")
    0.05
    >>> check_resolution(1e-320)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidGridError: resolution must be a number of metres per cell in [...], got 1e-320
    """
    if isinstance(resolution, (bool, np.bool_)):
        raise TypeError(f"{what} must be a number of metres per cell, got {resolution!r}")
    try:
        res = float(resolution)
    except TypeError:
        raise TypeError(f"{what} must be a number of metres per cell, got {type(resolution).__name__}") from None
    except (ValueError, OverflowError):
        shown = repr(resolution) if len(repr(resolution)) <= 60 else type(resolution).__name__
        raise InvalidGridError(f"{what} must be a number of metres per cell, got {shown}") from None
    lo, hi = RESOLUTION_RANGE
    if not (lo <= res <= hi):  # also refuses nan and inf
        raise InvalidGridError(f"{what} must be a number of metres per cell in [{lo!r}, {hi!r}], "
                               f"got {res!r}")
    return res


@functools.lru_cache(maxsize=1)
def _available_memory():
    """Physical memory in bytes that a map may use (half of the machine's; read once)."""
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // 2
    except (ValueError, OSError, AttributeError):  # pragma: no cover - non-POSIX
        return 8 << 30


def check_size(shape, *, what="map", bytes_per_cell=BYTES_PER_CELL):
    """Refuse, before allocating anything, a map too large for this machine.

    Parameters
    ----------
    shape : tuple of int
        ``(rows, cols)`` of the map.
    what : str
        What is being sized, for the message (a file name, say).
    bytes_per_cell : int
        Peak bytes per cell of the work to be done.

    Raises
    ------
    MapTooLargeError
        When ``rows * cols * bytes_per_cell`` exceeds half the physical memory.

    Examples
    --------
    >>> check_size((512, 512))
    >>> check_size((10**6, 10**6))
    Traceback (most recent call last):
    ...
    safenav.errors.MapTooLargeError: map of 1000000 x 1000000 cells would need about 64000.0 GB ...
    """
    rows, cols = (int(s) for s in shape)
    if rows < 0 or cols < 0:
        raise InvalidGridError(f"{what}: negative shape {rows} x {cols}")
    need = rows * cols * bytes_per_cell
    have = _available_memory()
    if need > have:
        gb = need / 1e9 if need < 10**300 else float("inf")
        raise MapTooLargeError(
            f"{what} of {rows} x {cols} cells would need about {gb:.1f} GB "
            f"({bytes_per_cell} bytes per cell); at most {have / 1e9:.1f} GB is available"
        )


def _as_cell(cell, shape, what):
    """Validate ``cell`` as an in-bounds ``(row, col)`` pair of Python ints."""
    if cell is None:
        return None
    try:
        r, c = cell
    except (TypeError, ValueError):
        raise InvalidQueryError(f"{what} must be a (row, col) pair, got {cell!r}") from None
    out = []
    for v in (r, c):
        if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)):
            if isinstance(v, (float, np.floating)) and float(v).is_integer():
                v = int(v)
            else:
                raise InvalidQueryError(f"{what} must have integer coordinates, got {cell!r}")
        out.append(int(v))
    r, c = out
    if not (0 <= r < shape[0] and 0 <= c < shape[1]):
        raise InvalidQueryError(
            f"{what} {(r, c)} is outside the grid of {shape[0]} rows x {shape[1]} columns"
        )
    return (r, c)


def _as_occupancy(occupancy, shape):
    """``occupancy`` as a read-only int8 array of -1..100, or None."""
    if occupancy is None:
        return None
    a = np.asarray(occupancy)
    if a.shape != shape:
        raise InvalidGridError(f"occupancy has shape {a.shape}, expected {shape}")
    if a.dtype.kind not in "iu":
        if a.dtype.kind != "f" or not np.isfinite(a).all() or (a != np.round(a)).any():
            raise InvalidGridError(f"occupancy must hold integers -1..100, got dtype {a.dtype}")
    if a.size and (a.min() < -1 or a.max() > 100):  # two reductions, no full-size temporaries
        r, c = np.argwhere((a < -1) | (a > 100))[0]
        raise InvalidGridError(f"occupancy must be -1 (unknown) or 0..100; cell ({r}, {c}) is "
                               f"{a[r, c].item()!r}")
    out = np.array(a, dtype=np.int8, copy=True)
    out.setflags(write=False)
    return out


def _as_bool_layer(array, name, shape=None):
    a = np.asarray(array)
    if a.ndim != 2:
        raise InvalidGridError(f"{name} must be a 2-D array, got {a.ndim}-D with shape {a.shape}")
    if a.size == 0:
        raise InvalidGridError(f"{name} is empty (shape {a.shape}); a grid needs at least one cell")
    if shape is not None and a.shape != shape:
        raise InvalidGridError(f"{name} has shape {a.shape}, expected {shape}")
    if a.dtype != bool:
        if a.dtype.kind not in "biuf":
            raise InvalidGridError(f"{name} must be boolean or numeric, got dtype {a.dtype}")
        if a.dtype.kind == "f" and not np.isfinite(a).all():
            r, c = np.argwhere(~np.isfinite(a))[0]
            raise InvalidGridError(f"{name} has a non-finite value at cell ({r}, {c})")
        bad = (a != 0) & (a != 1)
        if bad.any():
            r, c = np.argwhere(bad)[0]
            raise InvalidGridError(
                f"{name} must hold only 0/1 or booleans; cell ({r}, {c}) is {a[r, c].item()!r}"
            )
        a = a != 0
    out = np.array(a, dtype=bool, copy=True)
    out.setflags(write=False)
    return out


class Grid:
    """An occupancy grid with real and virtual obstacles, start and goal.

    Parameters
    ----------
    occupied : array_like of bool, shape (rows, cols)
        Real obstacles.
    virtual : array_like of bool, optional
        Virtual obstacles (the paper's code ``2``).  Cells that are also
        occupied are counted as real obstacles only.
    start, goal : (int, int), optional
        ``(row, col)`` of the start and goal cells.
    resolution : float, optional
        Metres per cell (default 1.0).
    origin : tuple of float, optional
        ROS-style pose ``(x, y, yaw)`` of the lower-left corner of the map,
        kept so that a ROS map round-trips.  Default ``(0, 0, 0)``.
    name : str, optional
        A label (the file a map came from, say).
    occupancy : array_like of int, optional
        The graded occupancy a ROS map file gives each cell, as map_server
        publishes it: ``0`` free .. ``100`` occupied, ``-1`` unknown
        (``int8``, read-only).  Kept for information and for soft costs
        (:meth:`occupancy_weights`); planning uses ``occupied`` and
        ``virtual`` only.  ``None`` (the default) for maps without one.
        :meth:`replace` keeps it; ``==`` ignores it.

    Attributes
    ----------
    occupied, virtual, blocked, free : ndarray of bool
        Read-only layers; ``blocked = occupied | virtual``.
    shape : (int, int)
    start, goal : (int, int) or None

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 1],
    ...                         [ 0, 0, 1],
    ...                         [ 0, 0, -2]])
    >>> g.start, g.goal, g.shape
    ((0, 0), (2, 2), (3, 3))
    >>> int(g.occupied.sum())
    2
    >>> g.codes().tolist()
    [[-1, 0, 1], [0, 0, 1], [0, 0, -2]]
    """

    __slots__ = ("goal", "name", "occupancy", "occupied", "origin", "resolution", "start", "virtual")

    def __init__(self, occupied, *, virtual=None, start=None, goal=None,
                 resolution=1.0, origin=(0.0, 0.0, 0.0), name=None, occupancy=None):
        occ = _as_bool_layer(occupied, "occupied")
        check_size(occ.shape, what=name or "grid", bytes_per_cell=1)
        if virtual is None:
            virt = np.zeros(occ.shape, dtype=bool)
            virt.setflags(write=False)
        else:
            virt = _as_bool_layer(virtual, "virtual", occ.shape)
            if (virt & occ).any():
                virt = virt & ~occ
                virt.setflags(write=False)
        res = check_resolution(resolution)
        try:
            org = tuple(float(v) for v in origin)
        except (TypeError, ValueError):
            raise InvalidGridError(f"origin must be (x, y, yaw), got {origin!r}") from None
        if len(org) == 2:
            org = (*org, 0.0)
        if len(org) != 3 or not all(np.isfinite(org)):
            raise InvalidGridError(f"origin must be three finite numbers (x, y, yaw), got {origin!r}")
        object.__setattr__(self, "occupied", occ)
        object.__setattr__(self, "virtual", virt)
        object.__setattr__(self, "start", _as_cell(start, occ.shape, "start"))
        object.__setattr__(self, "goal", _as_cell(goal, occ.shape, "goal"))
        object.__setattr__(self, "resolution", res)
        object.__setattr__(self, "origin", org)
        object.__setattr__(self, "name", None if name is None else str(name))
        object.__setattr__(self, "occupancy", _as_occupancy(occupancy, occ.shape))

    def __setattr__(self, key, value):
        raise AttributeError("Grid is immutable; use Grid.replace(...) for a modified copy")

    def __reduce__(self):  # pickle and copy.deepcopy rebuild through the constructor
        return (_rebuild_grid, (self.occupied, self.virtual, self.start, self.goal,
                                self.resolution, self.origin, self.name, self.occupancy))

    # ------------------------------------------------------------------ codes
    @classmethod
    def from_codes(cls, codes, *, resolution=1.0, origin=(0.0, 0.0, 0.0), name=None):
        """Build a grid from the paper's integer encoding.

        Parameters
        ----------
        codes : array_like of int, shape (rows, cols)
            ``0`` free, ``1`` obstacle, ``2`` virtual, ``-1`` start, ``-2`` goal.
            At most one start and one goal.
        resolution, origin, name
            As for :class:`Grid`.

        Raises
        ------
        InvalidGridError
            For a non-2-D array, a non-integer or unknown code (naming the
            cell), or more than one start or goal.

        Examples
        --------
        >>> Grid.from_codes([[0, 3]])
        Traceback (most recent call last):
        ...
        safenav.errors.InvalidGridError: code 3 at cell (0, 1) is not one of -2 (goal), -1 (start), ...
        """
        a = np.asarray(codes)
        if a.dtype == object:
            try:
                a = a.astype(float)
            except (TypeError, ValueError):
                raise InvalidGridError("codes must be a 2-D array of integers") from None
        if a.ndim != 2:
            raise InvalidGridError(f"codes must be a 2-D array, got {a.ndim}-D with shape {a.shape}")
        if a.size == 0:
            raise InvalidGridError(f"codes is empty (shape {a.shape}); a grid needs at least one cell")
        if a.dtype.kind == "b":
            a = a.astype(np.int8)
        if a.dtype.kind not in "iuf":
            raise InvalidGridError(f"codes must be integers, got dtype {a.dtype}")
        if a.dtype.kind == "f":
            bad = ~np.isfinite(a) | (a != np.round(a))
            if bad.any():
                r, c = np.argwhere(bad)[0]
                raise InvalidGridError(f"code {a[r, c].item()!r} at cell ({r}, {c}) is not an integer")
        bad = ~np.isin(a, CODES)
        if bad.any():
            r, c = np.argwhere(bad)[0]
            v = a[r, c]
            v = int(v) if float(v).is_integer() else v
            raise InvalidGridError(
                f"code {v} at cell ({r}, {c}) is not one of -2 (goal), -1 (start), "
                "0 (free), 1 (obstacle), 2 (virtual)"
            )
        ends = {}
        for code, label in ((START_CODE, "start"), (GOAL_CODE, "goal")):
            cells = np.argwhere(a == code)
            if len(cells) > 1:
                listed = ", ".join(str(tuple(int(x) for x in rc)) for rc in cells[:4])
                raise InvalidGridError(f"{len(cells)} {label} cells (code {code}) at {listed}; "
                                       "expected at most one")
            ends[label] = tuple(int(x) for x in cells[0]) if len(cells) else None
        return cls(a == OBSTACLE, virtual=a == VIRTUAL, start=ends["start"], goal=ends["goal"],
                   resolution=resolution, origin=origin, name=name)

    def codes(self):
        """The grid in the paper's encoding, as an ``int8`` array.

        Start and goal are written over whatever their cells hold.
        """
        out = np.zeros(self.shape, dtype=np.int8)
        out[self.virtual] = VIRTUAL
        out[self.occupied] = OBSTACLE
        if self.start is not None:
            out[self.start] = START_CODE
        if self.goal is not None:
            out[self.goal] = GOAL_CODE
        return out

    # ------------------------------------------------------------- derived
    @property
    def shape(self):
        """``(rows, cols)`` of the grid."""
        return self.occupied.shape

    @property
    def blocked(self):
        """Cells the search may not enter: real or virtual obstacles."""
        return self.occupied | self.virtual

    @property
    def free(self):
        """Cells that are neither real nor virtual obstacles."""
        return ~self.blocked

    def replace(self, **changes):
        """A copy with some fields replaced (``virtual=``, ``start=``, ...)."""
        fields = {k: getattr(self, k) for k in ("occupied", "virtual", "start", "goal",
                                               "resolution", "origin", "name", "occupancy")}
        unknown = set(changes) - set(fields)
        if unknown:
            raise TypeError(f"Grid.replace got unknown fields {sorted(unknown)}")
        fields.update(changes)
        occupied = fields.pop("occupied")
        return Grid(occupied, **fields)

    def occupancy_weights(self, *, alpha=1.0):
        """Per-cell weights for the soft-cost planner from :attr:`occupancy`.

        ``weight = 1 + alpha * occupancy / 100`` on cells with an occupancy
        0..100, and ``1 + alpha`` on unknown cells (-1), so that
        ``sn.astar(grid, weights=grid.occupancy_weights(alpha=4))`` prefers
        cells a ROS scale-mode map calls freer.

        Parameters
        ----------
        alpha : float
            Extra cost, in multiples of a free step, of a fully occupied cell
            (finite, >= 0).

        Returns
        -------
        ndarray of float64, shape ``grid.shape``

        Raises
        ------
        InvalidGridError
            When the grid has no occupancy layer.
        InvalidOptionError
            For a negative or non-finite ``alpha`` (:class:`TypeError` for a non-number).

        Examples
        --------
        >>> g = Grid([[0, 0, 1]], occupancy=[[0, 50, 100]])
        >>> g.occupancy_weights(alpha=2).tolist()
        [[1.0, 2.0, 3.0]]
        """
        if isinstance(alpha, (bool, np.bool_)) or not isinstance(alpha, (int, float, np.number)):
            raise TypeError(f"alpha must be a number, got {type(alpha).__name__}")
        a = float(alpha)
        if not np.isfinite(a) or a < 0:
            raise InvalidOptionError(f"alpha must be a finite number >= 0, got {alpha!r}")
        if self.occupancy is None:
            raise InvalidGridError("this grid has no occupancy layer (only ROS map files give one)")
        occ = self.occupancy.astype(np.float64)
        occ[self.occupancy < 0] = 100.0
        return 1.0 + a * occ / 100.0

    def with_endpoints(self, start=None, goal=None):
        """A copy with a new start and/or goal (``None`` keeps the current one)."""
        return self.replace(start=self.start if start is None else start,
                            goal=self.goal if goal is None else goal)

    # ------------------------------------------------------- world frame
    def to_world(self, row, col):
        """World coordinates ``(x, y)`` in metres of the centre of cell ``(row, col)``.

        The ROS convention of ``map_server``: :attr:`origin` ``(x0, y0, yaw)``
        is the pose of the lower-left corner of the lower-left cell (the last
        row, column 0), x grows with the column and y *upwards*, i.e. against
        the row; ``yaw`` (counter-clockwise, radians) turns the map about that
        corner.  So cell ``(row, col)`` is centred on
        ``(x0, y0) + R(yaw) @ ((col + 0.5) * res, (rows - row - 0.5) * res)``.

        Parameters
        ----------
        row, col : int or array_like of int
            Cells (they need not be inside the grid).

        Returns
        -------
        (float, float) or (ndarray, ndarray)
            Floats for scalar input, arrays (broadcast) otherwise.

        Examples
        --------
        A ROS map of 4 x 2.5 m whose lower-left corner is at (-2, -1.25):

        >>> g = Grid([[0] * 8] * 5, resolution=0.5, origin=(-2.0, -1.25, 0.0))
        >>> g.to_world(4, 0), g.to_world(0, 7)
        ((-1.75, -1.0), (1.75, 1.0))
        >>> g.to_cell(*g.to_world(0, 7))
        (0, 7)
        """
        r = np.asarray(row, dtype=np.float64)
        c = np.asarray(col, dtype=np.float64)
        if not (np.isfinite(r).all() and np.isfinite(c).all()):
            raise InvalidQueryError(f"cells must be finite numbers, got row={row!r}, col={col!r}")
        res = self.resolution
        u = (c + 0.5) * res
        v = (self.shape[0] - r - 0.5) * res
        x0, y0, yaw = self.origin
        if yaw:
            cy, sy = np.cos(yaw), np.sin(yaw)
            u, v = cy * u - sy * v, sy * u + cy * v
        x, y = x0 + u, y0 + v
        if x.ndim == 0:
            return float(x), float(y)
        return x, y

    def to_cell(self, x, y):
        """The cell ``(row, col)`` holding the world point ``(x, y)`` (metres), ROS convention.

        The inverse of :meth:`to_world` (see there for the frame).  A point on
        the edge between two cells belongs to the one of larger column and of
        smaller row (``floor``, as ROS ``worldToMap`` does in the map frame).

        Parameters
        ----------
        x, y : float or array_like of float

        Returns
        -------
        (int, int) or (ndarray, ndarray)
            Python ints for scalar input, int64 arrays otherwise.

        Raises
        ------
        InvalidQueryError
            For a non-finite coordinate or a point outside the map (naming
            the point and the map's extent).
        TypeError
            For a coordinate that is not a number.

        Examples
        --------
        >>> g = Grid([[0] * 8] * 5, resolution=0.5, origin=(-2.0, -1.25, 0.0))
        >>> g.to_cell(-1.9, -1.2), g.to_cell(1.9, 1.2)
        ((4, 0), (0, 7))
        >>> g.to_cell(2.5, 0.0)
        Traceback (most recent call last):
        ...
        safenav.errors.InvalidQueryError: point (2.5, 0) m is outside the map, which spans x -2 .. 2 m, ...
        """
        for name, v in (("x", x), ("y", y)):
            if isinstance(v, (bool, np.bool_, str, bytes)):
                raise TypeError(f"{name} must be a number of metres, got {type(v).__name__}")
        try:
            px = np.asarray(x, dtype=np.float64)
            py = np.asarray(y, dtype=np.float64)
        except (TypeError, ValueError):
            raise TypeError(f"x and y must be numbers of metres, got {x!r}, {y!r}") from None
        if not (np.isfinite(px).all() and np.isfinite(py).all()):
            raise InvalidQueryError(f"world point must be finite, got ({x!r}, {y!r})")
        x0, y0, yaw = self.origin
        u, v = px - x0, py - y0
        if yaw:
            cy, sy = np.cos(yaw), np.sin(yaw)
            u, v = cy * u + sy * v, -sy * u + cy * v
        res = self.resolution
        rows, cols = self.shape
        col = np.floor(u / res)
        row = rows - 1 - np.floor(v / res)
        bad = (col < 0) | (col >= cols) | (row < 0) | (row >= rows)
        if bad.any():
            i = np.argwhere(np.atleast_1d(bad))[0][0]
            bx, by = np.atleast_1d(np.broadcast_to(px, bad.shape))[i], np.atleast_1d(
                np.broadcast_to(py, bad.shape))[i]
            (ax, ay), (bx2, by2) = self.to_world(rows - 0.5, -0.5), self.to_world(-0.5, cols - 0.5)
            span = (f"x {min(ax, bx2):.6g} .. {max(ax, bx2):.6g} m, "
                    f"y {min(ay, by2):.6g} .. {max(ay, by2):.6g} m")
            raise InvalidQueryError(f"point ({bx:.6g}, {by:.6g}) m is outside the map, which spans {span}")
        row, col = row.astype(np.int64), col.astype(np.int64)
        if row.ndim == 0:
            return int(row), int(col)
        return row, col

    def cell(self, cell, what="cell"):
        """Validate ``cell`` as an in-bounds ``(row, col)`` and return it."""
        return _as_cell(cell, self.shape, what)

    def check_endpoint(self, cell, what):
        """Raise :class:`InvalidQueryError` if ``cell`` is outside or on a real obstacle."""
        cell = _as_cell(cell, self.shape, what)
        if cell is None:
            code = START_CODE if what == "start" else GOAL_CODE
            raise InvalidQueryError(f"no {what} given and the grid has none (code {code})")
        if self.occupied[cell]:
            raise InvalidQueryError(f"{what} {cell} is on a real obstacle")
        return cell

    def __eq__(self, other):
        if not isinstance(other, Grid):
            return NotImplemented
        return (self.shape == other.shape and np.array_equal(self.occupied, other.occupied)
                and np.array_equal(self.virtual, other.virtual) and self.start == other.start
                and self.goal == other.goal and self.resolution == other.resolution
                and self.origin == other.origin)

    __hash__ = None

    def __repr__(self):
        r, c = self.shape
        parts = [f"{r}x{c}", f"{int(self.occupied.sum())} obstacle",
                 f"{int(self.virtual.sum())} virtual"]
        if self.start is not None:
            parts.append(f"start={self.start}")
        if self.goal is not None:
            parts.append(f"goal={self.goal}")
        if self.resolution != 1.0:
            parts.append(f"resolution={self.resolution:g} m")
        if self.name:
            parts.append(f"name={self.name!r}")
        return f"Grid({', '.join(parts)})"


def _rebuild_grid(occupied, virtual, start, goal, resolution, origin, name, occupancy):
    return Grid(occupied, virtual=virtual, start=start, goal=goal, resolution=resolution,
                origin=origin, name=name, occupancy=occupancy)


def require_grid(grid, what="grid"):
    """Return ``grid`` if it is a :class:`Grid`, else raise :class:`TypeError` naming ``what``.

    Examples
    --------
    >>> require_grid([[0, 1]])
    Traceback (most recent call last):
    ...
    TypeError: grid must be a safenav.Grid (build one with Grid.from_codes or load_map), got list
    """
    if not isinstance(grid, Grid):
        raise TypeError(f"{what} must be a safenav.Grid (build one with Grid.from_codes or "
                        f"load_map), got {type(grid).__name__}")
    return grid
