"""The A* kernel as it was before the shared open list: heap and tie stack written out inline.

Reference for ``bench_openlist.py`` only (not part of safenav): the same
algorithm as :func:`safenav.planning._kernel.astar_kernel` on fixed-point keys, with
the open list's code inlined, so the benchmark can show what calling the
shared open list (:mod:`safenav.planning._openlist`) costs.
"""

import numpy as np
from numba import njit
from numba import uint64 as U

from safenav.planning._kernel import DONE_MOVES, trace_path
from safenav.planning._moves import DC, DR
from safenav.planning._openlist import ctz, prefetch

__all__ = ["astar_inlined"]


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


@njit(cache=True, nogil=True)
def astar_inlined(mask, cols_p, start, goal, hkind, unit, diag,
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
            return 2, size, ssize, expanded, np.empty((0, 2), np.int64)
        if ssize > 0 and (size == 0 or sf[U(ssize - 1)] < hf[0]
                          or (sf[U(ssize - 1)] == hf[0] and sg[U(ssize - 1)] >= hg[0])):
            ssize -= 1
            pk = sn[U(ssize)]
            gu = sg[U(ssize)]
        elif size > 0:
            pk = hn[0]
            gu = hg[0]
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
        if size > 0:  # the heap's new root is likely next: start loading its cells
            nk = hn[0]
            nu = (nk >> 32) * cols_p + (nk & 0xFFFFFF)
            prefetch(mask, U(nu))
            prefetch(state, U(nu - cols_p))
            prefetch(state, U(nu))
            prefetch(state, U(nu + cols_p))
            prefetch(g, U(nu - cols_p))
            prefetch(g, U(nu))
            prefetch(g, U(nu + cols_p))
        ur = pk >> 32
        uc = pk & 0xFFFFFF  # entries hold (row << 32) | (skip << 24) | col
        u = ur * cols_p + uc
        if state[U(u)] == closed or gu > g[U(u)]:
            continue  # stale entry
        state[U(u)] = closed
        expanded += 1
        if u == goal:
            status = 1
            break
        mu = np.int64(mask[U(u)])
        m = mu & ~((pk >> 24) & 0xFF)  # the legal moves but those not worth a look
        while m:  # the legal moves, in the order of their bits
            d = ctz(m)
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
            pv = (vr << 32) | (np.int64(DONE_MOVES[U((d << 8) | mu)]) << 24) | vc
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
        return 0, size, ssize, expanded, np.empty((0, 2), np.int64)
    return 1, size, ssize, expanded, trace_path(parent, start, goal, cols_p)[0]


