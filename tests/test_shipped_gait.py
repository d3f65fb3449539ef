"""The shipped gaits (configs/tuned.yaml, configs/tuned_stiff.yaml, configs/tuned_knee.yaml, ...) at the reference
step of 0.1 ms, 60 s from the shipped initial state.

The default configs/tuned.yaml (configs/pipeline_window.yaml, from tuned_fit, session 14; on the body preset
body/winter_h0918_vmax20.yaml) walks 60 s in every mode with neutral resets from t = 0 within the bounds of
``DEFAULT_WALK`` (its speed is inside issue 14's 1.3-1.5 m/s), and it still walks 60 s in mode both with its two
reset phases shifted by -0.02 and +0.02 rad, where tuned_fit falls at +0.002 rad (the reset-phase window,
cpgwalk.experiments.window); its hip is closer to Winter than tuned_fit's, and what it gave up is bounded in
``test_the_default_walks_in_a_wider_reset_phase_window_than_the_fit_gait``; what this file expects of the default
is in the ``DEFAULT_*`` block below, the one place to re-pin when it changes.

The default's legs walk alike (``DEFAULT_SYMMETRY``, in every mode), and issue 14's RMS bounds are checked on both
legs.

configs/tuned_compass.yaml (the compass search of optimize.fit, from the default's steady state, session 19; not the
default) walks 60 s in every mode with neutral resets from its own start state (tuned_compass_start.npz), its knee
at least ``COMPASS_KNEE_GAIN`` closer to Winter than the default's on each leg at a bounded cost to the hip and
ankle; without resets it limps (``COMPASS_LIMP``), with resets its step times agree (``COMPASS_EVEN``).

configs/tuned_symmetric.yaml (the same compass search with ``--max-asymmetry 0.02``, session 20; not the default)
walks 60 s in every mode with neutral resets from the same start state, its knee at least ``SYMMETRIC_KNEE_GAIN``
closer to Winter than the default's on each leg, and its legs walk alike in every mode (``SYMMETRIC_ALIKE``).

configs/tuned_effort.yaml (configs/pipeline_effort.yaml, from the default, session 15; not the default) walks 60 s in
every mode with neutral resets from t = 0 at 1.3-1.6 m/s, with at least ``EFFORT_GAIN`` less effort (sum of a^2)
than the default and every joint within ``EFFORT_RMS_SLACK`` of the default's RMS against Winter.

configs/tuned_window_effort.yaml (configs/pipeline_window_effort.yaml, from the default, session 16; not the default)
does the same with at least ``WINDOW_EFFORT_GAIN`` less effort, and walks 60 s in mode both with both reset phases
shifted by each of ``WINDOW_EFFORT_OFFSETS``, where tuned_effort falls at the later one.

configs/tuned_fit.yaml (configs/pipeline_fit.yaml, from tuned_vmax; the default of session 13) walks 60 s in every
mode with neutral resets from t = 0 at 1.3-1.6 m/s, with its knee at least 0.03 rad closer to Winter and its swing
knee at least 0.1 rad more flexed than tuned_vmax's, its hip no more than 0.015 and its ankle no more than 0.02 rad
further from Winter, at no more effort.

configs/tuned_vmax.yaml (configs/pipeline_vmax.yaml, from tuned_cocontraction; the default of session 12) walks 60 s
in every mode with neutral resets from t = 0 at 1.3-1.6 m/s, with its knee and ankle closer to Winter, its swing
knee more flexed and its heel lower in mid-stance than tuned_cocontraction's, its hip no more than 0.04 rad further
from Winter and its effort no more than 0.15 higher.

configs/tuned_cocontraction.yaml (configs/pipeline_cocontraction.yaml, from tuned_heel; the default of session 11)
walks 60 s in every mode with neutral resets from t = 0 at 1.3-1.6 m/s, at least 0.5 less effort (sum of a^2) than
tuned_heel with every joint within 0.015 rad of tuned_heel's RMS against Winter.

configs/tuned_heel.yaml (configs/pipeline_heel.yaml, from tuned_resets; the default of sessions 9-10) walks 60 s in
every mode with neutral resets from t = 0 at 1.3-1.6 m/s, with its heel lower in mid-stance than tuned_resets' and
closer to Winter than tuned_stiff at every joint.

configs/tuned_stiff.yaml, the default configs/tuned.yaml up to session 8 (tests that pass): it walks 60 s in every
phase-reset mode (none, off, contact, both) at 1.2-1.6 m/s with a gait cycle of 0.95-1.05 s and the trunk pitch
inside +-0.2 rad, and its reset phases are neutral (App. A.2): the mean |phase jump| at the resets of every mode is
at most 0.05 rad.

What issue 14 asks and it does not do yet (strict xfail: these tests fail the suite the day they pass, so the
marker has to go): joint angles within RMS 0.12 / 0.20 / 0.15 rad of Winter App. A at hip / knee / ankle,
sum of a^2 <= 2.0, mean speed 1.3-1.5 m/s.

configs/tuned_knee.yaml (the harness homotopy of configs/pipeline_human.yaml) walks 60 s in every mode with neutral
resets at 1.0-1.6 m/s, and its swing knee flexes (mean peak beyond 0.3 rad, where tuned_stiff's rests near its
-0.1 rad stop) with a hip RMS of at most 0.12 rad against Winter; it fails the same issue-14 bounds otherwise.

configs/tuned_ankle.yaml (configs/pipeline_ankle.yaml) walks 60 s in every mode with neutral resets when the resets
are switched on after 8 s of reset-free walking (``walk_with_resets_on``, the robustness protocol's resets_on_s; with
resets from t = 0 it falls, README), with its trunk pitch inside +-0.3 rad, a swing knee that flexes beyond 0.6 rad
and an ankle closer to Winter than tuned_knee's, at less effort; it fails the issue-14 bounds otherwise.

configs/tuned_resets.yaml (configs/pipeline_resets.yaml, from tuned_ankle) walks 60 s in every mode with neutral
resets *from t = 0* (where tuned_ankle falls after 3.35 s in mode both), at 1.2-1.6 m/s with its trunk pitch
inside +-0.3 rad, closer to Winter than tuned_stiff at every joint; it fails the issue-14 bounds otherwise.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from cpgwalk import load_config
from cpgwalk.sim.batch import map_jobs

CONFIGS = Path(__file__).resolve().parents[1] / "configs"

# ---- the shipped default configs/tuned.yaml: everything this file expects of it (re-pin here when it changes)
DEFAULT = CONFIGS / "tuned.yaml"
DEFAULT_WALK = (1.3, 0.25, 100)  # its 60 s walks: lowest speed [m/s] (issue 14's bound), largest |trunk pitch| [rad],
#                                 fewest cycles
DEFAULT_BODY = "winter_h0918_vmax20"  # its body preset
DEFAULT_ISSUE14 = "issue 14 open: RMS hip 0.17, knee 0.27, ankle 0.20 rad, effort 4.3 (speed 1.31-1.32 m/s passes)"
"""The strict-xfail reason of its issue-14 bounds; None once it meets them."""
DEFAULT_SYMMETRY = (0.02, 0.02, 0.01, 0.01)  # its legs in the second half of its 60 s walks: largest
#   right-minus-left phase at contact and at foot-off [rad], step-time asymmetry (fraction), largest difference of
#   the legs' RMS against Winter at any joint [rad] (docs/gait/symmetry.txt: VA's third weight at 30 % makes a limp
#   of 0.21 rad, 14 % and 0.09 rad at the knee)
DEFAULT_WINDOW = (-0.02, 0.02)  # offsets [rad] of both reset phases at which it still walks 60 s in mode both
FIT_EDGE = 0.002  # the offset [rad] at which tuned_fit, the session-13 default, falls in mode both
# ----

SYMMETRY_FROM_S = 30.0  # the legs are compared from here on (from Winter's pose a left-right swing takes ~20 s to die)
FIT = CONFIGS / "tuned_fit.yaml"  # the default of session 13, the start of the default's pipeline
EFFORT = CONFIGS / "tuned_effort.yaml"  # the default with its co-contraction lowered (session 15)
EFFORT_GAIN = 0.4  # at least this much less sum of a^2 than the default, in every mode (README: 3.71-3.72 against
#                    4.28-4.30)
EFFORT_RMS_SLACK = 0.015  # [rad] each joint's RMS against Winter at most this far above the default's (the
#                           homotopy allowed 0.01 in its 20 s checks at 0.25 ms)
WINDOW_EFFORT = CONFIGS / "tuned_window_effort.yaml"  # the same homotopy with the reset-phase window kept (session 16)
WINDOW_EFFORT_GAIN = 0.5  # at least this much less sum of a^2 than the default, in every mode (README: 3.63 against
#                           4.28-4.30)
WINDOW_EFFORT_OFFSETS = (-0.02, 0.015)  # its homotopy's --phase-offsets [rad]: it walks 60 s in mode both with both
#                                         reset phases shifted by each, where tuned_effort falls at +0.015 rad
COMPASS = CONFIGS / "tuned_compass.yaml"  # the default's knee freed by the compass search (session 19; not the
#   default), walked from its own start state tuned_compass_start.npz (from Winter's pose it falls with resets)
COMPASS_KNEE_GAIN = 0.04  # its knee RMS against Winter at least this much below the default's, each leg (README:
#                           0.21-0.23 against 0.27)
COMPASS_HIP_SLACK = 0.03  # its hip at most this far above the default's, each leg (README: up to 0.194 against 0.174)
COMPASS_ANKLE_SLACK = 0.005  # its ankle at most this far above the default's, each leg
COMPASS_LIMP = (0.05, 0.04)  # without resets: at least this |right-minus-left phase at contact| [rad] and step-time
#                              asymmetry (README: 0.11 rad and 7 %)
COMPASS_EVEN = (0.03, 0.025)  # with resets (off, contact, both): at most these (README: 0.001-0.018 rad, 0.4-1.9 %)
SYMMETRIC = CONFIGS / "tuned_symmetric.yaml"  # the compass search with every walk's step times within 2 % (session
#   20; not the default), from tuned_compass's start state
SYMMETRIC_KNEE_GAIN = 0.04  # its knee RMS at least this much below the default's, each leg (README: 0.219-0.224
#                             against 0.27)
SYMMETRIC_ALIKE = (0.02, 0.02, 0.015, 0.01)  # every mode: |phase at contact|, |phase at foot-off| [rad], step-time
#   asymmetry, |right - left RMS| [rad] at most these (README: up to 0.012 rad, 0.8 %, 0.007 rad)
VMAX = CONFIGS / "tuned_vmax.yaml"  # the default of session 12
COCONTRACTION = CONFIGS / "tuned_cocontraction.yaml"  # the default of session 11
HEEL = CONFIGS / "tuned_heel.yaml"  # the default of sessions 9-10
STIFF = CONFIGS / "tuned_stiff.yaml"  # the default up to session 8
KNEE = CONFIGS / "tuned_knee.yaml"
ANKLE = CONFIGS / "tuned_ankle.yaml"
ANKLE_RESETS_ON_S = 8.0  # the ankle gait's resets are switched on after 8 s of reset-free walking
RESETS = CONFIGS / "tuned_resets.yaml"
MODES = ("none", "off", "contact", "both")


def _walk(job: tuple[Path, str]) -> dict:
    import numpy as np

    from cpgwalk.experiments.neutral import leg_asymmetry, reset_jumps, walk_with_resets_on
    from cpgwalk.experiments.window import shifted
    from cpgwalk.measures import heel_midstance, summarize, swing_knee_peaks
    from cpgwalk.params import build_params
    from cpgwalk.plots import mean_joint_cycle, rms_vs_winter, segment_rms_vs_winter

    path, mode = job
    mode, _, offset = mode.partition("@")  # "both@0.02": both reset phases shifted by +0.02 rad
    cfg = load_config(path, {"nervous.phase_reset.mode": mode})
    if offset:
        cfg = shifted(cfg, "pattern", float(offset))
    resets_on = ANKLE_RESETS_ON_S if path == ANKLE else 0.0
    transient = 3.0 + resets_on  # the ankle gait is measured from 3 s after its resets came on
    traj = walk_with_resets_on(cfg, 60.0, resets_on)
    s = summarize(traj, transient_s=transient)
    pr = cfg.nervous.phase_reset
    s["reset_jump_rad"] = reset_jumps(traj, pr.phi_off_rad, pr.phi_contact_rad, t_from=transient)["mean_abs_rad"]
    right = mean_joint_cycle(traj, transient)
    s["rms"] = rms_vs_winter(right)
    s["rms_left"] = rms_vs_winter(mean_joint_cycle(traj, transient, leg=1))
    s["rms_segments"] = segment_rms_vs_winter(right)
    s["asymmetry"] = leg_asymmetry(traj, cfg, SYMMETRY_FROM_S) if s["status"] == "walking" else {}
    s["swing_knee_peak_rad"] = float(np.mean(swing_knee_peaks(traj, 0, transient)))
    s["heel_midstance_m"] = heel_midstance(traj, build_params(cfg), transient)
    return s


@pytest.fixture(scope="module")
def walks() -> dict:
    """The shipped gaits in every mode, in one batch: {(path, mode): summary}."""
    jobs = [(path, mode) for path in (DEFAULT, EFFORT, WINDOW_EFFORT, COMPASS, SYMMETRIC, FIT, VMAX, COCONTRACTION,
                                      HEEL, STIFF, KNEE, ANKLE, RESETS)
            for mode in MODES] + [(DEFAULT, f"both@{d}") for d in DEFAULT_WINDOW] + [(FIT, f"both@{FIT_EDGE}")] + [
        (WINDOW_EFFORT, f"both@{d}") for d in WINDOW_EFFORT_OFFSETS] + [(EFFORT, f"both@{WINDOW_EFFORT_OFFSETS[1]}")]
    return dict(zip(jobs, map_jobs(_walk, jobs, workers=2), strict=True))


@pytest.fixture(scope="module")
def summaries(walks) -> dict:
    """tuned_stiff's walks: {mode: summary}."""
    return {mode: walks[(STIFF, mode)] for mode in MODES}


