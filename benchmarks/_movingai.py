"""Moving AI maps and scenarios for the benchmarks (not part of safenav's API).

Uses ``safenav.load_map`` / ``safenav.load_scenarios`` when the formats
package provides them, else a tiny private parser (passable ``.``, ``G``,
``S``; everything else blocked; x is the column and y the row).
"""

import os
from collections import namedtuple
from pathlib import Path

import numpy as np

__all__ = ["shared_dir", "movingai_dir", "load_suite", "Scen"]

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


def _parse_map(path):
    lines = Path(path).read_bytes().split(b"\n")
    lines = [ln.rstrip(b"\r") for ln in lines]
    height = width = None
    i = 0
    while i < len(lines):
        words = lines[i].split()
        i += 1
        if words and words[0].lower() == b"height":
            height = int(words[1])
        elif words and words[0].lower() == b"width":
            width = int(words[1])
        elif words and words[0].lower() == b"map":
            break
    rows = [ln for ln in lines[i:i + height]]
    chars = np.frombuffer(b"".join(rows), dtype=np.uint8).reshape(height, width)
    passable = np.isin(chars, np.frombuffer(b".GS", dtype=np.uint8))
    return ~passable


def _parse_scen(path):
    out = []
    for line in Path(path).read_text().splitlines()[1:]:
        f = line.split("\t") if "\t" in line else line.split()
        if len(f) != 9:
            continue
        out.append(Scen(int(f[0]), (int(f[5]), int(f[4])), (int(f[7]), int(f[6])), float(f[8])))
    return out


def load_suite(directory=None):
    """``[(category, map_name, Grid, [Scen, ...]), ...]`` for every map in the suite."""
    import safenav as sn

    directory = Path(directory) if directory is not None else movingai_dir()
    if directory is None:
        return []
    try:
        load_map, load_scen = sn.load_map, sn.load_scenarios
    except (AttributeError, ImportError):
        load_map = load_scen = None
    suite = []
    for scen_path in sorted(directory.glob("*/*.map.scen")):
        map_path = scen_path.with_name(scen_path.name[: -len(".scen")])
        grid = scens = None
        if load_map is not None:
            try:
                grid = load_map(map_path)
                scens = [Scen(s.bucket, tuple(s.start), tuple(s.goal), s.optimal_length)
                         for s in load_scen(scen_path)]
            except Exception:  # the loader is still being written: fall back
                grid = scens = None
        if grid is None:
            grid = sn.Grid(_parse_map(map_path), name=map_path.name)
            scens = _parse_scen(scen_path)
        suite.append((scen_path.parent.name, map_path.name, grid, scens))
    return suite
