"""The search, frame by frame: an animation of the paper's A*.

:func:`search_history` runs :class:`safenav.teaching.stepwise.PaperSearch` once and
keeps, for every cell, the pick at which it was placed on the open list and
the pick at which it was closed, so the state after any number of picks is
one array expression (:meth:`SearchHistory.state`).  :func:`animate_search`
draws it as a :class:`matplotlib.animation.FuncAnimation`: closed cells
(expanded, Step 7) in sky blue, the open list in yellow, the current node
``S_k`` ringed in orange, and the path once the goal is picked.  Several maps
(the classical search and the safe one with ``k`` rings, say) are drawn side
by side **on the same frame clock**: frame ``i`` shows every panel after the
same number of picks, so the panels show which search finishes first.

In a notebook the animation shows itself as HTML and JavaScript
(:meth:`matplotlib.animation.Animation.to_jshtml`, frames embedded as PNG);
:func:`save_animation` writes a GIF with Pillow.  Keep the embedded output
small with ``max_frames`` (or ``stride``) and a low ``dpi``.  (This module
imports matplotlib; ``import safenav`` loads it only on first use.)
"""

import hashlib
import math
import re
from dataclasses import dataclass, field

import numpy as np
from matplotlib.animation import FuncAnimation

from .._shared.checks import check_number, check_numbers
from .._shared.output import check_output_path
from ..errors import InvalidOptionError
from ..maps.grid import require_grid
from ..maps.inflation import inflate
from .palette import BACKWARD_COLOR, CLOSED_COLOR, CURRENT_COLOR, OPEN_COLOR
from .stepwise import PaperResult

__all__ = [
    "BACKWARD_COLOR",
    "CLOSED",
    "CLOSED_BACKWARD",
    "CLOSED_COLOR",
    "CURRENT_COLOR",
    "FREE",
    "OBSTACLE",
    "OPEN",
    "OPEN_COLOR",
    "VIRTUAL",
    "SearchAnimation",
    "SearchHistory",
    "animate_search",
    "save_animation",
    "search_history",
]

#: Cell states of :meth:`SearchHistory.state`.
FREE, OBSTACLE, VIRTUAL, OPEN, CLOSED, CLOSED_BACKWARD = 0, 1, 2, 3, 4, 5


@dataclass(frozen=True)
class SearchHistory:
    """Every pick of one search, as arrays.

    Attributes
    ----------
    grid : Grid
    picks : ndarray of int, shape (n, 2)
        ``S_1 .. S_n`` in the order of Step 7.
    opened_at : ndarray of int, the grid's shape
        The pick after which a cell was first on the open list (0 for the
        start), -1 for a cell never opened.
    closed_at : ndarray of int
        The pick that closed it (1 for the start), -1 for a cell never picked.
    result : PaperResult
    label : str
        The algorithm's honest label.
    backward : ndarray of bool
        Cells closed by the backward search of bidirectional A*.

    Examples
    --------
    >>> import safenav as sn
    >>> h = search_history(sn.Grid.from_codes([[-1, 0, 0, -2]]))
    >>> h.n, h.picks.tolist(), h.opened_at.tolist(), h.label
    (4, [[0, 0], [0, 1], [0, 2], [0, 3]], [[0, 1, 2, 3]], 'A* (shortest)')
    """

    grid: object = field(repr=False)
    picks: np.ndarray = field(repr=False)
    opened_at: np.ndarray = field(repr=False)
    closed_at: np.ndarray = field(repr=False)
    result: PaperResult
    label: str = "A* (shortest)"
    backward: np.ndarray = field(repr=False, default=None)

    @property
    def n(self):
        """The number of picks."""
        return len(self.picks)

    def state(self, k):
        """The cells after ``k`` picks: FREE, OBSTACLE, VIRTUAL, OPEN or CLOSED.

        Examples
        --------
        >>> import safenav as sn
        >>> h = search_history(sn.Grid.from_codes([[-1, 0, 0, -2]]))
        >>> h.state(0).tolist(), h.state(2).tolist()
        ([[3, 0, 0, 0]], [[4, 4, 3, 0]])
        """
        k = min(max(int(check_number(k, "k")), 0), self.n)
        g = self.grid
        out = np.where(g.occupied, OBSTACLE, np.where(g.virtual, VIRTUAL, FREE))
        out[(self.opened_at >= 0) & (self.opened_at <= k)] = OPEN
        closed = (self.closed_at >= 1) & (self.closed_at <= k)
        out[closed] = CLOSED
        if self.backward is not None:
            out[closed & self.backward] = CLOSED_BACKWARD
        return out


