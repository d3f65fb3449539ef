"""A CMA-ES tuning run: setup, the pycma ask/tell loop, checkpoint and logs every generation, resume.

Randomness
----------
All sampling comes from one ``np.random.Generator`` seeded by ``SeedSequence(seed)`` and passed to pycma as
its ``randn`` option (:class:`GeneratorRandn`). It is pickled inside the ES, so a resumed run draws exactly
the points the uninterrupted run would have drawn. pycma's own seeding (``np.random.seed``, where 0 and None
mean "from the time") is therefore not used at all; the non-zero integer derived from the seed is still
passed as the ``seed`` option so that it is recorded in ``es.opts``. Evaluations are deterministic
(a pure function of config and objective), so the same seed gives the same log serially, in a process pool
and on dask.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import hashlib
import json
import math
import os
import platform
import sys
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from cpgwalk.config import Config, ConfigError, dump_config, load_config, read_yaml, to_dict
from cpgwalk.io import atomic_write_text, deferred_interrupts
from cpgwalk.shipped import resolve as resolve_path  # a file, else a shipped config name

from .executors import EvalPool, Outcome
from .objective import MEASURE_NAMES, TERM_NAMES, EvalJob, check_objective, evaluate, penalty_result
from .records import RunFolder, config_diff, config_hash, git_revision, tuned_name
from .settings import (
    DEFAULT_TUNE_CONFIG,
    TuneSettings,
    load_settings,
    settings_hash,
    settings_to_dict,
    settings_to_yaml,
)
from .space import ParamSpace

LOG_COLUMNS = ["generation", "evaluations", "best_cost", "median_cost", "worst_cost", "best_so_far", "sigma",
               "n_walking", "retried", "failed", "gen_wall_s", "evals_per_s", "elapsed_s"]
"""Columns of ``log.csv``; all but the last three are identical for the same seed wherever it runs."""
DETERMINISTIC_LOG_COLUMNS = LOG_COLUMNS[:8]
EVAL_HEAD = ["generation", "index", "cost", "failed", "attempts", "status", "error"]


class TuneError(RuntimeError):
    """The run cannot continue (e.g. every evaluation of a generation failed); it can be resumed."""


class GeneratorRandn:
    """pycma's ``randn(lam, N)`` option drawn from a ``np.random.Generator`` (picklable with the ES)."""

    def __init__(self, seed_seq: np.random.SeedSequence):
        self.rng = np.random.Generator(np.random.PCG64(seed_seq))

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape if shape else None)


def make_es(space: ParamSpace, settings: TuneSettings, seed: int, popsize: int) -> Any:
    """A fresh ``cma.CMAEvolutionStrategy`` on the normalised space ``[0, 1]^n`` (BoundTransform)."""
    import cma

    cma_seq = np.random.SeedSequence(seed).spawn(1)[0]
    n = space.n
    opts: dict[str, Any] = dict(settings.cma.options)
    opts.update({
        "bounds": [[0.0] * n, [1.0] * n],
        "BoundaryHandler": cma.BoundTransform,
        "randn": GeneratorRandn(cma_seq),
        "seed": int(cma_seq.generate_state(1)[0] % (2 ** 31 - 2)) + 1,  # non-zero: 0 means "time" in pycma
        "verbose": -9, "verb_disp": 0, "verb_log": 0, "verb_plot": 0, "signals_filename": "",
    })
    stds = space.cma_stds(settings.cma.sigma0)
    if stds is not None:
        opts["CMA_stds"] = list(stds)
    if popsize:
        opts["popsize"] = popsize
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=r"seed=.* will never be used")
        return cma.CMAEvolutionStrategy(list(space.x0), settings.cma.sigma0, opts)


def default_tune_config() -> Path | None:
    """``configs/tune.yaml`` of the working directory, else the one of the source tree, else None."""
    for p in (DEFAULT_TUNE_CONFIG, Path(__file__).resolve().parents[1] / DEFAULT_TUNE_CONFIG):
        if p.exists():
            return p
    return None


