"""COCOeval's parameters and results as arrays, shared by the three bbox evaluators.

``cocoeval_bop`` (pycocotools, faster-coco-eval) and ``fast_eval`` (numpy) both read their
defaults from here and return ``CocoEvalArrays``; ``summarize`` turns those into
pycocotools' 12 stats. Nothing here depends on an evaluator, so neither evaluator module
imports the other's.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

# pycocotools' defaults, built the way pycocotools builds them (np.linspace, not arange), so
# that the IoU thresholds compare bit-equal to the stock ones (summarize() finds AP50/AP75
# with ``iouThr == p.iouThrs``).
COCO_IOU_THRS = np.linspace(0.5, 0.95, int(np.round((0.95 - 0.5) / 0.05)) + 1, endpoint=True)
COCO_REC_THRS = np.linspace(0.0, 1.00, int(np.round((1.00 - 0.0) / 0.01)) + 1, endpoint=True)
AREA_LABELS = ("all", "small", "medium", "large")


@dataclass
class CocoEvalArrays:
    """What COCOeval.accumulate produces, plus the parameters it used.

    precision: float64 [T, R, K, A, M], -1 where a category has no non-ignored GT.
    recall:    float64 [T, K, A, M].
    """

    precision: np.ndarray  # [T, R, K, A, M]
    recall: np.ndarray  # [T, K, A, M]
    iou_thrs: np.ndarray  # [T]
    rec_thrs: np.ndarray  # [R]
    cat_ids: list[int]  # [K]
    area_labels: list[str]  # [A]
    max_dets: list[int]  # [M]
    stats: np.ndarray | None = None  # [12] pycocotools' own summarize(), reference path only


def coco_iou_thresholds(values: Sequence[float] | None) -> np.ndarray:
    """Config IoU thresholds as an array; pycocotools' own array when they are its defaults."""
    if values is None:
        return COCO_IOU_THRS.copy()
    thr = np.asarray(list(values), dtype=np.float64)
    if thr.shape == COCO_IOU_THRS.shape and np.allclose(thr, COCO_IOU_THRS, atol=1e-9):
        return COCO_IOU_THRS.copy()
    if thr.ndim != 1 or thr.size == 0 or np.any((thr <= 0) | (thr > 1)):
        raise ValueError(f"score.iou_thresholds must be a non-empty list in (0, 1], got {values}")
    return thr


@dataclass
class Detections:
    """Detections as flat arrays, in record order (= COCO detection id order)."""

    image_id: np.ndarray  # int64 [D]
    category_id: np.ndarray  # int64 [D]
    bbox: np.ndarray  # float64 [D, 4] x, y, w, h
    score: np.ndarray  # float64 [D]

    @staticmethod
    def from_dicts(dets: Sequence[dict]) -> Detections:
        return Detections(
            np.array([d["image_id"] for d in dets], np.int64).reshape(-1),
            np.array([d["category_id"] for d in dets], np.int64).reshape(-1),
            np.array([d["bbox"] for d in dets], np.float64).reshape(-1, 4),
            np.array([d["score"] for d in dets], np.float64).reshape(-1))

    def to_dicts(self) -> list[dict]:
        return [{"image_id": i, "category_id": c, "bbox": b, "score": s} for i, c, b, s in
                zip(self.image_id.tolist(), self.category_id.tolist(), self.bbox.tolist(),
                    self.score.tolist(), strict=True)]

    def __len__(self) -> int:
        return int(self.score.size)


def summarize(arr: CocoEvalArrays) -> np.ndarray:
    """pycocotools' ``_summarizeDets`` on accumulated arrays: the 12 stats, float64 [12].

    Each stat is the mean of the entries > -1 of ``precision[t, :, k, a, m]`` (AP) or
    ``recall[t, k, a, m]`` (AR) over the selected IoU thresholds and all categories; -1 when
    there is none. Since a category's entries are all -1 or all set, AP = mean over the
    categories with non-ignored GT of the per-category AP (what BOP reports).
    """
    m0, m1, m2 = arr.max_dets

    def one(ap: bool, iou: float | None = None, area: str = "all", md: int = m2) -> float:
        if md not in arr.max_dets:  # pycocotools: empty selection -> -1
            return -1.0
        a = arr.area_labels.index(area)
        m = arr.max_dets.index(md)
        s = arr.precision[:, :, :, a, m] if ap else arr.recall[:, :, a, m]
        if iou is not None:
            s = s[np.where(iou == arr.iou_thrs)[0]]
        valid = s[s > -1]
        return -1.0 if valid.size == 0 else float(np.mean(valid))

    return np.array([
        one(True, md=100),  # pycocotools' _summarize(1): maxDets=100 literally
        one(True, 0.5), one(True, 0.75),
        one(True, area="small"), one(True, area="medium"), one(True, area="large"),
        one(False, md=m0), one(False, md=m1), one(False, md=m2),
        one(False, area="small"), one(False, area="medium"), one(False, area="large"),
    ])
