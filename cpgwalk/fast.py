"""The fast integration mode (``--fast``, issue 9): integrate at ``integrator.fast_dt_s`` instead of ``dt_s``.

``integrator.fast_dt_s`` (default 0.25 ms) is our choice, taken from the fidelity study ``bench/fidelity.py``
(committed output ``docs/fidelity/fidelity.json`` and ``.png``): the largest step whose Fig. 7 push cells agree
with the paper's 0.1 ms in >= 97 % of the cells (walked or not: 98.7 % of 150 cells at 0.25 ms; the full
outcome class, which also separates early from late falls, agrees in 94.7 %, and no step above 0.1 ms reaches
97 % on that reading) and whose gait measures (speed, cycle, stance, RMS vs Winter) lie within 1 % (0.08 %).
``cpgwalk simulate --fast`` simply runs at that step; ``cpgwalk tune --fast`` searches at it and re-evaluates
its best candidates at 0.1 ms; ``cpgwalk robustness --fast`` runs the suite at it and re-runs the headline
cells and thresholds at 0.1 ms. Every output records :func:`fast_info`.
"""

from __future__ import annotations

import os
from typing import Any

from .config import Config, ConfigError, load_config

__all__ = ["REFERENCE_DT_S", "SOURCE", "fast_overrides", "fast_info"]

REFERENCE_DT_S = 1e-4
"""The paper's integration step (Sect. 2.1), against which the fast step is confirmed [s]."""
SOURCE = ("the config's own value, our choice per gait: a bench/fidelity.py study where the config's comment names "
          "one (docs/fidelity/), else the tuning step")
"""Where the fast step comes from. Each shipped config says which in the comment on its ``fast_dt_s``; a run
with ``--fast`` is confirmed at 0.1 ms either way (``cpgwalk robustness --fast``, ``cpgwalk tune --fast``)."""


def fast_overrides(config: str | os.PathLike | dict, overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """``overrides`` plus ``integrator.dt_s`` = the config's ``integrator.fast_dt_s``, checked.

    Parameters
    ----------
    config : a config path, shipped name or mapping (as :func:`cpgwalk.config.load_config` takes)
    overrides : the other dotted overrides (``--set``); must not set ``integrator.dt_s``

    Returns
    -------
    dict
        The overrides to load the config at its fast step with.

    Raises
    ------
    ConfigError
        When ``overrides`` already sets ``integrator.dt_s`` (the two exclude each other) or the config is not
        valid at the fast step (e.g. a delay that is not a whole number of fast steps); the message names it.
    """
    over = dict(overrides or {})
    if "integrator.dt_s" in over:
        raise ConfigError(f"--fast and --set integrator.dt_s={over['integrator.dt_s']} exclude each other (--fast "
                          f"uses integrator.fast_dt_s; set that instead)")
    cfg = load_config(config, over)
    over["integrator.dt_s"] = cfg.integrator.fast_dt_s
    try:
        load_config(config, over)
    except ConfigError as exc:
        raise ConfigError(f"--fast (integrator.fast_dt_s = {cfg.integrator.fast_dt_s:g} s): {exc}") from None
    return over


def fast_info(cfg: Config, fast: bool) -> dict[str, Any]:
    """What every output records about the integration step: ``fast`` (bool), ``dt_s`` (the step used),
    ``fast_dt_s``, ``reference_dt_s`` (0.1 ms) and ``source`` of the fast step [s]."""
    return {"fast": bool(fast), "dt_s": cfg.integrator.dt_s, "fast_dt_s": cfg.integrator.fast_dt_s,
            "reference_dt_s": REFERENCE_DT_S, "source": SOURCE}
