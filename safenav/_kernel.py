"""The compiled A* kernels (numba).

The grid is searched as a flat array with a one-cell blocked border, so a
neighbour is ``u + offset[d]`` with no bounds check.  Which of the eight moves
are legal from each cell is precomputed once per map as a bit mask
(:func:`move_masks`), so the inner loop visits only the set bits of one byte;
the corner-cutting rule lives entirely in that mask.

Moves, in the order of their bits::

    bit  0  1  2  3  4   5   6   7
    dir  N  E  S  W  NE  SE  SW  NW

Two kernels: :func:`astar_fixed_kernel` for unweighted grids, on exact
fixed-point integer costs (:func:`fixed_point_units`), and
:func:`astar_kernel` in float64 for weighted ones.  Both expand cells in the
same order: smallest ``f = g + h`` first, among equal ``f`` the larger ``g``
(the cell nearer the goal).  The open list is a 4-ary min-heap with lazy
deletion (four sentinel keys after the last entry let the sift-down pick the
best of four children without branches) plus a LIFO *tie stack*: a successor
whose ``f`` equals the ``f`` of the cell being expanded goes onto the stack
instead of the heap, and the stack is popped first while its top is at least
as good as the heap's root.  This is exactly the heap's order (the argument
is in :func:`astar_kernel`), for a few array writes instead of a sift-up and
a sift-down.

Everything a search writes belongs to the caller and is reused across
queries: the work arrays ``g``, ``parent`` and ``state`` (``state[v] ==
stamp`` means "g[v] valid, open", ``stamp + 1`` "closed", anything else
"unseen", so nothing is cleared between queries; ``parent`` may be
``int32``), and the open list's arrays.  When the open list is full the kernel
returns status 2 with its sizes; the caller enlarges the arrays and calls
again with ``resume`` to carry on where it stopped.  Open-list entries hold
``(row << 32) | col``, so an expansion needs no division.  Hot arrays are
indexed with ``uint64`` (``U(i)``): numba then emits no negative-index
wrap-around code, which measurably speeds up the loops (the indices are never
negative).
"""

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba import uint64 as U  # unsigned indices: no negative-index wrap-around code
from numba.extending import intrinsic

__all__ = ["DR", "DC", "H_ZERO", "H_EUCLIDEAN", "H_OCTILE", "H_MANHATTAN",
           "move_masks", "move_masks_numpy", "fixed_point_units", "astar_kernel",
           "astar_fixed_kernel"]

DR = np.array([-1, 0, 1, 0, -1, 1, 1, -1], dtype=np.int64)
DC = np.array([0, 1, 0, -1, 1, 1, -1, -1], dtype=np.int64)

H_ZERO, H_EUCLIDEAN, H_OCTILE, H_MANHATTAN = 0, 1, 2, 3

_SQRT2 = 1.4142135623730951
_SQRT2_M1 = 0.41421356237309515


@intrinsic
def _ctz(typingctx, x):
    """Count trailing zeros of a non-zero int64 (LLVM ``cttz``, one instruction)."""
    sig = types.int64(types.int64)

    def codegen(context, builder, signature, args):
        return builder.cttz(args[0], ir.Constant(ir.IntType(1), 0))

    return sig, codegen


def move_masks_numpy(passable, *, connectivity=8, corner_cutting=False):
    """Reference (numpy) version of :func:`move_masks`, kept for the tests."""
    rows, cols = passable.shape
    p = np.zeros((rows + 2, cols + 2), dtype=bool)
    p[1:-1, 1:-1] = passable
    inner = p[1:-1, 1:-1]

    def shifted(d):
        return p[1 + DR[d]:rows + 1 + DR[d], 1 + DC[d]:cols + 1 + DC[d]]

    mask = np.zeros((rows + 2, cols + 2), dtype=np.uint8)
    m = mask[1:-1, 1:-1]
    for d in range(4):
        m |= ((inner & shifted(d)).astype(np.uint8) << d)
    if connectivity == 8:
        # diagonal d = 4..7 is the sum of two straight moves a and b
        parts = {4: (0, 1), 5: (2, 1), 6: (2, 3), 7: (0, 3)}
        for d, (a, b) in parts.items():
            ok = inner & shifted(d)
            if not corner_cutting:
                ok &= shifted(a) & shifted(b)
            m |= (ok.astype(np.uint8) << d)
    return mask.ravel()


