"""Execution of work units: resumable, fault-isolating, local or distributed."""

from pipeline.engine.local import RunReport, UnitFailure, run_units

__all__ = ["RunReport", "UnitFailure", "run_units"]
