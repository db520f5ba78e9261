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

import argparse
import shutil
import sys
from pathlib import Path


def check_graph(path: Path, imgsz: int, num_masks: int = 32) -> int:
    """Raise SystemExit unless the interface is the YOLO-seg one; returns nc."""
    import onnx

    model = onnx.load(str(path))
    onnx.checker.check_model(model)

    def dims(v):
        return [d.dim_value if d.HasField("dim_value") else d.dim_param
                for d in v.type.tensor_type.shape.dim]

    ins = {i.name: dims(i) for i in model.graph.input}
    outs = {o.name: dims(o) for o in model.graph.output}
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
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--weights", required=True,
                    help="yoloe-11l-seg-pf.pt (official ultralytics file)")
    ap.add_argument("--imgsz", type=int, default=640)
    ap.add_argument("--opset", type=int, default=17)
    ap.add_argument("--out", required=True, help="output .onnx path")
    args = ap.parse_args(argv)
    from ultralytics import YOLOE  # only here: the export environment

    exported = YOLOE(args.weights).export(format="onnx", imgsz=args.imgsz, opset=args.opset,
                                          dynamic=False, simplify=True, half=False)
    out = Path(args.out)
    if Path(exported).resolve() != out.resolve():
        shutil.copyfile(exported, out)
    check_graph(out, args.imgsz)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
