"""Interactive front-ends (ipywidgets) for exploring inflation.

:func:`explorer` is the interactive explorer: an inflation slider, a choice
of shape (paper rings, Euclidean disc, soft Nav2-style cost), a robot radius,
a map choice (the paper's environment, seeded random maps, any file
:func:`safenav.load_map` reads), start and goal placed by clicking on the map
(an ipympl canvas) or typed, and a live readout.  Its model and figure live
in :mod:`safenav.interactive.view`; :func:`explorer_figure` draws one setting
through the same code, for a plain notebook cell (checked by nbval) above the
live widget.

:func:`explore` is the older static view (one figure and one row of numbers
for a number of rings) and :func:`inflation_explorer` its slider.

ipywidgets and ipympl are imported only when a widget is built.
"""

from ..errors import InvalidQueryError, check_choice
from ..maps.inflation import inflate
from .view import inflate_disc

__all__ = [
    "MAP_FAMILIES",
    "MODES",
    "Explorer",
    "explore",
    "explorer",
    "explorer_figure",
    "inflation_explorer",
]

#: How the slider's value is turned into virtual obstacles.
MODES = {
    "rings": "square rings (Chebyshev layers, the paper)",
    "disc": "disc of radius = value x resolution (Euclidean)",
}


def explore(grid, layers, *, mode="rings", units="m", corner_cutting=False, ax=None):
    """Inflate ``grid``, plan, and draw the result.

    Parameters
    ----------
    grid : Grid
        A map with start and goal.
    layers : int
        Rings of virtual obstacles (``mode="rings"``) or the disc radius in
        cells (``mode="disc"``).
    mode : {"rings", "disc"}
    units : {"m", "cells"}
        Axis units of the figure.
    corner_cutting : bool
        Passed to :func:`safenav.astar`.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    (Figure, pandas.DataFrame)
        The map with the path, and one row of numbers (as in
        :func:`safenav.paper.path_numbers`; ``gap`` says why no path was
        searched when the start or goal falls inside the rings).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]])
    >>> fig, numbers = explore(g, 0)
    >>> bool(numbers.loc["k=0", "found"]), round(float(numbers.loc["k=0", "length"]), 3)
    (True, 5.414)
    """
    from .. import plotting
    from ..paper.environment import not_searched, numbers_table, path_numbers
    from ..planning.search import astar

    check_choice(mode, tuple(MODES), "mode")
    if mode == "rings":
        inflated = inflate(grid, layers=layers)
        label = f"k={layers}"
    else:
        inflated = inflate_disc(grid, layers * grid.resolution)
        label = f"r={layers}"
    try:
        plan = astar(inflated, corner_cutting=corner_cutting)
    except InvalidQueryError as exc:
        plan, note = None, str(exc).split(";")[0]
    if plan is None:
        row = not_searched(label, layers)
        paths, labels, title = [], [], note
    else:
        row = path_numbers(grid, plan, label=label, layers=layers)
        paths, labels = [plan], ["safe A*" if layers else "classical A*"]
        title = (f"{label}: length {plan.length_m:.2f} m, min clearance {row['clear_min_m']:.2f} m"
                 if plan.found else f"{label}: no path exists")
    with plotting.style():
        fig = plotting.plot_grid(inflated, paths, labels=labels, ax=ax, units=units, title=title,
                                 mark_min=True)
    return fig, numbers_table([row])


def inflation_explorer(grid, *, max_layers=6, units="m"):
    """A slider over the number of rings that redraws the map, path and numbers.

    Parameters
    ----------
    grid : Grid
    max_layers : int
        Largest value of the slider.
    units : {"m", "cells"}

    Returns
    -------
    ipywidgets.VBox
        The slider and a mode toggle (square rings / Euclidean disc), above
        an output area with the figure and the numbers; ``.children[-1]`` is
        the output area.  ``box.update()`` redraws it (the slider calls it).

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]])
    >>> box = inflation_explorer(g, max_layers=2)
    >>> slider, out = box.children[0].children[0], box.children[-1]
    >>> slider.max, len(out.outputs)
    (2, 2)
    """
    import ipywidgets as w

    slider = w.IntSlider(value=min(1, max_layers), min=0, max=max_layers, step=1,
                         description="layers", continuous_update=False)
    toggle = w.ToggleButtons(options=[("rings", "rings"), ("disc", "disc")], value="rings",
                             description="shape", tooltips=[MODES["rings"], MODES["disc"]],
                             style={"button_width": "60px"})
    out = w.Output()

    def update(*_):
        fig, numbers = explore(grid, slider.value, mode=toggle.value, units=units)
        out.outputs = ()
        out.append_display_data(fig)
        out.append_display_data(numbers.round(3))

    slider.observe(update, names="value")
    toggle.observe(update, names="value")
    box = w.VBox([w.HBox([slider, toggle]), out])
    box.update = update
    update()
    return box


