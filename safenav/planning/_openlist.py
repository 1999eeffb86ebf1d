"""The open list shared by the A* and JPS kernels: a 4-ary heap plus a tie stack.

The open list orders entries ``(f, g, node)`` by smallest ``f`` first and,
among equal ``f``, largest ``g`` (the entry nearer the goal).  It is two
structures held in caller-owned arrays:

* a **4-ary min-heap** ``hf, hg, hn`` (keys ``f`` and ``g``, payload
  ``node``) with ``size`` entries, followed by four sentinel keys (larger
  than any real ``f``) so that the sift-down picks the best of four children
  without bounds checks or branches;
* a **tie stack** ``sf, sg, sn`` with ``ssize`` entries: an entry at least as
  good as both the stack's top and the heap's root goes onto the stack (a
  few array writes instead of a sift-up and a sift-down).  The stack is then
  sorted with its best entry on top, and :func:`open_pop` takes the better of
  the stack's top and the heap's root, so the order is exactly the heap's;
  entries equal in both ``f`` and ``g`` come off last in, first out.  In A*
  most successors whose ``f`` equals the ``f`` of the node being expanded
  take this path.

The functions are compiled with ``_nrt=False``: no reference counting on the
array arguments, so calling them costs the same as writing their code out in
each kernel (measured: 0.99-1.00x, while plain ``@njit`` or
``inline="always"`` helpers taking arrays ran 2.4-2.9x slower).  ``_nrt`` is
an underscore option of numba, which is pinned for this reason;
``tests/test_openlist.py`` checks the order against :mod:`heapq` and
``benchmarks/bench_openlist.py`` the speed.  The keys may be ``int64`` or
``float64``: numba compiles one version per key type, when first used.

The caller keeps room: :func:`open_push` writes up to four entries past
``size`` and one past ``ssize`` without checking.

Examples
--------
>>> import numpy as np
>>> from safenav.planning._openlist import open_init, open_push, open_pop
>>> hf, hg, hn = np.empty(64), np.empty(64), np.empty(64, np.int64)
>>> sf, sg, sn = np.empty(16), np.empty(16), np.empty(16, np.int64)
>>> size, ssize = open_init(hf, 0, np.inf), 0
>>> for f, g, node in [(5.0, 1.0, 10), (3.0, 0.0, 11), (5.0, 2.0, 12), (4.0, 0.0, 13)]:
...     size, ssize = open_push(hf, hg, hn, sf, sg, sn, size, ssize, f, g, node)
>>> out = []
>>> while size + ssize:
...     node, g, size, ssize = open_pop(hf, hg, hn, sf, sg, sn, size, ssize)
...     out.append(int(node))
>>> out
[11, 13, 12, 10]
"""

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba import uint64 as U  # unsigned indices: no negative-index wrap-around code
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["FAST", "ctz", "open_init", "open_pop", "open_push", "prefetch"]

#: Compile options of the helpers (see the module docstring for ``_nrt``).
FAST = {"cache": True, "nogil": True, "_nrt": False}


@intrinsic
def ctz(typingctx, x):
    """Count trailing zeros of a non-zero int64 (LLVM ``cttz``), in compiled code only."""
    sig = types.int64(types.int64)

    def codegen(context, builder, signature, args):
        return builder.cttz(args[0], ir.Constant(ir.IntType(1), 0))

    return sig, codegen


@intrinsic
def prefetch(typingctx, arr, i):
    """Hint the CPU to load ``arr[i]`` into the cache (no effect on results; compiled code only).

    ``i`` need not be a valid index: a prefetch never faults.
    """
    sig = types.void(arr, i)

    def codegen(context, builder, signature, args):
        ary = context.make_array(signature.args[0])(context, builder, args[0])
        byte_ptr = ir.IntType(8).as_pointer()
        ptr = builder.bitcast(builder.gep(ary.data, [args[1]]), byte_ptr)
        i32 = ir.IntType(32)
        fn = cgutils.get_or_insert_function(
            builder.module, ir.FunctionType(ir.VoidType(), [byte_ptr, i32, i32, i32]),
            "llvm.prefetch.p0i8")
        # read, high temporal locality, data cache
        builder.call(fn, [ptr, ir.Constant(i32, 0), ir.Constant(i32, 3), ir.Constant(i32, 1)])
        return context.get_dummy_value()

    return sig, codegen


@njit(**FAST)
def open_init(hf, size, big):
    """Write the four sentinel keys ``big`` after the heap's ``size`` entries; returns ``size``."""
    for j in range(size, size + 4):
        hf[U(j)] = big
    return size


@njit(**FAST)
def open_push(hf, hg, hn, sf, sg, sn, size, ssize, f, g, node):
    """Add ``(f, g, node)``; returns the new ``(size, ssize)``."""
    # at least as good as the best open entry (the stack's top and the heap's root; the
    # root is a sentinel when the heap is empty): onto the stack
    if ssize > 0:
        tf = sf[U(ssize - 1)]
        top = f < tf or (f == tf and g >= sg[U(ssize - 1)])
    else:
        top = True
    if top and (f < hf[0] or (f == hf[0] and g >= hg[0])):
        sf[U(ssize)] = f
        sg[U(ssize)] = g
        sn[U(ssize)] = node
        return size, ssize + 1
    i = size
    hf[U(size + 4)] = hf[U(size + 3)]  # keep four sentinels after the last entry
    while i > 0:  # sift up
        p = (i - 1) >> 2
        pf = hf[U(p)]
        if f < pf or (f == pf and g > hg[U(p)]):
            hf[U(i)] = pf
            hg[U(i)] = hg[U(p)]
            hn[U(i)] = hn[U(p)]
            i = p
        else:
            break
    hf[U(i)] = f
    hg[U(i)] = g
    hn[U(i)] = node
    return size + 1, ssize


@njit(**FAST)
def open_pop(hf, hg, hn, sf, sg, sn, size, ssize):
    """Remove the best entry (the list must not be empty); returns ``(node, g, size, ssize)``."""
    if ssize > 0 and (size == 0 or sf[U(ssize - 1)] < hf[0]
                      or (sf[U(ssize - 1)] == hf[0] and sg[U(ssize - 1)] >= hg[0])):
        ssize -= 1
        return sn[U(ssize)], sg[U(ssize)], size, ssize
    node = hn[0]
    gu = hg[0]
    size -= 1
    lf = hf[U(size)]
    lg = hg[U(size)]
    ln = hn[U(size)]
    hf[U(size)] = hf[U(size + 1)]  # a sentinel takes the last entry's place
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
    return node, gu, size, ssize