@pytest.fixture(scope="module")
def knee_summaries(walks) -> dict:
    return {mode: walks[(KNEE, mode)] for mode in MODES}


@pytest.mark.parametrize("path", [DEFAULT, EFFORT, WINDOW_EFFORT, FIT, VMAX, COCONTRACTION, HEEL, STIFF],
                         ids=lambda p: p.stem)
def test_the_shipped_config_is_the_reference_step_and_flat_ground(path):
    cfg = load_config(path)
    assert cfg.integrator.dt_s == 1e-4 and cfg.integrator.method == "rk4"
    assert cfg.scenario.ground.slope_deg == 0.0 and cfg.scenario.push.force_N == 0.0
    assert cfg.scenario.initial_state == "winter_heel_contact"
    assert cfg.nervous.phase_reset.mode == "both"
    assert cfg.nervous.tracking.kp_per_m == 0.0 and cfg.nervous.tracking.kd_s_per_m == 0.0  # no scaffold left


def _assert_walks_60_s(s: dict, min_speed_mps: float, max_pitch_rad: float = 0.2, min_cycles: int = 100) -> None:
    """The 60 s walk of a shipped gait: no fall, speed in [min_speed_mps, 1.6] m/s, cycle 0.95-1.05 s over at
    least ``min_cycles`` cycles, |trunk pitch| <= ``max_pitch_rad`` (0.2 rad)."""
    assert s["status"] == "walking" and s["time_walked_s"] == pytest.approx(60.0, abs=0.01)
    assert min_speed_mps <= s["mean_speed_mps"] <= 1.6
    assert 0.95 <= s["gait_cycle_s"] <= 1.05 and s["n_cycles"] >= min_cycles
    assert s["trunk_pitch_max_abs_rad"] <= max_pitch_rad


