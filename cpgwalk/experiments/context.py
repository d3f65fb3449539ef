"""What every experiment is given: the output folder, protocol, runner, stores and the configs to compare.

An experiment is a function ``run_x(ctx, entries) -> summary`` that writes ``<out>/<experiment>/results.csv``
(and figures) and returns a JSON-ready summary (also written as ``summary.json`` beside it), which the report
reads. :meth:`Context.baselines` loads or computes (in parallel, once) the warm-up of each base config.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from ..config import Config, replace
from ..io import atomic_write_text, json_safe
from ..sim.simulator import Simulator
from ..sim.trajectory import Trajectory
from .cache import BaselineStore, CellCache, cell_key
from .protocol import (
    Baseline,
    Protocol,
    Replicate,
    base_config,
    branch_simulator,
    disable_fall_check,
    physics_dict,
    warm_up,
)
from .runner import MapStats, Runner

__all__ = ["ConfigEntry", "Context", "TraceStore", "TraceJob", "run_trace", "compute_baseline", "run_calibration",
           "write_csv", "read_csv", "write_summary", "decimate", "json_ready"]


@dataclass(frozen=True)
class ConfigEntry:
    """One parameter set under comparison: a unique label (the config name), its path and the config."""

    label: str
    path: str
    config: Config


# ============================================================================================ jobs
def compute_baseline(job: tuple) -> Baseline:
    """Job function: :func:`~cpgwalk.experiments.protocol.warm_up` of ``(base config, protocol[, replicate])``."""
    cfg, protocol, *rest = job
    return warm_up(cfg, protocol, rest[0] if rest else None)


def run_calibration(job: tuple[Config, float, float]) -> dict[str, Any]:
    """Job function: App. A.2 calibration (:func:`~cpgwalk.experiments.neutral.calibrate_reset`) of
    ``(config in mode none, walk length [s], transient [s])``; ``ok`` False with the reason when it fails."""
    from ..config import ConfigError
    from .neutral import calibrate_reset

    cfg, seconds, transient = job
    try:
        cal = calibrate_reset(cfg, seconds, transient_s=transient)
    except ConfigError as exc:
        return {"ok": False, "reason": str(exc)}
    st = cal.stats
    return {"ok": True, "reason": "", "phi_off_rad": cal.phi_off_rad, "phi_contact_rad": cal.phi_contact_rad,
            "off_std_rad": st["off"]["std_rad"], "contact_std_rad": st["contact"]["std_rad"],
            "n_off": st["off"]["n"], "n_contact": st["contact"]["n"], "status": cal.status,
            "end_time_s": cal.end_time_s, "seconds": seconds, "transient_s": transient}


@dataclass(frozen=True)
class TraceJob:
    """A recorded run: from the baseline's branching state (``baseline`` given) or from the initial state."""

    config: Config
    seconds: float
    baseline: Baseline | None = None
    decimate_s: float = 0.01
    fall_check: bool = True


def decimate(traj: Trajectory, step_s: float) -> Trajectory:
    """Every sample on a ``step_s`` grid (events are all kept)."""
    if len(traj.t) < 2 or step_s <= 0:
        return traj
    rec = float(np.median(np.diff(traj.t)))
    k = max(1, int(round(step_s / rec)))
    idx = np.arange(0, len(traj.t), k)
    if idx[-1] != len(traj.t) - 1:
        idx = np.append(idx, len(traj.t) - 1)
    series = ("t", "q", "qd", "phi", "act", "force", "mov", "pos", "grf", "com")
    return Trajectory(**{s: getattr(traj, s)[idx].copy() for s in series}, events=traj.events.copy(),
                      status=traj.status, end_time=traj.end_time, start_time=traj.start_time, meta=dict(traj.meta))


def run_trace(job: TraceJob) -> Trajectory:
    """Job function: run a :class:`TraceJob` and return its (decimated) trajectory."""
    if job.baseline is not None:
        sim = branch_simulator(job.config, job.baseline, job.fall_check)
    else:
        sim = Simulator(job.config)
        if not job.fall_check:
            disable_fall_check(sim)
    return decimate(sim.rollout(job.seconds), job.decimate_s)


