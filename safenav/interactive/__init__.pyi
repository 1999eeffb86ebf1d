"""Interactive front ends (ipywidgets): the explorer's model and figure (view) and its widgets
(widgets).
"""
from . import interactive, view, widgets
from .view import (
    ExplorerModel as ExplorerModel,
    ExplorerPlot as ExplorerPlot,
    FIGSIZE as FIGSIZE,
    SHAPES as SHAPES,
    Snapshot as Snapshot,
    axes_rect as axes_rect,
    inflate_disc as inflate_disc,
    inflation_limit as inflation_limit,
)
from .widgets import (
    Explorer as Explorer,
    MAP_FAMILIES as MAP_FAMILIES,
    MODES as MODES,
    explore as explore,
    explorer as explorer,
    explorer_figure as explorer_figure,
    inflation_explorer as inflation_explorer,
)

__all__ = [
    "interactive",
    "view",
    "widgets",
    "Explorer",
    "ExplorerModel",
    "ExplorerPlot",
    "FIGSIZE",
    "MAP_FAMILIES",
    "MODES",
    "SHAPES",
    "Snapshot",
    "axes_rect",
    "explore",
    "explorer",
    "explorer_figure",
    "inflate_disc",
    "inflation_explorer",
    "inflation_limit",
]