@pytest.mark.parametrize("mode", MODES)
def test_the_stiff_gait_walks_60_s_in_every_mode(summaries, mode):
    _assert_walks_60_s(summaries[mode], 1.2)


@pytest.mark.parametrize("mode", ("off", "contact", "both"))
def test_the_stiff_gaits_resets_are_neutral(summaries, mode):
    """App. A.2: phi_off / phi_contact equal the phases the steady gait has when the resets act."""
    assert summaries[mode]["reset_jump_rad"] <= 0.05


# the default and the other tuned gaits: (lowest accepted speed [m/s], largest |pitch| [rad], fewest cycles) of
# their 60 s walks; tuned_ankle's resets come on at 8 s (ANKLE_RESETS_ON_S), so it is measured over fewer cycles
NEUTRAL_WALKS = {DEFAULT: DEFAULT_WALK, EFFORT: (1.3, 0.25, 100), WINDOW_EFFORT: (1.3, 0.25, 100),
                 COMPASS: (1.3, 0.25, 100), SYMMETRIC: (1.3, 0.25, 100),
                 FIT: (1.3, 0.2, 100), VMAX: (1.3, 0.2, 100),
                 COCONTRACTION: (1.3, 0.3, 100),
                 HEEL: (1.3, 0.3, 100),
                 KNEE: (1.0, 0.2, 100),
                 ANKLE: (1.0, 0.3, 40), RESETS: (1.2, 0.3, 100)}


