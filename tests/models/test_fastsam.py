"""FastSAM: letterbox, YOLOv8-seg decoding (hand-made outputs), ONNX Runtime end to end."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pipeline.models.checkpoints import MissingCheckpointError
from pipeline.models.segmenters.base import ImageContext
from pipeline.models.segmenters.yolo_seg import decode, letterbox, to_input


def test_letterbox_geometry():
    img = np.full((100, 200, 3), 7, np.uint8)
    out, lb = letterbox(img, 640)
    assert out.shape == (640, 640, 3)
    assert (lb.ratio, lb.pad_x, lb.pad_y) == (3.2, 0.0, 160.0)
    assert (out[:160] == 114).all() and (out[480:] == 114).all() and (out[160:480] == 7).all()
    x = to_input(out)
    assert x.shape == (1, 3, 640, 640) and x.dtype == np.float32 and x.max() <= 1.0


def _handmade(lb_size=640, n_anchor=8400):
    out0 = np.zeros((1, 37, n_anchor), np.float32)
    # anchor 0: box centre (320, 320), 320 x 160 in letterbox px, conf 0.9, coefficient -> proto 0
    out0[0, :5, 0] = [320, 320, 320, 160, 0.9]
    out0[0, 5, 0] = 1.0
    # anchor 1: almost the same box, lower conf -> suppressed by NMS at IoU 0.9
    out0[0, :5, 1] = [321, 320, 320, 160, 0.8]
    out0[0, 5, 1] = 1.0
    # anchor 2: below the confidence threshold
    out0[0, :5, 2] = [100, 200, 50, 50, 0.2]
    # anchor 3: another box, coefficient -> proto 1 (left half of the letterbox only)
    out0[0, :5, 3] = [160, 320, 200, 100, 0.6]
    out0[0, 6, 3] = 1.0
    protos = np.zeros((1, 32, 160, 160), np.float32)
    protos[0, 0] = 10.0
    protos[0, 1] = -10.0
    protos[0, 1, :, :50] = 10.0  # letterbox x < 200 -> image x < 62.5
    return out0, protos


def test_decode_handmade_outputs():
    img = np.zeros((100, 200, 3), np.uint8)
    _, lb = letterbox(img, 640)
    out0, protos = _handmade()
    det = decode(torch.from_numpy(out0), torch.from_numpy(protos), lb, conf=0.25, iou=0.9,
                 max_det=200)
    assert det.scores.tolist() == pytest.approx([0.9, 0.6])
    # letterbox box (160, 240, 480, 400) -> image (50, 25, 150, 75)
    np.testing.assert_allclose(det.boxes_xyxy[0].numpy(), [50, 25, 150, 75], atol=1e-4)
    m0 = det.masks[0].numpy()
    ys, xs = np.nonzero(m0)
    assert (xs.min(), xs.max(), ys.min(), ys.max()) == (50, 149, 25, 74)
    assert m0.sum() == 100 * 50
    # second: letterbox (60, 270, 260, 370) -> image (18.75, 34.375, 81.25, 65.625), cut at x<62.5
    m1 = det.masks[1].numpy()
    ys, xs = np.nonzero(m1)
    assert xs.min() == 19 and abs(xs.max() - 62) <= 1 and (ys.min(), ys.max()) == (35, 65)
    det1 = decode(torch.from_numpy(out0), torch.from_numpy(protos), lb, conf=0.25, iou=0.9,
                  max_det=1)
    assert len(det1.scores) == 1


def test_fastsam_onnx_end_to_end(fastsam_like_onnx):
    from pipeline.models.segmenters.fastsam import FastSamSegmenter

    seg = FastSamSegmenter(str(fastsam_like_onnx), conf=0.5, iou=0.9, max_det=50,
                           intra_op_threads=1)
    rng = np.random.default_rng(0)
    img = rng.integers(0, 255, (300, 400, 3)).astype(np.uint8)
    out0, out1, lb = seg.raw(img)
    assert out0.shape == (1, 37, 8400) and out1.shape == (1, 32, 160, 160)
    props = seg.propose(img, ImageContext(1, 0))
    assert props.masks.shape[1:] == (300, 400) and 0 < len(props) <= 50
    ref = decode(torch.from_numpy(out0), torch.from_numpy(out1), lb, conf=0.5, iou=0.9,
                 max_det=50)
    assert len(props) <= len(ref.scores)
    # every proposal's mask lies inside its decoded box, its box is the mask's tight box
    for m, b in zip(props.masks, props.boxes_xywh, strict=True):
        ys, xs = np.nonzero(m)
        assert (xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1) == tuple(b)
    assert np.all(np.diff(props.scores) <= 0)
    again = seg.propose(img, ImageContext(1, 0))
    assert np.array_equal(again.masks, props.masks)
    gray = seg.propose(img[..., 0], ImageContext(1, 0))  # a gray image is repeated
    assert gray.masks.shape[1:] == (300, 400)


def test_fastsam_errors(tmp_path):
    from pipeline.models.segmenters.fastsam import FastSamSegmenter
    from tests.models.conftest import build_yolov8_seg_onnx

    with pytest.raises(MissingCheckpointError, match="segmentor.checkpoint.*FastSAM-x"):
        FastSamSegmenter(str(tmp_path / "nope.onnx"))
    bad = build_yolov8_seg_onnx(tmp_path / "bad.onnx", size=320, output_names=("boxes", "protos"))
    with pytest.raises(RuntimeError, match="outputs"):
        FastSamSegmenter(str(bad), imgsz=320)
    ok = build_yolov8_seg_onnx(tmp_path / "s320.onnx", size=320)
    with pytest.raises(ValueError, match="imgsz 320"):
        FastSamSegmenter(str(ok), imgsz=640)
    with pytest.raises(RuntimeError, match="CUDAExecutionProvider|onnxruntime-gpu"):
        import onnxruntime as ort

        if "CUDAExecutionProvider" in ort.get_available_providers():
            pytest.skip("CUDA provider present: the missing-provider error cannot be shown")
        FastSamSegmenter(str(ok), imgsz=320, device="cuda")