@njit(cache=True, nogil=True)
def _move_masks(passable, diagonal, corner_cutting):
    rows, cols = passable.shape
    cols_p = cols + 2
    n = (rows + 2) * cols_p
    mask = np.zeros(n, np.uint8)
    p = np.zeros(n, np.uint8)
    for r in range(rows):
        base = (r + 1) * cols_p + 1
        for c in range(cols):
            p[U(base + c)] = passable[r, c]
    for r in range(1, rows + 1):
        row = r * cols_p
        for c in range(1, cols + 1):
            u = row + c
            pn = p[U(u - cols_p)]
            pe = p[U(u + 1)]
            ps = p[U(u + cols_p)]
            pw = p[U(u - 1)]
            m = pn | (pe << 1) | (ps << 2) | (pw << 3)
            if diagonal:
                ne = p[U(u - cols_p + 1)]
                se = p[U(u + cols_p + 1)]
                sw = p[U(u + cols_p - 1)]
                nw = p[U(u - cols_p - 1)]
                if not corner_cutting:
                    ne &= pn & pe
                    se &= ps & pe
                    sw &= ps & pw
                    nw &= pn & pw
                m |= (ne << 4) | (se << 5) | (sw << 6) | (nw << 7)
            mask[U(u)] = m * p[U(u)]
    return mask


def move_masks(passable, *, connectivity=8, corner_cutting=False):
    """Per-cell bit mask of legal moves on the padded grid.

    Parameters
    ----------
    passable : ndarray of bool, shape (rows, cols)
    connectivity : {4, 8}
    corner_cutting : bool
        If False a diagonal move needs both orthogonal neighbours passable.

    Returns
    -------
    ndarray of uint8, shape ((rows + 2) * (cols + 2),)
        Flat, row-major, with a one-cell border that has no legal move.
    """
    passable = np.ascontiguousarray(passable, dtype=np.bool_)
    return _move_masks(passable, connectivity == 8, bool(corner_cutting))


@njit(cache=True, inline="always")
def _heuristic(vr, vc, gr, gc, kind):
    dr = abs(vr - gr)
    dc = abs(vc - gc)
    if kind == 1:
        return np.sqrt(float(dr * dr + dc * dc))
    if kind == 2:
        lo = min(dr, dc)
        return float(max(dr, dc)) + 0.41421356237309515 * lo
    if kind == 3:
        return float(dr + dc)
    return 0.0


@njit(cache=True, inline="always")
def _heuristic_fixed(vr, vc, gr, gc, kind, unit, diag, unit_f):
    """:func:`_heuristic` in the units of :func:`fixed_point_units`."""
    dr = abs(vr - gr)
    dc = abs(vc - gc)
    if kind == 2:
        if dr < dc:
            return unit * dc + (diag - unit) * dr
        return unit * dr + (diag - unit) * dc
    if kind == 1:
        return np.int64(unit_f * np.sqrt(float(dr * dr + dc * dc)) + 0.5)
    if kind == 3:
        return unit * (dr + dc)
    return np.int64(0)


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
        raise ValueError("map too large for the fixed-point search")
    return q, p


