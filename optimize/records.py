"""The run folder of a tuning run: every file, written atomically, and read back on ``--resume``.

=================== ==========================================================================================
file                content
=================== ==========================================================================================
``run.json``        the command of every session, git revision, seed, popsize, hashes of the config and of
                    the tuning config, versions, status
``config.yaml``     the resolved base config (after ``--dt``), loadable by ``cpgwalk simulate``
``tune.yaml``       the resolved tuning config
``space.csv``       the tuned parameters: name, kind, lo, hi, scale, step, x0, periodic
``checkpoint.pkl``  after every generation: the pickled CMA-ES (its sampling Generator included), the log
                    rows, the best evaluation and the counters; the one source of truth on resume
``log.csv``         one row per generation (rewritten from the checkpoint's rows)
``evals.csv``       one row per evaluation: cost, failed/attempts, status, every term and measure, and the
                    parameter values (appended per generation; truncated to the checkpoint on resume); a
                    measure that is not defined (e.g. no complete gait cycle) is an empty cell
``best.yaml``       the best parameters as a complete config (header: command, generation, cost, wall time)
``best.json``       cost terms and measures of the best evaluation
``convergence.png`` best-so-far, generation best and median cost, and sigma, per generation
=================== ==========================================================================================

Order of writes per generation: ``evals.csv`` -> ``checkpoint.pkl`` -> ``log.csv`` -> ``best.*``; a kill -9
anywhere loses at most the generation in flight.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import pickle
import subprocess
from pathlib import Path
from typing import Any, Iterable

from cpgwalk.config import Config, ConfigError, dump_config, to_dict
from cpgwalk.io import atomic_write_bytes, atomic_write_text, write_json

CHECKPOINT_FORMAT = 1
META_KEYS = ("config_path", "seed", "popsize", "config_hash", "tune_hash", "sessions")
"""Keys of ``run.json`` that ``--resume`` reads."""


def _short(v: Any) -> str:
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "..."


def write_result(out: Path, write: Path | None, cfg: Config, note: str, label: str) -> None:
    """A tool run's result (``optimize.cocontraction``, ``optimize.fit``): ``out/best.yaml`` (as a tune run's, for
    finalize) and, if given, ``write``, both with the body as a preset reference and ``note`` as the header."""
    dump_config(cfg, out / "best.yaml", note, reference_body=True)
    if write is not None:
        dump_config(cfg, write, note, reference_body=True)
        print(f"wrote {write} ({label})")


def tuned_name(name: str) -> str:
    """The ``name`` of a tuning run's best.yaml: ``<base>_tuned``, once (a chain of runs does not pile suffixes)."""
    return name if name.endswith("_tuned") else f"{name}_tuned"


def config_hash(cfg: Config) -> str:
    """SHA-256 of the resolved config (every value, body inline; comments and key order do not matter)."""
    from cpgwalk.experiments.cache import without_fast_step  # integrator.fast_dt_s changes no evaluation

    return hashlib.sha256(json.dumps(without_fast_step(to_dict(cfg)), sort_keys=True,
                                     default=repr).encode()).hexdigest()


def config_diff(a: Any, b: Any, prefix: str = "", limit: int = 8) -> list[str]:
    """Dotted keys where two ``to_dict`` trees differ, as ``key: a -> b`` (at most ``limit``)."""
    out: list[str] = []
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            out += config_diff(a.get(k), b.get(k), f"{prefix}.{k}" if prefix else str(k), limit - len(out))
            if len(out) >= limit:
                break
    elif a != b and not (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b)):
        out.append(f"{prefix}: {a!r} -> {b!r}")
    return out[:limit]


def git_revision(where: Path | None = None) -> dict[str, Any]:
    """``{"commit": sha or None, "dirty": bool or None}`` of the repository holding ``where``."""
    where = where or Path(__file__).resolve().parent
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=where, capture_output=True, text=True,
                             timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=where,
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip() != ""
        return {"commit": sha, "dirty": dirty}
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "dirty": None}


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        if not math.isfinite(v):
            return ""  # not defined (e.g. no gait cycle to measure): an empty cell, never nan/inf in a file
        return repr(v)  # shortest round-trip representation: logs compare exactly
    if isinstance(v, bool):
        return str(int(v))
    return str(v)


def _csv_text(columns: list[str], rows: Iterable[dict], header: bool) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    if header:
        w.writerow(columns)
    for r in rows:
        w.writerow([_fmt(r.get(c, "")) for c in columns])
    return buf.getvalue()


def read_csv(path: Path) -> list[dict[str, str]]:
    """Rows of a CSV file as dicts of strings (incomplete trailing rows are dropped)."""
    if not path.exists():
        return []
    with open(path, newline="") as fh:
        r = csv.reader(fh)
        try:
            cols = next(r)
        except StopIteration:
            return []
        return [dict(zip(cols, row, strict=True)) for row in r if len(row) == len(cols)]


