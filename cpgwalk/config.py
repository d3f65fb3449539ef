"""The one strict configuration loader of cpgwalk.

Every parameter of the model lives once, in a typed, frozen dataclass below, with its unit and allowed range
in the field metadata. YAML files under ``configs/`` are parsed into these classes by :func:`load_config`,
which

* rejects unknown keys (and lists the valid ones),
* rejects wrong types and values outside their allowed range, naming the dotted key, the value and the range,
* resolves a body preset given by path (``body: body/winter_h0918.yaml``, relative to the including file, else
  the shipped preset of that name),
* finds the shipped configs by name from any directory (``load_config("tuned")``, :mod:`cpgwalk.shipped`),
* checks that every delay is a whole number of integration steps.

Nothing is written on error. :func:`dump_config` writes the fully resolved copy (body inline) atomically.

Paper references are to Aoi et al. (2010), Biol. Cybern. 102:373-387 ("the paper").
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import math
import os
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import yaml

from .io import atomic_write_bytes, atomic_write_text, json_safe  # noqa: F401  (re-exported, see cpgwalk.io)

MUSCLES: tuple[str, ...] = ("IL", "GM", "VA", "BFS", "TA", "SO", "RF", "BFL", "GC")
"""Muscle order of one leg (paper Sect. 2.2)."""
N_PULSES = 5
RESET_MODES: tuple[str, ...] = ("none", "off", "contact", "both")
RESETTING_MODES: tuple[str, ...] = RESET_MODES[1:]
"""The phase-reset modes in which resets act (eq. 7): all but none."""


class ConfigError(ValueError):
    """A configuration value is missing, unknown, of the wrong type or out of range."""


def _f(unit: str, lo: float | None = None, hi: float | None = None, *, lo_open: bool = False,
       hi_open: bool = False, doc: str = "", default: Any = dataclasses.MISSING, **extra: Any) -> Any:
    """A float field with unit and range metadata (``extra``: ``kind``, ``periodic``, ``eq`` of the parameter
    registry, :mod:`cpgwalk.params`)."""
    meta = {"unit": unit, "lo": lo, "hi": hi, "lo_open": lo_open, "hi_open": hi_open, "doc": doc, **extra}
    if default is dataclasses.MISSING:
        return field(metadata=meta)
    return field(default=default, metadata=meta)


def _choice(*choices: str, default: Any = dataclasses.MISSING, doc: str = "") -> Any:
    meta = {"choices": choices, "doc": doc}
    if default is dataclasses.MISSING:
        return field(metadata=meta)
    return field(default=default, metadata=meta)


# --------------------------------------------------------------------------------------------- body
@dataclass(frozen=True)
class HatSegment:
    """Head-arms-trunk link. COM position is given in the HAT frame (x forward, y up) from the hip joint."""

    mass_kg: float = _f("kg", 0, lo_open=True)
    inertia_kgm2: float = _f("kg m^2", 0, lo_open=True, doc="about the COM")
    com_x_m: float = _f("m", -1, 1)
    com_y_m: float = _f("m", 0, 2, lo_open=True)


@dataclass(frozen=True)
class LimbSegment:
    """Thigh or shank: a straight link; the COM lies on the link axis, ``com_m`` from the proximal joint."""

    mass_kg: float = _f("kg", 0, lo_open=True)
    inertia_kgm2: float = _f("kg m^2", 0, lo_open=True, doc="about the COM")
    length_m: float = _f("m", 0, 2, lo_open=True)
    com_m: float = _f("m", 0, 2)


@dataclass(frozen=True)
class FootSegment:
    """Foot link; COM in the foot frame (x forward along the sole, y up) from the ankle joint."""

    mass_kg: float = _f("kg", 0, lo_open=True)
    inertia_kgm2: float = _f("kg m^2", 0, lo_open=True)
    com_x_m: float = _f("m", -0.5, 0.5)
    com_y_m: float = _f("m", -0.5, 0.5)


@dataclass(frozen=True)
class Segments:
    source: str
    hat: HatSegment
    thigh: LimbSegment
    shank: LimbSegment
    foot: FootSegment


@dataclass(frozen=True)
class Contact:
    """Four sole points per foot (paper Sect. 2.1), each a linear spring-damper against the ground.

    Points are ``[x, y]`` in the foot frame relative to the ankle (x forward, y up), in the order heel,
    heel_inner, toe_inner, toe. The horizontal spring is anchored at the point's touchdown position; see
    ``cpgwalk/core/contact.py`` for anchoring and slip.
    """

    source: str
    heel_m: tuple[float, float]
    heel_inner_m: tuple[float, float]
    toe_inner_m: tuple[float, float]
    toe_m: tuple[float, float]
    k_vertical_N_per_m: float = _f("N/m", 0, lo_open=True)
    c_vertical_Ns_per_m: float = _f("N s/m", 0)
    k_horizontal_N_per_m: float = _f("N/m", 0, lo_open=True)
    c_horizontal_Ns_per_m: float = _f("N s/m", 0)
    friction_mu: float = field(metadata={"unit": "-", "lo": 0, "lo_open": True, "allow_inf": True,
                                         "doc": "Coulomb limit |Fh| <= mu Fv; .inf disables slip"})


@dataclass(frozen=True)
class JointTriple:
    hip: float = _f("", None, None)
    knee: float = _f("", None, None)
    ankle: float = _f("", None, None)


@dataclass(frozen=True)
class Joints:
    """Joint viscosity and the knee/ankle range-of-motion spring-dampers (paper Sect. 2.1)."""

    source: str
    viscosity_Nms_per_rad: JointTriple
    neutral_rad: JointTriple
    knee_range_rad: tuple[float, float]
    ankle_range_rad: tuple[float, float]
    knee_limit_stiffness_Nm_per_rad: float = _f("N m/rad", 0)
    knee_limit_damping_Nms_per_rad: float = _f("N m s/rad", 0)
    ankle_limit_stiffness_Nm_per_rad: float = _f("N m/rad", 0)
    ankle_limit_damping_Nms_per_rad: float = _f("N m s/rad", 0)


@dataclass(frozen=True)
class Muscle:
    """One Hill-type muscle with constant moment arms (paper eq. 1)."""

    f_max_N: float = _f("N", 0)
    l_opt_m: float = _f("m", 0, lo_open=True, doc="optimal fibre length")
    l_mtu_neutral_m: float = _f("m", 0, lo_open=True, doc="musculotendon length at the neutral posture")
    v_max_lopt_per_s: float = _f("l_opt/s", 0, lo_open=True)
    c_pd_Ns_per_m: float = _f("N s/m", 0, doc="F_PD = c_PD dL/dt (eq. 1); unknown in every source")
    k_pe_N: float = _f("N", 0, doc="F_PE = k_PE (exp(15 (L - Lbar)) - 1) (eq. 1); unknown in every source")
    moment_arm_m: tuple[float, float, float] = field(
        default=(0.0, 0.0, 0.0), metadata={"unit": "m", "doc": "[hip, knee, ankle]; r > 0 shortens as the angle grows"})


@dataclass(frozen=True)
class Muscles:
    source: str
    length_model: str = _choice("fibre", "mtu", doc=(
        "fibre: L and Lbar are fibre lengths with a rigid tendon (Lbar = l_opt); "
        "mtu: L and Lbar are whole musculotendon lengths (Lbar = l_mtu_neutral)"))
    passive_length_unit: str = _choice("m", "normalized", doc=(
        "units of (L - Lbar) inside eq. 1's exp(15 (L - Lbar)): metres, or normalised by Lbar"))
    rho_rad_s: float = _f("rad/s", 0, lo_open=True, doc="activation filter corner, eq. 2")
    IL: Muscle = None  # type: ignore[assignment]
    GM: Muscle = None  # type: ignore[assignment]
    VA: Muscle = None  # type: ignore[assignment]
    BFS: Muscle = None  # type: ignore[assignment]
    TA: Muscle = None  # type: ignore[assignment]
    SO: Muscle = None  # type: ignore[assignment]
    RF: Muscle = None  # type: ignore[assignment]
    BFL: Muscle = None  # type: ignore[assignment]
    GC: Muscle = None  # type: ignore[assignment]

    def get(self, name: str) -> Muscle:
        return getattr(self, name)


@dataclass(frozen=True)
class Body:
    """A body preset: segments, contact, joints and muscles, every group with its source."""

    preset: str
    source: str
    gravity_m_s2: float = _f("m/s^2", 0)
    segments: Segments = None  # type: ignore[assignment]
    contact: Contact = None  # type: ignore[assignment]
    joints: Joints = None  # type: ignore[assignment]
    muscles: Muscles = None  # type: ignore[assignment]


# ------------------------------------------------------------------------------------- nervous system
@dataclass(frozen=True)
class Pulses:
    """The five rectangular pulses CPG_i (eq. 5), Appendix A.1."""

    # the ranges are checked per item by _validate; "item_range" (lo, hi, lo_open, hi_open) is the same range for
    # the parameter registry (cpgwalk.params.NERVOUS_PARAMS)
    start_rad: tuple[float, float, float, float, float] = field(metadata={
        "unit": "rad", "item_range": (0.0, 2 * math.pi, False, True), "kind": "pulse_start", "periodic": True,
        "eq": "eq. 5 (A.1)", "doc": "phi_i^Start, onset phase of pulse i (phi = 0 at heel contact)"})
    width_rad: tuple[float, float, float, float, float] = field(metadata={
        "unit": "rad", "item_range": (0.0, 2 * math.pi, True, True), "kind": "pulse_width", "eq": "eq. 5 (A.1)",
        "doc": "Delta phi_i, width of pulse i"})


@dataclass(frozen=True)
class PhaseReset:
    """Phase resetting at foot-off and foot-contact (eq. 7), Appendix A.2."""

    mode: str = _choice(*RESET_MODES)
    phi_off_rad: float = _f("rad", 0, 2 * math.pi, kind="reset_phase", periodic=True, eq="eq. 7 (A.2)",
                            doc="phi^Off, the phase set at foot off")
    phi_contact_rad: float = _f("rad", 0, 2 * math.pi, kind="reset_phase", periodic=True, eq="eq. 7 (A.2)",
                                doc="phi^Contact, the phase set at foot contact")
    tau_tactile_s: float = _f("s", 0, 1)
    # Not in the paper (our choice, see README "Modelling choices"): which GRF transitions are foot-contact
    # events. The swing toe can brush the ground just after toe-off and the heel can bounce after contact;
    # such transitions are not events of eq. 7 (nor gait events) when they come sooner than these times.
    min_swing_s: float = _f("s", 0, 1, default=0.1, doc=(
        "a foot contact is an event only if the foot was off the ground (since its last foot-off event) this long"))
    min_stance_s: float = _f("s", 0, 1, default=0.1, doc=(
        "a foot-off is an event only if the foot was on the ground (since its last contact event) this long"))


@dataclass(frozen=True)
class Posture:
    """Posture control of trunk pitch (eq. 8) and COM velocity (eq. 9), delayed (eq. 10). Appendix A.3."""

    theta_trunk_ref_rad: float = _f("rad", -1, 1, kind="theta_ref", eq="eq. 8 (A.3)",
                                    doc="reference trunk pitch")
    v_com_ref_m_s: float = _f("m/s", -5, 5, kind="v_ref", eq="eq. 9 (A.3)", doc="reference COM velocity")
    K_trunk_IL: float = _f("1/rad", None, None, kind="K_trunk", eq="eq. 8 (A.3)")
    K_trunk_GM: float = _f("1/rad", None, None, kind="K_trunk", eq="eq. 8 (A.3)")
    D_trunk_IL: float = _f("s/rad", None, None, kind="D_trunk", eq="eq. 8 (A.3)")
    D_trunk_GM: float = _f("s/rad", None, None, kind="D_trunk", eq="eq. 8 (A.3)")
    K_com_TA: float = _f("s/m", None, None, kind="K_com", eq="eq. 9 (A.3)")
    K_com_SO: float = _f("s/m", None, None, kind="K_com", eq="eq. 9 (A.3)")
    delay_s: float = _f("s", 0, 1, doc="tau_Somato + tau_Descend (eq. 10)")
    trunk_enabled: bool = True
    com_enabled: bool = True


@dataclass(frozen=True)
class Support:
    """Body-weight support of the step-1 scaffold (our choice; not in the paper, whose step 1 is described in
    Aoi et al. 2008, which we do not have). Tracking Winter's angles alone has no balance (the model falls in
    under 1 s), so step 1 walks in a harness, like body-weight-supported treadmill training: a lift at the hip
    that only pushes up, a horizontal damper towards the target speed and a pitch spring-damper on the HAT
    (towards the posture reference). The homotopy of step 2 lowers these gains to 0 with the tracking gains.
    All zero (the default) switches it off and the model is exactly the paper's. See ``cpgwalk/core/dynamics.py``.
    """

    damping_x_N_s_m: float = _f("N s/m", 0, 1e5, default=0.0, doc="horizontal damper towards speed_m_s")
    speed_m_s: float = _f("m/s", -5, 5, default=1.3, doc="target forward speed of the hip")
    stiffness_y_N_m: float = _f("N/m", 0, 1e6, default=0.0, doc="lift per metre of hip height below height_m")
    damping_y_N_s_m: float = _f("N s/m", 0, 1e5, default=0.0, doc="vertical damper of the lift")
    height_m: float = _f("m", 0, 3, default=0.9, doc="hip height above which the lift is 0")
    stiffness_pitch_N_m_rad: float = _f("N m/rad", 0, 1e5, default=0.0, doc="HAT pitch spring to the posture reference")
    damping_pitch_N_m_s_rad: float = _f("N m s/rad", 0, 1e5, default=0.0, doc="HAT pitch damper")

    GAINS: ClassVar[tuple[str, ...]] = ("damping_x_N_s_m", "stiffness_y_N_m", "damping_y_N_s_m",
                                        "stiffness_pitch_N_m_rad", "damping_pitch_N_m_s_rad")
    """The gains; the support acts when any of them is non-zero (the targets alone do nothing)."""

    @property
    def active(self) -> bool:
        """Whether the support acts (any gain non-zero)."""
        return any(getattr(self, g) != 0.0 for g in self.GAINS)

    def off(self) -> Support:
        """The same support with every gain 0 (the targets kept)."""
        return dataclasses.replace(self, **{g: 0.0 for g in self.GAINS})


@dataclass(frozen=True)
class Tracking:
    """Muscle-length tracking (paper Sect. 2.4): the scaffold of the paper's two-step parameter search.

    Step 1 sets the activations by PD control of each muscle's length towards the length that Winter's joint
    angles give through the constant moment arms; step 2 adds the CPG and posture commands and lowers these
    gains to zero. The reference is read at each leg's own oscillator phase (phase 0 = heel contact of Winter's
    cycle). Gains are our choice (the paper gives none); 0 (the default) switches tracking off, and the model
    is then exactly the paper's (eq. 1-10). See ``cpgwalk/core/muscles.py``.
    """

    kp_per_m: float = _f("1/m", 0, 1e5, default=0.0, doc="activation per metre of excess muscle length")
    kd_s_per_m: float = _f("s/m", 0, 1e4, default=0.0, doc="activation per m/s of excess lengthening rate")
    stance: str = _choice("trunk", "off", default="trunk", doc=(
        "a stance leg: trunk (its hip term holds the trunk at the posture reference, the knee and ankle track "
        "Winter) or off (no tracking in stance: only the swing leg is shaped)"))
    reference: str = _choice("appendixA", "normative", default="appendixA", doc=(
        "Winter's joint-angle cycle: the App. A trial (Winter 2009) or the 1991 normative means"))
    support: Support = field(default_factory=Support)


@dataclass(frozen=True)
class KPhiByMode:
    """K_phi of eq. 4 per phase-reset mode (App. A.1: 4.0 off only, 2.0 contact only, 1.7 both) [rad/s].

    The paper tuned K_phi per mode for robustness and gives no value for ``none``; all four keys are required.
    """

    none: float = _f("rad/s", 0, 100, doc="K_phi without phase resetting (not in the paper)")
    off: float = _f("rad/s", 0, 100, doc="K_phi with resets at foot off only (App. A.1: 4.0)")
    contact: float = _f("rad/s", 0, 100, doc="K_phi with resets at foot contact only (App. A.1: 2.0)")
    both: float = _f("rad/s", 0, 100, doc="K_phi with resets at foot off and contact (App. A.1: 1.7)")


@dataclass(frozen=True)
class Nervous:
    """All 66 nervous-system parameters of the paper (Sect. 2.4), plus omega and the delays.

    ``K_phi`` is either one number (the same gain in every phase-reset mode) or a :class:`KPhiByMode` mapping
    ``{none, off, contact, both}``; the kernel gets the value of the active ``phase_reset.mode``
    (:attr:`k_phi`, :meth:`k_phi_for`).
    """

    omega_rad_s: float = _f("rad/s", 0, lo_open=True, doc="basic frequency of eq. 4")
    K_phi: float | KPhiByMode = _f("rad/s", 0, 100, kind="K_phi", eq="eq. 4 (A.1)", doc=(
        "interlimb coupling gain of eq. 4: a number, or a mapping {none, off, contact, both} per reset mode"))
    pulses: Pulses = None  # type: ignore[assignment]
    weights: dict[str, tuple[float, float, float, float, float]] = field(
        default=None, metadata={"item_lo": 0.0, "unit": "", "why": "w_mi >= 0, eq. 6", "kind": "weight",
                                "item_range": (0.0, None, False, False), "eq": "eq. 6 (A.1)",
                                "doc": "w_mi >= 0 (eq. 6), columns = pulses 1..5"})
    phase_reset: PhaseReset = None  # type: ignore[assignment]
    posture: Posture = None  # type: ignore[assignment]
    tracking: Tracking = field(default_factory=Tracking)

    @property
    def k_phi_per_mode(self) -> bool:
        """True when ``K_phi`` is a mapping per reset mode (False: one number for every mode)."""
        return isinstance(self.K_phi, KPhiByMode)

    def k_phi_for(self, mode: str) -> float:
        """K_phi [rad/s] in phase-reset ``mode`` (none | off | contact | both)."""
        if mode not in RESET_MODES:
            raise ConfigError(f"phase-reset mode {mode!r}: allowed values are {', '.join(RESET_MODES)}")
        return float(getattr(self.K_phi, mode)) if isinstance(self.K_phi, KPhiByMode) else float(self.K_phi)

    def k_phi_table(self) -> dict[str, float]:
        """``{mode: K_phi}`` for the four modes [rad/s]."""
        return {m: self.k_phi_for(m) for m in RESET_MODES}

    @property
    def k_phi(self) -> float:
        """K_phi [rad/s] of the active ``phase_reset.mode`` (what the kernel gets)."""
        return self.k_phi_for(self.phase_reset.mode)


# ------------------------------------------------------------------------------- integrator, scenario
@dataclass(frozen=True)
class Integrator:
    """Fixed-step integration of body, muscles and oscillators (Sect. 2.1: RK4 at 0.1 ms).

    ``fast_dt_s`` is the step that ``--fast`` (``cpgwalk simulate``, ``tune`` and ``robustness``) integrates
    with instead of ``dt_s``. It is our choice, not the paper's: the largest step of the fidelity study
    (``bench/fidelity.py``, ``docs/fidelity/fidelity.json``) whose Fig. 7 push cells agree with 0.1 ms in at
    least 97 % of the cells (walked or not) and whose gait measures lie within 1 %: 0.25 ms [s] by default; a
    shipped gait sets its own value and says in its comment where it comes from. It changes nothing unless
    ``--fast`` is given.
    """

    method: str = _choice("rk4")
    dt_s: float = _f("s", 0, 0.01, lo_open=True)
    record_dt_s: float = _f("s", 0, 1, lo_open=True, doc="sampling period of the stored trajectory")
    fast_dt_s: float = _f("s", 0, 0.01, lo_open=True, default=2.5e-4, doc=(
        "step of --fast (our choice per gait: a bench/fidelity.py study where the config names one, "
        "docs/fidelity/); delays and record_dt_s must be "
        "whole numbers of it"))


@dataclass(frozen=True)
class Ground:
    """Flat ground, changing to a constant slope at ``slope_start_m`` (paper Sect. 3.3.4)."""

    slope_start_m: float = _f("m", None, None, default=1.0e9)
    slope_deg: float = _f("deg", -30, 30, default=0.0)


@dataclass(frozen=True)
class Push:
    """Horizontal force on the HAT COM over a window (paper Sect. 3.3.1)."""

    force_N: float = _f("N", -5000, 5000, default=0.0)
    start_s: float = _f("s", 0, None, default=0.0)
    duration_s: float = _f("s", 0, None, default=0.0)


@dataclass(frozen=True)
class MassChange:
    """Sudden HAT mass increase at a given time (paper Sect. 3.3.3)."""

    delta_kg: float = _f("kg", -20, 100, default=0.0)
    time_s: float = _f("s", 0, None, default=1.0e9)


@dataclass(frozen=True)
class FallCriterion:
    """The run ends with status ``fell`` when the hip joint's height above the ground drops below
    ``hip_height_m`` or the trunk pitch leaves +-``pitch_rad``."""

    hip_height_m: float = _f("m", 0, 2, default=0.6)
    pitch_rad: float = _f("rad", 0, math.pi, lo_open=True, default=0.8)


@dataclass(frozen=True)
class Scenario:
    duration_s: float = _f("s", 0, None, lo_open=True)
    initial_state: str = field(default="winter_heel_contact", metadata={"doc": (
        "'winter_heel_contact' (built from Winter's angles at right heel contact) or a path to a saved state .npz "
        "(relative to the config file's folder if the file is there, else to the working directory)")})
    initial_speed_m_s: float = _f("m/s", 0, 5, default=1.4)
    initial_trunk_pitch_rad: float = _f("rad", -0.5, 0.5, default=-0.012, doc=(
        "trunk pitch of the Winter initial state; default = the paper's reference -0.012 rad (App. A.3)"))
    ground: Ground = field(default_factory=Ground)
    push: Push = field(default_factory=Push)
    mass: MassChange = field(default_factory=MassChange)
    fall: FallCriterion = field(default_factory=FallCriterion)


@dataclass(frozen=True)
class Config:
    """A whole, resolved cpgwalk configuration."""

    name: str
    body: Body
    nervous: Nervous
    integrator: Integrator
    scenario: Scenario

    # derived quantities are computed, never stored
    def steps(self, seconds: float) -> int:
        return int(round(seconds / self.integrator.dt_s))


# ============================================================================================ loader
def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _fail(path: str, value: Any, allowed: str) -> typing.NoReturn:
    raise ConfigError(f"{path} = {value!r}: {allowed}")


def _check_range(path: str, value: float, meta: dict) -> None:
    lo, hi = meta.get("lo"), meta.get("hi")
    unit = meta.get("unit", "")
    bad = (lo is not None and (value < lo or (meta.get("lo_open") and value == lo))) or (
        hi is not None and (value > hi or (meta.get("hi_open") and value == hi)))
    if isinstance(value, float) and math.isnan(value):
        bad = True
    if bad:
        lb = "(" if (meta.get("lo_open") or lo is None) else "["
        rb = ")" if (meta.get("hi_open") or hi is None) else "]"
        rng = f"{lb}{'-inf' if lo is None else format(lo, 'g')}, {'inf' if hi is None else format(hi, 'g')}{rb}"
        if meta.get("why"):
            unit = f"{unit} ({meta['why']})".strip()
        _fail(path, value, f"allowed range is {rng} {unit}".rstrip())


def _coerce(tp: Any, value: Any, path: str, meta: dict) -> Any:
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):  # float | <dataclass> (K_phi): a number or a mapping
        arms = typing.get_args(tp)
        sections = [a for a in arms if dataclasses.is_dataclass(a)]
        if isinstance(value, dict) and sections:
            for k in value:
                if isinstance(k, bool):  # YAML 1.1 reads an unquoted off / on / no / yes key as a boolean
                    _fail(f"{path}.{k}", value[k], "a key read as a YAML boolean: quote it, e.g. 'off': 4.0")
            return build_dataclass(sections[0], value, path)
        if float in arms and not isinstance(value, (bool, dict)) and isinstance(value, (int, float)):
            return _coerce(float, value, path, meta)
        keys = ", ".join(f.name for s in sections for f in dataclasses.fields(s))
        _fail(path, value, "expected a number" + (f" in {meta['unit']}" if meta.get("unit") else "")
              + (f" or a mapping with the keys {keys}" if keys else ""))
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            _fail(path, value, f"expected a mapping for {_type_name(tp)}")
        return build_dataclass(tp, value, path)
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            _fail(path, value, "expected a number" + (f" in {meta['unit']}" if meta.get("unit") else ""))
        value = float(value)
        _check_range(path, value, meta)
        if math.isinf(value) and not meta.get("allow_inf"):
            _fail(path, value, "must be finite")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            _fail(path, value, "expected true or false")
        return value
    if tp is str:
        if not isinstance(value, str):
            _fail(path, value, "expected a string")
        choices = meta.get("choices")
        if choices and value not in choices:
            _fail(path, value, f"allowed values are {', '.join(choices)}")
        return value
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(value, (list, tuple)) or len(value) != len(args):
            _fail(path, value, f"expected a list of {len(args)} numbers")
        return tuple(_coerce(a, v, f"{path}[{i}]", {**meta, "lo": meta.get("item_lo"), "hi": None})
                     for i, (a, v) in enumerate(zip(args, value, strict=True)))
    if origin is dict:
        _, vt = typing.get_args(tp)
        if not isinstance(value, dict):
            _fail(path, value, "expected a mapping")
        return {str(k): _coerce(vt, v, f"{path}.{k}", meta) for k, v in value.items()}
    raise TypeError(f"unsupported schema type {tp!r} at {path}")  # pragma: no cover


@functools.lru_cache(maxsize=None)
def _hints(cls: type) -> dict:
    return typing.get_type_hints(cls)


def build_dataclass(cls: type, data: dict, path: str = "") -> Any:
    """Strictly build the (nested) dataclass ``cls`` from ``data``; ``path`` prefixes error keys."""
    hints = _hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        where = path or "top level"
        raise ConfigError(f"{where}: unknown key(s) {', '.join(unknown)}; valid keys are {', '.join(fields)}")
    kwargs = {}
    for name, f in fields.items():
        sub = f"{path}.{name}" if path else name
        if name in data:
            kwargs[name] = _coerce(hints[name], data[name], sub, dict(f.metadata))
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise ConfigError(f"{sub}: missing required key ({_type_name(hints[name])})")
        elif f.default is None:
            raise ConfigError(f"{sub}: missing required key")
    return cls(**kwargs)


# --------------------------------------------------------------------------------- cross-field checks
def _validate(cfg: Config) -> None:
    nv = cfg.nervous
    for i, (s, w) in enumerate(zip(nv.pulses.start_rad, nv.pulses.width_rad, strict=True)):
        if not 0.0 <= s < 2 * math.pi:
            _fail(f"nervous.pulses.start_rad[{i}]", s, "allowed range is [0, 2 pi) rad")
        if not 0.0 < w < 2 * math.pi:
            _fail(f"nervous.pulses.width_rad[{i}]", w, "allowed range is (0, 2 pi) rad")
    if set(nv.weights) != set(MUSCLES):
        missing = sorted(set(MUSCLES) - set(nv.weights))
        extra = sorted(set(nv.weights) - set(MUSCLES))
        raise ConfigError(f"nervous.weights: needs exactly the muscles {', '.join(MUSCLES)}"
                          + (f"; missing {', '.join(missing)}" if missing else "")
                          + (f"; unknown {', '.join(extra)}" if extra else ""))
    for m, row in nv.weights.items():
        for i, w in enumerate(row):
            if not w >= 0.0:
                _fail(f"nervous.weights.{m}[{i}]", w, "allowed range is [0, inf) (w_mi >= 0, eq. 6)")
    dt = cfg.integrator.dt_s
    for key, val in (("nervous.phase_reset.tau_tactile_s", nv.phase_reset.tau_tactile_s),
                     ("nervous.posture.delay_s", nv.posture.delay_s),
                     ("integrator.record_dt_s", cfg.integrator.record_dt_s)):
        n = val / dt
        if abs(n - round(n)) > 1e-6 * max(1.0, n):
            _fail(key, val, f"must be a whole number of integration steps (integrator.dt_s = {dt})")
        if key == "integrator.record_dt_s" and round(n) < 1:
            _fail(key, val, f"must be at least one integration step (integrator.dt_s = {dt})")
    m = cfg.body.muscles
    for name in MUSCLES:
        if m.get(name) is None:
            raise ConfigError(f"body.muscles.{name}: missing required key")
    j = cfg.body.joints
    for key, rng in (("body.joints.knee_range_rad", j.knee_range_rad),
                     ("body.joints.ankle_range_rad", j.ankle_range_rad)):
        if not rng[0] < rng[1]:
            _fail(key, list(rng), "must be [lower, upper] with lower < upper")
    if cfg.scenario.duration_s < dt:
        _fail("scenario.duration_s", cfg.scenario.duration_s, f"must be at least one step ({dt} s)")


# --------------------------------------------------------------------------------------- public API
class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # libyaml when present: ~10x faster
    """SafeLoader that also reads YAML 1.2 floats such as ``2.5e4`` and ``1e-4`` as numbers."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+][0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def read_yaml(path: str | os.PathLike) -> dict:
    """Read one YAML mapping: an existing file, else a shipped config name (:func:`cpgwalk.shipped.resolve`).

    Raises
    ------
    ConfigError
        One line naming the file: not found, a folder, unreadable, not text, not valid YAML, not a mapping.
    """
    from . import shipped

    if Path(path).is_dir():
        raise ConfigError(f"{path}: is a folder, not a config file")
    path = shipped.resolve(path)
    try:
        with open(path, encoding="utf-8") as fh:
            data = yaml.load(fh, Loader=_Loader)
    except FileNotFoundError:
        raise ConfigError(f"config file not found: {path}") from None
    except IsADirectoryError:
        raise ConfigError(f"{path}: is a folder, not a config file") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path}: not a text (UTF-8) file, not valid YAML (byte {exc.start})") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot be read ({exc.strerror or type(exc).__name__})") from None
    except yaml.YAMLError as exc:
        msg = " ".join(str(exc).split())
        raise ConfigError(f"{path}: not valid YAML: {msg[:300]}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: top level must be a mapping" + (" (the file is empty)" if data is None else ""))
    return data


