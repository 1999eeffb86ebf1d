"""The explorer's model and view: plan for one setting, draw it by updating artists.

:class:`ExplorerModel` holds one map and answers "what does the planner do
with these settings?" (:meth:`ExplorerModel.compute` returns a
:class:`Snapshot`); every number in it comes from the library
(:func:`safenav.inflate`, :func:`safenav.soft_costmap`, :func:`safenav.astar`,
:func:`safenav.paper.path_numbers`, :func:`safenav.body_clearance`,
:func:`safenav.collides`, :func:`safenav.max_safe_inflation`).  What depends
only on the map (the obstacle distance, the heat map) or only on the query
(the classical path, the inflation limits) is computed once and kept.

:class:`ExplorerPlot` draws a snapshot into a matplotlib figure made once;
:meth:`ExplorerPlot.show` updates the image and the lines in place, so a
redraw costs one plan and a few ``set_data`` calls, never a new figure.
:func:`safenav.interactive.widgets.explorer` puts both behind ipywidgets controls and an
ipympl canvas; :func:`safenav.interactive.widgets.explorer_figure` draws one setting
through the same code.

The three shapes of inflation (``SHAPES``), each amount named by its unit:

* ``"rings"``: ``layers`` Chebyshev rings of virtual obstacles (the paper's);
* ``"disc"``: a Euclidean disc of ``radius_m`` metres (or ``radius_cells``
  cells);
* ``"soft"``: Nav2-style soft cost (:func:`safenav.soft_costmap`) decaying to
  zero at ``radius_m`` (or ``radius_cells``), with the robot's disc (its
  radius) blocked hard as Nav2's inscribed zone.
"""

import math
from dataclasses import dataclass

import numpy as np

from .._shared.checks import check_number
from .._shared.deprecation import warn_moved
from ..errors import InvalidOptionError, InvalidQueryError, check_choice
from ..maps.grid import check_resolution, require_grid
from ..planning.diagonal import resolve_diagonal

__all__ = [
    "FIGSIZE",
    "SHAPES",
    "ExplorerModel",
    "ExplorerPlot",
    "Snapshot",
    "axes_rect",
    "inflate_disc",
    "inflation_amount",
    "inflation_limit",
]

#: Shapes of the virtual obstacles the explorer offers.
SHAPES = {
    "rings": "paper rings (Chebyshev layers)",
    "disc": "Euclidean disc (metres)",
    "soft": "soft Nav2-style cost",
}
#: Size of the explorer's figure in inches (the map is letterboxed inside).
FIGSIZE = (5.0, 5.4)
_MARGINS = (0.5, 0.85, 0.1, 0.1)  # left, bottom, right, top, in inches
_MAX_SLIDER = 60
_ALPHA = 10.0  # soft cost: extra price, in free steps, of a cell next to the hard zone


def inflate_disc(grid, radius_m):
    """:func:`safenav.inflate` with a Euclidean disc of ``radius_m`` metres.

    The one call of the explorer (and of :func:`safenav.interactive.widgets.explore`)
    that names the metres keyword of :func:`safenav.inflate`.

    Examples
    --------
    >>> import safenav as sn
    >>> int(inflate_disc(sn.Grid.from_codes([[1, 0, 0, 0]], resolution=0.5), 1.0).virtual.sum())
    2
    """
    from ..maps.inflation import inflate

    return inflate(grid, radius_m=radius_m, metric="euclidean")


def inflation_limit(grid, start, goal, *, distance=None):
    """``(layers, closes_at)`` of :func:`safenav.max_safe_inflation` for one query.

    ``layers`` is the largest number of rings still leaving a path (None
    when even ``k = 0`` has none, ``inf`` when rings never close it);
    ``closes_at`` the smallest number without a path (None when never).
    This is the one place that reads the :class:`safenav.InflationLimit`
    returned by :func:`safenav.max_safe_inflation`.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[1, 1, 1, 1, 1], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0],
    ...                         [0, 0, 0, 0, 0], [1, 1, 1, 1, 1]])
    >>> inflation_limit(g, (2, 0), (2, 4))
    (1, 2)
    """
    from ..planning.bottleneck import max_safe_inflation

    res = max_safe_inflation(grid, start, goal, distance=distance)
    return res.layers, res.closes_at


