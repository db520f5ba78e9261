"""What the two one-time ultralytics -> ONNX export scripts share (``export_fastsam_onnx.py``,
``export_yoloe_onnx.py``): the export itself and reading an exported graph's interface.

Runs in the export environment (ultralytics, onnx); imports nothing of the pipeline.
"""

from __future__ import annotations

import argparse
import shutil
from collections.abc import Callable
from pathlib import Path


def graph_interface(path: Path) -> tuple[dict[str, list], dict[str, list]]:
    """(inputs, outputs) of an ONNX file, checked by ``onnx.checker``: name -> dims (a
    dimension without a fixed size by its name)."""
    import onnx

    model = onnx.load(str(path))
    onnx.checker.check_model(model)

    def dims(v):
        return [d.dim_value if d.HasField("dim_value") else d.dim_param
                for d in v.type.tensor_type.shape.dim]

    return ({i.name: dims(i) for i in model.graph.input},
            {o.name: dims(o) for o in model.graph.output})


def export_main(argv: list[str], description: str, model_class: str, weights_help: str,
                check: Callable[[Path, int], object]) -> int:
    """``--weights --imgsz --opset --out``: export the ultralytics ``model_class`` checkpoint
    to ONNX (static shapes, simplified, float32), copy it to ``--out`` and ``check`` it."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--weights", required=True, help=weights_help)
    ap.add_argument("--imgsz", type=int, default=640)
    ap.add_argument("--opset", type=int, default=17)
    ap.add_argument("--out", required=True, help="output .onnx path")
    args = ap.parse_args(argv)
    import ultralytics  # only here: the export environment

    model = getattr(ultralytics, model_class)(args.weights)
    exported = model.export(format="onnx", imgsz=args.imgsz, opset=args.opset, dynamic=False,
                            simplify=True, half=False)
    out = Path(args.out)
    if Path(exported).resolve() != out.resolve():
        shutil.copyfile(exported, out)
    check(out, args.imgsz)
    return 0
