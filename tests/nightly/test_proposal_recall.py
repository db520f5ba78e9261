"""Proposal recall on hand-made masks."""

import numpy as np
import pytest

from pipeline.masks import rle_encode
from pipeline.metrics.proposals import covered, proposal_recall


def _box(h, w, y0, y1, x0, x1):
    m = np.zeros((h, w), bool)
    m[y0:y1, x0:x1] = True
    return rle_encode(m)


H = W = 40


def test_covered_by_iou_thresholds():
    gt = [_box(H, W, 0, 10, 0, 10)]  # 100 px
    exact = _box(H, W, 0, 10, 0, 10)
    # 10 x 6 inside the GT: IoU 60 / 100 = 0.6 -> covered at 0.5, not at 0.75
    partial = _box(H, W, 0, 10, 0, 6)
    # 10 x 8 = 80 px inside, IoU 0.8 -> covered at both
    most = _box(H, W, 0, 10, 0, 8)
    # 10 x 12 covering it: IoU 100 / 120 = 0.833
    bigger = _box(H, W, 0, 10, 0, 12)
    far = _box(H, W, 30, 40, 30, 40)
    assert covered(gt, [exact]).tolist() == [[True], [True]]
    assert covered(gt, [partial]).tolist() == [[True], [False]]
    assert covered(gt, [most]).tolist() == [[True], [True]]
    assert covered(gt, [bigger]).tolist() == [[True], [True]]
    assert covered(gt, [far]).tolist() == [[False], [False]]
    assert covered(gt, [far, partial]).tolist() == [[True], [False]]  # the best proposal counts
    assert covered(gt, []).tolist() == [[False], [False]]
    # IoU exactly 0.5: 10 x 5 inside the 10 x 10 GT -> covered at 0.5 (>=)
    assert covered(gt, [_box(H, W, 0, 10, 0, 5)]).tolist() == [[True], [False]]


def test_recall_over_images_ignores_the_ignored_gt():
    a = _box(H, W, 0, 10, 0, 10)
    b = _box(H, W, 20, 30, 20, 30)
    c = _box(H, W, 0, 10, 30, 40)
    images = [
        # image 1: GT a (found exactly), GT b (found at IoU 0.6), GT c ignored (not found)
        ((1, 0), [a, b, c], [False, False, True], [a, _box(H, W, 20, 30, 20, 26)]),
        # image 2: GT a not found, 3 proposals elsewhere
        ((1, 1), [a], [False], [b, c, _box(H, W, 30, 40, 0, 5)]),
        # image 3: no GT, no proposals
        ((1, 2), [], [], []),
    ]
    r = proposal_recall(images)
    assert r.n_gt == 3 and r.n_images == 3
    assert r.recall[0.5] == pytest.approx(2 / 3)
    assert r.recall[0.75] == pytest.approx(1 / 3)
    assert r.proposals_per_image == pytest.approx(5 / 3)
    assert r.per_image[(1, 0)] == {"n_gt": 2, "n_proposals": 2, "covered@0.5": 2,
                                   "covered@0.75": 1}


def test_no_gt_gives_minus_one():
    r = proposal_recall([((1, 0), [], [], [_box(H, W, 0, 5, 0, 5)])])
    assert r.recall == {0.5: -1.0, 0.75: -1.0} and r.proposals_per_image == 1
