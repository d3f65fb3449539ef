"""``python -m optimize.tune CONFIG --out RUN_DIR ...``: the same as ``cpgwalk tune`` (see :mod:`optimize.cli`)."""

from __future__ import annotations

import sys

from .cli import tune_main

if __name__ == "__main__":
    sys.exit(tune_main())
