"""The one io module (issue 13): atomic writes and strict JSON, used for every file cpgwalk writes."""

from __future__ import annotations

import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

from cpgwalk.io import atomic_file, atomic_path, atomic_write_text, json_safe, write_json

REPO = Path(__file__).resolve().parents[1]


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "a.bin"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with atomic_file(target) as fh:
            fh.write(b"partial")
            raise RuntimeError("interrupted")
    assert target.read_bytes() == b"old" and sorted(os.listdir(tmp_path)) == ["a.bin"]
    with pytest.raises(RuntimeError):
        with atomic_path(tmp_path / "b.gif") as tmp:
            assert tmp.suffix == ".gif" and tmp.parent == tmp_path
            tmp.write_bytes(b"x")
            raise RuntimeError
    assert sorted(os.listdir(tmp_path)) == ["a.bin"]


def test_writes_get_the_usual_permissions(tmp_path):
    umask = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "sub" / "x.txt", "hi")
    finally:
        os.umask(umask)
    assert (tmp_path / "sub" / "x.txt").read_text() == "hi"
    assert (tmp_path / "sub" / "x.txt").stat().st_mode & 0o777 == 0o644


def test_write_json_is_strict(tmp_path):
    write_json(tmp_path / "x.json", {"a": math.nan, "b": np.float64(1.5), "c": np.arange(2), "d": (math.inf,)})
    text = (tmp_path / "x.json").read_text()
    assert json.loads(text) == {"a": None, "b": 1.5, "c": [0, 1], "d": [None]} and text.endswith("\n")
    assert json_safe({1: np.int64(2)}) == {"1": 2}


def test_no_other_atomic_writer():
    """No module of the packages renames a temporary file into place itself (the core's cache stamp aside)."""
    hits = []
    for f in [*(REPO / "cpgwalk").rglob("*.py"), *(REPO / "optimize").rglob("*.py")]:
        rel = f.relative_to(REPO).as_posix()
        if rel in ("cpgwalk/io.py", "cpgwalk/core/__init__.py"):
            continue
        if re.search(r"os\.replace\(|os\.rename\(|mkstemp\(", f.read_text()):  # appends may fsync
            hits.append(rel)
    assert hits == []


def test_deferred_interrupts_hold_a_signal_until_the_block_is_done():
    """A SIGTERM (raised as KeyboardInterrupt by the CLI's handler) or SIGINT inside the block does not stop it; it
    comes out as KeyboardInterrupt right after, and the handlers are back as they were."""
    import signal

    from cpgwalk.io import deferred_interrupts

    def _raise(*_):
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGTERM, _raise)
    try:
        for sig in (signal.SIGTERM, signal.SIGINT):
            done = []
            with pytest.raises(KeyboardInterrupt):
                with deferred_interrupts():
                    os.kill(os.getpid(), sig)
                    done.append("the rest of the block ran")
            assert done == ["the rest of the block ran"]
        assert signal.getsignal(signal.SIGTERM) is _raise
        with deferred_interrupts():  # no signal: nothing raised
            pass
        with pytest.raises(KeyboardInterrupt):  # outside the block the handler acts at once again
            os.kill(os.getpid(), signal.SIGTERM)
            for _ in range(1000):
                pass
    finally:
        signal.signal(signal.SIGTERM, old)
