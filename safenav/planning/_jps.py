"""Jump point search (Harabor & Grastien 2011), with and without corner cutting (numba).

JPS finds the same optimal length as A* on a uniform-cost 8-connected grid
(straight step 1, diagonal sqrt 2) while putting only *jump points* on the
open list.  Two move sets have pruning rules here: the default of the rest
of safenav, where a diagonal step needs both orthogonal neighbours free (no
corner cutting), and ``diagonal="always"`` (``corner_cutting=True``), where it
needs only its target free (the rules at the end of this docstring).  The
default variant's rules (Harabor & Grastien 2014 use the same ones):

* **Diagonal moves have no forced neighbours.**  Arriving at ``x`` by the
  diagonal ``(dr, dc)`` means both cells ``x - (dr, 0)`` and ``x - (0, dc)``
  are free, so every neighbour behind ``x`` is reached at least as cheaply
  without ``x``.  The natural successors are the two straight components
  ``(dr, 0)`` and ``(0, dc)`` and the diagonal itself.  A diagonal jump
  stops at a cell when it is the goal, or when a straight jump along either
  component finds a jump point.
* **A straight move has a forced neighbour on a side** when the side cell
  is free but the cell *behind it* (diagonally back on that side) is blocked.
  Moving east from ``p = (r, c - 1)`` to ``x = (r, c)`` with ``(r - 1, c)``
  free: if ``(r - 1, c - 1)`` is free, ``p -> (r - 1, c)`` is one diagonal
  (sqrt 2 < 2) and ``(r - 1, c + 1)`` is reached via it at equal cost, so
  both are pruned; if ``(r - 1, c - 1)`` is blocked that diagonal is illegal,
  and ``x`` must turn: north and north-east become successors.  (With corner
  cutting allowed the rule is the mirror image -- side blocked and the cell
  diagonally *ahead* free -- because the robot may then slip diagonally past
  the blocked side; without corner cutting it cannot, and the turn happens
  one cell later, at the cell beside the opening.)  A straight jump stops at
  the goal, at a cell with a forced neighbour, or (dead end) before a
  blocked cell.

With corner cutting (``diagonal="always"``; :data:`SUCC_CC`, :data:`JUMP_POINT_CC`,
:data:`DIAG_JUMP_CC`, :data:`STOP_CC`), the rules of Harabor & Grastien (2011):

* a straight move east to ``x`` forces the diagonal ahead on a side,
  ``x + (-1, 1)``, when the side cell ``x + (-1, 0)`` is blocked and that
  diagonal is free (with the side free, ``p -> x + (-1, 0) -> x + (-1, 1)``
  is as short; the same mirrored to the south);
* a diagonal move ``(dr, dc)`` arriving at ``x`` forces ``x + (dr, -dc)``
  when ``x - (0, dc)`` is blocked and ``x + (-dr, dc)`` when ``x - (dr, 0)``
  is blocked, so a diagonal scan also stops at such a cell, which becomes a
  successor (a jump point) itself.

Straight scans do not walk cell by cell: per map, :func:`jps_tables` builds
one "stop" bitset per straight direction (a bit per cell: the scan must stop
here, either forced or facing a wall), rows for east/west and columns for
north/south, mirrored for west and north so that every scan looks for the
next set bit at a higher position.  A scan is then a count of trailing zeros
per 64 cells.  The bitsets take 4 bits per cell.

Diagonal jumps use intermediate pruning (see :func:`jps_kernel`).  The open
list is the 4-ary heap with the tie stack of :mod:`safenav.planning._kernel` (smallest
``f``, then largest ``g``, then last in first out), on exact fixed-point
integer costs (:func:`safenav.planning._kernel.fixed_point_units`), with the octile
heuristic: ties are real ties and the lengths compared are exact sums of
steps.  The returned path lists every cell (jump points and the cells between
them), so it has the semantics of A*'s: connected, on free cells, cutting
a corner only under ``diagonal="always"``, its length the sum of its steps.
The default rules are checked against A* on all 18,820 Moving AI rows and on
620 random grids, the corner-cutting ones on 600 rows and 1,020 random grids
(``tests/test_jps.py``).

``expanded`` counts jump points taken off the open list; one JPS expansion
scans many cells, so it is not comparable one-to-one with A*'s count.
"""

import numpy as np
from numba import njit
from numba import uint64 as U  # unsigned indices: no negative-index wrap-around code

