"""The result of a search: :class:`Plan`.

A :class:`Plan` says whether a path was found, the path, its length (cells
and metres), the paper's cost ``G(goal)``, how many cells (or jump points)
the search expanded, why it ended and a sentence saying so.  Searches build
it with :func:`found_plan`, which leaves two fields to be worked out when
first read (:meth:`Plan.__getattr__`): the message of a found path and, on
a weighted grid, its cost; both cost about as much as a small search, and
most callers never read them.  Pickling writes them first.

Examples
--------
>>> import safenav as sn
>>> plan = sn.astar(sn.Grid.from_codes([[-1, 0, -2]]))
>>> plan.found, plan.length, plan.cost, plan.message
(True, 2.0, 20.0, 'path of 3 cells, length 2 cells (2 m), 3 cells expanded')
"""

from dataclasses import dataclass, field

import numpy as np

from .._shared.values import fields_equal, fields_hash

__all__ = ["EMPTY_PATH", "PAPER_COST_SCALE", "Plan", "found_plan"]

#: The paper's cost of a straight step (its G and H are ten times the length).
PAPER_COST_SCALE = 10.0
#: The ``(0, 2)`` path of a failed search (read-only, shared).
EMPTY_PATH = np.zeros((0, 2), dtype=np.int64)
EMPTY_PATH.setflags(write=False)

_SQRT2 = float(np.sqrt(2.0))
_new = object.__new__


@dataclass(frozen=True)
class Plan:
    """The result of one search.

    Attributes
    ----------
    found : bool
        Whether a path exists.
    path : ndarray of int, shape (n, 2)
        ``(row, col)`` cells from start to goal inclusive; ``(0, 2)`` when no
        path exists (never a fake one-cell path).
    length : float
        Geometric length in cells (straight 1, diagonal sqrt 2); ``inf`` when
        not found.
    length_m : float
        Length in metres (``length * resolution``).
    cost : float
        The paper's cost ``G(goal)``: ten times the sum of the steps, each
        multiplied by the weight of the cell it enters; ``inf`` when not found.
    expanded : int
        Cells taken off the open list and expanded (for JPS: jump points,
        each standing for a scan over many cells, so not comparable
        one-to-one with A*'s count).
    reason : str
        ``"found"``, ``"start_is_goal"`` or ``"no_path"``.
    message : str
        A sentence saying what happened, fit to show a user.
    method : str
        The algorithm that ran (``"astar"`` or ``"jps"``).  For JPS,
        ``expanded`` counts jump points, each standing for a scan over many
        cells: not comparable one-to-one with A*'s count.
    escaped : int
        Virtual cells the path crosses at its ends under
        ``on_virtual="escape"`` (0 otherwise).
    xy : ndarray of float64, shape (n, 2)
        The path in world metres: ``(x, y)`` of each cell centre in the
        grid's ROS frame (:meth:`safenav.Grid.to_world`); ``(0, 2)`` when no
        path exists.  Read-only; only plans made by a search have it.

    Notes
    -----
    Plans compare by value: ``a == b`` when every field is equal, the path
    compared with :func:`numpy.array_equal`; the hash is computed from the
    same content, so equal plans hash alike.

    Examples
    --------
    >>> import safenav as sn
    >>> plan = sn.astar(sn.Grid.from_codes([[-1, 0, -2]], resolution=0.5))
    >>> plan.found, plan.path.tolist(), plan.length, plan.length_m, plan.reason
    (True, [[0, 0], [0, 1], [0, 2]], 2.0, 1.0, 'found')
    """

    found: bool
    path: np.ndarray = field(repr=False)
    length: float
    length_m: float
    cost: float
    expanded: int
    reason: str
    message: str = field(repr=False)
    start: tuple
    goal: tuple
    method: str = "astar"
    escaped: int = 0

    def __getattr__(self, name):
        # only for an attribute not yet set: what costs as much as a small search to work out
        # and most callers never read is written on first use -- the message of a found path,
        # and the cost of a path on a weighted grid (the weights are kept until then)
        d = self.__dict__
        if name == "message" and "found" in d:
            value = _found_message(self)
        elif name == "cost" and "_weights" in d:
            value = PAPER_COST_SCALE * _weighted_length(self.path, d["_weights"])
        elif name == "xy" and "_grid" in d:
            x, y = d["_grid"].to_world(self.path[:, 0], self.path[:, 1])
            value = np.column_stack([x, y]) if len(self.path) else np.zeros((0, 2))
            value.setflags(write=False)
        elif name == "xy":
            raise AttributeError("this Plan was not made by a search on a grid, so it has no world "
                                 "coordinates; use grid.to_world(*plan.path.T)")
        else:
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        object.__setattr__(self, name, value)
        return value

    def __getstate__(self):
        # what pickles is the finished result: cost and message written, the weights dropped
        state = {f: getattr(self, f) for f in self.__dataclass_fields__}
        if "_grid" in self.__dict__ or "xy" in self.__dict__:
            state["xy"] = self.xy
        return state

    def __bool__(self):
        return self.found

    def __len__(self):
        return len(self.path)

    # by value: the path with np.array_equal, every other field with ==; hashed on the same content
    __eq__ = fields_equal
    __hash__ = fields_hash


def _weighted_length(path, weights):
    """Sum of the steps of ``path``, each times the weight of the cell it enters."""
    d = np.abs(np.diff(path, axis=0))
    steps = np.where(d[:, 0] & d[:, 1], _SQRT2, 1.0)
    return float(np.sum(steps * weights[path[1:, 0], path[1:, 1]]))


def _found_message(plan):
    """The :attr:`Plan.message` of a path that was found."""
    cells, length, expanded = len(plan.path), plan.length, plan.expanded
    unit = "jump points" if plan.method == "jps" else "cells"
    if expanded == 1:
        unit = unit[:-1]
    msg = (f"path of {cells} cell{'' if cells == 1 else 's'}, length {length:.4g} cells "
           f"({plan.length_m:.4g} m), {expanded} {unit} expanded")
    if plan.escaped:
        msg += f"; {plan.escaped} virtual cells crossed at the ends (on_virtual='escape')"
    return msg


def found_plan(path, length, length_m, expanded, reason, start, goal, method, escaped, weights=None):
    """The :class:`Plan` of a found ``path`` (read-only ``(n, 2)`` cells), for values known to be right.

    At a third of the cost of the frozen ``__init__`` (which goes through
    ``object.__setattr__`` once per field).  ``weights`` (the grid's cell
    weights, or None) is kept for the cost, which is then worked out when
    first read; without weights the cost is ``PAPER_COST_SCALE * length``.
    """
    p = _new(Plan)
    d = p.__dict__
    d.update(found=True, path=path, length=length, length_m=length_m, expanded=expanded,
             reason=reason, start=start, goal=goal, method=method, escaped=escaped)
    if weights is None:
        d["cost"] = PAPER_COST_SCALE * length
    else:
        d["_weights"] = weights
    return p
