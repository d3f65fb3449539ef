"""Fig. 5-style figures of a rollout (Aoi et al. 2010, Fig. 5 A-F) and the joint-angle error against Winter.

Every figure is drawn on a :class:`matplotlib.figure.Figure` with the Agg canvas (no pyplot, no global
state; matplotlib is imported only when a figure is drawn) and written atomically: a temporary file in the
target folder, then a rename (:func:`cpgwalk.io.atomic_file`).

Gait cycles
-----------
Cycle plots (joint angles, GRF, activations) use the **right** foot's heel contacts as given by
:func:`cpgwalk.measures.steps` (the same debounced contact events as the gait measures): a cycle runs from one
counted right heel contact to the next and is normalised to 0-100 % (101 samples). Only cycles that start at
or after ``start_time + transient_s`` are used. If there is none, every complete cycle is used instead and the
figure says so ("transient included"); if there is no complete cycle at all, the cycle figures show the
measured reference and a "no complete gait cycle" note. Toe off (TO) of a cycle is the first counted foot off
of the right foot inside it.

Reference data
--------------
Joint angles and GRF: Winter App. A (:func:`cpgwalk.reference.winter_cycle`, one trial, 0 % = right heel
contact, aligned with the simulation at heel contact as in the paper). EMG on/off bars: Perry (1992)
(:func:`cpgwalk.reference.emg_onoff`); the paper compares with Inman (1953), which is not available, so the
bars are labelled Perry's.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .config import MUSCLES
from .measures import steps
from .reference import emg_onoff, winter_cycle
from .sim import model as L
from .sim.model import body_weight_N, posture_reference
from .sim.trajectory import Trajectory

PCT = np.linspace(0.0, 100.0, 101)
"""The gait-cycle grid [%] used for every cycle-normalised quantity."""

JOINTS: tuple[str, ...] = ("hip", "knee", "ankle")

WINTER_TO_PCT = 100.0 * (70 - 28) / (97 - 28)
"""Right toe off of Winter's App. A trial: frame 70 in the cycle HCR 28 -> HCR 97 (60.9 %)."""

WINTER_LABEL = "Measured: Winter App. A"
EMG_LABEL = "EMG on/off: Perry (1992)"

FIG5_FILES: dict[str, str] = {
    "joint_angles": "fig5a_joint_angles.png",
    "grf": "fig5b_grf.png",
    "trunk_pitch": "fig5c_trunk_pitch.png",
    "com_velocity": "fig5d_com_velocity.png",
    "stick_diagram": "fig5e_stick_diagram.png",
    "activations": "fig5f_activations.png",
}
"""Output file name of each Fig. 5 panel written by :func:`fig5`."""

_SIM_COLOR = "tab:blue"
_REF_COLOR = "0.35"


# =============================================================================================== cycles
@dataclass
class Cycles:
    """The right-foot gait cycles used for cycle-normalised plots.

    Attributes
    ----------
    start, end : (k,) heel-contact times bounding each cycle [s]
    to_pct : (k,) toe off of each cycle [% of the cycle], NaN when the foot never left the ground
    includes_transient : True when no cycle started after the transient and all cycles were used
    transient_s : the transient that was requested [s]
    leg : 0 right, 1 left
    """

    start: np.ndarray
    end: np.ndarray
    to_pct: np.ndarray
    includes_transient: bool = False
    transient_s: float = 0.0
    leg: int = 0
    pct: np.ndarray = field(default_factory=lambda: PCT.copy())

    @property
    def n(self) -> int:
        return int(len(self.start))

    def note(self) -> str:
        """A one-line description for figure titles."""
        if self.n == 0:
            return "no complete gait cycle"
        s = f"{self.n} cycle{'s' if self.n != 1 else ''}, t = {self.start[0]:.2f}-{self.end[-1]:.2f} s"
        if self.includes_transient:
            s += f" (transient included: none after {self.transient_s:g} s)"
        return s

    def stack(self, t: np.ndarray, y: np.ndarray) -> np.ndarray:
        """(k, 101) samples of the series ``y(t)`` on each cycle's 0-100 % grid (linear interpolation)."""
        out = np.full((self.n, len(self.pct)), np.nan)
        for i, (a, b) in enumerate(zip(self.start, self.end, strict=True)):
            out[i] = np.interp(a + self.pct / 100.0 * (b - a), t, y)
        return out


