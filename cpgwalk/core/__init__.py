"""The compiled core: every function here is numba-jitted and runs without Python per integration step.

numba's on-disk cache (``cache=True``) only checks the source file of each function, not the modules it
inlines from. So that a change in, say, ``muscles.py`` can never leave a stale copy inlined in the cached
``integrator.run``, the cache of this package is dropped whenever any core source file changes (checked by
content hash at import).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path


def _invalidate_stale_cache() -> None:
    here = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for src in sorted(here.glob("*.py")):
        digest.update(src.name.encode())
        digest.update(src.read_bytes())
    stamp = here / "__pycache__" / "cpgwalk_core_sources.sha256"
    current = digest.hexdigest()
    try:
        if stamp.read_text() == current:
            return
    except OSError:
        pass
    try:
        stamp.parent.mkdir(exist_ok=True)
        for f in stamp.parent.glob("*.nb[ic]"):
            try:
                f.unlink()
            except OSError:
                pass
        tmp = stamp.with_name(f".{stamp.name}.{os.getpid()}")
        tmp.write_text(current)
        os.replace(tmp, stamp)
    except OSError:  # read-only install: numba falls back to its user-wide cache dir
        pass


_invalidate_stale_cache()
