"""The tuning-config schema (``configs/tune.yaml``) and its strict loader.

A tuning config has four sections:

``space``
    which of the 66 nervous-system parameters CMA-ES may change, and their bounds and scaling
    (see :mod:`optimize.space`).
``objective``
    rollout length, transient, and the named, weighted cost terms (see :mod:`optimize.objective`),
    plus the push set of the optional robustness term.
``cma``
    the initial step size ``sigma0`` (in normalised units) and extra, checked pycma options.
``run``
    defaults for the command line (generations, popsize, seed, integration step, retries, plotting).

Everything is parsed by the core's strict loader :func:`cpgwalk.config.build_dataclass` (unknown keys are
rejected and the valid ones listed; numbers are range-checked). Three field kinds the core loader does not
know -- integers, lists of strings and raw pycma option mappings -- are validated here first and marked with
``metadata["kind"]``.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import hashlib
import json
import math
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cpgwalk.config import ConfigError, Push, build_dataclass, read_yaml, to_dict

NAN = math.nan
DEFAULT_TUNE_CONFIG = Path("configs/tune.yaml")


def _num(unit: str = "", lo: float | None = None, hi: float | None = None, *, lo_open: bool = False,
         hi_open: bool = False, default: Any = NAN, doc: str = "") -> Any:
    """A float field with the range metadata understood by :func:`cpgwalk.config.build_dataclass`."""
    return field(default=default, metadata={"unit": unit, "lo": lo, "hi": hi, "lo_open": lo_open,
                                            "hi_open": hi_open, "doc": doc})


def _int(lo: int, hi: int | None = None, *, default: int, doc: str = "") -> Any:
    return field(default=default, metadata={"kind": "int", "lo": lo, "hi": hi, "doc": doc})


def _choice(*choices: str, default: str, doc: str = "") -> Any:
    return field(default=default, metadata={"choices": choices, "doc": doc})


# ------------------------------------------------------------------------------------------ space
@dataclass(frozen=True)
class BoundSpec:
    """Bounds and scaling of one parameter (or a kind or group of them).

    Give either ``lo`` and ``hi`` (absolute, in the parameter's unit) or ``delta`` (the half-width of
    ``[x0 - delta, x0 + delta]`` around the start value). Unset fields (NaN) are inherited, field by field,
    from the less specific level: built-in kind default < ``space.defaults.<kind>`` < ``space.bounds.<group>``
    < ``space.bounds.<name>``. Setting ``delta`` at a level clears inherited ``lo``/``hi`` and vice versa.
    """

    lo: float = _num(doc="lower bound")
    hi: float = _num(doc="upper bound")
    delta: float = _num(lo=0.0, lo_open=True, doc="half-width around the start value (instead of lo/hi)")
    scale: str = _choice("", "linear", "log", default="",
                         doc="linear: u = (v - lo)/(hi - lo); log: the same in ln v (needs lo > 0)")
    step: float = _num(lo=0.0, lo_open=True, doc=(
        "initial CMA standard deviation in the parameter's unit (ln units for log scale); "
        "default sigma0 * (hi - lo)"))


def _bound(**kw: Any) -> Any:
    return field(default_factory=lambda: BoundSpec(**kw))


@dataclass(frozen=True)
class KindBounds:
    """Default bounds per parameter kind (paper Appendix A values lie inside all of them)."""

    K_phi: BoundSpec = _bound(lo=0.0, hi=8.0, scale="linear")
    pulse_start: BoundSpec = _bound(delta=0.5, scale="linear")
    pulse_width: BoundSpec = _bound(lo=0.2, hi=2.5, scale="linear")
    weight: BoundSpec = _bound(lo=0.0, hi=2.0, scale="linear")
    reset_phase: BoundSpec = _bound(delta=0.8, scale="linear")
    theta_ref: BoundSpec = _bound(lo=-0.2, hi=0.2, scale="linear")
    v_ref: BoundSpec = _bound(lo=0.8, hi=2.0, scale="linear")
    K_trunk: BoundSpec = _bound(lo=-5.0, hi=5.0, scale="linear")
    D_trunk: BoundSpec = _bound(lo=-1.5, hi=1.5, scale="linear")
    K_com: BoundSpec = _bound(lo=-2.0, hi=2.0, scale="linear")


@dataclass(frozen=True)
class SpaceSettings:
    """Which parameters are tuned (groups or names, see :mod:`optimize.space`) and their bounds."""

    include: tuple[str, ...] = field(default=("weights12", "posture_gains"), metadata={"kind": "strlist"})
    exclude: tuple[str, ...] = field(default=(), metadata={"kind": "strlist"})
    defaults: KindBounds = field(default_factory=KindBounds)
    bounds: dict[str, BoundSpec] = field(default_factory=dict)


# -------------------------------------------------------------------------------------- objective
@dataclass(frozen=True)
class Term:
    """One cost term: ``weight * value`` with ``0 <= value <= cap`` (see :mod:`optimize.objective`)."""

    weight: float = _num(lo=0.0, default=0.0)
    target: float = _num(default=0.0, doc="target value (speed, cycle, pitch)")
    tol: float = _num(lo=0.0, lo_open=True, default=1.0, doc="deviation that costs 1 (value = (dev/tol)^2)")
    cap: float = _num(lo=0.0, lo_open=True, default=25.0, doc="largest value; also used when undefined")


def _term(**kw: Any) -> Any:
    return field(default_factory=lambda: Term(**kw))


@dataclass(frozen=True)
class Terms:
    """The named cost terms. ``survive``, ``fall``, ``progress`` and ``robustness`` lie in [0, 1]."""

    survive: Term = _term(weight=100.0, cap=1.0)
    fall: Term = _term(weight=20.0, cap=1.0)
    progress: Term = _term(weight=0.0, target=1.4, cap=1.0)
    speed: Term = _term(weight=10.0, target=1.4, tol=0.1)
    cycle: Term = _term(weight=10.0, target=1.0, tol=0.05)
    pitch: Term = _term(weight=5.0, target=0.0, tol=0.05)
    effort: Term = _term(weight=0.0, target=0.0, tol=1.0)
    robustness: Term = _term(weight=0.0, cap=1.0)
    kinematics: Term = _term(weight=0.0, target=0.0, tol=0.1)
    reset_neutrality: Term = _term(weight=0.0, target=0.0, tol=0.05)
    assist: Term = _term(weight=0.0, target=0.0, tol=0.05)
    phase_spread: Term = _term(weight=0.0, target=0.0, tol=0.1)
    heel: Term = _term(weight=0.0, target=0.0, tol=0.02)
    drive: Term = _term(weight=0.0, target=0.0, tol=1.0)  # our choice: the effort term's shape (input units^2)


@dataclass(frozen=True)
class JointWeights:
    """Weights of hip, knee and ankle in the ``kinematics`` term's mean RMS error (our choice; all 1: the plain
    mean). Raising one steers the search towards Winter's curve at that joint."""

    hip: float = _num(lo=0.0, default=1.0)
    knee: float = _num(lo=0.0, default=1.0)
    ankle: float = _num(lo=0.0, default=1.0)


