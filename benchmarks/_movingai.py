"""Moving AI maps and scenarios for the benchmarks (not part of safenav's API).

Maps and scenario rows are read with ``safenav.load_map`` and
``safenav.load_scenarios`` (a broken loader fails here loudly, never falls
back to another parser).
"""

import os
from collections import namedtuple
from pathlib import Path

__all__ = ["Scen", "load_suite", "movingai_dir", "shared_dir"]

#: One scenario row: start and goal as (row, col).
Scen = namedtuple("Scen", "bucket start goal optimal_length")


def shared_dir():
    """``$SAFENAV_SHARED_DIR`` or ``<repo>/../shared``."""
    env = os.environ.get("SAFENAV_SHARED_DIR")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[2] / "shared"


def movingai_dir():
    """The Moving AI directory, or None when it is absent."""
    d = shared_dir() / "movingai"
    return d if d.is_dir() and any(d.glob("*/*.map.scen")) else None


def load_suite(directory=None):
    """``[(category, map_name, Grid, [Scen, ...]), ...]`` for every map in the suite."""
    import safenav as sn

    directory = Path(directory) if directory is not None else movingai_dir()
    if directory is None:
        return []
    suite = []
    for scen_path in sorted(directory.glob("*/*.map.scen")):
        map_path = scen_path.with_name(scen_path.name[: -len(".scen")])
        grid = sn.load_map(map_path)
        scens = [Scen(s.bucket, tuple(s.start), tuple(s.goal), s.optimal_length)
                 for s in sn.load_scenarios(scen_path)]
        suite.append((scen_path.parent.name, map_path.name, grid, scens))
    return suite
