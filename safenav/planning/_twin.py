"""The A* kernel written out in plain Python: the search that needs no compiler.

:func:`astar_twin` is an exact twin of
:func:`safenav.planning._kernel.astar_kernel`: the same legal-move masks, the
same costs (exact fixed-point integers for unweighted grids, float64 for
weighted ones, :func:`safenav.planning._tables.fixed_point_units`), the same
heuristics, and the same open list (:mod:`safenav.planning._openlist`'s 4-ary
heap, entry for entry, and its LIFO tie stack), so it expands the same cells
in the same order and returns the same path and expansion count (checked on
thousands of random grids in ``tests/test_twin.py``).

It serves A* on small grids while the compiled kernels are not loaded yet (a
student's first cell: importing numba and loading the kernels takes longer
than the whole search), and every A* call where numba is not installed.  Its
entries carry the same ``skip`` moves as the kernel's (moves that cannot lower
any ``g``; leaving them out changes nothing but the time).
"""

import math

import numpy as np

from ._moves import DC, DR
from ._tables import DONE_MOVES, H_EUCLIDEAN, H_MANHATTAN, H_OCTILE

__all__ = ["astar_twin"]

_OFFSETS = tuple(zip(DR.tolist(), DC.tolist(), strict=True))
_DONE = DONE_MOVES.tolist()
# the set bits of every move mask, in bit order: what ctz walks in the kernel
_BITS = tuple(tuple(d for d in range(8) if m >> d & 1) for m in range(256))


def _heuristic(kind, unit, diag):
    """``h(dr, dc)`` of the kernel's ``_heuristic`` for these units, as a Python function."""
    if isinstance(unit, int):  # fixed point
        unit_f = float(unit)
        if kind == H_OCTILE:
            return lambda dr, dc: (unit * dc + (diag - unit) * dr if dr < dc
                                   else unit * dr + (diag - unit) * dc)
        if kind == H_EUCLIDEAN:
            sqrt = math.sqrt
            return lambda dr, dc: int(unit_f * sqrt(float(dr * dr + dc * dc)) + 0.5)
        if kind == H_MANHATTAN:
            return lambda dr, dc: unit * (dr + dc)
        return lambda dr, dc: 0
    if kind == H_EUCLIDEAN:
        sqrt = math.sqrt
        return lambda dr, dc: sqrt(float(dr * dr + dc * dc))
    if kind == H_OCTILE:
        return lambda dr, dc: float(max(dr, dc)) + 0.41421356237309515 * min(dr, dc)
    if kind == H_MANHATTAN:
        return lambda dr, dc: float(dr + dc)
    return lambda dr, dc: 0.0


def _pop(hf, hg, hn):
    """Remove the heap's root; the last entry sifts down from the root (as ``open_pop``)."""
    node, gu = hn[0], hg[0]
    lf, lg, ln = hf.pop(), hg.pop(), hn.pop()
    size = len(hf)
    if size == 0:
        return node, gu
    i, c0 = 0, 1
    while c0 < size:  # the best of four children; positions >= size are sentinels
        ia = c0
        if c0 + 1 < size:
            f0, f1 = hf[c0], hf[c0 + 1]
            if f1 < f0 or (f1 == f0 and hg[c0 + 1] > hg[c0]):
                ia = c0 + 1
            if c0 + 2 < size:
                ib = c0 + 2
                if c0 + 3 < size:
                    f2, f3 = hf[c0 + 2], hf[c0 + 3]
                    if f3 < f2 or (f3 == f2 and hg[c0 + 3] > hg[c0 + 2]):
                        ib = c0 + 3
                fa, fb = hf[ia], hf[ib]
                if fb < fa or (fb == fa and hg[ib] > hg[ia]):
                    ia = ib
        bf = hf[ia]
        if bf < lf or (bf == lf and hg[ia] > lg):
            hf[i], hg[i], hn[i] = bf, hg[ia], hn[ia]
            i = ia
            c0 = 4 * i + 1
        else:
            break
    hf[i], hg[i], hn[i] = lf, lg, ln
    return node, gu


