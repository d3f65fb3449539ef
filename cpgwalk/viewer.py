"""An interactive viewer of one rollout: a single self-contained HTML file (no server, no network).

``cpgwalk view RUN_DIR`` (or ``cpgwalk simulate ... --view``) writes ``RUN_DIR/viewer.html`` from the files that
``cpgwalk simulate`` leaves in a run folder (``trajectory.npz``, ``config.resolved.yaml`` and, when there,
``summary.json``). The page shows

* the animated stick figure (play, pause, scrub slider, speed, keyboard: space, arrow keys) on the ground and
  slope of the run, footprints at the foot-contact events, an arrow while a push acts;
* linked traces against time: hip, knee and ankle angles of both legs with Winter's App. A cycle laid over each
  right gait cycle, the GRF of both feet (with Winter's vertical GRF), the trunk pitch with its reference, the
  18 muscle activations as a heat map and the gait events; a cursor in every trace moves with the animation, and
  a click on a trace seeks there.

The kinematics are those of the simulator (:func:`cpgwalk.render.landmarks`, i.e. the compiled
``link_frames``), the gait cycles those of the Fig. 5 plots (:func:`cpgwalk.plots.leg_cycles`) and the
reference :func:`cpgwalk.reference.winter_cycle`; this module only samples them and writes them, as integers
in fixed units, into the page template ``cpgwalk/viewer.html`` (hand-written JavaScript and SVG).

Long runs are decimated: at most :data:`MAX_RATE_HZ` frames per second and :data:`MAX_FRAMES` frames in all
(a 10 s run at the default 1 ms record step gives 1001 frames at 100 Hz and a page of 0.25 MB, a 60 s run 2859
frames at 48 Hz and 0.7 MB).
"""

from __future__ import annotations

import html
import json
import math
import os
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

MAX_RATE_HZ = 100.0
"""Highest frame rate kept in the page [frames per simulated second]."""
MAX_FRAMES = 3000
"""Most frames kept in the page; longer runs get a lower frame rate."""
VIEW_FILE = "viewer.html"
"""File name written into the run folder by default."""
RUN_FILES = ("trajectory.npz", "config.resolved.yaml")
"""Files a run folder must hold (``summary.json`` is used when present)."""

# stick-figure points per frame, from cpgwalk.render.LANDMARKS: (leg, landmark index)
_STICK_POINTS = ((0, 0), (0, 11), (0, 10),                      # hip, HAT top, HAT COM
                 (0, 1), (0, 2), (0, 3), (0, 6),                # right knee, ankle, heel, toe
                 (1, 1), (1, 2), (1, 3), (1, 6))                # left knee, ankle, heel, toe
_MM = 1000.0      # positions in mm
_MRAD = 1000.0    # angles in mrad
_MBW = 1000.0     # forces in 1/1000 body weight
_ACT = 1000.0     # activations in 1/1000


class ViewerError(ValueError):
    """The run folder cannot be shown (missing, not a run folder, unreadable files); the message is one line."""


@dataclass
class Run:
    """What the viewer needs of one run.

    Attributes
    ----------
    traj : cpgwalk.sim.trajectory.Trajectory
    P : (NP,) parameter vector of the run's config (:func:`cpgwalk.params.build_params`)
    config : cpgwalk.config.Config
    summary : dict (``summary.json``; empty when the folder has none)
    source : str, where the run came from (shown in the page)
    """

    traj: Any
    P: np.ndarray
    config: Any
    summary: dict
    source: str


