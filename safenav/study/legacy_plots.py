"""Figures of the former random-map study (:func:`safenav.sweep`, deprecated), kept until 0.4.0.

``plot_*`` functions draw one table of a sweep (:func:`safenav.summarize`,
:func:`safenav.study.stats.sensitivity_table`, ...) on ``ax`` (a new figure when
None) and return the figure.  The study's figures are now those of
:mod:`safenav.study.plots`.
"""

import contextlib
import numbers

import numpy as np

from ..errors import InvalidOptionError, check_choice
from ..safety.robot import wilson_interval
from ._checks import check_axes, check_frame, check_number, check_numbers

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
_TRADEOFF = ("family", "param", "length_ratio_median", "length_ratio_q25", "length_ratio_q75",
             "min_clearance_median", "min_clearance_q25", "min_clearance_q75")
_SUCCESS = ("family", "param", "n", "success")
_SENSITIVITY = ("rule", "k", "sigma_cells", "radius_cells", "closed")
_SENS_WHAT = "a sensitivity table (safenav.study.stats.sensitivity_table)"


def figure_width(width):
    """Inches for ``width``: ``"single"`` 3.5, ``"double"`` 7.16, or a positive number.

    Examples
    --------
    >>> figure_width("single"), figure_width("double"), figure_width(5)
    (3.5, 7.16, 5.0)
    >>> figure_width("wide")
    Traceback (most recent call last):
    ...
    safenav.errors.InvalidOptionError: width must be 'single', 'double' or inches, got 'wide'
    """
    if isinstance(width, str):
        if width not in _WIDTHS:
            raise InvalidOptionError(f"width must be 'single', 'double' or inches, got {width!r}")
        return _WIDTHS[width]
    if isinstance(width, (bool, np.bool_)) or not isinstance(width, numbers.Real):
        raise TypeError(f"width must be 'single', 'double' or a number of inches, got {width!r}")
    if not (0 < width < 50):
        raise InvalidOptionError(f"width must be between 0 and 50 inches, got {width!r}")
    return float(width)


def style_context(style):
    """The house style (``"safenav"``) as a context manager, or no change (None)."""
    from ..plotting import style as house

    if style is None:
        return contextlib.nullcontext()
    check_choice(style, ("safenav",), "style")
    return house()


def _values(column):
    """The distinct values of a column as plain floats, for messages."""
    return sorted({float(v) for v in column})