def leg_cycles(traj: Trajectory, transient_s: float = 1.0, leg: int = 0, fallback: bool = True) -> Cycles:
    """The complete gait cycles of one foot, heel contact to heel contact (the core's events,
    :func:`cpgwalk.measures.steps`), as windows for the Fig. 5 plots; the pooled gait measures are
    :func:`cpgwalk.measures.gait_cycles`.

    Parameters
    ----------
    traj : Trajectory
    transient_s : float
        Cycles starting before ``traj.start_time + transient_s`` are skipped [s].
    leg : int
        0 right (Fig. 5), 1 left.
    fallback : bool
        When no cycle starts after the transient, use all complete cycles (``includes_transient`` set).

    Returns
    -------
    Cycles
    """
    c, o = steps(traj, leg)
    t_last = float(traj.t[-1]) if len(traj.t) else -math.inf
    pairs = [(a, b) for a, b in zip(c[:-1], c[1:], strict=True) if b <= t_last + 1e-12]
    t_from = traj.start_time + transient_s
    use = [(a, b) for a, b in pairs if a >= t_from - 1e-12]
    included = False
    if not use and fallback and pairs:
        use, included = pairs, True
    start = np.array([a for a, _ in use], float)
    end = np.array([b for _, b in use], float)
    to = np.full(len(use), np.nan)
    for i, (a, b) in enumerate(use):
        off = o[(o > a) & (o < b)]
        if len(off):
            to[i] = 100.0 * (off[0] - a) / (b - a)
    return Cycles(start, end, to, included, float(transient_s), leg)


def mean_joint_cycle(traj: Trajectory, transient_s: float = 1.0, leg: int = 0,
                     cycles: Cycles | None = None) -> dict[str, np.ndarray | int]:
    """Mean joint angles over the gait cycles of one leg.

    Returns
    -------
    dict with ``pct`` (101,) [%], ``hip``, ``knee``, ``ankle`` (101,) [rad, Aoi signs] and ``trunk`` (101,) [rad,
    the trunk's pitch, leaning back +] (NaN without a cycle), ``n_cycles`` and ``includes_transient``.
    """
    cyc = leg_cycles(traj, transient_s, leg) if cycles is None else cycles
    out: dict = {"pct": cyc.pct.copy(), "n_cycles": cyc.n, "includes_transient": cyc.includes_transient}
    for j, y in [(j, traj.joint(j, leg)) for j in JOINTS] + [("trunk", traj.trunk_pitch)]:
        st = cyc.stack(traj.t, y)
        out[j] = st.mean(axis=0) if cyc.n else np.full(len(cyc.pct), np.nan)
    return out


def winter_difference(cycle: dict, source: str = "appendixA") -> dict[str, np.ndarray | None]:
    """Each joint angle of a (mean) simulated gait cycle minus Winter's, on Winter's 1 % grid.

    Parameters
    ----------
    cycle : mapping
        ``hip``, ``knee``, ``ankle`` [rad, Aoi signs: hip flexion +, knee flexion -, ankle dorsiflexion +],
        sampled on ``cycle["pct"]`` [%] (0 = heel contact) or, without ``pct``, on the 101-point 0-100 % grid.
    source : str
        ``"appendixA"`` (default) or ``"normative"``, see :func:`cpgwalk.reference.winter_cycle`.

    Returns
    -------
    dict
        ``{"hip": d, "knee": d, "ankle": d}``, each (101,) [rad] (NaN where the simulated curve is), or None for a
        joint the cycle lacks.
    """
    ref = winter_cycle(source)
    out: dict[str, np.ndarray | None] = {}
    for j in JOINTS:
        y = cycle.get(j) if hasattr(cycle, "get") else None
        if y is None:
            out[j] = None
            continue
        y = np.asarray(y, float)
        pct = np.asarray(cycle["pct"], float) if "pct" in cycle else np.linspace(0.0, 100.0, len(y))
        if y.shape != pct.shape:
            raise ValueError(f"{j}: {y.shape[0]} samples but pct has {pct.shape[0]}")
        ysim = y if (len(pct) == len(ref["pct"]) and np.allclose(pct, ref["pct"])) \
            else np.interp(ref["pct"], pct, y)
        out[j] = ysim - ref[j]
    return out