@dataclass(frozen=True)
class ObjectiveSettings:
    """Rollout and cost definition. The evaluation is a pure function of (config, these settings)."""

    seconds: float = _num("s", 0.0, lo_open=True, default=8.0, doc="rollout length T")
    transient_s: float = _num("s", 0.0, default=2.0, doc="gait measures use t >= transient_s")
    fallen_terms: str = _choice("cap", "measured", default="cap", doc=(
        "gait terms of a run that fell: cap (their maximum, so only the time survived ranks fallen runs) "
        "or measured (computed on the part walked)"))
    terms: Terms = field(default_factory=Terms)
    kinematics_joints: JointWeights = field(default_factory=JointWeights)
    kinematics_legs: str = _choice("right", "both", default="right", doc=(
        "legs of the kinematics term's RMS: right (as every recorded run) or both (their mean; a gait that limps "
        "cannot then pass on one leg, session 19)"))
    also_mode: str = _choice("", "none", "off", "contact", "both", default="", doc=(
        "if set, every candidate is also evaluated with this phase-reset mode and the term values of the two "
        "runs are averaged (a candidate counts as walking only if both runs walk)"))
    calibrate_resets: bool = field(default=False, metadata={"doc": (
        "with also_mode none (or the config's mode none): run the reset-free walk first, set phi_off / "
        "phi_contact to its App. A.2 calibration (optimize.calibrate), then run the reset mode with them, so "
        "that every candidate is judged with neutral resets")})
    calibrated_modes: tuple[str, ...] = field(default=(), metadata={"kind": "strlist", "doc": (
        "with calibrate_resets: the reset modes walked with the calibrated phases (default: the config's mode); "
        "the costs of the reset-free walk and of every listed mode are averaged")})
    phase_offsets: tuple[float, ...] = field(default=(), metadata={"kind": "floatlist", "lo": -0.5, "hi": 0.5,
                                                                   "unit": "rad", "doc": (
        "with calibrate_resets: every calibrated reset mode is also walked with both reset phases shifted by each "
        "of these offsets (cpgwalk.experiments.window, shift 'pattern'; our choice), and those runs' costs are "
        "averaged in too, so that a candidate whose resetting gait exists only in a narrow window of reset phases "
        "costs more; (): off")})
    unassisted_weight: float = _num("", 0.0, 1.0, default=0.0, doc=(
        "with the step-1 support on (nervous.tracking.support): also walk every candidate without it and "
        "weight that run's term values by this (the supported run's by 1 - this), so that the homotopy of "
        "Sect. 2.4 rewards patterns that keep walking when the scaffold goes; 0: off"))
    resets_on_s: float = _num("s", 0.0, default=0.0, doc=(
        "every rollout with phase resetting walks without it (same K_phi) until this time and then switches the "
        "config's mode on (cpgwalk.experiments.neutral.walk_with_resets_on, the robustness protocol's resets_on_s; "
        "our choice): resets judged from the reset-free gait, not from the start transient; 0: resets from t = 0"))
    push_seconds: float = _num("s", 0.0, default=0.0, doc="rollout length of push runs; 0: same as seconds")
    pushes: dict[str, Push] = field(default_factory=lambda: {
        "forward_small": Push(force_N=100.0, start_s=4.0, duration_s=0.1),
        "backward_small": Push(force_N=-100.0, start_s=4.0, duration_s=0.1)})


