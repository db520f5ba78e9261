"""Execution of work units: resumable, fault-isolating, local or distributed."""

from pipeline.engine.batching import BatchOOMError, run_batched
from pipeline.engine.local import (
    RunReport,
    SkippedItem,
    UnitFailure,
    commit_inputs,
    failed_units,
    left_out_upstream,
    run_units,
    skip_item,
    skipped_items,
)
from pipeline.engine.lock import StageLockedError
from pipeline.engine.stage import Finishing, stage_main
from pipeline.engine.state import open_stage_dir, write_report

__all__ = ["BatchOOMError", "Finishing", "RunReport", "SkippedItem", "StageLockedError",
           "UnitFailure", "commit_inputs", "failed_units", "left_out_upstream",
           "open_stage_dir", "run_batched", "run_units", "skip_item", "skipped_items",
           "stage_main", "unit_options", "write_report"]


def unit_options(cfg) -> dict:
    """``run_units`` keyword arguments from ``cfg.engine``: fail_fast, progress, redo."""
    e = cfg.engine
    return {"fail_fast": bool(e.fail_fast), "progress": bool(e.progress),
            "redo": bool(e.get("redo", False))}