def _push(hf, hg, hn, f, g, node):
    """Add an entry to the heap (the sift-up of ``open_push``)."""
    i = len(hf)
    hf.append(f)
    hg.append(g)
    hn.append(node)
    while i > 0:
        p = (i - 1) >> 2
        pf = hf[p]
        if f < pf or (f == pf and g > hg[p]):
            hf[i], hg[i], hn[i] = pf, hg[p], hn[p]
            i = p
        else:
            break
    hf[i], hg[i], hn[i] = f, g, node


def astar_twin(mask, weights, cols_p, start, goal, hkind, unit, diag):
    """A* from ``start`` to ``goal`` (flat padded indices), exactly as ``astar_kernel``.

    Parameters
    ----------
    mask : sequence of int
        The legal-move masks of the padded grid (as a list: indexing a list
        is faster than indexing an array from Python).
    weights : sequence of float or None
        Per padded cell, the factor of entering it (``None``: unweighted).
    cols_p, start, goal, hkind, unit, diag
        As for :func:`safenav.planning._kernel.astar_kernel` (``unit`` and
        ``diag`` Python ints for fixed-point costs, floats with weights).

    Returns
    -------
    tuple
        ``(found, expanded, path, diagonals)``; ``path`` the ``(n, 2)`` cells
        of the unpadded grid, ``None`` when not found.

    Examples
    --------
    >>> from safenav.planning._tables import move_masks_numpy, fixed_point_units, H_OCTILE
    >>> import numpy as np
    >>> mask = move_masks_numpy(np.ones((3, 4), bool)).tolist()
    >>> unit, diag = fixed_point_units(len(mask), 11)
    >>> found, expanded, path, diagonals = astar_twin(mask, None, 6, 7, 22, H_OCTILE, unit, diag)
    >>> found, expanded, path.tolist(), diagonals
    (True, 4, [[0, 0], [1, 1], [2, 2], [2, 3]], 2)
    """
    h = _heuristic(hkind, unit, diag)
    weighted = weights is not None
    offsets = [dr * cols_p + dc for dr, dc in _OFFSETS]
    gr, gc = divmod(goal, cols_p)
    g = {start: unit - unit}  # g of every cell seen (open or closed)
    parent = {start: -1}
    closed = set()
    sr, sc = divmod(start, cols_p)
    hf, hg, hn = [h(abs(sr - gr), abs(sc - gc))], [unit - unit], [start << 8]
    sf, sg, sn = [], [], []
    expanded = 0
    found = False
    while hf or sf:
        if sf and (not hf or sf[-1] < hf[0] or (sf[-1] == hf[0] and sg[-1] >= hg[0])):
            gu = sg.pop()
            sf.pop()
            entry = sn.pop()
        else:
            entry, gu = _pop(hf, hg, hn)
        u = entry >> 8
        if u in closed or gu > g[u]:
            continue  # stale entry
        closed.add(u)
        expanded += 1
        if u == goal:
            found = True
            break
        mu = mask[u]
        ur, uc = divmod(u, cols_p)
        for d in _BITS[mu & ~(entry & 0xFF)]:
            v = u + offsets[d]
            if v in closed:
                continue
            step = unit if d < 4 else diag
            gv = gu + step * weights[v] if weighted else gu + step
            old = g.get(v)
            if old is not None and gv >= old:
                continue
            g[v] = gv
            parent[v] = u
            dr, dc = _OFFSETS[d]
            f = gv + h(abs(ur + dr - gr), abs(uc + dc - gc))
            node = (v << 8) | ((1 << (d ^ 2)) if weighted else _DONE[(d << 8) | mu])
            # onto the tie stack if at least as good as its top and the heap's root
            if ((not sf or f < sf[-1] or (f == sf[-1] and gv >= sg[-1]))
                    and (not hf or f < hf[0] or (f == hf[0] and gv >= hg[0]))):
                sf.append(f)
                sg.append(gv)
                sn.append(node)
            else:
                _push(hf, hg, hn, f, gv, node)
    if not found:
        return False, expanded, None, 0
    cells = [goal]
    while cells[-1] != start:
        cells.append(parent[cells[-1]])
    rr, cc = np.divmod(np.array(cells[::-1], dtype=np.int64), cols_p)
    path = np.stack([rr - 1, cc - 1], axis=1)
    diagonals = int(((rr[1:] != rr[:-1]) & (cc[1:] != cc[:-1])).sum())
    return True, expanded, path, diagonals
