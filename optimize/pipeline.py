"""Run a whole tuning pipeline from one stage file, resumably: ``python -m optimize.pipeline STAGES --out DIR``.

A stage file (YAML, e.g. ``configs/pipeline_neutral.yaml``) lists stages that run in order, each a call of an
existing tool, so the pipeline adds no tuning logic of its own:

============ =================================================================================================
kind         what the stage runs, and what it hands on (``base: previous`` in the next stage)
============ =================================================================================================
tune         ``cpgwalk tune BASE --tune-config FILE --out DIR/NAME [--set K=V] [--tune-set K=V] [--generations G]
             [--popsize N] [--seed S]`` (``set``: base-config keys, ``tune_set``: tuning-config keys); hands on
             ``DIR/NAME/best.yaml``
calibrate    ``cpgwalk calibrate-reset BASE --out DIR/NAME.yaml [--mode M] [--seconds S] [--dt DT]`` (App. A.2)
desaturate   ``python -m optimize.desaturate BASE --out DIR/NAME.yaml``: the weights the clip of eq. 3 hides
             lowered, the gait unchanged (:mod:`optimize.desaturate`); hands on ``DIR/NAME.yaml`` (a verify
             stage still checks the last *tune* stage's candidates, so put one between them)
verify       ``python -m optimize.verify RUN --top K --seconds S --modes ... [--calibrate] [--unassisted]
             [--speed LO HI] [--resets-on S] [--first] --write DIR/NAME.yaml``
             where RUN is the last tune stage's folder; hands on the first candidate that passes
finalize     ``python -m optimize.finalize RUN... --out FILE --config PREVIOUS`` over all tune stages (those
             of nested pipelines included): the shipped config, its header listing every stage's command and
             wall time
cocontraction ``python -m optimize.cocontraction BASE --out DIR/NAME --write DIR/NAME.yaml [options]``: the
             gait's co-contraction lowered muscle by muscle while it keeps walking (:mod:`optimize.cocontraction`);
             hands on ``DIR/NAME.yaml``; its folder counts as a run for the final finalize stage
fit          ``python -m optimize.fit BASE --out DIR/NAME --write DIR/NAME.yaml [options]``: the gait's steady
             cycle fitted to Winter's by Levenberg-Marquardt steps (:mod:`optimize.fit`); as cocontraction
pipeline     ``python -m optimize.pipeline STAGES --out DIR/NAME --base BASE --final DIR/NAME.yaml``: another
             stage file run as one stage, its first stage started from BASE instead of its own ``base`` and its
             finalize stage writing ``DIR/NAME.yaml`` instead of its own ``out``; hands on ``DIR/NAME.yaml``.
             So stage files chain into one command (``configs/pipeline_paper.yaml``: the shipped default
             from ``configs/paper.yaml``). ``stage_set: {STAGE.KEY: value}`` overrides keys of the linked
             file's stages (``--stage-set``), so a chain states its deviations without editing that file
============ =================================================================================================

Every finished stage leaves ``DIR/NAME.done.json`` (command, wall time). Running the same command again skips
finished stages and continues an interrupted tune stage with ``--resume``, so a pipeline killed at any point
loses at most the generation in flight. ``DIR/pipeline.json`` records the stage file and the wall time of every
stage.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from cpgwalk.config import RESET_MODES, RESETTING_MODES, ConfigError, read_yaml
from cpgwalk.io import atomic_write_text

from .finalize import tune_elapsed
from .fit import HIP_REFERENCES, METHODS, RESIDUAL_MODES, valid_check_modes

KINDS = ("tune", "calibrate", "desaturate", "cocontraction", "fit", "verify", "finalize", "pipeline")
STARTS = ("tune", "calibrate", "desaturate", "cocontraction", "fit", "pipeline")  # the kinds that start from a config
COCONTRACTION_OPTIONS = ("steps", "rounds", "min_gain", "modes", "seconds", "dt", "speed", "pitch", "max_jump",
                         "rms_slack", "final_seconds", "final_dt", "final_modes", "phase_offsets")
FIT_OPTIONS = ("tune_config", "seconds", "transient", "dt", "speed_target", "w_speed", "cycle_target", "w_cycle",
               "w_effort", "w_pitch", "w_symmetry", "h", "damping", "radius", "min_radius", "max_radius",
               "iterations", "check_seconds", "resets_on", "pitch", "max_jump", "joints", "speed", "fractions",
               "final_seconds", "final_dt", "final_modes", "residual_mode", "check_modes", "method", "moves",
               "max_asymmetry", "hip_reference")
LIST_OPTIONS = ("steps", "modes", "speed", "final_modes", "joints", "fractions",
                "check_modes", "phase_offsets")  # given as lists in a stage
KEYS = {"tune": {"name", "kind", "base", "set", "tune_set", "tune_config", "generations", "popsize", "seed"},
        "calibrate": {"name", "kind", "base", "mode", "seconds", "dt"},
        "desaturate": {"name", "kind", "base"},
        "cocontraction": {"name", "kind", "base", *COCONTRACTION_OPTIONS},
        "fit": {"name", "kind", "base", *FIT_OPTIONS},
        "verify": {"name", "kind", "top", "seconds", "modes", "calibrate", "dt", "unassisted", "speed",
                   "pitch", "resets_on", "first"},
        "finalize": {"name", "kind", "out", "set", "note"},
        "pipeline": {"name", "kind", "base", "stages", "stage_set"}}


def apply_stage_set(stages: list[dict], items: dict, where: str) -> None:
    """Override keys of named stages: ``{"STAGE.KEY": value}`` (a chain's deviations from a linked file)."""
    if not isinstance(items, dict):
        raise ConfigError(f"{where}: expected a mapping STAGE.KEY: value, got {items!r}")
    by_name = {st["name"]: st for st in stages}
    for path, value in items.items():
        name, _, key = str(path).partition(".")
        if name not in by_name:
            raise ConfigError(f"{where}: {path!r}: no stage named {name!r} (stages: {', '.join(by_name)})")
        st = by_name[name]
        if key not in KEYS[st["kind"]] or key in ("name", "kind"):
            raise ConfigError(f"{where}: {path!r}: {key!r} is not a key of a {st['kind']} stage (valid: "
                              f"{', '.join(sorted(KEYS[st['kind']] - {'name', 'kind'}))})")
        st[key] = value


def load_stages(path: Path, _open: tuple[Path, ...] = ()) -> list[dict]:
    """The checked stage list of a stage file (one clear error naming the stage and key).

    The stage files of ``pipeline`` stages are loaded and checked too (before any work is done); each must end
    with a ``finalize`` stage (what it hands on), and a file may not include itself.
    """
    if path.resolve() in _open:
        raise ConfigError(f"{path}: includes itself through {' -> '.join(str(p) for p in _open)}")
    data = read_yaml(path)
    stages = data.get("stages") if isinstance(data, dict) else None
    if not isinstance(stages, list) or not stages:
        raise ConfigError(f"{path}: expected a mapping with a non-empty list 'stages'")
    names = set()
    for i, st in enumerate(stages):
        where = f"{path}: stages[{i}]"
        if not isinstance(st, dict) or st.get("kind") not in KINDS:
            raise ConfigError(f"{where}.kind = {st.get('kind') if isinstance(st, dict) else st!r}: allowed values "
                              f"are {', '.join(KINDS)}")
        unknown = sorted(set(st) - KEYS[st["kind"]])
        if unknown:
            raise ConfigError(f"{where}: unknown key(s) {', '.join(unknown)}; valid keys for {st['kind']} are "
                              f"{', '.join(sorted(KEYS[st['kind']]))}")
        if st["kind"] in ("cocontraction", "fit"):
            for key in sorted(set(st) & set(COCONTRACTION_OPTIONS + FIT_OPTIONS)):
                v, lists = st[key], key in LIST_OPTIONS
                if key == "tune_config":
                    ok = isinstance(v, str) and Path(v).is_file()
                elif key in ("modes", "final_modes"):
                    continue  # checked for every stage kind below
                elif key == "check_modes":
                    ok = isinstance(v, list) and valid_check_modes(v)
                elif key == "residual_mode":
                    ok = v in RESIDUAL_MODES
                elif key == "method":
                    ok = v in METHODS
                elif key == "hip_reference":
                    ok = v in HIP_REFERENCES
                elif key == "moves":
                    ok = isinstance(v, int) and not isinstance(v, bool) and v >= 1
                elif lists:
                    ok = isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v)
                else:
                    ok = isinstance(v, (int, float)) and not isinstance(v, bool)
                if not ok:
                    raise ConfigError(f"{where}.{key} = {v!r}: expected " + (
                        "the path of a tuning config" if key == "tune_config" else
                        " or ".join(RESIDUAL_MODES) if key == "residual_mode" else
                        " or ".join(METHODS) if key == "method" else
                        " or ".join(HIP_REFERENCES) if key == "hip_reference" else
                        "a whole number >= 1" if key == "moves" else
                        f"a list of {', '.join(RESETTING_MODES)}, each once (quote \"off\")" if key == "check_modes"
                        else
                        "a non-empty list" if lists else "a number"))
        for key in ("modes", "final_modes"):  # every stage kind's lists of reset modes
            v = st.get(key)
            if v is not None and not (isinstance(v, list) and v and all(m in RESET_MODES for m in v)):
                raise ConfigError(f"{where}.{key} = {v!r}: expected a non-empty list of {', '.join(RESET_MODES)} "
                                  f"(quote \"off\": YAML reads a bare off as false)")
        name = st.get("name")
        if not isinstance(name, str) or not name or "/" in name or name in names:
            raise ConfigError(f"{where}.name = {name!r}: expected a unique name without '/'")
        names.add(name)
        if i == 0 and st.get("base", "previous") == "previous" and st["kind"] in STARTS:
            raise ConfigError(f"{where}.base: the first stage needs a config file, not 'previous'")
        if st["kind"] == "verify" and not tune_run_dirs(stages[:i], Path(".")):
            raise ConfigError(f"{where}: a verify stage needs a tune stage before it (in this file or in a "
                              f"pipeline stage before it)")
        if st["kind"] == "finalize" and not tune_run_dirs(stages[:i], Path("."), RUN_KINDS):
            raise ConfigError(f"{where}: a finalize stage needs a tune, cocontraction or fit stage before it (in this "
                              f"file or in a pipeline stage before it)")
        if st["kind"] == "pipeline":
            sub = st.get("stages")
            if not isinstance(sub, str) or not Path(sub).is_file():
                raise ConfigError(f"{where}.stages = {sub!r}: expected the path of a stage file (YAML)")
            nested = load_stages(Path(sub), _open + (path.resolve(),))
            if "stage_set" in st:
                apply_stage_set(nested, st["stage_set"], f"{where}.stage_set")
            if nested[-1]["kind"] != "finalize":
                raise ConfigError(f"{where}.stages = {sub!r}: its last stage must be a finalize stage (the config "
                                  f"it hands on), not {nested[-1]['kind']!r}")
            st["_nested"] = nested
    return stages


