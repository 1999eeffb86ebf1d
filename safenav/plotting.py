"""Figures of grids and paths, and byte-reproducible figure files.

:func:`plot_grid` draws a map in the paper's manner (obstacles black,
virtual obstacles filled; the paper draws them red, here they are a light
orange so that they stay distinct from the paths in greyscale) with start,
goal and any number of paths; :func:`save_figure` writes a figure as PDF,
PNG or SVG with no timestamps, so that regenerating it gives identical
bytes.

Map convention: in metres (``units="m"``) a map is drawn in ROS world
coordinates, x to the right and **y up**, ``grid.origin`` (x, y) being the
lower-left corner of the lower-left cell (map_server's convention); cell
``(row, col)`` covers ``x = ox + col * res .. ox + (col + 1) * res`` and
``y = oy + (rows - 1 - row) * res .. oy + (rows - row) * res``.  In cells
(``units="cells"``) the axes are the array indices, column to the right and
row *down* (row 0 on top), as the axis labels say.

Colours come from the Okabe-Ito palette (safe for colour-blind readers),
every path also has its own line style, and the lightness of every pair of
marks that can overlap differs by at least 25 CIE L* units (measured on the
saved PNGs by ``tests/test_figures.py``), so the figures survive greyscale
printing.  Importing this module changes no global matplotlib setting: the
house style is the rc dictionary :data:`STYLE`, applied explicitly with
``with style(): ...``.  Without it, the plot functions still lay out under
plain matplotlib defaults (constrained layout, the legend outside the axes
with room made for it).  Figures are :class:`matplotlib.figure.Figure`
managed by :mod:`matplotlib.pyplot` when the caller passes no ``ax`` (so
``plt.show()`` and ``fig.show()`` work in a script; ``plt.close(fig)`` frees
one), and bare, unmanaged figures inside :func:`detached` (what
:func:`safenav.figures.write_all` uses).  ``plt.show()`` is never called
here.  Map axes are never gridded, whatever the style.
"""

from contextlib import contextmanager, nullcontext
from contextvars import ContextVar
from numbers import Real
from pathlib import Path

import numpy as np

from .errors import InvalidOptionError
from .maps.grid import require_grid
from .maps.inflation import obstacle_distance

__all__ = [
    "CELL_COLORS",
    "MARK_COLORS",
    "OKABE_ITO",
    "PATH_STYLES",
    "STYLE",
    "WIDTHS",
    "check_dpi",
    "detached",
    "figure_legend",
    "figure_width",
    "fit_height",
    "new_figure",
    "output_files",
    "parse_formats",
    "plot_flowchart",
    "plot_grid",
    "save_figure",
    "style",
    "style_context",
]

#: The Okabe-Ito colour-blind-safe palette.
OKABE_ITO = {"black": "#000000", "orange": "#E69F00", "sky": "#56B4E9", "green": "#009E73",
             "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00",
             "purple": "#CC79A7"}
#: Cell colours (CIE L* in brackets): free white (100), obstacle near-black
#: (15), virtual a light vermillion (74; the paper's red, lightened so that the
#: blue path (46) and the start (45) differ from it by more than 25 L*).
CELL_COLORS = {"free": "#FFFFFF", "obstacle": "#262626", "virtual": "#F2A36E"}
#: Fill colours of the marks (L* in brackets): start a dark green (45), goal a
#: purple star (35), "closest to an obstacle" a black ring with a white halo.
MARK_COLORS = {"start": "#00785A", "goal": "#7B3294", "closest": "#000000",
               "virtual_outline": OKABE_ITO["vermillion"]}
#: Colour, line style and white halo of the 1st, 2nd, ... path (distinct in
#: greyscale).  The third is drawn without a halo: it is the style of a route
#: that rings have closed, and a halo would paint over the closed cells.
PATH_STYLES = (
    {"color": OKABE_ITO["blue"], "linestyle": "-", "marker": None, "halo": True},
    {"color": OKABE_ITO["black"], "linestyle": (0, (4, 1.5)), "marker": None, "halo": True},
    {"color": OKABE_ITO["black"], "linestyle": (0, (1, 1.2)), "marker": None, "halo": False},
    {"color": "#005A42", "linestyle": (0, (5, 1, 1, 1)), "marker": None, "halo": True},
)
#: Figure widths in inches: a journal's single column and double column.
WIDTHS = {"single": 3.5, "double": 7.16}

#: The house style: small type for single-column figures (3.5 in wide), no text under 7 pt.
STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 7.5,
    "axes.titlesize": 7.5,
    "axes.labelsize": 7.5,
    "xtick.labelsize": 7.0,
    "ytick.labelsize": 7.0,
    "legend.fontsize": 7.0,
    "axes.linewidth": 0.6,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "xtick.major.size": 2.5,
    "ytick.major.size": 2.5,
    "lines.linewidth": 1.4,
    "figure.dpi": 100,
    "savefig.dpi": 300,
    "image.interpolation": "nearest",
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "svg.fonttype": "none",
    "svg.hashsalt": "safenav",
}