def _now() -> str:
    return _dt.datetime.now().astimezone().isoformat(timespec="seconds")


def _fmt_time(s: float) -> str:
    if not math.isfinite(s):
        return "?"
    s = int(round(s))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


@dataclass
class TuneRequest:
    """What the command line asks for (None: from the tuning config, or from the run on ``--resume``)."""

    out: Path
    config: str | None = None
    tune_config: str | None = None
    tune_overrides: dict[str, Any] = field(default_factory=dict)
    generations: int | None = None
    popsize: int | None = None
    seed: int | None = None
    dt: float | None = None
    config_overrides: dict[str, Any] = field(default_factory=dict)
    resume: bool = False
    stop_after: int | None = None
    quiet: bool = False
    command: list[str] = field(default_factory=list)
    fast: bool = False  # search at integrator.fast_dt_s, then confirm the best candidates at 0.1 ms
    confirm_top: int = 8  # candidates re-evaluated at 0.1 ms after a --fast search


class Tuner:
    """One run folder's optimisation. Build with :func:`setup`; then :meth:`run` with an :class:`EvalPool`."""

    def __init__(self, folder: RunFolder, base: Config, settings: TuneSettings, space: ParamSpace,
                 meta: dict, generations: int, request: TuneRequest):
        self.folder = folder
        self.base = base
        self.settings = settings
        self.space = space
        self.meta = meta
        self.generations = generations
        self.request = request
        self.eval_columns = (EVAL_HEAD + [f"term_{k}" for k in TERM_NAMES] + [f"m_{k}" for k in MEASURE_NAMES]
                             + space.names)

    @property
    def seed(self) -> int:
        return int(self.meta["seed"])

    @property
    def popsize(self) -> int:
        return int(self.meta["popsize"])

    # ------------------------------------------------------------------ state
    def _initial_state(self) -> dict:
        es = make_es(self.space, self.settings, self.seed, self.popsize)
        return {"generation": 0, "es": es, "log": [], "best": None, "evaluations": 0, "elapsed_s": 0.0,
                "stop": ""}

    def _save(self, st: dict) -> None:
        with deferred_interrupts():  # an interrupt waits until the checkpoint is whole
            self.folder.save_checkpoint({**st, "es": st["es"].pickle_dumps(), "config_hash": self.meta["config_hash"],
                                         "tune_hash": self.meta["tune_hash"]})

    def _load(self) -> dict:
        return read_checkpoint(self.folder, self.meta)

    # ------------------------------------------------------------------ the loop
    def run(self, pool: EvalPool, eval_fn: Callable[[EvalJob], dict] = evaluate) -> dict:
        """Run generations until ``self.generations`` (or ``--stop-after``, or a CMA termination).

        Returns
        -------
        dict
            ``generation`` (completed), ``best`` (cost, generation, index, values), ``status``.
        """
        resumed = self.folder.checkpoint.exists()
        st = self._load() if resumed else self._initial_state()
        if resumed:  # forget whatever the killed session wrote after its last checkpoint
            self.folder.truncate_evals(self.eval_columns, st["generation"])
            self._write_log(st)
            self._write_best(st)
        else:
            self._save(st)
        self._set_status("running", pool.description)
        say = (lambda *_: None) if self.request.quiet else (lambda m: print(m, file=sys.stderr, flush=True))
        say(f"tune {self.folder.path}: {self.space.n} parameters, popsize {st['es'].popsize}, seed {self.seed}, "
            f"{pool.description}; generation {st['generation']} of {self.generations} done")
        t_session = time.perf_counter()
        gens_done = 0
        status = "finished"
        try:
            while st["generation"] < self.generations:
                if st["stop"] and self.settings.run.stop_on_cma_termination:
                    status = f"stopped: CMA termination {st['stop']}"
                    break
                if self.request.stop_after is not None and gens_done >= self.request.stop_after:
                    status = f"stopped after {gens_done} generations (--stop-after)"
                    break
                row = self._generation(st, pool, eval_fn)
                gens_done += 1
                per_gen = (time.perf_counter() - t_session) / gens_done
                say(self._progress_line(row, per_gen * (self.generations - st["generation"])))
        except KeyboardInterrupt:
            status = "interrupted"
            raise
        except Exception as exc:
            status = f"error: {exc}"
            raise
        finally:
            self._plot(st, final=True)
            self._set_status(status, pool.description)
        if self.meta.get("fast") and st["generation"] > 0:
            from .verify import confirm_fast

            say(f"tune {self.folder.path}: confirming the {self.request.confirm_top} best candidates at the "
                f"reference step ...")
            conf = confirm_fast(self, pool, eval_fn, self.request.confirm_top)
            say(f"tune {self.folder.path}: {conf['summary']}")
        best = st["best"] or {}
        say(f"tune {self.folder.path}: {status} at generation {st['generation']}; best cost "
            f"{best.get('cost', math.nan):.6g} (generation {best.get('generation')}, index {best.get('index')})")
        return {"generation": st["generation"], "best": best, "status": status}

    def _generation(self, st: dict, pool: EvalPool, eval_fn: Callable[[EvalJob], dict]) -> dict:
        t0 = time.perf_counter()
        es = st["es"]
        gen = st["generation"] + 1
        X = es.ask()
        obj = self.settings.objective
        results: list[dict | None] = [None] * len(X)
        jobs, where = [], []
        for i, x in enumerate(X):
            try:
                jobs.append(EvalJob(self.space.decode(x), obj, (gen, i)))
                where.append(i)
            except ConfigError as exc:  # bounds inside the physical limits make this a bug; stay finite
                results[i] = penalty_result(obj, (gen, i), "error", f"decode: {exc}")
        outcomes: list[Outcome] = [Outcome(r, 1) for r in results]
        for i, o in zip(where, pool.map(eval_fn, jobs), strict=True):
            outcomes[i] = o
            results[i] = o.value if not o.failed else penalty_result(obj, (gen, i), "failed", o.error)
        if jobs and all(outcomes[i].failed for i in where):
            raise TuneError(f"generation {gen}: every evaluation failed ({outcomes[where[0]].error}); "
                            f"nothing was recorded for it, resume when the workers are back")
        if all(r["status"] == "error" for r in results):
            raise TuneError(f"generation {gen}: every evaluation raised inside the simulator, e.g. "
                            f"{results[0]['error']}")
        costs = [float(r["cost"]) for r in results]
        es.tell(X, costs)
        # ---- bookkeeping: evals.csv, then the checkpoint (the commit point), then log and best
        rows = []
        for i, (x, r, o) in enumerate(zip(X, results, outcomes, strict=True)):
            rows.append({"generation": gen, "index": i, "cost": costs[i], "failed": int(o.failed),
                         "attempts": o.attempts, "status": r["status"],
                         "error": " ".join(str(r["error"]).split())[:300],
                         **{f"term_{k}": float(v) for k, v in r["terms"].items()},
                         **{f"m_{k}": float(v) for k, v in r["measures"].items()},
                         **self.space.as_dict(x)})
        i_best = int(np.argmin(costs))
        improved = st["best"] is None or costs[i_best] < st["best"]["cost"]
        if improved:
            st["best"] = {"cost": costs[i_best], "generation": gen, "index": i_best,
                          "u": [float(v) for v in X[i_best]], "values": self.space.as_dict(X[i_best]),
                          "status": results[i_best]["status"], "terms": results[i_best]["terms"],
                          "measures": results[i_best]["measures"]}
        wall = time.perf_counter() - t0
        st["generation"] = gen
        st["evaluations"] += len(X)
        st["elapsed_s"] += wall
        st["stop"] = ", ".join(f"{k}={v}" for k, v in es.stop().items())
        row = {"generation": gen, "evaluations": st["evaluations"], "best_cost": costs[i_best],
               "median_cost": float(np.median(costs)), "worst_cost": float(np.max(costs)),
               "best_so_far": st["best"]["cost"], "sigma": float(es.sigma),
               "n_walking": sum(r["status"] == "walking" for r in results),
               "retried": sum(o.retried for o in outcomes), "failed": sum(o.failed for o in outcomes),
               "gen_wall_s": wall, "evals_per_s": len(X) / wall if wall > 0 else math.inf,
               "elapsed_s": st["elapsed_s"]}
        st["log"].append(row)
        self.folder.append_evals(self.eval_columns, rows)
        self._save(st)
        self._write_log(st)
        if improved:
            self._write_best(st)
        self._plot(st)
        return row

    # ------------------------------------------------------------------ outputs
    def _write_log(self, st: dict) -> None:
        self.folder.write_table(self.folder.log, LOG_COLUMNS, st["log"])

    def _write_best(self, st: dict) -> None:
        b = st["best"]
        if b is None:
            return
        cfg = dataclasses.replace(self.space.decode(np.array(b["u"])), name=tuned_name(self.base.name))
        terms = ", ".join(f"{k} {v:.4g}" for k, v in b["terms"].items())
        header = "\n".join([
            f"cpgwalk tune: best parameters of run {self.folder.path}",
            f"command: {' '.join(self.request.command) or '(python API)'}",
            f"generation {b['generation']}, evaluation {b['index']}: cost {b['cost']:.6g} ({b['status']})",
            f"terms: {terms}",
            f"wall time: {st['elapsed_s']:.1f} s of tuning; written {_now()}",
            f"run seed {self.seed}, popsize {self.popsize}; tuned: {', '.join(self.space.names)}",
        ])
        self.folder.write_best(cfg, header, b)

    def _plot(self, st: dict, final: bool = False) -> None:
        every = self.settings.run.plot_every
        g = st["generation"]
        if st["log"] and (final or (every and g % every == 0)):
            from .plot import plot_convergence

            plot_convergence(st["log"], self.folder.plot, title=str(self.folder.path.name))

    def _set_status(self, status: str, executor: str) -> None:
        self.meta["status"] = status
        self.meta["sessions"][-1]["executor"] = executor
        self.meta["sessions"][-1]["status"] = status
        self.meta["sessions"][-1]["updated"] = _now()
        self.folder.write_meta(self.meta)

    def _progress_line(self, r: dict, eta_s: float) -> str:
        extra = f"  retried {r['retried']} failed {r['failed']}" if r["retried"] or r["failed"] else ""
        return (f"gen {r['generation']:4d}/{self.generations}  best {r['best_cost']:.5g}  median "
                f"{r['median_cost']:.5g}  best-so-far {r['best_so_far']:.5g}  sigma {r['sigma']:.3g}  "
                f"walking {r['n_walking']}  {r['evals_per_s']:.1f} evals/s  ETA {_fmt_time(eta_s)}{extra}")


