"""safenav: safe navigation of a mobile robot with A* and virtual obstacles.

A reproduction and extension of *Safe Navigation of Mobile Robot Using A*
Algorithm*: occupancy grids in the paper's 0/1/2/-1/-2 encoding, rings of
virtual obstacles around every real obstacle, an optimal 8-connected A*
compiled with numba, path clearance, map formats, and the study and figures
built on them.

The layout of the package follows the flow of data, low to high::

    errors, grid          the grid and its codes
    formats               map files in and out (Moving AI, ROS, images, text)
    inflation, costmap    virtual obstacles (hard rings) and soft costs
    search, _kernel, jps  the search: Planner / astar, the numba kernels
    stepwise              the paper's step-by-step A* (for teaching)
    metrics, robot        path length, clearance, collisions
    bottleneck            the largest inflation that still leaves a path
    generators, study     random maps and the sweep over them
    plotting, figures     figures, and the paper's figures
    widgets               ipywidgets front-ends

Names are imported lazily, so ``import safenav`` compiles nothing and does not
import matplotlib.

Examples
--------
>>> import safenav as sn
>>> grid = sn.Grid.from_codes([[-1, 0, 0, 0],
...                            [ 0, 1, 1, 0],
...                            [ 0, 0, 0, -2]])
>>> plan = sn.astar(grid)
>>> plan.found, round(plan.length, 4)
(True, 5.0)
"""

from importlib import import_module

__version__ = "0.1.0"

_EXPORTS = {
    # errors
    "SafenavError": "errors",
    "MapFormatError": "errors",
    "InvalidGridError": "errors",
    "InvalidQueryError": "errors",
    "MapTooLargeError": "errors",
    # grid
    "Grid": "grid",
    "FREE": "grid",
    "OBSTACLE": "grid",
    "VIRTUAL": "grid",
    "START": "grid",
    "GOAL": "grid",
    # formats
    "load_map": "formats",
    "save_map": "formats",
    "load_scenarios": "formats",
    "Scenario": "formats",
    # inflation and soft costs
    "inflate": "inflation",
    "obstacle_distance": "inflation",
    "soft_costmap": "costmap",
    "nav2_costs": "costmap",
    # search
    "astar": "search",
    "Planner": "search",
    "Plan": "search",
    "paper_astar": "stepwise",
    # metrics and robots
    "clearance": "metrics",
    "Clearance": "metrics",
    "path_length": "metrics",
    "DiscRobot": "robot",
    "collides": "robot",
    "collision_probability": "robot",
    "body_clearance": "robot",
    "wilson_interval": "robot",
    "max_safe_inflation": "bottleneck",
    "max_safe_radius": "bottleneck",
    "bottleneck_value": "bottleneck",
    # maps and the study
    "random_map": "generators",
    "random_queries": "generators",
    "sweep": "study",
    "summarize": "study",
    "run_default_study": "study",
    # plotting
    "plot_grid": "plotting",
    "save_figure": "plotting",
    "style": "plotting",
    # widgets
    "explore": "widgets",
    "inflation_explorer": "widgets",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'safenav' has no attribute {name!r}")
    value = getattr(import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
