"""One door to every teaching search: :func:`teaching_search` builds the step-through of an algorithm.

It sits above :mod:`safenav.teaching.stepwise` (A*, Dijkstra, weighted A*,
greedy best-first) and :mod:`safenav.teaching.bidirectional` (bidirectional
A*), so neither imports the other's caller.
"""

from .bidirectional import BidirectionalSearch
from .stepwise import PaperSearch

__all__ = ["teaching_search"]


def teaching_search(grid, start=None, goal=None, *, algorithm="astar", **options):
    """A step-through search of any teaching algorithm (:data:`safenav.teaching.stepwise.ALGORITHMS`).

    ``"bidirectional"`` gives a
    :class:`safenav.teaching.bidirectional.BidirectionalSearch`, the others a
    :class:`safenav.teaching.stepwise.PaperSearch`; ``options`` are theirs (``diagonal``, ``heuristic``,
    ``weight``, ``detail``).

    Examples
    --------
    >>> import safenav as sn
    >>> from safenav.teaching.stepwise import ALGORITHMS
    >>> g = sn.Grid.from_codes([[-1, 0, 0, 0, -2]])
    >>> [teaching_search(g, algorithm=a).result().expanded for a in ALGORITHMS]
    [5, 5, 5, 5, 4]
    """
    if algorithm == "bidirectional":
        return BidirectionalSearch(grid, start, goal, **options)
    return PaperSearch(grid, start, goal, algorithm=algorithm, **options)