def inflation_amount(resolution, *, shape=None, layers=None, radius_m=None, radius_cells=None):
    """``(shape, layers, radius_m)``: the explorer's inflation, each amount named by its unit.

    Rings are counted in ``layers`` (a whole number); a disc or a soft cost
    has a radius, in metres (``radius_m``) or cells (``radius_cells``, times
    ``resolution``).  ``shape`` defaults to ``"rings"`` for ``layers`` and
    ``"disc"`` for a radius; with nothing given, one ring.

    Raises
    ------
    InvalidOptionError
        For a negative or non-finite amount, two amounts at once, or an
        amount of the wrong unit for the shape (a radius for rings, layers
        for a disc).
    InvalidGridError
        For a resolution that is not a positive number of metres per cell
        (:func:`safenav.maps.grid.check_resolution`).
    TypeError
        For an amount that is not a number (``layers``: not a whole number).

    Examples
    --------
    >>> inflation_amount(0.1, layers=2)
    ('rings', 2, None)
    >>> inflation_amount(0.1, radius_cells=3)
    ('disc', None, 0.30000000000000004)
    >>> inflation_amount(0.1, shape="disc", layers=2)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: shape='disc' takes radius_m= or radius_cells=, not layers=2 (rings)
    """
    res = check_resolution(resolution)
    radii = [(n, v) for n, v in (("radius_m", radius_m), ("radius_cells", radius_cells))
             if v is not None]
    if len(radii) == 2:
        raise InvalidOptionError("give one of radius_m= or radius_cells=, not both")
    if layers is not None and radii:
        raise InvalidOptionError(f"give layers= (rings) or {radii[0][0]}= (a disc), not both")
    if shape is None:
        shape = "disc" if radii else "rings"
    check_choice(shape, tuple(SHAPES), "shape")
    if shape == "rings":
        if radii:
            raise InvalidOptionError(f"shape='rings' is counted in layers=, not {radii[0][0]}=; "
                                     "use shape='disc' for a radius")
        layers = 1 if layers is None else layers
        if isinstance(layers, bool) or not isinstance(layers, (int, np.integer)):
            raise TypeError(f"layers must be a whole number of rings, got {type(layers).__name__}")
        if layers < 0:
            raise InvalidOptionError(f"layers must be >= 0, got {layers}")
        return shape, int(layers), None
    if layers is not None:
        raise InvalidOptionError(f"shape={shape!r} takes radius_m= or radius_cells=, "
                                 f"not layers={layers} (rings)")
    name, value = radii[0] if radii else ("radius_cells", 1)
    value = float(check_number(value, name, low=0))
    return shape, None, value * res if name == "radius_cells" else value


def _radius_m(limit):
    """A :class:`safenav.RadiusLimit` as metres (0 when no path exists at all)."""
    return 0.0 if limit.radius_m is None else float(limit.radius_m)


def axes_rect(shape, figsize=FIGSIZE):
    """Where the explorer puts the map: ``(left, bottom, width, height)`` in figure fractions.

    The rectangle has the map's aspect ratio (square cells) and is centred
    in the space left by the margins, so a cell ``(row, col)`` has its
    centre at ``x = left + (col + 0.5) / cols * width`` and
    ``y = bottom + (1 - (row + 0.5) / rows) * height`` (from the bottom).

    Raises
    ------
    TypeError
        For a shape that is not two whole numbers, or a figure size that is not two numbers.
    InvalidOptionError
        For a shape with a side below 1, or a figure too small for the margins.

    Examples
    --------
    >>> [round(v, 3) for v in axes_rect((50, 50))]
    [0.1, 0.162, 0.88, 0.815]
    >>> axes_rect((0, 50))
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: shape's rows must be a whole number >= 1, got 0
    """
    for value, what, names in ((shape, "shape", ("rows", "cols")), (figsize, "figsize", ("width", "height"))):
        if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
            raise TypeError(f"{what} must be a pair ({', '.join(names)}), got {value!r}")
    rows, cols = (check_number(v, f"shape's {n}", low=1, integer=True)
                  for v, n in zip(shape, ("rows", "cols"), strict=True))
    fw, fh = (float(check_number(v, f"figsize's {n}", low=0))
              for v, n in zip(figsize, ("width", "height"), strict=True))
    left, bottom, right, top = _MARGINS
    if fw <= left + right or fh <= bottom + top:
        raise InvalidOptionError(f"figsize {tuple(figsize)!r} leaves no room for the map inside the margins "
                                 f"({left + right:g} x {bottom + top:g} inches)")
    aw, ah = fw - left - right, fh - bottom - top
    scale = min(aw / cols, ah / rows)
    w, h = cols * scale, rows * scale
    x0 = left + (aw - w) / 2
    y0 = bottom + (ah - h) / 2
    return (x0 / fw, y0 / fh, w / fw, h / fh)


