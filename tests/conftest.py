"""Shared test helpers."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

_PROBE = """
import importlib, importlib.abc, json, sys
BLOCKED = {blocked!r}
class _Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ImportError(f"blocked by the test: {{name}}")
        return None
sys.meta_path.insert(0, _Block())
for m in {modules!r}:
    importlib.import_module(m)
print(json.dumps(sorted(sys.modules)))
"""


def loaded_modules(modules: list[str], blocked: tuple[str, ...] = ()) -> set[str]:
    """The modules a fresh interpreter holds after importing ``modules``, with ``blocked`` top-level packages
    made unimportable (an import of one of them raises ImportError, so a module that needs it fails loudly)."""
    code = _PROBE.format(blocked=set(blocked), modules=list(modules))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert out.returncode == 0, out.stderr[-2000:]
    return set(json.loads(out.stdout))


@pytest.fixture
def import_probe():
    return loaded_modules
