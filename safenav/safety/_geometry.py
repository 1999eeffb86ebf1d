"""Compiled geometry of a disc robot on the grid (private: numba kernels of the safety wing).

The kernels behind :mod:`safenav.safety.robot` (whose module notes define the
geometry: cell ``(i, j)`` is the unit square centred on ``(i, j)``, a path is
the polyline through its cell centres, contact is a collision) and
:func:`safenav.safety.montecarlo.path_statistics`.  They take arrays already
validated (``occupied`` a boolean grid, paths valid on it); the checked entry
points are the public functions of :mod:`safenav.safety.robot`.

Examples
--------
>>> from safenav.safety._geometry import segment_square_distance
>>> segment_square_distance(0.0, 0.0, 0.0, 4.0, 1.0, 2.0)   # a segment half a cell from a square
0.5
"""

import math

import numpy as np
from numba import njit

__all__ = [
    "noisy_polyline_clearances",
    "noisy_sorted_clearances",
    "pairwise_sum",
    "polyline_body_clearance",
    "polyline_clearance",
    "segment_clearances",
    "segment_square_distance",
    "stable_argsort",
    "statistics_kernel",
    "unit_normals",
]


_SLACK = 1e-9  # far above the rounding error of a distance of a few cells (~1e-15)


# ------------------------------------------------------------- geometry kernels
@njit(cache=True, nogil=True)
def _meets_square(ax, ay, dx, dy, x0, x1, y0, y1):
    """Whether the segment from (ax, ay) by (dx, dy) meets the box [x0, x1] x [y0, y1] (Liang-Barsky)."""
    t0 = 0.0
    t1 = 1.0
    for k in range(4):
        if k == 0:
            p, q = -dx, ax - x0
        elif k == 1:
            p, q = dx, x1 - ax
        elif k == 2:
            p, q = -dy, ay - y0
        else:
            p, q = dy, y1 - ay
        if p == 0.0:
            if q < 0.0:
                return False
        else:
            t = q / p
            if p < 0.0:
                if t > t1:
                    return False
                t0 = max(t0, t)
            else:
                if t < t0:
                    return False
                t1 = min(t1, t)
    return True


@njit(cache=True, nogil=True)
def _apart_distance(ax, ay, bx, by, dx, dy, x0, x1, y0, y1):
    """Distance from a segment to a box it does not meet.

    Disjoint convex sets: the nearest pair has a vertex of one of them.
    """
    best = np.inf
    for k in range(2):
        px = ax if k == 0 else bx
        py = ay if k == 0 else by
        ex = max(x0 - px, 0.0, px - x1)
        ey = max(y0 - py, 0.0, py - y1)
        best = min(best, ex * ex + ey * ey)
    ll = dx * dx + dy * dy
    for k in range(4):
        qx = x0 if k < 2 else x1
        qy = y0 if k % 2 == 0 else y1
        t = 0.0
        if ll > 0.0:
            t = ((qx - ax) * dx + (qy - ay) * dy) / ll
            t = min(1.0, max(0.0, t))
        ex = ax + t * dx - qx
        ey = ay + t * dy - qy
        best = min(best, ex * ex + ey * ey)
    return np.sqrt(best)


@njit(cache=True, nogil=True)
def segment_square_distance(ax, ay, bx, by, cx, cy):
    """Distance from segment a-b to the unit square centred on (cx, cy) (0.0 when they meet)."""
    x0 = cx - 0.5
    x1 = cx + 0.5
    y0 = cy - 0.5
    y1 = cy + 0.5
    dx = bx - ax
    dy = by - ay
    if _meets_square(ax, ay, dx, dy, x0, x1, y0, y1):
        return 0.0
    return _apart_distance(ax, ay, bx, by, dx, dy, x0, x1, y0, y1)


