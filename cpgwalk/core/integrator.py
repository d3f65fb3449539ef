"""Fixed-step RK4 integration and the end-of-step neural/contact update. Compiled with numba.

One integration step of length ``dt`` (0.1 ms in the paper, Sect. 2.1):

1. RK4 on the continuous state ``X`` (skeleton, oscillator phases eq. 4, activation filter eq. 2) with the
   motor command ``u`` held constant over the step (the paper's commands are rectangular pulses anyway).
2. End-of-step update (:func:`post_step`), in this order:
   contact anchors; foot GRF and gait events (contact = vertical GRF > 0, debounced by ``min_swing_s`` and
   ``min_stance_s`` of ``nervous.phase_reset``); the tactile delay line (of the events) and phase
   resetting (eq. 7), exactly ``tau_tactile / dt`` steps after the event; the posture command (eq. 8-9) pushed
   into its delay line and the value from exactly ``tau_posture / dt`` steps ago applied (eq. 10);
   ``Mov`` (eq. 5-6); ``u = clip(Mov + Pos + residual, 0, 1)`` (eq. 3; the clip keeps ``0 <= a <= 1``, since the
   critically damped filter of eq. 2 has a non-negative impulse response); the fall check.

A non-finite state (or joint rates beyond ``QD_LIMIT``), or a mass matrix that is not positive definite, ends
the run with status ``diverged``; the state is rolled back to the last finite one, so no NaN leaves the core.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .borrow import borrow
from .contact import ground_height, point_force, update_anchor
from .dynamics import assemble, kinematics, solve_spd
from .layout import (
    D_ANCH_X,
    D_ANCHED,
    D_COM,
    D_CONTACT,
    D_GRF,
    D_LAST_CONTACT_T,
    D_MOV,
    D_NEV,
    D_POS,
    D_POS_HEAD,
    D_STATUS,
    D_STEP,
    D_T,
    D_TAC_HEAD,
    D_TAC_PREV,
    D_TAC_SINCE,
    D_TAC_STATE,
    D_U,
    EV_CONTACT,
    EV_OFF,
    EV_RESET_CONTACT,
    EV_RESET_OFF,
    NLEG,
    NMUS,
    NPT,
    NQ,
    NX,
    P_CONTACT_ON,
    P_DT,
    P_FALL_HIP_H,
    P_FALL_PITCH,
    P_MUSCLE_ON,
    P_N_POS,
    P_N_TAC,
    P_PHI_CONTACT,
    P_PHI_OFF,
    P_RESET_CONTACT,
    P_RESET_OFF,
    P_RHO,
    P_TAC_MIN_STANCE,
    P_TAC_MIN_SWING,
    R_ACT,
    R_COM,
    R_FORCE,
    R_GRF,
    R_MOV,
    R_PHI,
    R_POS,
    R_Q,
    R_QD,
    R_T,
    R_TRACK,
    STATUS_DIVERGED,
    STATUS_FELL,
    STATUS_OK,
    X_ACT,
    X_DACT,
    X_PHI,
    X_Q,
    X_QD,
)
from .muscles import joint_torques, muscle_forces_ws
from .neural import TWO_PI, movement, phase_rates, posture

JIT = dict(cache=True, nogil=True, fastmath={"contract"}, error_model="numpy")
QD_LIMIT = 1.0e4  # |qd| beyond this (m/s or rad/s) is treated as a numerical blow-up


@nb.njit(**JIT)
def deriv(x, u, P, t, D, dx, M, h, tau, force, Lf, grf, qdd, W):
    """dX/dt at state ``x`` with motor command ``u`` (18). Returns False if M is not positive definite."""
    for i in range(NQ):
        tau[i] = 0.0
    if P[P_MUSCLE_ON] > 0.5:
        muscle_forces_ws(x, P, force, tau, W, D)
    joint_torques(x, P, tau)
    assemble(x, P, t, D, tau, M, h, grf, W)
    ok = solve_spd(M, h, qdd, Lf)
    for i in range(NQ):
        dx[X_Q + i] = x[X_QD + i]
        dx[X_QD + i] = qdd[i]
    dr, dl = phase_rates(x[X_PHI], x[X_PHI + 1], P)  # eq. 4 (resets are applied between steps, eq. 7)
    dx[X_PHI] = dr
    dx[X_PHI + 1] = dl
    rho = P[P_RHO]
    for m in range(NMUS):  # eq. 2: a = rho^2 / (s + rho)^2 u, as two first-order states
        a = x[X_ACT + m]
        da = x[X_DACT + m]
        dx[X_ACT + m] = da
        dx[X_DACT + m] = rho * rho * (u[m] - a) - 2.0 * rho * da
    return ok


@nb.njit(**JIT)
def rk4_step(x, u, P, t, dt, D, k1, k2, k3, k4, xt, M, h, tau, force, Lf, grf, qdd, W):
    """Classical 4th-order Runge-Kutta step of length ``dt`` in place on ``x``."""
    ok = deriv(x, u, P, t, D, k1, M, h, tau, force, Lf, grf, qdd, W)
    for i in range(NX):
        xt[i] = x[i] + 0.5 * dt * k1[i]
    ok &= deriv(xt, u, P, t + 0.5 * dt, D, k2, M, h, tau, force, Lf, grf, qdd, W)
    for i in range(NX):
        xt[i] = x[i] + 0.5 * dt * k2[i]
    ok &= deriv(xt, u, P, t + 0.5 * dt, D, k3, M, h, tau, force, Lf, grf, qdd, W)
    for i in range(NX):
        xt[i] = x[i] + dt * k3[i]
    ok &= deriv(xt, u, P, t + dt, D, k4, M, h, tau, force, Lf, grf, qdd, W)
    for i in range(NX):
        x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    return ok


@nb.njit(**JIT)
def _log(ev, D, t, leg, kind, phase):
    n = int(D[D_NEV])
    if n < ev.shape[0]:
        ev[n, 0] = t
        ev[n, 1] = leg
        ev[n, 2] = kind
        ev[n, 3] = phase
    D[D_NEV] = n + 1


@nb.njit(**JIT)
def _contact_forces(x, P, D, pts, update):
    """Foot GRFs from the sole points ``pts`` (see :func:`kinematics`) into D[D_GRF]; optionally update the
    anchors afterwards."""
    for i in range(4):
        D[D_GRF + i] = 0.0
    if P[P_CONTACT_ON] < 0.5:
        return
    for leg in range(NLEG):
        for k in range(NPT):
            i = NPT * leg + k
            fx, fy = point_force(pts[i, 0], pts[i, 1], pts[i, 2], pts[i, 3], D[D_ANCHED + i], D[D_ANCH_X + i], P)
            D[D_GRF + 2 * leg] += fx
            D[D_GRF + 2 * leg + 1] += fy
            if update:
                an, ax = update_anchor(pts[i, 0], pts[i, 1], pts[i, 2], D[D_ANCHED + i], D[D_ANCH_X + i], fy, P)
                D[D_ANCHED + i] = an
                D[D_ANCH_X + i] = ax


CMD_KEEP = 0  # compute the command, leave the delay line alone (priming)
CMD_ADVANCE = 1  # push the current posture sample, apply the one from n_pos steps ago (every step)
CMD_REFRESH = 2  # replace the sample pushed last (after a parameter or residual change)


@nb.njit(**JIT)
def _command(x, D, pos_buf, P, residual, pos_now, mov, how):
    """Posture (eq. 8-10), movement (eq. 5-6) and u (eq. 3) from the current state into D (``D[D_COM]`` must
    hold the current COM); ``how`` is one of the ``CMD_*`` delay-line actions."""
    com = D[D_COM:D_COM + 4]
    posture(x[X_Q + 2], x[X_QD + 2], com[2], D[D_GRF + 1], D[D_GRF + 3], P, pos_now)
    n_pos = int(P[P_N_POS])
    if n_pos > 0:
        head = int(D[D_POS_HEAD])
        if how == CMD_ADVANCE:
            for m in range(NMUS):
                D[D_POS + m] = pos_buf[head, m]  # exactly n_pos steps old (eq. 10)
                pos_buf[head, m] = pos_now[m]
            D[D_POS_HEAD] = (head + 1) % n_pos
        elif how == CMD_REFRESH:
            slot = (head - 1) % n_pos
            for m in range(NMUS):
                pos_buf[slot, m] = pos_now[m]
    else:
        for m in range(NMUS):
            D[D_POS + m] = pos_now[m]
    movement(x[X_PHI], P, 0, mov)
    movement(x[X_PHI + 1], P, 1, mov)
    for m in range(NMUS):
        D[D_MOV + m] = mov[m]
        u = mov[m] + D[D_POS + m] + residual[m]
        D[D_U + m] = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)


@nb.njit(**JIT)
def refresh_command(x, D, pos_buf, P, residual):
    """Recompute the command at the current state after a change of residual or parameters.

    The posture sample of the current instant (the delay-line slot written last) is recomputed with the current
    gains, and ``Mov`` and ``u`` with the current weights and ``residual``. With nothing changed this is a
    no-op, so calling it before every :func:`run` keeps chunked and one-piece runs bit-identical. Thus a
    residual or weight change acts from the very next step, and a posture change reaches ``Pos`` exactly
    ``delay / dt`` steps later.
    """
    kinematics(x, P, D[D_T], np.empty((NLEG * NPT, 4)), D[D_COM:D_COM + 4])  # the same code path as post_step
    _command(x, D, pos_buf, P, residual, np.empty(NMUS), np.empty(NMUS), CMD_REFRESH)


@nb.njit(**JIT)
def prime(x, D, pos_buf, tac_buf, P, residual):
    """Initialise contact anchors, delay lines (constant history) and the first command at a new state."""
    pts = np.zeros((NLEG * NPT, 4))
    kinematics(x, P, D[D_T], pts, D[D_COM:D_COM + 4])
    _contact_forces(x, P, D, pts, True)  # anchors every penetrating point where it is
    _contact_forces(x, P, D, pts, False)
    for leg in range(NLEG):
        c = 1.0 if D[D_GRF + 2 * leg + 1] > 0.0 else 0.0
        D[D_CONTACT + leg] = c
        D[D_TAC_STATE + leg] = c
        D[D_TAC_SINCE + leg] = D[D_T]  # the foot entered its state now: its first change needs min_swing/stance too
        D[D_TAC_PREV + leg] = c
        for k in range(tac_buf.shape[0]):
            tac_buf[k, leg] = c
    D[D_TAC_HEAD] = 0.0
    D[D_POS_HEAD] = 0.0
    pos_now = np.zeros(NMUS)
    mov = np.zeros(NMUS)
    _command(x, D, pos_buf, P, residual, pos_now, mov, CMD_KEEP)
    for k in range(pos_buf.shape[0]):
        for m in range(NMUS):
            pos_buf[k, m] = pos_now[m]
    for m in range(NMUS):
        D[D_POS + m] = pos_now[m]
        u = D[D_MOV + m] + pos_now[m] + residual[m]
        D[D_U + m] = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)


@nb.njit(**JIT)
def post_step(x, D, pos_buf, tac_buf, P, residual, ev, pts, pos_now, mov):
    """End-of-step update (see the module docstring). Returns the status."""
    t = D[D_T]
    kinematics(x, P, t, pts, D[D_COM:D_COM + 4])
    _contact_forces(x, P, D, pts, True)
    # gait events (undelayed): a change of the foot's contact (vertical GRF > 0) is a foot-contact / foot-off
    # event when the foot has been off / on the ground for at least min_swing / min_stance since its last event;
    # shorter touches (toe brushing the ground in early swing) and lifts (heel bounce) are not events.
    for leg in range(NLEG):
        c = 1.0 if D[D_GRF + 2 * leg + 1] > 0.0 else 0.0
        if c != D[D_CONTACT + leg]:
            D[D_CONTACT + leg] = c
            if c != D[D_TAC_STATE + leg]:
                need = P[P_TAC_MIN_SWING] if c > 0.5 else P[P_TAC_MIN_STANCE]
                if t - D[D_TAC_SINCE + leg] >= need - 1e-9:
                    _log(ev, D, t, leg, EV_CONTACT if c > 0.5 else EV_OFF, x[X_PHI + leg])
                    D[D_TAC_STATE + leg] = c
                    D[D_TAC_SINCE + leg] = t
                    if c > 0.5:
                        D[D_LAST_CONTACT_T + leg] = t
    # tactile delay line and phase resetting, eq. 7
    n_tac = int(P[P_N_TAC])
    head = int(D[D_TAC_HEAD])
    for leg in range(NLEG):
        c = D[D_TAC_STATE + leg]
        if n_tac > 0:
            delayed = tac_buf[head, leg]
            tac_buf[head, leg] = c
        else:
            delayed = c
        if delayed != D[D_TAC_PREV + leg]:
            D[D_TAC_PREV + leg] = delayed
            if delayed > 0.5 and P[P_RESET_CONTACT] > 0.5:
                _log(ev, D, t, leg, EV_RESET_CONTACT, x[X_PHI + leg])
                x[X_PHI + leg] = P[P_PHI_CONTACT]
            elif delayed < 0.5 and P[P_RESET_OFF] > 0.5:
                _log(ev, D, t, leg, EV_RESET_OFF, x[X_PHI + leg])
                x[X_PHI + leg] = P[P_PHI_OFF]
    if n_tac > 0:
        D[D_TAC_HEAD] = (head + 1) % n_tac
    for leg in range(NLEG):  # keep phases in [0, 2 pi)
        p = x[X_PHI + leg]
        if p >= TWO_PI or p < 0.0:
            x[X_PHI + leg] = p % TWO_PI
    _command(x, D, pos_buf, P, residual, pos_now, mov, CMD_ADVANCE)
    # fall criterion
    hip_h = x[X_Q + 1] - ground_height(x[X_Q], P)
    if hip_h < P[P_FALL_HIP_H] or abs(x[X_Q + 2]) > P[P_FALL_PITCH]:
        return STATUS_FELL
    return STATUS_OK


@nb.njit(**JIT)
def record(x, D, P, rec, row, force, tau, W):
    """Store one row of the trajectory (channels of :mod:`cpgwalk.core.layout`, ``R_*``)."""
    rec[row, R_T] = D[D_T]
    for i in range(NQ):
        rec[row, R_Q + i] = x[X_Q + i]
        rec[row, R_QD + i] = x[X_QD + i]
    rec[row, R_PHI] = x[X_PHI]
    rec[row, R_PHI + 1] = x[X_PHI + 1]
    muscle_forces_ws(x, P, force, tau, W, D)
    for m in range(NMUS):
        tr = W[0, m]  # tracking activation (Sect. 2.4 scaffold; 0 when off)
        a = x[X_ACT + m]
        if tr != 0.0:
            a = min(1.0, max(0.0, a + tr))
        rec[row, R_ACT + m] = a  # the activation that drives eq. 1
        rec[row, R_TRACK + m] = tr
        rec[row, R_FORCE + m] = force[m] if P[P_MUSCLE_ON] > 0.5 else 0.0
        rec[row, R_MOV + m] = D[D_MOV + m]
        rec[row, R_POS + m] = D[D_POS + m]
    for i in range(4):
        rec[row, R_GRF + i] = D[D_GRF + i]
        rec[row, R_COM + i] = D[D_COM + i]


@nb.njit(**JIT)
def _finite(x):
    for i in range(x.shape[0]):
        v = x[i]
        if not (v == v) or v > 1e12 or v < -1e12:
            return False
    for i in range(NQ):
        if abs(x[X_QD + i]) > QD_LIMIT:
            return False
    return True


@nb.njit(**JIT)
def run(x, D, pos_buf, tac_buf, P, n_steps, residual, rec_every, rec, rec_start, ev):
    """Advance ``n_steps`` integration steps in place, with no Python in the loop.

    Parameters
    ----------
    x : (NX,) continuous state, updated in place
    D : (ND,) discrete state, updated in place
    pos_buf : (n_pos, 18), tac_buf : (n_tac, 2) delay lines
    P : (NP,) parameters
    residual : (18,) residual muscle input added to u (held over the call)
    rec_every : record a row every this many steps (<= 0: no recording)
    rec : (n_rows, NREC) trajectory buffer; rows are written from ``rec_start``
    ev : (n_ev, 4) event log buffer (D[D_NEV] counts the events)

    Returns
    -------
    (steps_done, rows_written, status)
    """
    k1 = np.empty(NX)
    k2 = np.empty(NX)
    k3 = np.empty(NX)
    k4 = np.empty(NX)
    xt = np.empty(NX)
    M = np.empty((NQ, NQ))
    h = np.empty(NQ)
    tau = np.empty(NQ)
    force = np.empty(NMUS)
    Lf = np.zeros((NQ, NQ))
    W = np.zeros((4, 54))
    grf = np.empty(4)
    qdd = np.empty(NQ)
    pts = np.empty((NLEG * NPT, 4))
    pos_now = np.empty(NMUS)
    mov = np.empty(NMUS)
    u = np.empty(NMUS)
    xprev = np.empty(NX)
    # Every array reaches the loop borrowed (no reference counting, see .borrow). A borrowed view does not keep
    # its memory alive, and numba frees a local array right after its last use: so the scratch arrays are used
    # once more after the loop (_hold), or they would be freed before it runs and the loop would work on freed
    # memory (another thread's malloc could take it: wrong results or heap corruption in a dask worker, seen in
    # CI). The arguments are owned by the caller for the whole call.
    out = _loop(borrow(x), borrow(D), borrow(pos_buf), borrow(tac_buf), borrow(P), n_steps, borrow(residual),
                rec_every, borrow(rec), rec_start, borrow(ev), borrow(k1), borrow(k2), borrow(k3), borrow(k4),
                borrow(xt), borrow(M), borrow(h), borrow(tau), borrow(force), borrow(Lf), borrow(W), borrow(grf),
                borrow(qdd), borrow(pts), borrow(pos_now), borrow(mov), borrow(u), borrow(xprev))
    _hold(k1, k2, k3, k4, xt, M, h, tau, force, Lf, W, grf, qdd, pts, pos_now, mov, u, xprev)
    return out


@nb.njit(**JIT)
def _hold(k1, k2, k3, k4, xt, M, h, tau, force, Lf, W, grf, qdd, pts, pos_now, mov, u, xprev):
    """Does nothing: a use of :func:`run`'s scratch arrays after its loop, which keeps them alive until then."""
    return None


