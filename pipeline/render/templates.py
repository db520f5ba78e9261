"""Templates: 162 RGB-D(+mask) views of an object, from its Gaussians or its CAD mesh.

Settings are ``TemplateSettings`` (``cfg.templates``, typed once by the render stage).
Viewpoints are the icosphere vertices of ``settings.level`` (``viewpoints.py``); the
template camera is square (``size`` px), ``camera_model`` pinhole or equidistant (fisheye
templates for HOT3D-like data) with full field of view ``fov_deg`` (focal
``(S/2) / tan(fov/2)`` pinhole, ``(S/2) / (fov/2)`` equidistant), centred. The camera
distance ``radius_factor * rho / sin(fov/2)`` (rho the object's bounding radius) makes the
bounding sphere fill the field of view with a margin. The rendered views are a
``pipeline.formats.templates.TemplateSet`` (written and read there).
"""

from __future__ import annotations

import math

import cv2
import numpy as np
import torch

from pipeline.bop.camera import Camera
from pipeline.formats.templates import TemplateSet
from pipeline.render.settings import TemplateSettings
from pipeline.render.viewpoints import icosphere, look_at_poses


def template_camera(settings: TemplateSettings, camera_model: str) -> Camera:
    """The square template camera of ``settings`` (module docstring)."""
    s = settings.size
    half = math.radians(settings.fov_deg) / 2
    f = (s / 2) / (math.tan(half) if camera_model == "pinhole" else half)
    return Camera(camera_model, f, f, (s - 1) / 2, (s - 1) / 2, s, s)


def template_poses(settings: TemplateSettings, centre: np.ndarray, radius_mm: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """R [V, 3, 3], t [V, 3] looking at ``centre`` from the icosphere of ``settings.level``."""
    half = math.radians(settings.fov_deg) / 2
    distance = settings.radius_factor * radius_mm / math.sin(half)
    return look_at_poses(icosphere(settings.level), centre, distance,
                         np.asarray(list(settings.up), dtype=np.float64))


def render_gaussian_templates(g, settings: TemplateSettings, camera_model: str, renderer,
                              device: str = "cpu",
                              background: tuple[float, float, float] = (0.0, 0.0, 0.0)
                              ) -> TemplateSet:
    """Templates of Gaussians ``g`` (``pipeline.gaussians.model.Gaussians``) with the
    rasterizer ``renderer`` (``pipeline.gaussians.rasterize.build_rasterizer(cfg.renderer)``),
    ``settings.batch`` views per call."""
    from pipeline.gaussians.model import bounding_sphere

    centre, radius = bounding_sphere(g, settings.min_opacity_extent)
    R, t = template_poses(settings, centre, radius)
    cam = template_camera(settings, camera_model)
    vm = np.tile(np.eye(4), (len(R), 1, 1))
    vm[:, :3, :3], vm[:, :3, 3] = R, t
    vm_t = torch.as_tensor(vm, dtype=torch.float32, device=device)
    gd = g.to(device)
    bg = torch.as_tensor(background, dtype=torch.float32, device=device)
    rgbs, alphas, depths = [], [], []
    with torch.no_grad():
        for s in range(0, len(R), settings.batch):
            out = renderer(gd, vm_t[s:s + settings.batch], cam, g.sh_degree, bg)
            rgbs.append(out.rgb.clamp(0, 1).cpu())
            alphas.append(out.alpha[..., 0].cpu())
            depths.append(out.depth[..., 0].cpu())
    alpha = torch.cat(alphas).numpy()
    mask = alpha > settings.mask_alpha_threshold
    rgb = np.round(torch.cat(rgbs).numpy() * 255).astype(np.uint8)
    depth = np.where(mask, torch.cat(depths).numpy(), 0).astype(np.float32)
    return TemplateSet(rgb, depth, mask, R, t, cam)


def render_cad_templates(mesh, settings: TemplateSettings, camera_model: str) -> TemplateSet:
    """Templates of a ``pipeline.render.mesh.TexturedMesh`` by exact ray casting
    (head light), the CNOS-style CAD baseline."""
    from pipeline.render.raycast import render_meshes

    centre, radius = mesh.bounding_sphere
    R, t = template_poses(settings, centre, radius)
    cam = template_camera(settings, camera_model)
    rgb, depth, mask = [], [], []
    for i in range(len(R)):
        r = render_meshes([(mesh, R[i], t[i])], cam)
        rgb.append(r.rgb)
        depth.append(r.depth)
        mask.append(r.instance >= 0)
    return TemplateSet(np.stack(rgb), np.stack(depth).astype(np.float32), np.stack(mask), R, t,
                       cam)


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
