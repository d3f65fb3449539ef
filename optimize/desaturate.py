"""Lower the CPG weights that the clip of eq. 3 hides, without changing the gait:
``python -m optimize.desaturate CONFIG --out FILE``.

The motoneuron input of a muscle is ``u_m = clip(Mov_m + Pos_m, 0, 1)`` (eq. 3) with ``Mov_m = sum_i w_mi
CPG_i(phi)`` (eq. 5-6): a sum of rectangular pulses, so ``Mov_m`` is piecewise constant over the oscillator phase,
with breaks at the pulse edges. Where that sum exceeds 1 over the whole support of pulse i, part of ``w_mi`` is cut
off by the clip at every phase: lowering it changes neither the input nor the gait, nor the effort (sum of a^2),
so a tuner sees no slope along it. This tool lowers each such weight to the smallest value that keeps the sum at
or above ``1 + margin`` over the whole support of its pulse (pulses in order of decreasing weight, one muscle at a
time), for the muscles without posture input (VA, BFS, RF, BFL, GC: ``Pos_m = 0``, eq. 8-10), where the input is
exactly ``Mov_m``. The clipped input is then the same at every phase, and so is the trajectory (tested bit for bit)
as long as no residual input is added (the env's residual action enters the same clip); the drive before the clip
(:func:`cpgwalk.measures.mean_drive_sq`) falls. Weights it lowers to exactly 0 drop out of the env's ``"weights"``
action set (the config's non-zero weights). The muscles with a posture input (IL, GM, TA, SO) saturate too but are
left alone: their input varies with the trunk and COM state, so no weight is hidden at every instant. Our tool, not
the paper's.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from cpgwalk.config import Config, ConfigError, dump_config, load_config, replace

TWO_PI = 2.0 * math.pi
NO_POSTURE: tuple[str, ...] = ("VA", "BFS", "RF", "BFL", "GC")
"""The muscles without posture input (eq. 8-10 give K = D = 0 for them), whose input is exactly Mov_m."""
MARGIN = 1e-6
"""The sum kept above 1 [input units], so that floating-point rounding of the kernel's sum never takes it under."""


def _active(phi: float, start: float, width: float) -> bool:
    """Eq. 5, as the kernel's ``pulse``: ``start <= phi < start + width`` (mod 2 pi)."""
    d = (phi - start) % TWO_PI
    return d < width


def phase_segments(starts, widths) -> list[tuple[bool, ...]]:
    """Which of the 5 pulses are on in each piece of the phase circle between consecutive pulse edges.

    Parameters
    ----------
    starts, widths : (5,) pulse onsets phi_i^Start and widths Delta phi_i [rad] (eq. 5)

    Returns
    -------
    list of (5,) tuples of bool, one per segment (the pulse set is constant inside a segment)
    """
    edges = sorted({s % TWO_PI for s in starts} | {(s + w) % TWO_PI for s, w in zip(starts, widths, strict=True)}
                   | {0.0})
    mids = [(a + b) / 2.0 for a, b in zip(edges, edges[1:] + [TWO_PI], strict=True)]
    return [tuple(_active(m, s, w) for s, w in zip(starts, widths, strict=True)) for m in mids]


def desaturated_weights(cfg: Config, muscles: tuple[str, ...] = NO_POSTURE,
                        margin: float = MARGIN) -> dict[str, list[float]]:
    """The lowered weights (eq. 6) of ``muscles``.

    Each weight, largest first, is lowered by ``min over its pulse's segments of (sum - 1 - margin)`` when that is
    positive (never below 0); a weight whose pulse has any segment with a sum under ``1 + margin`` is unchanged.

    Parameters
    ----------
    cfg : Config
        Its pulses (``nervous.pulses``, rad) and weights (``nervous.weights``, dimensionless, >= 0).
    muscles : tuple of str
        A subset of :data:`NO_POSTURE`.
    margin : float
        The sum kept above 1 (dimensionless input units).

    Returns
    -------
    dict
        {muscle: [w_m1 .. w_m5]} (5 floats, dimensionless) for ``muscles``; the others are not returned.
    """
    unknown = [m for m in muscles if m not in NO_POSTURE]
    if unknown:
        raise ConfigError(f"desaturate: muscles {unknown} have a posture input (eq. 8-10); only {NO_POSTURE} can be "
                          f"desaturated exactly")
    pulses = cfg.nervous.pulses
    seg = phase_segments(pulses.start_rad, pulses.width_rad)
    out = {}
    for m in muscles:
        w = list(cfg.nervous.weights[m])
        for i in sorted(range(5), key=lambda k: -w[k]):
            sums = [sum(w[k] for k in range(5) if on[k]) for on in seg if on[i]]
            excess = min(sums) - 1.0 - margin if sums else 0.0
            if excess > 0.0:
                w[i] = max(0.0, w[i] - excess)
        out[m] = w
    return out


def desaturate(cfg: Config) -> Config:
    """``cfg`` with the hidden weights of the muscles without posture input lowered (see the module doc)."""
    new = desaturated_weights(cfg)
    return replace(cfg, **{"nervous.weights": {**dict(cfg.nervous.weights), **{m: tuple(w) for m, w in new.items()}}})


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m optimize.desaturate", description=__doc__.split("\n\n")[0])
    ap.add_argument("config", help="config file or shipped name")
    ap.add_argument("--out", required=True, type=Path, help="the config to write (YAML)")
    a = ap.parse_args(argv)
    try:
        if a.out.exists() and a.out.is_dir():
            raise ConfigError(f"--out {a.out}: is a folder, expected a file")
        if not a.out.parent.is_dir():
            raise ConfigError(f"--out {a.out}: its folder {a.out.parent} does not exist")
        cfg = load_config(a.config)
        new = desaturate(cfg)
        lines = [f"{a.config} with the weights hidden by the clip of eq. 3 lowered (python -m optimize.desaturate "
                 f"{a.config} --out {a.out}); the gait is unchanged"]
        for m in NO_POSTURE:
            old, now = cfg.nervous.weights[m], new.nervous.weights[m]
            if tuple(old) != tuple(now):
                lines.append(f"  {m}: " + ", ".join(f"{x:.3f}" if x == y else f"{x:.3f} -> {y:.3f}"
                                                    for x, y in zip(old, now, strict=True)))
        dump_config(new, a.out, "\n".join(lines), reference_body=True)
    except (ConfigError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print("\n".join(lines))
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
