"""The tables of a grid search that need no compiler (NumPy only).

The heuristic codes ``H_*`` the kernels take, :func:`done_moves` (the moves an
expansion need not look at), :func:`move_masks_numpy` (the legal-move masks,
the same bytes as the compiled :func:`safenav.planning._kernel.move_masks`) and
:func:`fixed_point_units` (the exact integer step costs).  The compiled kernels
(:mod:`safenav.planning._kernel`) and the pure-Python engine
(:mod:`safenav.planning._twin`) both read them, so importing this module never
imports numba.
"""

import numpy as np

from ..errors import MapTooLargeError
from ._moves import DC, DR
from .diagonal import resolve_diagonal

__all__ = [
    "DONE_MOVES",
    "H_EUCLIDEAN",
    "H_MANHATTAN",
    "H_OCTILE",
    "H_ZERO",
    "done_moves",
    "fixed_point_units",
    "move_masks_numpy",
]

H_ZERO, H_EUCLIDEAN, H_OCTILE, H_MANHATTAN = 0, 1, 2, 3


def done_moves():
    """The moves a cell need not look at, by how it was entered (unweighted grids).

    When ``u`` is expanded after being entered from ``p`` by move ``d``, every
    move of ``u`` to a cell ``v`` that ``p`` reaches in one legal step (or to
    ``p`` itself) cannot lower ``g(v)``: ``p`` was expanded first, so ``g(v) <=
    g(p) + cost(p, v) <= g(p) + cost(p, u) + cost(u, v) = g(u) + cost(u, v)``
    (a step costs 1 or sqrt 2, and sqrt 2 < 2, also in the fixed-point units).
    The kernel would find ``g(v)`` no larger and skip the move; leaving those
    moves out changes nothing but the time.

    Returns
    -------
    ndarray of uint8, shape (2048,)
        Entry ``(d << 8) | mask_p``, ``mask_p`` the legal moves of ``p`` (bits as
        in :mod:`safenav.planning._moves`): the bits of the moves of ``u`` to leave out.

    Examples
    --------
    Entered going east (move 1) from a cell with every move legal: north,
    south, west, south-west and north-west need no look.

    >>> f"{done_moves()[(1 << 8) | 0xFF]:08b}"
    '11001101'
    >>> f"{done_moves()[(1 << 8) | 0x00]:08b}"  # p had no other move: only back to p
    '00001000'
    """
    mp = np.arange(256)
    done = np.zeros((8, 256), np.uint8)
    step = {(int(DR[e]), int(DC[e])): e for e in range(8)}
    for d in range(8):
        for e in range(8):
            t = (int(DR[d] + DR[e]), int(DC[d] + DC[e]))
            if t == (0, 0):
                done[d] |= np.uint8(1 << e)
            elif t in step:
                done[d] |= (((mp >> step[t]) & 1) << e).astype(np.uint8)
    done = done.ravel()
    done.setflags(write=False)
    return done


#: :func:`done_moves`, computed once (a compile-time constant of the kernels).
DONE_MOVES = done_moves()


def move_masks_numpy(passable, *, connectivity=None, corner_cutting=None, diagonal=None):
    """Per-cell bit mask of legal moves on the padded grid, built with NumPy (no compiler).

    The same masks as the compiled :func:`safenav.planning._kernel.move_masks`, for each
    ``diagonal`` policy of :mod:`safenav.planning.diagonal` (or the older
    ``connectivity`` / ``corner_cutting`` pair).
    """
    policy = resolve_diagonal(diagonal, connectivity=connectivity, corner_cutting=corner_cutting)
    rows, cols = passable.shape
    cols_p = cols + 2
    n = (rows + 2) * cols_p
    p = np.zeros((rows + 2, cols_p), dtype=np.uint8)
    p[1:-1, 1:-1] = passable
    p = p.ravel()
    # whole padded rows 1..rows as one flat slice (its border cells are blocked, so their
    # masks come out 0), and the same slice shifted by each move's offset
    lo, hi = cols_p + 1, n - cols_p - 1
    inner = p[lo:hi]
    shifted = [p[lo + o:hi + o] for o in (int(r) * cols_p + int(c) for r, c in zip(DR, DC, strict=True))]
    mask = np.zeros(n, dtype=np.uint8)
    m = mask[lo:hi]
    tmp = np.empty(hi - lo, dtype=np.uint8)
    for d in range(4):
        np.bitwise_and(inner, shifted[d], out=tmp)
        np.left_shift(tmp, d, out=tmp)
        np.bitwise_or(m, tmp, out=m)
    if policy != "never":
        # diagonal d = 4..7 is the sum of two straight moves a and b
        parts = {4: (0, 1), 5: (2, 1), 6: (2, 3), 7: (0, 3)}
        for d, (a, b) in parts.items():
            np.bitwise_and(inner, shifted[d], out=tmp)
            if policy == "if_both_free":
                tmp &= shifted[a]
                tmp &= shifted[b]
            elif policy == "if_one_free":
                tmp &= shifted[a] | shifted[b]
            np.left_shift(tmp, d, out=tmp)
            np.bitwise_or(m, tmp, out=m)
    return mask


def fixed_point_units(n_cells, span):
    """``(unit, diag)``: the integer costs of a straight and a diagonal step.

    ``diag / unit`` is a convergent ``p / q`` of sqrt 2 (1/1, 3/2, 7/5, 17/12,
    41/29, ... the Pell numbers), the largest with ``q <= 2**40`` for which no
    ``f = g + h`` on a map of ``n_cells`` padded cells and ``span = rows +
    cols`` can overflow an int64 (a path visits a cell at most once).  For
    such a convergent ``|p - q sqrt 2| < 1 / (2 sqrt 2 q)``, so ``k`` diagonal
    steps cost ``k p``, within ``k / (2.8 q)`` units of ``k sqrt 2`` cells:

    * lengths compare exactly as the real numbers ``a + b sqrt 2`` (two
      different ones differ by more than ``1 / (3 b)`` cells, far more than
      the error for any ``b`` below ``q``);
    * ``round(q * sqrt(2 k**2)) == k p``, so the octile heuristic and the
      Euclidean one on straight and diagonal lines are exact in these units,
      and nodes whose ``f`` is mathematically equal compare equal: ties are
      real ties (they often are not in floating point).

    Examples
    --------
    >>> fixed_point_units(514 * 514, 1028)
    (627013566048, 886731088897)
    >>> fixed_point_units(12, 7)
    (627013566048, 886731088897)
    """
    bound = (1 << 62) // (2 * (int(n_cells) + int(span) + 1))
    q, p = 1, 1
    while True:
        q2, p2 = p + q, p + 2 * q  # next convergent of sqrt 2
        if q2 > min(bound, 1 << 40):
            break
        q, p = q2, p2
    if q < 1000:
        raise MapTooLargeError(
            f"a map of {n_cells} padded cells is too large for the fixed-point search")
    return q, p
