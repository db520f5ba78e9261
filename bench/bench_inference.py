"""Inference timings per image: proposals, crops, descriptors, matching (paper-size models).

    python bench/bench_inference.py [--device cuda] [--ckpt-dir DIR] [--fastsam-onnx FILE]
                                    [--fastsam-graph FILE] [--fastsam-runtime RT]
                                    [--yoloe-onnx FILE]
                                    [--proposals 150] [--objects 28] [--templates 162]

Without real checkpoints the networks are randomly initialised in the exact architectures
(official-format state dicts written to a temp folder and read by the real loaders): timings of
SAM ViT-H and DINOv2 ViT-L are then representative (the compute does not depend on the
weights), except SAM's post-filter mask count (random weights pass no quality threshold, so
the AMG's thresholds are set to 0 here; likewise SAM 2.1 hiera-L). DINOv3 ViT-S/B/L/16 are
timed beside DINOv2. ``--fastsam-graph`` takes FastSAM-x's ONNX graph without its weights
(``scripts/export_fastsam_arch_graph.py`` writes it from the ultralytics architecture, 274 kB)
and fills every weight with random values (fan-in scaled) before the real FastSAM loader reads
it. Without ``--fastsam-onnx`` / ``--fastsam-graph`` / ``--yoloe-onnx`` only FastSAM's and
YOLOE-seg's decoding (NMS, masks at image size) is timed, on YOLOv8-seg-shaped test graphs
(YOLOE's with its 4585 prompt-free classes); both run on ONNX Runtime on the CPU and through
onnx2torch (``segmentor.runtime=torch``) on CUDA (``--fastsam-runtime`` picks FastSAM's). Parts
that need CUDA are skipped on the CPU with the reason. Prints a table; writes
bench/results/bench_inference.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pipeline.masks import bboxes_plus1  # noqa: E402
from pipeline.matching.detect import select_detections  # noqa: E402
from pipeline.matching.scoring import TemplateBank, score_proposals  # noqa: E402
from pipeline.models import build_from_yaml  # noqa: E402
from pipeline.models.crops import make_crops  # noqa: E402
from pipeline.models.segmenters.base import ImageContext  # noqa: E402


def timeit(fn, device: str, repeat: int = 5, warmup: int = 1) -> float:
    """Median seconds of ``fn()`` over ``repeat`` runs after ``warmup`` runs."""
    for _ in range(warmup):
        fn()
    ts = []
    for _ in range(repeat):
        if device == "cuda":
            torch.cuda.synchronize()
        t0 = time.perf_counter()
        fn()
        if device == "cuda":
            torch.cuda.synchronize()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def matmul_rate_bf16(device: str, n: int = 8192, repeat: int = 10) -> float:
    """The card's measured dense bf16 matrix rate (FLOP/s): median of ``n``^3 matmuls."""
    a = torch.randn(n, n, device=device, dtype=torch.bfloat16)
    b = torch.randn(n, n, device=device, dtype=torch.bfloat16)
    return 2.0 * n ** 3 / timeit(lambda: a @ b, device, repeat, warmup=3)


def count_flops(fn) -> int:
    """FLOPs of ``fn()`` as torch's FlopCounterMode counts them (matmuls, convs, attention)."""
    from torch.utils.flop_counter import FlopCounterMode

    with FlopCounterMode(display=False) as fc:
        fn()
    return int(fc.get_total_flops())