# -------------------------------------------------------------------------------------- cma / run
@dataclass(frozen=True)
class CMASettings:
    sigma0: float = _num("normalised", 0.0, 1.0, lo_open=True, default=0.2, doc=(
        "initial step size in the normalised space u in [0, 1]^n"))
    options: dict = field(default_factory=lambda: {"tolflatfitness": 10}, metadata={"kind": "raw", "doc": (
        "extra pycma options, checked against cma.CMAOptions()")})


@dataclass(frozen=True)
class RunSettings:
    """Defaults for the command line; the command-line options override them."""

    generations: int = _int(1, default=100)
    popsize: int = _int(0, default=0, doc="0: pycma's default 4 + 3 ln n")
    seed: int = _int(0, default=1)
    dt_s: float = _num("s", 0.0, 0.01, default=0.0, doc="integration step for tuning; 0: the config's")
    retries: int = _int(0, 5, default=2, doc="re-submissions of an evaluation whose worker failed")
    plot_every: int = _int(0, default=10, doc="convergence plot every k generations (0: only at the end)")
    stop_on_cma_termination: bool = True


@dataclass(frozen=True)
class TuneSettings:
    space: SpaceSettings = field(default_factory=SpaceSettings)
    objective: ObjectiveSettings = field(default_factory=ObjectiveSettings)
    cma: CMASettings = field(default_factory=CMASettings)
    run: RunSettings = field(default_factory=RunSettings)


# ------------------------------------------------------------------------------------------ loader
def _special(kind: str, value: Any, path: str, meta: dict) -> Any:
    if kind == "int":
        if isinstance(value, bool) or not (isinstance(value, int) or (isinstance(value, float)
                                                                       and value.is_integer())):
            raise ConfigError(f"{path} = {value!r}: expected an integer")
        value = int(value)
        lo, hi = meta.get("lo"), meta.get("hi")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise ConfigError(f"{path} = {value!r}: allowed range is [{lo}, {'inf' if hi is None else hi}]")
        return value
    if kind == "strlist":
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            raise ConfigError(f"{path} = {value!r}: expected a list of names")
        return tuple(value)
    if kind == "floatlist":
        if not isinstance(value, (list, tuple)) or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value):
            raise ConfigError(f"{path} = {value!r}: expected a list of numbers")
        lo, hi = meta.get("lo"), meta.get("hi")
        bad = [v for v in value if (lo is not None and v < lo) or (hi is not None and v > hi)]
        if bad:
            raise ConfigError(f"{path} = {value!r}: {bad[0]!r} is outside the allowed range [{lo}, {hi}]")
        return tuple(float(v) for v in value)
    if kind == "raw":
        if not isinstance(value, dict):
            raise ConfigError(f"{path} = {value!r}: expected a mapping")
        return dict(value)
    raise TypeError(kind)  # pragma: no cover


