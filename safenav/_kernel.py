"""The compiled A* kernel (numba).

The grid is searched as a flat array with a one-cell blocked border, so a
neighbour is ``u + offset[d]`` with no bounds check.  Which of the eight moves
are legal from each cell is precomputed once per map as a bit mask
(:func:`move_masks`), so the inner loop tests one bit per move; the
corner-cutting rule lives entirely in that mask.

Moves, in the order of their bits::

    bit  0  1  2  3  4   5   6   7
    dir  N  E  S  W  NE  SE  SW  NW

The open list is a 4-ary min-heap with lazy deletion, ordered by ``f`` and,
among equal ``f``, by larger ``g`` (the node nearer the goal first).  Work
arrays (``g``, ``parent``, ``state``) belong to the caller and are reused
across queries: ``state[v] == stamp`` means "g[v] valid, open",
``stamp + 1`` means "closed", anything else "unseen", so nothing is cleared
between queries.
"""

from heapq import heappop as heapq_pop, heappush as heapq_push

import numpy as np
from numba import njit

__all__ = ["DR", "DC", "STEP", "H_ZERO", "H_EUCLIDEAN", "H_OCTILE", "H_MANHATTAN",
           "move_masks", "astar_kernel", "escape_kernel", "unflatten"]

DR = np.array([-1, 0, 1, 0, -1, 1, 1, -1], dtype=np.int64)
DC = np.array([0, 1, 0, -1, 1, 1, -1, -1], dtype=np.int64)
STEP = np.array([1.0] * 4 + [np.sqrt(2.0)] * 4)

H_ZERO, H_EUCLIDEAN, H_OCTILE, H_MANHATTAN = 0, 1, 2, 3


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


