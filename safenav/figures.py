"""The paper's figures, reproduced on the paper-style 50 x 50 environment.

Each ``figN(*, width="single", style="safenav")`` returns ``(fig, numbers)``:
a matplotlib figure ``width`` wide (``"single"`` column 3.5 in, ``"double"``
column 7.16 in, or inches; the height follows) and a small
:class:`pandas.DataFrame` of the numbers behind it (path length in cells and
metres, minimum and mean clearance, cells expanded, whether a path exists,
and which gap of the dividing wall the path uses), built by
:func:`safenav.paper.path_numbers`.  :func:`write_all` is the one writer of
``figures/``: it saves every figure (PDF and PNG, byte-reproducible) and
every table (CSV).  ``style="safenav"`` draws in the package's house style
(:data:`safenav.plotting.STYLE`, inside the call only); ``style=None`` keeps
the caller's matplotlib rcParams.

The environment and its tables live in :mod:`safenav.paper`.  Figures 1 and
3 are the two flow charts (classical A* and the modified Steps 1-18), drawn
with :func:`safenav.plotting.plot_flowchart`.
"""

import numpy as np

from . import plotting
from .errors import InvalidOptionError
from .maps.grid import Grid
from .maps.inflation import inflate
from .paper.environment import (
    GAPS,
    PAPER_FIG2,
    SECOND_QUERY,
    WALL_COLS,
    best_clearance,
    layer_table,
    numbers_table,
    paper_grid,
    path_numbers,
    plan_with_rings,
)
from .planning.search import astar
from .plotting import figure_width, style_context

__all__ = [
    "CLASSICAL",
    "CLOSED",
    "EARLIER",
    "FIGURES",
    "PAGE_HEIGHT",
    "SAFE",
    "classical_astar_chart",
    "fig1",
    "fig2",
    "fig3",
    "fig4",
    "fig5",
    "fig6",
    "fig7",
    "fig8",
    "fig9",
    "safe_astar_chart",
    "select",
    "study_figures",
    "write_all",
]


def _grid(grid):
    return paper_grid() if grid is None else grid


def _scale(width):
    """Width in inches and its ratio to the single column (3.5 in)."""
    w = figure_width(width)
    return w, w / plotting.WIDTHS["single"]


#: The tallest figure, in inches: a journal page's text height less room for a caption.
PAGE_HEIGHT = 8.5


def _flowchart(nodes, edges, *, extent, width, style, regions=()):
    """A flow chart ``width`` wide, scaled with it but never taller than :data:`PAGE_HEIGHT`.

    A chart that would be taller keeps the page height and is centred in
    the width (its type scaled with it), so ``width="double"`` stays on a page.
    """
    w, f = _scale(width)
    f = min(f, PAGE_HEIGHT / extent[1])
    with style_context(style):
        return plotting.plot_flowchart(nodes, edges, regions=regions, extent=extent,
                                       size=(w, extent[1] * f), fontsize=7.0 * f)


# ------------------------------------------------------------ flow charts
def _box(x, y, w, h, text, kind="process", **kw):
    return {"x": x, "y": y, "w": w, "h": h, "text": text, "kind": kind, **kw}