_INDEXED = re.compile(r"^(?P<key>[A-Za-z_][A-Za-z0-9_]*)\[(?P<idx>\d+)\]$")


def _set_dotted(data: dict, dotted: str, value: Any) -> None:
    """Set ``a.b.c`` (or ``a.b.c[i]`` for one list element) in ``data``, checking each key against the schema.

    Sections missing from ``data`` are created (so defaults can be overridden field by field)."""
    keys = dotted.split(".")
    node = data
    cls: Any = Config
    for depth, raw in enumerate(keys):
        last = depth == len(keys) - 1
        m = _INDEXED.match(raw)
        k = m.group("key") if m else raw
        where = ".".join(keys[:depth]) or "top level"
        if dataclasses.is_dataclass(cls):
            fields = {f.name: f for f in dataclasses.fields(cls)}
            if k not in fields:
                raise ConfigError(f"override {dotted}: unknown key {k!r} in {where}; valid keys are "
                                  f"{', '.join(fields)}")
            sub = typing.get_type_hints(cls)[k]
        elif typing.get_origin(cls) is dict:
            sub = typing.get_args(cls)[1]
        elif typing.get_origin(cls) in (typing.Union, types.UnionType) and any(
                dataclasses.is_dataclass(a) for a in typing.get_args(cls)):  # K_phi.<mode>
            cls = next(a for a in typing.get_args(cls) if dataclasses.is_dataclass(a))
            fields = {f.name: f for f in dataclasses.fields(cls)}
            if k not in fields:
                raise ConfigError(f"override {dotted}: unknown key {k!r} in {where}; valid keys are "
                                  f"{', '.join(fields)}")
            sub = typing.get_type_hints(cls)[k]
        else:
            raise ConfigError(f"override {dotted}: {where} is not a section")
        if last:
            if m:
                seq = node.get(k)
                i = int(m.group("idx"))
                if not isinstance(seq, list) or i >= len(seq):
                    raise ConfigError(f"override {dotted}: {k} has no element {i}")
                seq[i] = value
            else:
                node[k] = value
            return
        if m:
            raise ConfigError(f"override {dotted}: an index is only allowed on the last key")
        if not isinstance(node.get(k), dict):
            if node.get(k) is not None and not isinstance(node.get(k), dict):
                raise ConfigError(f"override {dotted}: {k} is not a section")
            node[k] = {}
        node = node[k]
        cls = sub


