"""Rendering of the walking env (``render_mode`` ``"rgb_array"`` and ``"human"``), separate from the task.

:class:`Renderer` draws the simulator's current posture (its render handle: ``sim.q`` and the compiled body and
ground ``sim.P``, through :mod:`cpgwalk.render`): an RGB array, or a matplotlib figure that is a pyplot window
when the backend is interactive and an off-screen figure otherwise (no display: CI, servers). matplotlib is
imported only when a frame is drawn.
"""

from __future__ import annotations

from typing import Any

import numpy as np

RENDER_MODES: tuple[str, ...] = ("human", "rgb_array")
SPAN_M = 2.4  # width of the view [m], centred on the hip


def _interactive_backend() -> tuple[bool, str]:
    """(is the matplotlib backend interactive, its name); resolves the backend like pyplot does."""
    import matplotlib
    import matplotlib.pyplot as plt  # noqa: F401  (resolves the automatic backend choice)

    name = matplotlib.get_backend()
    try:
        from matplotlib.backends import BackendFilter, backend_registry

        interactive = {b.lower() for b in backend_registry.list_builtin(BackendFilter.INTERACTIVE)}
    except ImportError:  # matplotlib < 3.9
        from matplotlib import rcsetup

        interactive = {b.lower() for b in rcsetup.interactive_bk}
    return name.lower() in interactive, name


class Renderer:
    """Frames of a simulator for one render mode.

    Parameters
    ----------
    mode : ``"rgb_array"`` or ``"human"``
    width, height : frame size [pixels], integers >= 1
    dt : control period [s]; ``"human"`` in a window is paced to it
    """

    def __init__(self, mode: str, width: int, height: int, dt: float):
        if mode not in RENDER_MODES:
            raise ValueError(f"render_mode must be one of {list(RENDER_MODES)} or None, got {mode!r}")
        for name, val in (("width", width), ("height", height)):
            if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or val < 1:
                raise ValueError(f"{name} must be an integer >= 1 [pixels], got {val!r}")
        self.mode = mode
        self.width, self.height = int(width), int(height)
        self.dt = float(dt)
        self.figure = None  # human mode: the matplotlib figure (None before the first frame)
        self._ax = None
        self._window = _interactive_backend()[0] if mode == "human" else False

    def render(self, sim: Any) -> np.ndarray | None:
        """The frame of ``sim``'s current posture: an ``(height, width, 3)`` uint8 array (``rgb_array``), or
        None after drawing it (``human``)."""
        title = f"t = {sim.time:.2f} s"
        if self.mode == "rgb_array":
            from ..render import render_rgb

            return render_rgb(sim.q, sim.P, self.width, self.height, span_m=SPAN_M, title=title)
        self._draw_human(sim, title)
        return None

    def _draw_human(self, sim: Any, title: str) -> None:
        from ..render import draw_ground, draw_stick

        if self._window:
            import matplotlib.pyplot as plt

            if self.figure is None or not plt.fignum_exists(self.figure.number):
                plt.ion()
                self.figure, self._ax = plt.subplots(figsize=(self.width / 100, self.height / 100))
        elif self.figure is None:  # no display: the same figure, drawn off-screen
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            self.figure = Figure(figsize=(self.width / 100, self.height / 100))
            FigureCanvasAgg(self.figure)
            self._ax = self.figure.add_subplot()
        ax = self._ax
        ax.clear()
        q = sim.q
        cx = float(q[0])  # hip x
        draw_ground(ax, sim.P, cx - SPAN_M / 2, cx + SPAN_M / 2)
        draw_stick(ax, q, sim.P, lw=2.5)
        ax.set_xlim(cx - SPAN_M / 2, cx + SPAN_M / 2)
        ax.set_ylim(-0.1, -0.1 + SPAN_M * self.height / self.width)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        if self._window:
            import matplotlib.pyplot as plt

            self.figure.canvas.draw_idle()
            plt.pause(self.dt)  # processes window events and paces playback to real time
        else:
            self.figure.canvas.draw()

    def close(self) -> None:
        if self.figure is not None and self._window:
            import matplotlib.pyplot as plt

            plt.close(self.figure)
        self.figure = None
        self._ax = None

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        state["figure"] = None  # figures are not pickled
        state["_ax"] = None
        return state
