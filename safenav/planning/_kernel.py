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

from ._moves import DC, DR
from ._openlist import ctz, open_init, open_pop, open_push, prefetch
from ._tables import (
    DONE_MOVES,
    H_EUCLIDEAN,
    H_MANHATTAN,
    H_OCTILE,
    H_ZERO,
    done_moves,
    fixed_point_units,
    move_masks_numpy,
)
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
    "masks_compiled",
    "move_masks",
    "move_masks_numpy",
    "trace_path",
]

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


def masks_compiled():
    """Whether the compiled mask builder is loaded in this process (its first call costs
    a compilation or a cache load, far more than the NumPy builder on most maps).
    """
    return bool(_move_masks.signatures)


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
