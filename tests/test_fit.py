"""The Levenberg-Marquardt fit to Winter's cycle (:mod:`optimize.fit`): residuals, Jacobian, step, runs.

What is checked against an independent reference:

* the residual vector's joint part squares to the mean over both legs of the RMS errors that
  :func:`cpgwalk.plots.rms_vs_winter` gives for the same walk's mean cycles, and its last four entries are the
  speed, cycle, effort and pitch measured by hand from the trajectory;
* the forward-difference Jacobian of an affine residual is its matrix;
* the step solves the damped normal equations when no bound is active (linear algebra), and keeps to the trust
  radius and to [0, 1] when they are;
* the check of ``--check-modes`` walks each mode on one reset-free walk and gives what one calibrated walk per
  mode gives, and one mode's fall fails the candidate;
* a small run (8 s walks at 0.5 ms): its cost never rises, every accepted gait passes its check again, an
  interrupted and resumed run writes the same files, and bad options get one clear line and write nothing.
"""

from __future__ import annotations

import dataclasses
import json
import math
import shutil

import numpy as np
import pytest

from cpgwalk.config import ConfigError, load_config, replace
from optimize import fit

SMALL = fit.FitSettings(seconds=8.0, transient=3.0, dt=5e-4, check_seconds=12.0, resets_on=5.0, iterations=2,
                        speed=(1.2, 1.6))


@pytest.fixture(scope="module")
def tuned():  # the start of the default's pipeline (configs/pipeline_fit.yaml)
    return load_config("tuned_vmax")


@pytest.mark.parametrize("mode", ["none", "both"])
def test_residuals_square_to_the_rms_of_both_legs(tuned, mode):
    """The residual walk in --residual-mode (none, or both at the config's phases) gives the RMS, speed,
    cycle, effort and pitch computed here by hand from the same walk; the two modes' walks differ."""
    from cpgwalk.measures import exact_mean
    from cpgwalk.plots import leg_cycles, mean_joint_cycle, rms_vs_winter
    from cpgwalk.sim.simulator import Simulator

    s = fit.FitSettings(seconds=8.0, transient=3.0, dt=5e-4, joints={"hip": 1.0, "knee": 2.0, "ankle": 0.5},
                        residual_mode=mode)
    r, info = fit.residuals(tuned, s)
    assert r is not None and info["status"] == "walking"
    other, _ = fit.residuals(tuned, dataclasses.replace(s, residual_mode="both" if mode == "none" else "none"))
    assert other is not None and not np.allclose(other, r)
    tr = Simulator(replace(tuned, **{"nervous.phase_reset.mode": mode, "integrator.dt_s": 5e-4})).rollout(8.0)
    want = 0.0
    for leg in (0, 1):
        rms = rms_vs_winter(mean_joint_cycle(tr, leg=leg, cycles=leg_cycles(tr, 3.0, leg, fallback=False)))
        want += sum((s.joints[j] * rms[j]) ** 2 for j in fit.JOINTS) / 2
    assert float(np.sum(r[:-4] ** 2)) == pytest.approx(want, rel=1e-9)
    late = tr.t >= 3.0
    v = (tr.com[late, 0][-1] - tr.com[late, 0][0]) / (tr.t[late][-1] - tr.t[late][0])
    effort = float(np.mean(np.sum(tr.act[late] ** 2, axis=1)))
    assert r[-4] == pytest.approx(s.w_speed * (v - 1.4), rel=1e-9)
    assert r[-2] == pytest.approx(s.w_effort * effort, rel=1e-9)
    assert r[-1] == pytest.approx(s.w_pitch * exact_mean(tr.trunk_pitch[late]), rel=1e-9)
    from cpgwalk.measures import steps

    cycles = np.concatenate([np.diff(c)[c[:-1] >= 3.0] for c in (steps(tr, 0)[0], steps(tr, 1)[0])])
    assert 0.9 < cycles.mean() < 1.1 and r[-3] == pytest.approx(s.w_cycle * (cycles.mean() - 1.0), rel=1e-9)


