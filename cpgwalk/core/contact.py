"""Ground profile and the 4-point spring-damper foot contact (paper Sect. 2.1). Compiled with numba.

Contact model
-------------
Each sole point ``j`` penetrating the ground by ``d = g(x_j) - y_j > 0`` receives

* vertically: ``Fy = k_v d - c_v dy_j/dt``, clipped at 0 (the ground only pushes);
* horizontally: ``Fx = -k_h (x_j - x_anchor) - c_h dx_j/dt``, where ``x_anchor`` is the point's horizontal
  position at the end of the first integration step in which it penetrates ("anchored at touchdown").
  A point that touches down inside a step has no horizontal force until the step ends (at most 0.1 ms).

Slip: ``|Fx|`` is limited to ``mu Fy`` (Coulomb, ``body.contact.friction_mu``, ``.inf`` = never slips). When the
limit is reached at the end of a step, the anchor is moved so that the spring force equals the limit, i.e. the
anchor drags along with the sliding point. The anchor is released when the point leaves the ground.

Forces act along the world vertical and horizontal also on a slope (the paper's slopes are at most ~1 deg);
the penetration is measured vertically.
"""

from __future__ import annotations

import numba as nb

from .layout import P_CH, P_CV, P_KH, P_KV, P_MU, P_SLOPE_TAN, P_SLOPE_X0

JIT = dict(cache=True, nogil=True, fastmath={"contract"}, error_model="numpy")


@nb.njit(**JIT)
def ground_height(x, P):
    """Ground height [m] at horizontal position ``x``: flat (0) up to ``slope_start``, then a constant slope."""
    x0 = P[P_SLOPE_X0]
    if x <= x0:
        return 0.0
    return (x - x0) * P[P_SLOPE_TAN]


@nb.njit(**JIT)
def point_force(px, py, vx, vy, anchored, anchor_x, P):
    """Ground reaction on one sole point. Returns ``(Fx, Fy)`` in N (world frame)."""
    d = ground_height(px, P) - py
    if d <= 0.0:
        return 0.0, 0.0
    fy = P[P_KV] * d - P[P_CV] * vy
    if fy <= 0.0:
        return 0.0, 0.0
    fx = 0.0
    if anchored > 0.5:
        fx = -P[P_KH] * (px - anchor_x) - P[P_CH] * vx
        lim = P[P_MU] * fy
        if fx > lim:
            fx = lim
        elif fx < -lim:
            fx = -lim
    return fx, fy


@nb.njit(**JIT)
def update_anchor(px, py, vx, anchored, anchor_x, fy, P):
    """End-of-step anchor bookkeeping for one point. Returns the new ``(anchored, anchor_x)``."""
    d = ground_height(px, P) - py
    if d <= 0.0:
        return 0.0, 0.0
    if anchored < 0.5:
        return 1.0, px  # touchdown: anchor where the point is
    fx = -P[P_KH] * (px - anchor_x) - P[P_CH] * vx
    lim = P[P_MU] * fy
    if fx > lim:  # slipping: drag the anchor so that the spring-damper force equals the Coulomb limit
        anchor_x = px + (lim + P[P_CH] * vx) / P[P_KH]
    elif fx < -lim:
        anchor_x = px + (-lim + P[P_CH] * vx) / P[P_KH]
    return 1.0, anchor_x
