"""Branch-free exp and sin over short arrays, written so that LLVM vectorises them (AVX2 / AVX-512).

numba calls the scalar libm for ``math.exp``/``math.sin``; the 18 muscles need 72 such calls per derivative
evaluation, which dominated the step cost. These loops evaluate the same functions lane-parallel:

* ``vexp``: Cody-Waite reduction ``x = k ln2 + r`` (|r| <= ln2/2), Taylor polynomial to r^13, scale by
  ``2^k`` from a table. Arguments are clamped to [-700, 700] and the table index to its range, so a NaN
  argument gives NaN (caught by the divergence check), never an out-of-bounds read.
* ``vsin``: reduction ``x = k pi + r`` (|r| <= pi/2, two-constant Cody-Waite, accurate for |x| < 1e5), odd
  Taylor polynomial to r^23, sign ``(-1)^k``.

Both agree with libm to a few ulp over the tested ranges (``tests/test_vmath.py``).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

JIT = dict(cache=True, nogil=True, fastmath={"contract"}, error_model="numpy")

_LOG2E = 1.4426950408889634
_LN2_HI = 6.93147180369123816490e-01
_LN2_LO = 1.90821492927058770002e-10
_PI_HI = 3.141592653589793116
_PI_LO = 1.2246467991473532e-16
_INV_PI = 0.3183098861837907
_POW2 = np.array([2.0 ** k for k in range(-1022, 1024)])  # 2^k for k in [-1022, 1023]
_POW2_OFF = 1022
_POW2_LAST = len(_POW2) - 1


@nb.njit(**JIT)
def vexp(a, out, n):
    """out[i] = exp(a[i]) for i < n."""
    for i in range(n):
        x = min(max(a[i], -700.0), 700.0)
        k = math.floor(x * _LOG2E + 0.5)
        r = (x - k * _LN2_HI) - k * _LN2_LO
        p = 1.0 / 6227020800.0
        p = p * r + 1.0 / 479001600.0
        p = p * r + 1.0 / 39916800.0
        p = p * r + 1.0 / 3628800.0
        p = p * r + 1.0 / 362880.0
        p = p * r + 1.0 / 40320.0
        p = p * r + 1.0 / 5040.0
        p = p * r + 1.0 / 720.0
        p = p * r + 1.0 / 120.0
        p = p * r + 1.0 / 24.0
        p = p * r + 1.0 / 6.0
        p = p * r + 0.5
        p = p * r + 1.0
        p = p * r + 1.0
        j = int(k) + _POW2_OFF  # an integer clamp: safe even for a NaN argument (the result is then NaN)
        j = min(max(j, 0), _POW2_LAST)
        out[i] = p * _POW2[j]


@nb.njit(**JIT)
def vsin(a, out, n):
    """out[i] = sin(a[i]) for i < n (|a| < 1e5)."""
    for i in range(n):
        x = a[i]
        k = math.floor(x * _INV_PI + 0.5)
        r = (x - k * _PI_HI) - k * _PI_LO
        r2 = r * r
        p = -1.0 / 25852016738884976640000.0
        p = p * r2 + 1.0 / 51090942171709440000.0
        p = p * r2 - 1.0 / 121645100408832000.0
        p = p * r2 + 1.0 / 355687428096000.0
        p = p * r2 - 1.0 / 1307674368000.0
        p = p * r2 + 1.0 / 6227020800.0
        p = p * r2 - 1.0 / 39916800.0
        p = p * r2 + 1.0 / 362880.0
        p = p * r2 - 1.0 / 5040.0
        p = p * r2 + 1.0 / 120.0
        p = p * r2 - 1.0 / 6.0
        p = p * r2 + 1.0
        half = k * 0.5
        sign = 1.0 - 4.0 * (half - math.floor(half))  # +1 for even k, -1 for odd k
        out[i] = sign * (p * r)
