"""Test helper: an evaluation function that fails for chosen jobs (the tuner's retry path, tests/test_tune.py).

It lives with the tests (issue 13: test helpers out of production code). Spawned pool workers unpickle it from
this module, which they find because pytest puts this folder on ``sys.path`` (the workers inherit it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable


@dataclass(frozen=True)
class FaultInjector:
    """Wraps an evaluation function to fail for chosen jobs; for testing the retry path.

    Parameters
    ----------
    fn : callable
        The wrapped (top-level, picklable) evaluation function.
    marker_dir : str
        A folder shared with the workers; one marker file per injected failure counts the failures.
    tags : tuple of (generation, index)
        The jobs (``job.tag``) that fail.
    mode : str
        ``raise`` (raise RuntimeError) or ``exit`` (``os._exit(1)``: the worker process dies).
    times : int
        How many times each chosen job fails before it succeeds (a large number: always).
    """

    fn: Callable[[Any], Any]
    marker_dir: str
    tags: tuple[tuple[int, int], ...]
    mode: str = "raise"
    times: int = 1

    def __call__(self, job: Any) -> Any:
        import os
        from pathlib import Path

        tag = tuple(job.tag)
        if tag in {tuple(t) for t in self.tags}:
            d = Path(self.marker_dir)
            done = len(list(d.glob(f"fault_{tag[0]}_{tag[1]}_*")))
            if done < self.times:
                (d / f"fault_{tag[0]}_{tag[1]}_{done}").touch()
                if self.mode == "exit":
                    os._exit(1)
                raise RuntimeError(f"injected fault for job {tag}")
        return self.fn(job)
