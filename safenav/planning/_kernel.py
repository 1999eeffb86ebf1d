"""The compiled A* kernels (numba).

The grid is searched as a flat array with a one-cell blocked border, so a
neighbour is ``u + offset[d]`` with no bounds check.  Which of the eight moves
are legal from each cell is precomputed once per map as a bit mask
(:func:`move_masks`), so the inner loop visits only the set bits of one byte;
the diagonal policy (:mod:`safenav.planning.diagonal`) lives entirely in that mask.

The moves and the order of their bits are those of :mod:`safenav.planning._moves`.

One A* kernel, :func:`astar_kernel`, which numba compiles for the key type it
is called with: exact fixed-point ``int64`` costs for unweighted grids
(:func:`fixed_point_units`) and ``float64`` for weighted ones.  Both expand
cells in the same order: smallest ``f = g + h`` first, among equal ``f`` the
larger ``g`` (the cell nearer the goal), through the open list of
:mod:`safenav.planning._openlist` (a 4-ary heap with lazy deletion plus a LIFO tie
stack), which the JPS kernel shares.

Everything a search writes belongs to the caller and is reused across
queries: the work arrays ``g``, ``parent`` and ``state`` (``state[v] ==
stamp`` means "g[v] valid, open", ``stamp + 1`` "closed", anything else
"unseen", so nothing is cleared between queries; ``parent`` may be
``int32``), and the open list's arrays.  When the open list is full the kernel
returns status 2 with its sizes; the caller enlarges the arrays and calls
again with ``resume`` to carry on where it stopped.  Open-list entries hold
``(row << 32) | (skip << 24) | col``, so an expansion needs no division, and
``skip`` holds the moves that cannot lower any ``g`` (on unweighted grids,
those to cells the parent reaches in one step, :func:`done_moves`; on
weighted ones, the move back to the parent): they are not looked at.
Skipping them changes nothing but the time.  While a node is expanded, the
cells of the heap's next root are prefetched
(:func:`safenav.planning._openlist.prefetch`), which hides much of the memory latency
on large maps.  Hot arrays are indexed with ``uint64`` (``U(i)``): numba then
emits no negative-index wrap-around code, which measurably speeds up the
loops (the indices are never negative).
"""

import numpy as np
from numba import njit, types
from numba import uint64 as U  # unsigned indices: no negative-index wrap-around code
from numba.extending import overload

from ._moves import DC, DR, ctz
from ._openlist import open_init, open_pop, open_push, prefetch
from .diagonal import POLICY_CODES, resolve_diagonal