@njit(cache=True, nogil=True)
def polyline_clearance(xs, ys, occupied, reach, stop):
    """Least distance from the polyline ``(xs, ys)`` to an occupied square, capped at ``reach``.

    Returns as soon as the distance is below ``stop`` (the exact minimum is
    then not needed).  One vertex is a single point.
    """
    rows, cols = occupied.shape
    best = reach
    n = xs.shape[0]
    for s in range(max(n - 1, 1)):
        ax = xs[s]
        ay = ys[s]
        bx = xs[min(s + 1, n - 1)]
        by = ys[min(s + 1, n - 1)]
        lx = min(ax, bx)
        hx = max(ax, bx)
        ly = min(ay, by)
        hy = max(ay, by)
        r0 = max(math.floor(lx - best - 0.5), 0)
        r1 = min(math.ceil(hx + best + 0.5), rows - 1)
        c0 = max(math.floor(ly - best - 0.5), 0)
        c1 = min(math.ceil(hy + best + 0.5), cols - 1)
        for i in range(r0, r1 + 1):
            # the gap between the segment's bounding box and a square is a lower bound of their
            # distance: a square whose gap exceeds best (by far more than any rounding) cannot
            # lower it, so skipping it changes no value
            ex = max(float(i) - 0.5 - hx, 0.0, lx - float(i) - 0.5)
            if ex > best + _SLACK:
                continue
            for j in range(c0, c1 + 1):
                if occupied[i, j]:
                    ey = max(float(j) - 0.5 - hy, 0.0, ly - float(j) - 0.5)
                    bound = best + _SLACK
                    if ex * ex + ey * ey > bound * bound:
                        continue
                    if ex > _SLACK or ey > _SLACK:
                        # bounding box and square apart by far more than any rounding: they
                        # cannot meet, and the distance is computed exactly as
                        # segment_square_distance computes it
                        d = _apart_distance(ax, ay, bx, by, bx - ax, by - ay, float(i) - 0.5,
                                            float(i) + 0.5, float(j) - 0.5, float(j) + 0.5)
                    else:
                        d = segment_square_distance(ax, ay, bx, by, float(i), float(j))
                    best = min(best, d)
        if best < stop:
            break
    return best


@njit(cache=True, nogil=True)
def unit_normals(xs, ys):
    """Unit normals of a polyline's central directions (zero at its two ends)."""
    n = xs.shape[0]
    nx = np.zeros(n)
    ny = np.zeros(n)
    for i in range(1, n - 1):
        ex = xs[i + 1] - xs[i - 1]
        ey = ys[i + 1] - ys[i - 1]
        norm = math.hypot(ex, ey)
        if norm > 0.0:
            nx[i] = -ey / norm
            ny[i] = ex / norm
    return nx, ny


@njit(cache=True, nogil=True)
def segment_clearances(xs, ys, occupied, cap):
    """Body clearance of each segment of the polyline, capped at ``cap``."""
    n = xs.shape[0]
    out = np.empty(max(n - 1, 0))
    sx = np.empty(2)
    sy = np.empty(2)
    for s in range(n - 1):
        sx[0] = xs[s]
        sx[1] = xs[s + 1]
        sy[0] = ys[s]
        sy[1] = ys[s + 1]
        out[s] = polyline_clearance(sx, sy, occupied, cap, 0.0)
    return out


_MAX_LISTED = 1 << 22  # candidate-list entries per path, beyond which the plain window scan is used


@njit(cache=True, nogil=True)
def _list_candidates(xs, ys, s, occupied, cap, ci, cj, cd, at):
    """The occupied squares within ``cap`` of base segment ``s``, nearest first; returns how many.

    Written to ``ci, cj, cd`` (row, column, distance) from index ``at``.
    """
    rows, cols = occupied.shape
    ax = xs[s]
    ay = ys[s]
    bx = xs[s + 1]
    by = ys[s + 1]
    r0 = max(math.floor(min(ax, bx) - cap - 0.5), 0)
    r1 = min(math.ceil(max(ax, bx) + cap + 0.5), rows - 1)
    c0 = max(math.floor(min(ay, by) - cap - 0.5), 0)
    c1 = min(math.ceil(max(ay, by) + cap + 0.5), cols - 1)
    k = at
    for i in range(r0, r1 + 1):
        for j in range(c0, c1 + 1):
            if occupied[i, j]:
                d = segment_square_distance(ax, ay, bx, by, float(i), float(j))
                if d <= cap:
                    # insertion sort: the lists are short
                    q = k
                    while q > at and cd[q - 1] > d:
                        ci[q] = ci[q - 1]
                        cj[q] = cj[q - 1]
                        cd[q] = cd[q - 1]
                        q -= 1
                    ci[q] = i
                    cj[q] = j
                    cd[q] = d
                    k += 1
    return k - at


