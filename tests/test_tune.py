"""Tests of the CMA-ES tuner (optimize/): parameter space, objective, resume, parallel evaluation, retries,
phase-reset calibration. Tiny problems: popsize 5, 3 generations, 0.5 s rollouts at dt = 5e-4 s."""

from __future__ import annotations

import csv
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from faults import FaultInjector

from cpgwalk.config import MUSCLES, ConfigError, load_config, to_dict
from optimize.executors import EvalPool, SerialExecutor, open_pool
from optimize.objective import TERM_NAMES, EvalJob, evaluate, penalty_result, total_cost, worst_terms
from optimize.records import RunFolder
from optimize.runner import DETERMINISTIC_LOG_COLUMNS, TuneRequest, setup
from optimize.settings import load_settings, settings_hash
from optimize.space import CATALOGUE, GROUPS, ParamSpace

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "configs" / "paper.yaml")
STIFF = str(ROOT / "configs" / "tuned_stiff.yaml")  # a walking gait at DT: it makes foot-contact events to calibrate on
DT = 5e-4  # 0.05 s and 0.08 s delays = 100 and 160 steps

TINY = {
    "space": {"include": ["K_phi", "weights12", "posture_gains"]},
    "objective": {"seconds": 0.5, "transient_s": 0.1},
    "run": {"generations": 3, "popsize": 5, "seed": 7, "dt_s": DT, "plot_every": 0},
}


@pytest.fixture(scope="module")
def tiny_tune(tmp_path_factory) -> str:
    p = tmp_path_factory.mktemp("tune") / "tune_tiny.yaml"
    p.write_text(yaml.safe_dump(TINY))
    return str(p)


@pytest.fixture(scope="module")
def paper() -> object:
    return load_config(PAPER, overrides={"integrator.dt_s": DT})


def _tune(args: list[str]) -> int:
    from optimize.cli import tune_main

    return tune_main(args)


def _log(run: Path) -> list[tuple]:
    with open(run / "log.csv") as fh:
        return [tuple(r[c] for c in DETERMINISTIC_LOG_COLUMNS) for r in csv.DictReader(fh)]


def _evals(run: Path, columns: tuple[str, ...] = ("generation", "index", "cost", "status")) -> list[tuple]:
    with open(run / "evals.csv") as fh:
        return [tuple(r[c] for c in columns) for r in csv.DictReader(fh)]


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory, tiny_tune) -> Path:
    """The reference: 3 generations, in this process, through the ``cpgwalk`` command line (plugin)."""
    from cpgwalk.cli import main

    run = tmp_path_factory.mktemp("serial") / "run"
    assert main(["tune", PAPER, "--tune-config", tiny_tune, "--out", str(run), "--workers", "1", "--quiet"]) == 0
    return run


# ============================================================================================ space
def test_space_groups_match_the_paper(paper):
    assert len(CATALOGUE) == 66 and len(GROUPS["all"]) == 66
    sizes = {"K_phi": 1, "pulses": 10, "weights12": 12, "weights45": 45, "reset": 2, "posture": 8,
             "posture_gains": 6}
    assert {g: len(GROUPS[g]) for g in sizes} == sizes
    # weights12 are exactly the weights configs/paper.yaml leaves non-zero (Appendix A.1)
    nonzero = {f"weights.{m}[{i}]" for m in MUSCLES for i, w in enumerate(paper.nervous.weights[m]) if w != 0}
    assert set(GROUPS["weights12"]) == nonzero


