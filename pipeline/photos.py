"""A user's own photos: a folder of images, no BOP files -> BOP detections of the objects of an
onboarded dataset, and a picture per image with the labelled boxes (``stages.photos``).

The objects are a dataset's template descriptors, as the pipeline made them:
``outputs/<ds>/descriptors/<descriptor>/<source>/templates.parquet`` (``templates.source``
``static``: the Gaussians fitted to its onboarding videos; ``cad``: its CAD models). Nothing is
copied into another dataset's outputs. The images go through the configured segmenter and
descriptor and the matching of the ``match`` stage (``pipeline.models``, ``pipeline.matching``;
the weight-free ``segmentor=classical descriptor=classical`` need no checkpoint); the oracle
segmenter needs GT and is refused. The camera is not needed for 2D detection: intrinsics,
when given, are checked and kept beside the results (for a later pose step).

Writes ``outputs/photos/<name>/`` (``Layout.photos``):

- ``<method>_<bop>-photos.json``: BOP results records ``{scene_id: 1, image_id, category_id,
  score, bbox [x, y, w, h] in the photo's pixels, time}`` (``bop``: the objects dataset's BOP
  name; the toolkit's name rules), sorted as the match stage sorts them;
- ``images.json``: per ``image_id`` the file, its size and the intrinsics (if any), and the
  objects' names;
- ``pictures/<file stem>.png``: the photo with the ``draw_top`` best detections boxed and
  labelled ``<obj_id> <name> <score>``;
- ``report.json``: what ran (objects dataset, source, segmenter, descriptor, method), the
  counts and the mean time per image.

There is no GT, so nothing is scored and the leaderboard is never written.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from pipeline.bop import io
from pipeline.utils.files import FileFormatError, read_json, write_json

log = logging.getLogger(__name__)

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")
PHOTO_SCENE_ID = 1  # the folder is one scene of the results file
SPLIT = "photos"    # the results file's split: <method>_<bop>-photos.json
PICTURES = "pictures"
IMAGES_FILE = "images.json"


@dataclass(frozen=True)
class Photo:
    image_id: int
    path: Path


def list_photos(folder: str | Path) -> list[Photo]:
    """The image files directly in ``folder`` (by name; ``IMAGE_SUFFIXES``, any case), with
    ids 0, 1, ...; ``FileFormatError`` for a missing folder, no image, or two files whose
    pictures would share a name."""
    folder = Path(folder)
    if not folder.is_dir():
        raise FileFormatError(f"photos folder not found: {folder}")
    files = sorted(p for p in folder.iterdir()
                   if p.is_file() and p.suffix.lower() in IMAGE_SUFFIXES)
    if not files:
        raise FileFormatError(f"no image in {folder} (expected files ending in "
                              f"{', '.join(IMAGE_SUFFIXES)})")
    stems: dict[str, str] = {}
    for p in files:
        if p.stem in stems:
            raise FileFormatError(f"{folder}: {stems[p.stem]} and {p.name} would share the "
                                  f"picture {PICTURES}/{p.stem}.png; rename one")
        stems[p.stem] = p.name
    return [Photo(i, p) for i, p in enumerate(files)]


def _camera(entry: Any, where: str) -> dict[str, Any]:
    """``{"cam_K": [9 floats]}`` of ``{"cam_K": [9]}`` or ``{"fx", "fy", "cx", "cy"}``."""
    if not isinstance(entry, Mapping):
        raise FileFormatError(f"{where}: expected an object with cam_K or fx, fy, cx, cy")
    if "cam_K" in entry:
        k = entry["cam_K"]
        if not isinstance(k, list) or len(k) != 9:
            raise FileFormatError(f"{where}: cam_K must be 9 numbers (row-major 3x3)")
    elif all(n in entry for n in ("fx", "fy", "cx", "cy")):
        k = [entry["fx"], 0.0, entry["cx"], 0.0, entry["fy"], entry["cy"], 0.0, 0.0, 1.0]
    else:
        raise FileFormatError(f"{where}: expected cam_K [9] or fx, fy, cx, cy")
    try:
        k = [float(v) for v in k]
    except (TypeError, ValueError):
        raise FileFormatError(f"{where}: intrinsics must be numbers, got {k!r:.80}") from None
    if not all(math.isfinite(v) for v in k) or k[0] <= 0 or k[4] <= 0:
        raise FileFormatError(f"{where}: intrinsics must be finite with fx, fy > 0: {k}")
    return {"cam_K": k}


def load_intrinsics(path: str | Path | None, photos: list[Photo]) -> dict[int, dict] | None:
    """Per image id ``{"cam_K": [9]}`` from a JSON file holding one camera for every photo
    (``{"cam_K": [...]}`` or ``{"fx", "fy", "cx", "cy"}``) or one per file name
    (``{"IMG_1.jpg": {...}, ...}``, every photo named); None without a file."""
    if path is None:
        return None
    raw = read_json(path, "intrinsics file")
    if isinstance(raw, Mapping) and ("cam_K" in raw or "fx" in raw):
        cam = _camera(raw, str(path))
        return {p.image_id: cam for p in photos}
    if not isinstance(raw, Mapping):
        raise FileFormatError(f"{path}: expected a JSON object (one camera, or one per file)")
    missing = [p.path.name for p in photos if p.path.name not in raw]
    if missing:
        raise FileFormatError(f"{path}: no intrinsics for {', '.join(missing[:5])} (one "
                              "camera for all photos, or one entry per file name)")
    return {p.image_id: _camera(raw[p.path.name], f"{path} [{p.path.name!r}]") for p in photos}


def object_names(dataset_root: str | Path) -> dict[int, str]:
    """``{obj_id: name}`` of a built-in dataset's ``objects.json``; ``{}`` where there is none."""
    p = Path(dataset_root) / "objects.json"
    if not p.is_file():
        return {}
    return {int(o["obj_id"]): str(o["name"]) for o in read_json(p, "objects file")}


