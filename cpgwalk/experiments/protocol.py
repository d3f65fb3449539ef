"""The common protocol of the robustness experiments: warm up to steady walking, save the state at a heel
contact, then branch every perturbation from that state (paper Sect. 3.3: "after the walking model achieved
steady walking, we added a perturbing force ...").

Protocol
--------
1. **Base config** (:func:`base_config`): the given config with the phase-reset mode of the experiment (and an
   optional K_phi for that mode), no push, no mass change and flat ground.
2. **Warm-up** (:func:`warm_up`): simulate from the configured initial state for ``warmup_s`` and then up to
   ``search_s`` more, until the next heel contact of the reference foot (``leg``, default right; the core's
   gait events, debounced once by the config's ``nervous.phase_reset.min_swing_s``,
   :func:`cpgwalk.measures.steps`). The state right after that contact event is the
   branching state; its time is ``t_contact``.
3. **Control run**: from the branching state the *unperturbed* model is run for ``window_s`` plus one cycle;
   with ``require_steady`` (default) a baseline whose control run falls is not valid (the base walk fails,
   so a later fall could not be blamed on a perturbation).
4. **Steady measures** of the baseline, all from the warm-up before ``t_contact``:
   ``cycle_s`` = mean of the last ``n_cycles`` gait cycles of the reference foot (heel contact to heel contact);
   ``v_steady`` = mean COM forward velocity over the last full cycle before ``t_contact``; speed, trunk pitch
   and the posture shares (eq. 11) over the same cycle.
5. **Branches**: each perturbation is a new simulator with the perturbed scenario, reset to the branching
   state. A push at ``timing`` % starts at ``t_contact + timing / 100 * cycle_s`` (snapped to the integration
   grid). A trunk-mass increase starts at ``t_contact``; a slope starts ``slope_ahead_m`` ahead of the hip at
   ``t_contact`` (so the next step lands on it).

The warm-up fails (``Baseline.ok`` false) when the model falls or diverges before the branching contact, or
when there are too few contacts to measure a cycle; every branch of a failed baseline is then reported as
"fell before push" with the reason, never simulated.

Seed replicates (issue 15, our choice; :class:`Replicate`)
----------------------------------------------------------
To give every count a spread, a grid is repeated with seed replicates. Replicate 0 is the nominal protocol above
(no noise). Replicate ``r >= 1`` of seed ``s`` adds small perturbations (:class:`Noise`), each drawn from its own
``numpy.random.Generator`` seeded by ``SeedSequence(s, spawn_key=(r, ...))``:

* start-state noise: uniform noise of half-width ``start`` (m, rad, m/s, rad/s) on every coordinate but the hip x
  position and on every velocity of the initial state (as ``CPGWalkEnv(reset_noise_scale=...)``), so the
  warm-up, the branching state and the steady cycle differ per replicate;
* push jitter: the onset timing moves by U(-``timing_pct``, ``timing_pct``) % of the cycle (clipped into
  [0, 100) %) and the impulse is scaled by 1 + U(-``impulse_rel``, ``impulse_rel``), per cell. The draws depend
  only on (seed, replicate, nominal cell), never on the order of evaluation, and are the same in every mode
  and config (common random numbers, so modes are compared on the same perturbations).

Same seed -> identical results, serially, on a process pool or on dask.

Reset phase jumps
-----------------
Every baseline also records the phase jumps of its resets in the second half of the warm-up (the steady part,
our choice) up to the branching contact (:func:`cpgwalk.experiments.neutral.reset_jumps`): ``reset_jump_rad`` is
the mean |jump| (NaN in mode none).

Everything here is deterministic: a baseline is a pure function of (base config, protocol, replicate).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..config import RESET_MODES, Config, replace, to_dict
from ..io import atomic_file, json_safe
from ..measures import exact_mean, exact_std, posture_share, steps
from ..sim.simulator import Simulator
from ..sim.state import SimState
from ..sim.trajectory import Trajectory
from .spec import SpecError

__all__ = ["Protocol", "Noise", "Replicate", "replicates", "Baseline", "base_config", "physics_dict", "warm_up",
           "snap", "push_config", "mass_config", "slope_config", "branch_simulator", "disable_fall_check", "slice_traj",
           "concat",
           "save_baseline", "load_baseline", "POSTURE_MUSCLES"]

POSTURE_MUSCLES: tuple[str, ...] = ("IL", "GM", "TA", "SO")
"""Muscles of the posture-share measure of Sect. 3.2 (eq. 11)."""


@dataclass(frozen=True)
class Protocol:
    """Settings shared by every experiment (times in s).

    Attributes
    ----------
    warmup_s : simulated time before the branching heel contact is looked for
    window_s : observation window after a perturbation; "walked" = still walking this long after it (paper 10 s)
    early_s : "fell early" = fell within this time after the perturbation (paper 5 s)
    push_duration_s : duration of a push (paper 0.1 s); force = impulse / duration
    leg : reference foot whose heel contact defines 0 % of the gait cycle (0 right, 1 left)
    n_cycles : number of gait cycles averaged for the steady cycle duration
    search_s : how long after ``warmup_s`` to wait for the branching contact
    tail_s : length of the warm-up kept with a baseline for plots (does not change any result)
    slope_ahead_m : a slope starts this far ahead of the hip at the branching contact [m]
    resets_on_s : the warm-up runs without phase resetting (same K_phi) for this long and then switches the
        mode's resets on (0: resets from the start). Our choice for a fair comparison (issue 15): every mode then
        starts from the same reset-free steady gait, and with neutral resets (App. A.2) keeps it; the phase jumps
        are measured from the later of this time and half the warm-up.
    require_steady : a baseline is valid only if the *unperturbed* walk goes on for ``window_s`` plus one
        cycle after the branching contact (the control run); otherwise every perturbation of it is
        "fell before push". Switch off only to exercise the machinery on a model that does not walk.
    fall_check : False switches the fall criterion off in every run (benchmarks only: every run then lasts its
        full length; the outcomes are not meaningful)
    """

    warmup_s: float = 5.0
    window_s: float = 10.0
    early_s: float = 5.0
    push_duration_s: float = 0.1
    leg: int = 0
    n_cycles: int = 3
    search_s: float = 3.0
    tail_s: float = 2.0
    slope_ahead_m: float = 0.5
    resets_on_s: float = 0.0
    require_steady: bool = True
    fall_check: bool = True

    def __post_init__(self) -> None:
        for name in ("warmup_s", "window_s", "early_s", "push_duration_s", "search_s"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise SpecError(f"protocol {name} = {v!r}: must be a finite number > 0 s")
        if not self.early_s <= self.window_s:
            raise SpecError(f"protocol early_s = {self.early_s} s: must not exceed window_s = {self.window_s} s")
        if self.leg not in (0, 1):
            raise SpecError(f"protocol leg = {self.leg!r}: allowed values are 0 (right) and 1 (left)")
        if not (isinstance(self.n_cycles, int) and self.n_cycles >= 1):
            raise SpecError(f"protocol n_cycles = {self.n_cycles!r}: must be an integer >= 1")
        if not (math.isfinite(self.tail_s) and self.tail_s >= 0):
            raise SpecError(f"protocol tail_s = {self.tail_s!r}: must be >= 0 s")
        if not (isinstance(self.resets_on_s, (int, float)) and 0 <= self.resets_on_s <= self.warmup_s):
            raise SpecError(f"protocol resets_on_s = {self.resets_on_s!r}: allowed range is [0, warmup_s = "
                            f"{self.warmup_s:g}] s")
        if not math.isfinite(self.slope_ahead_m):
            raise SpecError(f"protocol slope_ahead_m = {self.slope_ahead_m!r}: must be finite")

    def key(self) -> dict[str, Any]:
        """The fields that change results (``tail_s`` only changes what is kept for plots)."""
        d = dataclasses.asdict(self)
        d.pop("tail_s")
        return d

    def baseline_key(self) -> dict[str, Any]:
        """The fields a baseline depends on."""
        keys = ("warmup_s", "leg", "n_cycles", "search_s", "require_steady", "fall_check")
        out = {k: getattr(self, k) for k in keys}
        if self.resets_on_s:
            out["resets_on_s"] = self.resets_on_s
        if self.require_steady:
            out["window_s"] = self.window_s
        return out


# ========================================================================================= replicates
@dataclass(frozen=True)
class Noise:
    """Half-widths of the perturbations of a seed replicate (all values our choice; see the module docstring).

    Attributes
    ----------
    start : start-state noise (m, rad, m/s, rad/s); 5e-3 is ``CPGWalkEnv``'s default ``reset_noise_scale``
    timing_pct : push-onset jitter [% of the gait cycle]; 2.5 % keeps the paper's 10 % timing columns apart
    impulse_rel : relative push-impulse jitter [-]; 0.05 keeps neighbouring 1 N s rows of the paper grid apart
    """

    start: float = 5e-3
    timing_pct: float = 2.5
    impulse_rel: float = 0.05

    def __post_init__(self) -> None:
        for name, hi in (("start", 0.1), ("timing_pct", 50.0), ("impulse_rel", 0.5)):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and 0.0 <= v <= hi):
                raise SpecError(f"--noise {name} = {v!r}: allowed range is [0, {hi:g}]")


def _word(x: float) -> int:
    """A stable non-negative 32-bit integer of a number (for seed spawn keys)."""
    return int.from_bytes(hashlib.sha256(repr(round(float(x), 9)).encode()).digest()[:4], "little")


@dataclass(frozen=True)
class Replicate:
    """Seed replicate ``index`` of ``seed`` (0 = the nominal protocol, no noise)."""

    seed: int = 0
    index: int = 0
    noise: Noise = field(default_factory=Noise)

    def __post_init__(self) -> None:
        if not (isinstance(self.seed, int) and self.seed >= 0):
            raise SpecError(f"--seed {self.seed!r}: must be an integer >= 0")
        if not (isinstance(self.index, int) and self.index >= 0):
            raise SpecError(f"replicate index {self.index!r}: must be an integer >= 0")

    @property
    def nominal(self) -> bool:
        return self.index == 0

    def key(self) -> dict[str, Any]:
        """What the results depend on ({} for the nominal replicate, so its cells are the plain grid's)."""
        return {} if self.nominal else {"seed": self.seed, "replicate": self.index, "noise": dataclasses.asdict(
            self.noise)}

    def rng(self, *words: int) -> np.random.Generator:
        """The generator of one draw: ``SeedSequence(seed, spawn_key=(index, *words))``."""
        return np.random.Generator(np.random.PCG64(np.random.SeedSequence(self.seed, spawn_key=(self.index,
                                                                                                 *words))))

    def start_state(self, sim: Simulator) -> SimState:
        """The configured initial state of ``sim``, with this replicate's start-state noise."""
        st = sim.initial_state()
        eps = self.noise.start
        if self.nominal or eps == 0:
            return st
        return sim.perturbed_state(self.rng(0), eps, st)

    def jitter(self, impulse_Ns: float, timing_pct: float) -> tuple[float, float]:
        """(impulse [N s], onset timing [%]) of the nominal cell ``(impulse_Ns, timing_pct)`` in this replicate."""
        if self.nominal:
            return float(impulse_Ns), float(timing_pct)
        g = self.rng(1, _word(impulse_Ns), _word(timing_pct))
        dt, di = g.uniform(-1.0, 1.0, 2)
        t = min(max(timing_pct + dt * self.noise.timing_pct, 0.0), 99.999)
        return round(float(impulse_Ns * (1.0 + di * self.noise.impulse_rel)), 9), round(float(t), 9)


def replicates(n: int, seed: int = 0, noise: Noise | None = None) -> list[Replicate]:
    """Replicates 0 (nominal) .. n-1 of ``seed``."""
    if not (isinstance(n, int) and n >= 1):
        raise SpecError(f"--seeds {n!r}: must be an integer >= 1 (1 = the nominal grid only)")
    return [Replicate(seed, i, noise or Noise()) for i in range(n)]


# ============================================================================================ configs
def base_config(cfg: Config, mode: str, K_phi: float | None = None) -> Config:
    """``cfg`` with phase-reset ``mode`` (and ``K_phi`` if given), no push, no mass change, flat ground."""
    if mode not in RESET_MODES:
        raise SpecError(f"phase-reset mode {mode!r}: allowed values are {', '.join(RESET_MODES)}")
    over: dict[str, Any] = {
        "nervous.phase_reset.mode": mode,
        "scenario.push.force_N": 0.0, "scenario.push.start_s": 0.0, "scenario.push.duration_s": 0.0,
        "scenario.mass.delta_kg": 0.0, "scenario.mass.time_s": 1.0e9,
        "scenario.ground.slope_start_m": 1.0e9, "scenario.ground.slope_deg": 0.0,
    }
    if K_phi is not None:
        over["nervous.K_phi"] = float(K_phi)
    return replace(cfg, **over)


def physics_dict(cfg: Config) -> dict:
    """The config as a plain dict without the fields that cannot change a result (name, duration)."""
    d = to_dict(cfg)
    d.pop("name", None)
    d.get("scenario", {}).pop("duration_s", None)
    return d


def snap(t: float, dt: float) -> float:
    """``t`` rounded to the integration grid (a whole number of steps ``dt``)."""
    return round(t / dt) * dt


def push_config(base: Config, t_push: float, impulse_Ns: float, duration_s: float) -> Config:
    """A horizontal push on the HAT COM of ``impulse_Ns`` over ``duration_s`` from ``t_push`` (Sect. 3.3.1)."""
    return replace(base, **{"scenario.push.force_N": impulse_Ns / duration_s, "scenario.push.start_s": t_push,
                            "scenario.push.duration_s": duration_s})


def mass_config(base: Config, delta_kg: float, t_s: float) -> Config:
    """A sudden trunk (HAT) mass increase of ``delta_kg`` at ``t_s`` (Sect. 3.3.3)."""
    return replace(base, **{"scenario.mass.delta_kg": delta_kg, "scenario.mass.time_s": t_s})


def slope_config(base: Config, slope_deg: float, x0_m: float) -> Config:
    """Flat ground changing to a slope of ``slope_deg`` (+ up) at ``x0_m`` (Sect. 3.3.4)."""
    return replace(base, **{"scenario.ground.slope_deg": slope_deg, "scenario.ground.slope_start_m": x0_m})


# ========================================================================================== baseline
@dataclass
class Baseline:
    """Steady walking of one base config, ready to branch from.

    Attributes
    ----------
    ok : the warm-up reached the branching contact walking
    reason : why not (empty when ``ok``)
    status : status of the warm-up run (walking | fell | diverged)
    end_time_s : end of the warm-up run (the fall time when it fell)
    t_contact : time of the branching heel contact [s]
    cycle_s, cycle_sd_s : mean and SD of the last ``n_cycles`` gait cycles [s]
    v_steady : mean COM forward velocity over the last cycle before ``t_contact`` [m/s]
    speed_mps : forward COM displacement / time over the last ``n_cycles`` cycles [m/s]
    pitch_mean_rad : mean trunk pitch over the last cycle [rad]
    hip_x_m : hip position at ``t_contact`` [m]
    shares : posture share (eq. 11) of IL, GM, TA, SO of the reference leg over the last cycle
    n_contacts : counted heel contacts of the reference foot before ``t_contact``
    control_status, control_end_s : status and end time of the unperturbed control run
    n_resets : resets in the steady part of the warm-up (second half, up to the branching contact)
    reset_jump_rad : their mean |phase jump| [rad] (NaN without resets); ``..._off_rad`` / ``..._contact_rad`` per
        kind, ``..._mean_rad`` the signed means (+: the reset moves the phase forward)
    state : the simulator state right after the branching contact (None unless ``ok``)
    tail : the warm-up over ``[t_contact - tail_s, t_contact]`` for plots (None in a light copy)
    """

    ok: bool
    reason: str = ""
    status: str = "walking"
    end_time_s: float = math.nan
    t_contact: float = math.nan
    cycle_s: float = math.nan
    cycle_sd_s: float = math.nan
    v_steady: float = math.nan
    speed_mps: float = math.nan
    pitch_mean_rad: float = math.nan
    hip_x_m: float = math.nan
    shares: dict[str, float] = field(default_factory=dict)
    n_contacts: int = 0
    control_status: str = ""
    control_end_s: float = math.nan
    n_resets: int = 0
    reset_jump_rad: float = math.nan
    reset_jump_off_rad: float = math.nan
    reset_jump_contact_rad: float = math.nan
    reset_jump_off_mean_rad: float = math.nan
    reset_jump_contact_mean_rad: float = math.nan
    state: SimState | None = None
    tail: Trajectory | None = None

    def light(self) -> "Baseline":
        """A copy without the plot tail (what branch jobs are sent)."""
        return dataclasses.replace(self, tail=None)

    def measures(self) -> dict[str, Any]:
        """The scalar fields (for tables and JSON)."""
        out = {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name not in ("state", "tail")}
        out["shares"] = dict(self.shares)
        return out


def _jump_fields(traj: Trajectory, cfg: Config, t_from: float, t_to: float) -> dict[str, Any]:
    from .neutral import reset_jumps

    pr = cfg.nervous.phase_reset
    j = reset_jumps(traj, pr.phi_off_rad, pr.phi_contact_rad, t_from, t_to)
    return {"n_resets": j["n"], "reset_jump_rad": j["mean_abs_rad"], "reset_jump_off_rad": j["off"]["mean_abs_rad"],
            "reset_jump_contact_rad": j["contact"]["mean_abs_rad"], "reset_jump_off_mean_rad": j["off"]["mean_rad"],
            "reset_jump_contact_mean_rad": j["contact"]["mean_rad"]}


def _fail(reason: str, traj: Trajectory, n_contacts: int = 0, jumps: dict | None = None) -> Baseline:
    return Baseline(ok=False, reason=reason, status=traj.status, end_time_s=float(traj.end_time),
                    n_contacts=n_contacts, **(jumps or {}))


def reset_free(cfg: Config) -> Config:
    """``cfg`` without phase resetting, at the K_phi of its own mode: the walk before ``resets_on_s``."""
    return replace(cfg, **{"nervous.phase_reset.mode": "none", "nervous.K_phi": cfg.nervous.k_phi})


def rollout_resets_on(sim: Simulator, cfg: Config, seconds: float, n_on: int) -> Trajectory:
    """Roll ``sim`` (running :func:`reset_free` of ``cfg``) out for ``seconds`` [s]: ``n_on`` steps as it is, then,
    if it still walks and time is left, the rest with ``cfg`` (its resets on, :meth:`Simulator.set_config`);
    both parts joined (:func:`concat`)."""
    first = sim.rollout(n_on * sim.dt)
    if first.status != "walking" or n_on * sim.dt >= seconds - 0.5 * sim.dt:
        return first
    sim.set_config(cfg)
    return concat(first, sim.rollout(seconds - n_on * sim.dt))


def warm_up(cfg: Config, protocol: Protocol, replicate: Replicate | None = None) -> Baseline:
    """Run the warm-up of ``cfg`` (a base config, see :func:`base_config`) and return its baseline.

    See the module docstring for the definitions; ``replicate`` (default: nominal) adds its start-state noise.
    Never raises for a walk that fails: the returned baseline then has ``ok = False`` and the reason.
    """
    p = protocol
    mode = cfg.nervous.phase_reset.mode
    switch = p.resets_on_s > 0 and mode != "none"
    cfg_free = reset_free(cfg) if switch else cfg
    sim = Simulator(cfg_free)
    start = replicate.start_state(sim) if replicate is not None else None

    def set_mode(on: bool) -> None:
        if switch:
            sim.set_config(cfg if on else cfg_free)
        if not p.fall_check:
            disable_fall_check(sim)

    set_mode(False)
    sim.reset(start)
    t0 = sim.time
    n_on = int(round(p.resets_on_s / sim.dt)) if switch else 0
    traj = rollout_resets_on(sim, cfg, p.warmup_s + p.search_s, n_on) if switch \
        else sim.rollout(p.warmup_s + p.search_s)
    contacts, _ = steps(traj, p.leg)
    after = contacts[contacts >= t0 + p.warmup_s]
    leg_name = ("right", "left")[p.leg]
    t_steady = t0 + max(0.5 * p.warmup_s, p.resets_on_s if switch else 0.0)
    if len(after) == 0:
        jumps = _jump_fields(traj, cfg, t_steady, math.inf)
        if traj.status != "walking":
            return _fail(f"{traj.status} at t = {traj.end_time:.2f} s, before the end of the {p.warmup_s:g} s "
                         f"warm-up" if traj.end_time < t0 + p.warmup_s else
                         f"{traj.status} at t = {traj.end_time:.2f} s, before the next {leg_name} heel contact "
                         f"after the warm-up", traj, len(contacts), jumps)
        return _fail(f"no {leg_name} heel contact within {p.search_s:g} s after the {p.warmup_s:g} s warm-up",
                     traj, len(contacts), jumps)
    t_c = float(after[0])
    jumps = _jump_fields(traj, cfg, t_steady, t_c)
    before = contacts[contacts <= t_c]
    if len(before) < 2:
        return _fail(f"only {len(before)} {leg_name} heel contact(s) up to t = {t_c:.2f} s: no gait cycle to "
                     f"measure", traj, len(before), jumps)
    cycles = np.diff(before)[-p.n_cycles:]
    c_prev = float(before[-2])
    sel = (traj.t >= c_prev) & (traj.t < t_c)
    c_first = float(before[-1 - len(cycles)])
    x = traj.com[:, 0]
    speed = (np.interp(t_c, traj.t, x) - np.interp(c_first, traj.t, x)) / (t_c - c_first)
    shares = posture_share(traj, POSTURE_MUSCLES, p.leg, t_from=c_prev)

    # the exact state right after the contact event: replay the same (deterministic) run to that step
    set_mode(False)
    sim.reset(start)
    n = int(round((t_c - t0) / sim.dt))
    if switch:
        sim.step(n_on)
        set_mode(True)
    sim.step(n - n_on)
    if sim.status != "walking" or abs(sim.time - t_c) > 0.5 * sim.dt:  # pragma: no cover - determinism guard
        raise RuntimeError(f"replaying the warm-up did not reach the contact at t = {t_c} s "
                           f"(status {sim.status}, t = {sim.time})")
    tail = slice_traj(traj, t_c - p.tail_s, t_c) if p.tail_s > 0 else None
    state = sim.get_state()
    hip_x = float(sim.q[0])  # at the branching contact (the control run below moves the simulator on)
    cycle_s = float(exact_mean(cycles))
    sim.step(int(round((p.window_s + cycle_s) / sim.dt)))  # the unperturbed control run
    control_status, control_end = sim.status, sim.time
    if p.require_steady and control_status != "walking":
        b = _fail(f"the unperturbed walk {control_status} at t = {control_end:.2f} s, {control_end - t_c:.2f} s "
                  f"after the branching contact (within the {p.window_s:g} s window)", traj, len(before), jumps)
        b.t_contact, b.cycle_s, b.control_status, b.control_end_s = t_c, cycle_s, control_status, control_end
        b.status, b.end_time_s = control_status, control_end
        return b
    return Baseline(
        ok=True, status=traj.status, end_time_s=float(traj.end_time), t_contact=t_c,
        cycle_s=cycle_s, cycle_sd_s=float(exact_std(cycles)) if len(cycles) > 1 else math.nan,
        v_steady=float(exact_mean(traj.com_vx[sel])), speed_mps=float(speed),
        pitch_mean_rad=float(exact_mean(traj.trunk_pitch[sel])), hip_x_m=hip_x, shares=shares,
        n_contacts=int(len(before)), control_status=control_status, control_end_s=control_end, state=state,
        tail=tail, **jumps)


def branch_simulator(cfg: Config, baseline: Baseline, fall_check: bool = True) -> Simulator:
    """A simulator for ``cfg`` (a perturbed base config) at the baseline's branching state."""
    if not baseline.ok or baseline.state is None:
        raise ValueError(f"cannot branch from a failed baseline ({baseline.reason})")
    sim = Simulator(cfg)
    if not fall_check:
        disable_fall_check(sim)
    sim.reset(baseline.state)
    return sim


def disable_fall_check(sim: Simulator) -> None:
    """Make the fall criterion of ``sim`` never fire (benchmarks: every run lasts its full length)."""
    sim.set_fall_check(False)


# ====================================================================================== trajectories
_SERIES = ("t", "q", "qd", "phi", "act", "force", "mov", "pos", "grf", "com")


def slice_traj(traj: Trajectory, t_a: float, t_b: float) -> Trajectory:
    """The samples with ``t_a <= t <= t_b`` and the events in the same window."""
    sel = (traj.t >= t_a - 1e-12) & (traj.t <= t_b + 1e-12)
    ev = traj.events
    esel = (ev[:, 0] >= t_a - 1e-12) & (ev[:, 0] <= t_b + 1e-12) if len(ev) else np.zeros(0, bool)
    t = traj.t[sel]
    return Trajectory(**{k: getattr(traj, k)[sel].copy() for k in _SERIES if k != "t"}, t=t.copy(),
                      events=ev[esel].copy() if len(ev) else ev.copy(), status="walking",
                      end_time=float(t[-1]) if len(t) else float(t_b),
                      start_time=float(t[0]) if len(t) else float(t_a), meta=dict(traj.meta))


def concat(a: Trajectory | None, b: Trajectory) -> Trajectory:
    """``a`` followed by ``b`` (samples of ``b`` at or before the end of ``a`` are dropped); status of ``b``."""
    if a is None or len(a.t) == 0:
        return b
    keep = b.t > a.t[-1] + 1e-12
    ev_b = b.events[b.events[:, 0] > a.end_time + 1e-12] if len(b.events) else b.events
    events = np.concatenate([a.events.reshape(-1, 4), ev_b.reshape(-1, 4)])
    return Trajectory(**{k: np.concatenate([getattr(a, k), getattr(b, k)[keep]]) for k in _SERIES},
                      events=events, status=b.status, end_time=b.end_time, start_time=a.start_time,
                      meta=dict(b.meta))


# ===================================================================================== baseline files
def save_baseline(b: Baseline, path: str | os.PathLike) -> None:
    """Write a baseline (state, tail, measures) to one ``.npz`` file atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays: dict[str, Any] = {"meta": np.array(json.dumps(json_safe(b.measures())))}
    if b.state is not None:
        arrays.update(state_x=b.state.x, state_D=b.state.D, state_pos=b.state.pos_buf, state_tac=b.state.tac_buf,
                      state_dt=np.array(b.state.dt))
    if b.tail is not None:
        arrays.update({f"tail_{k}": getattr(b.tail, k) for k in _SERIES})
        arrays["tail_events"] = b.tail.events
    with atomic_file(path) as fh:
        np.savez(fh, **arrays)


def load_baseline(path: str | os.PathLike) -> Baseline:
    """Read a baseline written by :func:`save_baseline`."""
    with np.load(path) as z:
        meta = json.loads(str(z["meta"]))
        meta = {k: (math.nan if v is None and k not in ("reason", "status", "shares") else v)
                for k, v in meta.items()}
        meta["shares"] = {k: (math.nan if v is None else v) for k, v in (meta.get("shares") or {}).items()}
        state = None
        if "state_x" in z:
            state = SimState(z["state_x"].copy(), z["state_D"].copy(), z["state_pos"].copy(),
                             z["state_tac"].copy(), float(z["state_dt"]))
        tail = None
        if "tail_t" in z:
            tail = Trajectory(**{k: z[f"tail_{k}"].copy() for k in _SERIES}, events=z["tail_events"].copy(),
                              status="walking", end_time=float(z["tail_t"][-1]) if len(z["tail_t"]) else 0.0,
                              start_time=float(z["tail_t"][0]) if len(z["tail_t"]) else 0.0)
    return Baseline(**meta, state=state, tail=tail)
