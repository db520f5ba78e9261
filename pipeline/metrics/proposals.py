"""The segmenter's own recall: the share of GT instances covered by some proposal mask.

A non-ignored GT instance (``visib_fract >= score.visib_gt_min``, the scorer's rule) counts as
covered at threshold ``t`` when some proposal of its image has mask IoU >= ``t`` with its
*visible* mask (``mask_visib/``: what a segmenter can see). Ignored instances are neither
required nor counted. Masks are compared as COCO RLEs (``pycocotools.mask.iou``), the
proposals parquet's ``rle_counts`` as they are.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
from pycocotools import mask as mask_utils

THRESHOLDS = (0.5, 0.75)


def _rle(r: dict) -> dict:
    c = r["counts"]
    return {"size": [int(r["size"][0]), int(r["size"][1])],
            "counts": c.encode("ascii") if isinstance(c, str) else c}


def covered(gt_rles: Sequence[dict], prop_rles: Sequence[dict],
            thresholds: Sequence[float] = THRESHOLDS) -> np.ndarray:
    """bool [T, G]: GT instance g has a proposal with mask IoU >= thresholds[t]."""
    if not len(gt_rles):
        return np.zeros((len(thresholds), 0), bool)
    if not len(prop_rles):
        return np.zeros((len(thresholds), len(gt_rles)), bool)
    iou = np.asarray(mask_utils.iou([_rle(r) for r in prop_rles], [_rle(r) for r in gt_rles],
                                    [0] * len(gt_rles)), np.float64).reshape(len(prop_rles),
                                                                              len(gt_rles))
    best = iou.max(axis=0)
    return best[None, :] >= np.asarray(thresholds, np.float64)[:, None]


@dataclass
class ProposalRecall:
    thresholds: tuple[float, ...]
    recall: dict[float, float]  # threshold -> share of non-ignored GT covered (-1: no GT)
    n_gt: int
    n_images: int
    proposals_per_image: float
    per_image: dict[tuple[int, int], dict] = field(default_factory=dict)


def proposal_recall(images: Iterable[tuple[tuple[int, int], Sequence[dict], Sequence[bool],
                                           Sequence[dict]]],
                    thresholds: Sequence[float] = THRESHOLDS) -> ProposalRecall:
    """``images``: ``(key, gt RLEs, gt ignore flags, proposal RLEs)`` per test image."""
    hit = np.zeros(len(thresholds), np.int64)
    n_gt = n_img = n_prop = 0
    per: dict[tuple[int, int], dict] = {}
    for key, gts, ignore, props in images:
        keep = [g for g, ig in zip(gts, ignore, strict=True) if not ig]
        c = covered(keep, props, thresholds)
        hit += c.sum(axis=1)
        n_gt += len(keep)
        n_img += 1
        n_prop += len(props)
        per[key] = {"n_gt": len(keep), "n_proposals": len(props),
                    **{f"covered@{t}": int(c[i].sum()) for i, t in enumerate(thresholds)}}
    rec = {float(t): (float(hit[i] / n_gt) if n_gt else -1.0) for i, t in enumerate(thresholds)}
    return ProposalRecall(tuple(float(t) for t in thresholds), rec, n_gt, n_img,
                          n_prop / n_img if n_img else 0.0, per)
