"""Teaching: the paper's step-by-step A* (stepwise), lab feedback checks (checks), and the animated
search (animation).
"""
from . import animation, checks, checks_disc, checks_maps, course, feedback, stepwise, teaching
from .animation import (
    CLOSED as CLOSED,
)
from .animation import (
    CLOSED_COLOR as CLOSED_COLOR,
)
from .animation import (
    CURRENT_COLOR as CURRENT_COLOR,
)
from .animation import (
    FREE as FREE,
)
from .animation import (
    OBSTACLE as OBSTACLE,
)
from .animation import (
    OPEN as OPEN,
)
from .animation import (
    OPEN_COLOR as OPEN_COLOR,
)
from .animation import (
    VIRTUAL as VIRTUAL,
)
from .animation import (
    SearchAnimation as SearchAnimation,
)
from .animation import (
    SearchHistory as SearchHistory,
)
from .animation import (
    animate_search as animate_search,
)
from .animation import (
    save_animation as save_animation,
)
from .animation import (
    search_history as search_history,
)
from .checks import (
    HEURISTIC_QUERY as HEURISTIC_QUERY,
)
from .checks import (
    LAB_COSTS_MAP as LAB_COSTS_MAP,
)
from .checks import (
    LAB_HEURISTIC_MAP as LAB_HEURISTIC_MAP,
)
from .checks import (
    admissibility as admissibility,
)
from .checks import (
    check_admissibility as check_admissibility,
)
from .checks import (
    check_admissible as check_admissible,
)
from .checks import (
    check_costs as check_costs,
)
from .checks import (
    check_extra_cost as check_extra_cost,
)
from .checks import (
    check_heuristic as check_heuristic,
)
from .checks import (
    check_path_cost as check_path_cost,
)
from .checks import (
    check_step_cost as check_step_cost,
)
from .checks import (
    check_value as check_value,
)
from .checks import (
    compare_heuristics as compare_heuristics,
)
from .checks import (
    lab_grid as lab_grid,
)
from .checks import (
    reference_heuristic as reference_heuristic,
)
from .checks import (
    true_remaining_cost as true_remaining_cost,
)
from .checks_disc import (
    LAB_RADII_M as LAB_RADII_M,
)
from .checks_disc import (
    check_disc_cspace as check_disc_cspace,
)
from .checks_disc import (
    check_disc_lengths as check_disc_lengths,
)
from .checks_disc import (
    check_safe_k as check_safe_k,
)
from .checks_disc import (
    check_wasted_cells as check_wasted_cells,
)
from .checks_disc import (
    ring_disc_table as ring_disc_table,
)
from .checks_maps import (
    check_corner_rule as check_corner_rule,
)
from .checks_maps import (
    check_inflation as check_inflation,
)
from .checks_maps import (
    check_max_layers as check_max_layers,
)
from .checks_maps import (
    check_robot_radius as check_robot_radius,
)
from .checks_maps import (
    check_tradeoff as check_tradeoff,
)
from .checks_maps import (
    tradeoff_table as tradeoff_table,
)
from .course import (
    autograde_class as autograde_class,
)
from .course import (
    lab_version as lab_version,
)
from .course import (
    write_sources as write_sources,
)
from .feedback import (
    MISCONCEPTIONS as MISCONCEPTIONS,
)
from .feedback import (
    FeedbackError as FeedbackError,
)
from .feedback import (
    feedback_codes as feedback_codes,
)
from .stepwise import (
    DIAG as DIAG,
)
from .stepwise import (
    HEURISTICS as HEURISTICS,
)
from .stepwise import (
    NEIGHBOURS as NEIGHBOURS,
)
from .stepwise import (
    UNIT as UNIT,
)
from .stepwise import (
    OpenEntry as OpenEntry,
)
from .stepwise import (
    PaperResult as PaperResult,
)
from .stepwise import (
    PaperSearch as PaperSearch,
)
from .stepwise import (
    Step as Step,
)
from .stepwise import (
    backtrack as backtrack,
)
from .stepwise import (
    check_against_astar as check_against_astar,
)
from .stepwise import (
    paper_astar as paper_astar,
)
from .stepwise import (
    paper_steps as paper_steps,
)

__all__ = [
    "CLOSED",
    "CLOSED_COLOR",
    "CURRENT_COLOR",
    "DIAG",
    "FREE",
    "HEURISTICS",
    "HEURISTIC_QUERY",
    "LAB_COSTS_MAP",
    "LAB_HEURISTIC_MAP",
    "LAB_RADII_M",
    "MISCONCEPTIONS",
    "NEIGHBOURS",
    "OBSTACLE",
    "OPEN",
    "OPEN_COLOR",
    "UNIT",
    "VIRTUAL",
    "FeedbackError",
    "OpenEntry",
    "PaperResult",
    "PaperSearch",
    "SearchAnimation",
    "SearchHistory",
    "Step",
    "admissibility",
    "animate_search",
    "animation",
    "autograde_class",
    "backtrack",
    "check_admissibility",
    "check_admissible",
    "check_against_astar",
    "check_corner_rule",
    "check_costs",
    "check_disc_cspace",
    "check_disc_lengths",
    "check_extra_cost",
    "check_heuristic",
    "check_inflation",
    "check_max_layers",
    "check_path_cost",
    "check_robot_radius",
    "check_safe_k",
    "check_step_cost",
    "check_tradeoff",
    "check_value",
    "check_wasted_cells",
    "checks",
    "checks_disc",
    "checks_maps",
    "compare_heuristics",
    "course",
    "feedback",
    "feedback_codes",
    "lab_grid",
    "lab_version",
    "paper_astar",
    "paper_steps",
    "reference_heuristic",
    "ring_disc_table",
    "save_animation",
    "search_history",
    "stepwise",
    "teaching",
    "tradeoff_table",
    "true_remaining_cost",
    "write_sources",
]
