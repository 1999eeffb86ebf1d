"""The safety-method study: its design (config), map families (families), planners (methods), noise
models (noise), one map's rows (compute), running and writing it (execute), its outcomes and
comparisons (outcomes) and its figures (plots); the former random-map sweep (maps, run, stats,
legacy_plots) is deprecated.
"""
from . import (
    compute,
    config,
    execute,
    families,
    legacy_plots,
    maps,
    methods,
    noise,
    outcomes,
    plots,
    run,
    stats,
    study,
)
from .config import (
    DEFAULT_CONFIG as DEFAULT_CONFIG,
)
from .config import (
    MapFamily as MapFamily,
)
from .config import (
    StudyConfig as StudyConfig,
)
from .execute import (
    STUDY_TABLES as STUDY_TABLES,
)
from .execute import (
    read_study as read_study,
)
from .execute import (
    run_study as run_study,
)
from .execute import (
    write_study as write_study,
)
from .families import (
    building_map as building_map,
)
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
from .methods import (
    voronoi_field as voronoi_field,
)
from .methods import (
    widest_shortest_path as widest_shortest_path,
)
from .noise import (
    heading_noise_deg as heading_noise_deg,
)
from .outcomes import (
    compare_table as compare_table,
)
from .outcomes import (
    outcome_table as outcome_table,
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
    "study",
    "study_key",
    "summarize",
    "sweep",
    "verdict_sentence",
    "voronoi_field",
    "widest_shortest_path",
    "write_study",
]