@njit(cache=True, nogil=True)
def astar_kernel(mask, weights, use_weights, cols_p, start, goal, hkind,
                 g, parent, state, stamp, hf, hg, hn, sf, sg, sn, resume):
    """A* from ``start`` to ``goal`` (flat padded indices), costs in float64.

    ``g`` holds costs in cells (multiplied by ``weights[v]`` on entering
    ``v`` when ``use_weights``).  ``hf, hg, hn`` are the heap's ``f``, ``g``
    and node arrays, ``sf, sg, sn`` the tie stack's; both belong to the
    caller.  ``resume`` is ``(size, ssize, expanded)`` of an interrupted
    search to carry on (``size < 0`` starts a new search).

    Returns ``(status, size, ssize, expanded, path)``: status 1 found (path
    holds the flat indices from start to goal), 0 no path, 2 the heap or the
    stack is full -- the caller enlarges the arrays (keeping their first
    ``size`` / ``ssize`` entries) and calls again with ``resume``.

    Order of expansion: smallest ``f = g + h`` first; among equal ``f`` the
    larger ``g``.  The tie stack keeps exactly this order: when ``u`` leaves
    the heap it has the largest ``g`` of all heap entries with its ``f``, so a
    successor ``v`` with ``f(v) == f(u)`` has ``g(v) = g(u) + step > g`` of
    every such heap entry; successors are pushed straight moves first (step
    1), then diagonals (step sqrt 2), so the stack holds equal ``f`` with
    ``g`` increasing towards its top, and every successor of a node popped
    from the stack has a larger ``g`` than anything left on it.  Popping the
    stack first is therefore "smallest f, then largest g"; entries equal in
    both ``f`` and ``g`` come off last-in first-out.  The stack is used only
    while its top is at least as good as the heap's root (with rounding a
    successor's ``f`` can come out an ulp below ``f(u)``; it then goes to the
    heap and is popped first).  Stack entries are never stale: a later,
    cheaper path to ``v`` would give it ``f < f(u)``, impossible with a
    consistent heuristic.
    """
    cap = hf.shape[0] - 16
    off = np.empty(8, np.int64)
    for d in range(8):
        off[d] = DR[d] * cols_p + DC[d]
    scap = sf.shape[0] - 8
    gr = goal // cols_p
    gc = goal - gr * cols_p
    closed = stamp + 1
    size, ssize, expanded = resume
    if size < 0:
        g[U(start)] = 0.0
        parent[U(start)] = -1
        state[U(start)] = stamp
        sr = start // cols_p
        hf[0] = _heuristic(sr, start - sr * cols_p, gr, gc, hkind)
        hg[0] = 0.0
        hn[0] = (sr << 32) | (start - sr * cols_p)  # entries hold (row << 32) | col
        size = 1
        ssize = 0
        expanded = 0
    big = np.inf
    for j in range(size, size + 4):
        hf[U(j)] = big
    status = 0
    while True:
        if size > cap or ssize > scap:  # room for the eight pushes of one expansion
            return 2, size, ssize, expanded, np.empty(0, np.int64)
        if ssize > 0 and (size == 0 or sf[U(ssize - 1)] < hf[0]
                          or (sf[U(ssize - 1)] == hf[0] and sg[U(ssize - 1)] >= hg[0])):
            ssize -= 1
            pk = sn[U(ssize)]
            gu = sg[U(ssize)]
            fu = sf[U(ssize)]
        elif size > 0:
            pk = hn[0]
            gu = hg[0]
            fu = hf[0]
            size -= 1
            lf = hf[U(size)]
            lg = hg[U(size)]
            ln = hn[U(size)]
            hf[U(size)] = big  # keep four sentinels after the last entry
            if size > 0:  # move the last entry to the root and sift it down
                i = 0
                c0 = 1
                while c0 < size:  # the best of four children
                    f0 = hf[U(c0)]
                    f1 = hf[U(c0 + 1)]
                    f2 = hf[U(c0 + 2)]
                    f3 = hf[U(c0 + 3)]
                    g0 = hg[U(c0)]
                    g1 = hg[U(c0 + 1)]
                    g2 = hg[U(c0 + 2)]
                    g3 = hg[U(c0 + 3)]
                    # comparisons turned into index arithmetic: no unpredictable branches
                    ia = c0 + np.int64((f1 < f0) | ((f1 == f0) & (g1 > g0)))
                    ib = c0 + 2 + np.int64((f3 < f2) | ((f3 == f2) & (g3 > g2)))
                    fa = hf[U(ia)]
                    ga = hg[U(ia)]
                    fb = hf[U(ib)]
                    gb = hg[U(ib)]
                    best = ia + (ib - ia) * np.int64((fb < fa) | ((fb == fa) & (gb > ga)))
                    bf = hf[U(best)]
                    bg = hg[U(best)]
                    if bf < lf or (bf == lf and bg > lg):
                        hf[U(i)] = bf
                        hg[U(i)] = bg
                        hn[U(i)] = hn[U(best)]
                        i = best
                        c0 = 4 * i + 1
                    else:
                        break
                hf[U(i)] = lf
                hg[U(i)] = lg
                hn[U(i)] = ln
        else:
            break
        ur = pk >> 32
        uc = pk & 0xFFFFFFFF
        u = ur * cols_p + uc
        if state[U(u)] == closed or gu > g[U(u)]:
            continue  # stale entry
        state[U(u)] = closed
        expanded += 1
        if u == goal:
            status = 1
            break
        m = np.int64(mask[U(u)])
        while m:  # the legal moves, in the order of their bits
            d = _ctz(m)
            m &= m - 1
            v = u + off[d]
            sv = state[U(v)]
            if sv == closed:
                continue
            step = 1.0 if d < 4 else 1.4142135623730951
            if use_weights:
                step *= weights[U(v)]
            gv = gu + step
            if sv == stamp and gv >= g[U(v)]:
                continue
            g[U(v)] = gv
            parent[U(v)] = u
            state[U(v)] = stamp
            vr = ur + DR[d]
            vc = uc + DC[d]
            pv = (vr << 32) | vc
            f = gv + _heuristic(vr, vc, gr, gc, hkind)
            # at least as good as the best open entry (the stack's top and the heap's
            # root; the root is a sentinel when the heap is empty): onto the LIFO stack
            if ssize > 0:
                tf = sf[U(ssize - 1)]
                top = f < tf or (f == tf and gv >= sg[U(ssize - 1)])
            else:
                top = True
            if top and (f < hf[0] or (f == hf[0] and gv >= hg[0])):
                sf[U(ssize)] = f
                sg[U(ssize)] = gv
                sn[U(ssize)] = pv
                ssize += 1
                continue
            i = size
            size += 1
            hf[U(size + 3)] = big
            while i > 0:  # sift up
                p = (i - 1) >> 2
                pf = hf[U(p)]
                if f < pf or (f == pf and gv > hg[U(p)]):
                    hf[U(i)] = pf
                    hg[U(i)] = hg[U(p)]
                    hn[U(i)] = hn[U(p)]
                    i = p
                else:
                    break
            hf[U(i)] = f
            hg[U(i)] = gv
            hn[U(i)] = pv
    if status == 0:
        return 0, size, ssize, expanded, np.empty(0, np.int64)
    return 1, size, ssize, expanded, _trace(parent, start, goal)


