"""The eight grid moves, defined once for every kernel.

Moves, in the order of their bits in a move mask::

    bit  0  1  2  3  4   5   6   7
    dir  N  E  S  W  NE  SE  SW  NW

``DR[d], DC[d]`` is the row and column step of move ``d``; the first four are
straight, the last four diagonal, and diagonal ``d`` is the sum of its
straight components ``VERT[d]`` and ``HORZ[d]``.  This module imports no
compiler: the pure-Python engine (:mod:`safenav.planning._twin`) uses it too.

Examples
--------
>>> from safenav.planning._moves import DR, DC, VERT, HORZ
>>> [(int(DR[d]), int(DC[d])) for d in range(8)]
[(-1, 0), (0, 1), (1, 0), (0, -1), (-1, 1), (1, 1), (1, -1), (-1, -1)]
>>> all(DR[d] == DR[VERT[d]] + DR[HORZ[d]] and DC[d] == DC[VERT[d]] + DC[HORZ[d]]
...     for d in range(4, 8))
True
"""

import numpy as np

__all__ = ["DC", "DR", "HORZ", "STEPS", "VERT"]

#: Row step of each move.
DR = np.array([-1, 0, 1, 0, -1, 1, 1, -1], dtype=np.int64)
#: Column step of each move.
DC = np.array([0, 1, 0, -1, 1, 1, -1, -1], dtype=np.int64)
#: The vertical straight component (N 0 or S 2) of each diagonal 4..7 (0 for straight moves).
VERT = np.array([0, 0, 0, 0, 0, 2, 2, 0], dtype=np.int64)
#: The horizontal straight component (E 1 or W 3) of each diagonal 4..7 (0 for straight moves).
HORZ = np.array([0, 0, 0, 0, 1, 1, 3, 3], dtype=np.int64)
#: ``(dr, dc)`` of each move, as Python tuples (for code that is not compiled).
STEPS = tuple((int(r), int(c)) for r, c in zip(DR, DC, strict=False))

for _a in (DR, DC, VERT, HORZ):
    _a.setflags(write=False)