# ---------------------------------------------------------------- the explorer
#: Random-map families of the explorer: name -> obstacle shapes for :func:`safenav.random_map`.
MAP_FAMILIES = {
    "mixed shapes": ("rect", "disc", "L", "diagonal"),
    "rectangles": ("rect",),
    "discs": ("disc",),
    "L-shapes": ("L",),
    "diagonal walls": ("diagonal",),
}
_RANDOM = {"shape": (50, 50), "density": 0.2, "resolution": 0.1, "min_distance": 25}


def explorer_figure(grid=None, *, shape="rings", amount=1, robot_radius_m=None, start=None,
                    goal=None, show_classical=True, show_virtual=True, show_heat=False,
                    corner_cutting=False):
    """Draw one setting of the explorer: the same model and figure as :func:`explorer`.

    Parameters
    ----------
    grid : Grid, optional
        Default: the paper's environment (:func:`safenav.paper.paper_grid`).
    shape : {"rings", "disc", "soft"}
        See :mod:`safenav.interactive.view`.
    amount : int
        The inflation slider's value: rings, or cells of radius.
    robot_radius_m : float, optional
        Default one cell.
    start, goal : (int, int), optional
        Default the map's own.
    show_classical, show_virtual, show_heat : bool
        The explorer's toggles.
    corner_cutting : bool

    Returns
    -------
    (matplotlib.figure.Figure, str)
        The figure and the readout text.

    Examples
    --------
    >>> fig, text = explorer_figure(amount=4)
    >>> print(text.splitlines()[1][:40])
    no path (no_path): no path exists from (
    """
    from ..paper.environment import paper_grid
    from .view import ExplorerModel, ExplorerPlot

    model = ExplorerModel(paper_grid() if grid is None else grid, corner_cutting=corner_cutting)
    snap = model.compute(shape=shape, amount=amount, robot_radius_m=robot_radius_m,
                         start=start, goal=goal)
    view = ExplorerPlot()
    view.show(snap, model, show_classical=show_classical, show_virtual=show_virtual,
              show_heat=show_heat)
    return view.fig, snap.text()


def _canvas(fig):
    """An ipympl canvas for ``fig`` (no pyplot, no toolbar), or None without ipympl."""
    import sys
    import warnings

    import matplotlib

    # importing ipympl the first time switches pyplot's backend (ipympl/__init__.py calls
    # matplotlib.use); the user's own backend is kept, so their pyplot figures are unchanged
    first = "ipympl" not in sys.modules
    backend = matplotlib.get_backend() if first else None
    try:
        from ipympl.backend_nbagg import Canvas, FigureManager
    except ImportError:
        return None
    finally:
        if first and matplotlib.get_backend() != backend:
            matplotlib.use(backend)
    canvas = Canvas(fig)
    with warnings.catch_warnings():  # ipympl 0.10's Toolbar passes its canvas on to traitlets
        warnings.filterwarnings("ignore", message="Passing unrecognized arguments",
                                category=DeprecationWarning)
        FigureManager(canvas, 0)
    canvas.toolbar_visible = False
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.resizable = False
    canvas.capture_scroll = False
    return canvas


def _parse_cell(text, what):
    parts = text.replace("(", " ").replace(")", " ").replace(",", " ").split()
    try:
        r, c = (int(v) for v in parts)
    except ValueError:
        raise InvalidQueryError(f"{what} must be two whole numbers 'row, col', got {text!r}") from None
    return r, c


