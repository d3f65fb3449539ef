"""The pipeline runner (optimize.pipeline): stage-file checks, the commands it builds, a real two-stage run
(tune smoke + finalize) and its resume after a finished stage."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from cpgwalk import load_config
from optimize.pipeline import load_stages

ROOT = Path(__file__).resolve().parents[1]


def _write(tmp_path: Path, stages: list) -> Path:
    p = tmp_path / "stages.yaml"
    p.write_text(yaml.safe_dump({"stages": stages}))
    return p


@pytest.mark.parametrize("stages, msg", [
    ([], "non-empty list"),
    ([{"name": "a", "kind": "bake"}],
     r"kind = 'bake': allowed values are tune, calibrate, desaturate, cocontraction, fit, verify, finalize, pipeline"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "joints": 2}], r"joints = 2: expected a non-empty list"),
    ([{"name": "a", "kind": "tune", "base": "x.yaml", "tune_config": "t"},
      {"name": "v", "kind": "verify", "modes": ["both", False]}],
     r"stages\[1\].modes = \['both', False\]: expected a non-empty list of none, off, contact, both \(quote"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "final_modes": ["fast"]}], r"final_modes = \['fast'\]"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "residual_mode": "off"}],
     r"residual_mode = 'off': expected none or both"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "method": "simplex"}],
     r"method = 'simplex': expected lm or compass"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "moves": 0}], r"moves = 0: expected a whole number >= 1"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "max_asymmetry": "2 %"}],
     r"max_asymmetry = '2 %': expected a number"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "hip_reference": "thigh"}],
     r"hip_reference = 'thigh': expected winter or symmetric_trunk"),
    ([{"name": "a", "kind": "cocontraction", "base": "x.yaml", "phase_offsets": 0.02}],
     r"stages\[0\].phase_offsets = 0.02: expected a non-empty list"),
    ([{"name": "a", "kind": "fit", "base": "x.yaml", "tune_config": "no/such.yaml"}],
     "tune_config = 'no/such.yaml': expected the path of a tuning config"),
    ([{"name": "a", "kind": "tune", "base": "x.yaml", "tune_config": "t", "popsiz": 3}], "unknown key.*popsiz"),
    ([{"name": "a", "kind": "tune", "tune_config": "t"}], "first stage needs a config file"),
    ([{"name": "a/b", "kind": "finalize", "out": "x"}], "unique name"),
])
def test_bad_stage_files_are_refused_with_the_stage_and_key(tmp_path, stages, msg):
    from cpgwalk.config import ConfigError

    with pytest.raises(ConfigError, match=msg):
        load_stages(_write(tmp_path, stages))


def test_shipped_stage_file_is_valid_and_chains_the_stages(tmp_path):
    r = subprocess.run([sys.executable, "-m", "optimize.pipeline", str(ROOT / "configs" / "pipeline_neutral.yaml"),
                        "--out", str(tmp_path / "p"), "--dry-run"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert "tune configs/tuned_nonneutral.yaml" in lines[0]
    assert f"tune {tmp_path / 'p' / 'human' / 'best.yaml'}" in lines[1]  # base: previous
    assert "optimize.verify" in lines[2] and str(tmp_path / "p" / "neutral") in lines[2] and "--calibrate" in lines[2]
    assert f"--config {tmp_path / 'p' / 'verify.yaml'}" in lines[3]
    assert not (tmp_path / "p").exists()  # a dry run writes nothing


def test_tune_set_becomes_tune_set_options():
    from optimize.pipeline import stage_command

    st = {"name": "a", "kind": "tune", "base": "x.yaml", "tune_config": "t.yaml", "set": {"a.b": 1},
          "tune_set": {"objective.kinematics_joints.ankle": 2.0, "objective.seconds": 4}}
    cmd, _ = stage_command(st, Path("out"), None, [], None)
    i = cmd.index("--tune-set")
    assert cmd[i:i + 4] == ["--tune-set", "objective.kinematics_joints.ankle=2.0", "--tune-set", "objective.seconds=4"]
    assert cmd[cmd.index("--set") + 1] == "a.b=1"


def test_two_stage_pipeline_runs_records_wall_times_and_resumes(tmp_path):
    out_cfg = tmp_path / "final.yaml"
    stages = _write(tmp_path, [
        {"name": "smoke", "kind": "tune", "base": str(ROOT / "configs" / "paper.yaml"),
         "tune_config": str(ROOT / "configs" / "tune_smoke.yaml"), "generations": 1, "popsize": 2, "seed": 3,
         "set": {"nervous.phase_reset.mode": "none"}},
        {"name": "ship", "kind": "finalize", "out": str(out_cfg)}])
    cmd = [sys.executable, "-m", "optimize.pipeline", str(stages), "--out", str(tmp_path / "p"), "--workers", "1"]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    rec = json.loads((tmp_path / "p" / "pipeline.json").read_text())
    assert [s["name"] for s in rec["stages"]] == ["smoke", "ship"]
    assert all(s["wall_s"] > 0 for s in rec["stages"])
    head = out_cfg.read_text()
    assert "pipeline stage smoke (tune):" in head and "optimize.pipeline" in head
    cfg = load_config(out_cfg)
    assert cfg.integrator.dt_s == 1e-4
    best = load_config(tmp_path / "p" / "smoke" / "best.yaml")
    assert cfg.nervous.weights == best.nervous.weights
    # run again: both stages are skipped, nothing is recomputed
    r2 = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert r2.returncode == 0 and r2.stdout.count("done earlier") == 2, r2.stdout


def test_verify_calibrate_writes_the_candidate_with_its_own_calibrated_phases(tmp_path):
    """optimize.verify --calibrate: the written config carries the App. A.2 phases of that candidate,
    calibrated at the check's step, the same as a separate calibrate_reset of the candidate gives."""
    from cpgwalk.config import replace
    from cpgwalk.experiments.neutral import calibrate_reset
    from optimize.verify import candidates

    run = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "cpgwalk.cli", "tune", str(ROOT / "configs" / "tuned_nonneutral.yaml"),
                        "--tune-config", str(ROOT / "configs" / "tune_smoke.yaml"), "--out", str(run),
                        "--generations", "1", "--popsize", "2", "--workers", "1", "--quiet",
                        "--set", "nervous.phase_reset.mode=none"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    out = tmp_path / "verified.yaml"
    r = subprocess.run([sys.executable, "-m", "optimize.verify", str(run), "--top", "1", "--seconds", "6",
                        "--modes", "contact", "none", "--calibrate", "--speed", "0.5", "2.5", "--workers", "1",
                        "--write", str(out)], capture_output=True, text=True, cwd=ROOT)
    assert " j0." in r.stdout, r.stdout + r.stderr[-2000:]
    (_, _, _, cand), = candidates(run, 1)
    if r.returncode == 0:
        cfg = load_config(out)
        cal = calibrate_reset(replace(cand, **{"integrator.dt_s": 1e-4}), 6.0)
        assert cfg.nervous.phase_reset.phi_off_rad == pytest.approx(cal.phi_off_rad, abs=1e-12)
        assert cfg.nervous.phase_reset.phi_contact_rad == pytest.approx(cal.phi_contact_rad, abs=1e-12)
        assert cfg.nervous.phase_reset.mode == "contact"
    else:  # the candidate missed the box: the table says why and nothing is written
        assert r.returncode == 1 and not out.exists(), r.stdout