def rms_vs_winter(cycle: dict, source: str = "appendixA") -> dict[str, float]:
    """RMS error of each joint angle of a (mean) simulated gait cycle against Winter's cycle.

    Parameters
    ----------
    cycle, source : as :func:`winter_difference`

    Returns
    -------
    dict
        ``{"hip": e, "knee": e, "ankle": e}``: sqrt(mean((sim - Winter)^2)) over the samples of Winter's 1 %
        grid [rad]; NaN when the simulated curve is missing or all NaN.
    """
    return {j: _finite_rms(d) for j, d in winter_difference(cycle, source).items()}


def _finite_rms(d: np.ndarray | None) -> float:
    """sqrt(mean(d^2)) over the finite samples of ``d``; NaN when there are none (or ``d`` is None)."""
    d = d[np.isfinite(d)] if d is not None else np.zeros(0)
    return float(np.sqrt(np.mean(d ** 2))) if len(d) else math.nan


def segment_rms_vs_winter(cycle: dict) -> dict[str, float]:
    """RMS errors of a (mean) simulated cycle's segment angles against Winter App. A's (Table A.3).

    Parameters
    ----------
    cycle : mapping with ``hip`` and ``trunk`` [rad] on Winter's 101-point 1 % grid, as from
        :func:`mean_joint_cycle`.

    Returns
    -------
    dict [rad], each sqrt(mean(d^2)) over the 101 samples, as :func:`rms_vs_winter` (phase 0 counts twice; NaN
    where the cycle is missing):
    ``thigh``: the thigh's angle from the vertical (``hip + trunk``) against Winter's thigh segment;
    ``trunk``: the trunk's pitch against Winter's trunk line (rib cage to greater trochanter);
    ``hip_symmetric_trunk``: the hip angle against the hip a left-right symmetric body would have with Winter's
    thigh and the symmetric part of Winter's trunk motion (:func:`cpgwalk.reference.winter_segments`).
    """
    from .reference import winter_segments

    w = winter_segments()
    hip, trunk = (np.asarray(cycle[k], float) for k in ("hip", "trunk"))
    pct = np.asarray(cycle.get("pct", w["pct"]), float)
    if hip.shape != w["pct"].shape or trunk.shape != w["pct"].shape or pct.shape != w["pct"].shape or not \
            np.allclose(pct, w["pct"]):
        raise ValueError(f"segment_rms_vs_winter needs hip and trunk on Winter's {len(w['pct'])}-point 1 % grid, "
                         f"got {hip.shape} and {trunk.shape} on {pct.shape[0]} points")
    return {"thigh": _finite_rms(hip + trunk - w["thigh"]), "trunk": _finite_rms(trunk - w["trunk"]),
            "hip_symmetric_trunk": _finite_rms(hip - w["hip_symmetric_trunk"])}


# ============================================================================================ drawing
def _figure(w: float, h: float):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w, h), dpi=110, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def save_figure(fig, path: str | os.PathLike) -> Path:
    """Write ``fig`` as PNG to ``path`` atomically (temporary file in the same folder, then rename)."""
    from .io import atomic_file

    path = Path(path)
    with atomic_file(path) as fh:
        fig.savefig(fh, format="png")
    return path


def _status_text(traj: Trajectory) -> str:
    if traj.status == "walking":
        return f"walking, {traj.end_time - traj.start_time:.2f} s"
    return f"{traj.status} at t = {traj.end_time:.2f} s"


def _no_cycle_note(ax, cyc: Cycles, traj: Trajectory) -> None:
    ax.text(0.5, 0.5, f"no complete gait cycle\n(run {_status_text(traj)})", transform=ax.transAxes,
            ha="center", va="center", fontsize=10, color="tab:red",
            bbox=dict(boxstyle="round", fc="white", ec="tab:red", alpha=0.9))


def _draw_cycle_band(ax, cyc: Cycles, st: np.ndarray, label: str | None, color: str = _SIM_COLOR) -> None:
    if cyc.n == 0:
        return
    m = st.mean(axis=0)
    if cyc.n > 1:
        s = st.std(axis=0)
        ax.fill_between(cyc.pct, m - s, m + s, color=color, alpha=0.25, lw=0)
        lab = f"{label} (mean ± sd, n = {cyc.n})" if label else None
    else:
        lab = f"{label} (1 cycle)" if label else None
    ax.plot(cyc.pct, m, color=color, lw=1.8, label=lab)


