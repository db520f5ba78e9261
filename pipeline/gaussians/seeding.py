"""The Gaussians a fit starts from: the visual hull of the training views' masks.

Up to ``onboarding.hull_views`` views per sequence, picked by farthest point sampling over the
object rotations (``rotation_angles``), carve the plain visual hull
(``pipeline.onboarding.hull.carve_min_inside``: voxels inside >= n - ``hull_tolerance`` of the
n masks) on a ``hull_coarse_res``^3 grid in a box around the origin sized from the masks'
back-projection (x ``hull_box_margin``), then on a ``hull_res``^3 grid over the kept voxels'
box. The surface voxels (a 6-neighbour carved away; at most ``init_max_points``) seed
isotropic Gaussians coloured by the mean of the views that see them inside their mask.
"""

from __future__ import annotations

import math

import numpy as np
import torch

from pipeline.formats.gaussians import Gaussians
from pipeline.gaussians.model import rgb_to_sh_dc
from pipeline.gaussians.views import OnboardingView
from pipeline.onboarding.geometry import farthest_point_sampling, rotation_angles
from pipeline.onboarding.hull import carve_min_inside


def hull_views(views: list[OnboardingView], k: int) -> list[OnboardingView]:
    """Up to ``k`` views per side, spread over the object rotations (farthest point sampling
    from each side's first view, in the order picked)."""
    sel = []
    for side in dict.fromkeys(v.side for v in views):
        sv = [v for v in views if v.side == side]
        Rs = np.stack([v.T_m2c[:3, :3] for v in sv])
        pick = farthest_point_sampling(len(sv), k, lambda j, Rs=Rs: rotation_angles(Rs, Rs[j]))
        sel += [sv[i] for i in pick]
    return sel


def visual_hull(views: list[OnboardingView], onb, rng: np.random.Generator
                ) -> tuple[np.ndarray, np.ndarray, float]:
    """Seed points [M, 3] (mm), colours [M, 3] and voxel size (mm) of the visual hull (module
    docstring)."""
    sel = hull_views(views, onb.hull_views)
    n = len(sel)
    need = max(1, n - onb.hull_tolerance)
    half = 0.0
    for v in sel:  # the farthest mask pixel from the origin's projection, back-projected
        z = float(np.linalg.norm(v.T_m2c[:3, 3]))
        uv_o, _ = v.camera.project(v.T_m2c[:3, 3][None])
        ys, xs = np.nonzero(v.mask)
        r_px = np.hypot(xs - uv_o[0, 0], ys - uv_o[0, 1]).max()
        half = max(half, r_px / min(v.camera.fx, v.camera.fy) * z)
    half *= onb.hull_box_margin
    lo, hi = np.full(3, -half), np.full(3, half)
    masks, cams = [v.mask for v in sel], [v.camera for v in sel]
    R = np.stack([v.T_m2c[:3, :3] for v in sel])
    t = np.stack([v.T_m2c[:3, 3] for v in sel])
    for res in (onb.hull_coarse_res, onb.hull_res):
        hull = carve_min_inside(lo, hi, res, masks, cams, R, t, need)
        if hull.n == 0:
            raise ValueError(f"visual hull is empty ({n} views, need >= {need} masks per voxel): "
                             "masks or poses inconsistent; check the onboarding masks")
        lo, hi = hull.centers.min(0) - hull.voxel_mm, hull.centers.max(0) + hull.voxel_mm
    surf = hull.surface_centers()
    if len(surf) > onb.init_max_points:
        surf = surf[np.sort(rng.choice(len(surf), onb.init_max_points, replace=False))]
    return surf, surface_colors(surf, sel), hull.voxel_mm


def surface_colors(surf: np.ndarray, views: list[OnboardingView]) -> np.ndarray:
    """Colours [M, 3] of points [M, 3]: the mean crop colour over the views whose mask they
    project into (0.5 where none)."""
    col_sum = np.zeros((len(surf), 3))
    col_n = np.zeros(len(surf))
    for v in views:
        pc = surf @ v.T_m2c[:3, :3].T + v.T_m2c[:3, 3]
        uv, _ = v.camera.project(pc)
        ui = np.clip(np.round(uv[:, 0]).astype(int), 0, v.mask.shape[1] - 1)
        vi = np.clip(np.round(uv[:, 1]).astype(int), 0, v.mask.shape[0] - 1)
        hit = v.mask[vi, ui]
        col_sum[hit] += v.image[vi[hit], ui[hit]]
        col_n[hit] += 1
    return np.where(col_n[:, None] > 0, col_sum / np.maximum(col_n, 1)[:, None], 0.5)


def init_gaussians(points: np.ndarray, colors: np.ndarray, voxel: float, onb) -> Gaussians:
    """Isotropic Gaussians at the hull points (std = ``init_scale`` voxels, opacity
    ``init_opacity``, SH degree ``sh_degree`` with only the DC term set)."""
    n = len(points)
    k = (onb.sh_degree + 1) ** 2
    sh = torch.zeros(n, k, 3)
    sh[:, 0] = rgb_to_sh_dc(torch.as_tensor(colors, dtype=torch.float32))
    op = float(onb.init_opacity)
    return Gaussians(means=torch.as_tensor(points, dtype=torch.float32),
                     quats=torch.tensor([[1.0, 0, 0, 0]]).repeat(n, 1),
                     log_scales=torch.full((n, 3), math.log(voxel * onb.init_scale)),
                     opacity_logits=torch.full((n,), math.log(op / (1 - op))), sh=sh)
