"""One rasterizer interface over two back-ends: ``torch`` (pure PyTorch, CPU or GPU) and
``gsplat`` (CUDA).

``rasterize(gaussians, viewmats, camera, sh_degree, background, backend)`` renders the
Gaussians of one object, seen by C cameras sharing the intrinsics ``camera``, and returns
``RenderOut(rgb [C,H,W,3], alpha [C,H,W,1], depth [C,H,W,1])`` with depth the expected camera z
(mm) of the rendered surface (valid where alpha > 0). Colours come from the SH coefficients
(degree ``sh_degree``) evaluated along the ray from the camera centre ``-R^T t`` to each mean,
offset by 0.5 and clamped at 0 (3DGS). Both back-ends are differentiable.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch

from pipeline.bop.camera import Camera
from pipeline.gaussians.model import Gaussians, eval_sh
from pipeline.gaussians.raster_torch import rasterize_torch

BACKENDS = ("torch", "gsplat")


@dataclass
class RenderOut:
    rgb: torch.Tensor    # [C, H, W, 3]
    alpha: torch.Tensor  # [C, H, W, 1]
    depth: torch.Tensor  # [C, H, W, 1] mm, expected depth
    # back-end extras: "means2d" [C, N, 2] (view-space positions whose .grad drives
    # densification; call retain_grad before backward) and "radii" [C, N] (0 = not visible)
    meta: dict = field(default_factory=dict)


def sh_colors(g: Gaussians, viewmats: torch.Tensor, sh_degree: int) -> torch.Tensor:
    """Post-activation colours [C, N, 3] for each camera of viewmats [C, 4, 4]."""
    R, t = viewmats[:, :3, :3], viewmats[:, :3, 3]
    campos = -torch.einsum("cji,cj->ci", R, t)                          # [C, 3]
    dirs = g.means[None, :, :] - campos[:, None, :]                     # [C, N, 3]
    sh = g.sh[None].expand(viewmats.shape[0], -1, -1, -1)
    return (eval_sh(sh_degree, sh, dirs) + 0.5).clamp_min(0.0)


def raster_options(renderer) -> dict:
    """Keyword arguments of ``rasterize`` from a ``conf/renderer/*.yaml`` node."""
    return {"backend": str(renderer.backend), "eps2d": float(renderer.eps2d),
            "near_plane": float(renderer.near_plane), "tile_size": int(renderer.tile_size),
            "max_chunk_elems": int(renderer.max_chunk_elems),
            "compositor": str(renderer.get("compositor", "sparse"))}


def rasterize(
    gaussians: Gaussians,
    viewmats: torch.Tensor,    # [C, 4, 4] object-to-camera (T_m2c), mm
    camera: Camera,
    sh_degree: int,
    background: torch.Tensor,  # [3] in [0, 1]
    backend: str = "torch",
    eps2d: float = 0.3,
    near_plane: float = 0.01,
    far_plane: float = 1e10,
    tile_size: int = 16,
    max_chunk_elems: int = 1 << 24,
    compositor: str = "sparse",
    packed: bool = False,
) -> RenderOut:
    """Render ``gaussians`` from C viewpoints (module docstring).

    Args:
        eps2d: low-pass added to the 2D covariance's diagonal (px^2), both back-ends.
        near_plane, far_plane: Gaussians outside (near, far) camera z (mm) are culled.
        compositor, tile_size, max_chunk_elems: torch back-end only (``compositor``:
            ``sparse`` | ``tiled`` | ``dense`` = the reference).
        packed: gsplat back-end only.
    """
    g = gaussians
    viewmats = viewmats.to(device=g.means.device, dtype=g.means.dtype)
    background = background.to(device=g.means.device, dtype=g.means.dtype)
    if backend == "torch":
        colors = sh_colors(g, viewmats, sh_degree)
        rgb, alpha, depth, proj = rasterize_torch(
            g.means, g.quats, g.scales, g.opacities, colors, viewmats, camera, background,
            eps2d=eps2d, near_plane=near_plane, far_plane=far_plane, tile_size=tile_size,
            compositor=compositor, max_chunk_elems=max_chunk_elems)
        return RenderOut(rgb, alpha, depth,
                         {"means2d": proj.means2d, "radii": proj.radii.amax(-1)})
    if backend == "gsplat":
        from pipeline.gaussians.raster_gsplat import rasterize_gsplat

        rgb, alpha, depth, meta = rasterize_gsplat(
            g.means, g.quats, g.scales, g.opacities, g.sh, sh_degree, viewmats, camera,
            background, eps2d=eps2d, near_plane=near_plane, far_plane=far_plane, packed=packed)
        radii = meta["radii"]
        if radii.dim() == 3:  # gsplat >= 1.5 returns per-axis radii [C, N, 2]
            radii = radii.amax(-1)
        return RenderOut(rgb, alpha, depth, {"means2d": meta["means2d"], "radii": radii})
    raise ValueError(f"unknown renderer backend {backend!r}; expected one of {BACKENDS} "
                     "(conf/renderer/*.yaml, key 'backend')")
