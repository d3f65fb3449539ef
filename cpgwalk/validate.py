"""Checks of command-line inputs made before any work starts: output paths, durations, buffer sizes, addresses.

Every check raises :class:`InputError` (a :class:`~cpgwalk.config.ConfigError`, hence a :class:`ValueError`)
with one line naming the option or file, the value and what is allowed. Nothing here creates or writes a file.

Example
-------
>>> from cpgwalk.validate import check_out_dir
>>> check_out_dir("runs/new-folder")   # creatable: returns the path
PosixPath('runs/new-folder')
"""

from __future__ import annotations

import math
import os
import socket
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from .config import ConfigError

MAX_RECORD_BYTES = 2 * 2 ** 30
"""Largest trajectory buffer one rollout may allocate [bytes] (2 GiB: about 37 simulated minutes at 1 ms)."""
MAX_EVENT_BYTES = 2 * 2 ** 30
"""Largest event-log buffer one ``step``/``rollout`` call may allocate [bytes]."""
MAX_DELAY_BYTES = 2 ** 28
"""Largest delay line (posture or tactile) a simulator may allocate [bytes] (256 MiB: 1.9e6 posture steps)."""


class InputError(ConfigError):
    """An input (option, path or file) that is refused before any work is done (exit code 2)."""


def one_line(exc: BaseException | str, limit: int = 400) -> str:
    """The first non-empty line of an exception message (or string), cut to ``limit`` characters."""
    text = str(exc).strip()
    line = next((ln.strip() for ln in text.splitlines() if ln.strip()), "") or type(exc).__name__
    return line if len(line) <= limit else line[:limit - 3] + "..."


def _existing_ancestor(path: Path) -> Path:
    """The nearest ancestor of ``path`` (or itself) that exists."""
    p = path.absolute()
    while not p.exists() and p != p.parent:
        p = p.parent
    return p


def _check_parents(path: Path, flag: str) -> None:
    anc = _existing_ancestor(path.parent if path.parent != path else path)
    if not anc.is_dir():
        raise InputError(f"{flag} {path}: {anc} is a file, not a folder")
    if not os.access(anc, os.W_OK | os.X_OK):
        raise InputError(f"{flag} {path}: cannot create it, {anc} is not writable")


def missing_folders(path: str | os.PathLike) -> list[Path]:
    """``path`` and its ancestors that do not exist yet, innermost first (what ``mkdir(parents=True)`` makes)."""
    out = []
    p = Path(path).absolute()
    while not p.exists() and p != p.parent:
        out.append(p)
        p = p.parent
    return out


def remove_empty_folders(folders: list[Path]) -> None:
    """Remove the folders (innermost first) that are empty; stop at the first that is not (undo of mkdir)."""
    for d in folders:
        try:
            d.rmdir()
        except OSError:
            break


def check_out_dir(path: str | os.PathLike, flag: str = "--out") -> Path:
    """Check that ``path`` is (or can be made) a writable folder; nothing is created.

    Parameters
    ----------
    path : str or path
        The output folder.
    flag : str
        The option named in the message.

    Returns
    -------
    Path

    Raises
    ------
    InputError
        ``path`` is a file, a parent of it is a file, or it (or the folder it would be created in) is not writable.
    """
    p = Path(path)
    if str(path) == "":
        raise InputError(f"{flag}: empty path")
    if p.exists():
        if not p.is_dir():
            raise InputError(f"{flag} {p}: is a file, not a folder")
        if not os.access(p, os.W_OK | os.X_OK):
            raise InputError(f"{flag} {p}: folder is not writable")
        return p
    _check_parents(p, flag)
    return p


def check_out_file(path: str | os.PathLike, flag: str) -> Path:
    """Check that the file ``path`` can be written (created or replaced); nothing is created.

    Raises
    ------
    InputError
        ``path`` is a folder, a parent is a file, or the folder it goes into is not writable.
    """
    p = Path(path)
    if str(path) == "" or p.name in ("", ".", ".."):
        raise InputError(f"{flag} {path!s}: not a file name")
    if p.is_dir():
        raise InputError(f"{flag} {p}: is a folder; give the path of the file to write")
    if p.parent.is_dir():  # atomic writes create a temporary file beside it, then rename
        if not os.access(p.parent, os.W_OK | os.X_OK):
            raise InputError(f"{flag} {p}: folder {p.parent} is not writable")
        return p
    _check_parents(p, flag)
    return p


