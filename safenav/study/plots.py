"""Figures of the safety-method study (:mod:`safenav.study`).

``plot_*`` functions draw one table of :mod:`safenav.study.outcomes` on
``ax`` (a new figure when None) and return the figure; :data:`STUDY_FIGURES`
maps a file stem to a function ``function(*, width="single", style="safenav")``
that draws a publication figure from the *committed* tables in ``data/``
(:func:`safenav.study.reproduce_tables` writes them;
:func:`safenav.figures.write_all` saves them; nothing here writes files).
Every method has its own colour, marker and line style; text is at least 7 pt
at the figure's width; every panel has a letter.  The former sweep's figure
functions (``plot_tradeoff`` ...) are re-exported from
:mod:`safenav.study.legacy_plots`.

Examples
--------
>>> import pandas as pd
>>> from safenav.study import plots as study_plots
>>> t = pd.DataFrame(dict(method=["classical", "rings"], setting=["classical", "rings_1"],
...                       price=[0.0, 0.06], safe_arrival=[0.25, 0.94], pareto=[True, True]))
>>> fig = study_plots.plot_pareto(t)
>>> len(fig.axes)
1
"""

import numpy as np

from .legacy_plots import (
    figure_width,
    plot_collisions,
    plot_robots,
    plot_sensitivity,
    plot_success,
    plot_tradeoff,
    style_context,
)

__all__ = [
    "FIGURE_CONDITIONS",
    "METHOD_STYLE",
    "STUDY_FIGURES",
    "figure_settings",
    "figure_width",
    "plot_collisions",
    "plot_families",
    "plot_noise",
    "plot_pareto",
    "plot_robots",
    "plot_sensitivity",
    "plot_success",
    "plot_tradeoff",
]

#: ``method: (colour, marker, line style, label)``.
METHOD_STYLE = {
    "classical": ("#000000", "o", "-", "classical A*"),
    "widest_shortest": ("#7f7f7f", "v", "--", "widest shortest path"),
    "cspace": ("#0072B2", "s", "-", "C-space A*"),
    "rings": ("#E69F00", "^", "-.", "k rings"),
    "rings_cc": ("#8c4a00", "<", ":", "k rings, corner cut"),
    "disc": ("#56B4E9", "D", "--", "Euclidean disc"),
    "nav2": ("#009E73", "P", "-", "Nav2 inflation"),
    "inverse": ("#CC79A7", "X", "-.", "1 + a/d"),
    "voronoi": ("#3d3d3d", "*", ":", "Voronoi field"),
}
#: The conditions of the committed figures (the verdict's conditions).
FIGURE_CONDITIONS = dict(family="random-50-0.2", regime="open", noise="independent", sigma_cells=0.2)
_FS = 7.5


def _ax(ax, w=3.5, h=2.6, **kw):
    if ax is not None:
        return ax.figure, ax
    from ..plotting import new_figure

    return new_figure(w, h, **kw)


def _legend_below(fig, ax, ncol):
    """The legend of ``ax`` under the figure's panels (outside them: no mark is covered)."""
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=ncol, fontsize=_FS, frameon=False,
               handlelength=2.6, columnspacing=1.0)


def _letter(ax, letter):
    ax.text(-0.02, 1.02, f"({letter})", transform=ax.transAxes, fontsize=_FS + 1, fontweight="bold",
            ha="right", va="bottom")


def _ticks(ax):
    ax.tick_params(labelsize=_FS)
    ax.xaxis.label.set_size(_FS)
    ax.yaxis.label.set_size(_FS)


