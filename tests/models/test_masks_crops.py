"""Crops of proposals and templates, valid patches."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pipeline.masks import bboxes_plus1
from pipeline.models.crops import make_crops, make_crops_torch, to_model_image
from pipeline.models.descriptors.base import valid_patches


def test_crop_masked_resized_centred():
    img = np.full((100, 120, 3), 200, np.uint8)
    masks = np.zeros((1, 100, 120), bool)
    masks[0, 10:30, 20:100] = True  # 80 x 20 box
    img[10:30, 20:100] = (255, 0, 0)
    img[0:5, 0:5] = 10  # outside the mask: must not appear
    crops, cm = make_crops(img, masks, bboxes_plus1(masks), size=224)
    assert crops.shape == (1, 3, 224, 224) and cm.shape == (1, 224, 224)
    ys, xs = np.nonzero(cm[0])
    assert (xs.min(), xs.max()) == (0, 223)  # longest side fills the crop
    assert ys.max() - ys.min() + 1 == 56 and ys.min() == (224 - 56) // 2  # centred
    np.testing.assert_allclose(crops[0, :, 112, 112], [1.0, 0.0, 0.0], atol=1e-6)
    assert crops[0][:, ~cm[0]].max() == 0.0  # padding and background are black


def test_gray_conversion():
    rgb = np.zeros((4, 4, 3), np.uint8)
    rgb[..., 1] = 100
    g = to_model_image(rgb, "gray")
    assert g.shape == (4, 4, 3) and (g[..., 0] == g[..., 2]).all() and g[0, 0, 0] == 59
    assert to_model_image(rgb[..., 1], "rgb").shape == (4, 4, 3)
    with pytest.raises(ValueError, match="dataset.color"):
        to_model_image(rgb, "bgr")


def test_valid_patches():
    m = torch.zeros(1, 28, 28, dtype=torch.bool)
    m[0, :14, :8] = True  # 8 / 14 of patch (0, 0) covered -> > 0.5
    m[0, 14:, 14:20] = True  # 6 / 14 of patch (1, 1) -> not valid
    assert valid_patches(m, 14, 0.5).tolist() == [[True, False, False, False]]


def test_torch_crops_match_cv2_reference():
    rng = np.random.default_rng(3)
    import cv2

    img = cv2.GaussianBlur(rng.integers(0, 255, (90, 130, 3)).astype(np.uint8), (0, 0), 1.5)
    masks = np.zeros((4, 90, 130), bool)
    cv2.ellipse(masks[0].view(np.uint8), (40, 30), (25, 12), 20, 0, 360, 1, -1)
    masks[1, 50:89, 100:129] = True  # at the image border
    masks[2, 10, 10:12] = True  # tiny: upscaled a lot
    cv2.circle(masks[3].view(np.uint8), (70, 60), 28, 1, -1)
    boxes = bboxes_plus1(masks)
    ref_c, ref_m = make_crops(img, masks, boxes, 64)
    got_c, got_m = make_crops_torch(torch.from_numpy(img), torch.from_numpy(masks), boxes, 64)
    assert got_c.shape == (4, 3, 64, 64) and got_m.shape == (4, 64, 64)
    assert np.abs(got_c.numpy() - ref_c).max() <= 2.5 / 255
    assert (got_m.numpy() != ref_m).mean() < 0.01


def test_grey_fill_cv2_and_torch_agree():
    """``fill``: grey outside the mask and in the padding, the same on both crop paths; the
    object's own pixels unchanged."""
    import cv2

    rng = np.random.default_rng(4)
    img = cv2.GaussianBlur(rng.integers(0, 60, (90, 130, 3)).astype(np.uint8), (0, 0), 1.5)
    masks = np.zeros((3, 90, 130), bool)
    cv2.ellipse(masks[0].view(np.uint8), (40, 30), (25, 12), 20, 0, 360, 1, -1)
    masks[1, 50:89, 100:129] = True
    cv2.circle(masks[2].view(np.uint8), (70, 60), 28, 1, -1)
    boxes = bboxes_plus1(masks)
    black, bm = make_crops(img, masks, boxes, 64)
    grey, gm = make_crops(img, masks, boxes, 64, fill=128)
    assert np.array_equal(bm, gm)
    assert np.allclose(grey[:, :, 0, 0], 128 / 255) and np.allclose(grey[0][:, ~gm[0]].min(),
                                                                     128 / 255, atol=0.3)
    inner = np.stack([cv2.erode(m.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0 for m in gm])
    for i in range(3):  # away from the mask border the object is untouched
        np.testing.assert_allclose(grey[i][:, inner[i]], black[i][:, inner[i]], atol=1e-6)
    got, got_m = make_crops_torch(torch.from_numpy(img), torch.from_numpy(masks), boxes, 64,
                                  fill=128)
    assert np.abs(got.numpy() - grey).max() <= 2.5 / 255
    assert (got_m.numpy() != gm).mean() < 0.01
    with pytest.raises(ValueError, match="grey value"):
        make_crops(img, masks, boxes, 64, fill=300)


def test_crop_fill_follows_the_dataset_config():
    from pipeline.config import load_config
    from pipeline.models import build_descriptor

    assert load_config([]).descriptor.crop_fill == 0
    cfg = load_config(["dataset=synth_hot3d", "dataset.crop_fill=128"])
    assert cfg.descriptor.crop_fill == 128
    assert build_descriptor(cfg.descriptor).crop_fill == 128
