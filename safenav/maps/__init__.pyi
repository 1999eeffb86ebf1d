"""Maps: the occupancy grid and its codes, map files in and out, virtual obstacles (hard rings) and
soft costs, random maps.
"""
from . import costmap, formats, generators, grid, inflation, maps
from .costmap import (
    INSCRIBED as INSCRIBED,
)
from .costmap import (
    LETHAL as LETHAL,
)
from .costmap import (
    MAX_NON_OBSTACLE as MAX_NON_OBSTACLE,
)
from .costmap import (
    nav2_costs as nav2_costs,
)
from .costmap import (
    soft_costmap as soft_costmap,
)
from .formats import (
    MAX_CELLS as MAX_CELLS,
)
from .formats import (
    SUFFIXES as SUFFIXES,
)
from .formats import (
    Scenario as Scenario,
)
from .formats import (
    load_map as load_map,
)
from .formats import (
    load_scenarios as load_scenarios,
)
from .formats import (
    save_map as save_map,
)
from .formats import (
    save_scenarios as save_scenarios,
)
from .generators import (
    SHAPES as SHAPES,
)
from .generators import (
    free_region as free_region,
)
from .generators import (
    random_map as random_map,
)
from .generators import (
    random_queries as random_queries,
)
from .grid import (
    CODES as CODES,
)
from .grid import (
    FREE as FREE,
)
from .grid import (
    GOAL as GOAL,
)
from .grid import (
    OBSTACLE as OBSTACLE,
)
from .grid import (
    RESOLUTION_RANGE as RESOLUTION_RANGE,
)
from .grid import (
    START as START,
)
from .grid import (
    VIRTUAL as VIRTUAL,
)
from .grid import (
    Grid as Grid,
)
from .grid import (
    check_resolution as check_resolution,
)
from .grid import (
    check_size as check_size,
)
from .grid import (
    require_grid as require_grid,
)
from .inflation import (
    METRICS as METRICS,
)
from .inflation import (
    check_metric as check_metric,
)
from .inflation import (
    inflate as inflate,
)
from .inflation import (
    obstacle_distance as obstacle_distance,
)
from .inflation import (
    obstacle_square_distance as obstacle_square_distance,
)
from .inflation import (
    radius_to_cells as radius_to_cells,
)

__all__ = [
    "CODES",
    "FREE",
    "GOAL",
    "INSCRIBED",
    "LETHAL",
    "MAX_CELLS",
    "MAX_NON_OBSTACLE",
    "METRICS",
    "OBSTACLE",
    "RESOLUTION_RANGE",
    "SHAPES",
    "START",
    "SUFFIXES",
    "VIRTUAL",
    "Grid",
    "Scenario",
    "check_metric",
    "check_resolution",
    "check_size",
    "costmap",
    "formats",
    "free_region",
    "generators",
    "grid",
    "inflate",
    "inflation",
    "load_map",
    "load_scenarios",
    "maps",
    "nav2_costs",
    "obstacle_distance",
    "obstacle_square_distance",
    "radius_to_cells",
    "random_map",
    "random_queries",
    "require_grid",
    "save_map",
    "save_scenarios",
    "soft_costmap",
]
