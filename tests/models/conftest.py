"""Fixtures for the model back-ends: a YOLOv8-seg-shaped ONNX graph (FastSAM's and YOLOE-seg's
I/O).

The graph is built with the ``onnx`` helper API (no torch export, no ultralytics): input
``images`` float32 [1, 3, S, S]; ``output1`` [1, 32, S/4, S/4] = 1x1 conv of the 4x4-average-
pooled image; ``output0`` [1, 4 + nc + 32, A] = per stride s in (8, 16, 32) a 1x1 conv of the
s x s-pooled image, flattened row-major and concatenated (A = 8400 at S = 640), mapped by
sigmoid(z) * a + b so that channels 0-3 look like (cx, cy, w, h) letterbox pixels, the nc
channels after them like class confidences in (0, 1) (FastSAM: nc = 1; prompt-free YOLOE-seg:
nc = 4585, its vocabulary) and the last 32 like signed mask coefficients.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest


def build_yolov8_seg_onnx(path: Path, size: int = 640, seed: int = 0,
                          output_names=("output0", "output1"), nc: int = 1,
                          cls_scale: float = 3.0, cls_bias: float = 1.0) -> Path:
    from onnx import TensorProto, helper, numpy_helper

    rng = np.random.default_rng(seed)
    nodes, inits = [], []
    ch = 4 + nc + 32

    def const(name, arr):
        inits.append(numpy_helper.from_array(np.asarray(arr, np.float32), name))

    const("wp", rng.normal(0, 2.0, (32, 3, 1, 1)))
    const("bp", rng.normal(0, 0.5, (32,)))
    nodes += [helper.make_node("AveragePool", ["images"], ["p4"], kernel_shape=[4, 4],
                               strides=[4, 4]),
              helper.make_node("Conv", ["p4", "wp", "bp"], [output_names[1]])]
    heads = []
    for s in (8, 16, 32):
        g = size // s
        w = rng.normal(0, 3.0, (ch, 3, 1, 1))
        bias = rng.normal(0, 1.0, (ch,))
        w[4:4 + nc] *= cls_scale / 3.0
        bias[4:4 + nc] = bias[4:4 + nc] * cls_bias - (0.0 if cls_bias == 1.0 else 3.0)
        const(f"w{s}", w)
        const(f"b{s}", bias)
        inits.append(numpy_helper.from_array(np.array([1, ch, g * g], np.int64), f"shape{s}"))
        nodes += [helper.make_node("AveragePool", ["images"], [f"p{s}"], kernel_shape=[s, s],
                                   strides=[s, s]),
                  helper.make_node("Conv", [f"p{s}", f"w{s}", f"b{s}"], [f"h{s}"]),
                  helper.make_node("Reshape", [f"h{s}", f"shape{s}"], [f"r{s}"])]
        heads.append(f"r{s}")
    a = np.concatenate([[size, size, size / 3, size / 3], np.ones(nc), np.full(32, 4.0)])
    b = np.concatenate([[0, 0, 8, 8], np.zeros(nc), np.full(32, -2.0)])
    const("a", a.reshape(1, ch, 1))
    const("b", b.reshape(1, ch, 1))
    nodes += [helper.make_node("Concat", heads, ["z"], axis=2),
              helper.make_node("Sigmoid", ["z"], ["sz"]),
              helper.make_node("Mul", ["sz", "a"], ["az"]),
              helper.make_node("Add", ["az", "b"], [output_names[0]])]
    n_anchor = sum((size // s) ** 2 for s in (8, 16, 32))
    graph = helper.make_graph(
        nodes, "yolov8_seg_like",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])],
        [helper.make_tensor_value_info(output_names[0], TensorProto.FLOAT, [1, ch, n_anchor]),
         helper.make_tensor_value_info(output_names[1], TensorProto.FLOAT,
                                       [1, 32, size // 4, size // 4])],
        inits)
    return save_onnx_graph(graph, path)


def save_onnx_graph(graph, path: Path) -> Path:
    """Opset-17 model of ``graph``, checked and saved to ``path`` (returned)."""
    import onnx
    from onnx import helper

    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path


@pytest.fixture(scope="session")
def fastsam_like_onnx(tmp_path_factory) -> Path:
    return build_yolov8_seg_onnx(tmp_path_factory.mktemp("onnx") / "FastSAM-x.onnx")


@pytest.fixture(scope="session")
def yoloe_like_onnx(tmp_path_factory) -> Path:
    """YOLOE-11-seg-pf's export layout: output0 [1, 4 + 4585 + 32, 8400]; class logits shifted
    down (most of 4585 sigmoid scores small, as a real vocabulary's) so that the best class
    varies between anchors."""
    return build_yolov8_seg_onnx(tmp_path_factory.mktemp("onnx") / "yoloe-11l-seg-pf.onnx",
                                 nc=4585, seed=1, cls_scale=1.0, cls_bias=0.5)
