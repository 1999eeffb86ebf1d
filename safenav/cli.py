"""The command line: ``safenav {plan,figures,reproduce}`` (also ``python -m safenav``).

Every user error (a bad argument, a missing or malformed file, a query on an
obstacle) is reported as ONE line on stderr, ``safenav <command>: error:
...``, with exit status 2; arguments are checked before any work is done.
Exit status 1 means the command ran but failed its purpose (no path, a
robot that collides, a notebook that raised).

Examples
--------
::

    safenav plan safenav/paper/data/paper_env.txt --layers 2 --out k2.png
    safenav plan 8room_000.map --scenario 8room_000.map.scen --row 100 --layers 0
    safenav plan office.yaml --radius-m 0.3 --start 12,40 --goal 80,7 --path-out path.csv
    safenav plan office.yaml --robot-radius-m 0.2 --start-m -1.5,0.4 --goal-m 2.0,-0.3
    safenav figures --format pdf,svg --dpi 600 --out my_figures
    safenav reproduce
"""

import argparse
import csv
import json
import math
import re
import sys
from pathlib import Path

__all__ = [
    "FIGURE_SUFFIXES",
    "PATH_SUFFIXES",
    "CommandLineError",
    "build_parser",
    "cli_words",
    "main",
    "write_figures",
]

#: Suffixes ``plan --out`` writes (no suffix: both ``.pdf`` and ``.png``).
FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
#: Suffixes ``plan --path-out`` writes.
PATH_SUFFIXES = (".csv", ".json")
_FIGURE_FORMATS = ("pdf", "png", "svg")
_WIDTHS = ("single", "double")