def tune_run_dirs(stages: list[dict], out: Path, kinds: tuple[str, ...] = ("tune",)) -> list[Path]:
    """The folders of every stage of ``kinds`` (tune stages by default) of a checked stage list, those of nested
    pipelines included, in order."""
    runs: list[Path] = []
    for st in stages:
        if st["kind"] in kinds:
            runs.append(out / st["name"])
        elif st["kind"] == "pipeline":
            runs += tune_run_dirs(st["_nested"], out / st["name"], kinds)
    return runs


RUN_KINDS = ("tune", "cocontraction", "fit")
"""Stage kinds whose folders the finalize stage lists (their commands and wall times go into the header)."""


def _flat_walls(records: list[dict], prefix: str = "") -> list[tuple[str, str, float]]:
    """(name, kind, wall time) of every stage record, nested pipeline stages as 'outer/inner'."""
    rows = []
    for r in records:
        if r["kind"] == "pipeline" and r.get("stages"):
            rows += _flat_walls(r["stages"], f"{prefix}{r['name']}/")
        else:
            rows.append((prefix + r["name"], r["kind"], r["wall_s"]))
    return rows


def _sets(d: dict | None, option: str = "--set") -> list[str]:
    out = []
    for k, v in (d or {}).items():
        out += [option, f"{k}={json.dumps(v) if isinstance(v, (list, dict)) else v}"]
    return out


