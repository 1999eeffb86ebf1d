"""Bidirectional A*, one pick at a time (for teaching).

:class:`BidirectionalSearch` runs two :class:`safenav.teaching.stepwise.PaperSearch`
at once, one from the start towards the goal (``"forward"``) and one from
the goal towards the start (``"backward"``), and picks from them in turn.
Whenever a node has a ``G`` from both searches, ``mu = G_forward + G_backward``
is the length of a path through it; the search keeps the shortest such
meeting.  It stops when ``mu`` is no larger than the larger of the two
searches' smallest ``F``: every path not yet seen must leave one search's
closed set through a node of its open list, and so costs at least that
node's ``F`` (the heuristic never overestimates).  With an admissible,
consistent heuristic (``"euclidean"``, ``"octile"``, ``"zero"``) the path is
therefore a shortest one, and the costs are compared in the same exact
units as :class:`PaperSearch`.
"""

import math
from dataclasses import replace

from ..errors import InvalidOptionError, check_choice
from .stepwise import HEURISTICS, PaperResult, PaperSearch, _found_result, algorithm_label, backtrack

__all__ = ["BidirectionalSearch"]

_CONSISTENT = ("euclidean", "octile", "zero")


class BidirectionalSearch:
    """A* from both ends at once, alternating picks (``Step.side`` says which search).

    Parameters
    ----------
    grid : Grid
    start, goal : (int, int), optional
        Default the grid's own.
    diagonal, corner_cutting
        As for :class:`safenav.teaching.stepwise.PaperSearch` (both searches).
    heuristic : {"euclidean", "octile", "zero"}
        Each search's ``H`` towards its own target (the goal, or the start);
        ``"zero"`` makes it bidirectional Dijkstra.
    detail : bool
        Put each search's open and closed lists into its steps.

    Attributes
    ----------
    forward, backward : PaperSearch
        The two searches (``backward`` runs from the goal to the start).
    meet : (int, int) or None
        The node of the shortest meeting found so far.

    Examples
    --------
    >>> import safenav as sn
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, 0, 0, -2]])
    >>> search = BidirectionalSearch(g)
    >>> [(s.side[0], s.node[1]) for s in search]
    [('f', 0), ('b', 6), ('f', 1), ('b', 5), ('f', 2), ('b', 4)]
    >>> r = search.result()
    >>> r.cost, r.expanded, search.meet
    (60.0, 6, (0, 3))
    """

    algorithm = "bidirectional"
    weight = 1.0

    def __init__(self, grid, start=None, goal=None, *, diagonal=None, corner_cutting=None,
                 heuristic="euclidean", detail=True):
        if callable(heuristic) or (isinstance(heuristic, str) and heuristic in HEURISTICS
                                   and heuristic not in _CONSISTENT):
            raise InvalidOptionError(
                f"bidirectional A* needs a consistent heuristic {_CONSISTENT} for its "
                f"stopping rule, got {heuristic!r}")
        check_choice(heuristic, _CONSISTENT, "heuristic")
        opts = {"diagonal": diagonal, "corner_cutting": corner_cutting, "heuristic": heuristic,
                "detail": detail}
        self.forward = PaperSearch(grid, start, goal, **opts)
        self.backward = PaperSearch(grid, self.forward.goal, self.forward.start, **opts)
        self.grid, self.start, self.goal = grid, self.forward.start, self.forward.goal
        self.diagonal, self.heuristic, self.detail = self.forward.diagonal, heuristic, detail
        self._mu, self.meet = math.inf, None
        self._steps = []
        self._end = "start_is_goal" if self.start == self.goal else None
        self._history = None

    label = property(lambda self: algorithm_label("bidirectional"), doc="The honest label.")
    closed_at_start = property(lambda self: self.forward.closed_at_start)

    def __repr__(self):
        g = self.grid
        state = f"{len(self._steps)} picks, {self.open_size} open"
        if self._end is not None:
            state += f", {self._end}"
        return (f"BidirectionalSearch({self.label}, {g.shape[0]} x {g.shape[1]} grid, start "
                f"{self.start}, goal {self.goal}, diagonal={self.diagonal!r}: {state})")

    @property
    def done(self):
        """Whether the search has ended."""
        return self._end is not None

    @property
    def picks(self):
        """Picks made so far (both searches)."""
        return len(self._steps)

    @property
    def open_size(self):
        """Nodes on the two open lists."""
        return self.forward.open_size + self.backward.open_size

    @property
    def mu(self):
        """The length of the shortest meeting so far in paper units (inf before one)."""
        if self.meet is None:
            return math.inf
        f, b = self.forward._gof[self.meet], self.backward._gof[self.meet]
        return self.forward._g(f[1] + b[1], f[2] + b[2])

    def step(self):
        """One pick of the search whose turn it is; None once the search has ended."""
        if self._end is not None:
            return None
        side, other, name = ((self.forward, self.backward, "forward") if len(self._steps) % 2 == 0
                             else (self.backward, self.forward, "backward"))
        st = side.step()
        if st is None:
            self._end = "no_path"
            return None
        for q in (st.node, *st.added, *st.updated):
            if q in other._gof:
                total = side._gof[q][0] + other._gof[q][0]
                if total < self._mu:
                    self._mu, self.meet = total, q
        st = replace(st, k=len(self._steps) + 1, side=name)
        self._steps.append(st)
        lows = [s.min_key() for s in (self.forward, self.backward)]
        if st.goal or (self.meet is not None and (None in lows or self._mu <= max(lows))):
            self._end = "found"
        elif None in lows:
            self._end = "no_path"
        return st

    def __iter__(self):
        return self

    def __next__(self):
        step = self.step()
        if step is None:
            raise StopIteration
        return step

    def run(self):
        """Carry out every remaining pick; return them as a list of :class:`Step`."""
        return list(self)

    def options(self):
        """The keyword options that make the same search again."""
        return {"start": self.start, "goal": self.goal, "diagonal": self.diagonal,
                "heuristic": self.heuristic, "algorithm": "bidirectional", "weight": None}

    def history(self):
        """Every step of the whole search, with detail (made once, by a fresh search)."""
        if self._history is None:
            self._history = BidirectionalSearch(self.grid, self.start, self.goal,
                                                diagonal=self.diagonal, heuristic=self.heuristic,
                                                detail=True).run()
        return self._history

    def plot(self, step=None, *, ax=None, numbers=True, arrows=True):
        """Draw the two searches after ``step`` picks (as :meth:`PaperSearch.plot`)."""
        from .stepview import plot_search

        return plot_search(self, step=self.picks if step is None else step, ax=ax,
                           numbers=numbers, arrows=arrows)

    def result(self):
        """The :class:`safenav.teaching.stepwise.PaperResult` (runs the search to its end)."""
        for _ in self:
            pass
        n = len(self._steps)
        if self._end == "start_is_goal":
            return self.forward.result()
        if self._end != "found":
            return PaperResult(False, self.forward.result().path[:0], math.inf, math.inf, n,
                               "no_path", [], self.closed_at_start, 0)
        head = backtrack(self.forward._prev, self.start, self.meet)
        tail = backtrack(self.backward._prev, self.goal, self.meet)[::-1]
        return _found_result(head + tail[1:], n, [], self.closed_at_start, 0)
