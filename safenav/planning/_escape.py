"""The compiled search for ``on_virtual="escape"`` (numba).

A robot that starts inside the inflation zone (the classic Nav2 complaint)
has to cross virtual cells to get out; one whose goal lies inside a zone has
to cross them to get in.  This search lets a path do exactly that and no
more:

* after its first step it may step from a virtual cell only to a free cell
  or to one strictly *farther* from the nearest real obstacle (it backs out
  of the zone);
* it may step onto a virtual cell only from the free space or from a virtual
  cell strictly *farther* from the nearest real obstacle (it heads into the
  goal's zone), except for its last step, which may enter the goal from any
  side (a goal in the corner of a pocket is a local maximum of the distance);
* in between it travels on free cells only.

A path therefore never travels *along* a zone, and escaping cannot reopen a
passage that the rings closed.  The state is ``(phase, cell)``: phase 0 is
the climb out of the start's zone, phase 1 the free stretch, phase 2 the
descent into the goal's zone (phase 0 may turn into phase 2 directly).
"""

from heapq import heappop, heappush

import numpy as np

try:
    from numba import njit
except ImportError:  # numba not installed: the same code runs as plain Python (slower)
    def njit(**_options):
        return lambda function: function

from ._moves import DC, DR

__all__ = ["escape_kernel"]


@njit(cache=True, nogil=True)
def escape_kernel(cls, dist, weights, use_weights, cols_p, connectivity, corner_cutting,
                  start, goal, euclidean):
    """Search with virtual cells allowed only where the path escapes or enters a zone.

    Parameters are flat arrays on the grid padded by one blocked cell:
    ``cls`` 0 real obstacle or border, 1 free, 2 virtual; ``dist`` the
    Euclidean distance to the nearest real obstacle.  A diagonal move needs
    both orthogonal neighbours free, or only not real obstacles when the
    move touches a virtual cell (unless ``corner_cutting``).  ``euclidean``
    selects the Euclidean heuristic (else none).

    Returns ``(found, expanded, path)``: flat indices from start to goal.
    """
    n = cls.shape[0]
    ndir = 8 if connectivity == 8 else 4
    off = np.empty(8, np.int64)
    for d in range(8):
        off[d] = DR[d] * cols_p + DC[d]
    gr = goal // cols_p
    gc = goal - gr * cols_p
    g = np.full(3 * n, np.inf)
    parent = np.full(3 * n, -1, np.int64)
    done = np.zeros(3 * n, np.bool_)
    s0 = (0 if cls[start] == 2 else 1) * n + start
    g[s0] = 0.0
    heap = [(0.0, 0.0, s0)]
    expanded = 0
    end = -1
    while len(heap) > 0:
        item = heappop(heap)
        s = item[2]
        gu = -item[1]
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
                if cv == 1:
                    nphase = 1
                elif dist[v] > dist[u] or u == start:
                    nphase = 0
                elif dist[v] < dist[u] or v == goal:
                    nphase = 2
                else:
                    continue
            elif phase == 1:
                nphase = 1 if cv == 1 else 2
            else:
                if cv != 2 or not (dist[v] < dist[u] or v == goal):
                    continue
                nphase = 2
            if d >= 4 and not corner_cutting:
                ca = cls[u + off[0 if DR[d] < 0 else 2]]
                cb = cls[u + off[1 if DC[d] > 0 else 3]]
                if ca == 0 or cb == 0:
                    continue
                if cls[u] == 1 and cv == 1 and (ca != 1 or cb != 1):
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
            h = 0.0
            if euclidean:
                vr = v // cols_p
                dr = vr - gr
                dc = v - vr * cols_p - gc
                h = np.sqrt(float(dr * dr + dc * dc))
            heappush(heap, (gv + h, -gv, t))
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