def test_space_encode_decode_round_trip_and_bounds(paper):
    settings = load_settings({"space": {"include": ["all"], "bounds": {"K_phi": {"lo": 0.5, "hi": 10.0,
                                                                                   "scale": "log"}}}})
    space = ParamSpace.from_settings(settings.space, paper)
    assert space.n == 66 and space.params[0].scale == "log"
    # the base config is the start point, and decodes back to itself
    x0 = space.x0
    assert np.all((x0 >= 0) & (x0 <= 1))
    np.testing.assert_allclose(space.values(space.decode(x0)), space.values(paper), rtol=0, atol=1e-12)
    rng = np.random.default_rng(0)
    two_pi = 2 * math.pi
    for _ in range(20):
        u = rng.random(space.n)
        cfg = space.decode(u)
        np.testing.assert_allclose(space.encode(cfg), u, rtol=0, atol=1e-9)
        v = space.values(cfg)
        for p, val in zip(space.params, v, strict=True):
            if p.periodic:  # bounds may straddle 2 pi (start 6.10 +- 0.5): wrapped into [0, 2 pi)
                assert 0 <= val < two_pi
                assert (val - p.lo) % two_pi <= p.hi - p.lo + 1e-9
            else:
                assert p.lo <= val <= p.hi
    # outside [0, 1]: clipped to the bounds
    lo_cfg, hi_cfg = space.decode(np.full(space.n, -3.0)), space.decode(np.full(space.n, 4.0))
    for p, a, b in zip(space.params, space.values(lo_cfg), space.values(hi_cfg), strict=True):
        if not p.periodic:
            assert (a, b) == pytest.approx((p.lo, p.hi))
    # values outside the tuned set are untouched
    sub = ParamSpace.from_settings(load_settings({"space": {"include": ["weights.SO[1]", "posture.K_trunk_GM"]}}).space,
                                   paper)
    cfg = sub.decode(np.array([1.0, 0.0]))
    assert cfg.nervous.weights["SO"][1] == 2.0 and cfg.nervous.posture.K_trunk_GM == -5.0
    assert cfg.nervous.weights["GC"] == paper.nervous.weights["GC"] and cfg.body == paper.body


def test_space_selection_order_exclude_and_overrides(paper):
    s = load_settings({"space": {"include": ["posture.K_trunk_GM", "nervous.K_phi", "weights12"],
                                 "exclude": ["weights.SO[1]"],
                                 "bounds": {"weights12": {"hi": 1.5}, "weights.IL[2]": {"hi": 3.0, "step": 0.3}}}})
    space = ParamSpace.from_settings(s.space, paper)
    assert space.names[0] == "K_phi" and space.names[-1] == "posture.K_trunk_GM"  # canonical order
    assert "weights.SO[1]" not in space.names and space.n == 1 + 11 + 1
    by = {p.name: p for p in space.params}
    assert (by["weights.IL[2]"].lo, by["weights.IL[2]"].hi) == (0.0, 3.0)  # name over group over kind
    assert by["weights.GM[4]"].hi == 1.5
    stds = space.cma_stds(0.2)
    assert stds[space.names.index("weights.IL[2]")] == pytest.approx(0.3 / 3.0 / 0.2)
    assert stds[0] == 1.0


@pytest.mark.parametrize("space, match", [
    ({"include": ["weights.XX[1]"]}, r"unknown parameter or group 'weights.XX\[1\]'.*groups are .*weights12"),
    ({"include": ["posture.K_trunk_gm"]}, r"did you mean posture.K_trunk_GM"),
    ({"include": ["K_phi"], "bounds": {"weights.SO[7]": {"hi": 3}}}, r"space.bounds: unknown parameter"),
    ({"include": ["K_phi"], "bounds": {"K_phi": {"lo": -1.0, "hi": 2.0}}},
     r"K_phi: lo = -1.0: allowed range .*\[0.0, 100.0\]"),
    ({"include": ["weights12"], "defaults": {"weight": {"lo": -0.5}}},
     r"lo = -0.5: allowed range for weight is \[0.0, inf\]"),
    ({"include": ["pulses"], "defaults": {"pulse_width": {"hi": 7.0}}},
     r"width_rad\[0\]: hi = 7.0: allowed range .*\(0.0, 6.28"),
    ({"include": ["weights12"], "bounds": {"weights.SO[1]": {"hi": 1.0}}},
     r"start value weights.SO\[1\] = 1.26 .* outside"),
    ({"include": ["K_phi"], "bounds": {"K_phi": {"lo": 3.0, "hi": 2.0}}}, r"need finite lo < hi"),
    ({"include": ["K_phi"], "bounds": {"K_phi": {"scale": "log"}}}, r"scale log needs lo > 0"),
    ({"include": ["reset"], "bounds": {"reset": {"lo": 0.0, "hi": 7.0}}}, r"spans more than 2 pi"),
    ({"include": ["K_phi"], "defaults": {"K_phee": {"lo": 0.0}}}, r"unknown key\(s\) K_phee; valid keys are K_phi"),
    ({"include": []}, r"parameter space is empty"),
])
def test_bad_parameter_name_or_bound_is_a_clear_error(paper, space, match):
    with pytest.raises(ConfigError, match=match):
        ParamSpace.from_settings(load_settings({"space": space}).space, paper)


