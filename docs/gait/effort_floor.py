"""What this body needs to walk Winter's gait, and how much of a gait's effort its joint moments need (issue 14's
effort and ankle bounds), by static optimisation (:mod:`cpgwalk.sim.statics`: the least sum of a^2 over the
muscles, 0 <= a <= 1, that produces given net joint moments at given kinematics through eq. 1 and the constant
moment arms; the activation filter of eq. 2 is ignored, so every number is a lower bound).

1. **Winter's gait on this body.** Winter's App. A angles (and the 1991 normative means) with App. A's net joint
   moments (Table A.5), scaled to this body by mass times leg length (``winter_demand``): the least effort
   (2 x the right leg's cycle mean, comparable with ``mean_activation_sq``) and, where the muscles cannot make
   the moment even at full activation, the shortfall. Then the same with labelled substitutes changed (v_max,
   c_PD, F_max, the length model), to show which one limits. Also the knee RMS no gait of this body can go below:
   Winter's knee against its clip to the paper's knee range (-2.8 ... -0.1 rad, Sect. 2.1).
2. **The gait's own moments.** The config walks ``--seconds`` from the shipped initial state in ``--mode``; from
   2 s on (every 5th recorded sample) its net muscle moments ``R^T F`` are produced with the least effort, and that
   floor is set beside the gait's actual sum of a^2, muscle by muscle (right leg): the difference is
   co-contraction (antagonists driven together by the pulses of eq. 5-6).

    python docs/gait/effort_floor.py tuned --figure docs/gait/effort_floor.png > docs/gait/effort_floor.txt
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from cpgwalk import Simulator, load_config
from cpgwalk.config import MUSCLES, ConfigError
from cpgwalk.reference import winter_cycle
from cpgwalk.sim.statics import moment_arms, muscle_force_map, trajectory_effort_floor, winter_effort_floor

T_FROM = 2.0  # s, our choice: after the start transient
STRIDE = 5  # every 5th recorded sample (5 ms at the shipped record step): enough for a mean, 5x faster


def _substitute_variants(cfg) -> list[tuple[str, dict]]:
    mus = cfg.body.muscles

    def each(key: str, f) -> dict:
        return {f"body.muscles.{m}.{key}": f(getattr(mus, m)) for m in MUSCLES}

    return [
        ("as configured", {}),
        ("v_max x 1.5 (all muscles)", each("v_max_lopt_per_s", lambda m: 1.5 * m.v_max_lopt_per_s)),
        ("v_max x 2 (all muscles)", each("v_max_lopt_per_s", lambda m: 2.0 * m.v_max_lopt_per_s)),
        ("c_PD = 0 (no muscle damping)", each("c_pd_Ns_per_m", lambda m: 0.0)),
        ("F_max x 1.5", each("f_max_N", lambda m: 1.5 * m.f_max_N)),
        ("length model mtu", {"body.muscles.length_model": "mtu"}),
    ]


def _shortfall(r: dict) -> tuple[float, str]:
    """Largest moment shortfall [N m] and the % span of the cycle where any joint falls short by > 0.5 N m."""
    bad = np.abs(r["residual"]).max(axis=1) > 0.5
    if not bad.any():
        return 0.0, "-"
    p = r["pct"][bad]
    return float(np.abs(r["residual"]).max()), f"{p.min():.0f}-{p.max():.0f} %"


def strongest_plantarflexion(P: np.ndarray, r: dict) -> np.ndarray:
    """(n,) the most plantarflexing muscle moment about the right ankle [N m] at Winter's kinematics: every
    muscle with a plantarflexing ankle arm (r < 0) at full activation, the others at 0 (their passive force only)."""
    arms = moment_arms(P)
    gain, passive = muscle_force_map(P, r["q"], r["qd"])
    rank = arms[:, 2]
    full = (rank < 0.0).astype(float)
    return (gain[:, :9] * full + passive[:, :9]) @ rank


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("config", nargs="?", default="tuned", help="config file or shipped name (default tuned)")
    ap.add_argument("--mode", default="both", choices=("none", "off", "contact", "both"))
    ap.add_argument("--seconds", type=float, default=12.0, help="walk length [s] (> 2)")
    ap.add_argument("--figure", help="write the push-off figure (PNG) here")
    a = ap.parse_args(argv)
    if not a.seconds > T_FROM:
        ap.error(f"--seconds {a.seconds}: must be above {T_FROM} s")
    try:
        cfg = load_config(a.config, {"nervous.phase_reset.mode": a.mode})
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    sim = Simulator(cfg)
    P = sim.P

    print(f"1. Winter's gait on the body of {a.config} (static optimisation, lower bounds)")
    base = winter_effort_floor(P)
    print(f"   moments scaled by {base['scale']:.3f} (mass x leg length); Winter's knee or ankle clipped to the "
          f"paper's range in {100 * base['clipped']:.0f} % of the samples")
    print("   body                          source      least effort (18 muscles)  largest shortfall  where")
    curves = []
    for label, over in _substitute_variants(cfg):
        Pv = Simulator(load_config(a.config, {"nervous.phase_reset.mode": a.mode, **over})).P
        for source in ("appendixA", "normative"):
            r = base if (not over and source == "appendixA") else winter_effort_floor(Pv, source=source)
            short, where = _shortfall(r)
            print(f"   {label:30s}{source:12s}{r['effort']:14.2f}{short:22.1f} N m  {where}")
            if source == "appendixA" and label in ("as configured", "v_max x 2 (all muscles)"):
                curves.append((label, strongest_plantarflexion(Pv, r)))
    need = base["moments"][:, 2] - base["joint_torque"][:, 2]
    i = int(np.argmax(np.abs(base["residual"][:, 2])))
    print(f"   the push-off: at {base['pct'][i]:.0f} % Winter's ankle needs {need[i]:.1f} N m from the muscles, "
          f"the strongest plantarflexion there is {curves[0][1][i]:.1f} N m (ankle rate "
          f"{base['qd'][i, 5]:.2f} rad/s)")
    lo, hi = cfg.body.joints.knee_range_rad
    for source in ("appendixA", "normative"):
        k = np.asarray(winter_cycle(source)["knee"][:-1])
        print(f"   knee RMS floor ({source}): Winter's knee against its clip to [{lo:g}, {hi:g}] rad: "
              f"{np.sqrt(np.mean((k - np.clip(k, lo, hi)) ** 2)):.3f} rad")

    traj = sim.rollout(a.seconds)
    sel = np.where(traj.t >= T_FROM)[0][::STRIDE]
    f = trajectory_effort_floor(P, traj.q[sel], traj.qd[sel], traj.force[sel])
    act = traj.act[sel]
    print(f"\n2. {a.config}, mode {a.mode}, {a.seconds:g} s ({traj.status}), {len(sel)} samples from {T_FROM:g} s")
    print(f"   effort (mean sum of a^2, 18 muscles) {np.mean((act ** 2).sum(axis=1)):.2f}; the least effort for the "
          f"same joint moments {f['effort'].mean():.2f} (largest moment residual "
          f"{np.abs(f['residual']).max():.1e} N m)")
    print("   right leg  mean a^2 of the gait  least for its moments  difference (co-contraction)")
    for m, name in enumerate(MUSCLES):
        g2, f2 = np.mean(act[:, m] ** 2), np.mean(f["a"][:, m] ** 2)
        print(f"   {name:9s}{g2:14.3f}{f2:22.3f}{g2 - f2:20.3f}")

    if a.figure:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        from cpgwalk.plots import save_figure

        fig = Figure(figsize=(10, 3.8), dpi=110, layout="constrained")
        FigureCanvasAgg(fig)
        ax1, ax2 = fig.subplots(1, 2)
        pct = base["pct"]
        ax1.plot(pct, need, color="k", lw=2, label="needed (Winter, scaled)")
        for (label, c), col in zip(curves, ("tab:red", "tab:blue"), strict=True):
            ax1.plot(pct, c, color=col, label=f"strongest possible, {label}")
        ax1.fill_between(pct, need, curves[0][1], where=need < curves[0][1], color="tab:red", alpha=0.3,
                         label="shortfall, as configured")
        ax1.set(xlabel="% of Winter's cycle (right heel contact = 0)", ylabel="ankle muscle moment [N m]",
                title="Push-off: the ankle moment Winter's gait needs", xlim=(0, 100))
        ax1.axhline(0, color="0.7", lw=0.8)
        ax1.set_ylim(top=160.0)  # room for the legend
        ax1.legend(fontsize=7, loc="upper right")
        x = np.arange(len(MUSCLES))
        w = 0.27
        ax2.bar(x - w, [np.mean(act[:, m] ** 2) for m in range(9)], w, label=f"{a.config} ({a.mode})",
                color="tab:gray")
        ax2.bar(x, [np.mean(f["a"][:, m] ** 2) for m in range(9)], w, label="least for the same moments",
                color="tab:green")
        ax2.bar(x + w, [np.mean(base["a"][:, m] ** 2) for m in range(9)], w,
                label="least for Winter's gait" + (" (push-off short)" if _shortfall(base)[0] > 0.5 else ""),
                color="tab:orange")
        ax2.set_xticks(x, MUSCLES)
        ax2.set(ylabel="mean a^2 (right leg)", title="Effort per muscle: the gait against its floor")
        ax2.legend(fontsize=7)
        save_figure(fig, a.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
