"""Held-out evaluation of a Gaussian fit: masked PSNR and alpha-mask IoU per view."""

from __future__ import annotations

import numpy as np
import torch

from pipeline.formats.gaussians import Gaussians
from pipeline.gaussians.losses import masked_psnr
from pipeline.gaussians.rasterize import Rasterizer
from pipeline.gaussians.views import OnboardingView
from pipeline.masks import mask_iou


@torch.no_grad()
def evaluate_views(g: Gaussians, views: list[OnboardingView], onb, renderer: Rasterizer,
                   device: str, gray: bool = False) -> dict:
    """Masked PSNR (dB) and alpha-mask IoU (alpha > ``onb.eval_alpha_threshold``) per view
    and their means."""
    if not views:
        return {"n_views": 0, "psnr_masked": float("nan"), "iou": float("nan")}
    gd = g.to(device)
    bg = torch.as_tensor(list(onb.background), dtype=torch.float32, device=device)
    psnrs, ious = [], []
    for v in views:
        out = renderer(gd, torch.as_tensor(v.T_m2c, dtype=torch.float32, device=device)[None],
                       v.camera, g.sh_degree, bg)
        rgb = out.rgb[0].clamp(0, 1)
        if gray:
            rgb = rgb.mean(-1, keepdim=True).expand_as(rgb)
        rgb = rgb.cpu().numpy()
        alpha = out.alpha[0, ..., 0].cpu().numpy()
        psnrs.append(masked_psnr(rgb, v.image, v.mask))
        ious.append(mask_iou(alpha > onb.eval_alpha_threshold, v.mask))
    return {"n_views": len(views), "psnr_masked": float(np.mean(psnrs)),
            "iou": float(np.mean(ious)), "psnr_min": float(np.min(psnrs)),
            "iou_min": float(np.min(ious))}
