"""Execution of work units: resumable, fault-isolating, local or distributed."""

from pipeline.engine.batching import BatchOOMError, run_batched
from pipeline.engine.local import RunReport, SkippedItem, UnitFailure, run_units, skip_item

__all__ = ["BatchOOMError", "RunReport", "SkippedItem", "UnitFailure", "run_batched",
           "run_units", "skip_item"]