__all__ = [
    "DONE_MOVES",
    "H_EUCLIDEAN",
    "H_MANHATTAN",
    "H_OCTILE",
    "H_ZERO",
    "astar_kernel",
    "done_moves",
    "fixed_point_units",
    "layer_masks",
    "move_masks",
    "move_masks_numpy",
    "trace_path",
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
    """Reference (numpy) version of :func:`move_masks`, kept for the tests."""
    policy = resolve_diagonal(diagonal, connectivity=connectivity, corner_cutting=corner_cutting)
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
    if policy != "never":
        # diagonal d = 4..7 is the sum of two straight moves a and b
        parts = {4: (0, 1), 5: (2, 1), 6: (2, 3), 7: (0, 3)}
        for d, (a, b) in parts.items():
            ok = inner & shifted(d)
            if policy == "if_both_free":
                ok &= shifted(a) & shifted(b)
            elif policy == "if_one_free":
                ok &= shifted(a) | shifted(b)
            m |= (ok.astype(np.uint8) << d)
    return mask.ravel()


@njit(cache=True, nogil=True)
def _move_masks(occupied, virtual, policy):
    # policy: POLICY_CODES of safenav.planning.diagonal (0 never, 1 always, 2 if_one_free,
    # 3 if_both_free)
    rows, cols = occupied.shape
    cols_p = cols + 2
    n = (rows + 2) * cols_p
    mask = np.empty(n, np.uint8)
    p = np.empty(n, np.uint8)  # passable, padded by one blocked cell
    for i in range(cols_p):
        p[U(i)] = 0
        p[U(n - 1 - i)] = 0
        mask[U(i)] = 0
        mask[U(n - 1 - i)] = 0
    for r in range(rows):
        base = (r + 1) * cols_p
        p[U(base)] = 0
        p[U(base + cols_p - 1)] = 0
        mask[U(base)] = 0
        mask[U(base + cols_p - 1)] = 0
        for c in range(cols):
            p[U(base + 1 + c)] = not (occupied[r, c] or virtual[r, c])
    for r in range(1, rows + 1):
        row = r * cols_p
        for c in range(1, cols + 1):
            u = row + c
            pn = p[U(u - cols_p)]
            pe = p[U(u + 1)]
            ps = p[U(u + cols_p)]
            pw = p[U(u - 1)]
            m = pn | (pe << 1) | (ps << 2) | (pw << 3)
            if policy != 0:
                ne = p[U(u - cols_p + 1)]
                se = p[U(u + cols_p + 1)]
                sw = p[U(u + cols_p - 1)]
                nw = p[U(u - cols_p - 1)]
                if policy == 3:
                    ne &= pn & pe
                    se &= ps & pe
                    sw &= ps & pw
                    nw &= pn & pw
                elif policy == 2:
                    ne &= pn | pe
                    se &= ps | pe
                    sw &= ps | pw
                    nw &= pn | pw
                m |= (ne << 4) | (se << 5) | (sw << 6) | (nw << 7)
            mask[U(u)] = m * p[U(u)]
    return mask


def move_masks(passable, *, connectivity=None, corner_cutting=None, diagonal=None):
    """Per-cell bit mask of legal moves on the padded grid.

    Parameters
    ----------
    passable : ndarray of bool, shape (rows, cols)
    connectivity : {4, 8}, optional
    corner_cutting : bool, optional
        The older names of ``diagonal`` (:func:`safenav.planning.diagonal.resolve_diagonal`).
    diagonal : {"always", "if_one_free", "if_both_free", "never"}, optional
        When a diagonal move is legal (:mod:`safenav.planning.diagonal`);
        default ``"if_both_free"``.

    Returns
    -------
    ndarray of uint8, shape ((rows + 2) * (cols + 2),)
        Flat, row-major, with a one-cell border that has no legal move.
    """
    passable = np.asarray(passable, dtype=np.bool_)
    return layer_masks(~passable, np.zeros_like(passable), connectivity=connectivity,
                       corner_cutting=corner_cutting, diagonal=diagonal)


def layer_masks(occupied, virtual, *, connectivity=None, corner_cutting=None, diagonal=None):
    """:func:`move_masks` of the cells that are neither ``occupied`` nor ``virtual``
    (a grid's two layers), in one compiled pass.
    """
    policy = resolve_diagonal(diagonal, connectivity=connectivity, corner_cutting=corner_cutting)
    occupied = np.ascontiguousarray(occupied, dtype=np.bool_)
    virtual = np.ascontiguousarray(virtual, dtype=np.bool_)
    return _move_masks(occupied, virtual, POLICY_CODES[policy])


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


def _heuristic(kind, dr, dc, unit, diag, unit_f):
    """``h`` of a cell ``(dr, dc)`` away from the goal, in the key type of ``unit`` (compiled only)."""
    raise NotImplementedError("compiled code only")


@overload(_heuristic)
def _heuristic_impl(kind, dr, dc, unit, diag, unit_f):
    if isinstance(unit, types.Integer):  # fixed-point units (fixed_point_units)
        def fixed(kind, dr, dc, unit, diag, unit_f):
            if kind == 2:
                if dr < dc:
                    return unit * dc + (diag - unit) * dr
                return unit * dr + (diag - unit) * dc
            if kind == 1:
                return np.int64(unit_f * np.sqrt(float(dr * dr + dc * dc)) + 0.5)
            if kind == 3:
                return unit * (dr + dc)
            return np.int64(0)
        return fixed

    def floating(kind, dr, dc, unit, diag, unit_f):
        if kind == 1:
            return np.sqrt(float(dr * dr + dc * dc))
        if kind == 2:
            return float(max(dr, dc)) + 0.41421356237309515 * min(dr, dc)
        if kind == 3:
            return float(dr + dc)
        return 0.0
    return floating


def _scaled(step, weight):
    """``step`` times the cell's ``weight`` (float keys) or ``step`` (fixed-point keys)."""
    raise NotImplementedError("compiled code only")


@overload(_scaled)
def _scaled_impl(step, weight):
    if isinstance(step, types.Integer):
        return lambda step, weight: step
    return lambda step, weight: step * weight


def _largest(unit):
    """A key larger than every ``f``: the heap's sentinel (compiled only)."""
    raise NotImplementedError("compiled code only")


@overload(_largest)
def _largest_impl(unit):
    if isinstance(unit, types.Integer):
        return lambda unit: np.int64(9223372036854775807)
    return lambda unit: np.inf


@njit(cache=True, nogil=True)
def astar_kernel(mask, weights, use_weights, cols_p, start, goal, hkind, unit, diag,
                 g, parent, state, stamp, hf, hg, hn, sf, sg, sn, resume):
    """A* from ``start`` to ``goal`` (flat padded indices).

    One kernel for both key types, which numba compiles separately when
    first used: ``unit``, ``diag`` (the cost of a straight and a diagonal
    step) and the arrays ``g, hf, hg, sf, sg`` are either ``int64``, exact
    fixed-point costs for unweighted grids (:func:`fixed_point_units`), or
    ``float64`` (``unit = 1.0``, ``diag = sqrt 2``), where entering ``v``
    multiplies the step by ``weights[v]`` when ``use_weights``.  ``hf, hg,
    hn`` and ``sf, sg, sn`` are the open list's heap and tie stack
    (:mod:`safenav.planning._openlist`), owned by the caller like the work arrays
    ``g``, ``parent`` and ``state``.  ``resume`` is ``(size, ssize,
    expanded)`` of an interrupted search to carry on (``size < 0`` starts a
    new search).

    Returns ``(status, size, ssize, expanded, path, diagonals)``: status 1
    found (``path`` the ``(n, 2)`` cells of the unpadded grid from start to
    goal, ``diagonals`` its diagonal steps), 0 no path, 2 the heap or the
    stack is full -- the caller enlarges the arrays (keeping their first
    ``size`` / ``ssize`` entries) and calls again with ``resume``.

    Order of expansion: smallest ``f = g + h`` first; among equal ``f`` the
    larger ``g``; equal in both, last in first out.  Successors are pushed
    straight moves first, then diagonals.  Stack entries are never stale: a
    later, cheaper path to ``v`` would give it ``f < f(u)``, impossible with
    a consistent heuristic.
    """
    cap = hf.shape[0] - 16
    scap = sf.shape[0] - 8
    off = np.empty(8, np.int64)
    for d in range(8):
        off[d] = DR[d] * cols_p + DC[d]
    gr = goal // cols_p
    gc = goal - gr * cols_p
    closed = stamp + 1
    unit_f = float(unit)
    # entries hold (row << 32) | (skip << 24) | col, ``skip`` the moves not worth a look
    # (see done_moves); on maps 2**24 columns wide or more, (row << 32) | col
    narrow = cols_p < (1 << 24)
    cmask = 0xFFFFFF if narrow else 0xFFFFFFFF
    smask = 0xFF if narrow else 0
    size, ssize, expanded = resume
    if size < 0:
        g[U(start)] = unit - unit
        parent[U(start)] = -1
        state[U(start)] = stamp
        sr = start // cols_p
        sc = start - sr * cols_p
        hf[0] = _heuristic(hkind, abs(sr - gr), abs(sc - gc), unit, diag, unit_f)
        hg[0] = unit - unit
        hn[0] = (sr << 32) | sc  # the start: no parent (the first expansion uses every move)
        size = 1
        ssize = 0
        expanded = 0
    open_init(hf, size, _largest(unit))
    status = 0
    while size + ssize > 0:
        if size > cap or ssize > scap:  # room for the eight pushes of one expansion
            return 2, size, ssize, expanded, np.empty((0, 2), np.int64), 0
        pk, gu, size, ssize = open_pop(hf, hg, hn, sf, sg, sn, size, ssize)
        if size > 0:  # the heap's new root is likely next: start loading its cells
            nk = hn[0]
            nu = (nk >> 32) * cols_p + (nk & cmask)
            prefetch(mask, U(nu))
            prefetch(state, U(nu - cols_p))
            prefetch(state, U(nu))
            prefetch(state, U(nu + cols_p))
            prefetch(g, U(nu - cols_p))
            prefetch(g, U(nu))
            prefetch(g, U(nu + cols_p))
        ur = pk >> 32
        uc = pk & cmask
        u = ur * cols_p + uc
        if state[U(u)] == closed or gu > g[U(u)]:
            continue  # stale entry
        state[U(u)] = closed
        expanded += 1
        if u == goal:
            status = 1
            break
        mu = np.int64(mask[U(u)])
        m = mu & ~((pk >> 24) & smask)  # the legal moves but those not worth a look
        while m:  # the legal moves, in the order of their bits
            d = ctz(m)
            m &= m - 1
            v = u + off[d]
            sv = state[U(v)]
            if sv == closed:
                continue
            w = weights[U(v)] if use_weights else 1.0
            gv = gu + _scaled(unit if d < 4 else diag, w)
            if sv == stamp and gv >= g[U(v)]:
                continue
            g[U(v)] = gv
            parent[U(v)] = u
            state[U(v)] = stamp
            vr = ur + DR[d]
            vc = uc + DC[d]
            # what v need not look at: the move back here, and (unweighted) the cells u reaches
            skip = np.int64(1) << (d ^ 2) if use_weights else np.int64(DONE_MOVES[U((d << 8) | mu)])
            f = gv + _heuristic(hkind, abs(vr - gr), abs(vc - gc), unit, diag, unit_f)
            size, ssize = open_push(hf, hg, hn, sf, sg, sn, size, ssize, f, gv,
                                    (vr << 32) | ((skip & smask) << 24) | vc)
    if status == 0:
        return 0, size, ssize, expanded, np.empty((0, 2), np.int64), 0
    path, diagonals = trace_path(parent, start, goal, cols_p)
    return 1, size, ssize, expanded, path, diagonals


@njit(cache=True, nogil=True)
def trace_path(parent, start, goal, cols_p):
    """``(path, diagonals)``: the ``(n, 2)`` unpadded cells from ``start`` to ``goal``
    following ``parent`` (flat padded indices), and the number of diagonal steps.
    """
    n = 1
    v = goal
    while v != start:
        v = parent[U(v)]
        n += 1
    path = np.empty((n, 2), np.int64)
    v = goal
    diagonals = 0
    for i in range(n - 1, -1, -1):
        r = v // cols_p
        c = v - r * cols_p
        path[i, 0] = r - 1
        path[i, 1] = c - 1
        if i < n - 1:
            diagonals += np.int64((path[i + 1, 0] != r - 1) & (path[i + 1, 1] != c - 1))
        v = parent[U(v)]
    return path, diagonals
