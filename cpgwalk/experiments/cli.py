"""``cpgwalk robustness``: the paper's Sect. 3 experiments on one or more parameter sets.

Usage::

    cpgwalk robustness CONFIG [CONFIG ...] --experiment NAME --out DIR
        [--modes none,off,contact,both] [--workers N | --scheduler ADDRESS] [--grid SPEC] [--seconds S]
        [--early S] [--warmup S] [--kphi config|tune] [--kphi-values LIST] [--kphi-grid SPEC]
        [--reset-phases calibrate|config] [--calibrate-seconds S] [--resets-on S]
        [--seeds N] [--seed S] [--noise SPEC] [--widen auto|off] [--widen-target F] [--widen-factor F]
        [--interval wilson|clopper-pearson] [--pushes LIST] [--bisect SPEC]
        [--mode-kphi paper|MODE=K,...] [--set KEY=VALUE ...] [--max-cells N] [--no-figures] [--quiet]

The comparison between reset modes follows issue 15: every mode runs at its own K_phi (``nervous.K_phi`` may be
a mapping per mode; ``--kphi tune`` picks each mode's most robust value), with reset phases calibrated for the
gait under test (App. A.2) and the mean phase jump of its resets checked (> 0.05 rad is flagged), on the
paper-like grid and on a grid widened until the best mode fails in a third of its cells, repeated over seed
replicates so that every count has a binomial interval and every threshold a spread.

The full protocol on tuned_stiff, the default gait up to session 8 (four modes, 3 seeds, widening; the benchmark of
issue 15, ``docs/robustness/``)::

    cpgwalk robustness configs/tuned_stiff.yaml --experiment all --out docs/robustness --workers 2

NAME is one of posture (Fig. 6), grid (Fig. 7), recovery (Fig. 8), kphi (Fig. 9), thresholds (mass and slope,
Figs. 10-12), report (rebuild ``DIR/report.md`` from what is there) or all (everything). Every run rewrites
``DIR/report.md`` from all the experiments ``DIR`` holds, so ``grid`` then ``thresholds`` give one report of both.
Re-running the same command reuses every finished cell in ``DIR/cells.jsonl``; ``--max-cells N`` stops after N
new cells (run again to continue). Exit codes: 0 done, 1 done but cells are still pending (budget), 2 bad
usage (nothing written).
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
from pathlib import Path

EXIT_OK, EXIT_PENDING, EXIT_USAGE = 0, 1, 2


def register(subparsers) -> None:
    """Add the ``robustness`` subcommand to the ``cpgwalk`` parser (called by :mod:`cpgwalk.cli`)."""
    from ..config import RESET_MODES
    from .grid import GRID_PRESETS
    from .run import ALIASES, DEFAULT_NOISE, EXPERIMENTS, TUNE_GRID, TUNE_KPHI
    from .sweep import DEFAULT_KPHI
    from .thresholds import DEFAULT_BISECT

    p = subparsers.add_parser(
        "robustness", help="the paper's robustness experiments (Figs. 6-12) and a report",
        description="Posture shares and ablations (Fig. 6), perturbation grid (Fig. 7), recovery traces (Fig. 8), "
                    "K_phi sweep (Fig. 9), trunk-mass and slope thresholds (Figs. 10-12) and a Markdown report "
                    "comparing several parameter sets with the paper. Finished cells are cached in DIR, so an "
                    "interrupted or repeated run continues where it stopped.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="grid spec: a preset (" + ", ".join(f"{k}: {v}" for k, v in GRID_PRESETS.items())
               + ") or 'impulse=LIST; timing=LIST' where LIST is numbers and inclusive ranges start:stop:step.")
    p.add_argument("configs", nargs="*", metavar="CONFIG",
                   help="YAML configs (parameter sets) to compare (none needed for --experiment report)")
    p.add_argument("--experiment", required=True, metavar="NAME",
                   help=f"one of {', '.join(EXPERIMENTS)} (aliases: {', '.join(ALIASES)})")
    p.add_argument("--out", required=True, type=Path, metavar="DIR", help="output folder (also the cell cache)")
    p.add_argument("--modes", default=",".join(RESET_MODES), metavar="LIST",
                   help="phase-reset modes of the Fig. 7 grid (default: all four)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local worker processes (default: all cores; 1 = in this process)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="dask.distributed scheduler (tcp://host:8786) instead of local processes")
    p.add_argument("--grid", default="paper", metavar="SPEC", help="perturbation grid (default: paper)")
    p.add_argument("--kphi", choices=("config", "tune"), default="config",
                   help="K_phi per mode: 'config' (default: nervous.K_phi, a number or a mapping per mode) or "
                        "'tune' (each mode's most robust K_phi of --kphi-values on --kphi-grid, none included; "
                        "the paper's way, App. A.1)")
    p.add_argument("--kphi-values", default=None, metavar="LIST",
                   help=f"K_phi values [rad/s] of the Fig. 9 sweep (default {DEFAULT_KPHI}) and of --kphi tune "
                        f"(default {TUNE_KPHI})")
    p.add_argument("--kphi-grid", default=None, metavar="SPEC",
                   help=f"grid of the K_phi sweep (default: --grid) and of --kphi tune (default: {TUNE_GRID})")
    p.add_argument("--reset-phases", choices=("calibrate", "config"), default="calibrate",
                   help="phi_off / phi_contact: 'calibrate' (default: App. A.2 for the gait under test, a walk "
                        "without reset at each mode's K_phi) or 'config' (as given; still checked)")
    p.add_argument("--calibrate-seconds", type=float, default=10.0, metavar="S",
                   help="length of the calibration walk [s] (default 10; the first 3 s are skipped)")
    p.add_argument("--resets-on", type=float, default=0.0, metavar="S",
                   help="warm up without reset for S s, then switch the mode's resets on (default 0: resets from "
                        "the start, as the paper's model)")
    p.add_argument("--seeds", type=int, default=3, metavar="N",
                   help="seed replicates of every grid and threshold (default 3; 1 = nominal only): replicate 0 is "
                        "the nominal protocol, the others add the --noise perturbations")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="seed of the replicates (default 0)")
    p.add_argument("--noise", default=DEFAULT_NOISE, metavar="SPEC",
                   help=f"perturbations of the replicates (default '{DEFAULT_NOISE}': start-state noise [m, rad, "
                        f"m/s, rad/s], push-onset jitter [%% of the cycle], relative impulse jitter)")
    p.add_argument("--widen", choices=("auto", "off"), default="auto",
                   help="widen the impulse range until the best mode fails in at least --widen-target of its cells "
                        "(default auto); both grids are reported, the widened one is the main one")
    p.add_argument("--widen-target", type=float, default=1.0 / 3.0, metavar="F",
                   help="fraction of failed cells of the best mode that stops the widening (default 1/3)")
    p.add_argument("--widen-factor", type=float, default=1.5, metavar="F",
                   help="impulse scale factor per widening round (default 1.5)")
    p.add_argument("--interval", choices=("wilson", "clopper-pearson"), default="wilson",
                   help="95 %% binomial interval of the walked cells (default wilson)")
    p.add_argument("--pushes", default="2@0,-2@15,7@15,-7@10", metavar="LIST",
                   help="Fig. 8 pushes IMPULSE@TIMING (N s @ %%), run in modes none and both")
    p.add_argument("--bisect", default=DEFAULT_BISECT, metavar="SPEC",
                   help=f"threshold ranges lo:hi:resolution (default '{DEFAULT_BISECT}')")
    p.add_argument("--seconds", type=float, default=10.0, metavar="S",
                   help="observation window after a perturbation [s] (paper and default: 10)")
    p.add_argument("--early", type=float, default=None, metavar="S",
                   help="'fell early' limit [s] (default: half the window; paper 5)")
    p.add_argument("--warmup", type=float, default=5.0, metavar="S",
                   help="warm-up before the branching heel contact [s] (default 5)")
    p.add_argument("--leg", choices=("right", "left"), default="right",
                   help="foot whose heel contact is 0 %% of the gait cycle and the branching point (default right)")
    p.add_argument("--allow-unsteady", action="store_true",
                   help="accept a baseline whose unperturbed walk falls within the window (for testing the "
                        "machinery on a model that does not walk; its cells are then not meaningful)")
    p.add_argument("--mode-kphi", default=None, metavar="MAP",
                   help="K_phi per mode: 'paper' (off 4.0, contact 2.0, both 1.7; App. A.1) or e.g. off=4,contact=2 "
                        "(default: the config's K_phi in every mode)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="config override for every CONFIG (e.g. --set integrator.dt_s=5e-4); repeatable")
    p.add_argument("--max-cells", type=int, default=None, metavar="N",
                   help="compute at most N new cells, then stop (re-run to continue)")
    p.add_argument("--fast", action="store_true",
                   help="run at integrator.fast_dt_s (bench/fidelity.py's choice), then re-run the headline Fig. 7 "
                        "cells and threshold brackets at 0.1 ms (DIR/confirm/, recorded in run.json and the report)")
    p.add_argument("--confirm-cells", type=int, default=20, metavar="N",
                   help="Fig. 7 cells per config and mode confirmed at 0.1 ms after --fast (default 20)")
    p.add_argument("--no-figures", action="store_true", help="write the tables only")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=cmd_robustness)
    _add_reset_window(subparsers)


def _add_reset_window(subparsers) -> None:
    from ..config import RESETTING_MODES
    from .window import SHIFTS, WindowSettings

    d = WindowSettings()
    p = subparsers.add_parser(
        "reset-window", help="how far the reset phases can move before the resetting gait falls",
        description="Shift phi_off / phi_contact (eq. 7) from the config's values and find the interval of offsets "
                    "around 0 in which the gait still walks (cpgwalk.experiments.window). A narrow window means "
                    "that the resetting gait sits near a bifurcation of its reset map.")
    p.add_argument("config", metavar="CONFIG", help="config file or shipped name (reset phases as given: calibrate "
                                                    "them first for App. A.2's neutral ones)")
    p.add_argument("--mode", default=d.mode, choices=RESETTING_MODES, help="reset mode (default both)")
    p.add_argument("--shifts", default=",".join(SHIFTS), metavar="LIST",
                   help="which phases an offset moves: pattern (both), contact, off (default: all three)")
    p.add_argument("--seconds", type=float, default=d.seconds, metavar="S", help="walk per offset [s] (default 20)")
    p.add_argument("--span", type=float, default=d.span, metavar="RAD", help="largest offset scanned (default 0.1)")
    p.add_argument("--step", type=float, default=d.step, metavar="RAD", help="scan step (default 0.005)")
    p.add_argument("--resolution", type=float, default=d.resolution, metavar="RAD",
                   help="width the window's edges are bisected to (default 5e-4)")
    p.add_argument("--dt", type=float, default=None, metavar="S", help="integration step (default: the config's)")
    p.add_argument("--workers", type=int, default=None, metavar="N", help="worker processes (default: all cores)")
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="write the windows and every walk here")
    p.add_argument("--plot", type=Path, default=None, metavar="FILE",
                   help="write a figure (PNG): the window, every offset walked, the speed (first shift)")
    p.set_defaults(func=cmd_reset_window)


def cmd_reset_window(args: argparse.Namespace) -> int:
    """Handler of ``cpgwalk reset-window`` (returns the exit code)."""
    import json
    from dataclasses import asdict

    from ..config import ConfigError, load_config
    from ..io import atomic_write_text, json_safe
    from ..validate import check_file_in_folder
    from .window import SHIFTS, WindowSettings, edge_labels, reset_window

    def error(msg: str) -> int:
        print(f"cpgwalk reset-window: error: {msg}", file=sys.stderr)
        return EXIT_USAGE

    try:
        s = WindowSettings(mode=args.mode, seconds=args.seconds, span=args.span, step=args.step,
                           resolution=args.resolution, dt=args.dt)
        s.check()
        shifts = [x.strip() for x in args.shifts.split(",") if x.strip()]
        bad = [x for x in shifts if x not in SHIFTS]
        if bad or not shifts:
            raise ConfigError(f"--shifts {args.shifts!r}: expected a list of {', '.join(SHIFTS)}")
        if args.workers is not None and args.workers < 1:
            raise ConfigError(f"--workers {args.workers}: must be >= 1")
        for flag, f in (("--json", args.json), ("--plot", args.plot)):
            if f is not None:
                check_file_in_folder(f, flag)
        cfg = load_config(args.config)
    except (ConfigError, OSError, ValueError) as exc:
        return error(str(exc))
    w = reset_window(cfg, s, shifts, args.workers, progress=lambda m: print(m, flush=True))
    ms = w["cycle_ms_per_rad"]
    for shift in shifts:
        x = w[shift]
        if math.isnan(x["lower_rad"]):
            print(f"{shift}: the gait does not walk {s.seconds:g} s in mode {s.mode} at its own phases")
            continue
        lo, hi = edge_labels(x, gap=" ")
        print(f"{shift}: window {lo} .. {hi} "
              f"rad, width {x['width_rad']:.4f} rad = {x['width_rad'] * ms:.2f} ms of the pattern")
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(json_safe({"config": str(args.config), "settings": asdict(s),
                                                           "command": " ".join(args.argv), **w}), indent=1))
    if args.plot is not None:
        from .window import plot_windows

        plot_windows({str(cfg.name): w}, args.plot, shifts[0], f"{cfg.name}: reset-phase window, mode {s.mode}")
    return EXIT_OK


def _error(msg: str) -> int:
    print(f"cpgwalk robustness: error: {msg}", file=sys.stderr)
    return EXIT_USAGE


def cmd_robustness(args: argparse.Namespace) -> int:
    """Handler of ``cpgwalk robustness`` (returns the exit code)."""
    from ..cli import UsageError, parse_set
    from ..config import ConfigError
    from ..validate import InputError, check_number, check_out_dir, check_scheduler
    from .run import Settings, load_entries, resolve_experiment, run_experiments
    from .spec import SpecError

    try:
        overrides = user_overrides = parse_set(args.overrides)
        if getattr(args, "fast", False):
            overrides = _fast(args.configs, overrides)
            if args.confirm_cells < 1:
                raise SpecError(f"--confirm-cells {args.confirm_cells}: must be >= 1")
        name = resolve_experiment(args.experiment)
        for flag, val, lo_open in (("--seconds", args.seconds, True), ("--warmup", args.warmup, False),
                                   ("--early", args.early, True), ("--resets-on", args.resets_on, False),
                                   ("--widen-target", args.widen_target, True),
                                   ("--widen-factor", args.widen_factor, True)):
            if val is not None:
                check_number(val, flag, lo=0.0, lo_open=lo_open)
        if args.seeds < 1:
            raise InputError(f"--seeds = {args.seeds}: must be >= 1")
        check_out_dir(args.out, "--out")  # before any cell is computed
        if args.scheduler:
            check_scheduler(args.scheduler)
        settings = Settings(modes=args.modes, grid=args.grid, kphi_grid=args.kphi_grid, kphi_values=args.kphi_values,
                            kphi=args.kphi, reset_phases=args.reset_phases, calibrate_s=args.calibrate_seconds,
                            resets_on_s=args.resets_on, seeds=args.seeds, seed=args.seed, noise=args.noise,
                            widen=args.widen, widen_target=args.widen_target, widen_factor=args.widen_factor,
                            interval=args.interval,
                            pushes=args.pushes, bisect=args.bisect, window_s=args.seconds, early_s=args.early,
                            warmup_s=args.warmup, leg=args.leg, require_steady=not args.allow_unsteady,
                            mode_kphi=args.mode_kphi, overrides=overrides,
                            workers=args.workers, scheduler=args.scheduler, max_cells=args.max_cells,
                            figures=not args.no_figures, progress=not args.quiet, quiet=args.quiet)
        settings.resolve()
        if name != "report":
            if not args.configs:
                raise SpecError(f"--experiment {name} needs at least one CONFIG")
            load_entries(args.configs, overrides)  # every config checked before anything is written
    except (UsageError, SpecError, ConfigError, InputError) as exc:
        return _error(str(exc))
    except (FileNotFoundError, ValueError) as exc:
        return _error(str(exc))
    command = shlex.join(args.argv)  # as typed (cpgwalk.cli.main)
    try:
        res = run_experiments(args.configs, name, args.out, settings, command=command)
    except KeyboardInterrupt:
        print("cpgwalk robustness: interrupted; finished cells are kept in "
              f"{args.out / 'cells.jsonl'} (run the same command to continue)", file=sys.stderr)
        return 130
    if getattr(args, "fast", False) and name != "report":
        res["report"] = _confirm(args, name, settings, user_overrides, res.get("report"))
    elif name != "report":
        from ..config import load_config
        from ..fast import fast_info
        from .confirm import record

        record(args.out, fast_info(load_config(args.configs[0], overrides), False), None)
        if res.get("report"):  # again, now that run.json holds the integration step
            from .report import build_report

            res["report"] = str(build_report(args.out))
    st = res.get("stats") or {}
    if not args.quiet:
        print(f"robustness {name}: {st.get('computed', 0)} cells computed, {st.get('cached', 0)} reused, "
              f"{st.get('pending', 0)} pending -> {args.out}"
              + (f" (report: {res['report']})" if res.get("report") else ""))
    return EXIT_PENDING if st.get("pending") else EXIT_OK


def _fast(configs, overrides: dict) -> dict:
    """The overrides at the configs' common ``integrator.fast_dt_s`` (see :mod:`cpgwalk.fast`)."""
    from ..config import ConfigError
    from ..fast import fast_overrides

    found = {str(c): fast_overrides(c, overrides) for c in configs}
    steps = {o["integrator.dt_s"] for o in found.values()}
    if len(steps) > 1:
        raise ConfigError(f"--fast: the configs have different integrator.fast_dt_s ({', '.join(map(str, steps))}); "
                          f"give one with --set integrator.fast_dt_s=...")
    return next(iter(found.values())) if found else dict(overrides)


def _confirm(args, name: str, settings, user_overrides: dict, report: str | None) -> str | None:
    """After a --fast run: the 0.1 ms confirmation (:mod:`.confirm`), recorded in run.json and the report."""
    from ..config import load_config
    from ..fast import fast_info
    from .confirm import confirm_reference, record

    log = (lambda m: None) if args.quiet else (lambda m: print(m, file=sys.stderr, flush=True))
    log("== 0.1 ms confirmation of the --fast run")
    conf = confirm_reference(args.out, args.configs, name, settings, user_overrides, args.confirm_cells, log)
    log(f"confirmation: {conf['summary']}")
    record(args.out, fast_info(load_config(args.configs[0], settings.overrides), True), conf)
    if report or (args.out / "report.md").exists():
        from .report import build_report

        return str(build_report(args.out))
    return report
