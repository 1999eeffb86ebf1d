"""The explorer (ipywidgets): inflate a map, place start and goal, edit walls, step through.

:func:`explorer` is the one explorer: an inflation slider (rings counted in
``layers``, a disc's or soft cost's radius in cells shown in metres), a
choice of shape (paper rings, Euclidean disc, soft Nav2-style cost), a robot
radius, the diagonal policy, a map choice (the paper's environment, seeded
random maps, any file :func:`safenav.load_map` reads), clicks on the map (an
ipympl canvas) that place the start or goal or draw and erase walls, typed
coordinates, a live readout, and a "step through this query" button that
opens the step-through of :mod:`safenav.teaching.stepview` on the current
map and query.  Its model and figure live in :mod:`safenav.interactive.view`;
``explorer(..., interactive=False)`` draws the same figure without a canvas,
for a plain notebook cell (checked by nbval) above the live widget.

:func:`explore`, :func:`inflation_explorer` and :func:`explorer_figure` are
deprecated (removed in 0.4.0): they warn and name the call that replaces
them.

ipywidgets and ipympl are imported only when a widget is built.
"""

from .._shared.checks import check_flag, check_number
from .._shared.deprecation import warn_moved
from ..errors import InvalidQueryError, check_choice
from .legacy import MODES, explore, explorer_figure, inflation_explorer

__all__ = [
    "CLICK_MODES",
    "MAP_FAMILIES",
    "MODES",
    "Explorer",
    "explore",
    "explorer",
    "explorer_figure",
    "inflation_explorer",
]

