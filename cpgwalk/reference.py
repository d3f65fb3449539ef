"""Reference gait data shipped with the package (see ``cpgwalk/data/SOURCES.md``)."""

from __future__ import annotations

import csv
from functools import lru_cache
from importlib import resources

import numpy as np

from .config import MUSCLES


def _read_csv(name: str) -> list[dict[str, str]]:
    with resources.files("cpgwalk.data").joinpath(name).open() as fh:
        return list(csv.DictReader(fh))


@lru_cache(maxsize=None)
def winter_cycle(source: str = "appendixA") -> dict[str, np.ndarray]:
    """Winter's gait cycle on a 0..100 % grid (101 points), in Aoi's sign convention.

    Parameters
    ----------
    source : ``"appendixA"`` (Winter 2009 App. A single trial, ``winter_appendixA_normalized_1pct.csv``) or
        ``"normative"`` (Winter 1991 mean curves, ``winter1991_normative_1pct.csv``)

    Returns
    -------
    dict with ``pct`` (101,), ``hip``, ``knee``, ``ankle`` [rad] (hip flexion +, knee flexion -, ankle
    dorsiflexion +), ``grf_x``, ``grf_y`` [body weights] (+ forward, + up; NaN where unknown).
    """
    name = {"appendixA": "winter_appendixA_normalized_1pct.csv",
            "normative": "winter1991_normative_1pct.csv"}[source]
    rows = _read_csv(name)

    def col(key: str) -> np.ndarray:
        return np.array([float(r[key]) if r[key] not in ("", "nan", "NaN") else np.nan for r in rows])

    out = {"pct": col("pct_gait_cycle"), "hip": col("aoi_hip_rad"), "knee": col("aoi_knee_rad"),
           "ankle": col("aoi_ankle_rad"), "grf_x": col("grf_x_BW"), "grf_y": col("grf_y_BW")}
    for v in out.values():
        v.flags.writeable = False
    return out


@lru_cache(maxsize=None)
def emg_onoff(timing_set: str = "primary") -> dict[str, list[tuple[float, float]]]:
    """EMG on/off bursts (% gait cycle, 0 = heel contact) per Aoi muscle, from Perry (1992).

    A muscle mapped from several Perry muscles (GM, VA) gets the union of their bursts.
    """
    out: dict[str, list[tuple[float, float]]] = {m: [] for m in MUSCLES}
    for r in _read_csv("emg_onoff_perry1992.csv"):
        m = r["aoi_muscle"]
        if m in out and r["timing_set"] == timing_set:
            out[m].append((float(r["on_pct"]), float(r["off_pct"])))
    return out
