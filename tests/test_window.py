"""The reset-phase window (cpgwalk.experiments.window) and the tuner's ``objective.phase_offsets``."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cpgwalk.config import ConfigError, load_config, to_dict
from cpgwalk.experiments.window import WindowSettings, contiguous_window, reset_window, shifted

ROOT = Path(__file__).resolve().parents[1]
STIFF = str(ROOT / "configs" / "tuned_stiff.yaml")  # walks at 0.5 ms (tests/test_tune.py)
DT = 5e-4


@settings(max_examples=60, deadline=None)
@given(a=st.floats(-0.2, -1e-3), b=st.floats(1e-3, 0.2), step=st.sampled_from([0.004, 0.01, 0.025]),
       res=st.sampled_from([1e-4, 5e-4, 2e-3]))
def test_window_of_an_interval_is_found_to_the_resolution(a, b, step, res):
    """For a walker that walks exactly on (a, b), the window's bounds walk, lie within ``resolution`` of the
    true edges, and are open (+-span) when an edge lies beyond the span."""
    span = 0.1
    calls = []

    def walks(xs):
        calls.append(len(xs))
        return [a < x < b for x in xs]

    w = contiguous_window(walks, span, max(step, res), res)
    for edge, bound, key in ((a, w["lower_rad"], "lower_open"), (b, w["upper_rad"], "upper_open")):
        if abs(edge) > span:
            assert w[key] and abs(bound) == pytest.approx(span)
        else:
            assert not w[key]
            assert a < bound < b
            assert abs(bound - edge) <= res + 1e-12
    assert w["width_rad"] == pytest.approx(w["upper_rad"] - w["lower_rad"])
    assert w["evaluations"] == sum(calls) == len(w["scan"])


def test_window_is_the_branch_around_zero():
    """A walking branch beyond a fall is listed in the scan but is not part of the window; a gait that falls
    at offset 0 has no window."""
    branch = lambda xs: [(-0.012 < x < 0.003) or (-0.06 < x < -0.04) for x in xs]  # noqa: E731
    w = contiguous_window(branch, 0.1, 0.01, 1e-3)
    assert -0.012 < w["lower_rad"] <= -0.011 and 0.002 <= w["upper_rad"] < 0.003
    assert (-0.05, True) in [(round(d, 6), ok) for d, ok in w["scan"]]
    none = contiguous_window(lambda xs: [False] * len(xs), 0.1, 0.01, 1e-3)
    assert math.isnan(none["lower_rad"]) and math.isnan(none["upper_rad"]) and none["width_rad"] == 0.0


def test_shifted_moves_the_named_phases_only():
    cfg = load_config(STIFF)
    pr = cfg.nervous.phase_reset
    wrapped = shifted(cfg, "contact", -pr.phi_contact_rad - 0.01).nervous.phase_reset.phi_contact_rad
    assert wrapped == pytest.approx(2 * math.pi - 0.01)
    p = shifted(cfg, "pattern", 0.01).nervous.phase_reset
    assert (p.phi_off_rad, p.phi_contact_rad) == (pr.phi_off_rad + 0.01, pr.phi_contact_rad + 0.01)
    c = shifted(cfg, "contact", -0.02).nervous.phase_reset
    assert (c.phi_off_rad, c.phi_contact_rad) == (pr.phi_off_rad, pr.phi_contact_rad - 0.02)
    o = shifted(cfg, "off", 0.03).nervous.phase_reset
    assert (o.phi_off_rad, o.phi_contact_rad) == (pr.phi_off_rad + 0.03, pr.phi_contact_rad)
    with pytest.raises(ConfigError, match="shift 'phase'"):
        shifted(cfg, "phase", 0.01)


@pytest.mark.parametrize("kw, match", [
    ({"mode": "none"}, "--mode 'none'"), ({"seconds": 0}, "--seconds 0"), ({"step": -1}, "--step -1"),
    ({"resolution": 0.01, "step": 0.005}, "resolution <= step <= span"), ({"span": 4.0, "step": 0.5}, "--span 4.0"),
    ({"dt": 0.01}, "--dt 0.01"), ({"seconds": math.nan}, "--seconds nan")])
def test_window_settings_name_the_bad_option(kw, match):
    with pytest.raises(ConfigError, match=match):
        WindowSettings(**kw).check()


def test_phi_off_is_unused_by_contact_resets():
    """Eq. 7: with resets at foot contact only, phi_off is never applied, so shifting it cannot change the
    walk: every offset gives the same walk (same distance), and the window is open on both sides. Shifting
    phi_contact instead does change the walk."""
    cfg = load_config(STIFF, overrides={"integrator.dt_s": DT})
    s = WindowSettings(mode="contact", seconds=3.0, span=0.3, step=0.3, resolution=0.3)
    w = reset_window(cfg, s, shifts=("off", "contact"), workers=1)
    off = w["off"]
    assert off["lower_open"] and off["upper_open"] and off["width_rad"] == pytest.approx(0.6)
    speeds = {d: r["speed_mps"] for d, r in off["walks"].items()}
    assert len(speeds) == 3 and len(set(speeds.values())) == 1
    contact_speeds = {d: r["speed_mps"] for d, r in w["contact"]["walks"].items()}
    assert len(set(contact_speeds.values())) == len(contact_speeds) == 3
    assert w["cycle_ms_per_rad"] == pytest.approx(1000.0 / cfg.nervous.omega_rad_s)


def test_window_cli_writes_json_and_rejects_bad_input(tmp_path, capsys):
    from cpgwalk.cli import main

    out = tmp_path / "w.json"
    assert main(["reset-window", STIFF, "--mode", "contact", "--seconds", "2", "--span", "0.2", "--step", "0.2",
                 "--resolution", "0.2", "--shifts", "off", "--dt", str(DT), "--workers", "1",
                 "--json", str(out), "--plot", str(tmp_path / "w.png")]) == 0
    assert (tmp_path / "w.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    data = json.loads(out.read_text())
    assert data["settings"]["mode"] == "contact" and data["off"]["upper_open"] is True
    assert "off:" in capsys.readouterr().out
    assert main(["reset-window", STIFF, "--step", "0", "--json", str(tmp_path / "x.json")]) == 2
    assert "--step 0" in capsys.readouterr().err and not (tmp_path / "x.json").exists()
    assert main(["reset-window", str(tmp_path / "missing.yaml")]) == 2
    assert "missing.yaml" in capsys.readouterr().err
    assert main(["reset-window", STIFF, "--json", str(tmp_path / "no" / "w.json")]) == 2
    assert "--json" in capsys.readouterr().err


def test_phase_offsets_average_the_shifted_runs_in():
    """``objective.phase_offsets``: the cost is the mean over the reset-free run, the calibrated run and one
    run per offset with both phases shifted (computed here run by run); without calibrate_resets it is refused."""
    from optimize.calibrate import calibrated_config, calibration_from
    from optimize.objective import EvalJob, _evaluate_one, evaluate, total_cost
    from optimize.settings import load_settings

    base = {"objective.seconds": 3.0, "objective.transient_s": 1.0, "objective.also_mode": "none",
            "objective.calibrate_resets": True, "objective.calibrated_modes": ["both"]}
    obj = load_settings(None, overrides={**base, "objective.phase_offsets": [-0.01, 0.02]}).objective
    cfg = load_config(STIFF, overrides={"integrator.dt_s": DT, "nervous.phase_reset.mode": "both"})
    got = evaluate(EvalJob(cfg, obj, (0, 0)))
    none = load_config(to_dict(cfg), overrides={"nervous.phase_reset.mode": "none"})
    holder: dict = {}
    free = _evaluate_one(EvalJob(none, obj, (0, 0)), keep=holder)
    cal = calibrated_config(cfg, calibration_from(holder["traj"], cfg, transient_s=1.0), "both")
    runs = [_evaluate_one(EvalJob(c, obj, (0, 0))) for c in
            (cal, shifted(cal, "pattern", -0.01), shifted(cal, "pattern", 0.02))]
    runs = [runs[0], free, *runs[1:]]
    terms = {k: math.fsum(r["terms"][k] for r in runs) / 4 for k in free["terms"]}
    assert got["terms"] == pytest.approx(terms, rel=1e-12)
    assert got["cost"] == pytest.approx(total_cost(terms, obj), rel=1e-12)
    plain = evaluate(EvalJob(cfg, load_settings(None, overrides=base).objective, (0, 0)))
    assert plain["cost"] != got["cost"]
    with pytest.raises(ConfigError, match="objective.phase_offsets"):
        load_settings(None, overrides={"objective.phase_offsets": [0.01]})
    with pytest.raises(ConfigError, match="list of numbers"):
        load_settings(None, overrides={**base, "objective.phase_offsets": ["a"]})
    with pytest.raises(ConfigError, match="outside the allowed range"):
        load_settings(None, overrides={**base, "objective.phase_offsets": [0.9]})
