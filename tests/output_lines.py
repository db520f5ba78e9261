"""A child process's output read line by line in a thread, so that a test waits for the event
the process prints (a marker line, a log line, the end of its output) instead of sleeping a
fixed time or polling: the timeout of each wait is a failure guard only, never the signal."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import IO


class OutputLines:
    """Every line of ``stream`` (text, e.g. ``Popen(..., stdout=PIPE, text=True).stdout``) as
    it arrives; ``until`` blocks until the lines so far satisfy a condition."""

    def __init__(self, stream: IO[str]) -> None:
        self.lines: list[str] = []
        self._ended = False
        self._cond = threading.Condition()
        self._thread = threading.Thread(target=self._read, args=(stream,), daemon=True)
        self._thread.start()

    def _read(self, stream: IO[str]) -> None:
        for line in stream:
            with self._cond:
                self.lines.append(line)
                self._cond.notify_all()
        with self._cond:
            self._ended = True
            self._cond.notify_all()

    def until(self, done: Callable[[list[str]], bool], timeout_s: float, what: str) -> None:
        """Return once ``done(lines)``; AssertionError naming ``what`` (with the output's
        tail) when the output ends first or ``timeout_s`` passes."""
        with self._cond:
            ok = self._cond.wait_for(lambda: done(self.lines) or self._ended, timeout_s)
            if ok and done(self.lines):
                return
            why = "the output ended" if self._ended else f"{timeout_s:.0f} s passed"
            raise AssertionError(f"{why} before {what}; last lines:\n{self.tail()}")

    def line(self, match: Callable[[str], bool], timeout_s: float, what: str) -> str:
        """The first line for which ``match`` is true (``until`` that line)."""
        self.until(lambda lines: any(match(x) for x in lines), timeout_s, what)
        with self._cond:
            return next(x for x in self.lines if match(x))

    def ended(self, timeout_s: float) -> bool:
        """Whether the stream ended (every process holding its write end closed it: they all
        exited) within ``timeout_s``."""
        self._thread.join(timeout_s)
        return not self._thread.is_alive()

    @property
    def text(self) -> str:
        with self._cond:
            return "".join(self.lines)

    def tail(self, n: int = 30) -> str:
        with self._cond:
            return "".join(self.lines[-n:])
