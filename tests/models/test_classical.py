"""The weight-free back-ends: classical proposals, classical descriptors, oracle, building."""

from __future__ import annotations

import sys

import cv2
import numpy as np
import pytest
import torch

from pipeline.formats.proposals import Proposals
from pipeline.masks import box_iou_xywh
from pipeline.models import build_from_yaml
from pipeline.models.descriptors.classical import ClassicalDescriptor, describe_reference
from pipeline.models.segmenters.base import ImageContext, size_filter
from pipeline.models.segmenters.classical import ClassicalSegmenter
from tests.matching.conftest import ABSENT_GROUPS


def _scene():
    rng = np.random.default_rng(0)
    img = cv2.GaussianBlur(rng.integers(60, 120, (240, 320, 3)).astype(np.uint8), (0, 0), 3)
    cv2.rectangle(img, (40, 40), (120, 140), (200, 30, 30), -1)
    cv2.rectangle(img, (55, 60), (105, 80), (30, 200, 30), -1)  # a stripe: object has 2 parts
    cv2.circle(img, (220, 150), 45, (30, 30, 220), -1)
    gt = np.array([[40, 40, 81, 101], [175, 105, 91, 91]], np.float32)
    return img, gt


def test_classical_segmenter_finds_whole_objects():
    img, gt = _scene()
    seg = build_from_yaml("segmentor", "classical")  # conf/segmentor/classical.yaml
    props = seg.propose(img, ImageContext(1, 0))
    assert 0 < len(props) <= 200
    assert box_iou_xywh(gt, props.boxes_xywh).max(axis=1).min() > 0.9
    again = seg.propose(img, ImageContext(1, 0))
    assert np.array_equal(again.masks, props.masks)  # deterministic
    # gray input works (gray repeated to 3 channels)
    g = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
    assert len(seg.propose(g, ImageContext(1, 0))) > 0


def test_size_filter_cnos_rule():
    m = np.zeros((3, 100, 100), bool)
    m[0, :4, :4] = True  # box frac 0.0016 < 0.05^2 -> dropped
    m[1, :10, :10] = True  # 0.01 -> kept
    m[2, 0, :60] = True  # box 60 x 1 = 0.006 > 0.0025, mask 0.006 > 3e-4 -> kept
    p = size_filter(Proposals.from_masks(m, np.ones(3)), 0.05, 3e-4)
    assert len(p) == 2 and p.boxes_xywh[:, 2].tolist() == [10, 60]


def test_classical_descriptor_matches_loop_reference():
    desc = build_from_yaml("descriptor", "classical", crop_size=28, patch_size=14, layout=2,
                           shape_grid=4)
    rng = np.random.default_rng(1)
    crop = rng.random((3, 28, 28)).astype(np.float32)
    mask = np.zeros((28, 28), bool)
    mask[3:25, 2:20] = True
    col, grad = desc._cells(torch.from_numpy(crop[None]), torch.from_numpy(mask[None]))
    rcol, rgrad = describe_reference(desc, crop, mask)
    np.testing.assert_allclose(col[0].numpy(), rcol, rtol=1e-4, atol=1e-4)
    np.testing.assert_allclose(grad[0].numpy(), rgrad, rtol=1e-4, atol=1e-3)
    cls, patches, valid = desc.describe(crop[None], mask[None])
    assert cls.shape == (1, desc.dim) and patches.shape == (1, 4, desc.patch_dim)
    torch.testing.assert_close(cls.norm(dim=-1), torch.ones(1))
    assert valid.tolist() == [[True, False, True, False]]  # 132, 66, 132, 33 of 196 px


