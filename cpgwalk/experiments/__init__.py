"""Robustness experiments of Aoi et al. (2010), Sect. 3 (Figs. 6-12), on any parameter set.

Modules (one job each)
----------------------
* :mod:`~cpgwalk.experiments.spec` -- parsing of grids, value lists, pushes and bisection ranges
* :mod:`~cpgwalk.experiments.protocol` -- warm-up to steady walking, the branching state, perturbed configs
* :mod:`~cpgwalk.experiments.cache` -- the resumable cell cache (JSON lines) and the baseline store
* :mod:`~cpgwalk.experiments.runner` -- jobs on a process pool, dask or in-process, with the cache
* :mod:`~cpgwalk.experiments.context` -- what every experiment is given (K_phi and reset phases per mode);
  CSV / summary writing
* :mod:`~cpgwalk.experiments.neutral` -- App. A.2 reset-phase calibration and the phase-jump check
* :mod:`~cpgwalk.experiments.stats` -- binomial intervals, spreads, interval comparisons, grid widening
* :mod:`~cpgwalk.experiments.setup` -- issue 15's set-up before every experiment: K_phi per mode (config or
  tuned), calibrated reset phases, neutrality of the resets
* :mod:`~cpgwalk.experiments.posture` -- Sect. 3.2 / Fig. 6: posture shares (eq. 11) and ablations
* :mod:`~cpgwalk.experiments.grid` -- Fig. 7: perturbation grid and outcome classification
* :mod:`~cpgwalk.experiments.recovery` -- Fig. 8: recovery traces and the convergence measure
* :mod:`~cpgwalk.experiments.sweep` -- Fig. 9: K_phi sweep
* :mod:`~cpgwalk.experiments.thresholds` -- Sect. 3.3.3-3.3.4 / Figs. 10-12: mass and slope bisection
* :mod:`~cpgwalk.experiments.figures`, :mod:`~cpgwalk.experiments.report` -- PNGs and the Markdown report
* :mod:`~cpgwalk.experiments.run`, :mod:`~cpgwalk.experiments.cli` -- ``cpgwalk robustness``

None of these imports gymnasium, cma or stable-baselines3.
"""

from __future__ import annotations

__all__ = ["EXPERIMENTS"]

EXPERIMENTS: tuple[str, ...] = ("posture", "grid", "recovery", "kphi", "thresholds", "report", "all")
"""Experiment names: ``all`` runs the first five and writes the report; ``report`` only rebuilds it."""