@njit(cache=True, nogil=True)
def noisy_sorted_clearances(xs, ys, seg, order, offsets, occupied, reach, stop):
    """Body clearance (capped at ``reach``) of each noisy copy of the polyline (>= 2 vertices).

    Row ``k`` of ``offsets`` moves interior vertex ``i`` by ``offsets[k, i - 1]``
    along its :func:`unit_normals`.  ``seg[s]`` is the body clearance of base
    segment ``s`` (capped at ``reach`` plus the largest offset) and ``order``
    sorts it.  Every point of noisy segment ``s`` lies within
    ``max(|o_s|, |o_s+1|)`` of a point of the base segment (it is the base
    point plus a convex combination of the two offset vectors), so the noisy
    segment is at least ``seg[s] - max(|o_s|, |o_s+1|)`` from every obstacle:
    segments whose bound is not below the best distance so far are skipped,
    and once even ``seg[s] - max_i |o_i|`` is not, all later ones are.

    The same holds square by square: the first time a segment is looked at,
    the occupied squares within ``reach + max |offsets|`` of the base segment
    are listed, nearest first; a noisy copy of the segment then looks at
    them in that order until the base distance minus the offset bound
    exceeds the best distance so far (by a margin far above rounding).  The
    squares skipped cannot come nearer than the best distance, so the values
    are those of a scan of every square (:func:`polyline_clearance`).  Exact.
    """
    m = offsets.shape[0]
    n = xs.shape[0]
    out = np.empty(m)
    nx, ny = unit_normals(xs, ys)
    sx = np.empty(2)
    sy = np.empty(2)
    ab = np.zeros(n)
    big = 0.0
    for k in range(m):
        for i in range(offsets.shape[1]):
            big = max(big, abs(offsets[k, i]))
    cap = reach + big + _SLACK
    # room for the candidate squares of each segment (its window at cap)
    first = np.zeros(n, np.int64)
    for s in range(n - 1):
        h = abs(xs[s + 1] - xs[s]) + 2.0 * cap + 4.0
        w = abs(ys[s + 1] - ys[s]) + 2.0 * cap + 4.0
        first[s + 1] = first[s] + int(min(h, 1e9) * min(w, 1e9))
        if first[s + 1] > _MAX_LISTED:
            break
    listed = n > 1 and first[n - 1] <= _MAX_LISTED
    size = first[n - 1] if listed else 0
    ci = np.empty(size, np.int64)
    cj = np.empty(size, np.int64)
    cd = np.empty(size)
    count = np.full(n, -1, np.int64)  # -1: not listed yet
    for k in range(m):
        maxo = 0.0
        for i in range(1, n - 1):
            ab[i] = abs(offsets[k, i - 1])
            maxo = max(maxo, ab[i])
        best = reach
        for q in range(order.shape[0]):
            s = order[q]
            if seg[s] - maxo >= best:
                break
            amax = max(ab[s], ab[s + 1])
            if seg[s] - amax >= best:
                continue
            # the moved ends of segment s (only the segments looked at need them)
            for e in range(2):
                i = s + e
                if 0 < i < n - 1:
                    o = offsets[k, i - 1]
                    sx[e] = xs[i] + o * nx[i]
                    sy[e] = ys[i] + o * ny[i]
                else:
                    sx[e] = xs[i]
                    sy[e] = ys[i]
            if not listed:
                d = polyline_clearance(sx, sy, occupied, best, stop)
                best = min(best, d)
            else:
                if count[s] < 0:
                    count[s] = _list_candidates(xs, ys, s, occupied, cap, ci, cj, cd, first[s])
                ax = sx[0]
                ay = sy[0]
                bx = sx[1]
                by = sy[1]
                lx = min(ax, bx)
                hx = max(ax, bx)
                ly = min(ay, by)
                hy = max(ay, by)
                for c in range(first[s], first[s] + count[s]):
                    if cd[c] - amax > best + _SLACK:
                        break  # this square and every later one are farther than best
                    fi = float(ci[c])
                    fj = float(cj[c])
                    ex = max(fi - 0.5 - hx, 0.0, lx - fi - 0.5)
                    ey = max(fj - 0.5 - hy, 0.0, ly - fj - 0.5)
                    bound = best + _SLACK
                    if ex * ex + ey * ey > bound * bound:
                        continue
                    if ex > _SLACK or ey > _SLACK:
                        d = _apart_distance(ax, ay, bx, by, bx - ax, by - ay, fi - 0.5, fi + 0.5,
                                            fj - 0.5, fj + 0.5)
                    else:
                        d = segment_square_distance(ax, ay, bx, by, fi, fj)
                    best = min(best, d)
            if best < stop:
                break
        out[k] = best
    return out


