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


MARKERS = ("rib_cage", "hip", "knee", "fibula", "ankle", "heel", "mt5", "toe")
"""Winter's App. A markers, right side (Fig. A.1): rib cage, greater trochanter, lateral femoral epicondyle, head of
fibula, lateral malleolus, heel, 5th metatarsal head, toe."""


@lru_cache(maxsize=None)
def winter_frames() -> dict[str, np.ndarray]:
    """Winter's App. A trial frame by frame (``winter_appendixA_joint_angles_106frames.csv``): each numeric column
    (106,) in the file's own units (``frame``, ``time_s``, ``pct_stride_from_HCR28``, Table A.4's angles in deg
    and rad, Table A.3's segment angles in deg, ...; the ``event`` column is left out)."""
    rows = _read_csv("winter_appendixA_joint_angles_106frames.csv")
    out = {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "event"}
    for v in out.values():
        v.flags.writeable = False
    return out


@lru_cache(maxsize=None)
def winter_markers() -> dict[str, np.ndarray]:
    """Winter's App. A smoothed marker positions (``winter_appendixA_markers_smoothed_wn35b.csv``): for each of
    :data:`MARKERS` a (106, 2) array of (x forward, y up) [m], one row per frame."""
    rows = _read_csv("winter_appendixA_markers_smoothed_wn35b.csv")
    out = {m: np.array([[float(r[f"{m}_x_m"]), float(r[f"{m}_y_m"])] for r in rows]) for m in MARKERS}
    for v in out.values():
        v.flags.writeable = False
    return out


def even_harmonics(x: np.ndarray) -> np.ndarray:
    """The mean and the even harmonics of one periodic cycle sampled on a closed grid.

    A left-right symmetric gait repeats every half cycle in any quantity the mirror leaves alone (the trunk's
    pitch, the hip's height), so such a quantity has only even harmonics of the stride frequency; the odd ones
    belong to one side.

    Parameters
    ----------
    x : (n + 1,) samples at 0, 1/n, ..., 1 of the cycle, n even. ``x[-1]`` is the closing point: it is not
        used (a measured cycle need not close exactly; Winter's hip misses by 0.009 rad) and gets ``x[0]``'s part.

    Returns
    -------
    (n + 1,) the part of ``x`` made of its mean and harmonics 2, 4, 6, ... (Fourier series of ``x[:-1]``).
    """
    x = np.asarray(x, float)
    if x.ndim != 1 or len(x) < 3 or (len(x) - 1) % 2:
        raise ValueError(f"even_harmonics needs a 1-D closed cycle with an even number of intervals, got shape "
                         f"{x.shape}")
    n = len(x) - 1
    c = np.fft.rfft(x[:-1])
    c[1::2] = 0.0
    y = np.fft.irfft(c, n)
    return np.append(y, y[0])


@lru_cache(maxsize=None)
def winter_segments() -> dict[str, np.ndarray]:
    """Winter's App. A thigh and trunk segment angles over the right leg's cycle, on the 1 % grid (101 points).

    Winter's hip angle (Table A.4) is the thigh's segment angle minus the trunk's ("half HAT", Table A.3(d),
    the line from the greater trochanter marker to the rib-cage marker). That trunk line swings with the right
    thigh (amplitude about 8 deg at the stride frequency, 1.5 deg at the step frequency): a right-side motion
    that no left-right symmetric model's trunk can make (:func:`even_harmonics`). ``hip_symmetric_trunk`` is
    the hip angle such a model would have with Winter's right thigh and the symmetric part of Winter's trunk
    motion (our construction, for analysis; issue 14's bounds stay against ``winter_cycle()["hip"]``).

    Returns
    -------
    dict with ``pct`` (101,) [%] and, each (101,) [rad], Aoi's convention (angle from the vertical,
    anticlockwise +, seen with progression to the right):
    ``thigh`` (Table A.3(c) minus 90 deg; flexion +), ``trunk`` (Table A.3(d) minus 90 deg; leaning back +),
    ``trunk_even`` (:func:`even_harmonics` of ``trunk`` less its drift: the trial's trunk line ends the cycle
    0.026 rad above where it began, and that is taken out first as a straight line that is 0 at mid-cycle, our
    choice, so that the even part is a smooth periodic curve with the trunk line's mean) and
    ``hip_symmetric_trunk`` (``thigh - trunk_even``).
    Sampled at the normalized file's ``frame_equiv`` (frame 28 + 0.69 per %) by linear interpolation of the
    106-frame table, as that file's angles were (``shared/reference/gait/README.md``).
    """
    frames = winter_frames()
    norm = _read_csv("winter_appendixA_normalized_1pct.csv")
    at = np.array([float(r["frame_equiv"]) for r in norm])

    def seg(key: str) -> np.ndarray:
        return np.deg2rad(np.interp(at, frames["frame"], frames[key]) - 90.0)

    out = {"pct": np.array([float(r["pct_gait_cycle"]) for r in norm]),
           "thigh": seg("thigh_segment_deg_A3c"), "trunk": seg("half_HAT_segment_deg_A3d")}
    # the trial's cycle does not close: take out a straight line through 0 at mid-cycle (the mean stays)
    drift = (out["trunk"][-1] - out["trunk"][0]) * (out["pct"] / 100.0 - 0.5)
    out["trunk_even"] = even_harmonics(out["trunk"] - drift)
    out["hip_symmetric_trunk"] = out["thigh"] - out["trunk_even"]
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


WINTER_APPENDIX_A_MASS_KG = 56.7
"""Body mass of Winter's App. A subject [kg] (Winter Fig. A.1, as read by the 1755/migera note, which checks it
against Table A.6's potential energies; ``shared/reference/gait/README.md`` Sect. 1)."""


@lru_cache(maxsize=None)
def winter_moments() -> dict[str, np.ndarray]:
    """Winter's App. A net joint moments of the right leg over one cycle (Table A.5, every third frame).

    Winter's signs are the model's joint-coordinate signs (Sect. 2.1: a link turning anticlockwise relative to its
    proximal link, seen with progression to the right, increases the angle): the moment on the thigh is + for
    flexion, the one on the leg + for knee extension, the one on the foot + for dorsiflexion.

    Returns
    -------
    dict with ``pct`` (24,) % of the cycle from right heel contact and ``hip``, ``knee``, ``ankle`` (24,) [N m]
    for Winter's 56.7 kg subject (:data:`WINTER_APPENDIX_A_MASS_KG`).
    """
    rows = [r for r in _read_csv("winter_appendixA_grf_moments_sparse.csv") if r["moment_hip_on_thigh_Nm"]]
    out = {"pct": np.array([float(r["pct_stride_from_HCR28"]) for r in rows]),
           "hip": np.array([float(r["moment_hip_on_thigh_Nm"]) for r in rows]),
           "knee": np.array([float(r["moment_knee_on_leg_Nm"]) for r in rows]),
           "ankle": np.array([float(r["moment_ankle_on_foot_Nm"]) for r in rows])}
    for v in out.values():
        v.flags.writeable = False
    return out


@lru_cache(maxsize=None)
def winter_leg_length_m() -> float:
    """Thigh plus shank length of Winter's App. A subject [m]: the medians over the 106 frames of the distances
    hip -> knee and knee -> ankle marker (:func:`winter_markers`)."""
    m = winter_markers()
    hip, knee, ankle = m["hip"], m["knee"], m["ankle"]
    return float(np.median(np.linalg.norm(hip - knee, axis=1)) + np.median(np.linalg.norm(knee - ankle, axis=1)))