@dataclass(frozen=True)
class Snapshot:
    """What the planner does with one setting of the explorer.

    Attributes
    ----------
    grid : Grid
        The map as planned on (with its virtual cells).
    shape : str
    layers : int or None
        Rings of virtual obstacles (``shape="rings"``).
    radius_m : float or None
        The disc's radius, or where the soft cost reaches zero (metres).
    label : str
        ``"k=2"``, ``"r=0.30 m"``, ...
    plan : Plan or None
        None when no search ran (start or goal inside the virtual obstacles).
    classical : Plan or None
        The plan without inflation (k = 0), None when its ends are invalid.
    note : str
        Why no search ran ("" when one did).
    numbers : dict
        :func:`safenav.paper.path_numbers` of ``plan`` (or
        :func:`safenav.paper.not_searched`).
    body : float
        :func:`safenav.body_clearance` of the path in cells (nan without one).
    collides : bool or None
        :func:`safenav.collides` for the robot's disc (None without a path).
    robot_radius_m : float
    weights : ndarray or None
        The soft costs' weights (``shape="soft"``).
    limit : (layers, closes_at)
        :func:`inflation_limit` of the query.
    radius_limit_m : float
        :func:`safenav.max_safe_radius`: a path exists for every Euclidean
        inflation radius below it.

    Examples
    --------
    Made by :meth:`ExplorerModel.compute`:

    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]], resolution=0.1)
    >>> snap = ExplorerModel(g).compute(layers=0)
    >>> snap.label, snap.found, round(snap.plan.length, 3)
    ('k=0', True, 5.414)
    >>> snap.lines()[1]
    'path found: length 5.41 cells = 0.54 m, 1.000 x the classical path (5.4 cells)'
    >>> snap.collides, snap.limit   # one cell of robot radius touches the wall; one ring closes the way
    (True, (0, 1))
    """

    grid: object
    shape: str
    layers: object
    radius_m: object
    label: str
    plan: object
    classical: object
    note: str
    numbers: dict
    body: float
    collides: object
    robot_radius_m: float
    weights: object
    limit: tuple
    radius_limit_m: float

    @property
    def found(self):
        """Whether a path was found."""
        return self.plan is not None and self.plan.found

    @property
    def amount(self):
        """Deprecated: :attr:`layers` (rings) or :attr:`radius_m` (a disc) name the unit."""
        warn_moved("Snapshot.amount", "Snapshot.layers (rings) or Snapshot.radius_m (a disc)",
                   removal="0.4.0")
        if self.layers is not None:
            return self.layers
        return round(self.radius_m / self.grid.resolution)

    def lines(self):
        """The readout, one line of plain text per item."""
        g, res = self.grid, self.grid.resolution
        plan, cl = self.plan, self.classical
        out = [(f"setting: {SHAPES[self.shape]}, {self.label}; robot radius "
                f"{self.robot_radius_m:.3g} m; start {plan.start if plan else g.start}, "
                f"goal {plan.goal if plan else g.goal}")]
        if plan is None:
            out.append(f"no path searched: {self.note}")
        elif not plan.found:
            out.append(f"no path ({plan.reason}): {plan.message}")
        else:
            n = self.numbers
            ratio = (f", {plan.length / cl.length:.3f} x the classical path ({cl.length:.1f} cells)"
                     if cl is not None and cl.found and cl.length > 0 else "")
            gap = f", through gap {n['gap']}" if n.get("gap") not in (None, "-") else ""
            out.append(f"path found: length {plan.length:.2f} cells = {plan.length_m:.2f} m{ratio}{gap}")
            out.append(f"clearance to real obstacles (centre to centre): min {n['clear_min_m']:.3f} m, "
                       f"mean {n['clear_mean_m']:.3f} m")
            gap_m = (self.body - self.robot_radius_m / res) * res
            out.append(f"robot body gap: min {gap_m:.3f} m (path {self.body * res:.3f} m from the "
                       f"nearest obstacle edge); robot disc "
                       f"{'COLLIDES' if self.collides else 'does not collide'}")
            out.append(f"cells expanded: {plan.expanded}")
        layers, closes = self.limit
        if layers is None:
            lim = "none: no path even without rings"
        elif closes is None or math.isinf(layers):
            lim = "rings never close the way"
        else:
            lim = f"k = {layers} rings (k = {closes} closes the way)"
        rad = ("" if not math.isfinite(self.radius_limit_m)
               else f"; Euclidean radius below {self.radius_limit_m:.3g} m")
        out.append(f"largest inflation still leaving a path: {lim}{rad}")
        return out

    def text(self):
        """The readout as plain text."""
        return "\n".join(self.lines())