class RunFolder:
    """Paths and atomic I/O of one run folder (see the module docstring)."""

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        self.run_json = self.path / "run.json"
        self.config = self.path / "config.yaml"
        self.tune = self.path / "tune.yaml"
        self.space = self.path / "space.csv"
        self.checkpoint = self.path / "checkpoint.pkl"
        self.log = self.path / "log.csv"
        self.evals = self.path / "evals.csv"
        self.best_yaml = self.path / "best.yaml"
        self.best_json = self.path / "best.json"
        self.plot = self.path / "convergence.png"

    def holds_run(self) -> bool:
        return self.run_json.exists()

    # ------------------------------------------------------------------ metadata
    def write_meta(self, meta: dict) -> None:
        atomic_write_text(self.run_json, json.dumps(meta, indent=2, default=str) + "\n")

    def read_meta(self) -> dict:
        """``run.json``, checked: a readable JSON object with the keys a resume needs.

        Raises
        ------
        ConfigError
            One line naming the folder or file: no run there, not a folder, unreadable, not JSON, keys missing.
        """
        if not self.path.exists():
            raise ConfigError(f"--resume {self.path}: no such folder")
        if not self.path.is_dir():
            raise ConfigError(f"--resume {self.path}: is a file, not a run folder")
        if not self.run_json.is_file():
            raise ConfigError(f"--resume {self.path}: no run there (run.json missing)")
        try:
            meta = json.loads(self.run_json.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            raise ConfigError(f"{self.run_json}: not readable as JSON ({type(exc).__name__}: "
                              f"{' '.join(str(exc).split())[:200]})") from None
        if not isinstance(meta, dict):
            raise ConfigError(f"{self.run_json}: expected a JSON object, got {type(meta).__name__}")
        missing = [k for k in META_KEYS if k not in meta]
        if missing:
            raise ConfigError(f"{self.run_json}: not a run record of cpgwalk tune (missing {', '.join(missing)})")
        if not isinstance(meta["sessions"], list) or not meta["sessions"] \
                or not all(isinstance(x, dict) for x in meta["sessions"]):
            raise ConfigError(f"{self.run_json}: sessions must be a non-empty list of session records")
        for k in ("seed", "popsize"):
            if isinstance(meta[k], bool) or not isinstance(meta[k], int) or meta[k] < 0:
                raise ConfigError(f"{self.run_json}: {k} = {meta[k]!r}, expected an integer >= 0")
        return meta

    # ------------------------------------------------------------------ checkpoint
    def save_checkpoint(self, state: dict) -> None:
        atomic_write_bytes(self.checkpoint, pickle.dumps({"format": CHECKPOINT_FORMAT, **state}))

    def load_checkpoint(self) -> dict:
        """The checkpoint, checked (format, the fields a resume needs, their types); the ES stays pickled.

        Raises
        ------
        ConfigError
            One line naming the file: missing (the run folder is then refused, never restarted over), empty,
            truncated, not a checkpoint, another format, or a field of the wrong type.
        """
        f = self.checkpoint
        if not f.is_file():
            raise ConfigError(f"--resume {self.path}: checkpoint.pkl missing, so the run cannot be continued "
                              f"(it is not restarted over); start a new run with another --out")
        try:
            data = f.read_bytes()
            if not data:
                raise ConfigError(f"{f}: empty file, not a checkpoint")
            state = pickle.loads(data)
        except ConfigError:
            raise
        except Exception as exc:  # UnpicklingError, EOFError, ValueError, ImportError, ...: a broken file
            raise ConfigError(f"{f}: not a readable checkpoint ({type(exc).__name__}: "
                              f"{' '.join(str(exc).split())[:200] or 'truncated?'})") from None
        if not isinstance(state, dict):
            raise ConfigError(f"{f}: not a checkpoint (a {type(state).__name__}, expected a mapping)")
        if state.get("format") != CHECKPOINT_FORMAT:
            raise ConfigError(f"{f}: checkpoint format {state.get('format')} "
                              f"(this version reads {CHECKPOINT_FORMAT})")
        for key, types, what in (("generation", int, "an integer >= 0"), ("evaluations", int, "an integer >= 0"),
                                 ("es", bytes, "the pickled CMA-ES"), ("log", list, "a list of rows"),
                                 ("elapsed_s", (int, float), "a number"), ("stop", str, "a string")):
            v = state.get(key, None)
            if key not in state or isinstance(v, bool) or not isinstance(v, types) \
                    or (types is int and v < 0):
                raise ConfigError(f"{f}: field {key} = {_short(v)}, expected {what}")
        if len(state["log"]) != state["generation"]:
            raise ConfigError(f"{f}: {len(state['log'])} log rows for generation {state['generation']}")
        if state.get("best") is not None and not isinstance(state["best"], dict):
            raise ConfigError(f"{f}: field best = {_short(state['best'])}, expected a mapping or None")
        return state

    # ------------------------------------------------------------------ tables
    def write_table(self, path: Path, columns: list[str], rows: list[dict]) -> None:
        atomic_write_text(path, _csv_text(columns, rows, header=True))

    def append_evals(self, columns: list[str], rows: list[dict]) -> None:
        """Append one generation's evaluations (header first if the file is new), fsynced."""
        new = not self.evals.exists() or self.evals.stat().st_size == 0
        with open(self.evals, "a", newline="") as fh:
            fh.write(_csv_text(columns, rows, header=new))
            fh.flush()
            os.fsync(fh.fileno())

    def truncate_evals(self, columns: list[str], generation: int) -> None:
        """Keep only complete rows of generations <= ``generation`` (after a kill)."""
        rows = [r for r in read_csv(self.evals) if _as_int(r.get("generation")) <= generation]
        self.write_table(self.evals, columns, rows)

    # ------------------------------------------------------------------ best
    def write_best(self, cfg: Config, header: str, info: dict) -> None:
        dump_config(cfg, self.best_yaml, header)
        write_json(self.best_json, info)


def _as_int(s: Any) -> float:
    try:
        return int(s)
    except (TypeError, ValueError):
        return math.inf