def _mark_events(ax, cyc: Cycles, winter_to: bool = True, text: bool = True) -> None:
    """HC at 0/100 % and the simulated TO (mean) as vertical lines; Winter's TO dotted."""
    ymax_txt = 1.0
    if winter_to:
        ax.axvline(WINTER_TO_PCT, color=_REF_COLOR, ls=":", lw=1.0)
    if cyc.n == 0:
        return
    for x in (0.0, 100.0):
        ax.axvline(x, color="k", ls="-", lw=0.6)
        if text:
            ax.text(x, ymax_txt, "HC", transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=8)
    to = cyc.to_pct[np.isfinite(cyc.to_pct)]
    if len(to):
        x = float(np.mean(to))
        ax.axvline(x, color="k", ls="--", lw=0.9)
        if len(to) > 1 and np.std(to) > 0:
            ax.axvspan(x - np.std(to), x + np.std(to), color="k", alpha=0.08, lw=0)
        if text:
            ax.text(x, ymax_txt, "TO", transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=8)


def _cycle_axes(ax, ylabel: str) -> None:
    ax.set_xlim(0, 100)
    ax.set_ylabel(ylabel)
    ax.grid(True, lw=0.3, alpha=0.5)


def _event_legend_handles():
    from matplotlib.lines import Line2D

    return [Line2D([], [], color="k", ls="--", lw=0.9, label="simulated TO (mean)"),
            Line2D([], [], color=_REF_COLOR, ls=":", lw=1.0, label=f"Winter TO ({WINTER_TO_PCT:.0f} %)")]


def plot_joint_angles(traj: Trajectory, path: str | os.PathLike, transient_s: float = 1.0,
                      cycles: Cycles | None = None, leg: int = 0) -> Path:
    """Fig. 5A: hip, knee and ankle angles over the gait cycle against Winter App. A.

    Parameters
    ----------
    traj : Trajectory
    path : path of the PNG to write
    transient_s : cycles starting earlier than this after the start are skipped [s]
    cycles : precomputed :func:`leg_cycles` (optional)
    leg : 0 right (default), 1 left

    Returns
    -------
    Path of the written file.

    Notes
    -----
    Angles in rad with Aoi's signs (hip flexion +, knee flexion -, ankle dorsiflexion +). HC and TO mark the
    simulated heel contact and (mean) toe off; the dotted line is Winter's toe off.
    """
    cyc = leg_cycles(traj, transient_s, leg) if cycles is None else cycles
    ref = winter_cycle("appendixA")
    fig = _figure(6.4, 7.6)
    axes = fig.subplots(3, 1, sharex=True)
    names = {"hip": "Hip [rad]\n(+ flexion)", "knee": "Knee [rad]\n(- flexion)",
             "ankle": "Ankle [rad]\n(+ dorsiflexion)"}
    for k, (ax, j) in enumerate(zip(axes, JOINTS, strict=True)):
        ax.plot(ref["pct"], ref[j], color=_REF_COLOR, lw=1.5, ls="--", label=WINTER_LABEL, zorder=3)
        _draw_cycle_band(ax, cyc, cyc.stack(traj.t, traj.joint(j, leg)), "Simulation")
        _mark_events(ax, cyc, text=(k == 0))
        _cycle_axes(ax, names[j])
        if cyc.n == 0 and k == 1:
            _no_cycle_note(ax, cyc, traj)
    axes[-1].set_xlabel(f"Gait cycle [%] (0 = {L.LEG_NAMES[leg]} heel contact)")
    h, _ = axes[0].get_legend_handles_labels()
    h += _event_legend_handles()[0 if cyc.n else 1:]
    fig.legend(handles=h, fontsize=7, loc="outside lower center", ncol=2)
    fig.suptitle(f"Fig. 5A  Joint angles, {L.LEG_NAMES[leg]} leg - {cyc.note()}", fontsize=10)
    return save_figure(fig, path)


