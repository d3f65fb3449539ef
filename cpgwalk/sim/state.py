"""The complete simulator state (continuous, discrete and delay lines), savable and loadable."""

from __future__ import annotations

import io
import os
from dataclasses import dataclass

import numpy as np

from ..config import atomic_write_bytes
from ..core import layout as L

FORMAT_VERSION = 2  # 2: tactile debounce state in D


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
    """

    x: np.ndarray
    D: np.ndarray
    pos_buf: np.ndarray
    tac_buf: np.ndarray
    dt: float

    def copy(self) -> "SimState":
        return SimState(self.x.copy(), self.D.copy(), self.pos_buf.copy(), self.tac_buf.copy(), self.dt)

    @property
    def time(self) -> float:
        return float(self.D[L.D_T])

    def save(self, path: str | os.PathLike) -> None:
        """Write the state to an ``.npz`` file atomically."""
        buf = io.BytesIO()
        np.savez(buf, x=self.x, D=self.D, pos_buf=self.pos_buf, tac_buf=self.tac_buf, dt=self.dt,
                 version=FORMAT_VERSION, nx=L.NX, nd=L.ND)
        atomic_write_bytes(path, buf.getvalue())

    @classmethod
    def load(cls, path: str | os.PathLike) -> "SimState":
        try:
            with np.load(path) as z:
                if int(z["version"]) != FORMAT_VERSION or int(z["nx"]) != L.NX or int(z["nd"]) != L.ND:
                    raise ValueError(f"{path}: saved with state format {int(z['version'])} (nx {int(z['nx'])}, nd "
                                     f"{int(z['nd'])}); this cpgwalk reads format {FORMAT_VERSION} (nx {L.NX}, nd "
                                     f"{L.ND}): re-run to the state and save it again")
                return cls(z["x"].copy(), z["D"].copy(), z["pos_buf"].copy(), z["tac_buf"].copy(), float(z["dt"]))
        except FileNotFoundError:
            raise FileNotFoundError(f"saved state not found: {path}") from None
        except KeyError as exc:
            raise ValueError(f"{path}: not a cpgwalk state file (missing {exc})") from None