def resolve_dict(source: str | os.PathLike | dict, base_dir: Path | None = None) -> dict:
    """Read a config (path, shipped name or mapping) into a plain dict with the body preset inlined.

    A path that is not a file is looked up among the shipped configs (``tuned``, ``paper``; see
    :mod:`cpgwalk.shipped`); so is a ``body:`` preset that is not found relative to the including file.
    """
    from . import shipped

    if isinstance(source, dict):
        data = copy.deepcopy(source)
        base = base_dir or Path.cwd()
    else:
        if Path(source).is_dir():
            raise ConfigError(f"{source}: is a folder, not a config file")
        path = shipped.resolve(source)
        data = read_yaml(path)
        base = path.parent
    _inline_body(data, base, "the config mapping" if isinstance(source, dict) else str(source))
    if not isinstance(source, dict):
        _state_beside(data, base)
    return data


def _state_beside(data: dict, base: Path) -> None:
    """A relative ``scenario.initial_state`` path that names a file beside the config (in ``base``, its folder)
    becomes that file's absolute path, so that a config and its saved start state travel together; any other value is
    left as it is (``winter_heel_contact``, an absolute path, or a path relative to the working directory)."""
    scen = data.get("scenario")
    spec = scen.get("initial_state") if isinstance(scen, dict) else None
    if isinstance(spec, str) and spec != "winter_heel_contact" and not Path(spec).is_absolute() \
            and (base / spec).is_file():
        scen["initial_state"] = str((base / spec).resolve())  # absolute: it holds wherever the config is dumped


