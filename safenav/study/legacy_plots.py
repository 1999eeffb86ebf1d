"""Figures of the former random-map study (:func:`safenav.sweep`, deprecated), kept until 0.4.0.

``plot_*`` functions draw one table of a sweep (:func:`safenav.summarize`,
:func:`safenav.study.stats.sensitivity_table`, ...) on ``ax`` (a new figure when
None) and return the figure.  The study's figures are now those of
:mod:`safenav.study.plots`.
"""

import contextlib

import numpy as np

from ..safety.robot import wilson_interval

__all__ = [
    "figure_width",
    "plot_collisions",
    "plot_robots",
    "plot_sensitivity",
    "plot_success",
    "plot_tradeoff",
    "style_context",
]

_FAMILY = {  # colour, marker, label, prefix of a point's label
    "rings": ("#0072B2", "o", "rings (k layers)", "k="),
    "radius": ("#E69F00", "s", "disc (radius r cells)", "r="),
    "soft": ("#009E73", "^", "soft cost (factor c)", "c="),
    "classical": ("#000000", "D", "classical A*", ""),
}
_WIDTHS = {"single": 3.5, "double": 7.16}


def figure_width(width):
    """Inches for ``width``: ``"single"`` 3.5, ``"double"`` 7.16, or a positive number."""
    from ..errors import InvalidOptionError

    if isinstance(width, str):
        if width not in _WIDTHS:
            raise InvalidOptionError(f"width must be 'single', 'double' or inches, got {width!r}")
        return _WIDTHS[width]
    if isinstance(width, bool) or not isinstance(width, (int, float)):
        raise TypeError(f"width must be 'single', 'double' or a number of inches, got {width!r}")
    if not (0 < width < 50):
        raise InvalidOptionError(f"width must be between 0 and 50 inches, got {width!r}")
    return float(width)


def style_context(style):
    """The house style (``"safenav"``) as a context manager, or no change (None)."""
    from ..errors import InvalidOptionError
    from ..plotting import style as house

    if style is None:
        return contextlib.nullcontext()
    if style == "safenav":
        return house()
    raise InvalidOptionError(f"style must be 'safenav' or None, got {style!r}")


def _summary(data):
    if "map_id" in getattr(data, "columns", ()):
        from .stats import summarize

        return summarize(data)
    return data


def _axes(ax, width=3.5, height=2.6, **subplots):
    if ax is not None:
        return ax.figure, ax
    from ..plotting import new_figure

    return new_figure(width, height, **subplots)


def _bars(y, lo, hi):
    """Error-bar half-lengths, never negative (rounding can put a bound past ``y``)."""
    return np.maximum(np.vstack([y - lo, hi - y]), 0.0)


def _family(s, fam):
    return s[s["family"] == fam].sort_values("param", kind="stable")


def plot_tradeoff(data, *, ax=None):
    """Median length ratio against median minimum centre clearance, one point per setting.

    Bars span the quartiles over found paths.  Rings and discs start from the
    classical point (drawn last, on top, as a black diamond); labels sit on
    the side of their own family so that coinciding points (one ring and a
    disc of radius 1.5 give the same paths) stay readable.
    """
    s = _summary(data)
    fig, ax = _axes(ax)
    cl = s[s["family"] == "classical"]
    labels = []
    for fam in ("rings", "radius", "soft"):
        rows = _family(s, fam)
        rows = rows[np.isfinite(rows["length_ratio_median"])]
        if not len(rows):
            continue
        color, marker, label, prefix = _FAMILY[fam]
        x, y = rows["min_clearance_median"].to_numpy(), rows["length_ratio_median"].to_numpy()
        xerr = _bars(x, rows["min_clearance_q25"].to_numpy(), rows["min_clearance_q75"].to_numpy())
        yerr = _bars(y, rows["length_ratio_q25"].to_numpy(), rows["length_ratio_q75"].to_numpy())
        if fam in ("rings", "radius") and len(cl):  # the line starts at k = 0 / r = 0
            ax.plot(np.r_[cl["min_clearance_median"].iloc[0], x], np.r_[cl["length_ratio_median"].iloc[0], y],
                    color=color, linestyle="-" if fam == "rings" else ":", linewidth=0.9, zorder=2)
        ax.errorbar(x, y, xerr=xerr, yerr=yerr, color=color, marker=marker, markersize=3.5,
                    linestyle="none", elinewidth=0.4, capsize=1.5, label=label, zorder=3, alpha=0.9)
        labels += [(xi, yi, f"{prefix}{p:g}", color, fam) for xi, yi, p in zip(x, y, rows["param"], strict=False)]
    if len(cl):
        ax.plot(cl["min_clearance_median"], cl["length_ratio_median"], linestyle="none",
                marker=_FAMILY["classical"][1], color="black", markersize=4.5, zorder=4,
                label="classical A* (k = 0)")
    _place_labels(ax, labels)
    ax.set_xlabel("minimum centre clearance (cells; median, IQR)")
    ax.set_ylabel("length / classical length")
    ax.legend(frameon=False, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2, fontsize=5.5)
    return fig


