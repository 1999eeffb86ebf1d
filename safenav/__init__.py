"""safenav: safe navigation of a mobile robot with A* and virtual obstacles.

A reproduction and extension of *Safe Navigation of Mobile Robot Using A*
Algorithm*: occupancy grids in the paper's 0/1/2/-1/-2 encoding, rings of
virtual obstacles around every real obstacle, an optimal 8-connected A*
compiled with numba, path clearance, map formats, and the study and figures
built on them.

The package is built in wings, each a subpackage that imports only the wings
below it (the layers are import-linter contracts in ``pyproject.toml``,
checked in CI)::

    cli                       the command line
    reproduce                 the main job (study tables, notebooks, figures)
    figures                   the paper's figures and the one writer of figures/
    interactive               the explorer (ipywidgets)
    study | teaching          the random-map study; step-through, lab checks, animation
    plotting | paper          plot functions; the paper's environment and tables
    safety                    clearance, round robots, collisions, Monte Carlo
    planning                  Plan, astar / shortest_path / Planner, kernels, bottleneck
    maps                      Grid, map files, inflation, soft costs, random maps
    _shared, errors           internals shared by the wings; the exceptions

The names below are loaded on first use (``lazy_loader`` with the stub
``__init__.pyi``), so ``import safenav`` compiles nothing and imports neither
numba nor matplotlib.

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

import lazy_loader as _lazy

from ._shared.deprecation import MovedModuleFinder as _MovedModuleFinder
from ._shared.deprecation import warn_moved as _warn_moved

__version__ = "0.3.0"

#: The version that removes the deprecated names below.
_REMOVAL = "0.4.0"

#: Modules of 0.2 that moved into the wings: old name -> new module.
_MOVED_MODULES = {
    "rng": "safenav._shared.rng",
    "paths": "safenav._shared.paths",
    "grid": "safenav.maps.grid",
    "formats": "safenav.maps.formats",
    "inflation": "safenav.maps.inflation",
    "costmap": "safenav.maps.costmap",
    "generators": "safenav.maps.generators",
    "plan": "safenav.planning.plan",
    "search": "safenav.planning.search",
    "bottleneck": "safenav.planning.bottleneck",
    "metrics": "safenav.safety.metrics",
    "robot": "safenav.safety.robot",
    "montecarlo": "safenav.safety.montecarlo",
    "stepwise": "safenav.teaching.stepwise",
    "animation": "safenav.teaching.animation",
    "study_maps": "safenav.study.maps",
    "study_stats": "safenav.study.stats",
    "study_plots": "safenav.study.plots",
    "explorer_view": "safenav.interactive.view",
    "widgets": "safenav.interactive.widgets",
}

#: Top-level names of 0.2 that now live only in their wing: old name -> new full name.
_MOVED_NAMES = {
    "FREE": "safenav.maps.FREE",
    "OBSTACLE": "safenav.maps.OBSTACLE",
    "VIRTUAL": "safenav.maps.VIRTUAL",
    "START": "safenav.maps.START_CODE",
    "GOAL": "safenav.maps.GOAL_CODE",
    "Scenario": "safenav.maps.Scenario",
    "nav2_costs": "safenav.maps.nav2_costs",
    "InflationLimit": "safenav.planning.InflationLimit",
    "RadiusLimit": "safenav.planning.RadiusLimit",
    "bottleneck_value": "safenav.planning.bottleneck_values",
    "bottleneck_values": "safenav.planning.bottleneck_values",
    "Clearance": "safenav.safety.Clearance",
    "CollisionEstimate": "safenav.safety.CollisionEstimate",
    "wilson_interval": "safenav.safety.wilson_interval",
    "explore": "safenav.interactive.explore",
    "inflation_explorer": "safenav.interactive.inflation_explorer",
    "run_default_study": "safenav.study.run_default_study",
    "summarize": "safenav.study.summarize",
    "sweep": "safenav.study.sweep",
    "animate_search": "safenav.teaching.animate_search",
    "save_animation": "safenav.teaching.save_animation",
    "PaperSearch": "safenav.teaching.PaperSearch",
    "paper_astar": "safenav.teaching.paper_astar",
    "paper_steps": "safenav.teaching.paper_steps",
}


def _resolve(full):
    module, _, attr = full.rpartition(".")
    return getattr(_importlib.import_module(module), attr)


_MovedModuleFinder.install({f"{__name__}.{k}": v for k, v in _MOVED_MODULES.items()}, removal=_REMOVAL)

_lazy_getattr, __dir__, __all__ = _lazy.attach_stub(__name__, __file__)


def __getattr__(name):
    moved = _MOVED_MODULES.get(name)
    if moved is not None:
        _warn_moved(f"safenav.{name}", moved, removal=_REMOVAL)
        return _importlib.import_module(moved)
    new = _MOVED_NAMES.get(name)
    if new is not None:
        if name == "bottleneck_value":  # one value: the many-query pass, for one pair
            _warn_moved("safenav.bottleneck_value", "safenav.planning.bottleneck_values(grid, [(start, goal)])[0]",
                        removal=_REMOVAL)
            return _importlib.import_module("safenav.planning.bottleneck").bottleneck_value
        _warn_moved(f"safenav.{name}", new, removal=_REMOVAL)
        return _resolve(new)
    return _lazy_getattr(name)