@pytest.mark.parametrize("path, mode", [pytest.param(path, mode, id=f"{path.stem}-{mode}")
                                        for path in NEUTRAL_WALKS for mode in MODES])
def test_a_tuned_gait_walks_60_s_with_neutral_resets(walks, path, mode):
    s = walks[(path, mode)]
    min_speed, max_pitch, min_cycles = NEUTRAL_WALKS[path]
    _assert_walks_60_s(s, min_speed, max_pitch_rad=max_pitch, min_cycles=min_cycles)
    if mode != "none":
        assert s["reset_jump_rad"] <= 0.05


@pytest.mark.parametrize("mode", ("none", "both"))
def test_the_compass_gait_frees_the_knee_at_a_small_cost_to_the_hip(walks, mode):
    c, d = walks[(COMPASS, mode)], walks[(DEFAULT, mode)]
    assert 1.3 <= c["mean_speed_mps"] <= 1.5
    for leg in ("rms", "rms_left"):
        assert c[leg]["knee"] <= d[leg]["knee"] - COMPASS_KNEE_GAIN, (c[leg], d[leg])
        assert c[leg]["hip"] <= d[leg]["hip"] + COMPASS_HIP_SLACK, (c[leg], d[leg])
        assert c[leg]["ankle"] <= d[leg]["ankle"] + COMPASS_ANKLE_SLACK, (c[leg], d[leg])


