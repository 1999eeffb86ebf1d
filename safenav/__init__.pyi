"""The public face of safenav: the names a user calls (``import safenav as sn``)."""

from . import cli, errors, figures, interactive, maps, paper, planning, plotting, reproduce, safety, study, teaching
from .errors import (
    InvalidGridError as InvalidGridError,
    InvalidOptionError as InvalidOptionError,
    InvalidQueryError as InvalidQueryError,
    MapFormatError as MapFormatError,
    MapTooLargeError as MapTooLargeError,
    SafenavError as SafenavError,
)
from .interactive.widgets import (
    explore as explore,
    explorer as explorer,
    inflation_explorer as inflation_explorer,
)
from .maps.costmap import (
    nav2_costs as nav2_costs,
    soft_costmap as soft_costmap,
)
from .maps.formats import (
    Scenario as Scenario,
    load_map as load_map,
    load_scenarios as load_scenarios,
    save_map as save_map,
)
from .maps.generators import (
    random_map as random_map,
    random_queries as random_queries,
)
from .maps.grid import (
    FREE as FREE,
    GOAL as GOAL,
    Grid as Grid,
    OBSTACLE as OBSTACLE,
    START as START,
    VIRTUAL as VIRTUAL,
)
from .maps.inflation import (
    inflate as inflate,
    obstacle_distance as obstacle_distance,
)
from .planning.bottleneck import (
    InflationLimit as InflationLimit,
    RadiusLimit as RadiusLimit,
    bottleneck_value as bottleneck_value,
    bottleneck_values as bottleneck_values,
    max_safe_inflation as max_safe_inflation,
    max_safe_radius as max_safe_radius,
)
from .planning.plan import (
    Plan as Plan,
)
from .planning.search import (
    Planner as Planner,
    astar as astar,
    shortest_path as shortest_path,
)
from .plotting import (
    plot_grid as plot_grid,
    save_figure as save_figure,
    style as style,
)
from .safety.metrics import (
    Clearance as Clearance,
    clearance as clearance,
    path_length as path_length,
)
from .safety.robot import (
    CollisionEstimate as CollisionEstimate,
    DiscRobot as DiscRobot,
    body_clearance as body_clearance,
    collides as collides,
    collision_probability as collision_probability,
    wilson_interval as wilson_interval,
)
from .study.run import (
    run_default_study as run_default_study,
    summarize as summarize,
    sweep as sweep,
)
from .teaching.animation import (
    animate_search as animate_search,
    save_animation as save_animation,
)
from .teaching.stepwise import (
    PaperSearch as PaperSearch,
    paper_astar as paper_astar,
    paper_steps as paper_steps,
)

__version__: str
__all__ = [
    "Clearance",
    "CollisionEstimate",
    "DiscRobot",
    "FREE",
    "GOAL",
    "Grid",
    "InflationLimit",
    "InvalidGridError",
    "InvalidOptionError",
    "InvalidQueryError",
    "MapFormatError",
    "MapTooLargeError",
    "OBSTACLE",
    "PaperSearch",
    "Plan",
    "Planner",
    "RadiusLimit",
    "START",
    "SafenavError",
    "Scenario",
    "VIRTUAL",
    "animate_search",
    "astar",
    "body_clearance",
    "bottleneck_value",
    "bottleneck_values",
    "clearance",
    "collides",
    "collision_probability",
    "explore",
    "explorer",
    "inflate",
    "inflation_explorer",
    "load_map",
    "load_scenarios",
    "max_safe_inflation",
    "max_safe_radius",
    "nav2_costs",
    "obstacle_distance",
    "paper_astar",
    "paper_steps",
    "path_length",
    "plot_grid",
    "random_map",
    "random_queries",
    "run_default_study",
    "save_animation",
    "save_figure",
    "save_map",
    "shortest_path",
    "soft_costmap",
    "style",
    "summarize",
    "sweep",
    "wilson_interval",
    "__version__",
    "cli",
    "errors",
    "figures",
    "interactive",
    "maps",
    "paper",
    "planning",
    "plotting",
    "reproduce",
    "safety",
    "study",
    "teaching",
]
