"""Issue 10: every input path refuses bad input with one clear line, before any work, and leaves nothing partial.

Each row of the issue's table is a case of :data:`ROWS`: the command exits 2 with at most 3 lines on stderr (one
in practice), no traceback, a message naming the file or option, and none of the listed outputs on disk. The
rows run in-process (fast); ``test_rows_from_a_shell`` runs them as ``python -m cpgwalk.cli`` (a few by default,
all with ``-m slow``). The behaviours that are not refusals (resume target, Ctrl-C, API and env checks) follow.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from cpgwalk.cli import main
from cpgwalk.config import ConfigError, load_config

ROOT = Path(__file__).resolve().parents[1]
TINY_TUNE = {"space": {"include": ["K_phi", "weights12"]}, "objective": {"seconds": 0.2, "transient_s": 0.05},
             "run": {"generations": 2, "popsize": 3, "seed": 7, "dt_s": 5e-4, "plot_every": 0}}
SIM = ["--seconds", "0.05", "--quiet", "--no-plots"]


# ============================================================================================ assets
@pytest.fixture(scope="module")
def assets(tmp_path_factory) -> Path:
    """Bad (and good) input files, shared by the rows; ``{A}`` in a row's arguments is this folder."""
    from cpgwalk import Simulator
    from cpgwalk.cli import main as cli_main

    a = tmp_path_factory.mktemp("assets")
    sim = Simulator.from_config("tuned")
    sim.get_state().save(a / "good.npz")
    z = dict(np.load(a / "good.npz"))

    def state(name: str, **fields) -> None:
        np.savez(a / name, **{**z, **fields})

    state("x5.npz", x=z["x"][:5])
    pb = z["pos_buf"].copy()
    pb[3, 2] = np.inf
    state("posinf.npz", pos_buf=pb)
    x = z["x"].copy()
    x[7] = np.nan
    state("xnan.npz", x=x)
    state("xtext.npz", x=np.array(["a"] * len(z["x"])))
    state("oldformat.npz", version=np.array(1))
    good = (a / "good.npz").read_bytes()
    (a / "truncated.npz").write_bytes(good[: len(good) // 2])
    (a / "empty.npz").write_bytes(b"")
    np.save(a / "single.npy", np.zeros(3))
    (a / "afile").write_text("a file, not a folder\n")
    (a / "configs_dir").mkdir()
    (a / "binary.yaml").write_bytes(bytes(range(128, 256)) * 3)
    (a / "tune_tiny.yaml").write_text(yaml.safe_dump(TINY_TUNE))
    # a finished tiny tuning run (2 generations of 3) to resume from
    with contextlib.redirect_stderr(io.StringIO()):
        assert cli_main(["tune", "paper", "--tune-config", str(a / "tune_tiny.yaml"), "--out", str(a / "run"),
                         "--workers", "1", "--quiet"]) == 0
    # a folder that simulate wrote, for `cpgwalk view`
    assert cli_main(["simulate", "tuned", *SIM, "--out", str(a / "simrun")]) == 0
    return a


def _prepare_run(assets: Path, cwd: Path, damage: str) -> None:
    """Copy the tiny run to ``cwd/run`` and damage it."""
    run = cwd / "run"
    shutil.copytree(assets / "run", run)
    if damage == "no-checkpoint":
        (run / "checkpoint.pkl").unlink()
    elif damage == "empty-checkpoint":
        (run / "checkpoint.pkl").write_bytes(b"")
    elif damage == "truncated-checkpoint":
        data = (assets / "run" / "checkpoint.pkl").read_bytes()
        (run / "checkpoint.pkl").write_bytes(data[: len(data) // 3])
    elif damage == "garbage-checkpoint":
        (run / "checkpoint.pkl").write_bytes(b"not a pickle at all\n")
    elif damage == "bad-run-json":
        (run / "run.json").write_text("{not json")


# (id, arguments, text the message must hold, paths that must not exist afterwards, run-folder damage)
ROWS = [
    # ---- saved states (scenario.initial_state)
    ("state-x-has-5-values", ["simulate", "tuned", "--set", "scenario.initial_state={A}/x5.npz", *SIM, "--out", "o"],
     "x5.npz: x has shape (5,)", ["o"], None),
    ("state-pos_buf-holds-inf", ["simulate", "tuned", "--set", "scenario.initial_state={A}/posinf.npz", *SIM,
                                 "--out", "o"], "posinf.npz: pos_buf holds 1 non-finite", ["o"], None),
    ("state-x-holds-nan", ["simulate", "tuned", "--set", "scenario.initial_state={A}/xnan.npz", *SIM, "--out", "o"],
     "xnan.npz: x holds 1 non-finite value(s), e.g. x[7] = nan", ["o"], None),
    ("state-x-is-text", ["simulate", "tuned", "--set", "scenario.initial_state={A}/xtext.npz", *SIM, "--out", "o"],
     "xtext.npz: x must be a float array", ["o"], None),
    ("state-old-format", ["simulate", "tuned", "--set", "scenario.initial_state={A}/oldformat.npz", *SIM,
                          "--out", "o"], "oldformat.npz: saved with state format 1", ["o"], None),
    ("state-truncated", ["simulate", "tuned", "--set", "scenario.initial_state={A}/truncated.npz", *SIM,
                         "--out", "o"], "truncated.npz: not a readable saved state", ["o"], None),
    ("state-empty", ["simulate", "tuned", "--set", "scenario.initial_state={A}/empty.npz", *SIM, "--out", "o"],
     "empty.npz: empty file", ["o"], None),
    ("state-single-array", ["simulate", "tuned", "--set", "scenario.initial_state={A}/single.npy", *SIM,
                            "--out", "o"], "single.npy: a single array", ["o"], None),
    ("state-is-a-folder", ["simulate", "tuned", "--set", "scenario.initial_state={A}", *SIM, "--out", "o"],
     "is a folder, not a saved state", ["o"], None),
    ("state-missing", ["simulate", "tuned", "--set", "scenario.initial_state=nothere.npz", *SIM, "--out", "o"],
     "saved state not found: nothere.npz", ["o"], None),
    ("state-other-dt", ["simulate", "tuned", "--set", "scenario.initial_state={A}/good.npz", "--set",
                        "integrator.dt_s=5e-4", *SIM, "--out", "o"], "good.npz: saved with dt=0.0001", ["o"], None),
    # ---- config files
    ("config-is-a-folder", ["simulate", "{A}/configs_dir", *SIM, "--out", "o"], "configs_dir: is a folder, not a "
     "config file", ["o"], None),
    ("config-is-binary", ["simulate", "{A}/binary.yaml", *SIM, "--out", "o"], "binary.yaml: not a text (UTF-8) file",
     ["o"], None),
    ("config-missing", ["simulate", "nothere.yaml", *SIM, "--out", "o"], "not found: nothere.yaml", ["o"], None),
    ("body-preset-missing", ["simulate", "tuned", "--set", "body=missing.yaml", *SIM, "--out", "o"],
     "body preset not found: missing.yaml", ["o"], None),
    ("tiny-dt-delay-line", ["simulate", "tuned", "--set", "integrator.dt_s=1e-12", "--set",
                            "integrator.record_dt_s=1e-3", *SIM, "--out", "o"], "would hold 8e+10 steps", ["o"], None),
    # ---- output paths of simulate (checked before the rollout)
    ("out-is-a-file", ["simulate", "tuned", *SIM, "--out", "{A}/afile"], "--out {A}/afile: is a file", [], None),
    ("out-parent-is-a-file", ["simulate", "tuned", *SIM, "--out", "{A}/afile/sub"], "afile is a file, not a folder",
     [], None),
    ("save-state-parent-is-a-file", ["simulate", "tuned", *SIM, "--out", "o", "--save-state", "{A}/afile/s.npz"],
     "--save-state {A}/afile/s.npz", ["o"], None),
    ("save-state-is-a-folder", ["simulate", "tuned", *SIM, "--out", "o", "--save-state", "{A}"],
     "is a folder; give the path of the file", ["o"], None),
    # ---- sizes and durations
    ("seconds-1e9", ["simulate", "tuned", "--seconds", "1e9", "--quiet", "--out", "o"],
     "the trajectory would need 866 TiB", ["o"], None),
    ("seconds-1e5", ["simulate", "tuned", "--seconds", "1e5", "--quiet", "--out", "o"],
     "the trajectory would need 88.7 GiB", ["o"], None),
    ("seconds-less-than-a-step", ["simulate", "tuned", "--seconds", "1e-6", "--quiet", "--out", "o"],
     "less than one integration step", ["o"], None),
    ("seconds-nan", ["simulate", "tuned", "--seconds", "nan", "--quiet", "--out", "o"], "--seconds = nan", ["o"], None),
    ("seconds-negative", ["simulate", "tuned", "--seconds", "-1", "--quiet", "--out", "o"], "--seconds = -1", ["o"],
     None),
    # ---- tune
    ("tune-unreachable-scheduler", ["tune", "paper", "--tune-config", "{A}/tune_tiny.yaml", "--out", "t",
                                    "--scheduler", "tcp://127.0.0.1:1", "--quiet"], "cannot connect", ["t"], None),
    ("tune-out-is-a-file", ["tune", "paper", "--tune-config", "{A}/tune_tiny.yaml", "--out", "{A}/afile", "--quiet"],
     "is a file", [], None),
    ("tune-out-parent-is-a-file", ["tune", "paper", "--tune-config", "{A}/tune_tiny.yaml", "--out", "{A}/afile/t",
                                   "--quiet"], "is a file, not a folder", [], None),
    ("tune-dt-0", ["tune", "paper", "--tune-config", "{A}/tune_tiny.yaml", "--out", "t", "--dt", "0", "--quiet"],
     "--dt = 0.0: must be > 0", ["t"], None),
    ("tune-resume-checkpoint-missing", ["tune", "--resume", "run", "--workers", "1", "--quiet"],
     "checkpoint.pkl missing", [], "no-checkpoint"),
    ("tune-resume-checkpoint-empty", ["tune", "--resume", "run", "--workers", "1", "--quiet"],
     "checkpoint.pkl: empty file", [], "empty-checkpoint"),
    ("tune-resume-checkpoint-truncated", ["tune", "--resume", "run", "--workers", "1", "--quiet"],
     "checkpoint.pkl: not a readable checkpoint", [], "truncated-checkpoint"),
    ("tune-resume-checkpoint-garbage", ["tune", "--resume", "run", "--workers", "1", "--quiet"],
     "checkpoint.pkl: not a readable checkpoint", [], "garbage-checkpoint"),
    ("tune-resume-run-json-broken", ["tune", "--resume", "run", "--workers", "1", "--quiet"],
     "run.json: not readable as JSON", [], "bad-run-json"),
    ("tune-resume-no-folder", ["tune", "--resume", "nothere", "--quiet"], "--resume nothere: no such folder",
     ["nothere"], None),
    # ---- calibrate-reset
    ("calibrate-seconds-negative", ["calibrate-reset", "tuned", "--out", "c.yaml", "--seconds", "-1"],
     "--seconds = -1.0: must be > 0", ["c.yaml"], None),
    ("calibrate-seconds-nan", ["calibrate-reset", "tuned", "--out", "c.yaml", "--seconds", "nan"],
     "--seconds = nan: must be a finite number", ["c.yaml"], None),
    ("calibrate-dt-0", ["calibrate-reset", "tuned", "--out", "c.yaml", "--dt", "0"], "--dt = 0.0: must be > 0",
     ["c.yaml"], None),
    ("calibrate-seconds-less-than-a-step", ["calibrate-reset", "tuned", "--out", "c.yaml", "--seconds", "1e-6"],
     "less than one integration step", ["c.yaml"], None),
    ("calibrate-out-is-a-folder", ["calibrate-reset", "tuned", "--out", "{A}"], "is a folder", [], None),
    ("calibrate-out-parent-is-a-file", ["calibrate-reset", "tuned", "--out", "{A}/afile/c.yaml"],
     "afile is a file, not a folder", [], None),
    ("calibrate-report-parent-is-a-file", ["calibrate-reset", "tuned", "--out", "c.yaml", "--report",
                                           "{A}/afile/r.json"], "--report {A}/afile/r.json", ["c.yaml"], None),
    # ---- robustness
    ("robustness-out-is-a-file", ["robustness", "tuned", "--experiment", "posture", "--out", "{A}/afile"],
     "--out {A}/afile: is a file", [], None),
    ("robustness-out-parent-is-a-file", ["robustness", "tuned", "--experiment", "posture", "--out", "{A}/afile/r"],
     "afile is a file, not a folder", [], None),
    ("robustness-seconds-nan", ["robustness", "tuned", "--experiment", "posture", "--out", "r", "--seconds", "nan"],
     "--seconds = nan", ["r"], None),
    ("robustness-unreachable-scheduler", ["robustness", "tuned", "--experiment", "posture", "--out", "r",
                                          "--scheduler", "tcp://127.0.0.1:1"], "cannot connect", ["r"], None),
    # ---- view
    ("view-out-parent-is-a-file", ["view", "{A}/simrun", "--out", "{A}/afile/v.html"], "afile is a file", [], None),
    ("view-run-folder-missing", ["view", "nothere", "--out", "v.html"], "run folder not found: nothere", ["v.html"],
     None),
]
ROW_IDS = [r[0] for r in ROWS]
SHELL_DEFAULT = ("state-x-has-5-values", "out-parent-is-a-file", "tune-resume-checkpoint-missing")


def _fill(items: list[str], a: Path) -> list[str]:
    return [s.replace("{A}", str(a)) for s in items]


def _snapshot(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def _check(row, assets: Path, cwd: Path, rc: int, err: str, before: dict[str, bytes] | None) -> None:
    rid, _, expect, absent, damage = row
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2, (rid, rc, err)
    assert 1 <= len(lines) <= 3, (rid, err)
    assert "Traceback" not in err, (rid, err)
    assert expect.replace("{A}", str(assets)) in err, (rid, err)
    for p in absent:
        assert not (cwd / p).exists(), (rid, p, sorted(os.listdir(cwd)))
    assert not list(cwd.glob("**/summary.json")), rid
    if damage is not None:  # the refused run folder is left exactly as it was
        assert _snapshot(cwd / "run") == before, rid
    assert not list(assets.glob("**/.partial-*")), rid


@pytest.mark.parametrize("row", ROWS, ids=ROW_IDS)
def test_row_in_process(row, assets, tmp_path, monkeypatch):
    rid, args, _, _, damage = row
    monkeypatch.chdir(tmp_path)
    if damage is not None:
        _prepare_run(assets, tmp_path, damage)
    before = _snapshot(tmp_path / "run") if damage is not None else None
    assets_before = _snapshot(assets)
    err, out = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        rc = main(_fill(args, assets))
    _check(row, assets, tmp_path, rc, err.getvalue(), before)
    assert _snapshot(assets) == assets_before, rid  # nothing written beside or into the bad inputs
    assert time.perf_counter() - t0 < 15, rid  # refused before any work (the unreachable scheduler included)


def _shell(args: list[str], cwd: Path, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "cpgwalk.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, "MPLBACKEND": "Agg"})


@pytest.mark.parametrize("row", [pytest.param(r, id=r[0], marks=() if r[0] in SHELL_DEFAULT else pytest.mark.slow)
                                 for r in ROWS])
def test_rows_from_a_shell(row, assets, tmp_path):
    """As a user types it: ``python -m cpgwalk.cli ...`` (three rows by default, every row with -m slow)."""
    rid, args, _, _, damage = row
    if damage is not None:
        _prepare_run(assets, tmp_path, damage)
    before = _snapshot(tmp_path / "run") if damage is not None else None
    p = _shell(_fill(args, assets), tmp_path)
    _check(row, assets, tmp_path, p.returncode, p.stderr, before)


@pytest.mark.parametrize("argv", [["simulate", "tuned", *SIM, "--out", "ro/o"],
                                  ["simulate", "tuned", *SIM, "--out", "o", "--save-state", "ro/s.npz"],
                                  ["calibrate-reset", "tuned", "--out", "ro/c.yaml"],
                                  ["robustness", "tuned", "--experiment", "posture", "--out", "ro/r"],
                                  ["tune", "paper", "--out", "ro/t", "--quiet"]])
def test_read_only_output_folder_is_refused_before_work(argv, tmp_path, monkeypatch, capsys):
    """A read-only folder (chmod 555; as root, who may write anyway, the permission check is simulated)."""
    import cpgwalk.validate as V

    monkeypatch.chdir(tmp_path)
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        real = os.access
        monkeypatch.setattr(V.os, "access", lambda p, mode: real(p, mode) and Path(p).absolute() != ro)
    try:
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert "not writable" in err and len(err.strip().splitlines()) == 1, err
        assert not (tmp_path / "o").exists() and not list(ro.iterdir())
    finally:
        ro.chmod(0o755)


def test_output_checks_unit(tmp_path):
    from cpgwalk.validate import InputError, check_out_dir, check_out_file

    (tmp_path / "f").write_text("x")
    assert check_out_dir(tmp_path / "new" / "deeper") == tmp_path / "new" / "deeper"
    assert not (tmp_path / "new").exists()  # nothing created
    with pytest.raises(InputError, match="is a file, not a folder"):
        check_out_dir(tmp_path / "f")
    with pytest.raises(InputError, match="is a file, not a folder"):
        check_out_dir(tmp_path / "f" / "a" / "b")
    with pytest.raises(InputError, match="is a folder"):
        check_out_file(tmp_path, "--out")
    with pytest.raises(InputError, match="is a file, not a folder"):
        check_out_file(tmp_path / "f" / "x.npz", "--save-state")
    assert check_out_file(tmp_path / "x" / "y.npz", "--save-state") == tmp_path / "x" / "y.npz"


# ============================================================================== tune: resume semantics
def test_resume_keeps_the_runs_own_target(assets, tmp_path, capsys):
    """A run of 2 generations stopped after 1 resumes to its own 2, not to the tuning config's default."""
    tune_cfg = dict(TINY_TUNE, run={**TINY_TUNE["run"], "generations": 5})  # the config's own default: 5
    (tmp_path / "t.yaml").write_text(yaml.safe_dump(tune_cfg))
    run = tmp_path / "run"
    assert main(["tune", "paper", "--tune-config", str(tmp_path / "t.yaml"), "--out", str(run), "--generations",
                 "2", "--stop-after", "1", "--workers", "1", "--quiet"]) == 0
    assert len((run / "log.csv").read_text().splitlines()) == 2  # header + generation 1
    assert main(["tune", "--resume", str(run), "--workers", "1", "--quiet"]) == 0
    log = (run / "log.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in log[1:]] == ["1", "2"]
    meta = json.loads((run / "run.json").read_text())
    assert [s["generations_target"] for s in meta["sessions"]] == [2, 2] and meta["status"] == "finished"
    evals = (run / "evals.csv").read_text().splitlines()
    assert len(evals) == 1 + 2 * 3  # no duplicate rows
    # told otherwise, it extends
    assert main(["tune", "--resume", str(run), "--generations", "3", "--workers", "1", "--quiet"]) == 0
    assert len((run / "log.csv").read_text().splitlines()) == 4
    capsys.readouterr()


def test_failed_start_leaves_no_run_folder(assets, tmp_path, monkeypatch, capsys):
    """A pool that cannot start (simulated: dask timing out) removes the new run's files; an existing folder that
    the run was to use is kept, without them."""
    import optimize.executors as ex

    def broken(*_a, **_k):
        raise OSError("Timed out trying to connect to tcp://10.0.0.1:8786 after 3 s")

    monkeypatch.setattr(ex, "open_pool", broken)
    (tmp_path / "existing").mkdir()
    for out, kept in ((tmp_path / "fresh" / "run", False), (tmp_path / "existing", True)):
        assert main(["tune", "paper", "--tune-config", str(assets / "tune_tiny.yaml"), "--out", str(out),
                     "--quiet"]) == 2
        err = capsys.readouterr().err
        assert "cannot start" in err and len(err.strip().splitlines()) == 1
        assert out.exists() == kept and (not kept or not list(out.iterdir()))
    assert not (tmp_path / "fresh").exists()


# ================================================================================================ Ctrl-C
def _interrupt(args: list[str], cwd: Path, ready, timeout: float = 90) -> subprocess.CompletedProcess:
    # SIGINT back to its default in the child: a suite started as a background job of a non-interactive shell
    # (``cmd &``) inherits SIGINT ignored, and Python then keeps ignoring it (no KeyboardInterrupt at all)
    p = subprocess.Popen([sys.executable, "-m", "cpgwalk.cli", *args], cwd=cwd, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True, env={**os.environ, "MPLBACKEND": "Agg"},
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    t_end = time.time() + timeout
    try:
        while time.time() < t_end and p.poll() is None and not ready():
            time.sleep(0.05)
        assert p.poll() is None, p.stderr.read()
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    return subprocess.CompletedProcess(p.args, p.returncode, "", err)


def _started(t0: float, seconds: float):
    return lambda: time.time() - t0 > seconds


def test_ctrl_c_in_simulate_exits_130_and_writes_nothing(tmp_path):
    p = _interrupt(["simulate", "tuned", "--seconds", "120", "--quiet", "--out", "o", "--save-state", "s.npz"],
                   tmp_path, _started(time.time(), 4.0))
    assert p.returncode == 130, p.stderr
    assert p.stderr.strip() == "cpgwalk simulate: interrupted; nothing partial was written"
    assert not (tmp_path / "o").exists() and not (tmp_path / "s.npz").exists()


def test_ctrl_c_in_tune_says_how_to_resume(assets, tmp_path):
    run = tmp_path / "run"
    p = _interrupt(["tune", "paper", "--tune-config", str(assets / "tune_tiny.yaml"), "--out", "run", "--workers", "1",
                    "--generations", "100000", "--quiet"], tmp_path,
                   lambda: (run / "log.csv").exists() and len((run / "log.csv").read_text().splitlines()) >= 2)
    assert p.returncode == 130, p.stderr
    assert p.stderr.strip() == "cpgwalk tune: interrupted; resume with cpgwalk tune --resume run"
    meta = json.loads((run / "run.json").read_text())
    assert meta["status"] == "interrupted"
    from optimize.records import RunFolder

    assert RunFolder(run).load_checkpoint()["generation"] >= 1  # consistent, resumable


def test_ctrl_c_in_calibrate_reset(tmp_path):
    p = _interrupt(["calibrate-reset", "tuned", "--seconds", "120", "--out", "c.yaml"], tmp_path,
                   _started(time.time(), 4.0))
    assert p.returncode == 130 and len(p.stderr.strip().splitlines()) == 1 and "interrupted" in p.stderr
    assert not (tmp_path / "c.yaml").exists()


def test_staging_leaves_nothing_when_writing_fails(tmp_path):
    from cpgwalk.cli import _Staging

    out = tmp_path / "a" / "b"
    with pytest.raises(KeyboardInterrupt):
        with _Staging(out) as st:
            (st.path / "trajectory.npz").write_bytes(b"x")
            raise KeyboardInterrupt
    assert not (tmp_path / "a").exists()
    # an existing folder keeps its files; a complete commit puts summary.json last
    out.mkdir(parents=True)
    (out / "keep.txt").write_text("k")
    with _Staging(out) as st:
        (st.path / "trajectory.npz").write_bytes(b"x")
        (st.path / "summary.json").write_text("{}")
        st.commit()
    assert sorted(os.listdir(out)) == ["keep.txt", "summary.json", "trajectory.npz"]


# ============================================================================================== API
@pytest.fixture(scope="module")
def sim():
    from cpgwalk import Simulator

    return Simulator.from_config("tuned")


@pytest.mark.parametrize("n", [-5, 2.5, float("nan"), float("inf"), "10", True, None])
def test_step_refuses_bad_n_steps(sim, n):
    sim.reset()
    with pytest.raises(ValueError, match="n_steps"):
        sim.step(n)
    assert sim.time == 0.0


def test_step_accepts_whole_numbers(sim):
    sim.reset()
    sim.step(np.int64(3))
    sim.step(2.0)
    assert sim.time == pytest.approx(5 * sim.dt)


def test_rollout_refuses_what_the_recorder_cannot_hold(sim):
    sim.reset()
    with pytest.raises(ValueError, match="would need"):
        sim.rollout(1e9)
    with pytest.raises(ValueError, match="finite"):
        sim.rollout(float("nan"))
    with pytest.raises(ValueError, match="chunk_s"):
        sim.rollout(0.01, chunk_s=0)


def test_state_checks_on_reset_load_and_save(sim, tmp_path, assets):
    from cpgwalk.sim.state import SimState, StateError

    good = SimState.load(assets / "good.npz")
    sim.reset(good)
    st = good.copy()
    st.tac_buf[0, 0] = np.inf
    with pytest.raises(StateError, match=r"tac_buf holds 1 non-finite value\(s\), e.g. tac_buf\[0, 0\] = inf"):
        sim.reset(st)
    with pytest.raises(StateError, match="not written"):
        st.save(tmp_path / "bad.npz")
    assert not list(tmp_path.iterdir())
    st = good.copy()
    st.x = st.x[:5]
    with pytest.raises(StateError, match=r"x has shape \(5,\)"):
        sim.reset(st)


def test_env_refuses_zero_size_and_nonfinite_actions():
    from cpgwalk.envs.walk import CPGWalkEnv

    for kw in ({"width": 0}, {"height": 0}, {"width": -3}, {"height": 2.5}):
        with pytest.raises(ValueError, match="width|height"):
            CPGWalkEnv(render_mode="rgb_array", **kw)
    env = CPGWalkEnv(action_mode="residual")
    env.reset(seed=0)
    t0 = env.unwrapped.sim.time
    for v in (np.inf, -np.inf, np.nan):
        a = np.zeros(env.action_space.shape, np.float32)
        a[2] = v
        with pytest.raises(ValueError, match="non-finite"):
            env.step(a)
    assert env.unwrapped.sim.time == t0  # refused before anything changed
    assert "+inf" in CPGWalkEnv.__doc__


@pytest.mark.parametrize("name,content,expect", [
    ("bin.yaml", bytes(range(128, 256)), "not a text (UTF-8) file"),
    ("nul.yaml", b"\x00\x01name: x", "not valid YAML"),
    ("empty.yaml", b"", "top level must be a mapping (the file is empty)"),
    ("list.yaml", b"- 1\n- 2\n", "top level must be a mapping"),
])
def test_config_files_refused_in_one_line(tmp_path, name, content, expect):
    (tmp_path / name).write_bytes(content)
    with pytest.raises(ConfigError) as info:
        load_config(tmp_path / name)
    msg = str(info.value)
    assert expect in msg and name in msg and "\n" not in msg
    with pytest.raises(ConfigError, match="is a folder"):
        load_config(tmp_path)


def test_body_override_names_the_file_and_still_works(tmp_path, monkeypatch):
    with pytest.raises(ConfigError, match="body preset not found: missing.yaml"):
        load_config("tuned", {"body": "missing.yaml"})
    assert load_config("tuned", {"body": "body/gait2d"}).body.preset == "gait2d"  # a shipped preset by name
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.yaml").write_text((ROOT / "configs" / "body" / "gait2d.yaml").read_text())
    assert load_config("tuned", {"body": "mine.yaml"}).body.preset == "gait2d"  # relative to the working folder
