"""Figures of grids and paths, and byte-reproducible figure files.

:func:`plot_grid` draws a map in the paper's colours (obstacles black,
virtual obstacles red) with start, goal and any number of paths;
:func:`save_figure` writes a figure as PDF and PNG with no timestamps, so
that regenerating it gives identical bytes.

Colours come from the Okabe-Ito palette (safe for colour-blind readers) and
every path also has its own line style, so the figures survive greyscale
printing.  Importing this module changes no global matplotlib setting: the
house style is the rc dictionary :data:`STYLE`, applied explicitly with
``with style(): ...``.  Figures are :class:`matplotlib.figure.Figure`
objects made without :mod:`matplotlib.pyplot`, so nothing is shown or kept
alive behind the caller's back (``plt.show()`` is never called).
"""

from contextlib import contextmanager
from pathlib import Path

import numpy as np

from .grid import require_grid
from .inflation import obstacle_distance

__all__ = ["STYLE", "OKABE_ITO", "CELL_COLORS", "PATH_STYLES", "style", "new_figure",
           "plot_grid", "figure_legend", "plot_flowchart", "save_figure"]

#: The Okabe-Ito colour-blind-safe palette.
OKABE_ITO = {"black": "#000000", "orange": "#E69F00", "sky": "#56B4E9", "green": "#009E73",
             "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00",
             "purple": "#CC79A7"}
#: Cell colours: free white, obstacle near-black, virtual vermillion (the paper's red).
CELL_COLORS = {"free": "#FFFFFF", "obstacle": "#262626", "virtual": OKABE_ITO["vermillion"]}
#: Colour, line style and marker of the 1st, 2nd, ... path (distinct in greyscale).
PATH_STYLES = (
    {"color": OKABE_ITO["blue"], "linestyle": "-", "marker": None},
    {"color": OKABE_ITO["black"], "linestyle": (0, (4, 1.5)), "marker": None},
    {"color": OKABE_ITO["sky"], "linestyle": (0, (1, 1)), "marker": None},
    {"color": OKABE_ITO["green"], "linestyle": (0, (5, 1, 1, 1)), "marker": None},
)