def classical_astar_chart():
    """The boxes and arrows of Fig. 1 (classical A*): ``(nodes, edges, regions)``."""
    n = {
        "start": _box(1.3, 3.70, 0.8, 0.22, "Start", "terminal"),
        "init": _box(1.3, 3.25, 2.0, 0.36, "Open = {S},  Closed = { }\n$G(S) = 0$,  $F(S) = H(S)$"),
        "empty": _box(1.3, 2.65, 1.3, 0.5, "Open list\nempty?", "decision"),
        "pick": _box(1.3, 2.00, 2.3, 0.5, "$S_k$ = node of Open with the\nsmallest "
                     "$F(n) = G(n) + H(n)$, Eq. (1);\nmove $S_k$ to Closed"),
        "goal": _box(1.3, 1.35, 1.2, 0.45, "$S_k$ = goal?", "decision"),
        "expand": _box(1.3, 0.52, 2.34, 0.9, "for each of the 8 neighbours $n$ of $S_k$\n"
                       "that is free and not in Closed:\nnot in Open: prev$(n) = S_k$; $G, H, F$"
                       "\nby Eqs. (2)-(4); put $n$ on Open\nin Open with a smaller $G$: update\n"
                       "$G(n), F(n)$ and prev$(n) = S_k$"),
        "nopath": _box(2.95, 2.65, 0.75, 0.36, "no path\nexists", "terminal"),
        "back": _box(2.95, 1.35, 0.75, 0.5, "backtrack\nfrom goal\nvia prev$(n)$"),
        "stop": _box(2.95, 0.50, 0.75, 0.22, "Stop", "terminal"),
    }
    e = [
        {"src": "start", "dst": "init"}, {"src": "init", "dst": "empty"},
        {"src": "empty", "dst": "pick", "label": "no"},
        {"src": "empty", "dst": "nopath", "sides": "rl", "label": "yes"},
        {"src": "pick", "dst": "goal"},
        {"src": "goal", "dst": "back", "sides": "rl", "label": "yes"},
        {"src": "goal", "dst": "expand", "label": "no"},
        {"src": "expand", "dst": "empty", "sides": "ll", "via": [(0.08, 0.52), (0.08, 2.65)]},
        {"src": "back", "dst": "stop"},
        {"src": "nopath", "dst": "stop", "sides": "rr", "via": [(3.42, 2.65), (3.42, 0.50)]},
    ]
    return n, e, ()


def fig1(*, width="single", style="safenav"):
    """Fig. 1: flow chart of classical A*; numbers: its executed steps on a tiny map."""
    from .teaching.stepwise import paper_astar

    n, e, _ = classical_astar_chart()
    fig = _flowchart(n, e, extent=(3.5, 3.9), width=width, style=style)
    tiny = Grid.from_codes([[1, 1, 1, 1, 1, 1, 1], [0, 0, 0, 1, 0, 0, 0],
                            [0, 0, 0, 1, 0, 0, 0], [0, -1, 0, 1, 0, -2, 0],
                            [0, 0, 0, 0, 0, 0, 0]])
    return fig, paper_astar(tiny).table()


def fig2(*, width="single", style="safenav"):
    """Fig. 2: the paper's 5 x 7 example, before and after one ring of virtual obstacles."""
    import pandas as pd

    paper = np.array(PAPER_FIG2)
    grid = Grid.from_codes(np.where(paper == 2, 0, paper))
    ring = inflate(grid, layers=1)
    w, f = _scale(width)
    with style_context(style):
        fig, axes = plotting.new_figure(w, 1.95 * f, ncols=2)
        plotting.plot_grid(grid, ax=axes[0], annotate=True, legend=False,
                           title="(a) the map")
        plotting.plot_grid(ring, ax=axes[1], annotate=True, legend=False,
                           title="(b) one ring (Fig. 2)")
        plotting.figure_legend(fig, ncol=2)
        plotting.fit_height(fig)
    rows = []
    for label, g in (("obstacles", grid), ("one ring", ring)):
        c = g.codes()
        rows.append({"panel": label, "free": int((c == 0).sum()), "obstacle": int((c == 1).sum()),
                     "virtual": int((c == 2).sum())})
    table = pd.DataFrame(rows).set_index("panel")
    table["equals paper Fig. 2"] = [bool((grid.codes() == np.where(paper == 2, 0, paper)).all()),
                                    bool((ring.codes() == paper).all())]
    return fig, table