def test_the_compass_gait_limps_without_resets_and_its_resets_even_its_steps(walks):
    """Without resets its legs settle into different cycles (a limp); the per-leg resets of eq. 7 bring the step
    times back together (README, Known limitations, session 19)."""
    a = walks[(COMPASS, "none")]["asymmetry"]
    assert abs(a["contact_rad"]) >= COMPASS_LIMP[0] and a["step_asymmetry"] >= COMPASS_LIMP[1], a
    for mode in ("off", "contact", "both"):
        a = walks[(COMPASS, mode)]["asymmetry"]
        assert abs(a["contact_rad"]) <= COMPASS_EVEN[0] and a["step_asymmetry"] <= COMPASS_EVEN[1], (mode, a)


@pytest.mark.parametrize("mode", MODES)
def test_the_symmetric_gait_frees_the_knee_with_both_legs_alike(walks, mode):
    """The compass search held to step times within 2 % in every mode (``--max-asymmetry 0.02``) freed the knee
    about as far as tuned_compass's, without its limp (README, Known limitations, session 20)."""
    c, d = walks[(SYMMETRIC, mode)], walks[(DEFAULT, mode)]
    assert 1.3 <= c["mean_speed_mps"] <= 1.5
    contact, off, steps, rms = SYMMETRIC_ALIKE
    a = c["asymmetry"]
    assert abs(a["contact_rad"]) <= contact and abs(a["off_rad"]) <= off and a["step_asymmetry"] <= steps, a
    for leg in ("rms", "rms_left"):
        assert c[leg]["knee"] <= d[leg]["knee"] - SYMMETRIC_KNEE_GAIN, (c[leg], d[leg])
    for j in ("hip", "knee", "ankle"):
        assert c["rms_left"][j] == pytest.approx(c["rms"][j], abs=rms), (j, c["rms"], c["rms_left"])


@pytest.mark.parametrize("mode", MODES)
def test_the_default_walks_with_both_legs_alike(walks, mode):
    """A gait scientist's first look: left-right symmetry. One pair phi_off, phi_contact (App. A.2) can be neutral
    only for legs that agree, and the status table's RMS is the right leg's."""
    s = walks[(DEFAULT, mode)]
    contact, off, steps, rms = DEFAULT_SYMMETRY
    a = s["asymmetry"]
    assert abs(a["contact_rad"]) <= contact and abs(a["off_rad"]) <= off and a["step_asymmetry"] <= steps, a
    for j in ("hip", "knee", "ankle"):
        assert s["rms_left"][j] == pytest.approx(s["rms"][j], abs=rms), (j, s["rms"], s["rms_left"])


@pytest.mark.parametrize("mode", ["none", "both"])
def test_most_of_the_defaults_hip_miss_is_winters_one_sided_trunk_line(walks, mode):
    """Session 21 (README, ``docs/gait/hip_floor.txt``): against the hip that a left-right symmetric body can have
    (:func:`cpgwalk.reference.winter_segments`) the default's hip is within issue 14's 0.12 rad, where against App.
    A's hip it is not, by at least 0.05 rad more; its thigh is within 0.13 rad of Winter's thigh (Table A.3)."""
    s = walks[(DEFAULT, mode)]
    seg = s["rms_segments"]
    assert seg["hip_symmetric_trunk"] <= 0.12 < s["rms"]["hip"], (seg, s["rms"])
    assert s["rms"]["hip"] - seg["hip_symmetric_trunk"] >= 0.05, (seg, s["rms"])
    assert seg["thigh"] <= 0.13, seg


