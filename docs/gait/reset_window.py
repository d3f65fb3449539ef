"""Reset-phase windows of the shipped gaits (``cpgwalk.experiments.window``): how far phi_off / phi_contact can
move from their calibrated values before the gait falls in mode both.

    python docs/gait/reset_window.py tuned tuned_fit tuned_vmax tuned_cocontraction tuned_heel tuned_resets \
        tuned_knee tuned_stiff --out docs/gait/reset_window

writes ``reset_window.json`` (every walk), ``reset_window.txt`` (the table) and ``reset_window.png`` (the
pattern shift of every gait). Each gait walks 20 s at 0.1 ms in mode both from the shipped initial state with
its reset phases as shipped (calibrated, App. A.2) plus the offset; scan +-0.06 rad in steps of 0.01, edges
bisected to 5e-4 rad.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from pathlib import Path

from cpgwalk.config import load_config
from cpgwalk.experiments.window import SHIFTS, WindowSettings, edge_labels, plot_windows, reset_window
from cpgwalk.io import atomic_write_text, json_safe


def table(res: dict) -> list[str]:
    """The text table of :func:`reset_window` results ``{gait: result}`` (also read back from the .json)."""
    lines = ["gait                 shift    lower [rad]  upper [rad]  width [rad]  width [ms]  speed at 0 [m/s]"]
    for name, w in res.items():
        for shift in SHIFTS:
            x = w[shift]
            lo, hi = edge_labels(x)
            at0 = {float(d): r for d, r in x["walks"].items()}[0.0]
            v0 = at0["speed_mps"] if at0["walking"] else float("nan")
            lines.append(f"{name:20s} {shift:8s} {lo:>11s}  {hi:>11s}  {x['width_rad']:11.4f}  "
                         f"{x['width_rad'] * w['cycle_ms_per_rad']:10.2f}  {v0:.3f}")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("configs", nargs="+")
    ap.add_argument("--out", type=Path, required=True, help="path stem of the .json, .txt and .png")
    ap.add_argument("--workers", type=int, default=None)
    a = ap.parse_args()
    s = WindowSettings(mode="both", seconds=20.0, span=0.06, step=0.01, resolution=5e-4, dt=1e-4)
    res = {}
    for name in a.configs:
        res[name] = reset_window(load_config(name), s, SHIFTS, a.workers,
                                 progress=lambda m, n=name: print(n, m, flush=True))
    lines = table(res)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    note = ("mode both, 20 s at 0.1 ms from the shipped initial state; scan +-0.06 rad step 0.01, edges to 5e-4 rad; "
            "'<=' / '>=' mark an edge beyond the scan")
    atomic_write_text(a.out.with_suffix(".txt"), "\n".join([*lines, note]) + "\n")
    atomic_write_text(a.out.with_suffix(".json"), json.dumps(json_safe({"settings": asdict(s), "gaits": res}),
                                                             indent=1))
    plot_windows(res, a.out.with_suffix(".png"), "pattern", "Reset-phase windows, mode both, 0.1 ms: o walked, x fell")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