class ExplorerModel:
    """One map with the explorer's caches.

    Parameters
    ----------
    grid : Grid
        Its virtual cells are ignored (inflation is recomputed).
    diagonal : {"if_both_free", "if_one_free", "always", "never"}, optional
        As for :func:`safenav.astar` (the inflation limits are computed with
        8-connected moves, cutting corners only for ``"always"``).
    corner_cutting : bool, optional
        The older name (True: ``"always"``).

    Examples
    --------
    >>> import safenav as sn
    >>> m = ExplorerModel(sn.paper.paper_grid())
    >>> s = m.compute(layers=2)
    >>> s.found, s.numbers["gap"], s.limit
    (True, 'B', (3, 4))
    >>> m.compute(layers=4).plan.reason
    'no_path'
    >>> m.compute(radius_m=0.25).label
    'r=0.25 m'
    """

    def __init__(self, grid, *, diagonal=None, corner_cutting=None):
        from ..maps.inflation import inflate, obstacle_distance

        require_grid(grid)
        self.grid = inflate(grid, layers=0)
        self.diagonal = resolve_diagonal(diagonal, corner_cutting=corner_cutting)
        self.corner_cutting = self.diagonal == "always"
        self.distance = obstacle_distance(self.grid, metric="euclidean")
        finite = self.distance[np.isfinite(self.distance)]
        top = float(finite.max()) if finite.size else 1.0
        #: A sensible largest slider value: beyond it every free cell is virtual.
        self.max_amount = int(max(1, min(_MAX_SLIDER, math.ceil(top))))
        self._classical = {}
        self._limits = {}
        self._weights = {}
        self._heat = None
        self._paper = None

    # ------------------------------------------------------------ caches
    def is_paper(self):
        """Whether the map is the paper's environment (its gaps are then named)."""
        if self._paper is None:
            from ..paper.environment import paper_grid

            p = paper_grid()
            self._paper = p.shape == self.grid.shape and np.array_equal(p.occupied, self.grid.occupied)
        return self._paper

    def heat(self):
        """The obstacle distance as an RGB image (uint8), for the clearance heat map."""
        if self._heat is None:
            from matplotlib import colormaps

            d = np.where(np.isfinite(self.distance), self.distance, 0.0)
            top = float(d.max()) or 1.0
            cmap = colormaps["cividis"]
            self._heat = (cmap(0.25 + 0.75 * d / top)[..., :3] * 255).astype(np.uint8)
        return self._heat

    def classical(self, start, goal):
        """The plan without inflation (cached per query); None for invalid ends."""
        from ..planning.search import astar

        key = (start, goal)
        if key not in self._classical:
            try:
                self._classical[key] = astar(self.grid, start, goal, diagonal=self.diagonal)
            except InvalidQueryError:
                self._classical[key] = None
        return self._classical[key]

    def limits(self, start, goal):
        """:func:`inflation_limit` and :func:`safenav.max_safe_radius` of a query (cached)."""
        from ..planning.bottleneck import max_safe_radius

        key = (start, goal)
        if key not in self._limits:
            if self.grid.occupied[start] or self.grid.occupied[goal]:
                self._limits[key] = ((None, 0), 0.0)
            else:
                self._limits[key] = (
                    inflation_limit(self.grid, start, goal),
                    _radius_m(max_safe_radius(self.grid, start, goal,
                                              corner_cutting=self.corner_cutting,
                                              distance=self.distance)))
        return self._limits[key]

    def soft_weights(self, robot_radius_m, inflation_radius_m):
        """:func:`safenav.soft_costmap` weights for a robot and an inflation radius (cached)."""
        from ..maps.costmap import soft_costmap

        key = (robot_radius_m, inflation_radius_m)
        if key not in self._weights:
            band = max(inflation_radius_m - robot_radius_m, self.grid.resolution)
            self._weights[key] = soft_costmap(
                self.grid, inscribed_radius_m=robot_radius_m, inflation_radius_m=inflation_radius_m,
                cost_scaling_factor=3.0 / band, alpha=_ALPHA, distance=self.distance)
            if len(self._weights) > 8:
                self._weights.pop(next(iter(self._weights)))
        return self._weights[key]

    # ------------------------------------------------------------ compute
    def endpoints(self, start=None, goal=None):
        """``start`` and ``goal`` checked on the map (default: the map's own)."""
        g = self.grid
        s = g.check_endpoint(g.start if start is None else start, "start")
        t = g.check_endpoint(g.goal if goal is None else goal, "goal")
        return s, t

    def compute(self, *, shape=None, layers=None, radius_m=None, radius_cells=None,
                robot_radius_m=None, start=None, goal=None, amount=None):
        """Plan with one setting.

        Parameters
        ----------
        shape : {"rings", "disc", "soft"}, optional
            Default ``"rings"`` with ``layers``, ``"disc"`` with a radius.
        layers : int, optional
            Rings of virtual obstacles (``"rings"``; default 1).
        radius_m, radius_cells : float, optional
            The disc's radius (``"disc"``), or where the soft cost reaches
            zero (``"soft"``), in metres or cells: give one.
        robot_radius_m : float, optional
            Radius of the robot's disc in metres; default one cell.
        start, goal : (int, int), optional
            Default: the map's own.
        amount : int, optional
            Deprecated (rings or cells of radius, by ``shape``): use
            ``layers`` or ``radius_cells``.

        Returns
        -------
        Snapshot

        Raises
        ------
        InvalidOptionError
            For an unknown shape, a negative amount or radius, or an amount
            of the wrong unit (:func:`inflation_amount`).
        InvalidQueryError
            For a start or goal missing, outside the map or on a real obstacle.
        """
        from ..maps.inflation import inflate
        from ..paper.environment import not_searched, path_numbers
        from ..planning.search import astar
        from ..safety.robot import DiscRobot, body_clearance, collides

        g, res = self.grid, self.grid.resolution
        if amount is not None:
            warn_moved("ExplorerModel.compute(amount=)", "layers= (rings) or radius_cells= "
                       "(a disc)", removal="0.4.0")
            if (shape or "rings") == "rings":
                layers = amount
            else:
                radius_cells = amount
        shape, layers, radius = inflation_amount(res, shape=shape, layers=layers,
                                                 radius_m=radius_m, radius_cells=radius_cells)
        robot = float(check_number(res if robot_radius_m is None else robot_radius_m, "robot_radius_m", low=0))
        start, goal = self.endpoints(start, goal)
        weights = None
        if shape == "rings":
            inflated, label = inflate(g, layers=layers), f"k={layers}"
        elif shape == "disc":
            inflated, label = inflate_disc(g, radius), f"r={radius:.3g} m"
        else:
            inflated = inflate_disc(g, robot) if robot > 0 else g
            weights = self.soft_weights(robot, radius)
            label = f"soft to {radius:.3g} m"
        inflated = inflated.with_endpoints(start, goal)
        note = ""
        try:
            plan = astar(inflated, start, goal, diagonal=self.diagonal, weights=weights)
        except InvalidQueryError as exc:
            plan, note = None, str(exc)
        size = layers if layers is not None else radius / res
        if plan is None:
            numbers = not_searched(label, size)
        else:
            numbers = path_numbers(g, plan, label=label, layers=size, distance=self.distance)
            if not self.is_paper():
                numbers["gap"] = None
        body, hit = math.nan, None
        if plan is not None and plan.found:
            body = body_clearance(g, plan.path, distance=self.distance)
            hit = collides(g, plan.path, DiscRobot(radius_m=robot))
        limit, radius_limit = self.limits(start, goal)
        return Snapshot(inflated, shape, layers, radius, label, plan, self.classical(start, goal),
                        note, numbers, body, hit, robot, weights, limit, radius_limit)


