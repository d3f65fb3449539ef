"""The parameter space of the 66 nervous-system parameters (paper Sect. 2.4) and its CMA encoding.

Parameter names
---------------
Names are the config keys under ``nervous.`` (a leading ``nervous.`` is accepted too); list indices are
0-based as in the YAML lists, so ``weights.SO[1]`` is the paper's w_SO,2 and ``pulses.start_rad[0]`` is
phi_1^Start.

===================================== ==== ============ ====================================================
name                                   n   kind         paper (Appendix A)
===================================== ==== ============ ====================================================
``K_phi``                              1   K_phi        interlimb gain K_phi, eq. 4 (A.1)
``pulses.start_rad[i]``, i = 0..4      5   pulse_start  phi_i^Start, eq. 5 (A.1); periodic
``pulses.width_rad[i]``                5   pulse_width  Delta phi_i, eq. 5 (A.1)
``weights.<M>[i]``, M in IL..GC       45   weight       w_Mi, eq. 6 (A.1)
``phase_reset.phi_off_rad``            1   reset_phase  phi^Off, eq. 7 (A.2); periodic
``phase_reset.phi_contact_rad``        1   reset_phase  phi^Contact, eq. 7 (A.2); periodic
``posture.theta_trunk_ref_rad``        1   theta_ref    reference trunk pitch, eq. 8 (A.3)
``posture.v_com_ref_m_s``              1   v_ref        reference COM velocity, eq. 9 (A.3)
``posture.K_trunk_IL``, ``_GM``        2   K_trunk      eq. 8 (A.3)
``posture.D_trunk_IL``, ``_GM``        2   D_trunk      eq. 8 (A.3)
``posture.K_com_TA``, ``_SO``          2   K_com        eq. 9 (A.3)
===================================== ==== ============ ====================================================

Groups: ``K_phi``, ``pulses`` (= ``pulse_starts`` + ``pulse_widths``), ``weights12`` (the 12 weights the
paper leaves non-zero), ``weights45``, ``reset``, ``posture`` (= ``posture_refs`` + ``posture_gains``), and
``all`` (all 66). The parameter order of a space is always this canonical order, whatever the order of
selection.

Encoding
--------
CMA-ES works on ``u in [0, 1]^n``: ``u_i = (g(v_i) - g(lo_i)) / (g(hi_i) - g(lo_i))`` with ``g`` the identity
(``scale: linear``) or ``ln`` (``scale: log``, needs ``lo > 0``). The bounds ``[0, 1]`` are enforced by pycma's
``BoundTransform`` (so every asked point is feasible and is evaluated as it is); :meth:`ParamSpace.decode`
also clips. The per-parameter initial standard deviation ``step`` (physical units) becomes pycma's
``CMA_stds = step / (g(hi) - g(lo)) / sigma0``. Periodic parameters (phases) may have bounds outside
``[0, 2 pi)``, e.g. ``x0 +- delta``; they are wrapped into ``[0, 2 pi)`` on decoding.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from cpgwalk.config import MUSCLES, Config, ConfigError, config_from_dict, to_dict
from cpgwalk.params import NERVOUS_PARAMS, PARAM_BY_NAME, paper_nonzero_weights, params_of_kind

from .settings import BoundSpec, KindBounds, SpaceSettings

TWO_PI = 2.0 * math.pi

# Everything about the 66 parameters (names, kinds, units, ranges, periodicity, paper values) comes from the
# parameter registry (cpgwalk.params.NERVOUS_PARAMS), itself generated from the config schema.
PAPER_NONZERO_WEIGHTS: tuple[tuple[str, int], ...] = tuple(
    (PARAM_BY_NAME[n].path[1], PARAM_BY_NAME[n].path[2]) for n in paper_nonzero_weights())
"""The 12 weights the paper leaves non-zero (Appendix A.1), (muscle, 0-based pulse index)."""
POSTURE_REFS = tuple(p.path[1] for p in params_of_kind("theta_ref", "v_ref"))
POSTURE_GAINS = tuple(p.path[1] for p in params_of_kind("K_trunk", "D_trunk", "K_com"))


def _kind_limits() -> dict[str, tuple[float | None, float | None, bool, bool, str]]:
    """Physical limits per kind from the registry: (lo, hi, lo_open, hi_open, unit); None = unbounded. A periodic
    kind has none (its bounds may extend beyond [0, 2 pi), e.g. x0 +- delta; its span must be <= 2 pi)."""
    out: dict[str, tuple[float | None, float | None, bool, bool, str]] = {}
    for p in NERVOUS_PARAMS:
        lim = (None, None, False, False, p.unit) if p.periodic else (p.lo, p.hi, p.lo_open, p.hi_open, p.unit)
        if out.setdefault(p.kind, lim) != lim:
            raise AssertionError(f"parameter kind {p.kind}: its parameters have different ranges")  # pragma: no cover
    return out


_LIMITS = _kind_limits()
_PERIODIC = tuple(sorted({p.kind for p in NERVOUS_PARAMS if p.periodic}))


@dataclass(frozen=True)
class ParamDef:
    """One of the 66 parameters: its name, its place in the config and its kind."""

    name: str
    path: tuple[Any, ...]  # keys below cfg.nervous, e.g. ("weights", "SO", 1)
    kind: str

    @property
    def periodic(self) -> bool:
        return self.kind in _PERIODIC


CATALOGUE: tuple[ParamDef, ...] = tuple(ParamDef(p.name, p.path, p.kind) for p in NERVOUS_PARAMS)
BY_NAME: dict[str, ParamDef] = {d.name: d for d in CATALOGUE}
assert len(CATALOGUE) == 66


def _groups() -> dict[str, tuple[str, ...]]:
    names = [d.name for d in CATALOGUE]

    def of(kind: str) -> tuple[str, ...]:
        return tuple(d.name for d in CATALOGUE if d.kind == kind)

    g = {
        "K_phi": ("K_phi",),
        "pulse_starts": of("pulse_start"),
        "pulse_widths": of("pulse_width"),
        "weights12": tuple(f"weights.{m}[{i}]" for m, i in PAPER_NONZERO_WEIGHTS),
        "weights45": of("weight"),
        "reset": of("reset_phase"),
        "posture_refs": tuple(f"posture.{k}" for k in POSTURE_REFS),
        "posture_gains": tuple(f"posture.{k}" for k in POSTURE_GAINS),
        "all": tuple(names),
    }
    g["pulses"] = g["pulse_starts"] + g["pulse_widths"]
    g["posture"] = g["posture_refs"] + g["posture_gains"]
    return g


GROUPS: dict[str, tuple[str, ...]] = _groups()

_NAME_HELP = ("parameters are K_phi, pulses.start_rad[0..4], pulses.width_rad[0..4], "
              f"weights.<{'|'.join(MUSCLES)}>[0..4], phase_reset.phi_off_rad, phase_reset.phi_contact_rad, "
              f"posture.<{'|'.join(POSTURE_REFS + POSTURE_GAINS)}>")


def canonical_name(item: str) -> str:
    """Strip an optional ``nervous.`` prefix and spaces inside brackets."""
    item = re.sub(r"\s+", "", item)
    return item[len("nervous."):] if item.startswith("nervous.") else item


def resolve_names(items: tuple[str, ...] | list[str], where: str = "space.include") -> list[str]:
    """Expand groups and names into parameter names, in canonical order.

    Raises
    ------
    ConfigError
        For an unknown name, listing the groups and the parameter names (and close matches).
    """
    chosen: set[str] = set()
    for raw in items:
        item = canonical_name(raw)
        if item in GROUPS:
            chosen.update(GROUPS[item])
        elif item in BY_NAME:
            chosen.add(item)
        else:
            raise ConfigError(unknown_name_message(raw, where))
    return [d.name for d in CATALOGUE if d.name in chosen]


def unknown_name_message(raw: str, where: str) -> str:
    known = {k.lower(): k for k in list(GROUPS) + list(BY_NAME)}
    close = [known[k] for k in difflib.get_close_matches(canonical_name(raw).lower(), list(known), n=3)]
    hint = f" (did you mean {', '.join(close)}?)" if close else ""
    return (f"{where}: unknown parameter or group {raw!r}{hint}; groups are {', '.join(GROUPS)}; "
            f"{_NAME_HELP}")


def get_value(cfg: Config, d: ParamDef) -> float:
    """The value of ``d`` in ``cfg`` (K_phi: the active reset mode's entry of a per-mode mapping)."""
    return PARAM_BY_NAME[d.name].get(cfg.nervous)


# ------------------------------------------------------------------------------------------- bounds
def _merge(base: BoundSpec, over: BoundSpec) -> BoundSpec:
    """Field-wise override of ``base`` by the set (non-NaN / non-empty) fields of ``over``."""
    lo, hi, delta = base.lo, base.hi, base.delta
    if not math.isnan(over.delta):
        lo, hi, delta = math.nan, math.nan, over.delta
    if not (math.isnan(over.lo) and math.isnan(over.hi)):
        delta = math.nan
        lo = over.lo if not math.isnan(over.lo) else lo
        hi = over.hi if not math.isnan(over.hi) else hi
    return BoundSpec(lo=lo, hi=hi, delta=delta, scale=over.scale or base.scale,
                     step=base.step if math.isnan(over.step) else over.step)


@dataclass(frozen=True)
class Param:
    """A tuned parameter with resolved bounds ``[lo, hi]``, scaling, initial step and start value ``x0``."""

    name: str
    kind: str
    lo: float
    hi: float
    scale: str
    step: float  # NaN: sigma0 * (g(hi) - g(lo))
    x0: float
    periodic: bool

    def g(self, v: np.ndarray | float) -> np.ndarray | float:
        return np.log(v) if self.scale == "log" else v

    @property
    def g_range(self) -> float:
        return float(self.g(self.hi) - self.g(self.lo))


def _limit_text(kind: str) -> str:
    lo, hi, lo_open, hi_open, unit = _LIMITS[kind]
    return (f"{'(' if lo_open else '['}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}"
            f"{')' if hi_open else ']'} {unit}").rstrip()


def _resolve_param(d: ParamDef, spec: BoundSpec, x0: float) -> Param:
    name, kind = d.name, d.kind
    where = f"space bounds of {name}"
    if not math.isnan(spec.delta):
        lo, hi = x0 - spec.delta, x0 + spec.delta
    else:
        lo, hi = spec.lo, spec.hi
        if math.isnan(lo) or math.isnan(hi):
            raise ConfigError(f"{where}: need lo and hi (or delta); got lo = {spec.lo}, hi = {spec.hi}")
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ConfigError(f"{where}: [lo, hi] = [{lo}, {hi}]: need finite lo < hi")
    lim_lo, lim_hi, lo_open, hi_open, _ = _LIMITS[kind]
    if not math.isnan(spec.delta):  # a delta may not push the bounds beyond the physical limits
        lo = lo if lim_lo is None else max(lo, lim_lo + (1e-9 if lo_open else 0.0))
        hi = hi if lim_hi is None else min(hi, lim_hi - (1e-9 if hi_open else 0.0))
    for label, v in (("lo", lo), ("hi", hi)):
        bad = (lim_lo is not None and (v < lim_lo or (lo_open and v == lim_lo))) or \
              (lim_hi is not None and (v > lim_hi or (hi_open and v == lim_hi)))
        if bad:
            raise ConfigError(f"{where}: {label} = {v}: allowed range for {kind} is {_limit_text(kind)}")
    periodic = d.periodic
    if periodic:
        if hi - lo > TWO_PI:
            raise ConfigError(f"{where}: [lo, hi] = [{lo}, {hi}] spans more than 2 pi (periodic phase)")
        x0 = lo + ((x0 - lo) % TWO_PI)  # the representative of x0 in [lo, lo + 2 pi)
    scale = spec.scale or "linear"
    if scale == "log":
        if periodic:
            raise ConfigError(f"{where}: scale log is not allowed for the periodic kind {kind}")
        if lo <= 0.0:
            raise ConfigError(f"{where}: scale log needs lo > 0, got lo = {lo}")
    if not lo - 1e-12 <= x0 <= hi + 1e-12:
        raise ConfigError(f"{where}: the start value {name} = {x0} of the base config lies outside "
                          f"[lo, hi] = [{lo}, {hi}]; widen the bounds or change the config")
    return Param(name=name, kind=kind, lo=float(lo), hi=float(hi), scale=scale, step=float(spec.step),
                 x0=float(min(max(x0, lo), hi)), periodic=periodic)


# -------------------------------------------------------------------------------------------- space
class ParamSpace:
    """The selected parameters of a base config, with encode/decode to CMA's normalised vector.

    Parameters
    ----------
    params : tuple of Param
        Resolved parameters, in canonical order.
    base : Config
        The config every decoded point starts from (all parameters not in the space keep its values).
    """

    def __init__(self, params: tuple[Param, ...], base: Config):
        if not params:
            raise ConfigError("space.include: the parameter space is empty")
        self.params = params
        self.base = base
        self._defs = tuple(BY_NAME[p.name] for p in params)
        self._base_dict = to_dict(base)

    @classmethod
    def from_settings(cls, settings: SpaceSettings, base: Config) -> "ParamSpace":
        """Select and bound parameters as ``settings`` say, starting from the values of ``base``."""
        names = resolve_names(settings.include, "space.include")
        drop = set(resolve_names(settings.exclude, "space.exclude"))
        names = [n for n in names if n not in drop]
        builtin = KindBounds()
        # bounds overrides: groups first (in the order given), then single names
        group_over = [(k, v) for k, v in settings.bounds.items() if canonical_name(k) in GROUPS]
        name_over: dict[str, BoundSpec] = {}
        for k, v in settings.bounds.items():
            c = canonical_name(k)
            if c in GROUPS:
                continue
            if c not in BY_NAME:
                raise ConfigError(unknown_name_message(k, "space.bounds"))
            name_over[c] = v
        params = []
        for n in names:
            d = BY_NAME[n]
            spec = _merge(getattr(builtin, d.kind), getattr(settings.defaults, d.kind))
            for g, over in group_over:
                if n in GROUPS[canonical_name(g)]:
                    spec = _merge(spec, over)
            if n in name_over:
                spec = _merge(spec, name_over[n])
            params.append(_resolve_param(d, spec, get_value(base, d)))
        return cls(tuple(params), base)

    # ------------------------------------------------------------------ properties
    @property
    def n(self) -> int:
        return len(self.params)

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.params]

    @property
    def lower(self) -> np.ndarray:
        return np.array([p.lo for p in self.params])

    @property
    def upper(self) -> np.ndarray:
        return np.array([p.hi for p in self.params])

    @property
    def x0(self) -> np.ndarray:
        """The start point in normalised units (the base config's values)."""
        return self.to_unit(np.array([p.x0 for p in self.params]))

    def cma_stds(self, sigma0: float) -> np.ndarray | None:
        """pycma ``CMA_stds`` from the per-parameter ``step`` (None if no parameter sets one)."""
        if all(math.isnan(p.step) for p in self.params):
            return None
        return np.array([1.0 if math.isnan(p.step) else p.step / p.g_range / sigma0 for p in self.params])

    # ------------------------------------------------------------------ transforms
    def to_unit(self, values: np.ndarray) -> np.ndarray:
        """Physical values (n,) -> normalised u (n,); periodic values are first brought into [lo, lo + 2 pi)."""
        v = np.asarray(values, dtype=float)
        if v.shape != (self.n,):
            raise ValueError(f"expected {self.n} values, got shape {v.shape}")
        u = np.empty(self.n)
        for i, p in enumerate(self.params):
            x = p.lo + ((v[i] - p.lo) % TWO_PI) if p.periodic else v[i]
            u[i] = (p.g(x) - p.g(p.lo)) / p.g_range
        return u

    def to_physical(self, u: np.ndarray) -> np.ndarray:
        """Normalised u (n,) -> physical values (n,), clipped into [lo, hi]; periodic ones wrapped to [0, 2 pi)."""
        u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
        if u.shape != (self.n,):
            raise ValueError(f"expected a vector of {self.n}, got shape {u.shape}")
        out = np.empty(self.n)
        for i, p in enumerate(self.params):
            g = p.g(p.lo) + u[i] * p.g_range
            v = float(np.exp(g)) if p.scale == "log" else float(g)
            v = min(max(v, p.lo), p.hi)
            out[i] = wrap(v) if p.periodic else v
        return out

    def values(self, cfg: Config) -> np.ndarray:
        """The physical values of the space's parameters in ``cfg``."""
        return np.array([get_value(cfg, d) for d in self._defs])

    def encode(self, cfg: Config) -> np.ndarray:
        """``cfg`` -> normalised u. Values outside the bounds are not clipped (u outside [0, 1])."""
        return self.to_unit(self.values(cfg))

    def as_dict(self, u: np.ndarray) -> dict[str, float]:
        """``{name: physical value}`` of the point u."""
        return dict(zip(self.names, (float(v) for v in self.to_physical(u)), strict=True))

    def decode(self, u: np.ndarray) -> Config:
        """The base config with the space's parameters set from u (validated by the core loader)."""
        d = _copy_tree(self._base_dict)
        for de, v in zip(self._defs, self.to_physical(u), strict=True):
            node = d["nervous"]
            for k in de.path[:-1]:
                node = node[k]
            if de.kind == "K_phi" and isinstance(node.get("K_phi"), dict):  # per-mode K_phi: tune the active mode's
                node["K_phi"][d["nervous"]["phase_reset"]["mode"]] = float(v)
                continue
            node[de.path[-1]] = float(v)
        return config_from_dict(d)

    def table(self) -> list[dict[str, Any]]:
        """One row per parameter: name, kind, lo, hi, scale, step, x0 (physical), periodic."""
        return [{"name": p.name, "kind": p.kind, "lo": p.lo, "hi": p.hi, "scale": p.scale,
                 "step": p.step, "x0": p.x0, "periodic": p.periodic} for p in self.params]


def wrap(phase: float) -> float:
    """``phase`` mod 2 pi in [0, 2 pi) (guarding the float round-up of tiny negative phases to 2 pi)."""
    w = phase % TWO_PI
    return 0.0 if w >= TWO_PI else w


def _copy_tree(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _copy_tree(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_copy_tree(v) for v in x]
    return x