def safe_astar_chart():
    """The boxes and arrows of Fig. 3 (Steps 1-18): ``(nodes, edges, regions)``.

    Nodes are ``name -> dict`` and edges ``{"src", "dst", ...}`` as
    :func:`safenav.plotting.plot_flowchart` takes them.
    """
    n = {
        "s12": _box(1.75, 6.42, 3.3, 0.34, "1-2  map: walkable 0, obstacles 1; virtual obstacles 2"
                    "\naround every obstacle (the modification)", highlight=True),
        "s34": _box(1.75, 5.97, 3.3, 0.34, "3-4  Open = {S};  Closed = obstacle list"
                    " $\\cup$ virtual list", highlight=True),
        "s5": _box(1.45, 5.44, 1.5, 0.4, "5  goal in Open?", "decision"),
        "sE": _box(1.45, 4.86, 1.5, 0.4, "Open empty?", "decision"),
        "nop": _box(2.9, 4.86, 0.84, 0.4, "no path\n(not a step\nof the paper)", "terminal"),
        "s67": _box(1.45, 4.28, 2.3, 0.38, "6-7  $S_k$ = node of Open with the smallest\n"
                    "$F = G + H$; move $S_k$ to Closed"),
        "s8": _box(1.45, 3.7, 1.5, 0.4, "8  $S_k$ = goal?", "decision"),
        "s17": _box(2.95, 3.7, 0.8, 0.42, "17  backtrack\n18  stop", "terminal"),
        "s10": _box(1.45, 2.62, 2.5, 0.86, "10  $Q \\in$ Closed $\\cup$ obstacle\n"
                    "$\\cup$ virtual, or $Q$ diagonal\npast a blocked cell?\n"
                    "(paper: corners may be cut)", "decision"),
        "s14": _box(1.45, 1.9, 1.4, 0.38, "14  $Q \\in$ Open?", "decision"),
        "s15": _box(0.72, 1.4, 1.0, 0.4, "15  if $G(Q)$ is lower:\nupdate $F(Q)$,\nprev$(Q) = S_k$"),
        "s16": _box(2.25, 1.4, 1.3, 0.32, "16  put $Q$ on Open,\nprev$(Q) = S_k$, $F(Q)$"),
        "s11": _box(1.45, 0.98, 0.95, 0.22, "11  $Q = Q + 1$"),
        "s12q": _box(1.45, 0.55, 1.1, 0.36, "12  $Q \\leq 8$?", "decision"),
        "s13": _box(1.45, 0.13, 2.5, 0.22, "13  Closed = Closed $\\cup$ {$S_k$}; go to 7"),
    }
    e = [
        {"src": "s12", "dst": "s34"},
        {"src": "s34", "dst": "s5", "via": [(1.45, 5.8)], "sides": "bt"},
        {"src": "s5", "dst": "s17", "sides": "rt", "via": [(3.42, 5.44), (3.42, 4.1), (2.95, 4.1)],
         "label": "yes"},
        {"src": "s5", "dst": "sE", "label": "no"},
        {"src": "sE", "dst": "nop", "sides": "rl", "label": "yes"},
        {"src": "sE", "dst": "s67", "label": "no"},
        {"src": "s67", "dst": "s8"},
        {"src": "s8", "dst": "s17", "sides": "rl", "label": "yes"},
        {"src": "s8", "dst": "s10", "label": "no"},
        {"src": "s10", "dst": (1.925, 0.98), "sides": "rc", "via": [(3.2, 2.62), (3.2, 0.98)],
         "label": "yes"},
        {"src": "s10", "dst": "s14", "label": "no"},
        {"src": "s14", "dst": "s15", "sides": "lt", "via": [(0.72, 1.9)], "label": "yes",
         "label_offset": (-0.25, 0.06)},
        {"src": "s14", "dst": "s16", "sides": "rt", "via": [(2.25, 1.9)], "label": "no"},
        {"src": "s15", "dst": "s11", "sides": "bl", "via": [(0.72, 0.98)]},
        {"src": "s16", "dst": "s11", "sides": "br", "via": [(2.25, 0.98)]},
        {"src": "s11", "dst": "s12q"},
        {"src": "s12q", "dst": "s10", "sides": "rt",
         "via": [(3.35, 0.55), (3.35, 3.18), (1.45, 3.18)], "label": "yes"},
        {"src": "s12q", "dst": "s13", "label": "no"},
        {"src": "s13", "dst": "sE", "sides": "ll", "via": [(0.1, 0.13), (0.1, 4.86)]},
    ]
    regions = [{"x0": 0.2, "y0": 0.33, "x1": 3.45, "y1": 3.3,
                "label": "9-12  $Q = 1, ..., 8$"}]
    return n, e, regions


