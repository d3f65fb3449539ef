"""Winter's segment angles, the symmetric-trunk hip and the kinematic playback (session 21, issue 14's hip bound).

What is checked against an independent reference:

* Winter's hip angle (Table A.4) is his thigh's segment angle minus his trunk's (Table A.3), to the tables'
  0.1 deg rounding: two tables, one identity;
* :func:`cpgwalk.reference.even_harmonics` against hand-built Fourier series and the half-cycle identities
  that define the even and odd parts (no FFT in the check);
* the hip floor of a symmetric body (``docs/gait/hip_floor.txt``: 0.103 rad) from the half-cycle identity
  ``odd(x)(t) = (x(t) - x(t + T/2)) / 2`` applied to Winter's trunk line by hand;
* :func:`cpgwalk.plots.segment_rms_vs_winter` on cycles made of Winter's own curves;
* :func:`cpgwalk.measures.playback_stride` against the simulated hip advance of the default's walk (the dynamics,
  with its spring-damper contact) and against a rigid rotation about a fixed toe (geometry by hand).
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cpgwalk.reference import even_harmonics, winter_cycle, winter_segments

ROOT = Path(__file__).resolve().parents[1]
N = 100  # intervals of the 1 % grid


def test_winter_hip_is_thigh_minus_trunk_to_the_tables_rounding():
    w, s = winter_cycle(), winter_segments()
    assert np.array_equal(w["pct"], s["pct"]) and len(s["pct"]) == N + 1
    assert np.abs(w["hip"] - (s["thigh"] - s["trunk"])).max() < np.deg2rad(0.15)  # 3 angles, each to 0.1 deg
    with pytest.raises(ValueError):
        s["thigh"][0] = 0.0  # read-only, as winter_cycle's arrays


def test_even_harmonics_keeps_the_mean_and_the_even_terms_of_a_hand_built_series():
    t = np.linspace(0.0, 1.0, N + 1)
    tau = 2.0 * math.pi
    even = 0.3 + 0.2 * np.sin(2 * tau * t) - 0.05 * np.cos(4 * tau * t)
    odd = 0.7 * np.cos(tau * t) + 0.1 * np.sin(3 * tau * t + 0.4)
    assert np.allclose(even_harmonics(even + odd), even, atol=1e-12)
    assert np.allclose(even_harmonics(odd), 0.0, atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-1.0, 1.0), min_size=N, max_size=N))
def test_even_harmonics_repeat_every_half_cycle_and_the_rest_flips_sign(values):
    x = np.append(values, values[0])
    e = even_harmonics(x)
    h = N // 2
    assert np.allclose(e[:h], e[h:N], atol=1e-9)  # x_even(t + T/2) = x_even(t)
    assert np.allclose((x - e)[:h], -(x - e)[h:N], atol=1e-9)  # x_odd(t + T/2) = -x_odd(t)


@pytest.mark.parametrize("x", [np.zeros(100), np.zeros((3, 11)), np.zeros(2)])
def test_even_harmonics_refuses_what_is_not_a_closed_cycle_of_even_length(x):
    with pytest.raises(ValueError, match="even_harmonics needs a 1-D closed cycle"):
        even_harmonics(x)


def test_the_symmetric_body_hip_floor_by_the_half_cycle_identity():
    """App. A's hip minus the symmetric-trunk hip is minus (the odd part of Winter's trunk line less its drift, plus
    the drift), to the tables' rounding; by hand, odd(x)(t) = (x(t) - x(t + T/2)) / 2; its RMS is the floor the
    README quotes."""
    w, s = winter_cycle(), winter_segments()
    drift = (s["trunk"][N] - s["trunk"][0]) * (np.arange(N) / N - 0.5)  # the documented straight line, by hand
    tr = s["trunk"][:N] - drift
    odd_by_hand = (tr - np.roll(tr, -N // 2)) / 2.0
    diff = (w["hip"] - s["hip_symmetric_trunk"])[:N]
    assert np.abs(diff + odd_by_hand + drift).max() < np.deg2rad(0.15)  # three angles, each rounded to 0.1 deg
    assert np.abs(np.diff(s["trunk_even"])).max() < 0.006  # smooth: no jump where the cycle wraps
    assert s["trunk_even"][:N].mean() == pytest.approx(s["trunk"][:N].mean(), abs=2e-4)  # the mean stays
    floor = math.sqrt(np.mean((w["hip"] - s["hip_symmetric_trunk"]) ** 2))
    assert floor == pytest.approx(math.sqrt(np.mean((odd_by_hand + drift) ** 2)), abs=2e-3)


def test_segment_rms_of_winter_curves():
    from cpgwalk.plots import segment_rms_vs_winter

    w, s = winter_cycle(), winter_segments()
    # Winter's A.4 hip on Winter's A.3 trunk is Winter's A.3 thigh, to the tables' rounding (two tables)
    winter_like = segment_rms_vs_winter({"hip": w["hip"], "trunk": s["trunk"]})
    assert winter_like["thigh"] < np.deg2rad(0.1)
    with pytest.raises(ValueError, match="needs hip and trunk on Winter's 101-point 1 % grid"):
        segment_rms_vs_winter({"hip": w["hip"][:50], "trunk": s["trunk"][:50]})
    with pytest.raises(ValueError, match="on 101 points"):  # the right length on another grid
        segment_rms_vs_winter({"pct": np.linspace(0.0, 50.0, 101), "hip": w["hip"], "trunk": s["trunk"]})


@pytest.fixture(scope="module")
def body():
    from cpgwalk import load_config
    from cpgwalk.params import build_params

    cfg = load_config("tuned", {"nervous.phase_reset.mode": "none"})
    return cfg, build_params(cfg)


def test_playback_matches_the_simulated_advance_of_a_walk(body):
    from cpgwalk.measures import playback_stride, steps
    from cpgwalk.sim.simulator import Simulator

    cfg, P = body
    tr = Simulator(cfg).rollout(8.0)
    assert tr.status == "walking"
    c, _ = steps(tr, 0)
    c = c[c >= 3.0]
    assert len(c) >= 4
    for a, b in zip(c[:-1], c[1:], strict=True):
        sel = (tr.t >= a) & (tr.t <= b)
        advance = tr.q[sel][-1, 0] - tr.q[sel][0, 0]
        assert playback_stride(tr.q[sel], P) == pytest.approx(advance, rel=5e-3)


def test_playback_of_a_rigid_rotation_about_the_toe(body):
    """Straight legs, both alike, the whole body pitching forward (clockwise) from upright: the toes are the
    lowest points throughout, so the hip travels as the toe's position relative to the hip, rotated by hand,
    says."""
    from cpgwalk.measures import SOLE_POINTS, playback_stride
    from cpgwalk.sim.model import LANDMARKS, landmarks

    _, P = body
    theta = np.linspace(-0.01, -0.3, 291)  # from just past upright, where heel and toe tie
    q = np.zeros((len(theta), 9))
    q[:, 2] = theta  # the trunk carries both (straight) legs
    toe = landmarks(np.zeros(9), P)[0, LANDMARKS.index("toe")]
    assert LANDMARKS.index("toe") in SOLE_POINTS and toe[0] > 0.0  # the toe is ahead of the hip when upright
    x = [toe[0] * math.cos(a) - toe[1] * math.sin(a) for a in (theta[0], theta[-1])]  # R(a) toe, its x
    assert playback_stride(q, P) == pytest.approx(x[0] - x[1], rel=1e-9)
    assert playback_stride(np.repeat(q[:1], 5, axis=0), P) == 0.0


@pytest.mark.parametrize("q", [np.zeros((1, 9)), np.zeros((5, 8)), np.full((3, 9), np.nan)])
def test_playback_refuses_bad_postures(body, q):
    from cpgwalk.measures import playback_stride

    with pytest.raises(ValueError, match=r"playback_stride needs \(n >= 2, 9\) finite postures"):
        playback_stride(q, body[1])


@pytest.mark.parametrize("args, msg", [(["--help"], "usage: python docs/gait/hip_floor.py"),
                                       (["no_such_gait"], "no_such_gait")])
def test_the_hip_floor_script_refuses_bad_arguments_in_one_line(args, msg):
    r = subprocess.run([sys.executable, "docs/gait/hip_floor.py", *args], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and msg in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
