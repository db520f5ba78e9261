"""Progress of a stage's work units: a tqdm bar on a terminal, plain lines elsewhere.

Under ``dvc repro``, ``make demo`` or a CI log, stderr is no terminal: a tqdm bar then
draws nothing readable until it ends, and a stage looked silent for minutes. There, progress is
one line at most every ``interval`` seconds (and at the end)::

    data:synth_hopev2: 17/40 units, elapsed 0:41, ETA 0:55 (onboarding/obj_000003_down)
"""

from __future__ import annotations

import sys
import time

from tqdm import tqdm


def _fmt(s: float) -> str:
    s = int(round(s))
    return f"{s // 60}:{s % 60:02d}"


class Progress:
    """``update(note)`` after each unit; ``close()`` at the end (or use as a context)."""

    def __init__(self, desc: str, total: int, enabled: bool = True, interval: float = 10.0,
                 stream=None):
        self.desc, self.total, self.enabled, self.interval = desc, int(total), enabled, interval
        self.stream = stream if stream is not None else sys.stderr
        self.n = 0
        self.t0 = self.t_last = time.perf_counter()
        tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.bar = tqdm(total=total, desc=desc, leave=False, file=self.stream) \
            if enabled and tty else None

    def line(self, note: str = "") -> str:
        el = time.perf_counter() - self.t0
        eta = el / self.n * (self.total - self.n) if self.n else None
        s = f"{self.desc}: {self.n}/{self.total} units, elapsed {_fmt(el)}"
        if eta is not None and self.n < self.total:
            s += f", ETA {_fmt(eta)}"
        return s + (f" ({note})" if note else "")

    def update(self, note: str = "", n: int = 1) -> None:
        self.n += n
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.update(n)
            return
        now = time.perf_counter()
        if now - self.t_last >= self.interval and self.n < self.total:
            self.t_last = now
            print(self.line(note), file=self.stream, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.enabled and self.total > 1 and time.perf_counter() - self.t0 >= self.interval:
            print(self.line(), file=self.stream, flush=True)  # the closing count, if it took long

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
