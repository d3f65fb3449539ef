"""The simulator API: build from config, reset, step, rollout (one copy of the physics: ``cpgwalk.core``).

Example
-------
>>> from cpgwalk import Simulator
>>> sim = Simulator.from_config("configs/paper.yaml")
>>> traj = sim.rollout(2.0)
>>> traj.status in ("walking", "fell", "diverged")
True
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from ..config import Config, ConfigError, load_config, to_dict
from ..core import layout as L
from ..core.integrator import prime, refresh_command, run
from ..params import POSTURE_KERNEL, WEIGHTS_KERNEL, build_params, delay_steps
from ..validate import MAX_DELAY_BYTES, MAX_EVENT_BYTES, check_record_size
from . import model as M
from .initial import winter_heel_contact
from .state import SimState, StateError
from .trajectory import Trajectory

_NO_REC = np.zeros((0, L.NREC))  # shared empty trajectory buffer of step() (nothing is ever written to it)


def _progress(total: float, enabled: bool, desc: str):
    if not enabled:
        return None
    from ..progress import bar

    return bar(total=round(total, 3), unit="sim s", desc=desc,
               bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} sim s [{elapsed}<{remaining}]")


def check_rollout_size(config: Config, seconds: float, flag: str = "seconds") -> None:
    """Raise ``ValueError`` (naming ``flag``) when a rollout of ``seconds`` of ``config`` would record more than
    :data:`cpgwalk.validate.MAX_RECORD_BYTES`; for the CLIs, before anything is built or written."""
    record_every = max(1, int(round(config.integrator.record_dt_s / config.integrator.dt_s)))
    check_record_size(seconds, config.integrator.dt_s, record_every, L.NREC, flag)


class Simulator:
    """The Aoi et al. (2010) walker: 7-link body, 18 muscles, CPG with phase resetting and posture control.

    Parameters
    ----------
    config : Config
        A validated configuration (see :func:`cpgwalk.config.load_config`).

    Notes
    -----
    The whole inner loop (dynamics, muscles, CPG, delays, events) runs in the compiled core
    (:func:`cpgwalk.core.integrator.run`); Python only runs once per :meth:`step` call.
    """

    def __init__(self, config: Config):
        self.config = config
        self.P = build_params(config)
        self.dt = config.integrator.dt_s
        self.n_pos = delay_steps(config.nervous.posture.delay_s, self.dt)
        self.n_tac = delay_steps(config.nervous.phase_reset.tau_tactile_s, self.dt)
        self.record_every = delay_steps(config.integrator.record_dt_s, self.dt)
        for key, delay, n, cols in (("nervous.posture.delay_s", config.nervous.posture.delay_s, self.n_pos, L.NMUS),
                                    ("nervous.phase_reset.tau_tactile_s", config.nervous.phase_reset.tau_tactile_s,
                                     self.n_tac, 2)):
            if n * cols * 8 > MAX_DELAY_BYTES:
                raise ConfigError(f"integrator.dt_s = {self.dt:g}: the delay line of {key} = {delay:g} s would hold "
                                  f"{n:.3g} steps ({n * cols * 8 / 2 ** 30:.3g} GiB, at most "
                                  f"{MAX_DELAY_BYTES / 2 ** 30:g} GiB); use a larger integration step")
        self._zero = np.zeros(L.NMUS)
        self._ev = np.zeros((256, L.EV_COLS))
        self._fall_check = True
        self.state: SimState
        self.reset()

    @classmethod
    def from_config(cls, source: str | os.PathLike | dict | Config,
                    overrides: dict[str, Any] | None = None) -> "Simulator":
        """Build from a YAML path, a mapping or a :class:`Config`, with optional dotted overrides."""
        if isinstance(source, Config):
            cfg = source if not overrides else load_config(to_dict(source), overrides)
        else:
            cfg = load_config(source, overrides)
        return cls(cfg)

    # ------------------------------------------------------------------ state
    def initial_state(self) -> SimState:
        """The configured initial state (``scenario.initial_state``), primed and ready to step."""
        spec = self.config.scenario.initial_state
        if spec == "winter_heel_contact":
            return self.make_state(winter_heel_contact(self.config, self.P))
        st = SimState.load(spec)
        self._check_state(st, str(spec))
        return st

    def make_state(self, x: np.ndarray) -> SimState:
        """A primed state (delay lines with constant history, contact anchors) from a continuous state."""
        x = np.asarray(x, dtype=float)
        if x.shape != (L.NX,):
            raise ValueError(f"x must have shape ({L.NX},), got {x.shape}")
        if not np.all(np.isfinite(x)):
            raise ValueError("initial state contains non-finite values")
        st = SimState(np.array(x, float), np.zeros(L.ND), np.zeros((max(self.n_pos, 1), L.NMUS)),
                      np.zeros((max(self.n_tac, 1), 2)), self.dt)
        prime(st.x, st.D, st.pos_buf, st.tac_buf, self.P, self._zero)
        return st

    def perturbed_state(self, rng: np.random.Generator, half_width: float, state: SimState | None = None
                        ) -> SimState:
        """``state`` (default: the configured initial state) with uniform noise U(-half_width, half_width) on
        every coordinate but the hip x position and on every velocity (m, rad, m/s, rad/s), primed again.

        The draws are, in this order, ``rng.uniform(..., 8)`` for q[1:] and ``rng.uniform(..., 9)`` for qd."""
        st = self.initial_state() if state is None else state
        x = st.x.copy()
        x[L.X_Q + 1:L.X_Q + L.NQ] += rng.uniform(-half_width, half_width, L.NQ - 1)
        x[L.X_QD:L.X_QD + L.NQ] += rng.uniform(-half_width, half_width, L.NQ)
        return self.make_state(x)

    def _check_state(self, st: SimState, where: str = "state") -> None:
        if not isinstance(st, SimState):
            raise TypeError(f"{where}: expected a SimState, got {type(st).__name__}")
        st.check(where)
        if abs(st.dt - self.dt) > 1e-15 or st.pos_buf.shape[0] != max(self.n_pos, 1) \
                or st.tac_buf.shape[0] != max(self.n_tac, 1):
            raise StateError(f"{where}: saved with dt={st.dt}, delay lines {st.pos_buf.shape[0]}/"
                             f"{st.tac_buf.shape[0]} steps; this config has dt={self.dt}, "
                             f"{max(self.n_pos, 1)}/{max(self.n_tac, 1)} steps")

    def reset(self, state: SimState | None = None) -> SimState:
        """Reset to ``state`` (copied) or to the configured initial state; returns the live state."""
        if state is None:
            self.state = self.initial_state()
        else:
            self._check_state(state)
            self.state = state.copy()
        self._ev_count0 = int(self.state.D[L.D_NEV])
        return self.state

    def get_state(self) -> SimState:
        """A copy of the current state (save it with :meth:`SimState.save`)."""
        return self.state.copy()

    # ------------------------------------------------------------------ properties
    @property
    def time(self) -> float:
        return float(self.state.D[L.D_T])

    @property
    def status(self) -> str:
        return L.STATUS_NAMES[int(self.state.D[L.D_STATUS])]

    @property
    def q(self) -> np.ndarray:
        return self.state.x[L.X_Q:L.X_Q + L.NQ]

    @property
    def qd(self) -> np.ndarray:
        return self.state.x[L.X_QD:L.X_QD + L.NQ]

    @property
    def phi(self) -> np.ndarray:
        return self.state.x[L.X_PHI:L.X_PHI + 2]

    @property
    def activation(self) -> np.ndarray:
        return self.state.x[L.X_ACT:L.X_ACT + L.NMUS]

    @property
    def grf(self) -> np.ndarray:
        """(2, 2) foot GRF [N]: [leg, (horizontal, vertical)]."""
        return self.state.D[L.D_GRF:L.D_GRF + 4].reshape(2, 2)

    @property
    def com(self) -> np.ndarray:
        """Whole-body COM [x, y, vx, vy]."""
        return self.state.D[L.D_COM:L.D_COM + 4]

    @property
    def contact(self) -> np.ndarray:
        return self.state.D[L.D_CONTACT:L.D_CONTACT + 2]

    @property
    def hip_height_m(self) -> float:
        """Hip height above the ground under it [m] (the quantity of the fall check)."""
        x = self.state.x
        return float(x[L.X_Q + 1]) - M.ground_height(x[L.X_Q], self.P)

    @property
    def body_weight_N(self) -> float:
        """Body weight [N] of the compiled body (:func:`cpgwalk.sim.model.body_weight_N`)."""
        return M.body_weight_N(self.P)

    def ground_height(self, x_m: float) -> float:
        """Ground height [m] at horizontal position ``x_m``."""
        return M.ground_height(x_m, self.P)

    def landmarks(self) -> np.ndarray:
        """(2, 13, 2) body landmarks [m] of the current posture (:func:`cpgwalk.sim.model.landmarks`)."""
        return M.landmarks(self.q, self.P)

    @property
    def command(self) -> dict[str, np.ndarray]:
        D = self.state.D
        return {"mov": D[L.D_MOV:L.D_MOV + L.NMUS], "pos": D[L.D_POS:L.D_POS + L.NMUS],
                "u": D[L.D_U:L.D_U + L.NMUS]}

    # ------------------------------------------------------------------ fast parameter changes
    _POSTURE_INDEX = POSTURE_KERNEL  # the parameter registry's (cpgwalk.params), in config order

    @property
    def weights(self) -> np.ndarray:
        """(9, 5) CPG weights w_mi currently in use (eq. 6); rows in ``config.MUSCLES`` order. A copy."""
        return self.P[WEIGHTS_KERNEL].reshape(9, 5).copy()

    def set_weights(self, w: np.ndarray) -> None:
        """Replace the CPG weights w_mi (eq. 6) from the next step on. ``w``: (9, 5), all >= 0."""
        w = np.asarray(w, dtype=float)
        if w.shape != (9, 5):
            raise ValueError(f"weights must have shape (9, 5), got {w.shape}")
        if not np.all(np.isfinite(w)) or np.any(w < 0):
            raise ValueError("weights must be finite and >= 0 (w_mi >= 0, eq. 6)")
        self.P[WEIGHTS_KERNEL] = w.ravel()

    def posture_gains(self) -> dict[str, float]:
        """The 8 posture parameters currently in use (eq. 8-9)."""
        return {k: float(self.P[i]) for k, i in self._POSTURE_INDEX.items()}

    def set_posture_gains(self, **gains: float) -> None:
        """Replace posture parameters by name (``K_trunk_IL``, ..., ``v_com_ref_m_s``) from the next step."""
        for k, v in gains.items():
            if k not in self._POSTURE_INDEX:
                raise ValueError(f"unknown posture parameter {k!r}; valid: {', '.join(self._POSTURE_INDEX)}")
            if not np.isfinite(v):
                raise ValueError(f"posture parameter {k} = {v!r} is not finite")
            self.P[self._POSTURE_INDEX[k]] = float(v)

    def set_config(self, config: Config) -> None:
        """Switch to another config (e.g. a new push, slope or mass schedule) keeping the current state.

        The integration step and both delays must be unchanged. A fall check switched off stays off."""
        P = build_params(config)
        if (P[L.P_DT] != self.P[L.P_DT] or P[L.P_N_POS] != self.P[L.P_N_POS]
                or P[L.P_N_TAC] != self.P[L.P_N_TAC]):
            raise ConfigError("set_config: dt and the delays must match the running simulator")
        self.config = config
        self.P = P
        if not self._fall_check:
            self.set_fall_check(False)

    @property
    def fall_check(self) -> bool:
        """Whether the fall criterion (``scenario.fall``) ends a run (see :meth:`set_fall_check`)."""
        return self._fall_check

    def set_fall_check(self, on: bool) -> None:
        """Switch the fall criterion on (the config's ``scenario.fall`` thresholds) or off (benchmarks: every run
        then lasts its full length) from the next step on."""
        fall = self.config.scenario.fall
        M.set_fall_check(self.P, bool(on), (fall.hip_height_m, fall.pitch_rad))
        self._fall_check = bool(on)

    # ------------------------------------------------------------------ stepping
    def _residual(self, residual: np.ndarray | None) -> np.ndarray:
        if residual is None:
            return self._zero
        r = np.asarray(residual, dtype=float)
        if r.shape != (L.NMUS,):
            raise ValueError(f"residual must have shape ({L.NMUS},), got {r.shape}")
        if not np.isfinite(r).all():
            raise ValueError("residual contains non-finite values")
        return r

    def step(self, n_steps: int, residual: np.ndarray | None = None) -> str:
        """Advance ``n_steps`` integration steps with a constant residual muscle input; returns the status.

        Parameters
        ----------
        n_steps : int
            Whole number of integration steps, >= 0 (a float is accepted only if it is integral, e.g. ``3.0``;
            use :meth:`step_seconds` for a duration).
        residual : (18,) array, optional
            Residual muscle input, finite.

        Raises
        ------
        ValueError
            ``n_steps`` is not a whole number >= 0, or its event log would exceed
            :data:`cpgwalk.validate.MAX_EVENT_BYTES`; ``residual`` has the wrong shape or non-finite values.

        Events are kept in a log that grows as needed; see :meth:`events`.
        """
        n_steps = self._check_n_steps(n_steps)
        st = self.state
        r = self._residual(residual)
        self._ensure_event_room(n_steps)
        if self.status != "walking":
            return self.status
        if not (np.isfinite(st.x).all() and np.isfinite(st.D).all()):  # a state broken from outside
            st.D[L.D_STATUS] = L.STATUS_DIVERGED
            return self.status
        refresh_command(st.x, st.D, st.pos_buf, self.P, r)
        run(st.x, st.D, st.pos_buf, st.tac_buf, self.P, n_steps, r, 0, _NO_REC, 0, self._ev)
        return self.status

    @staticmethod
    def _check_n_steps(n_steps: Any) -> int:
        if isinstance(n_steps, (bool, np.bool_)) or not isinstance(n_steps, (int, float, np.integer, np.floating)):
            raise ValueError(f"n_steps = {n_steps!r}: must be a whole number of integration steps >= 0")
        if isinstance(n_steps, (float, np.floating)) and not (np.isfinite(n_steps) and float(n_steps).is_integer()):
            raise ValueError(f"n_steps = {n_steps!r}: must be a whole number of integration steps >= 0 "
                             f"(use step_seconds for a duration)")
        if n_steps < 0:
            raise ValueError(f"n_steps = {n_steps!r}: must be >= 0")
        return int(n_steps)

    def step_seconds(self, seconds: float, residual: np.ndarray | None = None) -> str:
        return self.step(self._n_steps(seconds), residual)

    def _n_steps(self, seconds: float) -> int:
        n = seconds / self.dt
        if n < 0 or not np.isfinite(n):
            raise ValueError(f"seconds must be a finite number >= 0, got {seconds}")
        return int(round(n))

    def _ensure_event_room(self, n_steps: int) -> None:
        need = int(self.state.D[L.D_NEV]) + 16 + int(40 * n_steps * self.dt)
        if need * L.EV_COLS * 8 > MAX_EVENT_BYTES:
            raise ValueError(f"n_steps = {n_steps}: {n_steps * self.dt:g} s in one call would need an event log of "
                             f"{need * L.EV_COLS * 8 / 2 ** 30:.3g} GiB (at most {MAX_EVENT_BYTES / 2 ** 30:g} GiB); "
                             f"step in shorter calls")
        if need > self._ev.shape[0]:
            new = np.zeros((max(need, 2 * self._ev.shape[0]), L.EV_COLS))
            new[:self._ev.shape[0]] = self._ev
            self._ev = new

    def events(self) -> np.ndarray:
        """(k, 4) events since the last reset: [time, leg, kind, phase] (see :class:`Trajectory`)."""
        n = min(int(self.state.D[L.D_NEV]), self._ev.shape[0])
        return self._ev[self._ev_count0:n].copy()

    def rollout(self, seconds: float | None = None, residual: np.ndarray | None = None,
                progress: bool = False, chunk_s: float = 1.0) -> Trajectory:
        """Run from the current state for ``seconds`` (default ``scenario.duration_s``) and record it.

        The run stops early when the model falls or diverges; the trajectory then ends there. A recorded sample
        with a non-finite value (possible with extreme parameters even while the state stays finite) ends the
        trajectory before it, with status ``diverged``: a trajectory never holds NaN or inf.

        Raises
        ------
        ValueError
            ``seconds`` is negative or not finite, or its trajectory would exceed
            :data:`cpgwalk.validate.MAX_RECORD_BYTES` (the message gives the size it would need); ``chunk_s`` is not
            a finite number > 0; ``residual`` has the wrong shape or non-finite values.
        """
        seconds = self.config.scenario.duration_s if seconds is None else seconds
        n_total = self._n_steps(seconds)
        check_record_size(seconds, self.dt, self.record_every, L.NREC, flag="seconds")
        if not (isinstance(chunk_s, (int, float, np.integer, np.floating)) and np.isfinite(chunk_s)
                and chunk_s > 0):
            raise ValueError(f"chunk_s = {chunk_s!r}: must be a finite number > 0")
        r = self._residual(residual)
        st = self.state
        t0 = self.time
        ev0 = int(st.D[L.D_NEV])
        if self.status == "walking" and not np.all(np.isfinite(st.x)):
            st.D[L.D_STATUS] = L.STATUS_DIVERGED
        if self.status == "walking":
            refresh_command(st.x, st.D, st.pos_buf, self.P, r)
        n_rows = n_total // self.record_every + 2
        rec = np.zeros((n_rows, L.NREC))
        from ..core.integrator import record
        rows = 0
        if np.all(np.isfinite(st.x)):  # a state that is already non-finite gives no rows, never NaN rows
            record(st.x, st.D, self.P, rec, 0, np.zeros(L.NMUS), np.zeros(L.NQ), np.empty((4, 54)))
            rows = 1
        # always in chunks of whole recording periods (bit-identical to one call, see the tests): Ctrl-C is
        # noticed between chunks, and the event log is allocated per chunk
        chunk = max(1, self._n_steps(chunk_s) // self.record_every) * self.record_every
        bar = _progress(seconds, progress, self.config.name)
        done = 0
        try:
            while done < n_total and self.status == "walking":
                n = min(chunk, n_total - done)
                self._ensure_event_room(n)
                k, w, _ = run(st.x, st.D, st.pos_buf, st.tac_buf, self.P, n, r, self.record_every, rec, rows,
                              self._ev)
                rows += w
                done += k
                if bar is not None:
                    bar.update(round(k * self.dt, 3))
                if k < n:
                    break
        finally:
            if bar is not None:
                bar.close()
        # a finite state can still give non-finite derived quantities (e.g. a muscle force with l_opt ~ 1e-200):
        # the trajectory ends before the first such row and the run counts as diverged; no NaN/inf is returned
        bad = ~np.isfinite(rec[:rows]).all(axis=1)
        if bad.any():
            rows = int(np.argmax(bad))
            st.D[L.D_STATUS] = L.STATUS_DIVERGED
        n_ev = int(st.D[L.D_NEV])
        ev = self._ev[ev0:n_ev]
        meta = {"config": self.config.name, "dt_s": self.dt, "record_dt_s": self.config.integrator.record_dt_s,
                "phase_reset": self.config.nervous.phase_reset.mode,
                "reset_targets_rad": (float(self.P[L.P_PHI_OFF]), float(self.P[L.P_PHI_CONTACT]))}
        return Trajectory.from_buffer(rec[:rows], ev, self.status, self.time, t0, meta)
