"""A resumable on-disk store of finished cells and baselines.

Cells
-----
:class:`CellCache` is one JSON-lines file (``cells.jsonl`` in the output folder): one line per finished cell,
``{"key": ..., "kind": ..., "result": {...}}``. Each line is appended, flushed and fsynced as soon as its cell
finishes (under an advisory file lock), so an interrupted run loses at most the cells still running. A
re-run reads the file and computes only the keys it does not hold. A torn last line (a crash during the write)
is ignored on reading, and the next append starts on a fresh line.

Keys
----
:func:`cell_key` is the SHA-256 of the canonical JSON of everything a result depends on: the kind of cell,
the physics of the base config (:func:`~cpgwalk.experiments.protocol.physics_dict`: everything but the name and
the duration), the protocol fields that change results, the cell spec, and :func:`code_digest` (the source of
the simulator core and of the cell functions), so a change of the physics never reuses an old result.
Two configs that differ only in name share their cells.

Baselines
---------
:class:`BaselineStore` keeps each warm-up (state at the branching contact, plot tail, steady measures) as
``baselines/<key>.npz``, keyed the same way.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterator

from .protocol import Baseline, load_baseline, save_baseline

try:  # POSIX advisory locks; elsewhere appends are still whole lines in practice
    import fcntl
except ImportError:  # pragma: no cover
    fcntl = None  # type: ignore[assignment]

__all__ = ["CellCache", "BaselineStore", "cell_key", "code_digest", "canonical_json", "PHYSICS_SOURCES"]

_PKG = Path(__file__).resolve().parents[1]

PHYSICS_SOURCES: tuple[str, ...] = ("core/*.py", "sim/*.py", "params.py", "measures.py",
                                    "experiments/protocol.py", "experiments/grid.py",
                                    "experiments/thresholds.py", "experiments/recovery.py", "experiments/neutral.py")
"""Source files (relative to the package) whose content is part of every key."""


def canonical_json(obj: Any) -> str:
    """Sorted-key, compact JSON; NaN/inf written as null; tuples as lists."""
    return json.dumps(_plain(obj), sort_keys=True, separators=(",", ":"), allow_nan=False)


def _plain(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item) and getattr(obj, "shape", None) == ():
        obj = obj.item()  # NumPy scalar
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


@lru_cache(maxsize=1)
def code_digest() -> str:
    """SHA-256 (first 16 hex digits) of the sources in :data:`PHYSICS_SOURCES`."""
    h = hashlib.sha256()
    for pattern in PHYSICS_SOURCES:
        for f in sorted(_PKG.glob(pattern)):
            h.update(str(f.relative_to(_PKG)).encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def without_fast_step(d: dict) -> dict:
    """``d`` (a config as a plain dict) without ``integrator.fast_dt_s``: that value only says which step
    ``--fast`` would choose and changes no result, so keys and hashes made before it existed stay valid."""
    integ = d.get("integrator") if isinstance(d, dict) else None
    if not isinstance(integ, dict) or "fast_dt_s" not in integ:
        return d
    return {**d, "integrator": {k: v for k, v in integ.items() if k != "fast_dt_s"}}


def cell_key(kind: str, physics: dict, protocol: dict, spec: dict) -> str:
    """The cache key of one cell (see the module docstring)."""
    physics = without_fast_step(physics)
    payload = {"kind": kind, "physics": physics, "protocol": protocol, "spec": spec, "code": code_digest()}
    return hashlib.sha256(canonical_json(payload).encode()).hexdigest()


class CellCache:
    """Finished cells of one output folder, keyed by :func:`cell_key`.

    Parameters
    ----------
    path : str or Path
        The JSON-lines file; created (with its folder) on the first :meth:`put`.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        self._data: dict[str, dict] = {}
        self.torn_lines = 0
        self.reload()

    def reload(self) -> None:
        """(Re)read the file; lines that are not complete JSON records are skipped and counted."""
        self._data.clear()
        self.torn_lines = 0
        if not self.path.exists():
            return
        with open(self.path, encoding="utf-8") as fh:
            for line in fh:
                line = line.strip()
                if not line:
                    continue
                try:
                    rec = json.loads(line)
                    key, result = rec["key"], rec["result"]
                except (json.JSONDecodeError, KeyError, TypeError):
                    self.torn_lines += 1
                    continue
                self._data[key] = result

    def __contains__(self, key: str) -> bool:
        return key in self._data

    def __len__(self) -> int:
        return len(self._data)

    def __iter__(self) -> Iterator[str]:
        return iter(self._data)

    def get(self, key: str) -> dict | None:
        r = self._data.get(key)
        return None if r is None else dict(r)

    def put(self, key: str, result: dict, kind: str = "") -> None:
        """Append one finished cell (flushed and fsynced before returning)."""
        line = json.dumps({"key": key, "kind": kind, "result": _plain(result)}, sort_keys=True,
                          allow_nan=False) + "\n"
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.path, "a+b") as fh:
            if fcntl is not None:
                fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
            try:
                fh.seek(0, os.SEEK_END)
                if fh.tell() > 0:  # a torn last line from a crash: start a fresh line
                    fh.seek(-1, os.SEEK_END)
                    if fh.read(1) != b"\n":
                        fh.write(b"\n")
                fh.write(line.encode("utf-8"))
                fh.flush()
                os.fsync(fh.fileno())
            finally:
                if fcntl is not None:
                    fcntl.flock(fh.fileno(), fcntl.LOCK_UN)
        self._data[key] = json.loads(json.dumps(_plain(result)))


class BaselineStore:
    """Warm-up baselines as ``<folder>/<key>.npz`` (see :func:`~cpgwalk.experiments.protocol.save_baseline`)."""

    def __init__(self, folder: str | os.PathLike):
        self.folder = Path(folder)

    def _path(self, key: str) -> Path:
        return self.folder / f"{key[:24]}.npz"

    def get(self, key: str) -> Baseline | None:
        p = self._path(key)
        if not p.exists():
            return None
        try:
            return load_baseline(p)
        except Exception:  # noqa: BLE001 - an unreadable file is recomputed, not trusted
            return None

    def put(self, key: str, baseline: Baseline) -> None:
        save_baseline(baseline, self._path(key))
