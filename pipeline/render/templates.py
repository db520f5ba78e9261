"""Templates: 162 RGB-D(+mask) views of an object, from its Gaussians or its CAD mesh.

Viewpoints are the icosphere vertices of ``cfg.templates.level`` (``viewpoints.py``); the
template camera is square (``size`` px), ``camera_model`` pinhole or equidistant (fisheye
templates for HOT3D-like data) with full field of view ``fov_deg`` (focal
``(S/2) / tan(fov/2)`` pinhole, ``(S/2) / (fov/2)`` equidistant), centred. The camera
distance ``radius_factor * rho / sin(fov/2)`` (rho the object's bounding radius) makes the
bounding sphere fill the field of view with a margin. Artifact layout (docs/ARCHITECTURE.md):
``<out>/{rgb,depth,mask}/NNNNNN.png`` + ``poses.json``, depth uint16 in ``depth_scale_mm``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch

from pipeline.bop.camera import Camera
from pipeline.masks import bbox_plus1
from pipeline.render.viewpoints import icosphere, look_at_poses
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


def template_camera(tcfg, camera_model: str) -> Camera:
    """The square template camera of ``tcfg`` (module docstring)."""
    s = int(tcfg.size)
    half = math.radians(float(tcfg.fov_deg)) / 2
    f = (s / 2) / (math.tan(half) if camera_model == "pinhole" else half)
    return Camera(camera_model, f, f, (s - 1) / 2, (s - 1) / 2, s, s)


def template_poses(tcfg, centre: np.ndarray, radius_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """R [V, 3, 3], t [V, 3] looking at ``centre`` from the icosphere of ``tcfg.level``."""
    half = math.radians(float(tcfg.fov_deg)) / 2
    distance = float(tcfg.radius_factor) * radius_mm / math.sin(half)
    return look_at_poses(icosphere(int(tcfg.level)), centre, distance,
                         np.asarray(list(tcfg.up), dtype=np.float64))


def render_gaussian_templates(g, tcfg, camera_model: str, renderer, device: str = "cpu",
                              background: tuple[float, float, float] = (0.0, 0.0, 0.0)
                              ) -> TemplateSet:
    """Templates of Gaussians ``g`` (``pipeline.gaussians.model.Gaussians``) with the
    configured rasterizer back-end (``renderer.backend``), ``tcfg.batch`` views per call."""
    from pipeline.gaussians.model import bounding_sphere
    from pipeline.gaussians.rasterize import raster_options, rasterize

    centre, radius = bounding_sphere(g, float(tcfg.min_opacity_extent))
    R, t = template_poses(tcfg, centre, radius)
    cam = template_camera(tcfg, camera_model)
    vm = np.tile(np.eye(4), (len(R), 1, 1))
    vm[:, :3, :3], vm[:, :3, 3] = R, t
    vm_t = torch.as_tensor(vm, dtype=torch.float32, device=device)
    gd = g.to(device)
    bg = torch.as_tensor(background, dtype=torch.float32, device=device)
    rgbs, alphas, depths = [], [], []
    with torch.no_grad():
        for s in range(0, len(R), int(tcfg.batch)):
            out = rasterize(gd, vm_t[s:s + int(tcfg.batch)], cam, g.sh_degree, bg,
                            **raster_options(renderer))
            rgbs.append(out.rgb.clamp(0, 1).cpu())
            alphas.append(out.alpha[..., 0].cpu())
            depths.append(out.depth[..., 0].cpu())
    alpha = torch.cat(alphas).numpy()
    mask = alpha > float(tcfg.mask_alpha_threshold)
    rgb = np.round(torch.cat(rgbs).numpy() * 255).astype(np.uint8)
    depth = np.where(mask, torch.cat(depths).numpy(), 0).astype(np.float32)
    return TemplateSet(rgb, depth, mask, R, t, cam)


def render_cad_templates(mesh, tcfg, camera_model: str) -> TemplateSet:
    """Templates of a ``pipeline.render.mesh.TexturedMesh`` by exact ray casting
    (head light), the CNOS-style CAD baseline."""
    from pipeline.render.raycast import render_meshes

    centre, radius = mesh.bounding_sphere
    R, t = template_poses(tcfg, centre, radius)
    cam = template_camera(tcfg, camera_model)
    rgb, depth, mask = [], [], []
    for i in range(len(R)):
        r = render_meshes([(mesh, R[i], t[i])], cam)
        rgb.append(r.rgb)
        depth.append(r.depth)
        mask.append(r.instance >= 0)
    return TemplateSet(np.stack(rgb), np.stack(depth).astype(np.float32), np.stack(mask), R, t,
                       cam)


def _png(img: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def write_templates(out_dir: str | Path, ts: TemplateSet, depth_scale_mm: float,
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


def read_templates(out_dir: str | Path) -> TemplateSet:
    """Read a template artifact written by ``write_templates``."""
    out = Path(out_dir)
    poses = read_json(out / "poses.json", "template poses")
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


def contact_sheet(rows: list[tuple[str, list[np.ndarray]]], tile: int) -> np.ndarray:
    """Grid image (uint8 RGB): one row per (label, images) with the images resized to
    ``tile`` px, the label written on the first tile."""
    n_cols = max(len(imgs) for _, imgs in rows)
    sheet = np.full((len(rows) * tile, n_cols * tile, 3), 255, dtype=np.uint8)
    for r, (label, imgs) in enumerate(rows):
        for c, im in enumerate(imgs):
            sheet[r * tile:(r + 1) * tile, c * tile:(c + 1) * tile] = cv2.resize(
                im, (tile, tile), interpolation=cv2.INTER_AREA)
        cv2.putText(sheet, label, (3, r * tile + 12), cv2.FONT_HERSHEY_SIMPLEX, 0.35,
                    (255, 255, 0), 1, cv2.LINE_AA)
    return sheet
