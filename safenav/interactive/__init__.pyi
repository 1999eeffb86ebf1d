"""Interactive front ends (ipywidgets): the explorer's model and figure (view) and its widgets
(widgets).
"""

from . import legacy, view, widgets
from .view import (
    FIGSIZE,
    SHAPES,
    ExplorerModel,
    ExplorerPlot,
    Snapshot,
    axes_rect,
    inflate_disc,
    inflation_amount,
    inflation_limit,
)
from .widgets import CLICK_MODES, MAP_FAMILIES, MODES, Explorer, explore, explorer, explorer_figure, inflation_explorer

__all__ = [
    "CLICK_MODES",
    "FIGSIZE",
    "MAP_FAMILIES",
    "MODES",
    "SHAPES",
    "Explorer",
    "ExplorerModel",
    "ExplorerPlot",
    "Snapshot",
    "axes_rect",
    "explore",
    "explorer",
    "explorer_figure",
    "inflate_disc",
    "inflation_amount",
    "inflation_explorer",
    "inflation_limit",
    "legacy",
    "view",
    "widgets",
]