# ----------------------------------------------------------------------------------------------- setup
def read_checkpoint(folder: RunFolder, meta: dict) -> dict:
    """The run's checkpoint with the CMA-ES unpickled, checked against ``run.json``.

    Raises
    ------
    ConfigError
        One line naming the file: missing, empty, truncated, another format, a field of the wrong type, an ES
        that cannot be unpickled, or hashes that differ from ``run.json``'s.
    """
    import pickle

    st = folder.load_checkpoint()
    if st.get("config_hash") != meta["config_hash"] or st.get("tune_hash") != meta["tune_hash"]:
        raise ConfigError(f"{folder.checkpoint}: belongs to another config or tuning config than run.json")
    try:
        es = pickle.loads(st["es"])
    except Exception as exc:  # a damaged pickle inside a readable checkpoint
        raise ConfigError(f"{folder.checkpoint}: field es is not a readable CMA-ES ({type(exc).__name__}: "
                          f"{' '.join(str(exc).split())[:200]})") from None
    if not (hasattr(es, "ask") and hasattr(es, "tell")):
        raise ConfigError(f"{folder.checkpoint}: field es is a {type(es).__name__}, not a CMA-ES")
    st["es"] = es
    return st


def resumed_target(meta: dict) -> int | None:
    """The run's own target: the generations recorded by its last session that recorded one (None if none)."""
    for sess in reversed(meta.get("sessions") or []):
        g = sess.get("generations_target") if isinstance(sess, dict) else None
        if isinstance(g, int) and not isinstance(g, bool) and g >= 1:
            return g
    return None


