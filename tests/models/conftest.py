"""Fixtures for the model back-ends: a YOLOv8-seg-shaped ONNX graph (FastSAM's I/O).

The graph is built with the ``onnx`` helper API (no torch export, no ultralytics): input
``images`` float32 [1, 3, S, S]; ``output1`` [1, 32, S/4, S/4] = 1x1 conv of the 4x4-average-
pooled image; ``output0`` [1, 37, A] = per stride s in (8, 16, 32) a 1x1 conv of the s x s-
pooled image, flattened row-major and concatenated (A = 8400 at S = 640), mapped by
sigmoid(z) * a + b so that channels 0-3 look like (cx, cy, w, h) letterbox pixels, channel 4
like a confidence in (0, 1) and channels 5-36 like signed mask coefficients.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest


def build_yolov8_seg_onnx(path: Path, size: int = 640, seed: int = 0,
                          output_names=("output0", "output1")) -> Path:
    from onnx import TensorProto, helper, numpy_helper

    rng = np.random.default_rng(seed)
    nodes, inits = [], []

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
        const(f"w{s}", rng.normal(0, 3.0, (37, 3, 1, 1)))
        const(f"b{s}", rng.normal(0, 1.0, (37,)))
        inits.append(numpy_helper.from_array(np.array([1, 37, g * g], np.int64), f"shape{s}"))
        nodes += [helper.make_node("AveragePool", ["images"], [f"p{s}"], kernel_shape=[s, s],
                                   strides=[s, s]),
                  helper.make_node("Conv", [f"p{s}", f"w{s}", f"b{s}"], [f"h{s}"]),
                  helper.make_node("Reshape", [f"h{s}", f"shape{s}"], [f"r{s}"])]
        heads.append(f"r{s}")
    a = np.concatenate([[size, size, size / 3, size / 3, 1.0], np.full(32, 4.0)])
    b = np.concatenate([[0, 0, 8, 8, 0.0], np.full(32, -2.0)])
    const("a", a.reshape(1, 37, 1))
    const("b", b.reshape(1, 37, 1))
    nodes += [helper.make_node("Concat", heads, ["z"], axis=2),
              helper.make_node("Sigmoid", ["z"], ["sz"]),
              helper.make_node("Mul", ["sz", "a"], ["az"]),
              helper.make_node("Add", ["az", "b"], [output_names[0]])]
    n_anchor = sum((size // s) ** 2 for s in (8, 16, 32))
    graph = helper.make_graph(
        nodes, "yolov8_seg_like",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])],
        [helper.make_tensor_value_info(output_names[0], TensorProto.FLOAT, [1, 37, n_anchor]),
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
