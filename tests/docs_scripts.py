"""Test helper: load a script of ``docs/gait/`` as a module, so that its functions and ``main`` can be tested
(tests/test_statics.py, tests/test_symmetry.py). pytest puts this folder on ``sys.path``, as for ``faults``."""

from __future__ import annotations

import importlib.util
from pathlib import Path

DOCS_GAIT = Path(__file__).resolve().parents[1] / "docs" / "gait"


def docs_module(name: str):
    """``docs/gait/<name>.py``, imported."""
    spec = importlib.util.spec_from_file_location(name, DOCS_GAIT / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
