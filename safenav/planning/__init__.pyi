"""Planning: the result of a search (Plan), the front doors astar / shortest_path / Planner, and the
largest inflation or robot that still leaves a path (bottleneck).
"""

from . import bottleneck, diagonal, plan, search
from .bottleneck import InflationLimit, RadiusLimit, bottleneck_values, max_safe_inflation, max_safe_radius
from .diagonal import DIAGONALS, diagonal_allowed
from .plan import Plan
from .search import Planner, astar, clear_caches, shortest_path

__all__ = [
    "DIAGONALS",
    "InflationLimit",
    "Plan",
    "Planner",
    "RadiusLimit",
    "astar",
    "bottleneck",
    "bottleneck_values",
    "clear_caches",
    "diagonal",
    "diagonal_allowed",
    "max_safe_inflation",
    "max_safe_radius",
    "plan",
    "search",
    "shortest_path",
]
