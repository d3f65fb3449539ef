"""Probe (session 12, not shipped): the co-contraction homotopy's loop with Winter's pattern as its target.

As ``optimize.cocontraction``, muscle by muscle, the gait's five weights move 0.5 / 0.25 / 0.1 / 0.05 of the way to a
target, and a step is kept when the gait passes ``optimize.cocontraction.check`` (20 s at 0.25 ms in modes both and
none, calibrated resets, the box below). Here the target is the NNLS fit, to the gait's own pulses, of the
least-effort activations of *Winter's* gait on this body (:func:`cpgwalk.sim.statics.winter_effort_floor`, placed at
the right oscillator's mean phase at heel contact, the posture share subtracted), and a step is kept only if the
worst mode's mean RMS against Winter (hip, knee, ankle) falls. Every kept step is written to ``--out``.

    python docs/tuning/vmax_probe/winter_target_probe.py configs/tuned_cocontraction.yaml 4 1.1 --out runs/wtp

(arguments: config, rounds, lowest accepted speed [m/s]; the session ran it on the then default
``configs/tuned.yaml``, now ``configs/tuned_cocontraction.yaml``; its log is ``winter_target_probe.log``).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES, dump_config, replace
from cpgwalk.measures import steps as gait_events
from cpgwalk.sim.statics import winter_effort_floor
from optimize.cocontraction import N_BINS, T_FROM, check, weights_of, with_weights
from optimize.pulses import activation_filter, filtered_pulses, nnls_weights, phase_profile
from optimize.verify import Box

TWO_PI = 2.0 * np.pi
DT = 2.5e-4
STEPS = (0.5, 0.25, 0.1, 0.05)
MODES = ["both", "none"]


def winter_target(cfg, seconds: float = 12.0) -> tuple[np.ndarray, float, float]:
    """(target weights (9, 5), fit r2, heel-contact phase [rad]) for ``cfg``'s own pulses."""
    sim = Simulator(cfg)
    traj = sim.rollout(seconds)
    sel = np.where(traj.t >= T_FROM)[0]
    hc, _ = gait_events(traj, 0)
    hc = hc[hc >= T_FROM]
    ph = np.mod(traj.phi[np.searchsorted(traj.t, hc), 0], TWO_PI)
    phi_hc = math.atan2(np.sin(ph).mean(), np.cos(ph).mean())
    w = winter_effort_floor(sim.P)
    centres = TWO_PI * (np.arange(N_BINS) + 0.5) / N_BINS
    pct = np.mod(centres - phi_hc, TWO_PI) / TWO_PI * 100.0
    grid = np.append(w["pct"], 100.0)
    A = np.stack([np.interp(pct, grid, np.append(w["a"][:, m], w["a"][0, m])) for m in range(9)])
    pos = phase_profile(traj.phi[sel], traj.pos[sel], N_BINS)
    rho, omega = cfg.body.muscles.rho_rad_s, cfg.nervous.omega_rad_s
    T = np.maximum(0.0, A - activation_filter(pos, rho, omega))
    pu = cfg.nervous.pulses
    B = filtered_pulses(np.asarray(pu.start_rad), np.asarray(pu.width_rad), N_BINS, rho, omega)
    W, rss = nnls_weights(T, B)
    return W, 1.0 - rss / float((T ** 2).sum()), phi_hc


def score(meas: dict) -> float:
    """The worst mode's mean RMS against Winter over hip, knee and ankle [rad]."""
    return max(float(np.mean(list(v["rms"].values()))) for v in meas.values())


def summary(meas: dict) -> dict:
    return {m: ({j: round(r, 3) for j, r in v["rms"].items()}, round(v["effort"], 2), round(v["speed_mps"], 3))
            for m, v in meas.items()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config")
    ap.add_argument("rounds", type=int, nargs="?", default=2)
    ap.add_argument("min_speed", type=float, nargs="?", default=1.3, help="lowest accepted speed [m/s]")
    ap.add_argument("--out", type=Path, default=Path("runs/winter_target_probe"))
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    box = Box(speed_mps=(a.min_speed, 1.6), pitch_max_abs_rad=0.3, reset_jump_max_rad=0.05)
    ok, cur, meas = check(load_config(a.config), MODES, 20.0, DT, box, 2)
    best = score(meas)
    print("start", ok, round(best, 4), summary(meas), flush=True)
    kept = 0
    for rnd in range(a.rounds):
        target, r2, phi_hc = winter_target(replace(cur, **{"integrator.dt_s": DT}))
        print(f"round {rnd + 1}: r2 {r2:.3f} phi_hc {phi_hc:.2f}\n W* =", np.round(target, 2).tolist(), flush=True)
        for m in np.argsort(-np.abs(target - weights_of(cur)).sum(axis=1), kind="stable"):
            W0 = weights_of(cur)
            for lam in STEPS:
                W = W0.copy()
                W[m] = (1.0 - lam) * W0[m] + lam * target[m]
                ok, cand, meas = check(with_weights(cur, W), MODES, 20.0, DT, box, 2)
                s = score(meas)
                if ok and s < best - 1e-4:
                    cur, best, kept = cand, s, kept + 1
                    print(f"  kept {MUSCLES[m]} lam {lam}: score {s:.4f}", summary(meas), flush=True)
                    dump_config(cur, a.out / f"step_{kept:02d}.yaml", "winter_target_probe")
                    break
            else:
                fails = "; ".join(f"{md}: {', '.join(v['fails'])}" for md, v in meas.items() if v["fails"])
                print(f"  {MUSCLES[m]}: none ({'ok' if ok else 'fail'}, score {s:.4f}) {fails}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