def plot_pareto(pareto, *, ax=None, legend=True):
    """Safe arrival against length price for every setting of one condition (rows of
    :func:`safenav.study.outcomes.pareto_table` for one family, regime, r, noise and sigma).

    Settings of one method are joined in order of price; the Pareto front is the grey step line.
    """
    fig, ax = _ax(ax)
    for method, (colour, marker, ls, label) in METHOD_STYLE.items():
        g = pareto[pareto["method"] == method].sort_values("price")
        if g.empty:
            continue
        ax.plot(100 * g["price"], g["safe_arrival"], color=colour, marker=marker, ls=ls, lw=1.0, ms=4.5,
                mec="black", mew=0.4, label=label)
    front = pareto[pareto["pareto"].astype(bool)].sort_values("price")
    if len(front):
        ax.step(100 * front["price"], front["safe_arrival"], where="post", color="#bdbdbd", lw=3.0,
                zorder=0, label="Pareto front")
    ax.set_xlabel("length price: mean length / shortest - 1 (%)")
    ax.set_ylabel("safe arrival (share of queries)")
    ax.set_ylim(-0.02, 1.02)
    _ticks(ax)
    if legend:
        ax.legend(fontsize=_FS - 0.5, ncol=2, frameon=False, loc="lower right")
    return fig


def plot_noise(outcomes, settings, *, ax=None, legend=True):
    """Safe arrival (per-cell 95% interval) against sigma for ``settings`` (rows of one family, regime,
    r and noise model of :func:`safenav.study.outcomes.outcome_table`, plus its sigma = 0 rows).
    """
    fig, ax = _ax(ax)
    for s in settings:
        g = outcomes[outcomes["setting"] == s].sort_values("sigma_cells")
        if g.empty:
            continue
        colour, marker, ls, label = METHOD_STYLE[g["method"].iloc[0]]
        y = g["safe_arrival"].to_numpy()
        err = np.maximum(np.vstack([y - g["lo"], g["hi"] - y]), 0)
        ax.errorbar(g["sigma_cells"], y, yerr=err, color=colour, marker=marker, ls=ls, lw=1.0, ms=4.5,
                    mec="black", mew=0.4, capsize=2, elinewidth=0.7, label=f"{label} ({s})")
    ax.set_xlabel("lateral noise sigma (cells)")
    ax.set_ylabel("safe arrival")
    ax.set_ylim(-0.02, 1.02)
    _ticks(ax)
    if legend:
        ax.legend(fontsize=_FS - 0.5, frameon=False, loc="lower left", ncol=1)
    return fig


def plot_families(outcomes, settings, *, ax=None, legend=True):
    """Safe arrival (95% interval) of ``settings`` in every family (rows of one regime, r, noise, sigma)."""
    fig, ax = _ax(ax)
    fams = list(dict.fromkeys(outcomes["family"]))
    x = np.arange(len(fams))
    width = 0.8 / max(len(settings), 1)
    for i, s in enumerate(settings):
        g = outcomes[outcomes["setting"] == s].set_index("family").reindex(fams)
        if g["method"].isna().all():
            continue
        colour, marker, _ls, label = METHOD_STYLE[g["method"].dropna().iloc[0]]
        y = g["safe_arrival"].to_numpy()
        err = np.maximum(np.vstack([y - g["lo"], g["hi"] - y]), 0)
        ax.errorbar(x - 0.4 + width * (i + 0.5), y, yerr=err, color=colour, marker=marker, ls="none", ms=4.5,
                    mec="black", mew=0.4, capsize=1.5, elinewidth=0.7, label=f"{label} ({s})")
    ax.set_xticks(x, [f.replace("random-", "").replace("building-", "bldg ").replace("-", "/")
                      for f in fams], rotation=45, ha="right")
    ax.set_xlabel("map family: size (cells) / density, or building (size)" if legend else "")
    ax.set_ylabel("safe arrival")
    ax.set_ylim(-0.02, 1.02)
    _ticks(ax)
    if legend:
        ax.legend(fontsize=_FS - 0.5, frameon=False, ncol=2, loc="lower left")
    return fig


# ------------------------------------------------------------- committed figures
def _table(name):
    from .execute import read_table

    return read_table(name)