def test_the_symmetry_residuals_are_the_legs_phase_differences(tuned):
    """--w-symmetry 2: two more entries, 2 x the right-minus-left phase at contact and at foot-off of the same walk
    (:func:`cpgwalk.experiments.neutral.leg_asymmetry`, tested by hand in tests/test_symmetry.py); the others are
    those of the default vector, which has none (w 0)."""
    from cpgwalk.experiments.neutral import leg_asymmetry
    from cpgwalk.sim.simulator import Simulator

    s = fit.FitSettings(seconds=8.0, transient=3.0, dt=5e-4)
    r0, _ = fit.residuals(tuned, s)
    r2, info = fit.residuals(tuned, dataclasses.replace(s, w_symmetry=2.0))
    assert len(r2) == len(r0) + 2 and np.array_equal(r2[:-2], r0)
    c = replace(tuned, **{"nervous.phase_reset.mode": "none", "integrator.dt_s": 5e-4})
    a = leg_asymmetry(Simulator(c).rollout(8.0), c, 3.0)
    assert r2[-2] == pytest.approx(2.0 * a["contact_rad"], abs=1e-12)
    assert r2[-1] == pytest.approx(2.0 * a["off_rad"], abs=1e-12)
    assert info["asymmetry_rad"] == {"contact": a["contact_rad"], "off": a["off_rad"]}
    with pytest.raises(ConfigError, match="--w-symmetry -1"):
        dataclasses.replace(s, w_symmetry=-1.0).check()


def test_the_symmetric_trunk_hip_reference_moves_only_the_hip_residuals(tuned):
    """--hip-reference symmetric_trunk: on the same walk each leg's hip entries move by w_hip (App. A's hip minus
    the symmetric-trunk hip) / sqrt(2 x 101), Winter's own tables; knee, ankle, the last four and the logged RMS
    (App. A's) stay; a bad name is refused."""
    from cpgwalk.reference import winter_cycle, winter_segments

    s = fit.FitSettings(seconds=8.0, transient=3.0, dt=5e-4, joints={"hip": 2.0, "knee": 1.0, "ankle": 1.0})
    r0, i0 = fit.residuals(tuned, s)
    r1, i1 = fit.residuals(tuned, dataclasses.replace(s, hip_reference="symmetric_trunk"))
    n = 101
    shift = 2.0 * (winter_cycle()["hip"] - winter_segments()["hip_symmetric_trunk"]) / math.sqrt(2 * n)
    d = r1 - r0
    for leg in (0, 1):
        hip = slice(3 * n * leg, 3 * n * leg + n)
        assert np.allclose(d[hip], shift, atol=1e-12)
        assert not d[3 * n * leg + n:3 * n * (leg + 1)].any()
    assert not d[-4:].any() and i1["rms"] == i0["rms"]
    with pytest.raises(ConfigError, match="--hip-reference 'thigh': expected winter or symmetric_trunk"):
        dataclasses.replace(s, hip_reference="thigh").check()


def test_the_jacobian_of_an_affine_residual_is_its_matrix(tuned, monkeypatch):
    space = fit._space(tuned, "configs/tune_ankle.yaml")
    rng = np.random.default_rng(3)
    M = rng.standard_normal((7, space.n))
    c = rng.standard_normal(7)

    def affine(cfg, s):
        return M @ space.encode(cfg) + c, {"status": "walking"}

    monkeypatch.setattr(fit, "residuals", affine)
    u = np.clip(space.x0, 0.0, 1.0)
    u[0] = 1.0  # at the upper bound: a backward difference
    J, zero = fit.jacobian(space, u, M @ u + c, SMALL, workers=1)
    assert zero == 0
    np.testing.assert_allclose(J, M, rtol=1e-6, atol=1e-6)


def test_the_step_solves_the_damped_normal_equations():
    rng = np.random.default_rng(0)
    J, r = rng.standard_normal((30, 5)), rng.standard_normal(30)
    u = np.full(5, 0.5)
    mu = 0.1
    d = fit.lm_step(J, r, u, radius=10.0, damping=mu)
    want = np.linalg.solve(J.T @ J + mu * np.eye(5), -J.T @ r)
    if np.all(np.abs(want) < 0.5):  # no bound active: the unconstrained solution
        np.testing.assert_allclose(d, want, atol=1e-9)
    small = fit.lm_step(J, r, u, radius=0.01, damping=mu)
    assert np.all(np.abs(small) <= 0.01 + 1e-12)
    edge = fit.lm_step(J, r, np.array([0.0, 1.0, 0.5, 0.5, 0.5]), radius=0.3, damping=mu)
    assert edge[0] >= 0.0 and edge[1] <= 0.0