def test_bad_tuning_config_is_a_clear_error(tmp_path):
    with pytest.raises(ConfigError, match=r"objective.terms: unknown key\(s\) speeed; valid keys are survive"):
        load_settings({"objective": {"terms": {"speeed": {"weight": 1}}}})
    with pytest.raises(ConfigError, match=r"run.popsize = 4.5: expected an integer"):
        load_settings({"run": {"popsize": 4.5}})
    with pytest.raises(ConfigError, match=r"cma.options.tolfunn: not a pycma option; did you mean tolfun"):
        load_settings({"cma": {"options": {"tolfunn": 1e-9}}})
    with pytest.raises(ConfigError, match=r"cma.options.seed: set by the tuner"):
        load_settings({"cma": {"options": {"seed": 3}}})
    bad = tmp_path / "t.yaml"
    bad.write_text(yaml.safe_dump({"space": {"include": ["nope"]}}))
    assert _tune([PAPER, "--tune-config", str(bad), "--out", str(tmp_path / "r"), "--quiet"]) == 2
    assert not (tmp_path / "r").exists()  # nothing written on a config error


def test_configs_tune_yaml_is_the_builtin_default():
    assert settings_hash(load_settings(ROOT / "configs" / "tune.yaml")) == settings_hash(load_settings(None))
    load_settings(ROOT / "configs" / "tune_smoke.yaml")


# ======================================================================================== objective
def test_cost_is_the_weighted_sum_of_finite_terms(paper):
    import dataclasses

    from cpgwalk.config import Push

    short = load_settings({"objective": {"seconds": 0.4, "transient_s": 0.1, "terms": {"effort": {"weight": 0.5}}}})
    obj = short.objective
    r = evaluate(EvalJob(paper, obj, (1, 0)))
    assert set(r["terms"]) == set(TERM_NAMES) and math.isfinite(r["cost"])
    assert r["cost"] == pytest.approx(sum(getattr(obj.terms, k).weight * v for k, v in r["terms"].items()))
    assert r["cost"] == pytest.approx(total_cost(r["terms"], obj))
    assert r["status"] == "walking" and r["terms"]["survive"] == 0 and r["terms"]["fall"] == 0
    assert r["terms"]["speed"] == pytest.approx(((r["measures"]["speed_mps"] - 1.4) / 0.1) ** 2)
    assert r["terms"]["effort"] == pytest.approx(r["measures"]["effort"])
    # a run that falls (a 2 kN backward shove): survive in (0, 1), gait terms at their caps, finite cost
    # that still rewards the time survived
    long = load_settings({"objective": {"seconds": 3.0, "transient_s": 0.1}}).objective
    shoved = dataclasses.replace(paper, scenario=dataclasses.replace(
        paper.scenario, push=Push(force_N=-2000.0, start_s=0.1, duration_s=0.3)))
    fell = evaluate(EvalJob(shoved, long, (1, 0)))
    assert fell["status"] in ("fell", "diverged") and 0 < fell["terms"]["survive"] < 1
    assert fell["terms"]["fall"] == 1 and fell["terms"]["cycle"] == 25.0
    worst = total_cost(worst_terms(long), long)
    assert math.isfinite(worst) and fell["cost"] == pytest.approx(worst - 100 * (1 - fell["terms"]["survive"]))
    # an exception inside the simulation is the parameters' result: finite penalty, status error
    broken = dataclasses.replace(paper, scenario=dataclasses.replace(paper.scenario, initial_state="/nonexistent.npz"))
    e = evaluate(EvalJob(broken, long, (1, 1)))
    assert e["status"] == "error" and e["cost"] == worst and e["error"]
    assert penalty_result(long, (0, 0), "failed", "x")["cost"] == worst


