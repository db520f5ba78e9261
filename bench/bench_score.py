"""Benchmark: BOP 2D-detection scoring of N images x D detections, per evaluator.

    OMP_NUM_THREADS=1 python bench/bench_score.py [--images 10000] [--dets 100]
        [--reference-images 1000]

Builds a deterministic synthetic GT (``--gt`` instances per image over ``--cats`` objects,
10 % of them ``ignore``, areas below the box area as for occluded objects) and a BOP results
list (per image ``--dets`` detections: jittered copies of the GT, some with the wrong object
id, duplicates, clutter; score rising with IoU; one time per image), writes the results JSON
and times, per evaluator: loading the JSON, and ``score_results`` (validation, filtering,
COCOeval evaluate + accumulate, per-object AP, PR curves). The GT is given as a COCO dict
(building it from mask PNGs depends on the dataset and is not part of this figure).

The fast evaluators (``numpy``, ``faster``) run on all images; ``pycocotools`` (the reference,
~100x slower) on the first ``--reference-images`` images, where every evaluator is also run
and compared (max |difference| of the 12 stats). Prints a table and writes
``bench/results/bench_score.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from pipeline.metrics.results import load_results_json  # noqa: E402
from pipeline.metrics.scorer import BOP_STATS, score_results  # noqa: E402
from pipeline.utils.files import write_json  # noqa: E402


def make_case(n_images: int, n_dets: int, n_gt: int, n_cats: int, seed: int = 0):
    """(COCO GT dict, BOP results records) for the benchmark; deterministic in ``seed``."""
    rng = np.random.default_rng(seed)
    images, anns, recs = [], [], []
    per_scene = 100
    for i in range(n_images):
        scene, im = i // per_scene, i % per_scene
        images.append({"id": i + 1, "scene_id": scene, "im_id": im, "width": 1920,
                       "height": 1080})
        xy = rng.uniform(0, 1700, (n_gt, 2))
        wh = rng.uniform(12, 240, (n_gt, 2))
        cats = rng.integers(1, n_cats + 1, n_gt)
        visible = rng.uniform(0.05, 1.0, n_gt)
        for j in range(n_gt):
            anns.append({"id": len(anns) + 1, "image_id": i + 1, "category_id": int(cats[j]),
                         "bbox": [float(np.floor(xy[j, 0])), float(np.floor(xy[j, 1])),
                                  float(np.ceil(wh[j, 0])), float(np.ceil(wh[j, 1]))],
                         "area": int(wh[j, 0] * wh[j, 1] * visible[j]), "iscrowd": 0,
                         "ignore": bool(visible[j] < 0.1)})
        src = rng.integers(0, n_gt, n_dets)
        clutter = rng.random(n_dets) < 0.25
        jitter = rng.normal(0, 0.08, (n_dets, 4)) * np.c_[wh[src], wh[src]]
        boxes = np.c_[xy[src], wh[src]] + jitter
        boxes[clutter] = np.c_[rng.uniform(0, 1800, (clutter.sum(), 2)),
                               rng.uniform(10, 200, (clutter.sum(), 2))]
        boxes[:, 2:] = np.maximum(boxes[:, 2:], 1.0)
        cat = np.where(rng.random(n_dets) < 0.8, cats[src], rng.integers(1, n_cats + 1, n_dets))
        err = np.abs(jitter).sum(axis=1) / np.maximum(wh[src].sum(axis=1), 1)
        score = np.clip(np.where(clutter, rng.uniform(0, 0.6, n_dets),
                                 1.0 - err + rng.normal(0, 0.1, n_dets)), 0.0, 1.0)
        t = float(np.round(rng.uniform(0.05, 0.4), 6))
        for d in range(n_dets):
            recs.append({"scene_id": scene, "image_id": im, "category_id": int(cat[d]),
                         "score": float(score[d]), "bbox": [float(v) for v in boxes[d]],
                         "time": t})
    gt = {"images": images, "annotations": anns,
          "categories": [{"id": c, "name": str(c)} for c in range(1, n_cats + 1)]}
    return gt, recs


def subset(gt: dict, recs: list[dict], n_images: int):
    ims = gt["images"][:n_images]
    keep = {(im["scene_id"], im["im_id"]) for im in ims}
    ids = {im["id"] for im in ims}
    return ({"images": ims, "categories": gt["categories"],
             "annotations": [a for a in gt["annotations"] if a["image_id"] in ids]},
            [r for r in recs if (r["scene_id"], r["image_id"]) in keep])


def timed_score(gt: dict, path: Path, evaluator: str) -> dict:
    """Wall and CPU seconds of loading the results JSON and of ``score_results``."""
    t0, c0 = time.perf_counter(), time.process_time()
    recs = load_results_json(path)
    t1 = time.perf_counter()
    s = score_results(gt, recs, evaluator)
    t2, c2 = time.perf_counter(), time.process_time()
    return {"load_s": t1 - t0, "score_s": t2 - t1, "total_s": t2 - t0, "cpu_s": c2 - c0,
            "AP": s.stats["AP"], "stats": s.stats}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--images", type=int, default=10000)
    ap.add_argument("--dets", type=int, default=100)
    ap.add_argument("--gt", type=int, default=8)
    ap.add_argument("--cats", type=int, default=28)
    ap.add_argument("--reference-images", type=int, default=1000)
    ap.add_argument("--evaluators", default="numpy,faster")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path,
                    default=Path(__file__).resolve().parent / "results" / "bench_score.json")
    args = ap.parse_args()

    t0 = time.perf_counter()
    gt, recs = make_case(args.images, args.dets, args.gt, args.cats, args.seed)
    gen_s = time.perf_counter() - t0
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        full = Path(tmp) / "bench-method_bench-test.json"
        full.write_text(json.dumps(recs))
        n_ref = min(args.reference_images, args.images)
        gt_ref, recs_ref = subset(gt, recs, n_ref)
        small = Path(tmp) / "bench-method_benchref-test.json"
        small.write_text(json.dumps(recs_ref))
        del recs, recs_ref
        fast = [e for e in args.evaluators.split(",") if e]
        for ev in fast:
            r = timed_score(gt, full, ev)
            r.pop("stats")
            rows.append({"evaluator": ev, "images": args.images,
                         "detections": args.images * args.dets, **r})
        ref_stats = {}
        for ev in ["pycocotools", *fast]:
            r = timed_score(gt_ref, small, ev)
            ref_stats[ev] = r.pop("stats")
            rows.append({"evaluator": ev, "images": n_ref, "detections": n_ref * args.dets, **r,
                         "max_abs_diff_vs_pycocotools": max(
                             abs(ref_stats[ev][k] - ref_stats["pycocotools"][k])
                             for k in BOP_STATS)})
    print(f"synthetic case: {args.images} images x {args.dets} detections, {args.gt} GT per "
          f"image, {args.cats} objects (generated in {gen_s:.1f} s); "
          f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}, "
          f"{os.cpu_count()} CPUs")
    print(f"load average (1 min) at the end: {os.getloadavg()[0]:.1f}: wall seconds grow with "
          "the other processes' load, CPU seconds do not")
    print(f"{'evaluator':<12} {'images':>7} {'detections':>11} {'load s':>8} {'score s':>8} "
          f"{'wall s':>8} {'CPU s':>8} {'AP':>8} {'|d| vs ref':>11}")
    for r in rows:
        d = r.get("max_abs_diff_vs_pycocotools")
        print(f"{r['evaluator']:<12} {r['images']:>7} {r['detections']:>11} {r['load_s']:>8.2f} "
              f"{r['score_s']:>8.2f} {r['total_s']:>8.2f} {r['cpu_s']:>8.2f} {r['AP']:>8.5f} "
              f"{'' if d is None else f'{d:.1e}':>11}")
    write_json(args.out, {"args": {k: str(v) for k, v in vars(args).items()},
                          "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                                      "load_avg_1min": os.getloadavg()[0]},
                          "rows": rows})
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
