"""The one io module: atomic file writes and strict JSON (every file cpgwalk writes goes through here).

An atomic write goes to a temporary file in the target's folder, is flushed and fsynced, gets the usual
permissions (``0666 & ~umask``; ``mkstemp`` would leave 0600) and is renamed over the target: a reader never
sees a partial file, and an interrupted write leaves the old file (or none) and no temporary file.

* :func:`atomic_file` -- a context manager giving a binary file handle (``fig.savefig``, ``np.savez``).
* :func:`atomic_path` -- a context manager giving a temporary path with the target's suffix, for writers that
  need a file name (imageio).
* :func:`atomic_write_bytes`, :func:`atomic_write_text`, :func:`write_json`.
* :func:`json_safe` -- NaN/inf as ``null``, NumPy scalars and arrays as Python values (strict JSON).

This module imports nothing of cpgwalk (it sits below the config loader).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any, BinaryIO, Iterator

__all__ = ["atomic_file", "atomic_path", "atomic_write_bytes", "atomic_write_text", "deferred_interrupts", "json_safe",
           "write_json"]


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` (same suffix); on success it is fsynced and renamed to ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


@contextlib.contextmanager
def atomic_file(path: str | os.PathLike) -> Iterator[BinaryIO]:
    """Yield a binary file handle; on success the file is flushed, fsynced and renamed to ``path``."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        yield fh
        fh.flush()
        os.fsync(fh.fileno())


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically."""
    with atomic_file(path) as fh:
        fh.write(data)


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    atomic_write_bytes(path, text.encode())


@contextlib.contextmanager
def deferred_interrupts() -> Iterator[None]:
    """Hold Ctrl-C and ``kill PID`` (SIGINT, SIGTERM) while the block runs, then raise ``KeyboardInterrupt`` after
    it if one came: a checkpoint is pickled and written whole, never stopped half-way (pycma's ``pickle_dumps``
    turns an interrupt inside ``pickle.dumps`` into an ``AttributeError``). Outside the main thread, where
    signal handlers cannot be set, the block runs as it is."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    held = (signal.SIGINT, signal.SIGTERM)
    before = {s: signal.signal(s, lambda signum, _frame: caught.append(signum)) for s in held}
    try:
        yield
    finally:
        for s, handler in before.items():
            signal.signal(s, handler)
    if caught:
        raise KeyboardInterrupt


def json_safe(obj: Any) -> Any:
    """Nested copy with NaN/inf as ``None`` and NumPy scalars/arrays as Python values (strict JSON)."""
    import numpy as np

    if isinstance(obj, dict):
        return {str(k): json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_safe(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return json_safe(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def write_json(path: str | os.PathLike, obj: Any, indent: int | None = 2) -> None:
    """Write ``obj`` as strict JSON (:func:`json_safe`, a final newline) to ``path`` atomically."""
    atomic_write_text(path, json.dumps(json_safe(obj), indent=indent, allow_nan=False) + "\n")