# ============================================================================================== input
def load_run(run_dir: str | os.PathLike) -> Run:
    """Read a run folder written by ``cpgwalk simulate``.

    Parameters
    ----------
    run_dir : path of the folder

    Returns
    -------
    Run

    Raises
    ------
    ViewerError
        One line naming the folder or file and what is wrong with it.
    """
    from .config import ConfigError, load_config
    from .params import build_params
    from .sim.trajectory import Trajectory

    d = Path(run_dir)
    if not d.exists():
        raise ViewerError(f"run folder not found: {d}")
    if not d.is_dir():
        raise ViewerError(f"{d} is not a folder (expected a run folder written by `cpgwalk simulate`)")
    missing = [f for f in RUN_FILES if not (d / f).is_file()]
    if missing:
        raise ViewerError(f"{d} is not a run folder of `cpgwalk simulate`: {' and '.join(missing)} missing")
    try:
        traj = Trajectory.load(d / "trajectory.npz")
    except Exception as exc:  # zipfile.BadZipFile, KeyError, ValueError, EOFError, OSError ...
        raise ViewerError(f"{d / 'trajectory.npz'} cannot be read ({_why(exc)})") from None
    n = len(traj.t)
    shapes_ok = (traj.t.ndim == 1 and traj.q.shape == (n, 9) and traj.act.shape == (n, 18)
                 and traj.grf.shape == (n, 2, 2) and traj.events.ndim == 2 and traj.events.shape[1] >= 3)
    if not shapes_ok:
        raise ViewerError(f"{d / 'trajectory.npz'} is not a cpgwalk trajectory (unexpected array shapes)")
    if n == 0:
        raise ViewerError(f"{d / 'trajectory.npz'} holds no samples")
    if not np.all(np.isfinite(traj.t)) or np.any(np.diff(traj.t) <= 0):
        raise ViewerError(f"{d / 'trajectory.npz'}: the time samples are not finite and increasing")
    try:
        cfg = load_config(d / "config.resolved.yaml")
    except ConfigError as exc:
        raise ViewerError(f"{d / 'config.resolved.yaml'}: {exc}") from None
    summary: dict = {}
    if (d / "summary.json").is_file():
        try:
            summary = json.loads((d / "summary.json").read_text())
        except (OSError, ValueError) as exc:
            raise ViewerError(f"{d / 'summary.json'} cannot be read ({_why(exc)})") from None
        if not isinstance(summary, dict):
            raise ViewerError(f"{d / 'summary.json'}: expected a JSON object")
    return Run(traj, build_params(cfg), cfg, summary, str(d))