def unflatten(flat, cols):
    """Flat padded indices to an ``(n, 2)`` array of ``(row, col)``."""
    wp = cols + 2
    flat = np.asarray(flat, dtype=np.int64)
    return np.stack([flat // wp - 1, flat % wp - 1], axis=1)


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


@njit(cache=True, nogil=True)
def astar_kernel(mask, weights, use_weights, cols_p, start, goal, hkind,
                 g, parent, state, stamp):
    """A* from ``start`` to ``goal`` (flat padded indices).

    Returns ``(found, expanded, path)`` with ``path`` the flat indices from
    start to goal (empty when not found).  ``g`` holds costs in cells
    (multiplied by ``weights[v]`` on entering ``v`` when ``use_weights``).
    """
    off = np.empty(8, np.int64)
    for d in range(8):
        off[d] = DR[d] * cols_p + DC[d]
    gr = goal // cols_p
    gc = goal - gr * cols_p
    closed = stamp + 1

    cap = 1024
    hf = np.empty(cap, np.float64)
    hg = np.empty(cap, np.float64)
    hn = np.empty(cap, np.int64)

    g[start] = 0.0
    parent[start] = -1
    state[start] = stamp
    sr = start // cols_p
    hf[0] = _heuristic(sr, start - sr * cols_p, gr, gc, hkind)
    hg[0] = 0.0
    hn[0] = start
    size = 1
    expanded = 0
    found = False

    while size > 0:
        u = hn[0]
        gu = hg[0]
        size -= 1
        if size > 0:  # move the last entry to the root and sift it down
            lf = hf[size]
            lg = hg[size]
            ln = hn[size]
            i = 0
            while True:
                c0 = 4 * i + 1
                if c0 >= size:
                    break
                best = c0
                bf = hf[c0]
                bg = hg[c0]
                cend = min(c0 + 4, size)
                for c in range(c0 + 1, cend):
                    fc = hf[c]
                    if fc < bf or (fc == bf and hg[c] > bg):
                        best = c
                        bf = fc
                        bg = hg[c]
                if bf < lf or (bf == lf and bg > lg):
                    hf[i] = bf
                    hg[i] = bg
                    hn[i] = hn[best]
                    i = best
                else:
                    break
            hf[i] = lf
            hg[i] = lg
            hn[i] = ln
        if state[u] == closed or gu > g[u]:
            continue  # stale entry
        state[u] = closed
        expanded += 1
        if u == goal:
            found = True
            break
        m = mask[u]
        for d in range(8):
            if not (m >> d) & 1:
                continue
            v = u + off[d]
            sv = state[v]
            if sv == closed:
                continue
            step = 1.0 if d < 4 else 1.4142135623730951
            if use_weights:
                step *= weights[v]
            gv = gu + step
            if sv == stamp and gv >= g[v]:
                continue
            g[v] = gv
            parent[v] = u
            state[v] = stamp
            vr = v // cols_p
            f = gv + _heuristic(vr, v - vr * cols_p, gr, gc, hkind)
            if size == cap:  # grow the heap
                cap *= 2
                nf = np.empty(cap, np.float64)
                ng = np.empty(cap, np.float64)
                nn = np.empty(cap, np.int64)
                nf[:size] = hf[:size]
                ng[:size] = hg[:size]
                nn[:size] = hn[:size]
                hf = nf
                hg = ng
                hn = nn
            i = size
            size += 1
            while i > 0:  # sift up
                p = (i - 1) >> 2
                pf = hf[p]
                if f < pf or (f == pf and gv > hg[p]):
                    hf[i] = pf
                    hg[i] = hg[p]
                    hn[i] = hn[p]
                    i = p
                else:
                    break
            hf[i] = f
            hg[i] = gv
            hn[i] = v

    if not found:
        return False, expanded, np.empty(0, np.int64)
    n = 1
    v = goal
    while v != start:
        v = parent[v]
        n += 1
    path = np.empty(n, np.int64)
    v = goal
    for i in range(n - 1, -1, -1):
        path[i] = v
        v = parent[v]
    return True, expanded, path


@njit(cache=True, nogil=True)
def escape_kernel(cls, weights, use_weights, cols_p, connectivity, corner_cutting,
                  start, goal, hkind):
    """A* that may use virtual cells only at the two ends of the path.

    ``cls`` is the padded flat cell class: 0 real obstacle (or border),
    1 free, 2 virtual.  The search state is ``(phase, cell)``: phase 0 is the
    stretch of virtual cells that leaves the start, phase 1 free cells,
    phase 2 the stretch of virtual cells that enters the goal.  A diagonal
    move needs both orthogonal neighbours free, or merely not real obstacles
    when the move touches a virtual cell (unless corner cutting is allowed).

    Returns ``(found, expanded, path)`` as :func:`astar_kernel`.
    """
    n = cls.shape[0]
    off = np.empty(8, np.int64)
    for d in range(8):
        off[d] = DR[d] * cols_p + DC[d]
    ndir = 8 if connectivity == 8 else 4
    gr = goal // cols_p
    gc = goal - gr * cols_p
    g = np.full(3 * n, np.inf)
    parent = np.full(3 * n, -1, np.int64)
    done = np.zeros(3 * n, np.bool_)
    s0 = (0 if cls[start] == 2 else 1) * n + start
    g[s0] = 0.0
    sr = start // cols_p
    heap = [(_heuristic(sr, start - sr * cols_p, gr, gc, hkind), 0.0, s0)]
    expanded = 0
    end = -1
    while len(heap) > 0:
        item = heapq_pop(heap)
        gu = -item[1]
        s = item[2]
        if done[s] or gu > g[s]:
            continue
        done[s] = True
        expanded += 1
        phase = s // n
        u = s - phase * n
        if u == goal:
            end = s
            break
        for d in range(ndir):
            v = u + off[d]
            cv = cls[v]
            if cv == 0:
                continue
            if phase == 0:
                nphase = 0 if cv == 2 else 1
            elif phase == 1:
                nphase = 1 if cv == 1 else 2
            else:
                if cv != 2:
                    continue
                nphase = 2
            if d >= 4 and not corner_cutting:
                a = u + off[0 if DR[d] < 0 else 2]
                b = u + off[1 if DC[d] > 0 else 3]
                touches_virtual = cls[u] == 2 or cv == 2
                need = 1 if not touches_virtual else 2
                ca = cls[a]
                cb = cls[b]
                if ca == 0 or cb == 0:
                    continue
                if need == 1 and (ca != 1 or cb != 1):
                    continue
            step = 1.0 if d < 4 else 1.4142135623730951
            if use_weights:
                step *= weights[v]
            t = nphase * n + v
            gv = gu + step
            if done[t] or gv >= g[t]:
                continue
            g[t] = gv
            parent[t] = s
            vr = v // cols_p
            f = gv + _heuristic(vr, v - vr * cols_p, gr, gc, hkind)
            heapq_push(heap, (f, -gv, t))
    if end < 0:
        return False, expanded, np.empty(0, np.int64)
    m = 0
    s = end
    while s >= 0:
        m += 1
        s = parent[s]
    path = np.empty(m, np.int64)
    s = end
    for i in range(m - 1, -1, -1):
        path[i] = s % n
        s = parent[s]
    return True, expanded, path

