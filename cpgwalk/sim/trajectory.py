"""The result of a rollout: time series and events, with named accessors and atomic ``.npz`` output."""

from __future__ import annotations

import io
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core import layout as L
from ..io import atomic_write_bytes


@dataclass
class Trajectory:
    """Time series sampled every ``record_dt_s`` plus the event log.

    Attributes (n = number of samples)
    ----------
    t : (n,) s
    q, qd : (n, 9) generalised coordinates [m, rad] and rates (see :mod:`cpgwalk.core.layout`)
    phi : (n, 2) oscillator phases [rad], columns right, left
    act : (n, 18) activations a_m that drive eq. 1 (with tracking on: the filter state plus the tracking term,
        clipped to [0, 1]); force : (n, 18) muscle tensions F_m [N]
    mov, pos : (n, 18) Mov_m and (delayed) Pos_m (eq. 3)
    grf : (n, 2, 2) ground reaction force per foot [N]: grf[:, leg, 0] horizontal, [:, leg, 1] vertical
    com : (n, 4) whole-body COM [x, y, vx, vy]
    track : (n, 18) tracking part of ``act`` (Sect. 2.4 scaffold, ``nervous.tracking``; zeros when it is off)
    events : (k, 4) [time s, leg (0 right, 1 left), kind, phase rad]; kinds in ``layout.EV_NAMES``
        (contact, off, reset_contact, reset_off); for resets the phase is the one just before the reset
    status : ``walking`` | ``fell`` | ``diverged``
    end_time : time at which the run ended [s]
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    phi: np.ndarray
    act: np.ndarray
    force: np.ndarray
    mov: np.ndarray
    pos: np.ndarray
    grf: np.ndarray
    com: np.ndarray
    events: np.ndarray
    status: str
    end_time: float
    start_time: float = 0.0
    meta: dict = field(default_factory=dict)
    track: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.track is None:
            self.track = np.zeros_like(self.act)

    @classmethod
    def from_buffer(cls, rec: np.ndarray, ev: np.ndarray, status: str, end_time: float, start_time: float,
                    meta: dict | None = None) -> "Trajectory":
        return cls(
            t=rec[:, L.R_T].copy(),
            q=rec[:, L.R_Q:L.R_Q + L.NQ].copy(),
            qd=rec[:, L.R_QD:L.R_QD + L.NQ].copy(),
            phi=rec[:, L.R_PHI:L.R_PHI + 2].copy(),
            act=rec[:, L.R_ACT:L.R_ACT + L.NMUS].copy(),
            force=rec[:, L.R_FORCE:L.R_FORCE + L.NMUS].copy(),
            mov=rec[:, L.R_MOV:L.R_MOV + L.NMUS].copy(),
            pos=rec[:, L.R_POS:L.R_POS + L.NMUS].copy(),
            grf=rec[:, L.R_GRF:L.R_GRF + 4].reshape(-1, 2, 2).copy(),
            com=rec[:, L.R_COM:L.R_COM + 4].copy(),
            events=ev.copy(), status=status, end_time=float(end_time), start_time=float(start_time),
            meta=dict(meta or {}), track=rec[:, L.R_TRACK:L.R_TRACK + L.NMUS].copy())

    @classmethod
    def from_events(cls, events: np.ndarray, status: str, end_time: float, start_time: float,
                    meta: dict | None = None) -> "Trajectory":
        """A trajectory without samples, only the event log (gait measures of a run stepped, not recorded)."""
        return cls.from_buffer(np.zeros((0, L.NREC)), events, status, end_time, start_time, meta)

    # ----------------------------------------------------------------- named accessors
    @property
    def trunk_pitch(self) -> np.ndarray:
        return self.q[:, 2]

    @property
    def com_vx(self) -> np.ndarray:
        return self.com[:, 2]

    def joint(self, name: str, leg: int = 0) -> np.ndarray:
        """Joint angle series; ``name`` in hip | knee | ankle, ``leg`` 0 right, 1 left."""
        return self.q[:, 3 + 3 * leg + ("hip", "knee", "ankle").index(name)]

    def index_at(self, times: float | np.ndarray) -> np.ndarray:
        """Index of the first sample at or after each of ``times`` [s] (a sample less than 1 ns earlier counts as
        at it, against rounding), clipped to the record: an integer array of the shape of ``times``."""
        return np.clip(np.searchsorted(self.t, np.asarray(times, dtype=float) - 1e-9), 0, len(self.t) - 1)

    def event_times(self, kind: str, leg: int) -> np.ndarray:
        k = L.EV_NAMES.index(kind)
        e = self.events
        return e[(e[:, 1] == leg) & (e[:, 2] == k), 0] if len(e) else np.zeros(0)

    def reset_phases(self, kind: str, leg: int) -> tuple[np.ndarray, np.ndarray]:
        """(times, phase just before reset) of the resets of ``kind`` (``contact`` or ``off``)."""
        k = L.EV_NAMES.index("reset_" + kind)
        e = self.events
        sel = (e[:, 1] == leg) & (e[:, 2] == k) if len(e) else np.zeros(0, bool)
        return e[sel, 0], e[sel, 3]

    # ----------------------------------------------------------------- I/O
    def save(self, path: str | os.PathLike) -> None:
        """Write all arrays to ``path`` (``.npz``) atomically."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        buf = io.BytesIO()
        np.savez_compressed(
            buf, t=self.t, q=self.q, qd=self.qd, phi=self.phi, act=self.act, force=self.force, mov=self.mov,
            pos=self.pos, grf=self.grf, com=self.com, track=self.track, events=self.events,
            status=np.array(self.status),
            end_time=self.end_time, start_time=self.start_time, q_names=np.array(L.Q_NAMES),
            event_kinds=np.array(L.EV_NAMES))
        atomic_write_bytes(path, buf.getvalue())

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Trajectory":
        with np.load(path) as z:
            return cls(**{k: z[k] for k in ("t", "q", "qd", "phi", "act", "force", "mov", "pos", "grf", "com",
                                            "events")},
                       status=str(z["status"]), end_time=float(z["end_time"]), start_time=float(z["start_time"]),
                       track=z["track"] if "track" in z.files else None)
