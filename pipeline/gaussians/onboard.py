"""Onboard one object of a BOP dataset: load its crops, fit its Gaussians, evaluate, save; and
the fit stage's ``metrics.json`` over all objects (``fit_metrics``)."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from pipeline.formats.gaussians import write_gaussians_ply
from pipeline.gaussians.evaluate import evaluate_views
from pipeline.gaussians.fit import fit_gaussians
from pipeline.gaussians.model import Gaussians
from pipeline.gaussians.rasterize import build_rasterizer
from pipeline.gaussians.views import load_onboarding_views, split_holdout
from pipeline.layout import Layout, obj_key
from pipeline.utils.files import read_json, write_json


def _finite(x: float) -> float | None:
    return None if x is None or not math.isfinite(x) else round(float(x), 4)


def onboard_object(dataset, obj_id: int, cfg, out_dir: Path) -> tuple[Gaussians, dict]:
    """Fit ``obj_id`` with ``cfg.fit`` / ``cfg.renderer`` on ``cfg.device``; write
    ``obj_XXXXXX.ply`` and ``obj_XXXXXX.json`` (metrics) into ``out_dir``."""
    t0 = time.perf_counter()
    onb = cfg.fit
    bg = np.asarray(list(onb.background), dtype=np.float32)
    views = load_onboarding_views(dataset, obj_id, onb,
                                  Layout.from_config(cfg).onboarding_masks(cfg.dataset.name), bg)
    train, test = split_holdout(views, int(onb.holdout_every))
    gray = str(cfg.dataset.get("color", "rgb")) == "gray"
    t_load = time.perf_counter() - t0
    raster = build_rasterizer(cfg.renderer)
    g, stats = fit_gaussians(train, onb, raster, str(cfg.device), int(cfg.seed) + obj_id,
                             gray=gray, log_every=int(onb.get("log_every", 0)),
                             log_name=obj_key(obj_id))
    ev = evaluate_views(g, test, onb, raster, str(cfg.device), gray=gray)
    name = obj_key(obj_id)
    write_gaussians_ply(Path(out_dir) / f"{name}.ply", g)
    metrics = {"obj_id": obj_id, "psnr_masked": _finite(ev["psnr_masked"]),
               "iou": _finite(ev["iou"]), "psnr_min": _finite(ev.get("psnr_min")),
               "iou_min": _finite(ev.get("iou_min")), "n_train": len(train),
               "n_heldout": len(test), "n_gaussians": g.n, "n_init": stats["n_init"],
               "skipped_steps": stats["skipped_steps"], "load_seconds": round(t_load, 3),
               "hull_seconds": stats["hull_seconds"], "fit_seconds": stats["fit_seconds"],
               "total_seconds": round(time.perf_counter() - t0, 3),
               "iterations": stats["iterations"], "masks": str(onb.masks),
               "device": str(cfg.device), "backend": str(cfg.renderer.backend),
               "densify": stats["densify"]}
    write_json(Path(out_dir) / f"{name}.json", metrics)
    return g, metrics


def fit_metrics(out_dir: str | Path, keys: list[str], masks: str) -> dict:
    """The fit stage's ``metrics.json``: means over the objects fitted (their ``.json``) and
    per object the held-out PSNR / IoU, seconds, Gaussians and frames."""
    per_obj = {k: read_json(Path(out_dir) / f"{k}.json") for k in keys
               if (Path(out_dir) / f"{k}.json").is_file()}
    vals = list(per_obj.values())

    def mean(name: str) -> float | None:
        xs = [v[name] for v in vals if v.get(name) is not None]
        return round(sum(xs) / len(xs), 4) if xs else None

    return {
        "n_objects": len(vals), "masks": str(masks),
        "psnr_masked_mean": mean("psnr_masked"),
        "iou_mean": mean("iou"), "fit_seconds_mean": mean("fit_seconds"),
        "n_gaussians_mean": mean("n_gaussians"),
        "objects": {k: {m: v.get(m) for m in ("psnr_masked", "iou", "fit_seconds",
                                                "n_gaussians", "n_train", "n_heldout")}
                    for k, v in per_obj.items()}}
