"""Named slices of the flat arrays shared by the compiled core and Python.

Everything the numba kernels see is a flat ``float64`` array; this module is the single place where the index
of each quantity is defined. Module-level integers are compile-time constants for numba.

Generalised coordinates ``q`` (9, paper Sect. 2.1):

===== ======================= ====== =========================================================
index name                    unit   meaning
===== ======================= ====== =========================================================
0     x                       m      hip joint (pelvis) horizontal position, +x = walking direction
1     y                       m      hip joint height
2     theta_trunk             rad    HAT pitch from vertical, anticlockwise + (= leaning backward)
3-5   hip, knee, ankle (R)    rad    right-leg joint angles, anticlockwise relative to the proximal link +
6-8   hip, knee, ankle (L)    rad    left-leg joint angles
===== ======================= ====== =========================================================

So hip flexion, knee *extension* and ankle dorsiflexion are positive, and the knee is negative when flexed
(range -2.8 ... -0.1 rad), as in the paper.
"""

from __future__ import annotations

NQ = 9
NLEG = 2
NMUS_LEG = 9
NMUS = NMUS_LEG * NLEG
NPT = 4  # contact points per foot
LEG_NAMES = ("right", "left")
Q_NAMES = ("x", "y", "theta_trunk", "hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l")

# ------------------------------------------------------------------------ continuous state vector X
X_Q = 0
X_QD = X_Q + NQ
X_PHI = X_QD + NQ  # oscillator phases [right, left] (eq. 4)
X_ACT = X_PHI + NLEG  # activations a_m, right leg muscles 0..8 then left leg 9..17 (eq. 2)
X_DACT = X_ACT + NMUS  # da_m/dt
NX = X_DACT + NMUS

# ------------------------------------------------------------------------ discrete state vector D
D_T = 0  # time [s]
D_STEP = 1  # steps taken
D_STATUS = 2  # 0 ok, 1 fell, 2 diverged
D_ANCH_X = 3  # horizontal anchor per contact point (8) [m]
D_ANCHED = D_ANCH_X + NLEG * NPT  # 1.0 if anchored (8)
D_CONTACT = D_ANCHED + NLEG * NPT  # foot in contact now (GRF_y > 0) per leg
D_TAC_PREV = D_CONTACT + NLEG  # delayed contact seen by the spinal cord at the previous step
D_POS_HEAD = D_TAC_PREV + NLEG
D_TAC_HEAD = D_POS_HEAD + 1
D_NEV = D_TAC_HEAD + 1  # number of logged events
D_MOV = D_NEV + 1  # Mov_m (18) currently applied (eq. 6)
D_POS = D_MOV + NMUS  # Pos_m (18) currently applied, i.e. already delayed (eq. 10)
D_U = D_POS + NMUS  # u_m (18) = clip(Mov + Pos + residual, 0, 1) (eq. 3)
D_GRF = D_U + NMUS  # [Fx_R, Fy_R, Fx_L, Fy_L] [N]
D_COM = D_GRF + 4  # [x, y, vx, vy] of the whole-body COM
D_LAST_CONTACT_T = D_COM + 4  # time of the last foot contact per leg (for info)
D_TAC_STATE = D_LAST_CONTACT_T + NLEG  # tactile (debounced) contact state per leg: the foot-contact events' source
D_TAC_SINCE = D_TAC_STATE + NLEG  # time of the last tactile transition per leg [s]
ND = D_TAC_SINCE + NLEG

STATUS_OK = 0
STATUS_FELL = 1
STATUS_DIVERGED = 2
STATUS_NAMES = ("walking", "fell", "diverged")

# event log columns: time, leg, kind, phase of that leg (before reset for resets)
EV_CONTACT = 0
EV_OFF = 1
EV_RESET_CONTACT = 2
EV_RESET_OFF = 3
EV_NAMES = ("contact", "off", "reset_contact", "reset_off")
EV_COLS = 4

# ------------------------------------------------------------------------ recorded channels
R_T = 0
R_Q = 1
R_QD = R_Q + NQ
R_PHI = R_QD + NQ
R_ACT = R_PHI + NLEG
R_FORCE = R_ACT + NMUS
R_MOV = R_FORCE + NMUS
R_POS = R_MOV + NMUS
R_GRF = R_POS + NMUS  # Fx_R, Fy_R, Fx_L, Fy_L
R_COM = R_GRF + 4  # x, y, vx, vy
R_TRACK = R_COM + 4  # tracking activation (18) of the Sect. 2.4 step-1 scaffold (0 when its gains are 0)
NREC = R_TRACK + NMUS

# ------------------------------------------------------------------------ parameter vector P
_p = 0


def _alloc(n: int = 1) -> int:
    global _p
    i = _p
    _p += n
    return i


