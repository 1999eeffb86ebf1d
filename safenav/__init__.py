"""safenav: safe navigation of a mobile robot with A* and virtual obstacles.

A reproduction and extension of *Safe Navigation of Mobile Robot Using A*
Algorithm*: occupancy grids in the paper's 0/1/2/-1/-2 encoding, rings of
virtual obstacles around every real obstacle, an optimal 8-connected A*
compiled with numba, path clearance, map formats, and the study and figures
built on them.

The layout of the package follows the flow of data, low to high::

    errors, rng, grid         the exceptions, seeded generators, the grid and its codes
    formats                   map files in and out (Moving AI, ROS, images, text)
    inflation, costmap        virtual obstacles (hard rings) and soft costs
    plan, search              the result of a search; astar / shortest_path / Planner
    _prepared                 what a search keeps of a map between queries (private)
    _kernel, _jps, _escape    the numba kernels behind search (private)
    _openlist, _moves         their shared open list and move tables (private)
    stepwise                  the paper's step-by-step A* (for teaching)
    teaching, animation       lab feedback checks; the animated search
    metrics, robot            path length, clearance, collisions
    montecarlo                compiled robot geometry and the Monte Carlo of the study
    bottleneck                the largest inflation that still leaves a path
    generators, paper         random maps; the paper's environment and tables
    study, study_maps         the random-map study; one map's draw, settings and rows
    study_stats               paired statistics and the verdict
    study_plots               the study's figures
    plotting, figures         plot functions; the paper's figures and their writer
    widgets, explorer_view    ipywidgets front-ends; the explorer's model and figure
    paths, reproduce, cli     where files live; the main job; the command line

Names are imported lazily, so ``import safenav`` compiles nothing and does not
import matplotlib.  The submodules named above (``sn.paper``, ``sn.paths``,
``sn.figures``, ...) are attributes too, loaded on first use.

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

import importlib as _importlib

__version__ = "0.2.0"

_EXPORTS = {
    # errors
    "SafenavError": "errors",
    "MapFormatError": "errors",
    "InvalidGridError": "errors",
    "InvalidQueryError": "errors",
    "MapTooLargeError": "errors",
    "InvalidOptionError": "errors",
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
    "shortest_path": "search",
    "Planner": "search",
    "Plan": "plan",
    "paper_astar": "stepwise",
    "PaperSearch": "stepwise",
    "paper_steps": "stepwise",
    # metrics and robots
    "clearance": "metrics",
    "Clearance": "metrics",
    "path_length": "metrics",
    "DiscRobot": "robot",
    "collides": "robot",
    "collision_probability": "robot",
    "CollisionEstimate": "robot",
    "body_clearance": "robot",
    "wilson_interval": "robot",
    "max_safe_inflation": "bottleneck",
    "max_safe_radius": "bottleneck",
    "bottleneck_value": "bottleneck",
    "bottleneck_values": "bottleneck",
    "InflationLimit": "bottleneck",
    "RadiusLimit": "bottleneck",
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
    # teaching: the animated search
    "animate_search": "animation",
    "save_animation": "animation",
    "explorer": "widgets",
}

#: Public submodules, reachable as attributes (``sn.paper``) and loaded on first use.
_SUBMODULES = ("errors", "grid", "formats", "inflation", "costmap", "plan", "search", "stepwise",
               "metrics", "robot", "bottleneck", "generators", "paper", "study", "study_plots",
               "plotting", "figures", "widgets", "explorer_view", "paths", "reproduce", "cli",
               "teaching", "animation", "study_stats", "rng", "montecarlo", "study_maps")

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name):
    if name in _SUBMODULES:
        value = _importlib.import_module(f".{name}", __name__)
    else:
        module = _EXPORTS.get(name)
        if module is None:
            raise AttributeError(f"module 'safenav' has no attribute {name!r}")
        value = getattr(_importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted((set(globals()) | set(__all__) | set(_SUBMODULES)) - {"_importlib"})
