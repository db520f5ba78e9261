"""Image losses and metrics of the Gaussian fit: SSIM (the loss) and masked PSNR (evaluation)."""

from __future__ import annotations

import math

import numpy as np
import torch
import torch.nn.functional as F


def ssim(a: torch.Tensor, b: torch.Tensor, window: int = 11, sigma: float = 1.5) -> torch.Tensor:
    """Mean SSIM of images a, b [B, 3, H, W] in [0, 1] (Gaussian window, zero padding)."""
    x = torch.arange(window, dtype=a.dtype, device=a.device) - window // 2
    g1 = torch.exp(-x * x / (2 * sigma * sigma))
    g1 = g1 / g1.sum()
    w = (g1[:, None] * g1[None, :]).expand(a.shape[1], 1, window, window).contiguous()

    def filt(z):
        return F.conv2d(z, w, padding=window // 2, groups=a.shape[1])

    mu_a, mu_b = filt(a), filt(b)
    s_aa = filt(a * a) - mu_a * mu_a
    s_bb = filt(b * b) - mu_b * mu_b
    s_ab = filt(a * b) - mu_a * mu_b
    c1, c2 = 0.01 ** 2, 0.03 ** 2
    m = ((2 * mu_a * mu_b + c1) * (2 * s_ab + c2)) / (
        (mu_a ** 2 + mu_b ** 2 + c1) * (s_aa + s_bb + c2))
    return m.mean()


def masked_psnr(pred: np.ndarray, gt: np.ndarray, mask: np.ndarray) -> float:
    """PSNR (dB, peak 1) over the pixels of mask [H, W] of images [H, W, 3] in [0, 1]."""
    if not mask.any():
        return float("nan")
    mse = float(((pred[mask] - gt[mask]) ** 2).mean())
    return 10.0 * math.log10(1.0 / max(mse, 1e-12))
