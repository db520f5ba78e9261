"""Execution of work units: resumable, fault-isolating, local or distributed."""

from pipeline.engine.batching import BatchOOMError, run_batched
from pipeline.engine.local import (
    RunReport,
    SkippedItem,
    UnitFailure,
    failed_units,
    left_out_upstream,
    run_units,
    skip_item,
    skipped_items,
    write_report,
)

__all__ = ["BatchOOMError", "RunReport", "SkippedItem", "UnitFailure", "failed_units",
           "left_out_upstream", "run_batched", "run_units", "skip_item", "skipped_items",
           "write_report"]
