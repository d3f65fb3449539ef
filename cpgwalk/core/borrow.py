"""Borrowed array views: numba arrays without a reference count, for the inner loop.

Every numba array carries a pointer to its reference-counted memory block. Passing an array to a helper that is
not inlined, or taking a view such as ``W[0]``, makes numba emit ``NRT_incref``/``NRT_decref`` calls, and each of
those is an atomic (``lock``-prefixed) memory operation. In the integration loop these added up to about half of
the run time (measured with ``perf``: 9.4 us per 0.1 ms step, 50 % of the samples in ``NRT_incref/decref``).

:func:`borrow` returns the same array (same data pointer, shape and strides) with a null memory-block pointer.
numba's reference-count calls test for null before touching memory, so on a borrowed array they are free of
atomics. A borrowed array does not keep its memory alive: the caller must hold the original for as long as the
borrowed view is used. :func:`cpgwalk.core.integrator.run` does so by passing the originals' borrowed views to
its loop as call arguments while the originals stay alive in its own frame until the call returns.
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
