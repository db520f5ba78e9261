"""The template artifact (stage ``render_templates`` -> ``describe_templates``).

One folder per object: ``rgb/NNNNNN.png`` (uint8 RGB), ``depth/NNNNNN.png`` (uint16, value x
``depth_scale_mm`` = mm, 0 = background), ``mask/NNNNNN.png`` (0 / 255) and ``poses.json``,
written last so that its presence means the folder is complete::

    {<meta>..., "camera": Camera.to_dict(), "depth_scale_mm": float,
     "templates": [{"template_id": int, "R": [9], "t_mm": [3], "bbox": [x, y, w, h]}]}

``bbox`` is the mask's tight ``plus1`` box (``pipeline.masks.bbox_plus1``). The
``<meta>`` keys are the writer's (``render_templates``: obj_id, source, seconds).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from pipeline.bop.camera import Camera
from pipeline.masks import bbox_plus1
from pipeline.utils.files import FileFormatError, read_json, write_bytes, write_json
from pipeline.utils.inputs import note_input


@dataclass
class TemplateSet:
    rgb: np.ndarray    # uint8 [V, S, S, 3]
    depth: np.ndarray  # float32 [V, S, S] mm, 0 = background
    mask: np.ndarray   # bool [V, S, S]
    R: np.ndarray      # float64 [V, 3, 3] model-to-camera
    t_mm: np.ndarray   # float64 [V, 3]
    camera: Camera


def read_template_poses(obj_dir: str | Path) -> dict:
    """``poses.json`` of a template folder, checked to hold a ``templates`` list."""
    path = Path(obj_dir) / "poses.json"
    poses = read_json(path, "template poses")
    if not isinstance(poses, dict) or not isinstance(poses.get("templates"), list):
        raise FileFormatError(f"{path}: expected {{'templates': [...]}}")
    return poses


def _png(img: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def write_template_views(out_dir: str | Path, ts: TemplateSet, depth_scale_mm: float,
                         meta: dict | None = None) -> Path:
    """Write the artifact; ``poses.json`` last, so its presence means complete."""
    out = Path(out_dir)
    d = np.round(ts.depth / depth_scale_mm)
    if d.max(initial=0) > 65535:
        raise ValueError(f"template depth {ts.depth.max():.0f} mm overflows uint16 at "
                         f"templates.depth_scale_mm={depth_scale_mm}; raise depth_scale_mm")
    d = d.astype(np.uint16)
    records = []
    for i in range(len(ts.R)):
        write_bytes(out / "rgb" / f"{i:06d}.png", _png(cv2.cvtColor(ts.rgb[i], cv2.COLOR_RGB2BGR)))
        write_bytes(out / "depth" / f"{i:06d}.png", _png(d[i]))
        write_bytes(out / "mask" / f"{i:06d}.png", _png(ts.mask[i].astype(np.uint8) * 255))
        records.append({"template_id": i, "R": [float(x) for x in ts.R[i].reshape(9)],
                        "t_mm": [float(x) for x in ts.t_mm[i]], "bbox": bbox_plus1(ts.mask[i])})
    write_json(out / "poses.json", {**(meta or {}), "camera": ts.camera.to_dict(),
                                    "depth_scale_mm": float(depth_scale_mm),
                                    "templates": records})
    return out


def read_template_views(out_dir: str | Path) -> TemplateSet:
    """Read a template folder written by ``write_template_views``."""
    out = Path(out_dir)
    poses = read_template_poses(out)
    recs = poses["templates"]
    rgb, depth, mask = [], [], []
    for r in recs:
        i = int(r["template_id"])
        paths = [out / sub / f"{i:06d}.png" for sub in ("rgb", "depth", "mask")]
        ims = [cv2.imread(str(p), cv2.IMREAD_UNCHANGED) for p in paths]
        for p, im in zip(paths, ims, strict=True):
            note_input(p)
            if im is None:
                raise FileFormatError(f"template image missing or unreadable: {p}")
        rgb.append(cv2.cvtColor(ims[0], cv2.COLOR_BGR2RGB))
        depth.append(ims[1].astype(np.float32) * float(poses["depth_scale_mm"]))
        mask.append(ims[2] > 127)
    R = np.array([r["R"] for r in recs], dtype=np.float64).reshape(-1, 3, 3)
    t = np.array([r["t_mm"] for r in recs], dtype=np.float64).reshape(-1, 3)
    return TemplateSet(np.stack(rgb), np.stack(depth), np.stack(mask), R, t,
                       Camera.from_dict(poses["camera"]))