def search_history(grid, start=None, goal=None, *, diagonal=None, corner_cutting=None,
                   heuristic="euclidean", algorithm="astar", weight=None):
    """Run a step-through search on ``grid`` and keep when each cell was opened and closed.

    Parameters are those of :func:`safenav.teaching.searches.teaching_search`
    (``algorithm`` one of :data:`safenav.teaching.stepwise.ALGORITHMS`).

    Returns
    -------
    SearchHistory
        For bidirectional A*, the cells closed by the search from the goal
        have the state :data:`CLOSED_BACKWARD`.

    Examples
    --------
    >>> import safenav as sn
    >>> h = search_history(sn.Grid.from_codes([[-1, 0, 0], [1, 1, 0], [-2, 0, 0]]))
    >>> h.n, h.result.cost, h.closed_at.tolist()
    (7, 60.0, [[1, 2, 3], [-1, -1, 4], [7, 6, 5]])
    >>> search_history(sn.Grid.from_codes([[-1, 0, 0, -2]]), algorithm="bidirectional").label
    'bidirectional A* (shortest)'
    """
    from .searches import teaching_search

    options = {"diagonal": diagonal, "corner_cutting": corner_cutting, "heuristic": heuristic,
               "detail": False}
    if weight is not None:
        options["weight"] = weight
    search = teaching_search(grid, start, goal, algorithm=algorithm, **options)
    opened = np.full(grid.shape, -1, np.int64)
    closed = np.full(grid.shape, -1, np.int64)
    backward = np.zeros(grid.shape, bool)
    opened[search.start] = 0
    if algorithm == "bidirectional":
        opened[search.goal] = 0
    picks = []
    for s in search:
        picks.append(s.node)
        if closed[s.node] < 0:
            closed[s.node] = s.k
            backward[s.node] = s.side == "backward"
        for q in s.added:
            if opened[q] < 0:
                opened[q] = s.k
    picks = np.array(picks, dtype=np.int64).reshape(-1, 2)
    return SearchHistory(grid, picks, opened, closed, search.result(), search.label, backward)


class SearchAnimation(FuncAnimation):
    """A :class:`~matplotlib.animation.FuncAnimation` that shows itself in a notebook.

    Made by :func:`animate_search`.

    Attributes
    ----------
    histories : list of SearchHistory
        One per panel.
    frame_picks : list of int
        The number of picks shown by each frame.

    Examples
    --------
    >>> import safenav as sn
    >>> anim = animate_search(sn.Grid.from_codes([[-1, 0, -2]]), max_frames=2, hold=0, dpi=20)
    >>> anim, anim.frame_picks
    (<SearchAnimation: 1 panel, 2 frames>, [0, 3])
    >>> print(anim.frame(-1).axes[0].get_title())
    search
    path 2.0 cells, 3 picks
    >>> "<script" in anim.to_jshtml()
    True
    """

    def to_jshtml(self, fps=None, embed_frames=True, default_mode=None):
        """:meth:`matplotlib.animation.Animation.to_jshtml` with a reproducible element id.

        matplotlib names the page's elements with a random ``uuid4``; here
        the id is a hash of the page itself, so re-executing a notebook gives
        identical bytes.
        """
        html = super().to_jshtml(fps=fps, embed_frames=embed_frames, default_mode=default_mode)
        for old in set(re.findall(r"_anim_img([0-9a-f]{32})", html)):
            stable = hashlib.sha1(html.replace(old, "").encode("utf-8")).hexdigest()[:32]
            html = html.replace(old, stable)
        return html

    def _repr_html_(self):
        return self.to_jshtml()

    def __repr__(self):
        panels = len(getattr(self, "histories", ()))
        return (f"<SearchAnimation: {panels} panel{'s' * (panels != 1)}, "
                f"{len(getattr(self, 'frame_picks', ()))} frames>")

    @property
    def figure(self):
        """The :class:`matplotlib.figure.Figure` the frames are drawn on."""
        return self._fig

    def frame(self, i):
        """Draw frame ``i`` (negative counts from the end) and return the figure."""
        n = len(self.frame_picks)
        i = check_number(i, "i", integer=True)
        if not -n <= i < n:
            raise InvalidOptionError(f"frame {i} out of range: the animation has {n} frames")
        self._func(i % n)
        return self._fig