def _colour(obj_id: int) -> tuple[int, int, int]:
    rng = np.random.default_rng(int(obj_id))
    return tuple(int(c) for c in rng.integers(60, 256, 3))


def draw_detections(image: np.ndarray, records: list[dict], names: Mapping[int, str],
                    top: int) -> np.ndarray:
    """RGB uint8 [H, W, 3]: ``image`` (RGB or gray) with the ``top`` best ``records`` boxed and
    labelled ``<obj_id> <name> <score>`` (the best drawn last, on top)."""
    out = image if image.ndim == 3 else np.repeat(image[..., None], 3, axis=2)
    out = np.ascontiguousarray(out.copy())
    h, w = out.shape[:2]
    thick = max(1, round(min(h, w) / 240))
    scale = max(0.4, min(h, w) / 800)
    best = sorted(records, key=lambda r: -r["score"])[:max(0, int(top))]
    for r in reversed(best):
        x, y, bw, bh = (round(v) for v in r["bbox"])
        col = _colour(r["category_id"])
        cv2.rectangle(out, (x, y), (x + bw - 1, y + bh - 1), col, thick)
        label = f"{r['category_id']} {names.get(r['category_id'], '')} {r['score']:.2f}"
        label = " ".join(label.split())
        (tw, th), base = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, scale, thick)
        ty = y - 4 if y - th - 6 >= 0 else min(h - 1, y + th + 4)
        cv2.rectangle(out, (x, ty - th - 2), (x + tw + 2, ty + base - 2), col, -1)
        cv2.putText(out, label, (x + 1, ty - 1), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0),
                    thick, cv2.LINE_AA)
    return out


