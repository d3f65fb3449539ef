"""Command line of the tuner: ``cpgwalk tune`` and ``cpgwalk calibrate-reset``.

``cpgwalk/cli.py`` calls :func:`register` with its subparsers; each subcommand stores its handler as
``args.func`` (``func(args) -> int`` exit code). Both commands also run stand-alone::

    python -m optimize.tune configs/paper.yaml --out runs/t1 --generations 50 --workers 2
    python -m optimize.tune configs/paper.yaml --resume runs/t1 --generations 80
    python -m optimize.calibrate configs/paper.yaml --out configs/paper_calibrated.yaml --seconds 10
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path
from typing import Any

from cpgwalk.config import ConfigError
from cpgwalk.io import json_safe

TUNE_HELP = "tune the nervous-system parameters with CMA-ES (resumable, parallel)"
CALIBRATE_HELP = "set phi_off and phi_contact from a walk without phase reset (paper App. A.2)"


def _int(s: str) -> int:
    try:
        return int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{s!r}: not a whole number") from None


def _positive_int(s: str) -> int:
    v = _int(s)
    if v < 1:
        raise argparse.ArgumentTypeError(f"{s}: must be >= 1")
    return v


def _nonneg_int(s: str) -> int:
    v = _int(s)
    if v < 0:
        raise argparse.ArgumentTypeError(f"{s}: must be >= 0")
    return v


def add_tune_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", nargs="?", help="base config (e.g. configs/paper.yaml); with --resume default: "
                                             "the run's")
    p.add_argument("--out", metavar="RUN_DIR", help="new run folder")
    p.add_argument("--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR (checks that the config and "
                                                       "tuning config match)")
    p.add_argument("--tune-config", metavar="FILE", help="tuning config: space, objective, cma, run defaults "
                                                         "(default configs/tune.yaml; on resume the run's)")
    p.add_argument("--tune-set", metavar="KEY=VALUE", action="append",
                   help="override a tuning-config key, e.g. objective.seconds=4 (repeatable)")
    p.add_argument("--set", metavar="KEY=VALUE", action="append", dest="config_set",
                   help="override a base-config key, e.g. nervous.phase_reset.mode=none (repeatable)")
    p.add_argument("--generations", type=_positive_int, help="total generations of the run (resume may extend)")
    p.add_argument("--popsize", type=_nonneg_int, help="CMA population size (0: pycma's default)")
    p.add_argument("--seed", type=_nonneg_int, help="seed of all sampling (same seed, same run)")
    p.add_argument("--workers", type=_positive_int, help="local worker processes (default: all cores; 1: serial)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="dask.distributed scheduler (tcp://host:8786) instead "
                                                          "of the local pool")
    p.add_argument("--dt", type=float, help="integration step for tuning [s] (coarse tuning; delays must stay "
                                            "whole numbers of steps)")
    p.add_argument("--fast", action="store_true",
                   help="search at integrator.fast_dt_s (bench/fidelity.py's choice), then re-evaluate the "
                        "--confirm-top best candidates at 0.1 ms and write best.yaml at 0.1 ms (confirm.csv)")
    p.add_argument("--confirm-top", type=_positive_int, default=8, metavar="K",
                   help="candidates re-evaluated at 0.1 ms after a --fast search (default 8)")
    p.add_argument("--stop-after", type=_positive_int, metavar="K",
                   help="stop after K generations in this session (resume later)")
    p.add_argument("--quiet", action="store_true", help="no per-generation progress lines")


def add_calibrate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("config", help="config to calibrate")
    p.add_argument("--out", required=True, metavar="FILE", help="calibrated config to write (YAML)")
    p.add_argument("--seconds", type=float, default=10.0, help="length of the walk without reset [s] (10)")
    p.add_argument("--transient", type=float, default=3.0, help="skip events before this time [s] (3)")
    p.add_argument("--fall-margin", type=float, default=1.0,
                   help="if the walk falls, also skip events in the last S seconds before the fall [s] (1)")
    p.add_argument("--min-events", type=_positive_int, default=2,
                   help="steady events of each kind needed (both legs pooled) (2)")
    p.add_argument("--dt", type=float, help="integration step override [s]")
    p.add_argument("--mode", choices=("none", "off", "contact", "both"),
                   help="phase_reset.mode of the written config (default: the config's, or both if none)")
    p.add_argument("--report", metavar="JSON", help="also write the calibration statistics as JSON")


def register(subparsers: Any) -> None:
    """Add ``tune`` and ``calibrate-reset`` to an ``argparse`` subparsers object (``args.func`` = handler)."""
    p = subparsers.add_parser("tune", help=TUNE_HELP, description=TUNE_HELP)
    add_tune_arguments(p)
    p.set_defaults(func=run_tune)
    p = subparsers.add_parser("calibrate-reset", help=CALIBRATE_HELP, description=CALIBRATE_HELP)
    add_calibrate_arguments(p)
    p.set_defaults(func=run_calibrate)


def _command(args: argparse.Namespace) -> list[str]:
    """The command line as typed (``args.argv``, set by :func:`cpgwalk.cli.main`, :func:`tune_main` and
    :func:`calibrate_main`), never rebuilt from the parsed arguments."""
    return list(args.argv)


def _remove_new_run(folder: Path, created: list[Path]) -> None:
    """Remove what a new run wrote into ``folder`` before its first checkpoint (the run cannot be resumed), and
    the folders it made (``created``, innermost first) if they are empty."""
    from cpgwalk.validate import remove_empty_folders

    from .records import RunFolder

    f = RunFolder(folder)
    if f.checkpoint.exists():
        return  # resumable: kept
    for p in (f.run_json, f.config, f.tune, f.space, f.log, f.evals, f.best_yaml, f.best_json, f.plot):
        try:
            p.unlink()
        except OSError:
            pass
    remove_empty_folders(created)


def run_tune(args: argparse.Namespace) -> int:
    """Handler of ``tune``: check, set up (or resume) the run, open the pool, run.

    Returns 0 on success, 2 on bad input (one line on stderr; a new run leaves no folder behind), 130 on Ctrl-C
    (with the command that resumes). A new run that fails before its first checkpoint (e.g. an unreachable
    ``--scheduler``) removes the files it wrote.
    """
    from cpgwalk.cli import UsageError, parse_set
    from cpgwalk.validate import InputError, check_number, check_scheduler, missing_folders, one_line

    from .executors import open_pool
    from .runner import TuneError, TuneRequest, setup

    def fail(msg: str) -> int:
        print(f"cpgwalk tune: error: {msg}", file=sys.stderr)
        return 2

    out = Path(args.resume or args.out) if (args.resume or args.out) else None
    created = missing_folders(out) if out is not None else []
    new_run = not args.resume
    try:
        if out is None:
            raise ConfigError("give --out RUN_DIR for a new run or --resume RUN_DIR")
        if args.out and args.resume and Path(args.out).resolve() != Path(args.resume).resolve():
            raise ConfigError(f"--out {args.out} and --resume {args.resume} name different folders")
        if args.dt is not None:
            check_number(args.dt, "--dt", lo=0.0, lo_open=True)
        if args.scheduler:
            check_scheduler(args.scheduler)
        req = TuneRequest(out=out, config=args.config, tune_config=args.tune_config,
                          tune_overrides=parse_set(args.tune_set), generations=args.generations,
                          popsize=args.popsize, seed=args.seed, dt=args.dt,
                          config_overrides=parse_set(getattr(args, "config_set", None)), resume=bool(args.resume),
                          stop_after=args.stop_after, quiet=args.quiet, fast=bool(getattr(args, "fast", False)),
                          confirm_top=getattr(args, "confirm_top", 8),
                          command=_command(args))
        tuner = setup(req)
    except KeyboardInterrupt:
        if new_run and out is not None:
            _remove_new_run(out, created)
        print("cpgwalk tune: interrupted during set-up; nothing was started", file=sys.stderr)
        return 130
    except (ConfigError, TuneError, UsageError, InputError) as exc:
        return fail(one_line(exc))
    except (OSError, ValueError) as exc:  # e.g. a file that cannot be read
        return fail(f"{type(exc).__name__}: {one_line(exc)}")
    try:
        try:
            pool = open_pool(args.workers, args.scheduler, tuner.settings.run.retries)
        except Exception as exc:
            if new_run:
                _remove_new_run(out, created)
            where = f"--scheduler {args.scheduler}" if args.scheduler else "the worker pool"
            return fail(f"{where}: cannot start ({type(exc).__name__}: {one_line(exc)})"
                        + ("; no run folder was left" if new_run else ""))
        with pool:
            tuner.run(pool)
    except KeyboardInterrupt:
        if new_run:
            _remove_new_run(out, created)
        if tuner.folder.checkpoint.exists():
            print(f"cpgwalk tune: interrupted; resume with cpgwalk tune --resume {out}", file=sys.stderr)
        else:
            print("cpgwalk tune: interrupted before the first checkpoint; nothing kept", file=sys.stderr)
        return 130
    except (ConfigError, TuneError, UsageError) as exc:
        return fail(one_line(exc))
    return 0


def run_calibrate(args: argparse.Namespace) -> int:
    """Handler of ``calibrate-reset``: every input is checked before the walk; 2 (one line) on bad input."""
    from cpgwalk.config import dump_config, load_config
    from cpgwalk.io import atomic_write_text
    from cpgwalk.sim.simulator import check_rollout_size
    from cpgwalk.validate import InputError, check_number, check_out_file, check_seconds, one_line

    from .calibrate import LEGS, calibrate_reset, calibrated_config

    def fail(msg: str) -> int:
        print(f"cpgwalk calibrate-reset: error: {msg}", file=sys.stderr)
        return 2

    try:
        if args.dt is not None:
            check_number(args.dt, "--dt", lo=0.0, lo_open=True)
        check_number(args.seconds, "--seconds", lo=0.0, lo_open=True)
        check_number(args.transient, "--transient", lo=0.0)
        check_number(args.fall_margin, "--fall-margin", lo=0.0)
        check_out_file(args.out, "--out")
        if args.report:
            check_out_file(args.report, "--report")
            if Path(args.report).absolute() == Path(args.out).absolute():
                raise InputError(f"--report {args.report}: the same file as --out")
        cfg = load_config(args.config, overrides={"integrator.dt_s": args.dt} if args.dt is not None else None)
        check_seconds(args.seconds, cfg.integrator.dt_s, "--seconds")
        check_rollout_size(cfg, args.seconds, "--seconds")
        cal = calibrate_reset(cfg, args.seconds, transient_s=args.transient, fall_margin_s=args.fall_margin,
                              min_events=args.min_events)
        out_cfg = calibrated_config(cfg, cal, args.mode)
    except (ConfigError, InputError, FileNotFoundError) as exc:
        return fail(one_line(exc))
    except ValueError as exc:
        return fail(one_line(exc))
    report = cal.report()
    cmd = shlex.join(_command(args))
    dump_config(out_cfg, args.out, f"cpgwalk calibrate-reset (paper App. A.2) of {args.config}\ncommand: {cmd}\n"
                                   + report + f"\nphase_reset.mode: {out_cfg.nervous.phase_reset.mode}")
    if args.report:
        atomic_write_text(args.report, json.dumps(json_safe({
            "config": args.config, "phi_off_rad": cal.phi_off_rad, "phi_contact_rad": cal.phi_contact_rad,
            "stats": cal.stats, "status": cal.status, "end_time_s": cal.end_time_s,
            "window_s": list(cal.window_s),
            "events": [{"kind": k, "leg": LEGS[leg], "t_s": t, "phase_rad": ph} for k, leg, t, ph in cal.events]}),
            indent=2) + "\n")
    print(report)
    print(f"wrote {args.out} (phase_reset.mode {out_cfg.nervous.phase_reset.mode})")
    return 0


def tune_main(argv: list[str] | None = None) -> int:
    """``python -m optimize.tune``."""
    p = argparse.ArgumentParser(prog="python -m optimize.tune", description=TUNE_HELP)
    add_tune_arguments(p)
    typed = list(sys.argv[1:] if argv is None else argv)
    args = p.parse_args(typed)
    args.argv = ["python", "-m", "optimize.tune", *map(str, typed)]
    return run_tune(args)


def calibrate_main(argv: list[str] | None = None) -> int:
    """``python -m optimize.calibrate``."""
    p = argparse.ArgumentParser(prog="python -m optimize.calibrate", description=CALIBRATE_HELP)
    add_calibrate_arguments(p)
    typed = list(sys.argv[1:] if argv is None else argv)
    args = p.parse_args(typed)
    args.argv = ["python", "-m", "optimize.calibrate", *map(str, typed)]
    return run_calibrate(args)