DERIVED_BODY_KEYS = ("preset", "base", "source", "set")


def read_body_preset(path: str | os.PathLike, _seen: tuple[Path, ...] = ()) -> dict:
    """The mapping of a body preset file, a derived preset resolved.

    A derived preset names another preset and changes a few of its values, so that a changed substitute is
    stated once, with its reason, and everything else stays the other preset's::

        preset: winter_h0918_vmax20
        base: winter_h0918.yaml          # relative to this file, else a shipped preset
        source: "..."                    # replaces the base's top-level source
        set:                             # dotted keys inside the body, checked against the schema
          muscles.SO.v_max_lopt_per_s: 20.0

    Raises
    ------
    ConfigError
        Naming the file and the key: unknown keys, a missing base, a cycle of bases, an unknown ``set`` key.
    """
    path = Path(path)
    data = read_yaml(path)
    if "base" not in data:
        return data
    extra = [k for k in data if k not in DERIVED_BODY_KEYS]
    if extra:
        raise ConfigError(f"{path}: a derived body preset (with 'base') holds only {', '.join(DERIVED_BODY_KEYS)}; "
                          f"found {', '.join(map(str, extra))}")
    for key in ("preset", "source", "base"):
        if not isinstance(data.get(key), str) or not data[key].strip():
            raise ConfigError(f"{path}: key {key}: expected a non-empty string, got {data.get(key)!r}")
    sets = data.get("set")
    if not isinstance(sets, dict) or not sets:
        raise ConfigError(f"{path}: key set: expected a mapping of dotted body keys to values, got {sets!r}")
    bpath = _body_preset_path(data["base"], path.parent, f"base of {path}")
    me = path.resolve()
    if bpath.resolve() in (*_seen, me):
        raise ConfigError(f"{path}: key base: {data['base']!r} leads back to {path} (a cycle of bases)")
    wrap = {"body": read_body_preset(bpath, (*_seen, me))}
    wrap["body"]["preset"], wrap["body"]["source"] = data["preset"], data["source"]
    for key, value in sets.items():
        if str(key).split(".")[0] in ("preset", "source"):
            raise ConfigError(f"{path}: set: {key}: give preset and source as top-level keys")
        try:
            _set_dotted(wrap, f"body.{key}", value)
        except ConfigError as exc:
            raise ConfigError(f"{path}: set: {exc}") from exc
    return wrap["body"]


