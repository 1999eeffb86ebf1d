"""The random-map study: one map's draw, settings and rows (maps), the sweep over many maps (run),
paired statistics and the verdict (stats), and its figures (plots).
"""

from . import compute, config, execute, families, legacy_plots, maps, methods, noise, outcomes, plots, run, stats
from .config import (
    DEFAULT_CONFIG,
    MapFamily,
    StudyConfig,
)
from .execute import (
    STUDY_TABLES,
    read_study,
    read_table,
    run_study,
    write_study,
)
from .families import (
    building_map,
)
from .maps import (
    COLUMNS,
    chunk_rows,
    draw_map,
    map_rows,
    pcoll_column,
    settings,
)
from .methods import (
    voronoi_field,
    widest_shortest_path,
)
from .noise import (
    heading_noise_deg,
)
from .outcomes import (
    compare_table,
    outcome_table,
)
from .plots import (
    STUDY_FIGURES,
    figure_width,
    plot_collisions,
    plot_robots,
    plot_sensitivity,
    plot_success,
    plot_tradeoff,
)
from .run import (
    DEFAULT_STUDY,
    DEFAULT_STUDY_FILE,
    ROBOT_STUDY,
    TABLES,
    default_workers,
    reproduce_tables,
    robot_study,
    run_default_study,
    study_key,
    summarize,
    sweep,
)
from .stats import (
    PAIRED_METHODS,
    TARGET,
    paired_table,
    reduction,
    robot_table,
    sensitivity_table,
    verdict_sentence,
)

__all__ = [
    "COLUMNS",
    "DEFAULT_CONFIG",
    "DEFAULT_STUDY",
    "DEFAULT_STUDY_FILE",
    "PAIRED_METHODS",
    "ROBOT_STUDY",
    "STUDY_FIGURES",
    "STUDY_TABLES",
    "TABLES",
    "TARGET",
    "MapFamily",
    "StudyConfig",
    "building_map",
    "chunk_rows",
    "compare_table",
    "compute",
    "config",
    "default_workers",
    "draw_map",
    "execute",
    "families",
    "figure_width",
    "heading_noise_deg",
    "legacy_plots",
    "map_rows",
    "maps",
    "methods",
    "noise",
    "outcome_table",
    "outcomes",
    "paired_table",
    "pcoll_column",
    "plot_collisions",
    "plot_robots",
    "plot_sensitivity",
    "plot_success",
    "plot_tradeoff",
    "plots",
    "read_study",
    "read_table",
    "reduction",
    "reproduce_tables",
    "robot_study",
    "robot_table",
    "run",
    "run_default_study",
    "run_study",
    "sensitivity_table",
    "settings",
    "stats",
    "study_key",
    "summarize",
    "sweep",
    "verdict_sentence",
    "voronoi_field",
    "widest_shortest_path",
    "write_study",
]
