"""Work units in a pool of spawned processes, for stages whose units are CPU-bound.

``run_units(..., workers=N, factory=("stages.fit_gaussians:make_work", overrides))`` lands
here when more than one unit is pending. Each worker is a fresh (spawned) process: it composes
the config from the stage's Hydra overrides, builds its own ``work`` with the factory, and
runs one unit at a time through ``run_units`` (so failures, skipped items and their records
behave exactly as in one process). Torch threads are shared out (``torch.set_num_threads``:
the parent's count divided by the workers, at least 1). The merged report lists units in key
order, as a serial run's; a unit's outputs do not depend on which worker made it (every unit
draws from its own seed).

Spawn, not fork: Embree's thread pool, OpenMP and CUDA do not survive a fork.
"""

from __future__ import annotations

import importlib
import logging
import multiprocessing as mp
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from pipeline.engine.progress import Progress

log = logging.getLogger(__name__)
_WORKER: dict[str, Any] = {}


def _die_with_parent() -> None:
    """Linux: the worker is killed when the stage process dies (SIGTERM, SIGKILL, a crash),
    so that a stopped run leaves no worker computing on (elsewhere: they end at their next
    task, whose pipe is gone)."""
    import ctypes
    import signal
    import sys

    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, int(signal.SIGKILL))  # PDEATHSIG
        except OSError:
            pass


def _init(factory: str, overrides: list[str], threads: int) -> None:
    _die_with_parent()
    import torch

    from pipeline.config import load_config

    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    torch.set_num_threads(threads)
    module, func = factory.split(":")
    _WORKER["work"] = getattr(importlib.import_module(module), func)(load_config(overrides))


def _one(args: tuple[str, str, str | None]):
    from pipeline.engine.local import run_units

    stage, key, record_dir = args
    return run_units(stage, [key], _WORKER["work"], None, fail_fast=False, progress=False,
                     record_dir=record_dir)


def run_units_pool(stage: str, keys: Sequence[str], pending: Sequence[str],
                   factory: tuple[str, Sequence[str]], workers: int, fail_fast: bool,
                   progress: bool, record_dir: str | Path | None,
                   load_skips: Callable[[str], list]):
    """The ``run_units`` report of ``keys``, running ``pending`` in ``workers`` processes."""
    import torch

    from pipeline.engine.local import RunReport

    t0 = time.perf_counter()
    report = RunReport(stage=stage)
    todo = set(pending)
    report.resumed = [k for k in keys if k not in todo]
    n = min(int(workers), len(pending))
    threads = max(1, torch.get_num_threads() // n)
    rec = None if record_dir is None else str(record_dir)
    parts = {}
    bar = Progress(stage, len(keys), enabled=progress)
    bar.update(n=len(report.resumed))
    ctx = mp.get_context("spawn")
    with ctx.Pool(n, _init, (factory[0], list(factory[1]), threads)) as pool:
        try:
            for key, r in zip(pending, pool.imap(_one, [(stage, k, rec) for k in pending]),
                              strict=True):
                parts[key] = r
                bar.update(key)
                if fail_fast and r.failed:
                    f = r.failed[0]
                    raise RuntimeError(f"{stage}: unit {f.key} failed: {f.error}: {f.message}")
        except BaseException:
            pool.terminate()
            raise
        pool.close()
        pool.join()
    bar.close()
    for k in keys:  # key order, as a serial run reports
        if k not in todo:
            report.skipped += load_skips(k)
        elif k in parts:
            report.done += parts[k].done
            report.failed += parts[k].failed
            report.skipped += parts[k].skipped
            report.returned.update(parts[k].returned)
    report.seconds = time.perf_counter() - t0
    if report.failed:
        log.warning("%s: %d of %d units failed (see the stage report)", stage,
                    len(report.failed), len(keys))
    return report