def fig3(grid=None, *, width="single", style="safenav"):
    """Fig. 3: the modified algorithm (Steps 1-18); numbers: the stepwise twin vs sn.astar.

    Every step of the paper is drawn with all its exits: the neighbour loop
    (Steps 9-12) returns to Step 10 until ``Q > 8``; Steps 15 and 16 go on
    to Step 11.  The "Open empty? -> no path" exit is not among the paper's
    steps (its Step 7 assumes the open list is not empty); it is drawn and
    marked as added.  Box 10 states the diagonal rule the figures use: no
    corner cutting (a diagonal ``Q`` is skipped when a cell beside the move
    is blocked); the paper's literal rule allows it
    (``corner_cutting=True``).
    """
    from .teaching.stepwise import paper_astar

    n, e, regions = safe_astar_chart()
    fig = _flowchart(n, e, regions=regions, extent=(3.5, 6.62), width=width, style=style)
    grid = _grid(grid)
    rows = []
    for k in range(5):
        g = inflate(grid, layers=k)
        fast, slow = astar(g), paper_astar(g, record=False)
        rows.append({"panel": f"k={k}", "layers": k, "found": slow.found,
                     "cost_stepwise": slow.cost, "cost_astar": fast.cost,
                     "same_cost": bool(slow.cost == fast.cost
                                       or abs(slow.cost - fast.cost) <= 1e-9),
                     "same_path": bool(np.array_equal(slow.path, fast.path)),
                     "expanded_stepwise": slow.expanded, "expanded_astar": fast.expanded})
    return fig, numbers_table(rows)


# ------------------------------------------------------------ map figures
#: Line styles of the figures: the safe path, the classical path, an earlier route.
SAFE, CLASSICAL, EARLIER = plotting.PATH_STYLES[0], plotting.PATH_STYLES[1], plotting.PATH_STYLES[2]
#: A route the rings have closed (dashed, no white halo: it runs over virtual cells).
CLOSED = {**CLASSICAL, "halo": False}


def _label_gaps(ax, grid):
    """Write A, B, C on the dividing wall just above each gap (the gap itself stays visible)."""
    rows = grid.shape[0]
    x = grid.origin[0] + (WALL_COLS[0] + WALL_COLS[1] + 1) / 2 * grid.resolution
    for name, (lo, _hi) in GAPS.items():
        y = grid.origin[1] + (rows - lo + 1.6) * grid.resolution
        ax.text(x, y, name, ha="center", va="bottom", fontsize=7, fontweight="bold", zorder=6,
                bbox={"boxstyle": "round,pad=0.12", "facecolor": "white", "edgecolor": "black",
                      "linewidth": 0.5})


def _map_figure(panels, *, width, style, clearance=None, size=(3.5, 3.95), mark_min=False,
                gaps=True, no_path_at=None):
    """``panels``: list of (grid, [plans], [labels], [styles], title); one axes per panel.

    Two panels are stacked at single-column width (each map a column wide,
    legible in print) and side by side at any wider width.
    """
    w, f = _scale(width)
    n = len(panels)
    stacked = n > 1 and w <= plotting.WIDTHS["single"] + 1e-9
    shape = {"nrows": n, "ncols": 1} if stacked else {"nrows": 1, "ncols": n}
    height = size[1] * f if not stacked else 3.2 * n + 0.3
    with style_context(style):
        fig, axes = plotting.new_figure(w, height, squeeze=False, **shape)
        axes = axes.ravel()
        for ax, (g, plans, labels, styles, title) in zip(axes, panels, strict=True):
            plotting.plot_grid(g, plans, labels=labels, styles=styles, ax=ax, title=title,
                               legend=False, clearance=clearance, units="m", mark_min=mark_min,
                               no_path_at=no_path_at)
            if gaps:
                _label_gaps(ax, g)
        for ax in axes[1:]:
            if stacked:
                ax.set_xlabel("")
            else:
                ax.set_ylabel("")
        if stacked:
            axes[0].set_xlabel("")
            axes[-1].set_xlabel("x (m)")
        plotting.figure_legend(fig, ncol=3)
        plotting.fit_height(fig)
    return fig