def _same(a: dict, b: dict) -> bool:
    """Equal summaries, NaN equal to NaN (a summary that crossed a process boundary holds new NaN objects)."""
    return a.keys() == b.keys() and all(
        (isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y)) or x == y
        for x, y in ((a[k], b[k]) for k in a))


def test_calibrated_walks_equal_one_calibrated_job_per_mode(tuned):
    """One reset-free walk for several modes gives, mode by mode, what separate calibrated_job calls give, and
    what the App. A.2 steps composed by hand give (walk without resets, calibrate on it, walk with the resets
    switched on at 5 s); with 2 workers the same again."""
    from cpgwalk import Simulator
    from cpgwalk.experiments.neutral import calibrated_config, calibration_from, walk_with_resets_on
    from cpgwalk.measures import summarize
    from optimize.verify import calibrated_job, calibrated_walks

    cfg = replace(tuned, **{"integrator.dt_s": 5e-4})
    modes = ("contact", "none", "both")
    res = calibrated_walks(cfg, modes, 8.0, 3.0, 5.0)
    for mode in modes:
        one = calibrated_job((cfg, mode, 8.0, 3.0, 5.0))
        assert _same(res["summaries"][mode], one["summary"]), mode
        assert res["configs"][mode] == one["config"], mode
    assert _same(res["free"], calibrated_job((cfg, "none", 8.0, 3.0, 5.0))["free"])
    assert res["summaries"]["contact"]["reset_jump_rad"] > 0.0  # the resets ran

    free = Simulator(replace(cfg, **{"nervous.phase_reset.mode": "none"})).rollout(8.0)
    cal = calibration_from(free, cfg, transient_s=3.0)
    by_hand = summarize(walk_with_resets_on(calibrated_config(cfg, cal, "both"), 8.0, 5.0), transient_s=3.0)
    for k in ("time_walked_s", "mean_speed_mps", "gait_cycle_s", "mean_activation_sq"):
        assert res["summaries"]["both"][k] == by_hand[k], k
    assert res["summaries"]["none"]["mean_speed_mps"] == summarize(free, transient_s=3.0)["mean_speed_mps"]

    par = calibrated_walks(cfg, modes, 8.0, 3.0, 5.0, workers=2)
    for mode in modes:
        assert _same(par["summaries"][mode], res["summaries"][mode]), mode
        assert par["configs"][mode] == res["configs"][mode], mode


def test_calibrated_checks_equal_one_calibrated_job_per_candidate_and_mode(tuned):
    """optimize.verify --calibrate's check (one reset-free walk per candidate): for two candidates, on 2 workers
    and on 1, and for one candidate alone, every (candidate, mode) gets what its own calibrated_job gives."""
    from optimize.verify import calibrated_checks, calibrated_job

    base = replace(tuned, **{"integrator.dt_s": 5e-4})
    faster = base.nervous.posture.v_com_ref_m_s + 0.05
    cands = [base, replace(base, **{"nervous.posture.v_com_ref_m_s": faster})]
    modes = ("none", "both")
    want = [{m: calibrated_job((c, m, 6.0, 3.0, 0.0)) for m in modes} for c in cands]
    for workers, cfgs in ((2, cands), (1, cands), (2, cands[1:])):
        got = calibrated_checks(cfgs, modes, 6.0, 3.0, 0.0, workers=workers)
        assert len(got) == len(cfgs)
        for g, w in zip(got, want[len(cands) - len(cfgs):], strict=True):
            for m in modes:
                assert _same(g["summaries"][m], w[m]["summary"]), (workers, m)
                assert g["configs"][m] == w[m]["config"], (workers, m)
    # the two candidates differ, so the comparison can tell them apart
    assert want[0]["both"]["config"] != want[1]["both"]["config"]


def test_the_check_walks_every_check_mode_and_fails_on_any(tuned, monkeypatch):
    """--check-modes off contact both: the check reports each mode (plus none) with the measures of that mode's
    calibrated walk; a candidate that falls in one mode only (here contact, forced) does not pass."""
    from optimize import verify

    s = dataclasses.replace(SMALL, check_modes=("off", "contact", "both"))
    out = fit._candidate_job((tuned, s))
    assert set(out["check"]) == {"none", "off", "contact", "both"}
    cfg = replace(tuned, **{"integrator.dt_s": s.dt})
    for mode in ("off", "contact", "both"):
        one = verify.calibrated_job((cfg, mode, s.check_seconds, 3.0, s.resets_on))["summary"]
        assert out["check"][mode] == {"walked_s": one["time_walked_s"], "speed_mps": one["mean_speed_mps"],
                                      "jump_rad": one["reset_jump_rad"], "step_asymmetry": one["step_asymmetry"]}
    assert out["passed"], out["fails"]
    real = verify.calibrated_walks

    def contact_falls(*args, **kw):
        res = real(*args, **kw)
        if "contact" in res["summaries"]:
            res["summaries"]["contact"] = {**res["summaries"]["contact"], "status": "fallen", "time_walked_s": 4.0}
        return res

    monkeypatch.setattr(verify, "calibrated_walks", contact_falls)
    bad = fit._candidate_job((tuned, s))
    assert not bad["passed"] and bad["fails"] == ["contact: fallen at 4.00 s"]
    assert fit._candidate_job((tuned, SMALL))["passed"]  # the default check walks both only


