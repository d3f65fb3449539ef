"""Phase-reset calibration (paper Sect. 2.4 and Appendix A.2): ``cpgwalk calibrate-reset``.

The functions live in :mod:`cpgwalk.experiments.neutral` (the robustness suite calibrates before comparing
modes, and cpgwalk does not import the tuner); they are re-exported here unchanged.
"""

from __future__ import annotations

from cpgwalk.experiments.neutral import (  # noqa: F401 - re-exported
    LEGS,
    TWO_PI,
    ResetCalibration,
    calibrate_reset,
    calibrated_config,
    calibration_from,
    circular_stats,
    phase_at,
)

if __name__ == "__main__":  # python -m optimize.calibrate (the same as cpgwalk calibrate-reset)
    import sys

    from .cli import calibrate_main

    sys.exit(calibrate_main())
