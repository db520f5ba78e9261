"""Stage ``onboard_masks``: object masks of every static onboarding frame.

    python -m stages.onboard_masks dataset=synth_hopev2 [onboard_masks=grabcut_hull|sam|gt]

Reads each ``onboarding_static/obj_XXXXXX_<side>`` through ``BopDataset`` (images, intrinsics
and object poses only; never the models), estimates the masks with ``cfg.onboard_masks`` and
writes ``outputs/<ds>/onboarding_masks/obj_XXXXXX_<side>/NNNNNN.png`` + ``iou.json`` (one work
unit per sequence, resumable), then ``metrics.json`` (IoU vs the shipped masks where they exist)
and ``report.json``.
"""

from __future__ import annotations

import logging

from omegaconf import OmegaConf

from pipeline.bop.dataset import BopDataset
from pipeline.cli import entry
from pipeline.config import dataset_out_dir, load_config
from pipeline.engine import (
    Finishing,
    open_stage_dir,
    run_units,
    stage_main,
    unit_options,
    write_report,
)
from pipeline.onboarding.masks import format_table, run_sequence, sequence_keys, summarize
from pipeline.onboarding.sequence import parse_sequence_key
from pipeline.utils.files import write_json

log = logging.getLogger("stages.onboard_masks")


def make_work(cfg):
    """``work(key)`` for one onboarding sequence (also built in each engine worker)."""
    ds = BopDataset.from_config(cfg.dataset)
    out = dataset_out_dir(cfg) / "onboarding_masks"
    state: dict = {}

    def work(key: str) -> None:
        obj_id, side = parse_sequence_key(key)
        run_sequence(ds, obj_id, side, cfg.onboard_masks, out, str(cfg.device), int(cfg.seed),
                     state)

    return work


@stage_main("onboard_masks")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    ds = BopDataset.from_config(cfg.dataset)
    out = open_stage_dir(dataset_out_dir(cfg) / "onboarding_masks",
                         {"dataset": OmegaConf.to_container(cfg.dataset),
                          "onboard_masks": OmegaConf.to_container(cfg.onboard_masks),
                          "seed": int(cfg.seed)}, cfg.engine)
    keys = sequence_keys(ds)
    report = run_units("onboard_masks", keys, make_work(cfg),
                       is_done=lambda k: (out / k / "iou.json").is_file(), record_dir=out,
                       **unit_options(cfg), workers=int(cfg.engine.get("workers", 1)),
                       factory=("stages.onboard_masks:make_work", argv))
    metrics = summarize(out, keys)
    metrics["method"] = str(cfg.onboard_masks.method)
    metrics["n_failed"] = len(report.failed)
    fin = Finishing("onboard_masks")
    with fin(str(out / "metrics.json")):
        write_json(out / "metrics.json", metrics)
    rep = report.to_dict()
    rep.update(fin.report())
    write_report(out / "report.json", rep, report)
    print(format_table(metrics))
    log.info("onboard_masks %s (%s): %d sequences done, %d resumed, %d failed", cfg.dataset.name,
             cfg.onboard_masks.method, len(report.done), len(report.resumed), len(report.failed))
    return fin.exit_code(report.exit_code(bool(cfg.engine.get("strict", False))))


if __name__ == "__main__":
    entry(__name__, main)
