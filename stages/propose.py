"""Stage ``propose``: object proposals for every target image, cached per segmenter.

    python -m stages.propose dataset=synth_hopev2 segmentor=classical

Reads the images of ``<root>/<targets_file>`` (``cfg.dataset``) through ``BopDataset``
**raw**, in the pixels of the image files (HOT3D: the raw fisheye stream; gray datasets get
gray repeated to 3 channels), runs ``cfg.segmentor`` and writes
``outputs/<ds>/proposals/<seg>/scene_NNNNNN.parquet`` (one work unit per scene, resumable) and
``report.json``. On CUDA one untimed warm-up call runs first (``pipeline.models.propose``).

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
from pathlib import Path

from omegaconf import OmegaConf

from pipeline.cli import entry
from pipeline.engine import Stage
from pipeline.layout import run_paths
from pipeline.models.propose import ProposeScenes, scene_keys

log = logging.getLogger("stages.propose")


def make_work(cfg, dataset=None):
    """``work(key)`` proposing one scene (a Ray or pool worker builds its own); ``dataset``:
    the stage process's, opened once (``Stage.make_work``), else opened here."""
    from pipeline.bop.dataset import BopDataset

    ds = BopDataset.from_config(cfg.dataset) if dataset is None else dataset
    return ProposeScenes(ds, cfg.segmentor, str(cfg.device),
                         cfg.dataset.color, cfg.dataset.targets_file, run_paths(cfg))


def summary(run, report, rep) -> None:
    log.info("propose %s/%s: %d scenes done, %d resumed, %d failed, %d images skipped",
             run.cfg.dataset.name, run.paths.segmentor, len(report.done), len(report.resumed),
             len(report.failed), len(report.skipped))


STAGE = Stage(
    "propose", factory="stages.propose:make_work", distributed=True,
    builds=("segmentor",),  # config groups whose back-end classes it builds (its code)
    folder=lambda run: run.paths.proposals,
    config=lambda run: {"dataset": OmegaConf.to_container(run.cfg.dataset),
                        "segmentor": OmegaConf.to_container(run.cfg.segmentor)},
    units=lambda run: scene_keys(run.work.scenes),
    is_done=lambda run, key: run.paths.proposal_file(key).is_file(),
    reads=lambda run: [Path(run.cfg.dataset.root)],
    summary=summary)
main = STAGE.main

if __name__ == "__main__":
    entry(__name__, main)