def _body_preset_path(name: str, base: Path, context: str) -> Path:
    """The body preset file ``name`` names: relative to ``base`` (the including file's folder) first, then a shipped
    preset name (``body/winter_h0918``); else one line naming ``context``."""
    from . import shipped

    bpath = (base / name) if not Path(name).is_absolute() else Path(name)
    if bpath.is_file():
        return bpath
    hit = shipped.find(name)
    if hit is None:
        raise ConfigError(shipped.not_found_message(name, "body preset", f"{context}; not at {bpath}",
                                                    prefix="body/"))
    return hit


def _inline_body(data: dict, base: Path, src: str) -> None:
    """Replace a ``body:`` preset path in ``data`` by the preset's mapping (relative to ``base``, else shipped)."""
    body = data.get("body")
    if isinstance(body, str):
        data["body"] = read_body_preset(_body_preset_path(body, base, f"in {src}"))


def config_from_dict(data: dict) -> Config:
    """Build and validate a :class:`Config` from a resolved mapping (body inline)."""
    cfg = build_dataclass(Config, data, "")
    _validate(cfg)
    return cfg


def load_config(source: str | os.PathLike | dict, overrides: dict[str, Any] | None = None,
                base_dir: Path | None = None) -> Config:
    """Load, resolve and validate a configuration.

    Parameters
    ----------
    source : path or dict
        A YAML file (``configs/paper.yaml``), a shipped config name (``"tuned"``, ``"paper"``; see
        :mod:`cpgwalk.shipped`) or an equivalent mapping.
    overrides : dict, optional
        Dotted keys to replace before validation, e.g. ``{"nervous.phase_reset.mode": "none"}``.

    Raises
    ------
    ConfigError
        Naming the key, the value and what is allowed.
    """
    data = resolve_dict(source, base_dir)
    for k, v in (overrides or {}).items():
        _set_dotted(data, k, v)
        if k == "body":  # ``--set body=preset.yaml``: a path given here is relative to the working directory
            _inline_body(data, base_dir or Path.cwd(), f"override body={v!r}")
    return config_from_dict(data)