from ._moves import DC, DR, HORZ, VERT
from ._openlist import ctz, open_init, open_pop, open_push

__all__ = ["DIAG_JUMP_CC", "JUMP_POINT", "JUMP_POINT_CC", "STOP", "STOP_CC", "SUCC", "SUCC_CC", "jps_kernel",
           "jps_margin", "jps_tables", "tables_compiled"]

# Directions as in safenav.planning._moves: 0 N, 1 E, 2 S, 3 W, 4 NE, 5 SE, 6 SW, 7 NW.
_DR = tuple(int(x) for x in DR)
_DC = tuple(int(x) for x in DC)


def _d_of(dr, dc):
    """The direction 0..7 of the step ``(dr, dc)``."""
    for d in range(8):
        if (_DR[d], _DC[d]) == (dr, dc):
            return d
    raise AssertionError


def _side_rules():
    """For each straight direction: ``[(side, behind_diagonal, forward_diagonal), ...]``.

    ``side`` is the straight move to the side, ``behind_diagonal`` the
    diagonal move from ``x`` to the cell behind the side cell (legal exactly
    when that cell is free, the side and the cell behind ``x`` being free),
    ``forward_diagonal`` the diagonal to the cell ahead of the side cell.
    """
    rules = {}
    for d in range(4):
        dr, dc = _DR[d], _DC[d]
        sides = [(dc, dr), (-dc, -dr)]  # the two perpendicular unit vectors
        rules[d] = [(_d_of(sr, sc), _d_of(sr - dr, sc - dc), _d_of(sr + dr, sc + dc))
                    for sr, sc in sides]
    return rules


def _tables(corner_cutting=False):
    """``SUCC[pd, mask]``: successor directions of a jump point reached by
    direction ``pd`` (8: the start), before the legality mask is applied;
    ``JUMP_POINT[d, mask]``: 1 if a straight scan in direction ``d`` stops
    at a cell with this mask because the cell has a forced neighbour;
    ``DIAG_JUMP[d, mask]``: 1 if a diagonal scan in direction ``d`` (4..7) stops
    at a cell with this mask because the cell has a forced neighbour (never,
    without corner cutting).

    Without corner cutting a straight move's side neighbour is forced when the
    cell diagonally *behind* it is blocked (see the module docstring).  With
    ``corner_cutting`` (the move set of ``diagonal="always"``: a diagonal step
    needs only its target free) the rules are those of Harabor & Grastien
    (2011): a straight move's diagonal *ahead* on a side is forced when the side
    cell is blocked, and a diagonal move ``(dr, dc)`` arriving at ``x`` forces
    ``x + (dr, -dc)`` when ``x - (0, dc)`` is blocked and ``x + (-dr, dc)``
    when ``x - (dr, 0)`` is blocked.
    """
    rules = _side_rules()
    succ = np.zeros((9, 256), dtype=np.uint8)
    jp = np.zeros((4, 256), dtype=np.uint8)
    djp = np.zeros((8, 256), dtype=np.uint8)
    for m in range(256):
        def legal(d):
            return (m >> d) & 1  # noqa: B023 (called only within this iteration)

        for d in range(4):
            s = 1 << d
            for side, behind, ahead in rules[d]:
                forced = (not legal(side) and legal(ahead)) if corner_cutting else (
                    legal(side) and not legal(behind))
                if forced:
                    s |= (1 << ahead) if corner_cutting else (1 << side) | (1 << ahead)
                    jp[d, m] = 1
            succ[d, m] = s
        for d in range(4, 8):
            s = (1 << d) | (1 << int(VERT[d])) | (1 << int(HORZ[d]))
            if corner_cutting:
                dr, dc = _DR[d], _DC[d]
                for side, fwd in ((_d_of(0, -dc), _d_of(dr, -dc)), (_d_of(-dr, 0), _d_of(-dr, dc))):
                    if not legal(side) and legal(fwd):
                        s |= 1 << fwd
                        djp[d, m] = 1
            succ[d, m] = s
        succ[8, m] = 0xFF
    return succ, jp, djp


SUCC, JUMP_POINT, _ = _tables()  # no forced neighbours after a diagonal step
#: The tables of the corner-cutting rules (``diagonal="always"``).
SUCC_CC, JUMP_POINT_CC, DIAG_JUMP_CC = _tables(corner_cutting=True)


