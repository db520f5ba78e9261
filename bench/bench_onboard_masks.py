"""Benchmark: onboarding-mask IoU vs GT and seconds per sequence on the synthetic datasets.

    python bench/bench_onboard_masks.py [--datasets synth_hopev2 synth_handal synth_hot3d]
        [--max-sequences N] [--threads 2] [hydra overrides, e.g. onboard_masks=sam]

Runs the configured method (default the weight-free ``grabcut_hull``) on every onboarding
sequence of each dataset (built with ``python -m stages.data dataset=<ds>``; a missing dataset
is skipped with the reason), with the GT-free check and its retries as the stage runs them
(``pipeline.onboarding.masks.estimate_checked``), prints a table per dataset and writes
``bench/results/onboard_masks.json``. Targets (issues 26, 39): on the built-in datasets no
object under IoU 0.85 and mean >= 0.95; on ``synth_hard`` mean >= 0.90; the check flags the
frames under IoU ``--bad-iou`` (0.8) with recall >= 0.95 and precision >= 0.8 (frame level:
a frame counts as flagged when the check flagged it or its whole sequence). Seconds per
sequence (estimate, check and retries) are reported beside it, wall and CPU (this process:
``--threads 1`` makes them the same on an idle core, and the CPU figure holds on a loaded one;
the summary gives their mean and median). ``--build-root DIR`` builds only what the masks need
(models and onboarding sequences, no test scenes) under ``DIR/<dataset.name>``, e.g. the
issue-39 speed figures, clean and with capture effects:

    python bench/bench_onboard_masks.py --threads 1 --build-root /tmp/om_fx --out fx.json
    python bench/bench_onboard_masks.py dataset.synth.effects.clean=true --threads 1 \
        --build-root /tmp/om_clean --out clean.json

(the built-in datasets have the effects on; ``clean=true`` renders them exactly).

The check's thresholds were set on ``synth_hard`` seeds 11 and 31-33 and the built-in datasets
(``conf/mask_check/default.yaml`` says which chose what); other seeds of the same recipe (other
desks, lighting and poses) are held-out sets to measure it on, seeds 41-43 so far, e.g.:

    python bench/bench_onboard_masks.py dataset.name=synth_hard41 dataset.synth.seed=41 \
        --datasets synth_hard --threads 1 --build-root /tmp/om_fx \
        --out bench/results/onboard_masks_hard41.json

(the overrides before ``--datasets``: after it, they would be read as dataset names).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def _objects(rows: list[dict]) -> dict[str, float]:
    """Mean IoU per object over its frames (both sides)."""
    from collections import defaultdict

    per: dict[str, list[float]] = defaultdict(list)
    for r in rows:
        per[str(int(r["sequence"][4:10]))] += r["iou"]
    return {k: round(sum(v) / len(v), 4) for k, v in per.items() if v}


def _frame_counts(rows: list[dict], bad_iou: float) -> dict:
    """Frame-level recall and precision of the check: frames under ``bad_iou`` vs the frames
    it flagged (those of a flagged sequence included)."""
    n = bad = flagged = hit = 0
    for r in rows:
        f = set(r["flagged_frames"])
        for i, v in enumerate(r["iou"]):
            n += 1
            bad += v < bad_iou
            flagged += i in f
            hit += (v < bad_iou) and (i in f)
    return {"n_frames": n, "n_frames_bad": bad, "n_frames_flagged": flagged,
            "n_frames_bad_flagged": hit, "frame_recall": round(hit / bad, 4) if bad else None,
            "frame_precision": round(hit / flagged, 4) if flagged else None}


def _digest(masks) -> str:
    """sha-256 of a sequence's masks (shapes and bits): two runs' masks equal or not."""
    import hashlib

    import numpy as np

    h = hashlib.sha256()
    for m in masks:
        h.update(np.asarray(m.shape, np.int64).tobytes() + np.packbits(m).tobytes())
    return h.hexdigest()


def _build_onboarding(cfg, build_root: Path) -> Path:
    """The dataset root under ``build_root`` with the models and every onboarding sequence of
    ``cfg.dataset`` built there (the bytes of a whole build's; those already built are kept)."""
    from pipeline import layout
    from pipeline.synth.generate import build_objects, make_work, onboarding_done, resolve_size

    s = resolve_size(cfg.dataset.synth)
    root = build_root / str(cfg.dataset.name) / str(cfg.dataset.bop_name)
    work = make_work({"synth": s, "root": str(root)})
    if not (root / "models" / "models_info.json").is_file():
        work(layout.SYNTH_MODELS)
    for o in build_objects(s):
        for side in ("up", "down"):
            if not onboarding_done(root, o.obj_id, side, s):
                work(layout.synth_sequence_key(o.obj_id, side))
    return root


def _sequence_row(key: str, ds, method, check, seed: int, prof=None) -> dict:
    """One sequence's masks estimated and checked as the stage does (printed as a table row):
    its IoU per frame against the GT, seconds, the check's figures and retries; a failure is
    a row too (IoU 0, every frame flagged). ``prof``: a ``cProfile.Profile`` enabled around the
    estimate."""
    import numpy as np

    from pipeline.layout import parse_sequence_key
    from pipeline.masks import mask_iou
    from pipeline.onboarding.masks import estimate_checked
    from pipeline.onboarding.sequence import load_sequence

    obj_id, side = parse_sequence_key(key)
    seq = load_sequence(ds.onboarding(obj_id, side), obj_id, side, max_frames=method.max_frames)
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        if prof is not None:
            prof.enable()
        try:
            est, q, retries = estimate_checked(seq, method, seed, check)
        finally:
            if prof is not None:
                prof.disable()
    except Exception as e:
        dt = time.perf_counter() - t0
        print(f"{key:<18} {len(seq):>6} {'FAILED':>9} {'':>9} {dt:>7.2f}  {e}")
        return {"sequence": key, "failed": f"{type(e).__name__}: {e}",
                "seconds": dt, "cpu_seconds": time.process_time() - c0,
                "mean_iou": 0.0, "min_iou": 0.0, "frames": len(seq),
                "iou": [0.0] * len(seq), "flagged_frames": list(range(len(seq)))}
    dt, cpu = time.perf_counter() - t0, time.process_time() - c0
    ious = ([mask_iou(m, g) for m, g in zip(est.masks, seq.gt_masks, strict=True)]
            if seq.gt_masks is not None else [])
    row = {"sequence": key, "frames": len(seq), "seconds": round(dt, 3),
           "cpu_seconds": round(cpu, 3), "iou": [round(v, 4) for v in ious],
           "masks_sha256": _digest(est.masks),
           "flagged_frames": (list(range(len(seq))) if q["flagged"]
                              else q.get("flagged_frames", [])),
           "mean_iou": float(np.mean(ious)) if ious else None,
           "min_iou": float(np.min(ious)) if ious else None,
           "plane_contrast": est.info.get("plane_contrast"),
           "check_score": q["score"], "flagged": q["flagged"], "retries": retries,
           "check": {k: q.get(k) for k in ("inside", "min_inside", "area_cv",
                                           "consistency", "separability", "outside_px",
                                           "max_outside_px", "frame_score",
                                           "frame_inside", "frame_cover",
                                           "frame_border")}}
    mi = f"{row['mean_iou']:>9.4f} {row['min_iou']:>9.4f}" if ious else f"{'(no GT)':>19}"
    nf = len(row["flagged_frames"])
    print(f"{key:<18} {len(seq):>6} {mi} {dt:>7.2f} {cpu:>7.2f} {q['score']:>6.3f} "
          f"{max(0, len(retries) - 1):>7}" + ("  FLAGGED" if q["flagged"] else "")
          + (f"  {nf} frames flagged" if nf and not q["flagged"] else ""), flush=True)
    return row


def _summary(rows: list[dict], bad_iou: float) -> dict:
    """A dataset's figures over its sequence rows: IoU, seconds, per object, and the check's
    recall and precision on the sequences and frames under ``bad_iou``."""
    import numpy as np

    scored = [r for r in rows if r["mean_iou"] is not None]
    summ = {"n_sequences": len(rows), "n_failed": sum("failed" in r for r in rows),
            "mean_iou": float(np.mean([r["mean_iou"] for r in scored])) if scored else None,
            "min_sequence_iou": float(np.min([r["mean_iou"] for r in scored]))
            if scored else None,
            "seconds_per_sequence": float(np.mean([r["seconds"] for r in rows]))
            if rows else None,
            "cpu_seconds_per_sequence": float(np.mean([r["cpu_seconds"] for r in rows]))
            if rows else None,
            "median_cpu_seconds_per_sequence": float(np.median([r["cpu_seconds"] for r in rows]))
            if rows else None,
            "objects": _objects(scored),
            "target_mean_iou": 0.90, "sequences": rows}
    bad = [r for r in scored if r["mean_iou"] < bad_iou]
    flagged = [r for r in rows if r.get("flagged") or "failed" in r]
    hit = [r for r in bad if r.get("flagged") or "failed" in r]
    summ.update(bad_iou=bad_iou, n_bad=len(bad), n_flagged=len(flagged),
                check_recall=len(hit) / len(bad) if bad else None,
                check_precision=(sum(r["mean_iou"] is not None and r["mean_iou"] <
                                     bad_iou for r in flagged) / len(flagged)
                                 if flagged else None))
    summ.update(_frame_counts(scored, bad_iou))
    return summ


def _print_summary(summ: dict, bad_iou: float) -> None:
    print(f"{'mean':<18} {'':>6} {summ['mean_iou']:>9.4f} {summ['min_sequence_iou']:>9.4f} "
          f"{summ['seconds_per_sequence']:>7.2f}  (CPU "
          f"{summ['cpu_seconds_per_sequence']:.2f} s a sequence, median "
          f"{summ['median_cpu_seconds_per_sequence']:.2f})")
    worst = min(summ["objects"].items(), key=lambda kv: kv[1])
    print(f"objects: lowest mean IoU {worst[1]:.4f} (obj {worst[0]})")
    print(f"check: {summ['n_flagged']} sequences flagged, {summ['n_bad']} under IoU "
          f"{bad_iou}; recall {summ['check_recall']}, precision "
          f"{summ['check_precision']}")
    print(f"frames: {summ['n_frames_flagged']} of {summ['n_frames']} flagged, "
          f"{summ['n_frames_bad']} under IoU {bad_iou}; recall "
          f"{summ['frame_recall']}, precision {summ['frame_precision']}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--datasets", nargs="+",
                    default=["synth_hopev2", "synth_handal", "synth_hot3d"])
    ap.add_argument("--max-sequences", type=int, default=None)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--bad-iou", type=float, default=0.8)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "onboard_masks.json"))
    ap.add_argument("--build-root", default=None,
                    help="build each dataset's models and onboarding sequences (no test "
                         "scenes) under this folder, reusing those already there, and read "
                         "them from it")
    ap.add_argument("--profile", default=None,
                    help="cProfile the mask estimates (check and retries included) and write "
                         "the stats to this file (pstats), printing the top entries")
    args, overrides = ap.parse_known_args()
    if any("=" in d for d in args.datasets):
        ap.error(f"--datasets {' '.join(args.datasets)}: an override among the dataset names "
                 "(put the overrides before --datasets)")
    for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(v, str(args.threads))
    import cv2

    from pipeline.bop.dataset import BopDataset
    from pipeline.config import load_config
    from pipeline.onboarding.masks import build_check, build_mask_method, sequence_keys

    cv2.setNumThreads(args.threads)
    os.chdir(ROOT)
    prof = None
    if args.profile:
        import cProfile

        prof = cProfile.Profile(time.process_time)  # CPU seconds: the box is shared
    results: dict = {"threads": args.threads, "overrides": overrides, "datasets": {}}
    for name in args.datasets:
        cfg = load_config([f"dataset={name}", *overrides])
        if args.build_root:
            root = _build_onboarding(cfg, Path(args.build_root))
            cfg = load_config([f"dataset={name}", *overrides, f"dataset.root={root}"])
        try:
            ds = BopDataset.from_config(cfg.dataset)
            keys = sequence_keys(ds)
        except Exception as e:  # a dataset not built here is skipped, with the reason
            print(f"{name}: skipped ({type(e).__name__}: {e})")
            results["datasets"][name] = {"skipped": str(e)}
            continue
        keys = keys[: args.max_sequences] if args.max_sequences else keys
        method = build_mask_method(cfg.onboard_masks, str(cfg.device))
        check = build_check(cfg.mask_check)
        print(f"\n{name} ({cfg.onboard_masks.method})")
        print(f"{'sequence':<18} {'frames':>6} {'mean IoU':>9} {'min IoU':>9} {'s':>7} "
              f"{'CPU s':>7} {'check':>6} {'retries':>7}")
        rows = [_sequence_row(key, ds, method, check, int(cfg.seed), prof) for key in keys]
        summ = results["datasets"][name] = _summary(rows, args.bad_iou)
        if summ["mean_iou"] is not None:
            _print_summary(summ, args.bad_iou)
    if prof is not None:
        import pstats

        prof.dump_stats(args.profile)
        print(f"\nprofile ({args.profile}), top 25 by own time:")
        pstats.Stats(args.profile).sort_stats("tottime").print_stats(25)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(f"\nwrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