def figure_width(width):
    """A figure width in inches: ``"single"`` (3.5), ``"double"`` (7.16) or a number.

    Examples
    --------
    >>> figure_width("single"), figure_width("double"), figure_width(5)
    (3.5, 7.16, 5.0)
    """
    if isinstance(width, str):
        if width not in WIDTHS:
            raise InvalidOptionError(f"width must be 'single', 'double' or inches, got {width!r}")
        return WIDTHS[width]
    if isinstance(width, bool) or not isinstance(width, Real):
        raise TypeError(f"width must be 'single', 'double' or a number of inches, "
                        f"not {type(width).__name__}")
    w = float(width)
    if not (np.isfinite(w) and 0.5 <= w <= 40):
        raise InvalidOptionError(f"width must be between 0.5 and 40 inches, got {width!r}")
    return w


@contextmanager
def style(**overrides):
    """Apply :data:`STYLE` (plus ``overrides``) inside a ``with`` block only.

    Examples
    --------
    >>> import matplotlib as mpl
    >>> with style():
    ...     mpl.rcParams["font.size"]
    7.5
    >>> mpl.rcParams["font.size"] == 7.5
    False
    """
    import matplotlib as mpl

    for key in overrides:
        if key not in mpl.rcParams:
            raise InvalidOptionError(f"style(): {key!r} is not a matplotlib rcParam")
    with mpl.rc_context({**STYLE, **overrides}):
        yield


def style_context(style_):
    """The context of a plot function's ``style=`` option, applied inside it only.

    ``"safenav"`` is :func:`style` (the house style); ``None`` keeps the
    caller's rcParams; any other value is what :func:`matplotlib.style.context`
    takes: a style name (``"ggplot"``), a path to a ``.mplstyle`` file, an rc
    dictionary, or a list of these applied in turn.

    Raises
    ------
    InvalidOptionError
        An unknown style name, a missing file or an unknown rc key.
    TypeError
        Anything else (a number, ...).

    Examples
    --------
    >>> import matplotlib as mpl
    >>> with style_context({"font.size": 9.0}):
    ...     mpl.rcParams["font.size"]
    9.0
    >>> with style_context("ggplot"):
    ...     mpl.rcParams["axes.grid"]
    True
    """
    import matplotlib as mpl
    import matplotlib.style as mstyle

    if style_ is None:
        return nullcontext()
    if isinstance(style_, str) and style_ == "safenav":
        return style()
    items = list(style_) if isinstance(style_, (list, tuple)) else [style_]
    for item in items:
        if isinstance(item, (str, Path)) and str(item) == "safenav":
            continue
        if isinstance(item, dict):
            bad = [k for k in item if k not in mpl.rcParams]
            if bad:
                raise InvalidOptionError(f"style: unknown rc parameter(s) {bad}")
        elif isinstance(item, (str, Path)):
            name = str(item)
            if name not in mstyle.available and not Path(name).is_file() and "." not in name:
                raise InvalidOptionError(
                    f"style {name!r} is neither 'safenav', a matplotlib style "
                    f"({', '.join(sorted(mstyle.available)[:6])}, ...) nor a .mplstyle file")
        else:
            raise TypeError(f"style must be a style name, a path, an rc dict or None, "
                            f"not {type(item).__name__}")
    return _styles(items)


@contextmanager
def _styles(items):
    import matplotlib as mpl
    import matplotlib.style as mstyle

    with mpl.rc_context():
        for item in items:
            if isinstance(item, (str, Path)) and str(item) == "safenav":
                mpl.rcParams.update(STYLE)
                continue
            try:
                mstyle.use(str(item) if isinstance(item, Path) else item)
            except (OSError, KeyError, ValueError) as exc:
                raise InvalidOptionError(f"style {item!r}: {exc}") from None
        yield


def detached():
    """A ``with`` block in which new figures are *not* managed by pyplot.

    Outside it, :func:`new_figure` (and every plot function called without
    ``ax``) returns a pyplot figure, so ``plt.show()`` and ``fig.show()``
    work in a script; inside it a figure is a bare
    :class:`matplotlib.figure.Figure` that nothing keeps alive, as
    :func:`safenav.figures.write_all` uses it (no window, no figure count).

    Examples
    --------
    >>> with detached():
    ...     fig, ax = new_figure(2, 2)
    >>> fig.canvas.manager is None
    True
    """
    return _detached_block()


_DETACHED = ContextVar("safenav_detached_figures", default=False)


@contextmanager
def _detached_block():
    token = _DETACHED.set(True)
    try:
        yield
    finally:
        _DETACHED.reset(token)