def _pick(t, **cond):
    m = np.ones(len(t), bool)
    for k, v in cond.items():
        m &= np.isclose(t[k], v) if isinstance(v, float) else (t[k] == v).to_numpy()
    return t[m]


def figure_settings(best, *, radius_cells):
    """The setting of each method drawn in the committed figures: its best at :data:`FIGURE_CONDITIONS`
    (rows of :func:`safenav.study.outcomes.best_table`; for C-space the one without margin).
    """
    b = _pick(best, radius_cells=float(radius_cells), **FIGURE_CONDITIONS)
    order = {m: i for i, m in enumerate(METHOD_STYLE)}
    b = b.assign(o=b["method"].map(order)).sort_values("o", kind="stable")
    out = [s for s in b["setting"] if not s.startswith("cspace")]
    cs = f"cspace_r{float(radius_cells):g}_m0"
    return [*out[:2], cs, *out[2:]]


def _fig_pareto(w):
    from ..plotting import new_figure

    t = _table("study_pareto.csv")
    fig, axes = new_figure(w, 6.4, nrows=2, sharex=True)
    for ax, r, letter in zip(axes, (0.5, 1.0), "ab", strict=True):
        plot_pareto(_pick(t, radius_cells=r, **FIGURE_CONDITIONS), ax=ax, legend=False)
        ax.set_title(f"robot radius {r:g} cell{'s' if r != 1 else ''}, "
                     f"sigma {FIGURE_CONDITIONS['sigma_cells']:g} cells", fontsize=_FS)
        _letter(ax, letter)
    axes[0].set_xlabel("")
    _legend_below(fig, axes[1], 2)
    return fig


def _fig_noise(w):
    import pandas as pd

    from ..plotting import new_figure

    t = _table("study_outcomes.csv")
    best = _table("study_best.csv")
    fig, axes = new_figure(w, 6.8, nrows=2, sharex=True)
    base = dict(family=FIGURE_CONDITIONS["family"], regime=FIGURE_CONDITIONS["regime"], radius_cells=0.5)
    sets = figure_settings(best, radius_cells=0.5)
    geom = _pick(t, noise="geometry", **base)
    for ax, noise, letter in zip(axes, ("independent", "ar1"), "ab", strict=True):
        plot_noise(pd.concat([geom, _pick(t, noise=noise, **base)]), sets, ax=ax, legend=False)
        name = "independent noise" if noise == "independent" else "AR(1) noise, correlation length 10 cells"
        ax.set_title(f"{name}, r = 0.5 cells", fontsize=_FS)
        _letter(ax, letter)
    axes[0].set_xlabel("")
    _legend_below(fig, axes[1], 1)
    return fig


def _fig_families(w):
    from ..plotting import new_figure

    t = _table("study_outcomes.csv")
    best = _table("study_best.csv")
    fig, axes = new_figure(w, 6.8, nrows=2, sharex=True)
    sets = figure_settings(best, radius_cells=0.5)[:6]
    for ax, regime, letter in zip(axes, ("open", "anywhere"), "ab", strict=True):
        plot_families(_pick(t, regime=regime, radius_cells=0.5, noise="independent", sigma_cells=0.2), sets,
                      ax=ax, legend=False)
        ax.set_title(f"endpoints {regime}, r = 0.5 cells, sigma = 0.2 cells", fontsize=_FS)
        _letter(ax, letter)
    _legend_below(fig, axes[1], 1)
    return fig


def _committed(draw):
    def make(*, width="single", style="safenav"):
        with style_context(style):
            return draw(figure_width(width))
    make.__name__ = draw.__name__
    make.__doc__ = draw.__doc__
    return make


#: ``{file_stem: function(*, width="single", style="safenav") -> Figure}`` from the committed tables.
STUDY_FIGURES = {
    "study_pareto": _committed(_fig_pareto),
    "study_noise": _committed(_fig_noise),
    "study_families": _committed(_fig_families),
}