def to_dict(cfg: Any) -> Any:
    """Plain (YAML-safe) nested dict of a config dataclass."""
    if dataclasses.is_dataclass(cfg):
        return {f.name: to_dict(getattr(cfg, f.name)) for f in dataclasses.fields(cfg)}
    if isinstance(cfg, tuple):
        return [to_dict(v) for v in cfg]
    if isinstance(cfg, dict):
        return {k: to_dict(v) for k, v in cfg.items()}
    return cfg


def replace(cfg: Config, **dotted: Any) -> Config:
    """A validated copy of ``cfg`` with dotted keys replaced (``replace(cfg, **{"nervous.K_phi": 2.0})``)."""
    return load_config(to_dict(cfg), overrides=dotted)


def shipped_body_reference(cfg: Config) -> str | None:
    """``body/<preset>.yaml`` when ``cfg.body`` is exactly the shipped body preset it names (else None)."""
    from . import shipped

    ref = f"body/{cfg.body.preset}.yaml"
    hit = shipped.find(ref)
    if hit is None:
        return None
    try:
        same = build_dataclass(Body, read_body_preset(hit), "body") == cfg.body
    except ConfigError:
        return None
    return ref if same else None


def dump_config(cfg: Config, path: str | os.PathLike, header: str = "", reference_body: bool = False) -> None:
    """Write the resolved config as YAML, atomically: the body inline, or with ``reference_body`` as a reference
    to its shipped preset (``body: body/winter_h0918.yaml``) when it is exactly that preset, so that a shipped
    config cannot silently fork from its preset. Loading either gives the same config."""
    data = to_dict(cfg)
    ref = shipped_body_reference(cfg) if reference_body else None
    if ref is not None:
        data["body"] = ref
    text = yaml.safe_dump(data, sort_keys=False, width=110)
    if header:
        text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text
    atomic_write_text(path, text)


def describe_schema(cls: type = Config, prefix: str = "") -> list[tuple[str, str, str]]:
    """(dotted key, unit, doc) for every leaf of the schema; used by the docs."""
    rows = []
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        key = f"{prefix}{f.name}"
        tp = hints[f.name]
        if dataclasses.is_dataclass(tp):
            rows += describe_schema(tp, key + ".")
        else:
            rows.append((key, f.metadata.get("unit", ""), f.metadata.get("doc", "")))
    return rows
