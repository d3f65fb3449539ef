"""Stick-figure drawing of the 7-link model (matplotlib imported lazily)."""

from __future__ import annotations

import numpy as np

from .sim import model as M

LANDMARKS = M.LANDMARKS


def landmarks(q: np.ndarray, P: np.ndarray) -> np.ndarray:
    """(2, 12, 2) landmark positions [m] for one posture ``q`` (9,): [leg, LANDMARKS index, (x, y)]."""
    return M.landmarks(q, P)[:, :12]


def draw_stick(ax, q: np.ndarray, P: np.ndarray, color_right: str = "tab:red", color_left: str = "tab:blue",
               color_trunk: str = "k", lw: float = 1.5, alpha: float = 1.0, x_offset: float = 0.0) -> None:
    """Draw one stick figure on a matplotlib axes (HAT as a line from the hip to twice its COM height)."""
    lm = landmarks(q, P)
    lm[..., 0] += x_offset
    hip, top = lm[0, 0], lm[0, 11]
    ax.plot([hip[0], top[0]], [hip[1], top[1]], color=color_trunk, lw=lw * 1.5, alpha=alpha,
            solid_capstyle="round")
    for leg, col in ((1, color_left), (0, color_right)):
        chain = lm[leg, [0, 1, 2, 3, 6, 2]]  # hip-knee-ankle-heel-toe-ankle
        ax.plot(chain[:, 0], chain[:, 1], color=col, lw=lw, alpha=alpha, solid_capstyle="round")


def draw_ground(ax, P: np.ndarray, x0: float, x1: float, **kw) -> None:
    xs = np.linspace(x0, x1, 200)
    ax.plot(xs, [M.ground_height(x, P) for x in xs], color=kw.pop("color", "0.4"), lw=kw.pop("lw", 1.0), **kw)


def render_rgb(q: np.ndarray, P: np.ndarray, width: int = 480, height: int = 360, span_m: float = 2.4,
               title: str | None = None) -> np.ndarray:
    """Render a posture to an ``(height, width, 3)`` uint8 image, the view centred on the hip."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width / 100, height / 100), dpi=100)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0, 0, 1, 1))
    cx = float(q[0])  # hip x
    draw_ground(ax, P, cx - span_m / 2, cx + span_m / 2)
    draw_stick(ax, q, P, lw=2.5)
    ax.set_xlim(cx - span_m / 2, cx + span_m / 2)
    aspect = height / width
    ax.set_ylim(-0.1, -0.1 + span_m * aspect)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        ax.text(0.02, 0.96, title, transform=ax.transAxes, va="top", fontsize=9)
    canvas.draw()
    img = np.asarray(canvas.buffer_rgba())[..., :3].copy()
    return img
