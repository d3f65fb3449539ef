"""Equations of motion of the 7-link planar skeleton (paper Sect. 2.1). Compiled with numba.

Method
------
Lagrange's equations in the generalised coordinates of :mod:`cpgwalk.core.layout`, assembled numerically from
the link Jacobians (equivalent to the symbolic derivation, and the standard composite form):

    M(q) qdd = sum_i J_i^T (F_i - m_i Jdot_i qd) + tau,
    M(q)     = sum_i m_i J_i^T J_i + I_i j_i^T j_i,

where ``J_i`` (2x9) is the Jacobian of the COM of link ``i``, ``j_i`` (1x9) that of its absolute angle, ``F_i`` the
external forces at the COM (gravity, the push on the HAT) and ``tau`` the generalised joint torques. In the
plane every link vector ``v`` rotates with its absolute angular rate ``w``, so ``Jdot qd = -sum w_k^2 v_k`` along
the chain (centripetal terms). The contact forces enter as ``J_p^T F_p`` at each sole point.
``M`` is symmetric positive definite and is solved by Cholesky factorisation.

Link geometry: the HAT COM is at ``R(theta_trunk) (cx, cy)`` from the hip joint; thigh and shank are straight
links pointing down at zero angle; foot-frame vectors (COM, sole points) are rotated by the foot's absolute
angle. ``R(a)`` is the anticlockwise rotation by ``a``.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .contact import point_force
from .layout import (
    D_ANCH_X,
    D_ANCHED,
    ND,
    NPT,
    NQ,
    P_C_SH,
    P_C_TH,
    P_CFT_X,
    P_CFT_Y,
    P_CHAT_X,
    P_CHAT_Y,
    P_CONTACT_ON,
    P_G,
    P_I_FT,
    P_I_HAT,
    P_I_SH,
    P_I_TH,
    P_L_SH,
    P_L_TH,
    P_M_FT,
    P_M_HAT,
    P_M_SH,
    P_M_TH,
    P_MASS_DELTA,
    P_MASS_T,
    P_PT_X,
    P_PT_Y,
    P_PUSH_F,
    P_PUSH_T0,
    P_PUSH_T1,
    P_SUP_DTH,
    P_SUP_DX,
    P_SUP_DY,
    P_SUP_H,
    P_SUP_KTH,
    P_SUP_KY,
    P_SUP_V,
    P_THETA_REF,
    X_Q,
    X_QD,
)
from .vmath import vsin

JIT = dict(cache=True, nogil=True, fastmath={"contract"}, error_model="numpy")


@nb.njit(**JIT)
def hat_mass(t, P):
    """HAT mass [kg] at time ``t`` (sudden increase of Sect. 3.3.3)."""
    return P[P_M_HAT] + (P[P_MASS_DELTA] if t >= P[P_MASS_T] else 0.0)


@nb.njit(**JIT)
def support_force(x, P):
    """Generalised force of the step-1 body-weight support (our scaffold, not in the paper; see layout).

    Returns (F_x [N], F_y [N] at the hip joint, torque on the HAT [N m]); F_y only lifts.
    """
    fx = -P[P_SUP_DX] * (x[X_QD] - P[P_SUP_V])
    fy = P[P_SUP_KY] * (P[P_SUP_H] - x[X_Q + 1]) - P[P_SUP_DY] * x[X_QD + 1]
    fy = fy if fy > 0.0 else 0.0
    tq = -P[P_SUP_KTH] * (x[X_Q + 2] - P[P_THETA_REF]) - P[P_SUP_DTH] * x[X_QD + 2]
    return fx, fy, tq


@nb.njit(**JIT)
def assemble(x, P, t, D, tau, M, h, grf, T):
    """Mass matrix ``M`` (9x9) and right-hand side ``h`` (9) at state ``x``; foot GRFs into ``grf`` (4).

    ``tau`` (9) holds the generalised joint torques already accumulated (muscles, viscosity, limits).
    ``T`` (4, 16) is scratch for the lane-parallel sines and cosines of the 7 absolute link angles.

    The Jacobian of a point at vector ``r`` from the hip along a leg has the column ``perp(r) = (-r_y, r_x)``
    for the trunk angle and for every joint proximal to it, with ``r`` measured from that joint. Hence
    ``M[x, j] = -sum m r_y``, ``M[y, j] = sum m r_x``, ``M[j, k] = sum m r_j . r_k + I`` and the generalised
    force of ``g = F - m a_bias`` is ``h_j = sum r_j x g``. The two legs' joints do not couple in ``M``.
    """
    for i in range(NQ):
        h[i] = tau[i]
        for j in range(NQ):
            M[i, j] = 0.0
    for i in range(4):
        grf[i] = 0.0
    g = P[P_G]
    hipx = x[X_Q]
    hipy = x[X_Q + 1]
    th0 = x[X_Q + 2]
    vbx = x[X_QD]
    vby = x[X_QD + 1]
    w0 = x[X_QD + 2]
    ang = T[0]
    ang[0] = th0
    for leg in range(2):
        a = th0
        for j in range(3):
            a += x[X_Q + 3 + 3 * leg + j]
            ang[1 + 3 * leg + j] = a
    for i in range(7):
        ang[7 + i] = ang[i] + 0.5 * math.pi
    vsin(ang, T[1], 14)
    sn = T[1]  # sin of angles 0..6, cos of angles 0..6 at 7..13
    c0 = sn[7]
    s0 = sn[0]

    # --- HAT (base link): COM at R(th0)(cx, cy) from the hip; push force at its COM (Sect. 3.3.1)
    mh = hat_mass(t, P)
    hx = P[P_CHAT_X] * c0 - P[P_CHAT_Y] * s0
    hy = P[P_CHAT_X] * s0 + P[P_CHAT_Y] * c0
    mleg = P[P_M_TH] + P[P_M_SH] + P[P_M_FT]
    mt = mh + 2.0 * mleg
    M[0, 0] = mt
    M[1, 1] = mt
    M[0, 2] = -mh * hy
    M[1, 2] = mh * hx
    M[2, 2] = mh * (hx * hx + hy * hy) + P[P_I_HAT]
    fpush = P[P_PUSH_F] if (t >= P[P_PUSH_T0] and t < P[P_PUSH_T1]) else 0.0
    gx = fpush + mh * w0 * w0 * hx
    gy = -mh * g + mh * w0 * w0 * hy
    h[0] += gx
    h[1] += gy
    h[2] += hx * gy - hy * gx
    if P[P_SUP_DX] != 0.0 or P[P_SUP_KY] != 0.0 or P[P_SUP_DY] != 0.0 or P[P_SUP_KTH] != 0.0 or P[P_SUP_DTH] != 0.0:
        sx, sy, st = support_force(x, P)  # the step-1 scaffold's harness (layout), zero gains = off
        h[0] += sx
        h[1] += sy
        h[2] += st

    m1 = P[P_M_TH]
    m2 = P[P_M_SH]
    m3 = P[P_M_FT]
    i1 = P[P_I_TH]
    i2 = P[P_I_SH]
    i3 = P[P_I_FT]
    contact_on = P[P_CONTACT_ON] > 0.5
    for leg in range(2):
        j1 = 3 + 3 * leg
        j2 = j1 + 1
        j3 = j1 + 2
        w1 = w0 + x[X_QD + j1]
        w2 = w1 + x[X_QD + j2]
        w3 = w2 + x[X_QD + j3]
        b = 1 + 3 * leg
        s1 = sn[b]
        c1 = sn[b + 7]
        s2 = sn[b + 1]
        c2 = sn[b + 8]
        s3 = sn[b + 2]
        c3 = sn[b + 9]
        kx = P[P_L_TH] * s1  # hip -> knee
        ky = -P[P_L_TH] * c1
        nx = P[P_L_SH] * s2  # knee -> ankle
        ny = -P[P_L_SH] * c2
        # COM vectors: thigh from the hip (p1); shank from the knee (q2); foot from the ankle (f3)
        p1x = P[P_C_TH] * s1
        p1y = -P[P_C_TH] * c1
        q2x = P[P_C_SH] * s2
        q2y = -P[P_C_SH] * c2
        f3x = P[P_CFT_X] * c3 - P[P_CFT_Y] * s3
        f3y = P[P_CFT_X] * s3 + P[P_CFT_Y] * c3
        p2x = kx + q2x  # shank COM from the hip
        p2y = ky + q2y
        q3x = nx + f3x  # foot COM from the knee
        q3y = ny + f3y
        p3x = kx + q3x  # foot COM from the hip
        p3y = ky + q3y
        # translation-rotation coupling
        sx1 = m1 * p1x + m2 * p2x + m3 * p3x
        sy1 = m1 * p1y + m2 * p2y + m3 * p3y
        sx2 = m2 * q2x + m3 * q3x
        sy2 = m2 * q2y + m3 * q3y
        sx3 = m3 * f3x
        sy3 = m3 * f3y
        M[0, 2] -= sy1
        M[1, 2] += sx1
        M[0, j1] = -sy1
        M[1, j1] = sx1
        M[0, j2] = -sy2
        M[1, j2] = sx2
        M[0, j3] = -sy3
        M[1, j3] = sx3
        # rotation block
        A11 = (m1 * (p1x * p1x + p1y * p1y) + m2 * (p2x * p2x + p2y * p2y) + m3 * (p3x * p3x + p3y * p3y)
               + i1 + i2 + i3)
        A12 = m2 * (p2x * q2x + p2y * q2y) + m3 * (p3x * q3x + p3y * q3y) + i2 + i3
        A13 = m3 * (p3x * f3x + p3y * f3y) + i3
        A22 = m2 * (q2x * q2x + q2y * q2y) + m3 * (q3x * q3x + q3y * q3y) + i2 + i3
        A23 = m3 * (q3x * f3x + q3y * f3y) + i3
        A33 = m3 * (f3x * f3x + f3y * f3y) + i3
        M[2, 2] += A11
        M[2, j1] = A11
        M[j1, j1] = A11
        M[2, j2] = A12
        M[j1, j2] = A12
        M[2, j3] = A13
        M[j1, j3] = A13
        M[j2, j2] = A22
        M[j2, j3] = A23
        M[j3, j3] = A33
        # gravity and centripetal bias: g_i = F_i - m_i (Jdot qd)_i, Jdot qd = -sum w_k^2 v_k
        g1x = m1 * (w1 * w1 * p1x)
        g1y = m1 * (-g + w1 * w1 * p1y)
        g2x = m2 * (w1 * w1 * kx + w2 * w2 * q2x)
        g2y = m2 * (-g + w1 * w1 * ky + w2 * w2 * q2y)
        g3x = m3 * (w1 * w1 * kx + w2 * w2 * nx + w3 * w3 * f3x)
        g3y = m3 * (-g + w1 * w1 * ky + w2 * w2 * ny + w3 * w3 * f3y)
        h[0] += g1x + g2x + g3x
        h[1] += g1y + g2y + g3y
        T1 = (p1x * g1y - p1y * g1x) + (p2x * g2y - p2y * g2x) + (p3x * g3y - p3y * g3x)
        h[2] += T1
        h[j1] += T1
        h[j2] += (q2x * g2y - q2y * g2x) + (q3x * g3y - q3y * g3x)
        h[j3] += f3x * g3y - f3y * g3x

        # contact points (massless): generalised force J_p^T F_p
        if contact_on:
            for k in range(NPT):
                lx = P[P_PT_X + k]
                ly = P[P_PT_Y + k]
                pvx = lx * c3 - ly * s3
                pvy = lx * s3 + ly * c3
                px = hipx + kx + nx + pvx
                py = hipy + ky + ny + pvy
                velx = vbx - w1 * ky - w2 * ny - w3 * pvy
                vely = vby + w1 * kx + w2 * nx + w3 * pvx
                idx = NPT * leg + k
                fx, fy = point_force(px, py, velx, vely, D[D_ANCHED + idx], D[D_ANCH_X + idx], P)
                if fx != 0.0 or fy != 0.0:
                    grf[2 * leg] += fx
                    grf[2 * leg + 1] += fy
                    h[0] += fx
                    h[1] += fy
                    tq = (kx + nx + pvx) * fy - (ky + ny + pvy) * fx
                    h[2] += tq
                    h[j1] += tq
                    h[j2] += (nx + pvx) * fy - (ny + pvy) * fx
                    h[j3] += pvx * fy - pvy * fx
    for i in range(NQ):  # symmetric fill
        for j in range(i + 1, NQ):
            M[j, i] = M[i, j]




@nb.njit(**JIT)
def _chol3(c00, c01, c02, c11, c12, c22):
    """Cholesky factor of a 3x3 SPD matrix: (l00, l10, l20, l11, l21, l22); l00 <= 0 flags failure."""
    if not c00 > 0.0:
        return -1.0, 0.0, 0.0, 1.0, 0.0, 1.0
    l00 = math.sqrt(c00)
    l10 = c01 / l00
    l20 = c02 / l00
    d = c11 - l10 * l10
    if not d > 0.0:
        return -1.0, 0.0, 0.0, 1.0, 0.0, 1.0
    l11 = math.sqrt(d)
    l21 = (c12 - l20 * l10) / l11
    d = c22 - l20 * l20 - l21 * l21
    if not d > 0.0:
        return -1.0, 0.0, 0.0, 1.0, 0.0, 1.0
    return l00, l10, l20, l11, l21, math.sqrt(d)


@nb.njit(**JIT)
def _fwd3(l00, l10, l20, l11, l21, l22, b0, b1, b2):
    y0 = b0 / l00
    y1 = (b1 - l10 * y0) / l11
    return y0, y1, (b2 - l20 * y0 - l21 * y1) / l22


@nb.njit(**JIT)
def _bwd3(l00, l10, l20, l11, l21, l22, y0, y1, y2):
    z2 = y2 / l22
    z1 = (y1 - l21 * z2) / l11
    return (y0 - l10 * z1 - l20 * z2) / l00, z1, z2


@nb.njit(**JIT)
def solve_spd(M, h, out, Lf):
    """Solve ``M out = h`` for the symmetric positive definite 9x9 mass matrix.

    ``M`` has a block-arrow structure: the two legs' joint blocks do not couple. Each leg block ``C`` is
    Cholesky-factored (``C = L L^T``) and eliminated (Schur complement onto the base), the 3x3 base system is
    solved, and the legs are back-substituted; this is exactly the Cholesky factorisation of ``M`` in the
    order (right joints, left joints, base), with the zero blocks skipped. ``Lf`` (9x9) is scratch.
    Returns False if ``M`` is not positive definite.
    """
    s00 = M[0, 0]
    s01 = M[0, 1]
    s02 = M[0, 2]
    s11 = M[1, 1]
    s12 = M[1, 2]
    s22 = M[2, 2]
    r0 = h[0]
    r1 = h[1]
    r2 = h[2]
    for leg in range(2):
        j = 3 + 3 * leg
        l00, l10, l20, l11, l21, l22 = _chol3(M[j, j], M[j, j + 1], M[j, j + 2], M[j + 1, j + 1],
                                               M[j + 1, j + 2], M[j + 2, j + 2])
        if l00 <= 0.0:
            return False
        a0, a1, a2 = _fwd3(l00, l10, l20, l11, l21, l22, M[0, j], M[0, j + 1], M[0, j + 2])
        b0, b1, b2 = _fwd3(l00, l10, l20, l11, l21, l22, M[1, j], M[1, j + 1], M[1, j + 2])
        c0, c1, c2 = _fwd3(l00, l10, l20, l11, l21, l22, M[2, j], M[2, j + 1], M[2, j + 2])
        v0, v1, v2 = _fwd3(l00, l10, l20, l11, l21, l22, h[j], h[j + 1], h[j + 2])
        s00 -= a0 * a0 + a1 * a1 + a2 * a2
        s01 -= a0 * b0 + a1 * b1 + a2 * b2
        s02 -= a0 * c0 + a1 * c1 + a2 * c2
        s11 -= b0 * b0 + b1 * b1 + b2 * b2
        s12 -= b0 * c0 + b1 * c1 + b2 * c2
        s22 -= c0 * c0 + c1 * c1 + c2 * c2
        r0 -= a0 * v0 + a1 * v1 + a2 * v2
        r1 -= b0 * v0 + b1 * v1 + b2 * v2
        r2 -= c0 * v0 + c1 * v1 + c2 * v2
        k = 3 * leg  # keep the leg's factor and projections for the back substitution
        Lf[k, 0] = l00
        Lf[k, 1] = l10
        Lf[k, 2] = l20
        Lf[k, 3] = l11
        Lf[k, 4] = l21
        Lf[k, 5] = l22
        Lf[k + 1, 0] = a0
        Lf[k + 1, 1] = a1
        Lf[k + 1, 2] = a2
        Lf[k + 1, 3] = b0
        Lf[k + 1, 4] = b1
        Lf[k + 1, 5] = b2
        Lf[k + 2, 0] = c0
        Lf[k + 2, 1] = c1
        Lf[k + 2, 2] = c2
        Lf[k + 2, 3] = v0
        Lf[k + 2, 4] = v1
        Lf[k + 2, 5] = v2
    l00, l10, l20, l11, l21, l22 = _chol3(s00, s01, s02, s11, s12, s22)
    if l00 <= 0.0:
        return False
    y0, y1, y2 = _fwd3(l00, l10, l20, l11, l21, l22, r0, r1, r2)
    x0, x1, x2 = _bwd3(l00, l10, l20, l11, l21, l22, y0, y1, y2)
    out[0] = x0
    out[1] = x1
    out[2] = x2
    for leg in range(2):
        k = 3 * leg
        z0 = Lf[k + 2, 3] - (Lf[k + 1, 0] * x0 + Lf[k + 1, 3] * x1 + Lf[k + 2, 0] * x2)
        z1 = Lf[k + 2, 4] - (Lf[k + 1, 1] * x0 + Lf[k + 1, 4] * x1 + Lf[k + 2, 1] * x2)
        z2 = Lf[k + 2, 5] - (Lf[k + 1, 2] * x0 + Lf[k + 1, 5] * x1 + Lf[k + 2, 2] * x2)
        q0, q1, q2 = _bwd3(Lf[k, 0], Lf[k, 1], Lf[k, 2], Lf[k, 3], Lf[k, 4], Lf[k, 5], z0, z1, z2)
        out[3 + 3 * leg] = q0
        out[4 + 3 * leg] = q1
        out[5 + 3 * leg] = q2
    return True


@nb.njit(**JIT)
def link_frames(q, P, out):
    """Positions of the model's landmarks for drawing and measures.

    ``out`` (2, 13, 2) [m]: out[leg, k] for k = 0 hip, 1 knee, 2 ankle, 3 heel, 4 heel_inner, 5 toe_inner,
    6 toe, 7 thigh COM, 8 shank COM, 9 foot COM, 10 HAT COM, 11 HAT top (2 * COM height), 12 unused.
    """
    th0 = q[2]
    c0 = math.cos(th0)
    s0 = math.sin(th0)
    hx = P[P_CHAT_X] * c0 - P[P_CHAT_Y] * s0
    hy = P[P_CHAT_X] * s0 + P[P_CHAT_Y] * c0
    for leg in range(2):
        j1 = 3 + 3 * leg
        a1 = th0 + q[j1]
        a2 = a1 + q[j1 + 1]
        a3 = a2 + q[j1 + 2]
        s1, c1 = math.sin(a1), math.cos(a1)
        s2, c2 = math.sin(a2), math.cos(a2)
        s3, c3 = math.sin(a3), math.cos(a3)
        out[leg, 0, 0] = q[0]
        out[leg, 0, 1] = q[1]
        out[leg, 1, 0] = q[0] + P[P_L_TH] * s1
        out[leg, 1, 1] = q[1] - P[P_L_TH] * c1
        out[leg, 2, 0] = out[leg, 1, 0] + P[P_L_SH] * s2
        out[leg, 2, 1] = out[leg, 1, 1] - P[P_L_SH] * c2
        for k in range(NPT):
            lx = P[P_PT_X + k]
            ly = P[P_PT_Y + k]
            out[leg, 3 + k, 0] = out[leg, 2, 0] + lx * c3 - ly * s3
            out[leg, 3 + k, 1] = out[leg, 2, 1] + lx * s3 + ly * c3
        out[leg, 7, 0] = q[0] + P[P_C_TH] * s1
        out[leg, 7, 1] = q[1] - P[P_C_TH] * c1
        out[leg, 8, 0] = out[leg, 1, 0] + P[P_C_SH] * s2
        out[leg, 8, 1] = out[leg, 1, 1] - P[P_C_SH] * c2
        out[leg, 9, 0] = out[leg, 2, 0] + P[P_CFT_X] * c3 - P[P_CFT_Y] * s3
        out[leg, 9, 1] = out[leg, 2, 1] + P[P_CFT_X] * s3 + P[P_CFT_Y] * c3
        out[leg, 10, 0] = q[0] + hx
        out[leg, 10, 1] = q[1] + hy
        out[leg, 11, 0] = q[0] + 2.0 * hx
        out[leg, 11, 1] = q[1] + 2.0 * hy
        out[leg, 12, 0] = 0.0
        out[leg, 12, 1] = 0.0


@nb.njit(**JIT)
def com_state(x, P, t, out):
    """Whole-body COM ``[x, y, vx, vy]`` (m, m/s) into ``out`` (4); see :func:`kinematics`."""
    kinematics(x, P, t, np.empty((2 * NPT, 4)), out)


def mass_matrix(x: np.ndarray, P: np.ndarray, t: float = 0.0) -> np.ndarray:
    """The 9x9 mass matrix at state ``x`` (Python helper for tests and analysis)."""
    M = np.zeros((NQ, NQ))
    h = np.zeros(NQ)
    P2 = P.copy()
    P2[P_CONTACT_ON] = 0.0
    assemble(x, P2, t, np.zeros(ND), np.zeros(NQ), M, h, np.zeros(4), np.zeros((4, 16)))
    return M


@nb.njit(**JIT)
def foot_points(x, P, out):
    """Sole-point positions and velocities ``out[NPT * leg + k] = [x, y, vx, vy]`` (8, 4) in m, m/s; see
    :func:`kinematics`."""
    kinematics(x, P, 0.0, out, np.empty(4))


@nb.njit(**JIT)
def energy(x, P, t):
    """(kinetic, potential) energy [J] of the skeleton; potential relative to y = 0."""
    M = np.zeros((NQ, NQ))
    h = np.zeros(NQ)
    P2 = P.copy()
    P2[P_CONTACT_ON] = 0.0
    D = np.zeros(ND)
    assemble(x, P2, t, D, np.zeros(NQ), M, h, np.zeros(4), np.zeros((4, 16)))
    qd = x[X_QD:X_QD + NQ]
    ke = 0.0
    for i in range(NQ):
        for j in range(NQ):
            ke += 0.5 * qd[i] * M[i, j] * qd[j]
    com = np.zeros(4)
    com_state(x, P, t, com)
    mt = hat_mass(t, P) + 2.0 * (P[P_M_TH] + P[P_M_SH] + P[P_M_FT])
    return ke, mt * P[P_G] * com[1]


@nb.njit(**JIT)
def kinematics(x, P, t, pts, com):
    """:func:`foot_points` and :func:`com_state` in one pass (one set of link-angle sines and cosines).

    ``pts`` (8, 4) sole points [x, y, vx, vy]; ``com`` (4) whole-body COM [x, y, vx, vy]."""
    q = x[X_Q:X_Q + NQ]
    qd = x[X_QD:X_QD + NQ]
    th0 = q[2]
    w0 = qd[2]
    c0 = math.cos(th0)
    s0 = math.sin(th0)
    mh = hat_mass(t, P)
    hx = P[P_CHAT_X] * c0 - P[P_CHAT_Y] * s0
    hy = P[P_CHAT_X] * s0 + P[P_CHAT_Y] * c0
    mt = mh
    sx = mh * (q[0] + hx)
    sy = mh * (q[1] + hy)
    svx = mh * (qd[0] - w0 * hy)
    svy = mh * (qd[1] + w0 * hx)
    for leg in range(2):
        j1 = 3 + 3 * leg
        a1 = th0 + q[j1]
        a2 = a1 + q[j1 + 1]
        a3 = a2 + q[j1 + 2]
        w1 = w0 + qd[j1]
        w2 = w1 + qd[j1 + 1]
        w3 = w2 + qd[j1 + 2]
        s1, c1 = math.sin(a1), math.cos(a1)
        s2, c2 = math.sin(a2), math.cos(a2)
        s3, c3 = math.sin(a3), math.cos(a3)
        kx, ky = P[P_L_TH] * s1, -P[P_L_TH] * c1
        ax_, ay_ = P[P_L_SH] * s2, -P[P_L_SH] * c2
        vx, vy = P[P_C_TH] * s1, -P[P_C_TH] * c1
        m = P[P_M_TH]
        mt += m
        sx += m * (q[0] + vx)
        sy += m * (q[1] + vy)
        svx += m * (qd[0] - w1 * vy)
        svy += m * (qd[1] + w1 * vx)
        vx, vy = P[P_C_SH] * s2, -P[P_C_SH] * c2
        m = P[P_M_SH]
        mt += m
        sx += m * (q[0] + kx + vx)
        sy += m * (q[1] + ky + vy)
        svx += m * (qd[0] - w1 * ky - w2 * vy)
        svy += m * (qd[1] + w1 * kx + w2 * vx)
        fxv = P[P_CFT_X] * c3 - P[P_CFT_Y] * s3
        fyv = P[P_CFT_X] * s3 + P[P_CFT_Y] * c3
        m = P[P_M_FT]
        mt += m
        sx += m * (q[0] + kx + ax_ + fxv)
        sy += m * (q[1] + ky + ay_ + fyv)
        svx += m * (qd[0] - w1 * ky - w2 * ay_ - w3 * fyv)
        svy += m * (qd[1] + w1 * kx + w2 * ax_ + w3 * fxv)
        for k in range(NPT):
            lx = P[P_PT_X + k]
            ly = P[P_PT_Y + k]
            pvx = lx * c3 - ly * s3
            pvy = lx * s3 + ly * c3
            i = NPT * leg + k
            pts[i, 0] = q[0] + kx + ax_ + pvx
            pts[i, 1] = q[1] + ky + ay_ + pvy
            pts[i, 2] = qd[0] - w1 * ky - w2 * ay_ - w3 * pvy
            pts[i, 3] = qd[1] + w1 * kx + w2 * ax_ + w3 * pvx
    com[0] = sx / mt
    com[1] = sy / mt
    com[2] = svx / mt
    com[3] = svy / mt