def _place_labels(ax, labels):
    """Annotate each point on the first of eight sides where its text meets no other point or text."""
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    sx, sy = (x1 - x0) or 1.0, (y1 - y0) or 1.0
    pts = np.array([((x - x0) / sx, (y - y0) / sy) for x, y, *_ in labels]).reshape(-1, 2)
    first = {"rings": 0, "radius": 1, "soft": 2}
    sides = [(-1, 1), (1, 1), (1, -1), (-1, -1), (0, 1.4), (0, -1.6), (1.4, 0), (-1.6, 0)]
    placed = []
    for i, (x, y, text, color, fam) in enumerate(labels):
        p = pts[i]
        w = 0.018 * len(text)
        order = sides[first[fam]:] + sides[:first[fam]]
        best = order[0]
        for dx, dy in order:
            cx, cy = p[0] + dx * (w / 2 + 0.012), p[1] + dy * 0.035
            others = np.delete(pts, i, axis=0)
            hit = np.any((np.abs(others[:, 0] - cx) < w / 2 + 0.015) & (np.abs(others[:, 1] - cy) < 0.035)) \
                if len(others) else False
            hit = hit or any(abs(cx - qx) < (w + qw) / 2 and abs(cy - qy) < 0.04 for qx, qy, qw in placed)
            if not hit:
                best = (dx, dy)
                break
        dx, dy = best
        cx, cy = p[0] + dx * (w / 2 + 0.012), p[1] + dy * 0.035
        placed.append((cx, cy, w))
        ax.annotate(text, (x, y), xytext=(x0 + cx * sx, y0 + cy * sy), textcoords="data", fontsize=5.5,
                    color=color, ha="center", va="center", zorder=5)


def plot_success(data, *, ax=None):
    """Share of queries that still have a path, against the inflation amount.

    Rings are plotted against ``k`` and discs against ``r`` (both in cells),
    with Wilson 95% intervals; soft costs are horizontal lines, merged into
    one legend entry when they coincide.
    """
    s = _summary(data)
    fig, ax = _axes(ax)
    cl = s[s["family"] == "classical"]
    for fam in ("rings", "radius"):
        rows = _family(s, fam)
        if not len(rows):
            continue
        color, marker, label, _ = _FAMILY[fam]
        xs = np.r_[0.0, rows["param"].to_numpy()] if len(cl) else rows["param"].to_numpy()
        n = np.r_[cl["n"].iloc[0], rows["n"].to_numpy()] if len(cl) else rows["n"].to_numpy()
        p = np.r_[cl["success"].iloc[0], rows["success"].to_numpy()] if len(cl) else rows["success"].to_numpy()
        lo, hi = wilson_interval(np.round(p * n), n)
        ax.errorbar(xs, p, yerr=_bars(p, lo, hi), color=color, marker=marker, markersize=3.5,
                    linewidth=1.0, elinewidth=0.6, capsize=1.5, label=label,
                    linestyle="-" if fam == "rings" else ":")
    soft = s[s["family"] == "soft"]
    for value, group in soft.groupby("success", sort=True):
        cs = ", ".join(f"{c:g}" for c in group["param"])
        ax.axhline(value, color=_FAMILY["soft"][0], linewidth=0.9, linestyle=(0, (4, 2)),
                   label=f"soft cost, c = {cs}", zorder=1)
    ax.set_xlabel("inflation: rings k, or disc radius r (cells)")
    ax.set_ylabel("queries with a path")
    ax.set_ylim(-0.03, 1.03)
    ax.legend(frameon=False, loc="lower left")
    return fig


