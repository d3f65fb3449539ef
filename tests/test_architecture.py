"""The layering (issue 13, docs/architecture.md) where import-linter does not look: scripts outside the packages.

``lint-imports`` (run by .ci/run; contracts in ``pyproject.toml``) checks the packages ``cpgwalk`` and
``optimize``. The benchmark and example scripts (``bench/``, ``examples/``, ``docs/**.py``) are not packages, so
this test reads them: no client imports the kernel (``cpgwalk.core``, its layout included); only the core, the
Simulator (``cpgwalk/sim``) and the compile step (``cpgwalk/params.py``) do.
"""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
ALLOWED = ("cpgwalk/core/", "cpgwalk/sim/", "cpgwalk/params.py")
KERNEL_IMPORT = re.compile(r"^\s*(from\s+(cpgwalk\.core|\.+core)\b|import\s+cpgwalk\.core\b"
                           r"|from\s+(cpgwalk|\.+)\s+import\s+(.*,\s*)?core\b)", re.M)


def kernel_importers(root: Path = REPO) -> list[str]:
    out = []
    for sub in ("cpgwalk", "optimize", "bench", "examples", "docs"):
        for f in sorted((root / sub).rglob("*.py")):
            rel = f.relative_to(root).as_posix()
            if not rel.startswith(ALLOWED) and KERNEL_IMPORT.search(f.read_text()):
                out.append(rel)
    return out


def test_no_client_imports_the_kernel():
    assert kernel_importers() == []


def test_the_check_sees_every_import_form(tmp_path):
    forms = ["from cpgwalk.core import layout as L", "from cpgwalk.core.layout import NQ", "import cpgwalk.core.layout",
             "    from ..core import layout as L", "from .core.contact import ground_height", "from . import core",
             "from cpgwalk import config, core"]
    for i, line in enumerate(forms):
        d = tmp_path / str(i) / "bench"
        d.mkdir(parents=True)
        (d / "x.py").write_text(f"import numpy\n{line}\n")
        assert kernel_importers(tmp_path / str(i)) == ["bench/x.py"], line
    ok = tmp_path / "ok" / "bench"
    ok.mkdir(parents=True)
    (ok / "x.py").write_text("from cpgwalk.sim import model\n# from cpgwalk.core import layout (a comment)\n"
                             '"""mentions cpgwalk.core.layout in prose"""\n')
    assert kernel_importers(tmp_path / "ok") == []


def test_the_env_task_holds_no_renderer():
    """The env class is the task; drawing lives in cpgwalk/envs/renderer.py (issue 13)."""
    task = (REPO / "cpgwalk" / "envs" / "walk.py").read_text()
    assert "import matplotlib" not in task and "from matplotlib" not in task and "draw_stick" not in task
    assert "class Renderer" in (REPO / "cpgwalk" / "envs" / "renderer.py").read_text()
