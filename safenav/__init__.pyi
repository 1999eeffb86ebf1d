"""The public face of safenav: the names a user calls (``import safenav as sn``)."""

from . import cli, errors, figures, interactive, maps, paper, planning, plotting, reproduce, safety, study, teaching
from .errors import (
    InvalidGridError as InvalidGridError,
)
from .errors import (
    InvalidOptionError as InvalidOptionError,
)
from .errors import (
    InvalidQueryError as InvalidQueryError,
)
from .errors import (
    MapFormatError as MapFormatError,
)
from .errors import (
    MapTooLargeError as MapTooLargeError,
)
from .errors import (
    SafenavError as SafenavError,
)
from .interactive.widgets import (
    explore as explore,
)
from .interactive.widgets import (
    explorer as explorer,
)
from .interactive.widgets import (
    inflation_explorer as inflation_explorer,
)
from .maps.costmap import (
    nav2_costs as nav2_costs,
)
from .maps.costmap import (
    soft_costmap as soft_costmap,
)
from .maps.formats import (
    Scenario as Scenario,
)
from .maps.formats import (
    load_map as load_map,
)
from .maps.formats import (
    load_scenarios as load_scenarios,
)
from .maps.formats import (
    save_map as save_map,
)
from .maps.generators import (
    random_map as random_map,
)
from .maps.generators import (
    random_queries as random_queries,
)
from .maps.grid import (
    FREE as FREE,
)
from .maps.grid import (
    GOAL as GOAL,
)
from .maps.grid import (
    OBSTACLE as OBSTACLE,
)
from .maps.grid import (
    START as START,
)
from .maps.grid import (
    VIRTUAL as VIRTUAL,
)
from .maps.grid import (
    Grid as Grid,
)
from .maps.inflation import (
    inflate as inflate,
)
from .maps.inflation import (
    obstacle_distance as obstacle_distance,
)
from .maps.inflation import (
    obstacle_square_distance as obstacle_square_distance,
)
from .planning.bottleneck import (
    InflationLimit as InflationLimit,
)
from .planning.bottleneck import (
    RadiusLimit as RadiusLimit,
)
from .planning.bottleneck import (
    bottleneck_value as bottleneck_value,
)
from .planning.bottleneck import (
    bottleneck_values as bottleneck_values,
)
from .planning.bottleneck import (
    max_safe_inflation as max_safe_inflation,
)
from .planning.bottleneck import (
    max_safe_radius as max_safe_radius,
)
from .planning.plan import (
    Plan as Plan,
)
from .planning.search import (
    Planner as Planner,
)
from .planning.search import (
    astar as astar,
)
from .planning.search import (
    shortest_path as shortest_path,
)
from .plotting import (
    plot_grid as plot_grid,
)
from .plotting import (
    save_figure as save_figure,
)
from .plotting import (
    style as style,
)
from .safety.metrics import (
    Clearance as Clearance,
)
from .safety.metrics import (
    clearance as clearance,
)
from .safety.metrics import (
    path_length as path_length,
)
from .safety.robot import (
    CollisionEstimate as CollisionEstimate,
)
from .safety.robot import (
    DiscRobot as DiscRobot,
)
from .safety.robot import (
    body_clearance as body_clearance,
)
from .safety.robot import (
    collides as collides,
)
from .safety.robot import (
    collision_probability as collision_probability,
)
from .safety.robot import (
    wilson_interval as wilson_interval,
)
from .study.run import (
    run_default_study as run_default_study,
)
from .study.run import (
    summarize as summarize,
)
from .study.run import (
    sweep as sweep,
)
from .teaching.animation import (
    animate_search as animate_search,
)
from .teaching.animation import (
    save_animation as save_animation,
)
from .teaching.stepwise import (
    PaperSearch as PaperSearch,
)
from .teaching.stepwise import (
    paper_astar as paper_astar,
)
from .teaching.stepwise import (
    paper_steps as paper_steps,
)

__version__: str
__all__ = [
    "FREE",
    "GOAL",
    "OBSTACLE",
    "START",
    "VIRTUAL",
    "Clearance",
    "CollisionEstimate",
    "DiscRobot",
    "Grid",
    "InflationLimit",
    "InvalidGridError",
    "InvalidOptionError",
    "InvalidQueryError",
    "MapFormatError",
    "MapTooLargeError",
    "PaperSearch",
    "Plan",
    "Planner",
    "RadiusLimit",
    "SafenavError",
    "Scenario",
    "__version__",
    "animate_search",
    "astar",
    "body_clearance",
    "bottleneck_value",
    "bottleneck_values",
    "clearance",
    "cli",
    "collides",
    "collision_probability",
    "errors",
    "explore",
    "explorer",
    "figures",
    "inflate",
    "inflation_explorer",
    "interactive",
    "load_map",
    "load_scenarios",
    "maps",
    "max_safe_inflation",
    "max_safe_radius",
    "nav2_costs",
    "obstacle_distance",
    "obstacle_square_distance",
    "paper",
    "paper_astar",
    "paper_steps",
    "path_length",
    "planning",
    "plot_grid",
    "plotting",
    "random_map",
    "random_queries",
    "reproduce",
    "run_default_study",
    "safety",
    "save_animation",
    "save_figure",
    "save_map",
    "shortest_path",
    "soft_costmap",
    "study",
    "style",
    "summarize",
    "sweep",
    "teaching",
    "wilson_interval",
]
