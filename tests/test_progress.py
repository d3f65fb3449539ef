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


def test_a_bar_updated_by_hand_with_tqdms_none_options(monkeypatch):
    monkeypatch.setattr(progress, "LOG_INTERVAL_S", 0.0)
    log = io.StringIO()
    b = progress.bar(total=2.0, desc="sim", file=log, unit="sim s", mininterval=None, maxinterval=None)
    b.update(2.0)
    b.close()
    assert "\r" not in log.getvalue() and "sim:" in log.getvalue()


def test_nested_bars_in_a_log_write_no_cursor_moves(monkeypatch):
    monkeypatch.setattr(progress, "LOG_INTERVAL_S", 0.0)
    log = io.StringIO()
    for _ in progress.bar(range(2), desc="outer", file=log, miniters=1):
        for _ in progress.bar(range(2), desc="inner", file=log, miniters=1):
            pass
    assert "\x1b" not in log.getvalue() and "\r" not in log.getvalue()
    assert all(line.startswith(("outer:", "inner:")) for line in log.getvalue().splitlines())


def test_notebook_bars_are_told_apart_by_their_class():
    notebook = type("tqdm", (), {"__module__": "tqdm.notebook"})
    auto = type("tqdm", (notebook,), {"__module__": "tqdm.auto"})  # what tqdm.auto makes in a notebook
    assert progress._is_notebook(auto)
    from tqdm.auto import tqdm

    assert not progress._is_notebook(tqdm)  # pytest runs outside a notebook
    closed = io.StringIO()
    closed.close()
    assert not progress._is_terminal(closed)