def test_the_knee_flexing_gait_flexes_its_swing_knee_and_tracks_the_hip(summaries, knee_summaries):
    for mode in ("none", "both"):
        assert knee_summaries[mode]["swing_knee_peak_rad"] < -0.3  # flexion is negative
        assert summaries[mode]["swing_knee_peak_rad"] > -0.2  # tuned_stiff's knee stays near its -0.1 rad stop
        assert knee_summaries[mode]["rms"]["hip"] <= 0.12
        assert knee_summaries[mode]["rms"]["knee"] < summaries[mode]["rms"]["knee"]


def test_the_ankle_gait_flexes_its_knee_and_comes_closer_to_winters_ankle(walks):
    for mode in ("none", "both"):
        ankle, knee = walks[(ANKLE, mode)], walks[(KNEE, mode)]
        assert ankle["swing_knee_peak_rad"] < -0.6
        assert ankle["rms"]["ankle"] < knee["rms"]["ankle"] - 0.05
        assert ankle["mean_activation_sq"] < knee["mean_activation_sq"] - 1.0


def test_the_ankle_gait_falls_with_resets_from_the_start():
    """What configs/pipeline_resets.yaml set out to mend: tuned_ankle in mode both, resets from t = 0."""
    from cpgwalk import Simulator

    traj = Simulator(load_config(ANKLE, {"nervous.phase_reset.mode": "both"})).rollout(10.0)
    assert traj.status == "fell" and traj.t[-1] < 5.0


def _assert_closer_to_winter(new: dict, stiff: dict, margin_rad: float = 0.04) -> None:
    """Every joint's RMS against Winter App. A at least ``margin_rad`` below tuned_stiff's."""
    for joint in ("hip", "knee", "ankle"):
        assert new["rms"][joint] < stiff["rms"][joint] - margin_rad, joint


def test_the_resets_gait_is_closer_to_winter_than_the_stiff_gait(walks):
    for mode in ("none", "both"):
        new, stiff = walks[(RESETS, mode)], walks[(STIFF, mode)]
        assert new["swing_knee_peak_rad"] < -0.55
        _assert_closer_to_winter(new, stiff)
        assert new["mean_activation_sq"] < stiff["mean_activation_sq"]


def test_the_heel_gait_lowers_the_heel_of_the_resets_gait_and_is_closer_to_winter_than_the_stiff_gait(walks):
    """Why configs/pipeline_heel.yaml's gait became the default of session 9: a heel at least 10 mm lower in
    mid-stance than tuned_resets' (README: 58 against 73-77 mm), and joint angles closer to Winter than
    tuned_stiff's."""
    for mode in ("none", "both"):
        new, old, stiff = walks[(HEEL, mode)], walks[(RESETS, mode)], walks[(STIFF, mode)]
        assert new["heel_midstance_m"] < old["heel_midstance_m"] - 0.010
        _assert_closer_to_winter(new, stiff)


def test_the_cocontraction_gait_lowers_the_effort_of_the_heel_gait_at_its_kinematics(walks):
    """Why configs/pipeline_cocontraction.yaml's gait became the default of session 11: at least 0.5 less sum of a^2
    than tuned_heel (README: 4.10 against 4.99), every joint's RMS against Winter within 0.015 rad of tuned_heel's
    (the homotopy allowed 0.01 in its checks), and still closer to Winter than tuned_stiff."""
    for mode in MODES:
        new, old, stiff = walks[(COCONTRACTION, mode)], walks[(HEEL, mode)], walks[(STIFF, mode)]
        assert new["mean_activation_sq"] < old["mean_activation_sq"] - 0.5
        for joint in ("hip", "knee", "ankle"):
            assert new["rms"][joint] <= old["rms"][joint] + 0.015, joint
        _assert_closer_to_winter(new, stiff)


def test_the_vmax_gait_is_closer_to_winter_at_the_knee_and_ankle_than_the_cocontraction_gait(walks):
    """Why configs/pipeline_vmax.yaml's gait became the default of session 12, against tuned_cocontraction in every
    mode (README: RMS knee 0.30 against 0.34, ankle 0.19 against 0.27 rad; swing knee peak 0.79 against 0.60 rad;
    heel 40 against 60 mm in mid-stance), and what it gave up (hip 0.20 against 0.17 rad; effort 4.17 against
    4.10). Its body is the preset with the faster plantarflexors."""
    assert load_config(VMAX).body.preset == "winter_h0918_vmax20"
    for mode in MODES:
        new, old = walks[(VMAX, mode)], walks[(COCONTRACTION, mode)]
        assert new["rms"]["knee"] < old["rms"]["knee"] - 0.025
        assert new["rms"]["ankle"] < old["rms"]["ankle"] - 0.05
        assert new["swing_knee_peak_rad"] < old["swing_knee_peak_rad"] - 0.1  # flexion is negative
        assert new["heel_midstance_m"] < old["heel_midstance_m"] - 0.010
        assert new["rms"]["hip"] <= old["rms"]["hip"] + 0.04
        assert new["mean_activation_sq"] <= old["mean_activation_sq"] + 0.15


