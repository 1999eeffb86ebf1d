"""The explorer's deprecated older views (removed in 0.4.0): each warns and names its replacement.

:func:`explore` (one static figure and one row of numbers; ``layers`` meant
rings or a disc's radius in cells depending on ``mode``),
:func:`inflation_explorer` (its slider) and :func:`explorer_figure` (one
setting of the explorer) are replaced by :func:`safenav.explorer`, whose
amounts are named by unit (``layers``, ``radius_m``, ``radius_cells``).
"""

from .._shared.checks import check_flag, check_number
from .._shared.deprecation import warn_moved
from ..errors import InvalidQueryError, check_choice
from ..maps.grid import require_grid
from ..maps.inflation import inflate
from .view import inflate_disc

__all__ = ["MODES", "explore", "explorer_figure", "inflation_explorer"]

#: How the old static view's value is turned into virtual obstacles (:func:`explore`).
MODES = {
    "rings": "square rings (Chebyshev layers, the paper)",
    "disc": "disc of radius = value x resolution (Euclidean)",
}
_REMOVAL = "0.4.0"


def explore(grid, layers, *, mode="rings", units="m", corner_cutting=False, ax=None):
    """Deprecated: use ``sn.explorer(grid, layers=k, interactive=False)`` (``.figure``, ``.numbers()``).

    Inflates ``grid`` by ``layers`` rings (``mode="rings"``) or a disc of
    ``layers`` cells (``mode="disc"``: the one amount meaning two units that
    the explorer's ``layers=`` / ``radius_cells=`` replace), plans, and
    draws.  Removed in 0.4.0.

    Returns
    -------
    (Figure, pandas.DataFrame)

    Examples
    --------
    >>> import warnings, safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]])
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     fig, numbers = explore(g, 0)
    >>> caught[0].category.__name__, round(float(numbers.loc["k=0", "length"]), 3)
    ('FutureWarning', 5.414)
    """
    warn_moved("safenav.explore", "safenav.explorer(grid, layers=k) or "
               "safenav.explorer(grid, radius_cells=r)", removal=_REMOVAL)
    return _explore(grid, layers, mode=mode, units=units, corner_cutting=corner_cutting, ax=ax)


def _explore(grid, layers, *, mode, units, corner_cutting, ax=None):
    from .. import plotting
    from ..paper.environment import not_searched, numbers_table, path_numbers
    from ..planning.search import astar

    check_choice(mode, tuple(MODES), "mode")
    require_grid(grid)
    if mode == "rings":
        inflated = inflate(grid, layers=layers)
        label = f"k={layers}"
    else:
        inflated = inflate_disc(grid, check_number(layers, "layers", low=0) * grid.resolution)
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
    """Deprecated: use ``sn.explorer(grid)``.  A slider over rings with the old static view.

    Returns
    -------
    ipywidgets.VBox
        ``box.update()`` redraws it; ``.children[-1]`` is the output area.

    Raises
    ------
    TypeError
        For a grid that is not a :class:`safenav.Grid`, or ``max_layers`` not a whole number.
    InvalidOptionError
        For a negative ``max_layers`` or unknown ``units``.

    Examples
    --------
    >>> import warnings
    >>> import matplotlib.pyplot as plt
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]], resolution=0.1)
    >>> with warnings.catch_warnings():  # deprecated: sn.explorer(grid) replaces it
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     box = inflation_explorer(g, max_layers=2)
    >>> slider = box.children[0].children[0]
    >>> slider.description, slider.max, len(box.children[-1].outputs)
    ('layers', 2, 2)
    >>> plt.close("all")
    """
    import ipywidgets as w

    warn_moved("safenav.inflation_explorer", "safenav.explorer(grid)", removal=_REMOVAL)
    require_grid(grid)
    max_layers = check_number(max_layers, "max_layers", low=0, integer=True)
    slider = w.IntSlider(value=min(1, max_layers), min=0, max=max_layers, step=1,
                         description="layers", continuous_update=False)
    toggle = w.ToggleButtons(options=[("rings", "rings"), ("disc", "disc")], value="rings",
                             description="shape", tooltips=[MODES["rings"], MODES["disc"]],
                             style={"button_width": "60px"})
    out = w.Output()

    def update(*_):
        fig, numbers = _explore(grid, slider.value, mode=toggle.value, units=units,
                                corner_cutting=False)
        out.outputs = ()
        out.append_display_data(fig)
        out.append_display_data(numbers.round(3))

    slider.observe(update, names="value")
    toggle.observe(update, names="value")
    box = w.VBox([w.HBox([slider, toggle]), out])
    box.update = update
    update()
    return box


def explorer_figure(grid=None, *, shape="rings", amount=1, robot_radius_m=None, start=None,
                    goal=None, show_classical=True, show_virtual=True, show_heat=False,
                    corner_cutting=False):
    """Deprecated: use ``sn.explorer(..., interactive=False)`` (``.figure``, ``.readout_text()``).

    ``amount`` is rings (``shape="rings"``) or cells of radius; the
    explorer names them ``layers=`` and ``radius_cells=``.  Removed in 0.4.0.

    Returns
    -------
    (matplotlib.figure.Figure, str)
        The figure and the readout text of the setting.

    Raises
    ------
    TypeError, InvalidOptionError, InvalidQueryError
        As for :func:`safenav.explorer`; a ``show_*`` flag that is not a bool is a TypeError.

    Examples
    --------
    >>> import warnings
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 0, -2]], resolution=0.1)
    >>> with warnings.catch_warnings():  # deprecated: sn.explorer(..., interactive=False) replaces it
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     fig, text = explorer_figure(g, amount=0)
    >>> len(fig.axes), text.splitlines()[1]
    (1, 'path found: length 5.41 cells = 0.54 m, 1.000 x the classical path (5.4 cells)')
    """
    from ..paper.environment import paper_grid
    from .view import ExplorerModel, ExplorerPlot

    warn_moved("safenav.interactive.explorer_figure", "safenav.explorer(..., interactive=False)"
               ".figure", removal=_REMOVAL)
    show_classical = check_flag(show_classical, "show_classical")
    show_virtual = check_flag(show_virtual, "show_virtual")
    show_heat = check_flag(show_heat, "show_heat")
    model = ExplorerModel(paper_grid() if grid is None else grid, corner_cutting=corner_cutting)
    amounts = {"layers": amount} if shape == "rings" else {"radius_cells": amount}
    snap = model.compute(shape=shape, robot_radius_m=robot_radius_m, start=start, goal=goal,
                         **amounts)
    view = ExplorerPlot()
    view.show(snap, model, show_classical=show_classical, show_virtual=show_virtual,
              show_heat=show_heat)
    return view.fig, snap.text()