@nb.njit(**JIT)
def _loop(x, D, pos_buf, tac_buf, P, n_steps, residual, rec_every, rec, rec_start, ev, k1, k2, k3, k4, xt, M, h,
          tau, force, Lf, W, grf, qdd, pts, pos_now, mov, u, xprev):
    """The integration loop of :func:`run` on borrowed arrays and preallocated scratch."""
    dt = P[P_DT]
    row = rec_start
    status = int(D[D_STATUS])
    done = 0
    if status != STATUS_OK:
        return 0, 0, status
    for _ in range(n_steps):
        for m in range(NMUS):
            u[m] = D[D_U + m]
        for i in range(NX):
            xprev[i] = x[i]
        t = D[D_T]
        ok = rk4_step(x, u, P, t, dt, D, k1, k2, k3, k4, xt, M, h, tau, force, Lf, grf, qdd, W)
        step = D[D_STEP] + 1.0
        D[D_STEP] = step
        D[D_T] = step * dt
        done += 1
        if not ok or not _finite(x):
            for i in range(NX):  # keep the last finite state: no NaN ever leaves the core
                x[i] = xprev[i]
            D[D_STEP] = step - 1.0
            D[D_T] = (step - 1.0) * dt
            done -= 1
            status = STATUS_DIVERGED
            break
        status = post_step(x, D, pos_buf, tac_buf, P, residual, ev, pts, pos_now, mov)
        if rec_every > 0 and int(step) % rec_every == 0 and row < rec.shape[0]:
            record(x, D, P, rec, row, force, tau, W)
            row += 1
        if status != STATUS_OK:
            break
    D[D_STATUS] = status
    return done, row - rec_start, status
