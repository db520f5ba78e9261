"""Stage ``describe_templates``: descriptors of every template, cached to parquet.

    python -m stages.describe_templates dataset=synth_hopev2 descriptor=classical \
        onboarding=static_demo

Reads ``outputs/<ds>/templates/<source>/obj_XXXXXX/`` (``source = cfg.onboarding.source``) and
writes ``outputs/<ds>/descriptors/<descriptor>/<source>/templates.parquet`` (work units =
objects, kept under ``parts/`` so an interrupted run resumes) and ``report.json``. The folder
remembers the config and the templates' ``poses.json`` times, so re-rendered templates are
re-described. An object whose rendering failed (``templates/<source>/report.json``, counted
there) is left out and listed under ``left_out_upstream``, not failed a second time.
"""

from __future__ import annotations

import logging

import pandas as pd
from omegaconf import OmegaConf

from pipeline.cli import entry
from pipeline.config import dataset_out_dir, load_config
from pipeline.engine import (
    Finishing,
    commit_inputs,
    left_out_upstream,
    open_stage_dir,
    run_units,
    stage_main,
    unit_options,
    write_report,
)
from pipeline.models import build_descriptor
from pipeline.models.describe import describe_object_templates, template_objects
from pipeline.models.descriptors.store import COLUMNS, write_templates
from pipeline.utils.inputs import not_recording

log = logging.getLogger("stages.describe_templates")


def make_work(cfg):
    """``work(key)`` describing one object's templates (also built in each engine worker);
    returns the number of templates skipped for an empty mask. The descriptor is built at the
    first unit and kept."""
    source = cfg.onboarding.source
    tdir = dataset_out_dir(cfg) / "templates" / source
    parts = dataset_out_dir(cfg) / "descriptors" / cfg.descriptor.name / source / "parts"
    state: dict = {}

    def work(key: str) -> int:
        if "desc" not in state:
            with not_recording():  # the model is the stage's, not one object's input
                state["desc"] = build_descriptor(cfg.descriptor, cfg.device)
        rows, n_skip = describe_object_templates(tdir / key, int(key[4:]), state["desc"],
                                                 color=cfg.dataset.color)
        if not rows:
            raise ValueError(f"{tdir / key}: no template with a non-empty mask")
        commit_inputs()  # before the part is_done looks for
        write_templates(parts / f"{key}.parquet", rows)
        return n_skip

    return work


@stage_main("describe_templates")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    source = cfg.onboarding.source
    tdir = dataset_out_dir(cfg) / "templates" / source
    objs = template_objects(tdir)
    stamps = {f"obj_{o:06d}": (tdir / f"obj_{o:06d}" / "poses.json").stat().st_mtime_ns
              if (tdir / f"obj_{o:06d}" / "poses.json").is_file() else None for o in objs}
    out = open_stage_dir(
        dataset_out_dir(cfg) / "descriptors" / cfg.descriptor.name / source,
        {"descriptor": OmegaConf.to_container(cfg.descriptor), "color": cfg.dataset.color,
         "source": source, "templates": stamps}, cfg.engine)
    parts = out / "parts"

    keys = [f"obj_{o:06d}" for o in objs]
    # a folder the render stage failed to finish (and counted): left out here
    left_out = left_out_upstream("describe_templates", keys, tdir / "report.json",
                                 lambda k: (tdir / k / "poses.json").is_file(), "rendering")
    keys = [k for k in keys if k not in left_out]
    report = run_units("describe_templates", keys, make_work(cfg),
                       is_done=lambda k: (parts / f"{k}.parquet").is_file(), record_dir=out,
                       **unit_options(cfg), factory=("stages.describe_templates:make_work", argv))
    fin = Finishing("describe_templates")
    tables = [pd.read_parquet(parts / f"{k}.parquet") for k in keys
              if (parts / f"{k}.parquet").is_file()]
    if tables:
        with fin(str(out / "templates.parquet")):
            write_templates(out / "templates.parquet", pd.concat(tables, ignore_index=True)[
                list(COLUMNS)])
    rep = report.to_dict()
    rep["templates_skipped_empty_mask"] = report.returned  # per object described now
    rep["n_templates"] = int(sum(len(t) for t in tables))
    rep["left_out_upstream"] = {"units": left_out}
    rep.update(fin.report())
    write_report(out / "report.json", rep, report)
    log.info("describe_templates %s/%s/%s: %d objects, %d templates, %d failed",
             cfg.dataset.name, cfg.descriptor.name, source, len(tables), rep["n_templates"],
             len(report.failed))
    return fin.exit_code(report.exit_code(bool(cfg.engine.get("strict", False)))
                         if tables else 1)


if __name__ == "__main__":
    entry(__name__, main)
