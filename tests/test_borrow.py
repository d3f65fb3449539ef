"""The borrowed (reference-count-free) array view used by the integration loop aliases the original array."""

import numba as nb
import numpy as np

from cpgwalk.core.borrow import borrow


@nb.njit(cache=False)
def _write_through(a):
    b = borrow(a)
    row = b[1]  # a view of a borrowed array: also without a memory block
    row[2] = 7.0
    return b.shape[0], b.shape[1], b.sum()


def test_borrow_aliases_the_original_memory():
    a = np.arange(12.0).reshape(3, 4)
    expected_sum = a.sum() - a[1, 2] + 7.0
    n0, n1, total = _write_through(a)
    assert (n0, n1) == (3, 4)
    assert a[1, 2] == 7.0  # written through the borrowed view into the caller's array
    assert total == expected_sum
