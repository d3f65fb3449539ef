"""The convergence plot of a tuning run (matplotlib imported lazily, Agg backend)."""

from __future__ import annotations

import io
from pathlib import Path

from cpgwalk.io import atomic_write_bytes


def plot_convergence(rows: list[dict], path: Path, title: str = "") -> None:
    """Cost (best so far, generation best, median) and sigma per generation, written atomically as PNG.

    Parameters
    ----------
    rows : list of dict
        Log rows with ``generation``, ``best_so_far``, ``best_cost``, ``median_cost``, ``sigma``.
    """
    if not rows:
        return
    # the Agg canvas directly: no pyplot, no change of the global backend
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    g = [r["generation"] for r in rows]
    fig = Figure(figsize=(7, 4.2), dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(g, [r["best_so_far"] for r in rows], "k-", lw=1.8, label="best so far")
    ax.plot(g, [r["best_cost"] for r in rows], "C0.", ms=4, label="generation best")
    ax.plot(g, [r["median_cost"] for r in rows], "C1-", lw=0.8, alpha=0.8, label="generation median")
    if min(min(r["best_so_far"], r["best_cost"]) for r in rows) > 0:
        ax.set_yscale("log")
    ax.set_xlabel("generation")
    ax.set_ylabel("cost")
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(g, [r["sigma"] for r in rows], "C2--", lw=1.0, label="sigma")
    ax2.set_ylabel("sigma (normalised)", color="C2")
    ax2.set_yscale("log")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="upper right", fontsize=8)
    if title:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    atomic_write_bytes(Path(path), buf.getvalue())