def synthetic_image(h: int, w: int, n: int, seed: int = 0):
    """A textured image and ``n`` random elliptical proposal masks."""
    import cv2

    rng = np.random.default_rng(seed)
    img = cv2.GaussianBlur(rng.integers(0, 255, (h, w, 3)).astype(np.uint8), (0, 0), 4)
    masks = np.zeros((n, h, w), bool)
    for i in range(n):
        m = np.zeros((h, w), np.uint8)
        c = (int(rng.integers(0, w)), int(rng.integers(0, h)))
        ax = (int(rng.integers(20, w // 6)), int(rng.integers(20, h // 6)))
        cv2.ellipse(m, c, ax, float(rng.uniform(0, 180)), 0, 360, 1, -1)
        masks[i] = m > 0
    return img, masks


def random_weights_onnx(graph: Path, out: Path, seed: int = 0) -> Path:
    """A runnable ONNX model from a graph whose large initializers are external and absent.

    Float weights of rank >= 2 get N(0, 1/fan_in) (fan_in = product of all but the first dim),
    so that activations stay finite through a deep network; rank-1 floats (biases) get
    N(0, 0.01). Initializers kept inside the graph (shapes, small constants) are untouched.
    """
    import onnx
    from onnx import numpy_helper

    model = onnx.load(str(graph), load_external_data=False)
    rng = np.random.default_rng(seed)
    for t in model.graph.initializer:
        if t.data_location != onnx.TensorProto.EXTERNAL:
            continue
        dtype = onnx.helper.tensor_dtype_to_np_dtype(t.data_type)
        shape = tuple(t.dims)
        if not np.issubdtype(dtype, np.floating):
            raise ValueError(f"{graph}: external non-float initializer {t.name} {dtype}")
        fan_in = int(np.prod(shape[1:])) if len(shape) >= 2 else 0
        std = 1.0 / np.sqrt(fan_in) if fan_in else 0.01
        arr = (rng.standard_normal(shape) * std).astype(dtype)
        new = numpy_helper.from_array(arr, t.name)
        t.CopyFrom(new)
    onnx.save_model(model, str(out))
    return out


def random_bank(n_obj: int, n_tmpl: int, dim: int, patches: int, device: str) -> TemplateBank:
    g = torch.Generator().manual_seed(0)
    t = n_obj * n_tmpl
    cls = torch.nn.functional.normalize(torch.randn(t, dim, generator=g), dim=-1)
    pat = torch.nn.functional.normalize(torch.randn(t, patches, dim, generator=g), dim=-1)
    valid = torch.rand(t, patches, generator=g) > 0.4
    obj = np.repeat(np.arange(1, n_obj + 1), n_tmpl)
    return TemplateBank.build(obj, np.arange(t), cls.numpy(), pat.half().numpy(), valid.numpy(),
                              device=device)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--device", default="cuda" if torch.cuda.is_available() else "cpu")
    ap.add_argument("--ckpt-dir", default=None, help="folder with the official checkpoints")
    ap.add_argument("--fastsam-onnx", default=None)
    ap.add_argument("--fastsam-graph", default=None,
                    help="FastSAM-x ONNX graph whose weights are external and absent")
    ap.add_argument("--yoloe-onnx", default=None, help="yoloe-11l-seg-pf.onnx")
    ap.add_argument("--fastsam-runtime", default=None, choices=["onnxruntime", "torch"],
                    help="FastSAM's runtime (default: torch on CUDA, onnxruntime on the CPU)")
    ap.add_argument("--proposals", type=int, default=150)
    ap.add_argument("--objects", type=int, default=28)
    ap.add_argument("--templates", type=int, default=162)
    ap.add_argument("--height", type=int, default=1080)
    ap.add_argument("--width", type=int, default=1920)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "bench_inference.json"))
    args = ap.parse_args(argv)
    dev = args.device
    cuda = dev == "cuda" and torch.cuda.is_available()
    rows: list[dict] = []

    rate = matmul_rate_bf16("cuda") if cuda else None  # FLOP/s, for the FLOP floors
    if rate:
        print(f"measured bf16 matmul rate: {rate / 1e12:.0f} TFLOP/s", flush=True)

    def add(part: str, model: str, seconds: float | None, note: str = "",
            flops: int | None = None) -> None:
        floor = flops / rate if flops and rate else None
        rows.append({"part": part, "model": model, "device": dev if seconds is not None else "-",
                     "ms_per_image": None if seconds is None else round(1000 * seconds, 2),
                     "gflop": None if flops is None else round(flops / 1e9, 1),
                     "floor_ms": None if floor is None else round(1000 * floor, 2),
                     "x_floor": None if floor is None or seconds is None
                     else round(seconds / floor, 2), "note": note})
        ms = "-" if seconds is None else f"{1000 * seconds:.2f}"
        fl = "" if floor is None else f"  floor {1000 * floor:.2f} ms ({seconds / floor:.2f}x)"
        print(f"  {part:<11} {model:<44} {ms:>10}  {note}{fl}", flush=True)  # progress

    img, masks = synthetic_image(args.height, args.width, args.proposals)
    boxes = bboxes_plus1(masks)
    # --- weight-free path (CPU, the demo's back-ends) -------------------------------------
    small = np.ascontiguousarray(img[::2, ::2][:480, :640])
    seg = build_from_yaml("segmentor", "classical")  # conf/segmentor/classical.yaml
    add("proposals", "classical", timeit(lambda: seg.propose(small, ImageContext(0, 0)), "cpu",
                                         args.repeat), "640x480, CPU")
    add("crops", f"make_crops x{args.proposals}",
        timeit(lambda: make_crops(img, masks, boxes, 224), "cpu", args.repeat),
        f"{args.width}x{args.height}, CPU (cv2)")
    crops, cmasks = make_crops(img, masks, boxes, 224)
    # the DAG's descriptor (conf/descriptor/classical.yaml: 112 px crops of 7 px cells)
    cdesc = build_from_yaml("descriptor", "classical")
    ccrops, ccmasks = make_crops(img, masks, boxes, cdesc.crop_size)
    add("descriptor", f"classical x{args.proposals}",
        timeit(lambda: cdesc.describe(ccrops, ccmasks), "cpu", args.repeat),
        f"CPU, {cdesc.crop_size} px crops")

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        ckpt = Path(args.ckpt_dir) if args.ckpt_dir else None

        def weights(fname: str, random_state) -> tuple[Path, bool]:
            """``(file, official)``: ``--ckpt-dir``'s official file, else random weights of the
            exact architecture and format in the temporary folder (never in ``--ckpt-dir``,
            where they would pass for the official file next time)."""
            if ckpt is not None and (ckpt / fname).is_file():
                return ckpt / fname, True
            torch.save(random_state(), tmp / fname)
            return tmp / fname, False

        def amg_weights(official: bool) -> tuple[str, dict]:
            """The note and the AMG's thresholds: random weights pass no quality threshold."""
            if official:
                return "official weights", {}
            return "random weights (AMG thresholds 0)", dict(pred_iou_thresh=0.0,
                                                             stability_score_thresh=0.0)

        # --- DINOv2 / DINOv3 + matching ---------------------------------------------------
        from pipeline.models.checkpoints import KNOWN_CHECKPOINTS
        from pipeline.models.random_checkpoints import dinov2_random_state, dinov3_random_state

        for name, dim in (("dinov2_vits14", 384), ("dinov2_vitb14", 768),
                          ("dinov2_vitl14", 1024), ("dinov3_vits16", 384),
                          ("dinov3_vitb16", 768), ("dinov3_vitl16", 1024)):
            if not cuda and name not in ("dinov2_vits14", "dinov3_vits16"):
                add("descriptor", name, None, "skipped: needs CUDA (minutes on a CPU)")
                continue
            v3 = name.startswith("dinov3")
            path, official = weights(KNOWN_CHECKPOINTS[name].official_name, lambda n=name, v=v3:
                                     (dinov3_random_state if v else dinov2_random_state)(n))
            note = "official weights" if official else "random weights, exact architecture"
            desc = build_from_yaml("descriptor", name, device=dev if cuda else "cpu",
                                   checkpoint=str(path), batch_size=args.proposals)
            ct = torch.from_numpy(crops).to(desc.device)
            mt = torch.from_numpy(cmasks).to(desc.device)
            flops = count_flops(lambda d=desc, c=ct, m=mt: d.describe(c[:1], m[:1]))
            add("descriptor", f"{name} x{args.proposals} (bf16)" if cuda else name,
                timeit(lambda d=desc, c=ct, m=mt: d.describe(c, m), dev if cuda else "cpu",
                       args.repeat), note, flops=flops * len(ct))
            if cuda and name in ("dinov2_vits14", "dinov2_vitl14"):  # descriptor.compile=true
                comp = build_from_yaml("descriptor", name, device=dev, checkpoint=str(path),
                                       batch_size=args.proposals, compile=True)
                t0 = time.perf_counter()
                comp.describe(ct, mt)
                torch.cuda.synchronize()
                t_compile = time.perf_counter() - t0
                add("descriptor", f"{name} x{args.proposals} (bf16, compiled)",
                    timeit(lambda d=comp, c=ct, m=mt: d.describe(c, m), dev, args.repeat),
                    f"{note}; first call (compiles) {t_compile:.1f} s", flops=flops * len(ct))
                del comp
            cls, pat, val = desc.describe(ct, mt)
            bank = random_bank(args.objects, args.templates, dim, pat.shape[1],
                               dev if cuda else "cpu")
            bx = torch.from_numpy(boxes).to(bank.cls.device)

            def match(c=cls, p=pat, v=val, b=bank, bx=bx):
                ms = score_proposals(c, p, v, b, top_k=5)
                return select_detections(bx, ms.score, ms.obj_id, 0.15, 0.25, 100)

            add("matching", f"{args.objects} obj x {args.templates} tmpl, D={dim}",
                timeit(match, dev if cuda else "cpu", args.repeat), "scores + NMS")
            del desc
        # --- SAM ViT-H ---------------------------------------------------------------------
        if cuda:
            from pipeline.models.random_checkpoints import sam_random_state

            path, official = weights("sam_vit_h_4b8939.pth", lambda: sam_random_state("vit_h"))
            note, kw = amg_weights(official)
            # segmentor.amg: device (masks stay on the GPU) vs reference (segment-anything's
            # generate: RLE + NumPy round trip; with the thresholds at 0 it took 38.6 s an image
            # on an H200, so it is timed only at the configured thresholds here)
            bf16 = {"encoder_autocast": "bf16"}
            runs = [("device", kw, note), ("device", {**kw, **bf16}, note + ", encoder bf16"),
                    ("device", {}, "configured thresholds"),
                    ("device", bf16, "configured thresholds, encoder bf16"),
                    ("reference", {}, "configured thresholds")]
            if official:
                runs = [("device", {}, note), ("device", bf16, note + ", encoder bf16"),
                        ("reference", {}, note)]
            for amg, kw_, note_ in runs:
                sam = build_from_yaml("segmentor", "sam", device="cuda", checkpoint=str(path),
                                      amg=amg, **kw_)
                n = len(sam.propose(img, ImageContext(0, 0)))
                add("proposals", f"SAM ViT-H AMG 32x32 @640w amg={amg}"
                    f"{' bf16' if 'encoder_autocast' in kw_ else ''}",
                    timeit(lambda s=sam: s.propose(img, ImageContext(0, 0)), "cuda", 3,
                           warmup=0),  # the call that counted the proposals warmed it up
                    f"{note_}, {n} proposals")
                if amg == "device" and kw_ is kw:  # the image encoder alone: the network's part
                    work = np.ascontiguousarray(img[::3, ::3])
                    add("proposals", "SAM ViT-H image encoder (set_image)",
                        timeit(lambda s=sam, w=work: s.amg.predictor.set_image(w), "cuda", 3),
                        "1024 px input, fp32")
                del sam
                torch.cuda.empty_cache()
        else:
            add("proposals", "SAM ViT-H AMG", None, "skipped: needs CUDA")
        # --- SAM 2.1 hiera-L -----------------------------------------------------------------
        if cuda:
            import importlib.util

            if importlib.util.find_spec("sam2") is None:
                add("proposals", "SAM 2.1 hiera-L AMG", None,
                    "skipped: no sam2 package (models extra)")
            else:
                from pipeline.models.random_checkpoints import sam2_random_state

                path, official = weights("sam2.1_hiera_large.pt",
                                         lambda: sam2_random_state("large"))
                note, kw = amg_weights(official)
                for amp in (None, "bf16"):
                    s2 = build_from_yaml("segmentor", "sam2", device="cuda",
                                         checkpoint=str(path), autocast=amp, **kw)
                    add("proposals", f"SAM 2.1 hiera-L AMG 32x32 @640w{' bf16' if amp else ''}",
                        timeit(lambda s2=s2: s2.propose(img, ImageContext(0, 0)), "cuda", 3),
                        note)
                    del s2
                torch.cuda.empty_cache()
        else:
            add("proposals", "SAM 2.1 hiera-L AMG", None, "skipped: needs CUDA")
        # --- FastSAM -----------------------------------------------------------------------
        from pipeline.models.segmenters.yolo_seg import decode

        onnx_path = args.fastsam_onnx
        note = "FastSAM-x ONNX"
        if not onnx_path and args.fastsam_graph:
            onnx_path = str(random_weights_onnx(Path(args.fastsam_graph), tmp / "fastsam_x.onnx"))
            note = "FastSAM-x architecture, random weights"
        if not onnx_path:
            from pipeline.models.random_checkpoints import build_yolov8_seg_onnx

            onnx_path = str(build_yolov8_seg_onnx(tmp / "fastsam_like.onnx"))
            note = "test graph: decoding cost only"
        runtime = "torch" if cuda else "onnxruntime"  # CUDA: onnx2torch, no onnxruntime-gpu
        fs_runtime = args.fastsam_runtime or runtime
        tdev = "cuda" if cuda else "cpu"
        note = f"{note}, runtime {fs_runtime}"
        try:
            # random weights score every anchor ~0.01: conf 0 keeps the decode at
            # max_proposals masks
            conf = 0.0 if "random weights" in note else 0.25
            fs = build_from_yaml("segmentor", "fastsam", device="cuda" if cuda else "cpu",
                                 checkpoint=onnx_path, conf=conf, max_proposals=200,
                                 runtime=fs_runtime)
        except (RuntimeError, ImportError) as e:  # no onnx2torch
            add("proposals", "FastSAM", None, f"skipped: {e}")
        else:
            out0, out1, lb = fs.raw(img)
            o0, o1 = torch.from_numpy(out0).to(tdev), torch.from_numpy(out1).to(tdev)
            add("proposals", "FastSAM decode (NMS + 200 masks)",
                timeit(lambda: decode(o0, o1, lb, conf=conf, iou=0.9, max_proposals=200), tdev,
                       args.repeat), note)
            add("proposals", "FastSAM propose (graph + decode + to CPU)",
                timeit(lambda: fs.propose(img, ImageContext(0, 0)), tdev, args.repeat), note)

        # --- YOLOE-seg (prompt-free) --------------------------------------------------------
        onnx_path = args.yoloe_onnx
        note = "YOLOE-11L-seg-pf ONNX"
        if not onnx_path:
            from pipeline.models.random_checkpoints import build_yolov8_seg_onnx

            onnx_path = str(build_yolov8_seg_onnx(tmp / "yoloe_like.onnx", nc=4585, seed=1,
                                                  cls_scale=1.0, cls_bias=0.5))
            note = "test graph (4585 classes): decoding cost only"
        note = f"{note}, runtime {runtime}"
        try:
            ye = build_from_yaml("segmentor", "yoloe", device="cuda" if cuda else "cpu",
                                 checkpoint=onnx_path, runtime=runtime)
        except (RuntimeError, ImportError) as e:
            add("proposals", "YOLOE-seg", None, f"skipped: {e}")
        else:
            out0, out1, lb = ye.raw(img)
            o0, o1 = torch.from_numpy(out0).to(tdev), torch.from_numpy(out1).to(tdev)
            add("proposals", "YOLOE-seg decode (class NMS + 300 masks)",
                timeit(lambda: decode(o0, o1, lb, conf=0.25, iou=0.7, max_proposals=300,
                                      agnostic=False), tdev, args.repeat), note)
            add("proposals", "YOLOE-seg propose (graph + decode + to CPU)",
                timeit(lambda: ye.propose(img, ImageContext(0, 0)), tdev, args.repeat), note)

    print(f"\nInference timings per image ({args.width}x{args.height}, {args.proposals} proposals"
          f", device {dev}{', ' + torch.cuda.get_device_name() if cuda else ''})")
    print(f"{'part':<11} {'model':<44} {'ms/image':>10} {'GFLOP':>8} {'floor ms':>9} "
          f"{'x floor':>8}  note")
    f = lambda v: "-" if v is None else f"{v:.2f}"  # noqa: E731
    for r in rows:
        print(f"{r['part']:<11} {r['model']:<44} {f(r['ms_per_image']):>10} "
              f"{f(r['gflop']):>8} {f(r['floor_ms']):>9} {f(r['x_floor']):>8}  {r['note']}")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"device": dev, "gpu": torch.cuda.get_device_name() if cuda
                               else None, "bf16_matmul_tflops": None if rate is None
                               else round(rate / 1e12, 1), "host": platform.node(),
                               "args": vars(args),
                               "rows": rows}, indent=2) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
