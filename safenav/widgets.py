"""Interactive front-ends (ipywidgets) for exploring inflation.

:func:`explore` is a plain function (one figure and one row of numbers for a
number of rings); :func:`inflation_explorer` wraps it in a slider.  The
notebooks call :func:`explore` in a plain cell, so the code path behind the
widget is executed and checked even where widgets are not rendered.
ipywidgets is imported only when a widget is built.
"""

from .errors import InvalidQueryError
from .inflation import inflate

__all__ = ["MODES", "explore", "inflation_explorer"]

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
    from . import plotting
    from .paper import not_searched, numbers_table, path_numbers
    from .search import astar

    if mode not in MODES:
        raise ValueError(f"mode must be one of {tuple(MODES)}, got {mode!r}")
    if mode == "rings":
        inflated = inflate(grid, layers=layers)
        label = f"k={layers}"
    else:
        inflated = inflate(grid, radius=layers * grid.resolution, metric="euclidean")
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
