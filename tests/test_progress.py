"""Progress bars (:mod:`cpgwalk.progress`): redrawn in place on a terminal, whole lines in a log."""

from __future__ import annotations

import io

from cpgwalk import progress


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_bar_written_to_a_log_writes_whole_lines_and_no_carriage_returns(monkeypatch):
    monkeypatch.setattr(progress, "LOG_INTERVAL_S", 0.0)  # every update is due
    log = io.StringIO()
    for _ in progress.bar(range(5), desc="walks", file=log, miniters=1):
        pass
    text = log.getvalue()
    assert "\r" not in text and text.endswith("\n"), repr(text)
    lines = text.splitlines()
    assert lines and all(line.startswith("walks:") for line in lines), lines
    assert "5/5" in lines[-1], lines  # the last status before the bar is cleared


def test_a_bar_written_to_a_log_waits_its_interval():
    log = io.StringIO()
    for _ in progress.bar(range(1000), desc="walks", file=log):
        pass
    assert len(log.getvalue().splitlines()) == 1  # the opening status only: the loop took under 30 s


def test_a_bar_on_a_terminal_is_tqdms_own():
    tty = _Terminal()
    for _ in progress.bar(range(3), desc="walks", file=tty, mininterval=0, miniters=1):
        pass
    assert "\r" in tty.getvalue()


def test_a_bar_updated_by_hand_and_a_closed_stream():
    log = io.StringIO()
    b = progress.bar(total=2.0, desc="sim", file=log, unit="sim s")
    b.update(2.0)
    b.close()
    assert "\r" not in log.getvalue()
    closed = io.StringIO()
    closed.close()
    assert not progress._is_terminal(closed)