def _tune_hash(settings: TuneSettings, space: ParamSpace) -> str:
    blob = json.dumps({"settings": settings_hash(settings), "space": space.table()}, sort_keys=True, default=repr)
    return hashlib.sha256(blob.encode()).hexdigest()


def _versions() -> dict[str, str]:
    import cma

    import cpgwalk

    return {"python": platform.python_version(), "numpy": np.__version__, "cma": cma.__version__,
            "cpgwalk": cpgwalk.__version__}


def setup(req: TuneRequest) -> Tuner:
    """Load and check everything, create (or check, on resume) the run folder; return the :class:`Tuner`.

    Raises
    ------
    ConfigError
        Bad config, tuning config, parameter name or bound; an existing run without ``--resume``; on resume, a
        config or tuning config that differs from the run's (the message lists the differences).
    """
    from cpgwalk.validate import check_out_dir

    folder = RunFolder(req.out)
    meta: dict = folder.read_meta() if req.resume else {}
    if req.resume:
        done = read_checkpoint(folder, meta)["generation"]  # a folder without a readable checkpoint is refused
    else:
        check_out_dir(folder.path, "--out")
        if folder.holds_run() or folder.checkpoint.exists():
            raise ConfigError(f"--out {folder.path}: already holds a run; continue it with --resume {folder.path} "
                              f"or choose another folder")
    config_path = req.config or meta.get("config_path")
    if not config_path:
        raise ConfigError("a CONFIG file is needed (e.g. configs/paper.yaml)")
    if req.resume:
        tune_path = req.tune_config or meta.get("tune_config_path")
        overrides = req.tune_overrides or meta.get("tune_overrides", {})
    else:
        tune_path = req.tune_config or default_tune_config()
        overrides = req.tune_overrides
    settings = load_settings(tune_path, overrides)
    check_objective(settings.objective)
    fast = bool(req.fast or (req.resume and meta.get("fast")))
    if fast and req.dt is not None:
        raise ConfigError(f"--fast and --dt {req.dt:g} exclude each other (--fast searches at the config's "
                          f"integrator.fast_dt_s)")
    dt = req.dt if req.dt is not None else (meta.get("dt_s") if req.resume else None)
    if dt is None and settings.run.dt_s > 0:
        dt = settings.run.dt_s
    cfg_over = dict(req.config_overrides or (meta.get("config_overrides", {}) if req.resume else {}))
    if fast:
        from cpgwalk.fast import fast_overrides

        cfg_over = fast_overrides(config_path, cfg_over)  # integrator.dt_s = fast_dt_s, checked
        dt = cfg_over["integrator.dt_s"]
    if req.confirm_top < 1:
        raise ConfigError(f"--confirm-top {req.confirm_top}: must be >= 1")
    if dt is not None:
        if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not (math.isfinite(dt) and dt > 0):
            raise ConfigError(f"--dt {dt}: must be a finite step > 0 [s]")
        cfg_over["integrator.dt_s"] = float(dt)
    base = load_config(config_path, overrides=cfg_over or None)
    space = ParamSpace.from_settings(settings.space, base)
    c_hash, t_hash = config_hash(base), _tune_hash(settings, space)
    if req.generations is not None:
        generations = req.generations
    elif req.resume:  # the run's own target, not the tuning config's default
        generations = resumed_target(meta) or settings.run.generations
    else:
        generations = settings.run.generations
    if req.resume and not req.quiet and req.generations is not None and generations < done:
        print(f"warning: --resume {folder.path}: --generations {generations} is below the {done} generations "
              f"done; nothing to run", file=sys.stderr)
    session = {"command": req.command, "cwd": os.getcwd(), "started": _now(), "git": git_revision(),
               "host": platform.node(), "generations_target": None}
    if req.resume:
        _check_resume(folder, meta, base, settings, c_hash, t_hash, req)
        first = meta["sessions"][0]["git"]
        if first.get("commit") != session["git"]["commit"] or first.get("dirty") or session["git"]["dirty"]:
            print(f"warning: --resume {folder.path}: the code may differ from the run's first session (git "
                  f"{first.get('commit')}{' dirty' if first.get('dirty') else ''} -> {session['git']['commit']}"
                  f"{' dirty' if session['git']['dirty'] else ''}); the resumed part reproduces the uninterrupted "
                  f"run only with the same code", file=sys.stderr)
        meta["sessions"].append(session)
    else:
        seed = req.seed if req.seed is not None else settings.run.seed
        popsize = req.popsize if req.popsize is not None else settings.run.popsize
        if popsize == 1 or popsize < 0:
            raise ConfigError(f"--popsize {popsize}: need at least 2 (or 0 for pycma's default)")
        if seed < 0:
            raise ConfigError(f"--seed {seed}: must be >= 0")
        folder.path.mkdir(parents=True, exist_ok=True)
        meta = {"tool": "cpgwalk tune", "created": _now(), "config_path": str(resolve_path(config_path).resolve()),
                "tune_config_path": None if tune_path is None else str(resolve_path(tune_path).resolve()),
                "tune_overrides": overrides, "config_overrides": dict(req.config_overrides or {}),
                "dt_s": base.integrator.dt_s, "seed": int(seed), "popsize": int(popsize), "n_params": space.n,
                "parameters": space.names, "config_hash": c_hash, "tune_hash": t_hash, "versions": _versions(),
                "status": "created", "sessions": [session]}
        if fast:
            from cpgwalk.fast import fast_info

            meta["fast"] = True
            meta["integration"] = fast_info(base, True)
        dump_config(base, folder.config, f"cpgwalk tune: resolved base config of run {folder.path}\n"
                                         f"from {config_path} (integrator.dt_s = {base.integrator.dt_s})")
        atomic_write_text(folder.tune, settings_to_yaml(settings))
        folder.write_table(folder.space, ["name", "kind", "lo", "hi", "scale", "step", "x0", "periodic"],
                           space.table())
    meta["sessions"][-1]["generations_target"] = generations
    if meta.get("popsize") == 0:  # record pycma's default once known
        meta["popsize"] = int(make_es(space, settings, meta["seed"], 0).popsize)
    folder.write_meta(meta)
    return Tuner(folder, base, settings, space, meta, generations, req)


