"""The shipped gaits (configs/tuned.yaml, configs/tuned_knee.yaml) at the reference step of 0.1 ms, 60 s from the
shipped initial state.

What it does (tests that pass): it walks 60 s in every phase-reset mode (none, off, contact, both) at
1.2-1.6 m/s with a gait cycle of 0.95-1.05 s and the trunk pitch inside +-0.2 rad, and its reset phases are
neutral (App. A.2): the mean |phase jump| at the resets of every mode is at most 0.05 rad.

What issue 14 asks and it does not do yet (strict xfail: these tests fail the suite the day they pass, so the
marker has to go): joint angles within RMS 0.12 / 0.20 / 0.15 rad of Winter App. A at hip / knee / ankle,
sum of a^2 <= 2.0, mean speed 1.3-1.5 m/s.

configs/tuned_knee.yaml (the harness homotopy of configs/pipeline_human.yaml) walks 60 s in every mode with neutral
resets at 1.0-1.6 m/s, and its swing knee flexes (mean peak beyond 0.3 rad, where the default's rests near its
-0.1 rad stop) with a hip RMS of at most 0.12 rad against Winter; it fails the same issue-14 bounds otherwise.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cpgwalk import load_config
from cpgwalk.sim.batch import map_jobs

TUNED = Path(__file__).resolve().parents[1] / "configs" / "tuned.yaml"
KNEE = TUNED.with_name("tuned_knee.yaml")
MODES = ("none", "off", "contact", "both")


def _walk(job: tuple[Path, str]) -> dict:
    import numpy as np

    from cpgwalk.experiments.neutral import reset_jumps
    from cpgwalk.measures import summarize, swing_knee_peaks
    from cpgwalk.plots import mean_joint_cycle, rms_vs_winter
    from cpgwalk.sim.simulator import Simulator

    path, mode = job
    cfg = load_config(path, {"nervous.phase_reset.mode": mode})
    traj = Simulator(cfg).rollout(60.0)
    s = summarize(traj, transient_s=3.0)
    pr = cfg.nervous.phase_reset
    s["reset_jump_rad"] = reset_jumps(traj, pr.phi_off_rad, pr.phi_contact_rad, t_from=3.0)["mean_abs_rad"]
    s["rms"] = rms_vs_winter(mean_joint_cycle(traj, 3.0))
    s["swing_knee_peak_rad"] = float(np.mean(swing_knee_peaks(traj, 0, 3.0)))
    return s


@pytest.fixture(scope="module")
def walks() -> dict:
    """Both shipped gaits in every mode, in one batch: {(path, mode): summary}."""
    jobs = [(path, mode) for path in (TUNED, KNEE) for mode in MODES]
    return dict(zip(jobs, map_jobs(_walk, jobs, workers=2), strict=True))


@pytest.fixture(scope="module")
def summaries(walks) -> dict:
    return {mode: walks[(TUNED, mode)] for mode in MODES}


@pytest.fixture(scope="module")
def knee_summaries(walks) -> dict:
    return {mode: walks[(KNEE, mode)] for mode in MODES}


def test_the_shipped_config_is_the_reference_step_and_flat_ground():
    cfg = load_config(TUNED)
    assert cfg.integrator.dt_s == 1e-4 and cfg.integrator.method == "rk4"
    assert cfg.scenario.ground.slope_deg == 0.0 and cfg.scenario.push.force_N == 0.0
    assert cfg.scenario.initial_state == "winter_heel_contact"
    assert cfg.nervous.phase_reset.mode == "both"
    assert cfg.nervous.tracking.kp_per_m == 0.0 and cfg.nervous.tracking.kd_s_per_m == 0.0  # no scaffold left


def _assert_walks_60_s(s: dict, min_speed_mps: float) -> None:
    """The 60 s walk of a shipped gait: no fall, speed in [min_speed_mps, 1.6] m/s, cycle 0.95-1.05 s over at
    least 100 cycles, |trunk pitch| <= 0.2 rad."""
    assert s["status"] == "walking" and s["time_walked_s"] == pytest.approx(60.0)
    assert min_speed_mps <= s["mean_speed_mps"] <= 1.6
    assert 0.95 <= s["gait_cycle_s"] <= 1.05 and s["n_cycles"] >= 100
    assert s["trunk_pitch_max_abs_rad"] <= 0.2


@pytest.mark.parametrize("mode", MODES)
def test_the_shipped_gait_walks_60_s_in_every_mode(summaries, mode):
    _assert_walks_60_s(summaries[mode], 1.2)


@pytest.mark.parametrize("mode", ("off", "contact", "both"))
def test_the_shipped_resets_are_neutral(summaries, mode):
    """App. A.2: phi_off / phi_contact equal the phases the steady gait has when the resets act."""
    assert summaries[mode]["reset_jump_rad"] <= 0.05


@pytest.mark.parametrize("mode", MODES)
def test_the_knee_flexing_gait_walks_60_s_with_neutral_resets(knee_summaries, mode):
    s = knee_summaries[mode]
    _assert_walks_60_s(s, 1.0)
    if mode != "none":
        assert s["reset_jump_rad"] <= 0.05


def test_the_knee_flexing_gait_flexes_its_swing_knee_and_tracks_the_hip(summaries, knee_summaries):
    for mode in ("none", "both"):
        assert knee_summaries[mode]["swing_knee_peak_rad"] < -0.3  # flexion is negative
        assert summaries[mode]["swing_knee_peak_rad"] > -0.2  # the default's knee stays near its -0.1 rad stop
        assert knee_summaries[mode]["rms"]["hip"] <= 0.12
        assert knee_summaries[mode]["rms"]["knee"] < summaries[mode]["rms"]["knee"]


@pytest.mark.parametrize("path, mode", [
    pytest.param(path, mode, marks=pytest.mark.xfail(strict=True, reason=reason), id=f"{path.stem}-{mode}")
    for path, reason in ((TUNED, "issue 14 open: the shipped gait is stiff-kneed (README, status)"),
                         (KNEE, "issue 14 open: toe walking in stance, knee peak 0.37 rad, effort 6.4"))
    for mode in ("none", "both")])
def test_issue14_kinematics_effort_and_speed(walks, path, mode):
    s = walks[(path, mode)]
    rms = s["rms"]
    assert rms["hip"] <= 0.12 and rms["knee"] <= 0.20 and rms["ankle"] <= 0.15
    assert s["mean_activation_sq"] <= 2.0
    assert 1.3 <= s["mean_speed_mps"] <= 1.5