def _check_frames(max_frames, stride, hold, interval, dpi):
    """The frame options as ints: whole numbers >= 1 (``hold`` >= 0; ``stride`` may be None)."""
    max_frames = check_number(max_frames, "max_frames", low=1, integer=True)
    stride = None if stride is None else check_number(stride, "stride", low=1, integer=True)
    hold = check_number(hold, "hold", low=0, integer=True)
    interval = check_number(interval, "interval", low=1, integer=True)
    dpi = check_number(dpi, "dpi", low=1, integer=True)
    return max_frames, stride, hold, interval, dpi


def _check_size(size):
    if size is None:
        return None
    if isinstance(size, (str, bytes)) or not isinstance(size, (tuple, list)) or len(size) != 2:
        raise TypeError(f"size must be a pair (width, height) of inches, got {size!r}")
    return tuple(check_numbers(size, "size", low=0, strict=True))


def _as_list(value, what):
    items = [value] if value is None or np.ndim(value) == 0 else list(value)
    if not items:
        raise InvalidOptionError(f"{what} must be a value or a non-empty sequence of them")
    return items


def _panels(grid, layers, algorithms, weight, titles):
    """``[(grid, algorithm, title)]``: one panel per number of rings and algorithm."""
    from .stepwise import algorithm_label

    panels = []
    for k in _as_list(layers, "layers"):
        g = grid if k is None else inflate(grid, layers=k)
        for a in _as_list(algorithms, "algorithm"):
            w = weight if a == "weighted_astar" else None
            if len(_as_list(algorithms, "algorithm")) > 1 or a != "astar":
                title = algorithm_label(a, w) + ("" if k is None else f", k = {k}")
            elif k is None:
                title = "search"
            else:
                title = "classical A*" if k == 0 else f"safe A*, k = {k}"
            panels.append((g, a, w, title))
    if titles is None:
        return panels
    if isinstance(titles, (str, bytes)) or not all(isinstance(t, str) for t in titles):
        raise TypeError(f"titles must be a sequence of str (one per panel), got {titles!r}")
    titles = list(titles)
    if len(titles) != len(panels):
        raise InvalidOptionError(f"{len(panels)} panels but {len(titles)} titles")
    return [(g, a, w, t) for (g, a, w, _), t in zip(panels, titles, strict=True)]


def _frame_picks(n_max, max_frames, stride, hold):
    """The number of picks each frame shows (the last one repeated ``hold`` times)."""
    if stride is None:
        stride = max(1, math.ceil(n_max / max(max_frames - 1, 1)))
    picks = [*range(0, n_max, stride), n_max]
    return picks + [n_max] * hold


def _overlay_colours():
    from matplotlib.colors import to_rgba

    colours = np.zeros((6, 4))
    colours[OPEN] = to_rgba(OPEN_COLOR, 0.85)
    colours[CLOSED] = to_rgba(CLOSED_COLOR, 0.75)
    colours[CLOSED_BACKWARD] = to_rgba(BACKWARD_COLOR, 0.75)
    return colours


def _draw_panels(axes, panels, hists, colours):
    """Draw each panel's map once; return its moving artists ``(ax, overlay, current, line, title)``."""
    from ..plotting import plot_grid

    artists = []
    for ax, (g, _, _, title), hist in zip(axes, panels, hists, strict=True):
        plot_grid(g, ax=ax, legend=False, title=title)
        rows, cols = g.shape
        overlay = ax.imshow(colours[hist.state(0)], extent=(-0.5, cols - 0.5, rows - 0.5, -0.5),
                            interpolation="nearest", zorder=2)
        (current,) = ax.plot([], [], "o", markersize=7, markerfacecolor="none",
                             markeredgecolor=CURRENT_COLOR, markeredgewidth=1.6, zorder=6)
        (line,) = ax.plot([], [], color="#0072B2", linewidth=1.6, zorder=4)
        artists.append((ax, overlay, current, line, title))
    return artists


