"""Run one or all experiments on one or more parameter sets (the library behind ``cpgwalk robustness``).

Example
-------
>>> from cpgwalk.experiments.run import Settings, run_experiments
>>> s = Settings(grid="tiny", window_s=2.0, early_s=1.0, warmup_s=1.0, overrides={"integrator.dt_s": 5e-4})
>>> summary = run_experiments(["configs/paper.yaml"], "grid", "/tmp/rob", s)  # doctest: +SKIP
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import json
import os
import shlex
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

from ..config import RESET_MODES, load_config
from ..io import atomic_write_text
from ..params import PARAM_BY_NAME, paper_k_phi
from . import EXPERIMENTS
from .cache import code_digest
from .context import ConfigEntry, Context, json_ready
from .grid import GridSpec, WidenSpec
from .protocol import Noise, Protocol, replicates
from .runner import Runner
from .spec import SpecError, parse_mode_map, parse_spec, parse_values
from .stats import INTERVAL_METHODS
from .sweep import DEFAULT_KPHI
from .thresholds import DEFAULT_BISECT, parse_bisect

__all__ = ["EXPERIMENTS", "ALIASES", "Settings", "resolve_experiment", "load_entries", "run_experiments",
           "PAPER_MODE_KPHI"]

ALIASES: dict[str, str] = {"fig6": "posture", "fig7": "grid", "fig8": "recovery", "fig9": "kphi",
                           "mass": "thresholds", "slope": "thresholds"}
PAPER_MODE_KPHI: dict[str, float] = {m: k for m, k in paper_k_phi().items() if m != "none"}
"""App. A.1: the K_phi the paper used per mode (``--mode-kphi paper``; from configs/paper.yaml, the parameter
registry :func:`cpgwalk.params.paper_k_phi`)."""
DEFAULT_NOISE = "start=0.005; timing=2.5; impulse=0.05"
"""Perturbations of the seed replicates (our choice; :class:`~cpgwalk.experiments.protocol.Noise`)."""
TUNE_KPHI = "0.5,1.0,1.7,2.0,3.0,4.0,5.0"
"""K_phi values of ``--kphi tune`` [rad/s] (our choice: around the paper's 1.7 / 2.0 / 4.0)."""
TUNE_GRID = "coarse"
"""Grid of ``--kphi tune`` unless ``--kphi-grid`` is given (our choice, for the wall-time budget)."""


def parse_noise(text: str) -> Noise:
    """``"start=0.005; timing=2.5; impulse=0.05"`` -> :class:`Noise` (keys optional; each a single number)."""
    parts = parse_spec(text, ("start", "timing", "impulse"), "--noise")
    vals = {k: parse_values(v, f"--noise {k}")[0] for k, v in parts.items()}
    return Noise(start=vals.get("start", 0.005), timing_pct=vals.get("timing", 2.5),
                 impulse_rel=vals.get("impulse", 0.05))


def resolve_experiment(name: str) -> str:
    """The canonical experiment name; :class:`SpecError` naming the allowed names otherwise."""
    n = ALIASES.get(name, name)
    if n not in EXPERIMENTS:
        raise SpecError(f"--experiment {name!r}: unknown experiment; allowed are {', '.join(EXPERIMENTS)} "
                        f"(aliases {', '.join(f'{a}={b}' for a, b in ALIASES.items())})")
    return n


@dataclass
class Settings:
    """All options of a run (the CLI's flags); validated by :meth:`resolve`."""

    modes: Sequence[str] = RESET_MODES
    grid: str = "paper"
    kphi_grid: str | None = None  # default: the same grid (Fig. 9), "coarse" for --kphi tune
    kphi_values: str | None = None  # default: DEFAULT_KPHI (Fig. 9), TUNE_KPHI (--kphi tune)
    kphi: str = "config"  # config: each mode's K_phi from the config; tune: each mode's most robust on the grid
    reset_phases: str = "calibrate"  # calibrate (App. A.2 for the gait under test) | config
    calibrate_s: float = 10.0
    seeds: int = 3
    seed: int = 0
    noise: str = DEFAULT_NOISE
    widen: str = "auto"  # auto | off
    widen_target: float = 1.0 / 3.0
    widen_factor: float = 1.5
    interval: str = "wilson"
    resets_on_s: float = 0.0
    pushes: str = "2@0,-2@15,7@15,-7@10"
    bisect: str = DEFAULT_BISECT
    window_s: float = 10.0
    early_s: float | None = None  # default: window_s / 2
    warmup_s: float = 5.0
    leg: str = "right"
    require_steady: bool = True
    mode_kphi: str | dict[str, float] | None = None
    overrides: dict[str, Any] = field(default_factory=dict)
    workers: int | None = None
    scheduler: str | None = None
    max_cells: int | None = None
    figures: bool = True
    progress: bool = False
    quiet: bool = False

    def resolve(self) -> dict[str, Any]:
        """Parse and check every spec; raises :class:`SpecError` naming the bad value."""
        modes = [m.strip() for m in (self.modes.split(",") if isinstance(self.modes, str) else self.modes)]
        bad = [m for m in modes if m not in RESET_MODES]
        if bad or not modes:
            raise SpecError(f"--modes {','.join(modes)!r}: allowed modes are {', '.join(RESET_MODES)}")
        early = self.window_s / 2.0 if self.early_s is None else self.early_s
        if self.leg not in ("right", "left"):
            raise SpecError(f"--leg {self.leg!r}: allowed values are right, left")
        if self.kphi not in ("config", "tune"):
            raise SpecError(f"--kphi {self.kphi!r}: allowed values are config, tune (the K_phi list of the sweep is "
                            f"--kphi-values)")
        if self.reset_phases not in ("calibrate", "config"):
            raise SpecError(f"--reset-phases {self.reset_phases!r}: allowed values are calibrate, config")
        if self.widen not in ("auto", "off"):
            raise SpecError(f"--widen {self.widen!r}: allowed values are auto, off")
        if self.interval not in INTERVAL_METHODS:
            raise SpecError(f"--interval {self.interval!r}: allowed values are {', '.join(INTERVAL_METHODS)}")
        if not (isinstance(self.calibrate_s, (int, float)) and 4.0 <= self.calibrate_s <= 600.0):
            raise SpecError(f"--calibrate-seconds {self.calibrate_s!r}: allowed range is [4, 600] s")
        protocol = Protocol(warmup_s=self.warmup_s, window_s=self.window_s, early_s=early,
                            leg=("right", "left").index(self.leg), require_steady=self.require_steady,
                            resets_on_s=self.resets_on_s)
        grid = GridSpec.parse(self.grid, protocol.push_duration_s)
        tune = self.kphi == "tune"
        kgrid_text = self.kphi_grid or (TUNE_GRID if tune else None)
        kgrid = GridSpec.parse(kgrid_text, protocol.push_duration_s) if kgrid_text else grid
        kphi_text = self.kphi_values or (TUNE_KPHI if tune else DEFAULT_KPHI)
        kphi = parse_values(kphi_text, "--kphi-values")
        lim = PARAM_BY_NAME["K_phi"]
        if any(k < lim.lo or k > lim.hi for k in kphi):
            raise SpecError(f"--kphi-values {kphi_text!r}: allowed range is [{lim.lo:g}, {lim.hi:g}] {lim.unit}")
        if tune and self.mode_kphi not in (None, "", "config"):
            raise SpecError("--kphi tune and --mode-kphi exclude each other (tune chooses every mode's K_phi)")
        reps = replicates(self.seeds, self.seed, parse_noise(self.noise))
        widen = WidenSpec(self.widen == "auto", self.widen_target, self.widen_factor)
        from .spec import parse_pushes

        parse_pushes(self.pushes)
        bisect = parse_bisect(self.bisect)
        if isinstance(self.mode_kphi, dict):
            mk = dict(self.mode_kphi)
        elif self.mode_kphi in (None, "", "config"):
            mk = {}
        elif self.mode_kphi == "paper":
            mk = dict(PAPER_MODE_KPHI)
        else:
            mk = parse_mode_map(self.mode_kphi, RESET_MODES)
        if self.workers is not None and self.workers < 1:
            raise SpecError(f"--workers {self.workers}: must be >= 1")
        if self.max_cells is not None and self.max_cells < 0:
            raise SpecError(f"--max-cells {self.max_cells}: must be >= 0")
        return {"modes": modes, "protocol": protocol, "grid": grid, "kphi_grid": kgrid, "kphi": kphi,
                "bisect": bisect, "mode_kphi": mk, "replicates": reps, "widen": widen}


def load_entries(paths: Sequence[str | os.PathLike], overrides: dict[str, Any] | None = None) -> list[ConfigEntry]:
    """Load the configs (with the same overrides); labels are the config names made unique."""
    if not paths:
        raise SpecError("give at least one CONFIG")
    entries, used = [], set()
    for p in paths:
        cfg = load_config(p, overrides or {})
        label = cfg.name
        if label in used:
            label = Path(p).stem
        k = 2
        base = label
        while label in used:
            label = f"{base}-{k}"
            k += 1
        used.add(label)
        entries.append(ConfigEntry(label, str(p), cfg))
    return entries


def run_experiments(configs: Sequence[str | os.PathLike], experiment: str, out: str | os.PathLike,
                    settings: Settings | None = None, runner: Runner | None = None,
                    log: Callable[[str], None] | None = None, command: str | None = None) -> dict[str, Any]:
    """Run ``experiment`` (see :data:`EXPERIMENTS`) on ``configs``, writing into ``out``.

    Parameters
    ----------
    configs : YAML paths (or mappings accepted by :func:`cpgwalk.config.load_config`)
    experiment : name or alias
    out : output folder (created); holds the cell cache, so a re-run continues where the last one stopped
    settings : the options (defaults: the paper's protocol and grid)
    runner : an existing :class:`Runner` (default: one from ``settings.workers`` / ``settings.scheduler``)

    Returns
    -------
    ``{"experiments": {name: summary}, "stats": {...}, "report": path or None}``

    Raises
    ------
    SpecError, ConfigError
        Before anything is written, for a bad experiment name, spec or config.
    """
    settings = settings or Settings()
    name = resolve_experiment(experiment)
    r = settings.resolve()
    entries = load_entries(configs, settings.overrides) if name != "report" else []
    out = Path(out)
    log = log or ((lambda m: None) if settings.quiet else (lambda m: print(m, file=sys.stderr, flush=True)))
    t0 = time.perf_counter()
    started = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    out.mkdir(parents=True, exist_ok=True)
    if name == "report":
        from .report import build_report

        return {"experiments": {}, "stats": {}, "report": str(build_report(out))}

    own = runner is None
    runner = runner or Runner(settings.workers, settings.scheduler, progress=settings.progress,
                              max_new=settings.max_cells)
    ctx = Context(out, r["protocol"], runner, figures=settings.figures, mode_kphi=r["mode_kphi"], log=log,
                  reset_phases=settings.reset_phases, calibrate_s=settings.calibrate_s)
    if ctx.cache.torn_lines:
        log(f"cell cache: skipped {ctx.cache.torn_lines} incomplete line(s) of an interrupted run")
    todo = ["posture", "grid", "recovery", "kphi", "thresholds"] if name == "all" else [name]
    results: dict[str, Any] = {}
    run_info = {
        "command": command or " ".join(shlex.quote(a) for a in sys.argv),
        "experiment": name, "started": started, "version": _version(), "code_digest": code_digest(),
        "configs": [{"label": e.label, "path": e.path, "dt_s": e.config.integrator.dt_s,
                     "K_phi": e.config.nervous.k_phi_table() if e.config.nervous.k_phi_per_mode
                     else e.config.nervous.k_phi, "mode": e.config.nervous.phase_reset.mode} for e in entries],
        "overrides": settings.overrides, "modes": r["modes"], "grid": r["grid"].describe(),
        "grid_spec": settings.grid, "protocol": dataclasses.asdict(r["protocol"]), "mode_kphi": r["mode_kphi"],
        "kphi": settings.kphi, "reset_phases": settings.reset_phases, "seeds": settings.seeds, "seed": settings.seed,
        "noise": dataclasses.asdict(r["replicates"][0].noise), "widen": dataclasses.asdict(r["widen"]),
        "interval": settings.interval,
    }
    try:
        from .setup import run_setup

        needed = set(r["modes"]) if name == "grid" else set()
        if name in ("all", "recovery", "kphi", "thresholds"):
            needed |= {"none", "both"}
        if name in ("all", "posture"):
            needed |= {e.config.nervous.phase_reset.mode for e in entries}
        if name == "all":
            needed |= set(r["modes"])
        log("== setup (K_phi and reset phases per mode)")
        results["setup"] = run_setup(ctx, entries, [m for m in RESET_MODES if m in needed], settings.kphi,
                                     r["kphi_grid"], r["kphi"])
        for exp in todo:
            log(f"== {exp}")
            if exp == "posture":
                from .posture import run_posture

                results[exp] = run_posture(ctx, entries)
            elif exp == "grid":
                from .grid import run_grid

                results[exp] = run_grid(ctx, entries, r["grid"], r["modes"], r["replicates"], r["widen"],
                                        settings.interval)
            elif exp == "recovery":
                from .recovery import run_recovery

                results[exp] = run_recovery(ctx, entries, settings.pushes)
            elif exp == "kphi":
                from .sweep import run_kphi_sweep

                results[exp] = run_kphi_sweep(ctx, entries, r["kphi_grid"], r["kphi"])
            elif exp == "thresholds":
                from .thresholds import run_thresholds

                results[exp] = run_thresholds(ctx, entries, r["bisect"], r["replicates"])
    except BaseException:
        if own:
            runner.close(cancel=True)  # an interrupt: stop the workers, keep what the cache holds
        raise
    if own:
        runner.close()
    st = runner.stats
    run_info.update(finished=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                    wall_s=time.perf_counter() - t0,
                    stats={"total": st.total, "cached": st.cached, "computed": st.computed, "pending": st.pending})
    _merge_run_json(out, run_info, name)
    from .report import build_report  # every run rebuilds the report from all that ``out`` holds

    report = str(build_report(out))
    log(f"report: {report}")
    return {"experiments": results, "stats": run_info["stats"], "report": report, "wall_s": run_info["wall_s"]}


def _merge_run_json(out: Path, info: dict, name: str) -> None:
    """``run.json``: the last run's info, plus the history of runs (one entry each)."""
    p = out / "run.json"
    history = []
    if p.exists():
        try:
            history = json.loads(p.read_text()).get("history", [])
        except (json.JSONDecodeError, AttributeError):
            history = []
    history.append({k: info[k] for k in ("command", "experiment", "started", "finished", "wall_s", "stats")})
    atomic_write_text(p, json.dumps(json_ready({**info, "history": history}), indent=2) + "\n")


def _version() -> str:
    try:
        from .. import __version__

        return __version__
    except ImportError:  # pragma: no cover
        return "?"