@njit(cache=True, nogil=True)
def stable_argsort(values):
    """``np.argsort(values, kind="stable")`` for a 1-D float array (compiles far faster in numba).

    Insertion sort of runs of 16, then bottom-up merges; ties keep their
    order, so the result is the unique stable order, that of NumPy.

    >>> import numpy as np
    >>> v = np.array([2.0, 1.0, 2.0, 0.5, 1.0])
    >>> stable_argsort(v).tolist(), np.argsort(v, kind="stable").tolist()
    ([3, 1, 4, 0, 2], [3, 1, 4, 0, 2])
    """
    n = values.shape[0]
    idx = np.arange(n)
    run = 16
    for lo in range(0, n, run):
        for i in range(lo + 1, min(lo + run, n)):
            x = idx[i]
            j = i
            while j > lo and values[idx[j - 1]] > values[x]:
                idx[j] = idx[j - 1]
                j -= 1
            idx[j] = x
    tmp = np.empty(n, np.int64)
    width = run
    while width < n:
        for lo in range(0, n, 2 * width):
            mid = min(lo + width, n)
            hi = min(lo + 2 * width, n)
            i = lo
            j = mid
            k = lo
            while i < mid and j < hi:
                if values[idx[j]] < values[idx[i]]:  # the left one first on ties
                    tmp[k] = idx[j]
                    j += 1
                else:
                    tmp[k] = idx[i]
                    i += 1
                k += 1
            while i < mid:
                tmp[k] = idx[i]
                i += 1
                k += 1
            while j < hi:
                tmp[k] = idx[j]
                j += 1
                k += 1
        idx, tmp = tmp, idx
        width *= 2
    return idx


@njit(cache=True, nogil=True)
def pairwise_sum(a):
    """Sum of a 1-D float array in NumPy's order (pairwise, blocks of 8), so ``a.mean()`` to the bit.

    >>> import numpy as np
    >>> a = np.random.default_rng(0).random(37)
    >>> bool(pairwise_sum(a) == a.sum())
    True
    """
    n = a.shape[0]
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[i]
        return res
    if n <= 128:
        r = a[:8].copy()
        i = 8
        while i < n - (n % 8):
            for j in range(8):
                r[j] += a[i + j]
            i += 8
        res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
        while i < n:
            res += a[i]
            i += 1
        return res
    n2 = n // 2
    n2 -= n2 % 8
    return pairwise_sum(a[:n2]) + pairwise_sum(a[n2:])


# ------------------------------------------------------------- the batched study kernel
@njit(cache=True, nogil=True)
def _noisy_of_path(xs, ys, offsets, occupied, reach, stop):
    """What ``robot.noisy_polyline_clearances`` returns, for one path and its offsets block."""
    n = xs.shape[0]
    m = offsets.shape[0]
    if n < 2:  # one cell: no vertex to move, every copy is the path itself
        d = min(polyline_clearance(xs, ys, occupied, reach, stop), reach)
        return np.full(m, d)
    big = 0.0
    for k in range(m):
        for i in range(offsets.shape[1]):
            big = max(big, abs(offsets[k, i]))
    cap = reach + big if offsets.size else reach
    seg = segment_clearances(xs, ys, occupied, cap)
    order = stable_argsort(seg)  # as robot.noisy_polyline_clearances: np.argsort(kind="stable")
    return noisy_sorted_clearances(xs, ys, seg, order, offsets, occupied, reach, stop)


