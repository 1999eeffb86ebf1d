"""Maps: the occupancy grid and its codes, map files in and out, virtual obstacles (hard rings) and
soft costs, random maps.
"""
from . import maps, costmap, generators, grid, inflation, formats
from .costmap import (
    INSCRIBED as INSCRIBED,
    LETHAL as LETHAL,
    MAX_NON_OBSTACLE as MAX_NON_OBSTACLE,
    nav2_costs as nav2_costs,
    soft_costmap as soft_costmap,
)
from .generators import (
    SHAPES as SHAPES,
    free_region as free_region,
    random_map as random_map,
    random_queries as random_queries,
)
from .grid import (
    CODES as CODES,
    FREE as FREE,
    GOAL as GOAL,
    Grid as Grid,
    OBSTACLE as OBSTACLE,
    RESOLUTION_RANGE as RESOLUTION_RANGE,
    START as START,
    VIRTUAL as VIRTUAL,
    check_resolution as check_resolution,
    check_size as check_size,
    require_grid as require_grid,
)
from .inflation import (
    METRICS as METRICS,
    check_metric as check_metric,
    inflate as inflate,
    obstacle_distance as obstacle_distance,
    radius_to_cells as radius_to_cells,
)
from .formats import (
    MAX_CELLS as MAX_CELLS,
    SUFFIXES as SUFFIXES,
    Scenario as Scenario,
    load_map as load_map,
    load_scenarios as load_scenarios,
    save_map as save_map,
    save_scenarios as save_scenarios,
)

__all__ = [
    "costmap",
    "formats",
    "generators",
    "grid",
    "inflation",
    "maps",
    "CODES",
    "FREE",
    "GOAL",
    "Grid",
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
    "Scenario",
    "VIRTUAL",
    "check_metric",
    "check_resolution",
    "check_size",
    "free_region",
    "inflate",
    "load_map",
    "load_scenarios",
    "nav2_costs",
    "obstacle_distance",
    "radius_to_cells",
    "random_map",
    "random_queries",
    "require_grid",
    "save_map",
    "save_scenarios",
    "soft_costmap",
]