def plot_collisions(sensitivity, *, sigma_cells=0.2, radii_cells=(0.5, 1.0, 1.5), rule="no corner cutting",
                    axes=None):
    """Paired collision probability of ring paths and the classical range against ``k``.

    Parameters
    ----------
    sensitivity : DataFrame
        :func:`safenav.study.stats.sensitivity_table`.
    sigma_cells : float
        Noise level shown.
    radii_cells : sequence of float
        Robot radii, one colour each.
    rule : str
        Move rule rows of the table.
    axes : (Axes, Axes), optional
        Where to draw the probabilities and the closed share.

    Notes
    -----
    At each ``k`` the probabilities are over the queries ``k`` rings still
    solve (given a path was found); the shaded band spans the classical path
    on the same queries between the clearance-seeking and the
    clearance-avoiding tie-break, the open marker the path A* returns.  The
    lower panel is the share of queries ``k`` rings close.
    """
    t = sensitivity[(sensitivity["rule"] == rule) & np.isclose(sensitivity["sigma_cells"], sigma_cells)]
    if axes is None:
        fig, axes = _axes(None, 3.5, 3.2, nrows=2, sharex=True, gridspec_kw=dict(height_ratios=(3, 1)))
    top, bottom = axes
    fig = top.figure
    colors = ("#0072B2", "#D55E00", "#CC79A7", "#009E73", "#000000")
    for i, r in enumerate(radii_cells):
        d = t[np.isclose(t["radius_cells"], r)].sort_values("k")
        if not len(d):
            raise KeyError(f"no radius {r} in the table; it has {sorted(t['radius_cells'].unique())}")
        c = colors[i % len(colors)]
        k = d["k"].to_numpy()
        top.fill_between(k, d["p_classical_best"], d["p_classical_worst"], color=c, alpha=0.15, linewidth=0)
        top.plot(k, d["p_classical"], color=c, linestyle="none", marker="o", markerfacecolor="white",
                 markersize=3)
        top.plot(k, d["p_rings"], color=c, marker="o", markersize=3, linewidth=1.0, label=f"r = {r:g} cells")
    first = t[np.isclose(t["radius_cells"], radii_cells[0])].sort_values("k")
    bottom.bar(first["k"], first["closed"], width=0.5, color="#999999")
    top.set_ylabel("P(collision | path found)")
    top.set_ylim(-0.03, 1.03)
    top.legend(frameon=False, loc="upper right", title=f"rings, sigma = {sigma_cells:g} cells",
               title_fontsize=6, fontsize=6)
    top.set_title("bands, open marks: classical path on the same queries\n"
                  "(best to worst equally short path; returned path)", fontsize=6)
    bottom.set_ylabel("closed")
    bottom.set_ylim(0, 1)
    bottom.set_xlabel("virtual-obstacle rings k")
    bottom.set_xticks(first["k"])
    return fig


_MARK = {"holds": "\u2713", "fails": "\u00d7", "undecided": "?", "no collisions to reduce": "\u2013"}


