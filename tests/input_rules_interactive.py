"""The input rules of safenav.interactive: one bad-type and one bad-value call per public callable.

Read by tests/test_input_rules.py (same format as its TABLE).  Every call is refused before a
figure, a widget or a canvas is made.
"""

import warnings

from matplotlib.figure import Figure

import safenav as sn
from safenav import interactive

G = sn.Grid.from_codes([[-1, 0, 0, 0],
                        [0, 1, 1, 0],
                        [0, 0, 0, -2]], resolution=0.1)
RESULT = "a result type: made by the library, not validated"


def _legacy(call):
    """``call()`` with its deprecation warning silenced (the test config turns warnings into errors)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)
        return call()


def _used_figure():
    fig = Figure()
    fig.subplots()
    return fig


#: qualified name -> (bad-type call, bad-value call), or a reason string.
TABLE = {
    "safenav.interactive.widgets.Explorer": (
        lambda: interactive.Explorer(G, robot_radius_m="0.1", interactive=False),
        lambda: interactive.Explorer(G, robot_radius_m=-0.1, interactive=False)),
    "safenav.interactive.widgets.explorer": (lambda: interactive.explorer(G.codes()),
                                             lambda: interactive.explorer(G, shape="oval")),
    "safenav.interactive.view.ExplorerModel": (lambda: interactive.ExplorerModel(G.codes()),
                                               lambda: interactive.ExplorerModel(G, diagonal="sometimes")),
    "safenav.interactive.view.ExplorerPlot": (lambda: interactive.ExplorerPlot("figure"),
                                              lambda: interactive.ExplorerPlot(_used_figure())),
    "safenav.interactive.view.Snapshot": RESULT,
    "safenav.interactive.view.axes_rect": (lambda: interactive.axes_rect("ab"),
                                           lambda: interactive.axes_rect((0, 5))),
    "safenav.interactive.view.inflate_disc": (lambda: interactive.inflate_disc(G, "0.1"),
                                              lambda: interactive.inflate_disc(G, -0.1)),
    "safenav.interactive.view.inflation_amount": (lambda: interactive.inflation_amount(None, layers=2),
                                                  lambda: interactive.inflation_amount(0.0, radius_cells=3)),
    "safenav.interactive.view.inflation_limit": (lambda: interactive.inflation_limit(G.codes(), (0, 0), (2, 3)),
                                                 lambda: interactive.inflation_limit(G, (0, 0), (9, 9))),
    "safenav.interactive.legacy.explore": (lambda: _legacy(lambda: interactive.explore(G, "1", mode="disc")),
                                           lambda: _legacy(lambda: interactive.explore(G, 0, mode="oval"))),
    "safenav.interactive.legacy.explorer_figure": (
        lambda: _legacy(lambda: interactive.explorer_figure(G, show_heat="yes")),
        lambda: _legacy(lambda: interactive.explorer_figure(G, shape="oval"))),
    "safenav.interactive.legacy.inflation_explorer": (
        lambda: _legacy(lambda: interactive.inflation_explorer(G, max_layers="6")),
        lambda: _legacy(lambda: interactive.inflation_explorer(G, max_layers=-1))),
}
