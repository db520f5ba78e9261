"""Run a stage's work units one by one, resumably, isolating failures.

A work unit is anything with a stable string key (an object id for onboarding, a scene or an
image for inference). ``run_units`` skips units whose ``is_done(key)`` says they are finished
(their outputs were written atomically), runs the rest, and records every failure with its
key, error type and message instead of aborting the run. The caller writes the report
(``RunReport.to_dict``) next to the stage's outputs, so counts of skipped and failed units
reach the final AP report.
"""

from __future__ import annotations

import logging
import time
import traceback
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass, field
from typing import Any

from tqdm import tqdm

log = logging.getLogger(__name__)


@dataclass
class UnitFailure:
    key: str
    error: str  # exception class name
    message: str


@dataclass
class RunReport:
    stage: str
    done: list[str] = field(default_factory=list)
    resumed: list[str] = field(default_factory=list)  # finished by an earlier run, not redone
    failed: list[UnitFailure] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def ok(self) -> bool:
        return not self.failed

    def to_dict(self) -> dict[str, Any]:
        return {
            "stage": self.stage,
            "n_done": len(self.done),
            "n_resumed": len(self.resumed),
            "n_failed": len(self.failed),
            "done": self.done,
            "resumed": self.resumed,
            "failed": [asdict(f) for f in self.failed],
            "seconds": round(self.seconds, 3),
        }


def run_units(
    stage: str,
    keys: Iterable[str],
    work: Callable[[str], Any],
    is_done: Callable[[str], bool] | None = None,
    fail_fast: bool = False,
    progress: bool = True,
) -> RunReport:
    """Run ``work(key)`` for every key not already done; collect failures.

    Args:
        stage: stage name, for logs and the report.
        keys: work-unit keys, in a deterministic order.
        work: does one unit and writes its outputs atomically; raises on failure.
        is_done: True when the unit's outputs already exist (resume); None: never.
        fail_fast: re-raise the first failure (for debugging) instead of recording it.
    """
    keys = list(keys)
    report = RunReport(stage=stage)
    t0 = time.perf_counter()
    for key in tqdm(keys, desc=stage, disable=not progress, leave=False):
        if is_done is not None and is_done(key):
            report.resumed.append(key)
            continue
        try:
            work(key)
        except KeyboardInterrupt:
            raise
        except Exception as e:  # one bad unit must not kill the run
            if fail_fast:
                raise
            msg = str(e) or repr(e)
            log.error("%s: unit %s failed: %s: %s", stage, key, type(e).__name__, msg)
            log.debug("%s", traceback.format_exc())
            report.failed.append(UnitFailure(key, type(e).__name__, msg))
        else:
            report.done.append(key)
    report.seconds = time.perf_counter() - t0
    if report.failed:
        log.warning("%s: %d of %d units failed (see the stage report)", stage,
                    len(report.failed), len(keys))
    return report
