"""Summaries of a tuning run's candidates from its ``evals.csv`` (or ``evals.csv.gz``), as the README quotes them:
how many walked the whole tuning walk, the range of each measure over the walking candidates and over the ``--top``
lowest-cost ones, and the lowest-cost candidate's measures (the tuning walk: 12 s at 0.25 ms for these runs).

    python docs/tuning/candidates.py docs/tuning/pipeline_heel/speed/evals.csv.gz [--top 50]
"""

from __future__ import annotations

import argparse
import csv
import gzip
import sys
from pathlib import Path

MEASURES = ("m_effort", "m_drive", "m_speed_mps", "m_rms_hip_rad", "m_rms_knee_rad", "m_rms_ankle_rad",
            "m_heel_midstance_m", "m_reset_jump_rad")


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("evals", type=Path, help="evals.csv or evals.csv.gz of a cpgwalk tune run")
    ap.add_argument("--top", type=int, default=50, help="how many lowest-cost walking candidates to summarise")
    a = ap.parse_args(argv)
    if not a.evals.is_file():
        print(f"error: {a.evals}: no such file", file=sys.stderr)
        return 2
    opener = gzip.open if a.evals.suffix == ".gz" else open
    with opener(a.evals, "rt") as f:
        rows = list(csv.DictReader(f))
    walking = sorted((r for r in rows if r["status"] == "walking"), key=lambda r: float(r["cost"]))
    print(f"{a.evals}: {len(walking)} of {len(rows)} candidates walked")
    if not walking:
        return 0
    for label, sel in (("walking", walking), (f"{min(a.top, len(walking))} lowest-cost walking", walking[:a.top])):
        cols = [m for m in MEASURES if m in sel[0] and sel[0][m] not in ("", "nan")]
        print(f"  {label}: " + ", ".join(
            f"{m[2:]} {min(float(r[m]) for r in sel):.3f}-{max(float(r[m]) for r in sel):.3f}" for m in cols))
    b = walking[0]
    print(f"  lowest cost {float(b['cost']):.2f} (generation {b['generation']}, index {b['index']}): "
          + ", ".join(f"{m[2:]} {float(b[m]):.3f}" for m in MEASURES if m in b and b[m] not in ("", "nan")))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