def _children(pid: int) -> set[int]:
    out: set[int] = set()
    for task in Path(f"/proc/{pid}/task").iterdir():
        text = (task / "children").read_text().split()
        out |= {int(c) for c in text}
    return out


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="needs Linux /proc")
def test_sigterm_stops_a_tuning_run_and_its_workers(tmp_path):
    """kill PID on `cpgwalk tune` takes the Ctrl-C path: exit 130, the resume hint, and no pool worker left
    computing (before, the workers of a killed run kept going for minutes)."""
    import signal
    import time

    run = tmp_path / "run"
    p = _start_tune(run, [sys.executable, "-m", "cpgwalk.cli", *_long_tune_args(run)])
    workers = _children(p.pid)
    assert workers, "the run should have a worker pool"
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "resume with cpgwalk tune --resume" in err and "Traceback" not in err
    time.sleep(1.0)
    alive = _running(workers)
    assert not alive, f"pool workers still running after the run ended: {alive}"


def test_verify_first_writes_the_same_candidate_and_checks_fewer(tmp_path):
    """optimize.verify --first checks one candidate at a time and stops at the first that passes: the written
    config is byte for byte the one the full table chooses; with no candidate passing, both exit with 1."""
    run = tmp_path / "run"
    r = subprocess.run([sys.executable, "-m", "cpgwalk.cli", "tune", str(ROOT / "configs" / "tuned.yaml"),
                        "--tune-config", str(ROOT / "configs" / "tune_smoke.yaml"), "--out", str(run),
                        "--generations", "1", "--popsize", "4", "--workers", "1", "--quiet", "--tune-set",
                        "cma.sigma0=0.005", "--set", "nervous.phase_reset.mode=none"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    for speed, rc in ((("0.5", "2.5"), 0), (("5.0", "6.0"), 1)):
        outs, rows = [], []
        for extra in ([], ["--first"]):
            out = tmp_path / f"v{len(outs)}_{speed[0]}.yaml"
            r = subprocess.run([sys.executable, "-m", "optimize.verify", str(run), "--top", "3", "--seconds", "4",
                                "--modes", "none", "--speed", *speed, "--pitch", "0.4", "--workers", "1",
                                "--write", str(out), *extra],
                               capture_output=True, text=True, cwd=ROOT)
            assert r.returncode == rc, r.stdout + r.stderr[-2000:]
            outs.append(out.read_bytes() if out.exists() else None)
            rows.append([ln for ln in r.stdout.splitlines() if ln[:4].strip().isdigit()])
        assert outs[0] == outs[1] and (outs[0] is not None) == (rc == 0)
        assert rows[1] == rows[0][:len(rows[1])]  # the same verdicts, in the same order
        stop = next((i + 1 for i, row in enumerate(rows[0]) if row.endswith("PASS")), len(rows[0]))
        assert len(rows[1]) == stop  # --first ends the table at the first pass


def _descendants(pid: int) -> set[int]:
    out, todo = set(), [pid]
    while todo:
        p = todo.pop()
        kids = _children(p) if Path(f"/proc/{p}").exists() else set()
        todo += sorted(kids - out)
        out |= kids
    return out


def _running(pids: set[int]) -> set[int]:
    return {w for w in pids if Path(f"/proc/{w}").exists()
            and "Z" not in Path(f"/proc/{w}/stat").read_text().split()[2]}


def _long_tune_args(run: Path) -> list[str]:
    """``cpgwalk`` arguments of a tuning run into ``run`` that lasts long enough to be interrupted (200
    generations, 2 pool workers)."""
    return ["tune", str(ROOT / "configs" / "paper.yaml"), "--tune-config", str(ROOT / "configs" / "tune_smoke.yaml"),
            "--out", str(run), "--generations", "200", "--popsize", "4", "--workers", "2", "--quiet"]


def _start_tune(run: Path, prefix: list[str], **kw) -> subprocess.Popen:
    """Start a tuning run (``prefix``: its command) and return once one generation is logged: both pool
    workers started and computed, none is still spawning."""
    import time

    p = subprocess.Popen(prefix, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT, **kw)
    t0 = time.time()
    while not ((run / "log.csv").exists() and len((run / "log.csv").read_text().splitlines()) >= 2) \
            and time.time() - t0 < 120 and p.poll() is None:
        time.sleep(0.2)
    return p


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="needs Linux /proc")
def test_pool_workers_exit_when_their_parent_is_killed(tmp_path):
    """kill -9 of a tuning run leaves no worker behind: they ignore Ctrl-C (the parent handles it), so they
    watch their parent instead and exit when it is gone."""
    import signal
    import time

    run = tmp_path / "run"
    p = _start_tune(run, [sys.executable, "-m", "cpgwalk.cli", *_long_tune_args(run)])
    workers = _children(p.pid)
    assert workers, "the run should have a worker pool"
    p.send_signal(signal.SIGKILL)
    p.communicate(timeout=60)
    t0 = time.time()
    while _running(workers) and time.time() - t0 < 10:
        time.sleep(0.2)
    assert not _running(workers), f"pool workers still running after their parent was killed: {workers}"


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="needs Linux /proc")
def test_ctrl_c_on_a_pipeline_waits_for_its_stage_and_leaves_nothing_running(tmp_path):
    """Ctrl-C on `optimize.pipeline` reaches the pipeline, its tune stage and the stage's workers. The pipeline
    waits until the stage has ended itself (checkpoint written, pool shut down) and says how to continue;
    before, it killed the stage 0.25 s later and left the stage's workers running."""
    import os
    import signal

    stages = _write(tmp_path, [
        {"name": "smoke", "kind": "tune", "base": str(ROOT / "configs" / "paper.yaml"),
         "tune_config": str(ROOT / "configs" / "tune_smoke.yaml"), "generations": 200, "popsize": 4, "seed": 3},
        {"name": "ship", "kind": "finalize", "out": str(tmp_path / "final.yaml")}])
    code = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "
            "from optimize.pipeline import main; sys.exit(main(sys.argv[1:]))")
    run = tmp_path / "p" / "smoke"
    p = _start_tune(run, [sys.executable, "-c", code, str(stages), "--out", str(tmp_path / "p"), "--workers", "2"],
                    start_new_session=True)
    everything = _descendants(p.pid)
    assert len(everything) >= 3, "pipeline -> tune -> two workers"
    os.killpg(p.pid, signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err[-2000:]
    assert err.strip().splitlines()[-1] == ("optimize.pipeline: interrupted in stage smoke; run the same command "
                                            "to continue")
    assert json.loads((run / "run.json").read_text())["status"] == "interrupted"  # the stage ended itself
    assert not _running(everything), f"still running after the pipeline ended: {_running(everything)}"


@pytest.mark.skipif(not Path("/proc/self/task").exists(), reason="needs Linux /proc")
def test_ctrl_c_on_the_process_group_prints_one_line_and_no_worker_traceback(tmp_path):
    """Ctrl-C in a terminal reaches the parent AND its pool workers (one process group). Only the parent may
    handle it: before, each worker printed a KeyboardInterrupt traceback from inside the pool's queue."""
    import os
    import signal

    run = tmp_path / "run"
    code = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler); "  # as a terminal does
            "from cpgwalk.cli import main; sys.exit(main(sys.argv[1:]))")
    p = _start_tune(run, [sys.executable, "-c", code, *_long_tune_args(run)],
                    start_new_session=True)
    assert _children(p.pid), "the run should have a worker pool"
    os.killpg(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "Traceback" not in err + out and "KeyboardInterrupt" not in err + out, err[-2000:]
    assert err.strip().splitlines() == [f"cpgwalk tune: interrupted; resume with cpgwalk tune --resume {run}"]


def test_walk_with_resets_on_is_the_reset_free_walk_until_the_switch():
    """``walk_with_resets_on``: bit for bit the reset-free walk (same K_phi) until the switch, no reset before
    it, resets after it; ``resets_on_s`` 0 is the plain rollout."""
    import numpy as np

    from cpgwalk import Simulator
    from cpgwalk.config import replace
    from cpgwalk.experiments.neutral import walk_with_resets_on

    # tuned_stiff: a gait that walks with resets at 0.5 ms (its studied fast step)
    cfg = load_config("tuned_stiff", overrides={"integrator.dt_s": 5e-4, "nervous.phase_reset.mode": "both"})
    late = walk_with_resets_on(cfg, 3.0, 1.5)
    free = Simulator(replace(cfg, **{"nervous.phase_reset.mode": "none", "nervous.K_phi": cfg.nervous.k_phi})
                     ).rollout(1.5)
    n = len(free.t)
    assert np.array_equal(late.t[:n], free.t) and np.array_equal(late.q[:n], free.q)
    assert np.array_equal(late.phi[:n], free.phi)
    times = np.concatenate([late.reset_phases(k, leg)[0] for k in ("off", "contact") for leg in (0, 1)])
    assert len(times) >= 2 and times.min() > 1.5
    pr = cfg.nervous.phase_reset
    assert late.end_time == pytest.approx(3.0)
    assert tuple(late.meta["reset_targets_rad"]) == (pr.phi_off_rad, pr.phi_contact_rad)
    plain = walk_with_resets_on(cfg, 1.0, 0.0)
    ref = Simulator(cfg).rollout(1.0)
    assert np.array_equal(plain.q, ref.q) and np.array_equal(plain.events, ref.events)


def test_resets_on_options_are_checked_and_passed_on(tmp_path):
    from cpgwalk.config import ConfigError
    from optimize.objective import check_objective
    from optimize.pipeline import stage_command
    from optimize.settings import load_settings

    with pytest.raises(ConfigError, match="objective.resets_on_s = 8.0: must be < objective.seconds = 8.0"):
        check_objective(load_settings(None, overrides={"objective.resets_on_s": 8.0}).objective)
    for args, msg in ((["--resets-on", "2"], "--resets-on needs --calibrate"),
                      (["--resets-on", "7", "--calibrate", "--seconds", "6"], "--resets-on 7: allowed range")):
        r = subprocess.run([sys.executable, "-m", "optimize.verify", str(tmp_path / "no_run"), *args],
                           capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 2 and msg in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    st = {"name": "v", "kind": "verify", "calibrate": True, "resets_on": 8.0}
    cmd, _ = stage_command(st, Path("out"), None, [Path("out/t")], None)
    assert cmd[cmd.index("--resets-on") + 1] == "8.0" and "--first" not in cmd
    cmd, _ = stage_command({**st, "first": True}, Path("out"), None, [Path("out/t")], None)
    assert "--first" in cmd


# --- stage kind 'pipeline': stage files chained into one command (configs/pipeline_paper.yaml) -------------

def _smoke_file(path: Path, name: str, base: str, out: str, seed: int) -> Path:
    path.write_text(yaml.safe_dump({"stages": [
        {"name": name, "kind": "tune", "base": base, "tune_config": str(ROOT / "configs" / "tune_smoke.yaml"),
         "generations": 1, "popsize": 2, "seed": seed, "set": {"nervous.phase_reset.mode": "none"}},
        {"name": "ship", "kind": "finalize", "out": out}]}))
    return path


def test_bad_nested_stage_files_are_refused_before_any_work(tmp_path):
    from cpgwalk.config import ConfigError

    paper = str(ROOT / "configs" / "paper.yaml")
    with pytest.raises(ConfigError, match=r"stages\[0\].stages = 'nope.yaml': expected the path of a stage file"):
        load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "base": paper, "stages": "nope.yaml"}]))
    with pytest.raises(ConfigError, match="first stage needs a config file"):
        load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "stages": paper}]))
    no_final = tmp_path / "no_final.yaml"
    no_final.write_text(yaml.safe_dump({"stages": [{"name": "t", "kind": "tune", "base": paper, "tune_config": "x"}]}))
    with pytest.raises(ConfigError, match="its last stage must be a finalize stage"):
        load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "base": paper, "stages": str(no_final)}]))
    verify_first = tmp_path / "verify_first.yaml"
    verify_first.write_text(yaml.safe_dump({"stages": [{"name": "v", "kind": "verify"},
                                                       {"name": "f", "kind": "finalize", "out": "x.yaml"}]}))
    with pytest.raises(ConfigError, match=r"verify_first.yaml: stages\[0\]: a verify stage needs a tune stage"):
        load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "base": paper, "stages": str(verify_first)}]))
    loop = tmp_path / "loop.yaml"
    loop.write_text(yaml.safe_dump({"stages": [{"name": "a", "kind": "pipeline", "base": paper, "stages": str(loop)},
                                               {"name": "f", "kind": "finalize", "out": "x.yaml"}]}))
    with pytest.raises(ConfigError, match="includes itself"):
        load_stages(loop)
    # a bad key deep in a nested file names that file and stage
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"stages": [{"name": "t", "kind": "tune", "base": paper, "tune_config": "x",
                                               "seeds": 3}, {"name": "f", "kind": "finalize", "out": "x"}]}))
    with pytest.raises(ConfigError, match=r"bad.yaml: stages\[0\]: unknown key\(s\) seeds"):
        load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "base": paper, "stages": str(bad)}]))


