"""The co-contraction homotopy (:mod:`optimize.cocontraction`): its target, its steps, resume and bad input.

Small runs (6 s checks at 0.5 ms, one round, one step size) from tuned_heel (the start of the shipped default's
pipeline, configs/pipeline_cocontraction.yaml); what is checked:

* the target weights reproduce the least-effort profile they were fitted to (the NNLS fit, r2 > 0.8), and they
  lower the drive of the muscles that co-contract most (BFS, RF) below the gait's own weights;
* every kept step moved exactly one muscle's weights the stated fraction of the way, and the kept gait passes the
  check it was kept on (re-run here);
* a run interrupted after its first kept step and resumed gives the same files as one run straight through;
* bad options and a mismatched resume give one clear line (exit code 2) and write nothing;
* ``phase_offsets``: the check walks mode both with both calibrated reset phases shifted by hand, a shift that
  makes the gait fall fails a check the gait passes without it, and a run started without offsets is not
  resumed with them.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from cpgwalk.config import MUSCLES, load_config
from optimize import cocontraction as cc
from optimize.pulses import phase_profile
from optimize.verify import Box

SMALL = dict(steps=[0.25], rounds=1, modes=["both", "none"], seconds=6.0, dt=5e-4,
             box=Box(speed_mps=(1.2, 1.6), pitch_max_abs_rad=0.3, reset_jump_max_rad=0.05), workers=1,
             rms_slack=0.02)


def test_phase_profile_by_hand():
    phi = np.array([[0.1, 3.3], [3.3, 0.1], [6.2, 6.2]])
    vals = np.zeros((3, 18))
    vals[:, 0] = (1.0, 3.0, 5.0)  # right IL
    vals[:, 9] = (7.0, 9.0, 11.0)  # left IL
    p = phase_profile(phi, vals, n_bins=2)  # bin 0: phi < pi, bin 1: phi >= pi
    assert p[0, 0] == pytest.approx((1.0 + 9.0) / 2)
    assert p[0, 1] == pytest.approx((3.0 + 5.0 + 7.0 + 11.0) / 4)
    with pytest.raises(ValueError, match="bins"):
        phase_profile(phi, vals, n_bins=50)


def test_floor_target_lowers_the_co_contracting_muscles():
    cfg = load_config("tuned_heel", {"integrator.dt_s": 5e-4})
    W_star, info = cc.floor_target(cfg, seconds=6.0)
    assert info["r2"] > 0.8 and info["floor"] < 0.6 * info["effort"]
    W = cc.weights_of(cfg)
    assert W_star.shape == (9, 5) and np.all(W_star >= 0.0)
    for m in ("BFS", "RF"):
        i = MUSCLES.index(m)
        assert W_star[i].sum() < 0.5 * W[i].sum(), m
    np.testing.assert_array_equal(cc.weights_of(cc.with_weights(cfg, W_star)), W_star)


@pytest.fixture(scope="module")
def straight(tmp_path_factory):
    out = tmp_path_factory.mktemp("cc") / "straight"
    files, rms_max = cc.run(load_config("tuned_heel"), out, **SMALL)
    return out, files, rms_max


def test_kept_steps_move_one_muscle_and_pass_their_check(straight):
    out, files, rms_max = straight
    assert len(files) >= 2, "no step kept (the small run should keep at least one)"
    rows = [json.loads(line) for line in (out / "steps.jsonl").read_text().splitlines()]
    assert [r["step"] for r in rows] == list(range(len(files)))
    for prev, row in zip(files[:-1], rows[1:], strict=True):
        a, b = cc.weights_of(load_config(prev)), cc.weights_of(load_config(out / row["file"]))
        moved = [m for m in range(9) if not np.array_equal(a[m], b[m])]
        assert moved == [MUSCLES.index(row["muscle"])]
        assert row["lam"] == 0.25
    last = load_config(files[-1])
    ok, _, meas = cc.check(last, SMALL["modes"], SMALL["seconds"], SMALL["dt"], SMALL["box"], 1, rms_max)
    assert ok, meas
    first = np.mean([v["effort"] for v in rows[0]["check"].values()])
    assert np.mean([v["effort"] for v in rows[-1]["check"].values()]) < first


def test_interrupted_and_resumed_run_is_the_same(straight, tmp_path, monkeypatch):
    out0, files0, _ = straight
    out = tmp_path / "resumed"
    real = cc.check
    calls = {"n": 0, "kept": 0}

    def interrupting(*args, **kw):
        r = real(*args, **kw)
        calls["n"] += 1
        calls["kept"] += bool(r[0]) and calls["n"] > 1
        if calls["kept"] == 1:
            raise KeyboardInterrupt
        return r

    monkeypatch.setattr(cc, "check", interrupting)
    with pytest.raises(KeyboardInterrupt):
        cc.run(load_config("tuned_heel"), out, **SMALL)
    monkeypatch.setattr(cc, "check", real)
    start_written = (out / "step_000.yaml").stat().st_mtime_ns
    files, _ = cc.run(load_config("tuned_heel"), out, **SMALL)
    assert (out / "step_000.yaml").stat().st_mtime_ns == start_written  # resumed, not started over
    assert [f.name for f in files] == [f.name for f in files0]
    for a, b in zip(files, files0, strict=True):
        assert a.read_text() == b.read_text()


def test_a_run_stopped_before_its_state_was_written_logs_each_step_once(straight, tmp_path, monkeypatch):
    out0, files0, _ = straight
    out = tmp_path / "late"
    real = cc.atomic_write_text
    calls = {"n": 0}

    def dying(path, text):
        if path.name == "state.json" and '"steps": 1,' in text and calls["n"] == 0:
            calls["n"] += 1
            raise KeyboardInterrupt  # step_001.yaml and its log line exist; state.json still says 0 steps
        return real(path, text)

    monkeypatch.setattr(cc, "atomic_write_text", dying)
    with pytest.raises(KeyboardInterrupt):
        cc.run(load_config("tuned_heel"), out, **SMALL)
    assert (out / "step_001.yaml").exists() and len((out / "steps.jsonl").read_text().splitlines()) == 2
    with open(out / "steps.jsonl", "a") as fh:
        fh.write('{"step": 2, "rou')  # and a line torn by the kill
    monkeypatch.setattr(cc, "atomic_write_text", real)
    cc.run(load_config("tuned_heel"), out, **SMALL)
    assert (out / "steps.jsonl").read_text() == (out0 / "steps.jsonl").read_text()


def test_rounds_recompute_the_target_and_stop_on_a_small_gain(tmp_path, capsys):
    out = tmp_path / "two"
    files, _ = cc.run(load_config("tuned_heel"), out, **{**SMALL, "rounds": 3, "min_gain": 10.0})
    st = json.loads((out / "state.json").read_text())
    assert st["done"] and st["round"] == 1  # round 2 saw its effort fall by less than 10 and stopped
    assert "down by less than 10 over the last round; stop" in capsys.readouterr().out
    rows = [json.loads(line) for line in (out / "steps.jsonl").read_text().splitlines()]
    assert {r["round"] for r in rows[1:]} == {1} and len(files) == len(rows)


def test_bad_options_are_one_clear_line(tmp_path, capsys):
    assert cc.main(["tuned_heel", "--out", str(tmp_path / "x"), "--steps", "0", "1.5"]) == 2
    assert "--steps" in capsys.readouterr().err
    assert cc.main(["tuned_heel", "--out", str(tmp_path / "x"), "--seconds", "4"]) == 2
    assert "--seconds 4.0" in capsys.readouterr().err
    f = tmp_path / "file"
    f.write_text("")
    assert cc.main(["tuned_heel", "--out", str(f)]) == 2
    assert "is not a folder" in capsys.readouterr().err
    assert cc.main(["tuned_heel", "--out", str(tmp_path / "y"), "--write", str(tmp_path / "no" / "w.yaml")]) == 2
    assert "--write" in capsys.readouterr().err
    assert cc.main(["tuned_heel", "--out", str(tmp_path / "x"), "--steps", "0.1", "0.5"]) == 2
    assert "largest first" in capsys.readouterr().err
    assert cc.main(["tuned_heel", "--out", str(tmp_path / "x"), "--speed", "1.5", "1.3"]) == 2
    assert "--speed 1.5 1.3" in capsys.readouterr().err
    assert not (tmp_path / "x").exists() and not (tmp_path / "y").exists()


def test_a_resume_with_other_options_is_refused(straight, tmp_path):
    out0, _, _ = straight
    with pytest.raises(cc.ConfigError, match="seconds = 6.0, now 8.0"):
        cc.run(load_config("tuned_heel"), out0, **{**SMALL, "seconds": 8.0})
    with pytest.raises(cc.ConfigError, match="another start config"):
        cc.run(load_config("tuned"), out0, **SMALL)
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "state.json").write_text("{not json")
    with pytest.raises(cc.ConfigError, match="not a cocontraction state file"):
        cc.run(load_config("tuned_heel"), bad, **SMALL)


def test_a_start_that_fails_its_own_check_is_refused(tmp_path):
    with pytest.raises(cc.ConfigError, match="the start does not pass"):
        cc.run(load_config("tuned_heel"), tmp_path / "z", **{**SMALL, "box": Box(speed_mps=(1.6, 2.0))})


def test_the_command_writes_its_gait_and_finalize_lists_the_run(tmp_path, capsys):
    from optimize.finalize import main as finalize

    out, gait, shipped = tmp_path / "run", tmp_path / "gait.yaml", tmp_path / "shipped.yaml"
    small = ["--steps", "0.25", "--rounds", "1", "--seconds", "6", "--dt", "5e-4", "--final-seconds", "6",
             "--final-dt", "5e-4", "--speed", "1.2", "1.6", "--rms-slack", "0.02", "--workers", "1"]
    assert cc.main(["tuned_heel", "--out", str(out), "--write", str(gait), *small]) == 0
    meta = json.loads((out / "run.json").read_text())
    assert meta["kept_steps"] >= 1 and meta["passed"] == f"step_{meta['kept_steps']:03d}.yaml"
    assert meta["final_check"][0]["passed"] and meta["wall_s"] > 0.0
    # the written gait is the passing step with its phases calibrated at the final check's step
    assert cc.weights_of(load_config(gait)).tolist() == cc.weights_of(load_config(out / meta["passed"])).tolist()
    assert load_config(gait).integrator.dt_s == 5e-4
    assert (out / "best.yaml").read_text() == gait.read_text()  # finalize's default --config of a run
    assert finalize([str(out), "--out", str(shipped), "--config", str(gait)]) == 0
    head = shipped.read_text().split("\nname:")[0]
    assert "Produced by optimize.cocontraction from tuned_heel" in head
    assert f"co-contraction homotopy, {meta['kept_steps']} kept steps" in head
    assert "python -m optimize.cocontraction" in head
    assert load_config(shipped).integrator.dt_s == 1e-4  # finalize ships at the reference step
    capsys.readouterr()
    assert cc.main(["tuned_heel", "--out", str(out), *small[:-2], "--workers", "1", "--min-gain", "-1"]) == 2
    assert "--min-gain -1.0" in capsys.readouterr().err


def test_phase_offsets_walk_the_shifted_phases_and_can_fail_the_check():
    import math

    from cpgwalk.config import replace
    from cpgwalk.measures import summarize
    from cpgwalk.sim.simulator import Simulator

    cfg = load_config("tuned_heel")
    args = (["both", "none"], SMALL["seconds"], SMALL["dt"], SMALL["box"], 1)
    ok0, kept, meas0 = cc.check(cfg, *args)
    assert ok0 and "shifted" not in meas0
    ok, kept2, meas = cc.check(cfg, *args, phase_offsets=[0.02])
    assert ok and kept2 == kept and meas["shifted"]["+0.02"]["fails"] == []
    # the shifted walk is mode both with both calibrated phases moved by +0.02 rad, by hand
    pr = kept.nervous.phase_reset
    by_hand = replace(kept, **{"integrator.dt_s": SMALL["dt"], "nervous.phase_reset.mode": "both",
                               "nervous.phase_reset.phi_off_rad": (pr.phi_off_rad + 0.02) % (2 * math.pi),
                               "nervous.phase_reset.phi_contact_rad": (pr.phi_contact_rad + 0.02) % (2 * math.pi)})
    traj = Simulator(by_hand).rollout(SMALL["seconds"])
    assert traj.status == "walking" and meas["shifted"]["+0.02"]["walked_s"] == SMALL["seconds"]
    assert meas["shifted"]["+0.02"]["speed_mps"] == summarize(traj, transient_s=3.0)["mean_speed_mps"]
    assert meas["shifted"]["+0.02"]["speed_mps"] != meas0["both"]["speed_mps"]  # the shift moved the gait
    # +0.3 rad (48 ms of the pattern) makes this gait fall: the check the gait passed now fails, and says why
    ok, _, meas = cc.check(cfg, *args, phase_offsets=[0.02, 0.3])
    assert not ok and meas["shifted"]["+0.02"]["fails"] == []
    assert "phases +0.3 rad: fell at" in cc.fail_text(meas) and "none:" not in cc.fail_text(meas)
    # a check that failed in a mode does not walk the offsets
    ok, _, meas = cc.check(cfg, ["both"], SMALL["seconds"], SMALL["dt"], Box(speed_mps=(1.6, 2.0)), 1,
                           phase_offsets=[0.02])
    assert not ok and "shifted" not in meas


def test_a_run_without_offsets_is_not_resumed_with_them(straight, tmp_path, capsys):
    out0, _, _ = straight
    assert "phase_offsets" not in json.loads((out0 / "state.json").read_text())["args"]
    with pytest.raises(cc.ConfigError, match=r"phase_offsets = None, now \[0.02\]"):
        cc.run(load_config("tuned_heel"), out0, **SMALL, phase_offsets=[0.02])
    for bad in ("0", "0.8"):
        assert cc.main(["tuned_heel", "--out", str(tmp_path / "x"), "--phase-offsets", "-0.02", bad]) == 2
        assert f"--phase-offsets {float(bad)}: each offset must be non-zero" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
