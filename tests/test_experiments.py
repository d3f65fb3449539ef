"""Robustness experiments (issue 4): classification, specs, resumable cell cache, executors, bisection,
convergence, verdicts and the ``cpgwalk robustness`` command, on CI-sized grids.

The paper's values fall after ~0.6 s on the substitute body, so the branching machinery is exercised on a
*stand-in* that does not depend on the tuned gait: the paper config at dt = 0.5 ms under 2 m/s^2 gravity, with
every GRF transition a foot-contact event (no debounce),
branching at the left heel contact, with ``require_steady=False``. Its "walk" falls about 0.35 s after the
branching contact, which is all the machinery needs (real pushes change real fall times). Nothing here
asserts a physiological result.
"""

from __future__ import annotations

import csv
import json
import math
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cpgwalk.cli import main
from cpgwalk.config import load_config
from cpgwalk.core import layout as L
from cpgwalk.experiments.cache import CellCache, cell_key
from cpgwalk.experiments.context import ConfigEntry, Context
from cpgwalk.experiments.grid import (
    FELL_BEFORE_PUSH,
    FELL_EARLY,
    FELL_LATE,
    WALKED,
    GridSpec,
    PushCell,
    classify,
    run_grid,
    run_grid_cells,
)
from cpgwalk.experiments.protocol import (
    Baseline,
    Protocol,
    base_config,
    branch_simulator,
    load_baseline,
    save_baseline,
    warm_up,
)
from cpgwalk.experiments.recovery import convergence_time
from cpgwalk.experiments.report import verdict_close, verdict_kphi, verdict_ordering, verdict_shares, verdict_threshold
from cpgwalk.experiments.run import Settings, resolve_experiment, run_experiments
from cpgwalk.experiments.runner import Runner
from cpgwalk.experiments.spec import SpecError, parse_pushes, parse_values
from cpgwalk.experiments.sweep import analyse_sweep, crossings
from cpgwalk.experiments.thresholds import Bisection, BisectSpec, parse_bisect
from cpgwalk.sim.simulator import Simulator
from cpgwalk.sim.trajectory import Trajectory

REPO = Path(__file__).resolve().parents[1]
PAPER = str(REPO / "configs" / "paper.yaml")
FAST = {"integrator.dt_s": 5e-4}
# raw GRF transitions as foot-contact events (no debounce): the stand-in's first steps are short touches
RAW_EVENTS = {"nervous.phase_reset.min_swing_s": 0.0, "nervous.phase_reset.min_stance_s": 0.0}
STAND_IN = {"integrator.dt_s": 5e-4, "body.gravity_m_s2": 2.0, **RAW_EVENTS}
STAND_IN_PROTOCOL = Protocol(warmup_s=0.5, window_s=2.0, early_s=0.3, leg=1, n_cycles=1, search_s=1.0, tail_s=0.5,
                             require_steady=False)
SMALL_GRID = "impulse=-20,-5,5,20; timing=0,30,60"


@pytest.fixture(scope="module")
def stand_in():
    cfg = load_config(PAPER, STAND_IN)
    bl = warm_up(base_config(cfg, "both"), STAND_IN_PROTOCOL)
    if not bl.ok:
        pytest.skip(f"the stand-in no longer reaches a branching contact ({bl.reason}); pick another stand-in")
    return ConfigEntry("standin", PAPER, cfg)


def _ctx(out: Path, workers: int = 1, max_new: int | None = None, protocol: Protocol = STAND_IN_PROTOCOL) -> Context:
    return Context(out, protocol, Runner(workers=workers, max_new=max_new), figures=False, log=lambda m: None)