def new_figure(width=3.5, height=3.0, **subplots):
    """A figure with constrained layout and ``subplots(**subplots)``.

    Managed by pyplot (``plt.show()`` shows it, ``plt.close(fig)`` frees
    it) unless made inside :func:`detached`.

    Returns
    -------
    (Figure, Axes or ndarray of Axes)

    Examples
    --------
    >>> fig, axes = new_figure(3.5, 2, ncols=2)
    >>> len(axes)
    2
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    fig = _bare_figure((width, height), layout="constrained")
    return fig, fig.subplots(**subplots)


def _bare_figure(size, **kw):
    """One figure of ``size`` inches: pyplot's, or a detached one in :func:`detached`."""
    if _DETACHED.get():
        from matplotlib.figure import Figure

        return Figure(figsize=size, **kw)
    import matplotlib.pyplot as plt

    return plt.figure(figsize=size, **kw)


def _as_path(p):
    from .safety.metrics import as_path  # the one path check (InvalidQueryError naming the shape)

    return as_path(p)


def _cell_image(grid, show_virtual):
    rgb = np.empty((*grid.shape, 3))
    from matplotlib.colors import to_rgb

    rgb[:] = to_rgb(CELL_COLORS["free"])
    if show_virtual:
        rgb[grid.virtual] = to_rgb(CELL_COLORS["virtual"])
    rgb[grid.occupied] = to_rgb(CELL_COLORS["obstacle"])
    return rgb


def _clearance_field(grid, clearance):
    """The field a ``clearance=`` option asks for (centre distances, cells), or None."""
    from .safety.metrics import Clearance

    if clearance is None or clearance is False:
        return None
    if clearance is True:
        return obstacle_distance(grid)
    if isinstance(clearance, Clearance):
        # its values are this field sampled along a path: show the whole field
        if not np.isclose(clearance.resolution, grid.resolution):
            raise InvalidOptionError(
                f"clearance was measured at {clearance.resolution} m per cell, the grid has "
                f"{grid.resolution}")
        return obstacle_distance(grid)
    field = np.asarray(clearance, dtype=float)
    if field.shape != grid.shape:
        raise InvalidOptionError(f"clearance field has shape {field.shape}, grid has {grid.shape}")
    return field


class _Frame:
    """Cell (row, col) to plot coordinates for one unit system.

    In metres these are ROS world coordinates: ``grid.origin`` is the
    lower-left corner of the lower-left cell, y up.  In cells, array indices.
    """

    def __init__(self, grid, units):
        self.rows, self.cols = grid.shape
        self.metres = units == "m"
        self.s = grid.resolution if self.metres else 1.0
        self.x0, self.y0 = (grid.origin[0], grid.origin[1]) if self.metres else (0.0, 0.0)

    def x(self, col):
        col = np.asarray(col)
        return self.x0 + (col + 0.5) * self.s if self.metres else col * 1.0

    def y(self, row):
        row = np.asarray(row)
        return self.y0 + (self.rows - row - 0.5) * self.s if self.metres else row * 1.0

    @property
    def extent(self):   # (left, right, bottom, top) of the image, row 0 on top either way
        if self.metres:
            return (self.x0, self.x0 + self.cols * self.s, self.y0, self.y0 + self.rows * self.s)
        return (-0.5, self.cols - 0.5, self.rows - 0.5, -0.5)

    def edges(self, n):   # cell boundaries along an axis of n cells
        return (self.x0 if self.metres else -0.5) + np.arange(n + 1) * self.s


def _path_options(paths, labels, styles):
    """``paths`` as a list and a label and a style for each."""
    if hasattr(paths, "path") or (isinstance(paths, np.ndarray) and paths.ndim == 2):
        paths = [paths]
    paths = list(paths)
    labels = list(labels) if labels is not None else [f"path {i + 1}" for i in range(len(paths))]
    if len(labels) != len(paths):
        raise InvalidOptionError(f"{len(paths)} paths but {len(labels)} labels")
    styles = list(styles) if styles is not None else [
        PATH_STYLES[i % len(PATH_STYLES)] for i in range(len(paths))]
    if len(styles) != len(paths):
        raise InvalidOptionError(f"{len(paths)} paths but {len(styles)} styles")
    return paths, labels, styles