def _stop_table(jump_point):
    """``STOP[mask]``: bit 0 east, 1 west, 2 south, 3 north -- a straight scan in that
    direction stops at a cell with this move mask (it cannot go on, or it is forced).
    """
    out = np.zeros(256, dtype=np.uint8)
    for m in range(256):
        for bit, d in enumerate((1, 3, 2, 0)):
            if not (m >> d) & 1 or jump_point[d, m]:
                out[m] |= 1 << bit
    return out


STOP = _stop_table(JUMP_POINT)
STOP_CC = _stop_table(JUMP_POINT_CC)
for _a in (SUCC, JUMP_POINT, SUCC_CC, JUMP_POINT_CC, DIAG_JUMP_CC, STOP, STOP_CC):
    _a.setflags(write=False)


#: Compile options of the JPS kernels.  ``error_model="numpy"`` leaves out the
#: division-by-zero checks of ``//`` (no divisor here is ever zero), which makes
#: the compiled code smaller and the first call's compilation shorter.
_OPTS = {"cache": True, "nogil": True, "error_model": "numpy"}


#: Maps of at most this many padded cells get their stop bitsets from numpy
#: (:func:`_tables_numpy`, at most about half a millisecond); larger ones from
#: the compiled :func:`_fill_tables`.  Its compilation (about a second in a fresh
#: environment) would cost a small map far more than it ever saves.
NUMPY_TABLE_CELLS = 1 << 15


def tables_compiled():
    """Whether the compiled :func:`_fill_tables` is loaded in this process."""
    return bool(_fill_tables.signatures)


def jps_tables(mask, rows_p, cols_p, *, compiled=None, corner_cutting=False):
    """Per-direction stop bitsets of a padded move mask.

    Returns one int64 array: ``rows_p`` rows of ``we = ceil(cols_p / 64)``
    words for east (bit ``c`` of row ``r``), the same for west (bit
    ``cols_p - 1 - c``), then ``cols_p`` columns of ``ws = ceil(rows_p /
    64)`` words for south (bit ``r``) and north (bit ``rows_p - 1 - r``).  A
    bit is set where a straight scan in that direction must stop: the cell
    cannot move on (wall ahead, or blocked itself) or has a forced neighbour
    (:data:`STOP`).  Bits past the end of a row or column are never read (a
    scan always stops at the blocked border), and the two ways of computing
    the table may leave different values there.

    ``compiled`` picks the implementation: ``None`` (default) numpy for maps
    of at most :data:`NUMPY_TABLE_CELLS` padded cells, the compiled
    :func:`_fill_tables` for larger ones; ``True`` or ``False`` forces one.
    ``corner_cutting`` builds the bitsets of the corner-cutting rules
    (:data:`STOP_CC`, for the move mask of ``diagonal="always"``).

    Examples
    --------
    >>> import numpy as np
    >>> from safenav.planning._kernel import move_masks
    >>> mask = move_masks(np.ones((1, 3), bool))  # one row of three free cells
    >>> bits = jps_tables(mask, 3, 5)
    >>> bits.dtype, bits.shape  # east and west: 3 rows of 1 word; south and north: 5 columns
    (dtype('int64'), (16,))
    >>> [int(bits[1]) >> c & 1 for c in range(5)]  # row 1 east: stop at the last free cell
    [1, 0, 0, 1, 1]
    >>> fast = jps_tables(mask, 3, 5, compiled=True)  # the compiled version, as for large maps
    >>> [int(fast[1]) >> c & 1 for c in range(5)]
    [1, 0, 0, 1, 1]
    """
    if compiled is None:
        compiled = rows_p * cols_p > NUMPY_TABLE_CELLS
    if not compiled:
        return _tables_numpy(mask, rows_p, cols_p, STOP_CC if corner_cutting else STOP)
    we = (cols_p + 63) >> 6
    ws = (rows_p + 63) >> 6
    out = np.empty(2 * rows_p * we + 2 * cols_p * ws, np.uint64)
    work = np.empty((3 * rows_p + 3) * we + 64, np.uint64)
    _fill_tables(mask, np.int64(rows_p), np.int64(cols_p), out, work, bool(corner_cutting))
    return out.view(np.int64)


def _packed_rows(plane, words):
    """The rows of the 0/1 ``uint8`` image ``plane``, ``words`` little-endian uint64 each."""
    out = np.zeros((plane.shape[0], 8 * words), np.uint8)
    out[:, :(plane.shape[1] + 7) >> 3] = np.packbits(plane, axis=1, bitorder="little")
    return out.view(np.uint64).ravel()