def detect_photos(cfg, folder: str | Path, out_dir: str | Path,
                  intrinsics: str | Path | None = None, draw_top: int = 5) -> dict[str, Any]:
    """Detect the objects of ``cfg.dataset`` (its template descriptors for ``cfg.descriptor`` /
    ``cfg.templates.source``) in the photos of ``folder``; writes ``out_dir`` (module
    docstring) and returns the report."""
    from pipeline.formats.descriptors import read_descriptor_table
    from pipeline.layout import results_file_name, run_paths
    from pipeline.matching.detect import bop_records, sort_records
    from pipeline.matching.run import MatchSettings, bank_from_table, match_image
    from pipeline.models import build_descriptor, build_segmenter
    from pipeline.models.crops import to_model_image
    from pipeline.models.segmenters.base import ImageContext

    photos = list_photos(folder)
    cams = load_intrinsics(intrinsics, photos)
    paths = run_paths(cfg)
    table = paths.template_descriptors
    ds = str(cfg.dataset.name)
    if not table.is_file():
        src = f" templates.source={paths.source}" if paths.source != "static" else ""
        raise FileFormatError(
            f"no template descriptors of {ds} at {table}: onboard the objects first, e.g. "
            f"python -m stages.render_templates dataset={ds}{src} && python -m "
            f"stages.describe_templates dataset={ds} descriptor={paths.descriptor}{src}"
            + (" (static templates need onboard_masks and fit_gaussians before)"
               if paths.source == "static" else ""))
    device = str(cfg.device)
    settings = MatchSettings.from_config(cfg.matching, source=paths.source)
    seg = build_segmenter(cfg.segmentor, device)
    if seg.reads_gt:
        raise FileFormatError(f"segmentor={paths.segmentor} reads GT masks; photos have none: "
                              "use segmentor=classical, sam, fastsam, ...")
    desc = build_descriptor(cfg.descriptor, device)
    bank = bank_from_table(read_descriptor_table(table), device)
    names = object_names(cfg.dataset.root)
    out = Path(out_dir)
    for old in sorted((out / PICTURES).glob("*.png")):  # a previous run's pictures
        old.unlink()
    records: list[dict] = []
    images: list[dict] = []
    seconds: list[float] = []
    max_px = cfg.dataset.get("max_image_pixels")
    for ph in photos:
        raw = io.read_image(ph.path, max_px)
        img = to_model_image(raw, str(cfg.dataset.color))
        t0 = time.perf_counter()
        props = seg.propose(img, ImageContext(PHOTO_SCENE_ID, ph.image_id, None))
        t_seg = time.perf_counter() - t0
        m = match_image(img, props, desc, bank, settings, what=str(ph.path))
        recs = bop_records(PHOTO_SCENE_ID, ph.image_id, m.detections, t_seg + m.seconds)
        records += recs
        seconds.append(t_seg + m.seconds)
        io.write_image(out / PICTURES / f"{ph.path.stem}.png",
                       draw_detections(raw, recs, names, draw_top))
        entry = {"image_id": ph.image_id, "file": str(ph.path.resolve()),
                 "width": int(raw.shape[1]), "height": int(raw.shape[0]),
                 "n_proposals": len(props), "n_detections": len(recs)}
        if cams is not None:
            entry.update(cams[ph.image_id])
        images.append(entry)
        log.info("%s: %d proposals, %d detections (%.2f s)", ph.path.name, len(props),
                 len(recs), t_seg + m.seconds)
    if cfg.matching.fixed_time is not None:  # as the match stage: e.g. -1, "not recorded"
        for r in records:
            r["time"] = float(cfg.matching.fixed_time)
    records = sort_records(records)
    results = out / results_file_name(paths.method, paths.layout.bop_name(ds), SPLIT)
    write_json(results, records, indent=None)
    write_json(out / IMAGES_FILE, {"scene_id": PHOTO_SCENE_ID, "folder": str(Path(folder)
                                                                                 .resolve()),
                                   "objects": {str(k): v for k, v in sorted(names.items())},
                                   "images": images})
    report = {"objects": ds, "source": paths.source, "segmentor": paths.segmentor,
              "descriptor": paths.descriptor, "method": paths.method,
              "template_descriptors": str(table), "results": str(results),
              "n_images": len(photos), "n_detections": len(records),
              "intrinsics": str(intrinsics) if intrinsics else None,
              "mean_time_s": float(np.mean(seconds)) if seconds else None}
    write_json(out / "report.json", report)
    return report
