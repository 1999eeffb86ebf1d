"""The paper's environment, its queries and the tables behind its figures."""
from . import environment
from .environment import (
    GAPS as GAPS,
)
from .environment import (
    GOAL as GOAL,
)
from .environment import (
    PAPER_FIG2 as PAPER_FIG2,
)
from .environment import (
    RESOLUTION as RESOLUTION,
)
from .environment import (
    SECOND_QUERY as SECOND_QUERY,
)
from .environment import (
    START as START,
)
from .environment import (
    WALL_COLS as WALL_COLS,
)
from .environment import (
    best_clearance as best_clearance,
)
from .environment import (
    comparison as comparison,
)
from .environment import (
    gap_table as gap_table,
)
from .environment import (
    layer_table as layer_table,
)
from .environment import (
    not_searched as not_searched,
)
from .environment import (
    numbers_table as numbers_table,
)
from .environment import (
    paper_env_text as paper_env_text,
)
from .environment import (
    paper_environment as paper_environment,
)
from .environment import (
    paper_grid as paper_grid,
)
from .environment import (
    path_numbers as path_numbers,
)
from .environment import (
    plan_with_rings as plan_with_rings,
)
from .environment import (
    route_of as route_of,
)

__all__ = [
    "GAPS",
    "GOAL",
    "PAPER_FIG2",
    "RESOLUTION",
    "SECOND_QUERY",
    "START",
    "WALL_COLS",
    "best_clearance",
    "comparison",
    "environment",
    "gap_table",
    "layer_table",
    "not_searched",
    "numbers_table",
    "paper_env_text",
    "paper_environment",
    "paper_grid",
    "path_numbers",
    "plan_with_rings",
    "route_of",
]