def _tables_numpy(mask, rows_p, cols_p, stop=STOP):
    """:func:`jps_tables` cell by cell in numpy: ``stop`` (:data:`STOP`) of every cell, packed."""
    st = np.take(stop, mask).reshape(rows_p, cols_p)
    st_t = np.ascontiguousarray(st.T)  # packbits is fast along contiguous rows only
    we = (cols_p + 63) >> 6
    ws = (rows_p + 63) >> 6
    return np.concatenate([_packed_rows(st & 1, we),
                           _packed_rows(np.ascontiguousarray(((st >> 1) & 1)[:, ::-1]), we),
                           _packed_rows((st_t >> 2) & 1, ws),
                           _packed_rows(np.ascontiguousarray(((st_t >> 3) & 1)[:, ::-1]), ws)]
                          ).view(np.int64)


@njit(**_OPTS)
def _fill_tables(mask, rows_p, cols_p, out, work, cc):
    """The compiled :func:`jps_tables`, 64 cells at a time: fills ``out``, using
    ``work`` as scratch space (``(3 rows_p + 3) we + 64`` words: the packed rows with
    an empty row above and below, the south and north rows, one west row, a
    64-word block for transposes); ``cc``: the corner-cutting rules (:data:`STOP_CC`).

    The cells with a legal move are packed into one bit row per grid row (a
    cell without one stops every scan, as a blocked cell does), the four stop
    rules are word operations on a row and its two neighbours (east, for
    instance, stops where the cell cannot step east, or where a side neighbour
    is open while the cell diagonally behind it is not), and the south and
    north rows are turned into columns by 64 x 64 bit transposes.
    """
    we = (cols_p + 63) >> 6
    ws = (rows_p + 63) >> 6
    base_w = rows_p * we
    base_s = 2 * base_w
    base_n = base_s + cols_p * ws
    o_s = (rows_p + 2) * we  # scratch: south rows, north rows, one west row, the block
    o_n = o_s + rows_p * we
    o_w = o_n + rows_p * we
    blk = o_w + we
    zero = np.uint64(0)
    one = np.uint64(1)
    s63 = np.uint64(63)
    # bit rows of "has a legal move", with an empty row above and below
    for w in range(we):
        work[U(w)] = zero
        work[U((rows_p + 1) * we + w)] = zero
    for r in range(rows_p):
        row = r * cols_p
        base = (r + 1) * we
        for w in range(we):
            acc = zero
            c0 = w << 6
            n = cols_p - c0
            if n > 64:
                n = 64
            for j in range(n):
                if mask[U(row + c0 + j)]:
                    acc |= one << np.uint64(j)
            work[U(base + w)] = acc
    tail = np.uint64(we * 64 - cols_p)  # unused bits at the end of a row
    for r in range(rows_p):
        up = r * we
        mid = up + we
        dn = mid + we
        for w in range(we):
            p = work[U(mid + w)]
            pn = work[U(up + w)]
            ps = work[U(dn + w)]
            nn = nm = ns = zero  # the words after and before, for the carries
            if w + 1 < we:
                nn = work[U(up + w + 1)] << s63
                nm = work[U(mid + w + 1)] << s63
                ns = work[U(dn + w + 1)] << s63
            bn = bm = bs = zero
            if w > 0:
                bn = work[U(up + w - 1)] >> s63
                bm = work[U(mid + w - 1)] >> s63
                bs = work[U(dn + w - 1)] >> s63
            # neighbours east (bit c holds c + 1) and west (bit c holds c - 1)
            pe = (p >> one) | nm
            pw = (p << one) | bm
            pne = (pn >> one) | nn
            pnw = (pn << one) | bn
            pse = (ps >> one) | ns
            psw = (ps << one) | bs
            if cc:  # a side blocked and the diagonal ahead on that side free
                out[U(r * we + w)] = ~(p & pe) | (p & ~pn & pne) | (p & ~ps & pse)
                work[U(o_w + w)] = ~(p & pw) | (p & ~pn & pnw) | (p & ~ps & psw)
                work[U(o_s + r * we + w)] = ~(p & ps) | (p & ~pe & pse) | (p & ~pw & psw)
                work[U(o_n + r * we + w)] = ~(p & pn) | (p & ~pe & pne) | (p & ~pw & pnw)
            else:  # a side free and the cell diagonally behind it blocked
                out[U(r * we + w)] = ~(p & pe) | (p & ps & ~(pw & psw)) | (p & pn & ~(pw & pnw))
                work[U(o_w + w)] = ~(p & pw) | (p & pn & ~(pe & pne)) | (p & ps & ~(pe & pse))
                work[U(o_s + r * we + w)] = ~(p & ps) | (p & pe & ~(pn & pne)) | (p & pw & ~(pn & pnw))
                work[U(o_n + r * we + w)] = ~(p & pn) | (p & pw & ~(ps & psw)) | (p & pe & ~(ps & pse))
        # west: the row mirrored, bit c to bit cols_p - 1 - c
        for w in range(we):
            x = work[U(o_w + w)]  # reverse the bits of each word
            x = ((x >> np.uint64(1)) & np.uint64(0x5555555555555555)) | ((x & np.uint64(0x5555555555555555)) << np.uint64(1))  # noqa: E501
            x = ((x >> np.uint64(2)) & np.uint64(0x3333333333333333)) | ((x & np.uint64(0x3333333333333333)) << np.uint64(2))  # noqa: E501
            x = ((x >> np.uint64(4)) & np.uint64(0x0F0F0F0F0F0F0F0F)) | ((x & np.uint64(0x0F0F0F0F0F0F0F0F)) << np.uint64(4))  # noqa: E501
            x = ((x >> np.uint64(8)) & np.uint64(0x00FF00FF00FF00FF)) | ((x & np.uint64(0x00FF00FF00FF00FF)) << np.uint64(8))  # noqa: E501
            x = ((x >> np.uint64(16)) & np.uint64(0x0000FFFF0000FFFF)) | ((x & np.uint64(0x0000FFFF0000FFFF)) << np.uint64(16))  # noqa: E501
            work[U(o_w + w)] = (x >> np.uint64(32)) | (x << np.uint64(32))
        # the reversed row has bit c at we * 64 - 1 - c: shift it down by the unused tail bits
        for w in range(we):
            v = work[U(o_w + we - 1 - w)]
            if tail != zero:
                hi = work[U(o_w + we - 2 - w)] if w + 1 < we else zero
                v = (v >> tail) | (hi << (np.uint64(64) - tail))
            out[U(base_w + r * we + w)] = v
    # south and north: 64 x 64 blocks of rows, transposed into columns
    for b in range(ws):
        for w in range(we):
            for half in range(2):  # south: rows 64 b + i; north: mirrored rows
                src = o_s if half == 0 else o_n
                for i in range(64):
                    q = (b << 6) + i
                    x = zero
                    if q < rows_p:
                        x = work[U(src + (q if half == 0 else rows_p - 1 - q) * we + w)]
                    work[U(blk + i)] = x
                # transpose the block (bit j of word i is entry (i, j)) in place
                j = 32
                m = np.uint64(0x00000000FFFFFFFF)
                while j != 0:
                    sj = np.uint64(j)
                    k = 0
                    while k < 64:
                        t = ((work[U(blk + k)] >> sj) ^ work[U(blk + (k | j))]) & m
                        work[U(blk + (k | j))] ^= t
                        work[U(blk + k)] ^= t << sj
                        k = ((k | j) + 1) & ~j
                    j >>= 1
                    m ^= m << np.uint64(j)
                dst = base_s if half == 0 else base_n
                n = cols_p - (w << 6)
                if n > 64:
                    n = 64
                for i in range(n):
                    out[U(dst + ((w << 6) + i) * ws + b)] = work[U(blk + i)]


