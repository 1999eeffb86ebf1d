"""Figures of the random-map study (:mod:`safenav.study`).

Each function takes a sweep DataFrame or its :func:`safenav.summarize` table,
draws on ``ax`` (a new figure in the house style when ``ax`` is None) and
returns the figure.  Save with :func:`safenav.plotting.save_figure`.

Examples
--------
>>> import safenav as sn
>>> from safenav import study_plots
>>> df = sn.sweep(3, 2, layers=(0, 1, 2), radii=(1.5,), soft=(1.0,), n_samples=8,
...               progress=False, executor="serial")
>>> fig = study_plots.plot_success(df)
>>> len(fig.axes)
1
"""

import numpy as np

from .robot import wilson_interval

__all__ = ["plot_tradeoff", "plot_success", "plot_collisions", "save"]

_FAMILY = {  # colour, marker, label
    "rings": ("#0072B2", "o", "rings (k layers)"),
    "radius": ("#E69F00", "s", "disc (radius r)"),
    "soft": ("#009E73", "^", "soft cost (factor c)"),
    "classical": ("#000000", "D", "classical A*"),
}


def _summary(data):
    if "map_id" in getattr(data, "columns", ()):
        from .study import summarize

        return summarize(data)
    return data


def _axes(ax, width=3.5, height=2.6):
    if ax is not None:
        return ax.figure, ax
    from .plotting import new_figure, style

    with style():
        fig, ax = new_figure(width, height)
    return fig, ax


def _bars(y, lo, hi):
    """Error-bar half-lengths, never negative (rounding can put a bound past ``y``)."""
    return np.maximum(np.vstack([y - lo, hi - y]), 0.0)


def _family(s, fam, with_classical=True):
    rows = s[s["family"] == fam]
    if with_classical and fam in ("rings", "radius"):
        import pandas as pd

        rows = pd.concat([s[s["family"] == "classical"], rows])
    return rows.sort_values("param", kind="stable")


def plot_tradeoff(data, *, ax=None):
    """Median length ratio against median minimum clearance, one point per method.

    Bars span the quartiles of both quantities over found paths; labels give
    ``k``, ``r`` or ``c``.
    """
    s = _summary(data)
    fig, ax = _axes(ax)
    for fam in ("rings", "radius", "soft"):
        rows = _family(s, fam)
        rows = rows[np.isfinite(rows["length_ratio_median"])]
        if not len(rows):
            continue
        color, marker, label = _FAMILY[fam]
        x, y = rows["min_clearance_median"].to_numpy(), rows["length_ratio_median"].to_numpy()
        xerr = _bars(x, rows["min_clearance_q25"].to_numpy(), rows["min_clearance_q75"].to_numpy())
        yerr = _bars(y, rows["length_ratio_q25"].to_numpy(), rows["length_ratio_q75"].to_numpy())
        ax.errorbar(x, y, xerr=xerr, yerr=yerr, color=color, marker=marker, markersize=3.5,
                    linestyle="-" if fam == "rings" else ":", linewidth=0.9, elinewidth=0.5,
                    capsize=1.5, label=label)
        for xi, yi, p, f in zip(x, y, rows["param"], rows["family"]):
            if f == "classical" and fam != "rings":
                continue
            ax.annotate(f"{p:g}", (xi, yi), xytext=(3, 3), textcoords="offset points",
                        fontsize=5.5, color=color)
    ax.set_xlabel("minimum clearance of the path (cells, median and IQR)")
    ax.set_ylabel("length / classical length")
    ax.legend(frameon=False, loc="upper left")
    return fig


def plot_success(data, *, ax=None):
    """Fraction of queries that still have a path, against the inflation amount.

    Rings are plotted against ``k`` and discs against ``r`` (both in cells),
    with Wilson 95% intervals; soft costs, which never close a passage here,
    are horizontal lines.
    """
    s = _summary(data)
    fig, ax = _axes(ax)
    for fam in ("rings", "radius"):
        rows = _family(s, fam)
        if not len(rows):
            continue
        color, marker, label = _FAMILY[fam]
        n = rows["n"].to_numpy()
        p = rows["success"].to_numpy()
        lo, hi = wilson_interval(np.round(p * n), n)
        ax.errorbar(rows["param"], p, yerr=_bars(p, lo, hi), color=color, marker=marker,
                    markersize=3.5, linewidth=1.0, elinewidth=0.6, capsize=1.5, label=label)
    for i, (_, row) in enumerate(s[s["family"] == "soft"].iterrows()):
        ax.axhline(row["success"], color=_FAMILY["soft"][0], linewidth=0.7,
                   linestyle=(0, (4, 1 + i)), label=f"soft cost, c = {row['param']:g}")
    ax.set_xlabel("inflation: rings k, or disc radius r (cells)")
    ax.set_ylabel("queries with a path")
    ax.set_ylim(-0.03, 1.03)
    ax.legend(frameon=False, loc="lower left")
    return fig


def plot_collisions(data, *, radii=None, kind="pcoll", ax=None):
    """Collision rate of ring paths against ``k``, one line per robot radius.

    Parameters
    ----------
    data : DataFrame
        Sweep or summary.
    radii : sequence of str or float, optional
        Robot radii to show (default all in the table, at most three).
    kind : {"pcoll", "collision"}
        Monte Carlo probability under tracking noise (mean over paths) or the
        deterministic rate, each with the Wilson 95% interval of
        :func:`safenav.summarize`.
    """
    s = _summary(data)
    fig, ax = _axes(ax)
    prefix = "pcoll_r" if kind == "pcoll" else "collision_r"
    avail = [c[len(prefix):] for c in s.columns
             if c.startswith(prefix) and not c.endswith(("_lo", "_hi"))]
    chosen = avail[:3] if radii is None else [f"{float(r):g}" for r in radii]
    rows = _family(s, "rings")
    colors = ("#0072B2", "#D55E00", "#CC79A7")
    styles = ("-", (0, (4, 1.5)), (0, (1, 1)))
    for i, r in enumerate(chosen):
        col = f"{prefix}{r}"
        if col not in s.columns:
            raise KeyError(f"no column {col!r}; the table has radii {avail}")
        ok = np.isfinite(rows[col].to_numpy(dtype=float))
        y = rows[col].to_numpy(dtype=float)[ok]
        lo = rows[f"{col}_lo"].to_numpy(dtype=float)[ok]
        hi = rows[f"{col}_hi"].to_numpy(dtype=float)[ok]
        ax.errorbar(rows["param"].to_numpy()[ok], y, yerr=_bars(y, lo, hi),
                    color=colors[i % 3], linestyle=styles[i % 3], marker="o", markersize=3,
                    linewidth=1.0, elinewidth=0.6, capsize=1.5, label=f"robot radius {r} cells")
    ax.set_xlabel("virtual-obstacle rings k (0 = classical A*)")
    ax.set_ylabel("collision probability" if kind == "pcoll" else "paths that collide")
    ax.set_ylim(-0.03, 1.03)
    ax.legend(frameon=False, loc="upper right")
    return fig


def save(fig, name, **kw):
    """Save with :func:`safenav.plotting.save_figure` (PDF and PNG in ``figures/``)."""
    from .plotting import save_figure

    return save_figure(fig, name, **kw)
