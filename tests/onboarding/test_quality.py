"""The GT-free check of onboarding masks (pipeline.onboarding.quality): exact masks of the toy
scene pass, masks that leak onto the desk or lose the object in some views are flagged."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from pipeline.config import load_config
from pipeline.onboarding.masks import build_check
from pipeline.onboarding.quality import mask_quality
from tests.onboarding.toy_scene import render_sequence


@pytest.fixture(scope="module")
def toy():
    seq, _ = render_sequence(n_frames=16, width=160, height=120, seed=3)
    return seq


@pytest.fixture(scope="module")
def check():
    return build_check(load_config([]).mask_check)


def _score(seq, masks, check):
    return mask_quality(seq.images, masks, seq.cameras, seq.R, seq.t_mm, check)


def test_exact_masks_pass(toy, check):
    q = _score(toy, toy.gt_masks, check)
    assert not q["flagged"] and q["reason"] is None
    assert q["score"] >= check.threshold, q
    assert len(q["frame_consistency"]) == len(toy.gt_masks)
    assert 0.0 <= q["separability"] <= 1.0


def test_masks_leaking_onto_the_desk_are_flagged(toy, check):
    rng = np.random.default_rng(0)
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (31, 31))
    bad = []
    for i, m in enumerate(toy.gt_masks):  # every other frame spills far onto the desk
        if i % 2:
            m = cv2.dilate(m.astype(np.uint8), k) > 0
            m = np.roll(m, int(rng.integers(-15, 15)), axis=1)
        bad.append(m)
    q = _score(toy, bad, check)
    assert q["flagged"] and "consistency" in q["reason"], q
    good = _score(toy, toy.gt_masks, check)
    fc = np.array(q["frame_consistency"])
    assert fc[1::2].mean() < fc[0::2].mean() < good["consistency"] + 1e-6


def test_masks_that_lose_the_object_are_flagged(toy, check):
    bad = [m if i % 3 else np.zeros_like(m) for i, m in enumerate(toy.gt_masks)]
    shrunk = [cv2.erode(m.astype(np.uint8), np.ones((9, 9), np.uint8)) > 0 if i % 2 else m
              for i, m in enumerate(bad)]
    q = _score(toy, shrunk, check)
    assert q["flagged"], q


def test_mostly_empty_masks_say_so(toy, check):
    masks = [np.zeros_like(m) for m in toy.gt_masks]
    q = _score(toy, masks, check)
    assert q["flagged"] and q["score"] == 0.0 and "empty" in q["reason"]