def _legend(fig, ax, backward):
    from ..plotting import figure_legend

    ax.plot([], [], "s", color=OPEN_COLOR, markersize=5, label="open list")
    ax.plot([], [], "s", color=CLOSED_COLOR, markersize=5, label="closed (expanded)")
    if backward:
        ax.plot([], [], "s", color=BACKWARD_COLOR, markersize=5, label="closed from the goal")
    ax.plot([], [], "o", markerfacecolor="none", markeredgecolor=CURRENT_COLOR,
            label="current node $S_k$")
    ax.plot([], [], color="#0072B2", label="path")
    figure_legend(fig, ncol=5 if backward else 4)


def _frame_drawer(artists, hists, picks, colours):
    """The function that draws frame ``i`` on every panel (the same number of picks)."""

    def draw(i):
        t = picks[i]
        for (ax, overlay, current, line, title), hist in zip(artists, hists, strict=True):
            k = min(t, hist.n)
            overlay.set_data(colours[hist.state(k)])
            if 0 < k and t <= hist.n:
                r, c = hist.picks[k - 1]
                current.set_data([c], [r])
            else:
                current.set_data([], [])
            res = hist.result
            if t >= hist.n:
                p = res.path
                line.set_data(p[:, 1], p[:, 0])
                ax.set_title(f"{title}\n" + (f"path {res.length:.1f} cells, {hist.n} picks"
                                             if res.found else f"no path, {hist.n} picks"))
            else:
                line.set_data([], [])
                ax.set_title(f"{title}\npick {k} of {hist.n}")
        return []

    return draw


def animate_search(grid, start=None, goal=None, *, layers=None, algorithm="astar", weight=None,
                   diagonal=None, corner_cutting=None, heuristic="euclidean", max_frames=40,
                   stride=None, hold=3, interval=250, dpi=60, size=None, titles=None):
    """Animate a step-through search on ``grid``: expansions, open and closed lists, the path.

    Parameters
    ----------
    grid : Grid
    start, goal : (int, int), optional
        Default the grid's own.
    layers : int or sequence of int, optional
        Rings of virtual obstacles (``sn.inflate(grid, layers=k)``); a
        sequence draws one panel per entry side by side on the same frame
        clock, e.g. ``(0, 2)`` for the classical and the safe search.
        Default: one panel, the grid as it is.
    algorithm : str or sequence of str
        One of :data:`safenav.teaching.stepwise.ALGORITHMS` (default the
        paper's ``"astar"``); a sequence draws one panel per algorithm (per
        number of rings), each titled with its honest label.
    weight : float, optional
        The ``w`` of ``"weighted_astar"`` (default 2).
    diagonal, corner_cutting, heuristic
        As for :class:`safenav.teaching.stepwise.PaperSearch`.
    max_frames, stride : int
        Frames of the search (the last one included), or picks per frame
        (``stride``, default: enough for ``max_frames``).
    hold, interval, dpi : int
        Extra frames at the end showing the paths, milliseconds per frame,
        resolution of the frames (low keeps notebooks small).
    size : (float, float), optional
        Figure size in inches (default 3.2 inches per panel, 3.4 high).
    titles : sequence of str, optional
        One per panel.

    Returns
    -------
    SearchAnimation
        A :class:`matplotlib.animation.FuncAnimation`; in a notebook it shows
        itself (``_repr_html_`` is ``to_jshtml()``).  ``.histories`` holds
        the :class:`SearchHistory` of each panel.

    Raises
    ------
    InvalidOptionError
        For a non-positive ``max_frames``, ``stride``, ``interval`` or
        ``dpi``, a negative ``hold``, an unknown algorithm, or titles that
        do not match the panels.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 1, 1, 0],
    ...                         [0, 0, 0, 0, 0], [0, 0, 0, 0, -2]])
    >>> anim = animate_search(g, layers=(0, 1), max_frames=5)
    >>> anim.frame_picks, [h.n for h in anim.histories]
    ([0, 4, 8, 12, 13, 13, 13, 13], [13, 13])
    >>> both = animate_search(g, algorithm=("astar", "dijkstra"), max_frames=3)
    >>> [h.label for h in both.histories], [h.n for h in both.histories]
    (['A* (shortest)', 'Dijkstra (shortest)'], [13, 23])
    """
    require_grid(grid)
    max_frames, stride, hold, interval, dpi = _check_frames(max_frames, stride, hold, interval, dpi)
    size = _check_size(size)
    if weight is not None and "weighted_astar" not in _as_list(algorithm, "algorithm"):
        raise InvalidOptionError("weight= is the option of algorithm='weighted_astar', which is not among "
                                 f"the algorithms {algorithm!r}")
    panels = _panels(grid, layers, algorithm, weight, titles)
    start = grid.start if start is None else start
    goal = grid.goal if goal is None else goal
    hists = [search_history(g, start, goal, diagonal=diagonal, corner_cutting=corner_cutting,
                            heuristic=heuristic, algorithm=a, weight=w) for g, a, w, _ in panels]
    picks = _frame_picks(max(h.n for h in hists), max_frames, stride, hold)
    return _build(panels, hists, picks, size=size, dpi=dpi, interval=interval)