def plot_grf(traj: Trajectory, P: np.ndarray, path: str | os.PathLike, transient_s: float = 1.0,
             cycles: Cycles | None = None, leg: int = 0, body_weight: float | None = None) -> Path:
    """Fig. 5B: vertical and horizontal ground reaction force of one foot over the gait cycle, in body weights.

    Parameters
    ----------
    traj : Trajectory
    P : parameter vector (``sim.P``), for the body weight
    path : path of the PNG to write
    transient_s, cycles, leg : as in :func:`plot_joint_angles`
    body_weight : body weight [N]; default :func:`body_weight_N` of ``P``

    Returns
    -------
    Path of the written file.

    Notes
    -----
    Force acting on the foot: vertical + up, horizontal + forward (propulsive), - backward (braking), as in
    Winter's Table A.5. Winter's GRF is normalised by his subject's weight (556 N).
    """
    cyc = leg_cycles(traj, transient_s, leg) if cycles is None else cycles
    bw = body_weight_N(P) if body_weight is None else float(body_weight)
    ref = winter_cycle("appendixA")
    fig = _figure(6.4, 5.6)
    axes = fig.subplots(2, 1, sharex=True)
    panels = ((1, "grf_y", "Vertical GRF [BW]\n(+ up)"), (0, "grf_x", "Horizontal GRF [BW]\n(+ forward)"))
    for k, (ax, (comp, key, lab)) in enumerate(zip(axes, panels, strict=True)):
        ax.plot(ref["pct"], ref[key], color=_REF_COLOR, lw=1.5, ls="--", label=WINTER_LABEL, zorder=3)
        _draw_cycle_band(ax, cyc, cyc.stack(traj.t, traj.grf[:, leg, comp] / bw), "Simulation")
        _mark_events(ax, cyc, text=(k == 0))
        _cycle_axes(ax, lab)
        ax.axhline(0.0, color="k", lw=0.5)
        if cyc.n == 0 and k == 0:
            _no_cycle_note(ax, cyc, traj)
    axes[-1].set_xlabel(f"Gait cycle [%] (0 = {L.LEG_NAMES[leg]} heel contact)")
    h, _ = axes[0].get_legend_handles_labels()
    h += _event_legend_handles()[0 if cyc.n else 1:]
    fig.legend(handles=h, fontsize=7, loc="outside lower center", ncol=2)
    fig.suptitle(f"Fig. 5B  Ground reaction force, {L.LEG_NAMES[leg]} foot (BW = {bw:.0f} N) - {cyc.note()}",
                 fontsize=10)
    return save_figure(fig, path)


def _time_axes(ax, traj: Trajectory, transient_s: float) -> None:
    t0, t1 = traj.start_time, traj.end_time
    if transient_s > 0 and t1 > t0:
        ax.axvspan(t0, min(t0 + transient_s, t1), color="0.5", alpha=0.12, lw=0, label="transient (not in cycles)")
    if traj.status != "walking" and len(traj.t):
        ax.axvline(t1, color="tab:red", lw=1.0, ls="--", label=f"{traj.status} (t = {t1:.2f} s)")
    span = max(t1 - t0, 1e-3)
    ax.set_xlim(t0, t0 + 1.01 * span)
    ax.set_xlabel("Time [s]")
    ax.grid(True, lw=0.3, alpha=0.5)