def _csv(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


# ================================================================================= classification
@pytest.mark.parametrize("status, end, expected", [
    ("fell", 2.0 + 3.0, FELL_EARLY),        # fell 3 s after the push
    ("fell", 2.0 + 7.0, FELL_LATE),         # fell 7 s after the push
    ("walking", 2.0 + 10.0, WALKED),        # no fall within 10 s
    ("fell", 2.0 + 5.0, FELL_EARLY),        # exactly 5 s: "within 5 s"
    ("fell", 2.0 + 10.0, FELL_LATE),        # fell at the very end of the window
    ("fell", 1.5, FELL_BEFORE_PUSH),        # fell before the push at t0 = 2 s
    ("diverged", 4.0, "diverged"),
    ("fell", 2.0, FELL_EARLY),              # fell the instant the push started
])
def test_classify_hand_cases(status, end, expected):
    assert classify(status, end, 2.0, window_s=10.0, early_s=5.0) == expected


def test_classify_failed_baseline_and_bad_input():
    assert classify("fell", 0.62, math.nan) == FELL_BEFORE_PUSH  # no push applied: the base walk failed
    assert classify("walking", 8.0, math.nan) == FELL_BEFORE_PUSH  # e.g. no branching contact found
    with pytest.raises(ValueError, match="incomplete"):
        classify("walking", 2.0 + 9.0, 2.0)
    with pytest.raises(ValueError, match="allowed values are walking, fell, diverged"):
        classify("flying", 3.0, 2.0)


# ========================================================================================== specs
def test_value_lists_and_grid_presets():
    assert parse_values("0:90:10") == tuple(float(x) for x in range(0, 91, 10))
    assert parse_values("-3:-1:1,1:3:1") == (-3.0, -2.0, -1.0, 1.0, 2.0, 3.0)
    assert parse_values("0:1:0.1")[-1] == 1.0 and len(parse_values("0:1:0.1")) == 11
    g = GridSpec.parse("paper")
    assert len(g) == 200 and len(g.impulses_Ns) == 20 and g.timings_pct == tuple(range(0, 91, 10))
    assert {c.direction for c in g.cells()} == {"forward", "backward"}
    g2 = GridSpec.parse("impulse=2,-2; timing=15,0")
    assert g2.impulses_Ns == (-2.0, 2.0) and g2.timings_pct == (0.0, 15.0)


@pytest.mark.parametrize("spec, words", [
    ("impulse=1:10:1; timing=0:100:10", ["timing 100", "[0, 100)"]),
    ("impulse=1:10:0; timing=0", ["step 0"]),
    ("impulse=10:1:1; timing=0", ["never reaches", "negative"]),
    ("impulse=a; timing=0", ["'a'", "not a number"]),
    ("impulse=1; timing=0; speed=3", ["'speed'", "impulse, timing"]),
    ("impulse=1", ["missing", "timing"]),
    ("huge", ["'huge'", "paper", "impulse="]),
    ("impulse=600; timing=0", ["6000 N", "5000"]),
])
def test_bad_grid_spec_names_value_and_what_is_allowed(spec, words):
    with pytest.raises(SpecError) as exc:
        GridSpec.parse(spec)
    for w in words:
        assert w in str(exc.value), (w, str(exc.value))


def test_other_specs():
    assert parse_pushes("2@0,-2@15") == ((2.0, 0.0), (-2.0, 15.0))
    with pytest.raises(SpecError, match="IMPULSE@TIMING"):
        parse_pushes("2,15")
    b = parse_bisect("mass=0:10:0.1; upslope=0:3:0.02")
    assert b["mass"].hi == 10 and b["upslope"].resolution == 0.02
    with pytest.raises(SpecError, match="unknown key 'weight'"):
        parse_bisect("weight=0:1:0.1")
    with pytest.raises(SpecError, match="lo:hi:resolution"):
        parse_bisect("mass=0:10")
    with pytest.raises(SpecError, match="allowed are posture, grid"):
        resolve_experiment("fig13")
    assert resolve_experiment("fig7") == "grid"


def test_cli_bad_experiment_and_bad_grid_exit_2_and_write_nothing(tmp_path, capsys):
    out = tmp_path / "r"
    rc = main(["robustness", PAPER, "--experiment", "nope", "--out", str(out)])
    err = capsys.readouterr().err
    assert rc == 2 and "'nope'" in err and "posture, grid, recovery, kphi, thresholds, report, all" in err
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--grid", "impulse=1; timing=120"])
    err = capsys.readouterr().err
    assert rc == 2 and "timing 120" in err and "[0, 100)" in err
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--modes", "none,sometimes"])
    err = capsys.readouterr().err
    assert rc == 2 and "none,sometimes" in err and "none, off, contact, both" in err
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--set", "nervous.K_phi=-1"])
    assert rc == 2 and "nervous.K_phi" in capsys.readouterr().err
    assert not out.exists()


# ========================================================================================== cache
def test_cell_cache_appends_flushes_and_survives_a_torn_line(tmp_path):
    p = tmp_path / "cells.jsonl"
    c = CellCache(p)
    c.put("a", {"outcome": "walked", "x": 1.5, "nan": float("nan")}, kind="push")
    with open(p, "a") as fh:
        fh.write('{"key": "b", "result": {"outc')  # a crash in the middle of a write
    c2 = CellCache(p)
    assert c2.torn_lines == 1 and "a" in c2 and "b" not in c2
    assert c2.get("a") == {"outcome": "walked", "x": 1.5, "nan": None}
    c2.put("c", {"outcome": "fell_early"})
    c3 = CellCache(p)
    assert set(c3) == {"a", "c"} and c3.torn_lines == 1


def test_cell_key_depends_on_physics_mode_protocol_and_cell_not_on_name():
    cfg = load_config(PAPER, FAST)
    p = Protocol()
    from cpgwalk.config import replace
    from cpgwalk.experiments.protocol import physics_dict

    def key(c, mode="both", proto=p, cell=None):
        cell = cell or PushCell(5.0, 10.0)
        return cell_key("push", physics_dict(base_config(c, mode)), proto.key(), vars(cell))

    k = key(cfg)
    assert key(replace(cfg, name="renamed")) == k
    assert key(replace(cfg, **{"scenario.duration_s": 3.0})) == k
    assert key(cfg, "none") != k
    assert key(replace(cfg, **{"nervous.K_phi": 2.0})) != k
    assert key(cfg, proto=Protocol(window_s=5.0)) != k
    assert key(cfg, proto=Protocol(tail_s=1.0)) == k  # only what is kept for plots
    assert key(cfg, cell=PushCell(-5.0, 10.0)) != k


def test_baseline_roundtrip_and_branch_reproduces_the_unperturbed_run(tmp_path, stand_in):
    base = base_config(stand_in.config, "both")
    bl = warm_up(base, STAND_IN_PROTOCOL)
    save_baseline(bl, tmp_path / "b.npz")
    bl2 = load_baseline(tmp_path / "b.npz")
    assert bl2.ok and bl2.t_contact == bl.t_contact and bl2.shares == bl.shares
    assert np.array_equal(bl2.state.x, bl.state.x) and np.array_equal(bl2.tail.q, bl.tail.q)
    # the branching state is the state of an uninterrupted run at the contact, bit for bit
    ref = Simulator(base).rollout(bl.t_contact + 0.2)
    br = branch_simulator(base, bl2).rollout(0.2)
    i = np.searchsorted(ref.t, br.t[-1] - 1e-9)
    assert ref.t[i] == pytest.approx(br.t[-1]) and np.array_equal(ref.q[i], br.q[-1])
    # the contact it branched at is a counted heel contact of the reference (left) foot
    ev = ref.events
    assert np.any((np.abs(ev[:, 0] - bl.t_contact) < 1e-9) & (ev[:, 1] == 1) & (ev[:, 2] == L.EV_CONTACT))
    assert bl.t_contact >= STAND_IN_PROTOCOL.warmup_s
    # the slope experiments place the slope relative to the hip at the branching contact
    assert bl.hip_x_m == bl.state.x[L.X_Q] == pytest.approx(ref.q[np.searchsorted(ref.t, bl.t_contact - 1e-9), 0],
                                                             abs=0.01)


def test_failed_baseline_gives_fell_before_push_without_simulating(tmp_path):
    cfg = load_config(PAPER, FAST)  # falls at ~0.6 s, long before a 1 s warm-up ends
    ctx = _ctx(tmp_path, protocol=Protocol(warmup_s=1.0, window_s=2.0, early_s=1.0))
    rows = run_grid_cells(ctx, [({"config": "paper", "mode": "both"}, base_config(cfg, "both"))],
                          GridSpec.parse("tiny").cells())
    assert [r["outcome"] for r in rows] == [FELL_BEFORE_PUSH] * 2
    assert all("warm-up" in r["reason"] and r["t_push_s"] is None for r in rows)


def test_require_steady_rejects_a_baseline_whose_unperturbed_walk_falls(stand_in):
    import dataclasses

    strict = dataclasses.replace(STAND_IN_PROTOCOL, require_steady=True)
    bl = warm_up(base_config(stand_in.config, "both"), strict)
    assert not bl.ok and "unperturbed walk fell" in bl.reason and bl.state is None


# ============================================================================= resume / executors
def test_interrupted_grid_resumes_computing_only_missing_cells(tmp_path, stand_in):
    grid = GridSpec.parse(SMALL_GRID)
    modes = ["none", "both"]
    n = len(grid) * len(modes)
    # reference: one uninterrupted run
    ref = _ctx(tmp_path / "ref")
    run_grid(ref, [stand_in], grid, modes)
    assert ref.runner.stats.computed == n and ref.runner.stats.cached == 0
    ref_rows = _csv(tmp_path / "ref" / "grid" / "results.csv")
    assert {r["outcome"] for r in ref_rows if r["mode"] == "both"} - {FELL_BEFORE_PUSH}  # really simulated

    # a run "killed" after 5 cells (cell budget), then continued
    out = tmp_path / "resumed"
    first = _ctx(out, max_new=5)
    s = run_grid(first, [stand_in], grid, modes)
    assert first.runner.stats.computed == 5 and first.runner.stats.pending == n - 5
    assert sum(d["counts"]["pending"] for d in s["configs"]["standin"].values()) == n - 5
    assert len(CellCache(out / "cells.jsonl")) == 5
    second = _ctx(out)
    run_grid(second, [stand_in], grid, modes)
    assert second.runner.stats.cached == 5 and second.runner.stats.computed == n - 5
    assert _csv(out / "grid" / "results.csv") == ref_rows

    # lose part of the results (e.g. a half-copied cache): only those cells are recomputed
    lines = (out / "cells.jsonl").read_text().splitlines()
    (out / "cells.jsonl").write_text("\n".join(lines[:-4]) + "\n")
    third = _ctx(out)
    run_grid(third, [stand_in], grid, modes)
    assert third.runner.stats.computed == 4 and third.runner.stats.cached == n - 4
    assert _csv(out / "grid" / "results.csv") == ref_rows

    # a repeated run computes nothing
    fourth = _ctx(out)
    run_grid(fourth, [stand_in], grid, modes)
    assert fourth.runner.stats.computed == 0 and _csv(out / "grid" / "results.csv") == ref_rows


def test_killed_cli_run_continues_where_it_stopped(tmp_path, stand_in):
    """SIGKILL a real ``cpgwalk robustness`` process mid-grid, re-run the same command, compare to a clean run."""
    import os
    import signal
    import time

    grid = "impulse=-20:20:5; timing=0:90:10"  # 9 x 10 = 90 cells
    n = len(GridSpec.parse(grid))
    common = [PAPER, "--experiment", "grid", "--grid", grid, "--modes", "both", "--seconds", "2", "--early", "0.3",
              "--warmup", "0.5", "--leg", "left", "--allow-unsteady", "--workers", "1", "--no-figures", "--quiet",
              "--seeds", "1", "--widen", "off", "--reset-phases", "config",
              "--set", "integrator.dt_s=5e-4", "--set", "body.gravity_m_s2=2.0",
              *[arg for k, v in RAW_EVENTS.items() for arg in ("--set", f"{k}={v}")]]
    out = tmp_path / "killed"
    cells = out / "cells.jsonl"
    proc = subprocess.Popen([sys.executable, "-m", "cpgwalk", "robustness", *common, "--out", str(out)], cwd=REPO,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if cells.exists() and cells.read_text().count("\n") >= 3:
            os.kill(proc.pid, signal.SIGKILL)
            break
        time.sleep(0.01)
    proc.wait(timeout=30)
    done = len(CellCache(cells))
    assert proc.returncode == -signal.SIGKILL and 3 <= done < n, (proc.returncode, done)
    assert not (out / "grid" / "results.csv").exists()  # it never got to write the table
    assert main(["robustness", *common, "--out", str(out)]) == 0
    run = json.loads((out / "run.json").read_text())
    assert run["stats"]["cached"] == done and run["stats"]["computed"] == n - done
    assert main(["robustness", *common, "--out", str(tmp_path / "clean")]) == 0
    assert _csv(out / "grid" / "results.csv") == _csv(tmp_path / "clean" / "grid" / "results.csv")


def test_serial_and_process_pool_give_identical_results(tmp_path, stand_in):
    grid = GridSpec.parse(SMALL_GRID)
    serial = _ctx(tmp_path / "serial", workers=1)
    run_grid(serial, [stand_in], grid, ["both", "contact"])
    with Runner(workers=2) as r:
        par = Context(tmp_path / "pool", STAND_IN_PROTOCOL, r, figures=False, log=lambda m: None)
        run_grid(par, [stand_in], grid, ["both", "contact"])
        assert r.stats.computed == 2 * len(grid)
    a, b = _csv(tmp_path / "serial" / "grid" / "results.csv"), _csv(tmp_path / "pool" / "grid" / "results.csv")
    assert a == b and len(a) == 2 * len(grid)
    assert (tmp_path / "serial" / "cells.jsonl").read_text().count("\n") == 2 * len(grid)


@pytest.mark.slow
def test_dask_executor_gives_identical_results(tmp_path, stand_in):
    distributed = pytest.importorskip("distributed")
    grid = GridSpec.parse("ci")
    serial = _ctx(tmp_path / "serial")
    run_grid(serial, [stand_in], grid, ["both"])
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster:
        with Runner(scheduler=cluster.scheduler_address) as r:
            run_grid(Context(tmp_path / "dask", STAND_IN_PROTOCOL, r, figures=False, log=lambda m: None),
                     [stand_in], grid, ["both"])
    assert _csv(tmp_path / "serial" / "grid" / "results.csv") == _csv(tmp_path / "dask" / "grid" / "results.csv")


# ============================================================================ bisection, sweep, Fig. 8
def _bisect(oracle, spec: BisectSpec) -> Bisection:
    b = Bisection(spec)
    while (v := b.next_value()) is not None:
        b.update(v, oracle(v))
    return b


def test_bisection_finds_the_threshold_to_the_resolution():
    b = _bisect(lambda v: v <= 3.37, BisectSpec("mass", 0.0, 10.0, 0.1))
    assert b.threshold == pytest.approx(3.3) and b.failing == pytest.approx(3.4) and not b.censored
    assert len(b.evaluations) <= 2 + math.ceil(math.log2(100)) + 1
    top = _bisect(lambda v: True, BisectSpec("mass", 0.0, 10.0, 0.1))
    assert top.censored and top.threshold == 10.0 and len(top.evaluations) == 2
    dead = _bisect(lambda v: False, BisectSpec("mass", 0.0, 10.0, 0.1))
    assert math.isnan(dead.threshold) and "fails at 0" in dead.note and len(dead.evaluations) == 1


def test_kphi_sweep_analysis():
    k = [0.5, 0.8, 1.1, 1.7, 2.5, 3.4, 4.0]
    c = [2, 5, 8, 12, 9, 5, 3]
    a = analyse_sweep(k, c, 5)
    assert a["optimum_K_phi"] == [1.7] and a["best_count"] == 12
    assert a["lower_crossing"] == pytest.approx(0.8) and a["upper_crossing"] == pytest.approx(3.4)
    assert crossings([0, 1, 2], [0, 10, 0], 5) == pytest.approx([0.5, 1.5])


def _synthetic(vx_of_t, cycle=1.0, seconds=12.0, dt=0.01, status="walking") -> Trajectory:
    t = np.round(np.arange(0.0, seconds + dt / 2, dt), 9)
    n = len(t)
    com = np.zeros((n, 4))
    com[:, 2] = vx_of_t(t)
    z = np.zeros((n, 18))
    ev = []
    for k in range(int(seconds / cycle) + 1):
        for leg, sh in ((0, 0.0), (1, 0.5)):
            if (k + sh) * cycle <= seconds:
                ev.append(((k + sh) * cycle, leg, L.EV_CONTACT, 0.0))
            if (k + sh + 0.6) * cycle <= seconds:
                ev.append(((k + sh + 0.6) * cycle, leg, L.EV_OFF, 0.0))
    return Trajectory(t=t, q=np.zeros((n, 9)), qd=np.zeros((n, 9)), phi=np.zeros((n, 2)), act=z, force=z, mov=z,
                      pos=z, grf=np.zeros((n, 2, 2)), com=com, events=np.array(sorted(ev)), status=status,
                      end_time=float(t[-1]), start_time=0.0)


def test_convergence_time_per_stride():
    # steady 1.4 m/s with a +-0.1 in-cycle oscillation (not a deviation); after a push at t = 2 s the mean
    # drops by 20 % and recovers linearly until t = 6 s
    def vx(t):
        dev = np.where((t >= 2.0) & (t < 6.0), -0.28 * (6.0 - t) / 4.0, 0.0)
        return 1.4 + dev + 0.1 * np.sin(2 * np.pi * t)

    # a stride [a, a + 1] inside the recovery has a mean error of 0.05 (5.5 - a): 7.5 % for a = 4, 5 % for
    # a = 4.5, 2.5 % for a = 5; with a 6 % band the stride 4.5-5.5 s is the first that stays within it
    res = convergence_time(_synthetic(vx), 2.0, 1.4, tol=0.06)
    assert res["converged"]
    assert res["convergence_s"] == pytest.approx(3.5)
    never = convergence_time(_synthetic(lambda t: 1.4 - 0.2 * (t > 2)), 2.0, 1.4)
    assert not never["converged"] and math.isnan(never["convergence_s"])
    fell = convergence_time(_synthetic(lambda t: 1.4 + 0 * t, status="fell"), 2.0, 1.4)
    assert not fell["converged"]


# ========================================================================================== verdicts
def test_verdicts_are_computed_from_the_numbers():
    assert verdict_ordering({"none": 10, "off": 20, "contact": 40, "both": 60}) == "reproduced"
    assert verdict_ordering({"none": 10, "off": 40, "contact": 20, "both": 60}).startswith("partly")
    assert verdict_ordering({"none": 30, "off": 20, "contact": 40, "both": 10}) == "not reproduced"
    assert verdict_ordering({"none": 0, "off": 0, "contact": 0, "both": 0}) == "not reproduced"
    tot = {m: 200 for m in ("none", "off", "contact", "both")}
    assert verdict_ordering({m: 0 for m in tot}, dict(tot), tot).startswith("n/a (no walking baseline")
    assert verdict_ordering({"none": 1, "both": 2}).startswith("n/a (needs all four modes")
    assert verdict_ordering({"none": 1, "off": 2, "contact": 3, "both": 4}, pending=3).startswith("n/a (incomplete")
    assert verdict_threshold({"threshold": 2.8}, {"threshold": 4.2}, (2.8, 4.2)) == "reproduced"
    assert verdict_threshold({"threshold": 1.0}, {"threshold": 1.5}, (2.8, 4.2)) == "qualitatively"
    assert verdict_threshold({"threshold": 2.0}, {"threshold": 1.5}, (2.8, 4.2)) == "not reproduced"
    assert verdict_threshold({"threshold": None, "note": "fails at 0"}, {"threshold": None},
                             (2.8, 4.2)).startswith("n/a")
    assert verdict_close(1.38, 1.4, 0.1) == "reproduced" and verdict_close(1.0, 1.4, 0.1) == "not reproduced"
    assert verdict_close(None, 1.4, 0.1, "no walking baseline") == "n/a (no walking baseline)"
    paper = {"IL": 4, "GM": 23, "TA": 3, "SO": 4}
    assert verdict_shares({"IL": 5, "GM": 20, "TA": 2, "SO": 6}, paper) == "reproduced"
    assert verdict_shares({"IL": 5, "GM": 50, "TA": 2, "SO": 6}, paper) == "partly"
    assert verdict_kphi([1.7], (0.8, 3.4), 40) == ("reproduced", "reproduced")
    assert verdict_kphi([3.0], (2.0, float("nan")), 40) == ("not reproduced", "not reproduced")


# ========================================================================================= end to end
def test_cli_all_on_the_paper_config_reports_honestly(tmp_path, capsys):
    """The paper config falls within ~0.6 s: every cell is 'fell before push' and the report says so."""
    out = tmp_path / "rob"
    args = ["robustness", PAPER, "--experiment", "all", "--out", str(out), "--grid", "tiny", "--seconds", "1",
            "--warmup", "0.5", "--kphi-values", "1.7", "--seeds", "1", "--widen", "off",
            "--bisect", "mass=0:4:1; upslope=0:1:0.5; downslope=0:1:0.5",
            "--pushes", "2@0", "--workers", "1", "--quiet", "--set", "integrator.dt_s=5e-4"]
    assert main(args) == 0
    for f in ("report.md", "run.json", "cells.jsonl", "grid/results.csv", "grid/counts.csv", "grid/fig7_paper.png",
              "posture/results.csv", "posture/fig6_paper.png", "recovery/fig8_paper.png", "kphi/fig9_paper.png",
              "thresholds/thresholds.csv", "thresholds/fig10_mass_paper.png", "thresholds/fig12_downslope_paper.png"):
        assert (out / f).exists(), f
    rows = _csv(out / "grid" / "results.csv")
    assert len(rows) == 8 and {r["outcome"] for r in rows} == {FELL_BEFORE_PUSH}
    rep = (out / "report.md").read_text()
    assert "does not walk" in rep and "n/a (no walking baseline" in rep
    summary_rows = [ln for ln in rep.splitlines() if ln.startswith("| Fig. 7") or ln.startswith("| trunk mass")]
    assert summary_rows and not any("| reproduced" in ln for ln in summary_rows)
    n_cells = len(CellCache(out / "cells.jsonl"))
    # the same command again reuses everything
    assert main(args) == 0
    run = json.loads((out / "run.json").read_text())
    assert run["stats"]["computed"] == 0 and run["stats"]["cached"] > 0 and len(run["history"]) == 2
    assert run["history"][-1]["command"] == shlex.join(["cpgwalk", *args])  # as typed (issue 13)
    assert len(CellCache(out / "cells.jsonl")) == n_cells


def test_library_run_with_budget_reports_pending(tmp_path, stand_in):
    s = Settings(grid=SMALL_GRID, modes=["both"], window_s=2.0, early_s=0.3, warmup_s=0.5, leg="left",
                 require_steady=False, overrides=STAND_IN, max_cells=3, figures=False, quiet=True, seeds=1,
                 widen="off", reset_phases="config")
    res = run_experiments([PAPER], "grid", tmp_path, s)
    assert res["stats"]["computed"] == 3 and res["stats"]["pending"] == len(GridSpec.parse(SMALL_GRID)) - 3
    rows = _csv(tmp_path / "grid" / "results.csv")
    assert sum(r["outcome"] == "" for r in rows) == res["stats"]["pending"]


def test_a_single_experiment_writes_the_report_of_all_the_folder_holds(tmp_path, stand_in):
    """``--experiment grid`` alone writes report.md; a later ``posture`` run in the same folder keeps the grid."""
    s = Settings(grid=SMALL_GRID, modes=["both"], window_s=2.0, early_s=0.3, warmup_s=0.5, leg="left",
                 require_steady=False, overrides=STAND_IN, max_cells=3, figures=False, quiet=True, seeds=1,
                 widen="off", reset_phases="config")
    res = run_experiments([PAPER], "grid", tmp_path, s)
    text = (tmp_path / "report.md").read_text()
    assert res["report"] == str(tmp_path / "report.md")
    assert "## 2  Tolerance of perturbing forces" in text and "Not run (`--experiment grid`)" not in text
    assert "Not run (`--experiment posture`)" in text
    assert "the last run of each experiment" not in text  # one run made it all: its command is the header's
    run_experiments([PAPER], "posture", tmp_path, s)
    text2 = (tmp_path / "report.md").read_text()
    assert "Not run (`--experiment grid`)" not in text2 and "Not run (`--experiment posture`)" not in text2
    # the header names both runs behind the report, not only the last one
    history = json.loads((tmp_path / "run.json").read_text())["history"]
    runs = [ln for ln in text2.splitlines() if ln.startswith("- `--experiment ")]
    assert [ln.split("`")[1] for ln in runs] == ["--experiment grid", "--experiment posture"]
    assert all(f"finished {h['finished']}" in ln for h, ln in zip(history, runs, strict=True))


def test_experiment_code_does_not_import_gymnasium_cma_or_sb3(import_probe):
    """The experiments run with gymnasium, cma, sb3 and torch unimportable, and load none of them."""
    heavy = ("gymnasium", "cma", "stable_baselines3", "torch")
    mods = import_probe(["cpgwalk.experiments.run", "cpgwalk.experiments.cli", "cpgwalk.experiments.figures",
                         "cpgwalk.experiments.report"], blocked=heavy)
    assert "cpgwalk.experiments.run" in mods
    assert not {m for m in mods if m.split(".")[0] in heavy}


def test_unused_baseline_fields_are_json_ready():
    b = Baseline(ok=False, reason="x")
    m = b.measures()
    assert m["ok"] is False and "state" not in m and "tail" not in m
