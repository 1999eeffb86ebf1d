"""Planning: the result of a search (Plan), the front doors astar / shortest_path / Planner, the
prepared search and its numba kernels, and the largest inflation that still leaves a path.
"""
from . import bottleneck, diagonal, plan, planning, search
from .bottleneck import (
    InflationLimit as InflationLimit,
)
from .bottleneck import (
    RadiusLimit as RadiusLimit,
)
from .bottleneck import (
    bottleneck_value as bottleneck_value,
)
from .bottleneck import (
    bottleneck_values as bottleneck_values,
)
from .bottleneck import (
    max_safe_inflation as max_safe_inflation,
)
from .bottleneck import (
    max_safe_radius as max_safe_radius,
)
from .diagonal import (
    DIAGONALS as DIAGONALS,
)
from .diagonal import (
    diagonal_allowed as diagonal_allowed,
)
from .plan import (
    EMPTY_PATH as EMPTY_PATH,
)
from .plan import (
    PAPER_COST_SCALE as PAPER_COST_SCALE,
)
from .plan import (
    Plan as Plan,
)
from .plan import (
    found_plan as found_plan,
)
from .search import (
    HEURISTICS as HEURISTICS,
)
from .search import (
    METHODS as METHODS,
)
from .search import (
    Planner as Planner,
)
from .search import (
    astar as astar,
)
from .search import (
    shortest_path as shortest_path,
)

__all__ = [
    "DIAGONALS",
    "EMPTY_PATH",
    "HEURISTICS",
    "METHODS",
    "PAPER_COST_SCALE",
    "InflationLimit",
    "Plan",
    "Planner",
    "RadiusLimit",
    "astar",
    "bottleneck",
    "bottleneck_value",
    "bottleneck_values",
    "diagonal",
    "diagonal_allowed",
    "found_plan",
    "max_safe_inflation",
    "max_safe_radius",
    "plan",
    "planning",
    "search",
    "shortest_path",
]