class TraceStore:
    """Recorded runs as ``<folder>/<key>.npz`` (trajectory) + ``.json`` (status/meta; written last)."""

    def __init__(self, folder: str | Path):
        self.folder = Path(folder)

    def _p(self, key: str, ext: str) -> Path:
        return self.folder / f"{key[:24]}{ext}"

    def __contains__(self, key: str) -> bool:
        return self._p(key, ".json").exists() and self._p(key, ".npz").exists()

    def get(self, key: str) -> Trajectory | None:
        if key not in self:
            return None
        try:
            meta = json.loads(self._p(key, ".json").read_text())
            tr = Trajectory.load(self._p(key, ".npz"))
        except Exception:  # noqa: BLE001 - unreadable: recompute
            return None
        tr.meta = meta.get("meta", {})
        return tr

    def put(self, key: str, traj: Trajectory, kind: str = "") -> None:
        traj.save(self._p(key, ".npz"))
        atomic_write_text(self._p(key, ".json"), json.dumps(json_ready({"kind": kind, "status": traj.status,
                                                                         "meta": traj.meta})) + "\n")


# ========================================================================================== context
def _stderr(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


@dataclass
class Context:
    """Shared state of one ``cpgwalk robustness`` run.

    Attributes
    ----------
    out : output folder; holds ``cells.jsonl``, ``baselines/``, ``traces/`` and one folder per experiment
    protocol : the :class:`~cpgwalk.experiments.protocol.Protocol`
    runner : where jobs run (:class:`~cpgwalk.experiments.runner.Runner`)
    figures : draw the PNGs
    mode_kphi : K_phi per phase-reset mode given on the command line (``--mode-kphi``; modes not listed keep the
        config's value for that mode)
    log : one-line progress messages (stderr by default)
    reset_phases : ``config`` (use the config's phi_off / phi_contact) or ``calibrate`` (App. A.2 for the gait
        under test: a walk without reset at the mode's K_phi; see :meth:`ensure_calibrations`)
    calibrate_s, calibrate_transient_s : length of that walk and the transient skipped [s] (our choice: 10 and 3)
    choice : ``{config label: {mode: {"K_phi": value, "kphi_source": text}}}`` (filled by the K_phi set-up)
    """

    out: Path
    protocol: Protocol
    runner: Runner
    figures: bool = True
    mode_kphi: dict[str, float] = field(default_factory=dict)
    log: Callable[[str], None] = _stderr
    reset_phases: str = "config"
    calibrate_s: float = 10.0
    calibrate_transient_s: float = 3.0
    choice: dict[str, dict[str, dict]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.out = Path(self.out)
        self.cache = CellCache(self.out / "cells.jsonl")
        self.baseline_store = BaselineStore(self.out / "baselines")
        self.traces = TraceStore(self.out / "traces")
        self._baselines: dict[str, Baseline] = {}
        self._calibrations: dict[str, dict] = {}

    def folder(self, name: str) -> Path:
        p = self.out / name
        p.mkdir(parents=True, exist_ok=True)
        return p

    def kphi_of(self, entry: ConfigEntry | Config, mode: str) -> tuple[float, str]:
        """(K_phi [rad/s], how it was chosen) of ``mode`` for a config: the set-up's choice (``--kphi tune``), else
        ``--mode-kphi``, else the config's value for that mode."""
        cfg, label = (entry.config, entry.label) if isinstance(entry, ConfigEntry) else (entry, None)
        ch = self.choice.get(label, {}).get(mode) if label is not None else None
        if ch:
            return float(ch["K_phi"]), str(ch["kphi_source"])
        if mode in self.mode_kphi:
            return float(self.mode_kphi[mode]), "--mode-kphi"
        src = "config (per mode)" if cfg.nervous.k_phi_per_mode else "config (one value for every mode)"
        return cfg.nervous.k_phi_for(mode), src

    def _uncalibrated(self, entry: ConfigEntry | Config, mode: str, K_phi: float | None) -> Config:
        cfg = entry.config if isinstance(entry, ConfigEntry) else entry
        return base_config(cfg, mode, K_phi if K_phi is not None else self.kphi_of(entry, mode)[0])

    def calibration_key(self, base: Config) -> str:
        """Cache key of the App. A.2 calibration walk of a base config (mode none, same K_phi)."""
        walk = base_config(base, "none", base.nervous.k_phi)
        return cell_key("calibration", physics_dict(walk), {}, {"seconds": self.calibrate_s,
                                                                 "transient_s": self.calibrate_transient_s})

    def ensure_calibrations(self, items: Sequence[tuple[ConfigEntry | Config, str, float | None]]) -> None:
        """Compute (in parallel, cached as cells) the calibrations the bases of ``(entry, mode, K_phi)`` need."""
        if self.reset_phases != "calibrate":
            return
        todo: dict[str, Config] = {}
        for entry, mode, k in items:
            if mode == "none":
                continue
            b = self._uncalibrated(entry, mode, k)
            key = self.calibration_key(b)
            if key not in self._calibrations:
                todo.setdefault(key, base_config(b, "none", b.nervous.k_phi))
        if not todo:
            return
        jobs = [(c, self.calibrate_s, self.calibrate_transient_s) for c in todo.values()]
        res, _ = self.runner.map_cached(run_calibration, jobs, list(todo), self.cache, kind="calibration",
                                        desc="reset calibration (App. A.2)")
        for key, r in zip(todo, res, strict=True):
            if r is not None:
                self._calibrations[key] = r

    def calibration(self, entry: ConfigEntry | Config, mode: str, K_phi: float | None = None) -> dict | None:
        """The calibration result used for ``mode`` (None: not calibrating, mode none, or not computed)."""
        if self.reset_phases != "calibrate" or mode == "none":
            return None
        return self._calibrations.get(self.calibration_key(self._uncalibrated(entry, mode, K_phi)))

    def base(self, entry: ConfigEntry | Config, mode: str, K_phi: float | None = None) -> Config:
        """The base config of ``mode``: K_phi explicit, else :meth:`kphi_of`; with ``reset_phases = calibrate``
        the phases of its App. A.2 calibration (kept from the config if the calibration failed)."""
        b = self._uncalibrated(entry, mode, K_phi)
        if self.reset_phases == "calibrate" and mode != "none":
            key = self.calibration_key(b)
            if key not in self._calibrations:
                self.ensure_calibrations([(entry, mode, K_phi)])
            cal = self._calibrations.get(key)
            if cal and cal.get("ok"):
                b = replace(b, **{"nervous.phase_reset.phi_off_rad": cal["phi_off_rad"],
                                  "nervous.phase_reset.phi_contact_rad": cal["phi_contact_rad"]})
        return b

    def baseline_key(self, base: Config, replicate: Replicate | None = None) -> str:
        return cell_key("baseline", physics_dict(base), self.protocol.baseline_key(),
                        replicate.key() if replicate is not None else {})

    def baselines(self, bases: Sequence[Config], replicate: Replicate | None = None) -> list[Baseline]:
        """The baseline of each base config (of one seed replicate, default nominal): from memory, from
        ``baselines/`` or computed (in parallel)."""
        rep = replicate if replicate is not None and not replicate.nominal else None
        keys = [self.baseline_key(b, rep) for b in bases]
        missing: dict[str, Config] = {}
        for k, b in zip(keys, bases, strict=True):
            if k in self._baselines or k in missing:
                continue
            got = self.baseline_store.get(k)
            if got is not None:
                self._baselines[k] = got
            else:
                missing[k] = b
        if missing:
            self.log(f"warm-up of {len(missing)} base config(s) ({self.protocol.warmup_s:g} s each)")
            res = self.runner.map(compute_baseline, [(b, self.protocol, rep) for b in missing.values()],
                                  desc="warm-up")
            for k, bl in zip(missing, res, strict=True):
                self.baseline_store.put(k, bl)
                self._baselines[k] = bl
        return [self._baselines[k] for k in keys]

    def trace_key(self, cfg: Config, seconds: float, from_baseline: bool, decimate_s: float) -> str:
        return cell_key("trace", physics_dict(cfg), self.protocol.key(),
                        {"seconds": seconds, "from": "baseline" if from_baseline else "start",
                         "decimate_s": decimate_s})

    def run_traces(self, jobs: Sequence[TraceJob], desc: str = "traces") -> tuple[list[Trajectory | None], MapStats]:
        """Recorded runs, reused from ``traces/`` when present (the budget of new cells applies)."""
        keys = [self.trace_key(j.config, j.seconds, j.baseline is not None, j.decimate_s) for j in jobs]
        jobs = [TraceJob(j.config, j.seconds, None if j.baseline is None else j.baseline.light(), j.decimate_s,
                         self.protocol.fall_check) for j in jobs]
        return self.runner.map_cached(run_trace, jobs, keys, self.traces, kind="trace", desc=desc)


# ============================================================================================= files
json_ready = json_safe  # one implementation: cpgwalk.config.json_safe


def _cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return "" if not math.isfinite(v) else repr(round(v, 9))
    return str(v)


def write_csv(path: str | Path, rows: Sequence[dict], columns: Sequence[str]) -> Path:
    """A tidy CSV (one row per observation), written atomically; missing/NaN values are empty."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in columns])
    atomic_write_text(path, buf.getvalue())
    return Path(path)


def read_csv(path: str | Path) -> list[dict[str, str]]:
    """Rows of a CSV written by :func:`write_csv` (values as strings)."""
    import csv

    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def write_summary(folder: Path, summary: dict) -> None:
    atomic_write_text(folder / "summary.json", json.dumps(json_ready(summary), indent=2) + "\n")