def test_the_check_bounds_the_step_asymmetry_of_every_walk():
    """--max-asymmetry: tuned_compass limps without resets (its 20 s reset-free walk's steps are 3-4 % apart over
    the later half), so a 2 % bound fails it in mode none only, with the value that
    :func:`cpgwalk.measures.step_times` gives on an independent rollout; a 5 % bound (and the default, none)
    passes it."""
    from cpgwalk.measures import step_times
    from cpgwalk.sim.simulator import Simulator

    cfg = load_config("tuned_compass")
    s = fit.FitSettings(seconds=8.0, transient=3.0, check_seconds=20.0, resets_on=0.0,
                        check_modes=("off", "contact", "both"))
    c = replace(cfg, **{"nervous.phase_reset.mode": "none"})
    tr = Simulator(c).rollout(20.0)  # from its start state, at 6 s
    a = step_times(tr, 0.5 * (tr.start_time + tr.end_time))["step_asymmetry"]
    assert 0.03 < a < 0.05, a
    out = fit.candidate(cfg, dataclasses.replace(s, max_asymmetry=0.02), workers=1)
    assert out["fails"] == [f"none: step asymmetry {a:.3f}"]
    assert fit.candidate(cfg, dataclasses.replace(s, max_asymmetry=0.05), workers=1)["passed"]
    assert fit.candidate(cfg, s, workers=1)["passed"]


@pytest.fixture(scope="module")
def straight(tmp_path_factory, tuned):
    out = tmp_path_factory.mktemp("fit") / "straight"
    files = fit.run(tuned, out, SMALL, workers=1)
    return out, files