@njit(cache=True, nogil=True)
def statistics_kernel(occupied, distance, cells, bounds, normals, sigmas, limits, n_samples, reach, stop):
    n_paths = bounds.shape[0] - 1
    n_sig = sigmas.shape[0]
    n_rad = limits.shape[0]
    n_noisy = 0
    for i in range(n_sig):
        if sigmas[i] > 0:
            n_noisy += 1
    minc = np.empty(n_paths)
    meanc = np.empty(n_paths)
    body = np.empty(n_paths)
    hits = np.empty((n_paths, n_sig * n_rad))
    zpos = 0
    clear = np.empty(0)
    for p in range(n_paths):
        lo = bounds[p]
        n = bounds[p + 1] - lo
        xs = np.empty(n)
        ys = np.empty(n)
        dv = np.empty(n)
        for i in range(n):
            r = cells[lo + i, 0]
            c = cells[lo + i, 1]
            xs[i] = float(r)
            ys[i] = float(c)
            dv[i] = distance[r, c]
        mn = dv.min()
        minc[p] = mn
        meanc[p] = pairwise_sum(dv) / n
        cap = mn - 0.5 + 1e-6  # point-to-square <= centre-to-centre - 0.5: an exact cap
        b = 0.0
        if cap > 0:
            b = min(polyline_clearance(xs, ys, occupied, cap, 0.0), cap)
        body[p] = b
        if n_rad == 0:
            continue
        if n_noisy:
            m = max(n - 2, 0)
            offsets = np.empty((n_noisy * n_samples, m))
            row = 0
            for i in range(n_sig):
                if sigmas[i] > 0:
                    for k in range(n_samples):
                        for j in range(m):
                            offsets[row, j] = sigmas[i] * normals[zpos + k * m + j]
                        row += 1
            zpos += n_samples * m
            clear = _noisy_of_path(xs, ys, offsets, occupied, reach, stop)
        row = 0
        for i in range(n_sig):
            for j in range(n_rad):
                if sigmas[i] == 0:
                    hits[p, i * n_rad + j] = 1.0 if b <= limits[j] else 0.0
                else:
                    count = 0
                    for k in range(n_samples):
                        if clear[row * n_samples + k] <= limits[j]:
                            count += 1
                    hits[p, i * n_rad + j] = count / n_samples
            if sigmas[i] > 0:
                row += 1
    return minc, meanc, body, hits


# ------------------------------------------------- unvalidated inner-loop helpers (Python)
def polyline_body_clearance(occupied, path, centre_distance):
    """:func:`safenav.safety.robot.body_clearance` without validation, for inner loops.

    Parameters
    ----------
    occupied : ndarray of bool
        ``grid.occupied``.
    path : ndarray of int, shape (n, 2)
        A valid path on that grid (not checked).
    centre_distance : ndarray of float, shape (n,)
        Euclidean centre distance of each path cell to the nearest obstacle
        cell (``obstacle_distance(grid, metric="euclidean")[path.T]``).

    Returns
    -------
    float
        As :func:`body_clearance` (0.0 when the path touches an obstacle).
    """
    reach = float(np.min(centre_distance)) - 0.5 + 1e-6
    if reach <= 0:
        return 0.0
    xs = path[:, 0].astype(np.float64)
    ys = path[:, 1].astype(np.float64)
    return float(min(polyline_clearance(xs, ys, occupied, reach, 0.0), reach))


def noisy_polyline_clearances(occupied, path, offsets, reach, stop=0.0):
    """Body clearances of noisy copies of ``path``, without validation.

    ``offsets`` (shape ``(m, n - 2)``, cells) moves each interior vertex of
    copy ``i`` sideways (perpendicular to the direction from the previous to
    the next vertex) by ``offsets[i]``.  A value is exact when it lies in
    ``[stop, reach)``; values at or above ``reach`` read ``reach``, values
    below ``stop`` are some value below ``stop``.  See
    :func:`safenav.safety.robot.noisy_clearances` for the validated version.
    """
    xs = path[:, 0].astype(np.float64)
    ys = path[:, 1].astype(np.float64)
    offsets = np.ascontiguousarray(offsets, dtype=np.float64)
    if len(xs) < 2:  # one cell: no vertex to move, every copy is the path itself
        d = min(polyline_clearance(xs, ys, occupied, float(reach), float(stop)), float(reach))
        return np.full(offsets.shape[0], d)
    cap = float(reach) + (float(np.abs(offsets).max()) if offsets.size else 0.0)
    seg = segment_clearances(xs, ys, occupied, cap)
    order = np.argsort(seg, kind="stable")
    return noisy_sorted_clearances(xs, ys, seg, order, offsets, occupied, float(reach), float(stop))