def _why(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__


# ============================================================================================ sampling
def frame_indices(t: np.ndarray, max_rate_hz: float = MAX_RATE_HZ, max_frames: int = MAX_FRAMES) -> np.ndarray:
    """Indices of the samples kept as frames: every k-th sample, and always the last one.

    Parameters
    ----------
    t : (n,) sample times [s], increasing
    max_rate_hz : highest frame rate kept [1/s]
    max_frames : most frames kept (at least 2)

    Returns
    -------
    (m,) int array, increasing, starting at 0 and ending at n - 1
    """
    n = len(t)
    if n <= 1:
        return np.arange(n)
    dt = float(np.median(np.diff(t)))
    stride = 1
    if dt > 0 and math.isfinite(dt):
        stride = max(stride, int(math.ceil((1.0 / max_rate_hz) / dt - 1e-9)))
    stride = max(stride, int(math.ceil(n / max(int(max_frames) - 1, 1))))
    idx = np.arange(0, n, stride)
    if idx[-1] != n - 1:
        idx = np.append(idx, n - 1)
    return idx


def _ints(a: np.ndarray, scale: float) -> list:
    """Scaled, rounded integers (None for non-finite values), flattened."""
    v = np.asarray(a, float).ravel() * scale
    ok = np.isfinite(v)
    out = np.where(ok, np.round(v), 0).astype(np.int64).tolist()
    if not ok.all():
        out = [x if f else None for x, f in zip(out, ok.tolist(), strict=True)]
    return out


def _num(v: Any, nd: int = 4) -> float | None:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return round(f, nd) if math.isfinite(f) else None


def reference_cycles(traj: Any, starts_at_heel_contact: bool = False) -> list[tuple[float, float]]:
    """Time intervals over which Winter's right-leg cycle is laid: one per right gait cycle.

    The complete cycles are those of the Fig. 5 plots (:func:`cpgwalk.plots.leg_cycles`, transient included);
    the part of the run before the first and after the last counted right heel contact gets one cycle of the
    mean cycle time ending / starting there (the page clips it to the run).

    Parameters
    ----------
    traj : Trajectory
    starts_at_heel_contact : bool
        The run starts at a right heel contact (the Winter initial state). Used for the cycle time of a run
        with one counted heel contact and hence no complete cycle.

    Returns
    -------
    list of (start, end) [s]
    """
    from .measures import steps
    from .plots import leg_cycles

    cyc = leg_cycles(traj, transient_s=0.0, leg=0)
    out = [(float(a), float(b)) for a, b in zip(cyc.start, cyc.end, strict=True)]
    contacts, _ = steps(traj, 0)
    if not len(contacts):
        return out
    c0, c1 = float(contacts[0]), float(contacts[-1])
    if out:
        period = float(np.mean([b - a for a, b in out]))
    elif starts_at_heel_contact and c0 - traj.start_time > 0.3:
        period = c0 - traj.start_time
    else:
        return out
    t_end = float(traj.t[-1])
    if c0 - traj.start_time > 0.02:
        out.insert(0, (c0 - period, c0))
    if t_end - c1 > 0.02 and (not out or c1 >= out[-1][1] - 1e-9):
        out.append((c1, c1 + period))
    return out


def view_data(run: Run, max_rate_hz: float = MAX_RATE_HZ, max_frames: int = MAX_FRAMES) -> dict:
    """Everything the page shows, as a JSON-ready mapping (integers in fixed units, see the ``units`` key).

    Parameters
    ----------
    run : Run
    max_rate_hz, max_frames : decimation, see :func:`frame_indices`

    Returns
    -------
    dict
    """
    from . import __version__
    from .config import MUSCLES
    from .reference import winter_cycle
    from .render import landmarks
    from .sim import model as L
    from .sim.model import body_weight_N, ground_height, posture_reference, slope_start_m

    traj, P, cfg = run.traj, run.P, run.config
    idx = frame_indices(traj.t, max_rate_hz, max_frames)
    t = traj.t[idx]
    q = traj.q[idx]

    # ---- stick figure: the simulator's own link frames at every kept frame
    stick = np.empty((len(idx), len(_STICK_POINTS), 2))
    for k, qk in enumerate(q):
        lm = landmarks(qk, P)
        for j, (leg, p) in enumerate(_STICK_POINTS):
            stick[k, j] = lm[leg, p]
    x_lo = float(np.nanmin(stick[..., 0])) - 3.0
    x_hi = float(np.nanmax(stick[..., 0])) + 3.0

    # ---- ground: flat, then the slope (piecewise linear: sampled at its ends and its kink)
    x0 = slope_start_m(P)
    gx = np.unique(np.concatenate([np.linspace(x_lo, x_hi, 9), [x0] if x_lo < x0 < x_hi else []]))
    gy = np.array([ground_height(x, P) for x in gx])

    # ---- events (all of them, not decimated); footprints at counted contacts and foot-offs
    ev = np.asarray(traj.events, float)
    events = []
    for row in ev:
        te, leg, kind = float(row[0]), int(row[1]), int(row[2])
        rec: dict[str, Any] = {"t": round(te, 4), "leg": leg, "kind": L.EVENT_KINDS[kind] if 0 <= kind < len(
            L.EVENT_KINDS) else str(kind)}
        if kind in (L.EV_CONTACT, L.EV_OFF):
            i = int(traj.index_at(te))
            lm = landmarks(traj.q[i], P)
            pt = lm[leg, 3] if kind == L.EV_CONTACT else lm[leg, 6]  # heel at contact, toe at foot off
            rec["x"] = round(float(pt[0]), 4)
        events.append(rec)

    # ---- Winter's cycle over each right gait cycle (the cycles of the Fig. 5 plots, transient included)
    ref = winter_cycle("appendixA")
    ref_cycles = reference_cycles(traj, cfg.scenario.initial_state == "winter_heel_contact")
    bw = body_weight_N(P)

    s = cfg.scenario
    push = None
    if s.push.force_N != 0.0 and s.push.duration_s > 0.0:
        push = {"force_N": s.push.force_N, "start_s": s.push.start_s, "duration_s": s.push.duration_s}
    mass = None
    if s.mass.delta_kg != 0.0 and s.mass.time_s <= float(traj.t[-1]):
        mass = {"delta_kg": s.mass.delta_kg, "time_s": s.mass.time_s}
    summ = run.summary
    data = {
        "format": 1,
        "generator": f"cpgwalk {__version__}",
        "source": run.source,
        "folder": Path(run.source).name or run.source,
        "title": {
            "config": summ.get("config", cfg.name),
            "phase_reset": summ.get("phase_reset", cfg.nervous.phase_reset.mode),
            "status": summ.get("status", traj.status),
            "time_walked_s": _num(summ.get("time_walked_s", traj.end_time - traj.start_time), 3),
            "distance_m": _num(summ.get("distance_m"), 3),
            "mean_speed_mps": _num(summ.get("mean_speed_mps"), 3),
            "gait_cycle_s": _num(summ.get("gait_cycle_s"), 3),
        },
        "decimation": {"samples": int(len(traj.t)), "frames": int(len(idx)),
                       "record_dt_s": _num(np.median(np.diff(traj.t)) if len(traj.t) > 1 else 0.0, 6),
                       "frame_dt_s": _num(np.median(np.diff(t)) if len(t) > 1 else 0.0, 6)},
        "units": {"t": "s", "stick": "mm", "angles": "mrad", "grf": "1/1000 body weight", "act": "1/1000"},
        "muscles": [f"{m} {side}" for side in ("R", "L") for m in MUSCLES],
        "t": [round(float(v), 5) for v in t],
        "end_time": _num(traj.end_time, 5),
        "stick": _ints(stick, _MM),
        "n_stick": len(_STICK_POINTS),
        "joints": {f"{j}_{side}": _ints(traj.joint(j, leg)[idx], _MRAD)
                   for j in ("hip", "knee", "ankle") for leg, side in ((0, "r"), (1, "l"))},
        "grf": {f"{c}_{side}": _ints(traj.grf[idx, leg, comp] / bw, _MBW)
                for c, comp in (("y", 1), ("x", 0)) for leg, side in ((0, "r"), (1, "l"))},
        "body_weight_N": round(bw, 2),
        "pitch": _ints(traj.trunk_pitch[idx], _MRAD),
        "pitch_ref": _num(posture_reference(P)[0], 5),
        "act": _ints(traj.act[idx].T, _ACT),  # muscle-major: 18 rows of len(idx)
        "events": events,
        "ref": {"cycles": [[round(a, 5), round(b, 5)] for a, b in ref_cycles],
                "pct": [float(v) for v in ref["pct"]],
                "hip": _ints(ref["hip"], _MRAD), "knee": _ints(ref["knee"], _MRAD),
                "ankle": _ints(ref["ankle"], _MRAD), "grf_y": _ints(ref["grf_y"], _MBW),
                "label": "Winter App. A over each right gait cycle (the first and last with the mean cycle "
                         "time)"},
        "ground": {"x": [round(float(v), 4) for v in gx], "y": [round(float(v), 4) for v in gy],
                   "slope_start_m": _num(s.ground.slope_start_m, 3) if s.ground.slope_deg else None,
                   "slope_deg": _num(s.ground.slope_deg, 3)},
        "push": push,
        "mass": mass,
    }
    return data


# ============================================================================================ output
def render_html(data: dict) -> str:
    """The page: the template with ``data`` inlined as JSON (every ``<`` escaped, so no text can end the script)."""
    template = resources.files("cpgwalk").joinpath(VIEW_FILE).read_text(encoding="utf-8")
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")
    title = data["title"]
    text = f"cpgwalk viewer: {title['config']} ({title['phase_reset']}), {title['status']}"
    values = {"TITLE": html.escape(text), "DATA": payload}
    return re.sub(r"\{\{(TITLE|DATA)\}\}", lambda m: values[m.group(1)], template)  # one pass: no re-expansion


def write_view(run: Run, out: str | os.PathLike, max_rate_hz: float = MAX_RATE_HZ,
               max_frames: int = MAX_FRAMES) -> Path:
    """Write the viewer page of ``run`` to ``out`` atomically.

    Parameters
    ----------
    run : Run (from :func:`load_run`, or built from a fresh rollout)
    out : path of the HTML file
    max_rate_hz, max_frames : decimation, see :func:`frame_indices`

    Returns
    -------
    Path of the written file.
    """
    from .io import atomic_write_text

    out = Path(out)
    atomic_write_text(out, render_html(view_data(run, max_rate_hz, max_frames)))
    return out