def test_robustness_term_runs_the_push_set(paper):
    obj = load_settings({"objective": {
        "seconds": 0.4, "transient_s": 0.1, "terms": {"robustness": {"weight": 10.0}},
        "pushes": {"fwd": {"force_N": 50.0, "start_s": 0.1, "duration_s": 0.1},
                   "huge": {"force_N": -5000.0, "start_s": 0.1, "duration_s": 0.2}}}}).objective
    r = evaluate(EvalJob(paper, obj, (0, 0)))
    assert r["status"] == "walking"
    assert r["measures"]["push_survived"] == 1.0  # the small push survived, the huge one not
    assert 0 < r["terms"]["robustness"] < 0.5
    with pytest.raises(ConfigError, match="not inside the push rollout"):
        from optimize.objective import check_objective

        check_objective(load_settings({"objective": {"seconds": 0.4, "transient_s": 0.1, "terms": {
            "robustness": {"weight": 1.0}}, "pushes": {"late": {"force_N": 50.0, "start_s": 0.5}}}}).objective)


# ===================================================================================== run + resume
def test_run_folder_contents(serial_run, paper, tiny_tune):
    f = RunFolder(serial_run)
    for p in (f.run_json, f.config, f.tune, f.space, f.checkpoint, f.log, f.evals, f.best_yaml, f.best_json, f.plot):
        assert p.exists(), p
    meta = f.read_meta()
    assert meta["status"] == "finished" and meta["seed"] == 7 and meta["popsize"] == 5
    # the command line as typed (issue 13: it used to be rebuilt from the argparse dests, e.g. --config-set)
    assert meta["sessions"][0]["command"] == ["cpgwalk", "tune", PAPER, "--tune-config", tiny_tune, "--out",
                                              str(serial_run), "--workers", "1", "--quiet"]
    assert "commit" in meta["sessions"][0]["git"]
    log = _log(serial_run)
    assert [int(r[0]) for r in log] == [1, 2, 3]
    evals = _evals(serial_run)
    assert len(evals) == 15 and all(math.isfinite(float(c)) for _, _, c, _ in evals)
    best = min(float(c) for _, _, c, _ in evals)
    assert float(log[-1][DETERMINISTIC_LOG_COLUMNS.index("best_so_far")]) == best
    # best.yaml is a complete config: loads, and holds the best evaluation's parameter values
    cfg = load_config(f.best_yaml)
    space = ParamSpace.from_settings(load_settings(f.tune).space, load_config(f.config))
    with open(f.evals) as fh:
        row = min(csv.DictReader(fh), key=lambda r: float(r["cost"]))
    np.testing.assert_allclose(space.values(cfg), [float(row[n]) for n in space.names], rtol=1e-12)
    assert "command:" in f.best_yaml.read_text().splitlines()[1]
    assert cfg.integrator.dt_s == DT and load_config(f.config).integrator.dt_s == DT
    assert cfg.name == f"{load_config(f.config).name}_tuned"


def test_a_chained_run_keeps_one_tuned_suffix():
    from optimize.records import tuned_name

    assert tuned_name("paper") == "paper_tuned"
    assert tuned_name(tuned_name("paper")) == "paper_tuned"