class Explorer:
    """The interactive explorer (build it with :func:`explorer`).

    Attributes
    ----------
    widget : ipywidgets.VBox
        What the notebook shows.
    model : ExplorerModel
        The current map and its caches.
    view : ExplorerPlot
        The figure (``view.fig``), updated in place.
    snapshot : Snapshot
        The last computed setting.
    controls : dict
        The widgets by name: ``inflation`` (class ``safenav-inflation``),
        ``shape``, ``robot``, ``classical``, ``virtual``, ``heat``, ``map``,
        ``family``, ``seed``, ``path``, ``load``, ``start``, ``goal``,
        ``click``, ``readout`` (class ``safenav-readout``), ``plot`` (class
        ``safenav-plot``: the ipympl canvas, or an Output with an image).
    message : str
        The last event's note (a refused click, a load error), shown in the readout.
    """

    def __init__(self, grid=None, *, start=None, goal=None, shape="rings", amount=1,
                 robot_radius_m=None, corner_cutting=False, interactive=True):
        import ipywidgets as w

        from ..paper.environment import paper_grid
        from .view import SHAPES, ExplorerModel, ExplorerPlot

        self.corner_cutting = corner_cutting
        self.message = ""
        self._busy = False
        self._given = grid
        self.model = ExplorerModel(paper_grid() if grid is None else grid, corner_cutting=corner_cutting)
        self.start, self.goal = self._default_ends(start, goal)
        self.view = ExplorerPlot()
        res = self.model.grid.resolution
        top = self.model.max_amount
        c = {}
        c["inflation"] = w.IntSlider(value=min(int(amount), top), min=0, max=top, step=1,
                                     description="inflation", continuous_update=False)
        c["inflation_label"] = w.Label()
        c["shape"] = w.Dropdown(options=[(v, k) for k, v in SHAPES.items()], value=shape,
                                description="shape")
        radius = res if robot_radius_m is None else float(robot_radius_m)
        c["robot"] = w.FloatSlider(value=radius, min=0.0, max=max(radius, 5 * res), step=res / 2,
                                   description="robot r (m)", continuous_update=False,
                                   readout_format=".3g")
        tight = {"width": "auto", "margin": "2px 12px 2px 4px"}
        c["classical"] = w.Checkbox(value=True, description="classical path (k = 0)", indent=False,
                                    layout=tight)
        c["virtual"] = w.Checkbox(value=True, description="virtual cells", indent=False, layout=tight)
        c["heat"] = w.Checkbox(value=False, description="clearance heat map", indent=False,
                               layout=tight)
        maps = ([("the given map", "given")] if grid is not None else []) + [
            ("paper environment", "paper"), ("random map", "random"), ("map file", "file")]
        c["map"] = w.Dropdown(options=maps, value=maps[0][1], description="map")
        c["family"] = w.Dropdown(options=list(MAP_FAMILIES), description="family")
        c["seed"] = w.BoundedIntText(value=0, min=0, max=2**31 - 1, description="seed")
        c["path"] = w.Text(placeholder="a .map, .yaml, .png, .pgm, .npy, .txt or .csv file",
                           description="file", continuous_update=False)
        c["load"] = w.Button(description="load")
        c["start"] = w.Text(description="start", continuous_update=False)
        c["goal"] = w.Text(description="goal", continuous_update=False)
        c["click"] = w.ToggleButtons(options=["start", "goal"], value="start",
                                     description="click sets", style={"button_width": "60px"},
                                     tooltips=["left click places the start (right click: goal)",
                                               "left click places the goal"])
        c["readout"] = w.HTML()
        canvas = _canvas(self.view.fig) if interactive else None
        self.canvas = canvas
        if canvas is not None:
            canvas.mpl_connect("button_press_event", self._on_click)
            canvas.layout.width = "auto"
            canvas.layout.flex = "0 0 auto"  # the figure's own width, not the page's
            c["plot"] = canvas
        else:
            c["plot"] = w.Output()
        c["inflation"].add_class("safenav-inflation")
        c["readout"].add_class("safenav-readout")
        c["plot"].add_class("safenav-plot")
        self.controls = c
        for name in ("inflation", "shape", "robot", "classical", "virtual", "heat", "family", "seed"):
            c[name].observe(self._on_change, names="value")
        c["map"].observe(self._on_map, names="value")
        c["load"].on_click(self._on_load)
        c["path"].observe(self._on_load, names="value")
        c["start"].observe(self._on_typed, names="value")
        c["goal"].observe(self._on_typed, names="value")
        self._random_box = w.HBox([c["family"], c["seed"]])
        self._file_box = w.HBox([c["path"], c["load"]])
        self.widget = w.VBox([
            w.HBox([c["map"], self._random_box, self._file_box]),
            w.HBox([c["inflation"], c["inflation_label"], c["shape"]]),
            w.HBox([c["robot"], c["classical"], c["virtual"], c["heat"]]),
            w.HBox([c["start"], c["goal"], c["click"]]),
            w.HBox([c["plot"], c["readout"]]),
        ])
        self.widget.add_class("safenav-explorer")
        self._show_map_boxes()
        self.update()

    # ------------------------------------------------------------ state
    def _default_ends(self, start=None, goal=None):
        """Start and goal for the current map: given, the map's own, the old ones, or drawn."""
        g = self.model.grid

        def usable(cell):
            return (cell is not None and cell[0] < g.shape[0] and cell[1] < g.shape[1]
                    and not g.occupied[cell])

        s = start if start is not None else g.start
        t = goal if goal is not None else g.goal
        if s is None and usable(getattr(self, "start", None)):
            s = self.start
        if t is None and usable(getattr(self, "goal", None)):
            t = self.goal
        if s is None or t is None:
            from ..maps.generators import random_queries

            ds, dt = random_queries(g, 1, min_distance_cells=min(g.shape) / 4, seed=0)[0]
            s, t = (ds if s is None else s), (dt if t is None else t)
            self.message = (f"{g.name or 'this map'} has no start/goal: a pair was drawn "
                            "(sn.random_queries, seed 0); click to move them")
        return self.model.endpoints(s, t)

    def _set_map(self, grid):
        from .view import ExplorerModel

        old_res = self.model.grid.resolution
        self.model = ExplorerModel(grid, corner_cutting=self.corner_cutting)
        self.start, self.goal = self._default_ends()
        res, top = self.model.grid.resolution, self.model.max_amount
        c = self.controls
        self._busy = True
        try:
            c["inflation"].max = top
            c["inflation"].value = min(c["inflation"].value, top)
            if res != old_res:  # keep the robot one cell wide on a map of another scale
                c["robot"].max = max(5 * res, c["robot"].value)
                c["robot"].value = res
                c["robot"].max = 5 * res
                c["robot"].step = res / 2
        finally:
            self._busy = False

    def _show_map_boxes(self):
        kind = self.controls["map"].value
        self._random_box.layout.display = None if kind == "random" else "none"
        self._file_box.layout.display = None if kind == "file" else "none"

    # ------------------------------------------------------------ events
    def _on_change(self, change=None):
        if self._busy:
            return
        self.message = ""
        c = self.controls
        if (change is not None and change["owner"] in (c["family"], c["seed"])
                and c["map"].value == "random"):
            self._load_random()
        self.update()

    def _on_map(self, change=None):
        from ..paper.environment import paper_grid

        self._show_map_boxes()
        kind = self.controls["map"].value
        self.message = ""
        if kind == "paper":
            self._set_map(paper_grid())
        elif kind == "given":
            self._set_map(self._given)
        elif kind == "random":
            self._load_random()
        else:
            self.message = "type a map file's path and press enter or load"
        self.update()

    def _load_random(self):
        from ..maps.generators import random_map, random_queries

        c = self.controls
        g = random_map(_RANDOM["shape"], density=_RANDOM["density"], seed=int(c["seed"].value),
                       shapes=MAP_FAMILIES[c["family"].value], resolution=_RANDOM["resolution"])
        try:
            s, t = random_queries(g, 1, min_distance_cells=_RANDOM["min_distance"], seed=int(c["seed"].value))[0]
        except InvalidQueryError as exc:
            self.message = f"random map: {exc}"
            return
        self._set_map(g.with_endpoints(s, t))
        self.start, self.goal = s, t

    def _on_load(self, _=None):
        from ..errors import SafenavError
        from ..maps.formats import load_map

        path = self.controls["path"].value.strip()
        self.message = ""
        if not path:
            self.message = "no file given: type a path first"
        else:
            try:
                self._set_map(load_map(path))
                self.message = self.message or f"loaded {path}"
            except (SafenavError, OSError) as exc:
                self.message = f"could not load the map: {exc}"
        self.update()

    def _on_typed(self, change):
        if self._busy:
            return
        what = "start" if change["owner"] is self.controls["start"] else "goal"
        try:
            self.place(_parse_cell(change["new"], what), what)
        except InvalidQueryError as exc:
            self.message = str(exc)
            self.update()

    def _on_click(self, event):
        if event.inaxes is not self.view.ax:
            return
        cell = self.view.cell_at(event.xdata, event.ydata)
        if cell is None:
            return
        right = getattr(event.button, "value", event.button) == 3
        what = "goal" if right or self.controls["click"].value == "goal" else "start"
        try:
            self.place(cell, what)
        except InvalidQueryError as exc:
            self.message = str(exc)
            self.update()

    def place(self, cell, what="start"):
        """Move the start or the goal to ``cell`` and redraw.

        A cell outside the map or on a real obstacle changes nothing: the
        readout says why (and :class:`InvalidQueryError` is raised).
        """
        from ..errors import check_choice

        check_choice(what, ("start", "goal"), "what")
        g = self.model.grid
        r, c = g.cell(cell, what)
        if g.occupied[r, c]:
            raise InvalidQueryError(f"({r}, {c}) is a real obstacle: the {what} stays at "
                                    f"{self.start if what == 'start' else self.goal}")
        if what == "start":
            self.start = (r, c)
        else:
            self.goal = (r, c)
        self.message = f"{what} placed at ({r}, {c})"
        self.update()

    # ------------------------------------------------------------ redraw
    def update(self):
        """Plan with the current controls, update the artists and the readout."""
        import html

        c = self.controls
        try:
            self.snapshot = self.model.compute(
                shape=c["shape"].value, amount=c["inflation"].value, robot_radius_m=c["robot"].value,
                start=self.start, goal=self.goal)
        except InvalidQueryError as exc:
            self.snapshot = None
            self.message = f"{self.message}; {exc}" if self.message else str(exc)
        snap = self.snapshot
        n, res = c["inflation"].value, self.model.grid.resolution
        c["inflation_label"].value = {"rings": f"{n} ring{'s' if n != 1 else ''}",
                                      "disc": f"radius {n * res:.3g} m",
                                      "soft": f"cost to {n * res:.3g} m"}[c["shape"].value]
        self._busy = True
        try:
            c["start"].value = f"{self.start[0]}, {self.start[1]}"
            c["goal"].value = f"{self.goal[0]}, {self.goal[1]}"
        finally:
            self._busy = False
        g = self.model.grid
        lines = [f"map: {g.name or 'unnamed'} ({g.shape[0]} x {g.shape[1]} cells, {res:g} m per cell)"]
        if snap is not None:
            lines += snap.lines()
        if self.message:
            lines.append(f"note: {self.message}")
        c["readout"].value = ('<div style="font-family: monospace; white-space: pre-wrap; '
                              'max-width: 44em; font-size: 12px; line-height: 1.35">'
                              + "\n".join(html.escape(x) for x in lines) + "</div>")
        if snap is None:
            return
        self.view.show(snap, self.model, show_classical=c["classical"].value,
                       show_virtual=c["virtual"].value, show_heat=c["heat"].value)
        if self.canvas is not None:
            self.canvas.draw_idle()
        else:
            out = c["plot"]
            out.outputs = ()
            out.append_display_data(self.view.fig)

    def readout_text(self):
        """The readout as plain text (what the page shows)."""
        import html
        import re

        return html.unescape(re.sub(r"<[^>]+>", "", self.controls["readout"].value))

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)