def test_stage_set_is_checked_against_the_linked_file(tmp_path):
    from cpgwalk.config import ConfigError

    paper = str(ROOT / "configs" / "paper.yaml")
    sub = str(ROOT / "configs" / "pipeline_heel.yaml")
    for items, msg in (({"verfy.speed": [1, 2]}, "no stage named 'verfy'"),
                       ({"verify_heel.sped": [1, 2]}, "'sped' is not a key of a verify stage"),
                       ({"heel.kind": "verify"}, "'kind' is not a key of a tune stage")):
        with pytest.raises(ConfigError, match=msg):
            load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "base": paper, "stages": sub,
                                           "stage_set": items}]))
    st = load_stages(_write(tmp_path, [{"name": "a", "kind": "pipeline", "base": paper, "stages": sub,
                                        "stage_set": {"verify_heel.speed": [1.1, 1.7]}}]))
    assert st[0]["_nested"][1]["speed"] == [1.1, 1.7]
    r = subprocess.run([sys.executable, "-m", "optimize.pipeline", sub, "--out", str(tmp_path / "p"), "--dry-run",
                        "--stage-set", "verify_heel.speed=[1.1, 1.7]", "--stage-set", "heel.seed=9"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "--speed 1.1 1.7" in r.stdout and "--seed 9" in r.stdout
    r = subprocess.run([sys.executable, "-m", "optimize.pipeline", sub, "--out", str(tmp_path / "p"), "--dry-run",
                        "--stage-set", "verify_heel.speed"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and "expected STAGE.KEY=JSON" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_chain_options_are_checked_in_one_line(tmp_path):
    sub = _smoke_file(tmp_path / "sub.yaml", "t", str(ROOT / "configs" / "paper.yaml"), str(tmp_path / "o.yaml"), 1)
    finalize_only = tmp_path / "f.yaml"
    finalize_only.write_text(yaml.safe_dump({"stages": [{"name": "f", "kind": "finalize", "out": "x.yaml"}]}))
    for args, msg in (([str(sub), "--base", str(tmp_path / "missing.yaml")], "--base " + str(tmp_path / "missing.yaml")
                       + ": no such file"),
                      ([str(finalize_only), "--base", str(sub)],
                       "a finalize stage needs a tune, cocontraction or fit stage before it")):
        r = subprocess.run([sys.executable, "-m", "optimize.pipeline", *args, "--out", str(tmp_path / "p")],
                           capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 2 and msg in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert not (tmp_path / "p").exists()


def test_a_fit_stage_runs_optimize_fit_and_counts_as_a_run(tmp_path):
    stages = _write(tmp_path, [
        {"name": "lm", "kind": "fit", "base": "configs/tuned.yaml", "iterations": 3, "joints": [1, 2, 2],
         "fractions": [1, 0.5], "resets_on": 8, "max_asymmetry": 0.02,
         "hip_reference": "symmetric_trunk"},
        {"name": "fin", "kind": "finalize", "out": str(tmp_path / "out.yaml")}])
    r = subprocess.run([sys.executable, "-m", "optimize.pipeline", str(stages), "--out", str(tmp_path / "p"),
                        "--dry-run", "--workers", "2"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    first, fin = r.stdout.splitlines()[:2]
    assert (f"-m optimize.fit configs/tuned.yaml --out {tmp_path / 'p' / 'lm'} --write {tmp_path / 'p' / 'lm.yaml'}"
            " --workers 2 --iterations 3 --resets-on 8 --joints 1 2 2 --fractions 1 0.5 --max-asymmetry 0.02"
            " --hip-reference symmetric_trunk"
            ) in first, first
    assert f"optimize.finalize {tmp_path / 'p' / 'lm'} --out" in fin and f"--config {tmp_path / 'p' / 'lm.yaml'}" in fin


def test_shipped_chain_from_paper_threads_every_link(tmp_path):
    """configs/pipeline_paper.yaml (dry run): each link starts from the config the link before hands on, each
    link's finalize writes into the chain's folder (not into configs/), and the last finalize lists the tune
    tune stages of all links, the cocontraction stages of the cocontraction and vmax links, the fit link's stages
    and the window link's."""
    out = tmp_path / "p"
    r = subprocess.run([sys.executable, "-m", "optimize.pipeline", str(ROOT / "configs" / "pipeline_paper.yaml"),
                        "--out", str(out), "--dry-run"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    lines = [ln for ln in r.stdout.splitlines() if not ln.startswith("pipeline finished")]
    links = ["nonneutral", "stiff", "knee", "ankle", "resets", "heel", "cocontraction", "vmax", "fit", "window"]
    heads = [ln for ln in lines if ln.split()[2] == "optimize.pipeline"]
    assert [h.split("--out ")[1].split()[0] for h in heads] == [str(out / k) for k in links]
    bases = [h.split("--base ")[1].split()[0] for h in heads]
    assert bases == ["configs/paper.yaml"] + [str(out / f"{k}.yaml") for k in links[:-1]]
    for k, base in zip(links, bases, strict=True):  # the link's first command starts from that base
        first = lines[lines.index(next(h for h in heads if f"--out {out / k} " in h)) + 1]
        tool = {"cocontraction": "optimize.cocontraction", "fit": "optimize.fit"}.get(k, "tune")
        assert f"{tool} {base} " in first, first
    finals = [ln for ln in lines if "optimize.finalize" in ln]
    assert len(finals) == 11
    written = [ln.split("optimize.finalize ")[1].split(" --out ")[1].split()[0] for ln in finals]
    assert written[:10] == [str(out / f"{k}.yaml") for k in links]  # --final: nothing is written to configs/
    assert written[10] == "runs/pipeline_paper/tuned.yaml"  # the chain's own finalize keeps its 'out'
    n_tune = sum(1 for ln in lines if "cpgwalk.cli tune " in ln)
    last = finals[-1].split("optimize.finalize ")[1].split(" --out")[0].split()
    assert len(last) == n_tune + 3 == 40 and last[0] == str(out / "nonneutral" / "walk")
    assert last[-14:] == [str(out / "cocontraction" / "lower")] + [
        str(out / "vmax" / s) for s in ("vmax12", "vmax14", "vmax16", "vmax18", "vmax20", "settle", "kinematics",
                                         "ankle", "lower")] + [str(out / "fit" / s) for s in ("fit1", "start1")] + [
        str(out / "window" / s) for s in ("win1", "win2")]
    assert f"--config {out / 'window.yaml'}" in finals[-1]
    # the chain's stage_set reaches the linked file: the stiff link's verify takes the chain's speed box
    stiff_verify = next(ln for ln in lines if "optimize.verify" in ln and f"{out / 'stiff' / 'neutral'}" in ln)
    assert "--speed 1.0 1.6" in stiff_verify, stiff_verify
    assert "--stage-set verify.speed=[1.0, 1.6]" in next(h for h in heads if f"--out {out / 'stiff'} " in h)
    assert not out.exists()


def test_two_link_chain_runs_hands_on_and_resumes(tmp_path):
    unused = tmp_path / "unused"
    a = _smoke_file(tmp_path / "a.yaml", "t1", str(ROOT / "configs" / "paper.yaml"), str(unused / "a.yaml"), 3)
    b = _smoke_file(tmp_path / "b.yaml", "t2", str(unused / "b_base.yaml"), str(unused / "b.yaml"), 4)
    chain = _write(tmp_path, [
        {"name": "a", "kind": "pipeline", "base": str(ROOT / "configs" / "paper.yaml"), "stages": str(a)},
        {"name": "b", "kind": "pipeline", "stages": str(b)},
        {"name": "ship", "kind": "finalize", "out": str(tmp_path / "final.yaml")}])
    out = tmp_path / "p"
    cmd = [sys.executable, "-m", "optimize.pipeline", str(chain), "--out", str(out), "--workers", "1"]
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    assert not unused.exists()  # each link's own 'out' is replaced by the chain's, its own base by --base
    run_b = json.loads((out / "b" / "t2" / "run.json").read_text())
    assert Path(run_b["config_path"]) == (out / "a.yaml").resolve()  # link b starts from link a's output
    head = (tmp_path / "final.yaml").read_text()
    assert "from " + str(ROOT / "configs" / "paper.yaml") in head or "from configs/paper.yaml" in head
    for line in ("pipeline stage a/t1 (tune):", "pipeline stage b/t2 (tune):", "pipeline stage b/ship (finalize):",
                 f"{out / 'a' / 't1'}:", f"{out / 'b' / 't2'}:"):
        assert line in head, line
    assert load_config(tmp_path / "final.yaml").nervous.weights == load_config(
        out / "b" / "t2" / "best.yaml").nervous.weights
    r2 = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert r2.returncode == 0 and r2.stdout.count("done earlier") == 3, r2.stdout
    # a link interrupted after its inner stages: the link resumes inside (nothing recomputed) and the shipped
    # header keeps the inner stages' wall times of the first session
    first = json.loads((out / "b.done.json").read_text())
    (out / "b.done.json").unlink()
    (out / "ship.done.json").unlink()
    r3 = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert r3.returncode == 0 and r3.stdout.count("done earlier") == 1 + 2, r3.stdout  # a; b's t2 and ship
    again = json.loads((out / "b.done.json").read_text())
    assert [x["wall_s"] for x in again["stages"]] == [x["wall_s"] for x in first["stages"]]
    assert again["wall_s"] >= sum(x["wall_s"] for x in first["stages"]) - 1e-9
    head = (tmp_path / "final.yaml").read_text()
    assert f"pipeline stage b/t2 (tune): {first['stages'][0]['wall_s']:.0f} s wall" in head
