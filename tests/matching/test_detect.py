"""Detection selection (threshold, per-object NMS, max dets) against the reference NMS."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pipeline.matching.detect import bop_records, select_detections, sort_records
from pipeline.models.nms import nms, nms_reference


@pytest.mark.parametrize("seed", range(4))
def test_nms_matches_reference(seed):
    rng = np.random.default_rng(seed)
    n = 60
    xy = rng.uniform(0, 100, (n, 2))
    wh = rng.uniform(5, 40, (n, 2))
    boxes = np.concatenate([xy, xy + wh], 1)
    scores = rng.choice(np.linspace(0, 1, 15), n)  # ties on purpose
    labels = rng.integers(0, 3, n)
    for iou in (0.25, 0.5, 0.9):
        for lab in (None, labels):
            ref = nms_reference(boxes, scores, iou, lab)
            tl = None if lab is None else torch.from_numpy(lab)
            for matrix_max in (0, 1024):  # both code paths
                got = nms(torch.from_numpy(boxes), torch.from_numpy(scores), iou, tl,
                          matrix_max=matrix_max).numpy()
                np.testing.assert_array_equal(got, ref)
                got = nms(torch.from_numpy(boxes), torch.from_numpy(scores), iou, tl,
                          max_keep=5, matrix_max=matrix_max).numpy()
                np.testing.assert_array_equal(got, ref[:5])


def test_select_threshold_nms_per_object_and_max_dets():
    boxes = torch.tensor([[0, 0, 10, 10], [1, 1, 10, 10], [1, 1, 10, 10], [50, 50, 5, 5],
                          [60, 60, 5, 5]], dtype=torch.float32)
    scores = torch.tensor([0.9, 0.8, 0.7, 0.1, 0.5])
    objs = torch.tensor([1, 1, 2, 1, 3])
    det = select_detections(boxes, scores, objs, score_threshold=0.15, nms_iou=0.25,
                            max_dets=100)
    # box 1 is suppressed by box 0 (same object), box 2 is another object, box 3 below thr
    assert det.proposal_index.tolist() == [0, 2, 4]
    assert det.obj_ids.tolist() == [1, 2, 3]
    det2 = select_detections(boxes, scores, objs, 0.15, 0.25, max_dets=2)
    assert det2.proposal_index.tolist() == [0, 2]


def test_records_and_sorting():
    det = select_detections(torch.tensor([[5.0, 6, 7, 8], [0, 0, 2, 2]]), torch.tensor([.3, .6]),
                            torch.tensor([4, 2]))
    recs = bop_records(3, 9, det, 0.125)
    assert recs[0] == {"scene_id": 3, "image_id": 9, "category_id": 2, "score": pytest.approx(0.6),
                       "bbox": [0.0, 0.0, 2.0, 2.0], "time": 0.125}
    mixed = [dict(r, image_id=i) for i in (2, 1) for r in recs]
    s = sort_records(mixed)
    assert [(r["image_id"], r["category_id"]) for r in s] == [(1, 2), (1, 4), (2, 2), (2, 4)]
