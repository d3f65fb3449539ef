"""Borrowed array views: numba arrays without a reference count, for the inner loop.

Every numba array carries a pointer to its reference-counted memory block. Passing an array to a helper that is
not inlined, or taking a view such as ``W[0]``, makes numba emit ``NRT_incref``/``NRT_decref`` calls, and each of
those is an atomic (``lock``-prefixed) memory operation. In the integration loop these added up to about half of
the run time (measured with ``perf``: 9.4 us per 0.1 ms step, 50 % of the samples in ``NRT_incref/decref``).

:func:`borrow` returns the same array (same data pointer, shape and strides) with a null memory-block pointer.
numba's reference-count calls test for null before touching memory, so on a borrowed array they are free of
atomics. A borrowed array does not keep its memory alive: the caller must hold the original for as long as the
borrowed view is used. Holding it in a local variable is not enough, because numba frees a local array right
after the variable's last use, which is the ``borrow`` call itself. :func:`cpgwalk.core.integrator.run`
therefore uses its scratch arrays once more after the loop has returned (``_hold``). Before that, they were
freed before the loop ran; a thread allocating at the same time could take the memory (see
``tests/test_simulator.py``).
"""

from __future__ import annotations

from numba.core import cgutils, types
from numba.extending import intrinsic


@intrinsic
def borrow(typingctx, arr):
    """``arr`` as a view without a reference to its memory block (see the module docstring)."""
    if not isinstance(arr, types.Array):
        return None

    def codegen(context, builder, sig, args):
        src = context.make_array(sig.args[0])(context, builder, value=args[0])
        out = context.make_array(sig.return_type)(context, builder)
        out.meminfo = cgutils.get_null_value(out.meminfo.type)
        out.parent = cgutils.get_null_value(out.parent.type)
        out.nitems = src.nitems
        out.itemsize = src.itemsize
        out.data = src.data
        out.shape = src.shape
        out.strides = src.strides
        return out._getvalue()

    return arr(arr), codegen