def _check_resume(folder: RunFolder, meta: dict, base: Config, settings: TuneSettings, c_hash: str, t_hash: str,
                  req: TuneRequest) -> None:
    if c_hash != meta["config_hash"]:
        # the stored file as written (not re-loaded: the schema may have gained keys since)
        diff = config_diff(read_yaml(folder.config), to_dict(base)) if folder.config.exists() else []
        raise ConfigError(f"--resume {folder.path}: the config does not match the run's (hash "
                          f"{meta['config_hash'][:12]} vs {c_hash[:12]}); differences (run -> now): "
                          f"{'; '.join(diff) or 'unknown'}")
    if t_hash != meta["tune_hash"]:
        diff = config_diff(read_yaml(folder.tune), settings_to_dict(settings)) if folder.tune.exists() else []
        raise ConfigError(f"--resume {folder.path}: the tuning config does not match the run's (hash "
                          f"{meta['tune_hash'][:12]} vs {t_hash[:12]}); differences (run -> now): "
                          f"{'; '.join(diff) or 'the parameter space (bounds or start values)'}")
    for key, val in (("seed", req.seed), ("popsize", req.popsize)):
        if val is not None and int(val) != int(meta[key]) and not (key == "popsize" and val == 0):
            raise ConfigError(f"--resume {folder.path}: --{key} {val} differs from the run's {key} {meta[key]}")
