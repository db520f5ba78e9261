"""FastSAM-x's ONNX graph without its weights, for benchmarks on random weights.

FastSAM-x is YOLOv8x-seg with one class (71.8 M parameters). This builds that architecture from
ultralytics' own model definition (no checkpoint, nothing downloaded), exports it to ONNX with
the interface ``scripts/export_fastsam_onnx.py`` checks (``images`` [1, 3, S, S] ->
``output0`` [1, 37, A], ``output1`` [1, 32, S/4, S/4]) and keeps only the graph: every weight
is external data that is not written (274 kB instead of 287 MB). ``bench/bench_inference.py
--fastsam-graph FILE`` fills the weights with random values and runs it through the real
FastSAM loader. The exporter stores equal weights once (a fresh model's fused biases are all
zero) and names the duplicates through ``Identity`` nodes; the torch runtime's loader inlines
them (``pipeline.models.segmenters.fastsam.inline_initializer_aliases``). Run in an export
environment that has ultralytics::

    pip install "ultralytics>=8.1" onnx
    python scripts/export_fastsam_arch_graph.py --out .bench_assets/fastsam_x_arch.onnx
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--imgsz", type=int, default=640)
    ap.add_argument("--opset", type=int, default=17)
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    import onnx
    import torch
    from ultralytics.nn.modules import Detect  # only here: the export environment
    from ultralytics.nn.tasks import SegmentationModel

    model = SegmentationModel("yolov8x-seg.yaml", nc=1, verbose=False).eval().fuse(verbose=False)
    for m in model.modules():
        if isinstance(m, Detect):  # the exporter's settings: raw concatenated head outputs
            m.export, m.format, m.dynamic = True, "onnx", False
    x = torch.zeros(1, 3, args.imgsz, args.imgsz)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        full = Path(tmp) / "full.onnx"
        torch.onnx.export(model, x, str(full), input_names=["images"],
                          output_names=["output0", "output1"], opset_version=args.opset,
                          do_constant_folding=True, dynamo=False)
        graph = onnx.load(str(full))
        # weights to an external file in the temp folder (dropped with it), graph alone kept
        onnx.save_model(graph, str(Path(tmp) / out.name), save_as_external_data=True,
                        all_tensors_to_one_file=True, location=out.name + ".data",
                        size_threshold=1024)
        out.write_bytes((Path(tmp) / out.name).read_bytes())
    print(f"wrote {out} ({out.stat().st_size / 1e3:.0f} kB, weights external and absent)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
