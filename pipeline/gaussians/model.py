"""What the Gaussian object's parameters mean: spherical harmonics and its extent.

The object itself (``Gaussians``) is the fit's artifact, with its file, in
``pipeline.formats.gaussians``. It lives in the object frame (millimetres). Parameters
(N Gaussians, SH degree d, K = (d + 1)^2 coefficients per channel):

- ``means``           [N, 3]    centres, mm
- ``quats``           [N, 4]    rotations, (w, x, y, z), not necessarily normalised
- ``log_scales``      [N, 3]    log of the standard deviations along the rotated axes, log mm
- ``opacity_logits``  [N]       opacity = sigmoid(logit)
- ``sh``              [N, K, 3] SH coefficients;
                            colour(dir) = clamp_min(sum_k sh_k Y_k(dir) + 0.5, 0)

Its file is the standard 3DGS ``.ply``.
"""

from __future__ import annotations

import numpy as np
import torch

from pipeline.formats.gaussians import Gaussians, num_sh_bases

SH_C0 = 0.28209479177387814
SH_C1 = 0.4886025119029199
SH_C2 = (1.0925484305920792, -1.0925484305920792, 0.31539156525252005, -1.0925484305920792,
         0.5462742152960396)
SH_C3 = (-0.5900435899266435, 2.890611442640554, -0.4570457994644658, 0.3731763325901154,
         -0.4570457994644658, 1.445305721320277, -0.5900435899266435)


def eval_sh(degree: int, sh: torch.Tensor, dirs: torch.Tensor) -> torch.Tensor:
    """Evaluate real spherical harmonics (the 3DGS / gsplat basis and signs).

    Args:
        degree: bands used, 0..3 (<= the degree the coefficients hold).
        sh: [..., K, 3] coefficients, K >= (degree + 1)^2.
        dirs: [..., 3] view directions (any length; normalised here), camera centre -> point.
    Returns:
        [..., 3] sum_k sh_k Y_k(dir) (without the +0.5 offset).
    """
    if not 0 <= degree <= 3:
        raise ValueError(f"SH degree must be in 0..3, got {degree}")
    if sh.shape[-2] < num_sh_bases(degree):
        raise ValueError(f"SH degree {degree} needs {num_sh_bases(degree)} coefficients, "
                         f"got {sh.shape[-2]}")
    out = SH_C0 * sh[..., 0, :]
    if degree == 0:
        return out
    d = dirs / dirs.norm(dim=-1, keepdim=True).clamp_min(1e-12)
    x, y, z = d[..., 0:1], d[..., 1:2], d[..., 2:3]
    out = out + SH_C1 * (-y * sh[..., 1, :] + z * sh[..., 2, :] - x * sh[..., 3, :])
    if degree == 1:
        return out
    xx, yy, zz, xy, yz, xz = x * x, y * y, z * z, x * y, y * z, x * z
    out = (out + SH_C2[0] * xy * sh[..., 4, :] + SH_C2[1] * yz * sh[..., 5, :]
           + SH_C2[2] * (2.0 * zz - xx - yy) * sh[..., 6, :] + SH_C2[3] * xz * sh[..., 7, :]
           + SH_C2[4] * (xx - yy) * sh[..., 8, :])
    if degree == 2:
        return out
    return (out + SH_C3[0] * y * (3 * xx - yy) * sh[..., 9, :]
            + SH_C3[1] * xy * z * sh[..., 10, :]
            + SH_C3[2] * y * (4 * zz - xx - yy) * sh[..., 11, :]
            + SH_C3[3] * z * (2 * zz - 3 * xx - 3 * yy) * sh[..., 12, :]
            + SH_C3[4] * x * (4 * zz - xx - yy) * sh[..., 13, :]
            + SH_C3[5] * z * (xx - yy) * sh[..., 14, :]
            + SH_C3[6] * x * (xx - 3 * yy) * sh[..., 15, :])


def rgb_to_sh_dc(rgb: torch.Tensor) -> torch.Tensor:
    """The degree-0 coefficient [..., 3] that renders colour ``rgb`` [..., 3] in [0, 1]."""
    return (rgb - 0.5) / SH_C0


def bounding_sphere(g: Gaussians, min_opacity: float = 0.0) -> tuple[np.ndarray, float]:
    """Centre [3] (bounding-box centre of the means) and radius (mm) of the Gaussians whose
    opacity exceeds ``min_opacity`` (all of them if none does)."""
    keep = g.opacities.detach() > min_opacity
    m = g.means.detach()[keep] if bool(keep.any()) else g.means.detach()
    m = m.double().cpu().numpy()
    centre = 0.5 * (m.min(0) + m.max(0))
    return centre, float(np.linalg.norm(m - centre, axis=1).max())