def fig4(grid=None, *, width="single", style="safenav"):
    """Fig. 4: the classical A* path touches the disc, a jamb of gap A and the diagonal wall.

    Every cell where the path comes closest to an obstacle is ringed.  The
    numbers add ``clear_best`` (:func:`best_clearance`): no path of the same
    length keeps more clearance, so the touching is forced.
    """
    grid = _grid(grid)
    plan = plan_with_rings(grid, 0)
    fig = _map_figure([(grid, [plan], ["classical A*"], [CLASSICAL],
                        "classical A* (no virtual obstacles)")],
                      mark_min=True, width=width, style=style)
    row = path_numbers(grid, plan, label="classical", layers=0, body=True)
    row["clear_best"] = best_clearance(grid, plan.length)
    return fig, numbers_table([row])


def fig5(grid=None, *, width="single", style="safenav"):
    """Fig. 5: a second classical path, sliding along the L-shaped wall, over the clearance map.

    The colour bar is the centre distance (cell centre to the nearest
    obstacle cell's centre); the body gap to the obstacle's surface is half
    a cell (0.05 m) less, straight on.
    """
    grid = _grid(grid).with_endpoints(*SECOND_QUERY)
    plan = plan_with_rings(grid, 0)
    fig = _map_figure([(grid, [plan], ["classical A*"], [CLASSICAL], "classical A*, second query")],
                      clearance=True, size=(3.5, 3.7), mark_min=True, width=width, style=style,
                      gaps=False)
    row = path_numbers(grid, plan, label="classical (2nd query)", layers=0, body=True)
    row["clear_best"] = best_clearance(grid, plan.length)
    return fig, numbers_table([row])


def fig6(grid=None, *, width="single", style="safenav"):
    """Fig. 6: one ring of virtual obstacles: the safe path through the middle of gap A.

    Every ``figN`` returns ``(fig, numbers)`` the same way.

    Examples
    --------
    >>> fig, numbers = fig6()
    >>> fig
    <Figure size 350x403 with 1 Axes>
    >>> row = numbers.loc["one ring"]
    >>> float(row["clear_min"]), float(row["body_gap_min"]), int(row["adjacent"]), row["gap"]
    (2.0, 1.5, 0, 'A')
    >>> fig6(width="double")[0]
    <Figure size 716x808.057 with 1 Axes>
    >>> import matplotlib.pyplot as plt
    >>> plt.close("all")
    """
    grid = _grid(grid)
    g1 = inflate(grid, layers=1)
    plan = astar(g1)
    fig = _map_figure([(g1, [plan], ["safe A*, k = 1"], [SAFE], "one ring of virtual obstacles")],
                      mark_min=True, width=width, style=style)
    return fig, numbers_table([path_numbers(grid, plan, label="one ring", layers=1, body=True)])


def fig7(grid=None, *, width="single", style="safenav"):
    """Fig. 7: rings enlarged once more (k = 2): gap A closes and the path changes route.

    The closed k = 1 route is dotted and has no white halo, so the virtual
    cells that close gap A stay visible under it.
    """
    grid = _grid(grid)
    g2 = inflate(grid, layers=2)
    p1, p2 = plan_with_rings(grid, 1), astar(g2)
    fig = _map_figure([(g2, [p2, p1], ["safe A*, k = 2", "k = 1 route (closed)"], [SAFE, EARLIER],
                        "two rings: another route")], width=width, style=style)
    return fig, numbers_table([path_numbers(grid, p1, label="k = 1", layers=1, body=True),
                               path_numbers(grid, p2, label="k = 2", layers=2, body=True)])