def _summary(data, columns):
    """A sweep's summary: :func:`safenav.study.stats.summarize` of a sweep, or a summary as given."""
    check_frame(data, "data", what="a sweep or its summary (safenav.study.run.summarize)")
    if "map_id" in data.columns:
        from .stats import summarize

        return summarize(data)
    return check_frame(data, "data", columns, what="a sweep or its summary (safenav.study.run.summarize)")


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

    Parameters
    ----------
    data : pandas.DataFrame
        A sweep, or its :func:`safenav.study.run.summarize`.
    ax : matplotlib.axes.Axes, optional
        Where to draw; default a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import warnings
    >>> import matplotlib.pyplot as plt
    >>> from safenav.study.run import summarize, sweep
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(3, 2, layers=(0, 1, 2), cc_layers=(), radii_cells=(1.5,), soft=(), tie_breaks=False,
    ...                robot_radii_cells=(0.5,), sigmas_cells=(0.0,), executor="serial", progress=False)
    >>> fig = plot_tradeoff(summarize(df))
    >>> len(fig.axes), fig.axes[0].get_ylabel()
    (1, 'length / classical length')
    >>> plt.close(fig)
    """
    ax = check_axes(ax, "ax")
    s = _summary(data, _TRADEOFF)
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

    Parameters
    ----------
    data : pandas.DataFrame
        A sweep, or its :func:`safenav.study.run.summarize`.
    ax : matplotlib.axes.Axes, optional
        Where to draw; default a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import warnings
    >>> import matplotlib.pyplot as plt
    >>> from safenav.study.run import sweep
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(3, 2, layers=(0, 1, 2), cc_layers=(), radii_cells=(1.5,), soft=(1.0,), tie_breaks=False,
    ...                robot_radii_cells=(0.5,), sigmas_cells=(0.0,), executor="serial", progress=False)
    >>> fig = plot_success(df)   # a sweep is summarised first
    >>> fig.axes[0].get_legend_handles_labels()[1]
    ['soft cost, c = 1', 'rings (k layers)', 'disc (radius r cells)']
    >>> plt.close(fig)
    """
    ax = check_axes(ax, "ax")
    s = _summary(data, _SUCCESS)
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

    Raises
    ------
    TypeError
        For a table that is not a DataFrame, axes that are not two Axes, or a number of the wrong type.
    InvalidOptionError
        For a table that is not a sensitivity table, an unknown rule, or a noise level or radius
        the table does not have.

    Examples
    --------
    >>> import warnings
    >>> import matplotlib.pyplot as plt
    >>> from safenav.study.run import sweep
    >>> from safenav.study.stats import sensitivity_table
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(3, 2, layers=(0, 1, 2), cc_layers=(), radii_cells=(), soft=(), robot_radii_cells=(0.5, 1.0),
    ...                sigmas_cells=(0.0, 0.2), n_samples=8, executor="serial", progress=False)
    >>> fig = plot_collisions(sensitivity_table(df, n_boot=50), radii_cells=(0.5, 1.0))
    >>> len(fig.axes), fig.axes[1].get_xlabel()
    (2, 'virtual-obstacle rings k')
    >>> plt.close(fig)
    """
    check_frame(sensitivity, "sensitivity", (*_SENSITIVITY, "p_classical", "p_classical_best",
                                             "p_classical_worst", "p_rings"), what=_SENS_WHAT)
    check_choice(rule, ("no corner cutting", "corner cutting"), "rule")
    check_number(sigma_cells, "sigma_cells")
    check_numbers(radii_cells, "radii_cells")
    radii_cells = tuple(radii_cells)  # in the order given: one colour each
    if not radii_cells:
        raise InvalidOptionError("radii_cells must name at least one robot radius")
    axes = check_axes(axes, "axes", 2)
    t = sensitivity[(sensitivity["rule"] == rule) & np.isclose(sensitivity["sigma_cells"], sigma_cells)]
    if not len(t):
        raise InvalidOptionError(f"no rows of rule {rule!r} at sigma_cells={sigma_cells!r} in the table; it has "
                                 f"sigma_cells {_values(sensitivity['sigma_cells'])}")
    for r in radii_cells:
        if not np.isclose(t["radius_cells"], r).any():
            raise InvalidOptionError(f"no radius {r} in the table; it has {_values(t['radius_cells'])}")
    if axes is None:
        fig, axes = _axes(None, 3.5, 3.2, nrows=2, sharex=True, gridspec_kw=dict(height_ratios=(3, 1)))
    top, bottom = axes
    fig = top.figure
    colors = ("#0072B2", "#D55E00", "#CC79A7", "#009E73", "#000000")
    for i, r in enumerate(radii_cells):
        d = t[np.isclose(t["radius_cells"], r)].sort_values("k")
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

    Parameters
    ----------
    sensitivity : pandas.DataFrame
        :func:`safenav.study.stats.sensitivity_table`.
    panels : sequence of (rule, k), optional
        Default every ring count without corner cutting, then ``k = 1`` with it.
    target : float
        The reduction the verdict is against, in (0, 1].
    width : float or {"single", "double"}
        Figure width (:func:`figure_width`).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import warnings
    >>> import matplotlib.pyplot as plt
    >>> from safenav.study.run import sweep
    >>> from safenav.study.stats import sensitivity_table
    >>> with warnings.catch_warnings():  # sweep is deprecated (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     df = sweep(3, 2, layers=(0, 1, 2), cc_layers=(0, 1), radii_cells=(), soft=(), robot_radii_cells=(0.5,),
    ...                sigmas_cells=(0.0, 0.2), n_samples=8, executor="serial", progress=False)
    >>> fig = plot_sensitivity(sensitivity_table(df, n_boot=50), width="single")
    >>> [a.get_title().splitlines()[0] for a in fig.axes if a.get_visible() and a.get_title()]
    ['k = 1', 'k = 2', 'k = 1, corner cut']
    >>> plt.close(fig)
    """
    from matplotlib.colors import Normalize

    check_frame(sensitivity, "sensitivity", (*_SENSITIVITY, "reduction_vs_best", "verdict"), what=_SENS_WHAT)
    width = figure_width(width)
    check_number(target, "target", strict=True, hi=1.0)
    unknown = sorted(set(sensitivity["verdict"]) - set(_MARK))
    if unknown:
        raise InvalidOptionError(f"sensitivity has verdicts {unknown}: it is not {_SENS_WHAT}")
    if panels is None:
        panels = [("no corner cutting", k) for k in sorted(sensitivity.loc[
            sensitivity["rule"] == "no corner cutting", "k"].unique())]
        if (sensitivity["rule"] == "corner cutting").any():
            panels.append(("corner cutting", 1))
    else:
        if isinstance(panels, (str, bytes)) or not hasattr(panels, "__iter__"):
            raise TypeError(f"panels must be a sequence of (rule, k) pairs, got {type(panels).__name__}")
        panels = list(panels)
        for panel in panels:
            if isinstance(panel, (str, bytes)) or not hasattr(panel, "__len__") or len(panel) != 2:
                raise TypeError(f"panels must hold (rule, k) pairs, got {panel!r}")
            rule, k = panel
            check_choice(rule, ("no corner cutting", "corner cutting"), "a panel's rule")
            if not ((sensitivity["rule"] == rule) & (sensitivity["k"] == k)).any():
                raise InvalidOptionError(f"panel {panel!r}: the table has no rows of rule {rule!r} with k = {k!r}")
    if not panels:
        raise InvalidOptionError("sensitivity has no rows to draw (no ring count with a baseline)")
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

    Raises
    ------
    TypeError
        For a table that is not a DataFrame, axes that are not two Axes, or a noise level that is not
        a number.
    InvalidOptionError
        For a table that is not a robot table, or a noise level it does not have.

    Examples
    --------
    >>> import warnings
    >>> import matplotlib.pyplot as plt
    >>> import safenav as sn
    >>> from safenav.study.run import robot_study
    >>> with warnings.catch_warnings():  # robot_study runs the deprecated sweep (removal in 0.4.0)
    ...     warnings.simplefilter("ignore", FutureWarning)
    ...     _, table = robot_study([sn.DiscRobot(radius_m=0.1, name="small")], n_maps=2, queries_per_map=1,
    ...                            shape=(24, 24), resolution_m=0.1, sigmas_m=(0.0, 0.02), n_samples=4,
    ...                            executor="serial", progress=False)
    >>> fig = plot_robots(table, sigma_m=0.02)
    >>> len(fig.axes), fig.axes[1].get_ylabel()
    (2, 'queries with a path')
    >>> plt.close(fig)
    """
    check_frame(table, "table", ("robot", "radius_m", "setting", "inflation_m", "sigma_m", "p", "success"),
                what="a robot table (safenav.study.stats.robot_table)")
    check_number(sigma_m, "sigma_m")
    axes = check_axes(axes, "axes", 2)
    t = table[np.isclose(table["sigma_m"], sigma_m)]
    if not len(t):
        raise InvalidOptionError(f"no rows at sigma_m={sigma_m!r} in the table; it has sigma_m "
                                 f"{_values(table['sigma_m'])}")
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
