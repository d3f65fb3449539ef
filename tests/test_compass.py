"""The compass search of ``python -m optimize.fit --method compass`` (:mod:`optimize.compass`).

What is checked against an independent reference:

* on a quadratic cost with a known minimum (the walks replaced by arithmetic), an iteration moves every
  coordinate whose move lowers the cost, by exactly its step, best first, refuses the moves whose check fails
  and shrinks only the steps of the coordinates that did not move (hand calculation);
* a small real run (two parameters, 8 s walks at 0.5 ms): every accepted move lowers the cost by the fit's own
  measure, the accepted gait passes its check again at the logged cost, the steps in the state file are the
  start's times 1 or the shrink factor, and the same command again resumes the finished run as it is;
* bad ``--method`` and ``--moves`` values get one clear line (``tests/test_fit.py``'s pattern).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from cpgwalk.config import load_config
from optimize import compass, fit

TARGET = np.array([0.7, 0.2, 0.5])


class _Space:
    """A stand-in for :class:`optimize.space.ParamSpace` whose "configs" are the points themselves."""

    names = ["a", "b", "c"]
    n = 3

    def __init__(self, x0):
        self.x0 = np.asarray(x0, dtype=float)

    def decode(self, u):
        return np.asarray(u, dtype=float)


@pytest.fixture
def quadratic(monkeypatch):
    """Residuals ``u - TARGET``; the check fails where ``a > 0.62`` (a fall)."""

    def residuals(u, s):
        return np.asarray(u) - TARGET, {"status": "walking", "rms": {}}

    def candidate(u, s, workers=1):
        r, info = residuals(u, s)
        fails = ["none: fell at 3.00 s"] if u[0] > 0.62 else []
        return {"r": r.tolist(), "info": info, "passed": not fails, "fails": fails, "config": np.asarray(u),
                "check": {}}

    monkeypatch.setattr(fit, "residuals", residuals)
    monkeypatch.setattr(fit, "candidate", candidate)
    return lambda cfg: _Space(cfg)


def test_ranked_keeps_the_better_sign_per_coordinate_best_first():
    moves = [{"index": 0, "sign": 1.0, "cost": 0.5}, {"index": 0, "sign": -1.0, "cost": 0.4},
             {"index": 1, "sign": 1.0, "cost": 0.9}, {"index": 2, "sign": -1.0, "cost": 0.3},
             {"index": 3, "sign": 1.0, "cost": float("inf")}]
    assert [(m["index"], m["sign"]) for m in compass.ranked(moves, 0.8)] == [(2, -1.0), (0, -1.0)]
    assert compass.ranked(moves, 0.1) == []


def test_an_iteration_moves_downhill_by_its_steps_and_shrinks_the_rest(quadratic):
    s = fit.FitSettings(method="compass", moves=12)
    u0 = np.array([0.5, 0.5, 0.5])
    cost0 = float(np.sum((u0 - TARGET) ** 2))
    steps = np.array([0.1, 0.1, 0.1])
    new, cost, after, line = compass.iteration(u0, cost0, steps, s, quadratic, workers=1)
    # by hand, from cost 0.13: a + 0.1 -> 0.1^2 + 0.3^2 = 0.10, b - 0.1 -> 0.2^2 + 0.2^2 = 0.08, c +- 0.1 -> 0.14
    # (not lower): order b, then a; both pass their check (a = 0.6 <= 0.62)
    assert [m["name"] for m in line["moves"]] == ["b", "a"]
    assert line["improving"] == 2 and line["scanned"] == 6
    assert np.allclose(new, [0.6, 0.4, 0.5])
    assert cost == pytest.approx(0.1 ** 2 + 0.2 ** 2)
    assert np.allclose(after, [0.1, 0.1, 0.1 * compass.SHRINK])
    # from a = 0.6 the next +0.1 falls (a > 0.62): refused, its step shrinks; b goes on to 0.3
    new2, cost2, after2, line2 = compass.iteration(new, cost, after, s, quadratic, workers=1)
    refused = [m for m in line2["moves"] if not m["accepted"]]
    assert [m["name"] for m in refused] == ["a"] and refused[0]["fails"] == ["none: fell at 3.00 s"]
    assert np.allclose(new2, [0.6, 0.3, 0.5])
    assert np.allclose(after2, [0.1 * compass.SHRINK, 0.1, 0.1 * compass.SHRINK ** 2])
    assert cost2 == pytest.approx(0.1 ** 2 + 0.1 ** 2)


def test_moves_per_iteration_are_capped(quadratic):
    s = fit.FitSettings(method="compass", moves=1)
    new, _, after, line = compass.iteration(np.array([0.5, 0.5, 0.5]), 0.13, np.full(3, 0.1), s, quadratic, 1)
    assert [m["name"] for m in line["moves"]] == ["b"] and np.allclose(new, [0.5, 0.4, 0.5])
    assert np.allclose(after, [0.1 * compass.SHRINK, 0.1, 0.1 * compass.SHRINK])


def test_no_improving_move_returns_none(quadratic):
    s = fit.FitSettings(method="compass")
    new, cost, after, line = compass.iteration(TARGET.copy(), 0.0, np.full(3, 0.05), s, quadratic, 1)
    assert new is None and cost == 0.0 and line["moves"] == [] and np.allclose(after, 0.05 * compass.SHRINK)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("compass")
    tc = yaml.safe_load(open("configs/tune_ankle.yaml"))
    tc["space"]["include"] = ["weights.VA[2]", "weights.GC[0]"]
    (tmp / "tune.yaml").write_text(yaml.safe_dump(tc))
    s = fit.FitSettings(seconds=8.0, transient=3.0, dt=5e-4, check_seconds=12.0, resets_on=5.0, iterations=1,
                        speed=(1.2, 1.6), method="compass", radius=0.05, max_radius=0.05)
    out = tmp / "run"
    files = fit.run(load_config("tuned_vmax"), out, s, str(tmp / "tune.yaml"), workers=1)
    return s, out, files, str(tmp / "tune.yaml")


def test_a_small_compass_run_lowers_the_cost_by_checked_moves(small_run):
    s, out, files, tune = small_run
    rows = [json.loads(x) for x in (out / "iterations.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [0, 1] and rows[1]["method"] == "compass"
    line = rows[1]
    assert line["scanned"] == 4
    cost = line["cost_before"]
    for m in line["moves"]:
        assert abs(m["delta_u"]) == pytest.approx(0.05)
        if m["accepted"]:
            assert m["cost"] < cost
            cost = m["cost"]
    assert line["cost"] == cost
    st = json.loads((out / "state.json").read_text())
    moved = {m["name"] for m in line["moves"] if m["accepted"]}
    assert st["steps"] == [0.05 if n in moved else 0.05 * compass.SHRINK for n in ("weights.VA[2]", "weights.GC[0]")]
    assert moved, "the small run should accept a move (it did when written: VA[2] by -0.05)"
    if moved:
        assert len(files) == 2
        again = fit.candidate(load_config(files[-1]), s)
        assert again["passed"], again["fails"]
        assert float(np.sum(np.asarray(again["r"]) ** 2)) == pytest.approx(line["cost"], rel=1e-12)
    from optimize.finalize import run_summary

    (out / "run.json").write_text(json.dumps({"accepted": 1, "wall_s": 1.0, "passed": "iter_001.yaml",
                                              "command": "python -m optimize.fit"}))
    assert run_summary(out).startswith(f"{out}: compass-search fit to Winter's cycle, 1 accepted iterations")
    # the finished run resumes as it is (no walk: it is done)
    assert fit.run(load_config("tuned_vmax"), out, s, tune, workers=1) == files


def test_an_unknown_method_is_refused_by_the_parser(tmp_path, capsys):
    out = tmp_path / "x"
    with pytest.raises(SystemExit):
        fit.main(["tuned_vmax", "--out", str(out), "--method", "simplex"])
    assert "argument --method: invalid choice: 'simplex'" in capsys.readouterr().err
    assert not out.exists()


def test_bad_moves_are_one_clear_line_and_write_nothing(tmp_path, capsys):
    out = tmp_path / "x"
    assert fit.main(["tuned_vmax", "--out", str(out), "--moves", "0"]) == 2
    err = capsys.readouterr().err
    assert "--moves 0: must be a whole number, at least 1" in err and len(err.strip().splitlines()) == 1
    assert not out.exists()
