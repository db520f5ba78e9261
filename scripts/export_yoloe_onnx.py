"""One-time export of prompt-free YOLOE-seg (ultralytics checkpoint) to ONNX for
``segmentor=yoloe``.

Run in a separate environment that has ultralytics (the pipeline itself never imports it and
never unpickles its checkpoints)::

    pip install "ultralytics>=8.3.99" onnx onnxslim
    python scripts/export_yoloe_onnx.py --weights yoloe-11l-seg-pf.pt --imgsz 640 \
        --out yoloe-11l-seg-pf.onnx

Then copy the ``.onnx`` file to ``$GFREEDET_CKPT_DIR`` (docs/CHECKPOINTS.md). The script checks
that the graph has the YOLOv8-seg interface with the prompt-free vocabulary as classes: input
``images`` float32 [1, 3, S, S], outputs ``output0`` [1, 4 + nc + 32, A] (nc = 4585 for the
``-pf`` models) and ``output1`` [1, 32, S/4, S/4]. Not run by the tests.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from yolo_seg_onnx import export_main, graph_interface  # noqa: E402


def check_graph(path: Path, imgsz: int, num_masks: int = 32) -> int:
    """Raise SystemExit unless the interface is the YOLO-seg one; returns nc."""
    ins, outs = graph_interface(path)
    n_anchor = sum((imgsz // s) ** 2 for s in (8, 16, 32))
    out0 = outs.get("output0", [])
    nc = out0[1] - 4 - num_masks if len(out0) == 3 and isinstance(out0[1], int) else 0
    expected_in = {"images": [1, 3, imgsz, imgsz]}
    expected_out = {"output0": [1, 4 + nc + num_masks, n_anchor],
                    "output1": [1, num_masks, imgsz // 4, imgsz // 4]}
    if ins != expected_in or outs != expected_out or nc < 1:
        raise SystemExit(f"{path}: unexpected interface inputs {ins} outputs {outs}; expected "
                         f"{expected_in} -> output0 [1, 4 + nc + {num_masks}, {n_anchor}], "
                         f"output1 {expected_out['output1']}")
    print(f"{path}: OK, inputs {ins}, outputs {outs} ({nc} classes)")
    return nc


def main(argv: list[str]) -> int:
    return export_main(argv, __doc__.split("\n")[0], "YOLOE",
                       "yoloe-11l-seg-pf.pt (official ultralytics file)", check_graph)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
