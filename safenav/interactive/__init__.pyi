"""Interactive front ends (ipywidgets): the explorer's model and figure (view) and its widgets
(widgets).
"""
from . import interactive, legacy, view, widgets
from .view import (
    FIGSIZE as FIGSIZE,
)
from .view import (
    SHAPES as SHAPES,
)
from .view import (
    ExplorerModel as ExplorerModel,
)
from .view import (
    ExplorerPlot as ExplorerPlot,
)
from .view import (
    Snapshot as Snapshot,
)
from .view import (
    axes_rect as axes_rect,
)
from .view import (
    inflate_disc as inflate_disc,
)
from .view import (
    inflation_amount as inflation_amount,
)
from .view import (
    inflation_limit as inflation_limit,
)
from .widgets import (
    CLICK_MODES as CLICK_MODES,
)
from .widgets import (
    MAP_FAMILIES as MAP_FAMILIES,
)
from .widgets import (
    MODES as MODES,
)
from .widgets import (
    Explorer as Explorer,
)
from .widgets import (
    explore as explore,
)
from .widgets import (
    explorer as explorer,
)
from .widgets import (
    explorer_figure as explorer_figure,
)
from .widgets import (
    inflation_explorer as inflation_explorer,
)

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
    "interactive",
    "legacy",
    "view",
    "widgets",
]