def _draw_field(ax, grid, fr, field, show_virtual):
    """The clearance heat map, virtual cells outlined, and its colour bar."""
    from matplotlib import colormaps
    from matplotlib.colors import ListedColormap

    s = fr.s
    shown = np.ma.masked_where(grid.occupied, field * s)
    free = np.isfinite(field) & ~grid.occupied
    # cividis without its darkest quarter: cells next to an obstacle stay
    # distinguishable from the (near-black) obstacles in greyscale.  The scale
    # runs over the values free cells have (a free cell is >= 1 cell from an obstacle)
    lo = float(field[free].min()) * s if free.any() else 0.0
    hi = float(field[free].max()) * s if free.any() else 1.0
    cmap = ListedColormap(colormaps["cividis"](np.linspace(0.25, 1.0, 192)), name="clearance")
    heat = ax.imshow(shown, cmap=cmap, extent=fr.extent, interpolation="nearest",
                     vmin=lo, vmax=max(hi, lo + 1e-9))
    ax.set_facecolor(CELL_COLORS["obstacle"])
    if show_virtual and grid.virtual.any():
        rr, cc = np.mgrid[0:fr.rows, 0:fr.cols]
        ax.contour(fr.x(cc), fr.y(rr), grid.virtual.astype(float), levels=[0.5],
                   colors=[MARK_COLORS["virtual_outline"]], linewidths=1.0)
    cb = ax.figure.colorbar(heat, ax=ax, shrink=0.8, pad=0.02, aspect=25)
    u = "m" if fr.metres else "cells"
    cb.set_label(f"centre distance to an obstacle ({u})\n"
                 f"body gap: {0.5 * s:g} {u} less (straight on)")
    cb.outline.set_linewidth(0.5)
    cb.ax.grid(False)


def _draw_cells(ax, grid, fr, field, show_virtual, annotate):
    """The map: cells (or the clearance field), codes, cell lines on small maps, legend proxies."""
    if field is not None:
        _draw_field(ax, grid, fr, field, show_virtual)
    else:
        ax.imshow(_cell_image(grid, show_virtual), extent=fr.extent, interpolation="nearest")
    if annotate:
        for (r, c), v in np.ndenumerate(grid.codes()):
            ax.text(fr.x(c), fr.y(r), str(v), ha="center", va="center",
                    color="white" if grid.occupied[r, c] else "black", fontsize=7)
    ax.grid(False, which="both")          # a style's axes.grid never draws over the map
    if max(fr.rows, fr.cols) <= 25:       # small maps: a line around every cell
        ax.set_xticks(fr.edges(fr.cols), minor=True)
        ax.set_yticks(fr.edges(fr.rows), minor=True)
        if not fr.metres:
            ax.set_xticks(np.arange(fr.cols))
            ax.set_yticks(np.arange(fr.rows))
        ax.grid(True, which="minor", color="#9a9a9a", linewidth=0.5, linestyle="-")
        ax.tick_params(which="minor", length=0)
    # proxies for the legend (empty data: they do not change the limits)
    ax.plot([], [], "s", color=CELL_COLORS["obstacle"], markersize=5, label="obstacle")
    if show_virtual and grid.virtual.any():
        if field is None:
            ax.plot([], [], "s", color=CELL_COLORS["virtual"], markersize=5,
                    label="virtual obstacle")
        else:
            ax.plot([], [], "s", markerfacecolor="none", markersize=5,
                    markeredgecolor=MARK_COLORS["virtual_outline"], label="virtual obstacle")


def _draw_paths(ax, grid, fr, paths, labels, styles, mark_min):
    """Each path in its style, the closest cells ringed; returns the labels of missing paths."""
    from matplotlib import patheffects

    halo = [patheffects.withStroke(linewidth=3.0, foreground="white")]
    missing, closest = [], []
    for p, label, st in zip(paths, labels, styles, strict=True):
        xy = _as_path(p)
        if len(xy) == 0:
            missing.append(label)
            continue
        ax.plot(fr.x(xy[:, 1]), fr.y(xy[:, 0]), color=st["color"], linestyle=st["linestyle"],
                linewidth=1.4, solid_capstyle="round", dash_capstyle="round", label=label,
                path_effects=halo if st.get("halo", True) else None, zorder=3)
        if mark_min:
            d = obstacle_distance(grid)[xy[:, 0], xy[:, 1]]
            closest.append(xy[np.isclose(d, d.min())])
    if closest:
        cells = np.unique(np.concatenate(closest), axis=0)
        ax.plot(fr.x(cells[:, 1]), fr.y(cells[:, 0]), linestyle="none", marker="o",
                markersize=4.2, markerfacecolor="none", markeredgecolor=MARK_COLORS["closest"],
                markeredgewidth=0.9, zorder=4, label="closest to an obstacle",
                path_effects=[patheffects.withStroke(linewidth=2.0, foreground="white")])
    return missing


def _endpoints(grid, paths):
    """Start and goal cells: the grid's, else those of the first plan or path that has them."""
    start, goal = grid.start, grid.goal
    for p in paths:
        if start is not None and goal is not None:
            break
        xy = _as_path(p)
        s = getattr(p, "start", None)
        g = getattr(p, "goal", None)
        if s is None and len(xy):
            s, g = tuple(int(v) for v in xy[0]), tuple(int(v) for v in xy[-1])
        start = start if start is not None else s
        goal = goal if goal is not None else g
    return start, goal


def _draw_endpoints(ax, fr, start, goal):
    for cell, marker, label, ms in ((start, "o", "start", 5.5), (goal, "*", "goal", 9)):
        if cell is not None:
            ax.plot(fr.x(cell[1]), fr.y(cell[0]), marker=marker, markersize=ms,
                    markerfacecolor=MARK_COLORS[label], markeredgecolor="black",
                    markeredgewidth=0.7, linestyle="none", label=label, zorder=5)


