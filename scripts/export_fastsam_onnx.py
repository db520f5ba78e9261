"""One-time export of FastSAM (ultralytics checkpoint) to ONNX for ``segmentor=fastsam``.

Run in a separate environment that has ultralytics (the pipeline itself never imports it and
never unpickles its checkpoints)::

    pip install "ultralytics>=8.1" onnx onnxslim
    python scripts/export_fastsam_onnx.py --weights FastSAM-x.pt --imgsz 640 --out FastSAM-x.onnx

Then copy the ``.onnx`` file to ``$GFREEDET_CKPT_DIR`` (docs/CHECKPOINTS.md). The script checks
that the graph has FastSAM's YOLOv8-seg interface: input ``images`` float32 [1, 3, S, S],
outputs ``output0`` [1, 37, A] and ``output1`` [1, 32, S/4, S/4]. Not run by the tests.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from yolo_seg_onnx import export_main, graph_interface  # noqa: E402


def check_graph(path: Path, imgsz: int) -> None:
    ins, outs = graph_interface(path)
    n_anchor = sum((imgsz // s) ** 2 for s in (8, 16, 32))
    expected_in = {"images": [1, 3, imgsz, imgsz]}
    expected_out = {"output0": [1, 37, n_anchor], "output1": [1, 32, imgsz // 4, imgsz // 4]}
    if ins != expected_in or outs != expected_out:
        raise SystemExit(f"{path}: unexpected interface inputs {ins} outputs {outs}; expected "
                         f"{expected_in} -> {expected_out}")
    print(f"{path}: OK, inputs {ins}, outputs {outs}")


def main(argv: list[str]) -> int:
    return export_main(argv, __doc__.split("\n")[0], "FastSAM",
                       "FastSAM-x.pt (official ultralytics file)", check_graph)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
