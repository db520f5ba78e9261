"""From scored proposals to detections: threshold, per-object NMS, top ``max_dets``.

Boxes are the proposals' tight mask boxes ``[x, y, w, h]`` with ``w = max col - min col + 1``
(the BOP toolkit's GT box convention; the amodal box of a visible mask is approximated by its
tight box, as CNOS and GFreeDet do). NMS compares the continuous boxes
``[x, y, x + w, y + h]`` of the same object at IoU ``nms_iou``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pipeline.models.nms import nms


@dataclass
class Detections:
    obj_ids: np.ndarray  # int64 [K]
    scores: np.ndarray  # float32 [K]
    boxes_xywh: np.ndarray  # float32 [K, 4]
    proposal_index: np.ndarray  # int64 [K] row into the image's proposals


def select_detections(
    boxes_xywh: torch.Tensor,  # float [N, 4]
    scores: torch.Tensor,  # float [N]
    obj_ids: torch.Tensor,  # int64 [N]
    score_threshold: float = 0.15,
    nms_iou: float = 0.25,
    max_dets: int = 100,
) -> Detections:
    """Keep score > threshold, NMS per object, the ``max_dets`` best (descending score)."""
    keep = torch.nonzero(scores > score_threshold).flatten()
    b = boxes_xywh[keep].float()
    xyxy = torch.cat([b[:, :2], b[:, :2] + b[:, 2:]], dim=1)
    k2 = nms(xyxy, scores[keep], nms_iou, labels=obj_ids[keep])[:max_dets]
    sel = keep[k2].cpu()
    return Detections(obj_ids[sel].cpu().numpy().astype(np.int64),
                      scores[sel].cpu().numpy().astype(np.float32),
                      boxes_xywh[sel].cpu().numpy().astype(np.float32),
                      sel.numpy().astype(np.int64))


def bop_records(scene_id: int, im_id: int, det: Detections, time_s: float,
                segmentations: list[dict] | None = None) -> list[dict]:
    """BOP results records of one image; every record carries the same ``time``."""
    recs = []
    for i in range(len(det.scores)):
        r = {"scene_id": int(scene_id), "image_id": int(im_id),
             "category_id": int(det.obj_ids[i]), "score": float(det.scores[i]),
             "bbox": [float(v) for v in det.boxes_xywh[i]], "time": float(time_s)}
        if segmentations is not None:
            r["segmentation"] = segmentations[i]
        recs.append(r)
    return recs


def sort_records(records: list[dict]) -> list[dict]:
    """Deterministic order: scene, image, descending score, category, box."""
    return sorted(records, key=lambda r: (r["scene_id"], r["image_id"], -r["score"],
                                          r["category_id"], tuple(r["bbox"])))