def test_a_small_run_lowers_the_cost_and_its_gaits_pass_their_check(straight):
    out, files = straight
    rows = [json.loads(line) for line in (out / "iterations.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == list(range(len(rows)))
    costs = [r["cost"] for r in rows]
    assert all(b <= a for a, b in zip(costs[:-1], costs[1:], strict=True)), costs
    assert len(files) >= 2, "no iteration accepted (the small run should accept one)"
    assert costs[-1] < costs[0]
    for row in rows[1:]:
        if row["accepted"]:
            assert row["cost"] < row["cost_before"]
            assert any(c["passed"] and c["cost"] == row["cost"] for c in row["candidates"])
    last = fit._candidate_job((load_config(files[-1]), SMALL))
    assert last["passed"], last["fails"]
    assert float(np.sum(np.asarray(last["r"]) ** 2)) == pytest.approx(costs[-1], rel=1e-12)


def test_an_interrupted_and_resumed_run_writes_the_same_files(straight, tmp_path, monkeypatch, tuned):
    out0, files0 = straight
    out = tmp_path / "resumed"
    real = fit.atomic_write_text
    calls = {"n": 0}

    def dying(path, text):
        if path.name == "state.json" and '"iteration": 1,' in text and calls["n"] == 0:
            calls["n"] += 1
            raise KeyboardInterrupt  # iteration 1's files exist; state.json still says iteration 0
        return real(path, text)

    monkeypatch.setattr(fit, "atomic_write_text", dying)
    with pytest.raises(KeyboardInterrupt):
        fit.run(tuned, out, SMALL, workers=1)
    monkeypatch.setattr(fit, "atomic_write_text", real)
    with open(out / "iterations.jsonl", "a") as fh:
        fh.write('{"iteration": 2, "cos')  # and a line torn by the kill
    files = fit.run(tuned, out, SMALL, workers=1)
    assert [f.name for f in files] == [f.name for f in files0]
    for a, b in zip(files, files0, strict=True):
        assert a.read_text() == b.read_text()
    strip = [{k: v for k, v in json.loads(x).items() if k != "wall_s"}
             for x in (out / "iterations.jsonl").read_text().splitlines()]
    want = [{k: v for k, v in json.loads(x).items() if k != "wall_s"}
            for x in (out0 / "iterations.jsonl").read_text().splitlines()]
    assert strip == want


def test_a_resume_with_other_options_or_start_is_refused(straight, tmp_path):
    out0, _ = straight
    with pytest.raises(ConfigError, match="seconds = 8.0, now 9.0"):
        fit.run(load_config("tuned_vmax"), out0, dataclasses.replace(SMALL, seconds=9.0), workers=1)
    with pytest.raises(ConfigError, match="another start config"):
        fit.run(load_config("tuned_heel"), out0, SMALL, workers=1)
    with pytest.raises(ConfigError, match="residual_mode = 'none', now 'both'"):
        fit.run(load_config("tuned_vmax"), out0, dataclasses.replace(SMALL, residual_mode="both"), workers=1)
    old = tmp_path / "old"  # a state file written before --residual-mode existed resumes with its default
    shutil.copytree(out0, old)
    st = json.loads((old / "state.json").read_text())
    del st["args"]["residual_mode"], st["args"]["check_modes"]
    (old / "state.json").write_text(json.dumps(st))
    assert fit.run(load_config("tuned_vmax"), old, SMALL, workers=1) == [old / f for f in st["files"]]
    with pytest.raises(ConfigError, match="residual_mode = 'none', now 'both'"):
        fit.run(load_config("tuned_vmax"), old, dataclasses.replace(SMALL, residual_mode="both"), workers=1)
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "state.json").write_text("{not json")
    with pytest.raises(ConfigError, match="not a fit state file"):
        fit.run(load_config("tuned_vmax"), bad, SMALL, workers=1)


@pytest.mark.parametrize("args, msg", [
    (["--seconds", "-1"], "--seconds -1.0"),
    (["--transient", "10"], "--transient 10.0"),
    (["--radius", "0.5"], "--radius 0.5"),
    (["--fractions", "0.5", "1"], "--fractions"),
    (["--joints", "0", "0", "0"], "--joints"),
    (["--resets-on", "40"], "--resets-on 40.0"),
    (["--speed", "1.5", "1.3"], "--speed 1.5 1.3"),
    (["--tune-config", "no/such.yaml"], "--tune-config no/such.yaml"),
    (["--final-dt", "0.01"], "--final-dt 0.01"),
    (["--check-modes", "none"], "--check-modes none: give one or more of off, contact, both"),
    (["--check-modes", "both", "both"], "--check-modes both both"),
    (["--max-asymmetry", "0"], "--max-asymmetry 0.0: must be above 0"),
])
def test_bad_options_are_one_clear_line_and_write_nothing(tmp_path, capsys, args, msg):
    out = tmp_path / "x"
    assert fit.main(["tuned_vmax", "--out", str(out), *args]) == 2
    err = capsys.readouterr().err
    assert msg in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_the_command_writes_its_gait_and_finalize_lists_the_run(tmp_path, capsys):
    from optimize.finalize import main as finalize

    out, gait, shipped = tmp_path / "run", tmp_path / "gait.yaml", tmp_path / "shipped.yaml"
    small = ["--seconds", "8", "--transient", "3", "--dt", "5e-4", "--check-seconds", "12", "--resets-on", "5",
             "--iterations", "1", "--speed", "1.2", "1.6", "--final-seconds", "8", "--final-dt", "5e-4",
             "--final-modes", "none", "--workers", "1"]
    assert fit.main(["tuned_vmax", "--out", str(out), "--write", str(gait), *small]) == 0
    meta = json.loads((out / "run.json").read_text())
    assert meta["passed"] is not None and meta["final_check"][0]["passed"]
    assert meta["wall_s"] > json.loads((out / "state.json").read_text())["wall_s"] > 0.0  # search, then final check
    assert (out / "best.yaml").read_text() == gait.read_text()
    assert finalize([str(out), "--out", str(shipped), "--config", str(gait)]) == 0
    head = shipped.read_text().split("\nname:")[0]
    assert "Produced by optimize.fit from tuned_vmax" in head
    assert f"Levenberg-Marquardt fit to Winter's cycle, {meta['accepted']} accepted iterations" in head
    assert math.isclose(load_config(shipped).integrator.dt_s, 1e-4)