@njit(cache=True, nogil=True)
def astar_fixed_kernel(mask, cols_p, start, goal, hkind, unit, diag,
                       g, parent, state, stamp, hf, hg, hn, sf, sg, sn, resume):
    """A* on an unweighted grid with exact fixed-point integer costs.

    A straight step costs ``unit`` and a diagonal ``diag`` (see
    :func:`fixed_point_units`); ``g`` and the open list's keys are ``int64``.
    Everything else -- arguments, result, order of expansion and the tie
    stack -- is as for :func:`astar_kernel`, with exact arithmetic: nodes of
    mathematically equal ``f`` are ties and the larger ``g`` goes first.
    """
    cap = hf.shape[0] - 16
    off = np.empty(8, np.int64)
    for d in range(8):
        off[d] = DR[d] * cols_p + DC[d]
    scap = sf.shape[0] - 8
    gr = goal // cols_p
    gc = goal - gr * cols_p
    closed = stamp + 1
    unit_f = float(unit)
    size, ssize, expanded = resume
    if size < 0:
        g[U(start)] = 0
        parent[U(start)] = -1
        state[U(start)] = stamp
        sr = start // cols_p
        hf[0] = _heuristic_fixed(sr, start - sr * cols_p, gr, gc, hkind, unit, diag, unit_f)
        hg[0] = 0
        hn[0] = (sr << 32) | (start - sr * cols_p)  # entries hold (row << 32) | col
        size = 1
        ssize = 0
        expanded = 0
    big = np.int64(9223372036854775807)
    for j in range(size, size + 4):
        hf[U(j)] = big
    status = 0
    while True:
        if size > cap or ssize > scap:  # room for the eight pushes of one expansion
            return 2, size, ssize, expanded, np.empty(0, np.int64)
        if ssize > 0 and (size == 0 or sf[U(ssize - 1)] < hf[0]
                          or (sf[U(ssize - 1)] == hf[0] and sg[U(ssize - 1)] >= hg[0])):
            ssize -= 1
            pk = sn[U(ssize)]
            gu = sg[U(ssize)]
            fu = sf[U(ssize)]
        elif size > 0:
            pk = hn[0]
            gu = hg[0]
            fu = hf[0]
            size -= 1
            lf = hf[U(size)]
            lg = hg[U(size)]
            ln = hn[U(size)]
            hf[U(size)] = big  # keep four sentinels after the last entry
            if size > 0:  # move the last entry to the root and sift it down
                i = 0
                c0 = 1
                while c0 < size:  # the best of four children
                    f0 = hf[U(c0)]
                    f1 = hf[U(c0 + 1)]
                    f2 = hf[U(c0 + 2)]
                    f3 = hf[U(c0 + 3)]
                    g0 = hg[U(c0)]
                    g1 = hg[U(c0 + 1)]
                    g2 = hg[U(c0 + 2)]
                    g3 = hg[U(c0 + 3)]
                    # comparisons turned into index arithmetic: no unpredictable branches
                    ia = c0 + np.int64((f1 < f0) | ((f1 == f0) & (g1 > g0)))
                    ib = c0 + 2 + np.int64((f3 < f2) | ((f3 == f2) & (g3 > g2)))
                    fa = hf[U(ia)]
                    ga = hg[U(ia)]
                    fb = hf[U(ib)]
                    gb = hg[U(ib)]
                    best = ia + (ib - ia) * np.int64((fb < fa) | ((fb == fa) & (gb > ga)))
                    bf = hf[U(best)]
                    bg = hg[U(best)]
                    if bf < lf or (bf == lf and bg > lg):
                        hf[U(i)] = bf
                        hg[U(i)] = bg
                        hn[U(i)] = hn[U(best)]
                        i = best
                        c0 = 4 * i + 1
                    else:
                        break
                hf[U(i)] = lf
                hg[U(i)] = lg
                hn[U(i)] = ln
        else:
            break
        ur = pk >> 32
        uc = pk & 0xFFFFFFFF
        u = ur * cols_p + uc
        if state[U(u)] == closed or gu > g[U(u)]:
            continue  # stale entry
        state[U(u)] = closed
        expanded += 1
        if u == goal:
            status = 1
            break
        m = np.int64(mask[U(u)])
        while m:  # the legal moves, in the order of their bits
            d = _ctz(m)
            m &= m - 1
            v = u + off[d]
            sv = state[U(v)]
            if sv == closed:
                continue
            gv = gu + (unit if d < 4 else diag)
            if sv == stamp and gv >= g[U(v)]:
                continue
            g[U(v)] = gv
            parent[U(v)] = u
            state[U(v)] = stamp
            vr = ur + DR[d]
            vc = uc + DC[d]
            pv = (vr << 32) | vc
            f = gv + _heuristic_fixed(vr, vc, gr, gc, hkind, unit, diag, unit_f)
            # at least as good as the best open entry (the stack's top and the heap's
            # root; the root is a sentinel when the heap is empty): onto the LIFO stack
            if ssize > 0:
                tf = sf[U(ssize - 1)]
                top = f < tf or (f == tf and gv >= sg[U(ssize - 1)])
            else:
                top = True
            if top and (f < hf[0] or (f == hf[0] and gv >= hg[0])):
                sf[U(ssize)] = f
                sg[U(ssize)] = gv
                sn[U(ssize)] = pv
                ssize += 1
                continue
            i = size
            size += 1
            hf[U(size + 3)] = big
            while i > 0:  # sift up
                p = (i - 1) >> 2
                pf = hf[U(p)]
                if f < pf or (f == pf and gv > hg[U(p)]):
                    hf[U(i)] = pf
                    hg[U(i)] = hg[U(p)]
                    hn[U(i)] = hn[U(p)]
                    i = p
                else:
                    break
            hf[U(i)] = f
            hg[U(i)] = gv
            hn[U(i)] = pv
    if status == 0:
        return 0, size, ssize, expanded, np.empty(0, np.int64)
    return 1, size, ssize, expanded, _trace(parent, start, goal)


@njit(cache=True, nogil=True)
def _trace(parent, start, goal):
    """Flat cells from ``start`` to ``goal`` following ``parent``."""
    n = 1
    v = goal
    while v != start:
        v = parent[U(v)]
        n += 1
    path = np.empty(n, np.int64)
    v = goal
    for i in range(n - 1, -1, -1):
        path[i] = v
        v = parent[U(v)]
    return path
