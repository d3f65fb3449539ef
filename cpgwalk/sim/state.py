"""The complete simulator state (continuous, discrete and delay lines), savable and loadable."""

from __future__ import annotations

import io
import os
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core import layout as L
from ..io import atomic_write_bytes
from ..validate import InputError, one_line

FORMAT_VERSION = 2  # 2: tactile debounce state in D


class StateError(InputError):
    """A saved state that cannot be used: unreadable, another format, wrong shapes or non-finite values."""


@dataclass
class SimState:
    """Everything needed to continue a run bit-for-bit.

    Attributes
    ----------
    x : (NX,) continuous state (q, qd, phases, activations and their rates), see :mod:`cpgwalk.core.layout`
    D : (ND,) discrete state (time, status, contact anchors, current commands, ...)
    pos_buf : (n_pos, 18) posture-command delay line (eq. 10)
    tac_buf : (n_tac, 2) tactile delay line (eq. 7)
    dt : integration step [s] the state was made with

    Notes
    -----
    Integer and single-precision arrays are converted to C-ordered float64 on construction: the compiled core
    integrates in the dtype it is given, so a float32 (or int64) state would otherwise run at that precision
    (and make numba compile another copy of the core mid-run). Other dtypes are kept for :meth:`check` to
    refuse.
    """

    x: np.ndarray
    D: np.ndarray
    pos_buf: np.ndarray
    tac_buf: np.ndarray
    dt: float

    def __post_init__(self) -> None:
        for name in ("x", "D", "pos_buf", "tac_buf"):
            a = getattr(self, name)
            if isinstance(a, np.ndarray) and a.dtype.kind in "fiu":
                setattr(self, name, np.ascontiguousarray(a, dtype=np.float64))

    def copy(self) -> "SimState":
        return SimState(self.x.copy(), self.D.copy(), self.pos_buf.copy(), self.tac_buf.copy(), self.dt)

    @property
    def time(self) -> float:
        return float(self.D[L.D_T])

    def save(self, path: str | os.PathLike) -> None:
        """Write the state to an ``.npz`` file atomically (a state with a non-finite field is refused).

        Raises
        ------
        StateError
            A field has the wrong shape or non-finite values; nothing is written.
        """
        self.check(f"{path} (not written)")
        buf = io.BytesIO()
        np.savez(buf, x=self.x, D=self.D, pos_buf=self.pos_buf, tac_buf=self.tac_buf, dt=self.dt,
                 version=FORMAT_VERSION, nx=L.NX, nd=L.ND)
        atomic_write_bytes(path, buf.getvalue())

    def check(self, where: str = "state") -> None:
        """Check shapes, dtypes and finiteness of every field; raise :class:`StateError` naming the field.

        Parameters
        ----------
        where : str
            Prefix of the message (the file name for a loaded state).
        """
        for name, ndim, cols in (("x", 1, L.NX), ("D", 1, L.ND), ("pos_buf", 2, L.NMUS), ("tac_buf", 2, 2)):
            a = getattr(self, name)
            if not isinstance(a, np.ndarray) or a.dtype.kind not in "fiu":
                kind = a.dtype if isinstance(a, np.ndarray) else type(a).__name__
                raise StateError(f"{where}: {name} must be a float array, got {kind}")
            want = f"({cols},)" if ndim == 1 else f"(n >= 1, {cols})"
            if a.ndim != ndim or a.shape[-1] != cols or a.shape[0] < 1:
                raise StateError(f"{where}: {name} has shape {a.shape}, expected {want}")
            bad = ~np.isfinite(a)
            if bad.any():
                i = tuple(int(j) for j in np.unravel_index(int(np.argmax(bad)), a.shape))
                idx = ", ".join(map(str, i))
                raise StateError(f"{where}: {name} holds {int(bad.sum())} non-finite value(s), e.g. {name}[{idx}] = "
                                 f"{a[i]}")
        dt = self.dt
        if not (isinstance(dt, (float, int, np.floating, np.integer)) and np.isfinite(dt) and dt > 0):
            raise StateError(f"{where}: dt = {dt!r}, expected a finite step > 0 [s]")

    @classmethod
    def load(cls, path: str | os.PathLike) -> "SimState":
        """Read a state written by :meth:`save`, checking format version, shapes, dtypes and finiteness.

        Raises
        ------
        FileNotFoundError
            No such file.
        StateError
            The file is not a readable cpgwalk state (a folder, empty, truncated, another format, a field of the
            wrong shape or with non-finite values); the message names the file and the field.
        """
        p = Path(path)
        if not p.exists():
            raise FileNotFoundError(f"saved state not found: {path}")
        if p.is_dir():
            raise StateError(f"{path}: is a folder, not a saved state (.npz)")
        try:
            if p.stat().st_size == 0:
                raise StateError(f"{path}: empty file, not a saved state (.npz)")
            z = np.load(p, allow_pickle=False)
            if not isinstance(z, np.lib.npyio.NpzFile):
                raise StateError(f"{path}: a single array, not a saved state (.npz with x, D, pos_buf, tac_buf)")
            with z:
                missing = [k for k in ("x", "D", "pos_buf", "tac_buf", "dt", "version", "nx", "nd")
                           if k not in z.files]
                if missing:
                    raise StateError(f"{path}: not a cpgwalk state file (missing {', '.join(missing)})")
                head = {}
                for k in ("version", "nx", "nd", "dt"):
                    a = z[k]
                    if a.shape != () or a.dtype.kind not in "fiu":
                        raise StateError(f"{path}: {k} must be a number, got {a.dtype} of shape {a.shape}")
                    head[k] = a.item()
                if (head["version"], head["nx"], head["nd"]) != (FORMAT_VERSION, L.NX, L.ND):
                    raise StateError(f"{path}: saved with state format {head['version']} (nx {head['nx']}, nd "
                                     f"{head['nd']}); this cpgwalk reads format {FORMAT_VERSION} (nx {L.NX}, nd "
                                     f"{L.ND}): re-run to the state and save it again")
                st = cls(*(np.array(z[k]) for k in ("x", "D", "pos_buf", "tac_buf")), head["dt"])
        except StateError:
            raise
        except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError) as exc:
            raise StateError(f"{path}: not a readable saved state (.npz): {type(exc).__name__}: "
                             f"{one_line(exc, 200)}") from None
        for k in ("x", "D", "pos_buf", "tac_buf"):
            if getattr(st, k).dtype.kind in "iu":
                setattr(st, k, getattr(st, k).astype(float))
        st.dt = float(st.dt)
        st.check(str(path))
        return st
