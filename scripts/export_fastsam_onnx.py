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

import argparse
import shutil
import sys
from pathlib import Path


def check_graph(path: Path, imgsz: int) -> None:
    import onnx

    model = onnx.load(str(path))
    onnx.checker.check_model(model)

    def dims(v):
        return [d.dim_value if d.HasField("dim_value") else d.dim_param
                for d in v.type.tensor_type.shape.dim]

    ins = {i.name: dims(i) for i in model.graph.input}
    outs = {o.name: dims(o) for o in model.graph.output}
    n_anchor = sum((imgsz // s) ** 2 for s in (8, 16, 32))
    expected_in = {"images": [1, 3, imgsz, imgsz]}
    expected_out = {"output0": [1, 37, n_anchor], "output1": [1, 32, imgsz // 4, imgsz // 4]}
    if ins != expected_in or outs != expected_out:
        raise SystemExit(f"{path}: unexpected interface inputs {ins} outputs {outs}; expected "
                         f"{expected_in} -> {expected_out}")
    print(f"{path}: OK, inputs {ins}, outputs {outs}")


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--weights", required=True, help="FastSAM-x.pt (official ultralytics file)")
    ap.add_argument("--imgsz", type=int, default=640)
    ap.add_argument("--opset", type=int, default=17)
    ap.add_argument("--out", required=True, help="output .onnx path")
    args = ap.parse_args(argv)
    from ultralytics import FastSAM  # only here: the export environment

    exported = FastSAM(args.weights).export(format="onnx", imgsz=args.imgsz, opset=args.opset,
                                            dynamic=False, simplify=True, half=False)
    out = Path(args.out)
    if Path(exported).resolve() != out.resolve():
        shutil.copyfile(exported, out)
    check_graph(out, args.imgsz)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
