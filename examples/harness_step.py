"""Step 1 of Sect. 2.4 in a harness: what the body-weight support scaffold (``nervous.tracking.support``) shows.

Walks, for 8 s at dt 0.25 ms in a harness of a given strength (1 = a hip lift of 1e4 N/m below 0.92 m with 1e3
N s/m, a horizontal damper of 300 N s/m towards 1.4 m/s and a trunk-pitch spring-damper of 300 N m/rad and
30 N m s/rad; 0 = no harness), and prints how long each walks, its speed, its RMS against Winter App. A, its
effort (sum a^2) and how much the harness carried (mean load in body weights, ``cpgwalk.measures.support_load``):

* ``tracking``: the CPG silent, muscle-length tracking of Winter's angles (``nervous.tracking``, kp 150 1/m);
* ``paper``: the paper's App. A nervous system (``configs/paper.yaml``) in mode both;
* ``paper-balance``: the same with only the horizontal damper (3000 N s/m) and the pitch spring, no lift;
* ``tuned_stiff``: ``configs/tuned_stiff.yaml``, the stiff-knee gait that was the shipped default up to session 8
  (the README's harness figures were measured on it);
* with ``--substitutes``, the paper's nervous system in the harness on changed substitute muscle values:
  ``mtu`` (``body.muscles.length_model: mtu``), ``vmax3`` (v_max x 3), ``fmax2`` (F_max x 2) and both.

    python examples/harness_step.py [--workers 2] [--substitutes]
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES
from cpgwalk.measures import summarize, support_load
from cpgwalk.plots import mean_joint_cycle, rms_vs_winter

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
S = "nervous.tracking.support."


def harness(strength: float, lift: bool = True, damping_x: float = 300.0) -> dict:
    """Config overrides of a harness of relative ``strength``."""
    f = strength
    return {S + "damping_x_N_s_m": damping_x * f, S + "speed_m_s": 1.4,
            S + "stiffness_y_N_m": 1.0e4 * f if lift else 0.0, S + "damping_y_N_s_m": 1.0e3 * f if lift else 0.0,
            S + "height_m": 0.92, S + "stiffness_pitch_N_m_rad": 300.0 * f, S + "damping_pitch_N_m_s_rad": 30.0 * f}


CASES = {
    "tracking": ("paper.yaml", {**{f"nervous.weights.{m}": [0.0] * 5 for m in MUSCLES},
                                "nervous.phase_reset.mode": "none", "nervous.tracking.kp_per_m": 150.0,
                                "nervous.tracking.kd_s_per_m": 15.0}),
    "paper": ("paper.yaml", {}),
    "tuned_stiff": ("tuned_stiff.yaml", {}),
}


def substitutes(name: str) -> dict:
    """Overrides of the substitute muscle values named in ``name`` (mtu, vmax3, fmax2, joined by +)."""
    over: dict = {}
    if "mtu" in name:
        over["body.muscles.length_model"] = "mtu"
    body = load_config(CONFIGS / "paper.yaml").body.muscles
    for m in MUSCLES:
        mm = body.get(m)
        if "vmax3" in name:
            over[f"body.muscles.{m}.v_max_lopt_per_s"] = 3.0 * mm.v_max_lopt_per_s
        if "fmax2" in name:
            over[f"body.muscles.{m}.f_max_N"] = 2.0 * mm.f_max_N
    return over


def walk(args: tuple[str, str, float, bool]) -> dict:
    name, base, strength, lift = args
    over = {**CASES.get(name, CASES["paper"])[1], "integrator.dt_s": 2.5e-4,
            **harness(strength, lift, 300.0 if lift else 3000.0), **substitutes(name)}
    cfg = load_config(CONFIGS / base, over)
    t = Simulator(cfg).rollout(8.0)
    s = summarize(t, 2.0)
    rms = rms_vs_winter(mean_joint_cycle(t, 2.0)) if s["status"] == "walking" else {}
    return {"case": name, "harness": strength, "status": s["status"], "walked": s["time_walked_s"],
            "speed": s["mean_speed_mps"], "effort": s["mean_activation_sq"],
            "rms": "/".join(f"{rms[j]:.2f}" for j in ("hip", "knee", "ankle")) if rms else "-",
            "load": support_load(t, cfg, 2.0)["total_bw"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--substitutes", action="store_true", help="also the paper in the harness on changed muscles")
    a = ap.parse_args()
    jobs = [(n, CASES[n][0], f, True) for n in ("tracking", "paper", "tuned_stiff") for f in (0.0, 1.0)]
    jobs += [("paper-balance", "paper.yaml", 1.0, False)]
    if a.substitutes:
        jobs += [(n, "paper.yaml", 1.0, True) for n in ("mtu", "vmax3", "fmax2", "vmax3+fmax2", "mtu+vmax3+fmax2")]
    print(f"{'case':>15} {'harness':>7} {'status':>8} {'walked s':>8} {'speed':>6} {'sum a^2':>7} "
          f"{'RMS hip/knee/ankle':>18} {'load BW':>7}")
    with ProcessPoolExecutor(a.workers) as ex:
        for r in ex.map(walk, jobs):
            print(f"{r['case']:>15} {r['harness']:7.1f} {r['status']:>8} {r['walked']:8.2f} {r['speed']:6.2f} "
                  f"{r['effort']:7.2f} {r['rms']:>18} {r['load']:7.2f}")


if __name__ == "__main__":
    main()