def stage_command(st: dict, out: Path, previous: Path | None, tune_runs: list[Path],
                  workers: int | None, runs: list[Path] | None = None) -> tuple[list[str], Path]:
    """(command, the config it hands on) of one stage; ``tune_runs``: the tune stages' folders so far (a verify
    stage checks the last), ``runs``: those and the cocontraction stages' (a finalize stage lists them; default
    ``tune_runs``)."""
    py = [sys.executable, "-m"]
    kind, name = st["kind"], st["name"]
    base = str(previous) if st.get("base", "previous") == "previous" else str(st["base"])
    wk = ["--workers", str(workers)] if workers else []
    if kind == "tune":
        run = out / name
        cmd = py + ["cpgwalk.cli", "tune", base, "--tune-config", str(st["tune_config"]), "--out", str(run)]
        cmd += _sets(st.get("set")) + _sets(st.get("tune_set"), "--tune-set") + wk
        for key in ("generations", "popsize", "seed"):
            if key in st:
                cmd += [f"--{key}", str(st[key])]
        return cmd, run / "best.yaml"
    if kind == "calibrate":
        dest = out / f"{name}.yaml"
        cmd = py + ["cpgwalk.cli", "calibrate-reset", base, "--out", str(dest)]
        for key in ("mode", "seconds", "dt"):
            if key in st:
                cmd += [f"--{key}", str(st[key])]
        return cmd, dest
    if kind == "desaturate":
        dest = out / f"{name}.yaml"
        return py + ["optimize.desaturate", base, "--out", str(dest)], dest
    if kind in ("cocontraction", "fit"):
        dest = out / f"{name}.yaml"
        cmd = py + [f"optimize.{kind}", base, "--out", str(out / name), "--write", str(dest)] + wk
        for key in COCONTRACTION_OPTIONS if kind == "cocontraction" else FIT_OPTIONS:
            if key in st:
                v = st[key]
                cmd += [f"--{key.replace('_', '-')}", *(map(str, v) if isinstance(v, list) else [str(v)])]
        return cmd, dest
    if kind == "verify":
        if not tune_runs:
            raise ConfigError(f"stage {name}: verify needs a tune stage before it")
        dest = out / f"{name}.yaml"
        cmd = py + ["optimize.verify", str(tune_runs[-1]), "--write", str(dest)] + wk
        for key in ("top", "seconds", "dt", "pitch"):
            if key in st:
                cmd += [f"--{key}", str(st[key])]
        if st.get("resets_on"):
            cmd += ["--resets-on", str(st["resets_on"])]
        if st.get("modes"):
            cmd += ["--modes", *map(str, st["modes"])]
        if st.get("calibrate"):
            cmd += ["--calibrate"]
        if st.get("unassisted"):
            cmd += ["--unassisted"]
        if st.get("first"):
            cmd += ["--first"]
        if st.get("speed"):
            cmd += ["--speed", *map(str, st["speed"])]
        return cmd, dest
    if kind == "pipeline":
        dest = out / f"{name}.yaml"
        cmd = py + ["optimize.pipeline", str(st["stages"]), "--out", str(out / name), "--base", base,
                    "--final", str(dest)] + wk
        for k, v in (st.get("stage_set") or {}).items():
            cmd += ["--stage-set", f"{k}={json.dumps(v)}"]
        return cmd, dest
    dest = Path(st["out"])
    cmd = py + ["optimize.finalize", *map(str, tune_runs if runs is None else runs), "--out", str(dest)]
    if previous is not None:
        cmd += ["--config", str(previous)]
    cmd += _sets(st.get("set"))
    for n in st.get("note", []) or []:
        cmd += ["--note", str(n)]
    return cmd, dest