class ExplorerPlot:
    """The explorer's figure: a map image, two paths, start, goal and the robot.

    Parameters
    ----------
    fig : matplotlib.figure.Figure, optional
        Drawn into (its size is set to :data:`FIGSIZE`); default a new
        pyplot-free figure.

    Attributes
    ----------
    fig, ax
    artists : dict
        ``image``, ``path``, ``classical``, ``start``, ``goal``, ``robot``,
        ``closest``, ``message``: updated in place by :meth:`show`.

    Raises
    ------
    TypeError
        For a ``fig`` that is not a matplotlib Figure.
    InvalidOptionError
        For a figure that already has axes (the explorer draws into an empty one).

    Examples
    --------
    >>> import safenav as sn
    >>> model = ExplorerModel(sn.Grid.from_codes([[-1, 0, 0, 0], [0, 1, 1, 0], [0, 0, 0, -2]]))
    >>> view = ExplorerPlot()
    >>> view.show(model.compute(layers=0), model)
    >>> len(view.artists["path"].get_xdata()), view.cell_at(0.2, 1.9)
    (6, (2, 0))
    """

    def __init__(self, fig=None):
        from matplotlib import patheffects
        from matplotlib.figure import Figure
        from matplotlib.patches import Circle

        from ..plotting import OKABE_ITO, PATH_STYLES

        if fig is not None:
            if not isinstance(fig, Figure):
                raise TypeError(f"fig must be a matplotlib Figure or None, got {type(fig).__name__}")
            if fig.axes:
                raise InvalidOptionError(f"fig already has {len(fig.axes)} axes: the explorer draws into an "
                                         "empty figure (or pass fig=None for a new one)")
        if fig is None:
            fig = Figure(figsize=FIGSIZE, dpi=100)
        else:
            fig.set_size_inches(*FIGSIZE)
        self.fig = fig
        self.ax = ax = fig.add_axes(axes_rect((1, 1)))
        self._shape = None
        halo = [patheffects.withStroke(linewidth=3.0, foreground="white")]
        a = {}
        a["image"] = ax.imshow(np.ones((1, 1, 3), np.uint8) * 255, interpolation="nearest",
                               aspect="auto", origin="upper")
        a["classical"], = ax.plot([], [], color=PATH_STYLES[1]["color"], linestyle=PATH_STYLES[1]["linestyle"],
                                  linewidth=1.2, label="classical path (k = 0)", zorder=3)
        a["path"], = ax.plot([], [], color=PATH_STYLES[0]["color"], linewidth=1.8, label="path",
                             path_effects=halo, solid_capstyle="round", zorder=4)
        a["closest"], = ax.plot([], [], "o", markersize=7, markerfacecolor="none",
                                markeredgecolor=OKABE_ITO["purple"], markeredgewidth=1.4,
                                label="closest to an obstacle", zorder=5)
        a["robot"] = Circle((0, 0), 0.5, facecolor=OKABE_ITO["sky"], alpha=0.45,
                            edgecolor=OKABE_ITO["blue"], linewidth=0.8, zorder=5, label="robot")
        ax.add_patch(a["robot"])
        a["start"], = ax.plot([], [], "o", markersize=7, markerfacecolor=OKABE_ITO["green"],
                              markeredgecolor="black", markeredgewidth=0.8, label="start", zorder=6)
        a["goal"], = ax.plot([], [], "*", markersize=11, markerfacecolor=OKABE_ITO["yellow"],
                             markeredgecolor="black", markeredgewidth=0.8, label="goal", zorder=6)
        a["message"] = ax.text(0.5, 0.5, "", transform=ax.transAxes, ha="center", va="center",
                               fontsize=10, fontweight="bold", zorder=7, visible=False,
                               bbox={"boxstyle": "round,pad=0.3", "facecolor": "white",
                                     "edgecolor": "black", "linewidth": 0.6})
        self.artists = a
        fig.legend(handles=[a[k] for k in ("path", "classical", "closest", "start", "goal", "robot")],
                   loc="lower center", ncol=3, frameon=False, fontsize=8, handlelength=2.0,
                   bbox_to_anchor=(0.5, 0.0))

    def _set_map(self, shape):
        rows, cols = shape
        self.ax.set_position(axes_rect(shape))
        self.artists["image"].set_extent((-0.5, cols - 0.5, rows - 0.5, -0.5))
        self.ax.set_xlim(-0.5, cols - 0.5)
        self.ax.set_ylim(rows - 0.5, -0.5)
        self.ax.tick_params(labelsize=8)
        self._shape = shape

    def cell_at(self, x, y):
        """The ``(row, col)`` cell under data coordinates ``(x, y)``, or None outside the map."""
        if self._shape is None or x is None or y is None:
            return None
        r, c = math.floor(y + 0.5), math.floor(x + 0.5)
        rows, cols = self._shape
        return (r, c) if 0 <= r < rows and 0 <= c < cols else None

    def image(self, snap, model, *, show_virtual=True, show_heat=False):
        """The RGB image of a snapshot's map (uint8)."""
        from matplotlib.colors import to_rgb

        from ..plotting import CELL_COLORS

        g = snap.grid
        if show_heat:
            rgb = model.heat().copy()
        else:
            rgb = np.full((*g.shape, 3), 255, np.uint8)
        red = np.array(to_rgb(CELL_COLORS["virtual"])) * 255
        if show_virtual:
            if snap.weights is not None:
                share = np.clip((snap.weights - 1.0) / _ALPHA, 0.0, 1.0)[..., None] * 0.6
                rgb = (rgb * (1 - share) + red * share).astype(np.uint8)
            rgb[g.virtual] = red.astype(np.uint8)
        rgb[g.occupied] = (np.array(to_rgb(CELL_COLORS["obstacle"])) * 255).astype(np.uint8)
        return rgb

    def show(self, snap, model, *, show_classical=True, show_virtual=True, show_heat=False):
        """Update the artists to ``snap`` (nothing is created; call ``canvas.draw_idle()`` after)."""
        a = self.artists
        g = snap.grid
        if self._shape != g.shape:
            self._set_map(g.shape)
        a["image"].set_data(self.image(snap, model, show_virtual=show_virtual, show_heat=show_heat))
        plan, cl = snap.plan, snap.classical
        path = plan.path if plan is not None and plan.found else np.zeros((0, 2))
        a["path"].set_data(path[:, 1], path[:, 0])
        cpath = cl.path if show_classical and cl is not None and cl.found else np.zeros((0, 2))
        a["classical"].set_data(cpath[:, 1], cpath[:, 0])
        start = plan.start if plan is not None else g.start
        goal = plan.goal if plan is not None else g.goal
        a["start"].set_data([start[1]], [start[0]])
        a["goal"].set_data([goal[1]], [goal[0]])
        r = snap.robot_radius_m / g.resolution
        a["robot"].set_center((start[1], start[0]))
        a["robot"].set_radius(max(r, 1e-6))
        a["robot"].set_visible(r > 0)
        if len(path):
            d = model.distance[path[:, 0], path[:, 1]]
            j = int(np.argmin(d))
            a["closest"].set_data([path[j, 1]], [path[j, 0]])
        else:
            a["closest"].set_data([], [])
        msg = ("" if snap.found else
               "start or goal inside the virtual obstacles" if plan is None else "no path exists")
        a["message"].set_text(msg)
        a["message"].set_visible(bool(msg))