def _no_path_box(ax, missing, where):
    """Say "no path exists" in the map, at ``where`` (axes fraction, default the middle)."""
    text = f"{missing[0]}: no path exists" if len(missing) == 1 else "no path exists"
    x, y = where if where is not None else (0.5, 0.5)
    ax.text(x, y, text, transform=ax.transAxes, ha="center", va="center",
            fontsize=8, fontweight="bold",
            bbox={"boxstyle": "round,pad=0.3", "facecolor": "white", "edgecolor": "black",
                  "linewidth": 0.6}, zorder=6)


def _frame_axes(ax, fr, title):
    extent = fr.extent
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    if fr.metres:
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    else:
        ax.set_xlabel("column (cells)")
        ax.set_ylabel("row (cells, down)")
    if title:
        ax.set_title(title)


def _map_legend(fig, ax):
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    if isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine):
        figure_legend(fig, [ax])
    else:
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False,
                  handlelength=2.2, borderaxespad=0.0)


def plot_grid(grid, paths=(), *, ax=None, labels=None, clearance=None, units="cells",
              show_virtual=True, title=None, legend=True, annotate=False, mark_min=False,
              styles=None, size=(3.5, 3.9), no_path_at=None):
    """Draw a grid with its obstacles, virtual cells, start, goal and paths.

    Parameters
    ----------
    grid : Grid
    paths : sequence of Plan or (n, 2) arrays, or one of them
        Paths to draw, each in its own colour and line style.  A plan that
        found no path is announced in the map ("<label>: no path exists")
        and gets no legend entry.
    ax : matplotlib.axes.Axes, optional
        Draw into this axes; by default a new pyplot figure of ``size``
        inches with constrained layout (:func:`new_figure`).
    labels : sequence of str, optional
        Legend labels of the paths.
    clearance : bool, Clearance or ndarray, optional
        ``True`` (or a :class:`safenav.Clearance` of this grid, as
        ``sn.clearance(grid, path)`` returns) shades every free cell by its
        *centre distance*: the Euclidean distance from the cell's centre to
        the centre of the nearest real obstacle cell, with a colour bar
        spanning the values free cells have.  (The *body gap*, from a point
        on the path to the obstacle's surface, is half a cell less straight
        on; a robot of radius ``r`` has that gap minus ``r`` to spare.)  An
        array of the grid's shape is used as the field.  Virtual cells are
        then outlined instead of filled.
    units : {"cells", "m"}
        Axis units.  ``"m"``: world coordinates in the ROS convention,
        ``grid.origin`` (x, y) the lower-left corner of the lower-left cell,
        x right, y up, scaled by ``grid.resolution`` (the origin's yaw is not
        drawn).  ``"cells"``: column right, row down (array indices, row 0
        on top).
    show_virtual : bool
        Draw the virtual cells (code 2).
    title : str, optional
    legend : bool
        Add a legend outside the axes.  On a figure with constrained layout
        (every figure this package makes) it is a figure legend under the
        axes, with room made for it; on an axes of a figure without a
        layout engine it goes to the right of the axes.  For several panels
        pass ``legend=False`` and call :func:`figure_legend` once.
    annotate : bool
        Write each cell's code in it (for small grids such as Fig. 2).
    mark_min : bool
        Ring every cell of each path where its minimum centre distance to a
        real obstacle is reached (all of them when there are ties).
    styles : sequence of dict, optional
        Line style of each path (``color``, ``linestyle``, ``halo``);
        default :data:`PATH_STYLES` in turn.
    size : (float, float)
        Figure size in inches when ``ax`` is None; the height grows if the
        title, labels and legend need more (:func:`fit_height`).
    no_path_at : (float, float), optional
        Where the "no path exists" box goes, in axes fractions (default the
        middle), to keep it off what the map shows.

    Returns
    -------
    matplotlib.figure.Figure
        Always the figure (``ax.figure`` when ``ax`` is given, so calls can
        be chained into an existing layout); the map's axes is ``ax``, or
        ``fig.axes[0]`` of a new figure.  The start and goal are the grid's
        (codes -1 and -2), else the first plan's or path's ends.  The map's
        axes is never gridded, whatever the style.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, -2]])
    >>> plan = sn.astar(g)
    >>> fig = plot_grid(g, plan, labels=["A*"], clearance=sn.clearance(g, plan.path))
    >>> fig
    <Figure size 350x390 with 2 Axes>
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    require_grid(grid)
    if units not in ("cells", "m"):
        raise InvalidOptionError(f"units must be 'cells' or 'm', got {units!r}")
    paths, labels, styles = _path_options(paths, labels, styles)
    field = _clearance_field(grid, clearance)
    own = ax is None
    if own:
        fig, ax = new_figure(*size)
    fig = ax.figure
    fr = _Frame(grid, units)
    _draw_cells(ax, grid, fr, field, show_virtual, annotate)
    missing = _draw_paths(ax, grid, fr, paths, labels, styles, mark_min)
    _draw_endpoints(ax, fr, *_endpoints(grid, paths))
    if missing:
        _no_path_box(ax, missing, no_path_at)
    _frame_axes(ax, fr, title)
    if legend:
        _map_legend(fig, ax)
    if own:
        fit_height(fig)
    return fig


def fit_height(fig, *, steps=6):
    """Make ``fig`` fit its content: titles wrapped, then the height grown (width kept).

    Constrained layout cannot always fit titles, labels and an outside
    legend into a fixed size (with larger type than the house style, e.g.
    matplotlib's defaults): an axes title wider than the figure allows is
    broken onto two lines at the space nearest its middle, and the height
    grows by whatever still sticks out above or below, measured on the
    laid-out figure (by a quarter first if constrained layout found no
    room at all).  Deterministic; a figure that fits is unchanged.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig``, for chaining.
    """
    import warnings

    from matplotlib.backends.backend_agg import RendererAgg

    for _ in range(steps):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            fig.draw_without_rendering()
        collapsed = False
        for wrn in caught:
            if "axes sizes collapsed" in str(wrn.message):
                collapsed = True
            else:
                warnings.warn(wrn.message, wrn.category, stacklevel=2)
        w, h = fig.get_size_inches()
        if collapsed:                                  # no layout to measure: grow, retry
            fig.set_size_inches(w, round(h * 1.25, 2))
            continue
        renderer = RendererAgg(int(w * fig.dpi), int(h * fig.dpi), fig.dpi)
        wrapped = False
        for ax in fig.axes:
            title = ax.title
            text = title.get_text()
            box = title.get_window_extent(renderer)
            if " " in text and "\n" not in text and (box.x0 < -0.5 or box.x1 > w * fig.dpi + 0.5):
                spaces = [i for i, ch in enumerate(text) if ch == " "]
                cut = min(spaces, key=lambda i: abs(i - len(text) / 2))
                title.set_text(text[:cut] + "\n" + text[cut + 1:])
                wrapped = True
        if wrapped:
            continue
        bb = fig.get_tightbbox()                       # inches
        over = max(0.0, bb.y1 - h) + max(0.0, -bb.y0)
        if over <= 0.005:
            break
        fig.set_size_inches(w, round(h + over + 0.05, 2))
    return fig


def figure_legend(fig, axes=None, *, ncol=3):
    """One legend under all ``axes`` (default: every axes) with each label once.

    The legend sits outside the axes, below them ("outside lower center":
    constrained layout makes room for it), and uses at most ``ncol``
    columns, fewer when the rows would be wider than the figure (as with
    matplotlib's default 10 pt type), so nothing is clipped.

    Returns
    -------
    matplotlib.legend.Legend
    """
    from matplotlib.backends.backend_agg import RendererAgg

    handles, labels = [], []
    for ax in axes if axes is not None else fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=False):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    # cells first, then the paths, then the marks (a stable order)
    rank = {"obstacle": 0, "virtual obstacle": 1, "closest to an obstacle": 8, "start": 9,
            "goal": 10}
    order = sorted(range(len(labels)), key=lambda i: rank.get(labels[i], 5))
    handles, labels = [handles[i] for i in order], [labels[i] for i in order]
    ncol = max(1, min(ncol, len(labels)))
    w, h = fig.get_size_inches()
    renderer = RendererAgg(int(w * fig.dpi), int(h * fig.dpi), fig.dpi)
    while True:
        leg = fig.legend(handles, labels, loc="outside lower center", ncols=ncol, frameon=False,
                         handlelength=2.2, columnspacing=1.0)
        if ncol == 1 or leg.get_window_extent(renderer).width <= 0.98 * w * fig.dpi:
            break
        leg.remove()
        ncol -= 1
    return leg


def _anchor(node, side):
    x, y, w, h = node["x"], node["y"], node["w"], node["h"]
    return {"t": (x, y + h / 2), "b": (x, y - h / 2), "l": (x - w / 2, y),
            "r": (x + w / 2, y), "c": (x, y)}[side]


def plot_flowchart(nodes, edges, *, regions=(), size=(3.5, 4.0), fontsize=7.0, extent=None):
    """Draw a flow chart of boxes and arrows (the paper's Figs. 1 and 3).

    Coordinates are inches from the lower-left corner of the figure.

    Parameters
    ----------
    nodes : dict
        ``name -> {"x", "y", "w", "h", "text", "kind"}``; ``kind`` is
        ``"process"`` (box), ``"decision"`` (diamond) or ``"terminal"``
        (rounded); ``"highlight": True`` draws it in vermillion (the paper's
        modification).
    edges : sequence of dict
        ``{"src", "dst", "sides": "bt", "via": [(x, y), ...], "label"}``:
        an arrow from side ``sides[0]`` of ``src`` to side ``sides[1]`` of
        ``dst`` (``t``, ``b``, ``l`` or ``r``; ``src`` or ``dst`` may also be
        a bare point ``(x, y)``), through the ``via`` points, with ``label``
        written next to its start.
    regions : sequence of dict
        ``{"x0", "y0", "x1", "y1", "label"}``: dashed frames (a loop).
    size : (float, float)
        Figure size in inches.
    fontsize : float
        Type size of the boxes, in points.
    extent : (float, float), optional
        Width and height of the drawing in its own coordinates; default
        ``size``.  A larger ``size`` with the same ``extent`` enlarges the
        whole chart (pass a proportionally larger ``fontsize`` too).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_flowchart({"a": {"x": 1, "y": 1.5, "w": 1, "h": .3, "text": "start",
    ...                             "kind": "terminal"},
    ...                       "b": {"x": 1, "y": .5, "w": 1, "h": .4, "text": "done?",
    ...                             "kind": "decision"}},
    ...                      [{"src": "a", "dst": "b", "sides": "bt"}], size=(2, 2))
    >>> len(fig.axes)
    1
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Polygon, Rectangle
    from matplotlib.path import Path as MplPath

    fig = _bare_figure(size)
    ax = fig.add_axes((0, 0, 1, 1))
    extent = size if extent is None else extent
    ax.set_xlim(0, extent[0])
    ax.set_ylim(0, extent[1])
    ax.set_aspect("equal", anchor="C")     # a chart narrower than the figure is centred
    ax.set_axis_off()
    for reg in regions:
        ax.add_patch(Rectangle((reg["x0"], reg["y0"]), reg["x1"] - reg["x0"], reg["y1"] - reg["y0"],
                               facecolor="#F2F2F2", edgecolor="#808080", linestyle=(0, (3, 2)),
                               linewidth=0.7, zorder=0))
        ax.text(reg["x0"] + 0.05, reg["y1"] - 0.05, reg.get("label", ""), ha="left", va="top",
                fontsize=fontsize, color="#404040", style="italic")
    for node in nodes.values():
        x, y, w, h = node["x"], node["y"], node["w"], node["h"]
        edge = OKABE_ITO["vermillion"] if node.get("highlight") else "black"
        face = "#FBE3D3" if node.get("highlight") else "white"
        kind = node.get("kind", "process")
        if kind == "decision":
            patch = Polygon([(x - w / 2, y), (x, y + h / 2), (x + w / 2, y), (x, y - h / 2)],
                            closed=True)
        else:
            style_ = "round,pad=0,rounding_size=%g" % (h / 2 if kind == "terminal" else 0.03)
            patch = FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle=style_)
        patch.set(facecolor=face, edgecolor=edge, linewidth=1.0 if node.get("highlight") else 0.7,
                  zorder=2)
        ax.add_patch(patch)
        ax.text(x, y, node["text"], ha="center", va="center", fontsize=fontsize, zorder=3,
                linespacing=1.15)
    for e in edges:
        sides = e.get("sides", "bt")
        src = e["src"]
        a = tuple(src) if not isinstance(src, str) else _anchor(nodes[src], sides[0])
        dst = e["dst"]
        b = tuple(dst) if not isinstance(dst, str) else _anchor(nodes[dst], sides[1])
        pts = [a, *e.get("via", ()), b]
        path = MplPath(pts, [MplPath.MOVETO] + [MplPath.LINETO] * (len(pts) - 1))
        ax.add_patch(FancyArrowPatch(path=path, arrowstyle="-|>,head_length=3,head_width=1.6",
                                     linewidth=0.7, color="black", zorder=1,
                                     shrinkA=0, shrinkB=0, joinstyle="miter"))
        if e.get("label"):
            dx, dy = e.get("label_offset", (0.04, -0.06 if sides[0] == "b" else 0.06))
            ax.text(a[0] + dx, a[1] + dy, e["label"], fontsize=fontsize,
                    ha="left", va="center", color="#303030", zorder=3)
    return fig


#: Metadata that would vary between runs, removed from every file.
_METADATA = {
    "png": {"Software": None},
    "pdf": {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None},
    "svg": {"Creator": None, "Date": None},
}


def output_files(name, *, directory=None, formats=None):
    """The files :func:`save_figure` would write, checked before any work.

    ``formats`` is a sequence or a comma-separated string (``"pdf,png"``);
    a name with a suffix (``"map.png"``) means that one format.  Refused,
    with an :class:`~safenav.InvalidOptionError` naming the problem: an
    unknown suffix (``"x.jpg"``) or format, a name that is an existing
    folder, and a target that is an existing folder (``figs.png/``).  The
    parent folder is created by :func:`save_figure`, not here.

    Returns
    -------
    list of pathlib.Path

    Examples
    --------
    >>> [p.name for p in output_files("map", directory="out", formats="pdf,svg")]
    ['map.pdf', 'map.svg']
    >>> output_files("x.jpg")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: x.jpg: unknown figure suffix '.jpg' (use .pdf, .png or .svg, or no suffix)
    """
    if not isinstance(name, (str, Path)):
        raise TypeError(f"name must be a str or path, not {type(name).__name__}")
    target = Path(name)
    if not target.name or target.name in (".", "..") or str(name).endswith(("/", "\\")):
        raise InvalidOptionError(f"name must name a file, got {str(name)!r}")
    base = Path.cwd() if directory is None else Path(directory)
    if (base / target).is_dir():
        raise InvalidOptionError(f"{base / target} is a folder: give a file name "
                                 f"(e.g. {Path(name) / 'figure'}) or directory=")
    suffix = target.suffix.lower()
    if suffix:
        if suffix[1:] not in _METADATA:
            raise InvalidOptionError(f"{name}: unknown figure suffix {target.suffix!r} "
                                     "(use .pdf, .png or .svg, or no suffix)")
        target = target.with_suffix("")
        if formats is None:
            formats = (suffix[1:],)
    formats = parse_formats(formats)
    out = [base / target.parent / f"{target.name}.{fmt}" for fmt in formats]
    for path in out:
        if path.is_dir():
            raise InvalidOptionError(f"{path} is a folder, not a file name")
        if path.parent.exists() and not path.parent.is_dir():
            raise InvalidOptionError(f"{path.parent} is a file, not a folder")
    return out


def parse_formats(formats):
    """``("pdf", "png")`` from ``None``, ``"pdf,png"`` or a sequence; unknown formats refused.

    Examples
    --------
    >>> parse_formats("pdf"), parse_formats("svg, PNG"), parse_formats(None)
    (('pdf',), ('svg', 'png'), ('pdf', 'png'))
    """
    if formats is None:
        return ("pdf", "png")
    if isinstance(formats, str):
        formats = formats.split(",")
    try:
        names = [str(f).strip().lower().lstrip(".") for f in formats]
    except TypeError:
        raise TypeError(f"formats must be a string or a sequence of strings, "
                        f"not {type(formats).__name__}") from None
    for fmt in names:
        if fmt not in _METADATA:
            raise InvalidOptionError(f"format must be one of {tuple(_METADATA)}, got {fmt!r}")
    if not names:
        raise InvalidOptionError("formats is empty: give one of pdf, png, svg")
    return tuple(dict.fromkeys(names))


def check_dpi(dpi):
    """``dpi`` if it is a number from 10 to 5000, else :class:`~safenav.InvalidOptionError`."""
    if isinstance(dpi, bool) or not isinstance(dpi, Real) or not 10 <= dpi <= 5000:
        raise InvalidOptionError(f"dpi must be a number between 10 and 5000, got {dpi!r}")
    return dpi


def save_figure(fig, name, *, directory=None, dpi=300, formats=None):
    """Write ``fig`` as ``<name>.pdf`` and ``<name>.png`` (or other formats), byte-reproducibly.

    No timestamps, software versions or random ids are written (SVG ids
    come from a fixed ``svg.hashsalt``), so saving the same figure again, in
    this or another process, gives identical bytes.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str or os.PathLike
        File name without suffix, or a path such as ``"out/map"``; relative
        names are relative to ``directory``.  A name ending in ``.pdf``,
        ``.png`` or ``.svg`` writes that one format; any other suffix
        (``"x.jpg"``) and a name that is a folder are refused
        (:func:`output_files`), before anything is drawn.
    directory : str or os.PathLike, optional
        Default the current directory: a user's figures go where the user
        is.  (Only :func:`safenav.figures.write_all` writes the checkout's
        ``figures/``.)  Created if missing.
    dpi : int
        Resolution of raster output (and of images inside the PDF).
    formats : str or sequence of {"pdf", "png", "svg"}, optional
        Default ``("pdf", "png")``, or the suffix of ``name``; a string may
        list several (``"pdf,png"``).

    Returns
    -------
    list of pathlib.Path
        The files written, in the order of ``formats``.

    Examples
    --------
    >>> import tempfile, safenav as sn
    >>> fig = plot_grid(sn.Grid.from_codes([[-1, 1, -2]]))
    >>> with tempfile.TemporaryDirectory() as d:
    ...     [p.name for p in save_figure(fig, "tiny", directory=d, formats="pdf,png")]
    ['tiny.pdf', 'tiny.png']
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    if not hasattr(fig, "savefig"):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    import matplotlib as mpl

    out = output_files(name, directory=directory, formats=formats)
    check_dpi(dpi)
    out[0].parent.mkdir(parents=True, exist_ok=True)
    for path in out:
        fmt = path.suffix[1:]
        with mpl.rc_context({"svg.hashsalt": "safenav", "pdf.compression": 6}):
            fig.savefig(path, format=fmt, dpi=dpi, metadata=_METADATA[fmt])
    return out