def plot_trunk_pitch(traj: Trajectory, P: np.ndarray, path: str | os.PathLike, transient_s: float = 1.0) -> Path:
    """Fig. 5C: trunk (HAT) pitch against time, with the posture-control reference.

    Pitch is the HAT angle from the vertical [rad], + = leaning backward (anticlockwise, progression to the
    right); the reference is ``theta_trunk_ref_rad`` (eq. 8).

    Returns
    -------
    Path of the written file.
    """
    fig = _figure(7.0, 3.0)
    ax = fig.subplots()
    ax.plot(traj.t, traj.trunk_pitch, color=_SIM_COLOR, lw=1.3, label="Simulation")
    theta_ref = posture_reference(P)[0]
    ax.axhline(theta_ref, color=_REF_COLOR, ls="--", lw=1.0, label=f"reference {theta_ref:.3f} rad (eq. 8)")
    _time_axes(ax, traj, transient_s)
    ax.set_ylabel("Trunk pitch [rad]\n(+ backward)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, -0.2), max(hi, 0.2))
    ax.legend(fontsize=7, loc="best")
    ax.set_title(f"Fig. 5C  Trunk pitch - {_status_text(traj)}", fontsize=10)
    return save_figure(fig, path)


def plot_com_velocity(traj: Trajectory, P: np.ndarray, path: str | os.PathLike, transient_s: float = 1.0) -> Path:
    """Fig. 5D: forward velocity of the whole-body centre of mass against time, with the posture-control
    reference ``v_com_ref_m_s`` (eq. 9).

    Returns
    -------
    Path of the written file.
    """
    fig = _figure(7.0, 3.0)
    ax = fig.subplots()
    ax.plot(traj.t, traj.com_vx, color=_SIM_COLOR, lw=1.3, label="Simulation")
    v_ref = posture_reference(P)[1]
    ax.axhline(v_ref, color=_REF_COLOR, ls="--", lw=1.0, label=f"reference {v_ref:.2f} m/s (eq. 9)")
    late = traj.t >= traj.start_time + transient_s
    if late.sum() > 1:
        ax.axhline(float(np.mean(traj.com_vx[late])), color=_SIM_COLOR, ls=":", lw=1.0,
                   label=f"mean after transient {np.mean(traj.com_vx[late]):.2f} m/s")
    _time_axes(ax, traj, transient_s)
    ax.set_ylabel("COM velocity [m/s]\n(forward)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0.0), max(hi, 2.0))
    ax.legend(fontsize=7, loc="best")
    ax.set_title(f"Fig. 5D  COM velocity - {_status_text(traj)}", fontsize=10)
    return save_figure(fig, path)


def plot_stick_diagram(traj: Trajectory, P: np.ndarray, path: str | os.PathLike, window_s: float = 2.0,
                       interval_s: float = 0.1, t_start: float | None = None) -> Path:
    """Fig. 5E: stick figures every ``interval_s`` over a window, at their true positions along x.

    Parameters
    ----------
    traj : Trajectory
    P : parameter vector (``sim.P``), for the link geometry and the ground
    path : path of the PNG to write
    window_s : length of the window [s]
    interval_s : display interval [s] (0.1 s in the paper)
    t_start : window start [s]; default: the last ``window_s`` of the trajectory (ending at the fall, if any)

    Returns
    -------
    Path of the written file.
    """
    from matplotlib.lines import Line2D

    from .render import draw_ground, draw_stick, landmarks

    if len(traj.t) == 0:
        fig = _figure(6.0, 3.0)
        ax = fig.subplots()
        ax.text(0.5, 0.5, "empty trajectory", transform=ax.transAxes, ha="center")
        return save_figure(fig, path)
    t_end = float(traj.t[-1])
    a = max(float(traj.t[0]), t_end - window_s) if t_start is None else max(float(t_start), float(traj.t[0]))
    b = min(a + window_s, t_end)
    times = np.arange(a, b + 1e-9, interval_s)
    idx = np.unique(traj.index_at(times))
    lms = [landmarks(traj.q[i], P) for i in idx]
    xs = np.concatenate([lm[..., 0].ravel() for lm in lms])
    ys = np.concatenate([lm[..., 1].ravel() for lm in lms])
    x0, x1 = float(xs.min()) - 0.1, float(xs.max()) + 0.1
    y0, y1 = -0.2, max(float(ys.max()) + 0.1, 1.0)
    # figure width follows the walked distance (equal axis scales), within 6..16 inches
    h_in = 3.6
    w_in = float(np.clip((x1 - x0) / (y1 - y0) * (h_in - 0.9) + 1.2, 6.0, 16.0))
    fig = _figure(w_in, h_in)
    ax = fig.subplots()
    for k, i in enumerate(idx):
        q = traj.q[i]
        draw_stick(ax, q, P, lw=1.1, alpha=0.85)
        if k % 5 == 0:
            ax.text(q[0], -0.09, f"{traj.t[i]:.1f}", ha="center", va="top", fontsize=7, color="0.3")
    draw_ground(ax, P, x0, x1)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]  (numbers: time [s] below the hip)")
    ax.set_ylabel("y [m]")
    ax.legend(handles=[Line2D([], [], color="tab:red", label="right leg"),
                       Line2D([], [], color="tab:blue", label="left leg"),
                       Line2D([], [], color="k", lw=2, label="trunk (HAT)")], fontsize=7, loc="upper left")
    fig.suptitle(f"Fig. 5E  Stick diagram every {interval_s:g} s, t = {traj.t[idx[0]]:.2f}-{traj.t[idx[-1]]:.2f} s"
                 f" - {_status_text(traj)}", fontsize=10)
    return save_figure(fig, path)


def _merge(bursts: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[list[float]] = []
    for a, b in sorted(bursts):
        if out and a <= out[-1][1]:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [(a, b) for a, b in out]


def plot_activations(traj: Trajectory, path: str | os.PathLike, transient_s: float = 1.0,
                     cycles: Cycles | None = None, leg: int = 0) -> Path:
    """Fig. 5F: activations a_m of the nine muscles of one leg over the gait cycle, with EMG on/off bars.

    The gray bars are EMG on/off timings from Perry (1992) (union of the Perry muscles mapped to each Aoi
    muscle, see ``cpgwalk/data/SOURCES.md``), not Inman (1953) as in the paper.

    Returns
    -------
    Path of the written file.
    """
    from matplotlib.patches import Patch

    cyc = leg_cycles(traj, transient_s, leg) if cycles is None else cycles
    emg = emg_onoff()
    fig = _figure(6.4, 10.0)
    axes = fig.subplots(len(MUSCLES), 1, sharex=True)
    top = 1.0
    stacks = []
    for m_i in range(len(MUSCLES)):
        st = cyc.stack(traj.t, traj.act[:, L.N_MUSCLES_LEG * leg + m_i])
        stacks.append(st)
        if cyc.n:
            top = max(top, float(np.nanmax(st.mean(axis=0) + (st.std(axis=0) if cyc.n > 1 else 0.0))))
    for k, (ax, name, st) in enumerate(zip(axes, MUSCLES, stacks, strict=True)):
        for a, b in _merge(emg.get(name, [])):
            ax.axvspan(a, b, color="0.6", alpha=0.45, lw=0)
        _draw_cycle_band(ax, cyc, st, "Simulation" if k == 0 else None)
        _mark_events(ax, cyc, winter_to=False, text=(k == 0))
        _cycle_axes(ax, name)
        ax.set_ylim(0.0, 1.05 * top)
        ax.set_yticks([0.0, 0.5, 1.0])
        ax.tick_params(labelsize=7)
    if cyc.n == 0:
        _no_cycle_note(axes[len(MUSCLES) // 2], cyc, traj)
    axes[-1].set_xlabel(f"Gait cycle [%] (0 = {L.LEG_NAMES[leg]} heel contact)")
    h, _ = axes[0].get_legend_handles_labels()
    h.append(Patch(color="0.6", alpha=0.45, label=EMG_LABEL))
    if cyc.n:
        h.append(_event_legend_handles()[0])
    fig.legend(handles=h, fontsize=7, loc="outside lower center", ncol=3)
    fig.supylabel("Activation a_m [-]", fontsize=9)
    fig.suptitle(f"Fig. 5F  Muscle activations, {L.LEG_NAMES[leg]} leg - {cyc.note()}", fontsize=10)
    return save_figure(fig, path)


def fig5(traj: Trajectory, P: np.ndarray, out_dir: str | os.PathLike, transient_s: float = 1.0,
         stick_window_s: float = 2.0) -> list[Path]:
    """Write all Fig. 5 panels (A-F) as PNGs into ``out_dir``.

    Parameters
    ----------
    traj : Trajectory
    P : parameter vector of the simulator that made ``traj`` (``sim.P``)
    out_dir : folder (created if needed); file names in :data:`FIG5_FILES`
    transient_s : cycles starting less than this after the start are left out of the cycle panels [s]
    stick_window_s : length of the stick-diagram window (the end of the run) [s]

    Returns
    -------
    list of Path
        The files written, in panel order A-F.

    Works for short and failed runs: the time panels and the stick diagram are always drawn, the cycle panels
    use whatever complete right-foot cycles exist (see :func:`leg_cycles`) or say "no complete gait cycle".
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    cyc = leg_cycles(traj, transient_s, 0)
    f = FIG5_FILES
    return [
        plot_joint_angles(traj, out / f["joint_angles"], transient_s, cyc),
        plot_grf(traj, P, out / f["grf"], transient_s, cyc),
        plot_trunk_pitch(traj, P, out / f["trunk_pitch"], transient_s),
        plot_com_velocity(traj, P, out / f["com_velocity"], transient_s),
        plot_stick_diagram(traj, P, out / f["stick_diagram"], stick_window_s),
        plot_activations(traj, out / f["activations"], transient_s, cyc),
    ]
