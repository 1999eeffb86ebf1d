"""The step-through drawn on the grid, and a widget to step it.

:func:`plot_search` draws a step-through search
(:class:`safenav.teaching.stepwise.PaperSearch` or
:class:`safenav.teaching.bidirectional.BidirectionalSearch`) after ``k``
picks, as Red Blob Games' and PathFinding.js's pages do: the closed set
(expanded, Step 7) in sky blue, the open list in yellow, on each of their
cells ``G`` (top left), ``H`` (top right) and ``F`` (bottom) in the paper's
units rounded to one decimal, an arrow to each cell's parent, and the
current pick ``S_k`` outlined in orange.  The backward search of
bidirectional A* is drawn in reddish purple.  :func:`step_widget` puts the
figure behind step / back / play controls.

Each text artist has a ``gid`` ``"G (r, c)"``, ``"H (r, c)"`` or ``"F (r, c)"``,
so a test can read the numbers of a cell.  (Imports matplotlib.)
"""

import numpy as np

from .._shared.checks import check_number
from .palette import BACKWARD_COLOR, CLOSED_COLOR, CURRENT_COLOR, OPEN_COLOR

__all__ = ["BACKWARD_COLOR", "StepState", "plot_search", "state_at", "step_widget"]



class StepState:
    """One search's state after ``k`` picks, as plain data.

    Attributes
    ----------
    side : str
        ``"forward"`` or ``"backward"``.
    closed : dict
        Closed node -> ``(F, G, H, parent)`` (paper units; the values at its pick).
    open : dict
        Open node -> ``(F, G, H, parent)``.
    current : (int, int) or None
        The last pick of this search (None before its first).
    """

    __slots__ = ("closed", "current", "open", "side")

    def __init__(self, side, closed, open_, current):
        self.side, self.closed, self.open, self.current = side, closed, open_, current

    def __repr__(self):
        return (f"StepState({self.side}: {len(self.closed)} closed, {len(self.open)} open, "
                f"current {self.current})")


def state_at(search, k):
    """The state of each search (one, or two for bidirectional A*) after ``k`` picks.

    Parameters
    ----------
    search : PaperSearch or BidirectionalSearch
    k : int
        Picks (0: only the start is open); past the end, the end.

    Returns
    -------
    list of StepState

    Examples
    --------
    >>> import safenav as sn
    >>> from safenav.teaching.stepwise import PaperSearch
    >>> [st] = state_at(PaperSearch(sn.Grid.from_codes([[-1, 0, -2]])), 1)
    >>> st.closed, sorted(st.open)
    ({(0, 0): (20.0, 0.0, 20.0, None)}, [(0, 1)])
    """
    _require_search(search)
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)):
        raise TypeError(f"step must be a whole number of picks, got {type(k).__name__}")
    check_number(k, "step", low=0, integer=True)
    steps = search.history()[:int(k)]
    sides = ([("forward", search.forward), ("backward", search.backward)]
             if hasattr(search, "forward") else [("forward", search)])
    out = []
    for name, one in sides:
        mine = [s for s in steps if s.side == name]
        closed = {s.node: (s.F, s.G, s.H, s.parent) for s in mine}
        if mine:
            opened = {e.node: (e.F, e.G, e.H, e.parent) for e in mine[-1].open}
        else:
            opened = {e.node: (e.F, e.G, e.H, e.parent) for e in one.initial_open}
        out.append(StepState(name, closed, opened, mine[-1].node if mine else None))
    return out


def _require_search(search):
    # a step-through search by what it offers (this module sits below stepwise and bidirectional,
    # whose plot methods call it): its history and its first open list, or two searches
    if not callable(getattr(search, "history", None)) or not (
            hasattr(search, "initial_open") or hasattr(search, "forward")):
        raise TypeError(f"search must be a PaperSearch or a BidirectionalSearch (teaching_search(grid, ...)), "
                        f"got {type(search).__name__}")
    return search


def _fmt(v):
    text = f"{v:.1f}"
    return text[:-2] if text.endswith(".0") else text


def _cell_texts(ax, cell, values, size):
    f, g, h, _ = values
    r, c = cell
    for name, v, dx, dy, ha, va in (("G", g, -0.45, -0.42, "left", "top"),
                                    ("H", h, 0.45, -0.42, "right", "top"),
                                    ("F", f, 0.0, 0.44, "center", "bottom")):
        t = ax.text(c + dx, r + dy, f"{name} {_fmt(v)}" if name == "F" else _fmt(v),
                    ha=ha, va=va, fontsize=size * (1.15 if name == "F" else 1.0), zorder=7,
                    fontweight="bold" if name == "F" else "normal")
        t.set_gid(f"{name} {cell}")


def _arrows(ax, entries, color):
    tails = [(n, p) for n, (_, _, _, p) in entries.items() if p is not None]
    if not tails:
        return
    xy = np.array([(n[1], n[0]) for n, _ in tails], float)
    uv = np.array([(p[1] - n[1], p[0] - n[0]) for n, p in tails], float) * 0.3
    ax.quiver(xy[:, 0], xy[:, 1], uv[:, 0], uv[:, 1], angles="xy", scale_units="xy", scale=1,
              color=color, alpha=0.55, width=0.005, headwidth=4, headlength=4,
              zorder=6)


