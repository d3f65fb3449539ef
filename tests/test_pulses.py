"""Pulse extraction (Sect. 2.4 step 1): the filter against its analytic step response, and the fit recovering
a profile made from known pulses."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES
from optimize.pulses import activation_profile, filtered_pulses, fit_pulses, fitted_config, nnls_weights

PAPER = Path(__file__).resolve().parents[1] / "configs" / "paper.yaml"
OMEGA = 2 * math.pi


def test_filtered_pulse_matches_a_time_domain_integration_of_eq2():
    """Independent reference: integrate eq. 2 (a'' = rho^2 (u - a) - 2 rho a') for a periodic pulse train over
    six 1 s cycles with a 10 us semi-implicit Euler step, and compare the last cycle with the FFT filter."""
    rho, n = 30.0, 200
    start, width = 1.0, 2.0
    b = filtered_pulses(np.array([start]), np.array([width]), n, rho, OMEGA)[0]
    dt = 1e-5
    t = np.arange(int(6.0 / dt)) * dt
    u = (np.mod(OMEGA * t - start, 2 * math.pi) < width).astype(float)
    a, da = 0.0, 0.0
    out = np.empty_like(t)
    for k in range(len(t)):
        da += dt * (rho * rho * (u[k] - a) - 2 * rho * da)
        a += dt * da
        out[k] = a
    last = t >= 5.0
    phase_bin = (np.mod(OMEGA * t[last], 2 * math.pi) / (2 * math.pi) * n).astype(int) % n
    ref = np.bincount(phase_bin, out[last], n) / np.bincount(phase_bin, minlength=n)
    assert np.max(np.abs(b - ref)) < 0.02
    assert b.max() > 0.9 and b.min() > -1e-3


def test_nnls_weights_are_exact_for_an_exact_profile():
    rng = np.random.default_rng(0)
    B = filtered_pulses(np.array([0.3, 1.5, 2.7, 3.9, 5.1]), np.full(5, 0.9), 100, 30.0, OMEGA)
    W_true = rng.uniform(0, 1, (9, 5)) * (rng.uniform(size=(9, 5)) > 0.5)
    W, rss = nnls_weights(W_true @ B, B)
    assert rss < 1e-20 and np.allclose(W, W_true, atol=1e-10)


def test_fit_recovers_a_profile_made_of_known_pulses():
    rng = np.random.default_rng(3)
    starts, widths = np.array([0.2, 1.3, 2.8, 3.9, 5.2]), np.array([0.8, 1.0, 0.7, 0.9, 1.1])
    B = filtered_pulses(starts, widths, 100, 30.0, OMEGA)
    W_true = rng.uniform(0.1, 1.0, (9, 5)) * (rng.uniform(size=(9, 5)) > 0.6)
    W_true[:, 0] = np.maximum(W_true[:, 0], 0.3)
    A = W_true @ B
    fit = fit_pulses(A, 30.0, OMEGA, x0=(starts + 0.25, widths * 0.8), seed=1, max_evals=2500)
    assert fit.r2 > 0.995, fit
    B_fit = filtered_pulses(np.array(fit.start_rad), np.array(fit.width_rad), 100, 30.0, OMEGA)
    W_fit = np.array([fit.weights[m] for m in MUSCLES])
    assert np.sqrt(np.mean((W_fit @ B_fit - A) ** 2)) < 0.03
    assert all(w >= 0 for ws in fit.weights.values() for w in ws)


def test_profile_of_a_walk_and_the_config_round_trip():
    """The paper config's own activation profile (2 s of its walk) is fitted back into a complete config."""
    cfg = load_config(PAPER, {"integrator.dt_s": 2.5e-4})
    traj = Simulator(cfg).rollout(0.5)
    A = activation_profile(traj, n_bins=20)
    assert A.shape == (9, 20) and np.all(A >= 0)
    fit = fit_pulses(A, cfg.body.muscles.rho_rad_s, cfg.nervous.omega_rad_s,
                     x0=(np.array(cfg.nervous.pulses.start_rad), np.array(cfg.nervous.pulses.width_rad)),
                     max_evals=300)
    new = fitted_config(cfg, fit)
    assert new.nervous.pulses.start_rad == fit.start_rad and new.nervous.weights["SO"] == fit.weights["SO"]
    with pytest.raises(ValueError, match="no samples"):
        activation_profile(traj, t_from=99.0)
