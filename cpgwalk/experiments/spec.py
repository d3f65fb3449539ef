"""Parsing of the command-line specs of the robustness experiments (grids, value lists, pushes, bisections).

Grammar
-------
A *value list* is a comma-separated list of items; an item is a number (``2.5``) or an inclusive range
``start:stop:step`` (``0:90:10`` is 0, 10, ..., 90; ``-10:-1:1`` is -10, ..., -1). Values are rounded to 9
decimals, so ``0:1:0.1`` gives exactly 0.0, 0.1, ..., 1.0.

A *spec* is ``key=value list`` pairs separated by ``;`` (``impulse=-10:-1:1,1:10:1; timing=0:90:10``). Each
parser below says which keys it accepts; a wrong key, number, range or value raises :class:`SpecError`
naming the bad part and what is allowed.
"""

from __future__ import annotations

import math
from typing import Iterable

__all__ = ["SpecError", "parse_values", "parse_spec", "parse_pushes", "parse_mode_map"]


class SpecError(ValueError):
    """A command-line spec that cannot be parsed or holds a value that is not allowed."""


def _number(text: str, what: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise SpecError(f"{what}: {text!r} is not a number") from None
    if not math.isfinite(v):
        raise SpecError(f"{what}: {text!r} is not a finite number")
    return v


def parse_values(text: str, what: str = "value list", max_values: int = 100_000) -> tuple[float, ...]:
    """Parse a value list (numbers and inclusive ``start:stop:step`` ranges), in the order given.

    Parameters
    ----------
    text : str
        E.g. ``"0:90:10"`` or ``"-10:-1:1,1:10:1"`` or ``"0.8, 1.7, 3.4"``.
    what : str
        Name used in error messages (e.g. ``"grid impulse"``).

    Returns
    -------
    tuple of float
        Duplicates removed (first occurrence kept).

    Raises
    ------
    SpecError
        For an empty list, a bad number, a zero step, a step pointing away from ``stop``, or too many values.
    """
    items = [s.strip() for s in str(text).split(",")]
    if not any(items):
        raise SpecError(f"{what}: empty; give numbers or ranges start:stop:step, e.g. 0:90:10")
    out: list[float] = []
    for item in items:
        if not item:
            raise SpecError(f"{what}: empty item in {text!r}; items are separated by single commas")
        parts = item.split(":")
        if len(parts) == 1:
            out.append(round(_number(parts[0], what), 9))
            continue
        if len(parts) != 3:
            raise SpecError(f"{what}: range {item!r} must be start:stop:step (three numbers), e.g. 0:90:10")
        a, b, s = (_number(p.strip(), f"{what} range {item!r}") for p in parts)
        if s == 0:
            raise SpecError(f"{what}: range {item!r} has step 0; the step must be non-zero")
        if (b - a) * s < 0:
            raise SpecError(f"{what}: range {item!r} never reaches {b:g} with step {s:g} "
                            f"(use a {'negative' if b < a else 'positive'} step)")
        n = int(math.floor((b - a) / s + 1e-9)) + 1
        if n + len(out) > max_values:
            raise SpecError(f"{what}: {item!r} gives {n} values; at most {max_values} are allowed")
        out.extend(round(a + k * s, 9) for k in range(n))
    seen: set[float] = set()
    uniq = []
    for v in out:
        v = 0.0 if v == 0 else v  # -0.0 -> 0.0
        if v not in seen:
            seen.add(v)
            uniq.append(v)
    return tuple(uniq)


def parse_spec(text: str, allowed: Iterable[str], what: str = "spec", required: Iterable[str] = ()
               ) -> dict[str, str]:
    """Split ``"key=values; key=values"`` into ``{key: values text}``, checking the keys.

    Raises
    ------
    SpecError
        For a part without ``=``, an unknown or repeated key (the allowed keys are listed) or a missing
        required key.
    """
    allowed = tuple(allowed)
    out: dict[str, str] = {}
    parts = [p.strip() for p in str(text).split(";")]
    if not any(parts):
        raise SpecError(f"{what}: empty; expected {'; '.join(k + '=...' for k in allowed)}")
    for part in parts:
        if not part:
            continue
        key, sep, val = part.partition("=")
        key = key.strip()
        if not sep:
            raise SpecError(f"{what}: {part!r} is not key=values; allowed keys are {', '.join(allowed)}")
        if key not in allowed:
            raise SpecError(f"{what}: unknown key {key!r}; allowed keys are {', '.join(allowed)}")
        if key in out:
            raise SpecError(f"{what}: key {key!r} given twice")
        out[key] = val.strip()
    missing = [k for k in required if k not in out]
    if missing:
        raise SpecError(f"{what}: missing key(s) {', '.join(missing)} (allowed keys are {', '.join(allowed)})")
    return out


def parse_mode_map(text: str, modes: Iterable[str], what: str = "--mode-kphi") -> dict[str, float]:
    """``"off=4.0,contact=2.0"`` -> ``{"off": 4.0, "contact": 2.0}`` (modes checked)."""
    modes = tuple(modes)
    out: dict[str, float] = {}
    for item in (s.strip() for s in str(text).split(",")):
        if not item:
            continue
        key, sep, val = item.partition("=")
        key = key.strip()
        if not sep or key not in modes:
            raise SpecError(f"{what}: {item!r} must be MODE=VALUE with MODE one of {', '.join(modes)}")
        out[key] = _number(val.strip(), f"{what} {key}")
    return out


def parse_pushes(text: str, what: str = "--pushes") -> tuple[tuple[float, float], ...]:
    """Parse ``"2@0,-2@15,7@15"`` into ``((impulse Ns, timing %), ...)``.

    Raises
    ------
    SpecError
        For an item that is not ``IMPULSE@TIMING`` or a timing outside [0, 100).
    """
    out = []
    for item in (s.strip() for s in str(text).split(",")):
        if not item:
            continue
        imp, sep, tim = item.partition("@")
        if not sep:
            raise SpecError(f"{what}: {item!r} must be IMPULSE@TIMING (Ns @ % of the gait cycle), e.g. 7@15")
        i = _number(imp.strip(), f"{what} impulse")
        t = _number(tim.strip(), f"{what} timing")
        if not 0.0 <= t < 100.0:
            raise SpecError(f"{what}: timing {t:g} % is outside the allowed range [0, 100) % of the gait cycle")
        out.append((i, t))
    if not out:
        raise SpecError(f"{what}: empty; expected e.g. 2@0,-2@15,7@15,-7@10")
    return tuple(out)
