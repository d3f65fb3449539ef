"""Turn the best config of the last run of a tuning pipeline into a shipped config with its full provenance.

``python -m optimize.finalize RUN_DIR [RUN_DIR ...] --out configs/tuned.yaml [--dt 1e-4] [--name tuned]
[--config FILE] [--set KEY=VALUE ...] [--note TEXT ...]``

The runs are given in pipeline order; the last run's ``best.yaml`` (or ``--config``, e.g. its phase-reset
calibration by ``cpgwalk calibrate-reset``) is re-validated with the reference
integration step (0.1 ms by default) and written atomically with a header that lists, for every run, the
exact command (from ``run.json``), the generations and evaluations, and the wall time of its sessions
(from ``log.csv``).
"""

from __future__ import annotations

import argparse
import csv
import json
import shlex
import sys
from pathlib import Path

from cpgwalk.config import dump_config, load_config

TOOLS = {"tune": "cpgwalk tune (CMA-ES)", "cocontraction": "optimize.cocontraction", "fit": "optimize.fit"}
"""The run kinds a finalize stage lists, and the tools that make them."""


def run_kind(run: Path) -> str:
    """The tool of a run folder: ``"tune"`` (``cpgwalk tune``, its ``log.csv``), ``"fit"`` (``optimize.fit``,
    its ``iterations.jsonl``) or ``"cocontraction"`` (``optimize.cocontraction``, its ``steps.jsonl``)."""
    if (run / "log.csv").exists() or not (run / "state.json").is_file():
        return "tune"
    return "fit" if (run / "iterations.jsonl").exists() else "cocontraction"


def tune_elapsed(run: Path) -> float:
    """The tuning wall time of a run folder over all its sessions [s]: the last ``elapsed_s`` of its
    ``log.csv`` (0 before the first generation); for a cocontraction or fit run, ``wall_s`` of its
    ``run.json``."""
    if run_kind(run) != "tune":
        p = run / "run.json"
        return float(json.loads(p.read_text())["wall_s"]) if p.exists() else 0.0
    with open(run / "log.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    return float(rows[-1]["elapsed_s"]) if rows else 0.0


def run_summary(run: Path) -> str:
    meta = json.loads((run / "run.json").read_text())
    if run_kind(run) == "cocontraction":
        return (f"{run}: co-contraction homotopy, {meta['kept_steps']} kept steps, {meta['wall_s']:.0f} s wall, "
                f"shipped step {meta['passed']}\n  command: {meta['command']}")
    if run_kind(run) == "fit":
        st = run / "state.json"
        method = json.loads(st.read_text()).get("args", {}).get("method", "lm") if st.exists() else "lm"
        how = "compass-search fit" if method == "compass" else "Levenberg-Marquardt fit"
        return (f"{run}: {how} to Winter's cycle, {meta['accepted']} accepted iterations, "
                f"{meta['wall_s']:.0f} s wall, shipped {meta['passed']}\n  command: {meta['command']}")
    rows = list(csv.DictReader(open(run / "log.csv")))
    last = rows[-1] if rows else {}
    cmds = [" ".join(s.get("command", [])) for s in meta.get("sessions", [])]
    lines = [f"{run}: {meta.get('n_params')} parameters, popsize {meta.get('popsize')}, seed {meta.get('seed')}, "
             f"dt {meta.get('dt_s')} s; {last.get('generation', 0)} generations, {last.get('evaluations', 0)} "
             f"evaluations, {float(last.get('elapsed_s', 0.0)):.0f} s wall, best cost "
             f"{float(last.get('best_so_far', 'nan')):.4g}"]
    lines += [f"  command: {c}" for c in cmds]
    return "\n".join(lines)


def _start_config(run: Path) -> str:
    """The config the first tuning run started from (its ``run.json``), relative to the working folder when
    it lies below it."""
    import json

    try:
        meta = json.loads((run / "run.json").read_text())
        p = Path(meta["config_path"] if run_kind(run) == "tune" else meta["config"])
    except (OSError, ValueError, KeyError):
        return "an unrecorded config"
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m optimize.finalize", description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="tuning run folders in pipeline order")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--dt", type=float, default=1e-4, help="integration step of the shipped config [s]")
    ap.add_argument("--name", default=None, help="the config's name (default: the stem of --out)")
    ap.add_argument("--config", type=Path, default=None, help="config to ship (default: the last run's best.yaml)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="config override (repeatable)")
    ap.add_argument("--note", action="append", default=[], help="extra header line (repeatable)")
    typed = list(sys.argv[1:] if argv is None else argv)  # the command line as typed, for the header
    a = ap.parse_args(typed)
    from cpgwalk.cli import parse_set

    best = a.config or a.runs[-1] / "best.yaml"
    name = a.name or a.out.stem
    cfg = load_config(best, overrides={**parse_set(a.set), "integrator.dt_s": a.dt, "name": name})
    start = _start_config(a.runs[0])
    total = 0.0
    parts = []
    for r in a.runs:
        parts.append(run_summary(r))
        total += tune_elapsed(r)
    kinds = {run_kind(r) for r in a.runs}
    tool = " and ".join(name for kind, name in TOOLS.items() if kind in kinds)
    header = (f"Produced by {tool} from {start}, in these stages (README: tuning pipeline):\n"
              + "\n".join(parts)
              + f"\ntotal tuning wall time: {total:.0f} s ({total / 60:.1f} min) on this 2-core machine"
              + f"\nthen: {shlex.join(['python', '-m', 'optimize.finalize', *typed])}"
              + "".join(f"\n{n}" for n in a.note))
    dump_config(cfg, a.out, header, reference_body=True)
    print(header)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