def check_file_in_folder(path: str | os.PathLike, flag: str) -> Path:
    """Check that ``path`` names a file in a folder that exists (stricter than :func:`check_out_file`: no folder
    is created for it); nothing is written.

    Raises
    ------
    InputError
        ``path`` is a folder or its folder does not exist.
    """
    p = Path(path)
    if p.is_dir() or not p.parent.is_dir():
        raise InputError(f"{flag} {path}: must be a file in an existing folder")
    return p


def check_number(value: Any, flag: str, *, lo: float | None = None, lo_open: bool = False,
                 hi: float | None = None) -> float:
    """A finite number within ``[lo, hi]`` (``(lo, hi]`` with ``lo_open``), else :class:`InputError`."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{flag} = {value!r}: must be a number") from None
    if not math.isfinite(v):
        raise InputError(f"{flag} = {value}: must be a finite number")
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise InputError(f"{flag} = {value}: must be {'>' if lo_open else '>='} {lo:g}")
    if hi is not None and v > hi:
        raise InputError(f"{flag} = {value}: must be <= {hi:g}")
    return v


def check_seconds(value: Any, dt: float, flag: str = "--seconds") -> float:
    """A simulated duration: finite and at least one integration step ``dt``."""
    v = check_number(value, flag, lo=0.0, lo_open=True)
    if v < dt * (1 - 1e-9):
        raise InputError(f"{flag} = {value}: less than one integration step (dt = {dt:g} s)")
    return v


def _size(n: float) -> str:
    for unit, f in (("TiB", 2 ** 40), ("GiB", 2 ** 30), ("MiB", 2 ** 20), ("KiB", 2 ** 10)):
        if n >= f:
            return f"{n / f:.3g} {unit}"
    return f"{n:.0f} B"


def record_bytes(seconds: float, dt: float, record_every: int, n_cols: int) -> int:
    """Bytes of the trajectory buffer a rollout of ``seconds`` allocates (float64 rows of ``n_cols``)."""
    n_total = int(round(seconds / dt))
    return (n_total // max(1, record_every) + 2) * n_cols * 8


def check_record_size(seconds: float, dt: float, record_every: int, n_cols: int, flag: str = "--seconds") -> None:
    """Refuse a rollout whose trajectory would not fit in :data:`MAX_RECORD_BYTES`, naming what it would need."""
    need = record_bytes(seconds, dt, record_every, n_cols)
    if need > MAX_RECORD_BYTES:
        rec_dt = dt * max(1, record_every)
        longest = (MAX_RECORD_BYTES // (n_cols * 8) - 2) * rec_dt
        raise InputError(f"{flag} = {seconds:g}: the trajectory would need {_size(need)} "
                         f"({need // (n_cols * 8):.4g} samples at record_dt {rec_dt:g} s); the recorder holds at most "
                         f"{_size(MAX_RECORD_BYTES)} ({longest:.0f} s): record in shorter runs or raise "
                         f"integrator.record_dt_s")


def check_scheduler(address: str, timeout_s: float = 3.0, flag: str = "--scheduler") -> None:
    """Fail fast (within ``timeout_s``) when a dask scheduler address cannot be reached by TCP.

    Only ``tcp://`` (or bare ``host:port``) addresses are probed; other schemes are left to dask.
    """
    addr = str(address)
    parts = urlsplit(addr if "://" in addr else f"tcp://{addr}")
    if parts.scheme not in ("tcp", "tls"):
        return
    try:
        host, port = parts.hostname, parts.port
    except ValueError:
        raise InputError(f"{flag} {addr}: not an address (expected tcp://host:port)") from None
    if not host or port is None:
        raise InputError(f"{flag} {addr}: not an address (expected tcp://host:port)")
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            pass
    except OSError as exc:
        reason = exc.strerror or one_line(exc) or type(exc).__name__
        raise InputError(f"{flag} {addr}: cannot connect ({reason}); is the scheduler running?") from None