def plot_sensitivity(sensitivity, *, panels=None, target=0.98, width=7.16):
    """Small multiples of the sigma x r x k sweep: best-case reduction as a heat map.

    One panel per ring count (and move rule); rows are robot radii, columns
    noise levels; the colour is the reduction of the collision probability
    against the best-case classical path on the same queries, the mark the
    verdict against ``target`` (check: holds, cross: fails, ?: the interval
    straddles it, dash: even the classical path never collides).
    """
    from matplotlib.colors import Normalize

    if panels is None:
        panels = [("no corner cutting", k) for k in sorted(sensitivity.loc[
            sensitivity["rule"] == "no corner cutting", "k"].unique())]
        if (sensitivity["rule"] == "corner cutting").any():
            panels.append(("corner cutting", 1))
    ncols = 3 if width < 5 else len(panels)
    nrows = int(np.ceil(len(panels) / ncols))
    fig, axes = _axes(None, width, 1.35 * nrows + 0.55, nrows=nrows, ncols=ncols, sharex=True, sharey=True,
                      squeeze=False)
    norm = Normalize(0.0, 1.0)
    image = None
    for a, (rule, k) in zip(axes.ravel(), panels, strict=False):
        d = sensitivity[(sensitivity["rule"] == rule) & (sensitivity["k"] == k)]
        sig = sorted(d["sigma_cells"].unique())
        rad = sorted(d["radius_cells"].unique())
        z = np.full((len(rad), len(sig)), np.nan)
        for _, row in d.iterrows():
            i, j = rad.index(row["radius_cells"]), sig.index(row["sigma_cells"])
            z[i, j] = np.clip(row["reduction_vs_best"], 0, 1) if np.isfinite(row["reduction_vs_best"]) else np.nan
            a.text(j, i, _MARK[row["verdict"]], ha="center", va="center", fontsize=6,
                   color="white" if np.isfinite(z[i, j]) and z[i, j] > 0.6 else "black")
        image = a.imshow(z, origin="lower", cmap="viridis", norm=norm, aspect="auto")
        a.set_xticks(range(len(sig)), [f"{v:g}" for v in sig], fontsize=5, rotation=90)
        a.set_yticks(range(len(rad)), [f"{v:g}" for v in rad], fontsize=5.5)
        closed = d["closed"].iloc[0] if len(d) else np.nan
        a.set_title(f"k = {k}{', corner cut' if rule == 'corner cutting' else ''}\n"
                    f"{100 * closed:.0f}% closed", fontsize=6)
    for a in axes.ravel()[len(panels):]:
        a.set_visible(False)
    for a in axes[-1]:
        a.set_xlabel("noise sigma (cells)", fontsize=6)
    for a in axes[:, 0]:
        a.set_ylabel("robot radius r (cells)", fontsize=6)
    if image is not None:
        bar = fig.colorbar(image, ax=axes, shrink=0.9, pad=0.01)
        bar.set_label(f"reduction vs best classical path\n(\u2713 CI >= {100 * target:.0f}%, "
                      "\u00d7 CI below)", fontsize=6)
    return fig


def plot_robots(table, *, sigma_m=0.02, axes=None):
    """TurtleBot3 study: collision probability given a path, and success, per setting.

    ``table`` is :func:`safenav.study.stats.robot_table`.  Rings are drawn
    against their clearance ``k x resolution`` (metres), Euclidean
    inflations against their radius; the classical path at 0.
    """
    t = table[np.isclose(table["sigma_m"], sigma_m)]
    if axes is None:
        fig, axes = _axes(None, 3.5, 3.0, nrows=2, sharex=True)
    top, bottom = axes
    fig = top.figure
    colors = ("#0072B2", "#D55E00")
    for i, (robot, d) in enumerate(t.groupby("robot", sort=False)):
        c = colors[i % 2]
        rings = d[d["setting"].str.startswith("rings_") | (d["setting"] == "classical")]
        eu = d[d["setting"].str.startswith("euclid")]
        for a, col in ((top, "p"), (bottom, "success")):
            a.plot(rings["inflation_m"], rings[col], color=c, marker="o", markersize=3, linewidth=0.9,
                   label=f"{robot}: rings" if a is bottom else None)
            a.plot(eu["inflation_m"], eu[col], color=c, marker="s", markersize=4, linestyle="none",
                   markerfacecolor="white", label=f"{robot}: Euclidean r, r + margin" if a is bottom else None)
        r = d["radius_m"].iloc[0]
        for a in (top, bottom):
            a.axvline(r, color=c, linewidth=0.5, linestyle=":")
    top.set_ylabel("P(collision | path found)")
    top.set_ylim(-0.03, 1.03)
    bottom.legend(frameon=False, fontsize=5, loc="lower left")
    top.set_title(f"lateral noise sigma = {100 * sigma_m:g} cm; dotted: robot radius", fontsize=6)
    bottom.set_ylabel("queries with a path")
    bottom.set_ylim(-0.03, 1.03)
    bottom.set_xlabel("inflation (m): k rings = k x 0.05 m, or Euclidean radius")
    return fig