P_G = _alloc()
P_DT = _alloc()
# segments
P_M_HAT = _alloc()
P_I_HAT = _alloc()
P_CHAT_X = _alloc()
P_CHAT_Y = _alloc()
P_M_TH = _alloc()
P_I_TH = _alloc()
P_L_TH = _alloc()
P_C_TH = _alloc()
P_M_SH = _alloc()
P_I_SH = _alloc()
P_L_SH = _alloc()
P_C_SH = _alloc()
P_M_FT = _alloc()
P_I_FT = _alloc()
P_CFT_X = _alloc()
P_CFT_Y = _alloc()
P_PT_X = _alloc(NPT)  # heel, heel_inner, toe_inner, toe
P_PT_Y = _alloc(NPT)
# contact
P_KV = _alloc()
P_CV = _alloc()
P_KH = _alloc()
P_CH = _alloc()
P_MU = _alloc()
# ground
P_SLOPE_X0 = _alloc()
P_SLOPE_TAN = _alloc()
# joints: viscosity hip/knee/ankle, limits
P_BJ = _alloc(3)
P_KNEE_LO = _alloc()
P_KNEE_HI = _alloc()
P_KNEE_LK = _alloc()
P_KNEE_LC = _alloc()
P_ANK_LO = _alloc()
P_ANK_HI = _alloc()
P_ANK_LK = _alloc()
P_ANK_LC = _alloc()
P_NEUTRAL = _alloc(3)
# muscles (per muscle of one leg, both legs share them)
P_FMAX = _alloc(NMUS_LEG)
P_L0 = _alloc(NMUS_LEG)  # length at neutral posture = Lbar (fibre or MTU, per length_model)
P_VMAX = _alloc(NMUS_LEG)  # m/s
P_CPD = _alloc(NMUS_LEG)
P_KPE = _alloc(NMUS_LEG)
P_PE_EXP = _alloc(NMUS_LEG)  # coefficient b in exp(b (L - Lbar)); 15 [1/m] or 15 / Lbar
P_R = _alloc(NMUS_LEG * 3)  # moment arms [m, joint] row-major
P_RHO = _alloc()
# nervous system
P_OMEGA = _alloc()
P_KPHI = _alloc()
P_PSTART = _alloc(5)
P_PWIDTH = _alloc(5)
P_W = _alloc(NMUS_LEG * 5)  # w_mi, row-major [muscle, pulse]
P_PHI_OFF = _alloc()
P_PHI_CONTACT = _alloc()
P_RESET_OFF = _alloc()  # 1.0 enables
P_RESET_CONTACT = _alloc()
P_N_TAC = _alloc()  # tactile delay in steps
P_TAC_MIN_SWING = _alloc()  # a contact is an event only after >= this long off the ground [s]
P_TAC_MIN_STANCE = _alloc()  # a foot-off is an event only after >= this long on the ground [s]
P_THETA_REF = _alloc()
P_V_REF = _alloc()
P_K_TR_IL = _alloc()
P_K_TR_GM = _alloc()
P_D_TR_IL = _alloc()
P_D_TR_GM = _alloc()
P_K_COM_TA = _alloc()
P_K_COM_SO = _alloc()
P_N_POS = _alloc()  # posture delay in steps
P_TRUNK_ON = _alloc()
P_COM_ON = _alloc()
P_MOV_ON = _alloc()  # 0 switches the CPG off (passive tests)
P_MUSCLE_ON = _alloc()  # 0 removes muscle forces entirely (passive skeleton tests)
P_CONTACT_ON = _alloc()  # 0 removes ground contact (free-flight tests)
# scenario
P_PUSH_F = _alloc()
P_PUSH_T0 = _alloc()
P_PUSH_T1 = _alloc()
P_MASS_DELTA = _alloc()
P_MASS_T = _alloc()
P_FALL_HIP_H = _alloc()
P_FALL_PITCH = _alloc()
# muscle-length tracking (paper Sect. 2.4, step 1 and the homotopy of step 2; zero gains by default = off):
# a_eff = clip(a + max(0, kp (L - L_ref(phi)) + kd (dL/dt - dL_ref/dt)), 0, 1), with the reference lengths from
# Winter's joint angles through the constant moment arms, read at the leg's own oscillator phase.
NTRACK = 100  # reference samples per cycle (phase 0, 2 pi / NTRACK, ...)
P_TRACK_KP = _alloc()  # 1/m
P_TRACK_KD = _alloc()  # s/m
P_TRACK_STANCE = _alloc()  # tracking of a stance leg: 1 = trunk-holding hip term (default), 0 = none
P_TRACK_REF = _alloc(3 * NTRACK)  # reference hip, knee, ankle angles [rad], row-major [sample, joint]
P_TRACK_DREF = _alloc(3 * NTRACK)  # their derivatives d theta / d phi [rad/rad]
# body-weight support of the step-1 scaffold (our choice, not in the paper; zero gains by default = off): a
# harness at the hip that only lifts, F_y = max(0, ky (h_ref - y_hip) - dy vy_hip); a horizontal damper towards
# the target speed, F_x = -dx (vx_hip - v_ref); a pitch spring-damper on the HAT, tau = -k (th - th_ref) - d w.
P_SUP_DX = _alloc()  # N s/m
P_SUP_V = _alloc()  # m/s
P_SUP_KY = _alloc()  # N/m
P_SUP_DY = _alloc()  # N s/m
P_SUP_H = _alloc()  # m
P_SUP_KTH = _alloc()  # N m/rad
P_SUP_DTH = _alloc()  # N m s/rad
# diagnostic joint servo (not part of Aoi's model; zero by default; used by the static-standing test)
P_SERVO_KP = _alloc()
P_SERVO_KD = _alloc()
P_SERVO_REF = _alloc(6)
NP = _p

# muscle indices within a leg (paper order, Sect. 2.2)
M_IL, M_GM, M_VA, M_BFS, M_TA, M_SO, M_RF, M_BFL, M_GC = range(NMUS_LEG)
