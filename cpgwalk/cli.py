"""The ``cpgwalk`` command line.

Subcommands
-----------
``cpgwalk simulate CONFIG [--seconds S] [--phase-reset none|off|contact|both] [--out DIR] [--set key=value ...]
[--transient S] [--no-plots] [--save-state FILE] [--quiet]``
    Run one rollout and write into DIR (default ``runs/<config name>-<reset mode>``): ``trajectory.npz``,
    ``summary.json``, ``config.resolved.yaml`` and the Fig. 5 PNGs (:func:`cpgwalk.plots.fig5`). Every file is
    written atomically. A bad config or ``--set`` prints one line (the :class:`~cpgwalk.config.ConfigError`
    message) to stderr and exits with code 2 before anything is written.

Plugins
-------
Other packages add subcommands: each module in :data:`PLUGINS` that can be imported and has
``register(subparsers)`` is called with the argparse subparsers object. A plugin adds its parser with
``subparsers.add_parser(...)`` and sets ``set_defaults(func=handler)``; ``handler(args)`` returns the exit code
(``None`` means 0). A plugin module that does not exist is skipped silently; any other import error propagates.

``main(argv)`` returns the exit code instead of raising :class:`SystemExit` (also for argparse errors), so it
can be called in-process.
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Sequence

import yaml

PLUGINS: tuple[str, ...] = ("optimize.cli", "cpgwalk.experiments.cli")

EXIT_OK = 0
EXIT_FAILED = 1
EXIT_USAGE = 2

SUMMARY_KEYS = ("status", "time_walked_s", "distance_m", "mean_speed_mps", "gait_cycle_s", "gait_cycle_std_s",
                "stance_fraction")


class UsageError(Exception):
    """A command-line value that is not acceptable (exit code 2)."""


# ============================================================================================ helpers
def parse_set(items: Sequence[str] | None) -> dict[str, Any]:
    """``["a.b=1.5", "c=[1, 2]"]`` -> ``{"a.b": 1.5, "c": [1, 2]}``; values are parsed as YAML scalars/lists."""
    from . import config as C

    loader = getattr(C, "_Loader", yaml.SafeLoader)
    out: dict[str, Any] = {}
    for item in items or ():
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise UsageError(f"--set {item!r}: expected key=value, e.g. --set nervous.K_phi=2.0")
        try:
            out[key] = yaml.load(text, Loader=loader) if text.strip() else None
        except yaml.YAMLError as exc:
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else "parse error"
            raise UsageError(f"--set {key}: value {text!r} is not valid YAML ({first})") from None
    return out


def _error(msg: str) -> int:
    print(f"cpgwalk: error: {msg}", file=sys.stderr)
    return EXIT_USAGE


def _fmt(v: Any, spec: str, unit: str = "") -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    return f"{v:{spec}}{unit}"


# =========================================================================================== simulate
def _add_simulate(sub) -> None:
    from .config import RESET_MODES

    p = sub.add_parser("simulate", help="run one rollout, write trajectory, summary, resolved config and Fig. 5",
                       description="Run one rollout of a config and write trajectory.npz, summary.json, "
                                   "config.resolved.yaml and the Fig. 5 PNGs into the output folder.")
    p.add_argument("config", help="YAML config, e.g. configs/paper.yaml")
    p.add_argument("--seconds", type=float, default=None, metavar="S",
                   help="simulated time [s] (default: scenario.duration_s of the config)")
    p.add_argument("--phase-reset", choices=RESET_MODES, default=None,
                   help="override nervous.phase_reset.mode")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="output folder (default: runs/<config name>-<reset mode>)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value by dotted key, value parsed as YAML "
                        "(e.g. --set nervous.K_phi=2.0); repeatable")
    p.add_argument("--transient", type=float, default=1.0, metavar="S",
                   help="cycles starting earlier than this are left out of the cycle measures and plots "
                        "[s] (default 1.0)")
    p.add_argument("--no-plots", action="store_true", help="do not draw the Fig. 5 PNGs")
    p.add_argument("--save-state", type=Path, default=None, metavar="FILE",
                   help="also save the final simulator state (.npz; usable as scenario.initial_state)")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary on stdout")
    p.set_defaults(func=cmd_simulate)


def cmd_simulate(args: argparse.Namespace) -> int:
    from . import __version__
    from .config import ConfigError, atomic_write_text, dump_config, json_safe, load_config
    from .measures import summarize
    from .sim.simulator import Simulator

    # ---- everything that can be wrong with the input is checked before anything is written
    try:
        overrides = parse_set(args.overrides)
    except UsageError as exc:
        return _error(str(exc))
    if args.phase_reset is not None:
        overrides["nervous.phase_reset.mode"] = args.phase_reset
    for name, val in (("--seconds", args.seconds), ("--transient", args.transient)):
        if val is not None and not (math.isfinite(val) and val >= 0):
            return _error(f"{name} = {val}: must be a finite number >= 0")
    if args.seconds is not None and args.seconds <= 0:
        return _error(f"--seconds = {args.seconds}: must be > 0")
    try:
        cfg = load_config(args.config, overrides)
        sim = Simulator(cfg)
    except ConfigError as exc:
        return _error(str(exc))
    except (FileNotFoundError, ValueError) as exc:  # e.g. a saved initial state that cannot be read
        return _error(str(exc))

    mode = cfg.nervous.phase_reset.mode
    out = args.out if args.out is not None else Path("runs") / f"{cfg.name}-{mode}"
    seconds = cfg.scenario.duration_s if args.seconds is None else float(args.seconds)

    # ---- run
    t_wall = time.perf_counter()
    traj = sim.rollout(seconds, progress=not args.quiet)
    wall = time.perf_counter() - t_wall
    sim_s = traj.end_time - traj.start_time

    # ---- outputs
    out.mkdir(parents=True, exist_ok=True)
    traj.save(out / "trajectory.npz")
    dump_config(cfg, out / "config.resolved.yaml",
                header=f"cpgwalk {__version__}: resolved config of {args.config}"
                       + (f"\noverrides: {json.dumps(json_safe(overrides), default=str)}" if overrides else ""))
    if args.save_state is not None:
        sim.get_state().save(args.save_state)

    from .plots import gait_cycles, mean_joint_cycle, rms_vs_winter

    cyc = gait_cycles(traj, args.transient, 0)
    rms = rms_vs_winter(mean_joint_cycle(traj, cycles=cyc))
    summary = summarize(traj, transient_s=args.transient)
    summary.update({
        "rms_vs_winter_rad": rms,
        "rms_vs_winter_cycles": {"n": cyc.n, "includes_transient": cyc.includes_transient,
                                 "leg": "right", "reference": "Winter App. A"},
        "config": cfg.name,
        "config_path": str(args.config),
        "overrides": overrides,
        "phase_reset": mode,
        "dt_s": cfg.integrator.dt_s,
        "record_dt_s": cfg.integrator.record_dt_s,
        "seconds_requested": seconds,
        "transient_s": args.transient,
        "wall_time_s": wall,
        "real_time_factor": sim_s / wall if wall > 0 else None,
        "cpgwalk_version": __version__,
    })

    rc = EXIT_OK
    plots: list[str] = []
    if not args.no_plots:
        from .plots import fig5

        try:
            plots = [p.name for p in fig5(traj, sim.P, out, transient_s=args.transient)]
        except Exception as exc:  # the run's data are still written; the failure is reported, not hidden
            print(f"cpgwalk: warning: plotting failed: {type(exc).__name__}: {exc}", file=sys.stderr)
            summary["plot_error"] = f"{type(exc).__name__}: {exc}"
            rc = EXIT_FAILED
    summary["plots"] = plots
    atomic_write_text(out / "summary.json", json.dumps(json_safe(summary), indent=2, default=str) + "\n")

    if not args.quiet:
        _print_summary(summary, out)
    return rc


def _print_summary(s: dict, out: Path) -> None:
    rms = s["rms_vs_winter_rad"]
    lines = [
        f"{s['config']} (phase reset: {s['phase_reset']}): {s['status']} after {s['time_walked_s']:.2f} s, "
        f"{_fmt(s['distance_m'], '.2f', ' m')} at {_fmt(s['mean_speed_mps'], '.2f', ' m/s')}",
        f"  gait cycle {_fmt(s['gait_cycle_s'], '.3f', ' s')} (sd {_fmt(s['gait_cycle_std_s'], '.3f', ' s')}, "
        f"{s['n_cycles']} cycles), stance {_fmt(s['stance_fraction'], '.2f')}",
        f"  RMS vs Winter [rad]: hip {_fmt(rms['hip'], '.3f')}, knee {_fmt(rms['knee'], '.3f')}, "
        f"ankle {_fmt(rms['ankle'], '.3f')} ({s['rms_vs_winter_cycles']['n']} right cycles)",
        f"  wall {s['wall_time_s']:.1f} s, {_fmt(s['real_time_factor'], '.2f', 'x')} real time -> {out}",
    ]
    print("\n".join(lines))


# =============================================================================================== main
def _load_plugins(sub) -> None:
    for name in PLUGINS:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            missing = exc.name or ""
            if missing == name or name.startswith(missing + "."):
                continue  # the plugin (or its package) is not there yet
            raise
        reg = getattr(mod, "register", None)
        if callable(reg):
            reg(sub)


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = argparse.ArgumentParser(prog="cpgwalk", description="Aoi et al. (2010) CPG walking model.")
    parser.add_argument("--version", action="version", version=f"cpgwalk {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    _add_simulate(sub)
    _load_plugins(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); returns the exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse usage errors (2), --help / --version (0)
        return int(exc.code) if isinstance(exc.code, int) else (0 if exc.code is None else EXIT_USAGE)
    rc = args.func(args)
    return EXIT_OK if rc is None else int(rc)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
