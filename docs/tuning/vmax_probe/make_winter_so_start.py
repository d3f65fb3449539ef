"""Probe (session 12, not shipped): the Winter-SO start, ``winter_so_start.yaml``.

The session-11 default (``tuned_cocontraction``; ``tuned`` when this ran) with SO's and GC's v_max at ``VMAX`` and
its pulses and weights replaced by a fit (:func:`optimize.pulses.fit_pulses`, seed 1) to the least-effort
activations of Winter's gait on that body (:func:`cpgwalk.sim.statics.winter_effort_floor`), the pulses placed at
the gait's own mean right heel-contact phase (12 s walk, contacts from 2 s). Posture gains, K_phi and resets stay.

    python docs/tuning/vmax_probe/make_winter_so_start.py 20 docs/tuning/vmax_probe/winter_so_start.yaml
"""

from __future__ import annotations

import math
import sys

import numpy as np

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES, dump_config, replace
from cpgwalk.measures import steps as gait_events
from cpgwalk.sim.statics import winter_effort_floor
from optimize.pulses import fit_pulses

BASE = "tuned_cocontraction"


def main(vmax: float, out: str) -> int:
    traj = Simulator(load_config(BASE)).rollout(12.0)
    hc, _ = gait_events(traj, 0)
    ph = np.mod(traj.phi[np.searchsorted(traj.t, hc[hc >= 2.0]), 0], 2 * np.pi)
    phi_hc = math.atan2(np.sin(ph).mean(), np.cos(ph).mean())
    cfg = load_config(BASE, {f"body.muscles.{m}.v_max_lopt_per_s": vmax for m in ("SO", "GC")})
    w = winter_effort_floor(Simulator(cfg).P)
    f = fit_pulses(w["a"].T, cfg.body.muscles.rho_rad_s, cfg.nervous.omega_rad_s, seed=1, max_evals=3000)
    print(f"heel-contact phase {phi_hc:.3f} rad, fit r2 {f.r2:.3f}")
    starts = [float(np.mod(s + phi_hc, 2 * np.pi)) for s in f.start_rad]
    c = replace(cfg, **{"nervous.pulses.start_rad": starts, "nervous.pulses.width_rad": list(f.width_rad),
                        **{f"nervous.weights.{m}": list(f.weights[m]) for m in MUSCLES}})
    dump_config(c, out, f"Winter-SO start (probe): pulses and weights fitted (r2 {f.r2:.3f}) to the least-effort "
                f"activations of Winter's App. A gait on this body, SO/GC v_max {vmax:g}, heel contact at phase "
                f"{phi_hc:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(float(sys.argv[1]), sys.argv[2]))
