"""Issue 15: the robustness protocol, fair between reset modes, with uncertainty.

Per-mode K_phi reaches the kernel; the App. A.2 calibration makes resets neutral on a walking config; the grid
widening stops at the right fraction; the binomial intervals match known cases; seed replicates are
deterministic; the suite's tables carry a K_phi per mode.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import pytest

from cpgwalk.config import ConfigError, load_config, replace, to_dict
from cpgwalk.core import layout as L
from cpgwalk.params import build_params

REPO = Path(__file__).resolve().parents[1]
PAPER = str(REPO / "configs" / "paper.yaml")
STIFF = str(REPO / "configs" / "tuned_stiff.yaml")  # the default up to session 8


def _csv(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


# ====================================================================================== K_phi per mode
@pytest.mark.parametrize("mode, expected", [("none", 1.7), ("off", 4.0), ("contact", 2.0), ("both", 1.7)])
def test_per_mode_kphi_reaches_the_kernel(mode, expected):
    cfg = load_config(PAPER, {"nervous.phase_reset.mode": mode})
    assert cfg.nervous.k_phi == expected
    assert build_params(cfg)[L.P_KPHI] == expected
    # switching the mode of a loaded config switches the kernel's K_phi too
    other = replace(cfg, **{"nervous.phase_reset.mode": "off"})
    assert build_params(other)[L.P_KPHI] == 4.0


def test_scalar_kphi_is_the_same_in_every_mode_and_one_mode_can_be_overridden():
    cfg = load_config(PAPER, {"nervous.K_phi": 2.5})
    assert cfg.nervous.k_phi_table() == {m: 2.5 for m in ("none", "off", "contact", "both")}
    assert not cfg.nervous.k_phi_per_mode
    c2 = load_config(PAPER, {"nervous.K_phi.contact": 3.3, "nervous.phase_reset.mode": "contact"})
    assert build_params(c2)[L.P_KPHI] == 3.3 and c2.nervous.k_phi_for("off") == 4.0


@pytest.mark.parametrize("value, words", [
    ({"none": 1.0, "off": 2.0, "contact": 3.0}, ["nervous.K_phi.both", "missing"]),
    ({"none": 1.0, "off": 2.0, "contact": 3.0, "both": 101.0}, ["nervous.K_phi.both = 101.0", "[0, 100]"]),
    ({"none": 1.0, "off": 2.0, "contact": 3.0, "both": 1.0, "left": 1.0}, ["unknown key(s) left", "none, off"]),
    ({False: 4.0, "none": 1.0, "contact": 3.0, "both": 1.0}, ["YAML boolean", "'off'"]),
    ("fast", ["nervous.K_phi = 'fast'", "number", "mapping"]),
])
def test_bad_kphi_mapping_names_key_value_and_range(value, words):
    d = to_dict(load_config(PAPER))
    d["nervous"]["K_phi"] = value
    with pytest.raises(ConfigError) as exc:
        load_config(d)
    msg = str(exc.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, (w, msg)


def test_bad_kphi_on_the_command_line_exits_2_and_writes_nothing(tmp_path, capsys):
    from cpgwalk.cli import main

    out = tmp_path / "r"
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--set", "nervous.K_phi.off=-1"])
    err = capsys.readouterr().err
    assert rc == 2 and "nervous.K_phi.off = -1" in err and len(err.strip().splitlines()) == 1
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--kphi", "tune", "--mode-kphi",
               "paper"])
    assert rc == 2 and "exclude each other" in capsys.readouterr().err
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--seeds", "0"])
    assert rc == 2 and "--seeds" in capsys.readouterr().err
    rc = main(["robustness", PAPER, "--experiment", "grid", "--out", str(out), "--noise", "start=1"])
    assert rc == 2 and "start" in capsys.readouterr().err
    assert not out.exists()


# ====================================================================================== intervals
@pytest.mark.parametrize("k, n", [(0, 10), (1, 10), (5, 10), (10, 10), (79, 200), (160, 200), (200, 200),
                                  (3, 7)])
def test_binomial_intervals_match_scipy(k, n):
    from scipy.stats import binomtest

    from cpgwalk.experiments.stats import clopper_pearson_interval, wilson_interval

    ref_w = binomtest(k, n).proportion_ci(0.95, method="wilson")
    ref_e = binomtest(k, n).proportion_ci(0.95, method="exact")
    assert wilson_interval(k, n) == pytest.approx((ref_w.low, ref_w.high), abs=1e-9)
    assert clopper_pearson_interval(k, n) == pytest.approx((ref_e.low, ref_e.high), abs=1e-9)


def test_binomial_intervals_textbook_cases_and_comparisons():
    from cpgwalk.experiments.stats import (
        clopper_pearson_interval,
        compare_intervals,
        count_interval,
        ordering_with_intervals,
        wilson_interval,
    )

    # rule of three: 0 of n -> exact upper bound 1 - 0.025^(1/n) (3.69/n for large n)
    assert clopper_pearson_interval(0, 100)[1] == pytest.approx(1 - 0.025 ** (1 / 100), rel=1e-9)
    lo, hi = wilson_interval(50, 100)  # Agresti & Coull (1998): 0.404 - 0.596
    assert lo == pytest.approx(0.4038, abs=1e-4) and hi == pytest.approx(0.5962, abs=1e-4)
    ci = count_interval([140, 147, 144], 200)
    assert ci.k == 431 and ci.n == 600 and ci.lo < ci.p < ci.hi and "per seed 140-147 of 200" in ci.text()
    assert compare_intervals((0.1, 0.2), (0.3, 0.4)) == "<" and compare_intervals((0.1, 0.35), (0.3, 0.4)) == "~"
    modes = ("none", "off", "contact", "both")

    def iv(*pairs):
        return dict(zip(modes, pairs, strict=True))

    inc = ordering_with_intervals(iv((0.0, 0.1), (0.2, 0.3), (0.4, 0.5), (0.6, 0.7)), modes)
    assert inc["verdict"] == "reproduced"
    tie = ordering_with_intervals(iv((0.0, 0.25), (0.2, 0.3), (0.4, 0.5), (0.6, 0.7)), modes)
    assert tie["verdict"] == "not distinguishable (none ~ off)"
    rev = ordering_with_intervals(iv((0.8, 0.9), (0.2, 0.3), (0.4, 0.5), (0.6, 0.7)), modes)
    assert rev["verdict"].startswith("not reproduced (none > off")


def test_report_ordering_verdict_uses_intervals_and_flags_non_neutral_resets():
    from cpgwalk.experiments.report import verdict_ordering_intervals, verdict_threshold

    def m(lo, hi, neutral="yes"):
        return {"interval": {"lo": lo, "hi": hi}, "counts": {"total": 200, "fell_before_push": 0}, "neutral": neutral}

    md = {"none": m(0.1, 0.2, ""), "off": m(0.3, 0.4), "contact": m(0.5, 0.6), "both": m(0.7, 0.8)}
    assert verdict_ordering_intervals(md) == "reproduced"
    md["off"] = m(0.15, 0.4, "NO")
    assert verdict_ordering_intervals(md) == "not distinguishable (none ~ off); resets not neutral in off"
    spread_a = {"threshold": 2.0, "spread": {"n": 3, "min": 1.8, "max": 2.4}}
    spread_b = {"threshold": 2.5, "spread": {"n": 3, "min": 2.2, "max": 2.9}}
    assert verdict_threshold(spread_a, spread_b, (2.8, 4.2)).startswith("not distinguishable")


# ====================================================================================== widening
def test_widening_stops_at_the_first_grid_where_the_best_mode_fails_a_third():
    from cpgwalk.experiments.stats import scale_impulses, widen_impulses

    paper = tuple(float(i) for i in list(range(-10, 0)) + list(range(1, 11)))
    calls = []

    def outcome(imp):  # synthetic: the best mode survives |impulse| < 13 N s, another one < 6 N s
        calls.append(max(imp))
        best = sum(abs(i) >= 13 for i in imp) / len(imp)
        return best, "both"

    w = widen_impulses(outcome, paper, target=1 / 3, factor=1.5)
    # scale 1: 0 % fail; 1.5: |i| >= 13 for i = 9, 10 -> 4/20; 2.25: i >= 6 (5.78 < 13 <= 6 x 2.25) -> 10/20 = 50 %
    assert [s.scale for s in w.steps] == [1.0, 1.5, 2.25]
    assert [s.fail_fraction for s in w.steps] == [0.0, 0.2, 0.5]
    assert w.reached and w.widened and w.final.impulses == scale_impulses(paper, 2.25)
    assert len(calls) == 3
    # already failing enough: no widening
    w0 = widen_impulses(lambda imp: (0.4, "none"), paper)
    assert not w0.widened and w0.reached and w0.final.impulses == paper
    # never failing: stops at the force limit with a note
    wl = widen_impulses(lambda imp: (0.0, "none"), paper, max_abs_Ns=60.0)
    assert not wl.reached and max(wl.final.impulses) <= 60.0 and "exceeds" in wl.note


# ====================================================================================== replicates
def test_replicate_draws_are_deterministic_and_order_independent():
    from cpgwalk.experiments.protocol import Noise, Replicate, replicates

    r = replicates(3, seed=7)
    assert r[0].nominal and r[0].jitter(5.0, 30.0) == (5.0, 30.0)
    a = [r[1].jitter(i, t) for i in (-5.0, 5.0) for t in (0.0, 50.0)]
    b = [Replicate(7, 1).jitter(i, t) for i in (5.0, -5.0) for t in (50.0, 0.0)][::-1]
    assert a == b  # same draw per cell whatever the order
    assert r[1].jitter(5.0, 30.0) != r[2].jitter(5.0, 30.0) != Replicate(8, 1).jitter(5.0, 30.0)
    imp, tim = r[1].jitter(5.0, 30.0)
    assert abs(imp - 5.0) <= 0.25 + 1e-12 and abs(tim - 30.0) <= 2.5 + 1e-12
    assert r[1].jitter(5.0, 0.0)[1] >= 0.0  # clipped into [0, 100) %
    assert Replicate(0, 1, Noise(0.0, 0.0, 0.0)).jitter(5.0, 30.0) == (5.0, 30.0)


# ====================================================================================== neutral resets
def test_neutral_calibration_gives_small_phase_jumps_on_a_walking_config():
    """configs/tuned_stiff.yaml: walk without reset, calibrate (App. A.2), switch resets at both events on from the
    steady reset-free gait: the mean |phase jump| is below 0.05 rad; with the shipped (uncalibrated) phases it
    is not, so the check can fail."""
    from cpgwalk.experiments.neutral import NEUTRAL_JUMP_RAD, calibrate_reset, calibrated_config
    from cpgwalk.experiments.protocol import Protocol, base_config, warm_up

    cfg = load_config(STIFF)
    none = base_config(cfg, "none")
    cal = calibrate_reset(none, 6.0, transient_s=3.0)
    assert cal.status == "walking"
    proto = Protocol(warmup_s=5.0, window_s=1.0, early_s=0.5, resets_on_s=4.0, require_steady=False)
    neutral = warm_up(calibrated_config(base_config(cfg, "both"), cal, "both"), proto)
    assert neutral.n_resets >= 3, neutral
    assert neutral.reset_jump_rad < NEUTRAL_JUMP_RAD, neutral.reset_jump_rad
    shipped = warm_up(base_config(cfg, "both"), proto)
    if abs(cfg.nervous.phase_reset.phi_off_rad - cal.phi_off_rad) > 0.1:  # shipped phases are not neutral
        assert shipped.reset_jump_rad > NEUTRAL_JUMP_RAD, shipped.reset_jump_rad


def test_reset_jumps_from_the_event_log():
    import numpy as np

    from cpgwalk.experiments.neutral import reset_jumps
    from cpgwalk.sim.trajectory import Trajectory

    # resets: contact of leg 0 at phase 6.2 (target 0.1 -> jump +0.183 across the wrap), off of leg 1 at 3.6
    # (target 3.5 -> jump -0.1), and one contact before t_from that is ignored
    ev = np.array([[0.5, 0, L.EV_RESET_CONTACT, 1.0], [1.0, 0, L.EV_RESET_CONTACT, 6.2],
                   [1.5, 1, L.EV_RESET_OFF, 3.6], [1.6, 1, L.EV_CONTACT, 0.0]])
    z = np.zeros((2, 18))
    tr = Trajectory(t=np.array([0.0, 2.0]), q=np.zeros((2, 9)), qd=np.zeros((2, 9)), phi=np.zeros((2, 2)), act=z,
                    force=z, mov=z, pos=z, grf=np.zeros((2, 2, 2)), com=np.zeros((2, 4)), events=ev,
                    status="walking", end_time=2.0)
    j = reset_jumps(tr, 3.5, 0.1, t_from=0.8)
    assert j["n"] == 2 and j["contact"]["mean_rad"] == pytest.approx(0.1 + 2 * math.pi - 6.2)
    assert j["off"]["mean_rad"] == pytest.approx(-0.1) and j["mean_abs_rad"] == pytest.approx(
        (0.1 + 2 * math.pi - 6.2 + 0.1) / 2)


# ====================================================================================== suite, small form
def _suite(out: Path, workers: int = 1) -> int:
    from cpgwalk.cli import main

    return main(["robustness", STIFF, "--experiment", "grid", "--out", str(out), "--grid",
                 "impulse=-10,10; timing=0", "--modes", "none,both", "--seeds", "2", "--seconds", "1.5",
                 "--early", "0.5", "--warmup", "3", "--calibrate-seconds", "6", "--widen-factor", "3",
                 "--workers", str(workers), "--no-figures", "--quiet", "--set", "integrator.dt_s=2e-4",
                 "--set", "integrator.record_dt_s=2e-3"])


def test_suite_small_form_tables_carry_kphi_phases_jumps_and_intervals(tmp_path):
    out = tmp_path / "suite"
    assert _suite(out) == 0
    counts = _csv(out / "grid" / "counts.csv")
    assert {r["grid"] for r in counts} <= {"paper", "widened"} and sum(int(r["main"]) for r in counts) == 2
    for r in counts:
        assert float(r["K_phi"]) > 0 and r["kphi_source"].startswith("config")
        trials = [int(x) for x in r["trials_per_seed"].split()]
        assert len(trials) == int(r["seeds"]) == 2 and all(0 <= t <= int(r["total"]) for t in trials)
        assert int(r["cells_pooled"]) == sum(trials)  # cells whose walk fell before the push are no trials
        assert float(r["ci_lo_pct"]) <= float(r["walked_pct"]) <= float(r["ci_hi_pct"])
        if r["mode"] == "both":
            assert r["reset_phases"].startswith(("calibrated", "config (calibration failed"))
            assert r["neutral"] in ("yes", "NO") and float(r["reset_jump_rad"]) >= 0
    setup = _csv(out / "setup" / "modes.csv")
    assert [r["mode"] for r in setup] == ["none", "both"]
    results = _csv(out / "grid" / "results.csv")
    for r in counts:  # the pooled trials are exactly the cells with a push applied
        sel = [x for x in results if x["grid"] == r["grid"] and x["mode"] == r["mode"]]
        assert int(r["cells_pooled"]) == sum(1 for x in sel if x["outcome"] != "fell_before_push")
    assert {r["replicate"] for r in results} == {"0", "1"}
    jit = [r for r in results if r["replicate"] == "1"]
    assert any(float(r["impulse_actual_Ns"]) != float(r["impulse_Ns"]) for r in jit)


@pytest.mark.slow
def test_suite_same_seed_gives_identical_results_serial_and_parallel(tmp_path):
    assert _suite(tmp_path / "serial", workers=1) == 0
    assert _suite(tmp_path / "pool", workers=2) == 0
    for f in ("grid/results.csv", "grid/counts.csv", "setup/modes.csv"):
        assert _csv(tmp_path / "serial" / f) == _csv(tmp_path / "pool" / f), f


def test_pooled_interval_leaves_out_replicates_without_a_baseline():
    """A replicate whose unperturbed walk fell has no push trials: 192 + 0 + 192 walked of 200 + 0 + 200 trials
    is 96 %, not 64 % of 600."""
    from cpgwalk.experiments.stats import count_interval

    ci = count_interval([192, 0, 192], 200, n_per_seed=[200, 0, 200])
    assert (ci.k, ci.n) == (384, 400) and ci.p == pytest.approx(0.96)
    assert ci.as_dict()["n_per_seed"] == [200, 0, 200]
    assert count_interval([192, 0, 192], 200).n == 600  # default: every cell of every replicate counts