#: What a click on the explorer's map does.
CLICK_MODES = ("start", "goal", "wall", "erase")
_REMOVAL = "0.4.0"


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

    Its parameters are those of :func:`explorer`.

    Attributes
    ----------
    widget : ipywidgets.VBox
        What the notebook shows.
    model : ExplorerModel
        The current map and its caches.
    view : ExplorerPlot
        The figure (``view.fig``, also :attr:`figure`), updated in place.
    snapshot : Snapshot
        The last computed setting.
    controls : dict
        The widgets by name: ``inflation`` (class ``safenav-inflation``:
        rings, or the radius in cells), ``shape``, ``robot``, ``diagonal``,
        ``classical``, ``virtual``, ``heat``, ``map``, ``family``, ``seed``,
        ``path``, ``load``, ``start``, ``goal``, ``click`` (class
        ``safenav-click``: start, goal, wall, erase), ``algorithm``, ``step``
        (class ``safenav-step``: "step through this query"), ``stepview``
        (class ``safenav-stepview-area``), ``readout`` (class
        ``safenav-readout``), ``plot`` (class ``safenav-plot``: the ipympl
        canvas, or an Output with an image).
    message : str
        The last event's note (a refused click, a load error), shown in the readout.

    Raises
    ------
    TypeError
        For a grid that is not a :class:`safenav.Grid`, or an amount, radius or flag of the wrong type.
    InvalidOptionError
        For an unknown shape or diagonal policy, or a negative amount or robot radius.
    InvalidQueryError
        For a start or goal outside the map or on a real obstacle.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]], resolution=0.1)
    >>> ex = Explorer(g, layers=0, interactive=False)
    >>> ex.snapshot.label, ex.snapshot.found, ex.controls["robot"].value
    ('k=0', True, 0.1)
    >>> ex.place((2, 0), "goal")
    >>> ex.goal, ex.readout_text().splitlines()[-1]
    ((2, 0), 'note: goal placed at (2, 0)')
    >>> Explorer(g, robot_radius_m=-0.1)
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: robot_radius_m must be a number >= 0, got -0.1
    """

    def __init__(self, grid=None, *, start=None, goal=None, shape=None, layers=None,
                 radius_m=None, radius_cells=None, robot_radius_m=None, diagonal=None,
                 corner_cutting=None, interactive=True, amount=None):
        from ..paper.environment import paper_grid
        from ..planning.diagonal import resolve_diagonal
        from .view import ExplorerModel, ExplorerPlot, inflation_amount

        if amount is not None:
            warn_moved("explorer(amount=)", "layers= (rings) or radius_cells= (a disc)",
                       removal=_REMOVAL)
            layers, radius_cells = ((amount, None) if (shape or "rings") == "rings"
                                    else (None, amount))
        interactive = check_flag(interactive, "interactive")
        self.diagonal = resolve_diagonal(diagonal, corner_cutting=corner_cutting)
        self.message = ""
        self._busy = False
        self._given = grid
        self.model = ExplorerModel(paper_grid() if grid is None else grid, diagonal=self.diagonal)
        res = self.model.grid.resolution
        shape, layers, radius = inflation_amount(res, shape=shape, layers=layers,
                                                 radius_m=radius_m, radius_cells=radius_cells)
        if robot_radius_m is not None:
            check_number(robot_radius_m, "robot_radius_m", low=0)
        self.start, self.goal = self._default_ends(start, goal)
        self.view = ExplorerPlot()
        value = layers if shape == "rings" else round(radius / res)
        self.controls = self._controls(grid, shape, value, robot_radius_m)
        canvas = _canvas(self.view.fig) if interactive else None
        self.canvas = canvas
        self.controls["plot"] = self._plot_area(canvas)
        self.widget = self._layout()
        self._show_map_boxes()
        self.update()

    # ------------------------------------------------------------ building
    def _controls(self, grid, shape, value, robot_radius_m):
        import ipywidgets as w

        from ..planning.diagonal import DIAGONALS
        from ..teaching.stepwise import ALGORITHMS
        from .view import SHAPES

        res, top = self.model.grid.resolution, self.model.max_amount
        c = {}
        c["inflation"] = w.IntSlider(value=min(int(value), top), min=0, max=top, step=1,
                                     description="layers" if shape == "rings" else "radius cells",
                                     continuous_update=False)
        c["inflation_label"] = w.Label()
        c["shape"] = w.Dropdown(options=[(v, k) for k, v in SHAPES.items()], value=shape,
                                description="shape")
        radius = res if robot_radius_m is None else float(robot_radius_m)
        c["robot"] = w.FloatSlider(value=radius, min=0.0, max=max(radius, 5 * res), step=res / 2,
                                   description="robot r (m)", continuous_update=False,
                                   readout_format=".3g")
        c["diagonal"] = w.Dropdown(options=list(DIAGONALS), value=self.diagonal,
                                   description="diagonal")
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
        c["click"] = w.ToggleButtons(options=list(CLICK_MODES), value="start",
                                     description="click", style={"button_width": "52px"},
                                     tooltips=["left click places the start (right click: goal)",
                                               "left click places the goal",
                                               "left click draws a wall cell",
                                               "left click erases a wall cell"])
        c["algorithm"] = w.Dropdown(options=[(v[0], k) for k, v in ALGORITHMS.items()],
                                    value="astar", description="algorithm")
        c["step"] = w.Button(description="step through this query", layout={"width": "auto"})
        c["stepview"] = w.Output()
        c["readout"] = w.HTML()
        for name, cls in (("inflation", "inflation"), ("readout", "readout"), ("click", "click"),
                          ("step", "step"), ("stepview", "stepview-area")):
            c[name].add_class(f"safenav-{cls}")
        for name in ("inflation", "shape", "robot", "classical", "virtual", "heat", "family", "seed"):
            c[name].observe(self._on_change, names="value")
        c["diagonal"].observe(self._on_diagonal, names="value")
        c["map"].observe(self._on_map, names="value")
        c["load"].on_click(self._on_load)
        c["path"].observe(self._on_load, names="value")
        c["start"].observe(self._on_typed, names="value")
        c["goal"].observe(self._on_typed, names="value")
        c["step"].on_click(lambda _: self.step_through())
        return c

    def _plot_area(self, canvas):
        import ipywidgets as w

        if canvas is not None:
            canvas.mpl_connect("button_press_event", self._on_click)
            canvas.layout.width = "auto"
            canvas.layout.flex = "0 0 auto"  # the figure's own width, not the page's
            plot = canvas
        else:
            plot = w.Output()
        plot.add_class("safenav-plot")
        return plot

    def _layout(self):
        import ipywidgets as w

        c = self.controls
        self._random_box = w.HBox([c["family"], c["seed"]])
        self._file_box = w.HBox([c["path"], c["load"]])
        box = w.VBox([
            w.HBox([c["map"], self._random_box, self._file_box]),
            w.HBox([c["inflation"], c["inflation_label"], c["shape"]]),
            w.HBox([c["robot"], c["diagonal"], c["classical"], c["virtual"], c["heat"]]),
            w.HBox([c["start"], c["goal"], c["click"]]),
            w.HBox([c["plot"], c["readout"]]),
            w.HBox([c["algorithm"], c["step"]]),
            c["stepview"],
        ])
        box.add_class("safenav-explorer")
        return box

    @property
    def figure(self):
        """The explorer's :class:`matplotlib.figure.Figure` (updated in place)."""
        return self.view.fig

    def numbers(self):
        """The current setting's numbers (:func:`safenav.paper.path_numbers`) as a one-row DataFrame."""
        from ..paper.environment import numbers_table

        return numbers_table([self.snapshot.numbers]) if self.snapshot is not None else None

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
        self.model = ExplorerModel(grid, diagonal=self.diagonal)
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

    def _on_diagonal(self, change):
        from .view import ExplorerModel

        self.diagonal = change["new"]
        self.model = ExplorerModel(self.model.grid, diagonal=self.diagonal)
        self.message = f"diagonal steps: {self.diagonal}"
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
        mode = "goal" if right else self.controls["click"].value
        try:
            if mode in ("wall", "erase"):
                self.edit(cell, wall=mode == "wall")
            else:
                self.place(cell, mode)
        except InvalidQueryError as exc:
            self.message = str(exc)
            self.update()

    def place(self, cell, what="start"):
        """Move the start or the goal to ``cell`` and redraw.

        A cell outside the map or on a real obstacle changes nothing: the
        readout says why (and :class:`InvalidQueryError` is raised).
        """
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

    def edit(self, cell, *, wall=True):
        """Draw (``wall=True``) or erase a wall cell of the map, and redraw.

        Raises
        ------
        InvalidQueryError
            For a cell outside the map, or a wall on the start or the goal
            (nothing changes; the readout says why).
        """
        g = self.model.grid
        r, c = g.cell(cell, "cell")
        if wall and (r, c) in (self.start, self.goal):
            what = "start" if (r, c) == self.start else "goal"
            raise InvalidQueryError(f"({r}, {c}) is the {what}: move it before drawing a wall there")
        if bool(g.occupied[r, c]) == wall:
            self.message = f"({r}, {c}) is already {'a wall' if wall else 'free'}"
            self.update()
            return
        occ = g.occupied.copy()
        occ[r, c] = wall
        start, goal = self.start, self.goal
        self._set_map(g.replace(occupied=occ, start=start, goal=goal))
        self.start, self.goal = start, goal
        self.message = f"wall {'drawn' if wall else 'erased'} at ({r}, {c})"
        self.update()

    def step_through(self):
        """Open the step-through of the current map and query below the explorer.

        The search runs on the map as planned (its virtual cells blocked)
        with the explorer's diagonal policy and the ``algorithm`` control's
        algorithm; a soft cost is not part of it (only its hard zone).

        Returns
        -------
        ipywidgets.VBox or None
            The step widget (:func:`safenav.teaching.stepview.step_widget`),
            None when no search can run (the readout says why).
        """
        from ..teaching.searches import teaching_search
        from ..teaching.stepview import step_widget

        out, snap = self.controls["stepview"], self.snapshot
        out.outputs = ()
        if snap is None or snap.plan is None:
            self.message = "no step-through: " + (snap.note if snap is not None else "no setting")
            self.update()
            return None
        search = teaching_search(snap.grid, self.start, self.goal, diagonal=self.diagonal,
                                 algorithm=self.controls["algorithm"].value)
        box = step_widget(search)
        out.append_display_data(box)
        self.message = (f"step-through: {search.label}, {len(search.history())} picks"
                        + (" (hard zone only: the soft cost is not stepped)"
                           if snap.weights is not None else ""))
        self.update()
        self.stepview = box
        return box

    # ------------------------------------------------------------ redraw
    def _amount(self):
        c, res = self.controls, self.model.grid.resolution
        n = c["inflation"].value
        if c["shape"].value == "rings":
            c["inflation"].description = "layers"
            c["inflation_label"].value = f"{n} ring{'s' if n != 1 else ''}"
            return {"layers": n}
        c["inflation"].description = "radius cells"
        c["inflation_label"].value = (f"radius {n * res:.3g} m" if c["shape"].value == "disc"
                                      else f"cost to {n * res:.3g} m")
        return {"radius_cells": n}

    def update(self):
        """Plan with the current controls, update the artists and the readout."""
        import html

        c = self.controls
        try:
            self.snapshot = self.model.compute(
                shape=c["shape"].value, robot_radius_m=c["robot"].value, start=self.start,
                goal=self.goal, **self._amount())
        except InvalidQueryError as exc:
            self.snapshot = None
            self.message = f"{self.message}; {exc}" if self.message else str(exc)
        snap, res = self.snapshot, self.model.grid.resolution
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