def _font_size(shape, ax):
    fig = ax.figure
    w_in = ax.get_position().width * fig.get_figwidth()
    return float(np.clip(w_in * 72 / max(shape[1], 1) / 6.8, 2.5, 8.0))


def plot_search(search, *, step, ax=None, numbers=True, arrows=True, title=None):
    """Draw ``search`` after ``step`` picks (see the module); return the figure.

    Examples
    --------
    >>> import safenav as sn
    >>> from safenav.teaching.stepwise import PaperSearch
    >>> fig = plot_search(PaperSearch(sn.Grid.from_codes([[-1, 0, 0], [1, 1, -2]])), step=2)
    >>> [t.get_text() for t in fig.axes[0].texts if t.get_gid() == "F (0, 2)"]
    ['F 30']
    """
    from matplotlib.colors import to_rgba
    from matplotlib.patches import Rectangle

    from ..plotting import plot_grid

    states = state_at(search, step)
    if title is not None and not isinstance(title, str):
        raise TypeError(f"title must be a str, got {type(title).__name__}")
    n = len(search.history())
    k = min(int(step), n)
    if title is None:
        title = f"{search.label}: pick {k} of {n}"
    fig = plot_grid(search.grid, ax=ax, legend=False, title=title)
    ax = fig.axes[0] if ax is None else ax
    rows, cols = search.grid.shape
    rgba = np.zeros((rows, cols, 4))
    for st in states:
        shade = to_rgba(CLOSED_COLOR if st.side == "forward" else BACKWARD_COLOR, 0.7)
        for cell in st.closed:
            rgba[cell] = shade
        for cell in st.open:
            if not rgba[cell][3]:
                rgba[cell] = to_rgba(OPEN_COLOR, 0.8)
    ax.imshow(rgba, extent=(-0.5, cols - 0.5, rows - 0.5, -0.5), interpolation="nearest",
              zorder=2)
    size = _font_size((rows, cols), ax)
    for st in states:
        entries = {**st.open, **st.closed}
        if numbers:
            for cell, values in entries.items():
                _cell_texts(ax, cell, values, size)
        if arrows:
            _arrows(ax, entries, "#333333" if st.side == "forward" else "#7a2c5a")
        if st.current is not None and k > 0:
            r, c = st.current
            ax.add_patch(Rectangle((c - 0.5, r - 0.5), 1, 1, fill=False, edgecolor=CURRENT_COLOR,
                                   linewidth=2.4, zorder=8, gid=f"current {st.side}"))
    return fig


def step_widget(search, *, interval_ms=600, numbers=None):
    """Step / back / play controls over :func:`plot_search` of ``search``.

    Parameters
    ----------
    search : PaperSearch or BidirectionalSearch
    interval_ms : int
        Milliseconds per pick while playing.
    numbers : bool, optional
        Write G/H/F on the cells (default: on maps of at most 20 x 20 cells,
        where they are legible).

    Returns
    -------
    ipywidgets.VBox
        The controls above an Output with the figure; ``box.show(k)`` draws
        pick ``k`` (the slider calls it), ``box.slider`` is the pick slider.

    Examples
    --------
    >>> import safenav as sn
    >>> from safenav.teaching.stepwise import PaperSearch
    >>> box = step_widget(PaperSearch(sn.Grid.from_codes([[-1, 0, -2]])))
    >>> box.slider.max, box.slider.value
    (3, 0)
    >>> box.children[0].children[2].click()   # "step"
    >>> box.slider.value
    1
    """
    import ipywidgets as w
    from matplotlib.figure import Figure

    _require_search(search)
    interval_ms = check_number(interval_ms, "interval_ms", low=1, integer=True)
    n = len(search.history())
    slider = w.IntSlider(value=0, min=0, max=n, description="pick", continuous_update=False)
    play = w.Play(value=0, min=0, max=n, interval=int(interval_ms), description="play")
    w.jslink((play, "value"), (slider, "value"))
    back, fwd = w.Button(description="back"), w.Button(description="step")
    out = w.Output()
    out.add_class("safenav-stepview")
    rows, cols = search.grid.shape
    scale = min(0.95, 8.0 / max(rows, cols))
    numbers = max(rows, cols) <= 20 if numbers is None else bool(numbers)

    def show(k):
        fig = Figure(figsize=(max(3.0, cols * scale), max(2.2, rows * scale + 0.6)), dpi=90,
                     layout="constrained")
        ax = fig.add_subplot()
        plot_search(search, step=k, ax=ax, numbers=numbers, arrows=numbers)
        out.outputs = ()
        out.append_display_data(fig)

    slider.observe(lambda change: show(change["new"]), names="value")
    back.on_click(lambda _: setattr(slider, "value", max(0, slider.value - 1)))
    fwd.on_click(lambda _: setattr(slider, "value", min(n, slider.value + 1)))
    box = w.VBox([w.HBox([play, back, fwd, slider]), out])
    box.show, box.slider = show, slider
    show(0)
    return box