def build_settings(cls: type, data: Any, path: str = "") -> Any:
    """Strictly build ``cls`` from ``data``: :func:`cpgwalk.config.build_dataclass` plus int/list fields."""
    if not isinstance(data, dict):
        raise ConfigError(f"{path or 'top level'} = {data!r}: expected a mapping")
    hints = typing.get_type_hints(cls)
    plain = dict(data)
    special: dict[str, Any] = {}
    for f in dataclasses.fields(cls):
        if f.name not in plain:
            continue
        sub = f"{path}.{f.name}" if path else f.name
        kind = f.metadata.get("kind")
        if kind:
            special[f.name] = _special(kind, plain.pop(f.name), sub, dict(f.metadata))
        elif dataclasses.is_dataclass(hints[f.name]) and _needs_special(hints[f.name]):
            special[f.name] = build_settings(hints[f.name], plain.pop(f.name), sub)
    obj = build_dataclass(cls, plain, path)
    return dataclasses.replace(obj, **special) if special else obj


def _needs_special(cls: type) -> bool:
    hints = typing.get_type_hints(cls)
    return any(f.metadata.get("kind") or (dataclasses.is_dataclass(hints[f.name]) and _needs_special(hints[f.name]))
               for f in dataclasses.fields(cls))


def _set_dotted(data: dict, dotted: str, value: Any) -> None:
    node = data
    keys = dotted.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise ConfigError(f"tuning override {dotted}: {k} is not a section")
    node[keys[-1]] = value


def load_settings(source: str | Path | dict | None = None, overrides: dict[str, Any] | None = None) -> TuneSettings:
    """Load a tuning config (path, mapping or None for all defaults) with optional dotted overrides.

    Raises
    ------
    ConfigError
        Naming the key, the value and what is allowed.
    """
    if source is None:
        data: dict = {}
    elif isinstance(source, dict):
        data = copy.deepcopy(source)
    else:
        data = read_yaml(Path(source))
    for k, v in (overrides or {}).items():
        _set_dotted(data, k, v)
    settings = build_settings(TuneSettings, data)
    check_cma_options(settings.cma.options)
    o = settings.objective
    if o.phase_offsets and not (o.calibrate_resets and o.also_mode == "none"):
        raise ConfigError(f"objective.phase_offsets = {list(o.phase_offsets)!r}: needs objective.calibrate_resets "
                          f"true and objective.also_mode none (the offsets shift the calibrated phases)")
    return settings


# pycma options owned by the runner (set from the space, the seed and the command line)
RESERVED_CMA_OPTIONS = ("bounds", "BoundaryHandler", "CMA_stds", "popsize", "randn", "seed", "verbose",
                        "verb_disp", "verb_log", "verb_filenameprefix", "verb_append", "verb_plot",
                        "signals_filename", "maxiter")


def check_cma_options(options: dict) -> None:
    """Reject unknown pycma options (pycma itself only warns) and those the runner sets itself."""
    if not options:
        return
    import cma

    valid = set(cma.CMAOptions().keys())
    for key in options:
        if key in RESERVED_CMA_OPTIONS:
            raise ConfigError(f"cma.options.{key}: set by the tuner (from --popsize, --seed, the space); "
                              f"remove it from the tuning config")
        if key not in valid:
            close = difflib.get_close_matches(key, sorted(valid), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise ConfigError(f"cma.options.{key}: not a pycma option{hint} (see cma.CMAOptions())")


def settings_hash(settings: TuneSettings) -> str:
    """SHA-256 of everything that changes the optimisation (space, objective, cma; not the run defaults)."""
    d = to_dict(settings)
    d.pop("run")
    return hashlib.sha256(json.dumps(d, sort_keys=True, default=repr).encode()).hexdigest()


def settings_to_dict(settings: TuneSettings) -> dict:
    """Plain nested dict of the resolved settings, unset (NaN) fields left out: what ``tune.yaml`` holds."""

    def drop_unset(x: Any) -> Any:
        if isinstance(x, dict):
            return {k: drop_unset(v) for k, v in x.items() if not (isinstance(v, float) and math.isnan(v))}
        return x

    return drop_unset(to_dict(settings))


def settings_to_yaml(settings: TuneSettings) -> str:
    """The resolved settings as YAML that :func:`load_settings` reads back."""
    import yaml

    return yaml.safe_dump(settings_to_dict(settings), sort_keys=False, width=110)