def fig8(grid=None, *, width="single", style="safenav"):
    """Fig. 8: three rings close gaps A and B (long safe detour); four rings: no path.

    Panel (b) says "safe A*: no path exists" at the bottom of the map, off
    the dividing wall, so the closed gaps (the evidence) stay visible; the
    legend lists only what is drawn.  At single width the panels are
    stacked, at double width side by side.
    """
    grid = _grid(grid)
    g3, g4 = inflate(grid, layers=3), inflate(grid, layers=4)
    p0, p3, p4 = plan_with_rings(grid, 0), astar(g3), astar(g4)
    fig = _map_figure([(g3, [p3, p0], ["safe A*", "classical (closed)"], [SAFE, CLOSED],
                        "(a) k = 3"),
                       (g4, [p4], ["safe A*"], [SAFE], "(b) k = 4")], size=(3.5, 2.45),
                      width=width, style=style, no_path_at=(0.5, 0.06))
    return fig, numbers_table([path_numbers(grid, p3, label="(a) k = 3", layers=3, body=True),
                               path_numbers(grid, p4, label="(b) k = 4", layers=4, body=True)])


def fig9(grid=None, *, width="single", style="safenav"):
    """Fig. 9: classical A* and safe path planning (one ring) side by side."""
    grid = _grid(grid)
    g1 = inflate(grid, layers=1)
    p0, p1 = astar(grid), astar(g1)
    fig = _map_figure([(grid, [p0], ["classical A*"], [CLASSICAL], "(a) classical A*"),
                       (g1, [p1], ["safe A*, k = 1"], [SAFE], "(b) safe path planning")],
                      size=(3.5, 2.45), mark_min=True, width=width, style=style, gaps=False)
    return fig, numbers_table([path_numbers(grid, p0, label="(a) classical", layers=0, body=True),
                               path_numbers(grid, p1, label="(b) safe", layers=1, body=True)])


#: name -> (function, file stem) for every paper figure, in order.
FIGURES = {
    "fig1": (fig1, "fig1_classical_astar_flow"),
    "fig2": (fig2, "fig2_virtual_obstacles"),
    "fig3": (fig3, "fig3_safe_astar_flow"),
    "fig4": (fig4, "fig4_classical_unsafe"),
    "fig5": (fig5, "fig5_classical_unsafe_second"),
    "fig6": (fig6, "fig6_one_ring_safe"),
    "fig7": (fig7, "fig7_two_rings_new_route"),
    "fig8": (fig8, "fig8_unsafe_path_closed"),
    "fig9": (fig9, "fig9_classical_vs_safe"),
}


def study_figures():
    """The study's figures, ``{file stem: function}`` (``safenav.study.plots.STUDY_FIGURES``).

    Each function is called as ``function(width=..., style=...)`` and
    returns a Figure.  Empty when the study module defines none.
    """
    from .study import plots as study_plots

    return dict(getattr(study_plots, "STUDY_FIGURES", {}))


def _csv(table, path):
    text = table.to_csv(float_format="%.6f", lineterminator="\n")
    path.write_text(text, encoding="utf-8")
    return path


def select(only=None):
    """The figures ``only`` names: ``{name: (function, file stem, kind)}``, in order.

    ``only`` is None (every paper and study figure), a name (``"fig6"``, a
    file stem such as ``"fig6_one_ring_safe"`` or ``"study_success"``), a
    comma-separated string of names or a sequence of them.  ``kind`` is
    ``"paper"`` (the function returns ``(fig, numbers)``) or ``"study"``
    (it returns the figure).

    Examples
    --------
    >>> list(select("fig6,fig1"))
    ['fig1', 'fig6']
    >>> select("fig10")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: unknown figure 'fig10': give fig1, ..., fig9 or ...
    """
    every = {name: (func, stem, "paper") for name, (func, stem) in FIGURES.items()}
    every.update({stem: (func, stem, "study") for stem, func in study_figures().items()})
    if only is None:
        return every
    names = only.split(",") if isinstance(only, str) else list(only)
    wanted = set()
    for name in (str(n).strip() for n in names):
        hit = [key for key, (_, stem, _) in every.items() if name in (key, stem)]
        if not hit:
            study = next(iter(study_figures()), "none")
            raise InvalidOptionError(f"unknown figure {name!r}: give fig1, ..., fig9 or a study "
                                     f"figure ({study}, ...)")
        wanted.update(hit)
    if not wanted:
        raise InvalidOptionError("only= names no figure")
    return {k: v for k, v in every.items() if k in wanted}


