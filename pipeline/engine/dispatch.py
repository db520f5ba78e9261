"""``run_units``: which units of a stage run, in what order, and on which engine.

A work unit is anything with a stable string key (an object id for onboarding, a scene or an
image for inference). ``run_units`` decides resume -- a unit is done only if ``is_done(key)``
(its outputs exist) *and* its record (``<record_dir>/.done/<unit key>.json``,
``pipeline.engine.unit_record``) exists, was made by the stage's code as it is now, and every
file in it is as it was: an input that changed since (an image restored after a first run
skipped it, a model edited), a truncated or edited output, or a change to the stage's code
makes the unit redo; ``redo=True`` (``engine.redo``) redoes every unit; deleting one
``.done/<unit key>.json`` redoes that unit -- and the order (with ``cost``: longest first),
then hands the pending units to one engine:

- ``pipeline.engine.ray_pool`` (``ray=``, ``engine=ray``): a Ray actor pool;
- ``pipeline.engine.pool`` (``workers > 1``, more than one unit pending): spawned processes;
- ``pipeline.engine.local`` (otherwise): the serial loop in this process.

Each pool worker and actor runs its units through the serial loop, one at a time, so
failures, skipped items and records behave the same everywhere, and the report
(``pipeline.engine.run_report.RunReport``) lists the units in key order whichever ran them.
The caller writes the report (``RunReport.to_dict``) next to the stage's outputs, so counts of
skipped and failed units reach the final AP report.

This module stands above the three engines: they import the report types from
``run_report`` and the serial loop from ``local``, never this module.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pipeline.engine.pool as pool
import pipeline.engine.ray_pool as ray_pool
from pipeline.engine.local import run_serial
from pipeline.engine.run_report import RunReport
from pipeline.engine.unit_record import Records

log = logging.getLogger(__name__)


def run_units(
    stage: str,
    keys: Iterable[str],
    work: Callable[[str], Any],
    is_done: Callable[[str], bool] | None = None,
    fail_fast: bool = False,
    progress: bool = True,
    record_dir: str | Path | Records | None = None,
    redo: bool = False,
    workers: int = 1,
    factory: tuple[str, Sequence[str] | Mapping[str, Any]] | None = None,
    cost: Callable[[str], float] | None = None,
    ray: Mapping[str, Any] | None = None,
) -> RunReport:
    """Run ``work(key)`` for every key not already done; collect failures and skipped items.

    Args:
        stage: stage name, for logs and the report.
        keys: work-unit keys, in a deterministic order.
        work: does one unit and writes its outputs atomically; raises on failure; calls
            ``skip_item`` for items it leaves out.
        is_done: True when the unit's outputs already exist (resume); None: never.
        fail_fast: re-raise the first failure (for debugging) instead of recording it.
        record_dir: the stage's output folder, or its ``Records`` (with the code digest
            and the roots of relative paths): skipped items persist under ``.skipped/``
            there (resumed units report them again) and each finished unit's record under
            ``.done/`` (a unit whose inputs, outputs or code changed is redone). None: kept
            in memory only, and ``is_done`` alone decides.
        redo: redo every unit, done or not (``engine.redo``).
        workers: with ``factory``, run the pending units in that many spawned processes
            (``pipeline.engine.pool``); the report is the same as a serial run's.
        factory: ``("module:function", overrides)``: each worker composes the config from
            ``overrides`` and calls ``function(cfg)`` to get its ``work`` (a plain mapping
            instead of overrides: ``function(mapping)``; ``pool.factory_work``).
        cost: an estimate of each unit's run time (any unit: a file size, a count); with
            workers or Ray actors, the pending units are handed out longest first (LPT), so
            that a long unit does not start last and leave the other workers idle. Outputs and
            the report do not depend on it.
        ray: with ``factory``, ``cfg.engine.ray`` (``engine=ray``, passed by
            ``unit_options``): the pending units run on a Ray actor pool
            (``pipeline.engine.ray_pool``) instead, each actor building its ``work`` from the
            factory; ``workers`` does not apply.
    """
    keys = list(keys)
    records = Records.of(record_dir)

    def resumable(key: str) -> bool:  # finished, by this code, from the inputs there now
        return (not redo and is_done is not None and is_done(key)
                and (records is None or records.check(stage, key)))

    if factory is not None and (ray is not None or workers > 1):
        pending = [k for k in keys if not resumable(k)]
        if cost is not None:  # longest first; ties keep key order (sorted is stable)
            pending = sorted(pending, key=lambda k: -float(cost(k)))
        if ray is not None:
            if pending:
                return ray_pool.run_units_ray(stage, keys, pending, factory, ray,
                                              fail_fast=fail_fast, progress=progress,
                                              record_dir=record_dir)
        elif len(pending) > 1:
            return pool.run_units_pool(stage, keys, pending, factory, workers,
                                       fail_fast=fail_fast, progress=progress,
                                       record_dir=record_dir, work=work)
    report = run_serial(stage, keys, work, resumable, fail_fast=fail_fast, progress=progress,
                        record_dir=record_dir)
    if report.skipped:
        log.warning("%s: %d items skipped inside finished units (see the stage report)",
                    stage, len(report.skipped))
    return report
