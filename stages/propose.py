"""Stage ``propose``: object proposals for every target image, cached per segmenter.

    python -m stages.propose dataset=synth_hopev2 segmentor=classical

Reads the images of ``<root>/<targets_file>`` (``cfg.dataset``) through ``BopDataset``
**raw**, in the pixels of the image files (HOT3D: the raw fisheye stream, as GFreeDet does
and where the BOP toolkit evaluates, so every box that reaches a results file is a raw-pixel
box; gray datasets get gray repeated to 3 channels), runs
``cfg.segmentor`` and writes ``outputs/<ds>/proposals/<seg>/scene_NNNNNN.parquet`` (one work
unit per scene, resumable) and ``report.json``. On CUDA one untimed warm-up call runs first.

Faults: a missing or malformed scene-level file (``scene_camera.json``, the image folder, the
GT files for the oracle) fails that scene's unit, naming the file; a missing, empty, truncated
or undecodable image (or an oracle GT mask) is left out of its scene (``skip_item``, item
``scene_NNNNNN/im_NNNNNN``, the message names the file) while the rest of the scene is
proposed. Both land in ``report.json`` and in the scores' ``pipeline_failures``; the match
stage leaves such images out without counting them again. An image with no proposal is one
``proposal_id = -1`` row.
"""

from __future__ import annotations

import logging
import time

from omegaconf import OmegaConf

from pipeline.bop.dataset import BopDataset
from pipeline.cli import entry
from pipeline.config import dataset_out_dir, load_config
from pipeline.engine import (
    commit_inputs,
    open_stage_dir,
    run_units,
    skip_item,
    stage_main,
    unit_options,
    write_report,
)
from pipeline.models import build_segmenter
from pipeline.models.crops import to_model_image
from pipeline.models.segmenters.base import ImageContext
from pipeline.models.segmenters.store import (
    image_item,
    proposal_rows,
    targets_by_scene,
    write_proposals,
)
from pipeline.utils.files import FileFormatError
from pipeline.utils.inputs import not_recording

log = logging.getLogger("stages.propose")


def make_work(cfg):
    """``work(key)`` proposing one scene (also built in each engine worker); the segmenter is
    built at the first unit and kept."""
    ds = BopDataset.from_config(cfg.dataset)
    out = dataset_out_dir(cfg) / "proposals" / cfg.segmentor.name
    scenes = targets_by_scene(ds, cfg.dataset.targets_file)
    state: dict = {}

    def segmenter():
        if "seg" not in state:
            with not_recording():  # the model and its warm-up are no scene's inputs
                state["seg"] = build_segmenter(cfg.segmentor, cfg.device)
                if str(cfg.device).startswith("cuda") and scenes:
                    s0 = next(iter(scenes))
                    try:  # untimed warm-up; a bad first image is the unit's to report
                        img = to_model_image(ds.read_image(s0, scenes[s0][0], undistort=False),
                                             cfg.dataset.color)
                        state["seg"].propose(img, ImageContext(s0, scenes[s0][0], ds))
                    except FileFormatError as e:
                        log.warning("no CUDA warm-up: %s", e)
        return state["seg"]

    def work(key: str) -> None:
        sid = int(key.split("_")[1])
        seg = segmenter()
        ds.open_scene(sid, gt=seg.reads_gt)  # a bad scene-level file fails the whole scene
        rows = []
        for im_id in scenes[sid]:
            try:
                img = to_model_image(ds.read_image(sid, im_id, undistort=False),
                                     cfg.dataset.color)
                t0 = time.perf_counter()
                props = seg.propose(img, ImageContext(sid, im_id, ds))
            except FileFormatError as e:  # this image's file: left out, the scene goes on
                skip_item(image_item(sid, im_id), e)
                continue
            rows += proposal_rows(sid, im_id, props, time.perf_counter() - t0)
        commit_inputs()  # before the output is_done looks for: a kill between them redoes
        write_proposals(out / f"{key}.parquet", rows)

    return work


@stage_main("propose")
def main(argv: list[str]) -> int:
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    cfg = load_config(argv)
    ds = BopDataset.from_config(cfg.dataset)
    seg_name = cfg.segmentor.name
    out = open_stage_dir(dataset_out_dir(cfg) / "proposals" / seg_name,
                         {"dataset": OmegaConf.to_container(cfg.dataset),
                          "segmentor": OmegaConf.to_container(cfg.segmentor)}, cfg.engine)
    scenes = targets_by_scene(ds, cfg.dataset.targets_file)

    def path(key: str):
        return out / f"{key}.parquet"

    keys = [f"scene_{s:06d}" for s in scenes]
    report = run_units("propose", keys, make_work(cfg), is_done=lambda k: path(k).is_file(),
                       record_dir=out, **unit_options(cfg),
                       factory=("stages.propose:make_work", argv))
    write_report(out / "report.json", report.to_dict(), report)
    log.info("propose %s/%s: %d scenes done, %d resumed, %d failed, %d images skipped",
             cfg.dataset.name, seg_name, len(report.done), len(report.resumed),
             len(report.failed), len(report.skipped))
    return report.exit_code(bool(cfg.engine.get("strict", False)))


if __name__ == "__main__":
    entry(__name__, main)
