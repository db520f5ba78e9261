"""Execution: work units, resumable and fault-isolating (``run_units``, ``dispatch``: one
process, ``local``; a pool of spawned processes, ``pool``, ``engine.workers``; a Ray actor pool,
``ray_pool``, ``engine=ray``); the stage runner that every entry point of ``stages/`` declares
itself to (``pipeline.engine.stage.Stage``); and the DAG scheduler over the stages
(``pipeline.engine.dag``, ``dvc repro``)."""

from pipeline.engine.batching import BatchOOMError, run_batched
from pipeline.engine.dispatch import run_units
from pipeline.engine.exit_status import Finishing, stage_main
from pipeline.engine.local import commit_inputs, skip_item
from pipeline.engine.lock import StageLockedError
from pipeline.engine.run_report import (
    RunReport,
    SkippedItem,
    UnitFailure,
    failed_units,
    left_out_upstream,
    skipped_items,
)
from pipeline.engine.stage import Stage, StageRun, Upstream, ray_options, unit_options
from pipeline.engine.state import open_stage_dir, write_report

__all__ = ["BatchOOMError", "Finishing", "RunReport", "SkippedItem", "Stage", "StageLockedError",
           "StageRun", "UnitFailure", "Upstream", "commit_inputs", "failed_units",
           "left_out_upstream", "open_stage_dir", "ray_options", "run_batched", "run_units",
           "skip_item", "skipped_items", "stage_main", "unit_options", "write_report"]