def _build(panels, hists, picks, *, size, dpi, interval):
    """The figure and the :class:`SearchAnimation` of the panels' histories."""
    from ..plotting import new_figure

    w, h = size or (3.2 * len(panels), 3.4)
    fig, axes = new_figure(w, h, ncols=len(panels), squeeze=False)
    fig.set_dpi(dpi)
    axes = list(axes.ravel())
    colours = _overlay_colours()
    artists = _draw_panels(axes, panels, hists, colours)
    _legend(fig, axes[0], any(hh.backward.any() for hh in hists))
    draw = _frame_drawer(artists, hists, picks, colours)
    draw(0)
    # lay the figure out once (the titles keep two lines), then keep it: a constrained
    # layout recomputed for every frame would double the time to render the animation
    fig.draw_without_rendering()
    fig.set_layout_engine("none")
    anim = SearchAnimation(fig, draw, frames=len(picks), interval=interval, blit=False,
                           repeat=True)
    # a pyplot-free figure is never shown by a GUI event loop: the animation is rendered by
    # to_jshtml() or save_animation(), so matplotlib's "deleted without rendering" warning
    # would only be noise
    anim._draw_was_started = True
    anim.histories = hists
    anim.frame_picks = picks
    anim.dpi = dpi
    anim.interval_ms = interval
    return anim


def save_animation(anim, path, *, fps=None, dpi=None):
    """Write an animation of :func:`animate_search` as a GIF (Pillow) or an HTML page.

    Parameters
    ----------
    anim : matplotlib.animation.Animation
    path : str or Path
        Ending in ``.gif`` (Pillow) or ``.html`` (the ``to_jshtml`` page).
    fps : float, optional
        Frames per second (default: from the animation's interval).
    dpi : int, optional
        Default the animation's own.

    Returns
    -------
    pathlib.Path

    Examples
    --------
    >>> import safenav as sn, tempfile, pathlib
    >>> anim = animate_search(sn.Grid.from_codes([[-1, 0, -2]]), max_frames=2, hold=0)
    >>> with tempfile.TemporaryDirectory() as d:
    ...     out = save_animation(anim, pathlib.Path(d) / "search.gif")
    ...     out.suffix, out.stat().st_size > 0
    ('.gif', True)
    """
    from matplotlib.animation import Animation

    if not isinstance(anim, Animation):
        raise TypeError(f"expected a matplotlib animation (from animate_search), got {type(anim).__name__}")
    path = check_output_path(path, suffixes=(".gif", ".html"), what="path")
    suffix = path.suffix.lower()
    if fps is not None:
        check_number(fps, "fps", low=0, strict=True)
    if dpi is not None:
        check_number(dpi, "dpi", low=1, integer=True)
    dpi = dpi or getattr(anim, "dpi", 60)
    if suffix == ".html":
        path.write_text(anim.to_jshtml(fps=fps), encoding="utf-8")
        return path
    from matplotlib.animation import PillowWriter

    fps = fps or 1000.0 / getattr(anim, "interval_ms", 250)
    anim.save(path, writer=PillowWriter(fps=fps), dpi=dpi)
    return path
