"""The random-map study: one map's draw, settings and rows (maps), the sweep over many maps (run),
paired statistics and the verdict (stats), and its figures (plots).
"""
from . import maps, plots, run, stats
from .maps import (
    COLUMNS as COLUMNS,
)
from .maps import (
    chunk_rows as chunk_rows,
)
from .maps import (
    draw_map as draw_map,
)
from .maps import (
    map_rows as map_rows,
)
from .maps import (
    pcoll_column as pcoll_column,
)
from .maps import (
    settings as settings,
)
from .plots import (
    STUDY_FIGURES as STUDY_FIGURES,
)
from .plots import (
    figure_width as figure_width,
)
from .plots import (
    plot_collisions as plot_collisions,
)
from .plots import (
    plot_robots as plot_robots,
)
from .plots import (
    plot_sensitivity as plot_sensitivity,
)
from .plots import (
    plot_success as plot_success,
)
from .plots import (
    plot_tradeoff as plot_tradeoff,
)
from .run import (
    DEFAULT_STUDY as DEFAULT_STUDY,
)
from .run import (
    DEFAULT_STUDY_FILE as DEFAULT_STUDY_FILE,
)
from .run import (
    ROBOT_STUDY as ROBOT_STUDY,
)
from .run import (
    TABLES as TABLES,
)
from .run import (
    default_workers as default_workers,
)
from .run import (
    reproduce_tables as reproduce_tables,
)
from .run import (
    robot_study as robot_study,
)
from .run import (
    run_default_study as run_default_study,
)
from .run import (
    study_key as study_key,
)
from .run import (
    summarize as summarize,
)
from .run import (
    sweep as sweep,
)
from .stats import (
    PAIRED_METHODS as PAIRED_METHODS,
)
from .stats import (
    TARGET as TARGET,
)
from .stats import (
    paired_table as paired_table,
)
from .stats import (
    reduction as reduction,
)
from .stats import (
    robot_table as robot_table,
)
from .stats import (
    sensitivity_table as sensitivity_table,
)
from .stats import (
    verdict_sentence as verdict_sentence,
)

__all__ = [
    "COLUMNS",
    "DEFAULT_STUDY",
    "DEFAULT_STUDY_FILE",
    "PAIRED_METHODS",
    "ROBOT_STUDY",
    "STUDY_FIGURES",
    "TABLES",
    "TARGET",
    "chunk_rows",
    "default_workers",
    "draw_map",
    "figure_width",
    "map_rows",
    "maps",
    "paired_table",
    "pcoll_column",
    "plot_collisions",
    "plot_robots",
    "plot_sensitivity",
    "plot_success",
    "plot_tradeoff",
    "plots",
    "reduction",
    "reproduce_tables",
    "robot_study",
    "robot_table",
    "run",
    "run_default_study",
    "sensitivity_table",
    "settings",
    "stats",
    "study_key",
    "summarize",
    "sweep",
    "verdict_sentence",
]
