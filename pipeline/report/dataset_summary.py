"""Summary of a BOP dataset: counts, a visibility histogram and a contact sheet of test images.

``summarize_dataset(ds)`` reads everything through ``pipeline.bop`` (so it works for real
datasets too) and returns a JSON-able dict; ``contact_sheet(ds)`` draws a few test images
(in their ideal camera) with the GT ``bbox_visib`` boxes coloured by object id, dashed for
instances below the ``ignore`` visibility; ``write_summary`` writes both under
``<root>/summary/`` and returns the table text printed by the ``data`` stage.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np

from pipeline.bop.camera import Fisheye624
from pipeline.bop.dataset import BopDataset
from pipeline.utils.files import atomic_write, write_json

VISIB_BINS: tuple[float, ...] = (0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0000001)


def summarize_dataset(ds: BopDataset, targets_file: str = "test_targets_bop24.json",
                      low_visib: float = 0.1) -> dict[str, Any]:
    """Objects, onboarding frames, test images, instances and a visib_fract histogram."""
    obj_ids = ds.obj_ids()
    onb = {}
    for o in obj_ids:
        n = 0
        for side in ("up", "down"):
            try:
                n += len(ds.onboarding(o, side).image_ids())
            except Exception:  # a real dataset may ship only one side
                pass
        onb[o] = n
    n_img = n_inst = n_empty = n_low = 0
    visib = []
    per_obj = {o: 0 for o in obj_ids}
    modalities: dict[str, int] = {}
    for sid in ds.scene_ids():
        m = ds.scene_modality(sid) or "-"
        modalities[m] = modalities.get(m, 0) + len(ds.image_ids(sid))
        for im in ds.image_ids(sid):
            gts = ds.gt(sid, im)
            n_img += 1
            n_empty += not any(g.info is None or g.info["visib_fract"] > 0 for g in gts)
            for g in gts:
                n_inst += 1
                per_obj[g.obj_id] = per_obj.get(g.obj_id, 0) + 1
                if g.info is not None:
                    visib.append(g.info["visib_fract"])
                    n_low += g.info["visib_fract"] < low_visib
    hist, _ = np.histogram(np.asarray(visib, dtype=np.float64), bins=VISIB_BINS)
    try:
        n_targets = len(ds.targets(targets_file))
    except Exception:
        n_targets = None
    return {
        "root": str(ds.root), "split": ds.split, "objects": len(obj_ids), "obj_ids": obj_ids,
        "onboarding_frames": int(sum(onb.values())),
        "onboarding_frames_per_object": {str(k): v for k, v in onb.items()},
        "scenes": len(ds.scene_ids()), "test_images": n_img, "images_without_objects": n_empty,
        "instances": n_inst, "instances_per_object": {str(k): v for k, v in per_obj.items()},
        f"instances_visib_below_{low_visib}": int(n_low),
        "visib_hist": {"bins": [round(b, 3) for b in VISIB_BINS[:-1]] + [1.0],
                       "counts": [int(c) for c in hist]},
        "modalities": modalities, "targets": n_targets,
    }


def format_summary(name: str, s: dict[str, Any]) -> str:
    """A small text table of ``summarize_dataset``'s output."""
    b, c = s["visib_hist"]["bins"], s["visib_hist"]["counts"]
    hist = "  ".join(f"[{b[i]:.1f},{b[i + 1]:.1f}):{c[i]}" for i in range(len(c)))
    low_key = next(k for k in s if k.startswith("instances_visib_below_"))
    rows = [("dataset", name), ("objects", s["objects"]),
            ("onboarding frames", s["onboarding_frames"]),
            ("scenes / test images", f"{s['scenes']} / {s['test_images']}"),
            ("images without objects", s["images_without_objects"]),
            ("instances", s["instances"]), (low_key.replace("_", " "), s[low_key]),
            ("modalities (images)", ", ".join(f"{k}:{v}" for k, v in s["modalities"].items())),
            ("visib_fract histogram", hist)]
    w = max(len(r[0]) for r in rows)
    return "\n".join(f"{k:<{w}}  {v}" for k, v in rows)


def _color(obj_id: int) -> tuple[int, int, int]:
    rng = np.random.default_rng(obj_id)
    hsv = np.uint8([[[rng.integers(0, 180), 220, 255]]])
    return tuple(int(v) for v in cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0, 0])


def contact_sheet(ds: BopDataset, n_images: int = 6, tile_width: int = 320,
                  columns: int = 3, low_visib: float = 0.1) -> np.ndarray:
    """uint8 [H, W, 3]: the first ``n_images`` test images spread over the scenes, GT
    ``bbox_visib`` drawn (in the raw image's coordinates, then undistorted for fisheye)."""
    picks = []
    scenes = ds.scene_ids()
    per = max(1, int(np.ceil(n_images / max(1, len(scenes)))))
    for sid in scenes:
        ims = ds.image_ids(sid)
        step = max(1, len(ims) // per)
        picks += [(sid, im) for im in ims[::step][:per]]
    picks = picks[:n_images]
    tiles = []
    for sid, im in picks:
        img = ds.read_image(sid, im, undistort=False)
        img = np.repeat(img[:, :, None], 3, 2) if img.ndim == 2 else img.copy()
        for g in ds.gt(sid, im):
            if g.info is None or g.info["bbox_visib"][0] < 0:
                continue
            x, y, w, h = g.info["bbox_visib"]
            col = _color(g.obj_id)
            thick = 1 if g.info["visib_fract"] < low_visib else 2
            cv2.rectangle(img, (x, y), (x + w, y + h), col, thick)
            cv2.putText(img, f"{g.obj_id}:{g.info['visib_fract']:.2f}", (x, max(10, y - 3)),
                        cv2.FONT_HERSHEY_SIMPLEX, 0.4, col, 1, cv2.LINE_AA)
        cam = ds.camera(sid, im)
        if isinstance(cam, Fisheye624):
            from pipeline.bop.camera import undistort_image

            img = undistort_image(img, cam, cam.ideal_equidistant())
        scale = tile_width / img.shape[1]
        t = cv2.resize(img, (tile_width, int(round(img.shape[0] * scale))),
                       interpolation=cv2.INTER_AREA)
        cv2.putText(t, f"scene {sid} im {im}", (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                    (255, 255, 255), 1, cv2.LINE_AA)
        tiles.append(t)
    if not tiles:
        return np.zeros((32, tile_width, 3), np.uint8)
    th = max(t.shape[0] for t in tiles)
    tiles = [np.pad(t, ((0, th - t.shape[0]), (0, 0), (0, 0))) for t in tiles]
    while len(tiles) % columns:
        tiles.append(np.zeros_like(tiles[0]))
    rows = [np.concatenate(tiles[i : i + columns], 1) for i in range(0, len(tiles), columns)]
    return np.concatenate(rows, 0)


def write_summary(ds: BopDataset, name: str, out_dir: str | Path | None = None,
                  targets_file: str = "test_targets_bop24.json", n_images: int = 6,
                  low_visib: float = 0.1) -> str:
    """Write ``summary.json`` and ``contact_sheet.png`` to ``out_dir`` (default
    ``<root>/summary``); return the printable table."""
    from pipeline.bop.io import write_image

    out = Path(out_dir) if out_dir is not None else ds.root / "summary"
    s = summarize_dataset(ds, targets_file, low_visib)
    s["name"] = name
    write_json(out / "summary.json", s)
    write_image(out / "contact_sheet.png", contact_sheet(ds, n_images, low_visib=low_visib))
    text = format_summary(name, s)
    atomic_write(out / "summary.txt", lambda p: p.write_text(text + "\n"))
    return text