def test_the_fit_gait_flexes_its_knee_closer_to_winter_than_the_vmax_gait(walks):
    """Why configs/pipeline_fit.yaml's gait became the default of session 13, against tuned_vmax in every mode
    (README: knee RMS 0.26 against 0.30 rad, swing knee peak 0.96 against 0.79 rad), and what it gave up (hip
    0.20-0.21 against 0.20 rad, ankle 0.20 against 0.19 rad). Its body is the preset with the faster
    plantarflexors."""
    assert load_config(FIT).body.preset == "winter_h0918_vmax20"
    for mode in MODES:
        new, old = walks[(FIT, mode)], walks[(VMAX, mode)]
        assert new["rms"]["knee"] < old["rms"]["knee"] - 0.03
        assert new["swing_knee_peak_rad"] < old["swing_knee_peak_rad"] - 0.1  # flexion is negative
        assert new["rms"]["hip"] <= old["rms"]["hip"] + 0.015
        assert new["rms"]["ankle"] <= old["rms"]["ankle"] + 0.02
        assert new["mean_activation_sq"] <= old["mean_activation_sq"]


def test_the_default_walks_in_a_wider_reset_phase_window_than_the_fit_gait(walks):
    """Why configs/pipeline_window.yaml's gait became the default (session 14): with both reset phases shifted by
    -0.02 and +0.02 rad it still walks 60 s in mode both (``DEFAULT_WINDOW``), where tuned_fit, the session-13
    default, falls at +0.002 rad (``FIT_EDGE``; README: windows -0.037 .. +0.023 against -0.013 .. +0.0006 rad,
    docs/gait/reset_window.txt); its hip is at least 0.02 rad closer to Winter (README: 0.17 against 0.20 rad). What
    it gave up, bounded here in every mode (README: knee 0.27 against 0.26, swing knee peak 0.82 against 0.96 rad,
    effort 4.28-4.30 against 4.13-4.14): knee RMS at most 0.03 rad and ankle at most 0.01 rad further from Winter,
    the swing knee at most 0.2 rad less flexed, effort at most 0.2 higher."""
    assert load_config(DEFAULT).body.preset == DEFAULT_BODY
    for d in DEFAULT_WINDOW:
        s = walks[(DEFAULT, f"both@{d}")]
        assert s["status"] == "walking" and s["time_walked_s"] == pytest.approx(60.0, abs=0.01), d
    edge = walks[(FIT, f"both@{FIT_EDGE}")]
    assert edge["status"] == "fell" and edge["time_walked_s"] < 30.0
    for mode in MODES:
        new, old = walks[(DEFAULT, mode)], walks[(FIT, mode)]
        assert new["rms"]["hip"] < old["rms"]["hip"] - 0.02
        assert new["rms"]["knee"] <= old["rms"]["knee"] + 0.03
        assert new["rms"]["ankle"] <= old["rms"]["ankle"] + 0.01
        assert new["swing_knee_peak_rad"] <= old["swing_knee_peak_rad"] + 0.2  # flexion is negative
        assert new["mean_activation_sq"] <= old["mean_activation_sq"] + 0.2


def test_the_effort_gait_lowers_the_effort_of_the_default_at_its_kinematics(walks):
    """What configs/pipeline_effort.yaml's gait (session 15) does, in every mode: at least ``EFFORT_GAIN`` less sum
    of a^2 than the default, every joint's RMS against Winter at most ``EFFORT_RMS_SLACK`` above the default's, and
    the swing knee at most 0.1 rad less flexed (README: 0.78 against 0.82 rad)."""
    assert load_config(EFFORT).body.preset == DEFAULT_BODY
    for mode in MODES:
        new, old = walks[(EFFORT, mode)], walks[(DEFAULT, mode)]
        assert new["mean_activation_sq"] < old["mean_activation_sq"] - EFFORT_GAIN, mode
        for joint in ("hip", "knee", "ankle"):
            assert new["rms"][joint] <= old["rms"][joint] + EFFORT_RMS_SLACK, (mode, joint)
        assert new["swing_knee_peak_rad"] <= old["swing_knee_peak_rad"] + 0.1, mode  # flexion is negative


