"""Pulse extraction (paper Sect. 2.4, step 1): rectangular pulses and weights from recorded activations.

The paper ran PCA on the activations of its tracking walk to find the five basic patterns. Our patterns are the
rectangular pulses of eq. 5 themselves, so we fit them directly:

1. :func:`activation_profile` bins a walk's activations by each leg's own oscillator phase (both legs pooled,
   steady part only): ``A`` (9 muscles x n bins).
2. A pulse with start ``s`` and width ``d`` (eq. 5) gives, after the activation filter of eq. 2
   (``rho^2 / (s + rho)^2``, periodic at the gait cycle ``2 pi / omega``), the activation pattern ``b(phi)``.
3. For given pulses the weights ``w_mi >= 0`` of eq. 6 are the non-negative least-squares fit of
   ``A[m] ~ sum_i w_mi b_i`` (:func:`scipy.optimize.nnls`), muscle by muscle.
4. The 10 pulse parameters are chosen by CMA-ES (seeded, deterministic) to minimise the total NNLS residual.

The fit uses the filtered pulses, so the weights are those that, fed through eq. 2, reproduce the profile;
the result is written as a complete config by :func:`fitted_config`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cpgwalk.config import MUSCLES, N_PULSES, Config, replace

TWO_PI = 2.0 * math.pi


def filtered_pulses(starts: np.ndarray, widths: np.ndarray, n_bins: int, rho: float, omega: float) -> np.ndarray:
    """(5, n_bins) activation patterns of unit rectangular pulses after the filter of eq. 2.

    Parameters
    ----------
    starts, widths : (5,) pulse starts and widths [rad] (eq. 5)
    n_bins : number of phase bins over one cycle; bin k is centred on ``2 pi (k + 0.5) / n_bins``
    rho : corner of the activation filter [rad/s] (eq. 2)
    omega : oscillator frequency [rad/s] (eq. 4); one cycle lasts ``2 pi / omega`` s
    """
    sub = 16  # each bin holds the covered fraction of its width (16 sub-samples), so edges move smoothly
    phi = TWO_PI * (np.arange(n_bins * sub) + 0.5) / (n_bins * sub)
    raw = np.zeros((len(starts), n_bins))
    for i, (s, w) in enumerate(zip(starts, widths, strict=True)):
        raw[i] = (np.mod(phi - s, TWO_PI) < w).reshape(n_bins, sub).mean(axis=1)
    return activation_filter(raw, rho, omega)


def activation_filter(x: np.ndarray, rho: float, omega: float) -> np.ndarray:
    """``x`` (..., n_bins), periodic over one gait cycle of ``2 pi / omega`` s, through the activation filter of
    eq. 2 (``rho^2 / (s + rho)^2``, critically damped second order; ``rho`` [rad/s]), along its last axis."""
    n_bins = x.shape[-1]
    f = np.fft.rfftfreq(n_bins, d=(TWO_PI / omega) / n_bins)  # Hz
    H = rho ** 2 / (rho + 1j * TWO_PI * f) ** 2
    return np.fft.irfft(np.fft.rfft(x, axis=-1) * H, n=n_bins, axis=-1)


def nnls_weights(A: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, float]:
    """Weights ``W`` (m, 5) >= 0 minimising ``||A - W B||`` row by row, and the residual sum of squares."""
    from scipy.optimize import nnls

    W = np.zeros((A.shape[0], B.shape[0]))
    rss = 0.0
    for m in range(A.shape[0]):
        W[m], r = nnls(B.T, A[m])
        rss += r * r
    return W, rss


@dataclass(frozen=True)
class PulseFit:
    """Result of :func:`fit_pulses`: pulses (eq. 5), weights (eq. 6) and the quality of the fit."""

    start_rad: tuple[float, ...]
    width_rad: tuple[float, ...]
    weights: dict[str, tuple[float, ...]]
    r2: float  # 1 - RSS / total sum of squares about zero
    rms: float  # RMS residual of the activation profile


def fit_pulses(A: np.ndarray, rho: float, omega: float, x0: tuple[np.ndarray, np.ndarray] | None = None,
               seed: int = 1, max_evals: int = 3000, min_width: float = 0.2) -> PulseFit:
    """Fit 5 rectangular pulses and non-negative weights to the activation profile ``A`` (9, n_bins).

    ``x0`` = (starts, widths) starts the search (default: evenly spread pulses of width 1 rad). The search is
    CMA-ES over (starts, widths) with the seed ``seed``; widths are kept in ``[min_width, 2.5]`` rad.
    """
    import cma

    A = np.asarray(A, float)
    n_bins = A.shape[1]
    if x0 is None:
        s0 = np.linspace(0.0, TWO_PI, N_PULSES, endpoint=False)
        w0 = np.full(N_PULSES, 1.0)
    else:
        s0, w0 = (np.asarray(v, float) for v in x0)

    def unpack(z):
        s = np.mod(z[:N_PULSES], TWO_PI)
        w = np.clip(z[N_PULSES:], min_width, 2.5)
        return s, w

    def cost(z):
        s, w = unpack(np.asarray(z))
        return nnls_weights(A, filtered_pulses(s, w, n_bins, rho, omega))[1]

    es = cma.CMAEvolutionStrategy(np.concatenate([s0, w0]), 0.3, {
        "seed": seed, "maxfevals": max_evals, "verbose": -9, "bounds": [
            [-np.inf] * N_PULSES + [min_width] * N_PULSES, [np.inf] * N_PULSES + [2.5] * N_PULSES]})
    es.optimize(cost)
    s, w = unpack(es.result.xbest)
    W, rss = nnls_weights(A, filtered_pulses(s, w, n_bins, rho, omega))
    tss = float(np.sum(A ** 2))
    order = np.argsort(s)
    s, w, W = s[order], w[order], W[:, order]
    return PulseFit(tuple(float(v) for v in s), tuple(float(v) for v in w),
                    {m: tuple(float(v) for v in W[i]) for i, m in enumerate(MUSCLES)},
                    1.0 - rss / tss if tss > 0 else math.nan, math.sqrt(rss / A.size))


def phase_profile(phi: np.ndarray, values: np.ndarray, n_bins: int = 100) -> np.ndarray:
    """(9, n_bins) mean of ``values`` (n, 18) per phase bin of each leg's own oscillator ``phi`` (n, 2) [rad], legs
    pooled (columns ``9 * leg + m``; bin k covers ``[2 pi k / n_bins, 2 pi (k + 1) / n_bins)``)."""
    total = np.zeros((len(MUSCLES), n_bins))
    count = np.zeros(n_bins)
    for leg in (0, 1):
        k = (np.mod(phi[:, leg], TWO_PI) / TWO_PI * n_bins).astype(int) % n_bins
        np.add.at(count, k, 1.0)
        for m in range(len(MUSCLES)):
            np.add.at(total[m], k, values[:, 9 * leg + m])
    if (count == 0).any():
        raise ValueError("phase_profile: some phase bins hold no sample (walk longer or use fewer bins)")
    return total / count


def activation_profile(traj, n_bins: int = 100, t_from: float = 0.0, source: str = "act") -> np.ndarray:
    """(9, n_bins) mean activation of each muscle per phase bin of its leg's own oscillator, legs pooled
    (:func:`phase_profile`).

    ``source``: ``act`` (the activation driving eq. 1) or ``track`` (the tracking part only, Sect. 2.4).
    """
    series = {"act": traj.act, "track": traj.track}[source]
    sel = traj.t >= t_from
    if not sel.any():
        raise ValueError(f"activation_profile: no samples after t = {t_from} s")
    return phase_profile(traj.phi[sel], series[sel], n_bins)


def fitted_config(cfg: Config, fit: PulseFit) -> Config:
    """``cfg`` with the fitted pulses and weights (a complete config, written by ``dump_config``)."""
    over = {"nervous.pulses.start_rad": list(fit.start_rad), "nervous.pulses.width_rad": list(fit.width_rad)}
    over.update({f"nervous.weights.{m}": list(w) for m, w in fit.weights.items()})
    return replace(cfg, **over)
