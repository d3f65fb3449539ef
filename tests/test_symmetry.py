"""Left-right symmetry of a gait (:func:`cpgwalk.experiments.neutral.leg_asymmetry`, ``docs/gait/symmetry.py``)
and the knee's torques over the cycle (``docs/gait/knee_moments.py``).

What is checked against an independent reference:

* the measure on given events (hand calculation: the phase differences, their wrap, the step times);
* the body is mirror-symmetric, so a gait and its mirror image walk alike: the shipped default's reset-free walk
  has legs that agree, and with VA's third weight at 30 % the two starts of ``docs/gait/symmetry.py`` reach
  mirror-image gaits (the phase differences opposite and equal, the legs' RMS swapped);
* the knee's stop torque is the kernel's limit law: 0 wherever the knee is inside its range (swing).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from docs_scripts import docs_module

from cpgwalk import Simulator, load_config
from cpgwalk.experiments import neutral


def test_leg_asymmetry_by_hand(monkeypatch):
    import cpgwalk.measures as measures

    phases = {"contact": {0: (np.array([1.0, 2.0]), np.array([0.3, 0.3])), 1: (np.array([1.5]), np.array([0.1]))},
              "off": {0: (np.array([1.6]), np.array([6.2])), 1: (np.array([1.1]), np.array([0.1]))}}
    monkeypatch.setattr(neutral, "_event_phases", lambda traj, cfg, lo, hi: phases)
    contacts = {0: np.array([1.0, 2.0, 3.0]), 1: np.array([1.45, 2.45])}
    monkeypatch.setattr(measures, "steps", lambda traj, leg: (contacts[leg], np.zeros(0)))

    class Traj:
        end_time = 4.0

    out = neutral.leg_asymmetry(Traj(), None)
    assert out["contact_rad"] == pytest.approx(0.2)
    assert out["off_rad"] == pytest.approx(6.1 - 2 * math.pi)  # wrapped: 6.2 - 0.1 is -0.183 rad
    assert out["step_right_s"] == pytest.approx(0.55) and out["step_left_s"] == pytest.approx(0.45)
    assert out["step_asymmetry"] == pytest.approx(0.1 / 0.5)
    late = neutral.leg_asymmetry(Traj(), None, t_from=1.9)  # contacts 2.0 (R), 2.45 (L), 3.0 (R): a step each
    assert late["step_right_s"] == pytest.approx(0.55) and late["step_left_s"] == pytest.approx(0.45)
    assert math.isnan(neutral.leg_asymmetry(Traj(), None, t_from=2.5)["step_asymmetry"])  # one leg's contacts only
    phases["off"][1] = (np.zeros(0), np.zeros(0))
    assert math.isnan(neutral.leg_asymmetry(Traj(), None)["off_rad"])


def test_the_default_walks_with_legs_that_agree():
    cfg = load_config("tuned", {"nervous.phase_reset.mode": "none"})
    tr = Simulator(cfg).rollout(40.0)
    a = neutral.leg_asymmetry(tr, cfg, 20.0)  # from Winter's pose a left-right swing dies out over 20 s
    assert abs(a["contact_rad"]) < 0.01 and abs(a["off_rad"]) < 0.01, a
    assert a["step_asymmetry"] < 0.01, a


def test_less_vasti_in_late_stance_splits_the_gait_into_two_mirror_images(capsys):
    mod = docs_module("symmetry")
    assert mod.main(["tuned", "--scales", "1.0", "0.3", "--seconds", "40", "--workers", "1"]) == 0
    rows = {}
    for ln in capsys.readouterr().out.splitlines():
        p = ln.split()
        if len(p) > 10 and p[1] in ("steady", "shipped"):
            rows[(float(p[0]), p[1])] = {"contact": float(p[2]), "off": float(p[4]), "asym": float(p[5]),
                                         "right": [float(x) for x in p[7:12:2]], "left": [float(x) for x in p[12:17:2]]}
    assert set(rows) == {(1.0, "steady"), (1.0, "shipped"), (0.3, "steady"), (0.3, "shipped")}, rows
    for start in ("steady", "shipped"):
        assert abs(rows[(1.0, start)]["contact"]) < 0.01 and rows[(1.0, start)]["asym"] < 1.0
    a, b = rows[(0.3, "steady")], rows[(0.3, "shipped")]
    assert abs(a["contact"]) > 0.1 and a["contact"] == pytest.approx(-b["contact"], abs=0.005)
    assert a["off"] == pytest.approx(-b["off"], abs=0.005)
    assert a["right"] == pytest.approx(b["left"], abs=0.003) and a["left"] == pytest.approx(b["right"], abs=0.003)
    assert a["asym"] > 5.0  # per cent: a limp


def test_the_symmetry_script_refuses_bad_options(capsys):
    mod = docs_module("symmetry")
    assert mod.main(["tuned", "--weight", "XX[9]"]) == 2
    assert mod.main(["tuned", "--scales", "-1"]) == 2
    assert mod.main(["no_such_config"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(e.startswith("symmetry: error:") for e in err)


def test_the_knee_stop_carries_torque_only_beyond_its_range(capsys):
    mod = docs_module("knee_moments")
    assert mod.main(["tuned", "--seconds", "6", "--transient", "2"]) == 0
    rows = [ln.split() for ln in capsys.readouterr().out.splitlines()[2:]]
    assert len(rows) == 21
    hi = load_config("tuned").body.joints.knee_range_rad[1]
    for r in rows:
        knee, stop, grf = float(r[1]), float(r[3]), float(r[-1])
        assert stop <= 0.0
        if grf == 0.0:  # swing: the mean knee is well inside its range, so the stop is 0 at every sample
            assert knee < hi - 0.05 and stop == 0.0
    assert mod.main(["tuned", "--transient", "20"]) == 2


def test_the_tuners_kinematics_term_can_count_both_legs():
    """``objective.kinematics_legs``: right (every recorded run) measures the right leg, both the mean of the two
    legs' RMS, each computed by :func:`cpgwalk.plots.rms_vs_winter` on that leg's own cycles; on a limp they
    differ."""
    from cpgwalk.plots import leg_cycles, mean_joint_cycle, rms_vs_winter
    from optimize.objective import gait_measures
    from optimize.settings import load_settings

    cfg = load_config("tuned_compass", {"nervous.phase_reset.mode": "none"})
    tr = Simulator(cfg).rollout(30.0)
    right = load_settings(None, {"objective.transient_s": 15.0}).objective
    both = load_settings(None, {"objective.transient_s": 15.0, "objective.kinematics_legs": "both"}).objective
    by_leg = [rms_vs_winter(mean_joint_cycle(tr, leg=leg, cycles=leg_cycles(tr, 15.0, leg, fallback=False)))
              for leg in (0, 1)]
    mr, mb = gait_measures(tr, right, cfg), gait_measures(tr, both, cfg)
    for j in ("hip", "knee", "ankle"):
        assert mr[f"rms_{j}_rad"] == by_leg[0][j]
        assert mb[f"rms_{j}_rad"] == pytest.approx((by_leg[0][j] + by_leg[1][j]) / 2, abs=1e-15)
    assert max(abs(by_leg[0][j] - by_leg[1][j]) for j in ("hip", "knee", "ankle")) > 0.005  # a limp
    with pytest.raises(Exception, match="kinematics_legs"):
        load_settings(None, {"objective.kinematics_legs": "left"})


@pytest.mark.parametrize("argv, msg", [
    ([], "usage:"), (["--help"], "usage:"), (["no_such_config"], "no_such_config"),
    (["tuned", "x"], "RESETS_ON_S x"), (["tuned", "70"], "RESETS_ON_S 70")])
def test_the_status_script_refuses_bad_arguments_in_one_line(capsys, argv, msg):
    mod = docs_module("measure_status")
    assert mod.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and msg in err[0], err
