"""The ``cpgwalk`` command line.

Subcommands
-----------
``cpgwalk simulate CONFIG [--seconds S] [--phase-reset none|off|contact|both] [--out DIR] [--set key=value ...]
[--transient S] [--no-plots] [--save-state FILE] [--quiet]``
    Run one rollout and write into DIR (default ``runs/<config name>-<reset mode>``): ``trajectory.npz``,
    ``summary.json``, ``config.resolved.yaml`` and the Fig. 5 PNGs (:func:`cpgwalk.plots.fig5`). Every file is
    written atomically. A bad config or ``--set`` prints one line (the :class:`~cpgwalk.config.ConfigError`
    message) to stderr and exits with code 2 before anything is written; so does a saved initial state that is
    unreadable or malformed, an output folder or ``--save-state`` path that cannot be written, and a ``--seconds``
    shorter than one integration step or longer than the recorder holds (:mod:`cpgwalk.validate`). The files
    are collected in a hidden staging folder and moved into DIR at the end, ``summary.json`` last, so a failed
    or interrupted run leaves no partial run folder. CONFIG is a file or the name of a
    shipped config (``tuned``, ``paper``; see ``cpgwalk configs``). ``--view`` also writes the interactive
    viewer page ``viewer.html`` (:mod:`cpgwalk.viewer`) beside the PNGs.

``cpgwalk configs [--paths]``
    List the shipped configs (names usable wherever a config file is asked for) with a one-line description.

``cpgwalk view RUN_DIR [--out FILE] [--open] [--max-frames N] [--max-rate HZ]``
    Write one self-contained HTML page (default ``RUN_DIR/viewer.html``) with the animated stick figure and
    linked traces of a run folder written by ``cpgwalk simulate``. A missing or unreadable run folder prints one
    line and exits with code 2; nothing is written.

Plugins
-------
Subcommands beyond these three are found through the entry-point group :data:`ENTRY_POINT_GROUP`
(``cpgwalk.commands``): each entry point names a ``register(subparsers)`` function, called with the argparse
subparsers object (this package declares ``tune``/``calibrate-reset`` in ``optimize.cli`` and ``robustness`` in
``cpgwalk.experiments.cli`` in ``pyproject.toml``; another package adds its own the same way). A plugin adds its
parser with ``subparsers.add_parser(...)`` and sets ``set_defaults(func=handler)``; ``handler(args)`` returns the
exit code (``None`` means 0). A plugin whose import fails raises (a broken plugin is never hidden).

Ctrl-C in any command prints one line and returns 130 (a command that can be resumed says how).

``main(argv)`` returns the exit code instead of raising :class:`SystemExit` (also for argparse errors), so it
can be called in-process. Handlers find the command line as typed (``["cpgwalk", *argv]``) in ``args.argv``; the
run records (``run.json`` of ``tune`` and ``robustness``, the header of a calibrated config) store it as it is.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Sequence

import yaml

ENTRY_POINT_GROUP = "cpgwalk.commands"
"""The entry-point group of CLI plugins (``[project.entry-points."cpgwalk.commands"]`` in ``pyproject.toml``)."""

EXIT_OK = 0
EXIT_FAILED = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130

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
    p.add_argument("config", help="YAML config file or shipped config name, e.g. tuned, paper or my.yaml "
                                  "(`cpgwalk configs` lists the shipped ones)")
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
    p.add_argument("--view", action="store_true",
                   help="also write the interactive viewer page viewer.html (see `cpgwalk view`)")
    p.add_argument("--fast", action="store_true",
                   help="integrate at integrator.fast_dt_s (default 0.25 ms, from bench/fidelity.py) instead of "
                        "integrator.dt_s; recorded in summary.json")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary on stdout")
    p.set_defaults(func=cmd_simulate)


def cmd_simulate(args: argparse.Namespace) -> int:
    """``cpgwalk simulate``: check every input, run, then write the outputs; returns the exit code.

    Every input (config, overrides, saved initial state, ``--seconds`` against the recorder's limit, the output
    folder and ``--save-state``) is checked before the rollout starts; a bad one prints one line and returns 2
    with nothing written. The outputs are written into a hidden staging folder inside the output folder and
    moved into place at the end, ``summary.json`` last: an interrupted or failed write leaves no partial run.
    """
    from . import __version__, shipped
    from .config import ConfigError, dump_config, load_config
    from .io import json_safe
    from .measures import summarize
    from .sim.simulator import Simulator, check_rollout_size
    from .validate import check_out_dir, check_out_file, check_seconds, one_line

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
        if getattr(args, "fast", False):
            from .fast import fast_overrides

            overrides = fast_overrides(args.config, overrides)
        cfg = load_config(args.config, overrides)
    except ConfigError as exc:
        return _error(shipped.wrong_kind_message(args.config, "model") or one_line(exc))
    mode = cfg.nervous.phase_reset.mode
    out = args.out if args.out is not None else Path("runs") / f"{cfg.name}-{mode}"
    seconds = cfg.scenario.duration_s if args.seconds is None else float(args.seconds)
    try:
        check_out_dir(out, "--out")
        if args.save_state is not None:
            check_out_file(args.save_state, "--save-state")
        if args.seconds is not None:
            check_seconds(seconds, cfg.integrator.dt_s, "--seconds")
        check_rollout_size(cfg, seconds, "--seconds" if args.seconds is not None else "scenario.duration_s")
        sim = Simulator(cfg)  # reads and checks a saved scenario.initial_state
    except (ConfigError, FileNotFoundError, ValueError) as exc:
        return _error(one_line(exc))

    # ---- run (Ctrl-C here: nothing has been written)
    t_wall = time.perf_counter()
    traj = sim.rollout(seconds, progress=not args.quiet)
    wall = time.perf_counter() - t_wall
    sim_s = traj.end_time - traj.start_time
    state = sim.get_state() if args.save_state is not None else None
    if state is not None:
        try:
            state.check(f"--save-state {args.save_state}")
        except ValueError as exc:
            print(f"cpgwalk: warning: final state not saved: {one_line(exc)}", file=sys.stderr)
            state = None

    # ---- outputs: staged, then moved into place (summary.json last)
    from .plots import leg_cycles, mean_joint_cycle, rms_vs_winter, segment_rms_vs_winter

    cyc = leg_cycles(traj, args.transient, 0)
    mean_cycle = mean_joint_cycle(traj, cycles=cyc)
    rms = rms_vs_winter(mean_cycle)
    summary = summarize(traj, transient_s=args.transient)
    summary.update({
        "rms_vs_winter_rad": rms,
        "rms_segments_rad": segment_rms_vs_winter(mean_cycle),
        "rms_vs_winter_cycles": {"n": cyc.n, "includes_transient": cyc.includes_transient,
                                 "leg": "right", "reference": "Winter App. A"},
        "config": cfg.name,
        "config_path": str(args.config),
        "config_file": str(shipped.resolve(args.config).resolve()),
        "overrides": overrides,
        "phase_reset": mode,
        "dt_s": cfg.integrator.dt_s,
        "integration": _fast_info(cfg, getattr(args, "fast", False)),
        "record_dt_s": cfg.integrator.record_dt_s,
        "seconds_requested": seconds,
        "transient_s": args.transient,
        "wall_time_s": wall,
        "real_time_factor": sim_s / wall if wall > 0 else None,
        "cpgwalk_version": __version__,
    })

    rc = EXIT_OK if args.save_state is None or state is not None else EXIT_FAILED
    try:
        with _Staging(out) as stage:
            traj.save(stage.path / "trajectory.npz")
            dump_config(cfg, stage.path / "config.resolved.yaml",
                        header=f"cpgwalk {__version__}: resolved config of {args.config}"
                               + (f"\noverrides: {json.dumps(json_safe(overrides), default=str)}"
                                  if overrides else ""))
            plots: list[str] = []
            if not args.no_plots:
                from .plots import fig5

                try:
                    plots = [p.name for p in fig5(traj, sim.P, stage.path, transient_s=args.transient)]
                except Exception as exc:  # the run's data are still written; the failure is reported, not hidden
                    print(f"cpgwalk: warning: plotting failed: {type(exc).__name__}: {one_line(exc)}",
                          file=sys.stderr)
                    summary["plot_error"] = f"{type(exc).__name__}: {exc}"
                    rc = EXIT_FAILED
            summary["plots"] = plots
            if args.view:
                from .viewer import VIEW_FILE, Run, write_view

                try:
                    write_view(Run(traj, sim.P, cfg, json_safe(summary), str(out)), stage.path / VIEW_FILE)
                    summary["viewer"] = VIEW_FILE
                except Exception as exc:  # as for the plots: the data are written, the failure is reported
                    print(f"cpgwalk: warning: viewer page failed: {type(exc).__name__}: {one_line(exc)}",
                          file=sys.stderr)
                    summary["viewer_error"] = f"{type(exc).__name__}: {exc}"
                    rc = EXIT_FAILED
            (stage.path / "summary.json").write_text(json.dumps(json_safe(summary), indent=2, default=str) + "\n")
            stage.commit(state, args.save_state)
    except OSError as exc:
        return _error(f"writing the outputs to {out} failed, nothing kept: {type(exc).__name__}: {one_line(exc)}")

    if not args.quiet:
        _print_summary(summary, out)
    return rc


def _fast_info(cfg, fast: bool) -> dict:
    from .fast import fast_info

    return fast_info(cfg, fast)


class _Staging:
    """A hidden folder inside ``out`` that collects a run's files; :meth:`commit` moves them into ``out``.

    On leaving the ``with`` block without a commit (an error, Ctrl-C) the staging folder is removed, and so is
    ``out`` if this run created it and it is empty: nothing partial is left. The moves of :meth:`commit` run
    with Ctrl-C deferred, ``summary.json`` last (it marks a complete run folder).
    """

    LAST = "summary.json"

    def __init__(self, out: Path):
        self.out = Path(out)
        self.created: list[Path] = []
        self.path: Path = self.out
        self.done = False

    def __enter__(self) -> "_Staging":
        import tempfile

        from .validate import missing_folders

        self.created = missing_folders(self.out)  # innermost first
        self.out.mkdir(parents=True, exist_ok=True)
        self.path = Path(tempfile.mkdtemp(dir=self.out, prefix=".partial-"))
        return self

    def commit(self, state: Any = None, state_path: Path | None = None) -> None:
        """Move every staged file into ``out`` (and save ``state`` to ``state_path``), Ctrl-C deferred."""
        with _defer_sigint():
            if state is not None and state_path is not None:
                state.save(state_path)
            names = sorted((f.name for f in self.path.iterdir()), key=lambda n: n == self.LAST)
            if self.LAST not in names:
                raise OSError(f"{self.LAST} was not written")
            old = self.out / self.LAST
            if old.exists():  # the folder's previous run is no longer complete from here on
                old.unlink()
            for name in names:
                (self.path / name).replace(self.out / name)
            self.path.rmdir()
            self.done = True

    def __exit__(self, *exc: Any) -> None:
        import shutil

        if self.path != self.out and self.path.exists():
            shutil.rmtree(self.path, ignore_errors=True)
        if not self.done:  # only folders this run made, only if empty
            from .validate import remove_empty_folders

            remove_empty_folders(self.created)


class _defer_sigint:
    """Context manager: a Ctrl-C inside the block is raised as :class:`KeyboardInterrupt` when it ends."""

    def __enter__(self) -> "_defer_sigint":
        import signal
        import threading

        self.got = False
        self.old = None
        if threading.current_thread() is threading.main_thread():
            self.old = signal.signal(signal.SIGINT, self._handler)
        return self

    def _handler(self, *_: Any) -> None:
        self.got = True

    def __exit__(self, *exc: Any) -> None:
        import signal

        if self.old is not None:
            signal.signal(signal.SIGINT, self.old)
        if self.got and exc[0] is None:
            raise KeyboardInterrupt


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


# ============================================================================================ configs
def _add_configs(sub) -> None:
    p = sub.add_parser("configs", help="list the shipped configs (usable by name, e.g. `cpgwalk simulate tuned`)",
                       description="List the configs shipped with cpgwalk, with a one-line description each. "
                                   "Their names work wherever a config file is asked for, from any directory; a "
                                   "file of that name in the working directory takes precedence.")
    p.add_argument("--paths", action="store_true", help="also print the file of each config")
    p.set_defaults(func=cmd_configs)


def cmd_configs(args: argparse.Namespace) -> int:
    """``cpgwalk configs``: print the shipped configs by kind, one line each; returns the exit code."""
    from . import shipped

    rows = shipped.table()
    if not rows:
        return _error(f"no shipped configs found in {shipped.configs_dir()} (a broken install?)")
    width = max(len(n) for n, _, _ in rows)
    print(f"shipped configs in {shipped.configs_dir()} (a file of the same name in the working directory wins)")
    for k, title in shipped.KINDS.items():
        group = [(n, d) for n, kk, d in rows if kk == k]
        if not group:
            continue
        print(f"{title}:")
        for name, desc in group:
            print(f"  {name:<{width}}  {desc}")
            if args.paths:
                print(f"  {'':<{width}}  {shipped.path(name)}")
    return EXIT_OK


# =============================================================================================== view
def _add_view(sub) -> None:
    from .viewer import MAX_FRAMES, MAX_RATE_HZ, VIEW_FILE

    p = sub.add_parser("view", help="write an interactive HTML viewer of a run folder (stick figure + traces)",
                       description="Write one self-contained HTML page (no server, no network) with the animated "
                                   "stick figure, the ground, push and event markers and linked traces of joint "
                                   "angles (with Winter's reference), GRF, trunk pitch and muscle activations, "
                                   "from a run folder written by `cpgwalk simulate`.")
    p.add_argument("run_dir", type=Path, metavar="RUN_DIR", help="run folder written by `cpgwalk simulate`")
    p.add_argument("--out", type=Path, default=None, metavar="FILE", help=f"HTML file (default RUN_DIR/{VIEW_FILE})")
    p.add_argument("--open", action="store_true", help="open the page in the default web browser afterwards")
    p.add_argument("--max-frames", type=int, default=MAX_FRAMES, metavar="N",
                   help=f"most animation frames kept (default {MAX_FRAMES}); longer runs are decimated further")
    p.add_argument("--max-rate", type=float, default=MAX_RATE_HZ, metavar="HZ",
                   help=f"highest frame rate kept [frames per simulated s] (default {MAX_RATE_HZ:g})")
    p.set_defaults(func=cmd_view)


def cmd_view(args: argparse.Namespace) -> int:
    """``cpgwalk view``: write the viewer page of a run folder; returns the exit code (2 on bad input)."""
    from .viewer import VIEW_FILE, ViewerError, load_run, write_view

    if args.max_frames < 2:
        return _error(f"--max-frames = {args.max_frames}: must be at least 2")
    if not (math.isfinite(args.max_rate) and args.max_rate > 0):
        return _error(f"--max-rate = {args.max_rate}: must be a finite number > 0")
    from .validate import InputError, check_out_file

    out = args.out if args.out is not None else args.run_dir / VIEW_FILE
    try:
        run = load_run(args.run_dir)
        check_out_file(out, "--out")
    except (ViewerError, InputError) as exc:
        return _error(str(exc))
    path = write_view(run, out, args.max_rate, args.max_frames)
    print(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB, {len(run.traj.t)} samples)")
    if args.open:
        import webbrowser

        if not webbrowser.open(path.resolve().as_uri()):
            print(f"cpgwalk: no web browser could be started; open {path.resolve().as_uri()} yourself",
                  file=sys.stderr)
    return EXIT_OK


# =============================================================================================== main
def plugins() -> list[Any]:
    """The entry points of :data:`ENTRY_POINT_GROUP`, sorted by name (their order in ``cpgwalk --help``)."""
    from importlib.metadata import entry_points

    return sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda ep: ep.name)


def _load_plugins(sub) -> None:
    for ep in plugins():
        reg = ep.load()
        if not callable(reg):
            raise TypeError(f"entry point {ep.name} = {ep.value!r} of {ENTRY_POINT_GROUP}: not callable")
        reg(sub)


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line usage error (``PROG: error: MESSAGE (see PROG --help)``), exit code 2.

    The subcommand parsers (plugins' too) are made by ``add_parser``, which uses the class of the main parser."""

    def error(self, message: str):  # type: ignore[override]
        msg = " ".join(str(message).split())
        self.exit(EXIT_USAGE, f"{self.prog}: error: {msg} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = _Parser(prog="cpgwalk", description="Aoi et al. (2010) CPG walking model.")
    parser.add_argument("--version", action="version", version=f"cpgwalk {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    _add_simulate(sub)
    _add_configs(sub)
    _add_view(sub)
    _load_plugins(sub)
    return parser


def _sigterm_as_interrupt() -> None:
    """SIGTERM (``kill PID``) takes the same path as Ctrl-C: files consistent, worker pools shut down (an
    uncaught SIGTERM left a tuning run's pool workers computing for minutes after the parent was gone)."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return

    def _raise(*_: Any) -> None:
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _raise)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); returns the exit code.

    Ctrl-C anywhere (also while the parser and plugins load) prints one line and returns 130; a handler that
    can be resumed catches it itself and says how.
    """
    command = "cpgwalk"
    _sigterm_as_interrupt()
    try:
        parser = build_parser()
        typed = list(sys.argv[1:] if argv is None else argv)
        try:
            args = parser.parse_args(typed)
        except SystemExit as exc:  # argparse usage errors (2), --help / --version (0)
            return int(exc.code) if isinstance(exc.code, int) else (0 if exc.code is None else EXIT_USAGE)
        command = f"cpgwalk {args.command}"
        args.argv = ["cpgwalk", *map(str, typed)]  # the command line as typed, for the run records (provenance)
        rc = args.func(args)
    except KeyboardInterrupt:
        print(f"{command}: interrupted; nothing partial was written", file=sys.stderr)
        return EXIT_INTERRUPTED
    return EXIT_OK if rc is None else int(rc)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
