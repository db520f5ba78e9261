"""Matching one image's proposals (stage ``match``): crops, descriptors, scores, detections.

Per-image time written to the results = the segmenter's seconds (from the proposals parquet)
+ the seconds of this function (crops, descriptors, matching, selection), measured with
``time.perf_counter`` after a device synchronisation. Reading the image from disk is not
counted (BOP counts processing time; I/O is the same for every method).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pandas as pd
import torch

from pipeline.engine.batching import run_batched
from pipeline.formats.descriptors import decode_descriptor_arrays
from pipeline.formats.proposals import Proposals
from pipeline.matching.detect import Detections, select_detections
from pipeline.matching.scoring import TemplateBank, score_proposals
from pipeline.models.crops import make_crops, make_crops_torch
from pipeline.models.descriptors.base import Descriptor


def bank_from_table(df: pd.DataFrame, device: str = "cpu") -> TemplateBank:
    """A ``TemplateBank`` from the template descriptor parquet table."""
    cls, patches, valid = decode_descriptor_arrays(df)
    return TemplateBank.build(df["obj_id"].to_numpy(), df["template_id"].to_numpy(), cls,
                              patches, valid, device=device)


@dataclass
class ImageMatch:
    detections: Detections
    seconds: float  # crops + descriptors + matching
    n_proposals: int
    describe_seconds: float = 0.0  # crops + descriptors: the rest of ``seconds`` is matching


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def resolve_scoring(scoring: str, source: str) -> str:
    """``matching.scoring``: ``auto`` is ``cnos`` for CAD templates (the ``cnos-*`` rows: CNOS's
    method) and ``gfreedet`` otherwise (the paper's global + local score)."""
    if scoring == "auto":
        return "cnos" if source == "cad" else "gfreedet"
    if scoring not in ("gfreedet", "cnos"):
        raise ValueError(f"matching.scoring={scoring!r}: expected auto, gfreedet or cnos")
    return scoring


def match_image(image: np.ndarray, props: Proposals, descriptor: Descriptor,
                bank: TemplateBank, mcfg, *, source: str, what: str = "an image"
                ) -> ImageMatch:
    """Detections of one image (``image`` uint8 [H, W, 3], already colour-converted);
    ``source`` the template source of ``bank`` (``templates.source``: ``matching.scoring``
    auto picks CNOS's method for ``cad``; no default, so that no caller scores CAD templates
    the paper's way by leaving it out), ``what`` names the image in error messages."""
    dev = bank.cls.device
    _sync(dev)
    t0 = time.perf_counter()
    n = len(props)
    if n == 0:
        det = Detections(np.zeros(0, np.int64), np.zeros(0, np.float32),
                         np.zeros((0, 4), np.float32), np.zeros(0, np.int64))
        return ImageMatch(det, time.perf_counter() - t0, 0)
    cls_l, pat_l, val_l = [], [], []
    step = int(mcfg.proposal_batch)
    backend = str(mcfg.crop_backend)
    if backend not in ("auto", "cv2", "torch"):
        raise ValueError(f"matching.crop_backend={backend!r}: expected auto, cv2 or torch")
    on_device = backend == "torch" or (backend == "auto" and dev.type == "cuda")
    if on_device:
        img_t = torch.from_numpy(image).to(dev)
        masks_t = torch.from_numpy(props.masks).to(dev)

    def describe(i0: int, i1: int):
        if on_device:
            crops, cmasks = make_crops_torch(img_t, masks_t[i0:i1], props.boxes_xywh[i0:i1],
                                             descriptor.crop_size, fill=descriptor.crop_fill,
                                             style=descriptor.crop_style)
        else:
            crops, cmasks = make_crops(image, props.masks[i0:i1], props.boxes_xywh[i0:i1],
                                       descriptor.crop_size, fill=descriptor.crop_fill,
                                       style=descriptor.crop_style)
        return descriptor.describe(crops, cmasks)

    # out of GPU memory: the proposal batch is halved and retried (pipeline.engine.batching)
    for c, p, v in run_batched(describe, n, step, f"descriptor over {n} proposals of {what}"):
        cls_l.append(c)
        pat_l.append(p)
        val_l.append(v)
    _sync(dev)
    t_desc = time.perf_counter() - t0
    scoring = resolve_scoring(str(mcfg.scoring), source)
    ms = score_proposals(torch.cat(cls_l), torch.cat(pat_l), torch.cat(val_l), bank,
                         top_k=int(mcfg.top_k), visible_ratio=bool(mcfg.visible_ratio),
                         scoring=scoring, local_rule=str(mcfg.local_rule))
    boxes = torch.from_numpy(np.array(props.boxes_xywh, np.float32)).to(dev)
    det = select_detections(boxes, ms.score, ms.obj_id, float(mcfg.score_threshold),
                            float(mcfg.nms_iou), int(mcfg.max_dets), style=scoring)
    _sync(dev)
    return ImageMatch(det, time.perf_counter() - t0, n, t_desc)


