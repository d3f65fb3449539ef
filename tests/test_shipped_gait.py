"""The shipped gait (configs/tuned.yaml) does what the tuning issue asks, at the reference step of 0.1 ms:
from the shipped initial state it walks 60 s on flat ground with phase resetting none and both, at 1.2-1.6 m/s,
with a gait cycle of 0.9-1.1 s and the trunk pitch inside +-0.2 rad."""

from __future__ import annotations

from pathlib import Path

import pytest

from cpgwalk import load_config
from cpgwalk.sim.batch import RolloutJob, rollout_batch

TUNED = Path(__file__).resolve().parents[1] / "configs" / "tuned.yaml"


@pytest.fixture(scope="module")
def summaries() -> dict:
    jobs = [RolloutJob(load_config(TUNED, {"nervous.phase_reset.mode": m}), 60.0, tag=m) for m in ("none", "both")]
    return {r["tag"]: r["summary"] for r in rollout_batch(jobs, workers=2)}


def test_the_shipped_config_is_the_reference_step_and_flat_ground():
    cfg = load_config(TUNED)
    assert cfg.integrator.dt_s == 1e-4 and cfg.integrator.method == "rk4"
    assert cfg.scenario.ground.slope_deg == 0.0 and cfg.scenario.push.force_N == 0.0
    assert cfg.scenario.initial_state == "winter_heel_contact"
    assert cfg.nervous.phase_reset.mode == "both"


@pytest.mark.parametrize("mode", ["none", "both"])
def test_the_shipped_gait_walks_60_s(summaries, mode):
    s = summaries[mode]
    assert s["status"] == "walking" and s["time_walked_s"] == pytest.approx(60.0)
    assert 1.2 <= s["mean_speed_mps"] <= 1.6
    assert 0.9 <= s["gait_cycle_s"] <= 1.1 and s["n_cycles"] >= 100
    assert s["trunk_pitch_max_abs_rad"] <= 0.2
