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
           "open_stage_dir", "ray_options", "run_batched", "run_units", "skip_item",
           "skipped_items", "stage_main", "unit_options", "write_report"]


def unit_options(cfg) -> dict:
    """``run_units`` keyword arguments from ``cfg.engine``: fail_fast, progress, redo, and
    with ``engine=ray`` (``conf/engine/ray.yaml``) ``ray``: the options of the Ray actor pool
    (``pipeline.engine.ray_pool``) that then runs the units of every stage passing a
    ``factory``."""
    e = cfg.engine
    out = {"fail_fast": bool(e.fail_fast), "progress": bool(e.progress),
           "redo": bool(e.get("redo", False))}
    if e.get("name") == "ray":
        out["ray"] = ray_options(cfg)
    return out


def ray_options(cfg) -> dict:
    """``cfg.engine.ray`` as plain data; ``num_gpus_per_actor: null`` becomes 1 with
    ``device=cuda*`` and 0 on the CPU."""
    from omegaconf import OmegaConf

    opts = OmegaConf.to_container(cfg.engine.ray, resolve=True)
    if opts.get("num_gpus_per_actor") is None:
        opts["num_gpus_per_actor"] = 1 if str(cfg.get("device", "cpu")).startswith("cuda") else 0
    return opts