def jps_margin(rows_p, cols_p):
    """Most successors one JPS expansion can generate (the open list keeps this much room)."""
    return 8 * min(rows_p, cols_p) + 16


@njit(**_OPTS)
def jps_kernel(mask, bits, rows_p, cols_p, start, goal, hkind, unit, diag,
               g, parent, state, stamp, hf, hg, hn, sf, sg, sn, buf, resume, cc):
    """JPS from ``start`` to ``goal`` (flat padded indices).

    ``mask`` is the no-corner-cutting move mask of
    :func:`safenav.planning._kernel.move_masks`, ``bits`` its :func:`jps_tables`;
    with ``cc`` true, the move mask of ``diagonal="always"`` and its
    corner-cutting bitsets, searched with the corner-cutting rules
    (:data:`SUCC_CC`, :data:`JUMP_POINT_CC`, :data:`DIAG_JUMP_CC`): a diagonal
    scan then also stops at a cell with a forced neighbour, which becomes a
    successor.
    Costs are fixed-point integers (``unit`` per straight step, ``diag`` per
    diagonal step), ``g`` is ``int64``; ``hkind`` 0 searches without a
    heuristic, any other value with the octile distance (the exact
    obstacle-free distance).  ``buf`` is scratch space for ``3 *
    jps_margin(rows_p, cols_p)`` int64.  Heap, stack, ``resume`` and the
    result are as for :func:`safenav.planning._kernel.astar_kernel`, except that the
    heap and the stack keep ``jps_margin`` free entries; the path holds every
    cell, the jump points and the cells between them.

    Diagonal jumps use *intermediate pruning* (Harabor & Grastien 2014): a
    diagonal cell whose straight scans find jump points is not put on the
    open list itself; the jump points its scans find become successors of
    the cell the diagonal started from (their parent), and the diagonal scan
    carries on.  Such a segment is a diagonal run followed by a straight run,
    read back from its two end cells when the path is expanded.  Open-list
    entries carry ``(direction of arrival, row, col)`` packed in one int64,
    so an expansion needs no division and no look-up of its parent.

    The whole search is one compiled function (the open list's helpers
    aside): the straight scan is written once, for both a straight successor
    and the two components of a diagonal, which keeps the first call's
    compilation short.
    """
    small = rows_p if rows_p < cols_p else cols_p
    margin = 8 * small + 16  # jps_margin
    cap = hf.shape[0] - margin
    scap = sf.shape[0] - margin
    gr = goal // cols_p
    gc = goal - gr * cols_p
    closed = stamp + 1
    dunit = diag - unit
    octile = hkind != 0
    we = (cols_p + 63) >> 6
    ws = (rows_p + 63) >> 6
    base_w = rows_p * we
    base_s = 2 * base_w
    base_n = base_s + cols_p * ws
    succ = SUCC_CC if cc else SUCC
    jump = JUMP_POINT_CC if cc else JUMP_POINT

    size, ssize, expanded = resume
    if size < 0:
        g[U(start)] = 0
        parent[U(start)] = -1
        state[U(start)] = stamp
        sr = start // cols_p
        sc = start - sr * cols_p
        adr = abs(sr - gr)
        adc = abs(sc - gc)
        h = unit * adc + dunit * adr if adr < adc else unit * adr + dunit * adc
        hf[0] = h if octile else 0
        hg[0] = 0
        hn[0] = (np.int64(8) << 60) | (sr << 30) | sc  # (direction, row, col); 8: the start
        size = 1
        ssize = 0
        expanded = 0
    open_init(hf, size, np.int64(9223372036854775807))
    status = 0
    while size + ssize > 0:
        if size > cap or ssize > scap:
            status = 2
            break
        pk, gu, size, ssize = open_pop(hf, hg, hn, sf, sg, sn, size, ssize)
        pd = (pk >> 60) & 15  # the entry carries the direction of arrival and the cell's row, col
        ur = (pk >> 30) & 0x3FFFFFFF
        uc = pk & 0x3FFFFFFF
        u = ur * cols_p + uc
        if state[U(u)] == closed or gu > g[U(u)]:
            continue
        state[U(u)] = closed
        expanded += 1
        if u == goal:
            status = 1
            break
        # successors, collected in buf as (entry, g, f)
        nb = 0
        dirs = np.int64(succ[pd, mask[U(u)]] & mask[U(u)])
        while dirs:
            d = ctz(dirs)
            dirs &= dirs - 1
            diagonal = d >= 4
            dr = DR[d]
            dc = DC[d]
            step = dr * cols_p + dc
            a = VERT[d] if diagonal else d  # the straight scans: d itself, or the two
            b = HORZ[d] if diagonal else d  # components of diagonal d at every cell it reaches
            w = u
            r = ur
            c = uc
            gw = gu
            mw = mask[U(u)]
            go = True
            while go:
                if diagonal:
                    if not (mw >> d) & 1:
                        break
                    w += step
                    r += dr
                    c += dc
                    gw += diag
                    # the goal, or (corner cutting) a forced neighbour: w is a successor (h = 0 at
                    # the goal)
                    if w == goal or (cc and DIAG_JUMP_CC[d, mask[U(w)]]):
                        adr = abs(r - gr)
                        adc = abs(c - gc)
                        h = unit * adc + dunit * adr if adr < adc else unit * adr + dunit * adc
                        buf[U(nb)] = (d << 60) | (r << 30) | c
                        buf[U(nb + 1)] = gw
                        buf[U(nb + 2)] = gw + h if octile else gw
                        nb += 3
                        break
                    mw = mask[U(w)]
                else:
                    go = False
                for t in range(2 if diagonal else 1):
                    s = a if t == 0 else b
                    if not (mw >> s) & 1:
                        continue
                    # the straight jump from (r, c) in direction s: along a row or a column
                    horizontal = (s & 1) == 1
                    if horizontal:
                        line, x, gline, gx, n = r, c, gr, gc, cols_p
                        base = r * we if s == 1 else base_w + r * we
                    else:
                        line, x, gline, gx, n = c, r, gc, gr, rows_p
                        base = base_s + c * ws if s == 2 else base_n + c * ws
                    forward = (s == 1) | (s == 2)  # bits in order; else mirrored: position n - 1 - x
                    pos = x + 1 if forward else n - x
                    wi = base + (pos >> 6)  # the next stop at or after pos: count trailing zeros
                    word = bits[U(wi)] & (np.int64(-1) << (pos & 63))
                    while word == 0:
                        wi += 1
                        word = bits[U(wi)]
                    q = ((wi - base) << 6) + ctz(word)
                    if forward:
                        reached = gline == line and x < gx <= q
                    else:
                        q = n - 1 - q
                        reached = gline == line and q <= gx < x
                    if reached:  # the goal lies on the way: it is the successor
                        q = gx
                    elif not jump[s, mask[U(line * cols_p + q if horizontal else q * cols_p + line)]]:
                        continue  # a wall ahead, no jump point
                    gv = gw + (q - x if forward else x - q) * unit
                    vr = r if horizontal else q
                    vc = q if horizontal else c
                    adr = abs(vr - gr)
                    adc = abs(vc - gc)
                    h = unit * adc + dunit * adr if adr < adc else unit * adr + dunit * adc
                    buf[U(nb)] = (s << 60) | (vr << 30) | vc
                    buf[U(nb + 1)] = gv
                    buf[U(nb + 2)] = gv + h if octile else gv
                    nb += 3
        for j in range(0, nb, 3):
            pk = buf[U(j)]
            v = ((pk >> 30) & 0x3FFFFFFF) * cols_p + (pk & 0x3FFFFFFF)
            gv = buf[U(j + 1)]
            sv = state[U(v)]
            if sv == closed:
                continue
            if sv == stamp and gv >= g[U(v)]:
                continue
            g[U(v)] = gv
            parent[U(v)] = u
            state[U(v)] = stamp
            size, ssize = open_push(hf, hg, hn, sf, sg, sn, size, ssize, buf[U(j + 2)], gv, pk)
    # the path: every cell from start to goal through the jump points.  A segment from
    # a jump point p to its successor v is a diagonal run of min(|dr|, |dc|) steps
    # followed by a straight run of the rest (one of the two may be empty).
    n = 0
    v = goal
    while status == 1 and v != start:
        p = parent[U(v)]
        adr = abs(v // cols_p - p // cols_p)
        adc = abs(v % cols_p - p % cols_p)
        n += adr if adr > adc else adc
        v = p
    path = np.empty((n + 1 if status == 1 else 0, 2), np.int64)
    diagonals = 0
    r = goal // cols_p
    c = goal % cols_p
    pr = r
    pc = c
    v = goal
    for i in range(path.shape[0] - 1, -1, -1):  # from the goal back, one cell at a time
        path[i, 0] = r - 1
        path[i, 1] = c - 1
        if r == pr and c == pc and i > 0:  # at a jump point: on towards its parent
            v = parent[U(v)]
            pr = v // cols_p
            pc = v % cols_p
        dr = pr - r
        dc = pc - c
        adr = abs(dr)
        adc = abs(dc)
        diagonals += (adr == adc) & (adr != 0)  # walking back: straight first, then diagonal
        if adr >= adc and dr != 0:
            r += 1 if dr > 0 else -1
        if adc >= adr and dc != 0:
            c += 1 if dc > 0 else -1
    return status, size, ssize, expanded, path, diagonals