def explorer(grid=None, *, start=None, goal=None, shape="rings", amount=1, robot_radius_m=None,
             corner_cutting=False, interactive=True):
    """The interactive explorer: inflate, place start and goal, read length and clearance.

    Run it in JupyterLab or as a Voilà page.  Left click on the map places the
    start, right click (or the *click sets* toggle) the goal; a click on an
    obstacle says so in the readout and changes nothing.  Every number is
    computed by the library (:class:`safenav.interactive.view.ExplorerModel`).

    Parameters
    ----------
    grid : Grid, optional
        Default: the paper's environment.
    start, goal : (int, int), optional
        Default: the map's own (or a pair drawn with seed 0 when it has none).
    shape : {"rings", "disc", "soft"}
    amount : int
        Initial inflation slider value.
    robot_radius_m : float, optional
        Initial robot radius in metres; default one cell.
    corner_cutting : bool
        As for :func:`safenav.astar`.
    interactive : bool
        ``False`` draws into an Output widget as an image instead of an
        ipympl canvas (no clicking; the coordinate boxes still work).

    Returns
    -------
    Explorer
        Displays as its widget (``.widget``); ``.controls`` holds the parts.

    Examples
    --------
    >>> ex = explorer(amount=2)
    >>> ex.controls["inflation"].value, ex.snapshot.numbers["gap"]
    (2, 'B')
    >>> ex.controls["inflation"].value = 4
    >>> "no path" in ex.readout_text()
    True
    """
    return Explorer(grid, start=start, goal=goal, shape=shape, amount=amount,
                    robot_radius_m=robot_radius_m, corner_cutting=corner_cutting,
                    interactive=interactive)