def test_resume_after_kill_reproduces_the_uninterrupted_run(tmp_path, tiny_tune):
    run = tmp_path / "killed"
    proc = subprocess.Popen([sys.executable, "-m", "optimize.tune", PAPER, "--tune-config", tiny_tune, "--out",
                             str(run), "--workers", "1", "--generations", "100000", "--quiet"], cwd=ROOT,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        t_end = time.time() + 60
        while time.time() < t_end and proc.poll() is None:
            if (run / "log.csv").exists() and len((run / "log.csv").read_text().splitlines()) >= 3:
                break
            time.sleep(0.01)
        assert proc.poll() is None, proc.stderr.read().decode()
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    k = RunFolder(run).load_checkpoint()["generation"]
    assert k >= 2
    n = k + 2
    assert _tune([PAPER, "--resume", str(run), "--generations", str(n), "--workers", "1", "--quiet"]) == 0
    ref = tmp_path / "ref"
    assert _tune([PAPER, "--tune-config", tiny_tune, "--out", str(ref), "--generations", str(n), "--workers", "1",
                  "--quiet"]) == 0
    assert len(_log(run)) == n
    assert _log(run) == _log(ref)
    assert _evals(run) == _evals(ref)
    meta = RunFolder(run).read_meta()
    assert len(meta["sessions"]) == 2 and meta["status"] == "finished"
    # --stop-after then resume gives the same again
    part = tmp_path / "part"
    assert _tune([PAPER, "--tune-config", tiny_tune, "--out", str(part), "--generations", str(n), "--workers", "1",
                  "--stop-after", "1", "--quiet"]) == 0
    assert len(_log(part)) == 1 and "stopped after" in RunFolder(part).read_meta()["status"]
    assert _tune([PAPER, "--resume", str(part), "--generations", str(n), "--quiet", "--workers", "1"]) == 0
    assert _log(part) == _log(ref)


def test_resume_checks_that_config_and_tuning_config_match(serial_run, tmp_path, capsys):
    before = serial_run.joinpath("log.csv").read_text()
    assert _tune([PAPER, "--resume", str(serial_run), "--dt", "1e-4", "--quiet"]) == 2
    assert "config does not match the run's" in capsys.readouterr().err
    assert _tune([PAPER, "--resume", str(serial_run), "--tune-set", "objective.seconds=0.7", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "tuning config does not match" in err and "objective.seconds: 0.5 -> 0.7" in err
    assert _tune([PAPER, "--resume", str(serial_run), "--seed", "8", "--quiet"]) == 2
    assert "--seed 8 differs" in capsys.readouterr().err
    assert _tune([PAPER, "--out", str(serial_run), "--quiet"]) == 2
    assert "already holds a run" in capsys.readouterr().err
    assert serial_run.joinpath("log.csv").read_text() == before


# ============================================================================ parallel and failures
def test_process_pool_gives_the_serial_log(serial_run, tmp_path, tiny_tune):
    run = tmp_path / "pool"
    assert _tune([PAPER, "--tune-config", tiny_tune, "--out", str(run), "--workers", "2", "--quiet"]) == 0
    assert _log(run) == _log(serial_run)
    assert _evals(run) == _evals(serial_run)


def test_dead_worker_is_retried_and_the_generation_is_intact(serial_run, tmp_path, tiny_tune):
    """A worker calls os._exit on its first try of job (1, 2): the pool is rebuilt, the jobs re-run."""
    (tmp_path / "m").mkdir()
    tuner = setup(TuneRequest(out=tmp_path / "run", config=PAPER, tune_config=tiny_tune, quiet=True))
    with open_pool(2, None, retries=2) as pool:
        tuner.run(pool, eval_fn=FaultInjector(evaluate, str(tmp_path / "m"), ((1, 2),), mode="exit"))
        assert pool.rebuilds >= 1
    assert _log(tmp_path / "run") == _log(serial_run)
    assert _evals(tmp_path / "run") == _evals(serial_run)
    rows = list(csv.DictReader(open(tmp_path / "run" / "log.csv")))
    assert int(rows[0]["retried"]) >= 1 and int(rows[0]["failed"]) == 0
    ev = {(r["generation"], r["index"]): r for r in csv.DictReader(open(tmp_path / "run" / "evals.csv"))}
    assert int(ev[("1", "2")]["attempts"]) >= 2 and ev[("1", "2")]["failed"] == "0"


def test_always_failing_evaluation_is_penalised_not_fatal(tmp_path, tiny_tune):
    (tmp_path / "m").mkdir()
    tuner = setup(TuneRequest(out=tmp_path / "run", config=PAPER, tune_config=tiny_tune, generations=2, quiet=True))
    inj = FaultInjector(evaluate, str(tmp_path / "m"), ((1, 3),), mode="raise", times=10)
    with EvalPool(SerialExecutor, retries=2) as pool:
        tuner.run(pool, eval_fn=inj)
    ev = {(r["generation"], r["index"]): r for r in csv.DictReader(open(tmp_path / "run" / "evals.csv"))}
    bad = ev[("1", "3")]
    assert bad["failed"] == "1" and bad["attempts"] == "3" and bad["status"] == "failed"
    assert "injected fault" in bad["error"]
    worst = total_cost(worst_terms(tuner.settings.objective), tuner.settings.objective)
    assert float(bad["cost"]) == worst
    rows = list(csv.DictReader(open(tmp_path / "run" / "log.csv")))
    assert (rows[0]["failed"], rows[0]["retried"]) == ("1", "1") and len(rows) == 2


def test_dask_cluster_gives_the_serial_log(serial_run, tmp_path, tiny_tune):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        run = tmp_path / "dask"
        assert _tune([PAPER, "--tune-config", tiny_tune, "--out", str(run), "--scheduler",
                      cluster.scheduler_address, "--quiet"]) == 0
        assert _log(run) == _log(serial_run)
        assert _evals(run) == _evals(serial_run)
        assert "dask scheduler" in RunFolder(run).read_meta()["sessions"][0]["executor"]
        # an evaluation raising on a dask worker is resubmitted by the tuner (a new key: pure=False)
        (tmp_path / "m").mkdir()
        tuner = setup(TuneRequest(out=tmp_path / "flaky", config=PAPER, tune_config=tiny_tune, generations=1,
                                  quiet=True))
        with open_pool(None, cluster.scheduler_address, retries=1) as pool:
            tuner.run(pool, eval_fn=FaultInjector(evaluate, str(tmp_path / "m"), ((1, 0),), mode="raise"))
        assert _log(tmp_path / "flaky") == _log(serial_run)[:1]
        assert list(csv.DictReader(open(tmp_path / "flaky" / "log.csv")))[0]["retried"] == "1"


# ====================================================================================== calibration
def test_calibration_reads_the_phase_the_core_resets(paper):
    """The phase at (event + tau_tactile) of a walk without reset is the core's phase just before a reset.

    A run with resets is the same walk until its first reset, so the first foot-off (foot-contact) event of
    the calibration walk must give the phase logged by the core at the first reset_off (reset_contact)."""
    from cpgwalk.sim.simulator import Simulator
    from optimize.calibrate import calibrate_reset, calibrated_config, circular_stats

    walker = load_config(STIFF, overrides={"integrator.dt_s": DT})
    cal = calibrate_reset(walker, 1.5, transient_s=0.0, fall_margin_s=0.0, min_events=1)
    for kind in ("off", "contact"):
        first = next(e for e in cal.events if e[0] == kind)
        cfg = load_config(to_dict(walker), overrides={"nervous.phase_reset.mode": kind})
        tr = Simulator(cfg).rollout(1.5)
        t_reset, phases = tr.reset_phases(kind, first[1])
        assert t_reset[0] == pytest.approx(first[2] + walker.nervous.phase_reset.tau_tactile_s, abs=1e-9)
        assert first[3] == pytest.approx(phases[0], abs=2e-3)
    pooled = [e[3] for e in cal.events if e[0] == "off"]
    assert cal.phi_off_rad == pytest.approx(circular_stats(np.array(pooled))[0])
    out = calibrated_config(load_config(to_dict(walker), overrides={"nervous.phase_reset.mode": "none"}), cal)
    assert out.nervous.phase_reset.mode == "both"
    assert out.nervous.phase_reset.phi_off_rad == cal.phi_off_rad
    with pytest.raises(ConfigError, match="steady foot-"):
        calibrate_reset(paper, 1.0, transient_s=2.0)
    mean, std, dev = circular_stats(np.array([6.2, 0.1]))  # across the wrap
    assert mean == pytest.approx((6.2 + 0.1 + 2 * math.pi) / 2 - 2 * math.pi, abs=1e-9)
    assert std == pytest.approx(0.0917, abs=1e-3) and dev == pytest.approx(0.0916, abs=1e-3)


def test_phase_spread_term_is_the_spread_the_calibration_sees():
    """The ``phase_spread`` measure: in mode none, the circular std the App. A.2 calibration reports for the same
    walk; in mode both, the circular std of the event log's phases just before the resets (read here directly);
    the term is (max std / tol)^2, and weight 0 leaves the cost as it was."""
    from cpgwalk.experiments.neutral import calibration_from, circular_stats, phase_spread
    from cpgwalk.sim.simulator import Simulator
    from optimize.objective import gait_measures, term_values

    walker = load_config(STIFF, overrides={"integrator.dt_s": DT, "nervous.phase_reset.mode": "none"})
    tr = Simulator(walker).rollout(4.0)
    ps = phase_spread(tr, walker, 1.0)
    cal = calibration_from(tr, walker, 1.0, 0.0)
    assert ps["off"] == pytest.approx(cal.stats["off"]["std_rad"], abs=1e-12)
    assert ps["contact"] == pytest.approx(cal.stats["contact"]["std_rad"], abs=1e-12)
    assert ps["n_off"] == cal.stats["off"]["n"] >= 4 and ps["max"] == max(ps["off"], ps["contact"])
    both = load_config(to_dict(walker), overrides={"nervous.phase_reset.mode": "both"})
    tb = Simulator(both).rollout(4.0)
    for kind in ("off", "contact"):
        before = [ph for leg in (0, 1) for t, ph in zip(*tb.reset_phases(kind, leg), strict=True)
                  if t >= 1.0 + both.nervous.phase_reset.tau_tactile_s]
        assert len(before) >= 4
        assert phase_spread(tb, both, 1.0)[kind] == pytest.approx(circular_stats(np.array(before))[1])
    obj = load_settings(None, overrides={"objective.transient_s": 1.0, "objective.seconds": 4.0,
                                         "objective.terms.phase_spread": {"weight": 3.0, "tol": 0.05}}).objective
    m = gait_measures(tr, obj, walker)
    assert m["phase_spread_rad"] == pytest.approx(ps["max"])
    assert term_values("walking", m, [], obj)["phase_spread"] == pytest.approx(min(25.0, (ps["max"] / 0.05) ** 2))
    off = load_settings(None, overrides={"objective.transient_s": 1.0, "objective.seconds": 4.0}).objective
    assert term_values("walking", gait_measures(tr, off, walker), [], off)["phase_spread"] == 0.0


def test_calibrate_reset_command(tmp_path, capsys, paper):
    from cpgwalk.cli import main

    out = tmp_path / "cal.yaml"
    base = [PAPER, "--out", str(out), "--seconds", "1", "--dt", str(DT)]
    assert main(["calibrate-reset", *base]) == 2  # the untuned gait falls: no steady events after 3 s
    assert "steady foot-" in capsys.readouterr().err and not out.exists()
    walker = [STIFF, "--out", str(out), "--seconds", "1.5", "--dt", str(DT)]
    assert main(["calibrate-reset", *walker, "--transient", "0", "--fall-margin", "0", "--min-events", "1",
                 "--report", str(tmp_path / "cal.json")]) == 0
    assert "phi_off" in capsys.readouterr().out
    cfg = load_config(out)
    rep = yaml.safe_load((tmp_path / "cal.json").read_text())
    assert cfg.nervous.phase_reset.phi_off_rad == rep["phi_off_rad"]
    assert cfg.nervous.phase_reset.phi_contact_rad == rep["phi_contact_rad"]
    assert cfg.nervous.phase_reset.mode == "both" and cfg.integrator.dt_s == DT
    assert to_dict(cfg.body) == to_dict(load_config(STIFF).body)


def test_verify_box_names_every_miss():
    from optimize.verify import Box

    ok = {"status": "walking", "time_walked_s": 60.0, "mean_speed_mps": 1.3, "gait_cycle_s": 1.0,
          "trunk_pitch_max_abs_rad": 0.15}
    assert Box().failures(ok, 60.0) == []
    bad = {**ok, "status": "fell", "time_walked_s": 24.2, "mean_speed_mps": 1.1, "gait_cycle_s": 1.2,
           "trunk_pitch_max_abs_rad": 0.21}
    assert Box().failures(bad, 60.0) == ["fell at 24.20 s", "speed 1.100 m/s", "cycle 1.200 s", "|pitch| 0.210 rad"]
    assert Box().failures({**ok, "gait_cycle_s": math.nan}, 60.0) == ["cycle nan s"]
    assert Box().failures({**ok, "mean_speed_mps": 1.6}, 60.0) == []  # the box is closed
    sym = Box(step_asymmetry_max=0.02)  # session 20: only a finite bound checks the step asymmetry
    assert sym.failures({**ok, "step_asymmetry": 0.02}, 60.0) == []
    assert sym.failures({**ok, "step_asymmetry": 0.031}, 60.0) == ["step asymmetry 0.031"]
    assert sym.failures({**ok, "step_asymmetry": math.nan}, 60.0) == ["step asymmetry nan"]
    assert Box().failures({**ok, "step_asymmetry": math.nan}, 60.0) == []


def test_verify_rejects_the_tiny_runs_candidates(serial_run, tmp_path, capsys):
    from optimize.verify import main

    out = tmp_path / "v.yaml"
    # the tiny run's candidates are paper-like gaits: none walks 2 s at 0.1 ms, so none passes and none is written
    assert main([str(serial_run), "--seconds", "2", "--top", "2", "--workers", "1", "--write", str(out)]) == 1
    text = capsys.readouterr().out
    assert "no candidate passes" in text and "fell at" in text and not out.exists()
    assert main([str(tmp_path / "missing"), "--top", "1"]) == 2