def write_all(directory=None, *, tables=None, width="single", formats=("pdf", "png"), dpi=300,
              style="safenav", only=None):
    """Write every figure (paper and study) and the paper's tables, reproducibly.

    Every option and every output path is checked before any figure is
    drawn.  The figures are made detached from pyplot
    (:func:`safenav.plotting.detached`): nothing is shown or kept open.

    Parameters
    ----------
    directory : path
        The folder the figures go to (required: nothing is written anywhere
        by default).  It is created when only its last part is missing;
        checked before any work (:func:`safenav._shared.output.check_output_path`).
    tables : path, optional
        The folder of the CSV tables; default ``directory``.
        (:func:`safenav.reproduce.reproduce` passes the checkout's
        ``figures/`` and ``data/``.)
    width : {"single", "double"} or float
        Figure width: one column (3.5 in), two columns (7.16 in) or inches.
        No figure is taller than :data:`PAGE_HEIGHT` at double width.
    formats : str or sequence of {"pdf", "png", "svg"}
        File formats of each figure (``"pdf,png"`` or ``("pdf", "png")``).
    dpi : int
        Resolution of the PNG (and of images inside PDF and SVG).
    style : str, path, dict or None
        ``"safenav"`` (the house style), any matplotlib style name, a
        ``.mplstyle`` path or an rc dict (:func:`safenav.plotting.style_context`),
        or None to keep the caller's rcParams.
    only : str or sequence of str, optional
        Write only these figures (:func:`select`), with their tables;
        ``layers.csv`` is written only when every figure is.

    Returns
    -------
    list of pathlib.Path
        Every file written: for each paper figure of :data:`FIGURES` its
        files and its CSV, then each study figure's files
        (:func:`study_figures`), then ``layers.csv`` (k = 0..5 under both
        corner rules).

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     files = write_all(d, formats="svg")
    >>> files[0].name, files[-1].name
    ('fig1_classical_astar_flow.svg', 'layers.csv')
    """
    from ._shared.output import check_output_path

    figure_width(width)
    formats = plotting.parse_formats(formats)
    plotting.check_dpi(dpi)
    chosen = select(only)
    if directory is None:
        raise TypeError("write_all() needs a folder (directory=); it does not write into the checkout "
                        "by default (safenav reproduce does)")
    figs = check_output_path(directory, folder=True, what="directory")
    tables = figs if tables is None else check_output_path(tables, folder=True, what="tables")
    for _func, stem, kind in chosen.values():     # every output problem before the work
        plotting.output_files(stem, directory=figs, formats=formats)
        if kind == "paper":
            _check_file(tables / f"{stem}.csv")
    with style_context(style):      # raises on an unknown style before any figure is drawn
        pass
    for folder in {figs, tables}:
        folder.mkdir(exist_ok=True)
    out = []
    with plotting.detached(), style_context(style):    # save-time settings of the style too
        for func, stem, kind in chosen.values():
            if kind == "paper":
                fig, numbers = func(width=width, style=style)
            else:   # study figures take "safenav" or None: other styles apply from here
                own = style if isinstance(style, str) and style == "safenav" else None
                fig, numbers = func(width=width, style=own), None
            out += plotting.save_figure(fig, stem, directory=figs, dpi=dpi, formats=formats)
            if numbers is not None:
                out.append(_csv(numbers, tables / f"{stem}.csv"))
    if only is None:
        out.append(_csv(layer_table(corner_cutting="both"), tables / "layers.csv"))
    return out


def _check_file(path):
    if path.is_dir():
        raise InvalidOptionError(f"{path} is a folder, not a file name")
    return path