#: The house style: small type for single-column figures (3.5 in wide).
STYLE = {
    "font.family": "DejaVu Sans",
    "font.size": 7.5,
    "axes.titlesize": 7.5,
    "axes.labelsize": 7.5,
    "xtick.labelsize": 6.5,
    "ytick.labelsize": 6.5,
    "legend.fontsize": 6.5,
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

    with mpl.rc_context({**STYLE, **overrides}):
        yield


def new_figure(width=3.5, height=3.0, **subplots):
    """A pyplot-free figure with constrained layout and ``subplots(**subplots)``.

    Returns
    -------
    (Figure, Axes or ndarray of Axes)
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    return fig, fig.subplots(**subplots)


def _as_path(p):
    path = getattr(p, "path", p)
    a = np.asarray(path)
    if a.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"a path must be an (n, 2) array of (row, col) cells, got shape {a.shape}")
    return a


def _cell_image(grid, show_virtual):
    rgb = np.empty(grid.shape + (3,))
    from matplotlib.colors import to_rgb

    rgb[:] = to_rgb(CELL_COLORS["free"])
    if show_virtual:
        rgb[grid.virtual] = to_rgb(CELL_COLORS["virtual"])
    rgb[grid.occupied] = to_rgb(CELL_COLORS["obstacle"])
    return rgb


def plot_grid(grid, paths=(), *, ax=None, labels=None, clearance=None, units="cells",
              show_virtual=True, title=None, legend=True, annotate=False, mark_min=False,
              styles=None, size=(3.5, 3.9)):
    """Draw a grid with its obstacles, virtual cells, start, goal and paths.

    Parameters
    ----------
    grid : Grid
    paths : sequence of Plan or (n, 2) arrays, or one of them
        Paths to draw, each in its own colour and line style.  A plan that
        found no path is listed in the legend as "no path" and announced in
        the middle of the map.
    ax : matplotlib.axes.Axes, optional
        Draw into this axes; by default a new figure of ``size`` inches.
    labels : sequence of str, optional
        Legend labels of the paths.
    clearance : bool or ndarray, optional
        ``True`` shades every free cell by its Euclidean distance to the
        nearest real obstacle (a heat map with a colour bar); an array is
        used as the field.  Virtual cells are then outlined in red instead
        of filled.
    units : {"cells", "m"}
        Axis units; metres use ``grid.resolution``.
    show_virtual : bool
        Draw the virtual cells (code 2) in red.
    title : str, optional
    legend : bool
        Put a legend under the map.
    annotate : bool
        Write each cell's code in it (for small grids such as Fig. 2).
    mark_min : bool
        Mark the cell of each path closest to a real obstacle.
    styles : sequence of dict, optional
        Line style of each path (``color``, ``linestyle``); default
        :data:`PATH_STYLES` in turn.
    size : (float, float)
        Figure size in inches when ``ax`` is None.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, -2]])
    >>> fig = plot_grid(g, [sn.astar(g)], labels=["A*"])
    >>> fig
    <Figure size 350x390 with 1 Axes>
    """
    require_grid(grid)
    if units not in ("cells", "m"):
        raise ValueError(f"units must be 'cells' or 'm', got {units!r}")
    if hasattr(paths, "path") or (isinstance(paths, np.ndarray) and paths.ndim == 2):
        paths = [paths]
    paths = list(paths)
    labels = list(labels) if labels is not None else [f"path {i + 1}" for i in range(len(paths))]
    if len(labels) != len(paths):
        raise ValueError(f"{len(paths)} paths but {len(labels)} labels")
    styles = list(styles) if styles is not None else [
        PATH_STYLES[i % len(PATH_STYLES)] for i in range(len(paths))]
    if len(styles) != len(paths):
        raise ValueError(f"{len(paths)} paths but {len(styles)} styles")
    if ax is None:
        fig, ax = new_figure(*size)
    fig = ax.figure
    s = grid.resolution if units == "m" else 1.0
    rows, cols = grid.shape
    extent = (-0.5 * s, (cols - 0.5) * s, (rows - 0.5) * s, -0.5 * s)
    heat = None
    if clearance is not None and clearance is not False:
        field = obstacle_distance(grid) if clearance is True else np.asarray(clearance, float)
        shown = np.ma.masked_where(grid.occupied, field * s)
        from matplotlib import colormaps
        from matplotlib.colors import ListedColormap

        # cividis without its darkest quarter: cells next to an obstacle stay
        # distinguishable from the (near-black) obstacles in greyscale
        cmap = ListedColormap(colormaps["cividis"](np.linspace(0.25, 1.0, 192)), name="clearance")
        heat = ax.imshow(shown, cmap=cmap, extent=extent, interpolation="nearest",
                         vmin=0, vmax=float(np.nanmax(np.where(np.isfinite(field), field, 0))) * s)
        ax.set_facecolor(CELL_COLORS["obstacle"])
        if show_virtual and grid.virtual.any():
            yy, xx = np.mgrid[0:rows, 0:cols]
            ax.contour(xx * s, yy * s, grid.virtual.astype(float), levels=[0.5],
                       colors=[CELL_COLORS["virtual"]], linewidths=1.0)
        cb = fig.colorbar(heat, ax=ax, shrink=0.8, pad=0.02, aspect=25)
        cb.set_label(f"clearance ({'m' if units == 'm' else 'cells'})")
        cb.outline.set_linewidth(0.5)
    else:
        ax.imshow(_cell_image(grid, show_virtual), extent=extent, interpolation="nearest")
    if annotate:
        codes = grid.codes()
        for (r, c), v in np.ndenumerate(codes):
            dark = grid.occupied[r, c] or (show_virtual and grid.virtual[r, c])
            ax.text(c * s, r * s, str(v), ha="center", va="center",
                    color="white" if dark else "black", fontsize=7)
    if max(rows, cols) <= 25:
        ax.set_xticks(np.arange(-0.5, cols) * s, minor=True)
        ax.set_yticks(np.arange(-0.5, rows) * s, minor=True)
        ax.grid(which="minor", color="#9a9a9a", linewidth=0.5)
        ax.tick_params(which="minor", length=0)
        ax.set_xticks(np.arange(cols) * s)
        ax.set_yticks(np.arange(rows) * s)
    # proxies for the legend (empty data: they do not change the limits)
    ax.plot([], [], "s", color=CELL_COLORS["obstacle"], markersize=5, label="obstacle")
    if show_virtual and grid.virtual.any():
        ax.plot([], [], "s", color=CELL_COLORS["virtual"], markersize=5, label="virtual obstacle")
    from matplotlib import patheffects

    halo = [patheffects.withStroke(linewidth=3.0, foreground="white")]
    missing = []
    for p, label, st in zip(paths, labels, styles):
        xy = _as_path(p)
        if len(xy) == 0:
            missing.append(label)
            ax.plot([], [], color=st["color"], linestyle=st["linestyle"], label=f"{label}: no path")
            continue
        ax.plot(xy[:, 1] * s, xy[:, 0] * s, color=st["color"], linestyle=st["linestyle"],
                linewidth=1.4, solid_capstyle="round", dash_capstyle="round", label=label,
                path_effects=halo, zorder=3)
        if mark_min:
            d = obstacle_distance(grid)[xy[:, 0], xy[:, 1]]
            j = int(np.argmin(d))
            ax.plot(xy[j, 1] * s, xy[j, 0] * s, marker="o", markersize=6, markerfacecolor="none",
                    markeredgecolor=st["color"], markeredgewidth=1.2, zorder=4)
    if mark_min and any(len(_as_path(p)) for p in paths):
        ax.plot([], [], "o", markersize=6, markerfacecolor="none", markeredgecolor="black",
                markeredgewidth=1.0, label="closest to an obstacle")
    for cell, marker, colour, label, ms in ((grid.start, "o", OKABE_ITO["green"], "start", 5.5),
                                            (grid.goal, "*", OKABE_ITO["yellow"], "goal", 9)):
        if cell is not None:
            ax.plot(cell[1] * s, cell[0] * s, marker=marker, markersize=ms, markerfacecolor=colour,
                    markeredgecolor="black", markeredgewidth=0.7, linestyle="none", label=label,
                    zorder=5)
    if missing:
        ax.text(0.5, 0.5, "no path exists", transform=ax.transAxes, ha="center", va="center",
                fontsize=8, fontweight="bold",
                bbox={"boxstyle": "round,pad=0.3", "facecolor": "white", "edgecolor": "black",
                      "linewidth": 0.6})
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    unit = "m" if units == "m" else "cells"
    ax.set_xlabel(f"column ({unit})" if units == "cells" else "x (m)")
    ax.set_ylabel(f"row ({unit})" if units == "cells" else "y (m)")
    if title:
        ax.set_title(title)
    if legend:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, frameon=False,
                  handlelength=2.2, columnspacing=1.0, borderaxespad=0.0)
    return fig


def figure_legend(fig, axes=None, *, ncol=3):
    """One legend under all ``axes`` (default: every axes) with each label once.

    Returns
    -------
    matplotlib.legend.Legend
    """
    handles, labels = [], []
    for ax in axes if axes is not None else fig.axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    return fig.legend(handles, labels, loc="outside lower center", ncol=ncol, frameon=False,
                      handlelength=2.2, columnspacing=1.0)


def _anchor(node, side):
    x, y, w, h = node["x"], node["y"], node["w"], node["h"]
    return {"t": (x, y + h / 2), "b": (x, y - h / 2), "l": (x - w / 2, y),
            "r": (x + w / 2, y), "c": (x, y)}[side]


def plot_flowchart(nodes, edges, *, regions=(), size=(3.5, 4.0), fontsize=6.5):
    """Draw a flow chart of boxes and arrows (the paper's Figs. 1 and 3).

    Coordinates are inches from the lower-left corner of the figure.

    Parameters
    ----------
    nodes : dict
        ``name -> {"x", "y", "w", "h", "text", "kind"}``; ``kind`` is
        ``"process"`` (box), ``"decision"`` (diamond) or ``"terminal"``
        (rounded); ``"highlight": True`` draws it in red (the paper's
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
    """
    from matplotlib.figure import Figure
    from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Polygon, Rectangle
    from matplotlib.path import Path as MplPath

    fig = Figure(figsize=size)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, size[0])
    ax.set_ylim(0, size[1])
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
            ax.text(a[0] + dx, a[1] + dy, e["label"], fontsize=fontsize - 0.5,
                    ha="left", va="center", color="#303030", zorder=3)
    return fig


#: Metadata that would vary between runs, removed from every file.
_METADATA = {
    "png": {"Software": None},
    "pdf": {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None},
    "svg": {"Creator": None, "Date": None},
}


def save_figure(fig, name, *, directory=None, dpi=300, formats=("pdf", "png")):
    """Write ``fig`` as ``<directory>/<name>.pdf`` and ``.png``, byte-reproducibly.

    No timestamps, software versions or random ids are written, so saving
    the same figure again (in this or another process) gives identical
    bytes.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        File name without suffix (no directory part).
    directory : str or os.PathLike, optional
        Default :func:`safenav.paths.figures_dir`; created if missing.
    dpi : int
        Resolution of raster output (and of images inside the PDF).
    formats : sequence of {"pdf", "png", "svg"}

    Returns
    -------
    list of pathlib.Path
        The files written, in the order of ``formats``.

    Examples
    --------
    >>> import tempfile, safenav as sn
    >>> fig = plot_grid(sn.Grid.from_codes([[-1, 1, -2]]))
    >>> with tempfile.TemporaryDirectory() as d:
    ...     [p.name for p in save_figure(fig, "tiny", directory=d)]
    ['tiny.pdf', 'tiny.png']
    """
    import matplotlib as mpl

    name = str(name)
    if not name or Path(name).name != name or name in (".", ".."):
        raise ValueError(f"name must be a plain file name without directory, got {name!r}")
    if directory is None:
        from .paths import figures_dir

        directory = figures_dir()
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    out = []
    for fmt in formats:
        if fmt not in _METADATA:
            raise ValueError(f"format must be one of {tuple(_METADATA)}, got {fmt!r}")
        path = directory / f"{name}.{fmt}"
        with mpl.rc_context({"svg.hashsalt": "safenav", "pdf.compression": 6}):
            fig.savefig(path, format=fmt, dpi=dpi, metadata=_METADATA[fmt])
        out.append(path)
    return out
