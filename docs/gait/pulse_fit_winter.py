"""Can the paper's five rectangular pulses (eq. 5-6) represent the activations of Winter's gait on this body?

The least-effort activations that make Winter's App. A joint moments at his kinematics on this body
(:func:`cpgwalk.sim.statics.winter_effort_floor`, right leg, 100 samples from heel contact) are the muscle pattern a
CPG would have to produce for Winter's gait without co-contraction. This script fits that pattern (9 muscles x
100 phase bins, one bin per 1 % of the cycle, phase 0 at heel contact) with eq. 5-6 after the activation filter of
eq. 2 (:func:`optimize.pulses.filtered_pulses`):

* ``own pulses, as placed``: the config's own five pulses (starts and widths kept) where its gait places them:
  Winter's phase 0 put at the right oscillator's mean phase at heel contact (12 s walk in its own mode, cycles
  from 2 s), weights by non-negative least squares (:func:`optimize.pulses.nnls_weights`);
* ``own pulses, best shift``: the same pulses shifted as a block round the circle in 64 steps to the best fit;
* ``free pulses``: five pulses whose starts and widths are searched by CMA-ES (:func:`optimize.pulses.fit_pulses`,
  3000 evaluations, two seeds), weights by NNLS.

``r2`` is 1 - RSS / (sum of squares about zero), the measure of the step-1 pulse extraction; ``rms`` the RMS
residual activation. Done for the config's body and with SO's and GC's v_max set to each ``--vmax`` value (the
labelled substitute that limits the push-off, ``docs/gait/effort_floor.txt``).

    python docs/gait/pulse_fit_winter.py tuned --vmax 10 20 > docs/gait/pulse_fit_winter.txt
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from cpgwalk import Simulator, load_config
from cpgwalk.config import ConfigError
from cpgwalk.sim.statics import winter_effort_floor
from optimize.pulses import filtered_pulses, fit_pulses, nnls_weights

TWO_PI = 2.0 * np.pi
N_SHIFTS = 64  # our choice: 0.1 rad steps round the circle


def shifted_r2(A: np.ndarray, starts: np.ndarray, widths: np.ndarray, rho: float, omega: float, shift: float
               ) -> float:
    """r2 of the pulses (starts - ``shift``) against ``A`` (9, n) whose bin 0 is phase 0, weights by NNLS."""
    B = filtered_pulses(np.mod(starts - shift, TWO_PI), widths, A.shape[1], rho, omega)
    return 1.0 - nnls_weights(A, B)[1] / float(np.sum(A ** 2))


def best_shift(A: np.ndarray, starts: np.ndarray, widths: np.ndarray, rho: float, omega: float
               ) -> tuple[float, float]:
    """(best r2, its shift [rad]) of the config's own pulses shifted as a block, weights by NNLS."""
    return max((shifted_r2(A, starts, widths, rho, omega, float(s)), float(s))
               for s in np.linspace(0.0, TWO_PI, N_SHIFTS, endpoint=False))


def heel_contact_phase(cfg, seconds: float = 12.0, t_from: float = 2.0) -> float:
    """Circular mean of the right oscillator's phase at the right foot's heel contacts [rad]."""
    from cpgwalk.experiments.neutral import circular_stats
    from cpgwalk.measures import steps

    traj = Simulator(cfg).rollout(seconds)
    hc, _ = steps(traj, 0)
    hc = hc[hc >= t_from]
    if traj.status != "walking" or len(hc) < 2:
        raise ConfigError(f"the gait does not walk its {seconds:g} s ({traj.status} at {traj.end_time:.2f} s)")
    return circular_stats(traj.phi[np.searchsorted(traj.t, hc), 0])[0]


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", nargs="?", default="tuned", help="config file or shipped name (default tuned)")
    ap.add_argument("--vmax", type=float, nargs="+", default=[10.0, 20.0],
                    help="SO and GC v_max values to try [l_opt/s] (default 10 20)")
    a = ap.parse_args(argv)
    if not all(v > 0 for v in a.vmax):
        ap.error(f"--vmax {a.vmax}: each must be > 0")
    try:
        base = load_config(a.config)
        phi_hc = heel_contact_phase(base)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    pu = base.nervous.pulses
    starts, widths = np.asarray(pu.start_rad), np.asarray(pu.width_rad)
    rho, omega = base.body.muscles.rho_rad_s, base.nervous.omega_rad_s
    print(f"Winter's least-effort activations on the body of {a.config}, fitted with eq. 5-6 after eq. 2")
    print("SO/GC v_max   fit                  r2     rms    starts [rad]                   widths [rad]")
    for v in a.vmax:
        cfg = load_config(a.config, {f"body.muscles.{m}.v_max_lopt_per_s": v for m in ("SO", "GC")})
        w = winter_effort_floor(Simulator(cfg).P)
        A = w["a"].T  # (9, 100)
        print(f"{v:8.1f}      own pulses, as placed  {shifted_r2(A, starts, widths, rho, omega, phi_hc):.3f}"
              f"   (heel contact at phase {phi_hc:.2f} rad)")
        r2, shift = best_shift(A, starts, widths, rho, omega)
        print(f"{v:8.1f}      own, best shift {shift:4.2f}  {r2:.3f}")
        for seed in (1, 2):
            f = fit_pulses(A, rho, omega, seed=seed, max_evals=3000)
            print(f"{v:8.1f}      free pulses, seed {seed}    {f.r2:.3f}  {f.rms:.3f}  "
                  f"{np.round(f.start_rad, 2)!s:30s} {np.round(f.width_rad, 2)!s}")
        print(f"{'':14s}least effort {w['effort']:.2f}, largest moment shortfall "
              f"{float(np.abs(w['residual']).max()):.1f} N m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
