"""The set-up of a fair comparison between reset modes (issue 15), run before every experiment.

For every config and every mode the experiments need:

1. **K_phi** (eq. 4): the config's value for that mode (``nervous.K_phi`` is a number or a per-mode mapping;
   App. A.1 gives 4.0 off only, 2.0 contact only, 1.7 both), ``--mode-kphi`` if given, or with ``--kphi tune``
   the most robust value of a K_phi list on a grid (:func:`~cpgwalk.experiments.sweep.tune_kphi`, the paper's
   way, Sect. 3.3.2), ``none`` included;
2. **reset phases** (eq. 7): with ``--reset-phases calibrate`` (default) phi_off / phi_contact are calibrated for
   the gait under test as in App. A.2 (a walk without reset at the mode's K_phi;
   :func:`~cpgwalk.experiments.neutral.calibrate_reset`), with ``config`` they are the config's;
3. **neutrality check**: the warm-up of each mode logs its resets; the mean |phase jump| (the wrapped difference
   between the phase just before a reset and the phase it is reset to) is reported, and a mode whose mean jump
   exceeds 0.05 rad (:data:`~cpgwalk.experiments.neutral.NEUTRAL_JUMP_RAD`) is flagged "not neutral".

Writes ``setup/modes.csv`` (one row per config and mode) and ``setup/summary.json``; every table of the later
experiments carries the same K_phi per mode.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

from .context import ConfigEntry, Context, write_csv, write_summary
from .grid import GridSpec
from .neutral import NEUTRAL_JUMP_RAD

__all__ = ["run_setup", "SETUP_COLUMNS"]

SETUP_COLUMNS = ("config", "mode", "K_phi", "kphi_source", "phi_off_rad", "phi_contact_rad", "reset_phases",
                 "calibration_off_std_rad", "calibration_contact_std_rad", "baseline", "n_resets", "reset_jump_rad",
                 "reset_jump_off_mean_rad", "reset_jump_contact_mean_rad", "neutral", "cycle_s", "speed_mps")


def run_setup(ctx: Context, entries: Sequence[ConfigEntry], modes: Sequence[str], kphi_policy: str = "config",
              kphi_grid: GridSpec | None = None, kphi_values: Sequence[float] = ()) -> dict[str, Any]:
    """Choose K_phi and the reset phases of every (config, mode), check the resets; see the module docstring."""
    folder = ctx.folder("setup")
    summary: dict[str, Any] = {"experiment": "setup", "kphi": kphi_policy, "reset_phases": ctx.reset_phases,
                               "neutral_jump_rad": NEUTRAL_JUMP_RAD, "calibrate_s": ctx.calibrate_s,
                               "calibrate_transient_s": ctx.calibrate_transient_s, "configs": {}}
    if not modes:
        write_summary(folder, summary)
        return summary
    if kphi_policy == "tune":
        from .sweep import tune_kphi

        if kphi_grid is None:
            raise ValueError("--kphi tune needs a grid")
        summary["tune"] = tune_kphi(ctx, entries, kphi_grid, kphi_values, modes)
    ctx.ensure_calibrations([(e, m, None) for e in entries for m in modes])
    groups = [(e, m, ctx.base(e, m)) for e in entries for m in modes]
    bls = ctx.baselines([b for _, _, b in groups])
    rows = []
    for (e, m, base), bl in zip(groups, bls, strict=True):
        k, src = ctx.kphi_of(e, m)
        cal = ctx.calibration(e, m)
        if m == "none":
            phases = "n/a (no reset)"
        elif ctx.reset_phases != "calibrate":
            phases = "config"
        elif cal and cal.get("ok"):
            phases = "calibrated (App. A.2)"
        else:
            phases = f"config (calibration failed: {(cal or {}).get('reason', 'not run')})"
        jump = bl.reset_jump_rad
        neutral = "n/a" if m == "none" else ("n/a (no reset logged)" if not math.isfinite(jump) else
                                            "yes" if jump <= NEUTRAL_JUMP_RAD else "NO")
        pr = base.nervous.phase_reset
        row = {"config": e.label, "mode": m, "K_phi": base.nervous.k_phi, "kphi_source": src,
               "phi_off_rad": pr.phi_off_rad, "phi_contact_rad": pr.phi_contact_rad, "reset_phases": phases,
               "calibration_off_std_rad": (cal or {}).get("off_std_rad"),
               "calibration_contact_std_rad": (cal or {}).get("contact_std_rad"),
               "baseline": "walking" if bl.ok else bl.reason, "n_resets": bl.n_resets, "reset_jump_rad": jump,
               "reset_jump_off_mean_rad": bl.reset_jump_off_mean_rad,
               "reset_jump_contact_mean_rad": bl.reset_jump_contact_mean_rad, "neutral": neutral,
               "cycle_s": bl.cycle_s, "speed_mps": bl.speed_mps}
        rows.append(row)
        summary["configs"].setdefault(e.label, {})[m] = {**row, "K_phi_chosen": k, "calibration": cal,
                                                         "baseline_ok": bl.ok}
    write_csv(folder / "modes.csv", rows, SETUP_COLUMNS)
    bad = [f"{r['config']}/{r['mode']} ({r['reset_jump_rad']:.3f} rad)" for r in rows if r["neutral"] == "NO"]
    if bad:
        ctx.log(f"setup: resets NOT neutral (mean |jump| > {NEUTRAL_JUMP_RAD} rad): {', '.join(bad)}")
    write_summary(folder, summary)
    return summary