class CommandLineError(Exception):
    """A user error on the command line: shown as one line, exit status 2.

    ``prog`` is the command it belongs to (``"safenav plan"``), if known.
    """

    def __init__(self, message, *, prog=None):
        super().__init__(message)
        self.prog = prog


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (no usage block) and exit 2."""

    def error(self, message):
        raise CommandLineError(f"{message} (see '{self.prog} --help')", prog=self.prog)


# --------------------------------------------------------------- argument types
def _cell(text):
    try:
        r, c = (int(v) for v in text.replace(" ", "").split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected ROW,COL (two integers), got {text!r}") from None
    return (r, c)


def _point(text):
    try:
        x, y = (float(v) for v in text.replace(" ", "").split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y (two numbers of metres), got {text!r}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise argparse.ArgumentTypeError(f"expected X,Y (two finite numbers of metres), got {text!r}")
    return (x, y)


def _number(kind, *, low=0.0, inclusive=False, what="a number"):
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        ok = math.isfinite(value) and (value >= low if inclusive else value > low)
        if not ok:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return value

    parse.__name__ = kind.__name__
    return parse


_count = _number(int, inclusive=True, what="a whole number >= 0")
_positive_int = _number(int, what="a whole number > 0")
_positive = _number(float, what="a finite number > 0")
_non_negative = _number(float, inclusive=True, what="a finite number >= 0")


def _width(text):
    if text in _WIDTHS:
        return text
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected single, double or a width in inches > 0, got {text!r}")
    return value


def _formats(text):
    names = tuple(t.strip().lower() for t in text.split(",") if t.strip())
    bad = [n for n in names if n not in _FIGURE_FORMATS]
    if not names or bad:
        raise argparse.ArgumentTypeError(
            f"expected a comma-separated list of {', '.join(_FIGURE_FORMATS)}, got {text!r}")
    return tuple(dict.fromkeys(names))


def _map_suffixes():
    from safenav.maps.formats import SUFFIXES

    return SUFFIXES


# --------------------------------------------------------------------- parser
def _figures_description():
    """What ``safenav figures`` writes, read from :mod:`safenav.figures` itself."""
    from safenav import figures

    names = list(figures.FIGURES)
    paper = f"the paper's figures ({names[0]} ... {names[-1]}, safenav.figures.FIGURES)" if names else ""
    study = ""
    if hasattr(figures, "study_figures"):
        study = ", the study's figures (safenav.figures.study_figures)"
    return (f"Write what safenav.figures.write_all makes: {paper}{study}; by default as PDF "
            "and PNG, with the tables behind them (CSV), into figures/ in the current folder (into "
            "DIR with --out DIR). Only 'safenav reproduce' rewrites the checkout.")


def build_parser():
    """The argument parser of ``safenav`` (errors raise :class:`CommandLineError`)."""
    p = _Parser(prog="safenav", description="Safe navigation with A* and virtual obstacles: "
                "plan on a map, write the paper's figures, or reproduce everything.")
    from safenav import __version__

    p.add_argument("--version", action="version", version=f"safenav {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="{plan,figures,reproduce}")

    suffixes = ", ".join(_map_suffixes())
    q = sub.add_parser(
        "plan", help="plan a path on a map file; print it, draw it, save it",
        description="Plan a path on a map file with virtual obstacles (rings) around its "
        "real obstacles, print what was found, and write a figure (and the path).",
        epilog="Exit status: 0 a path was found, 1 no path (or the robot collides), 2 a "
        "user error (one line on stderr).  A negative-looking cell is fine: --start -3,5 "
        "(the grid then says it is outside).")
    q.add_argument("map", type=Path, help=f"the map file; suffixes: {suffixes}")
    where = q.add_argument_group("query (default: the map's -1 start and -2 goal cells)")
    where.add_argument("--start", type=_cell, metavar="ROW,COL", help="start cell")
    where.add_argument("--goal", type=_cell, metavar="ROW,COL", help="goal cell")
    where.add_argument("--start-m", type=_point, metavar="X,Y",
                       help="start as a world point in metres (the map's ROS frame: origin = lower-left "
                       "corner, y up)")
    where.add_argument("--goal-m", type=_point, metavar="X,Y", help="goal as a world point in metres")
    where.add_argument("--scenario", type=Path, metavar="FILE",
                       help="a Moving AI .scen file; with --row, plan that row (its x,y are "
                       "converted to row,col; its optimal length is shown beside the result)")
    where.add_argument("--row", type=_count, metavar="N",
                       help="the scenario row, counted from 0 (line N+2 of the file)")
    rings = q.add_argument_group("virtual obstacles (give at most one; default --layers 1, or with "
                                 "--robot-radius-m the robot's configuration space)")
    rings.add_argument("--layers", type=_count, metavar="K",
                       help="K square rings around every real obstacle (the paper's; 0 = classical A*)")
    rings.add_argument("--radius-m", type=_positive, metavar="R",
                       help="Euclidean inflation: every free cell whose centre is within R metres "
                       "of an obstacle centre")
    how = q.add_argument_group("planner and robot")
    how.add_argument("--method", choices=("auto", "astar", "jps"), default="auto",
                     help="auto (default: jump point search where it is valid; the same optimal "
                     "length), astar (the paper's planner) or jps")
    how.add_argument("--on-virtual", choices=("raise", "escape"), default="raise",
                     help="a start or goal inside the rings: refuse (default) or let the path "
                     "leave/enter through them")
    how.add_argument("--resolution", type=_positive, metavar="M",
                     help="metres per cell (overrides the map's own)")
    how.add_argument("--robot-radius-m", type=_non_negative, metavar="R",
                     help="a round robot of radius R metres: without --layers/--radius-m, plan on its "
                     "configuration space (every cell where the robot would touch an obstacle is "
                     "virtual: the path never collides); with them, check the path (body clearance, "
                     "collision; exit status 1 if it collides)")
    out = q.add_argument_group("output")
    out.add_argument("--out", type=Path, metavar="FILE",
                     help="figure file: " + ", ".join(FIGURE_SUFFIXES) + " (no suffix: both .pdf "
                     "and .png); default <map>_k<K>.png (<map>_r<R>m.png with --radius-m) in the "
                     "current folder")
    out.add_argument("--no-figure", action="store_true", help="do not draw a figure")
    out.add_argument("--path-out", type=Path, metavar="FILE",
                     help="write the path: .csv (row, col, x_m, y_m: world metres in the map's frame, "
                     "s_m: metres along the path) or .json (the same and the result's numbers)")

    f = sub.add_parser("figures", help="write the paper's figures and their tables")
    plain_help = f.format_help

    def figures_help():        # imports matplotlib: only when the help is asked for
        f.description = _figures_description()
        return plain_help()

    f.format_help = figures_help
    f.add_argument("--width", type=_width, metavar="single|double|INCHES",
                   help="figure width: a single or double journal column, or inches")
    f.add_argument("--format", dest="formats", type=_formats, metavar="pdf,svg,png",
                   help="file formats (default pdf,png)")
    f.add_argument("--dpi", type=_positive_int, metavar="N", help="raster resolution (default 300)")
    f.add_argument("--out", type=Path, metavar="DIR",
                   help="folder to write into (default figures/ in the current folder; created if "
                   "only its last part is missing)")
    f.add_argument("--only", metavar="NAME[,NAME]",
                   help="write only these figures: fig1 ... fig9, or file stems (fig6_one_ring_safe, "
                   "study_pareto, ...)")
    f.add_argument("--style", metavar="STYLE",
                   help="safenav (default, the house style), a matplotlib style name (ggplot, ...) "
                   "or a .mplstyle file")

    r = sub.add_parser("reproduce", help="recompute the study, execute the notebooks, write the figures",
                       description="Recompute the study's tables (where safenav.study provides "
                       "reproduce_tables), execute notebooks/NN_*.ipynb and then notebooks/labs/NN_*.ipynb "
                       "in order in place, then "
                       "write every figure and table (as 'safenav figures') into the checkout's "
                       "figures/ and data/. The one command that rewrites the source checkout; it "
                       "refuses to run outside one.")
    r.add_argument("--timeout", type=_positive, default=600, metavar="S",
                   help="seconds allowed per notebook cell (default 600)")
    r.add_argument("--no-study", action="store_true",
                   help="keep the committed study tables (do not recompute them)")
    r.add_argument("--no-figures", action="store_true", help="do not write the figures at the end")
    r.add_argument("--no-progress", action="store_true", help="no progress bars")
    return p


def _join_negative_cells(argv):
    """``--start -3,5`` -> ``--start=-3,5`` (argparse takes ``-3,5`` for an option)."""
    out = list(argv)
    i = 0
    while i < len(out) - 1:
        if out[i] in ("--start", "--goal", "--start-m", "--goal-m") and re.match(r"^-\.?\d", out[i + 1]):
            out[i:i + 2] = [f"{out[i]}={out[i + 1]}"]
        i += 1
    return out


# ---------------------------------------------------------------- vocabulary
_KEYWORDS = (
    (re.compile(r"fewer layers, a smaller radius"), "fewer --layers, a smaller --radius-m"),
    (re.compile(r"on_virtual\s*=\s*['\"]escape['\"]"), "--on-virtual escape"),
    (re.compile(r"on_virtual\s*=\s*['\"]raise['\"]"), "--on-virtual raise"),
    (re.compile(r"\brobot_radius_m\s*="), "--robot-radius-m "),
    (re.compile(r"\bradius_m\s*="), "--radius-m "),
    (re.compile(r"\blayers\s*=\s*"), "--layers "),
    (re.compile(r"\bresolution\s*=\s*"), "--resolution "),
    (re.compile(r"\bmethod\s*=\s*"), "--method "),
)


def cli_words(message):
    """A library message in command-line words: ``on_virtual='escape'`` -> ``--on-virtual escape``.

    Examples
    --------
    >>> cli_words("Use fewer layers, or on_virtual='escape'.")
    'Use fewer layers, or --on-virtual escape.'
    """
    for pattern, words in _KEYWORDS:
        message = pattern.sub(words, message)
    return message


def write_figures(directory, **options):
    """``safenav.figures.write_all(directory, **options)``, options left at ``None`` not passed."""
    from safenav.figures import write_all

    return write_all(directory, **{k: v for k, v in options.items() if v is not None})


# ------------------------------------------------------------------ checking
def _check_plan_args(a):
    """Every check that needs no file contents, before any work."""
    if a.layers is not None and a.radius_m is not None:
        raise CommandLineError("give --layers or --radius-m, not both")
    if a.row is not None and a.scenario is None:
        raise CommandLineError("--row needs --scenario FILE")
    if a.scenario is not None:
        if a.row is None:
            raise CommandLineError("--scenario needs --row N (the scenario row, from 0)")
        if any(v is not None for v in (a.start, a.goal, a.start_m, a.goal_m)):
            raise CommandLineError("give --scenario/--row or --start/--goal, not both")
        if not a.scenario.is_file():
            raise CommandLineError(f"--scenario {a.scenario}: file not found")
    for what in ("start", "goal"):
        if getattr(a, what) is not None and getattr(a, f"{what}_m") is not None:
            raise CommandLineError(f"give --{what} ROW,COL or --{what}-m X,Y, not both")
    suffixes = _map_suffixes()
    if a.map.suffix.lower() not in suffixes:
        got = f"suffix {a.map.suffix!r}" if a.map.suffix else "no suffix"
        raise CommandLineError(f"map {a.map}: unknown format ({got}); expected one of {', '.join(suffixes)}")
    if a.map.is_dir():
        raise CommandLineError(f"map {a.map}: is a folder, not a map file")
    if not a.map.is_file():
        raise CommandLineError(f"map {a.map}: file not found")
    if a.no_figure and a.out is not None:
        raise CommandLineError("give --out or --no-figure, not both")
    from safenav._shared.output import check_output_path

    if a.out is not None and a.out.suffix and a.out.suffix.lower() not in FIGURE_SUFFIXES:
        raise CommandLineError(f"--out {a.out}: unknown figure format {a.out.suffix!r}; expected "
                               f"{', '.join(FIGURE_SUFFIXES)} or no suffix (both .pdf and .png)")
    if a.path_out is not None and a.path_out.suffix.lower() not in PATH_SUFFIXES:
        raise CommandLineError(f"--path-out {a.path_out}: expected a {' or '.join(PATH_SUFFIXES)} file")
    if a.out is not None:
        check_output_path(a.out, suffixes=FIGURE_SUFFIXES, allow_no_suffix=True, what="--out")
    if a.path_out is not None:
        check_output_path(a.path_out, suffixes=PATH_SUFFIXES, what="--path-out")


def _scenario_query(a, grid):
    import safenav as sn

    rows = sn.load_scenarios(a.scenario)
    if a.row >= len(rows):
        raise CommandLineError(f"--row {a.row}: {a.scenario.name} has {len(rows)} rows (0..{len(rows) - 1})")
    s = rows[a.row]
    if Path(s.map).name != a.map.name:
        raise CommandLineError(f"{a.scenario.name} row {a.row} is for map {Path(s.map).name}, "
                               f"not {a.map.name}")
    if (s.height, s.width) != grid.shape:
        raise CommandLineError(f"{a.scenario.name} row {a.row} is for a {s.width} x {s.height} (width x "
                               f"height) map; {a.map.name} is {grid.shape[1]} x {grid.shape[0]}")
    return s


# ------------------------------------------------------------------- plan
def _rings_text(a):
    if getattr(a, "cspace", False):
        return f"configuration space of a robot of radius {a.robot_radius_m:g} m"
    if a.radius_m is not None:
        return f"Euclidean inflation {a.radius_m:g} m"
    return f"{a.layers} ring{'' if a.layers == 1 else 's'}"


def _cells(value):
    return f"{value:.4g} cell{'' if value == 1 else 's'}"


def _no_path_text(a, grid, start, goal, inflated):
    """Why there is no path, and what would open one."""
    import safenav as sn

    if not inflated.virtual.any():
        return "no path: the real obstacles separate start and goal (no virtual obstacles were added)"
    if a.cspace:
        fits = _largest_robot_m(grid, start, goal)
        if fits is None:
            return "no path, even for a point robot: the real obstacles separate start and goal"
        return (f"no path: a robot of radius {a.robot_radius_m:g} m cannot get from start to goal (a "
                f"passage narrower than its diameter); robots of radius below {fits:.4g} m can "
                "(a smaller --robot-radius-m)")
    if a.radius_m is not None:
        crit = sn.max_safe_radius(grid, start, goal).radius_m
        if crit is None or crit <= 0:
            return "no path, even without virtual obstacles: the real obstacles separate start and goal"
        return (f"no path: the Euclidean inflation of {a.radius_m:g} m closes every way from start to "
                f"goal; any --radius-m below {crit:.4g} leaves one (--layers 0: none)")
    k = sn.max_safe_inflation(grid, start, goal).layers
    if k is None:
        return "no path, even without virtual obstacles: the real obstacles separate start and goal"
    verb = "closes" if a.layers == 1 else "close"
    text = (f"no path: the {_rings_text(a)} of virtual obstacles {verb} every way from start to goal "
            f"(a door or corridor narrower than the rings); --layers {k} is the most that leaves one")
    if a.on_virtual == "escape" and (inflated.virtual[start] or inflated.virtual[goal]):
        text += " without entering the rings at the start or goal (which --on-virtual escape may cross)"
    return text


def _largest_robot_m(grid, start, goal):
    """Metres: robots of a smaller radius have a collision-free way (None: not even a point)."""
    import safenav as sn

    d = sn.maps.obstacle_square_distance(grid)
    t = sn.planning.bottleneck_values(grid, [(start, goal)], metric="euclidean", distance=d)[0]
    return None if t <= 0 else t * grid.resolution


def _safe_inflation(r_cells, resolution):
    """``(radius_m, layers)``: inflations that block every cell of the robot's configuration space.

    A cell whose centre is within ``r`` cells of an obstacle *square* is within
    ``r + sqrt(2) / 2`` of that square's centre and ``r + 1/2`` king moves of it, so
    these block a superset of the configuration space: plans on them never collide.
    """
    reach = r_cells + 1e-9
    radius_m = math.ceil((reach + math.sqrt(0.5)) * resolution * 1e4) / 1e4
    return radius_m, math.floor(reach + 0.5)


def _write_path(path_out, grid, plan, a, scenario):
    import numpy as np

    cells = plan.path.astype(int)
    d = np.diff(cells, axis=0)
    steps = np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))]) * grid.resolution
    steps = steps[:len(cells)].tolist()
    xy = plan.xy.tolist()
    if path_out.suffix.lower() == ".csv":
        with path_out.open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(["row", "col", "x_m", "y_m", "s_m"])
            for (r, c), (x, y), s in zip(cells.tolist(), xy, steps, strict=True):
                w.writerow([r, c, f"{x:.6f}", f"{y:.6f}", f"{s:.6f}"])
        return path_out
    doc = {"map": a.map.name, "resolution_m": grid.resolution, "origin": list(grid.origin),
           "start": list(plan.start), "goal": list(plan.goal),
           "start_m": list(grid.to_world(*plan.start)), "goal_m": list(grid.to_world(*plan.goal)),
           "found": plan.found, "method": plan.method,
           "layers": a.layers, "radius_m": a.radius_m, "robot_radius_m": a.robot_radius_m,
           "configuration_space": a.cspace,
           "length_cells": plan.length if plan.found else None,
           "length_m": plan.length_m if plan.found else None,
           "optimal_length_cells": scenario.optimal_length if scenario else None,
           "cells": cells.tolist(), "xy_m": [[round(x, 6), round(y, 6)] for x, y in xy],
           "s_m": [round(s, 6) for s in steps]}
    path_out.write_text(json.dumps(doc) + "\n", encoding="utf-8")
    return path_out


def _plan(a, say):
    import safenav as sn

    _check_plan_args(a)
    a.cspace = a.layers is None and a.radius_m is None and a.robot_radius_m is not None
    if a.layers is None and a.radius_m is None and not a.cspace:
        a.layers = 1
    grid = sn.load_map(a.map, resolution=a.resolution)
    scenario = None
    if a.scenario is not None:
        scenario = _scenario_query(a, grid)
        a.start, a.goal = scenario.start, scenario.goal
    for what in ("start", "goal"):
        point = getattr(a, f"{what}_m")
        if point is not None:
            try:
                setattr(a, what, grid.to_cell(*point))
            except sn.InvalidQueryError as exc:
                raise CommandLineError(f"--{what}-m {point[0]:g},{point[1]:g}: {exc}") from None
    for what, flag, cell, code in (("start", "--start", a.start, -1), ("goal", "--goal", a.goal, -2)):
        if cell is None and getattr(grid, what) is None:
            scenario = " or --scenario FILE --row N" if a.map.suffix.lower() == ".map" else ""
            raise CommandLineError(f"{a.map.name} has no {what} cell (code {code}): "
                                   f"pass {flag} ROW,COL (or {flag}-m X,Y){scenario}")
    start = grid.check_endpoint(a.start if a.start is not None else grid.start, "start")
    goal = grid.check_endpoint(a.goal if a.goal is not None else grid.goal, "goal")
    grid = grid.with_endpoints(start, goal)
    notes = []
    if a.cspace:
        import warnings

        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", UserWarning)
            inflated = sn.inflate(grid, robot_radius_m=a.robot_radius_m)
        notes = [str(w.message) for w in caught if issubclass(w.category, UserWarning)]
    elif a.radius_m is not None:
        inflated = sn.inflate(grid, radius_m=a.radius_m, metric="euclidean")
    else:
        inflated = sn.inflate(grid, layers=a.layers)
    plan = sn.shortest_path(inflated, start, goal, method=a.method, on_virtual=a.on_virtual)
    say(f"{a.map.name}: {grid.shape[0]} x {grid.shape[1]} cells of {grid.resolution:g} m, "
        f"{_rings_text(a)}, {int(inflated.virtual.sum())} virtual cells")
    for note in notes:
        say(f"note: {cli_words(note)}")
    if scenario is not None:
        say(f"{a.scenario.name} row {a.row}: start {start}, goal {goal} (row, col; the file's "
            f"x,y = {start[1]},{start[0]} and {goal[1]},{goal[0]})")
    status = 0
    if plan.found:
        say(cli_words(plan.message) + f" [{plan.method}]")
        if scenario is not None:
            opt = scenario.optimal_length
            diff = plan.length - opt
            if abs(diff) <= 1e-4:
                verdict = "equal to it"
            elif opt > 0:
                verdict = f"{diff:+.4g} cells, {100 * diff / opt:+.2f} % for the rings"
            else:
                verdict = f"{diff:+.4g} cells"
            say(f"Moving AI optimum (no rings): {opt:.8g} cells; this path: {plan.length:.8g} ({verdict})")
        c = sn.clearance(grid, plan)
        say(f"clearance from real obstacles: min {_cells(c.min)} ({c.min_m:.4g} m), "
            f"mean {_cells(c.mean)} ({c.mean_m:.4g} m)")
        if a.robot_radius_m is not None:
            r_cells = a.robot_radius_m / grid.resolution
            body = sn.body_clearance(grid, plan) * grid.resolution
            if sn.collides(grid, plan, radius_cells=r_cells):
                fits = _largest_robot_m(grid, start, goal)
                if fits is not None and fits > a.robot_radius_m:
                    radius, layers = _safe_inflation(r_cells, grid.resolution)
                    fix = (f"safe for it: --robot-radius-m {a.robot_radius_m:g} alone (its configuration "
                           f"space), --radius-m {radius:g} or --layers {layers}")
                else:
                    fix = "no path keeps this robot off the obstacles" + (
                        f" (robots of radius below {fits:.4g} m have one)" if fits else "")
                say(f"robot of radius {a.robot_radius_m:g} m: COLLIDES (its centre line passes "
                    f"{body:.4g} m from an obstacle: this path is safe only for robots of radius "
                    f"below {body:.4g} m); {fix}")
                status = 1
            else:
                say(f"robot of radius {a.robot_radius_m:g} m: no collision (body clearance {body:.4g} m, "
                    f"a gap of {body - a.robot_radius_m:.4g} m to the robot's edge)")
    else:
        say(_no_path_text(a, grid, start, goal, inflated))
        status = 1
    if a.path_out is not None:
        say(f"wrote {_write_path(a.path_out, grid, plan, a, scenario)}")
    if not a.no_figure:
        for path in _draw(a, inflated, plan):
            say(f"wrote {path}")
    return status


def _draw(a, inflated, plan):
    from safenav import plotting

    if a.cspace:
        tag = f"robot{a.robot_radius_m:g}m"
    else:
        tag = f"k{a.layers}" if a.radius_m is None else f"r{a.radius_m:g}m"
    out = a.out or Path(f"{a.map.stem}_{tag}.png")
    if a.cspace:
        label = f"robot of radius {a.robot_radius_m:g} m"
    elif a.radius_m is not None:
        label = f"safe A*, r = {a.radius_m:g} m"
    else:
        label = "classical A*" if a.layers == 0 else f"safe A*, k = {a.layers}"
    with plotting.style():
        fig = plotting.plot_grid(inflated, [plan] if plan.found else [],
                                 labels=[label] if plan.found else None,
                                 mark_min=plan.found, title=f"{a.map.name}, {_rings_text(a)}")
    formats = (out.suffix[1:].lower(),) if out.suffix else ("pdf", "png")
    return plotting.save_figure(fig, out.stem, directory=out.parent, formats=formats)


# ------------------------------------------------------ figures, reproduce
def _figures(a, say):
    from safenav._shared.output import check_output_path

    out = check_output_path(a.out if a.out is not None else Path("figures"), folder=True, what="--out")
    files = write_figures(out, width=a.width, formats=a.formats, dpi=a.dpi, only=a.only, style=a.style)
    for path in files:
        say(f"wrote {path}")
    return 0


def _reproduce(a, say):
    from safenav.reproduce import reproduce

    result = reproduce(study=not a.no_study, figures=not a.no_figures, timeout=a.timeout, progress=say,
                       bars=not a.no_progress)
    for path in result["files"]:
        say(f"wrote {path}")
    return 0


def main(argv=None):
    """Entry point of ``safenav``; returns the exit status.

    0 on success; 1 when ``plan`` finds no path (or the robot collides) or a
    notebook fails; 2 for a user error, reported as one line on stderr.
    """
    from safenav.errors import SafenavError
    from safenav.reproduce import NotebookFailed

    argv = sys.argv[1:] if argv is None else list(argv)
    command = "safenav"

    def say(message):
        print(message, flush=True)

    try:
        parser = build_parser()
        try:
            args = parser.parse_args(_join_negative_cells(argv))
        except SystemExit as exc:          # --help, --version
            return exc.code or 0
        command = f"safenav {args.command}"
        run = {"plan": _plan, "figures": _figures, "reproduce": _reproduce}[args.command]
        return run(args, say)
    except (CommandLineError, SafenavError, OSError) as exc:
        command = getattr(exc, "prog", None) or command
        text = str(exc) if not isinstance(exc, OSError) or not exc.filename else \
            f"{exc.filename}: {exc.strerror}"
        print(f"{command}: error: {' '.join(cli_words(text).split())}", file=sys.stderr)
        return 2
    except NotebookFailed as exc:
        print(f"{command}: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{command}: interrupted", file=sys.stderr)
        return 130
