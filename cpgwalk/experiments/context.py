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

from ..config import Config, atomic_write_text, json_safe
from ..sim.simulator import Simulator
from ..sim.trajectory import Trajectory
from .cache import BaselineStore, CellCache, cell_key
from .protocol import Baseline, Protocol, base_config, branch_simulator, disable_fall_check, physics_dict, warm_up
from .runner import MapStats, Runner

__all__ = ["ConfigEntry", "Context", "TraceStore", "TraceJob", "run_trace", "compute_baseline", "write_csv",
           "read_csv", "write_summary", "decimate", "json_ready"]


@dataclass(frozen=True)
class ConfigEntry:
    """One parameter set under comparison: a unique label (the config name), its path and the config."""

    label: str
    path: str
    config: Config


# ============================================================================================ jobs
def compute_baseline(job: tuple[Config, Protocol]) -> Baseline:
    """Job function: :func:`~cpgwalk.experiments.protocol.warm_up` of ``(base config, protocol)``."""
    cfg, protocol = job
    return warm_up(cfg, protocol)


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
    mode_kphi : K_phi per phase-reset mode (modes not listed keep the config's value)
    log : one-line progress messages (stderr by default)
    """

    out: Path
    protocol: Protocol
    runner: Runner
    figures: bool = True
    mode_kphi: dict[str, float] = field(default_factory=dict)
    log: Callable[[str], None] = _stderr

    def __post_init__(self) -> None:
        self.out = Path(self.out)
        self.cache = CellCache(self.out / "cells.jsonl")
        self.baseline_store = BaselineStore(self.out / "baselines")
        self.traces = TraceStore(self.out / "traces")
        self._baselines: dict[str, Baseline] = {}

    def folder(self, name: str) -> Path:
        p = self.out / name
        p.mkdir(parents=True, exist_ok=True)
        return p

    def base(self, cfg: Config, mode: str, K_phi: float | None = None) -> Config:
        """The base config of ``mode`` (K_phi: explicit, else ``mode_kphi``, else the config's)."""
        return base_config(cfg, mode, K_phi if K_phi is not None else self.mode_kphi.get(mode))

    def baseline_key(self, base: Config) -> str:
        return cell_key("baseline", physics_dict(base), self.protocol.baseline_key(), {})

    def baselines(self, bases: Sequence[Config]) -> list[Baseline]:
        """The baseline of each base config: from memory, from ``baselines/`` or computed (in parallel)."""
        keys = [self.baseline_key(b) for b in bases]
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
            res = self.runner.map(compute_baseline, [(b, self.protocol) for b in missing.values()], desc="warm-up")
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
