"""The public face of safenav: the names a user calls (``import safenav as sn``); the wings hold the rest."""

from . import cli, errors, figures, interactive, maps, paper, planning, plotting, reproduce, safety, study, teaching
from .errors import (
    InvalidGridError,
    InvalidOptionError,
    InvalidQueryError,
    MapFormatError,
    MapTooLargeError,
    SafenavError,
)
from .interactive.widgets import explorer
from .maps.costmap import soft_costmap
from .maps.formats import load_map, load_scenarios, save_map
from .maps.generators import random_map, random_queries
from .maps.grid import Grid
from .maps.inflation import inflate, obstacle_distance
from .planning.bottleneck import max_safe_inflation, max_safe_radius
from .planning.plan import Plan
from .planning.search import Planner, astar, clear_caches, shortest_path
from .plotting import plot_grid, save_figure, style
from .safety.metrics import clearance, path_length
from .safety.robot import DiscRobot, body_clearance, collides, collision_probability

__version__: str
__all__ = [
    "DiscRobot",
    "Grid",
    "InvalidGridError",
    "InvalidOptionError",
    "InvalidQueryError",
    "MapFormatError",
    "MapTooLargeError",
    "Plan",
    "Planner",
    "SafenavError",
    "__version__",
    "astar",
    "body_clearance",
    "clear_caches",
    "clearance",
    "cli",
    "collides",
    "collision_probability",
    "errors",
    "explorer",
    "figures",
    "inflate",
    "interactive",
    "load_map",
    "load_scenarios",
    "maps",
    "max_safe_inflation",
    "max_safe_radius",
    "obstacle_distance",
    "paper",
    "path_length",
    "planning",
    "plot_grid",
    "plotting",
    "random_map",
    "random_queries",
    "reproduce",
    "safety",
    "save_figure",
    "save_map",
    "shortest_path",
    "soft_costmap",
    "study",
    "style",
    "teaching",
]