def test_the_window_effort_gait_lowers_the_effort_and_keeps_the_reset_phase_window(walks):
    """What configs/pipeline_window_effort.yaml's gait (session 16) does: in every mode at least
    ``WINDOW_EFFORT_GAIN`` less sum of a^2 than the default, every joint's RMS against Winter at most
    ``EFFORT_RMS_SLACK`` above the default's, the swing knee at most 0.1 rad less flexed (README: 0.76-0.77 against
    0.82 rad); and with both reset phases shifted by each of ``WINDOW_EFFORT_OFFSETS`` it walks 60 s in mode both,
    where tuned_effort (the same homotopy without that condition) falls at the later offset."""
    assert load_config(WINDOW_EFFORT).body.preset == DEFAULT_BODY
    for mode in MODES:
        new, old = walks[(WINDOW_EFFORT, mode)], walks[(DEFAULT, mode)]
        assert new["mean_activation_sq"] < old["mean_activation_sq"] - WINDOW_EFFORT_GAIN, mode
        for joint in ("hip", "knee", "ankle"):
            assert new["rms"][joint] <= old["rms"][joint] + EFFORT_RMS_SLACK, (mode, joint)
        assert new["swing_knee_peak_rad"] <= old["swing_knee_peak_rad"] + 0.1, mode  # flexion is negative
    for d in WINDOW_EFFORT_OFFSETS:
        s = walks[(WINDOW_EFFORT, f"both@{d}")]
        assert s["status"] == "walking" and s["time_walked_s"] == pytest.approx(60.0, abs=0.01), d
    edge = walks[(EFFORT, f"both@{WINDOW_EFFORT_OFFSETS[1]}")]
    assert edge["status"] == "fell" and edge["time_walked_s"] < 60.0


@pytest.mark.parametrize("path, mode", [
    pytest.param(path, mode, marks=[pytest.mark.xfail(strict=True, reason=reason)] if reason else [],
                 id=f"{path.stem}-{mode}")
    for path, reason in ((DEFAULT, DEFAULT_ISSUE14),
                         (EFFORT, "issue 14 open: RMS hip 0.15-0.16, knee 0.27-0.28, ankle 0.20-0.21 rad, effort 3.7"),
                         (WINDOW_EFFORT, "issue 14 open: RMS hip 0.16, knee 0.27, ankle 0.21 rad, effort 3.6"),
                         (COMPASS, "issue 14 open: RMS hip 0.17-0.19, knee 0.21-0.23, ankle 0.19-0.20 rad, effort 4.6"),
                         (SYMMETRIC, "issue 14 open: RMS hip 0.17-0.18, knee 0.22, ankle 0.19 rad, effort 4.65"),
                         (FIT, "issue 14 open: RMS hip 0.20, knee 0.26, ankle 0.20 rad, effort 4.1"),
                         (VMAX, "issue 14 open: RMS hip 0.20, knee 0.30, ankle 0.19 rad, effort 4.2"),
                         (COCONTRACTION, "issue 14 open: RMS hip 0.17, knee 0.34, ankle 0.27 rad, effort 4.1"),
                         (HEEL, "issue 14 open: RMS hip 0.18, knee 0.33, ankle 0.26 rad, effort 5.0"),
                         (STIFF, "issue 14 open: the default up to session 8 is stiff-kneed (README, status)"),
                         (KNEE, "issue 14 open: toe walking in stance, knee peak 0.37 rad, effort 6.4"),
                         (ANKLE, "issue 14 open: knee RMS 0.34, ankle 0.31 rad, effort 4.8, 1.12-1.14 m/s"),
                         (RESETS, "issue 14 open: knee RMS 0.35, ankle 0.29 rad, effort 5.0, 1.26 m/s"))
    for mode in ("none", "both")])
def test_issue14_kinematics_effort_and_speed(walks, path, mode):
    s = walks[(path, mode)]
    for rms in (s["rms"], s["rms_left"]):  # both legs: a limp would pass on one
        assert rms["hip"] <= 0.12 and rms["knee"] <= 0.20 and rms["ankle"] <= 0.15
    assert s["mean_activation_sq"] <= 2.0
    assert 1.3 <= s["mean_speed_mps"] <= 1.5