def explorer(grid=None, *, start=None, goal=None, shape=None, layers=None, radius_m=None,
             radius_cells=None, robot_radius_m=None, diagonal=None, corner_cutting=None,
             interactive=True, amount=None):
    """The explorer: inflate, place start and goal, edit walls, read length and clearance, step through.

    Run it in JupyterLab or as a Voilà page.  A left click on the map does
    what the *click* toggle says: place the start or the goal, draw or erase
    a wall cell; a right click places the goal.  A refused click (the start
    on an obstacle, a wall on the goal) says so in the readout and changes
    nothing.  *Step through this query* opens the step-through of the
    current map and query (:func:`safenav.teaching.stepview.step_widget`).
    Every number is computed by the library
    (:class:`safenav.interactive.view.ExplorerModel`).

    Parameters
    ----------
    grid : Grid, optional
        Default: the paper's environment.
    start, goal : (int, int), optional
        Default: the map's own (or a pair drawn with seed 0 when it has none).
    shape : {"rings", "disc", "soft"}, optional
        Default ``"rings"`` with ``layers``, ``"disc"`` with a radius.
    layers : int, optional
        Rings of virtual obstacles (default 1).
    radius_m, radius_cells : float, optional
        The disc's (or soft cost's) radius in metres or cells; the slider
        moves in whole cells.
    robot_radius_m : float, optional
        Initial robot radius in metres; default one cell.
    diagonal : {"if_both_free", "if_one_free", "always", "never"}, optional
        As for :func:`safenav.astar` (``corner_cutting`` is its older name).
    interactive : bool
        ``False`` draws into an Output widget as an image instead of an
        ipympl canvas (no clicking; the coordinate boxes still work):
        ``.figure`` and ``.readout_text()`` are then what a plain cell shows.
    amount : int, optional
        Deprecated: ``layers`` (rings) or ``radius_cells`` (a disc).

    Returns
    -------
    Explorer
        Displays as its widget (``.widget``); ``.controls`` holds the parts.

    Examples
    --------
    >>> ex = explorer(layers=2)
    >>> ex.controls["inflation"].value, ex.snapshot.numbers["gap"]
    (2, 'B')
    >>> ex.controls["inflation"].value = 4
    >>> "no path" in ex.readout_text()
    True
    >>> explorer(radius_m=0.2).snapshot.label
    'r=0.2 m'
    """
    return Explorer(grid, start=start, goal=goal, shape=shape, layers=layers, radius_m=radius_m,
                    radius_cells=radius_cells, robot_radius_m=robot_radius_m, diagonal=diagonal,
                    corner_cutting=corner_cutting, interactive=interactive, amount=amount)