def test_classical_descriptor_discriminates_objects():
    from tests.matching.conftest import draw_object

    desc = build_from_yaml("descriptor", "classical")  # the DAG's crops: 112 px, 7 px cells
    n = desc.crop_size
    crops, masks, labels = [], [], []
    for obj in (1, 2, 3):
        for s, a in ((1.0, 0.0), (1.4, 20.0)):
            img = np.zeros((n, n, 3), np.uint8)
            m = draw_object(obj, img, n // 2, n // 2, s * 3 * n / 224, a)
            crops.append(img.transpose(2, 0, 1) / 255.0)
            masks.append(m)
            labels.append(obj)
    cls, _, _ = desc.describe(np.stack(crops).astype(np.float32), np.stack(masks))
    sim = (cls @ cls.T).numpy()
    np.fill_diagonal(sim, -1)
    nearest = np.array(labels)[sim.argmax(axis=1)]
    assert (nearest == np.array(labels)).all()


class _FakeDataset:
    def __init__(self, masks, visib):
        self.masks, self.visib = masks, visib

    def gt(self, scene_id, im_id):
        from types import SimpleNamespace

        return [SimpleNamespace(gt_id=k, obj_id=1, info={"visib_fract": v})
                for k, v in enumerate(self.visib)]

    def read_mask(self, scene_id, im_id, gt_id, visib=True, undistort=False):
        assert visib and not undistort  # the oracle reads raw pixels, like the test image
        return self.masks[gt_id]


def test_oracle_returns_visible_gt_masks():
    m = np.zeros((3, 50, 60), bool)
    m[0, 10:30, 10:40] = True
    m[2, 0:20, 0:20] = True  # m[1] is empty: skipped
    seg = build_from_yaml("segmentor", "oracle", min_visib_fract=0.0)
    p = seg.propose(np.zeros((50, 60, 3), np.uint8), ImageContext(1, 0, _FakeDataset(m, [1, 0,
                                                                                         .05])))
    assert len(p) == 2 and p.boxes_xywh.tolist() == [[10, 10, 30, 20], [0, 0, 20, 20]]
    seg = build_from_yaml("segmentor", "oracle", min_visib_fract=0.1)
    p = seg.propose(np.zeros((50, 60, 3), np.uint8), ImageContext(1, 0, _FakeDataset(m, [1, 0,
                                                                                         .05])))
    assert len(p) == 1
    with pytest.raises(ValueError, match="oracle"):
        seg.propose(np.zeros((50, 60, 3), np.uint8), ImageContext(1, 0, None))


def test_build_from_config_and_missing_checkpoints(tmp_path):
    from pipeline.config import load_config
    from pipeline.models import build_descriptor, build_segmenter
    from pipeline.models.checkpoints import MissingCheckpointError

    cfg = load_config(["segmentor=classical", "descriptor=classical",
                       "segmentor.max_proposals=7", *ABSENT_GROUPS])
    seg = build_segmenter(cfg.segmentor)
    assert isinstance(seg, ClassicalSegmenter) and seg.max_proposals == 7
    assert isinstance(build_descriptor(cfg.descriptor), ClassicalDescriptor)
    for group, name, official in (("segmentor", "sam", "sam_vit_h_4b8939.pth"),
                                  ("segmentor", "fastsam", "FastSAM-x"),
                                  ("descriptor", "dinov2_vitl14", "dinov2_vitl14_pretrain.pth")):
        c = load_config([f"{group}={name}", f"{group}.checkpoint={tmp_path}/x.pth",
                         *ABSENT_GROUPS])
        build = build_segmenter if group == "segmentor" else build_descriptor
        with pytest.raises(MissingCheckpointError) as e:
            build(c[group])
        msg = str(e.value)
        assert f"{group}.checkpoint" in msg and str(tmp_path / "x.pth") in msg
        assert official in msg and ("https://" in msg)


@pytest.mark.slow  # python subprocesses importing the stages
def test_weight_free_path_imports_no_model_libraries():
    import subprocess

    code = ("import sys\n"
            "import pipeline.models.segmenters.classical, pipeline.models.segmenters.oracle\n"
            "import pipeline.models.descriptors.classical, pipeline.matching, pipeline.models\n"
            "import pipeline.models.describe, pipeline.matching.run\n"
            "import stages.propose, stages.match, stages.describe_templates\n"
            "from pipeline.config import load_config\n"
            "from pipeline.models import build_segmenter, build_descriptor\n"
            f"c = load_config({ABSENT_GROUPS!r})\n"
            "build_segmenter(c.segmentor); build_descriptor(c.descriptor)\n"
            "bad = [m for m in ('timm', 'torchvision', 'segment_anything', 'onnxruntime', "
            "'onnx', 'ultralytics') if m in sys.modules]\n"
            "assert not bad, bad\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
