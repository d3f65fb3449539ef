"""Progress bars that suit where they are shown: the one place cpgwalk makes them (``tqdm``).

On a terminal or in a notebook a bar is tqdm's own (``tqdm.auto``), redrawn in place. Written to anything else
(a log file, a pipe: ``python -m optimize.fit ... > log 2>&1``), tqdm's carriage returns would pile up on one
line of the log; there the bar writes its status as whole lines instead, at most one every
:data:`LOG_INTERVAL_S` seconds, and none once it is done (our choice).
"""

from __future__ import annotations

import re
import sys
from typing import IO, Any

_ESCAPES = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")  # tqdm's cursor moves for nested bars

LOG_INTERVAL_S = 30.0
"""Least time between two status lines of a bar written to a non-terminal stream [s]."""


class _Lines:
    """A text stream for tqdm that turns its in-place redraws into whole lines."""

    def __init__(self, stream: IO[str]):
        self.stream = stream

    def write(self, text: str) -> None:
        line = _ESCAPES.sub("", text).replace("\r", "").strip()
        if line:
            self.stream.write(line + "\n")

    def flush(self) -> None:
        self.stream.flush()

    @property
    def encoding(self) -> str | None:
        return getattr(self.stream, "encoding", None)


def _is_notebook(cls: type) -> bool:
    """Whether a tqdm class draws a notebook widget (``tqdm.auto`` then subclasses ``tqdm.notebook.tqdm``)."""
    return any(c.__module__.startswith("tqdm.notebook") for c in cls.__mro__)


def _is_terminal(stream: Any) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # no isatty, or a closed stream
        return False


def bar(iterable=None, *, desc: str | None = None, total: float | None = None, file: IO[str] | None = None,
        **kwargs):
    """A ``tqdm`` progress bar (``leave=False``) over ``iterable`` (or updated by hand when it is None).

    Parameters
    ----------
    iterable, desc, total, kwargs : as :class:`tqdm.tqdm`.
    file : the stream (default: ``sys.stderr`` when the bar is made). If it is not a terminal, and the bar is not
        a notebook widget, the status is written as whole lines, at most one per :data:`LOG_INTERVAL_S`.
    """
    from tqdm.auto import tqdm

    stream = sys.stderr if file is None else file
    kwargs.setdefault("leave", False)
    if not _is_terminal(stream) and not _is_notebook(tqdm):
        kwargs.update(file=_Lines(stream), mininterval=max(LOG_INTERVAL_S, kwargs.get("mininterval") or 0.0),
                      maxinterval=max(LOG_INTERVAL_S, kwargs.get("maxinterval") or 0.0), dynamic_ncols=False,
                      ncols=100)
    else:
        kwargs["file"] = stream
    return tqdm(iterable, desc=desc, total=total, **kwargs)
