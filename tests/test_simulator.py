"""Simulator API: determinism, bit-exact save/restore, divergence and fall handling, batch == serial."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import SimState, Simulator, load_config
from cpgwalk.core import layout as L
from cpgwalk.measures import summarize
from cpgwalk.sim.batch import RolloutJob, rollout_batch

PAPER = Path(__file__).resolve().parents[1] / "configs" / "paper.yaml"
ARRAYS = ("t", "q", "qd", "phi", "act", "force", "mov", "pos", "grf", "com", "events")


def _no_fall(sim: Simulator) -> Simulator:
    """Keep the run going whatever the gait does (these tests are about the API, not about walking)."""
    sim.set_fall_check(False)
    return sim


def assert_bit_identical(a, b, rows_a=slice(None), rows_b=slice(None)):
    for k in ARRAYS:
        x = getattr(a, k)
        y = getattr(b, k)
        if k != "events":
            x, y = x[rows_a], y[rows_b]
        assert x.shape == y.shape, k
        assert x.dtype == y.dtype, k
        assert x.tobytes() == y.tobytes(), f"{k} differs (max abs diff {np.nanmax(np.abs(x - y)) if x.size else 0})"


def _all_finite(traj) -> dict:
    return {k: bool(np.all(np.isfinite(getattr(traj, k)))) for k in ARRAYS}


# ------------------------------------------------------------------------------------------ determinism
def test_same_config_gives_bit_identical_rollouts():
    a = _no_fall(Simulator.from_config(PAPER)).rollout(1.5)  # the fallen model still kicks after 1 s
    b = _no_fall(Simulator.from_config(PAPER)).rollout(1.5)
    assert len(a.t) == 1501
    assert len(a.events) > 0  # contacts happened: the run is not trivial
    assert_bit_identical(a, b)
    assert (a.status, a.end_time) == (b.status, b.end_time)
    # the same simulator reset to its initial state reproduces itself too
    sim = _no_fall(Simulator.from_config(PAPER))
    c = sim.rollout(1.5)
    sim.reset()
    d = sim.rollout(1.5)
    assert_bit_identical(a, c)
    assert_bit_identical(c, d)


def test_chunked_stepping_equals_one_call():
    """rollout in 0.1 s chunks (progress mode) and step() in odd-sized pieces give the same result."""
    ref_sim = _no_fall(Simulator.from_config(PAPER))
    ref = ref_sim.rollout(0.5)
    chunked = _no_fall(Simulator.from_config(PAPER)).rollout(0.5, progress=True, chunk_s=0.1)
    assert_bit_identical(ref, chunked)
    sim = _no_fall(Simulator.from_config(PAPER))
    for n in (1, 7, 333, 1000, 3659):
        sim.step(n)
    assert sim.time == pytest.approx(0.5)
    assert sim.state.x.tobytes() == ref_sim.state.x.tobytes()
    assert sim.state.D.tobytes() == ref_sim.state.D.tobytes()
    np.testing.assert_array_equal(sim.events(), ref.events)


def test_save_midrun_reload_continue_is_bit_identical(tmp_path):
    full = _no_fall(Simulator.from_config(PAPER)).rollout(0.6)

    sim = _no_fall(Simulator.from_config(PAPER))
    first = sim.rollout(0.3)
    # mid-run: the tactile and posture delay lines hold pending, non-constant history
    st = sim.get_state()
    assert np.ptp(st.pos_buf, axis=0).max() > 0.0
    path = tmp_path / "mid.npz"
    st.save(path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mid.npz"]  # atomic write leaves no temp file

    loaded = SimState.load(path)
    for k in ("x", "D", "pos_buf", "tac_buf"):
        assert getattr(loaded, k).tobytes() == getattr(st, k).tobytes(), k
    fresh = _no_fall(Simulator.from_config(PAPER))
    fresh.reset(loaded)
    second = fresh.rollout(0.3)

    n1 = len(first.t)
    assert first.t[-1] == pytest.approx(0.3) and second.t[0] == first.t[-1]
    # the continued run is the second half of the uninterrupted one, bit for bit
    for k in ARRAYS[:-1]:
        assert getattr(second, k).tobytes() == getattr(full, k)[n1 - 1:].tobytes(), k
        assert getattr(first, k).tobytes() == getattr(full, k)[:n1].tobytes(), k
    np.testing.assert_array_equal(np.concatenate([first.events, second.events]), full.events)
    assert second.end_time == full.end_time

    # the saved state can also be the configured initial state of a new run
    via_cfg = _no_fall(Simulator.from_config(PAPER, overrides={"scenario.initial_state": str(path)}))
    assert via_cfg.time == pytest.approx(0.3)
    assert_bit_identical(via_cfg.rollout(0.3), second)


def test_a_config_finds_its_saved_start_state_beside_it(tmp_path, monkeypatch):
    """``scenario.initial_state: start.npz`` in a config file names the file beside the config, from any working
    directory; a relative path that is not beside it stays relative to the working directory (as before)."""
    import yaml

    from cpgwalk.config import read_yaml

    sim = Simulator.from_config(PAPER)
    sim.step(2000)
    folder = tmp_path / "gait"
    folder.mkdir()
    sim.get_state().save(folder / "start.npz")
    data = read_yaml(PAPER)
    data["scenario"]["initial_state"] = "start.npz"
    data["body"] = str(PAPER.parent / data["body"])
    (folder / "cfg.yaml").write_text(yaml.safe_dump(data))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    cfg = load_config(folder / "cfg.yaml")
    assert cfg.scenario.initial_state == str((folder / "start.npz").resolve())
    assert Simulator(cfg).time == pytest.approx(0.2)  # the saved state's clock: 2000 steps of 0.1 ms
    (elsewhere / "here.npz").write_bytes((folder / "start.npz").read_bytes())
    data["scenario"]["initial_state"] = "here.npz"  # not beside the config: the working directory's
    (folder / "cfg2.yaml").write_text(yaml.safe_dump(data))
    assert load_config(folder / "cfg2.yaml").scenario.initial_state == "here.npz"
    assert Simulator(load_config(folder / "cfg2.yaml")).time == pytest.approx(0.2)


def test_saved_state_rejected_by_incompatible_config(tmp_path):
    sim = Simulator.from_config(PAPER)
    sim.step(10)
    path = tmp_path / "s.npz"
    sim.get_state().save(path)
    other = Simulator.from_config(PAPER, overrides={"integrator.dt_s": 2e-4})
    from cpgwalk import ConfigError

    with pytest.raises(ConfigError):
        other.reset(SimState.load(path))
    # a state file of an older layout names both formats
    z = dict(np.load(path))
    z["version"] = np.array(int(z["version"]) - 1)
    np.savez(tmp_path / "old.npz", **z)
    with pytest.raises(ValueError, match=r"saved with state format \d+ .*this cpgwalk reads format"):
        SimState.load(tmp_path / "old.npz")



def test_a_single_precision_state_file_runs_in_double_precision(tmp_path):
    """A state saved as float32 / int64 (another tool's file) is widened on load: the run from it is bit for bit
    the run from the same numbers widened by NumPy, not a float32 integration (the core integrates in the dtype
    it is given)."""
    sim = _no_fall(Simulator.from_config(PAPER))
    sim.step(50)
    st = sim.get_state()
    path = tmp_path / "f32.npz"
    np.savez(path, x=st.x.astype(np.float32), D=st.D, pos_buf=st.pos_buf.astype(np.float32),
             tac_buf=st.tac_buf.astype(np.int64), dt=st.dt, version=2, nx=L.NX, nd=L.ND)
    widened = SimState(st.x.astype(np.float32).astype(np.float64), st.D.copy(),
                       st.pos_buf.astype(np.float32).astype(np.float64), st.tac_buf.astype(np.int64).astype(float),
                       st.dt)
    loaded = SimState.load(path)
    assert all(getattr(loaded, k).dtype == np.float64 for k in ("x", "D", "pos_buf", "tac_buf"))
    a = _no_fall(Simulator.from_config(PAPER))
    a.reset(loaded)
    b = _no_fall(Simulator.from_config(PAPER))
    b.reset(widened)
    assert_bit_identical(a.rollout(0.05), b.rollout(0.05))
    assert a.state.x.dtype == np.float64
# ------------------------------------------------------------------------------------------ divergence
def test_blow_up_ends_with_diverged_and_no_nan_in_the_trajectory():
    """An absurd joint servo gain (RK4 is unstable for it at 0.1 ms) switched on mid-run."""
    sim = _no_fall(Simulator.from_config(PAPER))
    sim.step(500)
    sim.P[L.P_SERVO_KP] = 1e9
    sim.P[L.P_SERVO_REF:L.P_SERVO_REF + 6] = 0.0
    traj = sim.rollout(0.5)
    assert traj.status == "diverged"
    assert sim.status == "diverged"
    assert traj.end_time < 0.05 + 0.5  # stopped early
    assert _all_finite(traj) == {k: True for k in ARRAYS}
    assert np.all(np.isfinite(sim.state.x)) and np.all(np.isfinite(sim.state.D))
    # a diverged simulator does not advance any more
    t = sim.time
    assert sim.step(100) == "diverged" and sim.time == t


def test_absurd_contact_stiffness_diverges_cleanly():
    sim = Simulator.from_config(PAPER)
    sim.P[L.P_KV] = 1e12
    traj = sim.rollout(0.3)
    assert traj.status == "diverged"
    assert _all_finite(traj) == {k: True for k in ARRAYS}
    assert np.all(np.isfinite(sim.state.x))


def test_nan_injected_into_the_state_ends_diverged_without_nan_rows():
    sim = _no_fall(Simulator.from_config(PAPER))
    sim.step(1000)
    sim.state.x[L.X_QD + 4] = np.nan  # e.g. a user or an env writing a corrupt value into the live state
    traj = sim.rollout(0.2)
    assert traj.status == "diverged"
    bad = {k: v for k, v in _all_finite(traj).items() if not v}
    assert not bad, f"non-finite values returned in {sorted(bad)}"


def test_nan_initial_state_is_refused_or_diverges_without_nan_rows():
    sim = Simulator.from_config(PAPER)
    x = sim.state.x.copy()
    x[L.X_Q + 2] = np.nan
    try:
        st = sim.make_state(x)
        sim.reset(st)
    except ValueError:
        return  # refusing a non-finite state is fine
    traj = sim.rollout(0.1)
    assert traj.status == "diverged"
    bad = {k: v for k, v in _all_finite(traj).items() if not v}
    assert not bad, f"non-finite values returned in {sorted(bad)}"


# ------------------------------------------------------------------------------------------ falling
def _floating(sim: Simulator, x: np.ndarray) -> Simulator:
    """No ground, no gravity, no muscles: the body only coasts (the fall criterion stays on)."""
    P = sim.P
    P[L.P_CONTACT_ON] = 0.0
    P[L.P_MUSCLE_ON] = 0.0
    P[L.P_G] = 0.0
    sim.reset(sim.make_state(x))
    return sim


def _coasting_state(hip_y=1.0, vy=0.0, th0=0.0, w0=0.0) -> np.ndarray:
    x = np.zeros(L.NX)
    x[L.X_Q + 1] = hip_y
    x[L.X_QD + 1] = vy
    x[L.X_Q + 2] = th0
    x[L.X_QD + 2] = w0
    x[L.X_Q + 4] = x[L.X_Q + 7] = -0.3
    return x


def test_fall_when_hip_drops_below_the_threshold():
    """Hip sinking at 0.5 m/s from 0.70 m: crosses the 0.6 m threshold after 0.2 s (2000 steps)."""
    sim = Simulator.from_config(PAPER)
    assert sim.config.scenario.fall.hip_height_m == 0.6
    _floating(sim, _coasting_state(hip_y=0.70, vy=-0.5))
    traj = sim.rollout(1.0)
    assert traj.status == "fell" and sim.status == "fell"
    assert sim.q[1] < 0.6
    assert np.all(traj.q[:, 1] >= 0.6)  # every recorded state before the fall is above the threshold
    # the hip moves at a nearly constant rate (no gravity); the first step below 0.6 m is step ~2001
    assert sim.time == pytest.approx(0.2, abs=0.01)
    assert traj.end_time == sim.time
    t = sim.time
    assert sim.step(10) == "fell" and sim.time == t


def test_fall_when_trunk_pitch_leaves_the_range():
    sim = Simulator.from_config(PAPER)
    assert sim.config.scenario.fall.pitch_rad == 0.8
    _floating(sim, _coasting_state(hip_y=1.0, th0=0.5, w0=-2.0))  # pitching forward
    prev = None
    for _ in range(20000):
        prev = sim.q[2]
        if sim.step(1) != "walking":
            break
    assert sim.status == "fell"
    assert abs(sim.q[2]) > 0.8 >= abs(prev)  # stopped at the first step beyond the limit


def test_fall_on_the_ground_without_muscles():
    """The passive body (muscles off) collapses on the ground and the run ends as 'fell'."""
    sim = Simulator.from_config(PAPER)
    sim.P[L.P_MUSCLE_ON] = 0.0
    traj = sim.rollout(3.0)
    assert traj.status == "fell"
    assert traj.end_time < 3.0
    hip_h = sim.q[1]
    assert hip_h < 0.6 or abs(sim.q[2]) > 0.8


def test_fall_check_switch_off_and_on_again_and_across_set_config():
    """set_fall_check(False) lets a falling walker go on; on restores the config's thresholds (issue 13)."""
    sim = Simulator.from_config(PAPER)
    sim.set_fall_check(False)
    assert not sim.fall_check
    sim.set_config(sim.config)  # a new parameter vector: the check stays off
    _floating(sim, _coasting_state(hip_y=0.70, vy=-0.5))
    P0 = sim.P.copy()
    assert sim.rollout(0.4).status == "walking" and sim.q[1] < 0.6
    sim.set_fall_check(True)
    assert sim.fall_check and (sim.P[L.P_FALL_HIP_H], sim.P[L.P_FALL_PITCH]) == (0.6, 0.8)
    P0[[L.P_FALL_HIP_H, L.P_FALL_PITCH]] = (0.6, 0.8)
    assert sim.P.tobytes() == P0.tobytes()
    assert sim.step(1) == "fell"


def test_named_reads_match_the_kernel_layout():
    """The Simulator's named reads are the kernel's values (clients use these, never core.layout)."""
    from cpgwalk.sim import model as M

    sim = Simulator.from_config(PAPER, {"scenario.ground.slope_deg": 5.0, "scenario.ground.slope_start_m": 0.2})
    x = sim.state.x
    assert sim.hip_height_m == x[L.X_Q + 1] - sim.ground_height(x[L.X_Q])
    assert sim.ground_height(0.0) == 0.0 and sim.ground_height(1.2) == pytest.approx(np.tan(np.radians(5.0)))
    m = sum(getattr(sim.config.body.segments, k).mass_kg * (1 if k == "hat" else 2)
            for k in ("hat", "thigh", "shank", "foot"))
    assert sim.body_weight_N == pytest.approx(m * sim.config.body.gravity_m_s2, rel=1e-12)
    assert M.posture_reference(sim.P) == (sim.config.nervous.posture.theta_trunk_ref_rad,
                                          sim.config.nervous.posture.v_com_ref_m_s)
    assert M.slope_start_m(sim.P) == 0.2
    for name, view in (("q", sim.q), ("qd", sim.qd), ("phi", sim.phi), ("act", sim.activation)):
        assert np.array_equal(x[M.x_index(name)], view)
    for name, view in (("contact", sim.contact), ("com", sim.com), ("grf", sim.grf.ravel())):
        assert np.array_equal(sim.state.D[M.d_index(name)], view)
    lm = sim.landmarks()
    assert lm.shape == (2, 13, 2) and lm[0, 0, 0] == pytest.approx(sim.q[0])  # hip


def test_perturbed_state_moves_everything_but_the_hip_x():
    sim = Simulator.from_config(PAPER)
    st0 = sim.initial_state()
    st = sim.perturbed_state(np.random.default_rng(1), 0.01)
    d = st.x - st0.x
    assert d[L.X_Q] == 0.0 and np.all(d[L.X_Q + 1:L.X_Q + L.NQ] != 0) and np.all(d[L.X_QD:L.X_QD + L.NQ] != 0)
    assert np.all(np.abs(d) <= 0.01)
    again = sim.perturbed_state(np.random.default_rng(1), 0.01)
    assert again.x.tobytes() == st.x.tobytes()


# ------------------------------------------------------------------------------------------ batch
def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def test_batch_process_pool_equals_serial():
    base = load_config(PAPER)
    jobs = [
        RolloutJob(base, seconds=0.3, tag="paper"),
        RolloutJob(load_config(PAPER, {"nervous.K_phi": 2.0, "nervous.phase_reset.mode": "contact"}),
                   seconds=0.3, tag="contact"),
        RolloutJob(load_config(PAPER, {"scenario.push.force_N": 80.0, "scenario.push.start_s": 0.1,
                                       "scenario.push.duration_s": 0.1}), seconds=0.3, tag="push"),
        RolloutJob(base, seconds=0.3, residual=tuple([0.05] * L.NMUS), tag="residual"),
    ]
    par = rollout_batch(jobs, workers=2)
    ser = rollout_batch(jobs, workers=1)
    assert [r["tag"] for r in par] == [j.tag for j in jobs] == [r["tag"] for r in ser]
    for p, s in zip(par, ser, strict=True):
        assert p["summary"].keys() == s["summary"].keys()
        for k in p["summary"]:
            assert _same(p["summary"][k], s["summary"][k]), (p["tag"], k, p["summary"][k], s["summary"][k])
    # and both equal a direct run in this process
    direct = summarize(Simulator(base).rollout(0.3))
    assert all(_same(direct[k], ser[0]["summary"][k]) for k in direct)
    # the jobs really differ (otherwise the comparison would prove little)
    assert ser[0]["summary"]["distance_m"] != ser[2]["summary"]["distance_m"]
    assert ser[0]["summary"]["mean_activation_sq"] != ser[3]["summary"]["mean_activation_sq"]


@pytest.mark.slow
def test_compile_core_leaves_workers_nothing_to_compile(tmp_path):
    """On an empty numba cache, :func:`cpgwalk.sim.warm.compile_core` in the parent writes every entry point a
    worker uses: a process started afterwards (a tuner evaluation, a rollout of another gait) loads them all
    and saves nothing (numba's cache debug log), so parallel workers never write the cache at the same time."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "numba"), "NUMBA_DEBUG_CACHE": "1"}
    warm = "from cpgwalk.sim.warm import compile_core; compile_core()"
    first = subprocess.run([sys.executable, "-c", warm], env=env, capture_output=True, text=True, timeout=900)
    assert first.returncode == 0, first.stderr
    assert "data saved" in first.stdout + first.stderr  # the cache was empty: the parent compiled and wrote it
    worker = (
        "from cpgwalk import Simulator, load_config\n"
        "from optimize.objective import EvalJob, evaluate\n"
        "from optimize.settings import load_settings\n"
        "s = load_settings(None)\n"
        "cfg = load_config('tuned', overrides={'integrator.dt_s': 5e-4})\n"
        "r = evaluate(EvalJob(tag=(1, 0), config=cfg, objective=s.objective))\n"
        "print('status', r['status'])\n"
        "Simulator.from_config('tuned_knee').rollout(0.05)\n")
    second = subprocess.run([sys.executable, "-c", worker], env=env, capture_output=True, text=True, timeout=900,
                            cwd=Path(__file__).resolve().parents[1])
    out = second.stdout + second.stderr
    assert second.returncode == 0, out
    assert "status" in out and "data loaded" in out
    assert "data saved" not in out and "index saved" not in out, out[-2000:]


_ALLOCATING_THREAD = '''
import ctypes, sys, threading
import numpy as np
from cpgwalk import Simulator

def roll():
    sim = Simulator.from_config("tuned", overrides={"integrator.dt_s": 5e-4})
    sim.set_fall_check(False)
    return sim.rollout(1.5)

ref = roll()
libc = ctypes.CDLL(None)
libc.malloc.restype = ctypes.c_void_p
libc.malloc.argtypes = [ctypes.c_size_t]
libc.free.argtypes = [ctypes.c_void_p]
stop = threading.Event()

def allocate():  # malloc and scribble over blocks of the sizes the core's scratch arrays have
    while not stop.is_set():
        ptrs = [libc.malloc(n) for n in range(32, 2200, 8)]
        for p, n in zip(ptrs, range(32, 2200, 8)):
            ctypes.memset(p, 0x7F, n)
        for p in ptrs:
            libc.free(p)

for trial in range(3):
    stop.clear()
    th = threading.Thread(target=allocate)
    th.start()
    tr = roll()
    stop.set()
    th.join()
    if not (tr.status == ref.status and np.array_equal(tr.q, ref.q) and np.array_equal(tr.act, ref.act)):
        sys.exit(f"trial {trial}: the rollout changed while another thread allocated memory ({tr.status})")
print("identical")
'''


def test_a_rollout_is_unchanged_by_another_thread_allocating_memory():
    """Regression (a dask worker's results drifted and one died with signal 11 in CI): ``integrator.run`` hands
    its scratch arrays to the loop as borrowed views, and numba freed them right after their last use, before the
    loop ran. The core releases the GIL, so another thread's ``malloc`` could take that memory while the loop used
    it. With one malloc arena for all threads (``MALLOC_ARENA_MAX=1``) and a thread that allocates and scribbles
    all the time, the old core crashed (``free(): invalid size``) or diverged in every run; the rollout must be
    bit for bit the one made without that thread."""
    import os
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-c", _ALLOCATING_THREAD], env={**os.environ, "MALLOC_ARENA_MAX": "1"},
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0 and "identical" in r.stdout, (r.returncode, r.stdout[-500:], r.stderr[-1500:])
