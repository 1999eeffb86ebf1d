"""Planning: the result of a search (Plan), the front doors astar / shortest_path / Planner, the
prepared search and its numba kernels, and the largest inflation that still leaves a path.
"""
from . import planning, bottleneck, plan, search
from .bottleneck import (
    InflationLimit as InflationLimit,
    RadiusLimit as RadiusLimit,
    bottleneck_value as bottleneck_value,
    bottleneck_values as bottleneck_values,
    max_safe_inflation as max_safe_inflation,
    max_safe_radius as max_safe_radius,
)
from .plan import (
    EMPTY_PATH as EMPTY_PATH,
    PAPER_COST_SCALE as PAPER_COST_SCALE,
    Plan as Plan,
    found_plan as found_plan,
)
from .search import (
    HEURISTICS as HEURISTICS,
    METHODS as METHODS,
    Planner as Planner,
    astar as astar,
    shortest_path as shortest_path,
)

__all__ = [
    "bottleneck",
    "plan",
    "planning",
    "search",
    "EMPTY_PATH",
    "HEURISTICS",
    "InflationLimit",
    "METHODS",
    "PAPER_COST_SCALE",
    "Plan",
    "Planner",
    "RadiusLimit",
    "astar",
    "bottleneck_value",
    "bottleneck_values",
    "found_plan",
    "max_safe_inflation",
    "max_safe_radius",
    "shortest_path",
]