def _run_stage(cmd: list[str]) -> int:
    """Run one stage's command and return its exit code (130: interrupted).

    Ctrl-C reaches the stage's process too (one process group), which ends itself consistently (a tune stage
    checkpoints and shuts its pool down), so this waits for it instead of killing it. SIGTERM to this process
    alone is passed on to the stage, then waited for the same way.
    """
    import signal
    import threading

    child = subprocess.Popen(cmd)

    def _forward(*_: Any) -> None:
        if child.poll() is None:
            child.send_signal(signal.SIGTERM)
        raise KeyboardInterrupt

    main_thread = threading.current_thread() is threading.main_thread()  # only it may set signal handlers
    old = signal.signal(signal.SIGTERM, _forward) if main_thread else None
    try:
        return child.wait()
    except KeyboardInterrupt:  # the stage got it too: wait until it has ended itself
        try:
            child.wait()
        except KeyboardInterrupt:  # a second Ctrl-C: stop the stage now
            child.kill()
            child.wait()
        return 130
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)


def _apply_chain_options(stages: list[dict], base: Path | None, final: Path | None, where: str) -> None:
    """``--base`` / ``--final``: start the first stage from BASE, write the (last) finalize stage to FINAL."""
    if base is not None:  # load_stages made sure the first stage starts from a config (verify/finalize need a tune)
        stages[0]["base"] = str(base)
    if final is not None:
        fin = [st for st in stages if st["kind"] == "finalize"]
        if not fin:
            raise ConfigError(f"--final {final}: {where} has no finalize stage")
        fin[-1]["out"] = str(final)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m optimize.pipeline", description=__doc__.split("\n\n")[0])
    ap.add_argument("stages", type=Path, help="stage file (YAML)")
    ap.add_argument("--out", required=True, type=Path, help="pipeline folder (created; reused to resume)")
    ap.add_argument("--workers", type=int, default=None, help="worker processes of the tune and verify stages")
    ap.add_argument("--base", type=Path, default=None,
                    help="start the first stage from this config instead of its own 'base' (how a pipeline "
                         "stage chains stage files)")
    ap.add_argument("--final", type=Path, default=None,
                    help="write the last finalize stage's config here instead of its own 'out'")
    ap.add_argument("--stage-set", action="append", default=[], metavar="STAGE.KEY=JSON",
                    help="override one key of one stage (repeatable; how a pipeline stage's stage_set reaches the "
                         "linked file), e.g. 'verify.speed=[1.0, 1.6]'")
    ap.add_argument("--dry-run", action="store_true", help="print the commands, run nothing")
    a = ap.parse_args(argv)
    try:
        stages = load_stages(a.stages)
        items = {}
        for item in a.stage_set:
            k, eq, v = item.partition("=")
            if not eq:
                raise ConfigError(f"--stage-set {item!r}: expected STAGE.KEY=JSON")
            try:
                items[k] = json.loads(v)
            except json.JSONDecodeError:
                items[k] = v  # a bare word (a mode name, a path)
        apply_stage_set(stages, items, "--stage-set")
        _apply_chain_options(stages, a.base, a.final, str(a.stages))
        if a.base is not None and not a.dry_run and not a.base.is_file():
            raise ConfigError(f"--base {a.base}: no such file")
        if a.out.exists() and not a.out.is_dir():
            raise ConfigError(f"--out {a.out}: exists and is not a folder")
    except (ConfigError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not a.dry_run:
        a.out.mkdir(parents=True, exist_ok=True)
    previous: Path | None = None
    tune_runs: list[Path] = []
    runs: list[Path] = []
    record: dict[str, Any] = {"stages_file": str(a.stages), "stages": []}
    for st in stages:
        cmd, hands_on = stage_command(st, a.out, previous, tune_runs, a.workers, runs)  # load_stages checked
        # the order
        if st["kind"] == "finalize":  # the wall time of every stage goes into the shipped config's header
            for name, kind, wall in _flat_walls(record["stages"]):
                cmd += ["--note", f"pipeline stage {name} ({kind}): {wall:.0f} s wall"]
            how = f"python -m optimize.pipeline {a.stages} --out {a.out}"
            how += f" --base {a.base}" if a.base is not None else ""
            how += f" --final {a.final}" if a.final is not None else ""
            cmd += ["--note", f"pipeline: {how}; "
                              f"{sum(r['wall_s'] for r in record['stages']) / 60:.1f} min before this stage"]
        done = a.out / f"{st['name']}.done.json"
        if st["kind"] in ("tune", "cocontraction", "fit", "pipeline"):
            tune_runs += tune_run_dirs([st], a.out)
            runs += tune_run_dirs([st], a.out, RUN_KINDS)
        if done.exists():
            info = json.loads(done.read_text())
            print(f"[{st['name']}] done earlier ({info['wall_s']:.0f} s)")
        elif a.dry_run:
            print(" ".join(cmd))
            info = {"command": cmd, "wall_s": 0.0}
            if st["kind"] == "pipeline":  # the nested stage file's commands, as it would run them
                rc = main(cmd[cmd.index("optimize.pipeline") + 1:] + ["--dry-run"])
                if rc != 0:
                    return rc
        else:
            if st["kind"] == "tune" and (a.out / st["name"] / "run.json").exists():
                cmd = [sys.executable, "-m", "cpgwalk.cli", "tune", "--resume", str(a.out / st["name"])]
                cmd += ["--workers", str(a.workers)] if a.workers else []
            print(f"[{st['name']}] {' '.join(cmd)}", flush=True)
            t0 = time.perf_counter()
            rc = _run_stage(cmd)
            wall = time.perf_counter() - t0
            if rc == 130:
                print(f"optimize.pipeline: interrupted in stage {st['name']}; run the same command to continue",
                      file=sys.stderr)
                return 130
            if rc != 0:
                print(f"error: stage {st['name']} exited with {rc}; fix it and run the same command to continue",
                      file=sys.stderr)
                return rc if rc in (1, 2) else 1
            info = {"command": cmd, "wall_s": wall}
            if st["kind"] == "pipeline":  # the nested stages' own wall times (all sessions), for the header
                nested = json.loads((a.out / st["name"] / "pipeline.json").read_text())
                info["stages"], info["wall_s"] = nested["stages"], max(wall, nested["total_wall_s"])
            elif st["kind"] in RUN_KINDS:  # a resumed run: its log.csv / run.json counts the earlier sessions too
                info["wall_s"] = max(wall, tune_elapsed(a.out / st["name"]))
            atomic_write_text(done, json.dumps(info, indent=1))
        record["stages"].append({"name": st["name"], "kind": st["kind"], **info})
        previous = hands_on
    total = sum(s["wall_s"] for s in record["stages"])
    record["total_wall_s"] = total
    if not a.dry_run:
        atomic_write_text(a.out / "pipeline.json", json.dumps(record, indent=1))
    print(f"pipeline finished: {len(stages)} stages, {total:.0f} s ({total / 60:.1f} min)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
