"""Maps: the occupancy grid and its codes, map files in and out, virtual obstacles (hard rings) and
soft costs, random maps.
"""

from . import costmap, formats, generators, grid, inflation
from .costmap import nav2_costs, soft_costmap
from .formats import Scenario, load_map, load_scenarios, save_map, save_scenarios
from .generators import free_region, random_map, random_queries
from .grid import FREE, GOAL_CODE, OBSTACLE, START_CODE, VIRTUAL, Grid
from .inflation import inflate, obstacle_distance, obstacle_square_distance

__all__ = [
    "FREE",
    "GOAL_CODE",
    "OBSTACLE",
    "START_CODE",
    "VIRTUAL",
    "Grid",
    "Scenario",
    "costmap",
    "formats",
    "free_region",
    "generators",
    "grid",
    "inflate",
    "inflation",
    "load_map",
    "load_scenarios",
    "nav2_costs",
    "obstacle_distance",
    "obstacle_square_distance",
    "random_map",
    "random_queries",
    "save_map",
    "save_scenarios",
    "soft_costmap",
]
